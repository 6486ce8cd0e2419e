"""The results of a run, as the engine produces them and as ``parsers.out``
reads them from a Fortran report: one type, so parity compares like with like.

Shape::

    Results
      cases: [CaseResult]            one per case of the deck, in order
        caseid, index
        pages: [Page]                one per printed page (or page group)
          kind            "static", "flight", "downwash", "dynamic", "highlift",
                          "control", "hinge", "trim", "auxiliary", "section",
                          "conerr", "echo", ... (parsers.out documents them all)
          configuration   e.g. "BODY ALONE", "WING ALONE", "WING-BODY", ...
          condition       {"MACH": Cell, "ALTITUDE": Cell, ...}  flight condition
          reference       {"SREF": Cell, "CBARR": Cell, "BLREF": Cell, "XCG": ..., "ZCG": ...}
          blocks: [Block] tables: column names + rows of Cells (first column is
                          the row key, e.g. ALPHA)
          scalars         {name: Cell} single values printed on the page
          notes           lines printed as they stand (the Fortran's texts)
          marks: [Note]   datcom-py's "not computed / not printed" marks
        errors            declared no-method messages (or the input refusal)
        input_error       why the case was refused for its input, or ""
        internal_error    an InternalError (a bug), or None

Units: each ``CaseResult.units`` names the unit system of its dimensional
cells (flight condition, reference dimensions, body/planform lengths):
``"FT"`` (DATCOM's internal English units: ft, ft/s, lb/ft^2, deg R, 1/ft,
ft^2) for results straight from the engine, which converts the deck's DIM
on input; the DIM the Fortran printed (``"FT"``, ``"IN"``, ``"M"``, ``"CM"``)
for results read from a report by ``parsers.out``. Coefficients and
derivatives carry no unit system. Consumers convert at their own boundary
(``datcom_py.units.factor``), never assume feet.

A ``Cell`` keeps the value, a flag for what DATCOM printed instead of a
number (blank, ``NDM``, ``NA``, ``******``, NaN) and, when read from a
report, the text as printed (parity's tolerance depends on its digits).
"""

from __future__ import annotations

from dataclasses import dataclass, field
from enum import IntEnum
import math


class Flag(IntEnum):
    VALUE = 0
    BLANK = 1
    NDM = 2
    NA = 3
    OVERFLOW = 4
    NAN = 5


_MARKERS = {"NDM": Flag.NDM, "NA": Flag.NA, "": Flag.BLANK}


@dataclass(frozen=True, slots=True)
class Cell:
    value: float | None = None
    flag: Flag = Flag.VALUE
    text: str = ""

    @classmethod
    def number(cls, value: float, text: str = "") -> "Cell":
        if value is None:
            return cls(None, Flag.BLANK, text)
        if isinstance(value, float) and math.isnan(value):
            return cls(None, Flag.NAN, text)
        return cls(float(value), Flag.VALUE, text)

    @classmethod
    def marker(cls, flag: Flag, text: str = "") -> "Cell":
        return cls(None, flag, text)

    @classmethod
    def parse(cls, token: str) -> "Cell":
        """A printed token as DATCOM writes it: a number or a marker."""
        t = token.strip()
        if t in _MARKERS:
            return cls(None, _MARKERS[t], t)
        if t and set(t) == {"*"}:
            return cls(None, Flag.OVERFLOW, t)
        if t.upper() in ("NAN", "-NAN", "+NAN"):
            return cls(None, Flag.NAN, t)
        return cls(float(_fortran_float(t)), Flag.VALUE, t)

    @property
    def is_value(self) -> bool:
        return self.flag is Flag.VALUE


def _fortran_float(text: str) -> float:
    """Fortran prints exponents like ``1.0-100`` or ``1.0D+03`` at times."""
    t = text.replace("D", "E").replace("d", "e")
    try:
        return float(t)
    except ValueError:
        for i in range(len(t) - 1, 0, -1):
            if t[i] in "+-" and t[i - 1] not in "eE":
                return float(t[:i] + "E" + t[i:])
        raise


@dataclass
class Block:
    """A table: ``columns`` names each position of every row."""

    name: str
    columns: tuple[str, ...]
    rows: list[tuple[Cell, ...]] = field(default_factory=list)

    def column(self, name: str) -> list[Cell]:
        i = self.columns.index(name)
        return [row[i] if i < len(row) else Cell.marker(Flag.BLANK) for row in self.rows]


@dataclass(frozen=True)
class Note:
    """A mark of datcom-py's own on a page: ``what`` was not computed or not
    printed (``verb``), ``why``, and the handbook ``section`` whose method
    is missing, where one is known. The report writer prints it
    (``report.notes``) after the page's footnotes; ``Page.notes`` holds
    the lines printed as they stand (the Fortran's own texts)."""

    what: str
    why: str = ""
    section: str = ""
    verb: str = "NOT COMPUTED"


@dataclass(frozen=True)
class InternalError:
    """An exception inside a case that is not a declared ``NoMethod`` nor
    an input refusal: a bug. Its type, message and traceback text."""

    type: str
    message: str
    traceback: str = ""


@dataclass
class Page:
    kind: str
    configuration: str = ""
    caseid: str = ""
    title: str = ""
    condition: dict[str, Cell] = field(default_factory=dict)
    reference: dict[str, Cell] = field(default_factory=dict)
    blocks: list[Block] = field(default_factory=list)
    scalars: dict[str, Cell] = field(default_factory=dict)
    notes: list[str] = field(default_factory=list)
    marks: list[Note] = field(default_factory=list)

    def block(self, name: str) -> Block:
        for b in self.blocks:
            if b.name == name:
                return b
        raise KeyError(name)


@dataclass
class CaseResult:
    index: int
    caseid: str = ""
    pages: list[Page] = field(default_factory=list)
    errors: list[str] = field(default_factory=list)
    # why the case was refused for its input (DATCOM's input check, or the
    # engine's CaseInputError); a bug in the case instead: internal_error
    input_error: str = ""
    internal_error: InternalError | None = None
    units: str = "FT"  # unit system of the dimensional cells (see the module docstring)


@dataclass
class Results:
    cases: list[CaseResult] = field(default_factory=list)
    source: str = ""
    warnings: list[str] = field(default_factory=list)

    # --- exports: thin methods over datcom_py.export ----------------------------------
    # The code lives in datcom_py.export, a level above this module (it imports results).
    # results stays at the model level (it imports only model, errors and units), so it
    # does not import export at load time: each method loads it by name when called. That
    # also keeps pandas and xarray (optional extras, heavy) out of start-up.

    def to_json(self, indent: int | None = 1) -> str:
        """Every page as JSON, numbers or null with the flag beside each value
        (schema version and layout: ``datcom_py.export``)."""
        return _export().to_json(self, indent=indent)

    @classmethod
    def from_json(cls, text: str) -> "Results":
        """The results a ``to_json`` text holds, cell for cell."""
        return _export().from_json(text)

    def to_dataframe(self, wide: bool = False, kinds: tuple[str, ...] | None = None):
        """A ``pandas.DataFrame``: long (one row per cell, keyed by case, page,
        Mach, altitude and alpha or deflection) or wide (one row per table row,
        one column per coefficient). Needs the ``[pandas]`` extra."""
        export = _export()
        return export.to_dataframe(self, kinds or export.RESULT_KINDS, wide=wide)

    def to_xarray(self, kind: str = "static"):
        """One page kind as an ``xarray.Dataset`` over case, (configuration),
        Mach, (altitude) and alpha or deflection. Needs the ``[xarray]`` extra."""
        return _export().to_xarray(self, kind)


def _export():
    import importlib  # here, so that this block is the file's only change for the exports

    return importlib.import_module("datcom_py.export")
