"""The Fortran's rules for a body's stations, shared by the body geometry
and the body methods: the 20-point resampling of a station table with its
slopes (EQSPC1) and the volume of the body as cone frustums (TRAPZ,
NTEST < 0).

Reference: routines EQSPC1 and TRAPZ of lkampoli/DATCOM ``DIGITAL/datcom.f``,
read to learn the rules; this is our own code.
"""

from __future__ import annotations

import numpy as np

from datcom_py.charts.fortran_tables import slopes_at_nodes, snap_interp


def resample(x, y, points: int = 20):
    """``y`` on ``points`` equally spaced stations from x[0] to x[-1] and
    its slope there [EQSPC1]: returns (xe, ye, dyedx).

    A single-station table gives that station repeated with zero slope.
    """
    x = np.asarray(x, dtype=float)
    y = np.asarray(y, dtype=float)
    if len(x) == 1:
        return np.full(points, x[0]), np.full(points, y[0]), np.zeros(points)
    step = (x[-1] - x[0]) / (points - 1)
    xe = x[0] + step * np.arange(points)
    xe[-1] = x[-1]
    ye = np.empty(points)
    ye[0], ye[-1] = y[0], y[-1]
    ye[1:-1] = snap_interp(xe[1:-1], x, y)
    slope = slopes_at_nodes(xe, ye)
    return xe, ye, slope


def cone_frustum_volume(r, x) -> float:
    """Volume of the body of radii ``r`` at stations ``x`` as cone
    frustums [TRAPZ, NTEST<0]."""
    r = np.asarray(r, dtype=float)
    x = np.asarray(x, dtype=float)
    return float(np.sum(np.pi / 3.0 * np.diff(x) * (r[1:] ** 2 + r[:-1] ** 2 + r[1:] * r[:-1])))
