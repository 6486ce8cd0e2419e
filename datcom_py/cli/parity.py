"""``datcom-py parity REF.out OURS.out``: value-by-value parity of a report
against a reference report (DESIGN.md section 5), as a table ending with
``parity: M/N = P% values within tolerance``."""

from __future__ import annotations

import argparse
import sys
from pathlib import Path


def add_arguments(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("reference", help="the reference report (e.g. the Fortran's datcom.out)")
    parser.add_argument("ours", help="the report to measure")
    parser.add_argument("--summary", action="store_true",
                        help="one line per case and page kind, no columns")
    parser.add_argument("--differences", type=int, default=0, metavar="N",
                        help="also list the first N values that do not match")
    parser.add_argument("--json", action="store_true",
                        help="print the counts as JSON instead of the table")
    parser.add_argument("--min", type=float, default=None, metavar="PERCENT",
                        help="exit with status 1 when parity is below PERCENT")


def run(args: argparse.Namespace) -> int:
    from comparisons.parity import compare
    from datcom_py.errors import ReportError
    from parsers.out import read_report

    for name in (args.reference, args.ours):
        if not Path(name).is_file():
            print(f"datcom-py parity: no such report: {name}", file=sys.stderr)
            return 2
    try:
        reports = [read_report(Path(name)) for name in (args.reference, args.ours)]
    except (ReportError, OSError) as exc:
        print(f"datcom-py parity: {exc}", file=sys.stderr)
        return 1
    for name, read in zip((args.reference, args.ours), reports):
        if not any(p.blocks or p.scalars for case in read.cases for p in case.pages):  # 0/0 is no 100 %
            print(f"datcom-py parity: {name}: not a datcom.out report (no table or value found)", file=sys.stderr)
            return 1
    report = compare(*reports, keep_differences=max(args.differences, 0))
    if args.json:
        import json

        print(json.dumps(report.as_dict(), indent=1))
    else:
        for difference in report.differences[:args.differences]:
            ours = difference.ours.text if difference.ours else "(missing)"
            where = " | ".join(str(k) for k in difference.key)
            print(f"{where}: ref {difference.ref.text or difference.ref.flag.name} ours {ours}")
        print(report.render(columns=not args.summary))
    if args.min is not None and 100.0 * report.fraction < args.min:
        return 1
    return 0
