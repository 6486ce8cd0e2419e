"""Stability derivatives taken from DATCOM ``Results`` (ours or a Fortran
``datcom.out`` read by ``parsers.out``), with a mass file, as a
``StabilityCase``.

Columns taken (Digital DATCOM User's Manual, AFFDL-TR-79-3032 Vol. I,
output pages "CHARACTERISTICS AT ANGLE OF ATTACK AND IN SIDESLIP" and
"DYNAMIC DERIVATIVES", the latter printed only with the DAMP card):
static CL, CD, CLA, CMA, CYB, CNB, CLB; dynamic CLQ, CMQ, CLAD, CMAD, CLP,
CYP, CNP, CNR, CLR. Stability axes; rate derivatives per unit q c/(2V),
p b/(2V), r b/(2V), alphadot c/(2V) (DATCOM's definitions, those of
``linear.LongitudinalCoefficients``/``LateralCoefficients``). Derivatives
are per radian with DERIV RAD, else per degree and converted here.
A column DATCOM prints on the first alpha row only (CYB, CNB, CLQ, CMQ) is
alpha-independent. CD_alpha is the slope of the CD column (central
differences, per rad).

Not computed by Digital DATCOM (no method): CYr and the speed derivatives
CLu, CDu, Cmu: taken as 0 (Nelson 1998 §4.x low-speed practice) and named
in the notes of every case built here.

Units are converted here, at the boundary: the page's VELOCITY, PRESSURE,
TEMPERATURE, SREF, CBARR and BLREF are in the case's ``CaseResult.units``
(feet from the engine, the deck's DIM from a Fortran report) and are taken
into the mass file's unit system (``ft``: ft, slug, lbf; ``m``: m, kg, N)
with the factors of the Fortran's input conversion (``datcom_py.units``),
so a deck and its report give the same stability case.

Reference flight: level (gamma = 0) at the page's MACH, VELOCITY,
PRESSURE, TEMPERATURE; density rho = P / (R T) (R = 1716.49 ft lbf/(slug
degR) in ft units, 287.053 J/(kg K) in m units); alpha at the trim lift
CL = W / (qbar S) (linear interpolation of the CL column), unless the mass
file gives alpha_deg. Pitch trim (CM = 0) is not imposed: DATCOM's static
CM is untrimmed.
"""

from __future__ import annotations

import math
import tomllib
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from datcom_py import units as deck_units
from datcom_py.errors import DatcomError
from datcom_py.results import CaseResult, Flag, Page, Results
from datcom_py.stability import io, linear

STATIC = ("CL", "CD", "CLA", "CMA", "CYB", "CNB", "CLB")
DYNAMIC = ("CLQ", "CMQ", "CLAD", "CMAD", "CLP", "CYP", "CNP", "CNR", "CLR")
REQUIRED = STATIC + DYNAMIC
ANGLE_DERIVATIVES = ("CLA", "CMA", "CYB", "CNB", "CLB") + DYNAMIC

_CONFIG = "$FLTCON (MACH, ALSCHD) and the configuration namelists ($BODY, $WGPLNF, $SYNTHS)"
PROVIDERS = {
    "CL": _CONFIG, "CD": _CONFIG, "CLA": _CONFIG,
    "CMA": _CONFIG + " with $SYNTHS XCG",
    "CYB": _CONFIG + " ($VTPLNF for the vertical tail)",
    "CNB": _CONFIG + " ($VTPLNF for the vertical tail)",
    "CLB": _CONFIG + " ($VTPLNF for the vertical tail)",
    **{name: "the DAMP control card (dynamic-derivative page)" for name in DYNAMIC},
}
GAS_CONSTANT = {"FT": 1716.49, "M": 287.053}  # ft lbf/(slug degR), J/(kg K)
# Printed units of the stability quantities, per mass-file unit system.
UNIT_LABELS = {
    "FT": {"velocity": "ft/s", "density": "slug/ft^3", "pressure": "lbf/ft^2",
           "temperature": "degR", "area": "ft^2", "length": "ft", "gravity": "ft/s^2"},
    "M": {"velocity": "m/s", "density": "kg/m^3", "pressure": "N/m^2",
          "temperature": "K", "area": "m^2", "length": "m", "gravity": "m/s^2"},
}
# ERRATA (report.units): with DIM CM the Fortran prints pressure in N/m^2
# under an N/CM**2 label; the printed number is converted as N/m^2.
_PRINTED_PRESSURE = {"CM": "M"}
NOT_COMPUTED = ("cy_r", "cl_u", "cd_u", "cm_u")


class MissingDerivatives(DatcomError):
    """Derivatives the Results do not carry; ``missing`` lists
    (name, why, what in the deck would provide it)."""

    def __init__(self, missing: list[tuple[str, str, str]], context: str = ""):
        self.missing = missing
        lines = [f"{len(missing)} derivative(s) missing{' (' + context + ')' if context else ''}:"]
        lines += [f"  {name}: {why}; provided by {provider}" for name, why, provider in missing]
        super().__init__("\n".join(lines))


@dataclass(frozen=True)
class MassInput:
    """The mass file: [mass] weight or mass, ix, iy, iz, ixz; [flight]
    gravity, units ("ft" | "m": the unit system of this file; the results
    are converted to it whatever the deck's DIM), optional mach,
    case, alpha_deg; [handling] as in ``io``; [derivatives] optional values
    (per rad, DATCOM's column names) for derivatives the results do not
    give (NDM, NA, no page), each named in the notes. Units of the file:
    lbf or N, slug or kg, slug ft^2 or kg m^2, ft/s^2 or m/s^2."""

    mass: linear.MassProperties
    gravity: float
    units: str
    mach: float | None = None
    case: int | None = None
    alpha_deg: float | None = None
    airplane_class: str = "I"
    category: str = "B"
    n_alpha: float | None = None
    name: str = ""
    supplied: dict[str, float] = field(default_factory=dict)


def load_mass(path: str | Path) -> MassInput:
    path = Path(path)
    data = tomllib.loads(path.read_text(encoding="utf-8"))
    unknown = sorted(set(data) - {"mass", "flight", "handling", "derivatives", "source"})
    if unknown:
        raise ValueError(f"{path}: unknown section(s) {', '.join(unknown)}")
    m, f, h = dict(data.get("mass", {})), dict(data.get("flight", {})), dict(data.get("handling", {}))
    io._pick(m, "mass", {"weight", "mass", "ix", "iy", "iz", "ixz"})
    io._pick(f, "flight", {"gravity", "units", "mach", "case", "alpha_deg"})
    io._pick(h, "handling", {"class", "category", "n_alpha"})
    for key, section in (("gravity", f), ("units", f), ("ix", m), ("iy", m), ("iz", m)):
        if key not in section:
            raise ValueError(f"{path}: missing {key!r}")
    if "mass" not in m and "weight" not in m:
        raise ValueError(f"{path}: [mass]: give mass or weight")
    supplied = {str(k).upper(): float(v) for k, v in data.get("derivatives", {}).items()}
    io._pick(supplied, "derivatives", set(REQUIRED))
    units = str(f["units"]).upper()
    if units not in GAS_CONSTANT:
        raise ValueError(f"{path}: [flight] units must be 'ft' or 'm', not {f['units']!r}")
    g = float(f["gravity"])
    mass = linear.MassProperties(mass=float(m["mass"]) if "mass" in m else float(m["weight"]) / g,
                                 ix=float(m["ix"]), iy=float(m["iy"]), iz=float(m["iz"]),
                                 ixz=float(m.get("ixz", 0.0)))
    return MassInput(mass=mass, gravity=g, units=units, mach=f.get("mach"), case=f.get("case"),
                     alpha_deg=f.get("alpha_deg"), airplane_class=str(h.get("class", "I")),
                     category=str(h.get("category", "B")), n_alpha=h.get("n_alpha"), name=path.stem,
                     supplied=supplied)


@dataclass(frozen=True)
class TakenDerivatives:
    """The derivatives taken (per rad), where from, and at which alpha;
    ``flight`` and ``geometry`` in the mass file's ``units``, converted
    from the Results case's ``source_units``."""

    case_index: int
    configuration: str
    mach: float
    alpha_deg: float
    values: dict[str, float]
    flight: linear.FlightCondition
    geometry: linear.Geometry
    notes: tuple[str, ...] = field(default=())
    units: str = "FT"
    source_units: str = "FT"
    pressure: float = math.nan
    temperature: float = math.nan


def _value(cells: dict, key: str) -> float | None:
    cell = cells.get(key)
    return cell.value if cell is not None and cell.is_value else None


def _pages(case: CaseResult, mach: float | None) -> list[tuple[Page, Page | None]]:
    """(static, dynamic) pairs of a case, one per Mach, full configuration:
    the static page of the dynamic page's configuration, else the last."""
    by_mach: dict[float, list[Page]] = {}
    for page in case.pages:
        if page.kind in ("static", "dynamic"):
            m = _value(page.condition, "MACH")
            if m is not None and (mach is None or abs(m - mach) <= 5e-4):
                by_mach.setdefault(round(m, 4), []).append(page)
    pairs = []
    for pages in by_mach.values():
        dynamic = [p for p in pages if p.kind == "dynamic"]
        static = [p for p in pages if p.kind == "static"]
        if dynamic:
            same = [p for p in static if p.configuration == dynamic[-1].configuration]
            static = same or static
        if static:
            pairs.append((static[-1], dynamic[-1] if dynamic else None))
    return pairs


def select_pages(results: Results, mass: MassInput) -> tuple[CaseResult, Page, Page | None]:
    """The one (case, static page, dynamic page) the mass file points at."""
    found = []
    for case in results.cases:
        if mass.case is not None and case.index != mass.case:
            continue
        found += [(case, s, d) for s, d in _pages(case, mass.mach)]
    if not found:
        errors = "; ".join(e for c in results.cases for e in c.errors)
        raise MissingDerivatives(
            [(name, "no static stability page" if name in STATIC else "no dynamic-derivative page",
              PROVIDERS[name]) for name in REQUIRED],
            context=f"no case computed{': ' + errors if errors else ''}")
    if len(found) > 1:
        choices = ", ".join(f"case {c.index} MACH {_value(s.condition, 'MACH'):.3f}" for c, s, _ in found)
        raise ValueError(f"several flight conditions ({choices}): give [flight] case and/or mach")
    return found[0]


def _per_radian(page: Page, given: str | None) -> bool:
    """True when the page's derivatives are per radian (DERIV RAD)."""
    text = " ".join([page.title] + page.notes)
    if "PER RADIAN" in text:
        return True
    if "PER DEGREE" in text:
        return False
    if given is None:
        raise ValueError(f"{page.kind} page: derivative unit not printed; give DERIV (RAD or DEG)")
    return given.upper() == "RAD"


def _column(page: Page, name: str) -> tuple[np.ndarray, list] | None:
    """(alpha [deg], cells) of a column of the page's alpha table."""
    for block in page.blocks:
        if name in block.columns and block.columns[0] == "ALPHA":
            keys = block.column("ALPHA")
            if not all(k.is_value for k in keys):
                continue
            return np.array([k.value for k in keys]), block.column(name)
    return None


def _at(page: Page, name: str, alpha: float) -> tuple[float | None, str]:
    """Value of column ``name`` at ``alpha`` [deg] (linear between rows), or
    (None, why)."""
    col = _column(page, name)
    if col is None:
        return None, f"no {name} column on the {page.kind} page"
    alphas, cells = col
    if cells and all(c.flag is Flag.BLANK for c in cells[1:]):
        if cells[0].is_value:
            return cells[0].value, ""  # printed on the first row only: alpha-independent
        if cells[0].flag is not Flag.BLANK:
            text = cells[0].text or cells[0].flag.name
            return None, f"printed {text!r} (first row only, alpha-independent)"
    if not alphas[0] <= alpha <= alphas[-1]:
        return None, f"alpha {alpha:.3f} deg outside the printed {alphas[0]:g}..{alphas[-1]:g}"
    i = int(np.clip(np.searchsorted(alphas, alpha), 1, len(alphas) - 1))
    lo, hi = (i, i) if alphas[i] == alpha else (i - 1, i)
    for j in {lo, hi}:
        if not cells[j].is_value:
            text = cells[j].text or cells[j].flag.name
            return None, f"printed {text!r} at alpha {alphas[j]:g} deg"
    if lo == hi:
        return cells[lo].value, ""
    t = (alpha - alphas[lo]) / (alphas[hi] - alphas[lo])
    return (1 - t) * cells[lo].value + t * cells[hi].value, ""


def trim_alpha(page: Page, cl_trim: float) -> float:
    """alpha [deg] where the CL column reaches ``cl_trim`` (first crossing)."""
    col = _column(page, "CL")
    if col is None:
        raise ValueError("no CL column on the static page")
    alphas, cells = col
    pts = [(a, c.value) for a, c in zip(alphas, cells) if c.is_value]
    for (a0, c0), (a1, c1) in zip(pts, pts[1:]):
        if (c0 - cl_trim) * (c1 - cl_trim) <= 0.0 and c1 != c0:
            return a0 + (cl_trim - c0) * (a1 - a0) / (c1 - c0)
    raise ValueError(f"trim CL = W/(qS) = {cl_trim:.4f} is outside the printed CL range; "
                     "give [flight] alpha_deg or a wider ALSCHD")


def _cd_alpha(page: Page, alpha: float) -> tuple[float | None, str]:
    col = _column(page, "CD")
    if col is None:
        return None, "no CD column"
    alphas, cells = col
    pts = np.array([(a, c.value) for a, c in zip(alphas, cells) if c.is_value])
    if len(pts) < 2:
        return None, "fewer than two CD values"
    slope = np.gradient(pts[:, 1], np.radians(pts[:, 0]))
    return float(np.interp(alpha, pts[:, 0], slope)), ""


def convert(value: float, kind: str, source: str, target: str) -> float:
    """``value`` of unit ``kind`` from unit system ``source`` (a Results
    case's units) to ``target`` (FT or M), through DATCOM's internal units."""
    if kind == "pressure":
        source = _PRINTED_PRESSURE.get(source, source)
    return value * deck_units.factor(kind, source) / deck_units.factor(kind, target)


def _flight(page: Page, mass: MassInput, source: str) -> tuple[linear.FlightCondition, float, float]:
    """(flight, pressure, temperature) in the mass file's units."""
    names = ("VELOCITY", "PRESSURE", "TEMPERATURE")
    v, p, t = (_value(page.condition, k) for k in names)
    if None in (v, p, t):
        absent = [k for k, x in zip(names, (v, p, t)) if x is None]
        raise ValueError(f"flight condition without {', '.join(absent)} ($FLTCON VINF, PINF, TINF or ALT)")
    v, p, t = (convert(x, kind, source, mass.units)
               for x, kind in ((v, "velocity"), (p, "pressure"), (t, "temperature")))
    rho = p / (GAS_CONSTANT[mass.units] * t)
    return linear.FlightCondition(airspeed=v, density=rho, gravity=mass.gravity), p, t


def _geometry(page: Page, source: str, target: str) -> linear.Geometry:
    s, c, b = (_value(page.reference, k) for k in ("SREF", "CBARR", "BLREF"))
    if None in (s, c, b):
        raise ValueError("reference dimensions SREF, CBARR, BLREF not all printed ($OPTINS)")
    return linear.Geometry(area=convert(s, "area", source, target),
                           span=convert(b, "length", source, target),
                           chord=convert(c, "length", source, target))


def take_derivatives(results: Results, mass: MassInput,
                     cards: dict[int, tuple[str, str]] | None = None) -> TakenDerivatives:
    """Every derivative of REQUIRED at the reference alpha, per radian, or
    ``MissingDerivatives`` naming all that are missing and what provides them.
    ``cards`` maps a case index to the deck's (DERIV, DIM) cards when known."""
    case, static, dynamic = select_pages(results, mass)
    deriv = (cards or {}).get(case.index, (None, None))[0]
    source = case.units.upper()
    if source not in deck_units.DIMS:
        raise ValueError(f"case {case.index}: unknown unit system {case.units!r} of the results")
    flight, pressure, temperature = _flight(static, mass, source)
    geometry = _geometry(static, source, mass.units)
    if mass.alpha_deg is not None:
        alpha = float(mass.alpha_deg)
    else:
        alpha = trim_alpha(static, mass.mass.mass * mass.gravity / (flight.qbar * geometry.area))
    values, missing, supplied = _derivatives(static, dynamic, alpha, deriv, mass.supplied)
    mach = _value(static.condition, "MACH")
    if missing:
        raise MissingDerivatives(missing, context=f"case {case.index} MACH {mach:.3f} "
                                 f"{static.configuration}")
    notes = (f"derivatives from case {case.index} {static.configuration.strip()} at MACH {mach:.3f}, "
             f"alpha = {alpha:.3f} deg" + (" (trim CL = W/(qS))" if mass.alpha_deg is None else ""),
             "CYr, CLu, CDu, Cmu: no Digital DATCOM method; taken as 0",
             "pitch trim (CM = 0) not imposed: DATCOM's static CM is untrimmed")
    notes += tuple(f"{name} = {mass.supplied[name]:.5g} /rad from the mass file [derivatives]: "
                   f"the results give none ({why})" for name, why in supplied)
    return TakenDerivatives(case.index, static.configuration, mach, alpha, values, flight,
                            geometry, notes, units=mass.units, source_units=source,
                            pressure=pressure, temperature=temperature)


def _derivatives(static: Page, dynamic: Page | None, alpha: float, deriv: str | None,
                 given: dict[str, float]) -> tuple[dict[str, float], list, list[tuple[str, str]]]:
    """(values per rad, missing, [(name, why)] filled from the mass file)."""
    values, missing, supplied = {}, [], []
    for name in REQUIRED:
        page = static if name in STATIC else dynamic
        value, why = (None, "no dynamic-derivative page") if page is None else _at(page, name, alpha)
        if value is None:
            if name in given:
                values[name] = given[name]
                supplied.append((name, why))
            else:
                missing.append((name, why, PROVIDERS[name]))
            continue
        if name in given:
            raise ValueError(f"[derivatives] {name}: the results give it ({value:.5g} at alpha "
                             f"{alpha:.3f} deg); give values only for derivatives they lack")
        if name in ANGLE_DERIVATIVES and not _per_radian(page, deriv):
            value *= 180.0 / math.pi
        values[name] = value
    cd_alpha, why = _cd_alpha(static, alpha)
    if cd_alpha is None:
        missing.append(("CD_alpha", why, PROVIDERS["CD"]))
    values["CD_alpha"] = cd_alpha
    return values, missing, supplied


def stability_case(taken: TakenDerivatives, mass: MassInput) -> io.StabilityCase:
    """A ``StabilityCase`` (stability axes) from the taken derivatives."""
    d = taken.values
    lon = linear.LongitudinalCoefficients(
        cl=d["CL"], cd=d["CD"], cl_alpha=d["CLA"], cd_alpha=d["CD_alpha"], cm_alpha=d["CMA"],
        cm_q=d["CMQ"], cl_q=d["CLQ"], cl_alphadot=d["CLAD"], cm_alphadot=d["CMAD"])
    lat = linear.LateralCoefficients(
        cy_beta=d["CYB"], cl_beta=d["CLB"], cn_beta=d["CNB"], cl_p=d["CLP"], cn_p=d["CNP"],
        cl_r=d["CLR"], cn_r=d["CNR"], cy_p=d["CYP"])
    return io.StabilityCase(
        name=mass.name or f"case {taken.case_index}", geometry=taken.geometry, mass=mass.mass,
        flight=taken.flight, axes="stability", longitudinal=lon, lateral=lat,
        airplane_class=mass.airplane_class, category=mass.category, n_alpha=mass.n_alpha,
        root_locus={}, units=taken.units)


def format_taken(taken: TakenDerivatives) -> str:
    """The flight condition and reference dimensions used (with their
    units, the printed precision of DATCOM's pages) and the derivatives
    used (per rad), in DATCOM's column names."""
    u = UNIT_LABELS[taken.units]
    f, g = taken.flight, taken.geometry
    converted = (f" (converted from the results' {taken.source_units})"
                 if taken.source_units != taken.units else "")
    flight = (f"flight used: MACH {taken.mach:.3f}, V = {f.airspeed:.5g} {u['velocity']}, "
              f"P = {taken.pressure:.5g} {u['pressure']}, T = {taken.temperature:.5g} "
              f"{u['temperature']}, rho = {f.density:.5g} {u['density']}, "
              f"g = {f.gravity:.5g} {u['gravity']}{converted}")
    reference = (f"reference used: S = {g.area:.5g} {u['area']}, cbar = {g.chord:.5g} {u['length']}, "
                 f"b = {g.span:.5g} {u['length']}")
    names = REQUIRED + ("CD_alpha",)
    cells = [f"{n} = {taken.values[n]:.5g}" for n in names]
    return "\n".join([flight, reference, "derivatives used (per rad): " + ", ".join(cells)]) + "\n"
