"""The wing-body through the engine (``datcom_py.engine.wing_body``), against
the Fortran's reports of the generated wing-body decks
(``shared/oracle-gen/gen_wingbody_*``, NACA sections, no BUILD): every
value of every WING-BODY page we print at a subsonic Mach number matches
the Fortran's under the DESIGN.md section 5 rule (one justified residue:
``test_engine_golden.KNOWN_RESIDUES``); a Mach number beyond the subsonic
regime gets the marked error page. BUILD page order copied from
``shared/oracle/lkampoli__ex3`` (per Mach: BODY ALONE, WING ALONE, ...,
WING-BODY)."""

from __future__ import annotations

import pytest

from comparisons.parity import compare
from datcom_py.report.notes import note_line
from datcom_py.cli import main
from datcom_py.engine import run_case, run_deck
from datcom_py.errors import UnsupportedConfiguration
from datcom_py.report import format_report
from datcom_py.results import Flag, Results
from parsers.dcm import read_deck
from parsers.out import read_report
from tests.support import ORACLE_GEN, require_shared, usaf_example

SUBSONIC = {  # deck -> (Mach numbers the Fortran takes subsonic, the others)
    "gen_wingbody_001": ((0.22, 0.49), (0.64,)),
    "gen_wingbody_002": ((0.24, 0.28), (0.78,)),
    "gen_wingbody_003": ((0.34, 0.40), ()),
    "gen_wingbody_005": ((0.55,), ()),
    "gen_wingbody_006": ((0.26, 0.49), (0.72,)),
    "gen_wingbody_007": ((0.32,), (0.68,)),
}


def _run(text: str, name: str = "wb.dcm"):
    deck = read_deck(text, file=name)
    results = run_deck(deck)
    return deck, results


def _wing_body_pages(results: Results):
    return [p for c in results.cases for p in c.pages
            if p.kind == "static" and p.configuration == "WING-BODY"]


@pytest.mark.parametrize("name", sorted(SUBSONIC))
def test_wing_body_pages_match_the_fortran_at_subsonic_mach_numbers(name):
    folder = require_shared(ORACLE_GEN / name)
    deck, results = _run(folder.joinpath("input.dcm").read_text(), name)
    subsonic, beyond = SUBSONIC[name]
    pages = _wing_body_pages(results)
    # the transonic points print their own WING-BODY page (tests/engine/test_transonic.py); here they are left out
    assert [round(p.condition["MACH"].value, 2) for p in pages] == list(subsonic) + list(beyond)
    assert not [p for p in results.cases[0].pages if p.kind == "error"]
    for case in results.cases:
        case.pages = [p for p in case.pages if not (p.condition and "MACH" in p.condition
                                                    and round(p.condition["MACH"].value, 2) in beyond)]
    ours = read_report(format_report(deck, results))
    ref = read_report(folder / "datcom.out")
    report = compare(ref, ours)
    tally = report.by_kind(1)["static"]
    # justified residues: gen_wingbody_005's XCP where CN prints 0.014
    # (test_engine_golden.KNOWN_RESIDUES); gen_wingbody_007's CLA at 16 deg,
    # M 0.32, the slope of the flat top of the CL curve ((CL(19) - CL(13))/6
    # = 1.67E-03 from the printed CL 1.204, 1.214, whose half-digits alone
    # allow 1.7E-04): ours 1.702E-03 against 1.693E-03, 0.53 %
    residues = 1 if name in ("gen_wingbody_005", "gen_wingbody_007") else 0
    assert tally.mismatched == residues, report.differences[:5]
    # every cell the Fortran prints on the pages we make is there
    computed = {round(m, 2) for m in subsonic}
    for difference in report.differences:
        if difference.key[1] == "static" and float(difference.key[3]) in computed:
            assert difference.ours is not None, difference


def test_example_values_of_the_first_page():
    """gen_wingbody_001, M 0.22, alpha -4: the Fortran prints CD 0.021,
    CL -0.229, CM -0.0202, CLA 7.231E-02, CYB -3.125E-03, CNB -1.042E-03,
    CLB -3.439E-04 (datcom.out line 96)."""
    folder = require_shared(ORACLE_GEN / "gen_wingbody_001")
    _, results = _run(folder.joinpath("input.dcm").read_text())
    block = _wing_body_pages(results)[0].block("static")
    first = dict(zip(block.columns, block.rows[0]))
    expected = {"CD": (0.021, 1e-3), "CL": (-0.229, 1e-3), "CM": (-0.0202, 1e-4), "CLA": (7.231e-2, 1e-5),
                "CYB": (-3.125e-3, 1e-6), "CNB": (-1.042e-3, 1e-6), "CLB": (-3.439e-4, 1e-7)}
    for name, (value, unit) in expected.items():
        assert first[name].value == pytest.approx(value, abs=max(unit, 0.005 * abs(value))), name
    second = dict(zip(block.columns, block.rows[1]))
    assert second["CYB"].flag is Flag.BLANK and second["CNB"].flag is Flag.BLANK  # first row only


def test_build_prints_body_and_wing_pages_before_the_wing_body_page_per_mach():
    folder = require_shared(ORACLE_GEN / "gen_wingbody_003")
    text = folder.joinpath("input.dcm").read_text()
    _, plain = _run(text)
    _, built = _run("BUILD\n" + text)
    statics = [(round(p.condition["MACH"].value, 2), p.configuration)
               for p in built.cases[0].pages if p.kind == "static"]
    assert statics == [(m, c) for m in (0.34, 0.40) for c in ("BODY ALONE", "WING ALONE", "WING-BODY")]
    # the combination does not change with BUILD
    for a, b in zip(_wing_body_pages(plain), _wing_body_pages(built)):
        assert a.block("static").rows == b.block("static").rows
    kinds = [p.kind for p in built.cases[0].pages]
    assert kinds[0] == "section" and kinds.count("section") == 1


def test_build_body_page_is_the_body_alone_page():
    """With BUILD the body page is the body-alone result of the same case
    with its wing removed (same OPTINS references; at subsonic speed the
    wing does not change the body methods)."""
    from dataclasses import replace
    from types import MappingProxyType

    folder = require_shared(ORACLE_GEN / "gen_wingbody_003")
    deck = read_deck("BUILD\n" + folder.joinpath("input.dcm").read_text(), file="wb.dcm")
    case = deck.cases[0]
    body_case = replace(case, build=False, sections=(), namelists=MappingProxyType(
        {k: v for k, v in case.namelists.items() if k != "WGPLNF"}))
    ours = [p for p in run_case(case).pages if p.configuration == "BODY ALONE"]
    ref = [p for p in run_case(body_case).pages if p.kind == "static"]
    assert len(ours) == len(ref) == 2
    for a, b in zip(ours, ref):
        assert a.block("static").rows == b.block("static").rows
        assert a.reference == b.reference


def test_wing_body_with_flaps_gets_a_flap_page_after_each_wing_body_page():
    """Case 2 adds SYMFLP (engine.flaps; values in tests/engine/test_flaps.py)."""
    folder = require_shared(ORACLE_GEN / "gen_flap_004")
    deck = read_deck(folder.joinpath("input.dcm").read_text(), file="flap.dcm")
    assert not [p for p in run_case(deck.cases[0]).pages if p.kind == "highlift"]
    kinds = [p.kind for p in run_case(deck.cases[1]).pages if p.kind in ("static", "highlift")]
    assert kinds == ["static", "highlift"] * 2


def test_cli_exit_status_says_when_a_mach_number_was_left_out(tmp_path, capsys):
    # gen_wingbody_001 with SSPNE 3.0 (d/b 0.44 >= 1/3): its transonic point
    # needs WBCLB's body-vortex term, not implemented: M 0.64 is left out
    source = (require_shared(ORACLE_GEN / "gen_wingbody_001") / "input.dcm").read_text()
    decks = {"gen_wingbody_003": ((ORACLE_GEN / "gen_wingbody_003" / "input.dcm").read_text(), 0),
             "wide_body": (source.replace("SSPNE=4.8052", "SSPNE=3.0"), 1)}
    for name, (text, status) in decks.items():
        deck = tmp_path / name / "wb.dcm"
        deck.parent.mkdir()
        deck.write_text(text)
        assert main([str(deck), "-o", str(tmp_path / name / "out" / "datcom.out")]) == status
        report = (tmp_path / name / "out" / "datcom.out").read_text()
        assert report.count("DATCOM-PY ERROR") == status
        err = capsys.readouterr().err
        assert ("MACH 0.640" in err) == bool(status)


def test_given_section_characteristics_inside_the_drag_regression_gate_use_unused_camber():
    """DATCOM example 5 case 1 ($WGSCHR TOVC 0.06, LERI 0.0025, no YCM or
    CLD): the Fortran's drag regression gate (WBCDL) admits this wing, and
    reads WGIN(93), WGIN(94) as its UNUSED 1e-30 (``surface.given_camber``):
    every value of its WING-BODY page at M 0.6 matches."""
    from datcom_py.results import CaseResult
    from tests.support import usaf_example

    folder = usaf_example(5)
    deck = read_deck(folder.joinpath("input.dcm").read_text(), file="ex5.dcm")
    ours = read_report(format_report(deck, Results(cases=[run_case(deck.cases[0])])))
    ref = read_report(folder / "datcom.out")
    page = [p for p in ref.cases[0].pages if p.kind == "static" and p.configuration == "WING-BODY CONFIGURATION"]
    report = compare(Results(cases=[CaseResult(index=1, caseid=ref.cases[0].caseid, pages=page[:1])]),
                     Results(cases=ours.cases[:1]))
    assert report.total > 100 and report.matched == report.total


def test_part_adds_the_auxiliary_pages_and_damp_the_dynamic_pages(tmp_path):
    """PART adds the wing-body auxiliary pages (checked against the Fortran
    in tests/engine/test_wing_body_cranked.py); DAMP adds a WING-BODY
    dynamic page after each static one, before the PART pages
    (engine.dynamic; checked in tests/engine/test_dynamic.py)."""
    folder = require_shared(ORACLE_GEN / "gen_wingbody_003")
    deck, results = _run("PART\nDAMP\n" + folder.joinpath("input.dcm").read_text())
    pages = results.cases[0].pages
    notes = [note_line(m) for p in pages if p.kind == "note" for m in p.marks]
    assert not any("PART PAGES" in n for n in notes)
    kinds = [p.kind for p in pages if p.kind in ("static", "dynamic", "auxiliary")]
    assert kinds == ["static", "dynamic", "auxiliary"] * 2
    assert format_report(deck, results).count("DYNAMIC DERIVATIVES (PER") == 2
