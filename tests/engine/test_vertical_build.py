"""The VERTICAL TAIL page DATCOM prints inside BUILD decks of complete
aircraft (``shared/oracle*``: every subsonic one), computed by
``engine.vertical.vertical_tail_configuration_page`` from the case's
VTPLNF/VTSCHR (or NACA-V card), FLTCON, OPTINS, SYNTHS and the wing, body
and horizontal tail the Fortran's SUBLAT sees (sidewash, end plates, arm),
written by our report writer and read back: every value within the parity
rule (DESIGN.md section 5) of the Fortran's printed page."""

from __future__ import annotations

import pytest

from comparisons.parity import compare
from datcom_py.engine.vertical import vertical_setup, vertical_tail_configuration_page
from datcom_py.flight import flight_conditions
from datcom_py.report import format_report
from datcom_py.results import CaseResult, Results
from parsers.dcm import read_deck
from parsers.out import read_report
from tests.support import ORACLE, ORACLE_GEN, require_shared

TITLE = "VERTICAL TAIL CONFIGURATION"
# deck -> subsonic VERTICAL TAIL pages it prints (the others are transonic
# or supersonic: ex3 and sprob at M 0.8 and 1.5, gen_wbhv_004 at M 0.68)
DECKS = {("oracle", "lkampoli__ex3"): 1, ("oracle", "arktools__sprob"): 1, ("oracle", "katiakms__for005"): 1,
         ("gen", "gen_wbhv_003"): 2, ("gen", "gen_wbhv_004"): 1, ("gen", "gen_wbhv_005"): 1,
         ("gen", "gen_wbhv_006"): 3}


def _vt_pages(results: Results) -> Results:
    return Results(source=results.source, cases=[
        CaseResult(index=c.index, caseid=c.caseid,
                   pages=[p for p in c.pages if p.kind == "static" and p.configuration == TITLE])
        for c in results.cases])


def _ours(folder):
    """Our VERTICAL TAIL pages of the subsonic points where the Fortran
    prints one, through the report writer and back."""
    deck = read_deck(folder / "input.dcm")
    ref = _vt_pages(read_report(folder / "datcom.out"))
    cases, count = [], 0
    for ref_case in ref.cases:
        case = next(c for c in deck.cases if c.index == ref_case.index)
        pages = []
        if ref_case.pages:
            flight = flight_conditions(case)
            section = vertical_setup(case, flight)[2]
            for point in flight.points:
                if flight.regime(point.mach) == "subsonic":
                    pages.append(vertical_tail_configuration_page(case, flight, point, section))
        count += len(pages)
        cases.append(CaseResult(index=case.index, caseid=case.caseid, pages=pages))
    ours = _vt_pages(read_report(format_report(deck, Results(source=str(folder), cases=cases))))
    machs = {(c.index, round(p.condition["MACH"].value, 3)) for c in ours.cases for p in c.pages}
    ref = Results(source=ref.source, cases=[
        CaseResult(index=c.index, caseid=c.caseid,
                   pages=[p for p in c.pages if (c.index, round(p.condition["MACH"].value, 3)) in machs])
        for c in ref.cases])
    return ref, ours, count


@pytest.mark.parametrize("where, name", sorted(DECKS))
def test_vertical_tail_page_of_a_build_deck_matches_the_fortran(where, name):
    folder = require_shared((ORACLE if where == "oracle" else ORACLE_GEN) / name)
    ref, ours, count = _ours(folder)
    assert count == DECKS[(where, name)]
    report = compare(ref, ours)
    bad = {k: (t.matched, t.total) for k, t in report.counts.items() if t.matched < t.total}
    assert report.total > 0 and report.matched == report.total, bad
