"""NACA sections as Digital DATCOM builds them from a designation.

These are the Fortran's own definitions, kept because the classical method
set must reproduce its numbers:

* 4-digit: the Abbott & von Doenhoff thickness polynomial and two-parabola
  mean line, r_LE = 1.1019 (t/c)^2 (Abbott & von Doenhoff, Theory of Wing
  Sections, 1959, sec. 6.4; Fortran routine COORD4).
* 5-digit: the same thickness, the cubic-plus-line mean line (reflex form
  when the third digit is not 0), whose position of the cubic's end follows
  from a cubic equation (Fortran routine COORD5). ERRATA: the Fortran sets
  the maximum camber to (first digit) % chord, and at the station x == p it
  overwrites the mean line with that value; both are kept.
* 6- and 6A-series: NOT the exact conformal-mapping thickness forms but the
  Fortran's approximation (routine COORD6): y_t = a0 sqrt(x) + a1 x + a2 x^2
  + a3 x^3 ahead of the crest x_t (0.35/0.40/0.40/0.45 for series 63..66),
  a cubic in (1 - x) behind it, trailing-edge slope d1 from a linear fit in
  t/c, a0 = sqrt(2 r_LE) with r_LE = 0.01 (68.682 t^2 + 0.0182 t + 0.0014);
  mean line a = 1 (uniform load) unless an a is given.
  ERRATA: the Fortran zeroes every mean-line ordinate below 1e-5, so a
  reflex (negative) part of a mean line is lost; kept for parity.

All lengths in fractions of the chord; t is t/c.
"""

from __future__ import annotations

import numpy as np

from datcom_py.errors import DatcomError
from datcom_py.geometry.airfoils import Designation, Section

RAD = 57.2957795  # deg per rad, the Fortran's CONSNT block (DATA CONST)

# COORD6: crest position x_t, slope and value of the linear fit r(t) giving
# the trailing-edge slope d1 = r t, and d1/t of the 6A sections, per family.
_SIX_FORMS = {3: (0.35, -0.6116, 0.46, 1.00), 4: (0.40, -0.6888, 0.523, 1.04),
              5: (0.40, -0.8833, 0.65, 1.17), 6: (0.45, -1.268, 0.873, None)}


def four_digit_thickness(x: np.ndarray, t: float) -> np.ndarray:
    """Half thickness of the NACA 4-digit form [x/c], open trailing edge (A&vD eq. 6.2)."""
    return 5.0 * t * (0.2969 * np.sqrt(x) - 0.126 * x - 0.3516 * x**2 + 0.2843 * x**3 - 0.1015 * x**4)


def _finish(name, des, x32, half, cam, slope_angle, rho, **extra) -> Section:
    x = x32.astype(float)
    cam = np.where(cam < 1e-5, 0.0, cam)
    half = half.copy()
    half[[0, -1]] = 0.0
    cam[[0, -1]] = 0.0
    xu, yu = x - half * np.sin(slope_angle), cam + half * np.cos(slope_angle)
    xl, yl = x + half * np.sin(slope_angle), cam - half * np.cos(slope_angle)
    xu[0], xu[-1], yu[-1], xl[-1], yl[-1], yl[0] = 0.0, 1.0, 0.0, 1.0, 0.0, 0.0
    xl[0], yu[0] = 0.0, 0.0
    return Section(name=name, x=x, half_thickness=half, camber=cam, x_upper=xu, y_upper=yu,
                   x_lower=xl, y_lower=yl, source="designation", le_radius_rule=rho,
                   designation=des, **extra)


def four_digit(des: Designation, x32: np.ndarray) -> Section:
    """NACA mpxx on the stations ``x32`` (Fortran COORD4)."""
    m = des.digits[0] * 0.01
    p32 = np.float32(des.digits[1]) * np.float32(0.1)
    p = float(p32)
    t = des.thickness
    x = x32.astype(float)
    half = four_digit_thickness(x, t)
    cam = np.zeros_like(x)
    ang = np.zeros_like(x)
    ahead, behind, at = x32 < p32, x32 > p32, x32 == p32
    if p > 0:
        cam[ahead] = (2 * p * x[ahead] - x[ahead] ** 2) * m / p**2
        ang[ahead] = np.arctan(2 * m / p**2 * (p - x[ahead]))
    cam[behind] = m / (1 - p) ** 2 * (1 - 2 * p + 2 * p * x[behind] - x[behind] ** 2)
    ang[behind] = np.arctan(2 * m / (1 - p) ** 2 * (p - x[behind]))
    cam[at] = m
    return _finish(des.label, des, x32, half, cam, ang, 1.1019 * t**2)


def _five_digit_m(p: float) -> float:
    """Root m of m^3 - 3 m^2 + 6 p m - 3 p^2 = 0 in (p, 1): zero slope at x = p."""
    a = 6 * p - 3
    b = -2 + 6 * p - 3 * p**2
    g = b * b / 4 + a**3 / 27
    if g >= 0:
        return float(np.cbrt(-b / 2 + np.sqrt(g)) + np.cbrt(-b / 2 - np.sqrt(g)) + 1)
    phi = np.arccos((-b / 2) / np.sqrt(-(a**3) / 27))
    return float(1 + 2 * np.sqrt(-a / 3) * np.cos(phi / 3 + 4.18879))


def five_digit(des: Designation, x32: np.ndarray) -> Section:
    """NACA LPQxx on the stations ``x32`` (Fortran COORD5), Q = 1 the reflex line."""
    lead, pos, reflex = des.digits[0], des.digits[1], des.digits[2]
    if pos == 0:  # the mean line's cubic has its maximum at 0.05 * P: P = 0 is no mean line
        raise DatcomError(f"NACA 5-digit {''.join(map(str, des.digits))}: the second digit "
                          "(position of the maximum camber, P) must be 1 or more")
    t = des.thickness
    p32 = np.float32(pos) * np.float32(0.1) / np.float32(2.0)
    p = float(p32)
    m = _five_digit_m(p)
    x = x32.astype(float)
    half = four_digit_thickness(x, t)
    ymax = lead * 0.01
    cam = np.zeros_like(x)
    ang = np.zeros_like(x)
    ahead, behind = x < m, x > m
    if reflex == 0:
        k = 6 * ymax / (p**3 - 3 * m * p**2 + m**2 * (3 - m) * p)
        xa = x[ahead]
        cam[ahead] = k / 6 * (xa**3 - 3 * m * xa**2 + m**2 * (3 - m) * xa)
        ang[ahead] = np.arctan(k / 6 * (3 * xa**2 - 6 * m * xa + m**2 * (3 - m)))
        cam[behind] = k / 6 * m**3 * (1 - x[behind])
        ang[behind] = np.arctan(-k / 6 * m**3)
    else:
        r = (3 * (m - p) ** 2 - m**3) / (1 - m) ** 3
        k = 6 * ymax / ((p - m) ** 3 - r * (1 - m) ** 3 * p - m**3 * p + m**3)
        xa, xb = x[ahead], x[behind]
        cam[ahead] = k / 6 * ((xa - m) ** 3 - r * xa * (1 - m) ** 3 - m**3 * xa + m**3)
        ang[ahead] = np.arctan(k / 6 * (3 * (xa - m) ** 2 - r * (1 - m) ** 3 - m**3))
        cam[behind] = k / 6 * (r * (xb - m) ** 3 - r * xb * (1 - m) ** 3 - xb * m**3 + m**3)
        ang[behind] = np.arctan(k / 6 * (3 * r * (xb - m) ** 2 - r * (1 - m) ** 3 - m**3))
    at = x32 == p32
    cam[at] = ymax
    ang[at] = 0.0
    return _finish(des.label, des, x32, half, cam, ang, 1.1019 * t**2)


def six_series_le_radius(t: float) -> float:
    """r_LE/c of a 6-series section in the Fortran's fit (COORD6): 0.01 (68.682 t^2 + 0.0182 t + 0.0014)."""
    return 0.01 * (68.682 * t**2 + 0.0182 * t + 0.0014)


def six_series_thickness(x: np.ndarray, x32: np.ndarray, des: Designation) -> np.ndarray:
    """Half thickness of the Fortran's 6-series approximation at ``x`` (COORD6)."""
    t = des.thickness
    xt, sm, r0, a_ratio = _SIX_FORMS[des.family]
    d1 = (sm * (t - 0.06) + r0) * t
    if des.a_series and a_ratio is not None:
        d1 = a_ratio * t
    c = 1.0 - xt
    d2, d3 = np.linalg.solve([[-2 * c, -3 * c**2], [c**2, c**3]], [d1, t / 2 - d1 * c])
    a0 = np.sqrt(2 * six_series_le_radius(t))
    rhs = [2 * d2 + 6 * d3 * c + a0 / (4 * xt**1.5), -a0 / (2 * xt**0.5), -a0 * xt**0.5 + t / 2]
    a1, a2, a3 = np.linalg.solve([[0.0, 2.0, 6 * xt], [1.0, 2 * xt, 3 * xt**2], [xt, xt**2, xt**3]], rhs)
    xt32 = np.float32(xt)
    front = a0 * np.sqrt(x) + a1 * x + a2 * x**2 + a3 * x**3
    rear = d1 * (1 - x) + d2 * (1 - x) ** 2 + d3 * (1 - x) ** 3
    return np.where(x32 == xt32, t / 2, np.where(x32 < xt32, front, rear))


def _mean_line(x: np.ndarray, cli: float, a: float) -> tuple[np.ndarray, np.ndarray, float, float]:
    """NACA a-mean line ordinate and slope angle, with (alpha_i, alpha_0) in deg (COORD6)."""
    alpha0 = -RAD * cli / (2 * np.pi)
    if a >= 1.0:
        yc = -cli / (4 * np.pi) * ((1 - x) * np.log(1 - x) + x * np.log(x))
        ang = np.arctan(-cli / (4 * np.pi) * (np.log(x) - np.log(1 - x)))
        return yc, ang, 0.0, alpha0
    c = 1 - a
    g = -1 / c * (a**2 * (0.5 * np.log(a) - 0.25) + 0.25)
    h = 1 / c * (0.5 * c**2 * np.log(c) - 0.25 * c**2) + g
    s, d = 1 - x, a - x
    d = np.where(d == 0, 1e-10, d)
    k = cli / (2 * np.pi * (a + 1))
    yc = k * (1 / c * (0.5 * d**2 * np.log(np.abs(d)) - 0.5 * s**2 * np.log(s) + 0.25 * s**2
                       - 0.25 * d**2) - x * np.log(x) + g - x * h)
    ang = np.arctan(k * (1 / c * (-d * np.log(np.abs(d)) + s * np.log(s)) - np.log(x) - 1 - h))
    alpha_i = alpha0 * h / (a + 1)
    return yc, ang, alpha_i, alpha0 + alpha_i


def six_series(des: Designation, x32: np.ndarray) -> Section:
    """NACA 6- or 6A-series section on the stations ``x32`` (Fortran COORD6)."""
    x = x32.astype(float)
    cli = des.design_cl_tenths * 0.1
    inner = slice(1, len(x) - 1)
    half = np.zeros_like(x)
    cam = np.zeros_like(x)
    ang = np.zeros_like(x)
    half[inner] = six_series_thickness(x[inner], x32[inner], des)
    cam[inner], ang[inner], alpha_i, alpha_0 = _mean_line(x[inner], cli, des.mean_line_a)
    sec = _finish(des.label, des, x32, half, cam, ang, six_series_le_radius(des.thickness),
                  design_cl=cli, ideal_angle_deg=alpha_i, zero_lift_angle_deg=alpha_0)
    if des.a_series:
        _straighten_trailing_edge(sec)
    return sec


def _straighten_trailing_edge(sec: Section) -> None:
    """6A sections: straight contour from the first upper station at x >= 0.8 to the TE (COORD6)."""
    start = int(np.argmax(sec.x_upper >= 0.8))
    if not np.any(sec.x_upper[1:-1] >= 0.8):
        return
    for xs, ys in ((sec.x_upper, sec.y_upper), (sec.x_lower, sec.y_lower)):
        x0, y0 = xs[start], ys[start]
        slope = -y0 / (1.0 - x0)
        ys[start + 1:-1] = y0 + slope * (xs[start + 1:-1] - x0)


# CORD4M: trailing-edge slope d1/t by crest position (tenths of chord)
_MODIFIED_D1 = {2: 1.0, 3: 1.17, 4: 1.575, 5: 2.325, 6: 3.5}


def modified_four_digit(des: Designation, x32: np.ndarray) -> Section:
    """Modified NACA 4-digit ``mptt-IT`` on the stations ``x32`` (Fortran CORD4M).

    Thickness: a0 sqrt(x) + a1 x + a2 x^2 + a3 x^3 ahead of the crest x_t = T/10,
    d0 + d1 (1-x) + d2 (1-x)^2 + d3 (1-x)^3 behind it, with
    r_LE = 1.1019 (t I/6)^2 and d1/t from the crest position (A&vD sec. 6.4).
    ERRATA: the Fortran uses a trailing-edge half thickness d0 = 0.01 t
    (A&vD: 0.002 for t = 0.10, i.e. 0.02 t); kept for parity.
    """
    t = des.thickness
    xt32 = np.float32(des.crest_tenths) * np.float32(0.1)
    xt = float(xt32)
    d0, d1 = 0.01 * t, _MODIFIED_D1[des.crest_tenths] * t
    c = 1.0 - xt
    d2, d3 = np.linalg.solve([[-2 * c, -3 * c**2], [c**2, c**3]], [d1, t / 2 - d0 - d1 * c])
    a0 = np.sqrt(2 * 1.1019 * (t * des.le_index / 6.0) ** 2)
    rhs = [2 * d2 + 6 * d3 * c + a0 / (4 * xt**1.5), -a0 / (2 * xt**0.5), -a0 * xt**0.5 + t / 2]
    a1, a2, a3 = np.linalg.solve([[0.0, 2.0, 6 * xt], [1.0, 2 * xt, 3 * xt**2], [xt, xt**2, xt**3]], rhs)
    x = x32.astype(float)
    front = a0 * np.sqrt(x) + a1 * x + a2 * x**2 + a3 * x**3
    rear = d0 + d1 * (1 - x) + d2 * (1 - x) ** 2 + d3 * (1 - x) ** 3
    half = np.where(x32 == xt32, t / 2, np.where(x32 < xt32, front, rear))
    base = four_digit(Designation(des.text, "4", des.digits, t), x32)
    ang = np.arctan(np.gradient(base.camber, x))  # only the printed contour uses it
    return _finish(des.label, des, x32, half, base.camber, ang, 0.5 * a0**2)


def a_mean_line(x: np.ndarray, cli: float, a: float = 1.0) -> tuple[np.ndarray, np.ndarray]:
    """NACA a-mean line ordinate y_c/c and slope angle [rad] at 0 < x < 1 (A&vD eqs 4-26, 4-27).

    The same expressions as the Fortran's COORD6 (``_mean_line``), for callers
    outside the classical path; y_c = 0 at x = 0 and x = 1.
    """
    x = np.asarray(x, float)
    yc, ang = np.zeros_like(x), np.zeros_like(x)
    inner = (x > 0) & (x < 1)
    yc[inner], ang[inner], _, _ = _mean_line(x[inner], cli, a)
    return yc, ang
