"""Body of revolution (or of given cross sections) from the ``$BODY`` namelist.

The deck gives NX stations X with radii R, or areas S, or R, S and
perimeters P together (ELLIP makes a circular input elliptical). What the
Fortran derives before any method runs is reproduced here: the missing
section properties, and the integral properties the body methods use
(length, maximum section, base, wetted area, volume, planform area and its
centroid, fineness ratio).

Reference: Digital DATCOM User's Manual (AFFDL-TR-79-3032 Vol. I), namelist
BODY; the input completion rules are those of Digital DATCOM's INPUT
routine (lkampoli/DATCOM ``DIGITAL/datcom.f``): R only gives
S = pi R^2 ELLIP, P = 2 pi R sqrt((ELLIP^2+1)/2), R <- R sqrt(ELLIP);
S only gives R = sqrt(S/pi), P = 2 pi sqrt(S/ELLIP (ELLIP^2+1)/2/pi);
R, S and P together keep S and P and scale R by sqrt(ELLIP). Lengths in
feet, areas in ft^2, volume in ft^3.

Besides the double-precision stations, the body keeps the stations and
radii as the Fortran holds them (``x_single``, ``r_single``: REAL*4 as its
reader TODEC builds each deck constant, scaled by CONV and shifted to the
nose in single precision), for the methods whose printed digits depend on
single-precision round-off (``body_hypersonic``).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import Mapping

import numpy as np

from datcom_py.charts.fortran_tables import trapezoid
from datcom_py.errors import CaseInputError, NoMethod
from datcom_py.geometry.stations import cone_frustum_volume, resample


def _given(values: Mapping, name: str, count: int) -> np.ndarray | None:
    raw = values.get(name)
    if raw is None:
        return None
    seq = tuple(raw) if isinstance(raw, (tuple, list)) else (raw,)
    seq = tuple(float(v) for v in seq[:count])
    if not seq or math.isnan(seq[0]):
        return None
    if len(seq) < count or any(math.isnan(v) for v in seq):
        given = sum(not math.isnan(v) for v in seq)
        if name in ("ZU", "ZL"):  # the deck check only warns: the Fortran computes it
            raise NoMethod(f"$BODY {name} gives {given} of the NX={count} stations",
                           "the Fortran computes with its unused value at the stations not "
                           "given; datcom-py's body does not take a partial ZU, ZL yet", "4.2")
        raise CaseInputError(f"$BODY {name} gives {given} of the NX={count} stations")
    return np.asarray(seq, dtype=float)


def fortran_real(literal: str) -> np.float32:
    """The REAL*4 value Digital DATCOM's namelist reader gives a deck
    constant [TODEC, lkampoli/DATCOM ``DIGITAL/datcom.f``].

    TODEC does not round the decimal text to the nearest single: it reads
    the digits left of the point (L) and right of it (F, n digits) as
    integers and forms SIGN*(FLOAT(L) + FLOAT(F)*10.**(-n)) * 10.**(E) in
    single precision, each operation rounded; 10.**(-n) is 1/10**n. So
    "2.59" gives 2 + 59*0.01f and "2.590" gives 2 + 590*0.001f, which can
    differ in the last bit. Exact for n and |E| up to 10 (10**n is exact
    in REAL*4 there); the Fortran's INTEGER*4 digit counters overflow
    beyond 9 digits, which this does not reproduce.
    """
    f32 = np.float32
    text = literal.strip().upper().replace("D", "E")
    sign = f32(-1.0) if text.startswith("-") else f32(1.0)
    mantissa, _, exponent = text.lstrip("+-").partition("E")
    whole, _, fraction = mantissa.partition(".")
    value = f32(int(whole or "0"))
    if fraction:
        tenth = f32(1.0) / f32(10 ** len(fraction))
        value = f32(value + f32(f32(int(fraction)) * tenth))
    power = int(exponent or "0")
    scale = f32(10.0 ** abs(power)) if power >= 0 else f32(1.0) / f32(10.0 ** -power)
    return f32(f32(sign * value) * scale)


def _single(values: Mapping, name: str, count: int) -> np.ndarray | None:
    """REAL*4 values of a $BODY array as the Fortran's reader holds them.

    TODEC of each constant's deck text when the deck reader kept it (an
    element with a ``literal`` attribute); else of the shortest decimal
    form of the value, which is the deck's constant whenever the deck
    writes it without trailing zeros ("2.590" and "2.59" can differ by a
    bit). A value with more digits than a deck constant (one the reader
    converted from DIM IN/M/CM) is rounded to the nearest single: the
    Fortran's own CONV product (X*SCALE/XL in REAL*4) is not recoverable
    from it.
    """
    raw = values.get(name)
    if raw is None:
        return None
    seq = tuple(raw) if isinstance(raw, (tuple, list)) else (raw,)
    return np.asarray([_single_value(v) for v in seq[:count]], dtype=np.float32)


def _single_value(v) -> np.float32:
    literal = getattr(v, "literal", None)
    if literal is not None:
        return fortran_real(str(literal))
    text = repr(float(v))
    digits = text.split("e")[0].replace("-", "").replace(".", "").strip("0")
    return fortran_real(text) if len(digits) <= 9 else np.float32(v)


def _scalar(values: Mapping, name: str, default: float) -> float:
    v = values.get(name)
    if v is None or (isinstance(v, float) and math.isnan(v)):
        return default
    return float(v)


@dataclass(frozen=True)
class BodyGeometry:
    """Stations ``x`` [ft] with radius ``r`` [ft], area ``s`` [ft^2] and
    perimeter ``p`` [ft]; ``zu``/``zl`` upper/lower contour [ft] or None
    (axisymmetric). ``bnose``/``btail`` 1 conical, 2 ogive (btail None: no
    afterbody shape given); ``bln``/``bla`` nose/afterbody lengths [ft]
    (None when not given); ``method`` 1 DATCOM, 2 Jorgensen; ``ellip``
    height/width of an elliptical body. ``x`` is measured from the nose:
    the deck's first station ``nose_x`` is subtracted, as the Fortran's
    CONV does (it moves XCG, XW, XH, XV by the same amount; ``body_alone``
    takes XCG in deck coordinates and does that itself). ``x_single`` /
    ``r_single``: the same stations and radii in REAL*4 as the Fortran
    holds them (``fortran_real``; None for a body built directly, whose
    methods then round ``x``/``r``).
    """

    x: np.ndarray = field(repr=False)
    r: np.ndarray = field(repr=False)
    s: np.ndarray = field(repr=False)
    p: np.ndarray = field(repr=False)
    zu: np.ndarray | None = field(default=None, repr=False)
    zl: np.ndarray | None = field(default=None, repr=False)
    bnose: float = 2.0
    btail: float | None = None
    bln: float | None = None
    bla: float | None = None
    ds: float = 0.0
    itype: float = 2.0
    method: float = 1.0
    ellip: float = 1.0
    nose_x: float = 0.0
    x_single: np.ndarray | None = field(default=None, repr=False)
    r_single: np.ndarray | None = field(default=None, repr=False)

    @classmethod
    def from_namelist(cls, values: Mapping) -> "BodyGeometry":
        """Build from ``Case.namelists["BODY"]`` (lengths already in feet)."""
        if "NX" not in values:
            raise CaseInputError("$BODY needs NX, the number of stations")
        nx = int(float(values["NX"]) + 0.5)
        if nx < 2:
            raise CaseInputError(f"$BODY NX={nx}: a body needs at least two stations")
        x = _given(values, "X", nx)
        if x is None:
            raise CaseInputError("$BODY needs the stations X")
        if np.any(np.diff(x) < 0.0):
            raise CaseInputError("$BODY stations X must not decrease")
        nose_x = float(x[0]) if abs(x[0]) > 1.0e-30 else 0.0
        x = x - nose_x
        ellip = _scalar(values, "ELLIP", 1.0)
        ellip = 1.0 if ellip == 0.0 else ellip
        r, s, p = (_given(values, k, nx) for k in ("R", "S", "P"))
        radii_given = r is not None
        r, s, p = _complete_sections(r, s, p, ellip)
        x_single, r_single = _single_stations(values, nx, radii_given, ellip)
        opt = {k: values.get(k) for k in ("BTAIL", "BLN", "BLA")}
        return cls(
            x_single=x_single, r_single=r_single,
            x=x, r=r, s=s, p=p,
            zu=_given(values, "ZU", nx), zl=_given(values, "ZL", nx),
            bnose=_scalar(values, "BNOSE", 2.0),
            btail=None if opt["BTAIL"] is None else float(opt["BTAIL"]),
            bln=None if opt["BLN"] is None else float(opt["BLN"]),
            bla=None if opt["BLA"] is None else float(opt["BLA"]),
            ds=_scalar(values, "DS", 0.0),
            itype=_scalar(values, "ITYPE", 2.0),
            method=1.0 if _scalar(values, "METHOD", 1.0) <= 1.5 else 2.0,
            ellip=ellip,
            nose_x=nose_x,
        )

    # --- integral properties -------------------------------------------------
    @property
    def nx(self) -> int:
        return len(self.x)

    @property
    def length(self) -> float:
        """Body length [ft]: the last station."""
        return float(self.x[-1])

    @property
    def max_area_station(self) -> tuple[float, float, int]:
        """(x, S, index) of the first station of largest area [GETMAX]."""
        i = int(np.argmax(self.s))
        return float(self.x[i]), float(self.s[i]), i

    @property
    def max_area(self) -> float:
        return self.max_area_station[1]

    @property
    def base_area(self) -> float:
        """Area of the last section [ft^2]."""
        return float(self.s[-1])

    @property
    def max_diameter(self) -> float:
        """Diameter of the circle of the largest section's area [ft]."""
        return math.sqrt(self.max_area * 4.0 / math.pi)

    @property
    def fineness_ratio(self) -> float:
        """Length over the equivalent maximum diameter [-]."""
        return self.length / self.max_diameter

    @property
    def wetted_area(self) -> float:
        """Perimeter integrated over the length [ft^2], on the Fortran's 20
        equally spaced stations (BD(93) of BODYRT)."""
        xe, pe, _ = resample(self.x, self.p)
        return trapezoid(pe, xe)

    @property
    def equivalent_radius(self) -> np.ndarray:
        """Radius of the circle of each section's area [ft]."""
        return np.sqrt(self.s / math.pi)

    @property
    def volume(self) -> float:
        """Volume of the equivalent body as cone frustums [ft^3]."""
        return cone_frustum_volume(self.equivalent_radius, self.x)

    @property
    def planform_area(self) -> float:
        """Projected planform area of the equivalent body [ft^2]."""
        return 2.0 * trapezoid(self.equivalent_radius, self.x)

    @property
    def planform_centroid(self) -> float:
        """Station of the planform area's centroid [ft]."""
        req = self.equivalent_radius
        return 2.0 * trapezoid(req * self.x, self.x) / self.planform_area

    @property
    def tail_length(self) -> float:
        """Boattail/flare length [ft]: what is left behind the nose and the
        afterbody when BTAIL gives a tail shape (1 cone, 2 ogive), else 0."""
        if self.btail not in (1.0, 2.0):
            return 0.0
        return self.length - (self.bln or 0.0) - (self.bla or 0.0)

    @property
    def depth(self) -> np.ndarray | None:
        """Body depth ZU - ZL at each station [ft] (None if axisymmetric)."""
        return None if not self.cambered else self.zu - self.zl

    @property
    def camber(self) -> np.ndarray | None:
        """Mid-contour (ZU+ZL)/2 measured from the straight line joining its
        two ends [ft] (the camber line BODOPT integrates), None if
        axisymmetric."""
        if not self.cambered:
            return None
        mid = 0.5 * (self.zu + self.zl)
        chord = mid[0] + (mid[-1] - mid[0]) * (self.x - self.x[0]) / (self.x[-1] - self.x[0])
        return mid - chord

    @property
    def cambered(self) -> bool:
        """True when ZU and ZL describe the body (the asymmetric method)."""
        return self.zu is not None and self.zl is not None


def _single_stations(values: Mapping, nx: int, radii_given: bool, ellip: float):
    """(X, R) in REAL*4 as the Fortran's methods see them: X shifted to the
    nose in single precision (CONV: X(I) = X(I) - X(1)), R as read and
    scaled by SQRT(ELLIP), or SQRT(S/PI) when only areas are given
    (INPUT), PI being the Fortran's 4.*ATAN(1.)."""
    f32 = np.float32
    x = _single(values, "X", nx)
    if abs(float(x[0])) > 1.0e-30:
        x = (x - x[0]).astype(f32)
    if radii_given:
        r = _single(values, "R", nx)
        if ellip != 1.0:
            r = (r * np.sqrt(f32(ellip))).astype(f32)
    else:
        pi = f32(4.0) * np.arctan(f32(1.0))
        r = np.sqrt(_single(values, "S", nx) / pi).astype(f32)
    return x, r


def _complete_sections(r, s, p, ellip: float):
    if r is not None and s is None and p is None:
        s = math.pi * r ** 2 * ellip
        p = 2.0 * math.pi * r * math.sqrt((ellip ** 2 + 1.0) / 2.0)
        return r * math.sqrt(ellip), s, p
    if s is not None and r is None and p is None:
        r = np.sqrt(s / math.pi)
        p = 2.0 * math.pi * np.sqrt((s / ellip) * (ellip ** 2 + 1.0) / 2.0 / math.pi)
        return r, s, p
    if r is not None and s is not None and p is not None:
        return r * math.sqrt(ellip), s, p
    raise CaseInputError(
        "$BODY is not adequately defined: give X with R, or X with S, "
        "or X with R, S and P together"
    )
