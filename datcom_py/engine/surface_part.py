"""The PART card's pages for the wing alone: the section's coordinates and,
per flight point, the planform auxiliary page.

Reference: the Fortran's section printout and routine AXPRNT (lkampoli/
DATCOM DIGITAL/datcom.f), layout checked with the Fortran on gen_wing decks
with a PART card (``fixtures/dcm/part_wing_*``): the section page lists the
upper and lower contour, mean line and thickness at the section stations;
the auxiliary page gives XCG relative to the leading edge of the
theoretical MAC [length] and the BASIC PLANFORM PROPERTIES rows (TOTAL
THEORITICAL, TOTAL EXPOSED: area, taper, aspect ratio, quarter-chord sweep
[deg], MAC, X(MAC) of its quarter chord, Y(MAC), and for the exposed
surface the zero-lift drag and the skin-friction coefficient of the point).
A cranked or double-delta surface has three more rows first (THEORITICAL
INBOARD, EXPOSED INBOARD, OUTBOARD, each panel's friction coefficient),
checked on ``fixtures/dcm/cranked/part_*``.
"""

from __future__ import annotations

import re

import numpy as np

from datcom_py.methods.classical.wing_drag import two_panel_skin_friction
from datcom_py.results import Block, Cell, Flag, Page

COORDINATE_COLUMNS = ("UPPER ABSCISSA", "UPPER ORDINATE", "LOWER ABSCISSA", "LOWER ORDINATE",
                      "X-FRACTION CHORD", "MEAN LINE", "THICKNESS")
PLANFORM_COLUMNS = ("AREA", "TAPER RATIO", "ASPECT RATIO", "QUARTER CHORD SWEEP", "MAC",
                    "QUARTER CHORD X(MAC)", "Y(MAC)", "ZERO LIFT DRAG", "FRICTION COEFFICIENT")


def section_name(section) -> str | None:
    """The name the Fortran prints over the coordinates (``NACA 63,1-012``
    for a 6-series subscript); None for a section without a designation."""
    if section.designation is None:
        return None
    return re.sub(r"\((\d)\)", r",\1", section.designation.label)


def coordinates_page(surface: str, section) -> Page:
    """The contour listing: titled with the section's name for a NACA card
    (PART), "USER DEFINED" for coordinates given in $WGSCHR (always)."""
    name = section_name(section)
    columns = (section.x_upper, section.y_upper, section.x_lower, section.y_lower, section.x,
               section.camber, 2.0 * np.asarray(section.half_thickness))
    rows = [tuple(Cell.number(float(c[i])) for c in columns) for i in range(len(section.x))]
    return Page(kind="section", configuration=surface, title="coordinates", notes=[name] if name else [],
                blocks=[Block("coordinates", COORDINATE_COLUMNS, rows)])


def _panel_rows(planform, xw: float, panel_cf) -> list[tuple]:
    """The THEORITICAL INBOARD, EXPOSED INBOARD and OUTBOARD rows of a
    two-panel surface, as AXPRNT forms them: X(MAC) of a panel's MAC
    quarter chord is XW + tan(L_LE) y(MAC) + MAC/4 with the panel's own
    leading-edge sweep. ERRATA (AXPRNT): the outboard panel's y(MAC) is
    taken from the exposed root (A(33)), both for Y(MAC) and in X(MAC),
    with the outboard leading-edge sweep over the whole distance; the
    exposed inboard panel's from the plane of symmetry. Reproduced for
    parity of the printed page."""
    tan_in, tan_out = planform.tan_sweep(0.0, "inboard"), planform.tan_sweep(0.0, "outboard")
    body_side = planform.semi_span - planform.semi_span_exposed
    y_exposed = planform.y_mac_inboard_exposed + body_side
    cf_in, cf_out = panel_cf if panel_cf is not None else (None, None)
    return [
        (planform.area_inboard, planform.taper_inboard, planform.aspect_ratio_inboard,
         planform.sweep_deg(0.25, "inboard"), planform.mac_inboard,
         xw + tan_in * planform.y_mac_inboard + 0.25 * planform.mac_inboard, planform.y_mac_inboard, None, None),
        (planform.area_inboard_exposed, planform.taper_inboard_exposed, planform.aspect_ratio_inboard_exposed,
         planform.sweep_deg(0.25, "inboard"), planform.mac_inboard_exposed,
         xw + tan_in * y_exposed + 0.25 * planform.mac_inboard_exposed, y_exposed, None, cf_in),
        (planform.area_outboard, planform.taper_outboard, planform.aspect_ratio_outboard,
         planform.sweep_deg(0.25, "outboard"), planform.mac_outboard,
         xw + tan_out * planform.y_mac_outboard + 0.25 * planform.mac_outboard, planform.y_mac_outboard, None, cf_out),
    ]


def _cell(value) -> Cell:
    if value is None:
        return Cell.marker(Flag.BLANK)
    if isinstance(value, Flag):
        return Cell.marker(value)
    return Cell.number(float(value))


def planform_page(planform, *, xw: float, xcg: float, cd0: float, cf: float, panel_cf=None, **common) -> Page:
    """The auxiliary page of one flight point (lengths [ft], areas [ft^2]).

    A cranked or double-delta surface (TYPE 2, 3) has the three panel rows
    first (``_panel_rows``; ``panel_cf`` the exposed inboard and outboard
    panels' friction coefficients) and its TOTAL EXPOSED friction
    coefficient prints NA: the Fortran has one Cf per panel only (AXPRNT
    is passed D(10), left unused by CDRAG's two-panel branch)."""
    two_panel = planform.kind in ("cranked", "double-delta")
    theoretical = (planform.area, planform.taper, planform.aspect_ratio, planform.auxiliary_sweep_deg(),
                   planform.mac, xw + planform.x_mac_quarter_chord, planform.y_mac, None, None)
    exposed = (planform.area_exposed, planform.taper_exposed, planform.aspect_ratio_exposed,
               planform.sweep_deg(0.25), planform.mac_exposed, xw + planform.x_mac_exposed_quarter_chord,
               planform.y_mac_exposed + planform.semi_span - planform.semi_span_exposed, cd0,
               Flag.NA if two_panel else cf)
    rows = (_panel_rows(planform, xw, panel_cf) if two_panel else []) + [theoretical, exposed]
    rows = [tuple(_cell(v) for v in r) for r in rows]
    return Page(kind="auxiliary", title="planform", blocks=[Block("planform", PLANFORM_COLUMNS, rows)],
                scalars={"XCG_MAC": Cell.number(xcg - (xw + planform.x_mac_leading_edge))}, **common)


def panel_friction(planform, point, options) -> tuple[float, float]:
    """The exposed inboard and outboard panels' Cf at a flight point;
    ``options`` the wing methods' drag options (``roughness_in``)."""
    return two_panel_skin_friction(planform, mach=point.mach, reynolds_per_ft=point.reynolds_per_ft, **options)
