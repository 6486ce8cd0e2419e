"""Fortran edit descriptors as Digital DATCOM prints its numbers.

The Fortran writes every table through one routine (SWRITE, lkampoli/DATCOM
DIGITAL/datcom.f) that builds a run-time FORMAT per row: a number goes out
with its ``Fw.d`` / ``1PEw.d`` descriptor, a missing value as an ``A4`` word
(``NDM``, ``NA`` or blanks) centred in the same field width. These helpers
reproduce those output rules (not the code): ``fixed`` for ``Fw.d``,
``sci`` for ``1PEw.d`` and ``sci0`` for ``Ew.d`` (``datcom_py.fortran_format``,
which the input check uses too), ``marker`` for the ``A4`` substitution,
and ``Field`` to describe one column of a row.
"""

from __future__ import annotations

from dataclasses import dataclass

from datcom_py.fortran_format import fixed, sci, sci0
from datcom_py.results import Cell, Flag

_WORDS = {Flag.NDM: "NDM ", Flag.NA: "NA  ", Flag.BLANK: "    "}


def marker(flag: Flag, width: int) -> tuple[str, int]:
    """The ``A4`` word SWRITE prints instead of a number, centred in ``width``
    (its FORSUB table: 2X/A4/1X for 7 columns up to 5X/A4/4X for 13, i.e.
    ``(width-3)//2`` blanks first). Returns the text up to the end of the
    word and the count of trailing ``X`` blanks (dropped at end of record)."""
    word = _WORDS.get(flag)
    if word is None:  # overflow / NaN keep the numeric field's own look
        return (("*" * width) if flag is Flag.OVERFLOW else "NaN".rjust(width)), 0
    lead = (width - 3) // 2
    return " " * lead + word, width - 4 - lead


_NUMBER = {"F": fixed, "E": sci, "E0": sci0}


@dataclass(frozen=True)
class Field:
    """One column of a printed row: ``pad_left`` blanks, the number in
    ``kind`` (``"F"``, ``"E"`` = 1PE, ``"E0"`` = plain E) ``width.decimals``,
    ``pad_right`` blanks. A marker replaces the whole padded field, whose
    width is ``span`` unless ``marker_width`` says otherwise (the Fortran's
    ICONT table, which is not always the field's own width)."""

    kind: str
    width: int
    decimals: int
    pad_left: int = 0
    pad_right: int = 0
    marker_width: int | None = None

    @property
    def span(self) -> int:
        return self.pad_left + self.width + self.pad_right

    def render(self, cell: Cell | float | None) -> tuple[str, int]:
        if not isinstance(cell, Cell):
            cell = Cell.number(cell) if cell is not None else Cell.marker(Flag.BLANK)
        if cell.flag is Flag.OVERFLOW:  # the number's own field, starred
            return " " * self.pad_left + "*" * self.width, self.pad_right
        if cell.flag is Flag.NAN:  # gfortran writes NaN right-justified
            return " " * self.pad_left + "NaN".rjust(self.width), self.pad_right
        if cell.flag is not Flag.VALUE:
            return marker(cell.flag, self.marker_width or self.span)
        text = _NUMBER[self.kind](cell.value, self.width, self.decimals)
        return " " * self.pad_left + text, self.pad_right


def row(fields: list[tuple[Field, Cell | float | None]], gaps: list[int], lead: str = " ") -> str:
    """A row: carriage-control ``lead`` then each field, ``gaps[i]`` blanks
    before field ``i`` (the fixed ``nX`` between fields of the FORMAT).
    Blanks from ``X`` editing at the end of the record are not written (as
    gfortran does); blanks inside an ``A4`` word are."""
    parts = [lead]
    trail = 0
    for (field, cell), gap in zip(fields, gaps):
        text, pad = field.render(cell)
        parts.append(" " * (trail + gap) + text)
        trail = pad
    return "".join(parts)
