"""The pages of a wing-body-tail case without BUILD (WING-BODY-HORIZONTAL
TAIL, WING-BODY-VERTICAL TAIL, WING-BODY-VERTICAL TAIL-HORIZONTAL TAIL,
WING-BODY-VERTICAL TAIL-VENTRAL FIN): the section pages, then per flight
point the configuration's static page with its downwash table
(``engine.wing_body_tail``), its DYNAMIC DERIVATIVES page with DAMP
(``engine.build_dynamic``, as in a BUILD deck) and its flap page with
SYMFLP (``engine.flaps``); marked notes for the BUILD, PART and TRIM
pages not made.

Reference: the Fortran's subsonic executive and HEADR (lkampoli/DATCOM
DIGITAL/datcom.f); page layout checked on ``shared/oracle-gen/gen_wbhv_*``.
"""

from __future__ import annotations

import numpy as np

from datcom_py.engine import build_dynamic, surface
from datcom_py.engine.components import Build
from datcom_py.engine.flaps import tail_flap_pages
from datcom_py.engine.pages import condition_cells, error_page, not_computed_note, single, static_block
from datcom_py.engine.wing_body_tail import (TailSetup, configuration_columns, downwash_block,
                                             horizontal_tail_result, setup)
from datcom_py.errors import NoMethod, UnsupportedConfiguration
from datcom_py.results import Cell, Note, Page

BUILD_NOTE = Note("BUILD: COMPONENT PAGES OF THE WING-BODY-TAIL CONFIGURATION", verb="NOT PRINTED")
PART_NOTE = Note("PART: AUXILIARY PAGES OF THE WING-BODY-TAIL CONFIGURATION", verb="NOT PRINTED")
TRIM_NOTE = Note("TRIM: WING-BODY-TAIL TRIM PAGES", verb="NOT PRINTED")
FLAP_NOTE = Note("SYMFLP: WING-BODY-TAIL FLAP PAGES", verb="NOT PRINTED")


def _flap_pages(case, flight, point, tails: TailSetup, ref, down, common) -> list[Page]:
    """The $SYMFLP page of the point: on the horizontal tail when the
    configuration has one (``engine.flaps.tail_flap_pages``), else
    FLAP_NOTE (a wing flap of a wing-body-vertical-tail is not printed)."""
    if tails.horizontal is None or not tails.with_horizontal or down is None:
        return [Page(kind="note", marks=[FLAP_NOTE])]
    wing, data = tails.wing_body[1:3]
    wing_result = surface.surface_result(case, flight, "WING ALONE", point, wing, data, ref, tails.wing_options,
                                         with_body=True)
    tail_result = horizontal_tail_result(case, flight, point, tails, ref)
    epsilon = np.asarray(down["EPSLON"][0], float)
    return tail_flap_pages(case, flight, point, tails.horizontal, tail_result, wing_result, epsilon, ref, common)


def configuration_pages(case, flight, config) -> tuple[list[Page], list[str]]:
    """The section pages, then per flight point the configuration's static
    page (with the downwash table when there is a horizontal tail), or an
    error page for a point the methods do not cover. Same contract as
    ``engine.wing_body.wing_body_pages``; ``config`` one of
    ``wing_body_tail.CONFIGURATIONS``."""
    pages, tails = setup(case, flight, config)
    ref = tails.wing_body[3]
    build = Build(case, flight)  # the components' dynamic derivatives, once per point
    errors = []
    for point in flight.points:
        common = dict(configuration=config, caseid=case.caseid, condition=condition_cells(point),
                      reference={k: Cell.number(single(v)) for k, v in ref.items()})
        try:
            if flight.regime(point.mach) != "subsonic":
                raise UnsupportedConfiguration(f"{flight.regime(point.mach)} wing-body-tail methods "
                                               "are not implemented yet")
            columns, down, missing = configuration_columns(case, flight, point, tails)
        except NoMethod as exc:
            message = f"MACH {point.mach:.3f}: {exc}"
            errors.append(message)
            pages.append(error_page(point, config, case.caseid, message))
            continue
        blocks = [static_block(columns, flight.alpha_deg, flight.alpha_given, case.deriv)]
        if down is not None:
            blocks.append(downwash_block(flight.alpha_deg, flight.alpha_given, down))
        pages += build_dynamic.body_warning_pages(build, point)  # DYNBOD's, before the point's page
        pages.append(Page(kind="static", blocks=blocks, marks=not_computed_note(missing), **common))
        pages += build_dynamic.dynamic_pages(build, config, point, common)
        for flag, note in ((case.build, BUILD_NOTE), (case.part, PART_NOTE)):
            if flag:
                pages.append(Page(kind="note", marks=[note]))
        if case.has("SYMFLP"):  # the Fortran's flap page precedes its trim pages
            pages += _flap_pages(case, flight, point, tails, ref, down, common)
        if case.trim:
            pages.append(Page(kind="note", marks=[TRIM_NOTE]))
    if not any(p.configuration == config and p.kind == "static" for p in pages):
        raise UnsupportedConfiguration("; ".join(errors))
    return pages, errors
