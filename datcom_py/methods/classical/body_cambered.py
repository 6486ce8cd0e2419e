"""Subsonic lift, pitching moment and drag of a cambered (asymmetric) body.

Reference: USAF DATCOM §4.2.1.2 and §4.2.2.1, method for bodies with camber
(upper and lower contours ZU, ZL): zero-lift angle and Cm0 from thin-body
camber integrals, normal force from the
potential and viscous factors KP and KV of the body's planform aspect
ratio (Figs. 4.2.1.2-36A/B) with the viscous-flow onset angle of Fig.
4.2.1.2-37, centres of pressure from the planform; drag as §4.2.3.1 (subsonic).
As Digital DATCOM's BODOPT applies them (lkampoli/DATCOM
``DIGITAL/datcom.f``). Validity: subsonic Mach numbers. Angles in degrees,
slopes per degree, coefficients on SREF [ft^2] and CBARR [ft].

ERRATA (kept for parity): the zero-lift-angle integral stops one station
short of the base (19 of the 20 stations); the body's maximum width is
taken at the base, not at the largest section, for Fig. 4.2.1.2-37; the
camber line is measured from the end chord evaluated at x, not x - x(1),
so it differs from ``BodyGeometry.camber`` when the first station is not
at x = 0.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from datcom_py.charts.fortran_tables import HOLD, PARABOLA, chart_table, family_value, value
from datcom_py.charts.fortran_tables import trapezoid
from datcom_py.geometry.body import BodyGeometry
from datcom_py.geometry.stations import resample

RAD = 180.0 / math.pi
UNUSED = 1.0e-30


def viscous_onset_angle(width_over_depth, fineness):
    """Angle of attack [deg] where the viscous crossflow starts, vs base
    width/depth a/b and fineness ratio (scalars or arrays, broadcast).

    Reference: USAF DATCOM Fig. 4.2.1.2-37 as Digital DATCOM tabulates and
    reads it in BODOPT: TLINEX with parabolic extrapolation in both
    variables (flags 2, 2, 2, 2), 0.1 % snapping inside.
    """
    return family_value("fig4_2_1_2_37", fineness, width_over_depth,
                        (PARABOLA, PARABOLA), (PARABOLA, PARABOLA))


@dataclass(frozen=True)
class CamberedTerms:
    alpha0: float  # [deg] zero-lift angle
    cm0: float  # [-] zero-lift pitching moment
    planform_area: float  # [ft^2]
    kp: float  # Fig. 4.2.1.2-36A
    kv: float  # Fig. 4.2.1.2-36B
    alpha_v: float  # [deg] Fig. 4.2.1.2-37
    dx_potential: float  # (xcg - x_cp,potential)/l [-]
    dx_viscous: float  # (xcg - x_centroid)/l [-]
    cla: float  # [1/deg]
    cma: float  # [1/deg]


def _camber_integrals(body: BodyGeometry, sref: float, cbarr: float):
    """Zero-lift angle [deg], Cm0 and planform area (BODOPT's first half)."""
    x, zu, zl, length = body.x, body.zu, body.zl, body.length
    z0, zn = 0.5 * (zu[0] + zl[0]), 0.5 * (zu[-1] + zl[-1])
    slope = (zn - z0) / (x[-1] - x[0])
    depth = zu - zl
    depth[1:] = np.where(depth[1:] == 0.0, UNUSED, depth[1:])
    camber = zl + 0.5 * depth - (x * slope + z0)
    xe, xol, _ = resample(x, x / length)
    _, zpol, _ = resample(x, camber / length)
    inner = slice(1, 19)
    root = np.sqrt(xol[inner] - xol[inner] ** 2)
    alph = np.zeros(20)
    cmp_ = np.zeros(20)
    alph[inner] = zpol[inner] / ((1.0 - xol[inner]) * root)
    cmp_[inner] = zpol[inner] * (1.0 - 2.0 * xol[inner]) / root
    alpha0 = -trapezoid(alph[:19], xol[:19]) / math.pi * RAD
    _, ye, _ = resample(x, body.r)
    sp = 2.0 * trapezoid(ye, xe)
    cm0 = 2.0 * trapezoid(cmp_, xol) * (sp / sref) * (length / cbarr)
    return alpha0, cm0, sp, xe, ye, depth


def _station_before(body: BodyGeometry, i: int) -> tuple[float, float]:
    """Station and radius before station ``i``. ERRATA (kept for parity):
    when the widest station is the first, the Fortran reads past the start
    of its arrays, taking NX as the station and the 20th perimeter entry
    (unset, 1e-30, unless the body has 20 stations) as the radius."""
    if i > 0:
        return float(body.x[i - 1]), float(body.r[i - 1])
    return float(body.nx), float(body.p[19]) if body.nx >= 20 else UNUSED


def cambered_terms(body: BodyGeometry, *, sref: float, cbarr: float, xcg: float
                   ) -> CamberedTerms:
    """The constants of the cambered-body method (see module docstring)."""
    alpha0, cm0, sp, xe, ye, depth = _camber_integrals(body, sref, cbarr)
    x, r, length = body.x, body.r, body.length
    imax = int(np.argmax(r))
    ymax = float(r[imax])
    aspect = 4.0 * ymax * ymax / sp
    y95 = 0.96 * ymax
    x_before, r_before = _station_before(body, imax)
    x95 = x_before + (x[imax] - x_before) * (y95 - r_before) / (r[imax] - r_before)
    kp = value(aspect, *chart_table("fig4_2_1_2_36a"), HOLD, PARABOLA)
    kv = value(aspect, *chart_table("fig4_2_1_2_36b"), HOLD, PARABOLA)
    deff = math.sqrt(4.0 * body.s[-1] / math.pi)
    if deff == 0.0:
        ratio, fineness = 3.0, 10.0
    else:
        ratio, fineness = 2.0 * r[-1] / depth[-1], length / deff
    n95 = int(np.nonzero(x >= x95)[0][0]) + 1
    tx, ty = x[:n95].copy(), r[:n95].copy()
    tx[-1], ty[-1] = x95, y95
    xe95, ye95, _ = resample(tx, ty)
    a95max = 2.0 * trapezoid(ye95, xe95)
    alpha_v = viscous_onset_angle(ratio, fineness)
    with np.errstate(divide="ignore", invalid="ignore"):  # degenerate: NaN, as the Fortran
        expon = np.float64(2.0 * y95 * x95) / np.float64(a95max) - 1.0
        xcp_potential = 2.0 * expon / (2.0 * expon + 1.0)
    dx_potential = xcg / length - xcp_potential * (x95 / length)
    strips = 0.5 * np.diff(xe) * (ye[1:] + ye[:-1])
    moment = float(np.sum(2.0 * strips * (xe[:-1] + np.diff(xe) / 2.0)))
    dx_viscous = xcg / length - (moment / sp) / length
    scale = (sp / sref) * (length / cbarr)
    return CamberedTerms(alpha0, cm0, sp, kp, kv, alpha_v, dx_potential, dx_viscous,
                         kp * sp / (RAD * sref), kp * dx_potential * scale / RAD)


def cambered_coefficients(alpha_deg, terms: CamberedTerms, *, cd0: float, sref: float,
                          cbarr: float, length: float) -> dict[str, np.ndarray]:
    """CN, CM, CD and CL over alpha [deg] [BODOPT alpha loop].

    CN = (KP sin a' cos a' + KV sin^2(a - a_v)) Sp/Sref with a' = a - a0
    (the viscous term zero below a_v); CD = CD0 + CN sin a';
    CM = Cm0 + (potential and viscous CN times their arms) Sp/Sref l/c;
    CL = (CN - CD sin a)/cos a.
    """
    alpha = np.asarray(alpha_deg, dtype=float)
    shifted = (alpha - terms.alpha0) / RAD
    sa, ca = np.sin(shifted), np.cos(shifted)
    cnp = terms.kp * sa * ca
    cnv = np.where(alpha <= terms.alpha_v, 0.0,
                   terms.kv * np.sin((alpha - terms.alpha_v) / RAD) ** 2)
    area = terms.planform_area / sref
    cn = (cnp + cnv) * area
    cd = cn * sa + cd0
    scale = area * length / cbarr
    cm = terms.cm0 + cnp * terms.dx_potential * scale + cnv * terms.dx_viscous * scale
    cl = (cn - cd * np.sin(alpha / RAD)) / np.cos(alpha / RAD)
    return {"CL": cl, "CM": cm, "CD": cd, "CN": cn}
