"""Paths to the shared reference material and helpers for tests.

Import as ``from tests.support import ORACLE, oracle_cases, require_shared``;
``usaf_example(n)`` finds USAF example problem n with or without ``../shared``.
"""

from __future__ import annotations

import os
from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parents[1]
SHARED = Path(os.environ.get("DATCOM_SHARED", REPO.parent / "shared"))
ORACLE = SHARED / "oracle"
ORACLE_GEN = SHARED / "oracle-gen"
ORACLE_DUMP = SHARED / "oracle-dump"
FIXTURES = REPO / "fixtures"
USAF = FIXTURES / "usaf"  # the eleven USAF example problems, copied from ORACLE (public domain)


def require_shared(path: Path = SHARED) -> Path:
    """Skip the calling test, with the reason, when ``path`` is absent."""
    if not path.exists():
        pytest.skip(f"reference material not found at {path} (set DATCOM_SHARED)")
    return path


def oracle_cases(root: Path = ORACLE) -> list[Path]:
    """Every case folder of an oracle corpus (empty when it is absent)."""
    if not root.exists():
        return []
    return sorted(p for p in root.iterdir() if (p / "input.dcm").exists())


def usaf_example(number: int) -> Path:
    """USAF example problem ``number`` (1..11): its ``oracle/lkampoli__exN``
    folder of the reference corpus when present, else the copy in
    ``fixtures/usaf/exN`` (same deck and reports), so the tests on the
    example problems run on a fresh clone too."""
    if not 1 <= number <= 11:
        raise ValueError(f"USAF example problems are numbered 1..11, not {number}")
    folder = ORACLE / f"lkampoli__ex{number}"
    return folder if folder.exists() else USAF / f"ex{number}"
