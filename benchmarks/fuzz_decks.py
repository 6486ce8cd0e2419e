"""Fuzzing at scale: seeded mutations of the oracle decks through ``check``
and ``run``, and a tally of how each ends (issue 11, item 8).

Mutation ``ID`` of seed ``S`` is drawn from ``random.Random(f"{S}:{ID}")``:
the deck (of the sorted ``shared/oracle`` and ``shared/oracle-gen`` decks),
the operator (``benchmarks.fuzz_mutations``) and its edit. Each mutated deck
goes through ``datcom_py.cli.main(["check", deck])`` and
``main([deck, "-o", tmp/datcom.out])`` in a worker process (output captured,
the report in a temporary folder), and the end is classified:

* check: its exit status; failed = any non-zero status;
* run: ``computed`` (0), ``marked`` (1), ``input`` (refused for its input),
  ``unreadable``, ``internal`` (a bug), ``timeout``, ``crash`` (the worker
  died). Two contracts are recognised, found by probing an empty deck:
  ``new`` (exit 0/1/2/3/4 as in the lead's contract; empty deck -> 3) and
  ``old`` (0/1/2; an internal exception shows only as ``case 1: KeyError:
  ...`` on stderr, a refused case as a deck error or the DATCOM input-check
  abort);
* failures: ``internal`` (grouped by exception class and first raise site,
  found by re-running the cases through ``engine.run_case``), an exception
  escaping ``main`` (a traceback for a user), NaN/inf printed in a report
  with exit 0, "check passed but run refused for input", "check failed but
  run ran", timeout, crash. Tallied too (not failures here): huge numbers
  printed with exit 0, Python warnings.

Usage (from the repository root)::

    python benchmarks/fuzz_decks.py --n 2000 --seed 11 --jobs 2 --json fuzz.json
    python benchmarks/fuzz_decks.py --seed 11 --replay 1234 --write deck.dcm

The tallies and the JSON are ``benchmarks.fuzz_tally``'s. Workers have a per-mutation time limit (``--timeout``) and an address-space
limit (``--memory-mb`` above their size at start, ``resource.setrlimit``),
and are replaced every ``--recycle`` mutations to keep memory bounded.
"""

from __future__ import annotations

import argparse
import contextlib
import io
import json
import multiprocessing
from multiprocessing.connection import wait
import os
from pathlib import Path
import random
import re
import resource
import signal
import sys
import tempfile
import time
import traceback
import warnings

REPO = Path(__file__).resolve().parents[1]
if str(REPO) not in sys.path:
    sys.path.insert(0, str(REPO))

from benchmarks.fuzz_mutations import mutate  # noqa: E402
from benchmarks.fuzz_tally import failures_json, print_tallies, tallies  # noqa: E402

SHARED = Path(os.environ.get("DATCOM_SHARED", REPO.parent / "shared"))
ROOTS = ("oracle", "oracle-gen")
EXCEPTION_TEXT = re.compile(r"\b([A-Z][A-Za-z0-9_]*(?:Error|Exception)|StopIteration)\b: ?(.*)$",
                            re.MULTILINE)
DECK_ERROR = re.compile(r":\d+:\d+: error\b")
NON_FINITE = re.compile(r"(?<![A-Za-z])[-+]?(?:nan|inf(?:inity)?)(?![A-Za-z])", re.IGNORECASE)
ECHO_NOTE = re.compile(r"\s+\*\* (?:ERROR|WARNING) \*\*")  # the input-card echo's flag
HUGE = re.compile(r"\d\.\d+(?:[Ee][+-]?|[+-])\d{3}\b")
FAILURES = ("internal", "traceback", "nan-exit-0", "check-passed-run-refused",
            "check-failed-run-ran", "timeout", "crash")


class FuzzTimeout(BaseException):
    """Raised by the alarm; a BaseException so no ``except Exception`` eats it."""


def corpus(shared: Path = SHARED, roots=ROOTS, names=None) -> list[tuple[str, Path]]:
    """``(root/case, input.dcm)`` of every deck, sorted; ``names`` keeps only
    those cases."""
    decks = []
    for root in roots:
        for path in sorted((shared / root).glob("*/input.dcm")):
            if names is None or path.parent.name in names:
                decks.append((f"{root}/{path.parent.name}", path))
    return decks


def make_mutation(index: int, seed: int, decks) -> dict:
    rng = random.Random(f"{seed}:{index}")
    name, path = decks[rng.randrange(len(decks))]
    text = path.read_bytes().decode("latin-1")
    new, operator, detail = mutate(text, rng)
    return {"id": index, "seed": seed, "deck": name, "operator": operator, "detail": detail,
            "data": new.encode("latin-1")}


def _call(argv) -> dict:
    """``datcom_py.cli.main(argv)`` with its output captured: status, stdout,
    stderr, Python warnings, and an exception that escaped (a traceback)."""
    from datcom_py.cli import main

    out, err = io.StringIO(), io.StringIO()
    result = {"status": None, "escaped": None}
    with warnings.catch_warnings(record=True) as caught, \
            contextlib.redirect_stdout(out), contextlib.redirect_stderr(err):
        warnings.simplefilter("always")
        try:
            result["status"] = int(main([str(a) for a in argv]) or 0)
        except SystemExit as exc:
            result["status"] = exc.code if isinstance(exc.code, int) else 2
        except FuzzTimeout:
            raise
        except BaseException as exc:  # noqa: BLE001 - this is what we measure
            result["escaped"] = _exception_record(exc)
    result.update(stdout=out.getvalue(), stderr=err.getvalue(),
                  warnings=sorted({f"{w.category.__name__} at {_short(w.filename)}:{w.lineno}"
                                   for w in caught}))
    return result


def _short(filename: str) -> str:
    try:
        return str(Path(filename).resolve().relative_to(REPO))
    except ValueError:
        return Path(filename).name


def _exception_record(exc: BaseException) -> dict:
    """Type, message and the innermost frame in the project's code."""
    site = "?"
    for frame in reversed(traceback.extract_tb(exc.__traceback__)):
        short = _short(frame.filename)
        if short.startswith(("datcom_py", "parsers", "comparisons")):
            site = f"{short}:{frame.lineno} {frame.name}"
            break
    return {"type": type(exc).__name__, "message": str(exc)[:200], "site": site}


_CONTRACT: list[str] = []


def contract() -> str:
    """``new`` when ``run`` on an empty deck exits 3 (the lead's contract),
    else ``old``; probed once per process."""
    if not _CONTRACT:
        with tempfile.TemporaryDirectory() as tmp:
            empty = Path(tmp, "empty.dcm")
            empty.write_bytes(b"")
            status = _call([empty, "-o", Path(tmp, "datcom.out")])["status"]
        _CONTRACT.append("new" if status == 3 else "old")
    return _CONTRACT[0]


def _project_error(name: str) -> bool:
    """``name`` is one of the project's declared errors (a DeckError, a
    NoMethod ...), whose text is a message, not an internal exception."""
    from datcom_py import errors
    kind = getattr(errors, name, None)
    return isinstance(kind, type) and issubclass(kind, errors.DatcomError)


def python_exceptions(text: str) -> list[re.Match]:
    """``TypeName: message`` of a Python exception (not a project error) in ``text``."""
    return [m for m in EXCEPTION_TEXT.finditer(text) if not _project_error(m.group(1))]


def run_class(status, stderr: str, kind: str) -> str:
    """How a run ended, the same words for both contracts."""
    if status == 4 or python_exceptions(stderr) or "internal error" in stderr:
        return "internal"
    if kind == "new":
        return {0: "computed", 1: "marked", 2: "input", 3: "unreadable"}.get(status, f"status {status}")
    if status == 2:
        return "unreadable"
    if DECK_ERROR.search(stderr) or "aborted by the DATCOM input check" in stderr:
        return "input"
    return {0: "computed", 1: "marked"}.get(status, f"status {status}")


def internal_messages(stderr: str) -> list[dict]:
    return [{"type": m.group(1), "message": m.group(2)[:200]} for m in python_exceptions(stderr)]


def raise_sites(deck_path: Path) -> list[dict]:
    """Re-run each case through ``engine.run_case`` (outside ``run_deck``'s
    catch) for the exception's class and first raise site."""
    try:
        from datcom_py.engine import flaps, run_case
        from datcom_py.errors import DatcomError
        from parsers.dcm import read_deck
        deck = read_deck(deck_path)
    except Exception as exc:  # noqa: BLE001 - a changed API: no sites, not a crash
        return [_exception_record(exc)]
    found = []
    state = flaps.start_run()
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        for case in deck.cases:
            if not case.runnable:
                continue
            try:
                run_case(case)
            except DatcomError:
                continue
            except FuzzTimeout:
                raise
            except Exception as exc:  # noqa: BLE001
                found.append(dict(_exception_record(exc), case=case.index))
    flaps.end_run(state)
    return found


def _printed(report: str, deck_text: str, pattern) -> list[str]:
    """Report lines matching ``pattern``, not counting the echoed input cards."""
    cards = {line.strip() for line in deck_text.splitlines()}
    return [line for line in report.splitlines()
            if pattern.search(line) and ECHO_NOTE.split(line)[0].strip() not in cards]


def evaluate(mutation: dict, timeout: float = 20.0) -> dict:
    """Check and run one mutated deck; the outcome record with its labels."""
    start = time.perf_counter()
    record = {k: v for k, v in mutation.items() if k != "data"}
    previous = signal.signal(signal.SIGALRM, _alarm) if timeout else None
    if timeout:
        signal.setitimer(signal.ITIMER_REAL, timeout)
    try:
        record.update(_evaluate(mutation))
    except FuzzTimeout:
        record.update(run_class="timeout", labels=["timeout"])
    except MemoryError:
        record.update(run_class="crash", labels=["crash"], memory=True)
    finally:
        if timeout:
            signal.setitimer(signal.ITIMER_REAL, 0)
            signal.signal(signal.SIGALRM, previous)
    record["seconds"] = round(time.perf_counter() - start, 3)
    record["rss_mb"] = round(resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024)
    return record


def _alarm(signum, frame):
    raise FuzzTimeout()


def _evaluate(mutation: dict) -> dict:
    kind = contract()
    with tempfile.TemporaryDirectory(prefix="fuzz-") as tmp:
        deck = Path(tmp, "deck.dcm")
        deck.write_bytes(mutation["data"])
        check = _call(["check", deck])
        run = _call([deck, "-o", Path(tmp, "datcom.out")])
        report_path = Path(tmp, "datcom.out")
        report = report_path.read_text("latin-1") if report_path.exists() else ""
        outcome = {"contract": kind, "check_status": check["status"],
                   "check_errors": len(DECK_ERROR.findall(check["stdout"] + check["stderr"])),
                   "run_status": run["status"], "report": bool(report)}
        text = mutation["data"].decode("latin-1")
        nan = _printed(report, text, NON_FINITE)
        huge = _printed(report, text, HUGE)
        labels, internal = [], []
        for name, call in (("check", check), ("run", run)):
            if call["escaped"]:
                labels.append("traceback")
                internal.append(dict(call["escaped"], where=name))
        cls = "internal" if run["escaped"] else run_class(run["status"], run["stderr"], kind)
        if cls == "internal" and not run["escaped"]:
            labels.append("internal")
            internal += raise_sites(deck) or internal_messages(run["stderr"])
        if python_exceptions(check["stdout"] + check["stderr"]) and not check["escaped"]:
            labels.append("internal")
            internal += [dict(m, where="check") for m in internal_messages(check["stderr"] + check["stdout"])]
        check_failed = check["status"] != 0
        if nan and run["status"] == 0:
            labels.append("nan-exit-0")
        if not check_failed and cls in ("input", "unreadable"):
            labels.append("check-passed-run-refused")
        if check_failed and cls in ("computed", "marked"):
            labels.append("check-failed-run-ran")
        outcome.update(run_class=cls, labels=sorted(set(labels)), internal=internal,
                       nan_lines=nan[:3], nan_printed=bool(nan),
                       huge_exit_0=bool(huge) and run["status"] == 0,
                       warnings=run["warnings"] + check["warnings"],
                       run_stderr_tail=run["stderr"][-600:] if labels else "")
    return outcome


# ---------------------------------------------------------------- the pool

def _limit_memory(megabytes: int) -> None:
    """Address space: the worker's size now plus ``megabytes``."""
    if not megabytes:
        return
    with open("/proc/self/status") as status:
        size_kb = next(int(line.split()[1]) for line in status if line.startswith("VmSize:"))
    limit = size_kb * 1024 + megabytes * 2**20
    resource.setrlimit(resource.RLIMIT_AS, (limit, limit))


def _worker(conn, decks, timeout, memory_mb) -> None:
    signal.signal(signal.SIGINT, signal.SIG_IGN)
    _limit_memory(memory_mb)
    contract()
    while True:
        task = conn.recv()
        if task is None:
            return
        index, seed = task
        try:
            record = evaluate(make_mutation(index, seed, decks), timeout)
        except BaseException as exc:  # noqa: BLE001 - the harness itself must go on
            record = {"id": index, "seed": seed, "run_class": "crash", "labels": ["crash"],
                      "internal": [_exception_record(exc)]}
        conn.send(record)


def run_many(ids, seed: int, decks, *, jobs: int = 2, timeout: float = 20.0,
             memory_mb: int = 1536, recycle: int = 200, progress=None) -> list[dict]:
    """Evaluate mutations ``ids`` in ``jobs`` worker processes. A worker past
    twice the time limit (stuck outside Python) is killed and its mutation
    counted as a timeout; a worker that dies counts a crash."""
    context = multiprocessing.get_context("fork")
    pending, results, workers = list(ids)[::-1], [], {}

    def start():
        parent, child = context.Pipe()
        proc = context.Process(target=_worker, args=(child, decks, timeout, memory_mb), daemon=True)
        proc.start()
        child.close()
        workers[parent] = {"proc": proc, "task": None, "since": 0.0, "done": 0}

    def give(conn):
        slot = workers[conn]
        if not pending or slot["done"] >= recycle:
            conn.send(None)
            slot["proc"].join(5)
            del workers[conn]
            if pending:
                start()
                give(list(workers)[-1])
            return
        slot["task"], slot["since"] = pending.pop(), time.monotonic()
        conn.send((slot["task"], seed))

    for _ in range(max(1, min(jobs, len(pending)))):
        start()
    for conn in list(workers):
        give(conn)
    while workers:
        for conn in wait(list(workers), timeout=1.0):
            slot = workers[conn]
            try:
                record = conn.recv()
            except (EOFError, OSError):  # the worker died
                results.append({"id": slot["task"], "seed": seed, "run_class": "crash",
                                "labels": ["crash"]})
                slot["proc"].join(5)
                del workers[conn]
                if pending:
                    start()
                    give(list(workers)[-1])
                continue
            results.append(record)
            slot["done"] += 1
            if progress:
                progress(len(results), record)
            give(conn)
        for conn, slot in list(workers.items()):
            if slot["task"] is not None and time.monotonic() - slot["since"] > 2 * timeout + 10:
                slot["proc"].kill()
                slot["proc"].join()
                results.append({"id": slot["task"], "seed": seed, "run_class": "timeout",
                                "labels": ["timeout"]})
                del workers[conn]
                if pending:
                    start()
                    give(list(workers)[-1])
    return sorted(results, key=lambda r: r["id"])


def attach_mutations(records, decks) -> None:
    """Deck, operator and edit for records made where the worker died."""
    for record in records:
        if "deck" not in record:
            m = make_mutation(record["id"], record["seed"], decks)
            record.update({k: m[k] for k in ("deck", "operator", "detail")})


def subprocess_sample(ids, seed, decks, timeout) -> list[int]:
    """Run a few mutations as a user does (a child ``python -m datcom_py``);
    the ids whose stderr holds a Python traceback."""
    import subprocess
    bad = []
    for index in ids:
        m = make_mutation(index, seed, decks)
        with tempfile.TemporaryDirectory() as tmp:
            deck = Path(tmp, "deck.dcm")
            deck.write_bytes(m["data"])
            for argv in (["check", deck], [deck, "-o", Path(tmp, "datcom.out")]):
                try:
                    done = subprocess.run([sys.executable, "-m", "datcom_py", *map(str, argv)],
                                          capture_output=True, text=True, timeout=timeout * 3,
                                          cwd=tmp, errors="replace")
                except subprocess.TimeoutExpired:
                    continue
                if "Traceback (most recent call last)" in done.stderr + done.stdout:
                    bad.append(index)
    return sorted(set(bad))


def replay(index: int, seed: int, decks, write: Path | None) -> None:
    m = make_mutation(index, seed, decks)
    print(f"mutation {index} (seed {seed}): {m['deck']} {m['operator']}: {m['detail']}")
    if write:
        Path(write).write_bytes(m["data"])
        print(f"mutated deck written to {write}")
    record = evaluate(m, timeout=0)
    print(json.dumps(record, indent=1, default=str))
    if record.get("run_class") == "internal":
        with tempfile.TemporaryDirectory() as tmp:
            deck = Path(tmp, "deck.dcm")
            deck.write_bytes(m["data"])
            from datcom_py.engine import flaps, run_case
            from parsers.dcm import read_deck
            state = flaps.start_run()
            for case in read_deck(deck).cases:
                if case.runnable:
                    try:
                        run_case(case)
                    except Exception:  # noqa: BLE001 - shown to the developer
                        traceback.print_exc()
            flaps.end_run(state)


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--n", type=int, default=10_000, help="mutations (default 10000)")
    parser.add_argument("--seed", type=int, default=11)
    parser.add_argument("--jobs", type=int, default=2, help="worker processes (default 2)")
    parser.add_argument("--timeout", type=float, default=20.0, help="seconds per mutation")
    parser.add_argument("--memory-mb", type=int, default=1536,
                        help="address space a worker may grow by (MiB)")
    parser.add_argument("--recycle", type=int, default=200, help="mutations per worker")
    parser.add_argument("--json", type=Path, default=Path("fuzz_failures.json"))
    parser.add_argument("--sample", type=int, default=10,
                        help="mutations also run as a child process, for traceback text")
    parser.add_argument("--stream", type=Path, default=None,
                        help="also write each outcome as it comes (JSON lines)")
    parser.add_argument("--ids-from", type=Path, default=None,
                        help="re-run only the failures listed in this JSON (same seed)")
    parser.add_argument("--replay", type=int, default=None, help="reproduce one mutation")
    parser.add_argument("--write", type=Path, default=None, help="with --replay: save the deck")
    parser.add_argument("--shared", type=Path, default=SHARED)
    args = parser.parse_args(argv)
    decks = corpus(args.shared)
    if not decks:
        print(f"no decks under {args.shared} ({', '.join(ROOTS)})", file=sys.stderr)
        return 2
    if args.replay is not None:
        replay(args.replay, args.seed, decks, args.write)
        return 0
    return sweep(args, decks)


def sweep(args: argparse.Namespace, decks) -> int:
    """Run the mutations, print the tallies, write the failures' JSON."""
    started = time.perf_counter()
    stream = open(args.stream, "w") if args.stream else None

    def progress(done, record):
        if stream:
            stream.write(json.dumps(record, default=str) + "\n")
            stream.flush()
        if done % 250 == 0:
            print(f"  {done}/{args.n}  {time.perf_counter() - started:.0f} s", file=sys.stderr)

    ids = range(args.n)
    if args.ids_from:  # re-run the failures of an earlier run (e.g. after a fix)
        ids = [r["id"] for r in json.loads(args.ids_from.read_text())["failures"]]
        args.n = len(ids)
    records = run_many(ids, args.seed, decks, jobs=args.jobs, timeout=args.timeout,
                       memory_mb=args.memory_mb, recycle=args.recycle, progress=progress)
    attach_mutations(records, decks)
    elapsed = time.perf_counter() - started
    print_tallies(tallies(records))
    peak = max([r.get("rss_mb") or 0 for r in records]
               + [resource.getrusage(resource.RUSAGE_CHILDREN).ru_maxrss / 1024])
    slowest = max(records, key=lambda r: r.get("seconds") or 0)
    print(f"\n{elapsed:.0f} s wall for {args.n} mutations, {args.jobs} workers; "
          f"largest worker peak RSS {peak:.0f} MiB; slowest mutation {slowest.get('seconds')} s "
          f"(id {slowest['id']})")
    if args.sample:
        step = max(1, args.n // args.sample)
        bad = subprocess_sample(list(ids)[::step][:args.sample], args.seed, decks, args.timeout)
        print(f"child-process sample of {args.sample}: traceback text in {bad or 'none'}")
    args.json.write_text(json.dumps(failures_json(records, args.seed, args.n, contract(), elapsed),
                                    indent=1, default=str))
    print(f"failures written to {args.json}")
    return 0

if __name__ == "__main__":
    sys.exit(main())
