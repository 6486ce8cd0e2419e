"""A fast seeded slice of the deck fuzzing (``benchmarks/fuzz_decks.py``,
issue 11 item 8): 150 mutations of quick oracle decks through ``check`` and
``run``, in this process, with the harness's own classification.

What must hold for every mutation, whatever a user did to the deck:

* no Python exception text: no exception escapes ``main`` and no case ends
  in an internal exception (``case 1: KeyError: ...`` today, ``internal
  error`` with exit 4 under the lead's contract);
* no NaN or inf printed as a number in a report with exit status 0;
* ``check`` reports an error for every deck that ``run`` refuses for its
  input.

A failure names the mutation; ``python benchmarks/fuzz_decks.py --seed 2026
--replay ID`` reproduces it (``--write deck.dcm`` saves the mutated deck).
"""

from __future__ import annotations

import pytest

from benchmarks.fuzz_decks import corpus, evaluate, make_mutation, run_class
from benchmarks.fuzz_mutations import OPERATORS, mutate
from tests.support import SHARED, require_shared

SEED, COUNT = 2026, 150
# decks whose unmutated check + run takes well under 0.3 s, chosen to cover
# body alone, wing alone (straight, cranked, each section family), wing-body
# at subsonic, transonic and supersonic speed, DIM M, and full aircraft
SLICE_DECKS = (
    "danalex__for005", "do328__for005", "gen_body_001", "gen_body_003", "gen_body_005",
    "gen_cranked_001", "gen_cranked_005", "gen_highspeed_004", "gen_section_42410",
    "gen_section_663210", "gen_section_665A008", "gen_units_004", "gen_wing_001",
    "gen_wing_003", "gen_wing_006", "gen_wingbody_004", "gen_wingbody_005", "lkampoli__ex1",
    "lkampoli__ex4", "lkampoli__exwin_EX1", "pydatcom__B-737", "th12345__DR2_for005",
    "yangdemin__myself_Citation_myself", "yangdemin__myself_Thin_supersonic",
)


@pytest.fixture(scope="module")
def outcomes():
    require_shared(SHARED / "oracle")
    decks = corpus(SHARED, names=set(SLICE_DECKS))
    assert len(decks) >= len(SLICE_DECKS) - 2, "the slice's decks are missing from the corpus"
    return [evaluate(make_mutation(i, SEED, decks), timeout=20.0) for i in range(COUNT)]


def _listing(records) -> str:
    return "\n".join(f"  --replay {r['id']}: {r['deck']} {r['operator']} ({r['detail']}): "
                     f"{r.get('internal') or r.get('nan_lines') or r.get('run_class')}"
                     for r in records)


@pytest.mark.shared
def test_slice_covers_the_outcomes(outcomes):
    """The slice exercises runs that compute and runs that refuse input; a
    slice that only ever computes would test nothing."""
    classes = {r["run_class"] for r in outcomes}
    assert len(outcomes) == COUNT
    assert {"computed", "input"} <= classes, classes


@pytest.mark.shared
def test_no_python_exception_text(outcomes):
    bad = [r for r in outcomes if {"internal", "traceback"} & set(r["labels"])]
    assert not bad, f"{len(bad)} of {COUNT} mutations end in an internal exception:\n{_listing(bad)}"


@pytest.mark.shared
def test_no_nan_printed_with_exit_0(outcomes):
    bad = [r for r in outcomes if "nan-exit-0" in r["labels"]]
    assert not bad, f"{len(bad)} of {COUNT} reports print NaN/inf with exit 0:\n{_listing(bad)}"


@pytest.mark.shared
def test_check_reports_every_input_run_refuses(outcomes):
    bad = [r for r in outcomes if "check-passed-run-refused" in r["labels"]]
    assert not bad, (f"{len(bad)} of {COUNT} mutations pass check but run refuses them:\n"
                     f"{_listing(bad)}")


@pytest.mark.parametrize("status,stderr,kind,expected", [
    # today's runner: an internal exception is only a case note, exit 1
    (1, "deck.dcm: case 1 (WING): KeyError: 'YUPPER'", "old", "internal"),
    (1, "deck.dcm: case 1 (W): ValueError: operands could not be broadcast together", "old", "internal"),
    (1, "deck.dcm: case 1 (W): configuration VENTRAL FIN is not implemented yet", "old", "marked"),
    (0, "deck.dcm:3:12: error [A]: unknown variable name FOO (namelist $BODY)", "old", "input"),
    (1, "deck.dcm: case 2 (B): case aborted by the DATCOM input check: NO FLTCON", "old", "input"),
    (2, "datcom-py: cannot write out/datcom.out: Permission denied", "old", "unreadable"),
    # the lead's contract: the status decides; a project error's name is not a bug
    (4, "deck.dcm: case 1 (WING): internal error", "new", "internal"),
    (1, "deck.dcm: case 1 (W): NoMethod: no method here", "new", "marked"),
    (2, "deck.dcm:3:12: error: SSPNE exceeds SSPN", "new", "input"),
    (3, "deck.dcm: not a deck", "new", "unreadable"),
    (0, "", "new", "computed"),
])
def test_run_class_reads_both_exit_status_contracts(status, stderr, kind, expected):
    assert run_class(status, stderr, kind) == expected


def test_every_mutation_operator_applies_and_is_seeded():
    """Each operator changes a real deck, and the same seed gives the same
    mutated text (``--replay`` depends on it)."""
    import random

    deck = """ $FLTCON NMACH=1.0, MACH(1)=0.6, NALPHA=3.0, ALSCHD(1)=0.0,2.0,4.0,
   RNNUB(1)=3.0E6$
 $OPTINS SREF=2.25, CBARR=0.766, BLREF=3.0$
 $WGPLNF CHRDTP=0.5, SSPNE=1.4, SSPN=1.5, CHRDR=1.0, SAVSI=30.0, TYPE=1.0$
CASEID WING
NEXT CASE"""
    for name in OPERATORS:
        first = mutate(deck, random.Random(f"7:{name}"), name)
        again = mutate(deck, random.Random(f"7:{name}"), name)
        assert first == again, name
        assert first[0] != deck, name
