"""The Fortran's transonic fairing curve (TRANF, and TRANAC for the
aerodynamic centre): the cubic between two table points that the
transonic wing methods use to fair a quantity between its subsonic value
and its value at M = 1.4 (``wing_transonic``, ``wing_transonic_moment``).

Reference: TRANF, TRANAC of lkampoli/DATCOM DIGITAL/datcom.f, read to learn
how the tables are faired; our code.
"""

from __future__ import annotations

import math

UNUSED = 1.0e-30  # the Fortran's "no value" marker, which some tables carry as a number


def fairing(x, y, left_slope: float, right_slope: float, at: float, *, clip_negative: bool = True,
            moment_step: float | None = None) -> float:
    """The Fortran's transonic fairing curve (TRANF; TRANAC with
    ``clip_negative=False``): on the table interval holding ``at``, the
    cubic through its two ends whose slopes are the given end slopes at the
    table's ends and, inside, the tangent of the mean of the angles of the
    neighbouring chords (0 where the chords change sign, and for TRANF where
    the ordinate is <= 0 or, in a table of more than ten points, a chord is
    flat within 1e-30). Below the first point or above the last, the end
    interval's cubic extended. TRANF never returns a negative value.
    ``moment_step``: TRANAC's DELY for an eight-point table (added to the
    fifth ordinate on the intervals it ends; a negative one zeroes the
    slope there). Reference: TRANF, TRANAC of lkampoli/DATCOM DIGITAL/datcom.f.
    """
    x = [float(v) for v in x]
    y = [float(v) for v in y]
    n = len(x)
    j = next((i for i in range(1, n - 1) if at < x[i]), n - 1) - 1
    k = j + 1
    slopes = []
    for mp in (j, k):
        if mp == 0:
            slopes.append(left_slope)
            continue
        if mp == n - 1:
            slopes.append(right_slope)
            continue
        sl = (y[mp - 1] - y[mp]) / (x[mp - 1] - x[mp])
        sr = (y[mp] - y[mp + 1]) / (x[mp] - x[mp + 1])
        yp = math.tan((math.atan(sl) + math.atan(sr)) / 2.0)
        if clip_negative and (y[mp] <= 0.0 or (n > 10 and (abs(sl) <= UNUSED or abs(sr) <= UNUSED))):
            yp = 0.0
        if moment_step is not None and n == 8 and mp == 4 and moment_step < -UNUSED:
            yp = 0.0
        if sr != 0.0 and sl / sr < 0.0:
            yp = 0.0
        slopes.append(yp)
    yj, yk = y[j], y[k]
    if moment_step is not None and n == 8:
        yj += moment_step if j == 4 else 0.0
        yk += moment_step if k == 4 else 0.0
    x1s, x2s = x[j] * x[j], x[k] * x[k]
    x12f, y12f = x[j] - x[k], yj - yk
    x12s, x12c = x1s - x2s, x1s * x[j] - x2s * x[k]
    y12p = slopes[0] - slopes[1]
    red = 2.0 * x[k] * x12f - x12s
    grn = 3.0 * x2s * x12f - x12c
    yel = slopes[1] * x12f - y12f
    e = 3.0 * x12s * red - 2.0 * x12f * grn
    a = (y12p * red - 2.0 * x12f * yel) / e
    b = (3.0 * x12s * yel - y12p * grn) / e
    c = (y12f - a * x12c - b * x12s) / x12f
    d = yk - a * x2s * x[k] - b * x2s - c * x[k]
    result = ((a * at + b) * at + c) * at + d
    return max(result, 0.0) if clip_negative else result
