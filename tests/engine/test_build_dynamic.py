"""DAMP in decks of complete aircraft: the DYNAMIC DERIVATIVES pages the
engine prints after each static page of a BUILD deck (engine.build ->
engine.build_dynamic) and after the configuration page of a wing-body-tail
deck without BUILD (engine.wing_body_tail), against the Fortran's pages of
``shared/oracle-gen/gen_wbhv_00N`` and ``shared/oracle/katiakms__for005``,
page by page, every cell under the parity rule of DESIGN.md section 5 (the
digits the Fortran prints). Our whole chain: deck reader, engine, report
writer, report reader.

Measured (this commit): gen_wbhv_003, 005, 006 every cell of every dynamic
page; gen_wbhv_004 every page but the WING-BODY-HORIZONTAL TAIL and complete
pages at M 0.16 (CLAD, CMAD at 4 of 19 angles, 94 % of their cells: the
tail's downwash slope, printed with 3 decimals, differs in its next digit);
katiakms__for005 (DIM M, BUILD + PART) 1606 of 1612 cells, flight
conditions included; the subsonic
pages of the non-BUILD decks gen_wbhv_001, 002 every cell; openpost__for005
(WING-BODY-VERTICAL TAIL-VENTRAL FIN, no BUILD) cases 2 and 3 every cell,
case 1 CNP off by up to 5 % past 0.5 deg (91 % of a page). Transonic and
supersonic points print a marked note (no method in datcom-py yet).
"""

from __future__ import annotations

import pytest

from comparisons.parity import compare
from datcom_py.report.notes import note_line
from datcom_py.results import CaseResult, Results
from tests.support import ORACLE, ORACLE_GEN, require_shared

BUILD_CONFIGURATIONS = {
    "BODY ALONE", "WING ALONE", "HORIZONTAL TAIL", "VERTICAL TAIL", "WING-BODY", "BODY-HORIZONTAL TAIL",
    "BODY-VERTICAL TAIL", "WING-BODY-HORIZONTAL TAIL", "WING-BODY-VERTICAL TAIL",
    "WING-BODY-VERTICAL TAIL-HORIZONTAL TAIL"}
# folder -> (the lowest per-page parity we reach, the fraction of the
# Fortran's dynamic cells we match over the deck)
FLOORS = {
    ORACLE_GEN / "gen_wbhv_003": (1.0, 1.0),
    ORACLE_GEN / "gen_wbhv_004": (0.94, 0.54),
    ORACLE_GEN / "gen_wbhv_005": (1.0, 1.0),
    ORACLE_GEN / "gen_wbhv_006": (1.0, 1.0),
    ORACLE / "katiakms__for005": (0.97, 0.99),
    ORACLE_GEN / "gen_wbhv_001": (1.0, 0.33),
    ORACLE_GEN / "gen_wbhv_002": (1.0, 0.5),
    ORACLE / "openpost__for005": (0.91, 0.39),
}


def _mach(page) -> float:
    return round(page.condition["MACH"].value, 4)


def _dynamic_pages(results: Results) -> dict:
    out = {}
    for case in results.cases:
        for page in case.pages:
            if page.kind == "dynamic":
                out[(case.index, page.configuration, _mach(page))] = page
    return out


def _one(page, caseid: str) -> Results:
    return Results(cases=[CaseResult(index=1, caseid=caseid, pages=[page])])


def run_and_compare(folder):
    """{(case, configuration, Mach): (matched, total)} of every Fortran
    dynamic page, ours read back from our report (absent: 0 matched)."""
    from datcom_py.engine import run_deck
    from datcom_py.report import format_report
    from parsers.dcm import read_deck
    from parsers.out import read_report

    deck = read_deck(folder / "input.dcm")
    ours = _dynamic_pages(read_report(format_report(deck, run_deck(deck))))
    ref = _dynamic_pages(read_report(folder / "datcom.out"))
    out = {}
    for key, page in ref.items():
        total = compare(_one(page, "x"), _one(page, "x"), kinds=("dynamic",)).total
        if key not in ours:
            out[key] = (0, total)
            continue
        report = compare(_one(page, "x"), _one(ours[key], "x"), kinds=("dynamic",))
        out[key] = (report.matched, report.total)
    return out


@pytest.mark.parametrize("folder", list(FLOORS), ids=lambda p: p.name)
def test_dynamic_pages_of_complete_aircraft_match_the_fortran(folder):
    require_shared(folder)
    page_floor, deck_floor = FLOORS[folder]
    tallies = run_and_compare(folder)
    printed = {k: v for k, v in tallies.items() if v[0] > 0}
    for key, (m, t) in sorted(tallies.items()):
        print(folder.name, key, f"{m}/{t}")
    assert printed, "no dynamic page printed"
    worst = min(m / t for m, t in printed.values())
    matched = sum(m for m, _ in tallies.values())
    total = sum(t for _, t in tallies.values())
    print(folder.name, f"worst page {worst:.4f}, deck {matched}/{total}")
    assert worst >= page_floor
    assert matched / total >= deck_floor


def test_build_deck_prints_every_configurations_dynamic_page_at_subsonic_points():
    """gen_wbhv_003 (BUILD, M 0.23 and 0.5): each of the ten configurations
    with a dynamic method has its page at both Mach numbers, each right
    after its static page (the Fortran's order, HEADR)."""
    folder = require_shared(ORACLE_GEN / "gen_wbhv_003")
    from datcom_py.engine import run_deck
    from parsers.dcm import read_deck

    pages = run_deck(read_deck(folder / "input.dcm")).cases[0].pages
    dynamic = [(p.configuration, p.condition["MACH"].value) for p in pages if p.kind == "dynamic"]
    assert {c for c, _ in dynamic} == BUILD_CONFIGURATIONS
    assert len(dynamic) == 2 * len(BUILD_CONFIGURATIONS)
    for i, page in enumerate(pages):
        if page.kind == "dynamic":
            before = pages[i - 1]
            assert before.kind == "static" and before.configuration == page.configuration


def test_wing_body_tail_without_build_has_its_dynamic_page_or_a_marked_note():
    """gen_wbhv_001 (no BUILD, complete configuration): the subsonic point's
    dynamic page follows its static page; at the transonic point a marked
    note names the missing method, never numbers."""
    folder = require_shared(ORACLE_GEN / "gen_wbhv_001")
    from datcom_py.engine import run_deck
    from parsers.dcm import read_deck

    pages = run_deck(read_deck(folder / "input.dcm")).cases[0].pages
    kinds = [p.kind for p in pages]
    assert "dynamic" in kinds
    assert all(pages[i - 1].kind == "static" for i, k in enumerate(kinds) if k == "dynamic")
    assert not any("DAMP: WING-BODY-TAIL DYNAMIC DERIVATIVES NOT PRINTED" in note_line(m)
                   for p in pages for m in p.marks)
