"""The wing-body (WGPLNF + BODY + section, no tails) at subsonic Mach
numbers: per flight point the body-alone and wing-alone methods, then their
combination (``methods.classical.wing_body.wing_body``) on the WING-BODY
page; with BUILD the component pages first, in the Fortran's order.

Reference: the Fortran's main program and subroutine WBAERO (lkampoli/
DATCOM DIGITAL/datcom.f). Page order checked on ``shared/oracle``
lkampoli__ex3 and yangdemin__myself_ex3 (per Mach number: DATCOM BODY
ALONE, WING ALONE, ..., WING-BODY) and ``shared/oracle-gen/gen_wingbody_*``
(without BUILD: the section page once, then one WING-BODY page per Mach).
The subsonic route is taken at Mach numbers of the subsonic regime
(``flight.regime``: below STMACH, 0.6 unless given), as the Fortran's
wing methods decide it; a transonic point (STMACH < M < TSMACH) takes
the transonic wing and wing-body methods (``_transonic_combined_page``)
and, as the Fortran prints there, the auxiliary page of body and planform
properties (``transonic_auxiliary_page``); a point no method covers gets
the case's marked error page. The wing is computed with the body present (CDRAG's K_W(B) on the
drag due to lift, on the WING ALONE page too). Straight-tapered wings
(WGPLNF TYPE 1), and cranked or double-delta wings (TYPE 3, 2) through
``engine.wing_body_cranked`` (their geometry, CLB, transonic NDM page and
PART pages).
"""

from __future__ import annotations

import math

import numpy as np

from datcom_py.engine import surface
from datcom_py.engine import wing_body_cranked as cranked
from datcom_py.engine.body import body_point
from datcom_py.engine.dynamic import wing_body_dynamic_pages
from datcom_py.engine.flaps import symmetric_flap_pages
from datcom_py.engine.pages import (condition_cells, error_page, not_computed_note, part_cells, single,
                                    static_block)
from datcom_py.engine.surface_part import planform_page
from datcom_py.engine.wing_body_cranked import is_two_panel, part_page, transonic_pages, two_panel_clb_column
from datcom_py.engine.wing_body_supersonic import supersonic_combined_page
from datcom_py.errors import NoMethod, UnsupportedConfiguration
from datcom_py.geometry.body import BodyGeometry
from datcom_py.methods.classical import (wing_body_drag as drag, wing_body_geometry as wbg,
                                         wing_body_lateral as lat, wing_body_transonic as wbt,
                                         wing_lateral as wl, wing_transonic_moment as wtm)
from datcom_py.methods.classical.wing_body import BodyAlone, WingAlone, wing_body
from datcom_py.methods.classical.wing_body_lateral import WingRollTerms
from datcom_py.methods.classical.wing_body_moment import carryover_center_of_pressure
from datcom_py.methods.classical.wing_body_transonic import zero_lift_moment_regression
from datcom_py.methods.classical.wing_lateral import effective_dihedral
from datcom_py.results import Cell, Flag, Note, Page

# namelists of a plain wing-body case; any other one adds pages we do not make
PLAIN_NAMELISTS = {"FLTCON", "OPTINS", "SYNTHS", "BODY", "WGPLNF", "WGSCHR", "SYMFLP"}
# the lifting surface of the combination: (planform, characteristics, SYNTHS
# station, height, incidence, surface-alone configuration); WBAERO and WBCD
# treat the horizontal tail on the body as they treat the wing
WING_NAMES = ("WGPLNF", "WGSCHR", "XW", "ZW", "ALIW", "WING ALONE")
TAIL_NAMES = ("HTPLNF", "HTSCHR", "XH", "ZH", "ALIH", "HORIZONTAL TAIL")
LATERAL_NOTE_REASON = ("WING-BODY CLB OF A WING WITH A < 1 OR A DIHEDRAL BREAK (SSPNDD) "
                       "(SECTION 5.2.2.1)")
PART_NOTE = Note("PART PAGES OF THE WING-BODY (BASIC BODY AND PLANFORM PROPERTIES, CLA-B(W) K-W(B))",
                 verb="NOT PRINTED")
TRANSONIC_AUX_NOTE = Note("TRANSONIC WING-BODY: THE CLA-B(W) K-W(B) PAGE AND THE DATA FAIRING PAGE",
                          verb="NOT PRINTED")
TRANSONIC_MISSING = {  # no "=" in a note: the report reader would take it for a scalar
    "CLB": "TRANSONIC WING-BODY CLB (EQ. 5.2.2.1-D NEEDS THE SUPERSONIC WING-BODY CLB AT MACH 1.4)"}
DAMP_NOTE = Note("DAMP: WING-BODY DYNAMIC DERIVATIVES", verb="NOT PRINTED")
# with DAMP the Fortran ends the PART page with its DYNAMIC DERIVATIVE
# INCREMENTALS block (lkampoli__ex5), not made here
PART_DAMP_NOTE = Note("PART WITH DAMP: THE DYNAMIC DERIVATIVE INCREMENTALS BLOCK", verb="NOT PRINTED")


def _check_supported(case, plain_namelists=PLAIN_NAMELISTS) -> None:
    extra = sorted(set(case.namelists) - plain_namelists)
    if extra:
        raise UnsupportedConfiguration(f"wing-body with {', '.join(extra)} is not implemented yet")


def _check_planform(planform, two_panel: bool = True) -> None:
    kinds = ("straight", "cranked", "double-delta") if two_panel else ("straight",)
    if planform.kind not in kinds:
        raise UnsupportedConfiguration(f"wing-body with a {planform.kind} wing is not implemented yet")


def _wing_inputs(result, n: int):
    """WingAlone from the wing-alone result (WING(21..), D(20), D(36..), B(47), B(49))."""
    def values(name):
        v, f = result.columns[name]
        return np.where(np.asarray(f) == int(Flag.VALUE), np.asarray(v, float), np.nan)

    if "CM" not in result.columns:
        raise UnsupportedConfiguration("wing-body needs the wing's CM: " + result.missing.get("CM", ""))
    cd0 = float(result.scalars["CD0"])
    return WingAlone(cl=values("CL"), cm=values("CM"), cn=values("CN"), ca=values("CA"),
                     cla=float(result.scalars["CLA"]), cd0=cd0, cdl=values("CD") - cd0,
                     alpha0_deg=float(result.scalars["ALPHA0"]), cm0=float(result.scalars["CM0"]))


def _body_inputs(result, numbers):
    """BodyAlone from the body-alone result: friction and form drag is the
    zero-lift drag less the base drag (BD(59), BD(60)); CD - CD0 over alpha."""
    def values(name):
        v, f = result.columns[name]
        return np.where(np.asarray(f) == int(Flag.VALUE), np.asarray(v, float), np.nan)

    props = result.properties
    cd0, base = (float(props[k][0]) for k in ("ZERO LIFT DRAG", "BASE DRAG"))
    return BodyAlone(cl=values("CL"), cm=values("CM"), cd0_friction=cd0 - base, cd_base=base,
                     cdl=values("CD") - cd0, max_radius=numbers.max_radius, length=numbers.length)


def _regression(case, geometry, exposed, numbers, camber, mac, point, alpha, section, names=WING_NAMES,
                regression=None):
    """The Fortran's wing-body drag-due-to-lift regression (WBCD) over alpha
    where its gate admits the configuration, else None. ``camber``: the
    section's (maximum camber, design CL) (WGIN(93), WGIN(94)), None for
    characteristics given in $WGSCHR: then only a gate that fails on the
    other parameters is decided."""
    diameter = 2.0 * (geometry.semispan - geometry.exposed_semispan)
    nose, after = drag.regression_length_ratios(
        xw=geometry.xw, root_chord=_value(case, names[0], "CHRDR"), body_diameter=diameter,
        tan_le_exposed=geometry.tan_le_exposed, tan_te_exposed=exposed.tan_te,
        x_max_area=numbers.x_max_area, max_diameter=numbers.max_diameter, body_length=numbers.length)
    inputs = dict(aspect_ratio=exposed.aspect_ratio, tan_le_sweep=geometry.tan_le_exposed,
                  thickness_ratio=section.thickness_ratio, nose_length_ratio=nose,
                  afterbody_length_ratio=after, taper_ratio=exposed.taper,
                  leading_edge_radius=section.leading_edge_radius,
                  twist_deg=_value(case, names[0], "TWISTA", 0.0), max_camber=camber[0] if camber else 0.0,
                  design_cl=_value(case, names[1], "CLD", 0.0))  # WGIN(94): the deck's CLD only
    if not drag.drag_regression_applies(straight_tapered=True, **inputs):
        return None  # without the camber (given $WGSCHR) 0, 0 is inside the gate: it fails for any
    if camber is None:
        raise UnsupportedConfiguration("the wing-body drag regression needs the section camber and "
                                       "design CL, which $WGSCHR characteristics do not give")
    regression = regression or drag.drag_due_to_lift_regression  # the transonic page passes its TBTRN tables
    return regression(alpha, mach=point.mach, reynolds_mac=point.reynolds_per_ft * mac,
                                            transition=_value(case, "FLTCON", "TR", 0.0), **inputs)


def _value(case, namelist, name, default=None):
    value = case.get(namelist, name)
    if isinstance(value, tuple):
        value = value[0] if value else None
    if value is None or (isinstance(value, float) and math.isnan(value)):
        if default is None:
            raise UnsupportedConfiguration(f"wing-body without {namelist} {name}")
        return default
    return float(value)


def _geometry(case, body, planform=None, names=WING_NAMES):
    if planform is not None and cranked.is_two_panel(planform):
        y = lambda name: _value(case, "SYNTHS", name, 0.0)  # noqa: E731
        geometry = cranked.two_panel_geometry(planform, xw=y("XW"), zw=y("ZW"), incidence_deg=y("ALIW"))
        return geometry, cranked.exposed_numbers(planform), wbg.body_numbers(body.x, body.r, body.s)

    w = lambda name, default=None: _value(case, names[0], name, default)  # noqa: E731
    y = lambda name: _value(case, "SYNTHS", name, 0.0)  # noqa: E731
    sizes = dict(root_chord=w("CHRDR"), tip_chord=w("CHRDTP"), semispan=w("SSPN"),
                 exposed_semispan=w("SSPNE"), sweep_deg=w("SAVSI", 0.0), sweep_station=w("CHSTAT", 0.0))
    geometry = wbg.wing_body_geometry(xw=y(names[2]), zw=y(names[3]), incidence_deg=y(names[4]),
                                      dihedral_deg=w("DHDADI", 0.0), **sizes)
    numbers = wbg.body_numbers(body.x, body.r, body.s)
    return geometry, wbg.straight_tapered(**sizes), numbers


def wing_roll_terms(planform, wing_result, mach: float):
    """The wing-alone pieces of the wing-body Cl_beta (``WingRollTerms``) for
    a straight-tapered wing of uniform dihedral and A >= 1: the chart factors
    the wing page itself uses (``wing_lateral.roll_chart_terms``, Figs.
    5.1.2.1-27, -28a, -28b, -30b). None where the wing-body method does not
    take this form (A < 1, SSPNDD > 0, no wing CLB)."""
    if planform.aspect_ratio < 1.0 or planform.semi_span_dihedral_break > 0.0 or "CLB" not in wing_result.columns:
        return None
    terms = wl.roll_chart_terms(planform, mach)
    tan_quarter = math.tan(math.radians(planform.sweep_deg(0.25, "inboard")))
    return WingRollTerms(sweep=terms.sweep, compressibility=terms.compressibility, aspect=terms.aspect,
                         twist=planform.twist_deg * tan_quarter * terms.twist,
                         clb_first=float(wing_result.columns["CLB"][0][0]),
                         cl_first=float(wing_result.columns["CL"][0][0]))


def _lateral_columns(columns, body_result, wing_result, setup, ref, point, n):
    """CYB and CNB of the wing-body on the first row, CLB on every row
    (DATCOM §5.2.1.1, §5.2.3.1, §5.2.2.1; Fortran SUBLAT): returns the
    columns not computed, with the reason."""
    body, planform, _, _, geometry, _, numbers = setup
    diameter = 2.0 * (geometry.semispan - geometry.exposed_semispan)
    dihedral = effective_dihedral(planform)
    cla_body = float(body_result.columns["CLA"][0][0])
    cyb = lat.wing_body_sideforce(body_cn_alpha=cla_body, wing_height=geometry.sideforce_wing_height,
                                  body_depth=diameter, effective_dihedral_deg=dihedral)
    side = lat.round_body_side_geometry(body.x, np.sqrt(np.asarray(body.s, float) / math.pi))
    # the body stations run from the nose (BodyGeometry drops X(1)); XCG moves with them (CONV)
    cnb = lat.wing_body_yawing_moment(body=side, xcg=ref["XCG"] - body.nose_x, body_reynolds=point.reynolds_per_ft * numbers.length,
                                      sref=ref["SREF"], blref=ref["BLREF"])
    first = np.arange(n) == 0
    for name, value in (("CYB", cyb), ("CNB", cnb)):
        columns[name] = (np.where(first, value, np.nan), np.where(first, int(Flag.VALUE), int(Flag.BLANK)))
    if planform.kind != "straight":  # SUBLAT's two-panel sum
        columns["CLB"] = two_panel_clb_column(columns["CL"][0], planform, geometry, point=point, ref=ref)
        return {}
    wing = wing_roll_terms(planform, wing_result, point.mach)
    if wing is None:
        columns["CLB"] = (np.full(n, np.nan), np.full(n, int(Flag.BLANK)))
        return {"CLB": LATERAL_NOTE_REASON}
    kf = lat.fuselage_sweep_factor(aspect_ratio=geometry.aspect_ratio, cos_half_chord_sweep=geometry.cos_half_chord_sweep,
                                   nose_to_tip_mid_chord=geometry.nose_to_tip_mid_chord, span=2.0 * geometry.semispan)
    cl = columns["CL"][0]
    clb = lat.wing_body_rolling_moment(cl, wing=wing, fuselage_factor=kf, aspect_ratio=geometry.aspect_ratio,
                                       wing_area=geometry.wing_area, semispan=geometry.semispan, body_diameter=diameter,
                                       wing_height=geometry.roll_wing_height, effective_dihedral_deg=dihedral,
                                       sref=ref["SREF"], blref=ref["BLREF"])
    columns["CLB"] = (np.asarray(clb, float), np.full(n, int(Flag.VALUE)))
    return {}


def wing_body_columns(case, flight, point, wing_result, body_result, setup,
                      names=WING_NAMES) -> tuple[dict, dict[str, str]]:
    """The WING-BODY page columns of one flight point, ``columns[name] =
    (values, flags)`` per degree, and the columns not computed with the
    reason. ``setup``: (body, planform, section data, reference values,
    wing-body geometry, exposed planform, body numbers) as
    ``wing_body_pages`` builds it (``wing_body_setup``); ``names``
    TAIL_NAMES for the horizontal tail on the body (BODY-HORIZONTAL TAIL)."""
    body, planform, data, ref, geometry, exposed, numbers = setup
    n = len(flight.alpha_deg)
    section = data(point)
    cdl = None if planform.kind != "straight" else _regression(  # WBCD: straight-tapered wings only
        case, geometry, exposed, numbers, getattr(data, "camber", None), exposed.mac, point, flight.alpha_deg,
        section, names)
    result = wing_body(_wing_inputs(wing_result, n), _body_inputs(body_result, numbers),
                       alpha_deg=flight.alpha_deg, mach=point.mach, reynolds_per_length=point.reynolds_per_ft,
                       cbarr=ref["CBARR"], xcg=ref["XCG"], zcg=ref["ZCG"], cdl_regression=cdl,
                       **geometry.page_arguments())
    columns = dict(result.columns)
    missing = _lateral_columns(columns, body_result, wing_result, setup, ref, point, n)
    if body.zu is not None or body.zl is not None:  # the side geometry of a round body only
        columns["CNB"] = (np.full(n, np.nan), np.full(n, int(Flag.BLANK)))
        missing["CNB"] = "CNB OF A CAMBERED BODY (SECTION 5.2.3.1)"
    return columns, missing


def _combined_page(case, flight, point, wing_result, body_result, setup, common) -> Page:
    """The WING-BODY static page of one flight point."""
    columns, missing = wing_body_columns(case, flight, point, wing_result, body_result, setup)
    block = static_block(columns, flight.alpha_deg, flight.alpha_given, case.deriv)
    return Page(kind="static", blocks=[block], marks=not_computed_note(missing), **common)


def _transonic_combined_page(case, flight, point, wing_result, body_result, setup, common) -> Page:
    """The WING-BODY page at a transonic point (``wing_body_transonic``:
    CL, CLA; CD0, CN, CA, CYB, CNB on the first row, or CD(alpha) where the
    drag regression's gate admits the wing-body, TRANCD's call of the
    subsonic WBCD regression); CMA and CLB not computed (marked note)."""
    body, planform, data, ref, geometry, exposed, numbers = setup
    if body.zu is not None or body.zl is not None:
        raise UnsupportedConfiguration("transonic wing-body with a cambered body is not implemented yet")
    alpha = np.asarray(flight.alpha_deg, float)
    wing_cla, body_cla = float(wing_result.scalars["CLA"]), float(body_result.columns["CLA"][0][0])
    factors = wbt.transonic_interference(
        mach=point.mach, semispan=geometry.semispan, exposed_semispan=geometry.exposed_semispan,
        exposed_aspect_ratio=planform.aspect_ratio_exposed, exposed_taper=planform.taper_exposed,
        tan_le=planform.tan_sweep(0.0), exposed_root_chord=planform.chord_root_exposed,
        root_chord=_value(case, "WGPLNF", "CHRDR"), xw=_value(case, "SYNTHS", "XW", 0.0),
        body_length=float(body.x[-1]), wing_cla=wing_cla, exposed_area=planform.area_exposed, sref=ref["SREF"])
    cl = wbt.transonic_wing_body_lift(alpha, wing_cla=wing_cla, body_cla=body_cla, factors=factors,
                                      incidence_deg=_value(case, "SYNTHS", "ALIW", 0.0))
    diameter = 2.0 * (geometry.semispan - geometry.exposed_semispan)
    side = lat.round_body_side_geometry(body.x, np.sqrt(np.asarray(body.s, float) / math.pi))
    cla = wbt.transonic_wing_body_slope(wing_cla=wing_cla, body_cla=body_cla, factors=factors)
    columns, missing = wbt.transonic_page_columns(
        alpha, cl=cl, cla=cla, cma=_transonic_moment_slope(case, point, wing_result, body_result, setup, factors, cla),
        cd0=float(body_result.properties["ZERO LIFT DRAG"][0]) + float(wing_result.scalars["CD0"]),
        cyb=lat.wing_body_sideforce(body_cn_alpha=body_cla, wing_height=geometry.sideforce_wing_height,
                                    body_depth=diameter, effective_dihedral_deg=effective_dihedral(planform)),
        cnb=lat.wing_body_yawing_moment(body=side, xcg=ref["XCG"], sref=ref["SREF"], blref=ref["BLREF"],
                                        body_reynolds=point.reynolds_per_ft * numbers.length),
        cdl=_regression(case, geometry, exposed, numbers, _regression_camber(data), exposed.mac, point,
                        alpha, data(point), regression=wbt.transonic_drag_due_to_lift_regression))
    cm0 = _transonic_cm0(case, point, planform, body, numbers, data)
    if cm0 is not None:  # TRACM0: BW(41), the first row's CM
        columns["CM"] = (np.where(np.arange(len(alpha)) == 0, cm0, np.nan),
                         np.where(np.arange(len(alpha)) == 0, int(Flag.VALUE), int(Flag.BLANK)))
    missing.update(TRANSONIC_MISSING)
    for name in missing:
        columns[name] = (np.full(len(alpha), np.nan), np.full(len(alpha), int(Flag.BLANK)))
    block = static_block(columns, flight.alpha_deg, flight.alpha_given, case.deriv)
    return Page(kind="static", blocks=[block], marks=not_computed_note(missing), **common)


def _transonic_cm0(case, point, planform, body, numbers, data):
    """The wing-body CM0 regression at a transonic point, with TRACM0's
    inputs (``wing_body_transonic.zero_lift_moment_regression``): lengths
    over the body diameter at the wing, the maximum body diameter for the
    wing height and d/b; None outside the regression's gate."""
    camber = _regression_camber(data)
    if camber is None:
        return None
    section = data(point)
    diameter = 2.0 * (planform.semi_span - planform.semi_span_exposed)
    xw, dmax = _value(case, "SYNTHS", "XW", 0.0), numbers.max_diameter
    nose = (xw + 0.5 * diameter * planform.tan_sweep(0.0)) / diameter
    after = float(body.x[-1]) / diameter - (xw + _value(case, "WGPLNF", "CHRDR")
                                             + 0.5 * diameter * planform.tan_sweep(1.0)) / diameter
    return zero_lift_moment_regression(
        mach=point.mach, aspect_ratio=planform.aspect_ratio, tan_le=planform.tan_sweep(0.0),
        thickness_ratio=data.transonic_section[1], nose_length_ratio=nose, afterbody_length_ratio=after,
        taper_ratio=planform.taper, leading_edge_radius=section.leading_edge_radius,
        twist_deg=_value(case, "WGPLNF", "TWISTA", 0.0), max_camber=camber[0], design_cl=camber[1],
        reynolds=point.mach * planform.mac, transition=_value(case, "FLTCON", "TR", 0.0),
        wing_height=0.5 * _value(case, "SYNTHS", "ZW", 0.0) / dmax, diameter_ratio=0.5 * dmax / planform.semi_span)


def _regression_camber(data):
    """(WGIN(93), WGIN(94)) as the regression receives them: the section
    module's SECO sets the maximum camber but never the design CL (WGIN(94)
    keeps its "no value" 1e-30, dumped for gen_highspeed_007's NACA
    6-651-306), so the design CL term is 0."""
    camber = getattr(data, "camber", None)
    return None if camber is None else (camber[0], 0.0)


def _transonic_moment_slope(case, point, wing_result, body_result, setup, factors, cla) -> float:
    """Wing-body CMA at a transonic point (``wing_transonic_moment``): the
    wing's x_ac (TRANCM), the carry-over's between M 0.6 (WBCM1, the
    subsonic method at beta 0.8) and 1.4 (WBTRAN), the body's CMA/CLA."""
    body, planform, _, ref, geometry, _, _ = setup
    cbarr, root = ref["CBARR"], planform.chord_root_exposed
    diameter = 2.0 * (geometry.semispan - geometry.exposed_semispan)
    wing_cla = float(wing_result.scalars["CLA"])
    at_06 = carryover_center_of_pressure(
        exposed_aspect_ratio=planform.aspect_ratio_exposed, exposed_taper=planform.taper_exposed,
        tan_le_exposed=planform.tan_sweep(0.0), tan_c4_exposed=planform.tan_sweep(0.25), exposed_root_chord=root,
        body_diameter=diameter, semispan=geometry.semispan, beta=0.8)
    at_14 = wtm.carryover_center_at_14(diameter=diameter, exposed_root_chord=root, tan_le=planform.tan_sweep(0.0),
                                       xw=_value(case, "SYNTHS", "XW", 0.0), root_chord=_value(case, "WGPLNF", "CHRDR"),
                                       body_length=float(body.x[-1]))
    return wtm.transonic_wing_body_moment_slope(
        mach=point.mach, xac_wing=float(wing_result.scalars["XAC"]) * root / cbarr,
        xac_carryover_06=at_06 * root / cbarr, xac_carryover_14=at_14 * root / cbarr,
        reference_from_root=float(wing_result.scalars["XREF"]), cbarr=cbarr,
        body_cla=float(body_result.columns["CLA"][0][0]), body_cma=float(body_result.columns["CMA"][0][0]),
        wing_body_lift=factors.k_wing_body * wing_cla, body_wing_lift=factors.k_body_wing * wing_cla,
        wing_body_cla=cla)


def transonic_auxiliary_page(case, planform, body_result, ref, common, wing_result=None) -> Page:
    """The first auxiliary page the Fortran prints at a transonic wing-body
    point (layout of ``shared/oracle-gen/gen_wingbody_001`` at M 0.64): the
    body-alone method's BASIC BODY PROPERTIES at that point and the wing's
    BASIC PLANFORM PROPERTIES (geometry: ``geometry.planform``). The
    exposed wing's zero-lift drag and friction coefficient come from the
    transonic wing methods, which are not implemented: left blank and
    marked (TRANSONIC_AUX_NOTE); the other auxiliary pages are not made."""
    wing = wing_result.scalars if wing_result is not None else {}
    page = planform_page(planform, xw=_value(case, "SYNTHS", "XW", 0.0), xcg=ref["XCG"], cd0=wing.get("CD0"),
                         cf=wing.get("CF"), **common)
    page.title = "wing-body"
    page.scalars.update(part_cells(body_result.properties))
    page.marks = [TRANSONIC_AUX_NOTE]
    return page


def _two_panel_transonic(case, flight, planform, point) -> bool:
    """A cranked or double-delta wing at a transonic point (without DAMP,
    whose pages are not made): ``wing_body_cranked``."""
    return is_two_panel(planform) and flight.regime(point.mach) == "transonic" and not case.damp


def combined_page(case, flight, point, wing_result, body_result, setup, common) -> Page:
    """The WING-BODY static page of one flight point, by the point's regime
    (subsonic build-up, ``_transonic_combined_page``, ``supersonic_combined_page``)."""
    combine = {"supersonic": supersonic_combined_page,
               "transonic": _transonic_combined_page}.get(flight.regime(point.mach), _combined_page)
    return combine(case, flight, point, wing_result, body_result, setup, common)


def wing_body_setup(case, flight, plain_namelists=PLAIN_NAMELISTS, names=WING_NAMES, *, two_panel: bool = True):
    """What every flight point of a wing-body shares: (the wing section
    pages, the wing's drag options, setup = (body, wing planform, point ->
    section data, reference values, wing-body geometry, exposed planform,
    body numbers)). Raises UnsupportedConfiguration for a namelist outside
    ``plain_namelists`` or a wing that is not straight-tapered (or, with
    ``two_panel``, cranked or double-delta: ``engine.wing_body_cranked``)."""
    _check_supported(case, plain_namelists)
    pages, planform, data, ref, options = surface.surface_setup(case, flight, names[5])
    _check_planform(planform, two_panel)
    body = BodyGeometry.from_namelist(dict(case.namelists["BODY"]))
    geometry, exposed, numbers = _geometry(case, body, planform if names == WING_NAMES else None, names)
    return pages, options, (body, planform, data, ref, geometry, exposed, numbers)


def wing_body_pages(case, flight) -> tuple[list[Page], list[str]]:
    """The section page, then per flight point (BUILD: BODY ALONE and WING
    ALONE pages, then) the WING-BODY page, or an error page for a point the
    methods do not cover."""
    pages, options, setup = wing_body_setup(case, flight)
    body, planform, data, ref = setup[:4]
    errors = []
    flap_state: dict = {}  # the flap methods' state from one point to the next (engine.flaps)
    for point in flight.points:
        body_result = None
        def common(config):
            return dict(configuration=config, caseid=case.caseid, condition=condition_cells(point),
                        reference={k: Cell.number(single(v)) for k, v in ref.items()})
        try:
            body_result = body_point(case, body, point, flight, ref)
            if _two_panel_transonic(case, flight, planform, point):
                pages.extend(transonic_pages(case, flight, point, body_result, setup, options, common("WING-BODY")))
                continue
            wing_result = surface.surface_result(case, flight, "WING ALONE", point, planform, data, ref,
                                                 options, with_body=True)
            transonic = flight.regime(point.mach) == "transonic"
            combined = combined_page(case, flight, point, wing_result, body_result, setup, common("WING-BODY"))
        except NoMethod as exc:
            message = f"MACH {point.mach:.3f}: {exc}"
            errors.append(message)
            pages.append(error_page(point, "WING-BODY", case.caseid, message))
            if body_result is not None and flight.regime(point.mach) == "transonic":
                pages.append(transonic_auxiliary_page(case, planform, body_result, ref, common("WING-BODY")))
            continue
        dynamic = {}
        if case.damp:  # the DYNAMIC DERIVATIVES pages (engine.dynamic)
            dynamic = wing_body_dynamic_pages(case, flight, point, body, planform, data, ref,
                                              body_result, wing_result, common)
            pages += dynamic["before"]
        if case.build:
            pages.append(Page(kind="static", blocks=[static_block(
                body_result.columns, flight.alpha_deg, flight.alpha_given, case.deriv)],
                **common("BODY ALONE")))
            pages += dynamic.get("BODY ALONE", [])
            pages.append(surface.surface_static_page(wing_result, flight, case, common("WING ALONE")))
            pages += dynamic.get("WING ALONE", [])
        pages.append(combined)
        pages += dynamic.get("WING-BODY", [])
        pages += symmetric_flap_pages(case, flight, point, planform, data, wing_result, ref,
                                      common("WING-BODY"), flap_state)
        if transonic:
            pages.append(transonic_auxiliary_page(case, planform, body_result, ref, common("WING-BODY"),
                                                  wing_result))
        if case.part and planform.kind in ("straight", "cranked", "double-delta"):
            pages.append(part_page(case, flight, point, body_result, wing_result, setup, options, common("WING-BODY")))
            if case.damp:
                pages.append(Page(kind="note", marks=[PART_DAMP_NOTE]))
        elif case.part:
            pages.append(Page(kind="note", marks=[PART_NOTE]))
    if not any(p.configuration == "WING-BODY" and p.kind == "static" for p in pages):
        raise UnsupportedConfiguration("; ".join(errors))  # no Mach number covered: the case is not run
    return pages, errors
