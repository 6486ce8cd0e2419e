"""The per-case state of the page builders (``Build``: the components'
setups and results, computed once per case and flight point) and the page
of each configuration among BUILD's component pages, one builder per
configuration: ``builder(build, point) -> list[Page]`` (raises
``UnsupportedConfiguration`` where the methods stop). The section pages
of each surface come from ``SECTION_BUILDERS``: ``builder(build) ->
list[Page]``. ``engine.configurations`` registers these builders; the
BUILD loop is ``engine.build``.

Reference: the Fortran's routine OUTPUT (one page per configuration flag
at each flight point) and the component routines each page's builder
names, lkampoli/DATCOM DIGITAL/datcom.f.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Callable

from datcom_py.engine import surface, vertical
from datcom_py.engine import wing_body as wb
from datcom_py.engine import wing_body_tail as wbt
from datcom_py.engine.body import body_point
from datcom_py.engine.pages import condition_cells, not_computed_note, reference_values, single, static_block
from datcom_py.engine.surface import theory_sections
from datcom_py.errors import NoMethod, UnsupportedConfiguration
from datcom_py.geometry.body import BodyGeometry
from datcom_py.geometry.planform import Planform
from datcom_py.results import Cell, Page


@dataclass
class Build:
    """One case's shared state for the page builders: the case, its flight
    conditions and a cache of per-case setups and per-point results keyed
    by the builder, so every page of a point reuses the components'
    results (``once``)."""
    case: object
    flight: object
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
        return dict(configuration=config, caseid=self.case.caseid, condition=condition_cells(point),
                    reference={k: Cell.number(single(v)) for k, v in ref.items()})

    def surface_setup(self, config: str):
        """``engine.surface.surface_setup`` of the wing or horizontal tail, once."""
        return self.once(config, lambda: surface.surface_setup(self.case, self.flight, config))

    def reference(self) -> dict[str, float]:
        """The case's reference values: OPTINS, defaulting (as the Fortran) to the
        wing's area, mean aerodynamic chord and span; without a wing, the
        horizontal tail's; a body alone needs them given."""
        for namelist in ("WGPLNF", "HTPLNF"):
            if self.case.has(namelist):
                planform = self.once(namelist, lambda: Planform.from_namelist(dict(self.case.namelists[namelist])))
                return surface.surface_reference(self.case, planform)
        ref = reference_values(self.case)
        missing = [k for k in ("SREF", "CBARR", "BLREF") if ref[k] is None]
        if missing:
            raise UnsupportedConfiguration(f"no OPTINS {', '.join(missing)} and no wing to default them to")
        return ref

    def body(self):
        """The body's geometry, once."""
        return self.once("body", lambda: BodyGeometry.from_namelist(dict(self.case.namelists["BODY"])))

    def body_result(self, point):
        """The body-alone result at ``point`` (``engine.body.body_point``), once."""
        body = self.body()
        return self.once(f"body@{point.mach}@{point.altitude}@{point.reynolds_per_ft}",
                         lambda: body_point(self.case, body, point, self.flight, self.reference()))

    def surface_result(self, config: str, point):
        """The wing's or horizontal tail's result at ``point``, once."""
        pages, planform, data, _, options = self.surface_setup(config)
        return self.once(f"{config}@{point.mach}@{point.altitude}@{point.reynolds_per_ft}",
                         lambda: surface.surface_result(self.case, self.flight, config, point, planform, data,
                                                        self.reference(), options,
                                                        with_body=self.case.has("BODY")))


def body_alone_page(build: Build, point) -> list[Page]:
    """BODY ALONE: the body-alone methods (``methods.classical.body``)."""
    result = build.body_result(point)
    f = build.flight
    block = static_block(result.columns, f.alpha_deg, f.alpha_given, build.case.deriv)
    return [Page(kind="static", blocks=[block], **build.common("BODY ALONE", point, build.reference()))]


def surface_alone_page(config: str):
    """WING ALONE / HORIZONTAL TAIL: the wing methods (``engine.surface``)
    with the case's reference values, the body's K_W(B) when a body is present."""
    def builder(build: Build, point) -> list[Page]:
        result = build.surface_result(config, point)
        return [surface.surface_static_page(result, build.flight, build.case,
                                            build.common(config, point, build.reference()))]
    return builder


def wing_body_page(build: Build, point) -> list[Page]:
    """WING-BODY: ``methods.classical.wing_body`` on the body-alone and
    wing-alone results (``engine.wing_body``; straight-tapered wings)."""
    pages, planform, data, ref, options = build.surface_setup("WING ALONE")
    if planform.kind != "straight":
        raise UnsupportedConfiguration(f"wing-body with a {planform.kind} wing is not implemented yet")
    body_result = build.body_result(point)
    wing_result = build.surface_result("WING ALONE", point)
    body = build.body()
    geometry, exposed, numbers = build.once("wing-body", lambda: wb._geometry(build.case, body))
    setup = (body, planform, data, ref, geometry, exposed, numbers)
    return [wb.combined_page(build.case, build.flight, point, wing_result, body_result, setup,
                             build.common("WING-BODY", point, ref))]


def surface_section_pages(config: str):
    """The section (and coordinate) pages of the wing or horizontal tail,
    with the wing's not-straight-tapered warning (``engine.surface``)."""
    def builder(build: Build) -> list[Page]:
        return list(build.surface_setup(config)[0])
    return builder


def fin_section_pages(namelist: str, characteristics: str, letter: str, name: str):
    """The section (and coordinate) pages of the vertical tail or ventral
    fin: the section module on its NACA card or coordinates, with the
    Reynolds chord of its own planform (``engine.surface.theory_sections``;
    checked on katiakms__for005, gen_wbhv_003..006, arktools__for005: every
    value of their VERTICAL TAIL section pages). Given characteristics print
    no section page."""
    def builder(build: Build) -> list[Page]:
        if not needs_section_page(build.case, namelist):
            return []
        planform = Planform.from_namelist(dict(build.case.namelists[namelist]))
        return list(theory_sections(build.case, planform, build.flight, characteristics, letter, name)[0])
    return builder


def vertical_tail_page(build: Build, point) -> list[Page]:
    """VERTICAL TAIL in a case with a wing and a body: its sideslip
    derivatives in their presence and its drag (``engine.vertical``),
    subsonic points."""
    case = build.case
    if not (case.has("WGPLNF") and case.has("BODY")):
        raise UnsupportedConfiguration("the vertical tail page without a wing and a body is not implemented yet")
    if build.flight.regime(point.mach) != "subsonic":
        raise UnsupportedConfiguration(f"{build.flight.regime(point.mach)} vertical tail methods "
                                       "are not implemented yet")
    section = build.once("VERTICAL TAIL setup", lambda: vertical.vertical_setup(case, build.flight))[2]
    return [build.once(f"VERTICAL TAIL@{point.mach}@{point.altitude}@{point.reynolds_per_ft}",
                       lambda: vertical.vertical_tail_configuration_page(case, build.flight, point, section))]


def wing_body_tail_page(config: str):
    """A wing-body-tail configuration's page (``engine.wing_body_tail``:
    its static table and, with a wing and a horizontal tail, the downwash
    table), subsonic points; BODY-VERTICAL TAIL and BODY-HORIZONTAL TAIL
    from the same module's component functions."""
    def builder(build: Build, point) -> list[Page]:
        case, f = build.case, build.flight
        if f.regime(point.mach) != "subsonic":
            raise UnsupportedConfiguration(f"{f.regime(point.mach)} {config.lower()} methods "
                                           "are not implemented yet")
        base = {"BODY-VERTICAL TAIL": "WING-BODY-VERTICAL TAIL",
                "BODY-HORIZONTAL TAIL": "WING-BODY-HORIZONTAL TAIL"}.get(config, config)
        tails = build.once(f"{base} setup", lambda: wbt.setup(case, f, base))[1]
        down, missing = None, {}
        if config == "BODY-VERTICAL TAIL":
            columns = wbt.body_vertical_tail_columns(case, f, point, tails)
        elif config == "BODY-HORIZONTAL TAIL":
            tail_setup = build.once("BODY-HORIZONTAL TAIL setup",
                                    lambda: wbt.body_horizontal_tail_setup(case, f))[2]
            columns, missing = wbt.body_horizontal_tail_columns(case, f, point, tail_setup, tails)
        else:
            columns, down, missing = wbt.configuration_columns(case, f, point, tails)
        blocks = [static_block(columns, f.alpha_deg, f.alpha_given, case.deriv)]
        if down is not None:
            blocks.append(wbt.downwash_block(f.alpha_deg, f.alpha_given, down))
        return [Page(kind="static", blocks=blocks, marks=not_computed_note(missing),
                     **build.common(config, point, tails.wing_body[3]))]
    return builder


def needs_section_page(case, namelist: str) -> bool:
    """Whether the Fortran prints a section page for the surface of
    ``namelist``: a NACA card or coordinates in its characteristics namelist."""
    letter = {"WGPLNF": "W", "HTPLNF": "H", "VTPLNF": "V", "VFPLNF": "F"}[namelist]
    characteristics = namelist[:2] + "SCHR"
    return any(s.component == letter for s in case.sections) or \
        "XCORD" in case.namelists.get(characteristics, {})


SECTION_BUILDERS: dict[str, Callable] = {
    "WING": surface_section_pages("WING ALONE"),
    "HORIZONTAL TAIL": surface_section_pages("HORIZONTAL TAIL"),
    "VERTICAL TAIL": fin_section_pages("VTPLNF", "VTSCHR", "V", "VERTICAL TAIL"),
    "VENTRAL FIN": fin_section_pages("VFPLNF", "VFSCHR", "F", "VENTRAL FIN"),
}
