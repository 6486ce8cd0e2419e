"""Linear models: axes, inertia, primed derivatives, alpha-dot term."""

from __future__ import annotations

import numpy as np
import pytest

from datcom_py.stability import linear
from tests.stability import published


def test_cr2144_nt33a_principal_axis_inclination():
    """Table II-2 prints EPSILON = -1.42 deg for Ix 12700, Iz 32001, Ixz 480:
    tan(2 eps) = 2 Ixz/(Iz - Ix) gives |eps| = 1.424 deg (printed to 0.01 deg;
    CR-2144 measures the angle in the opposite sense), and rotating the axes
    by it makes Ixz vanish."""
    d = published.nt33a()
    mass = linear.MassProperties(1.0, d["inertia_xx"], d["inertia_yy"], d["inertia_zz"],
                                 d["inertia_xz"])
    eps = linear.principal_axis_inclination(mass)
    assert np.degrees(eps) == pytest.approx(-d["principal_axis_inclination"], abs=0.005)
    principal = linear.inertia_in_rotated_axes(mass, eps)
    assert principal.ixz == pytest.approx(0.0, abs=1e-9 * mass.iz)


def test_inertia_rotation_etkin_formulas_and_invariants():
    """Etkin & Reid: Ix' = Ix c^2 + Iz s^2 - Ixz sin 2a, Iz' = Ix s^2 + Iz c^2 +
    Ixz sin 2a, Ixz' = (Ix - Iz) sin(2a)/2 + Ixz cos 2a; trace kept; the inverse
    rotation restores the body values."""
    mass = linear.MassProperties(100.0, 14.2e6, 32.3e6, 45.4e6, 0.87e6)  # CR-2144 747 FC1
    a = np.radians(8.5)
    s = linear.inertia_in_rotated_axes(mass, a)
    c2, s2 = np.cos(a) ** 2, np.sin(a) ** 2
    assert s.ix == pytest.approx(mass.ix * c2 + mass.iz * s2 - mass.ixz * np.sin(2 * a))
    assert s.iz == pytest.approx(mass.ix * s2 + mass.iz * c2 + mass.ixz * np.sin(2 * a))
    assert s.ixz == pytest.approx(0.5 * (mass.ix - mass.iz) * np.sin(2 * a) + mass.ixz * np.cos(2 * a))
    back = linear.inertia_in_rotated_axes(s, -a)
    assert (back.ix, back.iz, back.ixz) == pytest.approx((mass.ix, mass.iz, mass.ixz))


def test_primed_moments_by_definition():
    """L' = (L + Ixz/Ix N) G, N' = (N + Ixz/Iz L) G, G = 1/(1 - Ixz^2/(Ix Iz)):
    the primed pair solves Ix p' - Ixz r' = L, Iz r' - Ixz p' = N."""
    mass = linear.MassProperties(1.0, 2.0, 3.0, 5.0, 0.7)
    dim = linear.LateralDimensional(ybeta=0.0, lbeta=-3.0, nbeta=1.5, lp=-2.0, np_=-0.1,
                                    lr=0.6, nr=-0.3)
    pr = linear.primed(dim, mass)
    m = np.array([[1.0, -mass.ixz / mass.ix], [-mass.ixz / mass.iz, 1.0]])
    for (l_val, n_val), (lp, npr) in (((dim.lbeta, dim.nbeta), (pr.lbeta, pr.nbeta)),
                                      ((dim.lp, dim.np_), (pr.lp, pr.np_)),
                                      ((dim.lr, dim.nr), (pr.lr, pr.nr))):
        assert np.allclose(m @ [lp, npr], [l_val, n_val])


def test_alpha_dot_term_divided_out():
    """With Z_wdot the w' row is divided by (1 - Z_wdot) and M_wdot multiplies
    that row (Etkin & Reid §4.9): check against the implicit form E x' = F x."""
    dim = linear.LongitudinalDimensional(xu=-0.02, xw=0.1, zu=-0.2, zw=-0.5, mu=1e-4,
                                         mw=-2e-3, mq=-0.4, zwdot=0.03, zq=-6.0, mwdot=-2.5e-4)
    flight = linear.FlightCondition(airspeed=221.0, density=0.0, gravity=32.174,
                                    alpha0=np.radians(8.5), dynamic_pressure=58.1)
    model = linear.longitudinal_model(dim, flight, axes="body")
    v = flight.airspeed
    u0, w0, th = v * np.cos(flight.alpha0), v * np.sin(flight.alpha0), flight.alpha0
    e = np.array([[1, 0, 0, 0], [0, 1 - dim.zwdot, 0, 0], [0, -dim.mwdot, 1, 0], [0, 0, 0, 1.0]])
    f = np.array([[dim.xu, dim.xw, -w0, -32.174 * np.cos(th)],
                  [dim.zu, dim.zw, u0 + dim.zq, -32.174 * np.sin(th)],
                  [dim.mu, dim.mw, dim.mq, 0.0], [0, 0, 1.0, 0]])
    t = np.diag([1.0, 1.0 / v, 1.0, 1.0])
    assert np.allclose(model.a, t @ np.linalg.solve(e, f) @ np.linalg.inv(t))


def test_unknown_axes_name_is_an_error():
    flight = linear.FlightCondition(airspeed=100.0, density=1.2, gravity=9.81)
    dim = linear.LongitudinalDimensional(xu=0, xw=0, zu=0, zw=-1, mu=0, mw=-1, mq=-1)
    with pytest.raises(ValueError, match="axes"):
        linear.longitudinal_model(dim, flight, axes="wind")


def test_lateral_modes_do_not_depend_on_the_axes():
    """The Navion lateral model (stability axes, Nelson's data) rebuilt in body
    axes at a (fictitious) alpha0 = 10 deg: derivatives and inertia rotated by
    -alpha0, kinematics with U0, W0 and theta0 = alpha0 (phi' = p + tan(theta0) r).
    A change of axes is a change of state variables: the roots must be the same
    (to rounding, 1e-9 relative)."""
    from datcom_py.stability.io import load
    from tests.support import FIXTURES

    case = load(FIXTURES / "stability" / "navion.toml")
    alpha0 = np.radians(10.0)
    stab_mass = linear.MassProperties(case.mass.mass, case.mass.ix, case.mass.iy, case.mass.iz, 0.3 * case.mass.ix)
    flight_s = linear.FlightCondition(case.flight.airspeed, case.flight.density, case.flight.gravity,
                                      dynamic_pressure=case.flight.dynamic_pressure)
    flight_b = linear.FlightCondition(case.flight.airspeed, case.flight.density, case.flight.gravity,
                                      alpha0=alpha0, dynamic_pressure=case.flight.dynamic_pressure)
    lat_s = linear.lateral_model(linear.lateral_dimensional(case.lateral, case.geometry, stab_mass, flight_s),
                                 stab_mass, flight_s, axes="stability")
    body_mass = linear.inertia_in_rotated_axes(stab_mass, -alpha0)
    body_coef = linear.lateral_coefficients_in_rotated_axes(case.lateral, -alpha0)
    lat_b = linear.lateral_model(linear.lateral_dimensional(body_coef, case.geometry, body_mass, flight_b),
                                 body_mass, flight_b, axes="body")
    key = lambda z: (round(z.real, 6), z.imag)
    assert np.all(np.abs(np.array(sorted(np.linalg.eigvals(lat_s.a), key=key))
                         - np.array(sorted(np.linalg.eigvals(lat_b.a), key=key)))
                  <= eigenvalue_bound(lat_s.a) + eigenvalue_bound(lat_b.a))


def eigenvalue_bound(a: np.ndarray) -> float:
    """Rounding bound of the computed eigenvalues of A (Bauer-Fike): the QR
    algorithm is backward stable, the computed eigenvalues are exact for
    A + E with ||E||_2 <= p(n) eps ||A||_2, and each moves by at most
    kappa(V) ||E||_2, V the eigenvector matrix; p(n) = 8 n^2 covers the
    reduction and the QR sweeps of a 4 x 4 (Golub & Van Loan 7.5.6). The
    models are built in two axis systems, so their entries differ by
    rounding of the same order (included through ||A|| of each)."""
    n = a.shape[0]
    _, v = np.linalg.eig(a)
    return 8 * n**2 * np.finfo(float).eps * np.linalg.cond(v) * np.linalg.norm(a, 2)
