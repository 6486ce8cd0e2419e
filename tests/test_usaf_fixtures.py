"""The eleven USAF example problems in ``fixtures/usaf`` (public domain,
copied from ``../shared/oracle/lkampoli__exN``; fixtures/usaf/README.md):
the copies equal the reference corpus, and parity on them runs on a fresh
clone, against the floors of ``tests/parity_floors.json`` for
``oracle/lkampoli__exN`` (the same decks and the same Fortran reports, so
the same floors).
"""

from __future__ import annotations

import dataclasses

import pytest

from tests.support import ORACLE, USAF, require_shared
from tests.test_parity_suite import FLOORS, _check_floors, run_folder

pytestmark = pytest.mark.parity

EXAMPLES = range(1, 12)
FILES = ("input.dcm", "datcom.out", "shipped.out", "shipped_win.out", "source.json")


def test_every_example_problem_is_there_with_its_reports() -> None:
    assert sorted(p.name for p in USAF.iterdir() if p.is_dir()) == sorted(
        f"ex{n}" for n in EXAMPLES)
    for n in EXAMPLES:
        assert sorted(p.name for p in (USAF / f"ex{n}").iterdir()) == sorted(FILES)
    assert "public domain" in (USAF / "README.md").read_text()


@pytest.mark.shared
@pytest.mark.parametrize("number", EXAMPLES)
def test_fixture_copy_equals_the_reference_corpus(number: int) -> None:
    source = require_shared(ORACLE / f"lkampoli__ex{number}")
    for name in FILES:
        assert (USAF / f"ex{number}" / name).read_bytes() == (source / name).read_bytes(), name


@pytest.mark.parametrize("number", EXAMPLES)
def test_parity_on_the_fixture_copy_meets_the_oracle_floors(number: int) -> None:
    name = f"oracle/lkampoli__ex{number}"
    outcome = run_folder(USAF / f"ex{number}")
    _check_floors(dataclasses.replace(outcome, name=name, floor=float(FLOORS.get(name, 0.0))))
    if outcome.covered:
        assert outcome.total > 0 and outcome.cases_run > 0
