"""Improved wing-alone lift CL(alpha) and CLmax (FDerivatives wing, thesis sec. 2.5 B).

Reference: thesis (shared/seed) sec. 2.5 B and 3.2.3, Table 2.1 ("CL
estimation method improved"), thesis-methods.md sec. 1.5 items 1-4:
section data vary along the span (the thesis's 10 sections: root, MAC, tip
and 7 between, intermediate airfoils rebuilt), total twist = geometric +
aerodynamic, nonlinear lifting line (``lifting_line``), CLmax by the
lifting-line route (the wing angle at which the first station reaches the
angle of its section clmax: the thesis's "section where the local cl is
highest") and by Phillips & Alley eq (2.2) (``clmax``).

Section curves: :func:`shaped_section_curve` gives a section its own
zero-lift angle, lift-curve slope and clmax (e.g. from
``methods.classical.section``) and the nonlinear shape of a measured curve
(e.g. Abbott & von Doenhoff's NACA 4412), normalised as
cl/clmax versus (alpha - alpha_0) cl_alpha / clmax.
Validity: that of the lifting line (unswept, A >~ 4, subsonic). Angles in
degrees, slopes per degree unless noted.
"""

from __future__ import annotations

from dataclasses import dataclass, replace
from typing import Sequence

import numpy as np

from datcom_py.geometry.airfoils import Designation, parse_designation, section_from_designation
from datcom_py.methods.classical.section import section_characteristics, section_clmax
from datcom_py.methods.improved.lifting_line import (LiftingLineResult, Planform, SectionCurve,
                                                     _check_sections, _station_weights, _stations,
                                                     solve_lifting_line)
from datcom_py.methods.improved.section_theory import thin_airfoil_from_designation


def shape_parameters(shape: SectionCurve, *, linear_fraction: float = 0.6) -> tuple[float, float, float]:
    """(alpha_0 [deg], slope [1/deg], clmax) of a measured curve.

    Slope: least squares over the rising points below the clmax angle with
    |cl| <= ``linear_fraction`` clmax; alpha_0 where that line crosses zero.
    """
    peak = int(np.argmax(shape.cl))
    a, c = shape.alpha_deg[: peak + 1], shape.cl[: peak + 1]
    keep = np.abs(c) <= linear_fraction * shape.cl[peak]
    start = np.nonzero(np.diff(c) <= 0)[0]
    if start.size:  # only the monotonic rise ending at the peak
        keep &= np.arange(a.size) > start[-1]
    if keep.sum() < 2:
        raise ValueError(f"{shape.name}: fewer than two points in its linear range")
    slope, intercept = np.polyfit(a[keep], c[keep], 1)
    return float(-intercept / slope), float(slope), float(shape.cl[peak])


def shaped_section_curve(*, name: str, zero_lift_angle_deg: float, slope_per_deg: float, clmax: float,
                         shape: SectionCurve) -> SectionCurve:
    """A section curve with given alpha_0, slope and clmax and the nonlinear shape of ``shape``.

    x = (alpha - alpha_0) a / clmax and y = cl / clmax are taken from ``shape``
    (its own alpha_0, a, clmax by :func:`shape_parameters`), then
    alpha = alpha_0' + x clmax'/a', cl = y clmax'.
    """
    a0s, slope_s, clmax_s = shape_parameters(shape)
    x = (shape.alpha_deg - a0s) * slope_s / clmax_s
    y = shape.cl / clmax_s
    return SectionCurve(f"{name} (shape: {shape.name})", zero_lift_angle_deg + x * clmax / slope_per_deg,
                        y * clmax, clmax)


@dataclass(frozen=True)
class StationStall:
    """Per lifting-line station: the angle [deg] and cl of its section's clmax."""

    eta: np.ndarray
    alpha_stall_deg: np.ndarray
    clmax: np.ndarray


def station_stall(planform: Planform, sections: Sequence[tuple[float, SectionCurve]], *, mach: float = 0.0,
                  n_stations: int = 40, step_deg: float = 0.005) -> StationStall:
    """Stall angle of each station's (interpolated) section curve.

    The first angle where the station curve reaches the interpolated clmax, or
    its own maximum when it never does (blends of curves peaking at different
    angles), searched on a grid of ``step_deg`` from -30 to 60 deg.
    """
    eta_k, curves = _check_sections(sections)
    curves = [c.at_mach(mach) for c in curves]
    eta = _stations(n_stations).eta
    w = _station_weights(eta, eta_k)
    grid = np.arange(-30.0, 60.0, step_deg)
    blend = sum(w[:, k][:, None] * curves[k](grid)[None, :] for k in range(len(curves)))
    target = w @ np.array([c.clmax for c in curves], float)
    reached = blend >= target[:, None] - 1e-12
    first = np.where(reached.any(axis=1), reached.argmax(axis=1), blend.argmax(axis=1))
    return StationStall(eta, grid[first], np.minimum(target, blend.max(axis=1)))


@dataclass(frozen=True)
class ImprovedWingLift:
    """Improved wing-alone lift: CL(alpha), slope, CLmax by the lifting-line route."""

    alpha_deg: np.ndarray
    lift_coefficient: np.ndarray
    lifting_line: LiftingLineResult
    lift_slope_per_deg: float
    zero_lift_angle_deg: float
    clmax_first_station: float
    alpha_first_station_deg: float
    first_station_eta: float
    first_station_clmax: float
    aerodynamic_twist_deg: float
    geometric_twist_deg: float

    @property
    def total_twist_deg(self) -> float:
        """Tip relative to root: geometric + aerodynamic (alpha_0,root - alpha_0,tip)."""
        return self.geometric_twist_deg + self.aerodynamic_twist_deg


def first_station_stall(planform: Planform, sections, *, mach: float = 0.0, n_stations: int = 40,
                        bracket_deg: tuple[float, float] = (-5.0, 30.0)) -> tuple[float, float, float, float]:
    """(alpha [deg], CL, eta, station clmax) when the first station reaches its stall angle.

    Largest alpha with h(alpha) = max_i (alpha_eff,i - alpha_stall,i) <= 0 on the
    attached-flow branch: a 0.5 deg scan upward (warm-started) and bisection
    to 1e-7 deg; a failure to converge counts as past the stall.
    Reference: thesis sec. 2.5 B (cl~max of the section where the local cl is highest).
    """
    stall = station_stall(planform, sections, mach=mach, n_stations=n_stations)

    lo, hi = bracket_deg
    grid = np.arange(lo, hi + 1e-9, 0.5)
    # scan upward, each angle warm-started from the one below: past a section's peak the lifting line
    # has several solutions and the physical one continues the attached-flow branch
    guess, previous = None, None
    for k, a in enumerate(grid):
        r = solve_lifting_line(planform, sections, [a], mach=mach, n_stations=n_stations, initial_cl=guess,
                               require_convergence=False, continuation_step_deg=None, max_iterations=1000)
        past = not r.converged[0] or np.max(r.effective_alpha_deg[0] - stall.alpha_stall_deg) > 0
        if past:
            break
        guess, previous = r.section_cl[0], r
    else:
        raise ValueError(f"first-station stall is not inside alpha = {bracket_deg} deg")
    if previous is None:
        raise ValueError(f"first-station stall lies below alpha = {lo} deg")
    lo_a, hi_a, best = grid[k - 1], grid[k], previous
    while hi_a - lo_a > 1e-7:  # bisection on "past the first station's stall"
        mid = 0.5 * (lo_a + hi_a)
        r = solve_lifting_line(planform, sections, [mid], mach=mach, n_stations=n_stations,
                               initial_cl=best.section_cl[0], require_convergence=False,
                               continuation_step_deg=None, max_iterations=1000)
        if r.converged[0] and np.max(r.effective_alpha_deg[0] - stall.alpha_stall_deg) <= 0:
            lo_a, best = mid, r
        else:
            hi_a = mid
    r = best
    alpha = float(r.alpha_deg[0])
    i = int(np.argmax(r.effective_alpha_deg[0] - stall.alpha_stall_deg))
    return float(alpha), float(r.lift_coefficient[0]), float(r.eta[i]), float(stall.clmax[i])


def improved_wing_lift(planform: Planform, sections: Sequence[tuple[float, SectionCurve]], alpha_deg, *,
                       mach: float = 0.0, n_stations: int = 40, linear_cl_range: tuple[float, float] = (-0.2, 0.6),
                       bracket_deg: tuple[float, float] = (-5.0, 30.0)) -> ImprovedWingLift:
    """CL(alpha) of the wing, its slope over ``linear_cl_range`` (least squares, angles below
    the first-station stall) and its CLmax.

    Angles of attack that do not converge (past the lift peak) are dropped
    from the returned curve only if they lie beyond the first-station stall;
    a failure before it is an error. Reference: module docstring.
    """
    alpha = np.atleast_1d(np.asarray(alpha_deg, float))
    if all(np.isfinite(c.clmax) for _, c in sections):
        a_stall, cl_stall, eta_stall, clmax_station = first_station_stall(
            planform, sections, mach=mach, n_stations=n_stations, bracket_deg=bracket_deg)
    else:  # a section without clmax (unbounded linear curve): no stall, CLmax NaN
        a_stall, cl_stall, eta_stall, clmax_station = np.inf, np.nan, np.nan, np.nan
    result = solve_lifting_line(planform, sections, alpha, mach=mach, n_stations=n_stations,
                                require_convergence=False)
    bad = ~result.converged
    if np.any(bad & (alpha <= a_stall)):
        solve_lifting_line(planform, sections, alpha[bad & (alpha <= a_stall)], mach=mach,
                           n_stations=n_stations)  # raises LiftingLineNotConverged with the angles
    keep = result.converged
    cl = result.lift_coefficient
    lin = keep & (alpha <= a_stall) & (cl >= linear_cl_range[0]) & (cl <= linear_cl_range[1])
    if lin.sum() < 2:
        raise ValueError(f"fewer than two angles with CL in {linear_cl_range} for the lift slope")
    slope, intercept = np.polyfit(alpha[lin], cl[lin], 1)
    eta_k = [e for e, _ in sections]
    a0 = [c.zero_lift_angle_deg for _, c in sections]
    aero = a0[0] - a0[-1] if len(eta_k) > 1 else 0.0
    geo = float(planform.twist_deg(np.array([1.0]))[0])
    trimmed = replace(result, **{f: getattr(result, f)[keep] for f in (
        "alpha_deg", "lift_coefficient", "induced_drag_coefficient", "section_cl", "effective_alpha_deg",
        "induced_alpha_deg", "span_loading", "fourier", "iterations", "residual", "converged")})
    return ImprovedWingLift(alpha[keep], cl[keep], trimmed, float(slope), float(-intercept / slope),
                            cl_stall, a_stall, eta_stall, clmax_station, float(aero), geo)


@dataclass(frozen=True)
class StationSection:
    """Section data of one defining station (deg, 1/deg) and where they come from."""

    eta: float
    airfoil: str
    reynolds: float
    zero_lift_angle_deg: float
    lift_slope_per_deg: float
    clmax: float
    curve: SectionCurve


def thesis_section_stations(mac_eta: float) -> np.ndarray:
    """The thesis's 10 spanwise sections: root, MAC, tip and 7 between (equally spaced), eta = 2y/b.

    Reference: thesis sec. 2.5 B / thesis-methods.md sec. 1.5 item 2 (the
    positions of the 7 intermediate sections are not given: equal spacing
    of the remaining ones is our choice).
    """
    inner = np.linspace(0.0, 1.0, 10)[1:-1]
    inner = np.delete(inner, np.argmin(np.abs(inner - mac_eta)))  # 7 left beside the MAC section
    return np.sort(np.concatenate([[0.0, mac_eta, 1.0], inner]))


def four_digit_family_sections(*, root: str, tip: str, eta, root_chord: float, tip_chord: float,
                               reynolds_per_length: float, shape: SectionCurve) -> list[StationSection]:
    """Section curves at ``eta`` for a wing whose NACA 4-digit sections share camber digits.

    Intermediate airfoils are rebuilt with linearly interpolated thickness
    (thesis sec. 2.5 B: "reconstructs the intermediate airfoils"). Per
    station, Reynolds number = ``reynolds_per_length`` x local chord:
    zero-lift angle by thin-airfoil theory (improved set,
    ``section_theory``, thesis sec. 2.5 E), incompressible lift slope by the
    Weber/Fortran method at that Reynolds number and clmax by the Fortran's
    MAXCL (``methods.classical.section``, USAF DATCOM 4.1.1), and the
    nonlinear shape of ``shape`` (:func:`shaped_section_curve`).
    """
    r, t = parse_designation(root), parse_designation(tip)
    if r.series != "4" or t.series != "4" or r.digits[:2] != t.digits[:2]:
        raise ValueError(f"{root} and {tip} are not NACA 4-digit sections of one mean line")
    out = []
    for e in np.atleast_1d(np.asarray(eta, float)):
        tc = r.thickness + (t.thickness - r.thickness) * e
        label = f"NACA {r.digits[0]}{r.digits[1]}{100 * tc:.4g}"
        des = Designation(text=label, series="4", digits=r.digits[:2] + (int(round(100 * tc)) // 10,
                          int(round(100 * tc)) % 10), thickness=tc)
        sec = section_from_designation(des)
        reynolds = reynolds_per_length * (root_chord + (tip_chord - root_chord) * e)
        slope = section_characteristics(sec, machs=(0.0,), reynolds=reynolds).mach_slopes[0].lift_slope
        a0 = thin_airfoil_from_designation(des).zero_lift_angle_deg
        clmax = section_clmax(sec, reynolds=(reynolds,))[0]
        curve = shaped_section_curve(name=label, zero_lift_angle_deg=a0, slope_per_deg=slope, clmax=clmax,
                                     shape=shape)
        out.append(StationSection(float(e), label, reynolds, a0, slope, clmax, curve))
    return out
