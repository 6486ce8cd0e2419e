"""The wing-body with a two-panel wing (cranked, WGPLNF TYPE 3, or double
delta, TYPE 2) at subsonic Mach numbers.

The Fortran runs the same wing-body build-up for every planform (WBAERO:
WBDRAG, WBLIFT, WBCM, then SUBLAT's wing-body part); what changes with two
panels is the planform numbers it reads from WTGEOM's array A(...), and
the rolling-moment sum of SUBLAT (label 1120 for the panels, then the
``WINGIN(15) .NE. STRA`` branch before label 1230). The drag-due-to-lift
regression of WBCD is gated on a straight-tapered wing (``WINGIN(15) .EQ.
STRA``): a two-panel wing-body takes CD0_WB + CDL_W + CDL_B.

Reference: lkampoli/DATCOM DIGITAL/datcom.f, routines WTGEOM (A(7), A(10),
A(27), A(38), A(44), A(49), A(62), A(86), A(161)), M29O35 (STB(1), STB(4),
STB(63), STB(72)), SUBLAT (STB(13), STB(14), STB(128)-STB(134), BW(181..));
USAF DATCOM §4.3.1.2, §4.3.2.1, §5.2.2.1. Checked against the Fortran's
reports ``shared/oracle-gen/gen_cranked_001..007``. Lengths in the deck's
unit, angles [deg], derivatives [1/deg].
"""

from __future__ import annotations

import math

import numpy as np

from datcom_py.charts import load_chart
from datcom_py.charts import fortran_tables as tables
from datcom_py.charts.fortran_tables import HOLD, LINEAR, PARABOLA, family_value, line_lookup
from datcom_py.engine.pages import not_computed_note, part_cells, static_block
from datcom_py.engine.surface_part import panel_friction, planform_page
from datcom_py.methods.classical import wing_body_lateral as lat
from datcom_py.methods.classical.wing_body_geometry import ExposedPlanform, WingBodyGeometry
from datcom_py.methods.classical.wing_body_lift import body_vortex_factors, interference_factors
from datcom_py.methods.classical.wing_body_moment import carryover_center_of_pressure
from datcom_py.methods.classical.wing_lateral import effective_dihedral
from datcom_py.results import Block, Cell, Flag, Note, Page

DEG_PER_RAD = 180.0 / math.pi
_TAPERS = (0.0, 0.5, 1.0)


def is_two_panel(planform) -> bool:
    """A cranked or double-delta planform (the wing-body route of this module)."""
    return planform.kind in ("cranked", "double-delta")


def _tan_deg(angle_deg: float) -> float:
    return math.tan(math.radians(angle_deg))


def exposed_numbers(planform) -> ExposedPlanform:
    """The exposed-wing numbers of a two-panel planform as WTGEOM stores
    them: exposed root chord A(10), exposed taper A(27), exposed aspect
    ratio A(7), the tangents of the exposed (area-weighted cosine) sweeps
    A(38), A(44), A(56), theoretical taper A(118), aspect ratio A(120), MAC
    A(122), and the MAC quarter chord aft of the apex A(161)."""
    return ExposedPlanform(
        exposed_root_chord=planform.chord_root_exposed, exposed_taper=planform.taper_exposed,
        exposed_aspect_ratio=planform.aspect_ratio_exposed, tan_le=_tan_deg(planform.sweep_deg(0.0)),
        tan_c4=_tan_deg(planform.sweep_deg(0.25)), tan_te=_tan_deg(planform.sweep_deg(1.0)),
        taper=planform.taper, aspect_ratio=planform.aspect_ratio, mac=planform.mac,
        x_quarter_mac=planform.x_mac_quarter_chord)


def two_panel_geometry(planform, *, xw: float, zw: float, incidence_deg: float) -> WingBodyGeometry:
    """The wing-body geometry of a two-panel wing on a body (XW, ZW, ALIW of
    SYNTHS). The body diameter at the wing is 2 (SSPN - SSPNE); the exposed
    root leading edge lies 0.5 d tan(L_LE,inboard) cos(ALIW) behind XW
    (BD(66)); the tip mid-chord at XW + BD(66) + (SSPNE - SSPNOP)
    tan(L_LE,in) + SSPNOP tan(L_LE,out) + CHRDTP/2 (STB(63)); the side-force
    wing height STB(1) takes the inboard dihedral DHDADI over the body
    radius, the rolling-moment height STB(4) the theoretical root quarter
    chord (M29O35)."""
    exposed = exposed_numbers(planform)
    diameter = 2.0 * (planform.semi_span - planform.semi_span_exposed)
    cos_i, sin_i = math.cos(math.radians(incidence_deg)), math.sin(math.radians(incidence_deg))
    tan_le_in = planform.tan_sweep(0.0, "inboard")  # A(62)
    tan_le_out = planform.tan_sweep(0.0, "outboard")  # A(86)
    root_le = 0.5 * diameter * tan_le_in * cos_i  # BD(66)
    tip_mid = (xw + root_le + planform.semi_span_outboard * tan_le_out
               + planform.span_inboard_exposed * tan_le_in + planform.chord_tip / 2.0)
    return WingBodyGeometry(
        semispan=planform.semi_span, exposed_semispan=planform.semi_span_exposed,
        exposed_root_chord=exposed.exposed_root_chord, exposed_taper=exposed.exposed_taper,
        exposed_aspect_ratio=exposed.exposed_aspect_ratio, tan_le_exposed=exposed.tan_le,
        tan_c4_exposed=exposed.tan_c4, tan_le_inboard=tan_le_in, x_quarter_mac=xw + exposed.x_quarter_mac,
        xw=xw, zw=zw, incidence_deg=incidence_deg, aspect_ratio=planform.aspect_ratio, wing_area=planform.area,
        cos_half_chord_sweep=math.cos(math.radians(planform.sweep_deg(0.5))),  # A(49)
        nose_to_tip_mid_chord=tip_mid,
        sideforce_wing_height=-zw + (0.25 * exposed.exposed_root_chord + root_le) * sin_i
        - 0.5 * diameter * _tan_deg(planform.dihedral_inboard_deg),
        roll_wing_height=-zw + planform.chord_root / 4.0 * sin_i,
        effective_dihedral_deg=planform.dihedral_inboard_deg,
    )


def panel_roll_terms(aspect: float, half_sweep_deg: float, taper: float, mach: float) -> tuple[float, float, float]:
    """(Clb/CL)_Lambda (Fig. 5.1.2.1-27), K_M_Lambda (Fig. 5.1.2.1-28a) and
    (Clb/CL)_A (Fig. 5.1.2.1-28b) of one panel, with the look-up end rules
    of SUBLAT label 1120. The wing-body sum takes the chart values whatever
    the panel's aspect ratio (the wing alone switches to -2/(3 A) below 1)."""
    per_taper = [float(family_value(f"fig5_1_2_1_27_taper{int(round(t * 100)):03d}", abs(half_sweep_deg), aspect,
                                    (LINEAR, PARABOLA), (HOLD, PARABOLA))) for t in _TAPERS]
    sweep = float(line_lookup(taper, _TAPERS, per_taper, HOLD, HOLD))
    cos_half = math.cos(math.radians(half_sweep_deg))
    compressibility = float(family_value("fig5_1_2_1_28a", cos_half * mach, aspect / cos_half,
                                         x_rules=(PARABOLA, PARABOLA), p_rules=(HOLD, LINEAR)))
    return sweep, compressibility, float(family_value("fig5_1_2_1_28b", aspect, taper))


def two_panel_rolling_moment(cl_wing_body, planform, geometry: WingBodyGeometry, *, mach: float, sref: float,
                             blref: float, effective_dihedral_deg: float, fuselage_factor: float) -> np.ndarray:
    """Cl_beta of a two-panel wing-body over alpha [1/deg] (SUBLAT)::

        Cl_beta = [CL_WB (K_f (S_i K_i + S_o K_o) + A_i + A_o) + dCl_Gamma
                   + dCl_zW S_W/S] 2 SSPN / BLREF

    S, K, A the panels' Fig. 5.1.2.1-27, -28a, -28b values (inboard: the
    theoretical inboard panel, A(163), A(25), half-chord sweep A(70);
    outboard: the outboard panel extended to mid inboard exposed span,
    A(168), A(169), A(94)); the body effect on dihedral dCl_Gamma = -0.0005
    sqrt(A) Gamma (d/b)^2 (STB(13)) and the wing-height effect dCl_zW =
    1.2 sqrt(A) z_W d / (57.3 b^2/2) (STB(14)), A the theoretical aspect
    ratio. ERRATA (SUBLAT): the panel terms are summed unweighted and
    without the S_W/S of the straight-wing form; reproduced for parity."""
    _, root_out, _, aspect_out = planform.outboard_extended
    s_in, k_in, a_in = panel_roll_terms(planform.aspect_ratio_inboard, planform.sweep_deg(0.5, "inboard"),
                                         planform.taper_inboard, mach)
    s_out, k_out, a_out = panel_roll_terms(aspect_out, planform.sweep_deg(0.5, "outboard"),
                                            planform.chord_tip / root_out, mach)
    span = 2.0 * planform.semi_span
    diameter = 2.0 * (planform.semi_span - planform.semi_span_exposed)
    root_a = math.sqrt(planform.aspect_ratio)
    body_dihedral = -0.0005 * root_a * effective_dihedral_deg * (diameter / span) ** 2  # STB(13)
    height = 1.2 * geometry.roll_wing_height * diameter * root_a / (DEG_PER_RAD * 2.0 * planform.semi_span ** 2)
    per_cl = fuselage_factor * (s_in * k_in + s_out * k_out) + a_in + a_out
    cl = np.asarray(cl_wing_body, float)
    return (cl * per_cl + body_dihedral + height * planform.area / sref) * span / blref


def two_panel_clb_column(cl_wing_body, planform, geometry: WingBodyGeometry, *, point, ref):
    """The CLB column (values, flags) of a two-panel wing-body: K_f of Fig.
    5.2.2.1-26 at A / cos(L_c/2,exposed) and the tip mid-chord station
    (STB(8)), then ``two_panel_rolling_moment``."""
    kf = lat.fuselage_sweep_factor(aspect_ratio=geometry.aspect_ratio, cos_half_chord_sweep=geometry.cos_half_chord_sweep,
                                   nose_to_tip_mid_chord=geometry.nose_to_tip_mid_chord, span=2.0 * geometry.semispan)
    clb = two_panel_rolling_moment(cl_wing_body, planform, geometry, mach=point.mach, sref=ref["SREF"],
                                   blref=ref["BLREF"], effective_dihedral_deg=effective_dihedral(planform),
                                   fuselage_factor=kf)
    clb = np.asarray(clb, float)
    return clb, np.full(clb.shape, int(Flag.VALUE))


def _no_method_columns(n: int) -> dict:
    """Every static column NDM on the first row (blank below), CLB NDM on
    every row: the wing-alone page of a transonic two-panel wing."""
    first = np.where(np.arange(n) == 0, int(Flag.NDM), int(Flag.BLANK))
    columns = {name: (np.full(n, np.nan), first) for name in ("CD", "CL", "CM", "CN", "CA", "CLA", "CMA", "CYB", "CNB")}
    columns["CLB"] = (np.full(n, np.nan), np.full(n, int(Flag.NDM)))
    return columns


def transonic_columns(body_result, body, geometry: WingBodyGeometry, numbers, *, point, ref, n: int,
                      effective_dihedral_deg: float) -> tuple[dict, dict]:
    """The WING-BODY columns of a two-panel wing at a transonic Mach number
    and the columns not computed (name -> reason): the Fortran has no
    transonic method for a wing that is not straight-tapered (CL, CM, CN,
    CA, CLA, CMA print NDM on the first row, CLB NDM on every row); its CD
    is the body's zero-lift drag alone (BW(1) = BD(59) + BD(60), checked
    with ``DUMP CASE`` on gen_cranked_006 at M 0.7), CYB and CNB the
    wing-body sideslip terms of SUBLAT, which leaves before the rolling
    moment when TRANSN (USAF DATCOM §5.2.1.1, §5.2.3.1)."""
    first = np.arange(n) == 0
    blank_after = np.where(first, int(Flag.NDM), int(Flag.BLANK))
    columns = {name: (np.full(n, np.nan), blank_after) for name in ("CL", "CM", "CN", "CA", "CLA", "CMA")}
    columns["CLB"] = (np.full(n, np.nan), np.full(n, int(Flag.NDM)))
    cd0 = float(body_result.properties["ZERO LIFT DRAG"][0])

    def first_row(value):
        return np.where(first, value, np.nan), np.where(first, int(Flag.VALUE), int(Flag.BLANK))

    columns["CD"] = first_row(cd0)
    diameter = 2.0 * (geometry.semispan - geometry.exposed_semispan)
    cla_body = float(body_result.columns["CLA"][0][0])
    columns["CYB"] = first_row(lat.wing_body_sideforce(
        body_cn_alpha=cla_body, wing_height=geometry.sideforce_wing_height, body_depth=diameter,
        effective_dihedral_deg=effective_dihedral_deg))
    missing = {}
    if body.zu is not None or body.zl is not None:  # the side geometry of a round body only
        columns["CNB"] = (np.full(n, np.nan), np.full(n, int(Flag.BLANK)))
        missing["CNB"] = "CNB OF A CAMBERED BODY (SECTION 5.2.3.1)"
    else:
        side = lat.round_body_side_geometry(body.x, np.sqrt(np.asarray(body.s, float) / math.pi))
        columns["CNB"] = first_row(lat.wing_body_yawing_moment(
            body=side, xcg=ref["XCG"], body_reynolds=point.reynolds_per_ft * numbers.length, sref=ref["SREF"],
            blref=ref["BLREF"]))
    return columns, missing


TRANSONIC_PART_NOTE = Note("TRANSONIC TWO-PANEL WING-BODY: THE CLA-B(W) K-W(B) LINE OF THE PART PAGES",
                           "THE FORTRAN PRINTS UNSET VALUES THERE", verb="NOT PRINTED")


def transonic_pages(case, flight, point, body_result, setup, options, common):
    """The WING-BODY page of a two-panel wing at a transonic point
    (``transonic_columns``; layout of ``shared/oracle-gen/gen_cranked_005``
    at M 0.77). ``setup``: the wing-body engine's (body, planform, data,
    ref, geometry, exposed, numbers). With BUILD, the body-alone page and
    a wing-alone page of NDM first. With PART, the first PART page as
    the Fortran prints it there (checked on gen_cranked_006 with PART at
    M 0.7): the planform rows with NA for every drag and friction cell (no
    transonic two-panel wing drag method); its next page, the CLA-B(W)
    line alone, holds unset values (1.000E-30) in the Fortran's report and
    is not made (TRANSONIC_PART_NOTE)."""
    pages = [transonic_page(case, flight, point, body_result, setup, common)]
    if case.build:  # the body-alone page, then the wing's: no transonic two-panel method (gen_cranked_006 + BUILD)
        pages[:0] = [Page(kind="static", blocks=[static_block(body_result.columns, flight.alpha_deg, flight.alpha_given,
                                                             case.deriv)], **{**common, "configuration": "BODY ALONE"}),
                     Page(kind="static", blocks=[static_block(_no_method_columns(len(flight.alpha_deg)),
                                                             flight.alpha_deg, flight.alpha_given, case.deriv)],
                          **{**common, "configuration": "WING ALONE"})]
    if case.part:
        _, planform, _, ref, geometry, _, _ = setup
        page = planform_page(planform, xw=geometry.xw, xcg=ref["XCG"], cd0=Flag.NA, cf=None,
                             panel_cf=(Flag.NA, Flag.NA), **common)
        page.title = "wing-body"
        page.scalars.update(part_cells(body_result.properties))
        page.marks = [TRANSONIC_PART_NOTE]
        pages.append(page)
    return pages


def transonic_page(case, flight, point, body_result, setup, common):
    """The WING-BODY page of a two-panel wing at a transonic point."""
    body, planform, _, ref, geometry, _, numbers = setup
    columns, missing = transonic_columns(body_result, body, geometry, numbers, point=point, ref=ref,
                                         n=len(flight.alpha_deg), effective_dihedral_deg=effective_dihedral(planform))
    block = static_block(columns, flight.alpha_deg, flight.alpha_given, case.deriv)
    return Page(kind="static", blocks=[block], marks=not_computed_note(missing), **common)


def part_auxiliary_page(case, planform, body_result, wing_result, ref, options, point, common):
    """The first PART page of a two-panel wing-body at a subsonic point
    (layout of the Fortran's report for gen_cranked_001 with a PART card,
    ``fixtures/dcm/cranked``): the body-alone BASIC BODY PROPERTIES, then
    the wing's XCG line and its five BASIC PLANFORM PROPERTIES rows, with
    the exposed wing's zero-lift drag and the panels' friction
    coefficients (AXPRNT). The page that follows is ``carryover_page``."""
    xw = case.get("SYNTHS", "XW")
    xw = float(xw[0] if isinstance(xw, tuple) else xw) if xw is not None else 0.0
    two_panel = is_two_panel(planform)
    page = planform_page(planform, xw=xw, xcg=ref["XCG"], cd0=float(wing_result.scalars["CD0"]),
                         cf=None if two_panel else float(wing_result.scalars["CF"]),
                         panel_cf=panel_friction(planform, point, options) if two_panel else None, **common)
    page.title = "wing-body"
    page.scalars.update(part_cells(body_result.properties))
    page.notes = []
    return page


CARRYOVER_COLUMNS = ("ALPHA", "IV-B(W)", "IV-W(H)", "IV-B(H)", "GAMMA/2*PI*ALPHA*V*R", "(GAMMA/2*PI*ALPHA*V*R)T")


def _vortex_unset(alpha_deg, *, x_quarter_mac: float, body_max_radius: float) -> np.ndarray:
    """Where BODOWG leaves Gamma/(2 pi alpha V r) unset (printed NDM): at
    |alpha| >= 6 deg when the vortex separation station of Fig.
    4.3.1.3-13a lies behind the wing's MAC quarter chord (x_d <= 0)."""
    alpha = np.abs(np.asarray(alpha_deg, float))
    curve = load_chart("fig4_3_1_3_13a").curves[0]
    station = x_quarter_mac / body_max_radius
    return np.array([a >= 6.0 and a * (station - tables.value(a, *curve)) <= 0.0 for a in alpha])


def carryover_page(flight, point, wing_result, setup, cbarr: float, common):
    """The second PART page of a subsonic wing-body (Fortran's main
    program, FORMAT 1720 and 1740): CLA-B(W) = K_B(W) CLa_W, CLA-W(B) =
    K_W(B) CLa_W (CLa_W the wing-alone slope at the first alpha), K-B(W),
    K-W(B) (Figs. 4.3.1.2-10a/b), XAC/C-B(W) the carry-over lift's centre
    x'_ac c_re / CBARR (Fig. 4.3.2.2-36); per alpha the body-vortex
    interference factor IV-B(W) and strength Gamma/(2 pi alpha V r)
    (§4.3.1.3, BODOWG), NA for the tail columns. Layout of the Fortran's
    report for gen_cranked_001 with PART (``fixtures/dcm/cranked``)."""
    _, _, _, _, geometry, _, numbers = setup
    diameter = 2.0 * (geometry.semispan - geometry.exposed_semispan)
    factors = interference_factors(body_diameter=diameter, semispan=geometry.semispan,
                                   incidence_deg=geometry.incidence_deg)
    cla = float(wing_result.scalars["CLA"])
    xac = carryover_center_of_pressure(
        exposed_aspect_ratio=geometry.exposed_aspect_ratio, exposed_taper=geometry.exposed_taper,
        tan_le_exposed=geometry.tan_le_exposed, tan_c4_exposed=geometry.tan_c4_exposed,
        exposed_root_chord=geometry.exposed_root_chord, body_diameter=diameter, semispan=geometry.semispan,
        beta=math.sqrt(1.0 - point.mach ** 2))
    alpha = np.asarray(flight.alpha_deg, float)
    influence, strength = body_vortex_factors(alpha, x_quarter_mac=geometry.x_quarter_mac,
                                              body_max_radius=numbers.max_radius, semispan=geometry.semispan,
                                              exposed_taper=geometry.exposed_taper)
    unset = _vortex_unset(alpha, x_quarter_mac=geometry.x_quarter_mac, body_max_radius=numbers.max_radius)
    na = Cell.marker(Flag.NA)
    rows = [(Cell.number(float(a)), Cell.number(float(i)), na, na,
             Cell.marker(Flag.NDM) if u else Cell.number(float(g)), na)
            for a, i, g, u in zip(alpha, influence, strength, unset)]
    scalars = {"CLA-B(W)": factors.k_body_wing * cla, "CLA-W(B)": factors.k_wing_body * cla,
               "K-B(W)": factors.k_body_wing, "K-W(B)": factors.k_wing_body,
               "XAC/C-B(W)": xac * geometry.exposed_root_chord / cbarr}
    return Page(kind="auxiliary", title="wing-body", blocks=[Block("carryover", CARRYOVER_COLUMNS, rows)],
                scalars={k: Cell.number(float(v)) for k, v in scalars.items()}, **common)


def part_page(case, flight, point, body_result, wing_result, setup, options, common):
    """The PART pages of a subsonic two-panel wing-body point as one Page:
    ``part_auxiliary_page`` with the ``carryover_page`` block and scalars
    (printed as the next page by ``report.planform.wing_body_lines``)."""
    _, planform, _, ref, _, _, _ = setup
    page = part_auxiliary_page(case, planform, body_result, wing_result, ref, options, point, common)
    carryover = carryover_page(flight, point, wing_result, setup, ref["CBARR"], common)
    page.blocks += carryover.blocks
    page.scalars.update(carryover.scalars)
    return page
