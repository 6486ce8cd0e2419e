"""Lifting-surface planforms: straight-tapered, cranked and double-delta.

The quantities are those Digital DATCOM derives from the planform namelists
(WGPLNF, HTPLNF, VTPLNF, VFPLNF) in its routine WTGEOM (lkampoli/DATCOM,
DIGITAL/datcom.f), with the same definitions, so that the methods built on
them reproduce the Fortran's numbers. All lengths are in the model's unit
[ft], areas [ft^2], angles [deg].

Conventions (USAF DATCOM §2.2.2, and the User's Manual, WGPLNF):

* ``SSPN`` is the theoretical semi-span (from the plane of symmetry),
  ``SSPNE`` the exposed semi-span (from the body side), ``SSPNOP`` the
  outboard-panel semi-span of a cranked or double-delta planform; ``CHRDR``
  the theoretical root chord, ``CHRDBP`` the chord at the break,
  ``CHRDTP`` the tip chord. ``SAVSI``/``SAVSO`` are the inboard/outboard
  sweep angles at the chord fraction ``CHSTAT``.
* "Theoretical" quantities extend the inboard panel to the plane of
  symmetry; "exposed" quantities start at the exposed root, whose chord is
  the theoretical chord at ``SSPN - SSPNE``.
* Areas and aspect ratios of a horizontal surface count both halves. A
  vertical surface (``vertical=True``) is one panel: the Fortran halves the
  areas and aspect ratios it computed for a mirrored pair (M02O02) and adds
  ``ZV`` to the spanwise centroid distances, which ours leaves to the
  caller.

Without ``SSPNOP`` the Fortran sets the break chord to the tip chord
(WTGEOM); the outboard panel then has no area.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Mapping

from datcom_py.errors import CaseInputError

#: Panel kinds in the order of the namelist variable TYPE (1., 2., 3., 4.).
KINDS = ("straight", "double-delta", "cranked", "curved")

# Chord fractions at which the Fortran stores sweep angles (WTGEOM, DATA FN).
LEADING_EDGE, QUARTER_CHORD, HALF_CHORD, TRAILING_EDGE = 0.0, 0.25, 0.5, 1.0


@dataclass(frozen=True)
class Planform:
    """One lifting surface, as given by a planform namelist.

    Build it with :meth:`from_namelist`. The derived properties mirror the
    WTGEOM array elements; each property's docstring names the element
    (``A(k)``) it reproduces.
    """

    chord_root: float
    chord_tip: float
    semi_span: float
    semi_span_exposed: float
    sweep_inboard_deg: float = 0.0
    sweep_station: float = 0.0
    chord_break: float | None = None
    semi_span_outboard: float | None = None
    sweep_outboard_deg: float = 0.0
    twist_deg: float = 0.0
    dihedral_inboard_deg: float = 0.0
    dihedral_outboard_deg: float = 0.0
    kind: str = "straight"
    vertical: bool = False
    semi_span_dihedral_break: float = 0.0  # SSPNDD: where DHDADO takes over (0: uniform)

    def __post_init__(self) -> None:
        if self.kind not in KINDS:
            raise ValueError(f"planform kind must be one of {KINDS}, not {self.kind!r}")
        if self.chord_root <= 0 or self.semi_span <= 0:
            raise CaseInputError("planform needs a positive root chord and semi-span")
        if not 0 < self.semi_span_exposed <= self.semi_span * (1 + 1e-9):
            raise CaseInputError("exposed semi-span must lie in (0, semi-span]")
        if (self.chord_break is None) != (self.semi_span_outboard is None):
            raise CaseInputError("a planform with an outboard panel needs both CHRDBP and SSPNOP")
        if self.kind in ("cranked", "double-delta") and self.semi_span_outboard is None:
            raise CaseInputError(f"a {self.kind} planform needs CHRDBP and SSPNOP")

    # ------------------------------------------------------------------ input
    @classmethod
    def from_namelist(
        cls, values: Mapping[str, object], *, body_radius: float = 0.0, vertical: bool = False
    ) -> "Planform":
        """A planform from a WGPLNF/HTPLNF/VTPLNF/VFPLNF namelist.

        ``values`` maps the namelist's variable names to numbers (lengths in
        the model's unit). When ``SSPNE`` is absent the exposed semi-span is
        ``SSPN - body_radius`` (the body radius at the surface, DATCOM
        §2.2.2); without a body it equals ``SSPN``.
        Reference: User's Manual AFFDL-TR-79-3032 Vol. I, namelist WGPLNF.
        """

        def get(name: str, default=None):
            value = values.get(name, default)
            if isinstance(value, tuple):
                value = value[0] if value else default
            if value is None or (isinstance(value, float) and math.isnan(value)):
                return default
            return float(value)

        for name in ("CHRDR", "CHRDTP", "SSPN"):
            if get(name) is None:
                raise CaseInputError(f"planform namelist lacks {name}")
        # An absent TYPE reads as DATCOM's "unused" (about zero): straight.
        type_code = max(1, int(round(get("TYPE", 1.0))))
        if type_code > len(KINDS):
            raise CaseInputError(f"planform TYPE must be 1, 2, 3 or 4, not {type_code}")
        kind = KINDS[type_code - 1]
        semi_span = get("SSPN")
        # WTGEOM: SSPNOP below ten times "unused" (so 0 too) means one panel.
        outboard = get("SSPNOP")
        if outboard is not None and outboard < 1e-29:
            outboard = None
        exposed = get("SSPNE", semi_span - body_radius)
        return cls(
            chord_root=get("CHRDR"),
            chord_tip=get("CHRDTP"),
            semi_span=semi_span,
            semi_span_exposed=exposed,
            sweep_inboard_deg=get("SAVSI", 0.0),
            sweep_station=get("CHSTAT", 0.0),
            chord_break=get("CHRDBP") if outboard is not None else None,
            semi_span_outboard=outboard,
            sweep_outboard_deg=get("SAVSO", 0.0),
            twist_deg=get("TWISTA", 0.0),
            dihedral_inboard_deg=get("DHDADI", 0.0),
            dihedral_outboard_deg=get("DHDADO", get("DHDADI", 0.0)),
            kind=kind,
            vertical=vertical,
            semi_span_dihedral_break=get("SSPNDD", 0.0),
        )

    # ------------------------------------------------------- panel spans/chords
    @property
    def has_outboard_panel(self) -> bool:
        """True when SSPNOP is given: WTGEOM then treats the surface as two
        panels whatever TYPE says (TYPE only selects the lift methods)."""
        return self.semi_span_outboard is not None

    @property
    def _sspnop(self) -> float:
        return self.semi_span_outboard if self.has_outboard_panel else 0.0

    @property
    def _chrdbp(self) -> float:
        return self.chord_break if self.has_outboard_panel else self.chord_tip

    @property
    def span_inboard(self) -> float:
        """Theoretical inboard-panel semi-span, A(21) = SSPN - SSPNOP."""
        return self.semi_span - self._sspnop

    @property
    def span_inboard_exposed(self) -> float:
        """Exposed inboard-panel semi-span, A(23) = SSPNE - SSPNOP."""
        return self.semi_span_exposed - self._sspnop

    @property
    def taper_inboard(self) -> float:
        """Theoretical inboard taper CHRDBP/CHRDR, A(25)."""
        return self._chrdbp / self.chord_root

    @property
    def chord_root_exposed(self) -> float:
        """Chord at the exposed root, A(10)."""
        fraction = self.span_inboard_exposed / self.span_inboard  # A(19)
        return self.chord_root * (self.taper_inboard + (1.0 - self.taper_inboard) * fraction)

    @property
    def taper_inboard_exposed(self) -> float:
        """Exposed inboard taper CHRDBP/c_root,exposed, A(26)."""
        return self._chrdbp / self.chord_root_exposed

    @property
    def taper_outboard(self) -> float:
        """Outboard-panel taper CHRDTP/CHRDBP, A(28) (1 without a break)."""
        return self.chord_tip / self._chrdbp if self._chrdbp != 0 else 1.0

    @property
    def taper_exposed(self) -> float:
        """Exposed taper ratio c_tip/c_root,exposed, A(27)."""
        return self.taper_inboard_exposed * self.taper_outboard

    @property
    def taper(self) -> float:
        """Theoretical taper ratio CHRDTP/CHRDR, A(118)."""
        return self.chord_tip / self.chord_root

    # ------------------------------------------------------------------ areas
    def _half(self, value: float) -> float:
        return value / 2.0 if self.vertical else value

    @property
    def _area_inboard_exposed_pair(self) -> float:
        return (self.chord_root_exposed + self._chrdbp) * self.span_inboard_exposed  # A(1)

    @property
    def _area_outboard_pair(self) -> float:
        return (self._chrdbp + self.chord_tip) * self._sspnop  # A(2)

    @property
    def _area_inboard_pair(self) -> float:
        return (self.chord_root + self._chrdbp) * self.span_inboard  # A(119)

    @property
    def area_inboard_exposed(self) -> float:
        """Exposed inboard-panel area, A(1)."""
        return self._half(self._area_inboard_exposed_pair)

    @property
    def area_outboard(self) -> float:
        """Outboard-panel area, A(2)."""
        return self._half(self._area_outboard_pair)

    @property
    def area_exposed(self) -> float:
        """Exposed area, A(3)."""
        return self._half(self._area_inboard_exposed_pair + self._area_outboard_pair)

    @property
    def area_inboard(self) -> float:
        """Theoretical inboard-panel area, A(119)."""
        return self._half(self._area_inboard_pair)

    @property
    def area(self) -> float:
        """Theoretical (total) area, A(4)."""
        return self._half(self._area_inboard_pair + self._area_outboard_pair)

    # ---------------------------------------------------------- aspect ratios
    @staticmethod
    def _ar(semi_span: float, pair_area: float) -> float:
        return 4.0 * semi_span**2 / pair_area if pair_area else 0.0

    @property
    def aspect_ratio_inboard_exposed(self) -> float:
        """A(5) = 4 (SSPNE-SSPNOP)^2 / A(1)."""
        return self._half(self._ar(self.span_inboard_exposed, self._area_inboard_exposed_pair))

    @property
    def aspect_ratio_outboard(self) -> float:
        """A(6) = 4 SSPNOP^2 / A(2) (1 without an outboard panel, as WTGEOM)."""
        if not self.has_outboard_panel:
            return self._half(1.0)
        return self._half(self._ar(self._sspnop, self._area_outboard_pair))

    @property
    def aspect_ratio_exposed(self) -> float:
        """A(7) = 4 SSPNE^2 / A(3)."""
        pair = self._area_inboard_exposed_pair + self._area_outboard_pair
        return self._half(self._ar(self.semi_span_exposed, pair))

    @property
    def aspect_ratio(self) -> float:
        """Theoretical aspect ratio, A(120) = 4 SSPN^2 / A(4)."""
        pair = self._area_inboard_pair + self._area_outboard_pair
        return self._half(self._ar(self.semi_span, pair))

    @property
    def aspect_ratio_inboard(self) -> float:
        """Theoretical inboard-panel aspect ratio, A(163)."""
        return self._half(self._ar(self.span_inboard, self._area_inboard_pair))

    # ----------------------------------------------------------------- sweeps
    def tan_sweep(self, fraction: float, panel: str = "inboard") -> float:
        """Tangent of the sweep of the ``fraction`` chord line of a panel.

        tan L_n = tan L_m + 4 (m - n) (1 - l) / (A (1 + l)), with m = CHSTAT,
        l and A the panel's (exposed) taper and aspect ratio: USAF DATCOM
        §2.2.2, Eq. 2.2.2-a; WTGEOM (CI, CO) for the inboard/outboard panel.
        """
        if panel == "inboard":
            taper, ar = self.taper_inboard_exposed, 4.0 * self.span_inboard_exposed**2 / self._area_inboard_exposed_pair
            tan_m = math.tan(math.radians(self.sweep_inboard_deg))
        elif panel == "outboard":
            if not self.has_outboard_panel:
                return 0.0
            taper, ar = self.taper_outboard, 4.0 * self._sspnop**2 / self._area_outboard_pair
            tan_m = math.tan(math.radians(self.sweep_outboard_deg))
        else:
            raise ValueError(f"panel must be 'inboard' or 'outboard', not {panel!r}")
        slope = 4.0 * (1.0 - taper) / (ar * (1.0 + taper))  # Eq. 2.2.2-a
        return slope * (self.sweep_station - fraction) + tan_m

    def sweep_deg(self, fraction: float, panel: str = "exposed") -> float:
        """Sweep angle [deg] of the ``fraction`` chord line.

        ``panel="exposed"`` is the Fortran's effective sweep of the whole
        exposed surface (WTGEOM elements A(34)... for n = 0, .25, .5, 1): the
        inboard panel's for a straight-tapered surface, otherwise the angle
        whose cosine is the area-weighted mean of the panels' cosines (never
        negative: ANGLES entry 4 returns the principal value).
        """
        if panel in ("inboard", "outboard"):
            return math.degrees(math.atan(self.tan_sweep(fraction, panel)))
        if panel != "exposed":
            raise ValueError(f"panel must be 'exposed', 'inboard' or 'outboard', not {panel!r}")
        inboard = math.atan(self.tan_sweep(fraction, "inboard"))
        if not self.has_outboard_panel:
            return math.degrees(inboard)
        outboard = math.atan(self.tan_sweep(fraction, "outboard"))
        a1, a2 = self._area_inboard_exposed_pair, self._area_outboard_pair
        mean_cos = (a1 * math.cos(inboard) + a2 * math.cos(outboard)) / (a1 + a2)
        return math.degrees(math.acos(min(1.0, mean_cos)))

    def sweep_theoretical_deg(self, fraction: float = QUARTER_CHORD) -> float:
        """Sweep of the theoretical surface as AXPRNT prints it: the inboard
        panel's for a straight-tapered surface, otherwise the angle whose
        cosine is the theoretical-area-weighted mean of the panels' cosines."""
        if not self.has_outboard_panel:
            return self.sweep_deg(fraction)
        c_in = math.cos(math.atan(self.tan_sweep(fraction, "inboard")))
        c_out = math.cos(math.atan(self.tan_sweep(fraction, "outboard")))
        a_in, a_out = self._area_inboard_pair, self._area_outboard_pair
        return math.degrees(math.acos((a_in * c_in + a_out * c_out) / (a_in + a_out)))

    def auxiliary_sweep_deg(self) -> float:
        """The quarter-chord sweep AXPRNT prints on the TOTAL THEORITICAL row.

        It is :meth:`sweep_theoretical_deg` for a horizontal surface.
        ERRATA (AXPRNT, and its ARCCOS function): the inboard area it weights
        with is never halved for a vertical surface while the total is, so the
        "cosine" exceeds 1 and ARCCOS returns ln(x + sqrt(x^2 - 1)), i.e.
        arccosh. Reproduced here for parity of the printed page only.
        """
        c_in = math.cos(math.atan(self.tan_sweep(QUARTER_CHORD, "inboard")))
        c_out = math.cos(math.atan(self.tan_sweep(QUARTER_CHORD, "outboard")))
        x = (self._area_inboard_pair * c_in + self.area_outboard * c_out) / self.area
        angle = math.acosh(x) if abs(x) > 1.0 else math.acos(x)
        return math.degrees(angle)

    # -------------------------------------------------- mean aerodynamic chord
    @staticmethod
    def _mac(root: float, taper: float) -> float:
        return 2.0 * root * (1.0 + taper + taper**2) / (3.0 * (1.0 + taper))

    @staticmethod
    def _ybar(span: float, taper: float) -> float:
        return span * (1.0 + 2.0 * taper) / (3.0 * (1.0 + taper))

    @property
    def mac_inboard_exposed(self) -> float:
        """A(15)."""
        return self._mac(self.chord_root_exposed, self.taper_inboard_exposed)

    @property
    def mac_outboard(self) -> float:
        """A(17)."""
        return self._mac(self._chrdbp, self.taper_outboard)

    @property
    def mac_inboard(self) -> float:
        """Theoretical inboard-panel MAC, A(121)."""
        return self._mac(self.chord_root, self.taper_inboard)

    @property
    def mac_exposed(self) -> float:
        """Exposed MAC, area-weighted over the panels, A(16)."""
        a1, a2 = self._area_inboard_exposed_pair, self._area_outboard_pair
        return (a1 * self.mac_inboard_exposed + a2 * self.mac_outboard) / (a1 + a2)

    @property
    def mac(self) -> float:
        """Theoretical MAC, area-weighted over the panels, A(122)."""
        a1, a2 = self._area_inboard_pair, self._area_outboard_pair
        return (a1 * self.mac_inboard + a2 * self.mac_outboard) / (a1 + a2)

    @property
    def y_mac_inboard(self) -> float:
        """Spanwise MAC station of the theoretical inboard panel from the
        plane of symmetry, A(130)."""
        return self._ybar(self.span_inboard, self.taper_inboard)

    @property
    def y_mac_inboard_exposed(self) -> float:
        """Spanwise MAC station of the exposed inboard panel from the exposed
        root, A(32)."""
        return self._ybar(self.span_inboard_exposed, self.taper_inboard_exposed)

    @property
    def y_mac_outboard(self) -> float:
        """Spanwise MAC station of the outboard panel from the exposed root,
        A(33) (the break at SSPNE - SSPNOP from it)."""
        return self._ybar(self._sspnop, self.taper_outboard) + self.span_inboard_exposed

    @property
    def y_mac_exposed(self) -> float:
        """Spanwise MAC station from the exposed root, A(31)."""
        a1, a2 = self._area_inboard_exposed_pair, self._area_outboard_pair
        y_in = self._ybar(self.span_inboard_exposed, self.taper_inboard_exposed)  # A(32)
        y_out = self._ybar(self._sspnop, self.taper_outboard) + self.span_inboard_exposed  # A(33)
        return (a1 * y_in + a2 * y_out) / (a1 + a2)

    @property
    def y_mac(self) -> float:
        """Spanwise MAC station from the plane of symmetry, A(136)."""
        a1, a2 = self._area_inboard_pair, self._area_outboard_pair
        y_in = self._ybar(self.span_inboard, self.taper_inboard)  # A(130)
        y_out = self._ybar(self._sspnop, self.taper_outboard) + self.span_inboard if a2 else 0.0
        return (a1 * y_in + a2 * y_out) / (a1 + a2)

    @property
    def x_mac_leading_edge(self) -> float:
        """Leading edge of the theoretical MAC aft of the theoretical apex,
        A(195): the area-weighted panel MAC leading edges."""
        a1, a2 = self._area_inboard_pair, self._area_outboard_pair
        t_in, t_out = self.tan_sweep(LEADING_EDGE, "inboard"), self.tan_sweep(LEADING_EDGE, "outboard")
        y_in = self._ybar(self.span_inboard, self.taper_inboard)
        y_out = self._ybar(self._sspnop, self.taper_outboard) + self.span_inboard if a2 else 0.0
        x_out = self.span_inboard * t_in + (y_out - self.span_inboard) * t_out
        return (a1 * y_in * t_in + a2 * x_out) / (a1 + a2)

    @property
    def x_mac_quarter_chord(self) -> float:
        """Quarter chord of the theoretical MAC aft of the apex, A(161)."""
        return self.mac / 4.0 + self.x_mac_leading_edge

    @property
    def x_mac_exposed(self) -> float:
        """A(30): MAC half chord... as WTGEOM forms it: half the exposed MAC
        plus the area-weighted exposed panel MAC leading edges, aft of the
        exposed root's leading edge."""
        a1, a2 = self._area_inboard_exposed_pair, self._area_outboard_pair
        t_in, t_out = self.tan_sweep(LEADING_EDGE, "inboard"), self.tan_sweep(LEADING_EDGE, "outboard")
        y_in = self._ybar(self.span_inboard_exposed, self.taper_inboard_exposed)
        y_out = self._ybar(self._sspnop, self.taper_outboard) + self.span_inboard_exposed
        inner = a1 * y_in * t_in
        outer = a2 * (self.span_inboard_exposed * t_in + (y_out - self.span_inboard_exposed) * t_out)
        return self.mac_exposed / 2.0 + (inner + outer) / (a1 + a2)

    @property
    def x_mac_exposed_quarter_chord(self) -> float:
        """Quarter chord of the exposed MAC aft of the theoretical apex, as
        the auxiliary page prints it less XW (AXPRNT, TOTAL EXPOSED)."""
        offset = (self.span_inboard - self.span_inboard_exposed) * math.tan(
            math.radians(self.sweep_deg(LEADING_EDGE))
        )
        return self.x_mac_exposed + offset - 0.25 * self.mac_exposed

    @property
    def length_exposed(self) -> float:
        """Streamwise extent of the exposed surface, A(29)."""
        t_le_in, t_le_out = self.tan_sweep(LEADING_EDGE, "inboard"), self.tan_sweep(LEADING_EDGE, "outboard")
        t_te_in, t_te_out = self.tan_sweep(TRAILING_EDGE, "inboard"), self.tan_sweep(TRAILING_EDGE, "outboard")
        le_break = self.span_inboard_exposed * t_le_in
        le_tip = self._sspnop * t_le_out + le_break
        te_break = self.span_inboard_exposed * t_te_in
        te_tip = self._sspnop * t_te_out + te_break
        return self.chord_root_exposed + max(0.0, te_tip, te_break) - min(0.0, le_tip, le_break)

    @property
    def outboard_extended(self) -> tuple[float, float, float, float]:
        """The outboard panel extended inboard to mid exposed-inboard span,
        as WTGEOM forms it for the two-panel methods: (semi-span A(165),
        root chord A(166), area of both halves A(167), aspect ratio A(168))."""
        if not self.has_outboard_panel:
            raise ValueError("the planform has no outboard panel")
        span = self.span_inboard_exposed / 2.0 + self._sspnop
        root = self.chord_tip + span * (self._chrdbp - self.chord_tip) / self._sspnop
        area = (root + self.chord_tip) * span
        return span, root, area, 4.0 * span**2 / area
