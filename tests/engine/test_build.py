"""The component build-up (``engine.build``): which configurations the
Fortran prints for a case and in which order (its routines CHECK and
OUTPUT), and the partial BUILD case: every component page the engine can
compute, checked against the Fortran's ``datcom.out``, a marked error page
for each other one."""

from __future__ import annotations

from dataclasses import replace

import pytest

from comparisons.parity import compare
from datcom_py.engine import build, configurations, run_case, run_deck
from datcom_py.errors import UnsupportedConfiguration
from datcom_py.model import Case
from datcom_py.report import format_report
from datcom_py.report.page import configuration_line
from datcom_py.results import CaseResult, Page, Results
from parsers.dcm import read_deck
from parsers.out import read_report
from tests.support import ORACLE, ORACLE_GEN, oracle_cases, require_shared, usaf_example


def _case(namelists, build_card=False):
    return Case(index=1, namelists={n: {} for n in set(namelists) | {"FLTCON"}}, build=build_card)


@pytest.mark.parametrize("namelists, build_card, expected", [
    # CHECK: without BUILD a body with components prints the combination only
    ({"BODY"}, False, ["BODY ALONE"]),
    ({"BODY", "WGPLNF"}, False, ["WING-BODY"]),
    ({"BODY", "HTPLNF"}, False, ["BODY-HORIZONTAL TAIL"]),
    ({"BODY", "WGPLNF", "HTPLNF", "VTPLNF"}, False, ["WING-BODY-VERTICAL TAIL-HORIZONTAL TAIL"]),
    # no body: each surface prints its own page, BUILD or not
    ({"WGPLNF", "HTPLNF"}, False, ["WING ALONE", "HORIZONTAL TAIL"]),
    # BUILD: OUTPUT's order, body first, the complete configuration last
    ({"BODY", "WGPLNF", "HTPLNF", "VTPLNF"}, True,
     ["BODY ALONE", "WING ALONE", "HORIZONTAL TAIL", "VERTICAL TAIL", "WING-BODY", "BODY-HORIZONTAL TAIL",
      "BODY-VERTICAL TAIL", "WING-BODY-HORIZONTAL TAIL", "WING-BODY-VERTICAL TAIL",
      "WING-BODY-VERTICAL TAIL-HORIZONTAL TAIL"]),
    ({"BODY", "WGPLNF", "HTPLNF", "VTPLNF", "VFPLNF"}, True,
     ["BODY ALONE", "WING ALONE", "HORIZONTAL TAIL", "VERTICAL TAIL", "VENTRAL FIN", "WING-BODY",
      "BODY-HORIZONTAL TAIL", "BODY-VERTICAL TAIL-VENTRAL FIN", "WING-BODY-HORIZONTAL TAIL",
      "WING-BODY-VERTICAL TAIL-VENTRAL FIN", "WING-BODY-HORIZONTAL TAIL-VERTICAL TAIL-VENTRAL FIN"]),
    ({"BODY", "WGPLNF", "TVTPAN"}, False, ["WING-BODY-TWIN VERTICAL PANEL"]),
])
def test_printed_configurations_follow_check_and_output(namelists, build_card, expected):
    # routine CHECK's print flags and routine OUTPUT's order, names of HEADR
    assert build.printed_configurations(_case(namelists, build_card)) == expected


def _first_point_configurations(result: CaseResult) -> list[str]:
    static = [p for p in result.pages if p.kind == "static"]
    first = (static[0].condition.get("MACH"), static[0].condition.get("ALTITUDE"))
    return [p.configuration for p in static
            if (p.condition.get("MACH"), p.condition.get("ALTITUDE")) == first]


def _corpus_cases():
    for folder in oracle_cases(ORACLE) + oracle_cases(ORACLE_GEN):
        if (folder / "datcom.out").exists():
            yield folder


@pytest.mark.shared
def test_printed_configurations_are_the_static_pages_of_every_oracle_report():
    # the configurations of the Fortran's static pages at the first flight
    # point of each case, in order, for every case of the corpus that has
    # one (the low-aspect-ratio special case, $LARWB, is not a build-up)
    require_shared(ORACLE)
    compared = 0
    for folder in _corpus_cases():
        ref = read_report(folder / "datcom.out")
        deck = read_deck(folder / "input.dcm")
        for result in ref.cases:
            case = next((c for c in deck.cases if c.index == result.index), None)
            if case is None or case.has("LARWB") or not any(p.kind == "static" for p in result.pages):
                continue
            ours = [configuration_line(c).strip() for c in build.printed_configurations(case)]
            assert ours == _first_point_configurations(result), (folder.name, result.index)
            compared += 1
    assert compared >= 150  # 154 cases when written


def _ex3_case_1():
    folder = usaf_example(3)
    deck = read_deck(folder / "input.dcm")
    return folder, deck, deck.cases[0]


@pytest.mark.shared
def test_ex3_build_case_prints_the_component_pages_it_can_and_marks_the_others():
    # BUILD, body + wing + horizontal + vertical tail at M 0.6, 0.8, 1.5:
    # body alone at every point; wing, tail and wing-body at the subsonic M 0.6
    _, _, case = _ex3_case_1()
    result = run_case(case)
    static = [(p.configuration, p.condition["MACH"].value) for p in result.pages if p.kind == "static"]
    assert [c for c, m in static if m == pytest.approx(0.6)][:5] == ["BODY ALONE", "WING ALONE", "HORIZONTAL TAIL",
                                                                     "VERTICAL TAIL", "WING-BODY"]
    assert sorted(m for c, m in static if c == "BODY ALONE") == pytest.approx([0.6, 0.8, 1.5])
    errors = [p for p in result.pages if p.kind == "error"]
    # 10 configurations at 3 points: each either computed or its error page
    assert len(errors) == 30 - len(static) == len(result.errors)
    assert any("WING-BODY-VERTICAL TAIL-HORIZONTAL TAIL MACH 0.600" in e for e in result.errors)
    # in the Fortran's order: the error pages sit where the pages would be
    first = [p.configuration for p in result.pages if p.kind in ("static", "error")][:10]
    assert first == build.printed_configurations(case)


@pytest.mark.shared
def test_ex3_component_pages_match_the_fortran():
    # every value of our body, wing, tail and wing-body pages against the Fortran's
    # pages of the same configuration and Mach number (DESIGN.md §5)
    folder, deck, case = _ex3_case_1()
    results = Results(cases=[run_case(case)])
    ours = read_report(format_report(deck, results))
    ref = read_report(folder / "datcom.out")
    keys = {(p.configuration, p.condition["MACH"].text) for p in ours.cases[0].pages
            if p.kind == "static" and any(b.rows for b in p.blocks)}  # an error page: its heading only
    assert len(keys) >= 8  # body, wing (0.6, 1.5), tail, wing-body (0.6, 0.8, 1.5), ...: what we compute
    ref_pages = [p for p in ref.cases[0].pages
                 if p.kind == "static" and (p.configuration, p.condition["MACH"].text) in keys]
    report = compare(Results(cases=[CaseResult(index=1, pages=ref_pages)]), ours)
    assert report.total > 500
    # BODY-HORIZONTAL TAIL (the wing-body methods with the tail as the
    # surface) is not traced value by value yet: its CLB runs 4 % high
    # and CMA at the highest angles 1-3 % (11 of its 132 values here)
    tail_body = [d for d in report.differences if d.key[2] == "BODY-HORIZONTAL TAIL CONFIGURATION"]
    assert report.matched == report.total - len(tail_body), [d.key for d in report.differences]
    assert len(tail_body) <= 11


@pytest.mark.shared
def test_build_report_names_each_page_not_computed():
    _, deck, case = _ex3_case_1()
    text = format_report(deck, Results(cases=[run_case(case)]))
    text = text.split("THE FOLLOWING IS A LIST OF ALL INPUT CARDS FOR THIS CASE.")[1]  # case 1 only
    assert "0*** DATCOM-PY ERROR *** VERTICAL TAIL CONFIGURATION NOT COMPUTED:" in text
    assert "0*** DATCOM-PY ERROR *** WING-BODY-VERTICAL TAIL-HORIZONTAL TAIL CONFIGURATION NOT COMPUTED:" in text
    assert "THIS CASE WAS NOT COMPUTED" not in text


@pytest.mark.shared
def test_a_registered_builder_takes_its_place_in_the_fortrans_order(monkeypatch):
    # registering a configuration is one dictionary entry
    _, _, case = _ex3_case_1()
    marker = Page(kind="note", configuration="VERTICAL TAIL", notes=["registered"])
    entry = configurations.CONFIGURATIONS["VERTICAL TAIL"]
    monkeypatch.setitem(configurations.CONFIGURATIONS, "VERTICAL TAIL",
                        replace(entry, component_page=lambda b, point: [marker]))
    pages = [p for p in run_case(case).pages if p.kind in ("static", "error", "note")]
    assert [p.configuration for p in pages[:4]] == ["BODY ALONE", "WING ALONE", "HORIZONTAL TAIL",
                                                  "VERTICAL TAIL"]
    assert pages[3] is marker


@pytest.mark.shared
def test_without_build_an_unsupported_configuration_stays_an_error():
    # ex3 case 2 carries the components (SAVE) but not the BUILD card
    _, deck, _ = _ex3_case_1()
    assert not deck.cases[1].build
    with pytest.raises(UnsupportedConfiguration):
        run_case(deck.cases[1])


def test_experimental_data_blocks_the_pages_it_replaces():
    # EXPR01 CLB/CMB are body data: the body page and every page with the
    # body is not computed; the wing alone is not touched
    case = Case(index=1, namelists={"FLTCON": {}, "BODY": {}, "WGPLNF": {}, "EXPR01": {"CLB": (0.1,)}})
    assert build.experiment_blocks(case, "BODY ALONE") == ["EXPR01"]
    assert build.experiment_blocks(case, "WING-BODY") == ["EXPR01"]
    assert build.experiment_blocks(case, "WING ALONE") == []
    wing = Case(index=1, namelists={"FLTCON": {}, "EXPR02": {"CLAWB": (0.06,)}})
    assert build.experiment_blocks(wing, "WING ALONE") == []
    assert build.experiment_blocks(wing, "WING-BODY-HORIZONTAL TAIL") == ["EXPR02"]


@pytest.mark.shared
def test_katiakms_build_deck_runs_with_its_wing_and_tail_pages():
    # BUILD + DAMP + PART, DIM M: section pages, then per point the
    # component pages; the wing's WGSCHR gives CLALPA, CMO, XAC ... beside its coordinates
    folder = require_shared(ORACLE / "katiakms__for005")
    deck = read_deck(folder / "input.dcm")
    results = run_deck(deck)
    configs = [p.configuration for p in results.cases[0].pages if p.kind == "static"]
    assert configs[:5] == ["BODY ALONE", "WING ALONE", "HORIZONTAL TAIL", "VERTICAL TAIL", "WING-BODY"]
    # DAMP: each computed static page is followed by its dynamic page (or a marked note)
    pages = results.cases[0].pages
    after = [pages[i + 1] for i, p in enumerate(pages[:-1]) if p.kind == "static"]
    assert all(p.kind in ("dynamic", "note") for p in after)
    assert any(p.kind == "dynamic" for p in after)


@pytest.mark.shared
@pytest.mark.parametrize("name", ["oracle/katiakms__for005", "oracle-gen/gen_wbhv_004", "oracle-gen/gen_wbhv_005"])
def test_vertical_tail_section_pages_of_build_decks_match_the_fortran(name):
    # the section module on the V card / VTSCHR coordinates, with the
    # vertical tail's own Reynolds chord: every value of the Fortran's
    # VERTICAL TAIL section (and coordinate) pages
    folder = require_shared(ORACLE.parent / name)
    deck = read_deck(folder / "input.dcm")
    ours = read_report(format_report(deck, run_deck(deck)))
    ref = read_report(folder / "datcom.out")
    pages = [p for p in ref.cases[0].pages if p.kind == "section" and p.configuration == "VERTICAL TAIL"]
    assert pages
    report = compare(Results(cases=[CaseResult(index=1, caseid=ref.cases[0].caseid, pages=pages)]),
                     Results(cases=ours.cases[:1]))
    assert report.total > 10 and report.matched == report.total
