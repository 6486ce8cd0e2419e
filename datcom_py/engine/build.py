"""Component build-up: the configurations the Fortran prints for a case, in
its order, and the pages the engine can compute for each of them.

Reference: the Fortran's routine CHECK ("SET IOM PRINT FLAGS": PBODY,
PWING, PHT, PVT, PVF, PBW, PBH, PBV, PBWH, PBWV, PBWHV from BODY, WGPLNF,
HTPLNF, VTPLNF/TVTPAN, VFPLNF and BUILD), routine OUTPUT (per flight
point, one page per flag in the order body, wing, horizontal tail,
vertical tail, ventral fin, body-wing, body-horizontal tail, body-vertical
tail, body-wing-horizontal tail, body-wing-vertical tail, complete) and
the names routine HEADR prints (FORMATs 1280-1920), lkampoli/DATCOM
DIGITAL/datcom.f. Order checked on ``shared/oracle`` lkampoli__ex3 and
katiakms__for005: the section pages once (wing, horizontal tail, vertical
tail, ventral fin), then per flight point every configuration's page.

``PAGE_BUILDERS`` maps a configuration name to ``builder(build, point) ->
list[Page]`` (raises ``UnsupportedConfiguration`` where the methods stop);
``SECTION_BUILDERS`` maps a surface to ``builder(build) -> list[Page]``
(its section pages). Registering a new configuration is one line. A page
without a builder, or whose builder raises, prints as a marked error page
naming what is missing, never as invented numbers.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Callable

from datcom_py.engine import build_dynamic
from datcom_py.errors import NoMethod, UnsupportedConfiguration
from datcom_py.results import Cell, Note, Page

# EXPRnn variables (experimental data replacing a method's result) and the
# components whose pages they change; a page containing one is not computed
EXPERIMENT_COMPONENTS = {
    "B": ("CDB", "CLB", "CMB", "CLAB", "CMAB"),
    "W": ("CDW", "CLW", "CMW", "CLAW", "CMAW", "ALPOW", "ALPLW", "ACLMW", "CLMW"),
    "H": ("CDH", "CLH", "CMH", "CLAH", "CMAH", "ALPOH", "ALPLH", "ACLMH", "CLMH"),
    "WB": ("CDWB", "CLWB", "CMWB", "CLAWB", "CMAWB"),
    "D": ("QOQINF", "EPSLON", "DEODA"),
    "V": ("CDV",),
}
# namelists that add pages of their own after the configurations' pages
EXTRA_PAGE_NAMELISTS = {"SYMFLP": "FLAP", "ASYFLP": "CONTROL", "PROPWR": "POWER EFFECTS",
                        "JETPWR": "POWER EFFECTS", "CONTAB": "CONTROL TAB"}
SURFACE_NAMES = (("WGPLNF", "WING"), ("HTPLNF", "HORIZONTAL TAIL"), ("VTPLNF", "VERTICAL TAIL"),
                 ("VFPLNF", "VENTRAL FIN"))


def _vertical_name(case, prefix: str, *, ventral: bool) -> str:
    """HEADR's name for a configuration with a vertical tail, a twin
    vertical panel ($TVTPAN) and/or a ventral fin (FORMATs 1320, 1450,
    1530-1560, 1640, 1660-1700, 1810-1920)."""
    vt, twin = case.has("VTPLNF"), case.has("TVTPAN")
    parts = [prefix] if prefix else []
    if vt:
        parts.append("VERTICAL TAIL")
    if ventral and case.has("VFPLNF"):
        parts.append("VENTRAL FIN")
    if twin:
        parts.append("TWIN VERTICAL PANEL")
    return "-".join(parts)


def _complete_name(case) -> str:
    """HEADR's name of the body-wing-horizontal tail-vertical tail page
    (ICONF 10): the vertical tail after the horizontal tail, unless a
    ventral fin or a twin panel puts it after (FORMATs 1450, 1550-1560, 1890-1920)."""
    if case.has("VFPLNF") or case.has("TVTPAN"):
        return _vertical_name(case, "WING-BODY-HORIZONTAL TAIL", ventral=True)
    return "WING-BODY-VERTICAL TAIL-HORIZONTAL TAIL"


def print_flags(case) -> dict[str, bool]:
    """CHECK's print flags, then OUTPUT's condition for each page (which adds
    every component page of the components present when BUILD is set)."""
    bo, wg, ht = case.has("BODY"), case.has("WGPLNF"), case.has("HTPLNF")
    vtpl, vf, build = case.has("VTPLNF"), case.has("VFPLNF"), case.build
    vt = vtpl or case.has("TVTPAN")
    p = dict.fromkeys(("B", "W", "H", "V", "F", "BW", "BH", "BV", "BWH", "BWV", "BWHV"), False)
    if not bo or build:
        p.update(B=bo, W=wg, H=ht, F=vf, V=vt)
    if bo:
        if not wg or build:
            p["BW"] |= wg
            p["BH"] |= ht
            p["BV"] |= vt
            p["BWH"] |= wg and ht
            p["BWV"] |= wg and vt
            p["B"] |= not ht and not vt
        if wg:
            p["BWHV"] |= ht and vt
            p["BWV"] |= not ht and vt
            p["BWH"] |= ht and not vt
            p["BW"] |= not ht and not vt
    also = {"B": bo, "W": wg, "H": ht, "V": vtpl, "F": vf, "BW": bo and wg, "BH": bo and ht,
            "BV": bo and vtpl, "BWH": bo and wg and ht, "BWV": bo and wg and vtpl, "BWHV": False}
    return {k: p[k] or (build and also[k]) for k in p}


def printed_configurations(case) -> list[str]:
    """The configurations whose pages the Fortran prints at each flight
    point of ``case``, in its order (routine OUTPUT)."""
    names = {"B": "BODY ALONE", "W": "WING ALONE", "H": "HORIZONTAL TAIL",
             "V": _vertical_name(case, "", ventral=False), "F": "VENTRAL FIN", "BW": "WING-BODY",
             "BH": "BODY-HORIZONTAL TAIL", "BV": _vertical_name(case, "BODY", ventral=True),
             "BWH": "WING-BODY-HORIZONTAL TAIL", "BWV": _vertical_name(case, "WING-BODY", ventral=True),
             "BWHV": _complete_name(case)}
    flags = print_flags(case)
    return [names[k] for k in names if flags[k] and names[k]]


def components_of(config: str) -> set[str]:
    """The component letters (B W H V F) of a configuration name."""
    text = config.replace("WING-BODY", "WING-BODY ").replace("BODY ALONE", "BODY")
    out = set()
    for word, letter in (("BODY", "B"), ("WING", "W"), ("HORIZONTAL", "H"), ("VERTICAL", "V"),
                         ("VENTRAL", "F")):
        if word in text:
            out.add(letter)
    return out


def experiment_blocks(case, config: str) -> list[str]:
    """The EXPRnn namelists whose experimental data replace results of
    ``config`` (a wing-body value changes every configuration with both)."""
    parts = components_of(config)
    found = []
    for name, values in case.namelists.items():
        if not name.startswith("EXPR"):
            continue
        for key, variables in EXPERIMENT_COMPONENTS.items():
            letters = {"WB": {"W", "B"}, "D": {"W", "H"}}.get(key, {key})
            if letters <= parts and any(v in values for v in variables):
                found.append(name)
                break
    return sorted(set(found))


@dataclass
class Build:
    """One case's shared state for the page builders: the engine helpers
    (static_block, condition_cells, error_page, single), the body-point
    function, and a cache of per-case setups keyed by the builder."""
    case: object
    flight: object
    helpers: tuple
    body_point: Callable
    cache: dict = field(default_factory=dict)

    def once(self, key: str, make: Callable):
        """``make()`` the first time, then its result (or its error) again."""
        if key not in self.cache:
            try:
                self.cache[key] = (make(), None)
            except NoMethod as exc:
                self.cache[key] = (None, exc)
        value, error = self.cache[key]
        if error is not None:
            raise error
        return value

    def common(self, config: str, point, ref) -> dict:
        _, condition_cells, _, single = self.helpers
        return dict(configuration=config, caseid=self.case.caseid, condition=condition_cells(point),
                    reference={k: Cell.number(single(v)) for k, v in ref.items()})


def _surface(build: Build, config: str):
    from datcom_py.engine import surface
    return build.once(config, lambda: surface.surface_setup(build.case, build.flight, config))


def reference(build: Build) -> dict[str, float]:
    """The case's reference values: OPTINS, defaulting (as the Fortran) to the
    wing's area, mean aerodynamic chord and span; without a wing, the
    horizontal tail's; a body alone needs them given."""
    from datcom_py.engine import reference_values
    from datcom_py.engine.surface import surface_reference
    from datcom_py.geometry.planform import Planform

    for namelist in ("WGPLNF", "HTPLNF"):
        if build.case.has(namelist):
            planform = build.once(namelist, lambda: Planform.from_namelist(dict(build.case.namelists[namelist])))
            return surface_reference(build.case, planform)
    ref = reference_values(build.case)
    missing = [k for k in ("SREF", "CBARR", "BLREF") if ref[k] is None]
    if missing:
        raise UnsupportedConfiguration(f"no OPTINS {', '.join(missing)} and no wing to default them to")
    return ref


def _body(build: Build):
    from datcom_py.geometry.body import BodyGeometry

    return build.once("body", lambda: BodyGeometry.from_namelist(dict(build.case.namelists["BODY"])))


def _body_result(build: Build, point):
    body = _body(build)
    return build.once(f"body@{point.mach}@{point.altitude}@{point.reynolds_per_ft}",
                      lambda: build.body_point(build.case, body, point, build.flight, reference(build)))


def _surface_result(build: Build, config: str, point):
    from datcom_py.engine import surface

    pages, planform, data, _, options = _surface(build, config)
    return build.once(f"{config}@{point.mach}@{point.altitude}@{point.reynolds_per_ft}",
                      lambda: surface.surface_result(build.case, build.flight, config, point, planform, data,
                                                     reference(build), options,
                                                     with_body=build.case.has("BODY")))


def body_alone_page(build: Build, point) -> list[Page]:
    """BODY ALONE: the body-alone methods (``methods.classical.body``)."""
    static_block = build.helpers[0]
    result = _body_result(build, point)
    f = build.flight
    block = static_block(result.columns, f.alpha_deg, f.alpha_given, build.case.deriv)
    return [Page(kind="static", blocks=[block], **build.common("BODY ALONE", point, reference(build)))]


def surface_alone_page(config: str):
    """WING ALONE / HORIZONTAL TAIL: the wing methods (``engine.surface``)
    with the case's reference values, the body's K_W(B) when a body is present."""
    def builder(build: Build, point) -> list[Page]:
        from datcom_py.engine import surface

        result = _surface_result(build, config, point)
        return [surface.surface_static_page(result, build.flight, build.case,
                                            build.common(config, point, reference(build)), build.helpers[0])]
    return builder


def wing_body_page(build: Build, point) -> list[Page]:
    """WING-BODY: ``methods.classical.wing_body`` on the body-alone and
    wing-alone results (``engine.wing_body``; straight-tapered wings)."""
    from datcom_py.engine import wing_body as wb

    pages, planform, data, ref, options = _surface(build, "WING ALONE")
    if planform.kind != "straight":
        raise UnsupportedConfiguration(f"wing-body with a {planform.kind} wing is not implemented yet")
    body_result = _body_result(build, point)
    wing_result = _surface_result(build, "WING ALONE", point)
    body = _body(build)
    geometry, exposed, numbers = build.once("wing-body", lambda: wb._geometry(build.case, body))
    setup = (body, planform, data, ref, geometry, exposed, numbers)
    return [wb.combined_page(build.case, build.flight, point, wing_result, body_result, setup,
                             build.common("WING-BODY", point, ref), build.helpers[0])]


def surface_section_pages(config: str):
    """The section (and coordinate) pages of the wing or horizontal tail,
    with the wing's not-straight-tapered warning (``engine.surface``)."""
    def builder(build: Build) -> list[Page]:
        return list(_surface(build, config)[0])
    return builder


def fin_section_pages(namelist: str, characteristics: str, letter: str, name: str):
    """The section (and coordinate) pages of the vertical tail or ventral
    fin: the section module on its NACA card or coordinates, with the
    Reynolds chord of its own planform (``engine.surface.theory_sections``;
    checked on katiakms__for005, gen_wbhv_003..006, arktools__for005: every
    value of their VERTICAL TAIL section pages). Given characteristics print
    no section page."""
    def builder(build: Build) -> list[Page]:
        from datcom_py.engine.surface import theory_sections
        from datcom_py.geometry.planform import Planform

        if not needs_section_page(build.case, namelist):
            return []
        planform = Planform.from_namelist(dict(build.case.namelists[namelist]))
        return list(theory_sections(build.case, planform, build.flight, characteristics, letter, name)[0])
    return builder


def vertical_tail_page(build: Build, point) -> list[Page]:
    """VERTICAL TAIL in a case with a wing and a body: its sideslip
    derivatives in their presence and its drag (``engine.vertical``),
    subsonic points."""
    from datcom_py.engine import vertical

    case = build.case
    if not (case.has("WGPLNF") and case.has("BODY")):
        raise UnsupportedConfiguration("the vertical tail page without a wing and a body is not implemented yet")
    if build.flight.regime(point.mach) != "subsonic":
        raise UnsupportedConfiguration(f"{build.flight.regime(point.mach)} vertical tail methods "
                                       "are not implemented yet")
    section = build.once("VERTICAL TAIL setup", lambda: vertical.vertical_setup(case, build.flight))[2]
    return [build.once(f"VERTICAL TAIL@{point.mach}@{point.altitude}@{point.reynolds_per_ft}",
                       lambda: vertical.vertical_tail_configuration_page(case, build.flight, point, section,
                                                                         build.helpers))]


def wing_body_tail_page(config: str):
    """A wing-body-tail configuration's page (``engine.wing_body_tail``:
    its static table and, with a wing and a horizontal tail, the downwash
    table), subsonic points; BODY-VERTICAL TAIL and BODY-HORIZONTAL TAIL
    from the same module's component functions."""
    def builder(build: Build, point) -> list[Page]:
        from datcom_py.engine import wing_body_tail as wbt
        from datcom_py.engine.surface import not_computed_note

        case, f = build.case, build.flight
        if f.regime(point.mach) != "subsonic":
            raise UnsupportedConfiguration(f"{f.regime(point.mach)} {config.lower()} methods "
                                           "are not implemented yet")
        base = {"BODY-VERTICAL TAIL": "WING-BODY-VERTICAL TAIL",
                "BODY-HORIZONTAL TAIL": "WING-BODY-HORIZONTAL TAIL"}.get(config, config)
        tails = build.once(f"{base} setup", lambda: wbt.setup(case, f, base))[1]
        down, missing = None, {}
        if config == "BODY-VERTICAL TAIL":
            columns = wbt.body_vertical_tail_columns(case, f, point, tails, build.body_point)
        elif config == "BODY-HORIZONTAL TAIL":
            tail_setup = build.once("BODY-HORIZONTAL TAIL setup",
                                    lambda: wbt.body_horizontal_tail_setup(case, f))[2]
            columns, missing = wbt.body_horizontal_tail_columns(case, f, point, tail_setup, tails,
                                                                build.body_point)
        else:
            columns, down, missing = wbt.configuration_columns(case, f, point, tails, build.body_point)
        static_block = build.helpers[0]
        blocks = [static_block(columns, f.alpha_deg, f.alpha_given, case.deriv)]
        if down is not None:
            blocks.append(wbt.downwash_block(f.alpha_deg, f.alpha_given, down))
        return [Page(kind="static", blocks=blocks, marks=not_computed_note(missing),
                     **build.common(config, point, tails.wing_body[3]))]
    return builder


PAGE_BUILDERS: dict[str, Callable] = {
    "BODY ALONE": body_alone_page,
    "WING ALONE": surface_alone_page("WING ALONE"),
    "HORIZONTAL TAIL": surface_alone_page("HORIZONTAL TAIL"),
    "WING-BODY": wing_body_page,
    "VERTICAL TAIL": vertical_tail_page,
    **{config: wing_body_tail_page(config) for config in (
        "BODY-VERTICAL TAIL", "BODY-HORIZONTAL TAIL", "WING-BODY-HORIZONTAL TAIL", "WING-BODY-VERTICAL TAIL",
        "WING-BODY-VERTICAL TAIL-HORIZONTAL TAIL", "WING-BODY-VERTICAL TAIL-VENTRAL FIN")},
}
SECTION_BUILDERS: dict[str, Callable] = {
    "WING": surface_section_pages("WING ALONE"),
    "HORIZONTAL TAIL": surface_section_pages("HORIZONTAL TAIL"),
    "VERTICAL TAIL": fin_section_pages("VTPLNF", "VTSCHR", "V", "VERTICAL TAIL"),
    "VENTRAL FIN": fin_section_pages("VFPLNF", "VFSCHR", "F", "VENTRAL FIN"),
}


def needs_section_page(case, namelist: str) -> bool:
    """Whether the Fortran prints a section page for the surface of
    ``namelist``: a NACA card or coordinates in its characteristics namelist."""
    letter = {"WGPLNF": "W", "HTPLNF": "H", "VTPLNF": "V", "VFPLNF": "F"}[namelist]
    characteristics = namelist[:2] + "SCHR"
    return any(s.component == letter for s in case.sections) or \
        "XCORD" in case.namelists.get(characteristics, {})


def component_error(point, config: str, caseid: str, message: str, error_page) -> Page:
    page = error_page(point, config, caseid, message)
    page.title = "component"
    return page


def section_prologue(build: Build) -> tuple[list[Page], list[str]]:
    """The section pages of every surface present, in the Fortran's order;
    a marked note for one the engine cannot make."""
    pages, errors = [], []
    for namelist, name in SURFACE_NAMES:
        if not build.case.has(namelist):
            continue
        builder = SECTION_BUILDERS.get(name)
        try:
            if builder is None:
                if needs_section_page(build.case, namelist):
                    raise UnsupportedConfiguration("no section module for this surface yet")
                continue
            pages += builder(build)
        except NoMethod as exc:
            message = f"{name} SECTION DEFINITION: {exc}"
            errors.append(message)
            pages.append(Page(kind="error", configuration=f"{name} SECTION DEFINITION", title="component",
                              notes=[message]))
    return pages, errors


def _blocked(build: Build, config: str) -> str | None:
    expr = experiment_blocks(build.case, config)
    if expr:
        return f"experimental data ({', '.join(expr)}) replacing results is not implemented yet"
    if build.case.has("GRNDEF") and components_of(config) & {"W", "H"}:
        return "ground effects ($GRNDEF) are not implemented yet"
    return None


def extra_pages_note(case) -> list[Page]:
    """A marked line for the pages the Fortran adds after the configurations
    (flaps, controls, power, ground effect, trim, dynamic derivatives)."""
    kinds = sorted({label for name, label in EXTRA_PAGE_NAMELISTS.items() if case.has(name)})
    if case.trim:
        kinds.append("TRIM")
    if case.part:
        kinds.append("AUXILIARY AND PARTIAL OUTPUT")
    if not kinds:
        return []
    return [Page(kind="note", marks=[Note(f"{', '.join(kinds)} PAGES", "NOT IMPLEMENTED YET",
                                          verb="NOT PRINTED")])]


def _dynamic_after(build: Build, config: str, point, pages: list[Page]) -> list[Page]:
    """The dynamic page after the static page of ``config`` (DAMP): with
    the heading of the last static page (configuration, caseid, condition,
    reference); none when no static page was made."""
    static = [p for p in pages if p.kind == "static"]
    if not static:
        return []
    return build_dynamic.dynamic_pages(build, config, point, _common_of(static[-1]))


def _common_of(static: Page) -> dict:
    return dict(configuration=static.configuration, caseid=static.caseid, condition=static.condition,
                reference=static.reference)


def build_pages(case, flight, helpers, body_point) -> tuple[list[Page], list[str]]:
    """Every page the Fortran prints for ``case`` that the engine can
    compute, in its order; a marked error page for each one it cannot.
    Returns (pages, errors); ``errors`` names each page not computed."""
    build = Build(case, flight, helpers, body_point)
    error_page = helpers[2]
    pages, errors = section_prologue(build)
    configs = printed_configurations(case)
    for point in flight.points:
        pages += build_dynamic.body_warning_pages(build, point)
        for config in configs:
            builder = PAGE_BUILDERS.get(config)
            try:
                reason = _blocked(build, config)
                if reason is None and builder is None:
                    reason = "no method for this configuration yet"
                if reason is not None:
                    raise UnsupportedConfiguration(reason)
                computed = builder(build, point)
                pages += computed + _dynamic_after(build, config, point, computed)
            except NoMethod as exc:
                message = f"{config} MACH {point.mach:.3f}: {exc}"
                errors.append(message)
                pages.append(component_error(point, config, case.caseid, message, error_page))
    return pages + extra_pages_note(case), errors
