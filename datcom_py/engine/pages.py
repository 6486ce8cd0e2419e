"""Page helpers every configuration builder shares: the static table of a
method result (``static_block``, with the Fortran's XCP rule), the
flight-condition and reference cells of a page heading, the error page of
a flight point not computed, and the marked note of columns left blank.

Reference: the Fortran's routine INTERM (XCP from CM/CN, or CMA/CLA once CM
or CN has no method), HEADR (derivatives per radian under DERIV RAD) and
COMMON /CONSNT/ (degrees per radian), lkampoli/DATCOM DIGITAL/datcom.f.
Every builder imports these at the top of its module; this module imports
nothing of the engine but ``engine.inputs``.
"""

from __future__ import annotations

import math
import re

import numpy as np

from datcom_py.engine.inputs import number as _number
from datcom_py.flight import FlightPoint
from datcom_py.results import Block, Cell, Flag, Note, Page

RAD = 57.29578  # the Fortran's degrees per radian (COMMON /CONSNT/)
STATIC_COLUMNS = ("ALPHA", "CD", "CL", "CM", "CN", "CA", "XCP", "CLA", "CMA", "CYB", "CNB", "CLB")
DERIVATIVES = ("CLA", "CMA", "CYB", "CNB", "CLB")
AUX_KEYS = ("WETTED_AREA", "XCG", "ZCG", "BASE_AREA", "CD0", "CDB", "CDF", "CDP")


def fortran_xcp(cm, cn, cma, cla) -> list[Cell]:
    """XCP as the Fortran prints it (routine INTERM): CM/CN per alpha while
    both exist; from the first alpha where CM or CN has no method onwards,
    CMA/CLA. A zero denominator gives 1e20 (printed ``******``). Each
    argument is a list of Cells. Result [fraction of reference length]."""
    out, use_derivatives = [], False
    for m, n, ma, la in zip(cm, cn, cma, cla):
        if not use_derivatives and (m.flag is Flag.NDM or n.flag is Flag.NDM):
            use_derivatives = True
        if not use_derivatives:
            if m.flag is Flag.NA:
                out.append(Cell.marker(Flag.NA))
            elif not (m.is_value and n.is_value):
                out.append(Cell.marker(Flag.BLANK))
            else:
                out.append(Cell.number(m.value / n.value if n.value != 0 else 1e20))
            continue
        if ma.flag is Flag.NDM or la.flag is Flag.NDM:
            out.append(Cell.marker(Flag.NDM))
        elif not (ma.is_value and la.is_value):
            out.append(Cell.marker(Flag.BLANK))
        else:
            out.append(Cell.number(ma.value / la.value if la.value != 0 else 1e20))
    return out


def _cells(values, flags, n: int, factor: float = 1.0) -> list[Cell]:
    values = np.broadcast_to(np.asarray(values, dtype=float), (n,))
    flags = [Flag.VALUE] * n if flags is None else list(np.broadcast_to(np.asarray(flags), (n,)))
    out = []
    for v, f in zip(values, flags):
        f = Flag(int(f))
        if f is Flag.VALUE:
            out.append(Cell.number(float(v) * factor if math.isfinite(v) else float("nan")))
        else:
            out.append(Cell.marker(f))
    return out


def single(value: float) -> float:
    """``value`` as the Fortran holds it, in single precision (REAL*4): the
    printed reference and flight values round from that (0.8325 is stored as
    0.83249998 and prints 0.832 in F8.3)."""
    return float(np.float32(value))


def condition_cells(point: FlightPoint) -> dict[str, Cell]:
    def cell(v):
        return Cell.marker(Flag.BLANK) if v is None else Cell.number(single(v))
    return {"MACH": cell(point.mach), "ALTITUDE": cell(point.altitude),
            "VELOCITY": cell(point.velocity), "PRESSURE": cell(point.pressure),
            "TEMPERATURE": cell(point.temperature), "REYNOLDS": cell(point.reynolds_per_ft)}


def reference_values(case) -> dict[str, float]:
    ref = {"SREF": _number(case, "OPTINS", "SREF"), "CBARR": _number(case, "OPTINS", "CBARR"),
           "BLREF": _number(case, "OPTINS", "BLREF"),
           "XCG": _number(case, "SYNTHS", "XCG", 0.0), "ZCG": _number(case, "SYNTHS", "ZCG", 0.0)}
    return ref


def static_block(columns, alpha, alpha_given, deriv: str) -> Block:
    """The static table from a method result's ``columns[name] = (values,
    flags)``; derivatives per radian when ``deriv`` is RAD."""
    n = len(alpha)
    table = {"ALPHA": [Cell.number(a) if ok else Cell.marker(Flag.NDM)
                       for a, ok in zip(alpha, alpha_given)]}
    for name in STATIC_COLUMNS[1:]:
        if name == "XCP":
            continue
        factor = RAD if (deriv == "RAD" and name in DERIVATIVES) else 1.0
        values, flags = columns.get(name, (np.full(n, np.nan), np.full(n, int(Flag.NDM))))
        table[name] = _cells(values, flags, n, factor)
    table["XCP"] = fortran_xcp(table["CM"], table["CN"], table["CMA"], table["CLA"])
    rows = [tuple(table[c][i] for c in STATIC_COLUMNS) for i in range(n)]
    return Block("static", STATIC_COLUMNS, rows)


# the body method's property names -> the auxiliary page's keys
_PROPERTY_KEYS = {"WETTED AREA": "WETTED_AREA", "XCG": "XCG", "ZCG": "ZCG",
                  "BASE AREA": "BASE_AREA", "ZERO LIFT DRAG": "CD0", "BASE DRAG": "CDB",
                  "FRICTION DRAG": "CDF", "PRESSURE DRAG": "CDP"}


def part_cells(properties) -> dict[str, Cell]:
    """BASIC BODY PROPERTIES cells; NDM where the method gives nothing."""
    cells = {key: Cell.marker(Flag.NDM) for key in AUX_KEYS}
    for name, key in _PROPERTY_KEYS.items():
        if name not in properties:
            continue
        value, flag = properties[name]
        flag = Flag(int(flag))
        cells[key] = Cell.number(float(value)) if flag is Flag.VALUE and value is not None \
            else Cell.marker(flag)
    return cells


def error_page(point: FlightPoint, config: str, caseid: str, message: str) -> Page:
    """In place of one flight point's pages: the reason it was not computed."""
    return Page(kind="error", configuration=config, caseid=caseid,
                condition=condition_cells(point), notes=[message])


def not_computed_note(missing: dict[str, str]) -> list[Note]:
    """A mark under the table naming the columns printed blank because
    datcom-py lacks their method (DATCOM has one); ``missing`` maps each
    column to its reason (which names the handbook section)."""
    if not missing:
        return []
    reasons = sorted(set(missing.values()))
    sections = ", ".join(dict.fromkeys(m.group(1) for r in reasons
                                       for m in re.finditer(r"(?:§|SECTION )\s*(\d[\d.]*\d)", r)))
    return [Note(", ".join(missing), "; ".join(reasons).replace("§", "SECTION ").upper(), sections)]
