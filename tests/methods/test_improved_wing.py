"""Improved wing lift and CLmax (methods.improved.wing, methods.improved.clmax).

Sources: the definitions of Phillips & Alley 2007 as the thesis quotes them
(eqs 2.1-2.3, sec. 2.5 B), the elliptic wing's uniform section cl (Prandtl),
and the factor fits as transcribed (see ``clmax`` module docstring), checked
against their own definition computed by our lifting line.
"""

from __future__ import annotations

import numpy as np
import pytest

from datcom_py.methods.improved import clmax as pa
from datcom_py.methods.improved.lifting_line import SectionCurve, elliptic_planform, trapezoidal_planform
from datcom_py.methods.improved.wing import (first_station_stall, four_digit_family_sections,
                                             improved_wing_lift, shape_parameters, shaped_section_curve,
                                             thesis_section_stations)

RAD = 180 / np.pi


def _stalling(clmax=1.5, a0=-2.0, slope=0.1) -> SectionCurve:
    a = np.arange(-15.0, 25.01, 0.5)
    x = slope * (a - a0) / clmax
    y = np.where(x < 1.2, np.tanh(x * 1.35), np.tanh(1.62) - 0.4 * (x - 1.2))
    return SectionCurve("analytic", a, clmax * y / np.tanh(1.62))


def test_shaped_section_curve_takes_the_given_alpha0_slope_clmax():
    shape = _stalling()
    curve = shaped_section_curve(name="target", zero_lift_angle_deg=-4.0, slope_per_deg=0.105, clmax=1.62,
                                 shape=shape)
    a0, slope, top = shape_parameters(curve)
    assert (a0, slope, top) == pytest.approx((-4.0, 0.105, 1.62), rel=1e-9, abs=1e-9)
    same = shaped_section_curve(name="self", zero_lift_angle_deg=shape_parameters(shape)[0],
                                slope_per_deg=shape_parameters(shape)[1], clmax=shape_parameters(shape)[2],
                                shape=shape)
    np.testing.assert_allclose(same.alpha_deg, shape.alpha_deg, atol=1e-9)
    np.testing.assert_allclose(same.cl, shape.cl, atol=1e-12)


def test_elliptic_untwisted_wing_stalls_at_the_section_clmax():
    """Uniform section cl on an elliptic wing: every station stalls together, CLmax = clmax."""
    wing = elliptic_planform(span=10.0, root_chord=4 * 10 / (np.pi * 8))
    section = _stalling(clmax=1.5)
    alpha, cl, eta, station_clmax = first_station_stall(wing, [(0.0, section)])
    assert cl == pytest.approx(1.5, abs=1e-6)
    assert station_clmax == pytest.approx(1.5, abs=1e-12)
    # the stall angle: alpha_eff = the section's stall angle, alpha_i = CL/(pi A)
    stall_angle = section.alpha_deg[np.argmax(section.cl)]
    assert alpha == pytest.approx(stall_angle + RAD * 1.5 / (np.pi * 8), abs=1e-5)


def test_lifting_line_route_equals_phillips_alley_definition_for_linear_sections():
    """Linear sections of one clmax: first-station CLmax (wing.py) = min over eta (clmax.py definition).

    Station stall angles are found on a 0.005 deg grid: CL agrees to 0.005 x
    CL_alpha ~ 5e-4.
    """
    wing = trapezoidal_planform(span=15.0, root_chord=2.68, tip_chord=1.07, tip_twist_deg=-4.5)
    slope_rad, clmax = 2 * np.pi * 0.95, 1.45
    section = SectionCurve.linear(slope_per_deg=slope_rad / RAD, zero_lift_angle_deg=-4.0, clmax=clmax)
    _, cl, _, _ = first_station_stall(wing, [(0.0, section)], n_stations=60)
    f = pa.lifting_line_factors(wing, section_lift_slope_per_rad=slope_rad, washout_rad=np.radians(4.5),
                                section_clmax=clmax, n_stations=60)
    by_factors = f.cl_ratio * (clmax - f.twist_factor * f.lift_slope_per_rad * np.radians(4.5))
    assert cl == pytest.approx(by_factors, abs=6e-4)


@pytest.mark.parametrize("aspect_ratio, taper", [(6.0, 0.25), (8.0, 0.4), (10.05, 0.4), (12.0, 0.5)])
def test_cl_ratio_fit_matches_its_lifting_line_definition(aspect_ratio, taper):
    """(CL/cl~max)_0 fit vs 1/max(additional loading): within 1 % for tapered wings (measured <= 0.4 %).

    Not a check against the paper (not available): the fit as transcribed must
    agree with the lifting-line definition it was made from. (For the
    rectangular wing the fit is 7 % below our lifting line.)
    """
    span = 15.0
    root = 2 * span / (aspect_ratio * (1 + taper))
    wing = trapezoidal_planform(span=span, root_chord=root, tip_chord=taper * root, tip_twist_deg=-1.0)
    f = pa.lifting_line_factors(wing, section_lift_slope_per_rad=2 * np.pi, washout_rad=0.0, section_clmax=1.5)
    fit = pa.cl_ratio_untwisted(aspect_ratio=aspect_ratio, taper_ratio=taper)
    assert fit == pytest.approx(f.cl_ratio, rel=0.01)


def test_phillips_alley_equations_2_1_and_2_2():
    """Eq (2.2) = ratio x kappa_LLambda x (clmax - kappa_LOmega CL_alpha Omega); eq (2.1) = kappa_Ls x eq (2.2)."""
    r = pa.phillips_alley_clmax(section_clmax=1.5, lift_slope_per_rad=5.0, washout_rad=0.1, twist_factor=0.2,
                                cl_ratio=0.9, sweep_factor_value=0.95, aspect_ratio=8.0)
    assert r.without_stall_factor == pytest.approx(0.9 * 0.95 * (1.5 - 0.2 * 5.0 * 0.1), rel=1e-15)
    kls = 1 + (0.0042 * 8 - 0.068) * (1 + 2.3 * 5.0 * 0.1 / 1.5)
    assert r.stall_factor == pytest.approx(kls, rel=1e-15)
    assert r.with_stall_factor == pytest.approx(kls * r.without_stall_factor, rel=1e-15)
    assert pa.sweep_factor(aspect_ratio=8.0, taper_ratio=0.4, sweep_rad=0.0) == 1.0
    with pytest.raises(ValueError):
        pa.phillips_alley_clmax(section_clmax=1.5, lift_slope_per_rad=5.0, washout_rad=0.1, twist_factor=0.2,
                                cl_ratio=0.9)


def test_thesis_ten_sections_include_root_mac_tip():
    eta = thesis_section_stations(0.4286)
    assert eta.size == 10 and eta[0] == 0.0 and eta[-1] == 1.0 and 0.4286 in eta
    assert np.all(np.diff(eta) > 0)


def test_four_digit_family_sections_interpolate_thickness_and_reynolds():
    shape = _stalling()
    st = four_digit_family_sections(root="NACA-W-4-4416", tip="NACA-W-4-4412", eta=[0.0, 0.5, 1.0],
                                    root_chord=2.0, tip_chord=1.0, reynolds_per_length=2e6, shape=shape)
    assert [s.airfoil for s in st] == ["NACA 4416", "NACA 4414", "NACA 4412"]
    assert [s.reynolds for s in st] == pytest.approx([4e6, 3e6, 2e6])
    # thin-airfoil alpha_0 of the NACA 44 mean line (same for every thickness)
    assert st[0].zero_lift_angle_deg == pytest.approx(st[2].zero_lift_angle_deg, abs=1e-12)
    with pytest.raises(ValueError):
        four_digit_family_sections(root="NACA-W-4-4416", tip="NACA-W-4-2412", eta=[0.0], root_chord=2.0,
                                   tip_chord=1.0, reynolds_per_length=1e6, shape=shape)


def test_improved_wing_lift_slope_and_twist():
    wing = trapezoidal_planform(span=15.0, root_chord=2.68, tip_chord=1.07, tip_twist_deg=-4.5)
    sections = [(0.0, _stalling(a0=-4.0)), (1.0, _stalling(a0=-4.5))]
    res = improved_wing_lift(wing, sections, np.arange(-6.0, 22.1, 1.0))
    assert res.geometric_twist_deg == -4.5
    assert res.aerodynamic_twist_deg == pytest.approx(0.5, abs=1e-9)
    assert res.total_twist_deg == pytest.approx(-4.0, abs=1e-9)
    assert res.alpha_deg.max() >= res.alpha_first_station_deg
    section_slope = sections[0][1].slope(0.0)  # 0.1 x 1.35 / tanh(1.62) = 0.146 /deg
    assert 0.6 * section_slope < res.lift_slope_per_deg < section_slope  # A = 8: finite-wing loss ~ 25 %


def test_sections_without_clmax_give_a_curve_and_no_clmax():
    """Elliptic wing, unbounded linear sections: CL(alpha) is Prandtl's line and CLmax is NaN (no method)."""
    wing = elliptic_planform(span=10.0, root_chord=4 * 10 / (np.pi * 8))
    res = improved_wing_lift(wing, [(0.0, SectionCurve.linear(slope_per_deg=0.1, zero_lift_angle_deg=-2.0))],
                             np.arange(-4.0, 8.1, 2.0))
    from tests.methods.test_lifting_line import solve_rtol

    # Prandtl's slope is exact for the elliptic wing: the rest is the rounding
    # of the lifting line's solves (40 stations, the default)
    assert res.lift_slope_per_deg == pytest.approx(0.1 / (1 + 0.1 * RAD / (np.pi * 8)),
                                                   rel=solve_rtol(wing, 0.1, 40))
    assert res.zero_lift_angle_deg == pytest.approx(-2.0, abs=1e-10)
    assert np.isnan(res.clmax_first_station)
