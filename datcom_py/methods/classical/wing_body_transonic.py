"""Wing-body (straight-tapered wing) at transonic speed: the interference
factors at the flight Mach number, the lift-curve slope, the lift over
alpha and the zero-lift drag, as Digital DATCOM's routines WBTRAN (K_W(B),
K_B(W)), WBCLB (CL) and TRSONI (CD0) form them.

Reference: USAF DATCOM §4.3.1.2 (Figs. 4.3.1.2-10 slender-body K_W(B),
K_B(W); -11A/B K_B(W) from the carry-over chart when beta A (1 + l)
(1 + tan L_LE / beta) > 4; -12A k_W(B), k_B(W) for the incidence), §4.3.3.1
(CD0 = CD0 body + CD0 exposed wing); Fortran WBTRAN, WBCLB, TRSONI of
lkampoli/DATCOM DIGITAL/datcom.f (read to learn how they are applied).
Validity: STMACH < M < 1.4; d/b < 1/3 (larger bodies add the body-vortex
term of WBCLB/BODOWG, not implemented). Slopes per degree on SREF.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from functools import lru_cache
from importlib import resources

import numpy as np

from datcom_py.charts.fortran_tables import HOLD, LINEAR, PARABOLA, chart_table, family_value, line_lookup
from datcom_py.charts.fortran_tables import value as tbfunx
from datcom_py.methods.classical.wing_body_drag import (drag_due_to_lift_regression, regression_over_alpha,
                                                        regression_terms)
from datcom_py.methods.classical.wing_tables import MethodNotImplemented
from datcom_py.methods.classical.wing_transonic import transonic_wing_columns
from datcom_py.results import Flag

RAD = 180.0 / math.pi


@dataclass(frozen=True)
class TransonicInterference:
    """K_W(B), K_B(W) at the flight Mach number (WBTRAN) and the incidence
    factors k_W(B), k_B(W) (WBCLB); ``carryover_chart``: K_B(W) came from
    Fig. 4.3.1.2-11A/B (True) or -10 (False)."""

    diameter_over_span: float
    k_wing_body: float
    k_body_wing: float
    incidence_wing_body: float
    incidence_body_wing: float
    carryover_chart: bool


def _beta(mach: float) -> float:
    if mach == 1.0:
        return 1.0e-7
    return math.sqrt(abs(mach * mach - 1.0))


def transonic_interference(*, mach: float, semispan: float, exposed_semispan: float, exposed_aspect_ratio: float,
                           exposed_taper: float, tan_le: float, exposed_root_chord: float, root_chord: float,
                           xw: float, body_length: float, wing_cla: float, exposed_area: float,
                           sref: float) -> TransonicInterference:
    """K_W(B) (Fig. 4.3.1.2-10 at d/b) and K_B(W) at ``mach``.

    K_B(W): Fig. 4.3.1.2-10 when M = 1 or beta A_e (1 + l_e)(1 + tan L_LE /
    beta) <= 4 (triangular exposed panel: beta A_e <= 1); else the
    carry-over chart, -11A when (XW + c_r)/l_B <= 1 (afterbody), -11B
    otherwise, at (beta d / c_r,e ; beta / tan L_LE), divided by
    RAD beta (S/S_e) CLa_W (1 + l_e)(b/d - 1). Below M = 1 beta is
    sqrt(1 - M^2), as the Fortran takes it. ``wing_cla`` [1/deg on sref].
    Reference: USAF DATCOM §4.3.1.2; Fortran WBTRAN.
    """
    diameter = 2.0 * (semispan - exposed_semispan)
    ratio = diameter / (2.0 * semispan)
    tan_le = tan_le if tan_le != 0.0 else 1.0e-5
    beta = _beta(mach)
    if mach == 1.0:
        chart = False
    elif exposed_taper == 0.0:
        chart = beta * exposed_aspect_ratio > 1.0
    else:
        chart = beta * exposed_aspect_ratio * (1.0 + exposed_taper) * (1.0 + tan_le / beta) > 4.0
    kwb = line_lookup((semispan - exposed_semispan) / semispan, *chart_table("fig4_3_1_2_10a"))
    if chart:
        x, p = beta * diameter / exposed_root_chord, beta / tan_le
        name = "fig4_3_1_2_11b" if (xw + root_chord) / body_length > 1.0 else "fig4_3_1_2_11a"
        reading = family_value(name, x, p, (PARABOLA, LINEAR), (HOLD, HOLD))
        kbw = reading / (RAD * beta * (sref / exposed_area) * wing_cla * (exposed_taper + 1.0)
                         * (2.0 * semispan / diameter - 1.0))
    else:
        kbw = line_lookup(ratio, *chart_table("fig4_3_1_2_10b"))
    iwb = tbfunx(ratio, *chart_table("fig4_3_1_2_12a1"))
    ibw = tbfunx(ratio, *chart_table("fig4_3_1_2_12a2"))
    return TransonicInterference(ratio, float(kwb), float(kbw), float(iwb), float(ibw), chart)


def transonic_wing_body_slope(*, wing_cla: float, body_cla: float, factors: TransonicInterference) -> float:
    """CLa_WB = CLa_B + (K_W(B) + K_B(W)) CLa_W [1/deg] (WBTRAN CLA)."""
    return body_cla + (factors.k_wing_body + factors.k_body_wing) * wing_cla


def transonic_wing_body_lift(alpha_deg, *, wing_cla: float, body_cla: float, factors: TransonicInterference,
                             incidence_deg: float, body_zero_lift_deg: float = 0.0) -> np.ndarray:
    """CL of the wing-body over alpha [WBCLB, without wing or body CL
    curves at transonic speed]: CLa_WB (alpha + alpha_0 body) + (k_W(B) +
    k_B(W)) CLa_W i_W. Raises MethodNotImplemented for d/b >= 1/3 (the
    body-vortex term). Reference: USAF DATCOM §4.3.1.2; Fortran WBCLB."""
    if factors.diameter_over_span >= 1.0 / 3.0:
        raise MethodNotImplemented("transonic wing-body CL with d/b >= 1/3 (body-vortex term, BODOWG) "
                                   "is not implemented yet")
    alpha = np.asarray(alpha_deg, dtype=float) + body_zero_lift_deg
    slope = transonic_wing_body_slope(wing_cla=wing_cla, body_cla=body_cla, factors=factors)
    incidence = (factors.incidence_wing_body + factors.incidence_body_wing) * wing_cla * incidence_deg
    return slope * alpha + incidence


REGRESSION_REASON = "TRANSONIC WING-BODY DRAG REGRESSION COEFFICIENTS (WBCDL, TBTRN)"


def _rows(values, present):
    return np.where(present, values, np.nan), np.where(present, int(Flag.VALUE), int(Flag.BLANK))


def transonic_page_columns(alpha_deg, *, cl, cla: float, cd0: float, cyb: float, cnb: float, cma: float,
                           cdl=None):
    """The WING-BODY page columns at a transonic point, as the Fortran
    prints them (shared/oracle-gen/gen_wingbody_001 at M 0.64): CL and CLA
    on every row; CD = CD0, CN, CA (CNCA from CL and CD), CMA, CYB, CNB on
    the first row; CM NDM on the first row. ``cdl``: the drag regression's
    CD(alpha) where its gate admits the configuration (TRANCD: CD = CD0 +
    CDL on every row, CN and CA with it); all NaN: its transonic
    coefficients are missing, so CD, CN, CA are left out. Returns
    (columns, missing) with ``missing`` the column -> reason of those left
    out (CLB is the caller's)."""
    alpha = np.asarray(alpha_deg, dtype=float)
    n, first = len(alpha), np.arange(len(alpha)) == 0
    cl = np.asarray(cl, dtype=float)
    columns = transonic_wing_columns(n, cd0=cd0, cla=cla, cma=cma)
    columns["CL"] = (cl, np.full(n, int(Flag.VALUE)))
    columns["CLA"] = (np.full(n, cla), np.full(n, int(Flag.VALUE)))
    cd, present = np.full(n, cd0), first
    missing = {}
    if cdl is not None:
        cd = cd0 + np.asarray(cdl, dtype=float)
        present = np.isfinite(cd)
        if not present.any():
            missing = {name: REGRESSION_REASON for name in ("CD", "CN", "CA")}
    cos_a, sin_a = np.cos(np.radians(alpha)), np.sin(np.radians(alpha))
    columns["CD"] = _rows(cd, present)
    columns["CN"] = _rows(cl * cos_a + cd * sin_a, present)
    columns["CA"] = _rows(cd * cos_a - cl * sin_a, present)
    columns["CYB"] = _rows(np.full(n, cyb), first)
    columns["CNB"] = _rows(np.full(n, cnb), first)
    return columns, missing


# TABLES: the Mach nodes of the regression tables, and TBTRN's block offsets in BTRN (IM 5..10)
REGRESSION_MACHS = (0.00, 0.60, 0.70, 0.80, 0.90, 0.95, 1.00, 1.10, 1.20, 1.30, 1.40, 1.50, 2.00, 2.50)


@lru_cache(maxsize=1)
def _btrn() -> np.ndarray:
    """TBTRN's 1376 coefficients in its own order (the chart file's rows)."""
    chart = resources.files("datcom_py.charts").joinpath("data", "wingbody_cd_regression_transonic.csv").read_text()
    rows = [line.split(",") for line in chart.splitlines() if line and not line.startswith("#")][1:]
    return np.array([[float(v) for v in r[2:]] for r in rows]).reshape(-1)


def _tbtrn(im: int, ia: int) -> np.ndarray:
    """TBTRN's 16 coefficients of Mach block ``im`` (5..10) at alpha index
    ``ia`` (1 = 0 deg: zeros); the address past a block's last alpha falls
    into the next block, as the Fortran's does."""
    if ia == 1:
        return np.zeros(16)
    offset = {5: 0, 6: 288, 7: 464}.get(im, (im - 8) * 240 + 656)
    start = (ia - 2) * 16 + offset
    return _btrn()[start:start + 16]


def transonic_regression_coefficients(mach: float, alpha: float) -> np.ndarray | None:
    """b0..b15 of the drag regression at 0.9 < ``mach`` <= 1.3 (TABLES with
    TBTRN): linear in |alpha| between whole degrees and in Mach between the
    table's nodes; None where TABLES gives NDM (|alpha| above 11 deg below
    M 1, 12 below 1.1, 15 above) and above M 1.3 (TBSUP, not transcribed)."""
    alp = abs(alpha)
    limit = 11 if mach < 1.0 else (12 if mach < 1.1 else 15)
    if alp > limit or not 0.9 < mach <= 1.3:
        return None
    ia = min(int(alp), limit - 1)
    i = next(k for k in range(1, len(REGRESSION_MACHS)) if REGRESSION_MACHS[k - 1] <= mach <= REGRESSION_MACHS[k])
    blocks = []
    for im in (i, i + 1):  # Fortran IM1 = I-1, IM2 = I with 1-based M(I)
        lo, hi = _tbtrn(im, ia + 1), _tbtrn(im, ia + 2)
        blocks.append(lo + (hi - lo) * (alp - ia))
    m1, m2 = REGRESSION_MACHS[i - 1], REGRESSION_MACHS[i]
    return blocks[0] + (blocks[1] - blocks[0]) * (mach - m1) / (m2 - m1)


def transonic_drag_due_to_lift_regression(alpha_deg, *, mach: float, aspect_ratio: float, tan_le_sweep: float,
                                          thickness_ratio: float, nose_length_ratio: float,
                                          afterbody_length_ratio: float, taper_ratio: float,
                                          leading_edge_radius: float, twist_deg: float, max_camber: float,
                                          design_cl: float, reynolds_mac: float, transition: float = 0.0):
    """The wing-body drag due to lift of the Fortran's regression (WBCDL) at
    any Mach number up to 1.3: up to M 0.9 ``wing_body_drag.drag_due_to_lift_regression``
    (TBSUB), above it the TBTRN tables (``transonic_regression_coefficients``)
    on the same sixteen terms; NaN where the tables give no value.
    Reference: Fortran WBCDL, TABLES, TBTRN. [-] on SREF."""
    inputs = dict(mach=mach, aspect_ratio=aspect_ratio, tan_le_sweep=tan_le_sweep, thickness_ratio=thickness_ratio,
                  nose_length_ratio=nose_length_ratio, afterbody_length_ratio=afterbody_length_ratio,
                  taper_ratio=taper_ratio, leading_edge_radius=leading_edge_radius, twist_deg=twist_deg,
                  max_camber=max_camber, design_cl=design_cl, reynolds_mac=reynolds_mac, transition=transition)
    if mach <= 0.9:
        return drag_due_to_lift_regression(alpha_deg, **inputs)
    terms = regression_terms(**{k: v for k, v in inputs.items() if k != "mach"})
    return regression_over_alpha(alpha_deg, terms, lambda a: transonic_regression_coefficients(mach, a))


@lru_cache(maxsize=1)
def _cm0_table() -> tuple[np.ndarray, np.ndarray]:
    text = resources.files("datcom_py.charts").joinpath("data", "wingbody_cm0_regression.csv").read_text()
    rows = [line.split(",") for line in text.splitlines() if line and not line.startswith("#")][1:]
    data = np.array([[float(v) for v in r] for r in rows])
    return data[:, 0], data[:, 1:]


def zero_lift_moment_regression(*, mach: float, aspect_ratio: float, tan_le: float, thickness_ratio: float,
                                nose_length_ratio: float, afterbody_length_ratio: float, taper_ratio: float,
                                leading_edge_radius: float, twist_deg: float, max_camber: float, design_cl: float,
                                reynolds: float, transition: float, wing_height: float, diameter_ratio: float,
                                vertical_tail: float = 0.0, horizontal: float = 0.0) -> float | None:
    """Wing-body CM0 by the Fortran's regression (WBCM0, coefficients
    TABLEC over Mach, end values held), or None outside its gate (M <= 2.5,
    1.6 <= A <= 6, 0 <= tan L_LE <= 2.74748, 0.025 <= t/c <= 0.1, 2.2 <= l_N
    <= 8.4, 0.3 <= l_A <= 5.6, 0 <= lambda <= 1, 0 <= r_LE <= 0.015, -9.4 <=
    twist <= 0, 0 <= camber <= 0.0263, 0 <= CL_design <= 0.45). ``reynolds``
    held within 8e5..8e6; ``twist_deg`` in degrees (not radians, unlike the
    drag regression). Reference: Fortran WBCM0, TABLEC (TRACM0 passes the
    Mach number times the MAC as its Reynolds number, so 8e5)."""
    ranges = ((mach, -math.inf, 2.5), (aspect_ratio, 1.6, 6.0), (tan_le, 0.0, 2.74748),
              (thickness_ratio, 0.025, 0.100), (nose_length_ratio, 2.2, 8.4), (afterbody_length_ratio, 0.3, 5.6),
              (taper_ratio, 0.0, 1.0), (leading_edge_radius, 0.0, 0.015), (twist_deg, -9.4, 1.0e-30),
              (max_camber, 0.0, 0.0263), (design_cl, 0.0, 0.45))
    if any(not lo <= v <= hi for v, lo, hi in ranges):
        return None
    machs, table = _cm0_table()
    c = np.array([tbfunx(mach, machs, table[:, i]) for i in range(table.shape[1])])
    rn = min(max(reynolds, 8.0e5), 8.0e6)
    terms = np.array([1.0, 1.0 / aspect_ratio, aspect_ratio, tan_le, thickness_ratio, nose_length_ratio,
                      afterbody_length_ratio, taper_ratio, taper_ratio ** 2, transition, leading_edge_radius,
                      twist_deg, max_camber, design_cl, wing_height, vertical_tail, horizontal, diameter_ratio,
                      rn / 1.0e6])
    return float(c @ terms)
