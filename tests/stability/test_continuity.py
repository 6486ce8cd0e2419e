"""Continuity algorithm (thesis §0.6) on linear-aerodynamics models whose
minimum speed is analytic.

Model: CL = 0.2 + 4.5 alpha + 0.4 delta, CD = 0.03 + 0.3 alpha,
Cm = 0.05 - 0.8 alpha + c2 alpha^2 - 1.2 delta (no Mach effect), thrust
through the centre of gravity (z_e = 0). Trim: Cm = 0 gives delta(alpha);
the force equations give q S (CL + CD tan alpha) = m g, so the speed at a
trimmed alpha is V = sqrt(2 m g / (rho S (CL + CD tan alpha))). The branch
runs to higher alpha as V falls; the minimum speed is V at the alpha where
the first limit is met. Tabulated on a grid: multilinear interpolation is
exact for these functions when c2 = 0 (and at the grid nodes otherwise).
"""

from __future__ import annotations

import numpy as np
import pytest

from datcom_py.stability import continuity as ca

MASS, AREA, RHO, G = 9000.0, 40.0, 1.225, 9.80665
PLANE = ca.Airplane(mass=MASS, area=AREA, chord=3.0, iy=80000.0, density=RHO,
                    speed_of_sound=340.3, gravity=G)


def tables(c2: float = 0.0, extra_alpha: float | None = None) -> ca.CoefficientTables:
    alpha = np.radians(np.arange(-10.0, 30.01, 0.5))
    if extra_alpha is not None:
        alpha = np.union1d(alpha, [extra_alpha])
    delta = np.radians(np.linspace(-30.0, 30.0, 7))
    mach = np.array([0.0, 1.0])
    a, d, _ = np.meshgrid(alpha, delta, mach, indexing="ij")
    return ca.CoefficientTables(alpha, delta, mach, cl=0.2 + 4.5 * a + 0.4 * d,
                                cd=0.03 + 0.3 * a + 0.0 * d,
                                cm=0.05 - 0.8 * a + c2 * a ** 2 - 1.2 * d, cm_q=-15.0)


def analytic_speed(alpha: float, c2: float = 0.0) -> float:
    delta = (0.05 - 0.8 * alpha + c2 * alpha ** 2) / 1.2
    cl = 0.2 + 4.5 * alpha + 0.4 * delta
    cd = 0.03 + 0.3 * alpha
    return float(np.sqrt(2.0 * MASS * G / (RHO * AREA * (cl + cd * np.tan(alpha)))))


START = np.array([0.05, 0.0, 5000.0])


def test_minimum_speed_at_the_angle_of_attack_limit():
    limits = ca.Limits(alpha=(np.radians(-10.0), np.radians(14.0)))
    branch = ca.follow_to_minimum_speed(START, 150.0, tables(), PLANE, limits,
                                        ca.ControlLaw(k_alpha=0.4, k_q=1.0), step=2.0, tol=1e-4)
    assert branch.reason == "angle-of-attack limit"
    # bisection tolerance 1e-4 m/s
    assert branch.minimum_speed == pytest.approx(analytic_speed(np.radians(14.0)), abs=2e-4)
    assert np.all(np.diff(branch.alpha) > 0.0)


def test_minimum_speed_at_the_elevator_limit():
    """delta_e >= -5 deg binds first: (0.05 - 0.8 alpha)/1.2 = -5 deg at
    alpha = (0.05 + 1.2 x 0.087266)/0.8 = 0.19340 rad (11.08 deg)."""
    limits = ca.Limits(alpha=(np.radians(-10.0), np.radians(14.0)),
                       delta=(np.radians(-5.0), np.radians(30.0)))
    branch = ca.follow_to_minimum_speed(START, 150.0, tables(), PLANE, limits,
                                        ca.ControlLaw(k_alpha=0.4, k_q=1.0), step=2.0, tol=1e-4)
    assert branch.reason == "elevator limit"
    alpha_limit = (0.05 + 1.2 * np.radians(5.0)) / 0.8
    assert branch.minimum_speed == pytest.approx(analytic_speed(alpha_limit), abs=2e-4)


@pytest.mark.parametrize("k_alpha", [0.0, 0.4])
def test_minimum_speed_where_the_closed_loop_stops_being_hurwitz(k_alpha):
    """Cm = ... + 4 alpha^2: with delta = delta0 + k_alpha alpha the closed-loop
    stiffness dCm/dalpha = -0.8 + 8 alpha - 1.2 k_alpha vanishes at
    alpha* = (0.8 + 1.2 k_alpha)/8 (0.100 and 0.160 rad); there det(A) = 0 (the
    q' row reduces to its damping term, and the alpha' row is q - gamma'), a
    real root crosses zero and the branch ends. The gain moves the minimum
    speed down, as the thesis's control law extends the HIRM envelope."""
    c2 = 4.0
    alpha_star = (0.8 + 1.2 * k_alpha) / 8.0
    limits = ca.Limits(alpha=(np.radians(-10.0), np.radians(25.0)))
    branch = ca.follow_to_minimum_speed(START, 150.0, tables(c2, alpha_star), PLANE, limits,
                                        ca.ControlLaw(k_alpha=k_alpha, k_q=1.0), step=2.0, tol=1e-4)
    assert branch.reason == "closed loop not Hurwitz"
    assert branch.minimum_speed == pytest.approx(analytic_speed(alpha_star, c2), rel=1e-4)


def test_full_pivoting_solver_matches_numpy():
    """Gaussian elimination with total pivoting (thesis §0.6 J.6) on a matrix
    whose first pivot is zero."""
    a = np.array([[0.0, 2.0, 1.0], [1.0, -1.0, 3.0], [4.0, 0.5, -2.0]])
    b = np.array([1.0, 2.0, 3.0])
    # both eliminations are backward stable: each solution is within
    # p(n) eps kappa(A) |x| of the exact one (Higham 9.4), p(n) = 8 n
    x = np.linalg.solve(a, b)
    bound = 2 * 8 * 3 * np.finfo(float).eps * np.linalg.cond(a) * np.linalg.norm(x)
    assert np.linalg.norm(ca.solve_full_pivoting(a, b) - x) <= bound
    assert np.allclose(a @ x, b, rtol=0.0, atol=bound * np.linalg.norm(a, 2))
    with pytest.raises(np.linalg.LinAlgError):
        ca.solve_full_pivoting(np.ones((3, 3)), b)


def test_normal_axial_tables_give_the_same_minimum_speed():
    """The same aerodynamics given as CN, CT (thesis eq 0.45 form): CN = CL cos a +
    CD sin a, CT = CD cos a - CL sin a on the nodes. Between nodes CL, CD are then
    no longer exactly linear; the alpha limit (14 deg) is a node, so the minimum
    speed is still the analytic one to the bisection tolerance."""
    base = tables()
    a = base.alpha[:, None, None]
    cn = base.cl * np.cos(a) + base.cd * np.sin(a)
    ct = base.cd * np.cos(a) - base.cl * np.sin(a)
    aero = ca.CoefficientTables.from_normal_axial(base.alpha, base.delta, base.mach, cn, ct,
                                                  base.cm, cm_q=base.cm_q)
    limits = ca.Limits(alpha=(np.radians(-10.0), np.radians(14.0)))
    branch = ca.follow_to_minimum_speed(START, 150.0, aero, PLANE, limits,
                                        ca.ControlLaw(k_alpha=0.4, k_q=1.0), step=2.0, tol=1e-4)
    assert branch.minimum_speed == pytest.approx(analytic_speed(np.radians(14.0)), abs=2e-4)
