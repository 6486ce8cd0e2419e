"""Supersonic body-alone lift, pitching moment and drag.

Reference: USAF DATCOM §4.2.1.1 (CNa of nose-cylinder bodies, Figs.
4.2.1.1-21A/B, boattail and flare increments Figs. 4.2.1.1-22A/B),
§4.2.1.2 (viscous crossflow, Fig. 4.2.1.2-35B), §4.2.2.1 (centre of
pressure, Figs. 4.2.2.1-23A/B, -24, -25A), §4.2.3.1 (nose and afterbody
wave drag Figs. 4.2.3.1-27/28, afterbody interference Fig. 4.2.3.1-44A,
base drag Fig. 4.2.3.1-60, skin friction Figs. 4.1.5.1-26/27), as Digital
DATCOM's SYPBOD applies them (lkampoli/DATCOM ``DIGITAL/datcom.f``).
Validity: M >= TSMACH (1.4 by default). BNOSE 1 cone, else ogive; BTAIL 1
cone, 2 ogive, else no afterbody; BLN/BLA nose and afterbody lengths.
Angles in degrees; coefficients on SREF [ft^2] and CBARR [ft].

Base pressure behind boattails and flares from Figs. 4.2.3.1-50 (ogive)
and -55 (cone), otherwise Fig. 4.2.3.1-60.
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
    family_value,
    line_lookup,
    snap_interp,
    value,
)
from datcom_py.charts.fortran_tables import trapezoid
from datcom_py.errors import UnsupportedConfiguration
from datcom_py.geometry.body import BodyGeometry
from datcom_py.geometry.stations import cone_frustum_volume
from datcom_py.methods.classical.body_tables import skin_friction, volume_value

RAD = 180.0 / math.pi


@dataclass(frozen=True)
class Diameters:
    """Nose, cylinder-end and base diameters [ft] and lengths [ft]."""

    dn: float
    d1: float
    d2: float
    ln: float
    la: float
    lt: float  # boattail/flare length (0 without afterbody)
    tail: bool


def diameters(body: BodyGeometry) -> Diameters:
    """Diameters at the nose end, the afterbody start and the base, as
    SYPBOD reads them from the radius table (0.1 % snapping)."""
    if body.bln is None:
        raise UnsupportedConfiguration("supersonic body: BLN (nose length) is required")
    ln = body.bln
    la = body.bla if body.bla is not None else 0.0
    tail = body.btail in (1.0, 2.0)
    lb = body.length
    lt = lb - (ln + la) if tail else 0.0
    dia = lambda x: 2.0 * snap_interp(x, body.x, body.r)  # noqa: E731
    dn = dia(ln)
    if not tail and la == 0.0:
        d1 = d2 = dn
    elif not tail:
        d1 = d2 = dia(ln + la)
    elif la == 0.0:
        d1, d2 = dn, dia(lb)
    else:
        d1, d2 = dia(ln + la), dia(lb)
    if d2 == 0.0:
        d2 = 0.3 * (dn + d1) / 2.0
    return Diameters(dn, d1, d2, ln, la, lt, tail)


def _ellipse_factors(ellip: float) -> tuple[float, float]:
    """(CN/CN_circle potential, viscous) of an elliptical body [SYPBOD]."""
    aob = 1.0 / ellip if ellip < 1.0 else ellip
    potential = aob if ellip < 1.0 else 1.0 / aob
    viscous = 1.0
    if ellip < 1.0:
        e = 1.0 - 1.0 / aob ** 2
        viscous = 1.5 * math.sqrt(aob) * (-1.0 / aob ** 2 / e ** 1.5
                                          * math.log(aob * (1.0 + math.sqrt(e))) + 1.0 / e)
    elif ellip > 1.0:
        viscous = 1.5 * math.sqrt(1.0 / aob) * (aob ** 2 / (aob ** 2 - 1.0) ** 1.5
                                                * math.atan(math.sqrt(aob ** 2 - 1.0))
                                                - 1.0 / (aob ** 2 - 1.0))
    return potential, viscous


def normal_force_slope(body: BodyGeometry, g: Diameters, beta: float, sref: float):
    """(CNa on sref [1/deg], CNa of the nose-cylinder [1/rad], its tail
    increment, tail angle [rad]) -- Figs. 4.2.1.1-21A/B, -22A/B."""
    fn, fa = g.ln / g.dn, g.la / ((g.dn + g.d1) / 2.0)
    if body.bnose == 1.0:
        cna_nc = family_value("fig4_2_1_1_21b", beta / fn, fa / fn, (LINEAR, LINEAR), (HOLD, PARABOLA))
    else:
        cna_nc = family_value("fig4_2_1_1_21a", beta / fn, fa / fn, (LINEAR, PARABOLA), (HOLD, PARABOLA))
    delta, theta = 0.0, 0.0
    if g.tail and g.d2 / g.d1 <= 1.0:
        theta = math.atan(0.5 * (g.d1 - g.d2) / g.lt)
        tx, ty = chart_table("fig4_2_1_1_22a")
        delta = snap_interp(g.lt / g.d1 / beta, tx, ty) * (1.0 - (g.d2 / g.d1) ** 2)
    elif g.tail:
        theta = math.atan(0.5 * (g.d2 - g.d1) / g.lt)
        tx, ty = chart_table("fig4_2_1_1_22b")
        delta = line_lookup(g.d2 / g.d1, tx, ty, HOLD, PARABOLA) * math.cos(theta) ** 2
    cna = (cna_nc + delta) * math.pi * g.d1 ** 2 / (4.0 * RAD * sref)
    return cna, cna_nc, delta, theta


def moment_slope(body: BodyGeometry, g: Diameters, beta: float, cna_nc: float, delta: float,
                 theta: float, *, xcg: float, sref: float, cbarr: float) -> float:
    """Cma on sref, cbarr about xcg [1/deg] -- Figs. 4.2.2.1-23A/B, -24, -25A."""
    fn, fa = g.ln / g.dn, g.la / ((g.dn + g.d1) / 2.0)
    lbp = g.ln + g.la
    v1, side = beta / fn, "left"
    if v1 > 1.0:
        v1, side = 1.0 / v1, "right"
    shape = "b" if body.bnose == 1.0 else "a"
    xcp = family_value(f"fig4_2_2_1_23{shape}_{side}", v1, fa / fn, (LINEAR, HOLD), (HOLD, PARABOLA))
    cma_nc = (xcg / lbp - xcp) * cna_nc
    dcma = 0.0
    if g.tail and g.d2 / g.d1 < 1.0:
        xcpb = family_value("fig4_2_2_1_24", beta * math.tan(theta), g.d2 / g.d1, (HOLD, PARABOLA))
        dcma = delta * (2.0 * xcg / lbp - 1.0 - xcpb * g.lt / lbp)
    elif g.tail:
        cmap = family_value("fig4_2_2_1_25a", theta * RAD, g.d1 / g.d2)
        dcma = cmap * (g.d2 ** 3 / (g.d1 ** 2 * lbp)) + ((xcg - lbp) / lbp) * delta
    return (cma_nc + dcma) * math.pi * g.d1 ** 2 * lbp / (4.0 * sref * cbarr * RAD)


@dataclass(frozen=True)
class SupersonicDrag:
    friction: float
    nose_wave: float
    afterbody_wave: float
    interference: float
    base: float
    total: float
    wetted_area: float  # [ft^2], trapezoidal on the deck's stations
    base_area: float  # [ft^2], pi d2^2/4


def _wave(shape_cone: bool, area_ratio: float, param: float) -> float:
    if shape_cone:
        return family_value("fig4_2_3_1_28", area_ratio, param, (HOLD, HOLD), (HOLD, PARABOLA))
    return family_value("fig4_2_3_1_27", area_ratio, param, (HOLD, HOLD), (PARABOLA, PARABOLA))


def zero_lift_drag(body: BodyGeometry, g: Diameters, *, mach: float, beta: float,
                   reynolds_per_ft: float, sref: float, roughness: float) -> SupersonicDrag:
    """CD0 = friction + nose wave + afterbody wave + interference + base."""
    nose = _wave(body.bnose == 1.0, 0.0, 2.0 * g.ln / (beta * g.dn))
    cdn = nose * math.pi * g.dn ** 4 / (16.0 * sref * g.ln ** 2)
    swet = trapezoid(body.p, body.x)
    rn = body.length * reynolds_per_ft
    rach = min(mach, 3.0)
    if roughness != 0.0:
        mx, intercept = chart_table("body_fig4_1_5_1_27")
        cutoff = (12.0 * body.length / roughness) ** 1.0482 * 10.0 ** value(rach, mx, intercept)
        rn = min(rn, cutoff)
    cdf = skin_friction(rn, rach) * swet / sref
    cdanc = 0.0
    if g.la != 0.0 or g.lt != 0.0:
        da, db, arg = (g.d1, g.dn, g.la) if g.la != 0.0 else (g.d1, g.d2, g.lt)
        cdanf = family_value("fig4_2_3_1_44a", (db / da) ** 2, g.ln / arg)
        cdanc = cdanf * math.pi * db ** 4 / (16.0 * sref * arg ** 2)
    cda = 0.0
    if g.la != 0.0 and g.tail:
        dd, aa = (g.d1, g.d2) if g.d2 / g.d1 <= 1.0 else (g.d2, g.d1)
        cdab = _wave(body.btail == 1.0, (aa / dd) ** 2, 2.0 * g.lt / (beta * dd))
        cda = cdab * math.pi * dd ** 4 / (16.0 * sref * g.lt ** 2)
    dmax = 2.0 * float(np.max(body.r))
    if g.lt != 0.0 or g.d2 / g.d1 < 1.0:
        chart = "fig4_2_3_1_55" if body.btail == 1.0 else "fig4_2_3_1_50"
        cpb = volume_value(chart, mach, g.d2 / dmax, g.lt / g.d1, q_rules=(PARABOLA, PARABOLA))
        cdd = -cpb * (g.d2 / dmax) ** 2
    else:
        cdd = snap_interp(mach, *chart_table("fig4_2_3_1_60"))
    cdb = cdd * math.pi * dmax ** 2 / (4.0 * sref)
    total = cdf + cdn + cda + cdanc + cdb
    return SupersonicDrag(cdf, cdn, cda, cdanc, cdb, total, swet, math.pi * g.d2 ** 2 / 4.0)


def supersonic_coefficients(body: BodyGeometry, *, mach: float, alpha_deg, sref: float,
                            cbarr: float, xcg: float, reynolds_per_ft: float,
                            roughness: float) -> dict:
    """CN, CM, CA, CL, CD over alpha [deg] and the slopes [SYPBOD]:
    CN = sin 2a cos(a/2) A1/Sref + cdc Sp sin^2 a / Sref (crossflow),
    A1 = CNa Sref/2 [per rad] for a circular body; CM likewise with the
    planform centroid; CA = CD0 cos^2 a."""
    g = diameters(body)
    beta = math.sqrt(mach ** 2 - 1.0)
    cna, cna_nc, delta, theta = normal_force_slope(body, g, beta, sref)
    cma = moment_slope(body, g, beta, cna_nc, delta, theta, xcg=xcg, sref=sref, cbarr=cbarr)
    drag = zero_lift_drag(body, g, mach=mach, beta=beta, reynolds_per_ft=reynolds_per_ft,
                          sref=sref, roughness=roughness)
    alpha = np.asarray(alpha_deg, dtype=float)
    a = alpha / RAD
    sp = 2.0 * trapezoid(body.r, body.x)
    cx, cy = chart_table("fig4_2_1_2_35b_supersonic")
    cdc = snap_interp(mach * np.abs(np.sin(a)), cx, cy)
    cflow = cdc * sp * np.sin(a) ** 2 / sref * np.where(a < 0.0, -1.0, 1.0)
    pot, visc = _ellipse_factors(body.ellip)
    sb = math.pi * g.d2 ** 2 / 4.0
    a1 = cna * sref * RAD / 2.0 if body.ellip == 1.0 else sb
    cn = np.sin(2 * a) * np.cos(a / 2) * a1 * pot / sref + cflow * visc
    req = body.equivalent_radius
    xc = 2.0 * trapezoid(req * body.x, body.x) / sp
    vb = cone_frustum_volume(req, body.x)
    arg1 = vb / (sref * cbarr) - (body.length - xcg) * sb / (sref * cbarr)
    if body.ellip == 1.0:
        arg1 = cma * RAD / 2.0
    cm = cflow / cbarr * (xcg - xc) * visc + np.sin(2 * a) * np.cos(a / 2) * arg1 * pot
    ca = drag.total * np.cos(a) ** 2
    cl = cn * np.cos(a) - ca * np.sin(a)
    cd = ca * np.cos(a) + cn * np.sin(a)
    return {"CL": cl, "CM": cm, "CD": cd, "CN": cn, "CA": ca, "CLA": cna, "CMA": cma,
            "drag": drag, "beta": beta}
