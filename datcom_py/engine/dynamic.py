"""The DYNAMIC DERIVATIVES page of each flight point of a case with a DAMP
card, from the component results the static page of the same point used.

Reference: the Fortran's dynamic-derivative overlay (lkampoli/DATCOM
DIGITAL/datcom.f, "EXEC FOR OVERLAY 43": DYNBOD for the body, SUBPAW/
SUBPAH with SUBRYW/SUBHYW and CLRDER for a wing or horizontal tail,
DNPAWB for the wing-body, DNPWBT/HORTYW/SUBWBT/CLRDER for the tail
combinations) and HEADR, which prints the page right after the static page
of the same configuration and flight point (checked on
``fixtures/dcm/damp`` and ``shared/oracle-gen/gen_wbhv_006``). The methods
are ``methods.classical.dynamic_*``; this module gathers their inputs from
the static results and turns a ``DynamicDerivatives`` into a ``Page``
(kind "dynamic", block "dynamic"; derivatives per radian when DERIV RAD).

Entry points, one per page builder (each returns a list of pages, a marked
note page where our methods stop):

* ``body_alone_dynamic(case, body, point, flight, ref, body_result, common)``
  (``engine.body.body_alone_pages``; ``body_result`` the body-alone method's);
* ``surface_dynamic(case, flight, config, point, planform, data, ref, result,
  common)`` (engine.surface, config "WING ALONE" / "HORIZONTAL TAIL");
* ``wing_body_dynamic_pages(...)`` (engine.wing_body: the BUILD component
  pages and the WING-BODY page);
* ``tail_combination_dynamic(...)`` for the configurations with tails (to
  be called by engine.vertical / engine.wing_body_tail; see its docstring).
"""

from __future__ import annotations

import math
from dataclasses import replace

import numpy as np

from datcom_py.engine.inputs import number as _number
from datcom_py.errors import NoMethod, UnsupportedConfiguration
from datcom_py.geometry.planform import Planform
from datcom_py.methods.classical import dynamic_wing as dw
from datcom_py.methods.classical.dynamic_body import DynamicDerivatives, body_dynamic, first_row_column
from datcom_py.methods.classical.dynamic_vertical import tail_levers, vertical_tail_dynamic
from datcom_py.methods.classical.dynamic_wing_body import (PITCH_ACCEL, combine_lateral,
                                                           horizontal_tail_pitch, wing_body_dynamic)
from datcom_py.methods.classical.wing_body_lift import interference_factors
from datcom_py.methods.classical.wing_moment import (aerodynamic_center, moment_per_normal_force,
                                                     moment_reference_from_root)
from datcom_py.results import Block, Cell, Flag, Note, Page

DYNAMIC_COLUMNS = ("ALPHA", "CLQ", "CMQ", "CLAD", "CMAD", "CLP", "CYP", "CNP", "CNR", "CLR")
RAD = 57.29578  # the Fortran's degrees per radian (COMMON /CONSNT/)
UNUSED = 1.0e-30  # the Fortran's marker of a value never computed: HEADR does not convert it
# what a method raises where it stops (a marked note page instead of the
# dynamic page; the static page of the point is kept)
NOT_COVERED = (NoMethod,)  # only a declared "no method here" becomes a marked note
SURFACE_NAMELISTS = {"WING ALONE": ("WGPLNF", "XW", "ALIW", "ZW"),
                     "HORIZONTAL TAIL": ("HTPLNF", "XH", "ALIH", "ZH")}


def _cells(values, flags, n: int, factor: float) -> list[Cell]:
    out = []
    for k in range(n):
        flag = Flag(int(flags[k])) if k < len(flags) else Flag.BLANK
        if flag is not Flag.VALUE:
            out.append(Cell.marker(flag))
            continue
        v = float(values[k])
        if not math.isfinite(v):
            out.append(Cell.number(float("nan")))
        elif abs(v) in (UNUSED, 2.0 * UNUSED):  # HEADR leaves UNUSED as it is
            out.append(Cell.number(v))
        else:
            out.append(Cell.number(v * factor))
    return out


def not_computed_note(missing) -> list[Note]:
    """A mark naming the columns printed blank because datcom-py lacks
    their method (DATCOM has one: section 7)."""
    if not missing:
        return []
    return [Note(", ".join(missing), "DYNAMIC DERIVATIVE METHOD NOT IMPLEMENTED", "7")]


def dynamic_page(result, flight, deriv: str, common: dict, notes=()) -> Page:
    """The page of a ``DynamicDerivatives`` (per degree) over the case's
    alpha schedule; ``common`` the static page's configuration, caseid,
    condition and reference; a column named in ``result.missing`` prints
    blank with a marked note."""
    n = len(flight.alpha_deg)
    factor = RAD if deriv == "RAD" else 1.0
    table = {"ALPHA": [Cell.number(float(a)) if ok else Cell.marker(Flag.NDM)
                       for a, ok in zip(flight.alpha_deg, flight.alpha_given)]}
    blank = (np.full(n, np.nan), np.full(n, int(Flag.BLANK)))
    for name in DYNAMIC_COLUMNS[1:]:
        values, flags = result.columns.get(name, blank)
        table[name] = _cells(values, flags, n, factor)
    rows = [tuple(table[c][i] for c in DYNAMIC_COLUMNS) for i in range(n)]
    marks = not_computed_note(tuple(c for c in DYNAMIC_COLUMNS[1:] if c in result.missing))
    return Page(kind="dynamic", blocks=[Block("dynamic", DYNAMIC_COLUMNS, rows)], notes=list(notes),
                marks=marks, **common)


def note_page(config: str, point, exc: Exception) -> Page:
    """In place of a dynamic page our methods do not cover: a marked line."""
    return Page(kind="note", marks=[Note(f"{config} DYNAMIC DERIVATIVES AT MACH {point.mach:.3f}",
                                         str(exc).upper(), getattr(exc, "section", ""),
                                         verb="NOT PRINTED")])


def _first(result, name: str) -> float:
    values, flags = result.columns[name]
    if int(flags[0]) != int(Flag.VALUE):
        raise UnsupportedConfiguration(f"the static {name} at the first angle of attack has no value")
    return float(values[0])


def body_derivatives(case, body, point, flight, ref, body_result):
    """The body-alone ``DynamicDerivatives`` (DYNBOD) from the body's static
    CLA and CMA at the first angle of attack [1/deg] (BODY(101), BODY(121));
    at supersonic speeds from the supersonic method's slopes at zero angle
    of attack (DYNBOD reads SBD(18), SBD(110): the body method's ``CNA``
    and ``CMA`` details; checked with the Fortran on an ogive-cylinder at
    M 2.0, where the first-row slopes differ from them by 0.6 and 3 %)."""
    details = getattr(body_result, "details", {}) or {}
    if getattr(body_result, "regime", "") == "supersonic" and "CNA" in details:
        cla, cma = float(details["CNA"]), float(details["CMA"])
    else:
        cla, cma = _first(body_result, "CLA"), _first(body_result, "CMA")
    return body_dynamic(body, mach=point.mach, alpha_deg=flight.alpha_deg, cbarr=ref["CBARR"],
                        blref=ref["BLREF"], sref=ref["SREF"], xcg=ref["XCG"], zcg=ref["ZCG"],
                        cla=cla, cma=cma, hypersonic=flight.hypersonic, tsmach=flight.tsmach)


def warning_pages(result) -> list[Page]:
    """The method's warnings as the Fortran prints them: while it computes
    the point, before the point's first page (DYNBOD's nose-cylinder
    warning: ``fixtures/dcm/damp/body_alone`` and ``wing_body``)."""
    lines = []
    for warning in getattr(result, "warnings", ()):
        first, *rest = warning.split("\n")
        lines += [" " + first, *rest]
    return [Page(kind="note", notes=lines)] if lines else []


def body_alone_dynamic(case, body, point, flight, ref, body_result,
                       common) -> tuple[list[Page], list[Page]]:
    """(pages printed before the point's static page, pages after it): the
    body's warnings, then its dynamic page (or a note page). Engine call
    after the static page is appended: ``before, after = ...;
    pages[-1:-1] = before; pages += after``."""
    try:
        result = body_derivatives(case, body, point, flight, ref, body_result)
    except NOT_COVERED as exc:
        return [], [note_page("BODY ALONE", point, exc)]
    return warning_pages(result), [dynamic_page(result, flight, case.deriv, common)]


def _section_inputs(flight, point, data):
    """(incompressible section slope [1/deg], section slope at the point's
    Mach [1/deg], section a.c. [chords]): SUBPAW's CLASM is the first Mach
    number's section slope times its Prandtl-Glauert factor."""
    first = flight.points[0]
    slope0 = data(first).lift_slope_per_deg * math.sqrt(abs(1.0 - first.mach ** 2))
    here = data(point)
    return slope0, here.lift_slope_per_deg, here.xac


def surface_derivatives(case, flight, config: str, point, planform, data, ref, result, *,
                        with_body: bool = False):
    """The wing's or horizontal tail's ``DynamicDerivatives`` at one point
    (SUBPAW/SUBPAH pitching and acceleration, SUBRYW/SUBHYW/CLRDER rolling
    and yawing) from its static result (CL, CD, CLA over alpha) and its
    section data (``data(point)``, the engine.surface section function).
    The moment reference is XCG for both surfaces (the dynamic methods'
    A(173), unlike the horizontal tail's static moment about XH)."""
    namelist, apex, incidence, height = SURFACE_NAMELISTS[config]
    x_ref = moment_reference_from_root(planform, xcg=ref["XCG"],
                                       xw=_number(case, "SYNTHS", apex, 0.0),
                                       incidence_deg=_number(case, "SYNTHS", incidence, 0.0))
    slope0, slope, section_xac = _section_inputs(flight, point, data)
    cbarr = ref["CBARR"]
    dcm_dcl = moment_per_normal_force(planform, reference_from_root=x_ref, cbarr=cbarr,
                                      xac_root_chords=aerodynamic_center(
                                          planform, section_xac=section_xac, mach=point.mach))
    dcm0 = dw.mach0_moment_slope(planform, reference_from_root=x_ref, cbarr=cbarr)
    cl, cd = (np.asarray(result.columns[k][0], dtype=float) for k in ("CL", "CD"))
    lateral = dw.lateral_columns(
        planform, mach=point.mach, alpha_deg=flight.alpha_deg, cl=cl, cd=cd, section_cla=slope,
        sref=ref["SREF"], blref=ref["BLREF"], cbarr=cbarr, dcm_dcl_mach0=dcm0,
        z_surface_above_cg=_number(case, "SYNTHS", height, 0.0) - ref["ZCG"],
        horizontal_tail=config == "HORIZONTAL TAIL", body=with_body or case.has("BODY"),
        wing_semi_span=_number(case, "WGPLNF", "SSPN"), stmach=flight.stmach,
        tsmach=flight.tsmach)
    return dw.wing_dynamic(
        dw.SurfaceNumbers.from_planform(planform), section_cla0=slope0, mach=point.mach,
        alpha_deg=flight.alpha_deg, sref=ref["SREF"], cbarr=cbarr, cla=_first(result, "CLA"),
        dcm_dcl=dcm_dcl, dcm_dcl_mach0=dcm0, xac=aerodynamic_center(planform),
        reference_from_root=x_ref, stmach=flight.stmach, lateral=lateral)


def tail_without_wing(result, n: int):
    """The horizontal tail's page when the case has no wing: the Fortran
    runs the pitching and acceleration overlay (M43O53: CMALPO, SUBPAH)
    only when $WGPLNF is present, so CLQ and CMQ print NDM on the first row,
    CLAD and CMAD NDM on every row, and CYP, CNP, CNR (HORTYW's zeros) NDM
    on the first row; CLP and CLR are SUBHYW's and CLRDER's (checked with
    the Fortran on ``fixtures/dcm/damp/htail``)."""
    columns = dict(result.columns)
    for name in ("CLQ", "CMQ", "CYP", "CNP", "CNR"):
        columns[name] = first_row_column(n, None, flag=Flag.NDM)
    for name in ("CLAD", "CMAD"):
        columns[name] = (np.full(n, np.nan), np.full(n, int(Flag.NDM)))
    return replace(result, columns=columns)


def surface_dynamic(case, flight, config: str, point, planform, data, ref, result,
                    common) -> list[Page]:
    """[the wing-alone or horizontal-tail dynamic page] of one point, or
    [a note page] where our methods stop (transonic, supersonic)."""
    try:
        derivatives = surface_derivatives(case, flight, config, point, planform, data, ref, result)
        if config == "HORIZONTAL TAIL" and not case.has("WGPLNF"):
            derivatives = tail_without_wing(derivatives, len(flight.alpha_deg))
    except NOT_COVERED as exc:
        return [note_page(config, point, exc)]
    return [dynamic_page(derivatives, flight, case.deriv, common)]


def _wing_body_factors(case) -> tuple[float, float]:
    """K_W(B), K_B(W) of §4.3.1.2 at d/b = (SSPN - SSPNE)/SSPN (DNPAWB's
    WB(2), WB(3))."""
    semispan, exposed = _number(case, "WGPLNF", "SSPN"), _number(case, "WGPLNF", "SSPNE")
    factors = interference_factors(body_diameter=2.0 * (semispan - exposed), semispan=semispan,
                                   incidence_deg=_number(case, "SYNTHS", "ALIW", 0.0))
    return factors.k_wing_body, factors.k_body_wing


def wing_body_dynamic_pages(case, flight, point, body, planform, data, ref, body_result,
                            wing_result, common) -> dict[str, list[Page]]:
    """The dynamic pages of one wing-body flight point: ``"before"`` (the
    body's warnings, printed before the point's first page), ``"BODY
    ALONE"`` and ``"WING ALONE"`` (printed after their BUILD static pages)
    and ``"WING-BODY"`` (after the WING-BODY static page). ``common(config)``
    gives a page's configuration, caseid, condition and reference. The
    combination is DNPAWB's (``dynamic_wing_body.wing_body_dynamic``) from
    the body's DYNBOD and the wing's SUBPAW/SUBRYW results (the wing with
    the body present); where a part is not covered, a note page."""
    out: dict[str, list[Page]] = {"before": [], "BODY ALONE": [], "WING ALONE": [],
                                  "WING-BODY": []}
    try:
        body_d = body_derivatives(case, body, point, flight, ref, body_result)
        wing_d = surface_derivatives(case, flight, "WING ALONE", point, planform, data, ref,
                                     wing_result, with_body=True)
    except NOT_COVERED as exc:
        out["WING-BODY"] = [note_page("WING-BODY", point, exc)]
        return out
    k_wb, k_bw = _wing_body_factors(case)
    combined = wing_body_dynamic(wing_d, body_d, k_wing_body=k_wb, k_body_wing=k_bw,
                                 transonic=flight.regime(point.mach) == "transonic")
    out["before"] = warning_pages(body_d)
    out["BODY ALONE"] = [dynamic_page(body_d, flight, case.deriv, common("BODY ALONE"))]
    out["WING ALONE"] = [dynamic_page(wing_d, flight, case.deriv, common("WING ALONE"))]
    out["WING-BODY"] = [dynamic_page(combined, flight, case.deriv, common("WING-BODY"))]
    return out


# configuration -> combine_lateral's code
COMBINATIONS = {"BODY-HORIZONTAL TAIL": "BH", "BODY-VERTICAL TAIL": "BV",
                "WING-BODY-HORIZONTAL TAIL": "WBH", "WING-BODY-VERTICAL TAIL": "WBV",
                "WING-BODY-VERTICAL TAIL-HORIZONTAL TAIL": "WBHV"}


def vertical_tail_derivatives(case, flight, point, planform, result, ref):
    """The vertical tail's ``DynamicDerivatives`` (SUBWBT, CLRDER) from its
    static side-force slope CYB at the first angle of attack [1/deg, on
    SREF] and its levers (XV, ZV, VERTUP); ``planform`` the tail's
    ``Planform`` (``vertical=True``). CLP and CLR are NDM behind a wing of
    negative exposed quarter-chord sweep."""
    lever, height = tail_levers(planform, x_tail=_number(case, "SYNTHS", "XV", 0.0),
                                z_tail=_number(case, "SYNTHS", "ZV", 0.0), xcg=ref["XCG"],
                                zcg=ref["ZCG"],
                                upright=bool(case.get("SYNTHS", "VERTUP", True)))
    forward = False
    if case.has("WGPLNF"):
        wing = Planform.from_namelist(dict(case.namelists["WGPLNF"]))
        forward = wing.sweep_deg(0.25, "exposed") < 0.0
    return vertical_tail_dynamic(alpha_deg=flight.alpha_deg,
                                 side_force_slope=_first(result, "CYB"), lever=lever,
                                 height=height, blref=ref["BLREF"], wing_forward_swept=forward,
                                 regime=flight.regime(point.mach))


def combination_derivatives(config: str, parts: dict, *, tail_body_factors=None,
                            tail_pitch: dict | None = None):
    """A tail combination's ``DynamicDerivatives`` from its components'
    (``parts``: "B" body, "WB" wing-body, "H" horizontal tail, "V" vertical
    tail, each over the same alpha, per degree):

    * pitching and acceleration: BODY-HORIZONTAL TAIL (CLRDER) the tail in
      the wing's place of DNPAWB with ``tail_body_factors`` = (K_H(B),
      K_B(H)); BODY-VERTICAL TAIL the body's; WING-BODY-VERTICAL TAIL the
      wing-body's; WING-BODY-HORIZONTAL TAIL and WING-BODY-VERTICAL
      TAIL-HORIZONTAL TAIL DNPWBT's (``dynamic_wing_body.
      horizontal_tail_pitch`` with the keyword arguments ``tail_pitch``:
      cla_tail, k_tail_body, k_body_tail, dynamic_pressure_ratio,
      downwash_slope, tail_arm, cbarr, wing_semi_span, tail_semi_span);
    * rolling and yawing: ``dynamic_wing_body.combine_lateral``.
    Checked against gen_wbhv_003..006's printed pages (tests/engine/
    test_dynamic_combinations.py)."""
    code = COMBINATIONS[config]
    if code == "BH":
        if tail_body_factors is None:
            raise ValueError("BODY-HORIZONTAL TAIL needs tail_body_factors (K_H(B), K_B(H))")
        pitch = wing_body_dynamic(parts["H"], parts["B"], k_wing_body=tail_body_factors[0],
                                  k_body_wing=tail_body_factors[1])
    elif code in ("BV", "WBV"):
        pitch = parts["B" if code == "BV" else "WB"]
    else:
        if tail_pitch is None:
            raise UnsupportedConfiguration(f"{config}: the tail's pitching inputs (DNPWBT) "
                                           "are not given")
        pitch = horizontal_tail_pitch(parts["WB"], **tail_pitch)
    columns = {k: pitch.columns[k] for k in PITCH_ACCEL if k in pitch.columns}
    columns.update(combine_lateral(code, wing_body=parts.get("WB"), body=parts.get("B"),
                                   horizontal=parts.get("H"), vertical=parts.get("V")))
    alpha = (parts.get("WB") or parts.get("B")).alpha_deg
    missing = tuple(k for k in DYNAMIC_COLUMNS[1:] if k not in columns)
    return DynamicDerivatives(alpha, columns, missing=missing)


def tail_combination_dynamic(config: str, point, flight, deriv: str, common: dict, parts: dict,
                             *, notes=(), **inputs) -> list[Page]:
    """[the dynamic page of a configuration with tails] at one point, or [a
    note page] where our methods stop. For the integrator, after the
    static page of ``config`` in engine.vertical / engine.wing_body_tail::

        from datcom_py.engine import dynamic
        if case.damp:
            v = dynamic.vertical_tail_derivatives(case, flight, point, vt_planform,
                                                  vt_result, ref)   # VERTICAL TAIL page:
            pages.append(dynamic.dynamic_page(v, flight, case.deriv, common))
            pages += dynamic.tail_combination_dynamic(
                "WING-BODY-HORIZONTAL TAIL", point, flight, case.deriv, common,
                {"WB": wb, "H": h, "V": v}, tail_pitch={...})

    with the components' results from ``body_derivatives``,
    ``surface_derivatives`` (wing, horizontal tail), DNPAWB's wing-body
    (``dynamic_wing_body.wing_body_dynamic``) and
    ``vertical_tail_derivatives``; ``inputs`` those of
    ``combination_derivatives``; ``notes`` HEADR's lines under a
    wing-body-horizontal-tail table (``report.dynamic.COMBINATION_NOTES``)."""
    try:
        result = combination_derivatives(config, parts, **inputs)
    except NOT_COVERED as exc:
        return [note_page(config, point, exc)]
    return [dynamic_page(result, flight, deriv, common, notes=notes)]


def vertical_tail_alone_dynamic(case, flight, point, result, ref, common,
                                clp_side_force_slope: float | None = None) -> list[Page]:
    """[the DYNAMIC DERIVATIVES page of a vertical tail alone] at one point
    (printed right after its static page, before its PART or transonic
    auxiliary page), or [a note page] above TSMACH. The Fortran runs no
    pitching or acceleration method without a wing (CLQ ... CMAD NDM on
    the first row), prints CYP, CNP, CNR NDM on every row and leaves the
    lever arms l_p, z_p of CLRDER's CLP and CLR at their never-computed
    marker 1.0E-30 (M29O35 does not run without a body), so CLP and CLR
    are those of ``dynamic_vertical.vertical_tail_dynamic`` with both levers
    1.0E-30 and the static page's CYB (``result.cyb``): numbers near 1E-34.
    At a transonic point every column prints NDM. The ventral fin's page
    after the vertical tail's takes CLR from the fin's CYB but CLP from
    the tail's (``clp_side_force_slope``: the Fortran's CLP left from the
    tail's page). Checked with the Fortran on
    fixtures/dcm/vtail/vtail_damp_001..004."""
    n = len(flight.alpha_deg)
    regime = flight.regime(point.mach)
    try:
        derivatives = vertical_tail_dynamic(alpha_deg=flight.alpha_deg,
                                            side_force_slope=float(result.cyb), lever=UNUSED,
                                            height=UNUSED, blref=ref["BLREF"], regime=regime)
        if clp_side_force_slope is not None:
            tail = vertical_tail_dynamic(alpha_deg=flight.alpha_deg,
                                         side_force_slope=float(clp_side_force_slope),
                                         lever=UNUSED, height=UNUSED, blref=ref["BLREF"],
                                         regime=regime)
    except NOT_COVERED as exc:
        return [note_page(common.get("configuration", "VERTICAL TAIL"), point, exc)]
    every_ndm = (np.full(n, np.nan), np.full(n, int(Flag.NDM)))
    columns = dict(derivatives.columns)
    if clp_side_force_slope is not None:
        columns["CLP"] = tail.columns["CLP"]
    for name in ("CLQ", "CMQ", "CLAD", "CMAD"):
        columns[name] = first_row_column(n, None, flag=Flag.NDM)
    for name in ("CYP", "CNP", "CNR") + (("CLP", "CLR") if regime == "transonic" else ()):
        columns[name] = every_ndm
    return [dynamic_page(replace(derivatives, columns=columns), flight, case.deriv, common)]
