"""The one dispatch of the engine: configuration name -> its page builders,
for BUILD and non-BUILD cases alike, in the Fortran's order.

Each configuration DATCOM prints has one ``Configuration`` entry in
``CONFIGURATIONS`` with up to two builders:

* ``case_pages(case, flight) -> (pages, errors)``: a case whose
  configuration this is (``engine.configuration``), computed as a whole:
  its section pages, then per flight point its pages (static, dynamic,
  flap, auxiliary) or an error page where the methods stop. With
  ``with_build`` it serves a BUILD case too: a single component, or a
  builder that prints BUILD's component pages itself (the wing-body's).
* ``component_page(build, point) -> list[Page]``: its page at one flight
  point among the component pages of a BUILD case (``engine.components``;
  ``build`` the case's ``engine.components.Build``, which computes each
  component once per point). Raises ``UnsupportedConfiguration`` where
  the methods stop.

``case_pages`` picks the builder of a case; a BUILD case whose
configuration has no whole-case builder for BUILD gets ``build_up_pages``:
the section pages, then per flight point the page of every configuration
the Fortran prints (``engine.build.printed_configurations``) from its
``component_page``, followed by its dynamic page with DAMP.

Reference: the Fortran's routine OUTPUT (lkampoli/DATCOM DIGITAL/
datcom.f): per flight point one page per print flag, in the order body,
wing, horizontal tail, vertical tail, ventral fin, body-wing,
body-horizontal tail, body-vertical tail, body-wing-horizontal tail,
body-wing-vertical tail, complete; ``CONFIGURATIONS`` keeps that order.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Callable

from datcom_py.engine import build_dynamic
from datcom_py.engine import components as c
from datcom_py.engine.body import body_alone_pages
from datcom_py.engine.build import (blocked, component_error, extra_pages_note, printed_configurations,
                                    section_prologue)
from datcom_py.engine.components import Build
from datcom_py.engine.surface import surface_alone_pages
from datcom_py.engine.vertical import vertical_tail_alone_pages
from datcom_py.engine.wing_body import wing_body_pages
from datcom_py.engine.wing_body_tail_pages import configuration_pages
from datcom_py.errors import NoMethod, UnsupportedConfiguration
from datcom_py.results import Page


@dataclass(frozen=True)
class Configuration:
    """The page builders of one configuration (see the module docstring)."""
    case_pages: Callable | None = None
    component_page: Callable | None = None
    with_build: bool = True


def _surface_alone(config: str) -> Callable:
    def builder(case, flight):
        return surface_alone_pages(case, flight, config)
    return builder


def _vertical_alone(case, flight):
    """The vertical tail and/or ventral fin alone: all or nothing, as for the
    wing and horizontal tail alone."""
    pages, errors = vertical_tail_alone_pages(case, flight)
    if errors:
        raise UnsupportedConfiguration("; ".join(errors))
    return pages, errors


def _wing_body_tail(config: str) -> Callable:
    def builder(case, flight):
        return configuration_pages(case, flight, config)
    return builder


def _tails(config: str) -> Configuration:
    """A wing-body-tail configuration: as a whole without BUILD; with BUILD
    its page comes after the component pages (``build_up_pages``)."""
    return Configuration(_wing_body_tail(config), c.wing_body_tail_page(config), with_build=False)


CONFIGURATIONS: dict[str, Configuration] = {
    "BODY ALONE": Configuration(body_alone_pages, c.body_alone_page),
    "WING ALONE": Configuration(_surface_alone("WING ALONE"), c.surface_alone_page("WING ALONE")),
    "HORIZONTAL TAIL": Configuration(_surface_alone("HORIZONTAL TAIL"), c.surface_alone_page("HORIZONTAL TAIL")),
    "VERTICAL TAIL": Configuration(_vertical_alone, c.vertical_tail_page),
    "VENTRAL FIN": Configuration(_vertical_alone),
    "VERTICAL TAIL-VENTRAL FIN": Configuration(_vertical_alone),
    "WING-BODY": Configuration(wing_body_pages, c.wing_body_page),
    "BODY-HORIZONTAL TAIL": Configuration(component_page=c.wing_body_tail_page("BODY-HORIZONTAL TAIL")),
    "BODY-VERTICAL TAIL": Configuration(component_page=c.wing_body_tail_page("BODY-VERTICAL TAIL")),
    "WING-BODY-HORIZONTAL TAIL": _tails("WING-BODY-HORIZONTAL TAIL"),
    "WING-BODY-VERTICAL TAIL": _tails("WING-BODY-VERTICAL TAIL"),
    "WING-BODY-VERTICAL TAIL-HORIZONTAL TAIL": _tails("WING-BODY-VERTICAL TAIL-HORIZONTAL TAIL"),
    "WING-BODY-VERTICAL TAIL-VENTRAL FIN": _tails("WING-BODY-VERTICAL TAIL-VENTRAL FIN"),
}


def case_pages(case, flight, config: str) -> tuple[list[Page], list[str]]:
    """The pages of ``case`` (configuration ``config``) and the errors of
    the pages not computed, from the builder ``CONFIGURATIONS`` gives it.
    Raises ``UnsupportedConfiguration`` when no builder covers the case."""
    entry = CONFIGURATIONS.get(config)
    if entry is not None and entry.case_pages is not None and (entry.with_build or not case.build):
        return entry.case_pages(case, flight)
    if case.build:  # component pages of a configuration not computed as a whole
        return build_up_pages(case, flight)
    raise UnsupportedConfiguration(f"configuration {config or 'without components'} is not implemented yet")


def build_up_pages(case, flight) -> tuple[list[Page], list[str]]:
    """Every page the Fortran prints for a BUILD ``case`` that the engine can
    compute, in its order; a marked error page for each one it cannot.
    Returns (pages, errors); ``errors`` names each page not computed.
    Raises ``UnsupportedConfiguration`` when not one page is computed."""
    build = Build(case, flight)
    pages, errors = section_prologue(build)
    configs = printed_configurations(case)
    for point in flight.points:
        pages += build_dynamic.body_warning_pages(build, point)
        for config in configs:
            entry = CONFIGURATIONS.get(config)
            builder = entry.component_page if entry is not None else None
            try:
                reason = blocked(build, config)
                if reason is None and builder is None:
                    reason = "no method for this configuration yet"
                if reason is not None:
                    raise UnsupportedConfiguration(reason)
                computed = builder(build, point)
                pages += computed + _dynamic_after(build, config, point, computed)
            except NoMethod as exc:
                message = f"{config} MACH {point.mach:.3f}: {exc}"
                errors.append(message)
                pages.append(component_error(point, config, case.caseid, message))
    pages += extra_pages_note(case)
    if not any(p.kind in ("static", "section") for p in pages):
        raise UnsupportedConfiguration("; ".join(errors))
    return pages, errors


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
