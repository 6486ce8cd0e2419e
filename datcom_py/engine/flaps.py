"""The symmetric-flap page ($SYMFLP) of one flight point: "CHARACTERISTICS
OF HIGH LIFT AND CONTROL DEVICES", <surface> <type> FLAP CONFIGURATION.

Reference: the Fortran's subsonic high-lift executive and its printer
(lkampoli/DATCOM DIGITAL/datcom.f: MAIN05 calls LIFTFP, HINGE (FTYPE 1 and
5), FLAPCM and DRAGFP after the configuration's static page; the page is
written by the high-lift print routine with FORMATs 1340-1510). The flap
sits on the wing unless the case has both a wing and a horizontal tail
(then on the tail: ``tail_flap_pages``, called by engine.wing_body_tail).

Inputs the Fortran's flap routines read, and where they come from here
(checked against the arrays of ``DUMP CASE`` on shared/oracle-gen
gen_flap_006, all equal to print precision):

* A(25) taper, A(120) aspect ratio, A(62)/A(80) tangents of the leading-
  and trailing-edge sweep, A(67)/A(68) cosine and tangent of the
  quarter-chord sweep, A(16) exposed mean chord, A(3)/A(7)/A(10)/A(27)
  exposed area, aspect ratio, root chord and taper: ``geometry.planform``;
* WINGIN(20+m) section lift-curve slope, WINGIN(61) section cm0,
  WINGIN(16) thickness ratio: the section module's ``SectionData``;
* WING(101) wing CL_alpha at the first angle of attack, B(49) = A(134) the
  wing's zero-lift angle: the wing-alone result of the same point
  (``CLA`` column, ``ALPHA0``);
* B(23..) the wing's angles, alpha + ALIW.

Subsonic points only (the transonic and supersonic flap methods are not
implemented: a marked note instead of the page); FTYPE 4 (double-slotted),
6 and 7 (leading-edge devices) and jet flaps likewise get a note.
"""

from __future__ import annotations

import contextvars
import math

import numpy as np

from datcom_py.engine.inputs import SURFACES, deck_section
from datcom_py.engine.inputs import number as _number
from datcom_py.errors import DatcomError, NoMethod, UnsupportedConfiguration
from datcom_py.methods.classical.flap_hinge import HingeGeometry
from datcom_py.methods.classical.flap_lift import Surface, flap_segments, inboard_span_outside_body
from datcom_py.methods.classical.flap_moment import CLEAN_TABLE, MomentGeometry
from datcom_py.methods.classical.high_lift import InducedDragInputs, mean_chord_ratio, symmetric_flap
from datcom_py.results import Block, Cell, Flag, Note, Page

FLAP_TYPES = {1: "PLAIN TRAILING-EDGE", 2: "SINGLE-SLOTTED", 3: "FOWLER", 4: "DOUBLE-SLOTTED",
              5: "SPLIT", 6: "LEADING-EDGE", 7: "LEADING-EDGE SLAT"}
INCREMENT_COLUMNS = ("DELTA", "D(CL)", "D(CM)", "D(CL MAX)", "D(CD MIN)", "(CLA)D", "(CH)A", "(CH)D")
UNUSED = 1.0e-30  # the Fortran's value of an input not given
# the flap state of the deck run in progress (``start_run``), None outside one
RUN_STATE: contextvars.ContextVar = contextvars.ContextVar("datcom_flap_run", default=None)


def _flap_number(flap: dict, name: str, default=None):
    value = flap.get(name)
    if value is None or (isinstance(value, float) and math.isnan(value)):
        return default
    return float(value)


def _per_deflection(flap: dict, name: str, n: int):
    """A $SYMFLP array over the deflections, NaN where not given; None when absent."""
    values = flap.get(name)
    if values is None:
        return None
    values = values if isinstance(values, tuple) else (values,)
    out = [float(v) if i < len(values) and not math.isnan(v) else float("nan")
           for i, v in enumerate(list(values[:n]) + [float("nan")] * max(0, n - len(values)))]
    return out


def _extended(flap: dict, name: str, n: int, flap_type: int):
    """CPRMEI/CPRMEO per deflection for a chord-extending flap (types 2, 3):
    the Fortran's UNUSED (1e-30) where not given, as LIFTFP and FLAPCM read
    them (shared/oracle th12345__DD2JSB_FlapExamples single-slotted case:
    (CLA)D = CLa_W (1 - Swf/(4 S)) with c' = 0)."""
    given = _per_deflection(flap, name, n)
    if flap_type not in (2, 3):
        return given
    values = given if given is not None else [float("nan")] * n
    return [UNUSED if math.isnan(v) else v for v in values]


def flap_surface_name(case) -> str:
    """WING, or TAIL when the case has a wing and a horizontal tail (print routine: VWGTL)."""
    return "TAIL" if case.has("WGPLNF") and case.has("HTPLNF") else "WING"


def flap_configuration(case) -> str:
    """The configuration line of the flap page, e.g. WING SPLIT FLAP CONFIGURATION."""
    flap_type = int(round(float(case.get("SYMFLP", "FTYPE"))))
    return f"{flap_surface_name(case)} {FLAP_TYPES.get(flap_type, f'TYPE {flap_type}')} FLAP"


def section_thickness(case, section, namelist: str = "WGSCHR", letter: str = "W") -> float:
    """WINGIN(16) as the flap routines read it: the maximum thickness of the
    section module's contour (0.14004 for NACA 23014, 0.120035 for 23012 in
    the DUMP of shared/oracle th12345__DD2JSB_FlapExamples and oracle-gen
    gen_flap_006), not the designation's rounded 0.14 the section page
    prints; it matters in HINGE's (TANPHE - t/c). Sections given as
    characteristics ($WGSCHR TOVC) keep their value."""
    try:
        return float(deck_section(case, namelist, letter).thickness_ratio)
    except DatcomError:  # no section of its own (characteristics given), or not readable
        return float(section.thickness_ratio)


def _surface(planform, section, sref: float, thickness: float):
    return Surface(semispan=planform.semi_span, root_chord=planform.chord_root, taper_ratio=planform.taper,
                   tan_le_minus_tan_te=planform.tan_sweep(0.0) - planform.tan_sweep(1.0),
                   aspect_ratio=planform.aspect_ratio,
                   cos_quarter_chord_sweep=math.cos(math.atan(planform.tan_sweep(0.25))),
                   exposed_mac=planform.mac_exposed, thickness_ratio=thickness,
                   reference_area=sref)


def _hinge(flap: dict, planform, surface, span_inboard: float):
    chords = dict(chord_inboard=flap["CHRDFI"], chord_outboard=flap["CHRDFO"])
    segments = flap_segments(surface, span_inboard=span_inboard, span_outboard=flap["SPANFO"], **chords)
    return HingeGeometry(
        semispan=surface.semispan, quarter_chord_sweep_deg=planform.sweep_deg(0.25),
        leading_edge_sweep_deg=planform.sweep_deg(0.0), tan_te=planform.tan_sweep(1.0),
        aspect_ratio=surface.aspect_ratio, thickness_ratio=surface.thickness_ratio,
        exposed_mac=surface.exposed_mac, span_inboard=span_inboard, span_outboard=flap["SPANFO"],
        balance_chord=_flap_number(flap, "CB"), hinge_thickness=_flap_number(flap, "TC"),
        tan_half_te_angle=_flap_number(flap, "PHETE", 0.0), tan_half_te_angle_p=_flap_number(flap, "PHETEP", 0.0),
        nose_type=int(round(_flap_number(flap, "NTYPE", 1.0))),
        mean_chord_ratio=mean_chord_ratio(segments, **chords), **chords)


def _moment(planform, section, ref, xw: float, alpha0: float):
    return MomentGeometry(
        exposed_semispan=planform.semi_span_exposed, semispan=planform.semi_span,
        exposed_root_chord=planform.chord_root_exposed, exposed_taper=planform.taper_exposed,
        exposed_aspect_ratio=planform.aspect_ratio_exposed, exposed_area=planform.area_exposed,
        tan_le=planform.tan_sweep(0.0), tan_te=planform.tan_sweep(1.0),
        tan_quarter_chord_sweep=planform.tan_sweep(0.25), apex_x=xw, xcg=ref["XCG"], cbar=ref["CBARR"],
        reference_area=ref["SREF"], zero_lift_angle_deg=alpha0, section_cm0=section.cm0)


def drag_angles(case, alpha_deg, incidence: float, alpha0: float) -> tuple[float, ...]:
    """The angles DRAGFP forms D(CDI) at [deg]: ``BHT(J+22) - B(49) -
    DWASH(J+20)`` whenever the tail angle BHT(J+22) = alpha + ALIH is not
    the Fortran's UNUSED (1e-30), else ``B(J+22) - B(49)`` = alpha + ALIW
    - alpha0 (the wing's zero-lift angle).

    ERRATA (Fortran DRAGFP, SETUP's "COMPUTE VARIOUS ALPHAS"): BHT is formed
    even without a horizontal tail, with ALIH at its UNUSED default, so on a
    wing-body the flap's drag is taken at alpha - alpha0, without the wing
    incidence, except at alpha = 0, where alpha + 1e-30 equals UNUSED and the
    wing's own angle alpha + ALIW - alpha0 is used (checked with the Fortran
    on shared/oracle-gen gen_flap_003, 004, 006 and 007: ALIW 1.5, 0.4, 1.8,
    0.8, every D(CDI) row follows this rule). Without a tail the downwash
    DWASH is zero."""
    tail_incidence = _flap_number(dict(case.namelists.get("SYNTHS", {})), "ALIH")
    unused = np.float32(1e-30)
    out = []
    for a in alpha_deg:
        tail = np.float32(a) + (np.float32(tail_incidence) if tail_incidence is not None else unused)
        out.append(float(tail) - alpha0 if tail != unused else float(a) + incidence - alpha0)
    return tuple(out)


def compute_flap(case, flight, point, planform, section, wing_result, ref, *, xw: float, incidence: float,
                 station_table, drag_alpha=None, section_namelist=("WGSCHR", "W")):
    """``high_lift.symmetric_flap`` at one flight point of the surface
    carrying the case's $SYMFLP (``wing_result`` that surface's own result:
    CLA, ALPHA0); ``drag_alpha`` DRAGFP's angles when not the wing's
    ``drag_angles``; raises UnsupportedConfiguration where the method is
    not implemented."""
    flap = dict(case.namelists["SYMFLP"])
    if _flap_number(flap, "JETFLP", 0.0) >= 0.5:
        raise UnsupportedConfiguration("$SYMFLP JETFLP (jet flaps, section 6.1.4.1 jet-flap method)")
    if flight.regime(point.mach) != "subsonic":
        raise UnsupportedConfiguration(f"{flight.regime(point.mach)} symmetric-flap methods")
    missing = [k for k in ("FTYPE", "NDELTA", "DELTA", "SPANFI", "SPANFO", "CHRDFI", "CHRDFO") if k not in flap]
    if missing:
        raise UnsupportedConfiguration(f"$SYMFLP without {', '.join(missing)}")
    n = int(round(float(flap["NDELTA"])))
    deltas = list(flap["DELTA"] if isinstance(flap["DELTA"], tuple) else (flap["DELTA"],))[:n]
    flap_type = int(round(float(flap["FTYPE"])))
    surface = _surface(planform, section, ref["SREF"], section_thickness(case, section, *section_namelist))
    inboard = inboard_span_outside_body(flap["SPANFI"], semispan=planform.semi_span,
                                        exposed_semispan=planform.semi_span_exposed)
    alpha0 = float(wing_result.scalars["ALPHA0"])
    if drag_alpha is None:
        drag_alpha = drag_angles(case, flight.alpha_deg, incidence, alpha0)
    induced = InducedDragInputs(tuple(drag_alpha),
                                planform.chord_root_exposed, planform.semi_span_exposed, planform.tan_sweep(0.25))
    phete = _flap_number(flap, "PHETE")
    if flap_type == 1 and phete is None:
        raise UnsupportedConfiguration("plain flap without $SYMFLP PHETE")
    return flap_type, symmetric_flap(
        surface, flap_type=flap_type, deflections_deg=deltas, mach=point.mach,
        reynolds_per_length=point.reynolds_per_ft, span_inboard=inboard, span_outboard=flap["SPANFO"],
        chord_inboard=flap["CHRDFI"], chord_outboard=flap["CHRDFO"],
        section_cla=section.lift_slope_per_deg, wing_cla=float(wing_result.columns["CLA"][0][0]),
        tan_half_te_angle=phete, section_dcl=_per_deflection(flap, "SCLD", n),
        extended_chord_inboard=_extended(flap, "CPRMEI", n, flap_type),
        extended_chord_outboard=_extended(flap, "CPRMEO", n, flap_type),
        exposed_aspect_ratio=planform.aspect_ratio_exposed,
        exposed_area_ratio=planform.area_exposed / ref["SREF"],
        hinge=_hinge(flap, planform, surface, inboard), induced=induced,
        moment=_moment(planform, section, ref, xw, alpha0), station_table=station_table)


def _cell(value: float, flag) -> Cell:
    flag = Flag(int(flag))
    if flag is not Flag.VALUE:
        return Cell.marker(flag)
    return Cell.number(float(value)) if math.isfinite(value) else Cell.marker(Flag.NAN)


def increment_block(result) -> Block:
    """DELTA and the per-deflection columns; a column the method left out is blank."""
    n = len(result.deflections_deg)
    rows = []
    for i in range(n):
        cells = [Cell.number(float(result.deflections_deg[i]))]
        for name in INCREMENT_COLUMNS[1:]:
            if name in result.columns:
                values, flags = result.columns[name]
                cells.append(_cell(values[i], flags[i]))
            else:
                cells.append(Cell.marker(Flag.BLANK))
        rows.append(tuple(cells))
    return Block("increments", INCREMENT_COLUMNS, rows)


def induced_block(result, alpha_deg) -> Block | None:
    """D(CDI): one row per angle of attack, one column per deflection."""
    if result.cdi is None:
        return None
    table = np.asarray(result.cdi, float)
    columns = ("ALPHA",) + tuple(f"{d:.1f}" for d in result.deflections_deg)
    rows = [tuple([Cell.number(float(a))] + [_cell(v, Flag.VALUE) for v in table[i]])
            for i, a in enumerate(alpha_deg)]
    return Block("cdi", columns, rows)


def flap_page(case, result, common: dict, missing: list[str]) -> Page:
    """The high-lift page of one flight point (kind ``highlift``)."""
    common = dict(common, configuration=flap_configuration(case))
    blocks = [increment_block(result)]
    cdi = induced_block(result, common.pop("alpha_deg"))
    if cdi is not None:
        blocks.append(cdi)
    marks = [Note(", ".join(missing))] if missing else []
    return Page(kind="highlift", title="symmetric-flap", blocks=blocks, marks=marks, **common)


def start_run():
    """A fresh flap state for one deck run (a token for ``end_run``): the
    Fortran keeps FLAPCM's station table from one flap call to the next
    across the cases of a run, not only across the points of a case
    (shared/oracle th12345__DD2JSB_FlapExamples: the single-slotted case's
    D(CM) is 0.0234 at 5 deg run alone, 0.0179 after the plain-flap case)."""
    return RUN_STATE.set({})


def end_run(token) -> None:
    RUN_STATE.reset(token)


def symmetric_flap_pages(case, flight, point, planform, data, wing_result, ref, common, state: dict) -> list[Page]:
    """The flap page of ``point`` (or a marked note where our methods stop);
    ``state`` carries the FLAPCM station table from one flight point of the
    case to the next, as the Fortran keeps it between calls."""
    if not case.has("SYMFLP"):
        return []
    run = RUN_STATE.get()
    state = run if run is not None else state
    _, _, _, apex, incidence, _ = SURFACES["WING ALONE"]
    try:
        flap_type, result = compute_flap(
            case, flight, point, planform, data(point), wing_result, ref, xw=_number(case, "SYNTHS", apex, 0.0),
            incidence=_number(case, "SYNTHS", incidence, 0.0), station_table=state.get("stations", CLEAN_TABLE))
    except NoMethod as exc:
        return [Page(kind="note", marks=[Note(f"MACH {point.mach:.3f}: SYMMETRIC FLAP PAGE",
                                              str(exc).upper(), getattr(exc, "section", ""))])]
    state["stations"] = result.station_table
    missing = [name for name in INCREMENT_COLUMNS[1:] if name not in result.columns]
    page_common = dict(common, alpha_deg=flight.alpha_deg)
    return [flap_page(case, result, page_common, missing)]


def tail_drag_angles(case, alpha_deg, wing_alpha0: float, epsilon) -> tuple[float, ...]:
    """DRAGFP's angles for a flap on the horizontal tail [deg]: ``BHT(J+22)
    - B(49) - DWASH(J+20)``, the tail's angle alpha + ALIH less the wing's
    zero-lift angle B(49) and the downwash at the tail (Fortran DRAGFP,
    lkampoli/DATCOM DIGITAL/datcom.f)."""
    tail_incidence = _flap_number(dict(case.namelists.get("SYNTHS", {})), "ALIH", 0.0)
    return tuple(float(np.float32(a) + np.float32(tail_incidence)) - wing_alpha0 - float(e)
                 for a, e in zip(alpha_deg, epsilon))


def tail_flap_pages(case, flight, point, tail, tail_result, wing_result, epsilon, ref, common) -> list[Page]:
    """The flap page of a $SYMFLP on the horizontal tail (case with a wing
    and a horizontal tail). Reference: the Fortran's flap routines take the
    tail's arrays when HTPL is set (lkampoli/DATCOM DIGITAL/datcom.f:
    LIFTFP label 1000, AHT/HTIN planform and section, CLAW = HT(101) the
    tail-alone lift-curve slope, SR = SREF; FLAPCM label 1000, XW = XH,
    ALPO = AHT(134), CMO = HTIN(61); HINGE label 1000, HTIN(16); DRAGFP
    scale AHT(3)/SREF, aspect AHT(7), angles ``tail_drag_angles``). No
    dynamic-pressure ratio enters: the increments are the tail's on SREF
    and CBARR about the CG. ``tail`` = (planform, point -> section data);
    ``epsilon`` the downwash at the tail per angle [deg]."""
    run = RUN_STATE.get()
    state = run if run is not None else {}
    planform, data = tail[0], tail[1]
    try:
        alpha_drag = tail_drag_angles(case, flight.alpha_deg, float(wing_result.scalars["ALPHA0"]), epsilon)
        flap_type, result = compute_flap(
            case, flight, point, planform, data(point), tail_result, ref,
            xw=_flap_number(dict(case.namelists.get("SYNTHS", {})), "XH", 0.0),
            incidence=_flap_number(dict(case.namelists.get("SYNTHS", {})), "ALIH", 0.0),
            station_table=state.get("stations", CLEAN_TABLE), drag_alpha=alpha_drag,
            section_namelist=("HTSCHR", "H"))
    except NoMethod as exc:
        return [Page(kind="note", marks=[Note(f"MACH {point.mach:.3f}: TAIL SYMMETRIC FLAP PAGE",
                                              str(exc).upper(), getattr(exc, "section", ""))])]
    state["stations"] = result.station_table
    missing = [name for name in INCREMENT_COLUMNS[1:] if name not in result.columns]
    return [flap_page(case, result, dict(common, alpha_deg=flight.alpha_deg), missing)]
