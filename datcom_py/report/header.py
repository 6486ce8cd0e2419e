"""The report's opening: disclaimer, program banner, the CONERR input-check
page and the INPUT DATA CARDS echo with the Fortran's per-card annotations.

Layout copied from the Fortran's printed reports (``shared/oracle/*/datcom.out``,
main program DATCOM and routine CONERR of lkampoli/DATCOM DIGITAL/datcom.f).
"""

from __future__ import annotations

from collections import defaultdict

DISCLAIMER = (
    " THIS SOFTWARE AND ANY ACCOMPANYING DOCUMENTATION",
    ' IS RELEASED "AS IS".  THE U.S. GOVERNMENT MAKES NO',
    " WARRANTY OF ANY KIND, EXPRESS OR IMPLIED, CONCERNING",
    " THIS SOFTWARE AND ANY ACCOMPANYING DOCUMENTATION,",
    " INCLUDING, WITHOUT LIMITATION, ANY WARRANTIES OF",
    " MERCHANTABILITY OR FITNESS FOR A PARTICULAR PURPOSE.",
    " IN NO EVENT WILL THE U.S. GOVERNMENT BE LIABLE FOR ANY",
    " DAMAGES, INCLUDING LOST PROFITS, LOST SAVINGS OR OTHER",
    " INCIDENTAL OR CONSEQUENTIAL DAMAGES ARISING OUT OF THE ",
    " USE, OR INABILITY TO USE, THIS SOFTWARE OR ANY",
    " ACCOMPANYING DOCUMENTATION, EVEN IF INFORMED IN ADVANCE",
    " OF THE POSSIBILITY OF SUCH DAMAGES.",
)

BANNER = (
    "  ****************************************************",
    "  *    USAF STABILITY AND CONTROL  DIGITAL DATCOM    *",
    "  *    PROGRAM REV. JAN 96   DIRECT INQUIRIES TO:    *",
    "  *    WRIGHT LABORATORY  (WL/FIGC)  ATTN: W. BLAKE  *",
    "  *      WRIGHT PATTERSON AFB, OHIO  45433           *",
    "  *    PHONE (513) 255-6764,   FAX (513) 258-4054    *",
    "  ****************************************************",
)

CONERR = (
    "1                         CONERR - INPUT ERROR CHECKING",
    "0 ERROR CODES - N* DENOTES THE NUMBER OF OCCURENCES OF EACH ERROR",
    "0 A - UNKNOWN VARIABLE NAME",
    "0 B - MISSING EQUAL SIGN FOLLOWING VARIABLE NAME",
    "0 C - NON-ARRAY VARIABLE HAS AN ARRAY ELEMENT DESIGNATION - (N)",
    "0 D - NON-ARRAY VARIABLE HAS MULTIPLE VALUES ASSIGNED",
    "0 E - ASSIGNED VALUES EXCEED ARRAY DIMENSION",
    "0 F - SYNTAX ERROR",
    "",
    "0******************************  INPUT DATA CARDS  ******************************",
    "",
)

CODES = "ABCDEF"
CONTROL_CODES = ("control-card", "comment-card")
# problems the Fortran reports elsewhere than beside the card (it inserts a
# $END card for a missing termination): nothing printed after the card
SILENT_CODES = ("termination", "section-ignored",  # the Fortran prints no mark for these
                # nor for datcom-py's own checks (parsers.dcm.validate, the card cut at
                # column 80, the file's bytes): they go to stderr, not beside the card
                "value", "count", "limit", "missing", "column-80", "encoding")
END_ADDED = "** MISSING NAMELIST TERMINATION ADDED **"


def card_line(card: str) -> str:
    """A card as the Fortran echoes it: column 1 blank, then columns 1-80."""
    return " " + card.rstrip("\n")[:80].ljust(80)


def annotation(errors) -> str | None:
    """The text the Fortran prints after a card that has input errors:
    class counts ``** ERROR **  0*A ...`` (one count per variable and class
    on the card), ``** ILLEGAL CONTROL CARD``, the blank-card message, or
    the error's own message; ``None`` when the Fortran marks nothing."""
    coded = {(e.code, e.variable or e.message) for e in errors
             if e.code and len(e.code) == 1 and e.code in CODES}
    if coded:
        counts = {c: sum(1 for code, _ in coded if code == c) for c in CODES}
        return "** ERROR **" + "".join(f"  {counts[c]}*{c}" for c in CODES)
    if any(e.code in CONTROL_CODES for e in errors):
        return "** ILLEGAL CONTROL CARD"
    dump = [e for e in errors if e.code == "dump"]
    if dump:  # one count per array name the Fortran does not know
        return f"** ERROR **{len(dump):4d} INCORRECT ARRAY NAMES"
    if any(e.code == "blank-card" for e in errors):
        return "** ERROR ** NO NAMELIST NAME FOLLOWING $ "
    shown = [e for e in errors if e.code not in SILENT_CODES]
    return "** ERROR ** " + shown[0].message.upper() if shown else None


def _adds_end(error) -> bool:
    """A namelist left open before this card: the Fortran closes it with an
    inserted $END card, echoed with its own mark."""
    return error.code == "termination" and bool(error.card) and "added" in error.message


def echo_lines(deck) -> list[str]:
    """Disclaimer, banner, CONERR page and the whole-deck card echo."""
    by_line = defaultdict(list)
    for err in tuple(deck.errors) + tuple(deck.warnings):
        if getattr(err, "line", 0):
            by_line[err.line].append(err)
    lines = list(DISCLAIMER) + list(BANNER) + list(CONERR)
    for number, card in enumerate(deck.cards, start=1):
        if any(_adds_end(e) for e in by_line.get(number, ())):
            lines.append(card_line(" $END") + "   " + END_ADDED)
        text = card_line(card)
        note = annotation(by_line[number]) if by_line.get(number) else None
        if note:
            text += "   " + note
        lines.append(text)
    return lines
