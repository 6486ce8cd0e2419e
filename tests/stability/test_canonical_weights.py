"""Stepwise weights in Schwarz coordinates (Parks 1962) on the published
linear models: the thesis's one-at-a-time rule deciding 4-state systems."""

from __future__ import annotations

import numpy as np
import pytest
from hypothesis import assume, given, settings, strategies as st
from hypothesis.extra.numpy import arrays

from datcom_py.stability import canonical_weights as cw
from datcom_py.stability import weight_functions as wfm
from tests.stability.test_weight_functions import linear_cases
from tests.stability.test_x31_thesis import rebuilt


def test_schwarz_parameters_of_a_cubic_by_hand():
    """(s+1)(s+2)(s+3) = s^3 + 6 s^2 + 11 s + 6. For the 3x3 Schwarz form
    det(sI - S) = s^3 + b1 s^2 + (b2 + b3) s + b1 b3, so b1 = 6, b3 = 1, b2 = 10;
    the weights from v3 = c: v2 = c b2 = 10 c, v1 = v2 b3 = 10 c (Parks's
    V = c (b2 b3 y1^2 + b2 y2^2 + y3^2)); W = -2 b1 c y3^2."""
    a = np.array([[0.0, 1.0, 0.0], [0.0, 0.0, 1.0], [-6.0, -11.0, -6.0]])
    b = cw.schwarz_parameters(a)
    # b from the eigenvalues 1, 2, 3 (np.poly): each within p(n) eps kappa(V)
    # ||A|| (Bauer-Fike), the polynomial's coefficients then within that
    # times sum of |products of roots| <= 11; the Routh ratios add a few eps.
    eps, n = np.finfo(float).eps, 3
    kappa_v = np.linalg.cond(np.linalg.eig(a)[1])
    root_error = 8 * n**2 * eps * kappa_v * np.linalg.norm(a, 2)
    assert np.allclose(b, [6.0, 10.0, 1.0], rtol=0.0, atol=11 * 3 * root_error)
    t = cw.schwarz_transform(a, b)
    # T A T^-1 = S within the inversion error of T: p(n) eps kappa(T) ||A||
    tol = 8 * n**2 * eps * np.linalg.cond(t) * np.linalg.norm(a, 2) + 11 * 3 * root_error
    assert np.allclose(t @ a @ np.linalg.inv(t), cw.schwarz_matrix(b), rtol=0.0, atol=tol)
    verdict, weights, _ = cw.canonical_weights(a, last_weight=2.0)
    assert verdict == wfm.STABLE
    tinv = np.linalg.inv(t)
    # back in Schwarz coordinates: P and F were formed with T and are undone
    # with T^-1, so each entry is exact within p(n) eps kappa(T)^2 |entry|max
    back = 8 * n**2 * eps * np.linalg.cond(t) ** 2
    assert np.allclose(tinv.T @ weights.p @ tinv, np.diag([20.0, 20.0, 2.0]), rtol=0.0, atol=back * 20.0)
    assert np.allclose(tinv.T @ weights.form @ tinv, np.diag([0.0, 0.0, -24.0]), rtol=0.0, atol=back * 24.0)


def test_routh_column_of_an_unstable_quartic_by_hand():
    """s^4 + s^3 + s^2 + 2 s + 1: Routh rows (1, 1, 1), (1, 2), (-1, 1), (3), (1):
    first column 1, 1, -1, 3, 1 (two sign changes, two roots in the right half
    plane); the verdict is unstable, as the eigenvalues say."""
    assert np.allclose(cw.routh_column([1.0, 1.0, 1.0, 2.0, 1.0]), [1.0, 1.0, -1.0, 3.0, 1.0])
    companion = np.array([[0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1], [-1, -2, -1, -1]], dtype=float)
    assert cw.canonical_weights(companion)[0] == wfm.UNSTABLE == wfm.eigenvalue_verdict(companion)


def test_stepwise_schwarz_weights_decide_every_published_model():
    """CR-2144 747 FC1-10 and NT-33A FC1, Nelson's Navion, longitudinal and
    lateral (24 models): the weights chosen one at a time decide each by
    themselves (no fallback), with the verdict of the eigenvalues: stable
    except the 747 FC8 and FC10 lateral, published with a divergent spiral
    (1/Ts < 0). Where stable, V = x^T P x is positive definite; where
    unstable, V < 0 at some state while W <= 0. At random states
    W = sum x_k w_k f_k (weights evaluated pointwise) equals x^T S x."""
    rng = np.random.default_rng(3)
    cases = linear_cases()
    assert len(cases) == 24
    for name, a in cases:
        verdict, weights = wfm.linear_verdict(a)
        assert weights.construction == cw.CONSTRUCTION, name
        assert verdict == wfm.eigenvalue_verdict(a), name
        expected = wfm.UNSTABLE if name in ("b747 fc8 lat", "b747 fc10 lat") else wfm.STABLE
        assert verdict == expected, name
        p_eig = np.linalg.eigvalsh(weights.p)
        assert (p_eig.min() > 0.0) == (verdict == wfm.STABLE), name
        s_eig = np.linalg.eigvalsh(weights.form)
        assert s_eig.max() <= EIGH_ERROR * np.abs(s_eig).max(), name
        x = rng.uniform(-0.1, 0.1, (20, 4))
        w = weights.weights(x)
        error = np.abs(np.sum(x * w * (x @ a.T), axis=1) - np.einsum("ij,jk,ik->i", x, weights.form, x))
        assert np.all(error <= identity_bound(a, weights.p, x)), name


# eigvalsh is backward stable: each computed eigenvalue of the symmetric F is
# within p(n) eps ||F||_2 of an exact one (Golub & Van Loan 8.4); p(n) = 8 n^2
# covers n = 4. F = t_n t_n^T (-2 b1 v_n) is exactly rank one and negative
# semi-definite, so its n - 1 zero eigenvalues come out within that bound.
EIGH_ERROR = 8 * 4**2 * np.finfo(float).eps


def identity_bound(a: np.ndarray, p: np.ndarray, x: np.ndarray) -> np.ndarray:
    """Rounding bound of W(x) = sum x_k w_k (A x)_k against x^T F x.

    The identity 2 x^T P A x = x^T F x is exact when T A T^-1 = S. T is
    built by inverting the Krylov basis K of A (``schwarz_transform``), so
    in floating point T A T^-1 = S + dS with ||dS|| <~ eps kappa(K) ||A||,
    kappa the 2-norm condition number of the best basis; the identity is
    then off by 2 y^T D dS y <~ 2 eps kappa ||P|| ||A|| |x|^2. Forming the
    sums of n products adds n eps of the same scale (Higham 3.1), so the
    stated bound is 2 n eps (kappa + 1) ||P|| ||A|| |x|^2. Measured errors
    on the 24 models stay below 2 % of it under the OpenBLAS kernels tried;
    the bound is at most 1.1e-5 of the largest |W| sampled (747 FC7
    longitudinal, kappa 44, cond(T) 5e7), and F scaled by 1 + 1e-5 fails on
    every one of the 24 models.
    """
    n = a.shape[0]
    kappa = min(np.linalg.cond(cw._krylov(a, v)) for v in list(np.eye(n)) + [np.ones(n)])
    scale = np.linalg.norm(p, 2) * np.linalg.norm(a, 2) * np.sum(x * x, axis=1)
    return 2.0 * n * np.finfo(float).eps * (kappa + 1.0) * scale


@pytest.mark.parametrize("alpha", [20, 28, 38])
def test_x31_rebuilt_models_stable_as_thesis_fig_4_3(alpha):
    """Thesis Sec. 4.3.1: the X-31 is longitudinally stable (W < 0, Fig 4.3).
    The matrices rebuilt from Tables 3.4-3.5 are decided stable by the
    stepwise weights in Schwarz coordinates."""
    verdict, weights = wfm.linear_verdict(rebuilt(alpha)[0].a)
    assert (verdict, weights.construction) == (wfm.STABLE, cw.CONSTRUCTION)


@settings(max_examples=300, deadline=None)
@given(arrays(np.float64, (4, 4), elements=st.integers(-500, 500).map(lambda i: i / 100.0)))
def test_schwarz_verdict_equals_eigenvalue_verdict_when_decided(a):
    """Entries on a 0.01 grid in [-5, 5]; roots away from the imaginary axis
    (1e-2 of the largest entry). Whenever the construction decides, its
    verdict is that of the eigenvalues (Routh-Hurwitz, reached through
    Lyapunov functions built one weight at a time)."""
    lam = np.linalg.eigvals(a)
    assume(np.all(np.abs(lam.real) > 1e-2 * max(1.0, np.abs(a).max())))
    verdict, _, _ = cw.canonical_weights(a)
    if verdict != wfm.INCONCLUSIVE:
        assert verdict == wfm.eigenvalue_verdict(a)


def test_weights_scale_with_the_last_constant_and_end_with_it():
    """The last Schwarz weight is the chosen positive constant and every
    weight (so P and W) scales with it: the choice of the constant (1 or 100
    in the thesis) does not change the verdict. Navion longitudinal."""
    from datcom_py.stability.io import load
    from tests.support import FIXTURES

    a = load(FIXTURES / "stability" / "navion.toml").longitudinal_model("u/V").a
    v1, w1, b = cw.canonical_weights(a, last_weight=1.0)
    v100, w100, _ = cw.canonical_weights(a, last_weight=100.0)
    assert v1 == v100 == wfm.STABLE
    assert np.allclose(w100.p, 100.0 * w1.p) and np.allclose(w100.form, 100.0 * w1.form)
    t = cw.schwarz_transform(a, b)
    tinv = np.linalg.inv(t)
    assert (tinv.T @ w100.p @ tinv)[-1, -1] == pytest.approx(100.0, rel=1e-9)
    with pytest.raises(ValueError):
        cw.canonical_weights(a, last_weight=0.0)
