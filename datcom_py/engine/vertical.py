"""The vertical tail alone ($VTPLNF without wing or body), the ventral fin
alone ($VFPLNF) or both: their section pages, then per subsonic flight
point the VERTICAL TAIL and the VENTRAL FIN static page (with PART the
planform auxiliary page; at a transonic point the page of no methods and
its auxiliary page); and the VERTICAL TAIL page of a BUILD case with a
wing and a body (``vertical_tail_configuration_page``).

Reference: the Fortran's subsonic path for a vertical panel (lkampoli/DATCOM
DIGITAL/datcom.f): the section module runs on the NACA-V card or the
$VTSCHR coordinates as for the wing (``engine.surface.theory_sections``,
page "VERTICAL TAIL SECTION DEFINITION"), or $VTSCHR gives TOVC, XOVC and
CLALPA per Mach number directly; M08O10 fills the page with the drag of
VTDRAG and zeros for the lift columns, M17O21/SUBLAT the sideslip
derivatives (``methods.classical.vertical_alone``); the ventral fin
takes the same methods (VFDRAG, SUBLAT's second call) on $VFPLNF, $VFSCHR
and the NACA-F card. The page prints CD, CL ... CYB, CNB on the first
alpha row only, CLB on every row, NDM for CA. Checked with the Fortran on
fixtures/dcm/vtail (vtail_005: both panels, pages in the order VT
section, VF section, then per Mach number VT and VF).
"""

from __future__ import annotations

import math
from dataclasses import replace

import numpy as np

from datcom_py.engine.dynamic import vertical_tail_alone_dynamic
from datcom_py.engine.pages import condition_cells, error_page, single, static_block
from datcom_py.engine.surface import theory_sections
from datcom_py.engine.surface_part import planform_page
from datcom_py.errors import NoMethod, UnsupportedConfiguration
from datcom_py.geometry.body import BodyGeometry
from datcom_py.geometry.planform import Planform
from datcom_py.methods.classical.tail_vertical import (HorizontalTailOnFin, fin_placement, sidewash_factor,
                                                       vertical_tail_sideslip)
from datcom_py.methods.classical.vertical_alone import (VerticalTailAlone, panel_geometry,
                                                        vertical_tail_alone, vertical_tail_zero_lift_drag)
from datcom_py.results import Cell, Flag, Note, Page

# panel -> (planform namelist, characteristics namelist, section card letter)
PANELS = {"VERTICAL TAIL": ("VTPLNF", "VTSCHR", "V"), "VENTRAL FIN": ("VFPLNF", "VFSCHR", "F")}
CONFIGURATIONS = ("VERTICAL TAIL", "VENTRAL FIN", "VERTICAL TAIL-VENTRAL FIN")
# printed before the panel's section page when its TYPE is not 1 (the
# section module's FORMATs 1180/1190; shared/oracle/lkampoli__ex3,
# fixtures/dcm/vtail/vtail_003)
NOT_STRAIGHT = {"VERTICAL TAIL": "0*** WARNING *** V.T. NOT STRAIGHT TAPERED. UNIFORM SECTION ASSUMED.",
                "VENTRAL FIN": "0*** WARNING *** VFIN NOT STRAIGHT TAPERED. UNIFORM SECTION ASSUMED."}


def _number(case, namelist: str, name: str, index: int = 0, default=None):
    value = case.get(namelist, name)
    if isinstance(value, tuple):
        value = value[index] if index < len(value) else None
    if value is None or (isinstance(value, float) and math.isnan(value)):
        return default
    return float(value)


def straight_type(case, planform_nl: str = "VTPLNF") -> bool:
    """True when the panel's TYPE reads as 1 (straight tapered): the input
    routine maps TYPE 0 or an absent TYPE of a vertical panel to no known
    type, which VTDRAG/VFDRAG treat as not straight (see
    ``vertical_alone.vertical_tail_zero_lift_drag``)."""
    return int(_number(case, planform_nl, "TYPE", default=0.0) + 0.5) == 1


def vertical_reference(case) -> dict[str, float]:
    """OPTINS SREF, CBARR, BLREF and SYNTHS XCG, ZCG [ft]. Without SREF or
    BLREF the Fortran prints NDM references and infinite derivatives for a
    vertical tail alone (observed), so they are required here."""
    ref = {"SREF": _number(case, "OPTINS", "SREF"), "CBARR": _number(case, "OPTINS", "CBARR"),
           "BLREF": _number(case, "OPTINS", "BLREF"),
           "XCG": _number(case, "SYNTHS", "XCG", default=0.0), "ZCG": _number(case, "SYNTHS", "ZCG", default=0.0)}
    missing = [k for k in ("SREF", "CBARR", "BLREF") if ref[k] is None]
    if missing:
        raise UnsupportedConfiguration(f"vertical tail alone without OPTINS {', '.join(missing)} "
                                       "(the Fortran prints no usable numbers for it)")
    if any(_number(case, "SYNTHS", name) is not None for name in ("PHIV", "PHIF")) or case.has("TVTPAN"):
        raise UnsupportedConfiguration("twin vertical panels (SYNTHS PHIV/PHIF, TVTPAN) are not implemented yet")
    return ref


def given_section(case, point, characteristics_nl: str = "VTSCHR") -> tuple[float, float, float]:
    """(section lift-curve slope at the point's Mach number [1/deg], t/c,
    x/c of maximum thickness) from $VTSCHR/$VFSCHR (User's Manual, namelist
    VTSCHR; MAIN01 copies CLALPA(i) into AVT(131)). TOVC and XOVC default
    to DATCOM's unused (zero) like the Fortran's."""
    slope = _number(case, characteristics_nl, "CLALPA", point.mach_index)
    if slope is None:
        raise UnsupportedConfiguration(f"{characteristics_nl} without CLALPA({point.mach_index + 1})")
    return (slope, _number(case, characteristics_nl, "TOVC", default=0.0),
            _number(case, characteristics_nl, "XOVC", default=0.0))


def panel_values(case, planform_nl: str) -> dict:
    """The planform namelist as the Fortran's geometry sees it. ERRATA
    (routine XNAM20, the $VFPLNF reader, reproduced): it stores the sweep
    and its chord station from VTIN(7), VTIN(8), the vertical tail's SAVSI
    and CHSTAT as read so far, instead of the fin's own (VFIN(7), VFIN(8));
    without a $VTPLNF read before it they are 0. Checked with the Fortran's
    DUMP CASE arrays on fixtures/dcm/vtail/vtail_005: AVF(106) = 35 deg,
    the VTPLNF SAVSI, for a fin given SAVSI = 45."""
    values = dict(case.namelists[planform_nl])
    if planform_nl == "VFPLNF":
        names = list(case.namelists)
        before = "VTPLNF" in names and names.index("VTPLNF") < names.index("VFPLNF")
        tail = case.namelists["VTPLNF"] if before else {}
        values["SAVSI"] = _number_in(tail, "SAVSI", 0.0)
        values["CHSTAT"] = _number_in(tail, "CHSTAT", 0.0)
    return values


def _number_in(values, name: str, default: float) -> float:
    value = values.get(name)
    if isinstance(value, tuple):
        value = value[0] if value else None
    if value is None or (isinstance(value, float) and math.isnan(value)):
        return default
    return float(value)


def vertical_setup(case, flight, name: str = "VERTICAL TAIL"):
    """(pages before the results, planform, point -> (cla, t/c, x/c)) of
    the panel ``name`` (a key of PANELS)."""
    planform_nl, characteristics_nl, letter = PANELS[name]
    if _number(case, planform_nl, "SSPNE") is None:  # the Fortran then prints NaN (observed)
        raise UnsupportedConfiguration(f"{planform_nl} without SSPNE: DATCOM gives the panel no exposed span")
    planform = Planform.from_namelist(panel_values(case, planform_nl), vertical=True)
    if planform.has_outboard_panel:  # its outboard section and drag are not checked with the Fortran
        raise UnsupportedConfiguration(f"a two-panel {name.lower()} ({planform_nl} SSPNOP) is not implemented yet")
    values = case.namelists.get(characteristics_nl, {})
    card = any(s.component == letter for s in case.sections)
    if not card and "XCORD" not in values:
        if not case.has(characteristics_nl):
            raise UnsupportedConfiguration(f"{name.lower()} without a section "
                                           f"(NACA-{letter} card or {characteristics_nl})")
        return [], planform, lambda point: given_section(case, point, characteristics_nl)
    pages, data = theory_sections(case, planform, flight, characteristics_nl, letter, name)

    def section(point):
        d = data(point)
        return d.lift_slope_per_deg, d.thickness_ratio, d.thickness_station

    return pages, planform, section


def vertical_columns(result, n: int) -> dict:
    """The static columns of the page: values on the first row, blank below
    (CLB on every row), NDM for CA."""
    def first(value, flag=Flag.VALUE):
        values = np.full(n, np.nan)
        values[0] = value
        flags = np.full(n, int(Flag.BLANK))
        flags[0] = int(flag)
        return values, flags

    columns = {name: first(0.0) for name in ("CL", "CM", "CN", "CLA", "CMA")}
    columns.update(CD=first(result.cd), CA=first(np.nan, Flag.NDM), CYB=first(result.cyb), CNB=first(result.cnb),
                   CLB=(np.asarray(result.clb, float), np.full(n, int(Flag.VALUE))))
    return columns


# DAMP: the ventral fin alone's DYNAMIC DERIVATIVES page (its CLP without
# a vertical tail's page before it) is not observed
DAMP_NOTE = Note("DAMP: VENTRAL FIN ALONE DYNAMIC DERIVATIVES", verb="NOT PRINTED")
PART_NOT_STRAIGHT_NOTE = Note("PART PLANFORM PAGE OF A PANEL WITHOUT TYPE = 1",
                              "ITS INBOARD/OUTBOARD ROWS ARE NOT COMPUTED", verb="NOT PRINTED")


def part_page(case, name: str, planform, result, ref, common) -> Page:
    """The PART auxiliary page of a straight-tapered panel (routine AXPRNT,
    layout of ``engine.surface_part.planform_page``): lengths from the
    panel's apex at XV (XVF), the theoretical Y(MAC) with ZV (ZVF) added as
    M02O02 adds it, the exposed one without; the theoretical quarter-chord
    sweep is the panel's own (the ERRATA of ``auxiliary_sweep_deg`` shows on
    the two-panel layout only). The Fortran's single-precision area
    17.414999 prints 0.1741E+02 where ours, 17.415, prints 0.1742E+02. Checked with the Fortran on
    fixtures/dcm/vtail/vtail_part (XCG relative to the MAC -14.14 ft)."""
    apex, height = ("XV", "ZV") if name == "VERTICAL TAIL" else ("XVF", "ZVF")
    page = planform_page(planform, xw=_number(case, "SYNTHS", apex, default=0.0), xcg=ref["XCG"],
                         cd0=result.cd, cf=result.cf, **{**common, "configuration": name})
    theoretical, exposed = (list(row) for row in page.blocks[0].rows)
    theoretical[6] = Cell.number(theoretical[6].value + _number(case, "SYNTHS", height, default=0.0))
    theoretical[3] = Cell.number(planform.sweep_theoretical_deg(0.25))  # AXPRNT's straight-tapered sweep
    return replace(page, blocks=[replace(page.blocks[0], rows=[tuple(theoretical), tuple(exposed)])])


def panel_pages(case, flight, point, name: str, planform, section, ref, common, slopes=None) -> list[Page]:
    """The static page of panel ``name`` at one subsonic flight point, its
    dynamic page with DAMP, and its PART page when the case has a PART
    card; ``slopes`` collects each panel's CYB for the next panel's page."""
    page, result = panel_page(case, flight, point, name, planform, section, ref, common)
    slopes = {} if slopes is None else slopes
    pages = [page] + dynamic_pages(case, flight, point, name, result, ref, common,
                                   slopes.get("VERTICAL TAIL"))
    slopes[name] = result.cyb
    if not case.part:
        return pages
    if result.cf is None:
        return pages + [Page(kind="note", marks=[PART_NOT_STRAIGHT_NOTE])]
    return pages + [part_page(case, name, planform, result, ref, common)]


def dynamic_pages(case, flight, point, name: str, result, ref, common, tail_cyb=None) -> list[Page]:
    """With DAMP, the panel's DYNAMIC DERIVATIVES page, printed right after
    its static page (``engine.dynamic.vertical_tail_alone_dynamic``; the
    ventral fin's CLP from the vertical tail's CYB ``tail_cyb``); a marked
    note for a ventral fin alone."""
    if not case.damp:
        return []

    if name == "VERTICAL TAIL":
        tail_cyb = None
    elif tail_cyb is None:
        return [Page(kind="note", marks=[DAMP_NOTE])]
    return vertical_tail_alone_dynamic(case, flight, point, result, ref, {**common, "configuration": name},
                                       clp_side_force_slope=tail_cyb)


def panel_page(case, flight, point, name: str, planform, section, ref, common):
    """(the static page of panel ``name`` at one subsonic flight point, the
    method's result)."""
    roughness = _number(case, "OPTINS", "ROUGFC")
    options = {"roughness_in": roughness} if roughness and roughness > 1e-10 else {}
    cla, thickness, station = section(point)
    result = vertical_tail_alone(planform, flight.alpha_deg, straight=straight_type(case, PANELS[name][0]),
                                 section_cla_per_deg=cla, mach=point.mach, reynolds_per_ft=point.reynolds_per_ft,
                                 thickness_ratio=thickness, thickness_station=round(station, 6),
                                 sref=ref["SREF"], blref=ref["BLREF"], **options)
    block = static_block(vertical_columns(result, len(flight.alpha_deg)), flight.alpha_deg, flight.alpha_given,
                         case.deriv)
    return Page(kind="static", blocks=[block], **{**common, "configuration": name}), result


def transonic_pages(case, flight, point, panels, ref, common) -> list[Page]:
    """A transonic point of one panel alone: the static page with no method
    for CD, CA, CYB, CNB, CLB and the zero lift columns, then the auxiliary
    page the Fortran's transonic path always prints (DOL2: no wing or
    horizontal tail to interpolate), its zero-lift drag and friction NA.
    Observed with the Fortran: a vertical tail alone at M 0.8 with TYPE 1
    (fixtures/dcm/vtail/vtail_007) and TYPE 0 (example 3's fin). Both
    panels together share one auxiliary page (not covered), and a panel
    without TYPE = 1 prints its inboard/outboard rows (not covered)."""
    if len(panels) != 1:
        raise UnsupportedConfiguration("the transonic auxiliary page of a vertical tail with a ventral fin "
                                       "is not implemented yet")
    name, planform, _ = panels[0]
    if not straight_type(case, PANELS[name][0]):
        raise UnsupportedConfiguration("the transonic auxiliary page of a panel without TYPE = 1 "
                                       "is not implemented yet")
    n = len(flight.alpha_deg)
    columns = vertical_columns(_NoMethod(np.zeros(n)), n)
    for column in ("CD", "CYB", "CNB"):
        columns[column][1][0] = int(Flag.NDM)
    columns["CLB"] = (np.full(n, np.nan), np.full(n, int(Flag.NDM)))
    block = static_block(columns, flight.alpha_deg, flight.alpha_given, case.deriv)
    static = Page(kind="static", blocks=[block], **{**common, "configuration": name})
    dynamic = dynamic_pages(case, flight, point, name, _NoMethod(np.zeros(n)), ref, common)
    aux = part_page(case, name, planform, _NoMethod(np.zeros(n)), ref, common)
    theoretical, exposed = aux.blocks[0].rows
    exposed = exposed[:7] + (Cell.marker(Flag.NA), Cell.marker(Flag.NA))
    return [static, *dynamic, replace(aux, blocks=[replace(aux.blocks[0], rows=[theoretical, exposed])])]


class _NoMethod:
    """Place-holder numbers of a page whose cells print NDM or NA."""

    def __init__(self, clb):
        self.cd = self.cyb = self.cnb = self.cf = 0.0
        self.clb = clb


def vertical_tail_alone_pages(case, flight) -> tuple[list[Page], list[str]]:
    """The section pages (NACA-V/-F card or coordinates), then per flight
    point the VERTICAL TAIL and VENTRAL FIN static pages of the panels the
    case has (``transonic_pages`` between STMACH and TSMACH), or an error
    page (supersonic)."""
    ref = vertical_reference(case)
    names = [name for name, (nl, _, _) in PANELS.items() if case.has(nl)]
    pages, panels = [], []
    for name in names:
        before, planform, section = vertical_setup(case, flight, name)
        if not straight_type(case, PANELS[name][0]):
            pages.append(Page(kind="note", notes=[NOT_STRAIGHT[name]]))
        pages += before
        panels.append((name, planform, section))
    config = "-".join(names)
    errors = []
    for point in flight.points:
        common = dict(configuration=config, caseid=case.caseid, condition=condition_cells(point),
                      reference={k: Cell.number(single(v)) for k, v in ref.items()})
        try:
            regime = flight.regime(point.mach)
            if regime == "transonic":
                computed = transonic_pages(case, flight, point, panels, ref, common)
            elif regime != "subsonic":
                raise UnsupportedConfiguration(f"{regime} vertical tail methods are not implemented yet")
            else:
                slopes: dict = {}
                computed = [page for name, planform, section in panels
                            for page in panel_pages(case, flight, point, name, planform, section, ref, common,
                                                    slopes)]
        except NoMethod as exc:
            message = f"MACH {point.mach:.3f}: {exc}"
            errors.append(message)
            pages.append(error_page(point, config, case.caseid, message))
            continue
        pages += computed
    return pages, errors


def _body_depth(case) -> float:
    """STB(59) of routine M29O35: the body's largest depth, max(ZU - ZL)
    when $BODY gives ZU, else twice its largest radius [ft]."""
    body = BodyGeometry.from_namelist(dict(case.namelists["BODY"]))
    if body.zu is not None:
        lower = body.zl if body.zl is not None else np.zeros_like(body.zu)
        return float(np.max(np.asarray(body.zu, float) - np.asarray(lower, float)))
    return float(2.0 * np.max(body.r))


def _horizontal_on_fin(case, fin, xv: float):
    """The horizontal tail as Fig. 5.3.1.1-22B/C see it (SUBLAT, M29O35):
    None without $HTPLNF or with ZH < 0; its height ZH corrected for the
    tail incidence, x_H/c_v (``fin_placement``) and its theoretical area."""
    zh = _number(case, "SYNTHS", "ZH", default=0.0)
    if not case.has("HTPLNF") or zh < 0.0:
        return None, None, None
    tail = Planform.from_namelist(dict(case.namelists["HTPLNF"]))
    incidence = math.radians(_number(case, "SYNTHS", "ALIH", default=0.0))
    corrected = zh - ((tail.semi_span - tail.semi_span_exposed) * tail.tan_sweep(0.0)
                      + tail.x_mac_exposed - tail.mac_exposed / 4.0) * math.sin(incidence)
    quarter = _number(case, "SYNTHS", "XH", default=0.0) + tail.x_mac_quarter_chord
    return corrected, quarter, tail.area


def configuration_sideslip_inputs(case):
    """(panel geometry, sidewash factor, horizontal tail or None) of the
    vertical tail in a case with a wing and a body, as SUBLAT and M29O35
    form them: S_w, cos Lambda_c/4 and A of the wing (A(4), A(43),
    A(120)), z_w = -ZW + c_r/4 sin(ALIW) over the body depth (STB(4),
    STB(59)), the panel's arm and height (``tail_vertical.fin_placement``).
    Reference: USAF DATCOM §5.3.1.1 Eqs. 5.3.1.1-b, -c; Fortran SUBLAT."""
    if not (case.has("WGPLNF") and case.has("BODY")):
        raise UnsupportedConfiguration("the vertical tail in a configuration needs a wing and a body")
    wing = Planform.from_namelist(dict(case.namelists["WGPLNF"]))
    fin = Planform.from_namelist(panel_values(case, "VTPLNF"), vertical=True)
    xv = _number(case, "SYNTHS", "XV", default=0.0)
    zh, quarter, area = _horizontal_on_fin(case, fin, xv)
    vertup = case.get("SYNTHS", "VERTUP")
    place = fin_placement(xcg=_number(case, "SYNTHS", "XCG", default=0.0),
                          zcg=_number(case, "SYNTHS", "ZCG", default=0.0), xv=xv,
                          vertup=True if vertup is None else bool(vertup), mac_le_x=fin.x_mac_leading_edge,
                          mac=fin.mac, mac_z=fin.y_mac + _number(case, "SYNTHS", "ZV", default=0.0), root_chord=fin.chord_root, tip_chord=fin.chord_tip,
                          span=fin.semi_span, tan_le_sweep=fin.tan_sweep(0.0), tail_quarter_mac_x=quarter,
                          zh=_number(case, "SYNTHS", "ZH", default=0.0) if quarter is not None else None)
    wing_height = (-_number(case, "SYNTHS", "ZW", default=0.0)
                   + wing.chord_root / 4.0 * math.sin(math.radians(_number(case, "SYNTHS", "ALIW", default=0.0))))
    sidewash = sidewash_factor(fin_area=fin.area, wing_area=wing.area,
                               cos_quarter_chord_sweep=math.cos(math.radians(wing.sweep_deg(0.25))),
                               wing_height_over_depth=wing_height / _body_depth(case),
                               wing_aspect_ratio=wing.aspect_ratio)
    horizontal = None
    if zh is not None and zh >= 0.0 and place.tail_position is not None:
        horizontal = HorizontalTailOnFin(height=zh, position=place.tail_position, area=area)
    return panel_geometry(fin, arm=place.arm, height=place.height), sidewash, horizontal, fin


def vertical_tail_configuration_page(case, flight, point, section) -> Page:
    """The VERTICAL TAIL page DATCOM prints for a vertical tail in a BUILD
    case with a wing and a body (its CYB, CNB, CLB in the presence of the
    wing-body, SUBLAT; its CD from VTDRAG) at one subsonic point.
    ``section``: point -> (cla, t/c, x/c) as from ``vertical_setup``."""
    ref = vertical_reference(case)
    geometry, sidewash, horizontal, fin = configuration_sideslip_inputs(case)
    cla, thickness, station = section(point)
    roughness = _number(case, "OPTINS", "ROUGFC")
    options = {"roughness_in": roughness} if roughness and roughness > 1e-10 else {}
    cd = vertical_tail_zero_lift_drag(fin, straight=straight_type(case), mach=point.mach,
                                      reynolds_per_ft=point.reynolds_per_ft, thickness_ratio=thickness,
                                      thickness_station=round(station, 6), sref=ref["SREF"], **options)
    cyb, cnb, clb = vertical_tail_sideslip(flight.alpha_deg, geometry=geometry, section_cla_per_deg=cla,
                                           mach=point.mach, sidewash=sidewash, sref=ref["SREF"],
                                           blref=ref["BLREF"], horizontal=horizontal)
    result = VerticalTailAlone(cd=cd, cyb=cyb, cnb=cnb, clb=np.asarray(clb, float))
    block = static_block(vertical_columns(result, len(flight.alpha_deg)), flight.alpha_deg, flight.alpha_given,
                         case.deriv)
    return Page(kind="static", blocks=[block], configuration="VERTICAL TAIL", caseid=case.caseid,
                condition=condition_cells(point), reference={k: Cell.number(single(v)) for k, v in ref.items()})
