"""Nonlinear lifting line (methods.improved.lifting_line) on cases with exact answers.

Sources: Prandtl's elliptic-wing result CL_alpha = a0 / (1 + a0/(pi A)),
CDi = CL^2/(pi A) (Glauert, Elements of Aerofoil and Airscrew Theory, ch. XI;
Anderson, Fundamentals of Aerodynamics, sec. 5.3.1) -- in the Fourier
collocation only A_1 is excited, so the discrete answer is exact to rounding
(tolerance 1e-10); the uniform-downwash property of the elliptic wing, which
gives the exact nonlinear solution CL = f(alpha - CL/(pi A)) for any section
curve f; the equivalence of aerodynamic and geometric twist by definition.
"""

from __future__ import annotations

import numpy as np
import pytest

from datcom_py.errors import DatcomError
from datcom_py.methods.improved.lifting_line import (LiftingLineNotConverged, SectionCurve, elliptic_planform,
                                                     influence_matrix,
                                                     solve_lifting_line, trapezoidal_planform)

RAD = 180 / np.pi
TWO_PI_PER_DEG = 2 * np.pi / RAD


def _elliptic(aspect_ratio: float):
    span = 10.0
    root = 4 * span / (np.pi * aspect_ratio)  # S = pi b c0 / 4 = b^2 / A
    return elliptic_planform(span=span, root_chord=root)


def _nonlinear_section() -> SectionCurve:
    """A smooth stalling curve, cl = 1.6 tanh(0.11 (alpha + 3)/1.6) - 0.004 (alpha-12)^2 above 12 deg."""
    a = np.arange(-20.0, 30.01, 0.25)
    cl = 1.6 * np.tanh(0.11 * (a + 3) / 1.6) - np.where(a > 12, 0.004 * (a - 12) ** 2, 0.0)
    return SectionCurve("analytic stalling curve", a, cl)


@pytest.mark.parametrize("aspect_ratio, a0", [(8.0, TWO_PI_PER_DEG), (4.0, 0.1), (12.0, 0.105)])
def test_prandtl_elliptic_wing_lift_slope_exact(aspect_ratio, a0):
    wing = _elliptic(aspect_ratio)
    assert wing.aspect_ratio == pytest.approx(aspect_ratio, rel=1e-12)
    section = SectionCurve.linear(slope_per_deg=a0, zero_lift_angle_deg=-2.0)
    res = solve_lifting_line(wing, [(0.0, section)], np.arange(-4.0, 12.1, 2.0), n_stations=24)
    expected = a0 / (1 + a0 * RAD / (np.pi * aspect_ratio))
    rtol = solve_rtol(wing, a0, 24)
    scale = np.abs(res.lift_coefficient).max()
    assert res.lift_slope_per_deg() == pytest.approx(expected, rel=rtol)
    assert res.lift_coefficient[1] == pytest.approx(0.0, abs=rtol * scale)  # alpha = -2 deg = alpha_0
    # CDi = CL^2 / (pi A): twice CL's relative error
    np.testing.assert_allclose(res.induced_drag_coefficient, res.lift_coefficient**2 / (np.pi * aspect_ratio),
                               rtol=2 * rtol, atol=2 * rtol * scale**2 / (np.pi * aspect_ratio))
    np.testing.assert_allclose(res.section_cl, res.lift_coefficient[:, None] * np.ones_like(res.section_cl),
                               rtol=0.0, atol=rtol * scale)  # elliptic loading: uniform section cl


def test_prandtl_glauert_on_the_section_slope():
    """Elliptic wing at M 0.6: the section slope a0/beta enters Prandtl's formula."""
    wing, a0, mach = _elliptic(6.0), TWO_PI_PER_DEG, 0.6
    section = SectionCurve.linear(slope_per_deg=a0, zero_lift_angle_deg=0.0)
    res = solve_lifting_line(wing, [(0.0, section)], [0.0, 4.0], mach=mach, n_stations=16)
    a = a0 / np.sqrt(1 - mach**2)
    assert res.lift_slope_per_deg() == pytest.approx(a / (1 + a * RAD / (np.pi * 6.0)),
                                                     rel=solve_rtol(wing, a, 16))


def solve_rtol(wing, slope_per_deg: float, n_stations: int) -> float:
    """Rounding bound of the lifting line's lift slope. G = W M^-1 D (W the
    downwash matrix, M the Fourier loading matrix) is formed by a
    backward-stable LU solve and a product: relative error p(n) eps
    kappa(M) kappa(W); the linear system (I + a0 G) cl = rhs adds p(n) eps
    kappa(I + a0 G) (Higham 9.4), the slope's polyfit a few eps more;
    p(n) = 8 n. Prandtl's formula is exact for the elliptic wing, so the
    rest is rounding (measured ~1e-13, the bound ~2e-11)."""
    st, g = influence_matrix(wing, n_stations)
    system = np.eye(g.shape[0]) + slope_per_deg * RAD * g
    kappa = (np.linalg.cond(st.loading_matrix) * np.linalg.cond(st.downwash_matrix)
             + np.linalg.cond(system))
    return 8 * n_stations * np.finfo(float).eps * (kappa + 10.0)


def test_elliptic_wing_nonlinear_sections_uniform_downwash():
    """Exact nonlinear solution: cl = CL everywhere and CL = f(alpha - RAD CL/(pi A))."""
    from scipy.optimize import brentq

    wing, section = _elliptic(7.0), _nonlinear_section()
    alphas = np.array([-4.0, 0.0, 5.0, 10.0, 14.0])
    res = solve_lifting_line(wing, [(0.0, section)], alphas, n_stations=30)
    for alpha, cl in zip(alphas, res.lift_coefficient):
        exact = brentq(lambda c: section(alpha - RAD * c / (np.pi * 7.0)) - c, -2.0, 2.0, xtol=1e-14)
        assert cl == pytest.approx(exact, abs=1e-9)
    assert res.converged.all()


def test_aerodynamic_twist_is_geometric_twist():
    """Root alpha_0 = -2, tip -4 (linear in eta) equals alpha_0 = -2 everywhere with +2 eta deg of twist."""
    span, root, tip = 12.0, 2.0, 0.8
    a = 0.1
    sections = [(0.0, SectionCurve.linear(slope_per_deg=a, zero_lift_angle_deg=-2.0)),
                (1.0, SectionCurve.linear(slope_per_deg=a, zero_lift_angle_deg=-4.0))]
    aero = solve_lifting_line(trapezoidal_planform(span=span, root_chord=root, tip_chord=tip), sections,
                              [0.0, 6.0])
    geo = solve_lifting_line(trapezoidal_planform(span=span, root_chord=root, tip_chord=tip, tip_twist_deg=2.0),
                             sections[:1], [0.0, 6.0])
    np.testing.assert_allclose(aero.section_cl, geo.section_cl, atol=1e-12)
    np.testing.assert_allclose(aero.lift_coefficient, geo.lift_coefficient, atol=1e-12)


def test_given_twist_distribution_equals_linear_when_linear():
    kw = dict(span=10.0, root_chord=1.5, tip_chord=0.6)
    s = [(0.0, SectionCurve.linear(slope_per_deg=0.1, zero_lift_angle_deg=-1.0))]
    lin = solve_lifting_line(trapezoidal_planform(**kw, tip_twist_deg=-3.0), s, [5.0])
    given = solve_lifting_line(trapezoidal_planform(**kw, twist=[(0.0, 0.0), (1.0, -3.0)]), s, [5.0])
    assert given.lift_coefficient[0] == pytest.approx(lin.lift_coefficient[0], abs=1e-14)
    bent = solve_lifting_line(trapezoidal_planform(**kw, twist=[(0.0, 0.0), (0.5, 0.0), (1.0, -3.0)]), s, [5.0])
    assert bent.lift_coefficient[0] > lin.lift_coefficient[0]  # less washout inboard: more lift


def test_rectangular_wing_discretization_error_measured():
    """Rectangular A = 6, a0 = 2 pi: relative differences to N = 320 measured 1.6e-5 (N = 10),
    9.8e-7 (20), 6.1e-8 (40): about N^-4; asserted with a factor ~15 margin.
    """
    wing = trapezoidal_planform(span=6.0, root_chord=1.0, tip_chord=1.0)
    s = [(0.0, SectionCurve.linear(slope_per_deg=TWO_PI_PER_DEG, zero_lift_angle_deg=0.0))]
    slopes = {n: solve_lifting_line(wing, s, [5.0], n_stations=n).lift_coefficient[0] / 5.0
              for n in (10, 20, 40, 320)}
    diffs = [abs(slopes[n] - slopes[320]) / slopes[320] for n in (10, 20, 40)]
    assert diffs[0] > 8 * diffs[1] > 64 * diffs[2]
    assert diffs[2] < 1e-6
    # lifting-line values for A = 6 lie between the elliptic wing's and 90 % of it
    elliptic = TWO_PI_PER_DEG / (1 + 2 * np.pi / (np.pi * 6.0))
    assert 0.9 * elliptic < slopes[320] < elliptic


def test_induced_drag_factor_positive_for_non_elliptic_and_zero_for_elliptic():
    s = [(0.0, SectionCurve.linear(slope_per_deg=0.1, zero_lift_angle_deg=0.0))]
    rect = solve_lifting_line(trapezoidal_planform(span=8.0, root_chord=1.0, tip_chord=1.0), s, [4.0])
    ell = solve_lifting_line(_elliptic(8.0), s, [4.0])
    assert rect.induced_drag_factor[0] > 0.01
    assert ell.induced_drag_factor[0] == pytest.approx(0.0, abs=1e-20)
    cdi = rect.lift_coefficient[0] ** 2 * (1 + rect.induced_drag_factor[0]) / (np.pi * 8.0)
    assert rect.induced_drag_coefficient[0] == pytest.approx(cdi, rel=1e-12)


def test_not_converged_is_a_clear_error():
    wing, section = _elliptic(8.0), _nonlinear_section()
    with pytest.raises(LiftingLineNotConverged, match=r"did not converge in 1 iterations at alpha = 14 deg"):
        solve_lifting_line(wing, [(0.0, section)], [14.0], max_iterations=1, tolerance=1e-15,
                           continuation_step_deg=None)
    assert issubclass(LiftingLineNotConverged, DatcomError)
    res = solve_lifting_line(wing, [(0.0, section)], [14.0], max_iterations=1, tolerance=1e-15,
                             continuation_step_deg=None, require_convergence=False)
    assert not res.converged[0]


def test_section_curve_checks_and_interpolation():
    with pytest.raises(ValueError):
        SectionCurve("bad", np.array([0.0, 0.0]), np.array([0.0, 1.0]))
    c = SectionCurve("two", np.array([0.0, 10.0]), np.array([0.2, 1.2]))
    assert c(5.0) == pytest.approx(0.7)
    assert c(-10.0) == pytest.approx(-0.8)  # end segment extended
    assert c.zero_lift_angle_deg == pytest.approx(-2.0)
    m = c.at_mach(0.6)
    assert m.slope(3.0) == pytest.approx(0.1 / 0.8)
    assert m(-2.0) == pytest.approx(0.0, abs=1e-14)
    with pytest.raises(ValueError):
        c.at_mach(1.0)
