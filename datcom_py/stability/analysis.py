"""One call from an input case to modes, levels and verdicts, and its text.

n/alpha for the CAP: the [handling] n_alpha if given; else q S CLa / W from
the non-dimensional derivatives; else V (-Z_w')/g from the model (the
heave-damping root 1/T_theta2 ~ -Z_w, CR-2144 App. A), named in the text.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from datcom_py.stability import handling, modes, weight_functions
from datcom_py.stability.io import StabilityCase
from datcom_py.stability.linear import LongitudinalCoefficients, StateSpace


@dataclass(frozen=True)
class Analysis:
    case: StabilityCase
    models: dict[str, StateSpace]
    modes: dict[str, modes.Mode]
    levels: dict[str, handling.ModeLevel]
    verdicts: dict[str, tuple[str, str, str]]   # axis -> (WFM, construction, eigenvalues)
    n_alpha: float | None = None
    n_alpha_source: str = ""
    cap: float | None = None
    notes: tuple[str, ...] = field(default=())


def n_alpha(case: StabilityCase, model: StateSpace | None) -> tuple[float | None, str]:
    if case.n_alpha is not None:
        return float(case.n_alpha), "input"
    lon = case.longitudinal
    if isinstance(lon, LongitudinalCoefficients) and case.geometry is not None:
        weight = case.mass.mass * case.flight.gravity
        return (modes.n_alpha_from_lift(case.flight.qbar, case.geometry.area, lon.cl_alpha, weight),
                "q S CLa / W")
    if model is not None:
        alpha = model.states.index("alpha")
        return -case.flight.airspeed * model.a[alpha, alpha] / case.flight.gravity, "V (-Zw') / g"
    return None, ""


def analyse(case: StabilityCase) -> Analysis:
    models: dict[str, StateSpace] = {}
    found: dict[str, modes.Mode] = {}
    verdicts: dict[str, tuple[str, str, str]] = {}
    notes: list[str] = []
    lon = case.longitudinal_model(velocity_state="u/V")
    lat = case.lateral_model()
    if lon is not None:
        models["longitudinal"] = lon
        found.update(modes.longitudinal_modes(lon))
    else:
        notes.append("no longitudinal derivatives: short period and phugoid not computed")
    if lat is not None:
        models["lateral"] = lat
        found.update(modes.lateral_modes(lat))
    else:
        notes.append("no lateral derivatives: roll, spiral and Dutch roll not computed")
    for axis, model in models.items():
        verdict, weights = weight_functions.linear_verdict(model.a)
        verdicts[axis] = (verdict, weights.construction, weight_functions.eigenvalue_verdict(model.a))
    na, source = n_alpha(case, lon)
    cap = None
    if na and "short_period" in found:
        cap = modes.control_anticipation_parameter(found["short_period"], na)
    phi_beta = modes.phi_over_beta(found["dutch_roll"], lat) if "dutch_roll" in found else None
    lv = handling.levels(found, case.airplane_class, case.category, cap=cap, phi_beta=phi_beta)
    return Analysis(case=case, models=models, modes=found, levels=lv, verdicts=verdicts,
                    n_alpha=na, n_alpha_source=source, cap=cap, notes=tuple(notes))


def _fmt(x: float) -> str:
    return "inf" if not np.isfinite(x) else f"{x:.4g}"


def format_report(result: Analysis) -> str:
    """Plain-text report: modes, MIL-F-8785C levels, stability verdicts."""
    case = result.case
    cls, cat = handling.normalise(case.airplane_class, case.category)
    speed = {"FT": "ft/s", "M": "m/s"}.get(case.units or "", "(input units)")
    lines = [f"STABILITY ANALYSIS  {case.name}   axes: {case.axes}   V = {_fmt(case.flight.airspeed)} {speed}",
             f"MIL-F-8785C class {cls}, category {cat}", "",
             f"{'mode':<14}{'roots':<34}{'wn':>9}{'zeta':>9}{'T1/2':>9}{'T2':>9}{'tau':>9}  level"]
    for name, mode in result.modes.items():
        roots = ", ".join(f"{r.real:.5g}{r.imag:+.5g}j" if r.imag else f"{r.real:.5g}"
                          for r in mode.roots[:1]) + (" (pair)" if len(mode.roots) == 2 else "")
        tau = _fmt(mode.time_constant) if len(mode.roots) == 1 else ""
        wn = _fmt(mode.natural_frequency) if len(mode.roots) == 2 else ""
        zeta = _fmt(mode.damping_ratio) if len(mode.roots) == 2 else ""
        lv = result.levels[name]
        level = "-" if lv.level is None else ("worse than 3" if lv.level == 4 else str(lv.level))
        lines.append(f"{name:<14}{roots:<34}{wn:>9}{zeta:>9}{_fmt(mode.time_to_half):>9}"
                     f"{_fmt(mode.time_to_double):>9}{tau:>9}  {level}")
    lines.append("")
    if result.cap is not None:
        lines.append(f"n/alpha = {_fmt(result.n_alpha)} g/rad ({result.n_alpha_source}),"
                     f" CAP = {_fmt(result.cap)} 1/s^2 per g")
    lines.append("deciding limits:")
    for name, lv in result.levels.items():
        lines.append(f"  {name:<14}{lv.deciding}")
    lines.append("stability verdicts (weight functions | eigenvalues):")
    for axis, (wfm, construction, eig) in result.verdicts.items():
        agree = "agree" if wfm == eig else "DISAGREE"
        lines.append(f"  {axis:<14}{wfm} ({construction} weights) | {eig}   {agree}")
    lines.extend(f"note: {n}" for n in result.notes)
    return "\n".join(lines) + "\n"


DEFAULT_LOCUS = {"longitudinal": ("cm_alpha", "mw"), "lateral": ("cn_beta", "nbeta")}


def root_locus_builder(case: StabilityCase, parameter: str):
    """(axis, build) for ``modes.root_locus``: build(value) -> A of that axis.

    ``parameter`` is one of: a derivative name of the case's tables (the value
    replaces it); ``"cg_shift"`` (CG moved aft by value x cbar, ``shift_cg``;
    non-dimensional longitudinal derivatives only); ``"feedback:<state>"`` or
    ``"feedback:<state>:<input>"`` (state feedback u = -value x_state on the
    given input, default the first: e.g. ``feedback:q`` is a pitch damper on
    the elevator, ``feedback:r:1`` a yaw damper on the rudder).
    """
    from datcom_py.stability import linear

    if parameter == "cg_shift":
        if not isinstance(case.longitudinal, LongitudinalCoefficients):
            raise ValueError("cg_shift needs non-dimensional longitudinal derivatives")

        def build_cg(value: float) -> np.ndarray:
            coef = linear.shift_cg(case.longitudinal, float(value))
            dim = linear.longitudinal_dimensional(coef, case.geometry, case.mass, case.flight)
            return linear.longitudinal_model(dim, case.flight, case.axes, "u/V").a

        return "longitudinal", build_cg
    if parameter.startswith("feedback:"):
        parts = parameter.split(":")
        state, index = parts[1], int(parts[2]) if len(parts) > 2 else 0
        for axis, model in (("longitudinal", case.longitudinal_model("u/V")),
                            ("lateral", case.lateral_model())):
            if model is not None and state in model.states:
                if index >= model.b.shape[1]:
                    raise ValueError(f"{axis} model has {model.b.shape[1]} input(s), no input {index}")
                gains = np.zeros(len(model.states))
                gains[model.states.index(state)] = 1.0
                return axis, (lambda value, m=model, g=gains, i=index:
                              modes.closed_loop(m, g * float(value), i))
        raise ValueError(f"no state named {state!r}")
    try:
        case.derivative(parameter)
    except KeyError:
        raise ValueError(f"root locus: no derivative named {parameter!r}") from None
    axis = "longitudinal" if hasattr(case.longitudinal, parameter) else "lateral"

    def build(value: float) -> np.ndarray:
        changed = case.replace_derivative(parameter, float(value))
        model = changed.longitudinal_model("u/V") if axis == "longitudinal" else changed.lateral_model()
        return model.a

    return axis, build


def root_loci(case: StabilityCase) -> list[tuple[str, str, np.ndarray, np.ndarray]]:
    """(axis, parameter, values, roots) for the [root_locus] section, or by
    default each axis's static stability derivative from 0 to twice its value."""
    spec = case.root_locus
    if spec.get("parameter"):
        values = np.linspace(float(spec["from"]), float(spec["to"]), int(spec.get("points", 41)))
        axis, build = root_locus_builder(case, str(spec["parameter"]))
        return [(axis, str(spec["parameter"]), values, modes.root_locus(build, values))]
    out = []
    for axis, table in (("longitudinal", case.longitudinal), ("lateral", case.lateral)):
        if table is None:
            continue
        name = next(n for n in DEFAULT_LOCUS[axis] if hasattr(table, n))
        values = np.linspace(0.0, 2.0 * case.derivative(name), 41)
        _, build = root_locus_builder(case, name)
        out.append((axis, name, values, modes.root_locus(build, values)))
    return out
