"""The DYNAMIC DERIVATIVES pages of a BUILD case (DAMP card): after each
static page ``engine.build`` computes, the dynamic page of the same
configuration and flight point, or a marked note page where our methods stop.

Reference: the Fortran's overlay 43 (lkampoli/DATCOM DIGITAL/datcom.f:
DYNBOD, SUBPAW/SUBPAH, SUBRYW/SUBHYW, CLRDER, DNPAWB, DNPWBT, SUBWBT) and
HEADR, which prints each configuration's dynamic page right after its
static page (order checked on ``shared/oracle-gen/gen_wbhv_003``
``datcom.out``: BODY ALONE, WING ALONE, HORIZONTAL TAIL, VERTICAL TAIL,
WING-BODY, ... each static page followed by its dynamic page). The methods
and their inputs are ``engine.dynamic``'s; this module only gathers the
components' derivatives once per flight point (``Build.once``) so the
combinations reuse them.
"""

from __future__ import annotations

from types import SimpleNamespace

import numpy as np

from datcom_py.engine import wing_body_tail as wbt
from datcom_py.engine.components import vertical_tail_page
from datcom_py.engine.dynamic import (NOT_COVERED, RAD, _first, _wing_body_factors, body_derivatives,
                                      combination_derivatives, dynamic_page, note_page, surface_derivatives,
                                      tail_without_wing, vertical_tail_derivatives, warning_pages)
from datcom_py.engine.inputs import number as _number
from datcom_py.errors import UnsupportedConfiguration
from datcom_py.geometry.planform import Planform
from datcom_py.methods.classical.dynamic_wing_body import wing_body_dynamic
from datcom_py.methods.classical.wing_body_lift import interference_factors
from datcom_py.results import Flag, Page

# configuration -> the code of its derivatives
CODES = {"BODY ALONE": "B", "WING ALONE": "W", "HORIZONTAL TAIL": "H", "VERTICAL TAIL": "V",
         "WING-BODY": "WB", "BODY-HORIZONTAL TAIL": "BH", "BODY-VERTICAL TAIL": "BV",
         "WING-BODY-HORIZONTAL TAIL": "WBH", "WING-BODY-VERTICAL TAIL": "WBV",
         "WING-BODY-VERTICAL TAIL-HORIZONTAL TAIL": "WBHV", "WING-BODY-VERTICAL TAIL-VENTRAL FIN": "WBVF"}


def _key(point) -> str:
    return f"{point.mach}@{point.altitude}@{point.reynolds_per_ft}"


def _body(build, point):
    return body_derivatives(build.case, build.body(), point, build.flight, build.reference(),
                            build.body_result(point))


def _surface(config: str):
    def make(build, point):
        _, planform, data, _, _ = build.surface_setup(config)
        result = build.surface_result(config, point)
        return surface_derivatives(build.case, build.flight, config, point, planform, data,
                                   build.reference(), result, with_body=build.case.has("BODY"))
    return make


def _horizontal_page(build, point):
    """The horizontal tail's derivatives as its page prints them (without a
    wing the Fortran skips its pitching overlay: ``tail_without_wing``)."""
    result = derivatives(build, "H", point)
    if build.case.has("WGPLNF"):
        return result
    return tail_without_wing(result, len(build.flight.alpha_deg))


def _wing_body(build, point):
    """DNPAWB's combination of the body's and the wing's derivatives."""
    k_wb, k_bw = _wing_body_factors(build.case)
    return wing_body_dynamic(derivatives(build, "W", point), derivatives(build, "B", point),
                             k_wing_body=k_wb, k_body_wing=k_bw,
                             transonic=build.flight.regime(point.mach) == "transonic")


def _vertical(build, point):
    """SUBWBT/CLRDER from the vertical tail's static CYB at the first angle
    of attack: the VERTICAL TAIL page's (engine.vertical, cached), per degree."""
    page = vertical_tail_page(build, point)[0]
    cell = page.blocks[0].column("CYB")[0]
    if cell.flag is not Flag.VALUE:
        raise UnsupportedConfiguration("the vertical tail's static CYB has no value")
    cyb = cell.value / (RAD if build.case.deriv == "RAD" else 1.0)
    planform = build.once("VTPLNF planform", lambda: Planform.from_namelist(
        dict(build.case.namelists["VTPLNF"]), vertical=True))
    result = SimpleNamespace(columns={"CYB": (np.array([cyb]), np.array([int(Flag.VALUE)]))})
    return vertical_tail_derivatives(build.case, build.flight, point, planform, result,
                                     build.reference())


def _tail_factors(case) -> tuple[float, float]:
    """K_H(B), K_B(H) of Fig. 4.3.1.2-10 at the horizontal tail's d/b =
    (SSPN - SSPNE)/SSPN (the tail in the wing's place of DNPAWB)."""
    semispan, exposed = _number(case, "HTPLNF", "SSPN"), _number(case, "HTPLNF", "SSPNE")
    f = interference_factors(body_diameter=2.0 * (semispan - exposed), semispan=semispan)
    return f.k_wing_body, f.k_body_wing


def _tail_pitch(build, point) -> dict:
    """DNPWBT's subsonic inputs (lkampoli/DATCOM DIGITAL/datcom.f, routine
    DNPWBT): CLAH = HT(101), the horizontal tail alone's first CLA [1/deg]
    (moments about the CG, ``wing_body_tail.horizontal_tail_result``); KHB,
    KBH = WBT(1), WBT(2), the tail's K_H(B), K_B(H); GOGOO, DEDA = DWASH(I),
    DWASH(I+40), the downwash table's Q/QINF and D(EPSLON)/D(ALPHA)
    (``wing_body_tail.downwash_columns``); DXAC = BD(63), the CG minus the
    tail's a.c. (``wing_body_tail.tail_geometry``'s arm) [ft]; SBW/BH, the
    wing and tail semi-spans."""
    case, flight = build.case, build.flight
    config = "WING-BODY-HORIZONTAL TAIL"
    tails = build.once(f"{config} setup", lambda: wbt.setup(case, flight, config))[1]
    ref = tails.wing_body[3]
    tail, data = tails.horizontal[:2]
    tail_result = wbt.horizontal_tail_result(case, flight, point, tails, ref)
    wing_result = build.surface_result("WING ALONE", point)
    down = wbt.downwash_columns(case, flight, point, tails, wing_result, ref)
    geometry = wbt.tail_geometry(case, tail, data(point), tail_result, ref, point.mach,
                                 tails.wing_body[0].nose_x)
    k_tail_body, k_body_tail = _tail_factors(case)
    return dict(cla_tail=_first(tail_result, "CLA"), k_tail_body=k_tail_body, k_body_tail=k_body_tail,
                dynamic_pressure_ratio=down["Q/QINF"][0], downwash_slope=down["D(EPSLON)/D(ALPHA)"][0],
                tail_arm=geometry.arm, cbarr=ref["CBARR"], wing_semi_span=tails.wing_body[1].semi_span,
                tail_semi_span=tail.semi_span)


def _combination(config: str):
    """A tail combination's derivatives (``dynamic.combination_derivatives``)
    from its components'. WING-BODY-VERTICAL TAIL-VENTRAL FIN takes the
    wing-body-vertical tail's: a fin without its own section has no
    side-force slope (VFIN(21) unset, see ``wing_body_tail._ventral_fin``),
    so SUBWBT/CLRDER add nothing for it (checked on
    shared/oracle/openpost__for005 cases 2 and 3: every cell)."""
    def make(build, point):
        if build.flight.regime(point.mach) != "subsonic":
            raise UnsupportedConfiguration(f"{build.flight.regime(point.mach)} tail-combination "
                                           "dynamic derivatives are not implemented yet")
        letters = {"BODY-HORIZONTAL TAIL": ("B", "H"), "BODY-VERTICAL TAIL": ("B", "V"),
                   "WING-BODY-HORIZONTAL TAIL": ("WB", "H"), "WING-BODY-VERTICAL TAIL": ("WB", "V"),
                   "WING-BODY-VERTICAL TAIL-HORIZONTAL TAIL": ("WB", "H", "V"),
                   "WING-BODY-VERTICAL TAIL-VENTRAL FIN": ("WB", "V")}[config]
        parts = {k: derivatives(build, k, point) for k in letters}
        factors = _tail_factors(build.case) if config == "BODY-HORIZONTAL TAIL" else None
        pitch = _tail_pitch(build, point) if "H" in letters and "WB" in letters else None
        method = "WING-BODY-VERTICAL TAIL" if "VENTRAL" in config else config
        return combination_derivatives(method, parts, tail_body_factors=factors, tail_pitch=pitch)
    return make


MAKERS = {"B": _body, "W": _surface("WING ALONE"), "H": _surface("HORIZONTAL TAIL"),
          "V": _vertical, "WB": _wing_body,
          **{code: _combination(config) for config, code in CODES.items() if len(code) > 1
             and code != "WB"}}


def derivatives(build, code: str, point):
    """The ``DynamicDerivatives`` of configuration ``code`` at ``point``,
    made once per case and point (an error raised again as
    ``UnsupportedConfiguration``)."""
    return build.once(f"dynamic {code}@{_key(point)}", lambda: MAKERS[code](build, point))


def dynamic_pages(build, config: str, point, common: dict) -> list[Page]:
    """[the dynamic page of ``config`` at ``point``] (``common`` its static
    page's configuration, caseid, condition, reference), or [a marked note
    page] where our methods stop; [] without a DAMP card."""
    if not build.case.damp:
        return []
    code = CODES.get(config)
    try:
        if code is None:
            raise UnsupportedConfiguration("no dynamic-derivative method for this configuration yet")
        result = _horizontal_page(build, point) if code == "H" else derivatives(build, code, point)
    except NOT_COVERED as exc:
        return [note_page(config, point, exc)]
    return [dynamic_page(result, build.flight, build.case.deriv, common)]


def body_warning_pages(build, point) -> list[Page]:
    """DYNBOD's warnings, printed before the point's first page."""
    if not (build.case.damp and build.case.has("BODY")):
        return []
    try:
        return warning_pages(derivatives(build, "B", point))
    except NOT_COVERED:
        return []
