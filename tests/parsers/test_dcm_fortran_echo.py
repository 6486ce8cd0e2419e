"""Reading the Fortran's own verdict on a deck from its ``datcom.out``: the
"INPUT DATA CARDS" echo of the CONERR page annotates each card with the
problems the Fortran's input check found (``** ILLEGAL CONTROL CARD``,
``** ERROR **  0*A  0*B  0*C  0*D  0*E  1*F``, ``** ERROR ** NO NAMELIST NAME
FOLLOWING $``, ...). Used by the tests to compare our reader with it."""

from __future__ import annotations

import re
from pathlib import Path

from parsers.dcm.validate import CODES

# not on the Fortran's CONERR page: our case checks (parsers.dcm.validate),
# text past column 80 (the Fortran reads 80 columns and says nothing) and
# the bytes of the file
NOT_CONERR = CODES | {"column-80", "encoding"}

_COUNTS = re.compile(r"\*\* ERROR \*\*" + "".join(rf"\s*(\d+)\*{c}" for c in "ABCDEF"))
_HEADER = "INPUT DATA CARDS"
_END = "THE FOLLOWING IS A LIST OF ALL INPUT CARDS FOR THIS CASE"


def echo_lines(report: Path) -> list[str]:
    lines = report.read_text(encoding="latin-1").splitlines()
    start = next(i for i, ln in enumerate(lines) if _HEADER in ln) + 2
    out = []
    for ln in lines[start:]:
        if _END in ln or ln.startswith("1"):
            break
        out.append(ln)
    return out


def fortran_verdict(report: Path) -> dict[int, set[str]]:
    """``{deck line: {classes}}`` as the Fortran flagged them.  Classes:
    ``A``-``F``, ``control-card``, ``namelist`` (unknown namelist name),
    ``outside`` (no namelist name following $), ``termination`` (missing
    ``$`` termination added before this card), ``section-card``, ``dump``."""
    verdict: dict[int, set[str]] = {}
    line = 0
    pending_termination = False
    for text in echo_lines(report):
        annotation = text[82:] if len(text) > 82 else ""
        if text.startswith("  $END") and "MISSING NAMELIST TERMINATION" in annotation:
            pending_termination = True
            continue
        if text.startswith(" " * 84) and "SURFACE DESIGNATION" in text:
            continue
        line += 1
        codes: set[str] = set()
        if pending_termination:
            codes.add("termination")
            pending_termination = False
        if "ILLEGAL CONTROL CARD" in annotation:
            codes.add("control-card")
        if "UNKNOWN NAMELIST NAME" in annotation:
            codes.add("namelist")
        if "NO NAMELIST NAME FOLLOWING" in annotation:
            codes.add("outside")
        if "INCORRECT ARRAY NAMES" in annotation:
            codes.add("dump")
        if "INCORRECT LIFTING" in annotation:
            codes.add("section-card")
        m = _COUNTS.search(annotation)
        if m:
            codes.update(c for c, n in zip("ABCDEF", m.groups()) if int(n) > 0)
        if codes:
            verdict[line] = codes
    return verdict


def our_verdict(deck) -> dict[int, set[str]]:
    """The same mapping from a Deck read in the ``usaf`` dialect."""
    mapping = {"blank-card": "outside", "no-namelist": "outside"}
    verdict: dict[int, set[str]] = {}
    for problem in deck.errors + deck.warnings:
        code = mapping.get(problem.code, problem.code)
        if problem.code == "termination" and "added before" not in problem.message:
            continue
        if problem.code == "section-ignored":  # the Fortran ignores the card silently
            continue
        if problem.code in NOT_CONERR:  # the case checks and card-level notes of ours
            continue
        verdict.setdefault(problem.line, set()).add(code)
    return verdict


def case_card_lists(report: Path) -> list[list[str]]:
    """The cards of each case as the Fortran lists them on its "LIST OF ALL
    INPUT CARDS FOR THIS CASE" pages (trailing blanks removed; the
    "ERROR IN CARD BELOW" notes and their repeated card dropped)."""
    lines = report.read_text(encoding="latin-1").splitlines()
    cases: list[list[str]] = []
    i = 0
    while i < len(lines):
        if _END not in lines[i]:
            i += 1
            continue
        i += 2  # the title and the "0" line
        cards: list[str] = []
        while i < len(lines):
            ln = lines[i]
            if ln.startswith(" ERROR IN CARD BELOW") or ln.startswith(" ERROR-THE CARD BELOW"):
                i += 2
                if ln.startswith(" ERROR-THE CARD BELOW"):
                    i += 1
                continue
            if not ln.startswith(" ") or ln.startswith(" ERROR(S),THIS CASE NOT RUN"):
                break
            cards.append(ln[1:].rstrip())
            i += 1
        if cards or not (i < len(lines) and "END OF JOB" in lines[i]):
            cases.append(cards)
    return cases


def cases_not_run(report: Path) -> list[bool]:
    """For each case the Fortran listed, whether it printed "ERROR(S),THIS
    CASE NOT RUN" for it (its input pass rejected the case)."""
    flags: list[bool] = []
    for ln in report.read_text(encoding="latin-1").splitlines():
        if _END in ln:
            flags.append(False)
        elif "ERROR(S),THIS CASE NOT RUN" in ln and flags:
            flags[-1] = True
    return flags[:len(case_card_lists(report))]  # not the closing END OF JOB listing


_DIMS = re.compile(r"INPUT DIMENSIONS ARE IN (FT|IN|M |CM), SCALE FACTOR IS\s+([0-9.]+)")


def case_dimensions(report: Path) -> list[tuple[str, float] | None]:
    """Per listed case, the Fortran's "INPUT DIMENSIONS ARE IN xx, SCALE
    FACTOR IS s" line (``None`` for a case it did not run)."""
    found: list[tuple[str, float] | None] = []
    for ln in report.read_text(encoding="latin-1").splitlines():
        if _END in ln:
            found.append(None)
            continue
        m = _DIMS.search(ln)
        if m and found and found[-1] is None:
            found[-1] = (m.group(1).strip(), float(m.group(2)))
    return found[:len(case_card_lists(report))]


# The helpers themselves, on reports whose content is checked by eye here.

def test_verdict_of_example_4_is_one_syntax_error_on_card_17():
    """lkampoli ex4: the CONERR page flags "1.84 , 0.0," (card 17) 1*F."""
    from tests.support import usaf_example
    report = usaf_example(4) / "datcom.out"
    assert fortran_verdict(report) == {17: {"F"}}
    assert cases_not_run(report) == [False, False]


def test_case_listing_of_example_1_has_four_cases_ending_in_next_case():
    from tests.support import usaf_example
    report = usaf_example(1) / "datcom.out"
    listed = case_card_lists(report)
    assert len(listed) == 4 and all(cards[-1] == "NEXT CASE" for cards in listed[:3])
    assert case_dimensions(report) == [("FT", 1.0)] * 4
