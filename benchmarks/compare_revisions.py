"""Run every deck through ``datcom-py`` at two revisions and list the decks
whose ``datcom.out`` (or exit status) differs.

``python benchmarks/compare_revisions.py [REV_A [REV_B]]`` (default: ``main``
against the working tree of this repository, uncommitted edits included).
A revision is anything ``git rev-parse`` accepts; ``WORKTREE`` (or ``.``)
names the working tree. Each named revision is checked out with
``git worktree add --detach`` into a temporary folder, and each deck is run as
``PYTHONPATH=<that tree> python -m datcom_py DECK -o <temp>/datcom.out``
from inside that tree; before running, the script asks each interpreter
where ``datcom_py`` and ``parsers`` come from and stops when they do not
come from that tree (an editable install elsewhere would otherwise win).

Decks: every case of ``../shared/oracle`` and ``../shared/oracle-gen``
(``input.dcm``) and every ``*.dcm`` / ``input.dcm`` under ``fixtures/`` of
REV_B (the same deck file is given to both revisions). Reports are written
under a temporary folder (``--keep`` keeps it and prints its path), never
beside a deck: ``../shared`` is read-only.

Exit 0 when no deck differs, 1 otherwise. Prints one line per differing
deck (``DIFF`` report text, ``STATUS`` exit status, ``MISSING`` a report
written by one revision only), then a summary with the wall time.
"""

from __future__ import annotations

import argparse
from concurrent.futures import ThreadPoolExecutor
import contextlib
import os
from pathlib import Path
import shutil
import signal
import subprocess
import sys
import tempfile
import time

REPO = Path(__file__).resolve().parents[1]
WORKTREE = ("WORKTREE", ".")


def decks(shared: Path, fixtures: Path) -> list[Path]:
    """Every deck of the corpus, sorted and without duplicates."""
    found: set[Path] = set()
    for corpus in (shared / "oracle", shared / "oracle-gen"):
        if corpus.is_dir():
            found.update(p / "input.dcm" for p in corpus.iterdir() if (p / "input.dcm").is_file())
    if fixtures.is_dir():
        found.update(p for p in fixtures.rglob("*.dcm") if p.is_file())
    return sorted(p.resolve() for p in found)


@contextlib.contextmanager
def checkout(rev: str, scratch: Path):
    """A tree holding ``rev``: this repository itself for the working tree,
    else a detached ``git worktree`` removed on exit."""
    if rev in WORKTREE:
        yield REPO
        return
    commit = subprocess.run(["git", "rev-parse", "--verify", f"{rev}^{{commit}}"], cwd=REPO,
                            capture_output=True, text=True, check=True).stdout.strip()
    tree = scratch / f"tree-{commit[:12]}-{len(list(scratch.iterdir()))}"
    subprocess.run(["git", "worktree", "add", "--detach", "--quiet", str(tree), commit],
                   cwd=REPO, check=True)
    try:
        yield tree
    finally:
        subprocess.run(["git", "worktree", "remove", "--force", str(tree)], cwd=REPO,
                       check=False)


def environment(tree: Path) -> dict[str, str]:
    env = dict(os.environ)
    env["PYTHONPATH"] = str(tree)
    env.pop("PYTHONSTARTUP", None)
    return env


def check_imports_from(tree: Path) -> None:
    """Stop unless ``datcom_py`` and ``parsers`` are imported from ``tree``."""
    code = ("import datcom_py, parsers, datcom_py.engine;"
            "print(datcom_py.__file__); print(parsers.__file__); print(datcom_py.engine.__file__)")
    out = subprocess.run([sys.executable, "-c", code], cwd=tree, env=environment(tree),
                         capture_output=True, text=True, check=True).stdout.split()
    root = tree.resolve()
    stray = [f for f in out if not Path(f).resolve().is_relative_to(root)]
    if stray:
        raise SystemExit(f"compare_revisions: {tree} does not import its own code: {stray}")


def run_one(tree: Path, deck: Path, out_dir: Path) -> tuple[int, bytes | None]:
    """Exit status and report bytes (None when no report was written)."""
    out_dir.mkdir(parents=True, exist_ok=True)
    report = out_dir / "datcom.out"
    proc = subprocess.run([sys.executable, "-m", "datcom_py", str(deck), "-o", str(report)],
                          cwd=tree, env=environment(tree), stdout=subprocess.DEVNULL,
                          stderr=subprocess.DEVNULL, check=False)
    return proc.returncode, (report.read_bytes() if report.exists() else None)


def label(deck: Path, roots: tuple[Path, ...]) -> str:
    for root in roots:
        with contextlib.suppress(ValueError):
            return str(deck.relative_to(root.resolve()))
    return str(deck)


def compare(trees: tuple[Path, Path], deck_list: list[Path], out_root: Path, shared: Path,
            jobs: int) -> list[str]:
    roots = (shared, trees[1])
    def both(item):
        index, deck = item
        return [run_one(tree, deck, out_root / side / f"{index:04d}")
                for side, tree in zip("ab", trees)]

    lines = []
    with ThreadPoolExecutor(max_workers=max(1, jobs)) as pool:
        for deck, (a, b) in zip(deck_list, pool.map(both, enumerate(deck_list))):
            name = label(deck, roots)
            if a[0] != b[0]:
                lines.append(f"STATUS  {name}: exit {a[0]} -> {b[0]}")
            if (a[1] is None) != (b[1] is None):
                lines.append(f"MISSING {name}: report written by "
                             f"{'A' if a[1] is not None else 'B'} only")
            elif a[1] != b[1]:
                lines.append(f"DIFF    {name}")
    return lines


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("rev_a", nargs="?", default="main")
    parser.add_argument("rev_b", nargs="?", default="WORKTREE")
    parser.add_argument("--shared", type=Path, default=Path(os.environ.get(
        "DATCOM_SHARED", REPO.parent / "shared")))
    parser.add_argument("-j", "--jobs", type=int, default=2, help="decks run at once (2)")
    parser.add_argument("--keep", action="store_true", help="keep the reports and print where")
    args = parser.parse_args(argv)
    # a SIGTERM unwinds like Ctrl-C, so the temporary worktrees are removed
    signal.signal(signal.SIGTERM, lambda *_: sys.exit(130))

    start = time.perf_counter()
    scratch = Path(tempfile.mkdtemp(prefix="compare-revisions-"))
    try:
        with checkout(args.rev_a, scratch) as tree_a, checkout(args.rev_b, scratch) as tree_b:
            for tree in (tree_a, tree_b):
                check_imports_from(tree)
            deck_list = decks(args.shared, tree_b / "fixtures")
            lines = compare((tree_a, tree_b), deck_list, scratch / "reports", args.shared,
                            args.jobs)
    finally:
        if args.keep:
            print(f"reports kept in {scratch / 'reports'}")
        else:
            shutil.rmtree(scratch, ignore_errors=True)
    for line in lines:
        print(line)
    differing = len({line.split(None, 1)[1].split(":")[0] for line in lines})
    print(f"{args.rev_a} vs {args.rev_b}: {len(deck_list)} decks, {differing} differing, "
          f"{time.perf_counter() - start:.0f} s")
    return 1 if differing else 0


if __name__ == "__main__":
    sys.exit(main())
