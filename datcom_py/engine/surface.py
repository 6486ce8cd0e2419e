"""The wing alone and the horizontal tail alone: the section page and the
static page of each flight point (the tail with the wing methods' tail
variant, its moment about its own apex: see ``moment_station``).

Reference: the Fortran's wing-alone path (lkampoli/DATCOM DIGITAL/datcom.f):
the section module (THEORY, MAXCL via SECO) runs once per case on the NACA
card or the $WGSCHR/$HTSCHR coordinates, with the Reynolds number RNNUB of
each Mach number times the exposed-panel mean chord (SECI); its page "WING
SECTION DEFINITION" prints before the results. The surface methods then run
per flight point (``methods.classical.wing.wing_alone``). The surface sees
alpha plus its incidence (SYNTHS ALIW/ALIH), its apex station is XW/XH.
OPTINS reference values default, as in the Fortran, to the surface's
theoretical area, mean aerodynamic chord and span.
"""

from __future__ import annotations

import math
from dataclasses import replace

import numpy as np

from datcom_py.engine.dynamic import surface_dynamic
from datcom_py.engine.flaps import symmetric_flap_pages
from datcom_py.engine.inputs import SURFACES, deck_section
from datcom_py.engine.inputs import number as _number
from datcom_py.engine.pages import condition_cells, error_page, not_computed_note, single, static_block
from datcom_py.engine.surface_part import coordinates_page, panel_friction, planform_page
from datcom_py.errors import NoMethod, UnsupportedConfiguration
from datcom_py.geometry.planform import Planform
from datcom_py.methods.classical.section import (last_mach_zero_lift_angle, section_characteristics,
                                                 section_clmax, section_reference_chord)
from datcom_py.methods.classical.wing import (SectionData, given_characteristics, section_from_namelist,
                                              wing_alone, with_given_characteristics)
from datcom_py.methods.classical.wing_supersonic import supersonic_wing_alone
from datcom_py.methods.classical.wing_transonic import transonic_wing_alone
from datcom_py.results import Block, Cell, Flag, Note, Page

MACH_COLUMNS = ("MACH", "LIFT-CURVE-SLOPE", "XAC")
# printed after the INPUT DIMENSIONS line for a cranked or double-delta wing
# (shared/oracle/lkampoli__ex2 cases 2 and 3, arktools__sprob)
NOT_STRAIGHT_WARNING = "0*** WARNING *** WING NOT STRAIGHT TAPERED. UNIFORM SECTION ASSUMED."
TRANSONIC_FAIRING_NOTE = Note("TRANSONIC WING: THE DATA FAIRING PAGE", verb="NOT PRINTED")
PART_TWO_PANEL_NOTE = Note("PART PLANFORM PAGE OF A CURVED (TYPE 4) WING", verb="NOT PRINTED")


def reference_chord(planform) -> float:
    """SECI's chord [ft] for the section Reynolds number."""
    return section_reference_chord(root_chord=planform.chord_root, tip_chord=planform.chord_tip,
                                   semi_span=planform.semi_span,
                                   exposed_semi_span=planform.semi_span_exposed,
                                   break_chord=planform.chord_break,
                                   outboard_semi_span=planform.semi_span_outboard)


def mach_reynolds(flight, case) -> list[tuple[float, float]]:
    """(Mach, RNNUB [1/ft]) of each Mach number as the section module sees
    them, in the order of the points: the deck's RNNUB, or 0 when FLTCON
    gives none for that Mach number (the Fortran runs the section module
    before it forms the Reynolds number from the altitude; THEORY then takes
    1e6 and MAXCL 9e6, checked with the Fortran on gen_wing_001 with
    ALT(1)=0.0, 20000.0 and no RNNUB: section slope 0.09548 at M 0.2)."""
    given = case.get("FLTCON", "RNNUB")
    given = given if isinstance(given, tuple) else (() if given is None else (given,))
    seen: dict[float, float] = {}
    for point in flight.points:
        i = point.mach_index
        value = given[i] if i < len(given) and not math.isnan(given[i]) else 0.0
        seen.setdefault(point.mach, float(value))
    return list(seen.items())


def section_page(name: str, characteristics, mach_slopes) -> Page:
    """The "<SURFACE> SECTION DEFINITION" page (scalars as the Fortran labels
    them; one MACH row per Mach number below the crest-critical one; the
    crest-critical block once a Mach number exceeds it)."""
    c = characteristics
    scalars = {"IDEAL ANGLE OF ATTACK": c.ideal_angle_deg, "ZERO LIFT ANGLE OF ATTACK": c.zero_lift_angle_deg,
               "IDEAL LIFT COEFFICIENT": c.ideal_lift_coefficient,
               "ZERO LIFT PITCHING MOMENT COEFFICIENT": c.cm0,
               "MACH ZERO LIFT-CURVE-SLOPE": c.lift_slope_m0, "LEADING EDGE RADIUS": c.le_radius,
               "MAXIMUM AIRFOIL THICKNESS": c.thickness_ratio, "DELTA-Y": c.delta_y_percent}
    cells = {k: Cell.number(float(v)) for k, v in scalars.items()}
    rows, exceeded = [], False
    for s in mach_slopes:
        if s.beyond_crest_critical:
            exceeded = True
            break
        rows.append(tuple(Cell.number(v) if v is not None else Cell.marker(Flag.NDM)
                          for v in (s.mach, s.lift_slope, s.aerodynamic_center)))
    if exceeded:
        cells.update({"CREST CRITICAL MACH": Cell.number(c.crest_critical_mach),
                      "LOCATION": Cell.number(c.crest_critical_position),
                      "LIFT-CURVE-SLOPE": Cell.number(c.crest_critical_lift_slope)})
    return Page(kind="section", configuration=name, scalars=cells,
                blocks=[Block("mach", MACH_COLUMNS, rows)])


def _section_data(section, characteristics, slope, clmax):
    """The section module's values for the wing methods. The station of
    maximum thickness is rounded to 1e-6: the stations carry single-precision
    residue (0.29999998 for 0.30) and the drag form factor switches at 0.30."""
    return SectionData(lift_slope_per_deg=slope.lift_slope, zero_lift_deg=characteristics.zero_lift_angle_deg,
                       cm0=characteristics.cm0, thickness_ratio=characteristics.thickness_ratio,
                       thickness_station=round(float(section.thickness_position), 6),
                       leading_edge_radius=characteristics.le_radius, cl_max=clmax,
                       delta_y=characteristics.delta_y_percent, xac=slope.aerodynamic_center,
                       cambered=section.max_camber > 1e-30)


def surface_reference(case, planform) -> dict[str, float]:
    """OPTINS SREF, CBARR, BLREF (defaults: area, MAC, span) and SYNTHS XCG, ZCG [ft]."""
    return {"SREF": _number(case, "OPTINS", "SREF", planform.area),
            "CBARR": _number(case, "OPTINS", "CBARR", planform.mac),
            "BLREF": _number(case, "OPTINS", "BLREF", 2.0 * planform.semi_span),
            "XCG": _number(case, "SYNTHS", "XCG", 0.0), "ZCG": _number(case, "SYNTHS", "ZCG", 0.0)}


def _element(case, namelist: str, name: str, index: int):
    value = case.get(namelist, name)
    if isinstance(value, tuple):
        value = value[index] if index < len(value) else None
    if value is None or (isinstance(value, float) and math.isnan(value)):
        return None
    return float(value)


def given_section_data(case, namelist: str, point, transonic_case: bool):
    """SectionData from characteristics given in $WGSCHR directly (no
    section module, no section page), through the wing methods' reader
    (``wing.section_from_namelist``) for the point's Mach number; a value the
    reader needs and the deck lacks makes the point unsupported."""
    values = dict(case.namelists.get(namelist, {}))
    absent = [n for n in ("CLALPA", "TOVC", "DELTAY") if values.get(n) is None]
    clalpa = values.get("CLALPA")
    if not absent and isinstance(clalpa, tuple) and (point.mach_index >= len(clalpa)
                                                     or math.isnan(clalpa[point.mach_index])):
        absent.append(f"CLALPA({point.mach_index + 1})")
    if absent:
        raise UnsupportedConfiguration(f"{namelist} without {', '.join(absent)}: section characteristics "
                                       "from theory are not combined with given ones yet")
    return section_from_namelist(values, mach_index=point.mach_index, transonic_case=transonic_case)


def last_mach_zero_lift(section, machs_reynolds, slopes, base) -> float:
    """The section zero-lift angle the wing methods receive (WGIN(10)): the
    last Mach number's value of the section module's iteration
    (``section.last_mach_zero_lift_angle``), from the page's M = 0 value."""
    return last_mach_zero_lift_angle(section, machs_reynolds, slopes, base.zero_lift_angle_deg)


def beyond_crest_critical(slope):
    """Above the crest-critical Mach number (and below STMACH) the wing gets
    the crest-critical lift-curve slope the section page prints and a
    section aerodynamic centre at the quarter chord. Checked with the Fortran
    on NACA 23021 at M 0.64 with STMACH 0.7 (fixtures/dcm/wing_crest):
    x_ac = 0.25 reproduces its CM and CMA, the last subsonic x_ac does not."""
    return replace(slope, aerodynamic_center=0.25)


def given_camber(case, characteristics_nl: str) -> tuple[float, float]:
    """WGIN(93), WGIN(94) of characteristics given without a section: YCM
    (maximum camber) and CLD (design lift coefficient) where the deck gives
    them, else the Fortran's UNUSED, 1e-30 (BLOCK DATA CONST(3)), which the
    wing-body drag regression (WBCD) then reads as zero. Checked on the
    WING-BODY pages of shared/oracle lkampoli__ex3, lkampoli__ex5 and
    yangdemin__myself_ex3 (every value at M 0.6)."""
    unused = 1e-30
    return (_number(case, characteristics_nl, "YCM", unused), _number(case, characteristics_nl, "CLD", unused))


def transonic_case(flight) -> bool:
    """The Fortran's TRANSN: some Mach number of the case lies strictly
    between STMACH and TSMACH (MAIN00's regime switches; a supersonic
    point does not set it: lkampoli__ex2 case 2, M 0.6 and 2.5, takes
    CLALPA(1), not CLAMO, for the side force)."""
    return any(flight.regime(p.mach) == "transonic" for p in flight.points)


def given_over_theory(case, characteristics_nl: str, flight, point, data):
    """The values given in the characteristics namelist replace the section
    module's (``wing.with_given_characteristics``, routine SECO)."""
    values = dict(case.namelists.get(characteristics_nl, {}))
    if not given_characteristics(values):
        return data
    return with_given_characteristics(data, values, mach_index=point.mach_index,
                                      transonic_case=transonic_case(flight))


def theory_sections(case, planform, flight, characteristics_nl: str, letter: str, name: str):
    """The section module's page and a point -> SectionData function (NACA
    card or coordinates); raises UnsupportedConfiguration for a point whose
    Mach number is beyond the section's crest-critical one."""
    section = deck_section(case, characteristics_nl, letter)
    chord = reference_chord(planform)
    machs = mach_reynolds(flight, case)
    per_mach = [section_characteristics(section, machs=[m], reynolds=rn * chord).mach_slopes[0]
                for m, rn in machs]
    base = section_characteristics(section, machs=[])
    zero_lift = last_mach_zero_lift(section, [(m, rn * chord) for m, rn in machs], per_mach, base)
    clmax = dict(zip((m for m, _ in machs), section_clmax(section, reynolds=[rn * chord for _, rn in machs])))
    slopes = dict(zip((m for m, _ in machs), per_mach))
    transonic = transonic_case(flight)

    def data(point):
        slope = slopes[point.mach]
        if slope.beyond_crest_critical:
            slope = beyond_crest_critical(slope)
        if slope.lift_slope is None:
            raise UnsupportedConfiguration("no section lift-curve slope at this Mach number")
        data = replace(_section_data(section, base, slope, clmax[point.mach]), zero_lift_deg=zero_lift)
        # CLMCH0's Mach-0 section (side force): the first Mach number's slope,
        # the stored zero-lift angle and the last Mach number's clmax
        first = per_mach[0] if per_mach[0].lift_slope is not None else slope
        # CLMCH0 takes CLAMO (the section's Mach-zero slope) on a case with a transonic point
        first_slope = base.lift_slope_m0 if transonic else first.lift_slope
        data = replace(data, mach_zero=replace(data, lift_slope_per_deg=first_slope,
                                               cl_max=clmax[machs[-1][0]]))
        return given_over_theory(case, characteristics_nl, flight, point, data)

    # the section numbers of the wing-body drag regression's gate (WGIN(93), WGIN(94))
    data.camber = (float(section.max_camber), float(base.ideal_lift_coefficient))
    # the transonic wing methods' section inputs: CLAMO (WGIN(69)) and t/c on the stations (WGIN(16))
    data.transonic_section = (float(base.lift_slope_m0), float(section.thickness_ratio))
    pages = [section_page(name, base, per_mach)]
    if case.part or section.designation is None:  # the contour first: PART, or user coordinates
        pages.insert(0, coordinates_page(name, section))
    return pages, data


def moment_station(case, config: str, ref) -> float:
    """The station the surface's moment is taken about [ft]: XCG for the
    wing; for a horizontal tail alone its own apex XH (checked with the
    Fortran on gen_wing_001 turned into $HTPLNF: CM does not change with
    XCG = 8.565 or 3.0, nor with XH = 0, 0.663 or 5.0; the printed
    reference centre stays XCG). With a wing or body present (BUILD) the
    tail's own page takes it about XCG: shared/oracle/lkampoli__ex3 case 1,
    XCP -2.232 at M 0.6 = -(XH + x_ac - XCG)/CBARR)."""
    if config == "HORIZONTAL TAIL" and not (case.has("BODY") or case.has("WGPLNF")):
        return _number(case, "SYNTHS", "XH", 0.0)
    return ref["XCG"]


def surface_setup(case, flight, config: str):
    """What every flight point of a surface shares: (pages printed before
    the results, planform, point -> SectionData, reference values, drag
    options)."""
    planform_nl, characteristics_nl, letter, apex, incidence, name = SURFACES[config]
    planform = Planform.from_namelist(dict(case.namelists[planform_nl]))
    given = (case.has(characteristics_nl) and "XCORD" not in case.namelists[characteristics_nl]
             and not any(s.component == letter for s in case.sections))
    if given:
        transonic = transonic_case(flight)
        pages, data = [], lambda point: given_section_data(case, characteristics_nl, point, transonic)
        data.camber = given_camber(case, characteristics_nl)
    else:
        pages, data = theory_sections(case, planform, flight, characteristics_nl, letter, name)
    if config == "WING ALONE" and planform.kind != "straight":  # the Fortran's warning (WTGEOM)
        pages.insert(0, Page(kind="note", notes=[NOT_STRAIGHT_WARNING]))
    roughness = _number(case, "OPTINS", "ROUGFC")
    options = {"roughness_in": roughness} if roughness and roughness > 1e-10 else {}
    return pages, planform, data, surface_reference(case, planform), options


def surface_result(case, flight, config: str, point, planform, data, ref, options, *, with_body=False):
    """The wing methods at one flight point: subsonic, or supersonic
    (``supersonic_surface_result``), or transonic for a wing alone
    (``transonic_surface_result``); raises UnsupportedConfiguration
    beyond."""
    _, _, _, apex, incidence, name = SURFACES[config]
    if flight.regime(point.mach) == "supersonic" and (config == "WING ALONE" or not with_body):
        return supersonic_surface_result(case, config, point, planform, data, ref, options, flight.alpha_deg)
    if flight.regime(point.mach) == "transonic" and config == "WING ALONE":
        return transonic_surface_result(case, point, flight, planform, data, ref, options)
    if flight.regime(point.mach) != "subsonic":
        raise UnsupportedConfiguration(f"{flight.regime(point.mach)} {name.lower()} methods "
                                       "are not implemented yet")
    return wing_alone(planform, data(point),
                      mach=point.mach, reynolds_per_ft=point.reynolds_per_ft,
                      alpha_deg=flight.alpha_deg, sref=ref["SREF"], cbarr=ref["CBARR"],
                      blref=ref["BLREF"], xcg=moment_station(case, config, ref), zcg=ref["ZCG"],
                      xw=_number(case, "SYNTHS", apex, 0.0),
                      incidence_deg=_number(case, "SYNTHS", incidence, 0.0),
                      subsonic_limit=flight.stmach, surface=name.lower(), with_body=with_body, **options)


# SUPLNG adds SYNTHS ALIW to alpha unchecked: not given, it is the Fortran's
# UNUSED (1E-30), so alpha = 0 is not exactly zero and XCP = CM/CN stays
# finite there (fixtures/dcm/supersonic/wing_sup_003: XCP -0.115 at alpha 0)
UNSET_INCIDENCE_DEG = 1.0e-30


def supersonic_surface_result(case, config, point, planform, data, ref, options, alpha_deg):
    """The supersonic surface methods at one flight point
    (``methods.classical.wing_supersonic``; a horizontal tail alone with
    the tail's namelists, apex XH and incidence ALIH, as SUPLTG): the
    section's delta-y and leading-edge radius from the characteristics
    namelist when given there, else from the section module; TCEFF,
    KSHARP, XAC(i) and LERO from it when given."""
    _, characteristics, letter, apex, incidence, name = SURFACES[config]
    values = case.namelists.get(characteristics, {})
    if values.get("DELTAY") is not None and "XCORD" not in values \
            and not any(s.component == letter for s in case.sections):
        delta_y, radius = float(values["DELTAY"]), _number(case, characteristics, "LERI", 0.0)
    else:
        section = data(point)
        delta_y, radius = section.delta_y, section.leading_edge_radius
    return supersonic_wing_alone(
        planform, delta_y=delta_y, leading_edge_radius=radius, mach=point.mach,
        reynolds_per_ft=point.reynolds_per_ft, alpha_deg=alpha_deg, sref=ref["SREF"], cbarr=ref["CBARR"],
        blref=ref["BLREF"], xcg=ref["XCG"], xw=_number(case, "SYNTHS", apex, 0.0),
        incidence_deg=_number(case, "SYNTHS", incidence, UNSET_INCIDENCE_DEG),
        thickness_ratio=_number(case, characteristics, "TCEFF"), sharpness=_number(case, characteristics, "KSHARP"),
        xac_given=_element(case, characteristics, "XAC", point.mach_index),
        leading_edge_radius_outboard=_number(case, characteristics, "LERO"), surface=name.lower(), **options)


def transonic_surface_result(case, point, flight, planform, data, ref, options):
    """The transonic wing methods at one point (``wing_transonic``): the
    section's CLAMO and t/c from the section module, its x_t/c from the
    point's section data ($WGSCHR characteristics: not yet)."""
    inputs = getattr(data, "transonic_section", None)
    if inputs is None:
        raise UnsupportedConfiguration("transonic wing methods with $WGSCHR characteristics given directly "
                                       "are not implemented yet")
    section = data(point)
    return transonic_wing_alone(planform, mach=point.mach, reynolds_per_ft=point.reynolds_per_ft,
                                alpha_deg=flight.alpha_deg, sref=ref["SREF"], section_slope_m0_per_deg=inputs[0],
                                thickness_ratio=inputs[1], thickness_station=section.thickness_station,
                                delta_y=section.delta_y, cbarr=ref["CBARR"], xcg=ref["XCG"],
                                xw=_number(case, "SYNTHS", "XW", 0.0), incidence_deg=_number(case, "SYNTHS", "ALIW", 0.0),
                                with_body=case.has("BODY"), **options)


def surface_static_page(result, flight, case, common) -> Page:
    """The static page of a surface result; a column whose method we lack
    prints blank (DATCOM has one) with a marked note."""
    columns = dict(result.columns)
    n = len(flight.alpha_deg)
    for missing in result.missing:
        columns.setdefault(missing, (np.full(n, np.nan), np.full(n, int(Flag.BLANK))))
    block = static_block(columns, flight.alpha_deg, flight.alpha_given, case.deriv)
    notes = []
    if "CD0_LINE" in result.scalars:  # HEADR's line under a supersonic two-panel wing (FORMAT 1PE10.3)
        cd0 = float(result.scalars["CD0_LINE"])  # starred as an overflow when not finite
        notes.append(f"0**  CD0={cd0:10.3E}" if math.isfinite(cd0) else "0**  CD0=" + "*" * 10)
    return Page(kind="static", blocks=[block], notes=notes, marks=not_computed_note(result.missing),
                **common)


def surface_alone_pages(case, flight, config: str) -> tuple[list[Page], list[str]]:
    """Section page, then per flight point the static page or an error page."""
    apex = SURFACES[config][3]
    pages, planform, data, ref, options = surface_setup(case, flight, config)
    errors = []
    flap_state: dict = {}  # the flap methods' state from one point to the next (engine.flaps)
    for point in flight.points:
        common = dict(configuration=config, caseid=case.caseid, condition=condition_cells(point),
                      reference={k: Cell.number(single(v)) for k, v in ref.items()})
        try:
            result = surface_result(case, flight, config, point, planform, data, ref, options)
        except NoMethod as exc:
            message = f"MACH {point.mach:.3f}: {exc}"
            errors.append(message)
            pages.append(error_page(point, config, case.caseid, message))
            continue
        pages.append(surface_static_page(result, flight, case, common))
        if case.damp:  # the DYNAMIC DERIVATIVES page (engine.dynamic)
            pages += surface_dynamic(case, flight, config, point, planform, data, ref, result, common)
        if config == "WING ALONE":
            pages += symmetric_flap_pages(case, flight, point, planform, data, result, ref, common, flap_state)
        if case.part and planform.kind == "curved":
            pages.append(Page(kind="note", marks=[PART_TWO_PANEL_NOTE]))
        elif case.part or flight.regime(point.mach) == "transonic":  # the Fortran's transonic auxiliary page too
            panel_cf = panel_friction(planform, point, options) if planform.kind != "straight" else None
            pages.append(planform_page(planform, xw=_number(case, "SYNTHS", apex, 0.0), xcg=ref["XCG"],
                                       cd0=result.scalars["CD0"], cf=result.scalars["CF"], panel_cf=panel_cf,
                                       **common))
            if flight.regime(point.mach) == "transonic":
                pages.append(Page(kind="note", marks=[TRANSONIC_FAIRING_NOTE]))
    return pages, errors
