"""Wing (straight-tapered) alone at transonic speed: the force-break Mach
number, the lift-curve slope faired between the subsonic value and M = 1.4,
and the zero-lift drag, as Digital DATCOM's routine TRSONI forms them, and
the WING ALONE page they make (CD0 and CLA on the first row; CL, CM, CN,
CA, CYB, CNB and CLB have no transonic wing-alone method: NDM).

Reference: USAF DATCOM §4.1.3.2 (transonic lift-curve slope: Figs.
4.1.3.2-53A/B force break, -54A/B/C slope at and after the force break,
Eq. 4.1.3.2-49 below it), §4.1.5.1 (transonic zero-lift drag: friction at
M = 0.6, Fig. 4.1.5.1-26, cutoff Fig. 4.1.5.1-27, wave drag Fig.
4.1.5.1-29); Fortran TRSONI, TRANF and the page routines (lkampoli/DATCOM
DIGITAL/datcom.f), read to learn how the figures are applied; our code.
Validity: STMACH < M < TSMACH (1.4), straight-tapered planforms.
Units: slopes per degree on SREF, lengths [ft], roughness [in].
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from datcom_py.charts.fortran_tables import HOLD, LINEAR, PARABOLA, chart_table, family_value, line_lookup
from datcom_py.charts.fortran_tables import value as tbfunx
from datcom_py.geometry.planform import Planform
from datcom_py.methods.classical.transonic_fairing import UNUSED, fairing
from datcom_py.methods.classical.wing import LiftingSurfaceAlone
from datcom_py.methods.classical.wing_drag import DEFAULT_ROUGHNESS_IN, skin_friction
from datcom_py.methods.classical.wing_moment import moment_reference_from_root
from datcom_py.methods.classical.wing_tables import MethodNotImplemented
from datcom_py.methods.classical.wing_transonic_m14 import lift_slope_at_14
from datcom_py.methods.classical.wing_transonic_moment import (transonic_aerodynamic_center,
                                                               transonic_wing_moment_slope)
from datcom_py.results import Flag

RAD = 180.0 / math.pi
#: the Mach numbers (before the cos^0.5 Lc/4 stretch) of the wave-drag table (TRSONI XMTD)
WAVE_DRAG_MACHS = (0.60, 0.65, 0.70, 0.75, 0.80, 0.85, 0.90, 0.925, 0.950, 0.975, 1.000, 1.050, 1.100,
                   1.200, 1.400)
PAGE_NDM = ("CL", "CM", "CN", "CA", "CYB", "CNB")


def force_break_mach(*, thickness_ratio: float, aspect_ratio: float, half_chord_sweep_rad: float) -> tuple[float, float]:
    """(M_FB at zero sweep, M_FB) of the exposed wing [-].

    Reference: USAF DATCOM Figs. 4.1.3.2-53A (t/c in percent, exposed A)
    and -53B (half-chord sweep [rad], M_FB0), as TRSONI reads them
    (INTERX flags: 53A t/c (2, 2), A (2, -1); 53B sweep (0, 2), M_FB0 (2, 0)).
    """
    mfb0 = family_value("fig4_1_3_2_53a", 100.0 * thickness_ratio, aspect_ratio,
                        (PARABOLA, PARABOLA), (PARABOLA, HOLD))
    mfb = family_value("fig4_1_3_2_53b", half_chord_sweep_rad, mfb0, (HOLD, PARABOLA), (PARABOLA, HOLD))
    return float(mfb0), float(mfb)


def helmholtz_slope(*, aspect_ratio: float, beta: float, tan_half_chord: float, k: float) -> float:
    """CLa [1/deg] on the planform's own area, USAF DATCOM Eq. 4.1.3.2-a:
    2 pi A / (2 + sqrt(A^2 beta^2 / k^2 (1 + tan^2 Lc/2 / beta^2) + 4))."""
    root = math.sqrt((aspect_ratio / k) ** 2 * (beta * beta + tan_half_chord ** 2) + 4.0)
    return 2.0 * math.pi * aspect_ratio / RAD / (2.0 + root)


@dataclass(frozen=True)
class TransonicLiftSlope:
    """The lift-curve-slope fairing of TRSONI: ``machs`` (M_sub, M_FB,
    M_FB + 0.07, M_FB + 0.14, 1.4) and ``slopes`` at them [1/deg on SREF],
    the end slopes dCLa/dM, and ``value`` at the flight Mach number.
    ``slopes[-1]`` is None when the M = 1.4 value was not needed (and not
    computed). ``mach06_slope``: CLa at M = 0.6 (TRA(70))."""

    mfb0: float
    mfb: float
    k: float
    machs: tuple[float, ...]
    slopes: tuple[float | None, ...]
    left_slope: float
    value: float
    mach06_slope: float


def transonic_lift_slope(planform: Planform, *, thickness_ratio: float, section_slope_m0_per_deg: float, mach: float,
                         sref: float, supersonic_slope=None) -> TransonicLiftSlope:
    """The wing's CLa [1/deg on ``sref``] at a transonic ``mach``.

    k = cla(M=0) / 2 pi (section slope at M = 0 per rad); below the force
    break Eq. 4.1.3.2-a on the exposed panel at M_sub = min(0.75, M_FB -
    0.1, M); at M_FB the Eq. 4.1.3.2-a value at beta_FB (0 above 0.98) times
    Fig. 4.1.3.2-54A; at M_FB + 0.07 and + 0.14 that value times (1 - a/c)
    and (1 - b/c), Figs. 4.1.3.2-54B, -54C; at 1.4 the supersonic value;
    faired by TRANF. ``supersonic_slope``: a callable giving (CNa at 1.4,
    dCNa/dM there) [1/deg on ``sref``], needed only for Mach numbers at or
    above M_FB + 0.07 (else MethodNotImplemented: TRANWG's Figs.
    4.1.3.2-56/-60 are not implemented).
    Reference: USAF DATCOM §4.1.3.2; Fortran TRSONI (wing part), TRANF.
    """
    ar, t = planform.aspect_ratio_exposed, 100.0 * thickness_ratio
    tan_half = planform.tan_sweep(0.5)
    mfb0, mfb = force_break_mach(thickness_ratio=thickness_ratio, aspect_ratio=ar,
                                 half_chord_sweep_rad=math.atan(tan_half))
    k = section_slope_m0_per_deg * RAD / (2.0 * math.pi)
    area = planform.area_exposed / sref
    a_over_c = family_value("fig4_1_3_2_54b", t, ar, (HOLD, LINEAR), (PARABOLA, PARABOLA))
    correction = family_value("fig4_1_3_2_54a", t, ar, (PARABOLA, PARABOLA), (LINEAR, PARABOLA))
    b_over_c = line_lookup(t, *chart_table("fig4_1_3_2_54c"), PARABOLA, LINEAR)
    beta_fb = 0.0 if mfb > 0.98 else math.sqrt(1.0 - mfb * mfb)
    at_break = helmholtz_slope(aspect_ratio=ar, beta=beta_fb, tan_half_chord=tan_half, k=k) * correction * area
    mach06 = helmholtz_slope(aspect_ratio=ar, beta=0.8, tan_half_chord=tan_half, k=k) * area
    m_sub = min(0.75, mfb - 0.1, mach)
    beta = math.sqrt(1.0 - m_sub * m_sub)
    slope_sub = helmholtz_slope(aspect_ratio=ar, beta=beta, tan_half_chord=tan_half, k=k) * area
    arg2 = (ar / k) ** 2
    root = math.sqrt(arg2 * (beta * beta + tan_half ** 2) + 4.0)
    left = m_sub * 2.0 * math.pi * ar / RAD * arg2 * area / ((2.0 + root) ** 2 * root)  # d(Eq. a)/dM
    machs = (m_sub, mfb, mfb + 0.07, mfb + 0.14, 1.4)
    slopes = [slope_sub, at_break, (1.0 - a_over_c) * at_break, (1.0 - b_over_c) * at_break, None]
    right = 0.0
    if mach >= machs[2]:
        if supersonic_slope is None:
            raise MethodNotImplemented("transonic wing CLa at or above M_FB + 0.07 needs the M = 1.4 supersonic "
                                       "wing CNa (Figs. 4.1.3.2-56, -60), not implemented yet")
        slopes[-1], right = supersonic_slope()
    table = [s if s is not None else 0.0 for s in slopes]
    value = fairing(machs, table, left, right, mach)
    return TransonicLiftSlope(mfb0, mfb, k, machs, tuple(slopes), left, value, mach06)


@dataclass(frozen=True)
class TransonicZeroLiftDrag:
    cd0: float
    skin_friction: float  # Cf at M = 0.6 on the exposed MAC
    friction: float  # CDf on sref
    wave: float  # CDw on sref at the flight Mach number


def transonic_zero_lift_drag(planform: Planform, *, thickness_ratio: float, thickness_station: float, mach: float,
                             reynolds_per_ft: float, sref: float,
                             roughness_in: float = DEFAULT_ROUGHNESS_IN) -> TransonicZeroLiftDrag:
    """CD0 of the exposed wing at a transonic ``mach`` [on ``sref``].

    Friction: Cf of Fig. 4.1.5.1-26 at M = 0.6 on the exposed MAC with the
    cutoff Reynolds number of Fig. 4.1.5.1-27 at M = 0.6, times
    (1 + L t/c) 2 S_exp/S, L = 1.2 (2.0 when x_t/c < 0.30). Wave drag:
    Fig. 4.1.5.1-29 at the fifteen Mach numbers WAVE_DRAG_MACHS /
    sqrt(cos Lc/4), times (t/c)^(5/3) cos^2.5 Lc/4 S_exp/S, faired by TRANF.
    ERRATA (kept for parity): TRSONI scales only the subsonic side of Fig.
    4.1.5.1-29; the supersonic-side points keep the array's "no value"
    (1e-30), so above M_eff = 1 the wave drag fades to 0.
    Reference: USAF DATCOM §4.1.5.1; Fortran TRSONI (CD0 part), FIG26, TRANF.
    """
    cbar = planform.mac_exposed
    area = planform.area_exposed / sref
    intercept = tbfunx(0.6, *chart_table("fig4_1_5_1_27"))
    cutoff = (12.0 * cbar / roughness_in) ** 1.0482 * 10.0 ** intercept  # Fig. 4.1.5.1-27
    cf = skin_friction(min(cutoff, cbar * reynolds_per_ft), 0.60)
    form = 1.2 if thickness_station >= 0.30 else 2.0
    friction = cf * (1.0 + form * thickness_ratio) * 2.0 * area
    cos_quarter = math.cos(math.atan(planform.tan_sweep(0.25)))
    stretch = math.sqrt(cos_quarter)
    t13 = thickness_ratio ** (1.0 / 3.0)
    scale = thickness_ratio ** 1.666 * cos_quarter ** 2.5 * area
    machs, waves = [], []
    for m in WAVE_DRAG_MACHS:
        machs.append(m / stretch)
        if m > 1.0:
            waves.append(UNUSED)
            continue
        x = math.sqrt(abs(m * m - 1.0)) / t13
        waves.append(family_value("fig4_1_5_1_29_subsonic", x, planform.aspect_ratio_exposed * t13,
                                  (HOLD, HOLD), (HOLD, PARABOLA)) * scale)
    wave = fairing(machs, waves, 0.0, 0.0, mach)
    return TransonicZeroLiftDrag(wave + friction, cf, friction, wave)


def _first_row(value: float, n: int, rest: int = int(Flag.BLANK)):
    values = np.full(n, np.nan)
    flags = np.full(n, rest, dtype=int)
    values[0], flags[0] = value, int(Flag.VALUE)
    return values, flags


def _ndm_first_row(n: int, rest: int = int(Flag.BLANK)):
    flags = np.full(n, rest, dtype=int)
    flags[0] = int(Flag.NDM)
    return np.full(n, np.nan), flags


def transonic_wing_columns(n: int, *, cd0: float, cla: float, cma: float | None = None) -> dict:
    """The WING ALONE page columns at a transonic point, as the Fortran
    prints them (shared/oracle-gen/gen_wing_006 at M 0.62): CD = CD0, CLA
    and CMA on the first row; CL, CM, CN, CA, CYB, CNB NDM on the first row
    and blank below; CLB NDM on every row. ``cma`` None: left out (the
    caller names it missing)."""
    columns = {"CD": _first_row(cd0, n), "CLA": _first_row(cla, n)}
    for name in PAGE_NDM:
        columns[name] = _ndm_first_row(n)
    columns["CLB"] = (np.full(n, np.nan), np.full(n, int(Flag.NDM), dtype=int))
    if cma is not None:
        columns["CMA"] = _first_row(cma, n)
    return columns


CMA_REASON = "transonic wing CMA (§4.1.4.2, Figs. 4.1.4.2-26, -30, -33)"


def transonic_wing_alone(planform: Planform, *, mach: float, reynolds_per_ft: float, alpha_deg, sref: float,
                         section_slope_m0_per_deg: float, thickness_ratio: float, thickness_station: float,
                         delta_y: float, cbarr: float, xcg: float, xw: float = 0.0, incidence_deg: float = 0.0,
                         with_body: bool = False, roughness_in: float = DEFAULT_ROUGHNESS_IN):
    """The WING ALONE page of a straight-tapered wing at a transonic
    ``mach`` (``wing.LiftingSurfaceAlone``): CD0 and CLA on the first row,
    the columns without a transonic wing-alone method NDM (see
    ``transonic_wing_columns``); CMA is named in ``missing``.
    ``thickness_ratio``: the section's t/c as the section module finds it
    on its stations (WGIN(16); 0.170049 for a NACA 0017 card);
    ``section_slope_m0_per_deg``: the section lift-curve slope at M = 0
    (CLAMO); ``delta_y`` its Delta-y [percent chord] (the M = 1.4 end of
    the fairing, ``wing_transonic_m14``, read only at or above M_FB + 0.07).
    CMA (``wing_transonic_moment``) about XCG: for the wing alone its
    distance aft of the apex XW, with a body the station the subsonic
    methods use (A(173), ``wing_moment.moment_reference_from_root``).
    Scalars: CLA, CD0, CF (Cf at M = 0.6), MFB0, MFB, CLA06, XAC (exposed
    root chords), XREF [ft aft of the exposed root leading edge].
    Reference: USAF DATCOM §§4.1.3.2, 4.1.5.1; Fortran TRSONI and the
    transonic page of gen_wing_006 (shared/oracle-gen).
    """
    if planform.kind != "straight":
        raise MethodNotImplemented(f"transonic methods for a {planform.kind} wing (DATCOM: straight-tapered only "
                                   "in TRSONI) are not implemented")
    alpha = np.asarray(alpha_deg, dtype=float)
    slope = transonic_lift_slope(planform, thickness_ratio=thickness_ratio,
                                 section_slope_m0_per_deg=section_slope_m0_per_deg, mach=mach, sref=sref,
                                 supersonic_slope=lambda: lift_slope_at_14(planform, delta_y=delta_y, sref=sref))
    drag = transonic_zero_lift_drag(planform, thickness_ratio=thickness_ratio, thickness_station=thickness_station,
                                    mach=mach, reynolds_per_ft=reynolds_per_ft, sref=sref, roughness_in=roughness_in)
    xac = transonic_aerodynamic_center(planform, thickness_ratio=thickness_ratio, mach=mach, mfb=slope.mfb)
    reference = (moment_reference_from_root(planform, xcg=xcg, xw=xw, incidence_deg=incidence_deg) if with_body
                 else xcg - xw)
    cma = transonic_wing_moment_slope(xac_root_chords=xac, exposed_root_chord=planform.chord_root_exposed,
                                      reference_from_root=reference, cbarr=cbarr, cla=slope.value)
    columns = transonic_wing_columns(len(alpha), cd0=drag.cd0, cla=slope.value, cma=cma)
    scalars = {"CLA": slope.value, "CD0": drag.cd0, "CF": drag.skin_friction, "MFB0": slope.mfb0, "MFB": slope.mfb,
               "CLA06": slope.mach06_slope, "XAC": xac, "XREF": reference, "CMA": cma}
    return LiftingSurfaceAlone(alpha, columns, scalars, {})
