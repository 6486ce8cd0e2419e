"""The parity suite: every oracle deck through our whole chain, compared with
the Fortran's ``datcom.out`` under the DESIGN.md section 5 rule.

For each case folder of ``../shared/oracle`` and ``../shared/oracle-gen``:
``parsers.dcm.read_deck`` -> ``datcom_py.engine.run_deck`` ->
``datcom_py.report.format_report`` -> ``parsers.out.read_report`` ->
``comparisons.parity.compare`` against the folder's ``datcom.out`` (result
pages only, of the deck cases the engine ran).

Floors (``tests/parity_floors.json``, fractions, only go up; absent = 0):
``"oracle/<folder>#<n>"`` is the floor of deck case ``n`` of that folder,
``"oracle/<folder>"`` the floor of the whole folder. Per deck case floors stay
valid while the engine learns the other cases of a deck. A deck the chain
cannot run yet (the engine missing, ``UnsupportedConfiguration``, no result
page produced) is "not covered", and so is each deck case that printed no
result page (its reference values are left out); a crash counts as not
covered while no floor names the folder, and fails once one does. The
summary (per folder parity, coverage, corpus parity) prints at the end of the
session. ``python -m tests.test_parity_suite`` raises the floors file to the
parity measured today (never lowers a floor).
"""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from comparisons.parity import RESULT_KINDS, compare
from datcom_py.results import Results
from parsers.out import read_report
from tests.parity_plugin import Outcome, ParitySummary
from tests.support import ORACLE, ORACLE_GEN, REPO, oracle_cases

pytestmark = pytest.mark.parity

CORPUS = [p for p in oracle_cases(ORACLE) + oracle_cases(ORACLE_GEN)
          if (p / "datcom.out").exists()]
FLOORS_FILE = REPO / "tests" / "parity_floors.json"
FLOORS: dict[str, float] = json.loads(FLOORS_FILE.read_text())["floors"]


def _name(folder: Path) -> str:
    return f"{folder.parent.name}/{folder.name}"


def _case_floors(name: str) -> dict[int, float]:
    prefix = name + "#"
    return {int(k[len(prefix):]): float(v) for k, v in FLOORS.items() if k.startswith(prefix)}


@pytest.fixture(scope="module")
def summary(request) -> ParitySummary:
    plugin = ParitySummary()
    plugin.corpus_size = len(CORPUS)
    request.config.pluginmanager.register(plugin, "datcom-parity-summary")
    return plugin


def _chain():
    """The deck reader, engine and report writer, or the reason they are absent."""
    try:
        from datcom_py.engine import run_deck
        from datcom_py.report import format_report
        from parsers.dcm import read_deck
    except ImportError as exc:
        return None, f"chain not available ({exc})"
    return (read_deck, run_deck, format_report), ""


def _only(results: Results, cases: set[int]) -> Results:
    return Results(cases=[c for c in results.cases if c.index in cases], source=results.source)


def run_folder(folder: Path) -> Outcome:
    from datcom_py.errors import DatcomError, UnsupportedConfiguration

    name = _name(folder)
    ref = read_report(folder / "datcom.out")
    known = dict(floor=float(FLOORS.get(name, 0.0)), cases_total=len(ref.cases),
                 case_floors=len(_case_floors(name)))
    chain, reason = _chain()
    if chain is None:
        return Outcome(name, False, reason=reason, **known)
    read_deck, run_deck, format_report = chain
    try:
        deck = read_deck(folder / "input.dcm")
        results = run_deck(deck)
    except UnsupportedConfiguration as exc:
        return Outcome(name, False, reason=f"unsupported: {exc}", **known)
    except DatcomError as exc:
        return Outcome(name, False, reason=f"{type(exc).__name__}: {exc}", **known)
    ours = read_report(format_report(deck, results))
    run = {c.index for c in ours.cases if any(p.kind in RESULT_KINDS for p in c.pages)}
    run &= {c.index for c in ref.cases}
    if not run:
        return Outcome(name, False, reason="no case of the deck supported", **known)
    # a deck case the engine could not run (no result page) is not covered
    report = compare(_only(ref, run), _only(ours, run))
    kinds: dict[str, tuple[int, int]] = {}
    for case in report.cases():
        for kind, tally in report.by_kind(case).items():
            m, t = kinds.get(kind, (0, 0))
            kinds[kind] = (m + tally.matched, t + tally.total)
    note = f"our report has {len(ours.warnings)} page(s) of unknown kind" if ours.warnings else ""
    return Outcome(name, True, report.matched, report.total, cases_run=len(run), kinds=kinds,
                   reason=note, case_fractions={i: report.case(i).fraction for i in run},
                   **known)


def _check_floors(outcome: Outcome) -> None:
    if outcome.floor > 0:
        assert outcome.covered, f"{outcome.name} has floor {outcome.floor} but {outcome.reason}"
        assert outcome.fraction >= outcome.floor, (
            f"{outcome.name}: parity {outcome.fraction:.4f} below its floor {outcome.floor}")
    for index, floor in sorted(_case_floors(outcome.name).items()):
        got = outcome.case_fractions.get(index)
        assert got is not None, f"{outcome.name} case {index} has floor {floor} but did not run " \
                                f"({outcome.reason or 'no result page'})"
        assert got >= floor, f"{outcome.name} case {index}: parity {got:.4f} below floor {floor}"


@pytest.mark.parametrize("folder", CORPUS, ids=_name)
def test_parity_at_least_floor(folder: Path, summary: ParitySummary) -> None:
    name = _name(folder)
    floored = name in FLOORS or bool(_case_floors(name))
    try:
        outcome = run_folder(folder)
    except Exception as exc:  # a crash of the chain on this deck
        from datcom_py.errors import DatcomError

        summary.add(Outcome(name, False, floor=float(FLOORS.get(name, 0.0)),
                            reason=f"crash: {type(exc).__name__}: {exc}"))
        if floored or not isinstance(exc, DatcomError):  # a bug (the engine runs strict) fails
            raise
        return
    summary.add(outcome)
    _check_floors(outcome)


def test_floors_name_corpus_cases_and_are_fractions() -> None:
    names = {_name(p) for p in CORPUS}
    for key, floor in FLOORS.items():
        assert 0.0 <= float(floor) <= 1.0, key
        folder, _, case = key.partition("#")
        assert case == "" or case.isdigit(), f"bad deck case in floor key {key}"
        if CORPUS:
            assert folder in names, f"floor for unknown case folder {key}"


def raise_floors() -> dict[str, float]:
    """Floors raised to today's parity (rounded down to 0.5 %), never lowered:
    every deck case that runs, and each folder whose deck cases all run."""
    import math

    floors = dict(FLOORS)
    for folder in CORPUS:
        outcome = run_folder(folder)
        if not outcome.covered:
            continue
        measured = {f"{outcome.name}#{i}": f for i, f in outcome.case_fractions.items()}
        if outcome.cases_run == outcome.cases_total:
            measured[outcome.name] = outcome.fraction
        for key, fraction in measured.items():
            floors[key] = max(floors.get(key, 0.0), math.floor(fraction * 200 + 1e-9) / 200)
    return dict(sorted(floors.items()))


if __name__ == "__main__":  # python -m tests.test_parity_suite: raise the floors file
    data = json.loads(FLOORS_FILE.read_text())
    data["floors"] = raise_floors()
    FLOORS_FILE.write_text(json.dumps(data, indent=1) + "\n")
    print(f"{len(data['floors'])} floors in {FLOORS_FILE}")
