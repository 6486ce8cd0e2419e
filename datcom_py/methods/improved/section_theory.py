"""Zero-lift angle and cm_c/4 of a section from thin-airfoil theory (improved set).

Reference: thesis (shared/seed) sec. 0.4 E.2 and 2.5 E: ideal angle, ideal
cl, zero-lift angle and cm0 from thin-airfoil theory with a Fourier method
(Abbott & von Doenhoff, Theory of Wing Sections, 1959, sec. 4.3, eqs 4.14-4.26):
with x = (1 - cos t)/2 and the mean-line slope z'(x),

    alpha_0   = -(1/pi) int_0^pi z' (cos t - 1) dt                 [rad]
    cm_c/4    =  (1/2)  int_0^pi z' (cos 2t - cos t) dt
    alpha_i   =  (1/pi) int_0^pi z' dt  (A0 = 0: ideal angle)      [rad]
    cl_i      =  2 pi (alpha_i - alpha_0)

evaluated by Gauss-Legendre quadrature in t, split at the kinks of the mean
line. The mean-line slope is exact for NACA designations (4-digit, 5-digit,
6-series a-lines as ``naca_classical`` defines them); for coordinates the
integrals are taken by parts on the interpolated ordinates. Pankhurst's tabulated-coefficient method, which
the thesis also names, needs Abbott & von Doenhoff's coefficient table and is
not implemented. Validity: thin sections at small angles, inviscid,
incompressible; thickness has no effect here (the classical Weber method
includes it). Angles in degrees.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from datcom_py.geometry.airfoils import Designation, Section, parse_designation
from datcom_py.geometry.naca_classical import _five_digit_m


@dataclass(frozen=True)
class ThinAirfoil:
    name: str
    ideal_angle_deg: float
    zero_lift_angle_deg: float
    ideal_lift_coefficient: float
    cm_quarter_chord: float


def _mean_line_slope(des: Designation):
    """Exact mean-line slope z'(x) and its kink positions for a designation."""
    if des.series == "4":
        m, p = des.digits[0] * 0.01, des.digits[1] * 0.1
        if m == 0 or p == 0:
            return (lambda x: np.zeros_like(x)), []
        return (lambda x: np.where(x < p, 2 * m / p**2 * (p - x), 2 * m / (1 - p) ** 2 * (p - x))), [p]
    if des.series == "5":
        return _five_digit_slope(des), [_five_digit_m_of(des)]
    cli, a = des.design_cl_tenths * 0.1, des.mean_line_a
    if a >= 1.0:
        return (lambda x: -cli / (4 * np.pi) * (np.log(x) - np.log(1 - x))), []
    c = 1 - a
    g = -1 / c * (a**2 * (0.5 * np.log(a) - 0.25) + 0.25)
    h = 1 / c * (0.5 * c**2 * np.log(c) - 0.25 * c**2) + g
    k = cli / (2 * np.pi * (a + 1))
    return (lambda x: k * (1 / c * (-(a - x) * np.log(np.abs(a - x)) + (1 - x) * np.log(1 - x))
                           - np.log(x) - 1 - h)), [a]


def _five_digit_m_of(des: Designation) -> float:
    if des.digits[2] != 0:
        return reflex_five_digit_m(des.digits[1] * 0.05)
    return _five_digit_m(des.digits[1] * 0.05)


def _reflex_slope(p: float, m: float):
    r = (3 * (m - p) ** 2 - m**3) / (1 - m) ** 3
    return lambda x: np.where(x < m, 3 * (x - m) ** 2 - r * (1 - m) ** 3 - m**3,
                              3 * r * (x - m) ** 2 - r * (1 - m) ** 3 - m**3)


def reflex_five_digit_m(p: float) -> float:
    """End m of the cubic of a reflex 5-digit line: the m giving cm_c/4 = 0.

    The reflex lines (third digit 1) are defined by zero pitching moment
    (A&vD sec. 6.5; NACA Report 537). ERRATA (Fortran COORD5): the Fortran
    reuses the non-reflex m (zero slope at x = p), e.g. 0.2025 instead of
    about 0.217 for p = 0.15, so its reflex sections keep a nose-down cm.
    """
    from scipy.optimize import brentq

    def cm(m):
        i0, i1, i2 = _integrals(_reflex_slope(p, m), [m])
        return 0.5 * (i2 - i1)
    return float(brentq(cm, p + 1e-3, 0.95, xtol=1e-10))


def _five_digit_slope(des: Designation):
    """Slope of the 5-digit mean line (reflex form: up to a factor), scaled as the Fortran
    does for the standard form (max camber = L %).

    ERRATA (Fortran COORD5): that scaling is not the NACA one; for the 230 line
    it gives k1 = 17.4 instead of 15.957 (cl_i 0.327 instead of 0.30).
    ``thin_airfoil_from_designation`` rescales to the design cl.
    """
    p = des.digits[1] * 0.05
    m = _five_digit_m_of(des)
    if des.digits[2] != 0:
        return _reflex_slope(p, m)  # scaled to the design cl by the caller
    ymax = des.digits[0] * 0.01
    k = 6 * ymax / (p**3 - 3 * m * p**2 + m**2 * (3 - m) * p)
    return lambda x: np.where(x < m, k / 6 * (3 * x**2 - 6 * m * x + m**2 * (3 - m)), -k / 6 * m**3)


def _integrals(slope, kinks, order: int = 200) -> tuple[float, float, float]:
    """(int z' dt, int z' cos t dt, int z' cos 2t dt) over (0, pi), Gauss-Legendre per piece."""
    edges = [0.0] + sorted(float(np.arccos(1 - 2 * k)) for k in kinks if 0 < k < 1) + [np.pi]
    nodes, weights = np.polynomial.legendre.leggauss(order)
    total = np.zeros(3)
    for lo, hi in zip(edges[:-1], edges[1:]):
        t = 0.5 * (hi - lo) * nodes + 0.5 * (hi + lo)
        w = 0.5 * (hi - lo) * weights
        zp = slope(0.5 * (1 - np.cos(t)))
        total += [np.sum(w * zp), np.sum(w * zp * np.cos(t)), np.sum(w * zp * np.cos(2 * t))]
    return tuple(float(v) for v in total)


def _from_slope(name, slope, kinks) -> ThinAirfoil:
    i0, i1, i2 = _integrals(slope, kinks)
    alpha0 = -(i1 - i0) / np.pi  # eq. for alpha_0 with (cos t - 1)
    cm = 0.5 * (i2 - i1)
    alpha_i = i0 / np.pi
    return ThinAirfoil(name, float(np.degrees(alpha_i)), float(np.degrees(alpha0)),
                       float(2 * np.pi * (alpha_i - alpha0)), float(cm))


def thin_airfoil_from_designation(designation: str | Designation) -> ThinAirfoil:
    """Thin-airfoil alpha_i, alpha_0, cl_i and cm_c/4 of a NACA designation (exact mean line)."""
    des = designation if isinstance(designation, Designation) else parse_designation(designation)
    slope, kinks = _mean_line_slope(des)
    out = _from_slope(des.label, slope, kinks)
    if des.series == "5" and out.ideal_lift_coefficient != 0:
        # A&vD sec. 6.5: the 5-digit line is scaled (k1) to the design cl = 0.15 L;
        # every value here is linear in the mean line, so rescale.
        f = 0.15 * des.digits[0] / out.ideal_lift_coefficient
        out = ThinAirfoil(out.name, out.ideal_angle_deg * f, out.zero_lift_angle_deg * f,
                          out.ideal_lift_coefficient * f, out.cm_quarter_chord * f)
    return out


def _ordinate_integrals(z, order: int = 400) -> tuple[float, float, float]:
    """The same three integrals from the mean-line ordinates z(x), integrated by parts.

    With z(0) = z(1) = 0 the boundary terms vanish:
    int z' dt = 2 int z cos t / sin^2 t dt, int z' cos t dt = 2 int z / sin^2 t dt,
    int z' cos 2t dt = 2 int z (2 sin 2t sin t + cos 2t cos t) / sin^2 t dt;
    the integrands stay bounded, so tabulated ordinates suffice (no slopes).
    """
    nodes, weights = np.polynomial.legendre.leggauss(order)
    t = 0.5 * np.pi * (nodes + 1)
    w = 0.5 * np.pi * weights
    zt = z(0.5 * (1 - np.cos(t)))
    s2 = np.sin(t) ** 2
    i0 = 2 * np.sum(w * zt * np.cos(t) / s2)
    i1 = 2 * np.sum(w * zt / s2)
    i2 = 2 * np.sum(w * zt * (2 * np.sin(2 * t) * np.sin(t) + np.cos(2 * t) * np.cos(t)) / s2)
    return float(i0), float(i1), float(i2)


def thin_airfoil_from_section(section: Section) -> ThinAirfoil:
    """Thin-airfoil values of a section from its tabulated mean line.

    The ordinates (not slopes) are interpolated with a shape-preserving cubic
    (PCHIP) and the integrals taken in their integrated-by-parts form, which
    keeps the logarithmic slope of the 6-series mean lines at the ends from
    spoiling the result.
    """
    from scipy.interpolate import PchipInterpolator

    z = PchipInterpolator(section.x, section.camber, extrapolate=True)
    i0, i1, i2 = _ordinate_integrals(z)
    alpha0 = -(i1 - i0) / np.pi
    alpha_i = i0 / np.pi
    return ThinAirfoil(section.name, float(np.degrees(alpha_i)), float(np.degrees(alpha0)),
                       float(2 * np.pi * (alpha_i - alpha0)), float(0.5 * (i2 - i1)))
