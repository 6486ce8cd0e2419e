"""Supersonic wing alone through the whole chain (deck -> engine -> report
-> report reader), against the Fortran's reports of the project's decks.

Sources: ``fixtures/dcm/supersonic/wing_sup_00N.dcm`` and the Fortran's
report of each (``.out``; provenance in ``fixtures/dcm/README.md``): a
subsonic leading edge with a NACA 4-digit card, a supersonic one (attached
and detached shock) with a NACA 6-series card and incidence, a sharp edge
given in $WGSCHR. A horizontal tail alone (``htail_sup_001``) runs the same methods.
Tolerance: the parity rule of DESIGN.md section 5
(``comparisons.parity``).
"""

from __future__ import annotations

import pytest

from comparisons.parity import compare
from datcom_py.engine import run_deck
from datcom_py.report import format_report
from parsers.dcm import read_deck
from parsers.out import read_report
from tests.engine.static_parity import static_column_parity
from tests.support import FIXTURES, usaf_example

DECKS = FIXTURES / "dcm" / "supersonic"


@pytest.mark.parametrize("name, pages", [("wing_sup_001", 3), ("wing_sup_002", 4), ("wing_sup_003", 3),
                                         ("wing_sup_004", 2), ("wing_sup_005", 3), ("wing_sup_001_part", 3),
                                         ("wing_sup_006", 2), ("htail_sup_001", 3)])
def test_supersonic_wing_alone_pages_match_the_fortran(name, pages):
    deck = read_deck(DECKS.joinpath(f"{name}.dcm").read_text(), file=f"{name}.dcm")
    results = run_deck(deck)
    assert not results.cases[0].errors
    ours = format_report(deck, results)
    ref = DECKS.joinpath(f"{name}.out").read_text()
    columns = static_column_parity(ours, ref)
    assert {"CD", "CL", "CM", "CN", "CA", "XCP", "CLA", "CMA", "CYB", "CNB", "CLB"} <= set(columns)
    whole = compare(read_report(ref), read_report(ours))  # the section and PART pages too
    assert whole.matched == whole.total, whole.render()
    bad = {c: mt for c, mt in columns.items() if mt[0] < mt[1]}
    assert not bad, bad
    assert "DATCOM-PY" not in ours
    assert sum(1 for p in results.cases[0].pages if p.kind == "static") == pages
    assert all(not case.errors for case in results.cases)


def test_datcom_example_2_cranked_and_double_delta_wings_at_mach_2_5():
    # lkampoli__ex2 cases 2 (cranked) and 3 (double delta) at M 0.6 and 2.5,
    # 0 and 90000 ft: DATCOM gives CD0, CM, CLA and CMA on the first angle
    # only at M 2.5 (CL, CN, sideslip NDM) and prints "**  CD0=" under it

    folder = usaf_example(2)
    deck = read_deck(folder.joinpath("input.dcm").read_text(), file="input.dcm")
    results = run_deck(deck)
    ours = format_report(deck, results)
    report = compare(read_report(folder / "datcom.out"), read_report(ours), kinds=("static",))
    for index in (2, 3):
        tally = report.case(index)
        assert tally.total > 500 and tally.matched == tally.total, (index, tally)
    assert ours.count("**  CD0= 1.050E-02") == 2 and ours.count("**  CD0= 1.243E-02") == 2
