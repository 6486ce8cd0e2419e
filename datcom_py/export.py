"""Results as data: JSON, long and wide CSV, pandas DataFrames, xarray.

One source of truth for every export of a ``Results``, whether it came
straight from the engine (full floats, no printed text) or from a Fortran
report read by ``parsers.out`` (the printed value and its text). The
``Results.to_json / from_json / to_dataframe / to_xarray`` methods and
``comparisons.export`` call these functions. pandas and xarray are optional
(extras ``[pandas]`` and ``[xarray]``) and imported only inside the
functions that need them, so importing this module stays light.

Precision
---------
``precision(results)`` is ``"printed"`` when the values are the digits a
report printed (read from text: every value cell keeps its text) and
``"unrounded"`` when they are the engine's full floats. Every export says
which: the JSON's top-level ``precision``, and a ``precision`` column in
every CSV and DataFrame row. Numbers are written with Python's shortest
round-trip ``repr``, so nothing is rounded on the way out.

Row key
-------
A table whose first column is headed ALPHA, DELTA, BETA, MACH or ALT... is
keyed by it: ``row_key`` names that column and ``row`` is its value (alpha
or deflection in degrees), the same from either source. Other tables have
``row_key = "ROW"`` and ``row`` = the row number (1, 2, ...); a page scalar
has ``row_key = ""`` and ``row`` None.

Long format (``records``, ``to_csv``, ``to_dataframe(wide=False)``)
--------------------------------------------------------------------
One record per cell of the result pages, keys ``COLUMNS``::

    case, caseid, configuration, page, mach, altitude, block, row_key, row,
    coefficient, value, flag, text, precision

``configuration`` is the configuration's name as the engine gives it
(``configuration_key``: a report's ``WING-BODY CONFIGURATION`` is
``WING-BODY``; the JSON keeps the printed line); ``value`` is a float or
None (empty in CSV); ``flag`` one of VALUE, BLANK,
NDM, NA, OVERFLOW, NAN (what DATCOM printed instead of a number); ``text``
the printed token (empty for engine results). The flight condition and
reference dimensions come once per case, Mach and altitude as
``page="flight"`` (their ``value`` as held; the ``mach`` and ``altitude``
keys of every record are the REAL*4 values the engine holds written as the
shortest decimal that reads back to them, 0.6 and not 0.6000000238418579, so
they agree with a report's ``0.600``).

Wide format (``wide_tables``, ``to_wide_csv``, ``to_dataframe(wide=True)``)
---------------------------------------------------------------------------
One row per table row (alpha or deflection), one column per coefficient.
For a spreadsheet, ``to_wide_csv`` gives one CSV per page kind and table
layout (``"static"``, ``"dynamic"``, ``"highlift-1"``, ``"highlift-2"``,
... numbered in order of first appearance when a kind prints tables of
several layouts), each with the identifying columns ``case, caseid,
configuration, mach, altitude, block, precision``, then the row key (e.g.
``ALPHA``) and the coefficients. A cell is its number or, where DATCOM
printed no number, the flag name (``NDM``, ``NA``, ``OVERFLOW``, ``NAN``;
empty for a blank): ``pandas.read_csv(f, na_values=["NDM", "OVERFLOW"])``
reads it as numbers. The wide DataFrame is one frame for all tables,
identified by ``page`` and ``block``, with NaN where a table has no such
column or printed no number (the flags are in the long format).

JSON (``to_json``, ``from_json``), schema version ``SCHEMA_VERSION``
--------------------------------------------------------------------
::

    {"schema": "datcom-py.results", "schema_version": 2,
     "precision": "printed" | "unrounded",
     "source": str, "warnings": [str],
     "cases": [{"index": int, "caseid": str, "errors": [str],
                "units": "FT" | "IN" | "M" | "CM",  (unit system of the dimensional cells)
                "input_error": str, "internal_error": null | {"type": str,
                "message": str, "traceback": str},          (these three optional)
                "pages": [{"kind": str, "configuration": str, "caseid": str,
                           "title": str, "notes": [str],
                           "marks": [{"what": str, "why": str, "section": str,
                                      "verb": str}],          (optional)
                           "condition": {name: CELL}, "reference": {name: CELL},
                           "scalars": {name: CELL},
                           "blocks": [{"name": str, "columns": [str],
                                       "rows":  [[number | null]],
                                       "flags": [[FLAG]],
                                       "texts": [[str]]      (optional)}]}]}]}
    CELL = {"value": number | null, "flag": FLAG, "text": str}
    FLAG = "VALUE" | "BLANK" | "NDM" | "NA" | "OVERFLOW" | "NAN"

Numeric rows hold only numbers or ``null``; ``flags`` has the shape of
``rows`` and says, beside each value, what was printed (``null`` with
``"NDM"``...). ``texts`` (same shape) is present when the results were read
from a report. A non-finite number is not JSON: it is written ``null`` with
flag ``OVERFLOW`` (infinite) or ``NAN``. ``from_json(to_json(r))`` gives
back the same cells exactly. Version 1 (before this module) printed flag
names inside the rows; it is not read.
"""

from __future__ import annotations

import csv
import dataclasses
import io
import json
import math
import re
import struct
from dataclasses import dataclass, field
from typing import Iterator

from datcom_py.results import Block, CaseResult, Cell, Flag, InternalError, Note, Page, Results

SCHEMA = "datcom-py.results"
SCHEMA_VERSION = 2
COLUMNS = ("case", "caseid", "configuration", "page", "mach", "altitude", "block", "row_key",
           "row", "coefficient", "value", "flag", "text", "precision")
WIDE_IDS = ("case", "caseid", "configuration", "mach", "altitude", "block", "precision")
ROW_KEY = re.compile(r"ALPHA|DELTA|BETA|MACH|ALT")  # tables keyed by their first column
RESULT_KINDS = ("static", "downwash", "dynamic", "auxiliary", "highlift", "trim",
                "control", "section")
DIMENSION_NAMES = {"ALPHA": "alpha", "DELTA": "deflection", "BETA": "beta"}
_PRINTED_NAME = re.compile(r"^DATCOM\s+|\s+CONFIGURATION$")


def precision(results: Results) -> str:
    """``"printed"`` when the value cells carry printed text (read from a
    report), ``"unrounded"`` when they are the engine's floats."""
    for case in results.cases:
        for page in case.pages:
            for block in page.blocks:
                for row in block.rows:
                    for cell in row:
                        if cell.is_value:
                            return "printed" if cell.text else "unrounded"
    return "unrounded"


def _value(cell: Cell | None) -> float | None:
    if cell is None or not cell.is_value or not math.isfinite(cell.value):
        return None
    return cell.value


def _flag(cell: Cell) -> str:
    if cell.is_value and not math.isfinite(cell.value):
        return Flag.NAN.name if math.isnan(cell.value) else Flag.OVERFLOW.name
    return cell.flag.name


def _is_grid(columns: tuple[str, ...]) -> bool:
    """Coefficient headings that are numbers: the deflections of a
    ``DELTA = 0.0 0.1 ...`` heading over alpha rows (D(CDI) of the flaps)."""
    try:
        return bool(columns) and all(math.isfinite(float(c)) for c in columns)
    except ValueError:
        return False


def _row_key(block: Block) -> str:
    if not block.columns or not ROW_KEY.search(block.columns[0]):
        return "ROW"
    if _is_grid(block.columns[1:]) and ROW_KEY.fullmatch(block.name):
        return block.name  # a report names the rows on their own line ("ALPHA")
    return block.columns[0]


def _real4_key(value: float | None) -> float | None:
    """A flight-condition key the engine holds in REAL*4, as the Fortran does
    (Mach 0.6 is 0.6000000238418579), given as the shortest decimal that reads
    back to the same REAL*4 (0.6), so keys agree with a report's 0.600."""
    if value is None:
        return None
    try:
        single = struct.unpack("f", struct.pack("f", value))[0]
    except OverflowError:
        return value
    if single != value:
        return value
    for digits in range(1, 10):
        short = float(f"{value:.{digits}g}")
        if struct.unpack("f", struct.pack("f", short))[0] == single:
            return short
    return value


def configuration_key(label: str) -> str:
    """A page's configuration as the engine names it: a report's printed
    ``DATCOM BODY ALONE CONFIGURATION`` is ``BODY ALONE``, ``WING-BODY
    CONFIGURATION`` is ``WING-BODY``, so the key is the same from either source."""
    return _PRINTED_NAME.sub("", label.strip())


def _place(page: Page) -> dict:
    return {"configuration": configuration_key(page.configuration), "page": page.kind,
            "mach": _real4_key(_value(page.condition.get("MACH"))),
            "altitude": _real4_key(_value(page.condition.get("ALTITUDE")))}


def _table_rows(block: Block) -> Iterator[tuple[str, float | int | None, list]]:
    """(row key name, row key value, [(column, cell)]) for each row."""
    key = _row_key(block)
    skip = 0 if key == "ROW" else 1
    for i, row in enumerate(block.rows):
        where = (i + 1) if key == "ROW" else (_value(row[0]) if row else None)
        yield key, where, list(zip(block.columns[skip:], row[skip:]))


def _page_records(page: Page, base: dict) -> Iterator[dict]:
    base = dict(base, **_place(page))
    for block in page.blocks:
        for key, where, cells in _table_rows(block):
            for column, cell in cells:
                yield dict(base, block=block.name, row_key=key, row=where, coefficient=column,
                           value=_value(cell), flag=_flag(cell), text=cell.text)
    for name, cell in page.scalars.items():
        yield dict(base, block="", row_key="", row=None, coefficient=name, value=_value(cell),
                   flag=_flag(cell), text=cell.text)


def _flight_records(page: Page, base: dict) -> Iterator[dict]:
    base = dict(base, **_place(page), block="", row_key="", row=None)
    base["page"] = "flight"
    for name, cell in list(page.condition.items()) + list(page.reference.items()):
        yield dict(base, coefficient=name, value=_value(cell), flag=_flag(cell), text=cell.text)


def records(results: Results, kinds: tuple[str, ...] = RESULT_KINDS) -> Iterator[dict]:
    """One dict per cell of the result pages, keys ``COLUMNS``; the flight
    condition and reference dimensions once per case, Mach and altitude,
    as ``page="flight"``."""
    how = precision(results)
    for case in results.cases:
        base = {"case": case.index, "caseid": case.caseid, "precision": how}
        seen = set()
        for page in case.pages:
            if page.kind not in kinds:
                continue
            where = (_value(page.condition.get("MACH")), _value(page.condition.get("ALTITUDE")))
            if page.condition and where not in seen:
                seen.add(where)
                yield from ({k: r[k] for k in COLUMNS} for r in _flight_records(page, base))
            yield from ({k: r[k] for k in COLUMNS} for r in _page_records(page, base))


def _csv_text(header, rows) -> str:
    out = io.StringIO()
    writer = csv.writer(out, lineterminator="\n")
    writer.writerow(header)
    writer.writerows(["" if v is None else v for v in row] for row in rows)
    return out.getvalue()


def to_csv(results: Results, kinds: tuple[str, ...] = RESULT_KINDS) -> str:
    """The long format as CSV (header ``COLUMNS``); numbers unrounded (repr)."""
    return _csv_text(COLUMNS, ([r[k] for k in COLUMNS] for r in records(results, kinds)))


# --- wide ---------------------------------------------------------------------------


@dataclass
class WideTable:
    """Tables of one page kind and one layout: ``row_key`` (e.g. ALPHA) and
    ``columns`` (the coefficients); ``rows`` are (ids, key value, cells)."""

    name: str
    kind: str
    row_key: str
    columns: tuple[str, ...]
    rows: list[tuple[dict, float | int | None, tuple[Cell, ...]]] = field(default_factory=list)


def wide_tables(results: Results, kinds: tuple[str, ...] = RESULT_KINDS) -> list[WideTable]:
    """The result tables grouped by page kind and layout, in order of first
    appearance; names ``KIND`` or ``KIND-N`` (module docstring)."""
    how = precision(results)
    groups: dict[tuple, WideTable] = {}
    for case in results.cases:
        for page in case.pages:
            if page.kind not in kinds:
                continue
            place = _place(page)
            for block in page.blocks:
                key = _row_key(block)
                columns = tuple(block.columns[0 if key == "ROW" else 1:])
                table = groups.setdefault((page.kind, key, columns),
                                          WideTable("", page.kind, key, columns))
                ids = {"case": case.index, "caseid": case.caseid,
                       "configuration": place["configuration"], "mach": place["mach"],
                       "altitude": place["altitude"], "block": block.name, "precision": how}
                for _, where, cells in _table_rows(block):
                    padded = [c for _, c in cells] + [Cell.marker(Flag.BLANK)] * (
                        len(columns) - len(cells))
                    table.rows.append((ids, where, tuple(padded)))
    tables = list(groups.values())
    for table in tables:
        same = [t for t in tables if t.kind == table.kind]
        table.name = table.kind if len(same) == 1 else f"{table.kind}-{same.index(table) + 1}"
    return tables


def _wide_cell(cell: Cell):
    value = _value(cell)
    if value is not None:
        return value
    flag = _flag(cell)
    return "" if flag == Flag.BLANK.name else flag


def to_wide_csv(results: Results, kinds: tuple[str, ...] = RESULT_KINDS) -> dict[str, str]:
    """One CSV text per page kind and layout, by name (module docstring)."""
    texts = {}
    for table in wide_tables(results, kinds):
        header = WIDE_IDS + (table.row_key,) + table.columns
        rows = ([ids[k] for k in WIDE_IDS] + [where] + [_wide_cell(c) for c in cells]
                for ids, where, cells in table.rows)
        texts[table.name] = _csv_text(header, rows)
    return texts


# --- pandas and xarray --------------------------------------------------------------


def _pandas():
    try:
        import pandas  # optional and heavy: imported only when a frame is asked for
    except ImportError as exc:
        raise ImportError("to_dataframe needs pandas: pip install 'datcom-py[pandas]'") from exc
    return pandas


def to_dataframe(results: Results, kinds: tuple[str, ...] = RESULT_KINDS, *, wide: bool = False):
    """The long format (``COLUMNS``) or the wide one (``page``, ``block``,
    the identifiers, ``row_key``, ``row``, then one column per coefficient)
    as a ``pandas.DataFrame``."""
    pd = _pandas()
    if not wide:
        return pd.DataFrame(list(records(results, kinds)), columns=list(COLUMNS))
    rows, coefficients = [], {}
    for table in wide_tables(results, kinds):
        coefficients.update(dict.fromkeys(table.columns))
        for ids, where, cells in table.rows:
            row = dict(ids, page=table.kind, row_key=table.row_key, row=where)
            row.update((c, _value(cell)) for c, cell in zip(table.columns, cells))
            rows.append(row)
    ids = ["case", "caseid", "configuration", "page", "mach", "altitude", "block", "precision",
           "row_key", "row"]
    frame = pd.DataFrame(rows, columns=ids + list(coefficients))
    return frame.astype({c: float for c in coefficients})


def _dimension_frames(pd, results: Results, kind: str) -> list:
    """One frame per layout of ``kind``'s keyed tables (a static page's
    coefficients and its downwash table are two), indexed by case,
    configuration, Mach, altitude and the key dimension."""
    frames = {}
    for table in wide_tables(results, (kind,)):
        if table.row_key == "ROW" or _is_grid(table.columns):
            continue  # unkeyed tables and the D(CDI) grids stay in the DataFrames
        dim = DIMENSION_NAMES.get(table.row_key, table.row_key.lower())
        for ids, where, cells in table.rows:
            if where is None:  # a row without its alpha cannot be placed on the axis
                continue
            point = {"case": ids["case"], "configuration": ids["configuration"],
                     "mach": ids["mach"], "altitude": ids["altitude"], dim: where}
            frames.setdefault((dim, table.name), []).append(
                dict(point, **{c: _value(cell) for c, cell in zip(table.columns, cells)}))
    out = []
    for (dim, _), rows in frames.items():
        frame = pd.DataFrame(rows)
        index = ["case", "configuration", "mach", "altitude", dim]
        if frame["altitude"].isna().all():  # no altitude printed: no altitude dimension
            frame, index = frame.drop(columns="altitude"), [i for i in index if i != "altitude"]
        repeated = frame.duplicated(index, keep=False)
        if repeated.any():
            first = frame[repeated].iloc[0]
            raise ValueError(f"two {kind} rows at the same point {first[index].to_dict()}: "
                             "use to_dataframe() for these results")
        out.append(frame.set_index(index))
    return out


def to_xarray(results: Results, kind: str = "static"):
    """The keyed tables of one page kind as an ``xarray.Dataset``: one data
    variable per coefficient, dimensions ``case``, ``configuration`` (only
    when the pages name several), ``mach``, ``altitude`` (only when printed),
    and the row key (``alpha``, ``deflection``, ...). Cells where DATCOM
    printed no number are NaN (the flags are in the long DataFrame)."""
    pd = _pandas()
    try:
        import xarray as xr  # optional extra [xarray], imported only here
    except ImportError as exc:
        raise ImportError("to_xarray needs xarray: pip install 'datcom-py[xarray]'") from exc
    frames = _dimension_frames(pd, results, kind)
    if not frames:
        raise ValueError(f"no {kind} table keyed by alpha or deflection in these results")
    dataset = xr.merge([xr.Dataset.from_dataframe(f) for f in frames], join="outer",
                       compat="no_conflicts")
    if dataset.sizes["configuration"] == 1:
        dataset = dataset.squeeze("configuration")  # kept as a scalar coordinate
    caseids = {c.index: c.caseid for c in results.cases}
    dataset = dataset.assign_coords(caseid=("case", [caseids.get(int(i), "")
                                                     for i in dataset["case"].values]))
    dataset.attrs.update(source=results.source, page=kind, precision=precision(results))
    return dataset


# --- JSON ---------------------------------------------------------------------------


def _cell_json(cell: Cell) -> dict:
    return {"value": _value(cell), "flag": _flag(cell), "text": cell.text}


def _block_json(block: Block) -> dict:
    data = {"name": block.name, "columns": list(block.columns),
            "rows": [[_value(c) for c in row] for row in block.rows],
            "flags": [[_flag(c) for c in row] for row in block.rows]}
    if any(c.text for row in block.rows for c in row):
        data["texts"] = [[c.text for c in row] for row in block.rows]
    return data


def _page_json(page: Page) -> dict:
    return {"kind": page.kind, "configuration": page.configuration, "caseid": page.caseid,
            "title": page.title, "notes": list(page.notes),
            "marks": [dataclasses.asdict(mark) for mark in page.marks],
            "condition": {k: _cell_json(c) for k, c in page.condition.items()},
            "reference": {k: _cell_json(c) for k, c in page.reference.items()},
            "scalars": {k: _cell_json(c) for k, c in page.scalars.items()},
            "blocks": [_block_json(b) for b in page.blocks]}


def to_json(results: Results, indent: int | None = 1) -> str:
    """Every page (result, echo, CONERR, dump) as JSON (schema above)."""
    cases = [{"index": case.index, "caseid": case.caseid, "errors": list(case.errors),
              "units": case.units, "input_error": case.input_error,
              "internal_error": case.internal_error and dataclasses.asdict(case.internal_error),
              "pages": [_page_json(p) for p in case.pages]} for case in results.cases]
    return json.dumps({"schema": SCHEMA, "schema_version": SCHEMA_VERSION,
                       "precision": precision(results), "source": results.source,
                       "warnings": list(results.warnings), "cases": cases},
                      indent=indent, allow_nan=False)


def _cell_from(value, flag: str, text: str) -> Cell:
    flag = Flag[flag]
    if flag is Flag.VALUE:
        return Cell(float(value), flag, text)
    return Cell(None, flag, text)


def _block_from(data: dict) -> Block:
    texts = data.get("texts") or [[""] * len(row) for row in data["rows"]]
    rows = [tuple(_cell_from(v, f, t) for v, f, t in zip(values, flags, row_texts))
            for values, flags, row_texts in zip(data["rows"], data["flags"], texts)]
    return Block(data["name"], tuple(data["columns"]), rows)


def _cells_from(data: dict) -> dict[str, Cell]:
    return {k: _cell_from(c["value"], c["flag"], c.get("text", "")) for k, c in data.items()}


def from_json(text: str) -> Results:
    """The ``Results`` a ``to_json`` text holds (schema version 2)."""
    data = json.loads(text)
    if not isinstance(data, dict) or data.get("schema") != SCHEMA:
        raise ValueError(f"not a {SCHEMA} JSON document")
    if data.get("schema_version") != SCHEMA_VERSION:
        raise ValueError(f"{SCHEMA} schema version {data.get('schema_version')!r} is not "
                         f"read; this version reads {SCHEMA_VERSION}")
    results = Results(source=data["source"], warnings=list(data["warnings"]))
    for case in data["cases"]:
        pages = [Page(kind=p["kind"], configuration=p["configuration"], caseid=p["caseid"],
                      title=p["title"], condition=_cells_from(p["condition"]),
                      reference=_cells_from(p["reference"]), scalars=_cells_from(p["scalars"]),
                      blocks=[_block_from(b) for b in p["blocks"]], notes=list(p["notes"]),
                      marks=[Note(**m) for m in p.get("marks", ())])
                 for p in case["pages"]]
        internal = case.get("internal_error")
        results.cases.append(CaseResult(case["index"], case["caseid"], pages,
                                        list(case["errors"]), case.get("input_error", ""),
                                        InternalError(**internal) if internal else None,
                                        units=case.get("units", "FT")))
    return results
