"""Wing-body-tail configurations at subsonic Mach numbers: WING-BODY-
HORIZONTAL TAIL, WING-BODY-VERTICAL TAIL, WING-BODY-VERTICAL TAIL-
HORIZONTAL TAIL and WING-BODY-VERTICAL TAIL-VENTRAL FIN (a fin without
its own section); for BUILD's component pages ``configuration_columns``,
``body_vertical_tail_columns`` and ``body_horizontal_tail_columns``. Per
flight point the body-alone, wing-alone and wing-body
results (``engine.wing_body``), the horizontal tail alone (the wing methods'
tail variant, moments about the CG as the Fortran takes them once the deck
has a wing), the downwash at the tail (``methods.classical.downwash``), the
vertical tail in sideslip (``methods.classical.tail_vertical``) and the
build-up (``methods.classical.wing_body_tail``): the configuration's static
page with the downwash table below it when there is a horizontal tail.

Reference: the Fortran's subsonic executive (lkampoli/DATCOM DIGITAL/
datcom.f: WBAERO, M09O11 with DWASH and DYPRLS, WBTAIL, SUBLAT, VTDRAG,
CNCA). Page layout checked on ``shared/oracle-gen/gen_wbhv_*`` (section
pages of the wing, horizontal tail and vertical tail first, then per Mach
number the configuration page with its downwash table). A point beyond
the subsonic regime gets its marked error page. BUILD's component pages,
PART's auxiliary pages and TRIM's pages are not made here: a marked note
says so. With DAMP, the configuration's DYNAMIC DERIVATIVES page follows
its static page (``engine.build_dynamic``, as in a BUILD deck), or a
marked note where the dynamic methods stop.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from datcom_py.errors import NoMethod, UnsupportedConfiguration
from datcom_py.results import Block, Cell, Flag, Note, Page

# configuration -> (horizontal tail, vertical tail)
CONFIGURATIONS = {
    "WING-BODY-HORIZONTAL TAIL": (True, False),
    "WING-BODY-VERTICAL TAIL": (False, True),
    "WING-BODY-VERTICAL TAIL-HORIZONTAL TAIL": (True, True),
    "WING-BODY-VERTICAL TAIL-VENTRAL FIN": (False, True),
}
TAIL_NAMELISTS = frozenset({"HTPLNF", "HTSCHR", "VTPLNF", "VTSCHR", "VFPLNF"})
DOWNWASH_COLUMNS = ("ALPHA", "Q/QINF", "EPSLON", "D(EPSLON)/D(ALPHA)")
BUILD_NOTE = Note("BUILD: COMPONENT PAGES OF THE WING-BODY-TAIL CONFIGURATION", verb="NOT PRINTED")
PART_NOTE = Note("PART: AUXILIARY PAGES OF THE WING-BODY-TAIL CONFIGURATION", verb="NOT PRINTED")
TRIM_NOTE = Note("TRIM: WING-BODY-TAIL TRIM PAGES", verb="NOT PRINTED")
FLAP_NOTE = Note("SYMFLP: WING-BODY-TAIL FLAP PAGES", verb="NOT PRINTED")


def _value(case, namelist, name, default=0.0):
    value = case.get(namelist, name)
    if isinstance(value, tuple):
        value = value[0] if value else None
    if value is None or (isinstance(value, float) and math.isnan(value)):
        return default
    if isinstance(value, bool):
        return value
    return float(value)


@dataclass(frozen=True)
class TailSetup:
    """What every flight point shares: the wing-body setup of
    ``engine.wing_body.wing_body_setup``, the horizontal tail (planform,
    point -> section data, drag options) and the vertical tail (planform,
    point -> section data), None where the deck has none; ``with_horizontal``:
    the configuration includes the horizontal tail (the deck's tail still
    end-plates the vertical tail when it does not, as in the Fortran);
    ``clamo`` the wing section slope of the downwash's Mach-0 pass
    (``transonic_section_slope``)."""

    wing_body: tuple
    wing_options: dict
    horizontal: tuple | None
    vertical: tuple | None
    with_horizontal: bool = True
    clamo: float | None = None
    ventral: object | None = None


def downwash_method(case, wing_semispan: float, tail_semispan: float) -> int:
    """The Fortran's downwash method (WGSCHR DWASH, routine CHECK): 1 the
    conventional aft tail of §4.4.1, 2 and 3 the methods for a forward
    surface or a tail spanning about as much as the wing (canard). Unset,
    it is 3 when the span ratio SSPN_wing/SSPN_tail is below 1.5, else 1;
    method 2 turns 3 below a ratio of 1.25 and 1 above 3.6, method 1 turns
    3 at a ratio up to 1.0 and method 3 turns 1 above 1.5."""
    ratio = wing_semispan / tail_semispan
    given = case.get("WGSCHR", "DWASH")
    if isinstance(given, tuple):
        given = given[0] if given else None
    dwash = None if given is None or (isinstance(given, float) and math.isnan(given)) else float(given)
    if dwash is None and ratio < 1.5:
        dwash = 3.0
    method = 1 if dwash is None or dwash <= 1.5 else (3 if dwash >= 2.5 else 2)
    if method == 2:
        method = 3 if ratio < 1.25 else (1 if ratio > 3.60 else 2)
    if method == 1 and ratio <= 1.0:
        method = 3
    if method == 3 and ratio > 1.5:
        method = 1
    return method


def setup(case, flight, config: str) -> tuple[list[Page], TailSetup]:
    """Section pages (wing, horizontal tail, vertical tail) and the shared setup."""
    from datcom_py.engine import surface
    from datcom_py.engine.wing_body import PLAIN_NAMELISTS, wing_body_setup
    from datcom_py.geometry.planform import Planform

    with_h, with_v = CONFIGURATIONS[config]
    pages, options, wb = wing_body_setup(case, flight, PLAIN_NAMELISTS | TAIL_NAMELISTS, two_panel=False)
    horizontal = vertical = None
    if case.has("HTPLNF"):
        h_pages, planform, data, _, h_options = surface.surface_setup(case, flight, "HORIZONTAL TAIL")
        if planform.kind != "straight":
            raise UnsupportedConfiguration(f"a {planform.kind} horizontal tail is not implemented yet")
        method = downwash_method(case, wb[1].semi_span, planform.semi_span)
        if with_h and method != 1:
            raise UnsupportedConfiguration(f"downwash method {method} (canard or a tail spanning about as "
                                           "much as the wing: WBTAIL's canard branch) is not implemented yet")
        pages += h_pages
        horizontal = (planform, data, h_options)
    if with_v:
        if case.has("TVTPAN"):
            raise UnsupportedConfiguration("twin vertical panels (TVTPAN) are not implemented yet")
        planform = Planform.from_namelist(dict(case.namelists["VTPLNF"]), vertical=True)
        if planform.kind != "straight":
            raise UnsupportedConfiguration(f"a {planform.kind} vertical tail is not implemented yet")
        v_pages, data = surface.theory_sections(case, planform, flight, "VTSCHR", "V", "VERTICAL TAIL")
        pages += v_pages
        vertical = (planform, data)
    clamo = transonic_section_slope(case, flight) if horizontal is not None else None
    return pages, TailSetup(wb, options, horizontal, vertical, with_h, clamo, _ventral_fin(case))


def _ventral_fin(case):
    """The ventral fin's planform for its zero-lift drag, or None. ERRATA
    (XNAM20): the Fortran gives the fin the vertical tail's SAVSI/SAVSO.
    A fin without a section (no F card, no $VFSCHR) has no section
    lift-curve slope (VFIN(21) unset), so SUBLAT's fin pass gives it no
    sideslip derivatives (printed sums: the wing-body and vertical tail
    only, checked on shared/oracle/openpost__for005); a fin with a section
    takes the pass with the horizontal tail as its wing, not implemented."""
    from datcom_py.geometry.planform import Planform

    if not case.has("VFPLNF"):
        return None
    if case.has("VFSCHR") or any(s.component == "F" for s in case.sections):
        raise UnsupportedConfiguration("a ventral fin with a section (its sideslip pass, SUBLAT with the "
                                       "horizontal tail as the wing) is not implemented yet")
    values = dict(case.namelists["VFPLNF"])
    for name in ("SAVSI", "SAVSO"):
        given = case.get("VTPLNF", name)
        if given is not None:
            values[name] = given
        else:
            values.pop(name, None)
    return Planform.from_namelist(values, vertical=True)


def ventral_fin_component(case, point, tails: TailSetup, ref, count: int):
    """The ventral fin of a deck without its section: CD0 of §4.1.5.1 on the
    fin planform with zero thickness (VTDRAG's fin pass, VFIN(16) unset) and
    no sideslip derivatives (see ``_ventral_fin``)."""
    from datcom_py.methods.classical.wing_body_tail import Component
    from datcom_py.methods.classical.wing_drag import zero_lift_drag

    roughness = _value(case, "OPTINS", "ROUGFC", None)
    options = {"roughness_in": roughness} if roughness and roughness > 1e-10 else {}
    cd0 = zero_lift_drag(tails.ventral, mach=point.mach, reynolds_per_ft=point.reynolds_per_ft, thickness_ratio=0.0,
                         thickness_station=0.0, sref=ref["SREF"], **options).cd0
    return Component(cd=np.array([cd0]), cyb=0.0, cnb=0.0, clb=np.zeros(count))


def horizontal_tail_result(case, flight, point, tails: TailSetup, ref):
    """The horizontal tail alone at one point (on SREF/CBARR/BLREF), its
    moment about XCG: with a wing in the deck the Fortran sets the tail's
    moment reference AHT(173) from XCG (SYNDIM)."""
    from datcom_py.methods.classical.wing import wing_alone

    planform, data, options = tails.horizontal
    if flight.regime(point.mach) != "subsonic":
        raise UnsupportedConfiguration(f"{flight.regime(point.mach)} horizontal-tail methods are not implemented yet")
    return wing_alone(planform, data(point), mach=point.mach, reynolds_per_ft=point.reynolds_per_ft,
                      alpha_deg=flight.alpha_deg, sref=ref["SREF"], cbarr=ref["CBARR"], blref=ref["BLREF"],
                      xcg=ref["XCG"], zcg=ref["ZCG"], xw=_value(case, "SYNTHS", "XH"),
                      incidence_deg=_value(case, "SYNTHS", "ALIH"), subsonic_limit=flight.stmach,
                      surface="horizontal tail", with_body=True, **options)


def _values(result, name):
    values, flags = result.columns[name]
    return np.where(np.asarray(flags) == int(Flag.VALUE), np.asarray(values, float), np.nan)


def _wing_body_ac_height(case, wing, section, mach: float) -> float:
    """BD(70): height of the wing a.c. above the CG, ZW - XW tan(i_W) -
    x_ac sin(i_W) - ZCG with x_ac = C(6) A(10) behind the exposed root
    leading edge (Fortran overlay M15O17 set-up, after CMALPH)."""
    from datcom_py.methods.classical.wing_moment import aerodynamic_center

    incidence = math.radians(_value(case, "SYNTHS", "ALIW"))
    xac = aerodynamic_center(wing, section_xac=section.xac, mach=mach,
                             section_lift_slope=section.lift_slope_per_deg) * wing.chord_root_exposed
    return (_value(case, "SYNTHS", "ZW") - _value(case, "SYNTHS", "XW") * math.tan(incidence)
            - xac * math.sin(incidence) - _value(case, "SYNTHS", "ZCG"))


def tail_geometry(case, tail, section, tail_result, ref, mach: float, nose_x: float = 0.0):
    """``HorizontalTailGeometry`` of the tail from its planform, SYNTHS and
    the tail-alone result (zero-lift angle BHT(49), CM0 BHT(47)); the a.c.
    from CMALPH's C(6) times the exposed root chord (CHT(6) AHT(10)); the
    body-vortex station from the nose (``nose_x`` the body's first X, which
    the Fortran's CONV subtracts from every station)."""
    from datcom_py.methods.classical.tail_horizontal import HorizontalTailGeometry, tail_arms
    from datcom_py.methods.classical.wing_moment import aerodynamic_center

    xh = _value(case, "SYNTHS", "XH")
    xac = aerodynamic_center(tail, section_xac=section.xac, mach=mach,
                             section_lift_slope=section.lift_slope_per_deg) * tail.chord_root_exposed
    arm, height = tail_arms(xcg=ref["XCG"], zcg=ref["ZCG"], xh=xh, zh=_value(case, "SYNTHS", "ZH"),
                            semispan=tail.semi_span, exposed_semispan=tail.semi_span_exposed,
                            tan_le_sweep=tail.tan_sweep(0.0, "inboard"), ac_behind_exposed_root_le=xac)
    return HorizontalTailGeometry(
        semispan=tail.semi_span, exposed_semispan=tail.semi_span_exposed, arm=arm, height=height,
        x_quarter_mac=xh - nose_x + tail.x_mac_quarter_chord, exposed_taper=tail.taper_exposed,
        incidence_deg=_value(case, "SYNTHS", "ALIH"), zero_lift_alpha_deg=float(tail_result.scalars["ALPHA0"]),
        cm0=float(tail_result.scalars.get("CM0", 0.0)))


def transonic_section_slope(case, flight) -> float | None:
    """CLAMO, the wing section's Mach-0 lift-curve slope [1/deg] that
    CLMCH0 takes for its Mach-0 pass when the case has a transonic Mach
    number (the Fortran's case flag TRANSN; else it takes the first Mach
    number's slope): the deck's WGSCHR CLAMO, else the section module's
    "MACH ZERO LIFT-CURVE-SLOPE" (SECO: WGIN(69) = CLA0). None when the
    case has no transonic point."""
    from datcom_py.engine.surface import deck_section
    from datcom_py.methods.classical.section import section_characteristics

    if not any(flight.regime(p.mach) == "transonic" for p in flight.points):
        return None
    given = _value(case, "WGSCHR", "CLAMO", None)
    if given is not None:
        return given
    if not any(s.component == "W" for s in case.sections) and "XCORD" not in case.namelists.get("WGSCHR", {}):
        raise UnsupportedConfiguration("downwash of a transonic case with $WGSCHR characteristics needs CLAMO")
    return float(section_characteristics(deck_section(case, "WGSCHR", "W"), machs=[]).lift_slope_m0)


def mach_zero_alpha_clmax(planform, section, sref: float, clamo: float | None = None) -> tuple[float, float]:
    """(A(127), A(126)): the wing's angle of CLmax and zero-lift angle from
    its Mach-0 run (the Fortran
    stores B(43) of CLMCH0's M = 0 pass, with the Mach-0 section
    ``section.mach_zero``: the first Mach number's section slope, or
    ``clamo`` in a case with a transonic Mach number, and CLMAXL, the last
    Mach number's section clmax), Figs. 4.1.3.4-21 to -25 through
    ``wing_lift_nonlinear.maximum_lift`` [deg]. Checked with the Fortran on
    gen_wbhv_002 (A(127) = 23.5085 with its transonic Mach, 21.2241 with
    M 0.4 alone)."""
    from datcom_py.methods.classical.wing_lift import lift_curve_slope, zero_lift_angle
    from datcom_py.methods.classical.wing_lift_nonlinear import maximum_lift

    low = section.mach_zero or section
    section_slope = low.lift_slope_per_deg if clamo is None else clamo
    slope = lift_curve_slope(planform, section_lift_slope=section_slope, mach=0.0, sref=sref)
    alpha0 = zero_lift_angle(planform, section_zero_lift_deg=low.zero_lift_deg, mach=0.0, cambered=low.cambered,
                             thickness_ratio=low.thickness_ratio)
    maximum = maximum_lift(planform, section_cl_max=low.cl_max, lift_slope_per_deg=slope, zero_lift_deg=alpha0,
                           delta_y=low.delta_y, thickness_station=low.thickness_station, mach=0.0, sref=sref)
    return float(maximum.alpha_cl_max_deg), float(alpha0)


def downwash_columns(case, flight, point, tails: TailSetup, wing_result, ref):
    """Q/QINF, EPSLON, D(EPSLON)/D(ALPHA) at the horizontal tail (§4.4.1,
    Fortran DWASH/DYPRLS) from the wing-alone result: its CL at the wing's
    angles, zero-lift angle B(49) (where the integration starts), CD0
    B(46); K_W(B) of Fig. 4.3.1.2-10; the body-alpha correction BD(77) is
    the wing incidence; alpha at CLmax A(127) and the zero-lift angle A(126)
    from the Mach-0 pass (``mach_zero_alpha_clmax``)."""
    from datcom_py.methods.classical.downwash import downwash
    from datcom_py.methods.classical.downwash_geometry import downwash_wing, tail_position
    from datcom_py.methods.classical.wing_body_lift import interference_factors

    _, wing, data = tails.wing_body[:3]
    tail = tails.horizontal[0]
    aliw = _value(case, "SYNTHS", "ALIW")
    hinge = _value(case, "SYNTHS", "HINAX", None)
    position = tail_position(wing, tail, xw=_value(case, "SYNTHS", "XW"), zw=_value(case, "SYNTHS", "ZW"),
                             xh=_value(case, "SYNTHS", "XH"), zh=_value(case, "SYNTHS", "ZH"),
                             wing_incidence_deg=aliw, tail_incidence_deg=_value(case, "SYNTHS", "ALIH"),
                             tail_hinge_x=hinge)
    dw_wing = downwash_wing(wing, leading_edge_sharpness=data(point).delta_y,
                            zero_lift_drag=float(wing_result.scalars["CD0"]))
    factors = interference_factors(body_diameter=2.0 * (wing.semi_span - wing.semi_span_exposed),
                                   semispan=wing.semi_span, incidence_deg=aliw)
    clmax_alpha, alpha0 = mach_zero_alpha_clmax(wing, data(point), ref["SREF"], tails.clamo)
    result = downwash(dw_wing, position, mach=point.mach, alpha_deg=flight.alpha_deg,
                      wing_cl=_values(wing_result, "CL"), alpha_zero_lift_deg=alpha0,
                      alpha_clmax_deg=clmax_alpha, integration_start_deg=float(wing_result.scalars["ALPHA0"]),
                      reference_area=ref["SREF"], wing_body_lift_ratio=factors.k_wing_body,
                      body_alpha_correction_deg=aliw, wing_incidence_deg=aliw)
    return result.columns


def _body_depth(body) -> float:
    """STB(59): the body's largest depth, 2 r_max (ZU - ZL for a cambered
    body), Fortran SUBLAT set-up (overlay 29)."""
    if body.zu is not None and body.zl is not None:
        return float(np.max(np.asarray(body.zu, float) - np.asarray(body.zl, float)))
    return 2.0 * float(np.max(np.asarray(body.r, float)))


def _fin_on_tail(case, horizontal):
    """The horizontal tail as the vertical panel sees it (Fig. 5.3.1.1-22B/C):
    ZH lowered by the tail's incidence about its apex, the tail MAC
    quarter-chord station and its theoretical area (AHT(2) + AHT(119))."""
    from datcom_py.methods.classical.tail_vertical import HorizontalTailOnFin

    if horizontal is None:
        return None, None, None
    tail = horizontal[0]
    xh, zh, alih = (_value(case, "SYNTHS", n) for n in ("XH", "ZH", "ALIH"))
    offset = ((tail.semi_span - tail.semi_span_exposed) * tail.tan_sweep(0.0, "inboard")
              + tail.x_mac_exposed - tail.mac_exposed / 4.0)
    height = zh - offset * math.sin(math.radians(alih))
    return (lambda position: HorizontalTailOnFin(height=height, position=position,
                                                 area=tail.area_outboard + tail.area_inboard),
            xh + tail.x_mac_quarter_chord, zh)


def vertical_tail_component(case, point, tails: TailSetup, ref, alpha_deg):
    """The vertical tail's page values in the wing-body flow: CD0 (VTDRAG,
    §4.1.5.1 on the panel) and CY_beta, Cn_beta, Cl_beta(alpha) (§5.3.1.1-3,
    SUBLAT), as a ``wing_body_tail.Component``."""
    from datcom_py.methods.classical import tail_vertical as tv
    from datcom_py.methods.classical.wing_body_tail import Component
    from datcom_py.methods.classical.wing_drag import zero_lift_drag

    body, wing = tails.wing_body[:2]
    fin, data = tails.vertical
    section = data(point)
    on_fin, tail_x, zh = _fin_on_tail(case, tails.horizontal)
    place = tv.fin_placement(
        xcg=ref["XCG"], zcg=ref["ZCG"], xv=_value(case, "SYNTHS", "XV"),
        vertup=bool(_value(case, "SYNTHS", "VERTUP", True)), mac_le_x=fin.x_mac_leading_edge, mac=fin.mac,
        mac_z=fin.y_mac + _value(case, "SYNTHS", "ZV"), root_chord=fin.chord_root, tip_chord=fin.chord_tip,
        span=fin.semi_span, tan_le_sweep=fin.tan_sweep(0.0, "inboard"), tail_quarter_mac_x=tail_x, zh=zh)
    geometry = tv.VerticalTailGeometry(
        span=fin.semi_span, exposed_span=fin.semi_span_exposed, taper=fin.taper, aspect_ratio=fin.aspect_ratio,
        area=fin.area, tan_half_chord_sweep=math.tan(math.radians(fin.sweep_deg(0.5))), arm=place.arm,
        height=place.height)
    aliw = math.radians(_value(case, "SYNTHS", "ALIW"))
    wing_height = -_value(case, "SYNTHS", "ZW") + wing.chord_root / 4.0 * math.sin(aliw)  # STB(4)
    sidewash = tv.sidewash_factor(fin_area=fin.area, wing_area=wing.area,  # A(4)
                                  cos_quarter_chord_sweep=math.cos(math.radians(wing.sweep_deg(0.25))),
                                  wing_height_over_depth=wing_height / _body_depth(body),
                                  wing_aspect_ratio=wing.aspect_ratio)
    horizontal = on_fin(place.tail_position) if on_fin is not None else None
    cyb, cnb, clb = tv.vertical_tail_sideslip(alpha_deg, geometry=geometry, section_cla_per_deg=section.lift_slope_per_deg,
                                              mach=point.mach, sidewash=sidewash, sref=ref["SREF"], blref=ref["BLREF"],
                                              horizontal=horizontal)
    roughness = _value(case, "OPTINS", "ROUGFC", None)
    options = {"roughness_in": roughness} if roughness and roughness > 1e-10 else {}
    cd0 = zero_lift_drag(fin, mach=point.mach, reynolds_per_ft=point.reynolds_per_ft,
                         thickness_ratio=section.thickness_ratio, thickness_station=section.thickness_station,
                         sref=ref["SREF"], **options).cd0
    return Component(cd=np.array([cd0]), cyb=cyb, cnb=cnb, clb=np.asarray(clb, float))


def downwash_block(alpha_deg, alpha_given, columns) -> Block:
    """The downwash table as a result block (ALPHA and the three columns)."""
    rows = []
    for j, (alpha, given) in enumerate(zip(alpha_deg, alpha_given)):
        cells = [Cell.number(float(alpha)) if given else Cell.marker(Flag.NDM)]
        for name in DOWNWASH_COLUMNS[1:]:
            values, flags = columns[name]
            flag = Flag(int(flags[j]))
            cells.append(Cell.number(float(values[j])) if flag is Flag.VALUE else Cell.marker(flag))
        rows.append(tuple(cells))
    return Block("downwash", DOWNWASH_COLUMNS, rows)


def configuration_columns(case, flight, point, tails: TailSetup, body_point):
    """(configuration columns, downwash columns or None, columns not
    computed with the reason) of one subsonic flight point."""
    from datcom_py.engine import surface
    from datcom_py.engine.wing_body import wing_body_columns
    from datcom_py.methods.classical.wing_body_tail import Component, Downwash, wing_body_tail

    body, wing, data, ref = tails.wing_body[:4]
    numbers = tails.wing_body[6]
    body_result = body_point(case, body, point, flight, ref)
    wing_result = surface.surface_result(case, flight, "WING ALONE", point, wing, data, ref, tails.wing_options,
                                         with_body=True)
    wb_columns, missing = wing_body_columns(case, flight, point, wing_result, body_result, tails.wing_body)
    horizontal = washed = geometry = down = None
    if tails.horizontal is not None and tails.with_horizontal:
        tail_result = horizontal_tail_result(case, flight, point, tails, ref)
        horizontal = Component.from_columns(tail_result.columns)
        down = downwash_columns(case, flight, point, tails, wing_result, ref)
        washed = Downwash(*(np.asarray(down[n][0], float) for n in DOWNWASH_COLUMNS[1:]))
        geometry = tail_geometry(case, tails.horizontal[0], tails.horizontal[1](point), tail_result, ref, point.mach,
                                 body.nose_x)
        missing.update({k: f"horizontal tail {k}: {v}" for k, v in tail_result.missing.items()
                        if k in ("CYB", "CNB", "CLB")})
    vertical = None
    if tails.vertical is not None:
        vertical = vertical_tail_component(case, point, tails, ref, flight.alpha_deg)
    ventral = None
    if tails.ventral is not None:
        ventral = ventral_fin_component(case, point, tails, ref, len(flight.alpha_deg))
    result = wing_body_tail(
        Component.from_columns(wb_columns), horizontal, vertical, ventral, washed, alpha_deg=flight.alpha_deg,
        mach=point.mach, sref=ref["SREF"], cbarr=ref["CBARR"], blref=ref["BLREF"], xcg=ref["XCG"], zcg=ref["ZCG"],
        horizontal_geometry=geometry, body_max_radius=numbers.max_radius,
        wing_body_ac_height=_wing_body_ac_height(case, wing, data(point), point.mach))
    return result.columns, down, missing


def body_vertical_tail_columns(case, flight, point, tails: TailSetup, body_point):
    """The BODY-VERTICAL TAIL page columns of one subsonic point of a deck
    with a wing (its BUILD component page): the body-alone CL, CM and slopes,
    CD plus the vertical tail's CD0 (Fortran: BV = BODY + DVT(20)), CN, CA
    and XCP from them, and the sideslip derivatives of the body plus the
    vertical tail in the wing-body flow (BV(141) = BODY(141) + VT(141)).
    ``tails`` from ``setup`` with a vertical tail."""
    from datcom_py.methods.classical.wing_body_tail import Component, wing_body_tail

    body, ref = tails.wing_body[0], tails.wing_body[3]
    body_result = body_point(case, body, point, flight, ref)
    vertical = vertical_tail_component(case, point, tails, ref, flight.alpha_deg)
    result = wing_body_tail(Component.from_columns(body_result.columns), None, vertical, None, None,
                            alpha_deg=flight.alpha_deg, mach=point.mach, sref=ref["SREF"], cbarr=ref["CBARR"],
                            blref=ref["BLREF"], xcg=ref["XCG"], zcg=ref["ZCG"])
    return result.columns


def body_horizontal_tail_setup(case, flight):
    """The wing-body setup of ``engine.wing_body`` with the horizontal tail
    as the body's lifting surface (WBAERO's HB pass): (section pages, tail
    drag options, setup)."""
    from datcom_py.engine.wing_body import PLAIN_NAMELISTS, TAIL_NAMES, wing_body_setup

    return wing_body_setup(case, flight, PLAIN_NAMELISTS | TAIL_NAMELISTS, TAIL_NAMES, two_panel=False)


def body_horizontal_tail_columns(case, flight, point, tail_setup, tails: TailSetup, body_point):
    """The BODY-HORIZONTAL TAIL page columns of one subsonic point (its
    BUILD component page): the wing-body methods of ``engine.wing_body``
    (§4.3, Fortran WBAERO/WBCD, §5.2 SUBLAT) with the horizontal tail alone
    (moments about the CG) in place of the wing; ``tail_setup`` from
    ``body_horizontal_tail_setup``, ``tails`` from ``setup``."""
    from datcom_py.engine.wing_body import TAIL_NAMES, wing_body_columns

    body, ref = tail_setup[0], tail_setup[3]
    body_result = body_point(case, body, point, flight, ref)
    tail_result = horizontal_tail_result(case, flight, point, tails, ref)
    return wing_body_columns(case, flight, point, tail_result, body_result, tail_setup, TAIL_NAMES)


def _flap_pages(case, flight, point, tails: TailSetup, ref, down, common) -> list[Page]:
    """The $SYMFLP page of the point: on the horizontal tail when the
    configuration has one (``engine.flaps.tail_flap_pages``), else
    FLAP_NOTE (a wing flap of a wing-body-vertical-tail is not printed)."""
    from datcom_py.engine import surface
    from datcom_py.engine.flaps import tail_flap_pages

    if tails.horizontal is None or not tails.with_horizontal or down is None:
        return [Page(kind="note", marks=[FLAP_NOTE])]
    wing, data = tails.wing_body[1:3]
    wing_result = surface.surface_result(case, flight, "WING ALONE", point, wing, data, ref, tails.wing_options,
                                         with_body=True)
    tail_result = horizontal_tail_result(case, flight, point, tails, ref)
    epsilon = np.asarray(down["EPSLON"][0], float)
    return tail_flap_pages(case, flight, point, tails.horizontal, tail_result, wing_result, epsilon, ref, common)


def configuration_pages(case, flight, config, helpers, body_point) -> tuple[list[Page], list[str]]:
    """The section pages, then per flight point the configuration's static
    page (with the downwash table when there is a horizontal tail), or an
    error page for a point the methods do not cover. Same contract as
    ``engine.wing_body.wing_body_pages``; ``config`` one of CONFIGURATIONS."""
    from datcom_py.engine.surface import not_computed_note

    from datcom_py.engine import build_dynamic
    from datcom_py.engine.build import Build

    static_block, condition_cells, error_page, single = helpers
    pages, tails = setup(case, flight, config)
    ref = tails.wing_body[3]
    build = Build(case, flight, helpers, body_point)  # the components' dynamic derivatives, once per point
    errors = []
    for point in flight.points:
        common = dict(configuration=config, caseid=case.caseid, condition=condition_cells(point),
                      reference={k: Cell.number(single(v)) for k, v in ref.items()})
        try:
            if flight.regime(point.mach) != "subsonic":
                raise UnsupportedConfiguration(f"{flight.regime(point.mach)} wing-body-tail methods "
                                               "are not implemented yet")
            columns, down, missing = configuration_columns(case, flight, point, tails, body_point)
        except NoMethod as exc:
            message = f"MACH {point.mach:.3f}: {exc}"
            errors.append(message)
            pages.append(error_page(point, config, case.caseid, message))
            continue
        blocks = [static_block(columns, flight.alpha_deg, flight.alpha_given, case.deriv)]
        if down is not None:
            blocks.append(downwash_block(flight.alpha_deg, flight.alpha_given, down))
        pages += build_dynamic.body_warning_pages(build, point)  # DYNBOD's, before the point's page
        pages.append(Page(kind="static", blocks=blocks, marks=not_computed_note(missing), **common))
        pages += build_dynamic.dynamic_pages(build, config, point, common)
        for flag, note in ((case.build, BUILD_NOTE), (case.part, PART_NOTE)):
            if flag:
                pages.append(Page(kind="note", marks=[note]))
        if case.has("SYMFLP"):  # the Fortran's flap page precedes its trim pages
            pages += _flap_pages(case, flight, point, tails, ref, down, common)
        if case.trim:
            pages.append(Page(kind="note", marks=[TRIM_NOTE]))
    if not any(p.configuration == config and p.kind == "static" for p in pages):
        raise UnsupportedConfiguration("; ".join(errors))
    return pages, errors
