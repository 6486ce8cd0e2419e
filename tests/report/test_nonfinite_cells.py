"""A value that is not finite is never printed as a number: on the section
pages (the SECTION DEFINITION page and its coordinate listing) it prints as
the page prints a missing value (blank), in the tables as gfortran writes a
NaN (``NaN``, which the Fortran's own reports show on such decks)."""

from __future__ import annotations

import math

from datcom_py.engine.surface_part import COORDINATE_COLUMNS
from datcom_py.report.fmt import Field
from datcom_py.report.planform import coordinate_lines
from datcom_py.report.section import labelled, section_lines
from datcom_py.results import Block, Cell, Page

INF = float("inf")


def test_section_page_prints_a_non_finite_value_blank():
    assert labelled("LEADING EDGE RADIUS", Cell.number(-INF), "FRACTION CHORD").endswith(
        "LEADING EDGE RADIUS =           FRACTION CHORD")
    page = Page(kind="section", configuration="WING",
                blocks=[Block("mach", ("MACH", "SLOPE", "XAC"),
                              [(Cell.number(0.6), Cell.number(-INF), Cell.number(math.nan))])])
    text = "\n".join(section_lines(page))
    assert "inf" not in text.lower() and "nan" not in text.lower()
    assert " MACH= 0.6000 LIFT-CURVE-SLOPE =           /DEG.      XAC =" in text


def test_coordinate_listing_prints_a_non_finite_ordinate_blank():
    row = tuple(Cell.number(v) for v in (0.0, -INF, 0.0, math.nan, 0.0, 0.0, 0.0))
    page = Page(kind="section", configuration="WING", title="coordinates",
                blocks=[Block("coordinates", COORDINATE_COLUMNS, [row])])
    last = coordinate_lines(page)[-1]
    assert "inf" not in last.lower() and "nan" not in last.lower()
    assert last.split() == ["0.00000"] * 5


def test_a_table_cell_prints_nan_as_gfortran_does_and_infinity_as_overflow():
    assert Field("F", 9, 4).render(Cell.number(math.nan)) == ("      NaN", 0)
    assert Field("F", 9, 4).render(Cell.number(-INF)) == ("*********", 0)
