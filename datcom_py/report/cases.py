"""One case of the report: its input-card list, the INPUT DIMENSIONS line,
its result pages, or the note of why it has none.

Layout copied from the Fortran's reports (``shared/oracle/*/datcom.out``).
"""

from __future__ import annotations

from datcom_py.report.auxiliary import auxiliary_lines
from datcom_py.report.dynamic import dynamic_lines
from datcom_py.report.flaps import flap_lines
from datcom_py.report.header import CONTROL_CODES, card_line
from datcom_py.report.notes import mark_lines
from datcom_py.report.planform import coordinate_lines, planform_lines, wing_body_lines
from datcom_py.report.section import section_lines
from datcom_py.report.page import STATIC_SUBTITLE, STATIC_TITLE, flight_lines
from datcom_py.report.static import page_heading, static_lines
from datcom_py.report.units import print_units

LIST_TITLE = "1          THE FOLLOWING IS A LIST OF ALL INPUT CARDS FOR THIS CASE."
NOT_RUN = " ERROR(S),THIS CASE NOT RUN"
CHECK_KINDS = ("input-check", "flight-check")  # DATCOM's own input messages
# "aborted": DATCOM's input check stops the case; it prints nothing more
WRITERS = {"static": static_lines, "auxiliary": auxiliary_lines, "section": section_lines,
           "highlift": flap_lines}
WRITERS["dynamic"] = dynamic_lines  # DAMP pages (report.dynamic)


def _bad_cards(deck) -> set[str]:
    return {e.card.rstrip() for e in tuple(deck.errors)
            if getattr(e, "code", None) in CONTROL_CODES and getattr(e, "card", "")}


def card_list(case, deck) -> list[str]:
    bad = _bad_cards(deck)
    lines = [LIST_TITLE, "0"]
    for card in case.cards:
        lines.append(card_line(card))
        if card.rstrip() in bad:  # the Fortran repeats the card after the note
            lines += [" ERROR IN CARD BELOW", card_line(card)]
    return lines


def _scale(case) -> float:
    value = case.get("SYNTHS", "SCALE")
    return float(value) if value and value > 1e-30 else 1.0


def error_note(messages: list[str]) -> list[str]:
    """A case the engine could not run: a marked note instead of its pages."""
    lines = ["0*** DATCOM-PY ERROR *** THIS CASE WAS NOT COMPUTED:"]
    lines += [f"0    {m}" for m in messages]
    return lines


def component_error_note(page) -> list[str]:
    """In place of one page of a BUILD case the engine could not compute:
    a marked note naming the configuration, the flight point and why."""
    what = page.configuration or "PAGE"
    if page.configuration and not page.configuration.endswith("SECTION DEFINITION"):
        what += " CONFIGURATION"
    return [f"0*** DATCOM-PY ERROR *** {what} NOT COMPUTED:"] + [f"0    {m}" for m in page.notes]


def error_page_lines(page, units, scale: float) -> list[str]:
    """A flight point whose page could not be computed: the page heading and
    the flight-condition block as the Fortran prints them (they are known),
    then the marked note in place of the table."""
    note = component_error_note(page) if page.title == "component" else error_note(page.notes)
    if not (page.condition and page.reference and page.configuration):
        return note
    return page_heading(STATIC_TITLE, STATIC_SUBTITLE, page) + [" "] + flight_lines(page, units, scale) + note


def dump_note(case) -> list[str]:
    """Where the Fortran prints its DUMP listings (after the INPUT
    DIMENSIONS line): its internal arrays (BD, WB, A, B, ...) are not
    datcom-py's, so a marked line says they are not printed."""
    if not case.dump:
        return []
    return [f"0*** DATCOM-PY: DUMP {' '.join(dict.fromkeys(case.dump))} NOT PRINTED "
            "(THE FORTRAN'S INTERNAL ARRAYS ARE NOT AVAILABLE IN DATCOM-PY)"]


def case_lines(case, result, deck) -> list[str]:
    lines = card_list(case, deck)
    if not case.runnable:
        return lines + [NOT_RUN, "1"]
    units = print_units(case.dim)
    scale = _scale(case)
    pages = list(result.pages) if result is not None else []
    for page in pages:
        if page.kind == "input-check":
            lines += page.notes
    lines += [f"0 INPUT DIMENSIONS ARE IN {units.label}, SCALE FACTOR IS {scale:.4f}", ""]
    if result is None:
        return lines + error_note(["no result for this case"])
    computed = [p for p in pages if p.kind not in CHECK_KINDS]
    if any(p.kind not in CHECK_KINDS + ("aborted",) for p in pages):
        lines += dump_note(case)
    for page in pages:
        writer = WRITERS.get(page.kind)
        if page.kind == "flight-check":
            lines += page.notes
        elif page.kind == "error":
            lines += error_page_lines(page, units, scale)
        elif page.kind == "note":  # datcom-py's marks, or lines printed as they stand
            lines += mark_lines(page) + page.notes
        elif writer in (static_lines, dynamic_lines):
            lines += writer(page, units, case.deriv, scale)
        elif writer is section_lines:
            lines += coordinate_lines(page) if page.title == "coordinates" else writer(page)
        elif page.kind == "auxiliary" and page.title == "planform":
            lines += planform_lines(page, units, scale)
        elif page.kind == "auxiliary" and page.title == "wing-body":
            lines += wing_body_lines(page, units, scale)
        elif writer is not None:
            lines += writer(page, units, scale)
    if result.errors and not computed:  # (an "aborted" page counts as computed)
        lines += error_note(result.errors)
    error = getattr(result, "internal_error", None)
    if error is not None and not computed:  # a bug, said as such: not an aerodynamic note
        lines += error_note([f"internal error (a bug in datcom-py): {error.type}: {error.message}"])
    return lines
