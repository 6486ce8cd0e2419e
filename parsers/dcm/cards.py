"""Cards of a ``.dcm`` deck: splitting the text into 80-column cards, the
dialect rules (comments, tabs) and the control-card recognizer.

Reference: the Fortran's card classifier in ``CONERR`` and its control-card
tests in ``CCARD`` / ``INPUTC`` (lkampoli/DATCOM ``DIGITAL/datcom.f``): a card
whose column 1 is not blank is a control card, recognized by its leading
characters (``NEXT CASE``, ``DUMP``, ``SAVE``, ``CASEID``, ``TRIM``,
``PRINT EXTRAP``, ``DAMP``, ``BUILD``, ``NACA`` with W/H/V/F in column 6,
``DERIV DEG``/``DERIV RAD``, ``PART``, ``DIM`` with FT/IN/M /CM in columns
5-6, ``NAMELIST``, ``PLOT``); a card with ``$`` in column 2 opens a
namelist; any other card continues one.  Only columns 1-80 are read.
"""

from __future__ import annotations

import re
from dataclasses import dataclass

from datcom_py.model import SectionCard

WIDTH = 80


@dataclass(frozen=True)
class Card:
    """One input card: ``line`` is its 1-based line in the file, ``text``
    its columns 1-80 (trailing blanks removed) after dialect clean-up,
    ``raw`` the line as written."""

    line: int
    text: str
    raw: str
    shift: int = 0  # columns removed in front by the dialect (error columns add it)
    cut: str = ""  # the text past column 80, which is not read (trailing blanks removed)

    @property
    def kind(self) -> str:
        """``control``, ``namelist`` (``$`` in column 2) or ``continuation``."""
        if self.text[:1] not in ("", " "):
            return "control"
        if self.text[1:2] == "$":
            return "namelist"
        return "continuation"

    def column(self, index: int) -> str:
        return self.text[index - 1] if 0 < index <= len(self.text) else " "


def cut_note(card: Card, column: int) -> str:
    """``"; the card was cut at column 80"`` when the item starting at
    ``column`` of ``card`` runs up to column 80 of a card that goes on past
    it (so that what is read there is only the first part of the item)."""
    if not card.cut.strip() or len(card.text) < WIDTH or not 1 <= column <= WIDTH:
        return ""
    if re.search(r"[ ,=$]", card.text[column - 1:]):
        return ""
    return "; the card was cut at column 80"


def cut_message(card: Card) -> str:
    """The warning for text past column 80: what is ignored and, when the
    cut falls inside a constant or a name, what is read in its place."""
    message = f"text past column 80 is not read: {card.cut.strip()[:30]!r} ignored"
    if len(card.text) >= WIDTH and card.text[-1] not in " ,=$":
        start = max(card.text.rfind(c) for c in " ,=$") + 1
        read = card.text[start:]
        rest = re.match(r"[^ ,=$]*", card.cut).group(0)
        if rest:
            message += f"; {read + rest!r} is read as {read!r}"
    return message + " (the Fortran reads columns 1-80 only)"


def split_lines(text: str) -> list[str]:
    """Lines of ``text``; a CR before the line end is part of the line end."""
    lines = text.split("\n")
    if lines and lines[-1] == "":
        lines.pop()
    return [ln[:-1] if ln.endswith("\r") else ln for ln in lines]


def _strip_comment(text: str) -> str:
    """DATCOM+: ``!`` starts a trailing comment."""
    cut = text.find("!")
    return text if cut < 0 else text[:cut]


def make_card(line: int, raw: str, dialect: str) -> Card | None:
    """The card for one line, or ``None`` when the dialect drops it
    (a DATCOM+ ``*`` comment card or blank card)."""
    text, shift = raw, 0
    if dialect == "datcomplus":
        if text.startswith("*") or not text.strip():
            return None  # DATCOM+ drops comment cards and blank cards (its echo)
        text = _strip_comment(text).replace("\t", " ")
        body = text.lstrip(" ")
        if body.startswith("$") and len(text) - len(body) > 1:  # $ beyond column 2
            shift = len(text) - len(body) - 1
            text = " " + body
    return Card(line, text[:WIDTH].rstrip(), raw, shift, text[WIDTH:].rstrip())


def looks_datcomplus(lines: list[str]) -> bool:
    """Auto-detection: a ``*`` comment card or a ``!`` trailing comment
    outside a CASEID card marks a DATCOM+ deck."""
    for ln in lines:
        if ln.startswith("*"):
            return True
        if "!" in ln and not ln.startswith("CASEID"):
            return True
    return False


# ---------------------------------------------------------------- control


@dataclass(frozen=True)
class Control:
    """A recognized control card: ``keyword`` and its argument, or an
    ``error`` message with the column it points at."""

    keyword: str | None
    argument: str = ""
    error: str | None = None
    column: int = 1
    fatal: bool = True  # the Fortran skips the case (GONOGO false)
    code: str = "control-card"
    severity: str = "error"


# Arrays a ``DUMP`` card may name: the Fortran's KEYARY/KEYINP/KEYIOM tables
# in CCARD (lkampoli/DATCOM DIGITAL/datcom.f); ``CASE`` and ``ALL`` are the
# two whole-case forms of the User's Manual.
DUMP_NAMES = frozenset("""
B A BD AVF FACT WBT BHT AVT AHT C D WB CHT DHT DYNH DVT GR LB PW STB SBD SLG SWB
STP DWA STG SLA TRA XPD DVF FLP FHG FCM TCD FLA TRM SPR TRN TRM2 HYP DYN JET HB
SHB TRAH STBH SEC SLAH INPT FLC OPTN SYNA BDIN WGIN VTIN TVT VFIN HTIN PWIN LBIN F
IOM BODY WING HT VT VF BW BH BV BWH BWV BWHV POWR DWSH""".split())

_SIMPLE = ("SAVE", "TRIM", "DAMP", "BUILD", "PART", "PLOT")
_DIMS = {"FT": "FT", "IN": "IN", "M ": "M", "M": "M", "CM": "CM"}


def classify_control(text: str, dialect: str) -> Control:
    """Recognize a control card the way the Fortran's ``INPUTC`` does
    (leading characters only; the rest of most cards is ignored)."""
    up = text
    if up.startswith("NEXT CASE"):
        return Control("NEXT CASE")
    if up.startswith("DUMP") and up[4:5] in ("", " "):
        names = up[4:].replace(",", " ").split()
        if names == ["CASE"]:
            return Control("DUMP", "CASE")
        if names == ["ALL"]:  # CCARD's check rejects it, INPUTC then dumps everything
            return Control("DUMP", "ALL", error="the Fortran's input check calls ALL an "
                           "incorrect array name (it still dumps every array)", column=6,
                           fatal=False, code="dump", severity="warning")
        bad = [n for n in names if n not in DUMP_NAMES]
        if bad:
            return Control("DUMP", " ".join(n for n in names if n in DUMP_NAMES),
                           error=f"incorrect array name(s) to dump: {' '.join(bad)}",
                           column=up.find(bad[0], 4) + 1, fatal=False, code="dump")
        return Control("DUMP", " ".join(names))
    if up.startswith("CASEID"):
        return Control("CASEID", up[6:].strip())
    if up.startswith("PRINT EXTRAP"):
        return Control("PRINT EXTRAP")
    for word in _SIMPLE:
        if up.startswith(word):
            return Control(word)
    if up.startswith("NACA"):
        if up[5:6] not in ("W", "H", "V", "F"):
            return Control(None, error="incorrect lifting surface designation on NACA card",
                           column=6, fatal=False, code="section-card")
        return Control("NACA", up)
    if up.startswith("DERIV DEG"):
        return Control("DERIV", "DEG")
    if up.startswith("DERIV RAD"):
        return Control("DERIV", "RAD")
    if up.startswith("DIM"):
        unit = _DIMS.get(up[4:6]) or _DIMS.get(up[4:6].rstrip())
        if unit and up[3:4] == " ":
            return Control("DIM", unit)
    if up.startswith("NAMELIST"):
        return Control("NAMELIST")
    if dialect == "datcomplus" and up.startswith("WRITE"):
        return Control("WRITE", up[5:].strip())
    message = "illegal control card"
    if up.startswith("*"):
        message += " ('*' comment cards are DATCOM+: use the datcomplus dialect)"
    elif up.startswith("\t"):
        message += " (a tab is not a blank for the Fortran: column 1 holds a tab)"
    elif up.startswith("$"):
        message += " (a namelist card must start in column 2)"
    return Control(None, error=message, column=1)


_NACA = re.compile(r"^NACA[- ]([WHVF])[- ]+(S|[0-9]+)[- ]+(\S+)(.*)$")


def parse_section_card(text: str, line: int) -> SectionCard | None:
    """A NACA section card in any of its spellings (``NACA-W-4-0012``,
    ``NACA W 4 0012``, ``NACA-W-S-4-45.0-2.0-50.0``); ``None`` when the
    card does not follow the pattern."""
    m = _NACA.match(text.rstrip())
    if not m:
        return None
    component, series, designation, _ = m.groups()
    return SectionCard(component=component, series=series, designation=designation,
                       line=line, text=text.rstrip())
