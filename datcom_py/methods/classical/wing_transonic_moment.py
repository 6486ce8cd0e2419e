"""Transonic wing and wing-body aerodynamic centre and CMA (straight-tapered
wing), as Digital DATCOM's routine TRANCM forms them.

Reference: USAF DATCOM §4.1.4.2: Figs. 4.1.4.2-26A..F (x_ac/c_r at M 0.5,
0.6, 0.7 and 1.3, 1.4, 1.5), -30A..D (transonic x_ac/c_r at the similarity
parameters (M^2 - 1)/(t/c)^(2/3) = -2, -1, 0, 1), -33 (shift for t/c >
0.07); §4.3.2.2, Fig. 4.3.2.2-37A/B (carry-over centre of pressure at M =
1.4); Fortran TRANCM, TRANAC, WBTRAN, WBCM1 (lkampoli/DATCOM
DIGITAL/datcom.f), read to learn how the figures are applied; our code.
x_ac in exposed root chords aft of the exposed root leading edge; CMA
[1/deg on SREF]. Validity: STMACH < M < 1.4.
"""

from __future__ import annotations

import math


from datcom_py.charts.fortran_tables import HOLD, LINEAR, PARABOLA, family3_lookup, family_value, line_lookup
from datcom_py.charts.lookup import load_chart
from datcom_py.geometry.planform import Planform
from datcom_py.methods.classical.transonic_fairing import fairing

AC_TAPERS = ((0.0, "0000"), (0.2, "0200"), (0.25, "0250"), (0.33, "0330"), (0.5, "0500"), (1.0, "1000"))
SIMILARITY = ((-2, "m2"), (-1, "m1"), (0, "p0"), (1, "p1"))
TRANSONIC_TAPERS = ((0.0, "0000"), (0.2, "0200"), (0.5, "0500"))


def _ac_chart(family: str, x: float, ar_tan: float, taper: float) -> float:
    """Figs. 4.1.4.2-26A..F, TRANCM's INTERX flags x (0, 0), p (2, 2), taper (0, 0)."""
    slabs = []
    for q, suffix in AC_TAPERS:
        chart = load_chart(f"fig4_1_4_2_26_trancm_{family}_taper{suffix}")
        slabs.append((q, chart.params, chart.curves))
    return float(family3_lookup(x, ar_tan, taper, slabs, x_rules=(HOLD, HOLD), p_rules=(PARABOLA, PARABOLA),
                                q_rules=(HOLD, HOLD)))


def _ac_at(mach: float, tan_le: float, ar_tan: float, taper: float) -> float:
    if mach < 1.0:
        ratio = tan_le / math.sqrt(1.0 - mach * mach)
        return _ac_chart("sub1", ratio, ar_tan, taper) if ratio <= 1.0 else _ac_chart("sub2", 1.0 / ratio, ar_tan,
                                                                                        taper)
    if tan_le == 0.0:  # an unswept leading edge: beta / tan(LE) is infinite,
        return _ac_chart("sup2", 0.0, ar_tan, taper)  # so the chart of tan(LE) / beta at 0
    ratio = math.sqrt(mach * mach - 1.0) / tan_le
    return _ac_chart("sup1", ratio, ar_tan, taper) if ratio <= 1.0 else _ac_chart("sup2", 1.0 / ratio, ar_tan, taper)


def _similarity_ac(k: int, ar_t13: float, ar_tan: float, taper: float) -> float:
    """Figs. 4.1.4.2-30A..D at similarity parameter ``k`` [TLIN4X flags
    A tan L (0, 2), A (t/c)^(1/3) (0, 1), taper (0, 1); k is a table node]."""
    suffix = dict(SIMILARITY)[k]
    values = []
    for _, tsuffix in TRANSONIC_TAPERS:
        chart = load_chart(f"fig4_1_4_2_30_taper{tsuffix}_k{suffix}")
        values.append(float(family_value(chart.name, ar_t13, ar_tan, (HOLD, LINEAR), (HOLD, PARABOLA))))
    return float(line_lookup(taper, [t for t, _ in TRANSONIC_TAPERS], values, HOLD, LINEAR))


def transonic_aerodynamic_center(planform: Planform, *, thickness_ratio: float, mach: float, mfb: float) -> float:
    """x_ac/c_r,exposed of the wing at a transonic ``mach`` [TRANCM XAC].

    Six points: M = 0.6 (Fig. 4.1.4.2-26 subsonic), the Mach numbers of the
    similarity parameters -2, -1, 0, 1 (Figs. 4.1.4.2-30), 1.4 (Fig.
    4.1.4.2-26 supersonic), end slopes from M 0.5/0.7 and 1.3/1.5, faired by
    TRANAC; for t/c > 0.07 that curve is read at 0.6, (M_FB + 0.6)/2, M_FB,
    M_FB + 0.03, + 0.07, + 0.14, the similarity-parameter-1 Mach number (or
    midway to 1.4 when closer than 0.01) and 1.4, and faired again with the
    Fig. 4.1.4.2-33 shift added at M_FB + 0.07. ``mfb``: force-break Mach
    number (``wing_transonic.force_break_mach``).
    """
    tan_le = planform.tan_sweep(0.0)
    ar = planform.aspect_ratio_exposed
    ar_tan, taper = ar * tan_le, planform.taper_exposed
    t23 = thickness_ratio ** 0.6666
    machs = [0.6] + [math.sqrt(1.0 + k * t23) for k, _ in SIMILARITY] + [1.4]
    acs = [_ac_at(0.6, tan_le, ar_tan, taper)]
    acs += [_similarity_ac(k, ar * thickness_ratio ** 0.3333, ar_tan, taper) for k, _ in SIMILARITY]
    acs.append(_ac_at(1.4, tan_le, ar_tan, taper))
    left = (_ac_at(0.7, tan_le, ar_tan, taper) - _ac_at(0.5, tan_le, ar_tan, taper)) / 0.2
    right = (_ac_at(1.5, tan_le, ar_tan, taper) - _ac_at(1.3, tan_le, ar_tan, taper)) / 0.2
    if thickness_ratio <= 0.07:
        return fairing(machs, acs, left, right, mach, clip_negative=False)
    cos_half = math.cos(math.atan(planform.tan_sweep(0.5)))
    shift = float(family_value("fig4_1_4_2_33", 100.0 * thickness_ratio, ar * cos_half ** 2, (HOLD, LINEAR),
                               (HOLD, HOLD)))
    points = [0.6, (mfb + 0.6) / 2.0, mfb, mfb + 0.03, mfb + 0.07, mfb + 0.14, machs[4], 1.4]
    if points[5] + 0.01 >= points[6]:
        points[6] = (points[5] + 1.4) / 2.0
    values = [fairing(machs, acs, left, right, m, clip_negative=False) for m in points]
    return fairing(points, values, left, right, mach, clip_negative=False, moment_step=shift)


def transonic_wing_moment_slope(*, xac_root_chords: float, exposed_root_chord: float, reference_from_root: float,
                                cbarr: float, cla: float) -> float:
    """CMA = (x_ref/cbarr - x_ac c_r,e/cbarr) CLA [TRANCM CMAW]; lengths
    [ft] aft of the exposed root leading edge."""
    return (reference_from_root / cbarr - xac_root_chords * exposed_root_chord / cbarr) * cla


def carryover_center_at_14(*, diameter: float, exposed_root_chord: float, tan_le: float, xw: float,
                           root_chord: float, body_length: float) -> float:
    """x_ac B(W) / c_r,exposed at M = 1.4 (beta 0.98), Fig. 4.3.2.2-37A
    (afterbody: (XW + c_r)/l_B <= 1) or -37B [WBTRAN XACA]."""
    beta = 0.98
    x, p = beta * diameter / exposed_root_chord, beta / (tan_le or 1.0e-5)
    if (xw + root_chord) / body_length > 1.0:
        return float(family_value("fig4_3_2_2_37b", x, p))
    return float(family_value("fig4_3_2_2_37a", x, p, (HOLD, LINEAR), (HOLD, HOLD)))


def transonic_wing_body_moment_slope(*, mach: float, xac_wing: float, xac_carryover_06: float,
                                     xac_carryover_14: float, reference_from_root: float, cbarr: float,
                                     body_cla: float, body_cma: float, wing_body_lift: float, body_wing_lift: float,
                                     wing_body_cla: float) -> float:
    """Wing-body CMA [TRANCM]: x_ac of the body's carry-over linear in Mach
    from M 0.6 by |x(1.4) - x(0.6)| / 0.8 (ERRATA, kept: the absolute
    value), the body's own centre from CMA/CLA; all x in cbarr aft of the
    exposed root leading edge except ``reference_from_root`` [ft].
    ``wing_body_lift`` = K_W(B) CLa_W, ``body_wing_lift`` = K_B(W) CLa_W."""
    carry = xac_carryover_06 + abs(xac_carryover_14 - xac_carryover_06) / 0.80 * (mach - 0.60)
    body = (-body_cma / body_cla * cbarr + reference_from_root) * body_cla / cbarr
    xac = (body + xac_wing * wing_body_lift + carry * body_wing_lift) / (body_cla + wing_body_lift + body_wing_lift)
    return (reference_from_root / cbarr - xac) * wing_body_cla

