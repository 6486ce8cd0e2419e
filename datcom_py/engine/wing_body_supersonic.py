"""The WING-BODY page at a supersonic point: the supersonic wing-alone and
body-alone results combined by the Fortran's SUPWB (``methods.classical.
wing_body_supersonic``), the CM0 regression at the first angle (SUPCM0 ->
WBCM0) and the sideslip derivatives (SUPLAT's wing-body terms). Called by
``engine.wing_body.combined_page``; ``setup`` is ``wing_body_setup``'s."""

from __future__ import annotations

import math

import numpy as np

from datcom_py.charts.fortran_tables import slopes_at_nodes
from datcom_py.engine.inputs import number as _value
from datcom_py.engine.pages import static_block
from datcom_py.errors import UnsupportedConfiguration
from datcom_py.methods.classical import wing_body_lateral as lat, wing_supersonic_lateral as sup
from datcom_py.methods.classical.body_supersonic import diameters
from datcom_py.methods.classical.wing_body_supersonic import supersonic_wing_body, wing_body_cm0_regression
from datcom_py.methods.classical.wing_lateral import effective_dihedral
from datcom_py.results import Flag, Page


def _supersonic_cm0(case, point, setup):
    """WBCM0's inputs as SUPCM0 forms them (stations from the body nose;
    section thickness, leading-edge radius, camber and design lift of the
    wing's section), or None outside the regression's data base."""
    body, planform, data, _, _, _, _ = setup
    section = data(point) if not case.has("WGSCHR") or "DELTAY" not in case.namelists["WGSCHR"] else None
    values = case.namelists.get("WGSCHR", {})

    def given(name, fallback):
        v = values.get(name)
        v = v[0] if isinstance(v, tuple) else v
        return fallback if v is None or (isinstance(v, float) and math.isnan(v)) else float(v)

    camber, design = getattr(data, "camber", (0.0, 0.0))
    diameter = 2.0 * (planform.semi_span - planform.semi_span_exposed)
    xw = _value(case, "SYNTHS", "XW", 0.0) - body.nose_x
    tan_le = planform.tan_sweep(0.0, "inboard")
    return wing_body_cm0_regression(
        mach=point.mach, aspect_ratio=planform.aspect_ratio, tan_le=tan_le,
        thickness_ratio=section.thickness_ratio if section else given("TOVC", 0.0),
        nose_to_wing=(xw + 0.5 * diameter * tan_le) / diameter,
        wing_to_base=body.length / diameter
        - (xw + planform.chord_root + 0.5 * diameter * planform.tan_sweep(1.0, "inboard")) / diameter,
        taper=planform.taper, leading_edge_radius=section.leading_edge_radius if section else given("LERI", 0.0),
        twist_deg=planform.twist_deg, max_camber=given("YCM", camber), design_lift=given("CLD", design),
        mean_chord=planform.mac, transition=_value(case, "FLTCON", "TR", 0.0),
        wing_height=_value(case, "SYNTHS", "ZW", 0.0), body_diameter=2.0 * float(np.max(body.r)),
        semi_span=planform.semi_span)


def _supersonic_lateral(case, point, wing_result, body_result, setup, n):
    """CYB, CNB (first row) and CLB of the supersonic wing-body (SUPLAT)."""
    body, planform, _, ref, _, _, _ = setup
    incidence = _value(case, "SYNTHS", "ALIW", 1.0e-30)  # not given: the Fortran's UNUSED
    height = sup.wing_height(planform, zw=_value(case, "SYNTHS", "ZW", 0.0), incidence_deg=incidence)
    cyb = sup.wing_body_side_force(body_cna=float(body_result.details["CNA"]), wing_height=height,
                                   body_radius=planform.semi_span - planform.semi_span_exposed,
                                   dihedral=effective_dihedral(planform))
    side = lat.round_body_side_geometry(body.x, body.r)
    cnb = lat.wing_body_yawing_moment(body=side, xcg=ref["XCG"] - body.nose_x,
                                      body_reynolds=point.reynolds_per_ft * body.length, sref=ref["SREF"],
                                      blref=ref["BLREF"])
    clb = sup.wing_body_rolling_moment(wing_result.columns["CLB"][0], planform, height=height,
                                       incidence_deg=incidence, blref=ref["BLREF"])
    first = np.arange(n) == 0
    columns = {name: (np.where(first, value, np.nan), np.where(first, int(Flag.VALUE), int(Flag.BLANK)))
               for name, value in (("CYB", cyb), ("CNB", cnb))}
    columns["CLB"] = (clb, np.full(n, int(Flag.VALUE)))
    return columns


def supersonic_wing_body_result(case, flight, point, wing_result, body_result, setup):
    """``methods.classical.wing_body_supersonic.supersonic_wing_body`` (the
    Fortran's SUPWB) on the supersonic wing-alone and body-alone results of
    one flight point; stations measured from the body nose."""
    body, planform, _, ref, _, _, _ = setup
    if "CNA" not in body_result.details:  # e.g. the hypersonic body methods (HYPERS, METHOD 1)
        raise UnsupportedConfiguration(f"supersonic wing-body with the {body_result.regime} body methods "
                                       "is not implemented yet")
    wing = {k: np.asarray(v[0], float) for k, v in wing_result.columns.items()}
    bodyc = {k: np.asarray(v[0], float) for k, v in body_result.columns.items()}
    cd0 = float(wing_result.scalars["CD0"])
    g = diameters(body)
    xw = _value(case, "SYNTHS", "XW", 0.0) - body.nose_x
    incidence = _value(case, "SYNTHS", "ALIW", math.nan)
    incidence = None if math.isnan(incidence) else incidence
    return supersonic_wing_body(
        alpha_deg=flight.alpha_deg, mach=point.mach, wing_cl=wing["CL"], wing_cn=wing["CN"], wing_ca=wing["CA"],
        wing_cdl=wing["CD"] - cd0, wing_cd0=cd0, wing_cla=float(wing_result.scalars["CLA"]),
        wing_xac_root_chords=float(wing_result.scalars["XAC_CR"]), body_cl=bodyc["CL"], body_cd=bodyc["CD"],
        body_cm=bodyc["CM"], body_cla=float(body_result.details["CNA"]), body_length=body.length,
        nose_length=g.ln, cone_nose=body.bnose == 1.0, nose_diameter=g.dn, cylinder_diameter=g.d1,
        body_max_radius=math.sqrt(float(np.max(body.s)) / math.pi), semi_span=planform.semi_span,
        exposed_semi_span=planform.semi_span_exposed, exposed_root_chord=planform.chord_root_exposed,
        root_chord=planform.chord_root, exposed_aspect_ratio=planform.aspect_ratio_exposed,
        exposed_taper=planform.taper_exposed, tan_le=planform.tan_sweep(0.0, "inboard"),
        sweep_le_deg=planform.sweep_deg(0.0, "inboard"), x_quarter_mac=xw + planform.x_mac_quarter_chord,
        xw=xw, xcg=ref["XCG"] - body.nose_x, cbarr=ref["CBARR"], sref=ref["SREF"],
        exposed_area=planform.area_exposed, zw=_value(case, "SYNTHS", "ZW", 0.0), zcg=ref["ZCG"],
        incidence_deg=incidence)


def supersonic_combined_page(case, flight, point, wing_result, body_result, setup, common) -> Page:
    """The WING-BODY static page of a supersonic point; past the case's
    first Mach number, CM at the first angle is the CM0 regression's
    (WBCM0) when the configuration is inside its data base."""
    n = len(flight.alpha_deg)
    result = supersonic_wing_body_result(case, flight, point, wing_result, body_result, setup)
    value = np.full(n, int(Flag.VALUE))
    columns = {k: (v, value) for k, v in result.columns.items()}
    cla = slopes_at_nodes(flight.alpha_deg, result.columns["CL"])
    cla[0] = result.cla
    columns["CLA"] = (cla, value)
    first = np.where(np.arange(n) == 0, int(Flag.VALUE), int(Flag.BLANK))
    columns["CMA"] = (np.where(first == int(Flag.VALUE), result.cma, np.nan), first)  # SUPWB: per degree
    cm0 = None if point is flight.points[0] else _supersonic_cm0(case, point, setup)
    if cm0 is not None:
        # ERRATA (SUPCM0 -> WBCM0, observed on gen_highspeed_001 with its Mach
        # numbers in either order): from the case's second Mach number on the
        # Fortran writes the CM0 regression over the first angle's CM
        moment = np.array(result.columns["CM"], dtype=float)
        moment[0] = cm0
        columns["CM"] = (moment, value)
    columns.update(_supersonic_lateral(case, point, wing_result, body_result, setup, n))
    block = static_block(columns, flight.alpha_deg, flight.alpha_given, case.deriv)
    return Page(kind="static", blocks=[block], **common)
