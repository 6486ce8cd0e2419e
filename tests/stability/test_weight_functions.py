"""Weight Functions Method (thesis Ch. 4-6) against the eigenvalue verdict."""

from __future__ import annotations

import numpy as np
import pytest
from hypothesis import assume, given, settings, strategies as st
from hypothesis.extra.numpy import arrays

from datcom_py.stability import weight_functions as wfm
from datcom_py.stability.io import load
from tests.stability import published
from tests.stability.test_modes_published import nt33a_models_dimensional
from tests.stability.test_x31_thesis import rebuilt
from tests.support import FIXTURES


def linear_cases():
    cases = []
    lon, lat, _ = nt33a_models_dimensional()
    cases += [("nt33a_fc1 lon", lon.a), ("nt33a_fc1 lat", lat.a)]
    navion = load(FIXTURES / "stability" / "navion.toml")
    cases += [("navion lon", navion.longitudinal_model("u/V").a),
              ("navion lat", navion.lateral_model().a)]
    for fc in range(1, 11):
        lon, lat = published.b747_models(fc)
        cases += [(f"b747 fc{fc} lon", lon.a), (f"b747 fc{fc} lat", lat.a)]
    return cases


def test_weight_functions_agree_with_eigenvalues_on_every_published_case():
    """CR-2144 NT-33A FC1, 747 FC1-10 (FC8 and FC10 with a divergent spiral,
    published 1/Ts < 0), Nelson's Navion: the WFM verdict equals the sign of
    the real parts of the eigenvalues."""
    seen = set()
    for name, a in linear_cases():
        verdict, _ = wfm.linear_verdict(a)
        assert verdict == wfm.eigenvalue_verdict(a), name
        seen.add(verdict)
        if name in ("b747 fc8 lat", "b747 fc10 lat"):
            assert verdict == wfm.UNSTABLE
    assert seen == {wfm.STABLE, wfm.UNSTABLE}


@pytest.mark.parametrize("alpha", [20, 28, 38])
def test_weight_function_sign_over_thesis_state_box_x31(alpha):
    """X-31 (matrix rebuilt from thesis Tables 3.4-3.5) over the thesis's
    state ranges (Sec. 4.3.1: theta in [-20, 20] deg, q in [-10, 10] deg/s;
    here also u/V in [-0.1, 0.1], alpha in [-10, 10] deg), 5 points per
    axis: W <= 0 at every state, as Fig. 4.3 finds (stable). The weights
    (stepwise in Schwarz coordinates) give W = -2 b1 v4 y4^2, zero where the
    Schwarz state y4 is (here a pure theta offset): semi-definite, and no
    motion stays there (LaSalle), so stable."""
    model, _, _ = rebuilt(alpha)
    verdict, weights = wfm.linear_verdict(model.a)
    assert verdict == wfm.STABLE
    deg = np.radians(1.0)
    x = wfm.box_corners([(-0.1, 0.1), (-10 * deg, 10 * deg), (-10 * deg, 10 * deg),
                         (-20 * deg, 20 * deg)], points=5)
    x = x[np.any(x != 0.0, axis=1)]
    w = weights.total(x, x @ model.a.T)
    atol = 1e-12 * np.abs(w).max()
    assert np.all(w <= atol) and np.mean(w < -atol) > 0.9
    assert wfm.grid_sign(w, atol=atol) == wfm.STABLE


def test_stepwise_weights_undamped_oscillator_simply_stable():
    """alpha' = q, q' = -4 alpha: w2 = 1 (last, constant), w1 = -w2 a21/a12 = 4
    cancels the alpha q term (thesis eq 6.6), W = 0 identically: simply stable."""
    a = np.array([[0.0, 1.0], [-4.0, 0.0]])
    verdict, weights = wfm.linear_verdict(a)
    assert weights.construction == "stepwise"
    assert np.allclose(weights.diagonal, [4.0, 1.0])
    assert verdict == wfm.SIMPLY_STABLE == wfm.eigenvalue_verdict(a)


def test_stepwise_weights_damped_short_period_lasalle():
    """alpha' = q, q' = -4 alpha - 0.5 q: the same weights give W = -0.5 q^2
    (thesis eq 6.7 form: the sign of W follows the sign of the q damping);
    semi-definite, no motion stays on q = 0 -> asymptotically stable."""
    a = np.array([[0.0, 1.0], [-4.0, -0.5]])
    verdict, weights = wfm.linear_verdict(a)
    assert weights.construction == "stepwise"
    assert np.allclose(weights.form, [[0.0, 0.0], [0.0, -0.5]])
    assert verdict == wfm.STABLE


def test_static_instability_is_unstable():
    """q' = +4 alpha - 0.5 q (Cm_alpha > 0): no positive constant weight cancels
    the cross term; in Schwarz coordinates (b1 = 0.5, b2 = -4) the cancelling
    weight is v1 = b2 v2 = -4 < 0: V indefinite with W = -b1 y2^2 <= 0, unstable.
    The Lyapunov fallback, asked directly, agrees (W positive definite)."""
    from datcom_py.stability.canonical_weights import CONSTRUCTION

    a = np.array([[0.0, 1.0], [4.0, -0.5]])
    assert wfm.form_verdict(wfm.quadratic_weights(a), a) == wfm.UNSTABLE
    verdict, weights = wfm.linear_verdict(a)
    assert weights.construction == CONSTRUCTION
    assert verdict == wfm.UNSTABLE == wfm.eigenvalue_verdict(a)


def test_nonlinear_field_cubic_pitching_moment_boundary():
    """alpha' = q, q' = k (Cm0 + Cma alpha + c3 alpha^3 + Cmd delta) + d q with
    k = 20, Cma = -0.6, c3 = 2, Cmd = -1, d = -1.5, trimmed in delta at each alpha:
    the equilibrium is stable where dCm/dalpha = Cma + 3 c3 alpha^2 < 0, i.e.
    |alpha| < sqrt(0.6 / 6) = 0.3162 rad (18.12 deg), a saddle beyond. The WFM
    field over (alpha, delta_trim) equilibria finds that boundary: every point
    more than 1 deg away is classified as the analysis says."""
    k, cm0, cma, c3, cmd, damping = 20.0, 0.02, -0.6, 2.0, -1.0, -1.5

    def rhs(x, delta):
        alpha, q = x[..., 0], x[..., 1]
        cm = cm0 + cma * alpha + c3 * alpha ** 3 + cmd * delta
        return np.stack([q, k * cm + damping * q], axis=-1)

    alphas = np.radians(np.arange(-30.0, 30.01, 0.5))
    trims = -(cm0 + cma * alphas + c3 * alphas ** 3) / cmd
    equilibria = [(np.array([a, 0.0]), d) for a, d in zip(alphas, trims)]
    field = wfm.nonlinear_field(rhs, equilibria, wfm.box_corners([(-1e-3, 1e-3)] * 2, points=3))
    boundary = np.sqrt(-cma / (3.0 * c3))
    for alpha, verdict in zip(alphas, field):
        if abs(abs(alpha) - boundary) > np.radians(1.0):
            assert verdict == (wfm.STABLE if abs(alpha) < boundary else wfm.UNSTABLE), np.degrees(alpha)


def test_linear_field_over_cg_positions_navion():
    """The WFM field over a family of Navion models, CG moved aft in steps of
    0.01 cbar: stable up to the neutral point dh = 0.683/4.44 = 0.1538 cbar,
    unstable beyond (the eigenvalue verdict of the same family)."""
    from datcom_py.stability import linear

    case = load(FIXTURES / "stability" / "navion.toml")
    shifts = np.arange(0.0, 0.3001, 0.01)
    matrices = [linear.longitudinal_model(linear.longitudinal_dimensional(
        linear.shift_cg(case.longitudinal, dh), case.geometry, case.mass, case.flight),
        case.flight, velocity_state="u/V").a for dh in shifts]
    field = wfm.linear_field(matrices)
    assert field == [wfm.STABLE if dh < 0.1538 else wfm.UNSTABLE for dh in shifts]


def test_quadratic_weights_total_is_the_time_derivative_of_the_potential():
    """By the WFM definition W = sum x_k w_k f_k = dV/dt with dV = sum x_k w_k dx_k.
    For the quadratic weights V = x^T P x: check x_k w_k = 2 (P x)_k pointwise,
    and W against a central difference of V along the exact solution
    x(t) = expm(A t) x0 of the Navion longitudinal model (1e-6 relative: the
    difference's truncation h^2 |d3V/dt3| / 6 with h = 1e-4 and the fastest
    root 3.6/s is ~2e-8 of |dV/dt|, its rounding eps |V| / h ~ 1e-12)."""
    from scipy.linalg import expm

    case = load(FIXTURES / "stability" / "navion.toml")
    a = case.longitudinal_model("u/V").a
    weights = wfm.quadratic_weights(a)
    x0 = np.array([0.05, 0.03, -0.02, 0.04])
    assert np.allclose(x0 * weights.weights(x0), 2.0 * weights.p @ x0)
    h = 1e-4
    for t in (0.0, 0.7, 3.0):
        x = expm(a * t) @ x0
        v_plus, v_minus = (expm(a * (t + s)) @ x0 for s in (h, -h))
        dv = (v_plus @ weights.p @ v_plus - v_minus @ weights.p @ v_minus) / (2 * h)
        assert weights.total(x, a @ x) == pytest.approx(dv, rel=1e-6)
        # W = x^T (A^T P + P A) x = -|x|^2 up to the Lyapunov solve's residual:
        # Bartels-Stewart is backward stable, ||A^T P + P A + I|| <= p(n) eps
        # ||A|| ||P|| (Higham 16.2), p(n) = 8 n^2 for the Schur steps of a 4 x 4.
        bound = 8 * 4**2 * np.finfo(float).eps * np.linalg.norm(a, 2) * np.linalg.norm(weights.p, 2)
        assert abs(weights.total(x, a @ x) + x @ x) <= bound * (x @ x)


@settings(max_examples=200, deadline=None)
@given(arrays(np.float64, (4, 4), elements=st.integers(-500, 500).map(lambda i: i / 100.0)))
def test_weight_functions_agree_with_eigenvalues_on_random_hyperbolic_systems(a):
    """Entries on a 0.01 grid in [-5, 5]. Property (Lyapunov's theorems, which the WFM criterion restates): for any
    4x4 system with no root near the imaginary axis and no pair of roots
    summing to ~0 (where the Lyapunov equation is singular), the verdicts agree."""
    lam = np.linalg.eigvals(a)
    scale = max(1.0, np.abs(a).max())
    assume(np.all(np.abs(lam.real) > 1e-2 * scale))
    assume(np.min(np.abs(lam[:, None] + lam[None, :])) > 1e-2 * scale)
    verdict, _ = wfm.linear_verdict(a)
    assert verdict == wfm.eigenvalue_verdict(a)
