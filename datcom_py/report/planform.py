"""PART pages of a lifting surface: the section's coordinate listing and
the auxiliary page's BASIC PLANFORM PROPERTIES.

Layout copied from the Fortran's reports for the gen_wing decks with a
PART card (``fixtures/dcm/part_wing_*``; routine AXPRNT, its row format
1H+, 19X, 1X, then E11.4, F6.3, E11.4, F7.3 and E10.3 fields three blanks
apart; coordinates F8.5 columns ending at fixed positions).
"""

from __future__ import annotations

import math

from datcom_py.report.fmt import Field, fixed, row, sci, sci0
from datcom_py.report.notes import mark_lines
from datcom_py.report.page import AUX_SUBTITLE, AUX_TITLE, flight_lines
from datcom_py.report.section import TITLE, TITLES
from datcom_py.report.static import NA_NOTE, page_heading
from datcom_py.report.units import PrintUnits
from datcom_py.results import Cell, Flag, Page

COORDINATE_HEADER = ("     UPPER ABSCISSA     UPPER ORDINATE     LOWER ABSCISSA     LOWER ORDINATE"
                     "      X-FRACTION CHORD    MEAN LINE    THICKNESS")
COORDINATE_ENDS = (16, 35, 53, 71, 92, 110, 124)
PLANFORM_HEADING = (
    "", "", None, "", "", " " * 55 + "BASIC PLANFORM PROPERTIES", "",
    " " * 36 + "TAPER     ASPECT   QUARTER CHORD             QUARTER CHORD              ZERO LIFT    FRICTION",
    " " * 25 + "AREA       RATIO      RATIO       SWEEP        MAC        X(MAC)       Y(MAC)        DRAG"
    "     COEFFICIENT",
)
# (formatter, width, decimals, kind of value) per planform column
_FIELDS = ((sci0, 11, 4, "area"), (fixed, 6, 3, ""), (sci0, 11, 4, ""), (fixed, 7, 3, ""),
           (sci0, 10, 3, "length"), (sci0, 10, 3, "length"), (sci0, 10, 3, "length"),
           (sci0, 10, 3, ""), (sci0, 10, 3, ""))
SURFACE_LABELS = {"WING": "0      WING", "VERTICAL": "0   VERTICAL TAIL", "VENTRAL": "0    VENTRAL FIN"}


# the titles of a section given by coordinates (FORMATs 1060-1063 of the
# section printout, lkampoli/DATCOM DIGITAL/datcom.f)
USER_TITLES = {"WING": " " * 56 + "USER DEFINED WING SECTION",
               "HORIZONTAL TAIL": " " * 51 + "USER DEFINED HORIZONTAL TAIL SECTION",
               "VERTICAL TAIL": " " * 51 + "USER DEFINED VERTICAL TAIL SECTION ",
               "VENTRAL FIN": " " * 52 + "USER DEFINED VENTRAL FIN SECTION  "}

# AXPRNT's FOR: 1X,field,1X per value (1X apart), the last without its
# trailing 1X; ICAR the marker widths 13, 8, 13, 9, then 12
_ROW_FIELDS = [Field("E0" if f is sci0 else "F", w, d, 1, 1, marker_width=m)
               for (f, w, d, _), m in zip(_FIELDS[:-1], (13, 8, 13, 9, 12, 12, 12, 12))] \
    + [Field("E0", 10, 3, 1, 0, marker_width=12)]
# AXPRNT's row labels (FORMAT 1010-1050): the panel rows of a cranked or
# double-delta surface come first
TOTAL_LABELS = ("   TOTAL THEORITICAL", "       TOTAL EXPOSED")
TWO_PANEL_LABELS = (" THEORITICAL INBOARD", "     EXPOSED INBOARD", "            OUTBOARD") + TOTAL_LABELS


def coordinate_lines(page: Page) -> list[str]:
    name = page.configuration
    if not page.notes:  # coordinates given in the deck
        lines = [TITLE, USER_TITLES.get(name, " " * 56 + f"USER DEFINED {name} SECTION"), COORDINATE_HEADER]
    else:
        label = page.notes[0]
        lines = [TITLE, " " * TITLES.get(name, 56) + f"{name} SECTION DEFINITION",
                 " " * (69 - (len(label) + 1) // 2) + label, COORDINATE_HEADER]
    for cells in page.block("coordinates").rows:
        text = ""
        for cell, end in zip(cells, COORDINATE_ENDS):
            # a missing or non-finite coordinate prints blank, never as a number
            shown = cell.is_value and math.isfinite(cell.value)
            text += (f"{cell.value:.5f}" if shown else "").rjust(end - len(text))
        lines.append(text)
    return lines


def _row(cells, units: PrintUnits, scale: float, *, aspect_in_print_area: bool = False) -> str:
    """One BASIC PLANFORM PROPERTIES row (SWRITE with AXPRNT's FOR and ICAR:
    a marker centred in the field's ICAR width, blank words written).
    ``aspect_in_print_area``: ERRATA (AXPRNT, THEORITICAL INBOARD row): the
    aspect ratio is formed with the area already converted to the printed
    unit and the span not, so it prints divided by that area factor
    (checked with DIM M on ``fixtures/dcm/cranked/part_cranked_wing_body_dim_m``)."""
    area = units.length ** 2 / scale ** 2
    factor = {"area": area, "length": units.length / scale, "": 1.0}
    values = [Cell.number(c.value * factor[kind]) if c.is_value else c for c, (*_, kind) in zip(cells, _FIELDS)]
    if aspect_in_print_area and values[2].is_value:
        values[2] = Cell.number(values[2].value / area)
    return row(list(zip(_ROW_FIELDS, values)), [19] + [1] * (len(_ROW_FIELDS) - 1), lead="+")


def planform_property_lines(page: Page, units: PrintUnits, scale: float = 1.0) -> list[str]:
    """XCG relative to the MAC and the BASIC PLANFORM PROPERTIES rows."""
    xcg = page.scalars["XCG_MAC"]
    heading = list(PLANFORM_HEADING)
    heading[2] = (" " * 41 + "XCG RELATIVE TO THEORETICAL LEADING EDGE MAC="
                  + fixed(xcg.value * units.length / scale, 7, 2))
    rows = page.block("planform").rows
    labels = TWO_PANEL_LABELS if len(rows) == len(TWO_PANEL_LABELS) else TOTAL_LABELS
    lines = heading + [SURFACE_LABELS.get(page.configuration.split(" ")[0], "0      WING")]
    for label, cells in zip(labels, rows):
        lines += [label, _row(cells, units, scale, aspect_in_print_area=label == TWO_PANEL_LABELS[0])]
    if any(cell.flag is Flag.NA for cells in rows for cell in cells):
        lines.append(NA_NOTE)
    return lines


def planform_lines(page: Page, units: PrintUnits, scale: float = 1.0) -> list[str]:
    lines = page_heading(AUX_TITLE, AUX_SUBTITLE, page) + flight_lines(page, units, scale)
    return lines + planform_property_lines(page, units, scale) + ["1"]


CARRYOVER_HEADING = (
    "", "", "",
    " " * 16 + "ALPHA" + " " * 9 + "IV-B(W)" + " " * 10 + "IV-W(H)" + " " * 10 + "IV-B(H)" + " " * 10 + "GAMMA/"
    + " " * 18 + "GAMMA/",
    " " * 78 + "2*PI*ALPHA*V*R" + " " * 9 + "(2*PI*ALPHA*V*R)T",
)
# FORMAT FOR2 of the Fortran's main program: 13X, then 1X,F7.3,1X and
# 1X,E11.4,1X fields 4X apart (12X before the last); a marker centred in
# 9 (alpha) or 13 columns (its JCON widths)
_CARRYOVER_FIELDS = [Field("F", 7, 3, 1, 1, marker_width=9)] + [Field("E0", 11, 4, 1, 1, marker_width=13)] * 4 \
    + [Field("E0", 11, 4, 1, 0, marker_width=13)]
_CARRYOVER_GAPS = [13, 4, 4, 4, 4, 12]
CARRYOVER_SCALARS = (("CLA-B(W)", 10), ("CLA-W(B)", 5), ("K-B(W)", 5), ("K-W(B)", 5), ("XAC/C-B(W)", 5))


def carryover_lines(page: Page) -> list[str]:
    """The wing-body's CLA-B(W) ... XAC/C-B(W) line (FORMAT 1720, 1PE10.3
    values) and the body-vortex table, then the NDM/NA footnotes."""
    text = "0"
    for name, gap in CARRYOVER_SCALARS:
        cell = page.scalars[name]
        text += " " * gap + f"{name}=" + (sci(cell.value, 10, 3) if cell.is_value else "    NA    ")
    lines = [text, *CARRYOVER_HEADING]
    cells = [cell for r in page.block("carryover").rows for cell in r]
    lines += [row(list(zip(_CARRYOVER_FIELDS, r)), _CARRYOVER_GAPS) for r in page.block("carryover").rows]
    from datcom_py.report.static import NDM_NOTE

    lines += [note for flag, note in ((Flag.NDM, NDM_NOTE), (Flag.NA, NA_NOTE)) if any(c.flag is flag for c in cells)]
    return lines


def wing_body_lines(page: Page, units: PrintUnits, scale: float = 1.0) -> list[str]:
    """The wing-body's first auxiliary page (the Fortran prints it at a
    transonic point): BASIC BODY PROPERTIES, then the wing's XCG line and
    BASIC PLANFORM PROPERTIES, the NDM/NA footnotes once at the end; with
    a ``carryover`` block (a PART case) the next page, CLA-B(W) ... and the
    body-vortex table (``carryover_lines``); then the notes of what was not
    computed. Layout of ``shared/oracle-gen/
    gen_wingbody_001/datcom.out`` at M 0.64 and of the Fortran's PART page
    of gen_cranked_001 (``fixtures/dcm/cranked``)."""
    from datcom_py.report.auxiliary import body_property_lines

    from datcom_py.report.static import NDM_NOTE

    properties = body_property_lines(page, units, scale) + planform_property_lines(page, units, scale)
    footnotes = [note for note in (NDM_NOTE, NA_NOTE) if note in properties]  # once, at the page's end
    lines = page_heading(AUX_TITLE, AUX_SUBTITLE, page) + flight_lines(page, units, scale)
    lines += [line for line in properties if line not in footnotes] + footnotes
    if any(block.name == "carryover" for block in page.blocks):  # the PART page that follows
        lines += page_heading(AUX_TITLE, AUX_SUBTITLE, page) + flight_lines(page, units, scale)
        lines += carryover_lines(page)
    return lines + mark_lines(page) + list(page.notes) + ["1"]
