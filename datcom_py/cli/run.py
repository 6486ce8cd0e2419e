"""``datcom-py deck.dcm [-o PATH] [--methods classical] [--dialect ...] [-q]``:
run a deck and write its ``datcom.out`` as Digital DATCOM does.

The report is written atomically (a temporary file in the target folder,
which is created when missing, then ``os.replace``): a failed run leaves no
half-written file and never destroys an existing report. A case that fails
does not stop the others; its error goes to the report and to stderr. Deck
errors are printed compiler-style on stderr. The exit status follows
``EXIT_STATUS`` (also printed by ``--help``); unless ``-q`` the last stderr
line is the one-line summary of the run (``summary_line``).
"""

from __future__ import annotations

import argparse
from dataclasses import dataclass, field
import math
import os
from pathlib import Path
import sys
import tempfile
import warnings

DIALECTS = ("auto", "usaf", "datcomplus")
OK, MARKED, INPUT_ERRORS, NOT_READ, INTERNAL, INTERRUPTED = 0, 1, 2, 3, 4, 130
EXIT_STATUS = """\
exit status (when several apply, the highest wins):
  0    every case ran and every page was computed
  1    the report was written, but some pages are marked "not computed"
       (no method here, or not implemented yet) or hold a value that is not
       finite (printed as a marked cell, never as a number)
  2    input errors: a case was not run, or was refused, for its input
       (the other cases ran and the report was written)
  3    the deck could not be read (empty, binary, a folder, unreadable, no
       case) or the report could not be written: nothing is written and an
       existing report is untouched
  4    internal error (a bug) in a case, named on stderr; the others ran
  130  interrupted (Ctrl-C, SIGTERM); temporary files removed
unless -q, the last line on stderr is a summary: the path written, cases
run, pages computed, pages marked, errors."""
# pages that carry DATCOM's own input messages, not results
CHECK_KINDS = ("input-check", "flight-check", "aborted")


def add_arguments(parser: argparse.ArgumentParser) -> None:
    parser.formatter_class = argparse.RawDescriptionHelpFormatter
    parser.epilog = EXIT_STATUS
    parser.add_argument("deck", type=Path, help="the .dcm deck to run")
    parser.add_argument("-o", "--output", type=Path, default=None,
                        help="report path (default: datcom.out beside the deck)")
    parser.add_argument("--methods", default="classical",
                        help="method set: classical (default)")
    parser.add_argument("--dialect", default="auto", choices=DIALECTS,
                        help="deck dialect (default: auto-detect)")
    parser.add_argument("-q", "--quiet", action="store_true",
                        help="no warnings and no summary line; errors are still printed")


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
    on any failure (an interrupt too) the temporary file is removed and
    ``path`` is untouched."""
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


@dataclass
class Tally:
    """What a run did, for the exit status and the summary line."""

    cases: int = 0
    cases_run: int = 0
    computed: int = 0
    marked: int = 0
    errors: int = 0
    status: int = OK
    written: Path | None = None
    lines: list[str] = field(default_factory=list)  # stderr, in order

    def raise_status(self, status: int) -> None:
        self.status = max(self.status, status)


def summary_line(tally: Tally) -> str:
    where = f"wrote {tally.written}" if tally.written else "nothing written"
    plural = lambda n, word: f"{n} {word}{'' if n == 1 else 's'}"  # noqa: E731
    return (f"datcom-py: {where}: {tally.cases_run} of {plural(tally.cases, 'case')} run, "
            f"{plural(tally.computed, 'page')} computed, {plural(tally.marked, 'page')} marked, "
            f"{plural(tally.errors, 'error')}")


def read_deck_file(deck_path: Path, dialect: str, tally: Tally):
    """The deck, or None (status 3) when it cannot be read at all. The file
    is read by ``parsers.dcm.read_deck_text``, as ``check`` reads it (BOM,
    Latin-1, a folder, an empty or binary file: ``NotADeck``)."""
    from datcom_py.errors import DatcomError
    from parsers.dcm import read_deck, read_deck_text

    deck = problem = None
    try:
        deck = read_deck(read_deck_text(deck_path), file=str(deck_path), dialect=dialect)
    except DatcomError as exc:  # NotADeck, or a deck that cannot be read at all
        problem = getattr(exc, "message", str(exc))
    else:
        problem = None if deck.cases else "has no case"
    if problem is not None:
        tally.lines.append(f"datcom-py: {deck_path} {problem}")
        return None
    return deck


def debugging() -> bool:
    """DATCOM_PY_DEBUG=1: print the traceback of an internal error."""
    return os.environ.get("DATCOM_PY_DEBUG", "") not in ("", "0")


def internal_error_lines(exc: BaseException, where: str = "") -> list[str]:
    """An unexpected exception as stderr lines: its type and message and a
    hint, the traceback only when ``debugging()``."""
    import traceback

    lines = [f"datcom-py: internal error{' ' + where if where else ''}: {type(exc).__name__}: {exc}"]
    if debugging():
        lines.append("".join(traceback.format_exception(exc)).rstrip())
    else:
        lines.append("datcom-py: this is a bug in datcom-py; DATCOM_PY_DEBUG=1 prints its traceback")
    return lines


def _case_label(deck_path, case) -> str:
    return f"{deck_path}: case {case.index} ({case.caseid.strip() or 'no CASEID'})"


def _non_finite_columns(page) -> list[str]:
    """The columns (or values) of ``page`` that hold a non-finite number."""
    from datcom_py.results import Flag

    def bad(cell) -> bool:
        return cell is not None and (cell.flag is Flag.NAN or (
            cell.flag is Flag.VALUE and cell.value is not None and not math.isfinite(cell.value)))

    names = [name for block in page.blocks for i, name in enumerate(block.columns)
             if any(i < len(row) and bad(row[i]) for row in block.rows)]
    singles = {**page.condition, **page.reference, **page.scalars}
    names += [name for name, cell in singles.items() if bad(cell)]
    return list(dict.fromkeys(names))


def _page_name(page) -> str:
    mach = page.condition.get("MACH") if page.condition else None
    at = f" at MACH {mach.value:.3f}" if mach is not None and mach.value is not None else ""
    return f"{page.kind} page{' ' + page.configuration if page.configuration else ''}{at}"


def tally_case(deck_path, case, result, tally: Tally) -> None:
    """Errors and warnings of one case on stderr, and its pages counted."""
    from datcom_py.report.notes import note_line

    label = _case_label(deck_path, case)
    if result is None or not case.runnable:
        return
    if result.internal_error is not None:
        error = result.internal_error
        tally.lines.append(f"{deck_path}: internal error in case {case.index} "
                           f"({case.caseid.strip() or 'no CASEID'}): {error.type}: {error.message}")
        if debugging():
            tally.lines.append(error.traceback.rstrip())
        tally.errors += 1
        tally.raise_status(INTERNAL)
        return
    if result.input_error:
        tally.lines.append(f"{label}: error: {result.input_error}")
        tally.errors += 1
        tally.raise_status(INPUT_ERRORS)
        return
    tally.cases_run += 1
    for message in result.errors:  # declared "no method here": marked pages
        tally.lines.append(f"{label}: not computed: {message}")
    pages = [p for p in result.pages if p.kind not in CHECK_KINDS]
    if result.errors and not pages:  # the whole case marked not computed
        tally.marked += 1
    warnings = []
    for page in pages:
        marks = [note_line(n)[1:].strip() for n in page.marks]
        columns = _non_finite_columns(page)
        warnings += marks
        if columns:
            warnings.append(f"{_page_name(page)}: {', '.join(columns)} not finite "
                            "(marked, not printed as a number)")
        if marks or columns or page.kind == "error":
            tally.marked += 1
        elif page.kind != "note":
            tally.computed += 1
    for warning in dict.fromkeys(warnings):
        tally.lines.append(f"{label}: warning: {warning}")
    if tally.marked:
        tally.raise_status(MARKED)


def run_deck_file(deck_path: Path, output: Path | None = None, *, methods: str = "classical",
                  dialect: str = "auto", stderr=None, quiet: bool = False) -> int:
    """Read, run and report one deck; returns the exit status."""
    stderr = stderr or sys.stderr
    tally = Tally()
    try:
        _run(deck_path, output, methods, dialect, tally)
    finally:  # an interrupt too: say what was done so far
        for line in tally.lines:
            if quiet and ": warning: " in line:
                continue
            print(line, file=stderr)
        if not quiet:
            print(summary_line(tally), file=stderr)
    return tally.status


def _run(deck_path, output, methods: str, dialect: str, tally: Tally) -> None:
    from datcom_py.engine import check_methods, run_deck
    from datcom_py.report import format_report

    try:
        check_methods(methods)
    except ValueError as exc:  # a usage error, as argparse's
        tally.lines.append(f"datcom-py: {exc}")
        tally.errors += 1
        tally.raise_status(INPUT_ERRORS)
        return
    deck = read_deck_file(deck_path, dialect, tally)
    if deck is None:
        tally.errors += 1
        tally.raise_status(NOT_READ)
        return
    tally.cases = len(deck.cases)
    for problem in tuple(deck.errors) + tuple(deck.warnings):
        tally.lines.append(problem.render())
    tally.errors += len(deck.errors)
    if deck.errors or not all(case.runnable for case in deck.cases):
        tally.raise_status(INPUT_ERRORS)
    with warnings.catch_warnings():  # numpy's overflow / invalid-value warnings:
        warnings.simplefilter("ignore", RuntimeWarning)  # what they flag is named below
        results = run_deck(deck, methods=methods)
    by_index = {r.index: r for r in results.cases}
    for case in deck.cases:
        tally_case(deck_path, case, by_index.get(case.index), tally)
    if tally.status == INTERNAL and not debugging():
        tally.lines.append("datcom-py: an internal error is a bug in datcom-py; "
                           "DATCOM_PY_DEBUG=1 prints its traceback")
    target = Path(output) if output else Path(deck_path).with_name("datcom.out")
    try:
        text = format_report(deck, results)
    except Exception as exc:  # a bug in the writer: nothing is written
        tally.lines += internal_error_lines(exc, "while formatting the report")
        tally.errors += 1
        tally.raise_status(INTERNAL)
        return
    try:
        write_atomically(target, text)
    except OSError as exc:  # the old report stays; say why
        tally.lines.append(f"datcom-py: cannot write {target}: {exc.strerror or exc}")
        tally.errors += 1
        tally.raise_status(NOT_READ)
        return
    tally.written = target


def run(args: argparse.Namespace) -> int:
    return run_deck_file(args.deck, args.output, methods=args.methods, dialect=args.dialect,
                         quiet=args.quiet)
