"""comparisons.parity: the DESIGN.md section 5 rule, and two builds of the
Fortran on the eleven USAF example problems.

The floors for ``shipped.out`` (another build's output, shipped with the
examples in lkampoli/DATCOM) against ``datcom.out`` (the oracle build) are
the figures this parser and rule measure, rounded down to 0.1 %; they may
only go up.
"""

from __future__ import annotations

from pathlib import Path

import pytest

from comparisons.parity import compare, unit_of, values_match
from datcom_py.results import Cell, Flag
from parsers.out import read_report
from tests.parsers.test_out_reader import _id, report_files
from tests.support import require_shared, usaf_example


@pytest.mark.parametrize("text, unit", [
    ("0.023", 1e-3),        # F format: one unit in the last printed decimal
    ("-0.0205", 1e-4),
    ("45.000", 1e-3),
    ("4.66", 1e-2),
    ("6.258E-02", 1e-5),    # E format: one unit in the 4th significant digit
    ("0.7862E-02", 1e-6),   # 7.862E-03
    ("2.1162+003", 1.0),    # E format with the E dropped: 2116.2
    ("1.00000E-30", 1e-7),  # never below 1e-7
    ("0.000E+00", 1e-3),    # zero: the last printed digit of the mantissa
])
def test_unit_of_printed_reference(text: str, unit: float) -> None:
    assert unit_of(text) == pytest.approx(unit, rel=1e-12)


def test_match_rule_relative_and_unit_bounds() -> None:
    ref = Cell.parse("0.023")
    assert values_match(ref, Cell.number(0.024))        # within one unit 0.001
    assert not values_match(ref, Cell.number(0.0241))
    big = Cell.parse("1.000E+02")
    assert values_match(big, Cell.number(100.5))        # 0.5 % of 100
    assert not values_match(big, Cell.number(100.6))


def test_markers_must_be_the_same() -> None:
    for text, flag in (("NDM", Flag.NDM), ("NA", Flag.NA), ("******", Flag.OVERFLOW)):
        ref = Cell.parse(text)
        assert values_match(ref, Cell.marker(flag, text))
        assert not values_match(ref, Cell.number(0.0))
    blank = Cell.marker(Flag.BLANK)
    assert values_match(blank, Cell.marker(Flag.BLANK))
    assert not values_match(blank, Cell.number(1.0))
    assert not values_match(Cell.parse("1.0"), Cell.marker(Flag.NDM))


@pytest.mark.shared
@pytest.mark.parametrize("path", report_files(), ids=_id)
def test_report_against_itself_is_full_parity(path: Path) -> None:
    require_shared()
    results = read_report(path)
    report = compare(results, read_report(path))
    assert report.matched == report.total
    assert report.render().endswith(
        f"parity: {report.total}/{report.total} = 100.0% values within tolerance")


# (example problem, values compared, parity floor in %), measured 2026-12-14
SHIPPED_FLOORS = {
    1: (866, 99.7), 2: (1761, 100.0), 3: (4972, 99.8), 4: (186, 100.0),
    5: (533, 100.0), 6: (337, 100.0), 7: (361, 96.3), 8: (272, 100.0),
    9: (83, 100.0), 10: (80, 98.7), 11: (342, 99.1),
}


@pytest.mark.parametrize("example", sorted(SHIPPED_FLOORS))
def test_usaf_example_shipped_build_parity_floor(example: int) -> None:
    folder = usaf_example(example)
    report = compare(read_report(folder / "datcom.out"), read_report(folder / "shipped.out"))
    total, floor = SHIPPED_FLOORS[example]
    assert report.total == total
    assert 100.0 * report.fraction >= floor


def test_usaf_examples_shipped_build_parity_overall() -> None:
    matched = total = 0
    for example in SHIPPED_FLOORS:
        folder = usaf_example(example)
        report = compare(read_report(folder / "datcom.out"), read_report(folder / "shipped.out"))
        matched, total = matched + report.matched, total + report.total
    assert 100.0 * matched / total >= 99.5


def test_a_changed_value_is_a_mismatch_and_a_dropped_row_is_missing() -> None:
    """USAF example 1, case 1, alpha 4: CM printed 0.0137 (unit 1e-4)."""
    text = (usaf_example(1) / "datcom.out").read_text()
    row = "    4.0    0.022    0.014    0.0137   0.015    0.021    0.898"
    assert row in text
    ref = read_report(text)
    assert compare(ref, read_report(text.replace(row, row.replace("0.0137", "0.0138"), 1))
                   ).fraction == 1.0  # one unit off: within tolerance
    report = compare(ref, read_report(text.replace(row, row.replace("0.0137", "0.0139"), 1)))
    assert report.total - report.matched == 1
    assert report.counts[(1, "static", "CM")].mismatched == 1
    lines = text.splitlines()
    dropped = lines.copy()
    del dropped[next(i for i, ln in enumerate(lines) if ln.startswith(row))]
    report = compare(ref, read_report("\n".join(dropped)))
    assert sum(t.missing for t in report.counts.values()) == 12  # ALPHA .. CLB
    assert report.counts[(1, "static", "CLA")].missing == 1
