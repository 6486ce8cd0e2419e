"""A lifting surface alone through the whole chain (deck -> engine ->
report -> report reader), against the Fortran's reports.

Sources: ``shared/oracle-gen/gen_wing_*`` and ``gen_section_*`` (WING
SECTION DEFINITION and WING ALONE pages of generated decks),
``shared/oracle-gen/gen_cranked_005`` (the crest-critical block), and
``shared/oracle/lkampoli__ex2`` (Example Problem 2 case 1: section
characteristics given directly in $WGSCHR). Tolerance: the parity rule of
DESIGN.md section 5 (``comparisons.parity``), page layout token by token.
"""

from __future__ import annotations

import pytest

from comparisons.parity import compare, values_match
from datcom_py.engine import run_deck
from datcom_py.engine.surface import section_page, surface_alone_pages, theory_sections
from datcom_py.methods.classical.section import section_characteristics
from datcom_py.geometry.airfoils import section_from_designation
from datcom_py.report import format_report
from datcom_py.report.section import section_lines
from parsers.dcm import read_deck
from parsers.out import read_report
from tests.engine.test_engine_golden import assert_lines_up, result_pages
from tests.engine.static_parity import static_column_parity
from tests.support import ORACLE_GEN, oracle_cases, require_shared, usaf_example

LATERAL: tuple[str, ...] = ()  # columns the wing methods lack (none since their lateral methods)


def _chain(folder):
    deck = read_deck(folder.joinpath("input.dcm").read_text(), file="input.dcm")
    ours = format_report(deck, run_deck(deck))
    return deck, ours, folder.joinpath("datcom.out").read_text()


def _section_decks():
    return [pytest.param(c.name, id=c.name) for c in oracle_cases(ORACLE_GEN)
            if c.name.startswith(("gen_wing_", "gen_section_"))]


def _section_page_lines(text: str) -> list[str]:
    return next(p for p in result_pages(text.split("\n")) if any("SECTION DEFINITION" in ln for ln in p))


def _engine_section_lines(case) -> list[str]:
    """Our section page of a deck case, from the engine's section step (it
    prints even where a Mach number of the case has no surface method)."""
    from datcom_py.engine.surface import SURFACES
    from datcom_py.flight import flight_conditions
    from datcom_py.geometry.planform import Planform

    planform_nl, characteristics_nl, letter, *_ = SURFACES["WING ALONE"]
    planform = Planform.from_namelist(dict(case.namelists[planform_nl]))
    pages, _ = theory_sections(case, planform, flight_conditions(case), characteristics_nl, letter, "WING")
    return section_lines(pages[-1])


@pytest.mark.shared
@pytest.mark.parametrize("name", _section_decks())
def test_generated_wing_section_page_lines_up_with_the_fortran(name):
    folder = require_shared(ORACLE_GEN / name)
    deck = read_deck(folder.joinpath("input.dcm").read_text(), file="input.dcm")
    mine = _engine_section_lines(deck.cases[0])
    theirs = _section_page_lines(folder.joinpath("datcom.out").read_text())
    assert len(mine) == len(theirs)
    for n, (a, b) in enumerate(zip(mine, theirs), 1):
        if a != b:
            assert_lines_up(a, b, f"{name} section line {n}")


@pytest.mark.shared
def test_crest_critical_block_of_gen_cranked_005_lines_up_with_the_fortran():
    # NACA 5-44014 at M 0.77: the Fortran prints the crest-critical block
    # (Mcc 0.65434 at 0.25913 c, slope 0.09455) in place of the MACH line
    folder = require_shared(ORACLE_GEN / "gen_cranked_005")
    section = section_from_designation("NACA-W-5-44014")
    c = section_characteristics(section, machs=[0.77])
    mine = section_lines(section_page("WING", c, c.mach_slopes))
    theirs = _section_page_lines(folder.joinpath("datcom.out").read_text())
    assert len(mine) == len(theirs)
    for n, (a, b) in enumerate(zip(mine, theirs), 1):
        if a != b:
            assert_lines_up(a, b, f"gen_cranked_005 section line {n}")


@pytest.mark.shared
@pytest.mark.parametrize("name, misses", [("gen_wing_001", 0), ("gen_wing_002", 1), ("gen_wing_004", 0),
                                           ("gen_wing_007", 0)])
def test_generated_wing_alone_pages_match_the_fortran(name, misses):
    # high-aspect-ratio wings (NACA 4-1417, 5-32018, 5-13015, 6-63A010),
    # twisted or not, at subsonic Mach numbers: every column the wing methods
    # compute matches; gen_wing_002 at 17 deg, M 0.25, past CLmax, CLA is
    # 7.634E-04 against the Fortran's 7.595E-04 (a flat curve's slope)
    folder = require_shared(ORACLE_GEN / name)
    _, ours, ref = _chain(folder)
    columns = static_column_parity(ours, ref)
    assert {"CD", "CL", "CM", "CN", "CA", "XCP", "CLA", "CMA", "CYB", "CNB", "CLB"} <= set(columns)
    bad = {c: mt for c, mt in columns.items() if c not in LATERAL and mt[0] < mt[1]}
    assert sum(t - m for m, t in bad.values()) == misses, bad
    assert "DATCOM-PY" not in ours


def _surface_pages(case):
    from datcom_py.flight import flight_conditions

    return surface_alone_pages(case, flight_conditions(case), "WING ALONE")


def test_datcom_example_2_case_1_section_characteristics_given_in_wgschr():
    # no section page (the section module does not run); M 0.6 computed,
    # every column of the page; M 0.9 (transonic) has no surface method yet,
    # M 1.4 and 2.5 run the supersonic wing methods (tests/methods/test_wing_supersonic.py)
    folder = usaf_example(2)
    deck = read_deck(folder.joinpath("input.dcm").read_text(), file="input.dcm")
    pages, errors = _surface_pages(deck.cases[0])
    assert [p.kind for p in pages] == ["static", "error", "static", "static"]
    assert len(errors) == 1 and all("not implemented yet" in e for e in errors)
    ref = read_report(folder / "datcom.out")
    ref_page = next(p for p in ref.cases[0].pages if p.kind == "static")
    theirs, ours = ref_page.blocks[0], pages[0].block("static")
    for name in ("CD", "CL", "CM", "CN", "CA", "XCP", "CLA", "CMA", "CYB", "CNB", "CLB"):
        for a, b in zip(ours.column(name), theirs.column(name), strict=True):
            assert values_match(b, a), (name, a, b)


@pytest.mark.shared
def test_dump_case_prints_a_note_where_the_fortran_prints_its_arrays():
    # oracle-dump/lkampoli__ex1: DUMP CASE after each CASEID; the Fortran
    # lists BD(...) etc. right after the INPUT DIMENSIONS line. Those arrays
    # are not ours: one marked line per case stands in their place.
    from tests.support import ORACLE_DUMP

    folder = require_shared(ORACLE_DUMP / "lkampoli__ex1")
    deck = read_deck(folder.joinpath("input.dcm").read_text(), file="input.dcm")
    lines = format_report(deck, run_deck(deck)).split("\n")
    notes = [i for i, ln in enumerate(lines) if ln.startswith("0*** DATCOM-PY: DUMP CASE NOT PRINTED")]
    assert len(notes) == len(deck.cases) == 4
    assert all(lines[i - 2].startswith("0 INPUT DIMENSIONS ARE IN") and lines[i - 1] == "" for i in notes)
    assert not any("BD(  1)=" in ln for ln in lines)


def test_reference_dimensions_default_to_the_wing_without_optins():
    # fixtures/dcm/wing_defaults: the Fortran prints SREF 293.828, CBARR
    # 7.081, BLREF 42.845 (the wing's area, MAC and span) and the same page
    from pathlib import Path

    folder = Path(__file__).resolve().parents[2] / "fixtures" / "dcm" / "wing_defaults"
    deck = read_deck(folder / "wing_no_optins.dcm", dialect="usaf")
    assert not deck.cases[0].has("OPTINS")
    ours, ref = format_report(deck, run_deck(deck)), (folder / "wing_no_optins.out").read_text()
    flight = compare(read_report(ref), read_report(ours), kinds=("static",)).by_kind(1)["flight"]
    assert flight.total == 11 and flight.matched == 11
    columns = static_column_parity(ours, ref)
    assert all(m == t for c, (m, t) in columns.items() if c not in LATERAL), columns


def test_wing_zero_lift_angle_is_the_section_modules_last_mach_value():
    # fixtures/dcm/wing_dump: NACA 13015 at M 0.11 and 0.55; the Fortran's
    # WGIN(10) = -5.02500E-01 (printed page: -0.54035, the M = 0 value)
    import re
    from pathlib import Path

    from datcom_py.engine.surface import last_mach_zero_lift, mach_reynolds, reference_chord
    from datcom_py.flight import flight_conditions
    from datcom_py.geometry.planform import Planform

    folder = Path(__file__).resolve().parents[2] / "fixtures" / "dcm" / "wing_dump"
    dumped = {float(v) for v in re.findall(r"WGIN\( 10\)=\s*([-0-9.E+]+)",
                                          (folder / "gen_wing_004_dump.out").read_text())}
    assert dumped == {-0.5025}
    case = read_deck(folder / "gen_wing_004_dump.dcm", dialect="usaf").cases[0]
    planform = Planform.from_namelist(dict(case.namelists["WGPLNF"]))
    section = section_from_designation("NACA-W-5-13015")
    chord = reference_chord(planform)
    machs = [(m, rn * chord) for m, rn in mach_reynolds(flight_conditions(case), case)]
    slopes = [section_characteristics(section, machs=[m], reynolds=rn).mach_slopes[0] for m, rn in machs]
    base = section_characteristics(section)
    assert base.zero_lift_angle_deg == pytest.approx(-0.54035, abs=1e-5)
    # printed to 1e-6; ours within ten of its units (the iteration stops at |cl| <= 0.001)
    assert last_mach_zero_lift(section, machs, slopes, base) == pytest.approx(-0.5025, abs=1e-5)


def test_wing_section_from_wgschr_coordinates_matches_the_fortran():
    # fixtures/dcm/wing_coords: the Fortran's USER DEFINED WING SECTION
    # listing, section page and wing page
    from pathlib import Path

    folder = Path(__file__).resolve().parents[2] / "fixtures" / "dcm" / "wing_coords"
    deck = read_deck(folder / "wing_coords.dcm", dialect="usaf")
    assert deck.cases[0].sections == () and "XCORD" in deck.cases[0].namelists["WGSCHR"]
    ours, ref = format_report(deck, run_deck(deck)), (folder / "wing_coords.out").read_text()
    mine = [p for p in result_pages(ours.split("\n")) if "SECTION" in p[1]]
    theirs = [p for p in result_pages(ref.split("\n")) if "SECTION" in p[1]]
    assert [p[1].strip() for p in mine] == ["USER DEFINED WING SECTION", "WING SECTION DEFINITION"]
    assert [len(p) for p in mine] == [len(p) for p in theirs]
    for page, ref_page in zip(mine, theirs):
        for n, (a, b) in enumerate(zip(page, ref_page), 1):
            if a != b:
                assert_lines_up(a, b, f"{page[1].strip()} line {n}")
    columns = static_column_parity(ours, ref)
    assert all(m == t for c, (m, t) in columns.items() if c not in LATERAL), columns


def test_section_reynolds_without_rnnub_is_the_section_modules_default():
    # fixtures/dcm/wing_altitudes: FLTCON gives altitudes, no RNNUB; the
    # Fortran's section page (slopes 0.09548, 0.10060) and the four wing
    # pages match; CMA is near zero here (|CMA| ~ 6e-5, the moment
    # reference close to the a.c.), so the 0.5 % rule is not asked of it
    from pathlib import Path

    folder = Path(__file__).resolve().parents[2] / "fixtures" / "dcm" / "wing_altitudes"
    deck = read_deck(folder / "wing_altitudes.dcm", dialect="usaf")
    assert deck.cases[0].get("FLTCON", "RNNUB") is None
    ours, ref = format_report(deck, run_deck(deck)), (folder / "wing_altitudes.out").read_text()
    report = compare(read_report(ref), read_report(ours))
    assert report.by_kind(1)["section"].matched == report.by_kind(1)["section"].total == 14
    columns = static_column_parity(ours, ref)
    assert columns["CL"] == (52, 52)
    assert all(m == t for c, (m, t) in columns.items() if c not in LATERAL + ("CMA",)), columns


def test_wing_above_the_sections_crest_critical_mach_number():
    # fixtures/dcm/wing_crest: M 0.64 > Mcc 0.632 but < STMACH 0.7; the
    # Fortran prints the crest-critical block and computes the wing with its
    # slope (0.08475) and x_ac = 0.25: every column
    from pathlib import Path

    folder = Path(__file__).resolve().parents[2] / "fixtures" / "dcm" / "wing_crest"
    deck = read_deck(folder / "wing_crest.dcm", dialect="usaf")
    ours, ref = format_report(deck, run_deck(deck)), (folder / "wing_crest.out").read_text()
    assert "*** CREST CRITICAL MACH NUMBER EXCEEDED ***" in ours
    report = compare(read_report(ref), read_report(ours))
    assert report.by_kind(1)["section"].matched == report.by_kind(1)["section"].total == 14
    columns = static_column_parity(ours, ref)
    assert columns["CM"] == (26, 26)
    assert all(m == t for c, (m, t) in columns.items() if c not in LATERAL), columns


@pytest.mark.parametrize("name", ["htail_001", "htail_002", "htail_003"])
def test_horizontal_tail_alone_matches_the_fortran(name):
    # fixtures/dcm/htail: the Fortran's HORIZONTAL TAIL page (moment about
    # the tail's apex, NA from 10 deg) and its section page, line by line
    from pathlib import Path

    folder = Path(__file__).resolve().parents[2] / "fixtures" / "dcm" / "htail"
    deck = read_deck(folder / f"{name}.dcm", dialect="usaf")
    ours, ref = format_report(deck, run_deck(deck)), (folder / f"{name}.out").read_text()
    mine, theirs = result_pages(ours.split("\n")), result_pages(ref.split("\n"))
    assert [p[2].strip() if "SIDESLIP" in p[1] else p[1].strip() for p in mine] == [
        "HORIZONTAL TAIL SECTION DEFINITION", "HORIZONTAL TAIL CONFIGURATION"]
    assert [len(p) for p in mine] == [len(p) for p in theirs]
    for page, ref_page in zip(mine, theirs):
        for n, (a, b) in enumerate(zip(page, ref_page), 1):
            if a != b:
                assert_lines_up(a, b, f"{name} line {n}")


def test_cranked_wing_alone_report_lines_up_with_the_fortran():
    # fixtures/dcm/wing_cranked: the whole report, line by line (the
    # warning after INPUT DIMENSIONS, the section and wing pages)
    from pathlib import Path

    folder = Path(__file__).resolve().parents[2] / "fixtures" / "dcm" / "wing_cranked"
    deck = read_deck(folder / "wing_cranked.dcm", dialect="usaf")
    ours = format_report(deck, run_deck(deck)).rstrip("\n").split("\n")
    ref = (folder / "wing_cranked.out").read_text().rstrip("\n").split("\n")
    assert "0*** WARNING *** WING NOT STRAIGHT TAPERED. UNIFORM SECTION ASSUMED." in ours
    assert len(ours) == len(ref)
    for n, (a, b) in enumerate(zip(ours, ref), 1):
        if a != b:
            assert_lines_up(a, b, f"wing_cranked line {n}")
