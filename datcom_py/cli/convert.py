"""``datcom-py convert REPORT.out [--to json|csv] [--layout long|wide] [-o FILE]``:
a Digital DATCOM report (ours or the Fortran's) as data.

- ``--to json``: every page, numbers or null with the flag beside each value
  (schema in ``datcom_py.export``);
- ``--to csv``: the long format, one row per result cell;
- ``--to csv --layout wide -o FILE.csv``: one CSV per page kind and table
  layout, alpha (or deflection) rows and coefficient columns, written as
  ``FILE-static.csv``, ``FILE-dynamic.csv``, ``FILE-highlift-1.csv``, ...

Values are those the report printed (the CSV ``precision`` column says
``printed``). Exit status: 0 written; 2 usage; 3 the input is not a report
that can be read (missing, a folder, empty, binary, a ``.dcm`` deck) or the
output cannot be written. Files are written atomically (a temporary file
then a rename), so a failure leaves no partial file and an existing file
untouched; a missing output folder is created as ``datcom-py DECK -o``
does.
"""

from __future__ import annotations

import argparse
import re
import sys
from pathlib import Path

NOT_READ = 3  # the contract's status for an input that cannot be read or an output not written
_NAMELIST_CARD = re.compile(r"^\s*\$[A-Z]{4,6}\b", re.MULTILINE)


def add_arguments(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("report", help="a datcom.out report")
    parser.add_argument("--to", choices=("json", "csv"), default="json",
                        help="json: every page nested; csv: result tables")
    parser.add_argument("--layout", choices=("long", "wide"), default="long",
                        help="csv only: long (one row per cell, the default) or wide "
                             "(one file per page kind and layout, alpha rows, coefficient "
                             "columns; needs -o)")
    parser.add_argument("-o", "--output", help="write here instead of standard output")
    parser.epilog = ("exit status: 0 written; 2 usage; 3 not a report that can be read "
                     "(missing, a folder, empty, binary, a .dcm deck) or the output cannot "
                     "be written (nothing is then written)")


def _refusal(path: Path) -> str | None:
    """Why ``path`` is not a report we can read, before parsing it."""
    if not path.exists():
        return f"no such report: {path}"
    if path.is_dir():
        return f"{path} is a folder, not a report"
    try:
        data = path.read_bytes()
    except OSError as exc:
        return f"cannot read {path}: {exc.strerror or exc}"
    if not data.strip():
        return f"{path} is empty, not a report"
    head = data[:8192]
    controls = sum(b < 32 and b not in (9, 10, 12, 13) for b in head)
    if b"\0" in head or controls > len(head) // 100:
        return f"{path} is a binary file, not a report"
    return None


def _not_a_report(path: Path, results) -> str | None:
    """A text that ``parsers.out`` read, but where no page of a report is."""
    if any(page.kind != "banner" for case in results.cases for page in case.pages):
        return None
    text = path.read_text(encoding="latin-1")
    if _NAMELIST_CARD.search(text):
        return (f"{path} is a .dcm deck, not a report: run it with `datcom-py {path}` "
                "and convert the datcom.out it writes")
    return f"{path} is not a Digital DATCOM report: no page of a report found"


def _write(path: Path, text: str) -> str | None:
    from datcom_py.cli.run import write_atomically

    blocking = next((p for p in path.parents if p.exists() and not p.is_dir()), None)
    if blocking is not None:
        return f"cannot write {path}: {blocking} is a file, not a folder"
    try:
        write_atomically(path, text)
    except OSError as exc:
        return f"cannot write {path}: {exc.strerror or exc}"
    return None


def _wide_paths(output: Path, names) -> list[Path]:
    suffix = output.suffix or ".csv"
    return [output.with_name(f"{output.stem}-{name}{suffix}") for name in names]


def run(args: argparse.Namespace) -> int:
    from datcom_py.errors import ReportError
    from datcom_py.export import to_csv, to_json, to_wide_csv
    from parsers.out import read_report

    def fail(message: str) -> int:
        print(f"datcom-py convert: {message}", file=sys.stderr)
        return NOT_READ

    wide = args.to == "csv" and args.layout == "wide"
    if wide and not args.output:
        print("datcom-py convert: --layout wide writes one file per table: give -o FILE.csv",
              file=sys.stderr)
        return 2
    path = Path(args.report)
    reason = _refusal(path)
    if reason:
        return fail(reason)
    try:
        results = read_report(path)
    except ReportError as exc:
        return fail(str(exc))
    reason = _not_a_report(path, results)
    if reason:
        return fail(reason)
    for warning in results.warnings:
        print(f"warning: {warning}", file=sys.stderr)
    if wide:
        tables = to_wide_csv(results)
        if not tables:
            return fail(f"{path}: no result table to write")
        paths = _wide_paths(Path(args.output), tables)
        for target, text in zip(paths, tables.values()):
            reason = _write(target, text)
            if reason:
                return fail(reason)
        print(f"datcom-py convert: wrote {len(paths)} files {paths[0]} .. {paths[-1].name}",
              file=sys.stderr)
        return 0
    text = to_json(results) if args.to == "json" else to_csv(results)
    text = text if text.endswith("\n") else text + "\n"
    if args.output:
        reason = _write(Path(args.output), text)
        return fail(reason) if reason else 0
    sys.stdout.write(text)
    return 0
