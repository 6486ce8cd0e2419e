"""Wing alone at supersonic speed: the columns of the Fortran's WING ALONE
page (CD CL CM CN CA CLA CMA CYB CNB CLB) for a straight-tapered wing.

Assembly as Digital DATCOM's supersonic executive does it (MAIN04:
overlay M18O22 -> SUPDRG, M27O33 -> SUPLNG, then the printed angles),
lkampoli/DATCOM DIGITAL/datcom.f:

* the lift (and so the drag due to lift and the moment) sees alpha plus
  the incidence ALIW; CN and CA are resolved with the printed alpha;
* CLA at the first angle is CNa on ``sref`` (SUPLNG's CNA1), further rows
  the TBFUNX slope of the CL column; CMA prints on the first row only;
* CM = (dCm/dCN) CNa alpha, no zero-lift moment, where alpha + incidence
  <= 0.175 rad; beyond, DATCOM has no method (NDM);
* CYB and CNB on the first row (NDM but for rectangular wings with
  A beta >= 1 and triangular wings with subsonic leading edges: SUPLAT),
  CLB on every row (``wing_supersonic_lateral``).

Derivatives per degree. Validity: Mach > 1, straight-tapered wings with an
aft-swept (or unswept) leading edge.
"""

from __future__ import annotations

import math

import numpy as np

from datcom_py.charts.fortran_tables import slopes_at_nodes
from datcom_py.geometry.planform import Planform
from datcom_py.methods.classical import wing_supersonic_charts as charts, wing_supersonic_panels as panels
from datcom_py.methods.classical.wing import LiftingSurfaceAlone
from datcom_py.methods.classical.wing_drag import DEFAULT_ROUGHNESS_IN
from datcom_py.methods.classical.wing_supersonic_drag import supersonic_drag
from datcom_py.methods.classical.wing_supersonic_lateral import wing_sideslip
from datcom_py.methods.classical.wing_supersonic_lift import SupersonicSlope, lift_curve, normal_force_slope
from datcom_py.methods.classical.wing_tables import MethodNotImplemented
from datcom_py.results import Flag

LINEAR_MOMENT_LIMIT_RAD = 0.175  # SUPLNG: CM only where alpha + incidence <= 0.175 rad


def _column(values, flags=None):
    values = np.asarray(values, dtype=float)
    if flags is None:
        flags = np.full(values.shape, int(Flag.VALUE))
    return values, np.asarray(flags, dtype=int)


def _first_row_only(value: float, n: int):
    values = np.full(n, np.nan)
    values[0] = value
    flags = np.full(n, int(Flag.BLANK))
    flags[0] = int(Flag.VALUE)
    return _column(values, flags)


def slope_of(planform: Planform, *, delta_y: float, mach: float, sref: float) -> SupersonicSlope:
    """SUPLNG's normal-force-curve slope chain for ``planform`` (``delta_y``
    the section's leading-edge sharpness parameter [percent chord])."""
    tan_le = planform.tan_sweep(0.0, "inboard")
    return normal_force_slope(mach=mach, tan_le=tan_le, cos_le=1.0 / math.sqrt(1.0 + tan_le * tan_le),
                              aspect_ratio=planform.aspect_ratio_exposed, taper=planform.taper_exposed,
                              theoretical_taper=planform.taper_inboard,
                              sweep_le_deg=planform.sweep_deg(0.0, "inboard"), delta_y=delta_y,
                              exposed_area=planform.area_exposed, sref=sref)


def aerodynamic_centre(planform: Planform, slope: SupersonicSlope, *, xac_given: float | None = None) -> float:
    """x_ac aft of the exposed root leading edge over the exposed root chord
    (SUPLNG XACCR): Fig. 4.1.4.2-26 at beta/tan L_LE (subsonic leading
    edge) or tan L_LE/beta (supersonic), A tan L_LE and the exposed taper;
    for an unswept leading edge a given section XAC(i) (WGSCHR), on the
    exposed MAC, replaces it. Reference: USAF DATCOM §4.1.4.2."""
    tan_le = max(planform.tan_sweep(0.0, "inboard"), 1.0e-5)
    x = 1.0 / slope.beta_over_tan if slope.supersonic_edge else slope.beta_over_tan
    xac = charts.centre_of_pressure(x, planform.aspect_ratio_exposed * tan_le, planform.taper_exposed,
                                    supersonic_edge=slope.supersonic_edge)
    if planform.sweep_deg(0.0, "inboard") < 1.0e-10 and xac_given is not None:
        xac = xac_given * planform.mac_exposed / planform.chord_root_exposed
    return xac


def moment_per_normal_force(planform: Planform, xac: float, *, xcg: float, xw: float, incidence_deg: float,
                            cbarr: float) -> float:
    """dCm/dCN about ``xcg`` on ``cbarr`` (SUPLNG DCMCL): the reference is
    measured from the exposed root leading edge, XW + (SSPN - SSPNE) tan
    L_LE cos(incidence)."""
    shift = ((planform.semi_span - planform.semi_span_exposed) * planform.tan_sweep(0.0, "inboard")
             * math.cos(math.radians(incidence_deg)))
    root = planform.chord_root_exposed
    return ((xcg - (xw + shift)) / root - xac) * root / cbarr


def supersonic_wing_alone(
    planform: Planform, *, delta_y: float, leading_edge_radius: float, mach: float, reynolds_per_ft: float,
    alpha_deg,
    sref: float, cbarr: float, blref: float, xcg: float, xw: float = 0.0, incidence_deg: float = 0.0,
    roughness_in: float = DEFAULT_ROUGHNESS_IN, thickness_ratio: float | None = None,
    sharpness: float | None = None, xac_given: float | None = None, surface: str = "wing",
    leading_edge_radius_outboard: float | None = None,
) -> LiftingSurfaceAlone:
    """The WING ALONE page of a straight-tapered wing at Mach > 1. Lengths
    [ft], angles [deg]; ``xw`` the apex station, ``xcg`` the moment
    reference; ``delta_y`` [percent chord] and ``leading_edge_radius``
    [fraction of chord] of the section (WGSCHR DELTAY, LERI or the section
    module's); ``thickness_ratio`` / ``sharpness``: WGSCHR TCEFF / KSHARP
    (None when not given; see ``wing_supersonic_drag.supersonic_drag``);
    ``xac_given``: WGSCHR XAC at this Mach number;
    ``leading_edge_radius_outboard``: WGSCHR LERO of a cranked or
    double-delta wing (``_two_panel_wing``: DATCOM has its CNa, CMa and
    CD0 only, printed on the first angle of attack; None: LERI).
    ``surface`` "horizontal tail": a straight-tapered tail alone, which
    the Fortran computes with the same methods on the tail's arrays
    (SUPLTG, SUPLAH: ``xw`` = XH, ``incidence_deg`` = ALIH, moments about
    XCG).
    Reference: USAF DATCOM §§4.1.3.2, 4.1.3.3, 4.1.4.2, 4.1.5.1, 4.1.5.2;
    Fortran routines SUPLNG, SUPDRG (overlays M18O22, M27O33); SUPLTG,
    SUPLAH for the tail (M18O22, M22O26).
    """
    if surface not in ("wing", "horizontal tail"):
        raise ValueError(f"surface must be 'wing' or 'horizontal tail', not {surface!r}")
    if surface != "wing" and planform.kind != "straight":
        raise MethodNotImplemented("supersonic two-panel horizontal tails (SUPLTG) are not implemented yet")
    if planform.kind not in ("straight", "cranked", "double-delta"):
        raise MethodNotImplemented(f"supersonic methods of {planform.kind} wings are not implemented yet")
    if planform.kind != "straight":
        return _two_panel_wing(planform, delta_y=delta_y, mach=mach, reynolds_per_ft=reynolds_per_ft,
                               alpha_deg=alpha_deg, sref=sref, cbarr=cbarr, xcg=xcg, xw=xw,
                               incidence_deg=incidence_deg, roughness_in=roughness_in,
                               thickness_ratio=thickness_ratio, sharpness=sharpness,
                               leading_edge_radius_outboard=leading_edge_radius_outboard)
    alpha = np.asarray(alpha_deg, dtype=float)
    surface_alpha = np.radians(alpha + incidence_deg)
    tan_le = planform.tan_sweep(0.0, "inboard")
    slope = slope_of(planform, delta_y=delta_y, mach=mach, sref=sref)
    sin_le = tan_le / math.sqrt(1.0 + tan_le * tan_le)
    _, lift = lift_curve(slope, surface_alpha, mach=mach, sin_le=sin_le, cos_le=math.sqrt(1.0 - sin_le ** 2),
                         exposed_area=planform.area_exposed, sref=sref)
    drag_terms = supersonic_drag(planform, mach=mach, reynolds_per_ft=reynolds_per_ft, sref=sref,
                                 leading_edge_radius=leading_edge_radius,
                                 thickness_ratio=thickness_ratio, sharpness=sharpness, roughness_in=roughness_in)
    drag = drag_terms.cd0 + drag_terms.due_to_lift(lift, aspect_ratio=planform.aspect_ratio_exposed,
                                                   exposed_area=planform.area_exposed, sref=sref)
    cos_a, sin_a = np.cos(np.radians(alpha)), np.sin(np.radians(alpha))
    n = len(alpha)
    lift_slope = slopes_at_nodes(alpha, lift)
    lift_slope[0] = slope.reference / (180.0 / math.pi)
    xac, per_normal, cma, moment = _moment(planform, slope, surface_alpha, xac_given=xac_given, xcg=xcg, xw=xw,
                                           incidence_deg=incidence_deg, cbarr=cbarr)
    normal = lift * cos_a + drag * sin_a
    lateral = wing_sideslip(planform, normal, alpha, mach=mach, cna_reference=slope.reference,
                            cna_ratio=slope.thickness_ratio_factor, xw=xw, xcg=xcg, cbarr=cbarr, blref=blref)
    ndm_first = _column(np.full(n, np.nan), np.where(np.arange(n) == 0, int(Flag.NDM), int(Flag.BLANK)))
    columns = {"CD": _column(drag), "CL": _column(lift), "CM": moment,
               "CN": _column(normal), "CA": _column(drag * cos_a - lift * sin_a),
               "CLA": _column(lift_slope), "CMA": _first_row_only(cma / (180.0 / math.pi), n),
               "CYB": ndm_first if lateral.cyb is None else _first_row_only(lateral.cyb, n),
               "CNB": ndm_first if lateral.cnb is None else _first_row_only(lateral.cnb, n),
               "CLB": _column(lateral.clb)}
    scalars = {"CLA": slope.reference / (180.0 / math.pi), "CNA_EXPOSED": slope.exposed, "CNA_THEORY": slope.theory,
               "CNA_RATIO": slope.thickness_ratio_factor, "E": slope.e_parameter, "XAC_CR": xac,
               "DCM_DCN": per_normal, "CD0": drag_terms.cd0, "CDF": drag_terms.friction_drag,
               "CDW": drag_terms.wave_drag, "CF": drag_terms.skin_friction}
    return LiftingSurfaceAlone(alpha, columns, scalars)


def _moment(planform, slope, surface_alpha, *, xac_given, xcg, xw, incidence_deg, cbarr):
    """(x_ac/c_r, dCm/dCN, CMa per radian, the CM column): CM = CMa (alpha +
    incidence) up to 0.175 rad, NDM beyond (SUPLNG)."""
    xac = aerodynamic_centre(planform, slope, xac_given=xac_given)
    per_normal = moment_per_normal_force(planform, xac, xcg=xcg, xw=xw, incidence_deg=incidence_deg, cbarr=cbarr)
    cma = per_normal * slope.reference
    linear = surface_alpha <= LINEAR_MOMENT_LIMIT_RAD
    moment = _column(np.where(linear, cma * surface_alpha, np.nan), np.where(linear, int(Flag.VALUE), int(Flag.NDM)))
    return xac, per_normal, cma, moment


def _two_panel_wing(planform: Planform, *, delta_y, mach, reynolds_per_ft, alpha_deg, sref, cbarr, xcg, xw,
                    incidence_deg, roughness_in, thickness_ratio, sharpness, leading_edge_radius_outboard):
    """A cranked or double-delta wing at Mach > 1 (SUPLNG, SUPDRG; M27O33
    keeps the first angle's values only): CD = CD0, CA = CD, CL and CN NDM,
    CM = CMa (alpha + incidence) up to 0.175 rad, CLA and CMA; the
    sideslip derivatives NDM (SUPLAT has no two-panel method)."""
    alpha = np.asarray(alpha_deg, dtype=float)
    n = len(alpha)
    cna = panels.panel_normal_force_slope(planform, mach=mach, sref=sref, sharp=sharpness is not None)
    xac = panels.panel_aerodynamic_centre(planform, mach=mach, delta_y=delta_y)
    per_normal = moment_per_normal_force(planform, xac, xcg=xcg, xw=xw, incidence_deg=incidence_deg, cbarr=cbarr)
    cd0 = panels.panel_zero_lift_drag(planform, mach=mach, reynolds_per_ft=reynolds_per_ft, sref=sref,
                                      leading_edge_radius_outboard=leading_edge_radius_outboard or 0.0,
                                      thickness_ratio=thickness_ratio, sharpness=sharpness,
                                      roughness_in=roughness_in)
    surface_alpha = math.radians(alpha[0] + incidence_deg)
    cma = per_normal * cna
    per_degree = 180.0 / math.pi
    ndm_first = _column(np.full(n, np.nan), np.where(np.arange(n) == 0, int(Flag.NDM), int(Flag.BLANK)))
    moment = _first_row_only(cma * surface_alpha, n) if surface_alpha <= LINEAR_MOMENT_LIMIT_RAD else ndm_first
    columns = {"CD": _first_row_only(cd0, n), "CA": _first_row_only(cd0, n), "CL": ndm_first, "CN": ndm_first,
               "CM": moment, "CLA": _first_row_only(cna / per_degree, n), "CMA": _first_row_only(cma / per_degree, n),
               "CYB": ndm_first, "CNB": ndm_first, "CLB": ndm_first}
    scalars = {"CLA": cna / per_degree, "XAC_CR": xac, "DCM_DCN": per_normal, "CD0": cd0,
               "CD0_LINE": cd0}  # the Fortran prints "**  CD0=" under the page
    return LiftingSurfaceAlone(alpha, columns, scalars)
