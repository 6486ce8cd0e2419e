"""Wing maximum lift coefficient: Phillips & Alley (2007), with and without kappa_Ls.

Reference: thesis (shared/seed) sec. 2.5 B, eq (2.1) and eq (2.2) = (3.1),
after Phillips & Alley, "Predicting maximum lift coefficient for twisted
wings using lifting-line theory", J. Aircraft 44(3), 2007:

    (2.1)  CLmax = (CL/cl~max)_0 kappa_Ls kappa_LLambda (cl~max - kappa_LOmega CL_alpha Omega)
    (2.2)  CLmax = (CL/cl~max)_0          kappa_LLambda (cl~max - kappa_LOmega CL_alpha Omega)
    (2.3)  kappa_LLambda = 1 + kappa_Lambda1 Lambda - kappa_Lambda2 Lambda^1.2

(CL/cl~max)_0 for the unswept, untwisted wing; cl~max the section clmax
(thesis: of "the section where the local cl is highest"); Omega the total
washout [rad] (positive when the tip is at a lower angle than the root: the
thesis's "total twist" theta, aerodynamic + geometric, in Phillips & Alley's
sign convention); CL_alpha [1/rad]; Lambda the quarter-chord sweep [rad].

The factor fits are not in the thesis. Where they were found:

* (CL/cl~max)_0 = (0.952 - 0.45 (lambda - 0.5)^2) (A/12)^0.03,
* kappa_Lambda1 = 0.15 + 18.5 (lambda - 0.4)/A,
* kappa_Lambda2 = 0.55 + 12 (lambda - 0.275)/A,
* kappa_Ls = 1 + (0.0042 A - 0.068)(1 + 2.3 CL_alpha Omega / cl~max),

as transcribed, with the citation "Phillips and Alley (2007)", in a public
aircraft-design MATLAB script found by the code-search index (file id
34358597822; the index does not name its repository); not checked against
the paper. The twist factor kappa_LOmega is a chart in the paper (function of
A, lambda and CL_alpha Omega / cl~max) with no published fit found: it is an
explicit input here, or it is computed by its definition from our lifting
line with linear sections (:func:`lifting_line_factors`), which is how the
paper's charts were produced (lifting-line solutions, stall where a section
first reaches clmax), not the chart itself.
Validity: subsonic, no high-lift devices; the fits' ranges of A and lambda
were not given in the transcription (the paper's charts span about A 4-20).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from datcom_py.methods.improved.lifting_line import Planform, SectionCurve, solve_lifting_line


def cl_ratio_untwisted(*, aspect_ratio: float, taper_ratio: float) -> float:
    """(CL/cl~max) of an unswept, untwisted, linearly tapered wing (fit, see module docstring).

    ``taper_ratio`` = c_tip / c_root.
    """
    return (0.952 - 0.45 * (taper_ratio - 0.5) ** 2) * (aspect_ratio / 12.0) ** 0.03


def sweep_factor(*, aspect_ratio: float, taper_ratio: float, sweep_rad: float) -> float:
    """kappa_LLambda, thesis eq (2.3), with the kappa_Lambda1/2 fits (module docstring)."""
    k1 = 0.15 + 18.5 * (taper_ratio - 0.4) / aspect_ratio
    k2 = 0.55 + 12.0 * (taper_ratio - 0.275) / aspect_ratio
    sweep = abs(sweep_rad)
    return 1.0 + k1 * sweep - k2 * sweep**1.2  # Eq. (2.3)


def stall_factor(*, aspect_ratio: float, lift_slope_per_rad: float, washout_rad: float,
                 section_clmax: float) -> float:
    """kappa_Ls, the stall correction the thesis drops in eq (2.2) (fit, module docstring)."""
    return 1.0 + (0.0042 * aspect_ratio - 0.068) * (1.0 + 2.3 * lift_slope_per_rad * washout_rad / section_clmax)


@dataclass(frozen=True)
class PhillipsAlleyClmax:
    """Both thesis CLmax values and the factors that made them."""

    with_stall_factor: float      # eq (2.1)
    without_stall_factor: float   # eq (2.2) = (3.1), the one FDerivatives keeps
    cl_ratio: float
    sweep_factor: float
    stall_factor: float
    twist_factor: float
    section_clmax: float
    lift_slope_per_rad: float
    washout_rad: float


def phillips_alley_clmax(*, section_clmax: float, lift_slope_per_rad: float, washout_rad: float,
                         twist_factor: float, cl_ratio: float, sweep_factor_value: float = 1.0,
                         stall_factor_value: float | None = None,
                         aspect_ratio: float | None = None) -> PhillipsAlleyClmax:
    """Thesis eqs (2.1) and (2.2) from their factors.

    ``stall_factor_value``: kappa_Ls; when None it follows from the fit
    (needs ``aspect_ratio``). Reference: module docstring.
    """
    if stall_factor_value is None:
        if aspect_ratio is None:
            raise ValueError("kappa_Ls needs the aspect ratio (or pass stall_factor_value)")
        stall_factor_value = stall_factor(aspect_ratio=aspect_ratio, lift_slope_per_rad=lift_slope_per_rad,
                                          washout_rad=washout_rad, section_clmax=section_clmax)
    bracket = section_clmax - twist_factor * lift_slope_per_rad * washout_rad
    eq22 = cl_ratio * sweep_factor_value * bracket  # Eq. (2.2)
    return PhillipsAlleyClmax(stall_factor_value * eq22, eq22, cl_ratio, sweep_factor_value,
                              stall_factor_value, twist_factor, section_clmax, lift_slope_per_rad,
                              washout_rad)


@dataclass(frozen=True)
class LiftingLineFactors:
    """(CL/cl~max)_0 and kappa_LOmega by their definitions, from linear-section lifting lines."""

    cl_ratio: float
    twist_factor: float
    lift_slope_per_rad: float
    additional_loading: np.ndarray   # section cl per unit CL, untwisted
    basic_loading: np.ndarray        # section cl per radian of washout at CL = 0
    eta: np.ndarray


def lifting_line_factors(planform, *, section_lift_slope_per_rad: float, washout_rad: float,
                         section_clmax: float, n_stations: int = 60) -> LiftingLineFactors:
    """Phillips & Alley's factors for ``planform`` (its twist shape taken per unit washout).

    Linear sections of one slope and one clmax: cl(eta) = CL a(eta) + Omega b(eta).
    Stall when max cl reaches clmax: CLmax = min_eta (clmax - Omega b)/a over
    a > 0; then (CL/cl~max)_0 = 1 / max a and, by eq (2.2) with
    kappa_LLambda = 1, kappa_LOmega = (clmax - CLmax/(CL/cl~max)_0) / (CL_alpha Omega).
    ``planform.twist_deg`` gives the twist shape; it is rescaled so the tip
    has -1 rad (unit washout). Reference: Phillips & Alley 2007 (definitions
    of the factors); module docstring.
    """
    tip = float(planform.twist_deg(np.array([1.0]))[0])
    if tip == 0 and washout_rad != 0:
        raise ValueError("the planform has no twist at the tip: its washout shape is undefined")
    shape = (lambda eta: -np.degrees(1.0) * np.asarray(planform.twist_deg(eta), float) / tip) if tip else \
        planform.twist_deg
    unit = Planform(planform.span, planform.area, planform.chord, shape, planform.name)
    flat = Planform(planform.span, planform.area, planform.chord, lambda eta: 0.0 * np.asarray(eta, float),
                    planform.name)
    section = SectionCurve.linear(slope_per_deg=section_lift_slope_per_rad / np.degrees(1.0),
                                  zero_lift_angle_deg=0.0)
    one = solve_lifting_line(flat, [(0.0, section)], [np.degrees(1.0)], n_stations=n_stations)
    lift_slope = float(one.lift_coefficient[0])
    additional = one.section_cl[0] / lift_slope
    twisted = solve_lifting_line(unit, [(0.0, section)], [0.0], n_stations=n_stations)
    basic = twisted.section_cl[0] - twisted.lift_coefficient[0] * additional
    ratio = 1.0 / additional.max()
    ok = additional > 0
    clmax_wing = float(np.min((section_clmax - washout_rad * basic[ok]) / additional[ok]))
    kappa = (section_clmax - clmax_wing / ratio) / (lift_slope * washout_rad) if washout_rad else 0.0
    return LiftingLineFactors(float(ratio), float(kappa), lift_slope, additional, basic, one.eta)
