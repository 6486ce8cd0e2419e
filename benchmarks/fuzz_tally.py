"""Tallies of fuzzing outcomes (``benchmarks/fuzz_decks.py``): counts by
run class, check status, their cross table, failure label, internal
exception group (class and first raise site, once per mutation) and
operator, and the JSON of failures."""

from __future__ import annotations

from collections import Counter
import sys

def internal_groups(records) -> Counter:
    groups = Counter()
    for record in records:  # a mutation counts once per group
        groups.update({group_key(item) for item in record.get("internal") or ()})
    return groups


def group_key(item: dict) -> str:
    site = item.get("site")
    return f"{item['type']} at {site if site and site != '?' else item.get('message', '')[:60]}"


def tallies(records) -> dict:
    out = {"mutations": len(records),
           "run": Counter(r.get("run_class", "?") for r in records),
           "check": Counter(str(r.get("check_status")) for r in records),
           "check x run": Counter(f"check {r.get('check_status')} / run {r.get('run_class')}"
                                  for r in records),
           "failures": Counter(label for r in records for label in r.get("labels", ())),
           "also": Counter(), "internal": internal_groups(records),
           "operator failures": Counter(r.get("operator") for r in records if r.get("labels"))}
    for r in records:
        out["also"]["nan printed (any status)"] += bool(r.get("nan_printed"))
        out["also"]["huge number printed, exit 0"] += bool(r.get("huge_exit_0"))
        out["also"]["python warning"] += bool(r.get("warnings"))
    return {k: (dict(v.most_common()) if isinstance(v, Counter) else v) for k, v in out.items()}


def print_tallies(t: dict, file=sys.stdout) -> None:
    print(f"{t['mutations']} mutations", file=file)
    for title in ("run", "check", "check x run", "failures", "also", "internal", "operator failures"):
        rows = t[title]
        print(f"\n{title}:", file=file)
        if not rows:
            print("  (none)", file=file)
        for key, count in rows.items():
            print(f"  {count:7d}  {key}", file=file)


def failures_json(records, seed, n, kind, elapsed) -> dict:
    return {"seed": seed, "n": n, "contract": kind, "seconds": round(elapsed, 1),
            "replay": "python benchmarks/fuzz_decks.py --seed SEED --replay ID",
            "tallies": tallies(records), "failures": [r for r in records if r.get("labels")]}
