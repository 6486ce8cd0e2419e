"""Shared fixtures. Tests that need ../shared skip with a clear reason when
it is absent; nothing is ever written beside a shared file (use tmp_path).

Every test runs the engine in strict mode (``strict_engine``, autouse): an
exception inside a case that is not a declared ``NoMethod`` or another
``DatcomError`` is a bug, and it fails the test instead of becoming the
case's internal error. A test of that recording itself turns it off with
``monkeypatch.setattr(datcom_py.engine, "STRICT", False)``."""

from __future__ import annotations

from pathlib import Path

import pytest

from tests.support import ORACLE, ORACLE_DUMP, ORACLE_GEN, SHARED, require_shared


@pytest.fixture(autouse=True)
def strict_engine(monkeypatch):
    import datcom_py.engine

    monkeypatch.setattr(datcom_py.engine, "STRICT", True)


@pytest.fixture
def shared() -> Path:
    return require_shared(SHARED)


@pytest.fixture
def oracle() -> Path:
    return require_shared(ORACLE)


@pytest.fixture
def oracle_gen() -> Path:
    return require_shared(ORACLE_GEN)


def pytest_collection_modifyitems(config, items) -> None:
    """A test parametrized over the decks of an absent corpus skips saying
    so, in one line, instead of pytest's bare "got empty parameter set"."""
    missing = [p for p in (ORACLE, ORACLE_GEN, ORACLE_DUMP) if not p.exists()]
    if not missing:
        return  # the corpus is there: an empty parameter set is the test's own
    where = SHARED if not SHARED.exists() else ", ".join(str(p) for p in missing)
    reason = f"reference corpus not found at {where} (set DATCOM_SHARED): no deck to run on"
    for item in items:
        for mark in item.iter_markers("skip"):
            if str(mark.kwargs.get("reason", "")).startswith("got empty parameter set"):
                item.add_marker(pytest.mark.skip(reason=reason), append=False)
                break
