"""Subsonic body-alone lift, pitching moment and drag (axisymmetric body).

Reference: USAF DATCOM §4.2.1.1 (CNalpha from apparent mass, Fig.
4.2.1.1-20), §4.2.1.2 (normal force at angle of attack by the
viscous-crossflow method of Allen and Perkins, Figs. 4.2.1.2-35A/B),
§4.2.2.1 (Cmalpha) and §4.2.3.1 (subsonic zero-lift drag with Figs.
4.1.5.1-26/27), in the form Digital DATCOM's BODYRT applies them (lkampoli/DATCOM ``DIGITAL/datcom.f``). Validity: subsonic
Mach numbers (M <= STMACH, 0.6 by default), any angle of attack the
crossflow method is used for in DATCOM. Angles in degrees; CLA and CMA per
degree; coefficients on SREF [ft^2] and CBARR [ft].

ERRATA (kept for parity): the viscous-crossflow integrals run from the
station x0 (§4.2.1.1) to the base over the deck's stations from the
first one at or behind x0 (that station is moved to x0), so a body whose
last station is the first behind x0 has no crossflow term, as in the
Fortran.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from datcom_py.charts.fortran_tables import (
    HOLD,
    LINEAR,
    PARABOLA,
    chart_table,
    value,
    value_and_slope,
)
from datcom_py.charts.fortran_tables import trapezoid
from datcom_py.geometry.body import BodyGeometry
from datcom_py.geometry.stations import cone_frustum_volume, resample
from datcom_py.methods.classical.body_supersonic import _ellipse_factors
from datcom_py.methods.classical.body_tables import skin_friction

RAD = 180.0 / math.pi


@dataclass(frozen=True)
class ZeroLiftDrag:
    """§4.2.3.1 subsonic zero-lift drag on SREF: friction (with form factor),
    base, total."""

    friction: float
    base: float
    total: float
    skin_friction: float  # Cf of Fig. 4.1.5.1-26 [-]
    reynolds: float  # length Reynolds number used (cut off by roughness)
    base_area: float  # [ft^2], at least 0.3 of the largest section


def zero_lift_drag(body: BodyGeometry, *, mach: float, reynolds_per_ft: float,
                   sref: float, roughness: float, friction_mach: float | None = None
                   ) -> ZeroLiftDrag:
    """Subsonic zero-lift drag of the body [-] on ``sref`` [ft^2].

    Reference: USAF DATCOM §4.2.3.1 [BODYRT]: CD0 = Cf (1 + 60/(l/d)^3 +
    0.0025 l/d) Swet/S + 0.029 (db/d)^3 / sqrt(CDf) S/Sref, Cf from Fig.
    4.1.5.1-26 at the smaller of the length Reynolds number and the
    roughness cutoff of Fig. 4.1.5.1-27 (``roughness`` k [in], the
    Fortran's ROUGFC). ``friction_mach`` replaces the Mach number in Fig.
    4.1.5.1-26 (the Fortran uses 0.6 in the transonic range).
    """
    length = body.length
    smax = body.max_area
    base_area = 0.3 * smax if body.base_area <= 0.3 * smax else body.base_area
    rn_length = reynolds_per_ft * length
    mx, intercept = chart_table("body_fig4_1_5_1_27")
    cutoff = (12.0 * length / roughness) ** 1.0482 * 10.0 ** value(mach, mx, intercept)
    rn = min(rn_length, cutoff)
    cf = skin_friction(rn, mach if friction_mach is None else friction_mach)
    fineness = body.fineness_ratio
    cdf_max = cf * (1.0 + 60.0 / fineness ** 3 + 0.0025 * fineness) * body.wetted_area / smax
    base_ratio = math.sqrt(base_area * 4.0 / math.pi) / body.max_diameter
    cdb = 0.029 * (base_ratio ** 3 / math.sqrt(cdf_max) * smax / sref)
    cdf = cdf_max * smax / sref
    return ZeroLiftDrag(cdf, cdb, cdf + cdb, cf, rn, base_area)


@dataclass(frozen=True)
class SlenderBodyTerms:
    """Potential-flow and crossflow constants of §4.2.1 / §4.2.2."""

    k2_k1: float  # apparent-mass factor, Fig. 4.2.1.1-20
    x0: float  # [ft] station where potential flow stops adding lift
    s0: float  # [ft^2] area at x0
    cla: float  # [1/deg] §4.2.1.1
    cma: float  # [1/deg] §4.2.2.1, about xcg on cbarr
    eta: float  # Fig. 4.2.1.2-35A
    crossflow_area: float  # [ft^2] int 2r dx / 2 aft of x0 (the Fortran's RIN)
    crossflow_moment: float  # [ft^3] int r x dx aft of x0 (RXDFI)


def _x1_station(body: BodyGeometry) -> float:
    """x1 of Fig. 4.2.1.1-20: the base for a body that never contracts,
    else the station of steepest contraction (largest -dS/dx)."""
    if np.all(np.diff(body.s) >= 0.0):
        return body.length
    slopes = -value_and_slope(body.x, body.x, body.s, PARABOLA, LINEAR)[1]
    return float(body.x[int(np.argmax(slopes))])


def slender_body_terms(body: BodyGeometry, *, sref: float, cbarr: float, xcg: float
                       ) -> SlenderBodyTerms:
    """CNalpha, Cmalpha and the crossflow integrals of the body.

    Reference: USAF DATCOM §4.2.1.1 [BODYRT], CNa = 2 (k2-k1) S0/Sref [1/rad],
    x0 = 0.378 l + 0.527 x1; §4.2.2.1, Cma = 2 (k2-k1)/(Sref c) *
    (xcg S0 - int_0^x0 x dS/dx dx) [1/rad] (both returned per degree);
    Fig. 4.2.1.2-35A eta at the fineness ratio. As BODYRT: integrals on 20
    equally spaced stations, x0 beyond the body held at the last station.
    """
    x, s, r = body.x.copy(), body.s.copy(), body.r
    length = body.length
    x0 = 0.378 * length + 0.527 * _x1_station(body)
    if x0 <= length:
        s0, s_ref, l_ref = value(x0, x, s), body.max_area, length
    else:
        x0 = length
        s0 = s_ref = float(s[-1])
        l_ref = length
    fineness = l_ref / math.sqrt(s_ref * 4.0 / math.pi)
    fx, fy = chart_table("fig4_2_1_1_20")
    k2_k1 = value(fineness, fx, fy, PARABOLA, LINEAR)
    cla = 2.0 * k2_k1 * s0 / (RAD * sref)
    behind = np.nonzero(x >= x0)[0]
    last = int(behind[0]) if behind.size else len(x) - 1
    x[last], s[last] = x0, s0
    changes = [k for k in range(1, last + 1) if s[k] != s[k - 1]]
    nose_end = changes[-1] if changes else 0
    xe, _, dsdx = resample(x[:nose_end + 1], s[:nose_end + 1])
    moment_integral = trapezoid(dsdx * xe, xe)
    cma = xcg * cla / cbarr - 2.0 * k2_k1 / (RAD * sref * cbarr) * moment_integral
    xr, rr, _ = resample(x[last:], r[last:])
    ex, ey = chart_table("fig4_2_1_2_35a")
    eta = value(body.fineness_ratio, ex, ey, PARABOLA, PARABOLA)
    return SlenderBodyTerms(k2_k1, x0, s0, cla, cma, eta,
                            trapezoid(rr, xr), trapezoid(rr * xr, xr))


def crossflow_drag_coefficient(crossflow_mach: np.ndarray) -> np.ndarray:
    """cdc of a circular cylinder vs crossflow Mach number M |sin a| [-].

    Reference: USAF DATCOM Fig. 4.2.1.2-35B (subsonic table of BODYRT),
    end values held outside 0 <= Mc <= 1.
    """
    cx, cy = chart_table("fig4_2_1_2_35b_subsonic")
    return value(np.atleast_1d(np.asarray(crossflow_mach, dtype=float)), cx, cy, HOLD, HOLD)


def subsonic_coefficients(body: BodyGeometry, *, mach: float, alpha_deg: np.ndarray,
                          terms: SlenderBodyTerms, cd0: float, sref: float,
                          cbarr: float, xcg: float) -> dict[str, np.ndarray]:
    """CN (the Fortran stores it as CL), CM and CD over alpha [BODYRT].

    Reference: USAF DATCOM §4.2.1.2 [BODYRT], CN = CNa a + 2 eta cdc sin^2 a
    int_x0^l r dx / Sref; the matching moment about xcg on cbarr; CD = CD0
    + CN sin a. Angles [deg].
    """
    alpha = np.asarray(alpha_deg, dtype=float)
    sina = np.sin(alpha / RAD)
    sign = np.where(alpha < 0.0, -1.0, 1.0)
    cdc = crossflow_drag_coefficient(mach * np.abs(sina))
    potential = terms.cla * alpha
    viscous = 2.0 * sina ** 2 * terms.eta * cdc * terms.crossflow_area / sref * sign
    cn = potential + viscous
    cm = terms.cma * alpha - 2.0 * sina ** 2 * cdc * terms.eta * (
        terms.crossflow_moment - xcg * terms.crossflow_area) / (cbarr * sref) * sign
    cd = cd0 + potential * sina + viscous * sina
    return {"CL": cn, "CM": cm, "CD": cd, "CN_POTENTIAL": potential, "CN_VISCOUS": viscous}


def jorgensen_coefficients(body: BodyGeometry, *, mach: float, alpha_deg, terms: SlenderBodyTerms,
                           drag: ZeroLiftDrag, sref: float, cbarr: float, xcg: float
                           ) -> dict[str, np.ndarray]:
    """CN, CM, CA, CL, CD over alpha by Jorgensen's method (METHOD=2) [BODYJM].

    Reference: Jorgensen, NASA TR R-474 (1977), as Digital DATCOM's BODYJM
    applies it after BODYRT: CN = [A3 sin 2a cos(a/2) (CN/CN)s +
    Sp eta cdc sin a |sin a| (CN/CN)n] / Sref, with A3 = CNa Sref/2 [per rad]
    for a circular body (else the base area); CM likewise about xcg with the
    planform centroid; CA = CD0 cos^2 a. ``terms``/``drag`` are BODYRT's.
    Angles [deg]; coefficients on sref [ft^2], cbarr [ft].
    """
    alpha = np.asarray(alpha_deg, dtype=float)
    a = alpha / RAD
    req = body.equivalent_radius
    volume = cone_frustum_volume(req, body.x)
    sp = 2.0 * trapezoid(req, body.x)
    xc = 2.0 * trapezoid(req * body.x, body.x) / sp
    sb, length = drag.base_area, body.length
    a1 = (volume - sb * (length - xcg)) / (sref * cbarr)
    a2 = sp * (xcg - xc) / (sref * cbarr)
    a3 = sb
    if body.ellip == 1.0:
        a1 = terms.cma * RAD / 2.0
        a3 = terms.cla * sref * RAD / 2.0
    potential, viscous = _ellipse_factors(body.ellip)
    cdc = crossflow_drag_coefficient(mach * np.abs(np.sin(a)))
    fa = np.sin(2.0 * a) * np.cos(a / 2.0)
    cross = terms.eta * cdc * np.sin(a) * np.abs(np.sin(a)) * viscous
    cn = (a3 * fa * potential + sp * cross) / sref
    cm = a1 * fa * potential + a2 * cross
    ca = drag.total * np.cos(a) ** 2
    cl = cn * np.cos(a) - ca * np.sin(a)
    cd = ca * np.cos(a) + cn * np.sin(a)
    return {"CN": cn, "CM": cm, "CA": ca, "CL": cl, "CD": cd}
