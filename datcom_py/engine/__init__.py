"""Orchestration: which configuration a case describes, which methods run,
and the ``Results`` they produce.

Reference: the Fortran's main program and routine CHECK (lkampoli/DATCOM
DIGITAL/datcom.f): the components present follow the namelists (BODY,
WGPLNF, HTPLNF, VTPLNF, VFPLNF), flight points follow FLTCON LOOP (see
``flight``), the static table's XCP is formed at print time from CM/CN (or
CMA/CLA once CM or CN has no method: routine INTERM), derivatives are
printed per degree unless DERIV RAD, and body auxiliary output is printed
when PART is set or the body is transonic (the Fortran's DOL2 flag).

Configurations run: BODY ALONE (every regime of the body methods), WING
ALONE and HORIZONTAL TAIL (``engine.surface``: subsonic points) and
WING-BODY (``engine.wing_body``: subsonic points); a point beyond gets its
error page. A BUILD case of any other configuration prints the component
pages of the Fortran's build-up that ``engine.build.PAGE_BUILDERS`` can
compute, in its order, and a marked error page for each other one.
"""

from __future__ import annotations

import importlib
import math
import os
import traceback

import numpy as np

from datcom_py.checks import flap_span_check, major_errors
from datcom_py.errors import DatcomError, NoMethod, UnsupportedConfiguration
from datcom_py.flight import (FlightConditionError, FlightConditions, FlightPoint,
                              flight_conditions)
from datcom_py.results import Block, Cell, CaseResult, Flag, InternalError, Page, Results

METHOD_SETS = ("classical",)
# Strict mode: an exception in a case that is not a DatcomError (a bug) is
# re-raised instead of being recorded as the case's internal error. The test
# suite runs strict (tests/conftest.py sets it); DATCOM_PY_STRICT=1 sets it
# for a whole process. Read once, here.
STRICT = os.environ.get("DATCOM_PY_STRICT", "") not in ("", "0")
RAD = 57.29578  # the Fortran's degrees per radian (COMMON /CONSNT/)
STATIC_COLUMNS = ("ALPHA", "CD", "CL", "CM", "CN", "CA", "XCP", "CLA", "CMA", "CYB", "CNB", "CLB")
DERIVATIVES = ("CLA", "CMA", "CYB", "CNB", "CLB")
AUX_KEYS = ("WETTED_AREA", "XCG", "ZCG", "BASE_AREA", "CD0", "CDB", "CDF", "CDP")
# namelists that make a case one of DATCOM's special analyses
SPECIAL_CASES = (("LARWB", "LOW ASPECT RATIO WING-BODY"), ("TRNJET", "TRANSVERSE-JET CONTROL"),
                 ("HYPEFF", "HYPERSONIC FLAP"))
COMPONENTS = (("BODY", "BODY"), ("WGPLNF", "WING"), ("HTPLNF", "HORIZONTAL TAIL"),
              ("VTPLNF", "VERTICAL TAIL"), ("VFPLNF", "VENTRAL FIN"))


def check_methods(methods: str) -> str:
    if methods not in METHOD_SETS:
        raise ValueError(f"unknown method set {methods!r}; valid: {', '.join(METHOD_SETS)}")
    return methods


def configuration(case) -> str:
    """The configuration name DATCOM prints for the namelists present."""
    for namelist, name in SPECIAL_CASES:
        if case.has(namelist):
            return name
    present = {name for nl, name in COMPONENTS if case.has(nl)}
    if present == {"BODY"}:
        return "BODY ALONE"
    if present == {"WING"}:
        return "WING ALONE"
    order = ["WING", "BODY", "VERTICAL TAIL", "HORIZONTAL TAIL", "VENTRAL FIN"]
    parts = [p for p in order if p in present]
    if not parts:
        return ""
    if parts[:2] == ["WING", "BODY"]:
        parts = ["WING-BODY"] + parts[2:]
    return "-".join(parts)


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


def _number(case, namelist, name, default=None):
    value = case.get(namelist, name)
    if value is None or (isinstance(value, float) and math.isnan(value)):
        return default
    return float(value)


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


def _part_cells(properties) -> dict[str, Cell]:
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


def lifting_surfaces(case) -> int:
    """How many of a wing ($WGPLNF) and a horizontal tail ($HTPLNF) the case
    has: the body's transonic interpolation (TRSONI/TRSONJ) runs once per
    surface in the Fortran, which changes the body numbers it prints."""
    return sum(1 for name in ("WGPLNF", "HTPLNF") if case.has(name))


def error_page(point: FlightPoint, config: str, caseid: str, message: str) -> Page:
    """In place of one flight point's pages: the reason it was not computed."""
    return Page(kind="error", configuration=config, caseid=caseid,
                condition=condition_cells(point), notes=[message])


def _body_module():
    try:
        geometry = importlib.import_module("datcom_py.geometry.body")
        methods = importlib.import_module("datcom_py.methods.classical.body")
    except ImportError as exc:  # the body methods are not in this build
        raise UnsupportedConfiguration(f"body-alone methods are not available ({exc})") from exc
    return geometry, methods


def body_point(case, body, point: FlightPoint, flight: FlightConditions, ref):
    """The body-alone methods at one flight point (``ref``: SREF CBARR BLREF
    XCG ZCG); the wing and horizontal tail present change the transonic
    interpolation (``lifting_surfaces``)."""
    methods = _body_module()[1]
    options = {"lifting_surfaces": lifting_surfaces(case)}
    roughness = _number(case, "OPTINS", "ROUGFC")
    if roughness and roughness > 1e-10:  # the Fortran keeps its default below this
        options["roughness"] = roughness
    return methods.body_alone(
        body, mach=point.mach, reynolds_per_ft=point.reynolds_per_ft,
        alpha_deg=flight.alpha_deg, sref=ref["SREF"], cbarr=ref["CBARR"],
        blref=ref["BLREF"], xcg=ref["XCG"], zcg=ref["ZCG"],
        hypersonic=flight.hypersonic, stmach=flight.stmach, tsmach=flight.tsmach, **options)


def _body_alone_pages(case, flight: FlightConditions) -> tuple[list[Page], list[str]]:
    geometry = _body_module()[0]
    body = geometry.BodyGeometry.from_namelist(dict(case.namelists["BODY"]))
    ref = reference_values(case)
    missing = [k for k in ("SREF", "CBARR", "BLREF") if ref[k] is None]
    if missing:
        raise UnsupportedConfiguration(f"body alone without OPTINS {', '.join(missing)} "
                                       "is not supported yet")
    pages, errors = [], []
    for point in flight.points:
        common = dict(configuration="BODY ALONE", caseid=case.caseid,
                      condition=condition_cells(point),
                      reference={k: Cell.number(single(v)) for k, v in ref.items()})
        try:
            result = body_point(case, body, point, flight, ref)
        except UnsupportedConfiguration as exc:
            message = f"MACH {point.mach:.3f}: {exc}"
            errors.append(message)
            pages.append(error_page(point, "BODY ALONE", case.caseid, message))
            continue
        block = static_block(result.columns, flight.alpha_deg, flight.alpha_given, case.deriv)
        pages.append(Page(kind="static", blocks=[block], **common))
        if case.damp:  # the DYNAMIC DERIVATIVES page (engine.dynamic)
            from datcom_py.engine.dynamic import body_alone_dynamic
            before, after = body_alone_dynamic(case, body, point, flight, ref, result, common)
            pages[-1:-1] = before
            pages += after
        if case.part or flight.regime(point.mach) == "transonic":
            pages.append(Page(kind="auxiliary", scalars=_part_cells(result.properties), **common))
    return pages, errors


def _input_check(case):
    """The Fortran's CHECK: (pages of its messages, flight points or None
    when the case is aborted, the reason)."""
    major = major_errors(case)
    flap = flap_span_check(case)
    try:
        flight = flight_conditions(case)
        lines, reason = flight.messages, None
    except FlightConditionError as exc:
        flight, lines, reason = None, exc.lines, str(exc)
    pages = []
    if flap or major:
        pages.append(Page(kind="input-check", caseid=case.caseid, notes=flap + major))
    if lines:
        pages.append(Page(kind="flight-check", caseid=case.caseid, notes=list(lines)))
    if major:
        reason = "; ".join(line[1:].strip() for line in major[:-2])
    return pages, (None if reason else flight), reason


def _reference_on_error_pages(pages) -> None:
    """An error page stands for a page the Fortran prints with the case's
    reference dimensions (the same on every page of a case): it takes them
    from a computed static page of the case, so the report prints its
    flight-condition block."""
    known = next((p.reference for p in pages if p.kind == "static" and p.reference), None)
    for page in pages:
        if page.kind == "error" and not page.reference and known:
            page.reference = dict(known)


def run_case(case, methods: str = "classical") -> CaseResult:
    """Compute one case. A case DATCOM's own input check aborts gets the
    check's messages as pages and its reason in ``errors``. Raises
    ``UnsupportedConfiguration`` for a configuration not implemented yet."""
    check_methods(methods)
    pages, flight, reason = _input_check(case)
    if flight is None:  # an "aborted" page: the report adds nothing of ours
        pages.append(Page(kind="aborted", caseid=case.caseid, notes=[reason]))
        message = f"case aborted by the DATCOM input check: {reason}"
        return CaseResult(index=case.index, caseid=case.caseid, pages=pages,
                          errors=[message], input_error=message)
    config = configuration(case)
    # BUILD adds component pages only when there are several components
    # (routine CHECK); a body alone prints its one page either way.
    if config == "BODY ALONE":
        computed, errors = _body_alone_pages(case, flight)
    elif config in ("WING ALONE", "HORIZONTAL TAIL"):
        from datcom_py.engine.surface import surface_alone_pages
        computed, errors = surface_alone_pages(
            case, flight, config, (static_block, condition_cells, error_page, single))
    elif config in ("VERTICAL TAIL", "VENTRAL FIN", "VERTICAL TAIL-VENTRAL FIN"):
        from datcom_py.engine.vertical import vertical_tail_alone_pages
        computed, errors = vertical_tail_alone_pages(
            case, flight, (static_block, condition_cells, error_page, single))
        if errors:  # all or nothing, as for the wing and horizontal tail alone
            raise UnsupportedConfiguration("; ".join(errors))
    elif config == "WING-BODY":
        from datcom_py.engine.wing_body import wing_body_pages
        computed, errors = wing_body_pages(
            case, flight, (static_block, condition_cells, error_page, single), body_point)
    elif config in ("WING-BODY-HORIZONTAL TAIL", "WING-BODY-VERTICAL TAIL", "WING-BODY-VERTICAL TAIL-HORIZONTAL TAIL",
                    "WING-BODY-VERTICAL TAIL-VENTRAL FIN") and not case.build:
        from datcom_py.engine.wing_body_tail import configuration_pages
        computed, errors = configuration_pages(
            case, flight, config, (static_block, condition_cells, error_page, single), body_point)
    elif case.build:  # component pages of a configuration not computed as a whole
        from datcom_py.engine.build import build_pages
        computed, errors = build_pages(
            case, flight, (static_block, condition_cells, error_page, single), body_point)
        if not any(p.kind in ("static", "section") for p in computed):
            raise UnsupportedConfiguration("; ".join(errors))
    else:
        raise UnsupportedConfiguration(
            f"configuration {config or 'without components'}"
            f"{' with BUILD' if case.build else ''} is not implemented yet")
    if not any(p.kind != "error" for p in computed):
        raise UnsupportedConfiguration("; ".join(errors))
    _reference_on_error_pages(computed)
    return CaseResult(index=case.index, caseid=case.caseid, pages=pages + computed,
                      errors=errors)


def _failed_case(case, **fields) -> CaseResult:
    """A case that raised: DATCOM's own input-check pages still print."""
    try:
        pages = _input_check(case)[0]
    except Exception:  # noqa: BLE001 - the case's first exception is the one recorded
        pages = []
    return CaseResult(index=case.index, caseid=case.caseid, pages=pages, **fields)


def run_deck(deck, methods: str = "classical", *, strict: bool | None = None) -> Results:
    """Every runnable case of ``deck``; a case that fails keeps its error in
    its ``CaseResult`` and the other cases still run: a declared
    ``NoMethod`` in ``errors`` (the report marks the case not computed),
    another ``DatcomError`` (an input the engine refuses) in ``errors`` and
    ``input_error``, any other exception (a bug) in ``internal_error``,
    or re-raised when ``strict`` (default: ``STRICT``)."""
    check_methods(methods)
    strict = STRICT if strict is None else strict
    results = Results(source=deck.file)
    from datcom_py.engine import flaps
    flap_run = flaps.start_run()  # the Fortran's flap state lasts the whole run
    try:
        for case in deck.cases:
            results.cases.append(_run_one(case, methods, strict))
    finally:
        flaps.end_run(flap_run)
    return results


def _run_one(case, methods: str, strict: bool) -> CaseResult:
    if not case.runnable:
        return CaseResult(index=case.index, caseid=case.caseid)
    try:
        return run_case(case, methods)
    except NoMethod as exc:  # declared: the case is marked not computed
        return _failed_case(case, errors=[str(exc)])
    except DatcomError as exc:  # the engine refuses the case's input
        return _failed_case(case, errors=[str(exc)], input_error=str(exc))
    except Exception as exc:  # a bug: one bad case must not stop the deck
        if strict:
            raise
        error = InternalError(type(exc).__name__, str(exc),
                              "".join(traceback.format_exception(exc)))
        return _failed_case(case, internal_error=error)
