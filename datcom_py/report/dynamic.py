"""The dynamic-derivative page: "DYNAMIC DERIVATIVES" with its alpha table
CLQ CMQ CLAD CMAD (pitching, acceleration) CLP CYP CNP (rolling) CNR CLR
(yawing), printed after the static page of a flight point when the case has
a DAMP card.

Layout of the Fortran's HEADR with SD = 2 and INTERM(3) (lkampoli/DATCOM
DIGITAL/datcom.f: FORMATs 1710, 1720, 1730, 1740/1750; row FORMAT FOR3
1X, F7.2, 1X, 2X, 1PE10.3, 3X, 1PE10.3, 4X, 1PE10.3, then 3X, 1PE10.3 six
times; a missing value prints as an A4 word NDM / NA / blank centred in
the field, ICONT3 9, 9*10), checked against the Fortran's reports in
``fixtures/dcm/damp`` and ``shared/oracle-gen/gen_wbhv_*``.

The page's values are as printed (per radian when DERIV RAD: the engine
converts). ``page.notes`` are printed after the footnotes (the method's
warnings, such as DYNBOD's nose-cylinder warning), except the Fortran's
combination notes of HEADR (FORMATs 1770, 1780, 1790: ``COMBINATION_NOTES``),
which it prints between the table and the footnotes.
"""

from __future__ import annotations

from datcom_py.report.fmt import Field, row
from datcom_py.report.notes import mark_lines
from datcom_py.report.page import STATIC_TITLE, flight_lines
from datcom_py.report.static import NA_NOTE, NDM_NOTE, page_heading
from datcom_py.report.static import table_rows as static_table_rows
from datcom_py.report.units import PrintUnits
from datcom_py.results import Flag, Page

DYNAMIC_COLUMNS = ("ALPHA", "CLQ", "CMQ", "CLAD", "CMAD", "CLP", "CYP", "CNP", "CNR", "CLR")
DYNAMIC_SUBTITLE = " " * 57 + "DYNAMIC DERIVATIVES"  # FORMAT 1710
UNIT_LINE = {  # FORMATs 1740, 1750
    "DEG": " " * 52 + "DYNAMIC DERIVATIVES (PER DEGREE)",
    "RAD": " " * 52 + "DYNAMIC DERIVATIVES (PER RADIAN)",
}
GROUP_LINE = ("0           -------PITCHING-------    -----ACCELERATION------    "
              "--------------ROLLING--------------    --------YAWING--------")  # FORMAT 1720
COLUMN_LINE = ("0   ALPHA       CLQ          CMQ           CLAD         CMAD         CLP"
               "          CYP          CNP          CNR          CLR")  # FORMAT 1730
# HEADR's notes under a wing-body-horizontal-tail page (FORMATs 1770, 1780, 1790)
COMBINATION_NOTES = (
    "*** BECAUSE OF A LIMITATION ON BETA*(ASPECT RATIO) FOR THE WING METHODS, "
    "ANY VALUES APPEARING ABOVE FOR,",
    "     CLQ, CMQ, CLAD AND CMAD ARE ONLY THE HORIZONTAL TAIL INCREMENTS.",
    "*** FOR CONFIGURATIONS WITH A WING TAPER RATIO OTHER THAN ZERO, ANY VALUES "
    "APPEARING ABOVE FOR,",
    "    CLAD AND CMAD ARE ONLY THE HORIZONTAL TAIL INCREMENTS.",
    "0*** CLP CALCULATIONS ARE ONLY THE VERTICAL TAIL INCREMENTS",
)

_E103 = Field("E", 10, 3)
_ROW = ((Field("F", 7, 2, 1, 1), 0), (_E103, 2), (_E103, 3), (_E103, 4),
        *(((_E103, 3),) * 6))


def table_rows(block) -> tuple[list[str], set[Flag]]:
    """The alpha rows and the markers they used (for the footnotes)."""
    return static_table_rows(block, DYNAMIC_COLUMNS, _ROW)


def dynamic_lines(page: Page, units: PrintUnits, deriv: str = "DEG",
                  scale: float = 1.0) -> list[str]:
    """The page as the Fortran prints it (``deriv`` the case's DERIV unit)."""
    lines = page_heading(STATIC_TITLE, DYNAMIC_SUBTITLE, page) + [" "]
    lines += flight_lines(page, units, scale)
    lines += [UNIT_LINE.get(deriv, UNIT_LINE["DEG"]), GROUP_LINE, COLUMN_LINE, "0"]
    rows, seen = table_rows(page.block("dynamic"))
    lines += rows
    lines += [n for n in page.notes if n.rstrip() in COMBINATION_NOTES]
    if Flag.NDM in seen:
        lines.append(NDM_NOTE)
    if Flag.NA in seen:
        lines.append(NA_NOTE)
    lines += mark_lines(page)
    lines += [n for n in page.notes if n.rstrip() not in COMBINATION_NOTES]
    return lines
