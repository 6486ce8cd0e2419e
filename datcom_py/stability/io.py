"""Stability input files (TOML, read with ``tomllib``).

Layout (any consistent unit set; angles in degrees where a key ends in
``_deg``, derivatives per rad)::

    [geometry]  area, span, chord
    [mass]      weight or mass, ix, iy, iz, ixz
    [flight]    airspeed, density, gravity, dynamic_pressure (optional),
                alpha0_deg, gamma0_deg, axes = "stability" | "body",
                units = "ft" | "m" (optional: names the unit set for the
                printout; the numbers are used as given)
    [longitudinal]              LongitudinalCoefficients fields (cl, cd, ...)
    [longitudinal_dimensional]  or LongitudinalDimensional fields (xu, ...)
    [lateral]                   LateralCoefficients fields (cy_beta, ...)
    [lateral_dimensional]       or LateralDimensional fields (ybeta, ...,
                                primed = true when L', N' are given)
    [handling]  class = "I" | "II-C" | "II-L" | "III" | "IV",
                category = "A" | "B" | "C", n_alpha (optional) [g/rad]
    [root_locus] parameter = a field name of the derivative tables above,
                from, to, points

Unknown keys are errors, never ignored.
"""

from __future__ import annotations

import dataclasses
import math
import tomllib
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from datcom_py.stability import linear

SECTIONS = ("geometry", "mass", "flight", "longitudinal", "longitudinal_dimensional",
            "lateral", "lateral_dimensional", "handling", "root_locus", "source")


@dataclass(frozen=True)
class StabilityCase:
    """Everything one input file describes."""

    name: str
    geometry: linear.Geometry | None
    mass: linear.MassProperties
    flight: linear.FlightCondition
    axes: str
    longitudinal: linear.LongitudinalCoefficients | linear.LongitudinalDimensional | None
    lateral: linear.LateralCoefficients | linear.LateralDimensional | None
    airplane_class: str
    category: str
    n_alpha: float | None
    root_locus: dict[str, Any]
    units: str | None = None  # "FT" | "M" when known (labels the printout), else None

    def longitudinal_dimensional(self) -> linear.LongitudinalDimensional | None:
        if isinstance(self.longitudinal, linear.LongitudinalCoefficients):
            if self.axes != "stability":
                raise ValueError("non-dimensional longitudinal derivatives (lift, drag) are "
                                 "converted in stability axes: set axes = \"stability\" or give "
                                 "[longitudinal_dimensional] body-axis derivatives")
            return linear.longitudinal_dimensional(self.longitudinal, self._geometry(),
                                                   self.mass, self.flight)
        return self.longitudinal

    def lateral_dimensional(self) -> linear.LateralDimensional | None:
        if isinstance(self.lateral, linear.LateralCoefficients):
            return linear.lateral_dimensional(self.lateral, self._geometry(), self.mass, self.flight)
        return self.lateral

    def longitudinal_model(self, velocity_state: str = "u") -> linear.StateSpace | None:
        dim = self.longitudinal_dimensional()
        if dim is None:
            return None
        return linear.longitudinal_model(dim, self.flight, axes=self.axes,
                                         velocity_state=velocity_state)

    def lateral_model(self) -> linear.StateSpace | None:
        dim = self.lateral_dimensional()
        return None if dim is None else linear.lateral_model(dim, self.mass, self.flight, self.axes)

    def replace_derivative(self, name: str, value: float) -> "StabilityCase":
        """A copy with one derivative (a field of the longitudinal or lateral table) changed."""
        for attr in ("longitudinal", "lateral"):
            table = getattr(self, attr)
            if table is not None and name in {f.name for f in dataclasses.fields(table)}:
                return dataclasses.replace(self, **{attr: dataclasses.replace(table, **{name: value})})
        raise KeyError(f"no derivative named {name!r} in this case")

    def derivative(self, name: str) -> float:
        for table in (self.longitudinal, self.lateral):
            if table is not None and hasattr(table, name):
                return float(getattr(table, name))
        raise KeyError(f"no derivative named {name!r} in this case")

    def _geometry(self) -> linear.Geometry:
        if self.geometry is None:
            raise ValueError("non-dimensional derivatives need a [geometry] section")
        return self.geometry


def _table(cls: type, values: dict[str, Any], section: str) -> Any:
    names = {f.name for f in dataclasses.fields(cls)}
    unknown = sorted(set(values) - names)
    if unknown:
        raise ValueError(f"[{section}]: unknown key(s) {', '.join(unknown)}; "
                         f"valid: {', '.join(sorted(names))}")
    cleaned = {k: tuple(float(x) for x in v) if isinstance(v, list) else v
               for k, v in values.items()}
    return cls(**cleaned)


def _pick(section: dict[str, Any], name: str, keys: set[str]) -> None:
    unknown = sorted(set(section) - keys)
    if unknown:
        raise ValueError(f"[{name}]: unknown key(s) {', '.join(unknown)}; valid: {', '.join(sorted(keys))}")


def load(path: str | Path) -> StabilityCase:
    """Read a stability TOML file."""
    path = Path(path)
    data = tomllib.loads(path.read_text(encoding="utf-8"))
    unknown = sorted(set(data) - set(SECTIONS))
    if unknown:
        raise ValueError(f"{path}: unknown section(s) {', '.join(unknown)}")
    flight_in = dict(data["flight"])
    _pick(flight_in, "flight", {"airspeed", "density", "gravity", "dynamic_pressure",
                                "alpha0_deg", "gamma0_deg", "axes", "units"})
    units = str(flight_in["units"]).upper() if "units" in flight_in else None
    if units not in (None, "FT", "M"):
        raise ValueError(f"[flight] units must be 'ft' or 'm', not {flight_in['units']!r}")
    flight = linear.FlightCondition(
        airspeed=float(flight_in["airspeed"]), density=float(flight_in.get("density", 0.0)),
        gravity=float(flight_in["gravity"]), alpha0=math.radians(flight_in.get("alpha0_deg", 0.0)),
        gamma0=math.radians(flight_in.get("gamma0_deg", 0.0)),
        dynamic_pressure=flight_in.get("dynamic_pressure"))
    if flight.dynamic_pressure is None and flight.density <= 0.0:
        raise ValueError("[flight]: give density or dynamic_pressure")
    mass_in = dict(data["mass"])
    _pick(mass_in, "mass", {"weight", "mass", "ix", "iy", "iz", "ixz"})
    if "mass" not in mass_in and "weight" not in mass_in:
        raise ValueError("[mass]: give mass or weight")
    mass_value = mass_in["mass"] if "mass" in mass_in else mass_in["weight"] / flight.gravity
    mass = linear.MassProperties(mass=float(mass_value), ix=float(mass_in["ix"]),
                                 iy=float(mass_in["iy"]), iz=float(mass_in["iz"]),
                                 ixz=float(mass_in.get("ixz", 0.0)))
    geometry = None
    if "geometry" in data:
        _pick(data["geometry"], "geometry", {"area", "span", "chord"})
        geometry = linear.Geometry(**{k: float(v) for k, v in data["geometry"].items()})
    lon = _either(data, "longitudinal", linear.LongitudinalCoefficients, linear.LongitudinalDimensional)
    lat = _either(data, "lateral", linear.LateralCoefficients, linear.LateralDimensional)
    handling = dict(data.get("handling", {}))
    _pick(handling, "handling", {"class", "category", "n_alpha"})
    return StabilityCase(
        name=path.stem, geometry=geometry, mass=mass, flight=flight,
        axes=flight_in.get("axes", "stability"), longitudinal=lon, lateral=lat,
        airplane_class=str(handling.get("class", "I")), category=str(handling.get("category", "B")),
        n_alpha=handling.get("n_alpha"), root_locus=dict(data.get("root_locus", {})), units=units)


def _either(data: dict[str, Any], name: str, coefficients: type, dimensional: type) -> Any:
    if name in data and f"{name}_dimensional" in data:
        raise ValueError(f"give [{name}] or [{name}_dimensional], not both")
    if name in data:
        return _table(coefficients, data[name], name)
    if f"{name}_dimensional" in data:
        return _table(dimensional, data[f"{name}_dimensional"], f"{name}_dimensional")
    return None
