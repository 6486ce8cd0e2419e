"""Golden layout: the writer, fed the Fortran's own printed values, gives
the Fortran's report line for line and column for column (DUMP listings
aside). Source: ``shared/oracle*/<case>/datcom.out``."""

from __future__ import annotations

import pytest

from datcom_py.report import format_report
from tests.report.oracle_pages import oracle_deck_and_results, without_dump
from tests.support import ORACLE_GEN, require_shared, usaf_example

BODY_CASES = [usaf_example(1)] + [ORACLE_GEN / f"gen_body_00{n}" for n in (1, 2, 3, 4, 5, 7)]


def _first_difference(ours: list[str], ref: list[str]) -> str:
    for n, (a, b) in enumerate(zip(ours, ref), 1):
        if a != b:
            return f"line {n}:\n ours: {a!r}\n ref:  {b!r}"
    return f"length differs: ours {len(ours)} lines, ref {len(ref)}"


@pytest.mark.parametrize("folder", BODY_CASES, ids=lambda p: p.name)
def test_report_layout_matches_the_fortran_line_for_line(folder):
    require_shared(folder)
    deck, results = oracle_deck_and_results(folder)
    ours = format_report(deck, results).rstrip("\n").split("\n")
    ref = without_dump(folder.joinpath("datcom.out").read_text().rstrip("\n"))
    assert ours == ref, _first_difference(ours, ref)


def test_datcom_example_1_case_3_prints_ndm_blanks_and_the_auxiliary_page():
    folder = usaf_example(1)
    deck, results = oracle_deck_and_results(folder)
    pages = results.cases[2].pages
    assert [p.kind for p in pages] == ["static", "auxiliary", "static", "static"]
    text = format_report(deck, results)
    assert "   -4.0    NDM" + " " * 103 + "0.000E+00\n" in text
    assert "             0.1837E+02     4.14   -0.20       1.0320           NDM" in text
