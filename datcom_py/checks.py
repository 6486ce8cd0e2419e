"""DATCOM's own input check of a case, printed as the Fortran prints it.

Reference: the Fortran's routines CHECK and MAJERR (lkampoli/DATCOM
DIGITAL/datcom.f): missing essential namelists abort the case (MAJERR's
messages, then "THIS CASE ABORTED FOR THE ABOVE REASON(S)"); an inboard flap
span inside the body is reported and redefined. The flight-condition
messages of CHECK are formed with the flight points (``flight``).
"""

from __future__ import annotations

import math

import numpy as np

from datcom_py.fortran_format import sci0


def _number(case, namelist, name, default=None):
    value = case.get(namelist, name)
    if value is None or (isinstance(value, float) and math.isnan(value)):
        return default
    return float(value)


ABORTED = ("0THIS CASE ABORTED FOR THE ABOVE REASON(S)", " ALL NAMES REFER TO NAMELIST NAMES")


def _has_section(case, namelist: str, component: str) -> bool:
    return case.has(namelist) or any(s.component == component for s in case.sections)


def flap_span_check(case) -> list[str]:
    """CHECK's flap test: an inboard flap span (SPANFI) inside the body, i.e.
    below SSPN-SSPNE of the wing (of the horizontal tail when there is one),
    is reported and redefined (printed in the deck's length unit; the
    flap methods apply the redefinition). Skipped for ASYFLP STYPE=5."""
    flap = "SYMFLP" if case.has("SYMFLP") else "ASYFLP" if case.has("ASYFLP") else None
    if flap is None:
        return []
    stype = _number(case, "ASYFLP", "STYPE")
    if flap == "ASYFLP" and stype is not None and abs(stype - 5.0) <= 0.1:
        return []
    surface = "HTPLNF" if case.has("HTPLNF") else "WGPLNF"
    sspn, sspne = _number(case, surface, "SSPN"), _number(case, surface, "SSPNE")
    spani = _number(case, flap, "SPANFI", 0.0)
    if sspn is None or sspne is None:
        return []
    # compared in single precision as the Fortran does (Navion: 6.59-6.19
    # is 0.4000001 > SPANFI=0.4 in REAL*4, so the note prints)
    inside = np.float32(sspn) - np.float32(sspne)
    if np.float32(spani) >= inside:
        return []
    from datcom_py.units import factor
    to_deck = 1.0 / factor("length", case.dim)
    body = float(inside) * to_deck
    given = sci0(float(np.float32(spani)) * to_deck, 12, 5)  # E12.5
    return [f"0ERROR ** FLAP INBOARD SPAN, SPANI ={given}, IT IS INSIDE "
            "THE BODY AS DEFINED BY SSPN AND SSPNE",
            " " * 10 + f"SPANI IS REDEFINED, SPANI = SSPN-SSPNE ={sci0(body, 12, 5)}", ""]


def major_errors(case) -> list[str]:
    """Missing essential namelists, as the Fortran's MAJERR prints them
    (skipped, as there, for LARWB, HYPEFF and TRNJET cases). Any line means
    DATCOM aborts the case."""
    if case.has("LARWB") or case.has("HYPEFF") or case.has("TRNJET"):
        return []
    lines = []
    if not case.has("FLTCON"):
        lines.append("0ERROR-FLIGHT CONDITIONS NOT PRESENT-MISSING NAME*FLTCON*")
    if not case.has("SYNTHS"):
        lines.append("0ERROR-SYNTHESIS DATA MISSING-MISSING NAME*SYNTHS*")
    wing, wing_section = case.has("WGPLNF"), _has_section(case, "WGSCHR", "W")
    if wing and not wing_section:
        lines.append("0ERROR-WING PLANFORM PRESENT BUT SECTION CHARACTERISTICS "
                     "ABSENT-MISSING NAME*WGSCHR*")
    if wing_section and not wing:
        lines.append("0ERROR-WING SECTION CHARACTERISTICS PRESENT BUT PLANFORM "
                     "ABSENT-MISSING NAME*WGPLNF*")
    tail, tail_section = case.has("HTPLNF"), _has_section(case, "HTSCHR", "H")
    if tail_section and not tail:
        lines.append("0MISSING PLANFORM FOR HORIZONTAL TAIL-MISSING NAME IS*HTPLNF*")
    if tail and not tail_section:
        lines.append("0MISSING SECTION CHARACTERISTICS FOR HORIZONTAL TAIL-NAME IS*HTSCHR*")
    if _has_section(case, "VTSCHR", "V") and not case.has("VTPLNF"):
        lines.append("0ERROR-MUST HAVE VERTICAL TAIL PLANFORM WHEN V.T.PRESENT"
                     "-MISSING NAME IS*VTPLNF*")
    return lines + list(ABORTED) if lines else []


def refusals(case) -> list[str]:
    """Why DATCOM's own input check does not compute ``case``, one message
    a line (empty when it computes): the missing essential namelists of
    MAJERR, and a flight condition without any speed (CHECK: MACH(1) =
    VINF(1) = unused, "THE NEXT CASE WILL BE ATTEMPTED"). ``check`` reports
    them; the run prints the Fortran's own lines for them."""
    from datcom_py.flight import FlightConditionError, flight_conditions

    messages = [m[1:].strip() for m in major_errors(case)
                if m.startswith("0ERROR") or m.startswith("0MISSING")]
    if not messages and case.has("FLTCON"):
        try:
            flight_conditions(case)
        except FlightConditionError as exc:
            messages.append(str(exc))
    return messages
