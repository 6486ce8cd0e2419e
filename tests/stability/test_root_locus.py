"""Root locus over a feedback gain and over the centre-of-gravity position."""

from __future__ import annotations

import numpy as np

from datcom_py.stability import linear, modes
from datcom_py.stability.io import load
from tests.support import FIXTURES


def test_root_locus_feedback_gain_exact_roots():
    """alpha' = q, q' = -alpha - 2 q - k alpha (pitch-attitude-like feedback on
    one input): roots -1 +/- sqrt(-k), a double root at k = 0 splitting into a
    complex pair; each column must follow one branch continuously."""
    model = linear.StateSpace(a=np.array([[0.0, 1.0], [-1.0, -2.0]]), b=np.array([[0.0], [1.0]]),
                              states=("alpha", "q"), inputs=("delta",))
    gains = np.linspace(0.0, 4.0, 81)
    roots = modes.root_locus(lambda k: modes.closed_loop(model, [k, 0.0]), gains)
    expected = -1.0 + np.sqrt(-gains + 0j)
    # at k = 0 the root is double (a 2 x 2 Jordan block): a backward error
    # ||E|| <= p(n) eps ||A|| moves it by up to sqrt(||E|| ||A||) (Lidskii),
    # ~1e-7 here; p(n) = 8 n^2 and a factor 2 for the coalescing pair
    norm_a = max(np.linalg.norm(modes.closed_loop(model, [k, 0.0]), 2) for k in gains)
    atol = 2 * np.sqrt(8 * 2**2 * np.finfo(float).eps * norm_a) * np.sqrt(norm_a)
    for k, row in enumerate(roots):
        assert np.allclose(sorted(row, key=lambda z: z.imag),
                           sorted([expected[k], expected[k].conjugate()], key=lambda z: z.imag),
                           rtol=0.0, atol=atol)
    upper = roots[1:, np.argmax(roots[-1].imag)]
    assert np.all(np.diff(upper.imag) > 0.0)  # one branch, not swapped


def test_root_locus_cg_position_navion_neutral_point():
    """Moving the CG aft, a real root becomes positive at the stick-fixed
    neutral point, where Cm_alpha = Cm_alpha0 + CL_alpha dh = 0:
    dh = 0.683 / 4.44 = 0.1538 cbar (Nelson's Navion data; with Cm_u = 0 the
    determinant of A vanishes there). Grid step 0.001 cbar."""
    case = load(FIXTURES / "stability" / "navion.toml")

    def build(dh):
        coef = linear.shift_cg(case.longitudinal, dh)
        dim = linear.longitudinal_dimensional(coef, case.geometry, case.mass, case.flight)
        return linear.longitudinal_model(dim, case.flight).a

    shifts = np.linspace(0.0, 0.25, 251)
    roots = modes.root_locus(build, shifts)
    first = int(np.argmax(roots.real.max(axis=1) > 0.0))
    neutral = -case.longitudinal.cm_alpha / case.longitudinal.cl_alpha
    assert shifts[first - 1] <= neutral <= shifts[first]


def test_root_locus_builders_feedback_and_cg():
    """feedback:q on the NT-33A elevator (CR-2144 M_de = -4.19 1/s^2): at gain k
    the matrix is A - B k e_q (u = -k q); cg_shift reproduces shift_cg."""
    from datcom_py.stability.analysis import root_locus_builder

    nt33a = load(FIXTURES / "stability" / "nt33a_fc1.toml")
    axis, build = root_locus_builder(nt33a, "feedback:q")
    model = nt33a.longitudinal_model("u/V")
    assert axis == "longitudinal"
    assert np.allclose(build(0.0), model.a)
    assert np.allclose(build(0.5) - model.a, -0.5 * model.b[:, [0]] @ np.array([[0, 0, 1.0, 0]]))
    # with M_de < 0, u = -k q adds -k B_q q = +|B_q| k q to q': a pitch damper
    # (delta_e = +0.3 q) is k = -0.3, and it raises the short-period damping
    sp0 = modes.longitudinal_modes(model)["short_period"].damping_ratio
    damped = linear.StateSpace(build(-0.3), model.b, model.states, model.inputs)
    assert modes.longitudinal_modes(damped)["short_period"].damping_ratio > sp0
    axis, build = root_locus_builder(nt33a, "feedback:r:1")
    assert axis == "lateral"
    navion = load(FIXTURES / "stability" / "navion.toml")
    axis, build = root_locus_builder(navion, "cg_shift")
    expected = linear.longitudinal_model(linear.longitudinal_dimensional(
        linear.shift_cg(navion.longitudinal, 0.05), navion.geometry, navion.mass, navion.flight),
        navion.flight, velocity_state="u/V").a
    assert np.allclose(build(0.05), expected)
