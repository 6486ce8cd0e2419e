"""The symmetric-flap page: "CHARACTERISTICS OF HIGH LIFT AND CONTROL
DEVICES", <WING|TAIL> <type> FLAP CONFIGURATION, with the increments per
deflection and the D(CDI) table (alpha x deflection).

Layout of the Fortran's high-lift print routine (lkampoli/DATCOM
DIGITAL/datcom.f, FORMATs 1340-1510 and its SWRITE row format FOR:
F5.1, F6.3, F7.4, F6.3, F7.5, 3*1PE10.3, markers centred in 7 or 10
columns), checked line by line against shared/oracle-gen gen_flap_003
and gen_flap_006.
"""

from __future__ import annotations

from datcom_py.report.fmt import Field, fixed, row, sci
from datcom_py.report.page import caseid_line, flight_lines
from datcom_py.report.static import footnotes
from datcom_py.report.units import PrintUnits
from datcom_py.results import Flag, Page

TITLE = "1" + " " * 28 + "AUTOMATED STABILITY AND CONTROL METHODS PER APRIL 1976 VERSION OF DATCOM"
SUBTITLE = " " * 41 + "CHARACTERISTICS OF HIGH LIFT AND CONTROL DEVICES"
# FORMATs 1350-1410: column of the A4 surface word, by flap type text
CONFIG_COLUMN = {"PLAIN TRAILING-EDGE": 44, "SINGLE-SLOTTED": 46, "FOWLER": 50, "DOUBLE-SLOTTED": 46,
                 "SPLIT": 51, "LEADING-EDGE": 47, "LEADING-EDGE SLAT": 47}
HEADINGS = (
    "0" + " " * 12 + "---------INCREMENTS DUE TO DEFLECTION---------" + " " * 14
    + "---DERIVATIVES (PER DEGREE)---",
    "0     DELTA     D(CL)     D(CM)    D(CL MAX)    D(CD MIN)                (CLA)D     (CH)A       (CH)D",
    "", "")
HINGE_NOTE = ("0  *** NOTE * HINGE MOMENT DERIVATIVES ARE BASED ON TWICE THE AREA-MOMENT OF THE CONTROL "
              "ABOUT ITS HINGE LINE")
CDI_TITLE = ("0" + " " * 12 + "--------- INDUCED DRAG COEFFICIENT INCREMENT , D(CDI) , DUE TO DEFLECTION "
             "---------")
NDM_NOTE = "0***NDM PRINTED WHEN NO DATCOM METHODS EXIST"
NA_NOTE = "0***NA PRINTED WHEN METHOD NOT APPLICABLE"

_E = Field("E", 10, 3)
# (field, blanks before it): FOR = (0P 5X, 1X F5.1 1X, 2X, 1X F6.3, 4X, F7.4, 3X, 1X F6.3, 6X, F7.5, 15X,
# 1P E10.3, 2X, E10.3, 2X, E10.3); the first blank is the carriage control
_ROW = ((Field("F", 5, 1, 1, 1), 4), (Field("F", 6, 3, 1, 0), 2), (Field("F", 7, 4), 4),
        (Field("F", 6, 3, 1, 0), 3), (Field("F", 7, 5), 6), (_E, 15), (_E, 2), (_E, 2))


def configuration_line(configuration: str) -> str:
    """FORMATs 1350-1410: ``nX, A4 (WING|TAIL), ' <type> FLAP CONFIGURATION'``."""
    surface, _, kind = configuration.partition(" ")
    kind = kind.removesuffix(" FLAP")
    return " " * CONFIG_COLUMN.get(kind, 44) + f"{surface:<4} {kind} FLAP CONFIGURATION"


def _increment_rows(block) -> tuple[list[str], set[Flag]]:
    lines, seen = [], set()
    for cells in block.rows:
        seen.update(c.flag for c in cells)
        lines.append(row([(f, c) for (f, _), c in zip(_ROW, cells)], [g for _, g in _ROW]))
    return lines, seen


def _cdi_lines(block) -> list[str]:
    """FORMATs 1490 (deflections), 1500 (ALPHA), 1510 (F5.1, 7X, E9.2 with 1X between)."""
    deltas = [float(c) for c in block.columns[1:]]
    head = "0" + " " * 7 + "DELTA = " + (" " * 5).join(fixed(d, 5, 1) for d in deltas)
    lines = [CDI_TITLE, head, "   ALPHA", "0"]
    for cells in block.rows:
        alpha, values = cells[0], cells[1:]
        text = "   " + fixed(alpha.value, 5, 1) + " " * 7
        text += " ".join(sci(c.value, 9, 2) if c.is_value else " " * 9 for c in values)
        lines.append(text.rstrip())
    return lines


def flap_lines(page: Page, units: PrintUnits, scale: float = 1.0) -> list[str]:
    """The page's lines, the deck's DIM units on the flight-condition line."""
    lines = [TITLE, SUBTITLE, configuration_line(page.configuration)]
    cid = caseid_line(page.caseid)
    if cid is not None:
        lines.append(cid)
    lines += flight_lines(page, units, scale)
    lines += list(HEADINGS)
    rows, seen = _increment_rows(page.block("increments"))
    lines += rows
    cdi = next((b for b in page.blocks if b.name == "cdi"), None)
    if cdi is not None:
        lines += [HINGE_NOTE, ""] + _cdi_lines(cdi)
    return lines + footnotes(seen, page.notes, NDM_NOTE, NA_NOTE, marks=page.marks)  # the flap page's own texts
