"""Body-specific tables and integrals of the Fortran's body routines.

The generic look-up rules (TBFUNX, GLOOK, TLIN1X, TLINEX, TLIN3X) live in
``datcom_py.charts.fortran_tables``, the 20-point resampling of the body
stations (EQSPC1) and the cone-frustum volume (TRAPZ) in
``datcom_py.geometry.stations`` (the body geometry uses them too); this
module keeps what only the body methods use: the skin-friction fits of
Fig. 4.1.5.1-26 (FIG26) and the three-variable volume charts.

Reference: Digital DATCOM (AFFDL-TR-79-3032), routines EQSPC1, TRAPZ and
FIG26 of lkampoli/DATCOM ``DIGITAL/datcom.f``, read to learn the rules;
this is our own code.
"""

from __future__ import annotations

from functools import lru_cache
from importlib import resources

import numpy as np

from datcom_py.charts.fortran_tables import HOLD, family3_lookup
from datcom_py.charts.lookup import load_chart
from datcom_py.geometry.stations import cone_frustum_volume, resample  # noqa: F401  (tests/methods/test_body_tables)


@lru_cache(maxsize=None)
def _friction_fits():
    chart = load_chart("body_fig4_1_5_1_26")
    return np.asarray(chart.params), [coef for _, coef in chart.curves]


def _friction_fit(log_rn: float, k: int) -> float:
    _, fits = _friction_fits()
    coef = fits[k]  # coefficients of powers 1..5
    return float(sum(c * log_rn ** (p + 1) for p, c in enumerate(coef)))


def skin_friction(reynolds: float, mach: float) -> float:
    """Turbulent flat-plate skin friction Cf [-] at Reynolds number
    ``reynolds`` (based on the body length) and Mach number ``mach``.

    Reference: USAF DATCOM Fig. 4.1.5.1-26, as the polynomial fits of
    Digital DATCOM's FIG26: the fit of the Mach bracket's lower curve,
    linearly blended with the upper one unless within 0.02 of the lower
    curve's Mach number; above Mach 3 the Mach-3 fit. Valid 1e5 <= Rn <= 1e9.
    """
    machs, _ = _friction_fits()
    x = float(np.log10(reynolds))
    m = None
    for i in range(len(machs) - 1):
        if machs[i] <= mach < machs[i + 1]:
            m = i
            break
    if m is None:
        return _friction_fit(x, len(machs) - 1)
    low = _friction_fit(x, m)
    if abs(mach - machs[m]) <= 0.02:
        return low
    high = _friction_fit(x, m + 1)
    return low + (mach - machs[m]) / (machs[m + 1] - machs[m]) * (high - low)


@lru_cache(maxsize=None)
def _volume_chart(name: str):
    """A three-variable chart file (columns x,p,q,y; the same ``#``
    provenance header as ``charts.lookup``), as {q: {p: (xs, ys)}}."""
    text = resources.files("datcom_py.charts").joinpath("data", f"{name}.csv").read_text()
    rows = [line for line in text.splitlines() if line.strip() and not line.startswith("#")]
    if [c.strip() for c in rows[0].split(",")] != ["x", "p", "q", "y"]:
        raise ValueError(f"chart {name}: columns must be x,p,q,y")
    table: dict = {}
    for line in rows[1:]:
        x, p, q, y = (float(v) for v in line.split(","))
        xs, ys = table.setdefault(q, {}).setdefault(p, ([], []))
        xs.append(x)
        ys.append(y)
    return table


def volume_value(name: str, x: float, p: float, q: float, x_rules=(HOLD, HOLD),
                 p_rules=(HOLD, HOLD), q_rules=(HOLD, HOLD)) -> float:
    """Three-variable chart at (x, p, q), as TLIN3X reads it
    (``fortran_tables.family3_lookup``): the (x, p) family of each ``q``,
    then across ``q``."""
    table = _volume_chart(name)
    slabs = [(q_k, sorted(table[q_k]), [table[q_k][p_k] for p_k in sorted(table[q_k])])
             for q_k in sorted(table)]
    return family3_lookup(x, p, q, slabs, x_rules=x_rules, p_rules=p_rules, q_rules=q_rules)
