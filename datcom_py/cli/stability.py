"""``datcom-py stability INPUT [--mass MASS.toml] [-o DIR]``: modes,
MIL-F-8785C levels and stability verdicts; with ``-o`` also root-locus and
weight-function figures (PNG) in DIR.

INPUT is a derivatives TOML file (``stability.io``), or, with ``--mass``, a
``.dcm`` deck (run through the engine) or a Digital DATCOM report
(``datcom.out``, read by ``parsers.out``) whose static and dynamic
(DAMP) derivative pages give the derivatives (``stability.datcom_results``).
The results' units (feet from the engine, the deck's DIM from a report) are
converted to the mass file's ``units`` there, so a deck and its Fortran
report give the same stability result; the flight condition and reference
dimensions used are printed with their units.
Exit 0 on success, 1 on unusable input, 2 when derivatives are missing
(each named with the deck card or namelist that would provide it).
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

import numpy as np


def add_arguments(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("input", help="derivatives (TOML), a .dcm deck or a datcom.out report")
    parser.add_argument("-o", "--output", metavar="DIR", help="write PNG figures into DIR")
    parser.add_argument("--mass", metavar="TOML",
                        help="mass, inertia and flight choice for a .dcm deck or a report")


def _from_datcom(path: Path, mass_path: Path):
    """(StabilityCase, notes) from a deck or a report and a mass file."""
    from datcom_py.stability import datcom_results

    mass = datcom_results.load_mass(mass_path)
    cards = None
    if path.suffix.lower() == ".dcm":
        from datcom_py.engine import run_deck
        from parsers.dcm import read_deck

        deck = read_deck(path)
        cards = {c.index: (c.deriv, c.dim) for c in deck.cases}  # DERIV; units come with the results
        results = run_deck(deck)
    else:
        from parsers.out import read_report

        results = read_report(path)
    taken = datcom_results.take_derivatives(results, mass, cards)
    notes = taken.notes + tuple(datcom_results.format_taken(taken).strip().splitlines())
    return datcom_results.stability_case(taken, mass), notes


def run(args: argparse.Namespace) -> int:
    from datcom_py.errors import DatcomError
    from datcom_py.stability import analysis, io
    from datcom_py.stability.datcom_results import MissingDerivatives

    path = Path(args.input)
    notes: tuple[str, ...] = ()
    try:
        if args.mass:
            case, notes = _from_datcom(path, Path(args.mass))
        elif path.suffix.lower() == ".dcm":
            print(f"datcom-py stability: {path}: a deck needs --mass MASS.toml (weight, inertia, "
                  "gravity, units)", file=sys.stderr)
            return 1
        else:
            case = io.load(path)
        result = analysis.analyse(case)
    except MissingDerivatives as exc:
        print(f"datcom-py stability: {path}: {exc}", file=sys.stderr)
        return 2
    except (OSError, ValueError, KeyError, DatcomError) as exc:
        print(f"datcom-py stability: {path}: {exc}", file=sys.stderr)
        return 1
    sys.stdout.write(analysis.format_report(result))
    for note in notes:
        print(f"note: {note}")
    if args.output:
        try:
            figures = write_figures(case, result, Path(args.output))
        except (OSError, ValueError) as exc:
            print(f"datcom-py stability: {path}: {exc}", file=sys.stderr)
            return 1
        for written in figures:
            print(f"wrote {written}")
    return 0


def write_figures(case, result, outdir: Path) -> list[Path]:
    from datcom_py.stability import plots, weight_functions
    from datcom_py.stability.analysis import root_loci

    outdir.mkdir(parents=True, exist_ok=True)
    written = []
    for axis, name, values, roots in root_loci(case):
        written.append(plots.plot_root_locus(values, roots, outdir / f"root_locus_{axis}.png",
                                             parameter=name, title=f"{case.name}: {axis} root locus"))
    for axis, model in result.models.items():
        _, weights = weight_functions.linear_verdict(model.a)
        pair = (1, 2) if axis == "longitudinal" else (0, 2)  # (alpha, q) or (beta, r)
        ranges = ((-np.radians(10.0), np.radians(10.0)), (-np.radians(10.0), np.radians(10.0)))
        written.append(plots.plot_weight_function(weights, model.a, model.states, pair, ranges,
                                                  outdir / f"weight_function_{axis}.png",
                                                  title=f"{case.name}: {axis} total weight function"))
    return written
