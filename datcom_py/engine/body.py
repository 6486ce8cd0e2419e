"""The body alone: the body-alone methods at one flight point
(``body_point``, which every configuration with a body starts from) and
the BODY ALONE pages of a case (``body_alone_pages``).

Reference: the Fortran's body path (lkampoli/DATCOM DIGITAL/datcom.f:
BODYRT and its regime routines, TRSONI/TRSONJ for the transonic
interpolation); the body's auxiliary page is printed when PART is set or
the body is transonic (the Fortran's DOL2 flag).
"""

from __future__ import annotations

from datcom_py.engine.dynamic import body_alone_dynamic
from datcom_py.engine.inputs import number as _number
from datcom_py.engine.pages import (condition_cells, error_page, part_cells, reference_values, single,
                                    static_block)
from datcom_py.errors import UnsupportedConfiguration
from datcom_py.flight import FlightConditions, FlightPoint
from datcom_py.geometry.body import BodyGeometry
from datcom_py.methods.classical.body import body_alone
from datcom_py.results import Cell, Page


def lifting_surfaces(case) -> int:
    """How many of a wing ($WGPLNF) and a horizontal tail ($HTPLNF) the case
    has: the body's transonic interpolation (TRSONI/TRSONJ) runs once per
    surface in the Fortran, which changes the body numbers it prints."""
    return sum(1 for name in ("WGPLNF", "HTPLNF") if case.has(name))


def body_point(case, body, point: FlightPoint, flight: FlightConditions, ref):
    """The body-alone methods at one flight point (``ref``: SREF CBARR BLREF
    XCG ZCG); the wing and horizontal tail present change the transonic
    interpolation (``lifting_surfaces``)."""
    options = {"lifting_surfaces": lifting_surfaces(case)}
    roughness = _number(case, "OPTINS", "ROUGFC")
    if roughness and roughness > 1e-10:  # the Fortran keeps its default below this
        options["roughness"] = roughness
    return body_alone(
        body, mach=point.mach, reynolds_per_ft=point.reynolds_per_ft,
        alpha_deg=flight.alpha_deg, sref=ref["SREF"], cbarr=ref["CBARR"],
        blref=ref["BLREF"], xcg=ref["XCG"], zcg=ref["ZCG"],
        hypersonic=flight.hypersonic, stmach=flight.stmach, tsmach=flight.tsmach, **options)


def body_alone_pages(case, flight: FlightConditions) -> tuple[list[Page], list[str]]:
    body = BodyGeometry.from_namelist(dict(case.namelists["BODY"]))
    ref = reference_values(case)
    missing = [k for k in ("SREF", "CBARR", "BLREF") if ref[k] is None]
    if missing:
        raise UnsupportedConfiguration(f"body alone without OPTINS {', '.join(missing)} "
                                       "is not supported yet")
    pages, errors = [], []
    for point in flight.points:
        common = dict(configuration="BODY ALONE", caseid=case.caseid,
                      condition=condition_cells(point),
                      reference={k: Cell.number(single(v)) for k, v in ref.items()})
        try:
            result = body_point(case, body, point, flight, ref)
        except UnsupportedConfiguration as exc:
            message = f"MACH {point.mach:.3f}: {exc}"
            errors.append(message)
            pages.append(error_page(point, "BODY ALONE", case.caseid, message))
            continue
        block = static_block(result.columns, flight.alpha_deg, flight.alpha_given, case.deriv)
        pages.append(Page(kind="static", blocks=[block], **common))
        if case.damp:  # the DYNAMIC DERIVATIVES page (engine.dynamic)
            before, after = body_alone_dynamic(case, body, point, flight, ref, result, common)
            pages[-1:-1] = before
            pages += after
        if case.part or flight.regime(point.mach) == "transonic":
            pages.append(Page(kind="auxiliary", scalars=part_cells(result.properties), **common))
    return pages, errors
