"""``datcom-py deck.dcm [-o PATH] [--methods classical] [--dialect ...]``:
run a deck and write its ``datcom.out`` as Digital DATCOM does.

The report is written atomically (a temporary file in the target folder,
which is created when missing, then ``os.replace``): a failed run leaves no half-written file and never
destroys an existing report. A case that fails does not stop the others;
its error goes to the report and to stderr. Deck errors are printed
compiler-style on stderr. Exit 0 when every runnable case ran, 1 otherwise
(2 when the deck cannot be read at all).
"""

from __future__ import annotations

import argparse
import os
from pathlib import Path
import sys
import tempfile

DIALECTS = ("auto", "usaf", "datcomplus")


def add_arguments(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("deck", type=Path, help="the .dcm deck to run")
    parser.add_argument("-o", "--output", type=Path, default=None,
                        help="report path (default: datcom.out beside the deck)")
    parser.add_argument("--methods", default="classical",
                        help="method set: classical (default)")
    parser.add_argument("--dialect", default="auto", choices=DIALECTS,
                        help="deck dialect (default: auto-detect)")


def _file_mode(path: Path) -> int:
    """An existing report keeps its mode; a new one gets 0666 less umask."""
    try:
        return path.stat().st_mode & 0o7777
    except FileNotFoundError:
        mask = os.umask(0)
        os.umask(mask)
        return 0o666 & ~mask


def write_atomically(path: Path, text: str) -> None:
    """Write ``text`` to ``path`` through a temporary file in the same folder;
    on any failure the temporary file is removed and ``path`` is untouched."""
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)  # "-o new/dir/datcom.out"
    fd, tmp = tempfile.mkstemp(prefix=f".{path.name}.", suffix=".tmp", dir=path.parent)
    try:
        with os.fdopen(fd, "w", encoding="ascii", errors="replace", newline="\n") as handle:
            handle.write(text)
            handle.flush()
            os.fsync(handle.fileno())
        os.chmod(tmp, _file_mode(path))
        os.replace(tmp, path)
    except BaseException:
        try:
            os.unlink(tmp)
        except FileNotFoundError:
            pass
        raise


def run_deck_file(deck_path: Path, output: Path | None = None, *, methods: str = "classical",
                  dialect: str = "auto", stderr=None) -> int:
    """Read, run and report one deck; returns the exit status."""
    from datcom_py.engine import check_methods, run_deck
    from datcom_py.errors import DatcomError
    from datcom_py.report import format_report
    from parsers.dcm import read_deck, read_deck_text

    stderr = stderr or sys.stderr
    try:
        check_methods(methods)
        text = read_deck_text(deck_path)  # NotADeck (a ValueError) when it is not a deck
    except (OSError, ValueError) as exc:
        print(f"datcom-py: {exc}", file=stderr)
        return 2
    try:
        deck = read_deck(text, file=str(deck_path), dialect=dialect)
    except DatcomError as exc:  # the deck cannot be read at all
        print(exc.render() if hasattr(exc, "render") else f"datcom-py: {exc}", file=stderr)
        return 2
    for problem in tuple(deck.errors) + tuple(deck.warnings):
        print(problem.render(), file=stderr)
    results = run_deck(deck, methods=methods)
    failed = 0
    for case, result in zip(deck.cases, results.cases):
        for message in result.errors:
            print(f"{deck_path}: case {case.index} ({case.caseid or 'no CASEID'}): {message}",
                  file=stderr)
        notes = dict.fromkeys(n[1:].strip() for page in result.pages for n in page.notes
                              if n.startswith("0*** DATCOM-PY:"))
        for note in notes:  # computed, but with columns left blank: say so
            print(f"{deck_path}: case {case.index} ({case.caseid or 'no CASEID'}): warning: {note}",
                  file=stderr)
        failed += bool(case.runnable and result.errors)
    target = Path(output) if output else Path(deck_path).with_name("datcom.out")
    try:
        write_atomically(target, format_report(deck, results))
    except Exception as exc:  # the old report stays; say why, do not crash
        kind = "" if isinstance(exc, (OSError, DatcomError)) else f"{type(exc).__name__}: "
        print(f"datcom-py: cannot write {target}: {kind}{exc}", file=stderr)
        return 2
    return 1 if failed else 0


def run(args: argparse.Namespace) -> int:
    return run_deck_file(args.deck, args.output, methods=args.methods, dialect=args.dialect)
