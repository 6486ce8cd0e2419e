"""``datcom-py check deck.dcm [--dialect usaf|datcomplus|auto]``: every
problem of a deck, compiler-style (file:line:column, namelist, variable).

The deck is read and validated by ``parsers.dcm`` exactly as ``run`` reads
it, so the cases reported as not runnable are the ones ``run`` refuses.
Exit status: 0 no error (warnings allowed), 2 input errors, 3 not a deck
(a folder, an empty or binary file, a file that cannot be read, no case).
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

INPUT_ERRORS = 2
NOT_A_DECK = 3


def add_arguments(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("deck", type=Path, help="the .dcm deck to check")
    parser.add_argument("--dialect", choices=("usaf", "datcomplus", "auto"), default="auto",
                        help="deck dialect: the Fortran's (usaf), DATCOM+ (datcomplus) "
                             "or detect it (auto, the default)")


def run(args: argparse.Namespace) -> int:
    from parsers.dcm import NotADeck, read_deck, read_deck_text

    try:
        deck = read_deck(read_deck_text(args.deck), dialect=args.dialect)
    except NotADeck as exc:
        print(exc.render(), file=sys.stderr)
        return NOT_A_DECK
    problems = sorted(deck.errors + deck.warnings, key=lambda e: (e.line, e.column))
    for problem in problems:
        print(problem.render())
    if not deck.cases:
        print(f"{args.deck}: error [not-a-deck]: no case: the deck has no namelist to read",
              file=sys.stderr)
        return NOT_A_DECK
    aborts = _case_aborts(deck, args.deck)
    for index, lines in _section_cards(deck, args.deck).items():
        aborts[index] = aborts.get(index, []) + lines
    for lines in aborts.values():
        print("\n".join(lines))
    skipped = sorted({c.index for c in deck.cases if not c.runnable} | set(aborts))
    errors = len(deck.errors) + sum(len(lines) for lines in aborts.values())
    summary = (f"{args.deck}: dialect {deck.dialect}; {len(deck.cases)} case(s); "
               f"{errors} error(s), {len(deck.warnings)} warning(s)")
    if skipped:
        summary += f"; case(s) {', '.join(map(str, skipped))} would not run"
    print(summary)
    return INPUT_ERRORS if errors or skipped else 0


def _case_aborts(deck, path: Path) -> dict[int, list[str]]:
    """The case-level input check DATCOM makes before computing (missing
    essential namelists: the Fortran's MAJERR; no speed: its CHECK), for
    the cases the reader lets run, located at the case's first card."""
    from datcom_py.checks import refusals

    found: dict[int, list[str]] = {}
    for case in deck.cases:
        if not case.runnable:
            continue
        messages = refusals(case)
        if messages:
            line = case.source.line if case.source else 0
            label = f" ({case.caseid.strip()})" if case.caseid.strip() else ""
            found[case.index] = [f"{path}:{line}:1: error: case {case.index}{label} "
                                 f"would be aborted by DATCOM: {m}" for m in messages]
    return found


def _section_cards(deck, path: Path) -> dict[int, list[str]]:
    """NACA section cards that the section methods cannot read (the reader
    keeps a card's text; its designation is parsed where the section is
    built, ``geometry.airfoils.parse_designation``), for the cases the
    reader lets run, located at the card's line. Supersonic (NACA-S) cards
    are a declared no-method of the engine, not an input error."""
    from datcom_py.errors import DatcomError
    from datcom_py.geometry.airfoils import parse_designation

    found: dict[int, list[str]] = {}
    for case in deck.cases:
        if not case.runnable:
            continue
        for card in case.sections:
            if card.series.upper() == "S":
                continue
            text = card.text or f"NACA-{card.component}-{card.series}-{card.designation}"
            try:
                parse_designation(text)
            except DatcomError as exc:
                found.setdefault(case.index, []).append(
                    f"{path}:{card.line}:1: error [section-card]: case {case.index}: {exc}")
    return found
