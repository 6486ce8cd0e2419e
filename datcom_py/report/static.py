"""The static-stability page: "CHARACTERISTICS AT ANGLE OF ATTACK AND IN
SIDESLIP" with its alpha table CD CL CM CN CA XCP CLA CMA CYB CNB CLB.

Layout of the Fortran's HEADR + INTERM/SWRITE output (lkampoli/DATCOM
DIGITAL/datcom.f: row FORMAT F5.1, 2*F6.3, F7.4, 3*F6.3, 5*1PE10.3; a
missing value prints as an A4 word NDM / NA / blank in the field's width).
"""

from __future__ import annotations

from datcom_py.report.fmt import Field, row
from datcom_py.report.notes import note_line
from datcom_py.report.page import (STATIC_SUBTITLE, STATIC_TITLE, caseid_line,
                                   configuration_line, flight_lines)
from datcom_py.report.units import PrintUnits
from datcom_py.results import Flag, Page

STATIC_COLUMNS = ("ALPHA", "CD", "CL", "CM", "CN", "CA", "XCP", "CLA", "CMA", "CYB", "CNB", "CLB")

_F63 = Field("F", 6, 3, 1, 1)
_E103 = Field("E", 10, 3)
_ROW = (
    (Field("F", 5, 1, 1, 1), 0), (_F63, 1), (_F63, 1), (Field("F", 7, 4, 1, 1), 1),
    (_F63, 0), (_F63, 1), (_F63, 1), (_E103, 2), (_E103, 3), (_E103, 3), (_E103, 3), (_E103, 3),
)
DERIVATIVE_LINE = {
    "DEG": "0" + " " * 63 + "-------------------DERIVATIVE (PER DEGREE)-------------------",
    "RAD": "0" + " " * 63 + "-------------------DERIVATIVE (PER RADIAN)-------------------",
}
COLUMN_LINE = ("0 ALPHA     CD       CL       CM       CN       CA       XCP        CLA"
               "          CMA          CYB          CNB          CLB")
DOWNWASH_COLUMNS = ("ALPHA", "Q/QINF", "EPSLON", "D(EPSLON)/D(ALPHA)")
DOWNWASH_LINE = "0" + " " * 36 + "ALPHA     Q/QINF    EPSLON  D(EPSLON)/D(ALPHA)"
# the downwash table under a configuration with a horizontal tail (INTERM,
# IFLAG 2: 36X, F5.1, 6X, F5.3, 4X, F7.3, 7X, F6.3; shared/oracle-gen/gen_wbhv_002)
_DOWNWASH_ROW = ((Field("F", 5, 1), 35), (Field("F", 5, 3), 6), (Field("F", 7, 3), 4), (Field("F", 6, 3), 7))
NDM_NOTE = "0*** NDM PRINTED WHEN NO DATCOM METHODS EXIST"
NA_NOTE = "0*** NA PRINTED WHEN METHOD NOT APPLICABLE"


def page_heading(title: str, subtitle: str, page: Page) -> list[str]:
    lines = [title, subtitle, configuration_line(page.configuration)]
    cid = caseid_line(page.caseid)
    if cid is not None:
        lines.append(cid)
    return lines


def table_rows(block, columns=STATIC_COLUMNS, spec=_ROW) -> tuple[list[str], set[Flag]]:
    """The alpha rows of ``block`` in the page's ``columns`` with their
    (field, gap) ``spec``, and the markers they used (for the footnotes)."""
    lines, seen = [], set()
    index = {name: i for i, name in enumerate(block.columns)}
    for cells in block.rows:
        values = [cells[index[name]] if name in index and index[name] < len(cells) else None
                  for name in columns]
        seen.update(c.flag for c in values if c is not None)
        fields = [(f, v) for (f, _), v in zip(spec, values)]
        lines.append(row(fields, [g for _, g in spec]))
    return lines, seen


def footnotes(seen: set[Flag], notes, ndm: str = NDM_NOTE, na: str = NA_NOTE,
              marks=()) -> list[str]:
    """The NDM and NA footnotes (texts ``ndm``, ``na``) for the markers a
    page used, then datcom-py's ``marks`` (``results.Note``), then its notes."""
    lines = [note for flag, note in ((Flag.NDM, ndm), (Flag.NA, na)) if flag in seen]
    return lines + [note_line(mark) for mark in marks] + list(notes)


def static_lines(page: Page, units: PrintUnits, deriv: str = "DEG", scale: float = 1.0) -> list[str]:
    lines = page_heading(STATIC_TITLE, STATIC_SUBTITLE, page) + [" "]
    lines += flight_lines(page, units, scale)
    lines += [DERIVATIVE_LINE.get(deriv, DERIVATIVE_LINE["DEG"]), COLUMN_LINE, "0"]
    rows, seen = table_rows(page.block("static"))
    lines += rows
    for block in page.blocks:
        if block.name == "downwash":
            lines += downwash_lines(block)
            seen.update(c.flag for cells in block.rows for c in cells)
    return lines + footnotes(seen, page.notes, marks=page.marks)


def downwash_lines(block) -> list[str]:
    """The ALPHA, Q/QINF, EPSLON, D(EPSLON)/D(ALPHA) table printed below the
    static table of a configuration with a horizontal tail."""
    index = {name: i for i, name in enumerate(block.columns)}
    lines = [DOWNWASH_LINE, "0"]
    for cells in block.rows:
        values = [cells[index[name]] if name in index else None for name in DOWNWASH_COLUMNS]
        lines.append(row([(f, v) for (f, _), v in zip(_DOWNWASH_ROW, values)], [g for _, g in _DOWNWASH_ROW]))
    return lines
