"""Orchestration: which configuration a case describes, which builder makes
its pages, and the ``Results`` they produce.

Reference: the Fortran's main program and routine CHECK (lkampoli/DATCOM
DIGITAL/datcom.f): the components present follow the namelists (BODY,
WGPLNF, HTPLNF, VTPLNF, VFPLNF), flight points follow FLTCON LOOP (see
``flight``), the static table's XCP is formed at print time from CM/CN (or
CMA/CLA once CM or CN has no method: routine INTERM), derivatives are
printed per degree unless DERIV RAD, and body auxiliary output is printed
when PART is set or the body is transonic (the Fortran's DOL2 flag).

``run_case`` runs DATCOM's input check, names the configuration
(``configuration``) and asks the one dispatch, ``engine.configurations``,
for its pages: ``CONFIGURATIONS`` maps each configuration name, in the
Fortran's order, to its whole-case builder and its BUILD component-page
builder; a BUILD case whose configuration is not computed as a whole gets
the Fortran's build-up (``configurations.build_up_pages``: every component
page the engine can compute, in the Fortran's order, a marked error page
for each other one).

Layout (each layer imports only the layers above it in this list; the
architecture test, ``tests/test_architecture.py``, checks there is no cycle):

* ``inputs``: what the builders read from a case (``number``,
  ``deck_section``, ``SURFACES``);
* ``pages``: the page helpers every builder shares (``static_block``,
  ``condition_cells``, ``error_page``, ``single``, ``not_computed_note``);
* component modules, each taking a case and its ``FlightConditions`` and
  returning results and pages: ``dynamic`` and ``flaps`` (pages added to a
  configuration's), ``surface_part``, ``surface`` (wing or horizontal tail
  alone), ``body`` (body alone; ``body_point`` for every configuration with
  a body), ``vertical``, ``wing_body_cranked``, ``wing_body_supersonic``,
  ``wing_body``, ``wing_body_tail``;
* ``components``: ``Build``, one case's components computed once per
  flight point, and each configuration's BUILD page builder;
* ``build_dynamic`` (BUILD's dynamic pages), ``wing_body_tail_pages``
  (a wing-body-tail case as a whole), ``build`` (which pages BUILD prints);
* ``configurations``: the registry and the dispatch; this package.

Adding a configuration (a canard, a configuration with jet power):

1. its methods in ``datcom_py.methods`` (pure functions, one handbook
   section per module, charts as data);
2. its builder in an engine module of its own that imports those methods,
   the helpers of ``engine.pages`` and the component results it builds on
   (``engine.body.body_point``, ``engine.surface.surface_result``, ...):
   ``case_pages(case, flight) -> (pages, errors)`` for a case of that
   configuration, and/or ``component_page(build, point) -> list[Page]``
   for its page among BUILD's component pages (with ``Build``'s cached
   component results); raise ``UnsupportedConfiguration`` where its
   methods stop, and the point gets a marked error page;
3. one entry ``CONFIGURATIONS[name] = Configuration(case_pages,
   component_page)`` in ``engine.configurations``, under the name DATCOM
   prints, at its place in the Fortran's order.

Nothing else changes: ``run_case`` and the BUILD loop find the builder in
the registry. (A component the engine does not know yet, such as the
canard's namelist, is also named in ``COMPONENTS`` and in
``build.print_flags`` so that ``configuration`` and
``build.printed_configurations`` name its configurations.)
"""

from __future__ import annotations

import os
import traceback

from datcom_py.checks import flap_span_check, major_errors
from datcom_py.engine import flaps
from datcom_py.engine.body import body_point, lifting_surfaces
from datcom_py.engine.configurations import CONFIGURATIONS, Configuration, case_pages
from datcom_py.engine.pages import RAD, condition_cells, fortran_xcp, static_block
from datcom_py.errors import DatcomError, NoMethod, UnsupportedConfiguration
from datcom_py.flight import FlightConditionError, flight_conditions
from datcom_py.results import CaseResult, InternalError, Page, Results

__all__ = ["CONFIGURATIONS", "METHOD_SETS", "RAD", "Configuration", "body_point", "check_methods",
           "condition_cells", "configuration", "fortran_xcp", "lifting_surfaces", "run_case", "run_deck",
           "static_block"]

METHOD_SETS = ("classical",)
# Strict mode: an exception in a case that is not a DatcomError (a bug) is
# re-raised instead of being recorded as the case's internal error. The test
# suite runs strict (tests/conftest.py sets it); DATCOM_PY_STRICT=1 sets it
# for a whole process. Read once, here.
STRICT = os.environ.get("DATCOM_PY_STRICT", "") not in ("", "0")
# namelists that make a case one of DATCOM's special analyses
SPECIAL_CASES = (("LARWB", "LOW ASPECT RATIO WING-BODY"), ("TRNJET", "TRANSVERSE-JET CONTROL"),
                 ("HYPEFF", "HYPERSONIC FLAP"))
COMPONENTS = (("BODY", "BODY"), ("WGPLNF", "WING"), ("HTPLNF", "HORIZONTAL TAIL"),
              ("VTPLNF", "VERTICAL TAIL"), ("VFPLNF", "VENTRAL FIN"))


def check_methods(methods: str) -> str:
    if methods not in METHOD_SETS:
        raise ValueError(f"unknown method set {methods!r}; valid: {', '.join(METHOD_SETS)}")
    return methods


def configuration(case) -> str:
    """The configuration name DATCOM prints for the namelists present."""
    for namelist, name in SPECIAL_CASES:
        if case.has(namelist):
            return name
    present = {name for nl, name in COMPONENTS if case.has(nl)}
    if present == {"BODY"}:
        return "BODY ALONE"
    if present == {"WING"}:
        return "WING ALONE"
    order = ["WING", "BODY", "VERTICAL TAIL", "HORIZONTAL TAIL", "VENTRAL FIN"]
    parts = [p for p in order if p in present]
    if not parts:
        return ""
    if parts[:2] == ["WING", "BODY"]:
        parts = ["WING-BODY"] + parts[2:]
    return "-".join(parts)


def _input_check(case):
    """The Fortran's CHECK: (pages of its messages, flight points or None
    when the case is aborted, the reason)."""
    major = major_errors(case)
    flap = flap_span_check(case)
    try:
        flight = flight_conditions(case)
        lines, reason = flight.messages, None
    except FlightConditionError as exc:
        flight, lines, reason = None, exc.lines, str(exc)
    pages = []
    if flap or major:
        pages.append(Page(kind="input-check", caseid=case.caseid, notes=flap + major))
    if lines:
        pages.append(Page(kind="flight-check", caseid=case.caseid, notes=list(lines)))
    if major:
        reason = "; ".join(line[1:].strip() for line in major[:-2])
    return pages, (None if reason else flight), reason


def _reference_on_error_pages(pages) -> None:
    """An error page stands for a page the Fortran prints with the case's
    reference dimensions (the same on every page of a case): it takes them
    from a computed static page of the case, so the report prints its
    flight-condition block."""
    known = next((p.reference for p in pages if p.kind == "static" and p.reference), None)
    for page in pages:
        if page.kind == "error" and not page.reference and known:
            page.reference = dict(known)


def run_case(case, methods: str = "classical") -> CaseResult:
    """Compute one case. A case DATCOM's own input check aborts gets the
    check's messages as pages and its reason in ``errors``. Raises
    ``UnsupportedConfiguration`` for a configuration not implemented yet."""
    check_methods(methods)
    pages, flight, reason = _input_check(case)
    if flight is None:  # an "aborted" page: the report adds nothing of ours
        pages.append(Page(kind="aborted", caseid=case.caseid, notes=[reason]))
        message = f"case aborted by the DATCOM input check: {reason}"
        return CaseResult(index=case.index, caseid=case.caseid, pages=pages,
                          errors=[message], input_error=message)
    computed, errors = case_pages(case, flight, configuration(case))  # engine.configurations
    if not any(p.kind != "error" for p in computed):
        raise UnsupportedConfiguration("; ".join(errors))
    _reference_on_error_pages(computed)
    return CaseResult(index=case.index, caseid=case.caseid, pages=pages + computed,
                      errors=errors)


def _failed_case(case, **fields) -> CaseResult:
    """A case that raised: DATCOM's own input-check pages still print."""
    try:
        pages = _input_check(case)[0]
    except Exception:  # noqa: BLE001 - the case's first exception is the one recorded
        pages = []
    return CaseResult(index=case.index, caseid=case.caseid, pages=pages, **fields)


def run_deck(deck, methods: str = "classical", *, strict: bool | None = None) -> Results:
    """Every runnable case of ``deck``; a case that fails keeps its error in
    its ``CaseResult`` and the other cases still run: a declared
    ``NoMethod`` in ``errors`` (the report marks the case not computed),
    another ``DatcomError`` (an input the engine refuses) in ``errors`` and
    ``input_error``, any other exception (a bug) in ``internal_error``,
    or re-raised when ``strict`` (default: ``STRICT``)."""
    check_methods(methods)
    strict = STRICT if strict is None else strict
    results = Results(source=deck.file)
    flap_run = flaps.start_run()  # the Fortran's flap state lasts the whole run
    try:
        for case in deck.cases:
            results.cases.append(_run_one(case, methods, strict))
    finally:
        flaps.end_run(flap_run)
    return results


def _run_one(case, methods: str, strict: bool) -> CaseResult:
    if not case.runnable:
        return CaseResult(index=case.index, caseid=case.caseid)
    try:
        return run_case(case, methods)
    except NoMethod as exc:  # declared: the case is marked not computed
        return _failed_case(case, errors=[str(exc)])
    except DatcomError as exc:  # the engine refuses the case's input
        return _failed_case(case, errors=[str(exc)], input_error=str(exc))
    except Exception as exc:  # a bug: one bad case must not stop the deck
        if strict:
            raise
        error = InternalError(type(exc).__name__, str(exc),
                              "".join(traceback.format_exception(exc)))
        return _failed_case(case, internal_error=error)
