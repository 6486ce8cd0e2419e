"""The deck reader against the Fortran's own reading of every oracle deck.

Source: ``shared/oracle*/<case>/datcom.out``, what USAF Digital DATCOM
(lkampoli/DATCOM build) printed for each ``input.dcm``: its CONERR page
(the "INPUT DATA CARDS" echo, each card annotated with the input-check
classes A-F, illegal control cards, missing namelist names ...), its
per-case "LIST OF ALL INPUT CARDS FOR THIS CASE" pages and its "ERROR(S),
THIS CASE NOT RUN" notes; and ``oracle/INDEX.tsv`` (the run status).
These are exact text comparisons: no tolerance is involved.
"""

from __future__ import annotations

from pathlib import Path

import pytest

from datcom_py.namelists import namelist_table
from parsers.dcm import read_deck
from parsers.dcm.validate import CODES
from tests.parsers.test_dcm_fortran_echo import (case_card_lists, case_dimensions, cases_not_run,
                                        echo_lines, fortran_verdict, our_verdict)
from tests.support import ORACLE, ORACLE_GEN, oracle_cases, require_shared

DECKS = oracle_cases(ORACLE) + oracle_cases(ORACLE_GEN)


def _status() -> dict[str, str]:
    index = ORACLE / "INDEX.tsv"
    if not index.exists():
        return {}
    rows = [ln.split("\t") for ln in index.read_text().splitlines()[1:] if ln.strip()]
    return {row[0]: row[1] for row in rows}


STATUS = _status()


def _params(decks: list[Path]):
    return [pytest.param(d, id=f"{d.parent.name}/{d.name}") for d in decks] or [
        pytest.param(None, id="shared-absent")]


def _deck_dir(path: Path | None) -> Path:
    if path is None:
        require_shared(ORACLE)
    return path


@pytest.mark.parametrize("case_dir", _params(DECKS))
def test_every_oracle_deck_is_read(case_dir):
    case_dir = _deck_dir(case_dir)
    deck = read_deck(case_dir / "input.dcm")
    assert deck.cases, "no case read"
    assert deck.dialect in ("usaf", "datcomplus")
    assert deck.file.endswith("input.dcm")
    for case in deck.cases:  # the model contract (datcom_py.model docstring)
        for name, block in case.namelists.items():
            table = namelist_table(name)
            for var, value in block.items():
                spec = table[var]
                assert not spec.alias_of
                if spec.size > 1:
                    assert isinstance(value, tuple) and 0 < len(value) <= spec.size
                elif spec.type == "logical":
                    assert isinstance(value, bool)
                else:
                    assert isinstance(value, (float, int)) and not isinstance(value, bool)


@pytest.mark.parametrize("case_dir", _params(DECKS))
def test_usaf_flags_the_cards_the_fortran_conerr_flags(case_dir):
    """Same classes at the same cards as the Fortran's INPUT DATA CARDS page."""
    case_dir = _deck_dir(case_dir)
    deck = read_deck(case_dir / "input.dcm", dialect="usaf")
    assert our_verdict(deck) == fortran_verdict(case_dir / "datcom.out")


@pytest.mark.parametrize("case_dir", _params(DECKS))
def test_deck_cards_are_the_fortran_input_echo(case_dir):
    case_dir = _deck_dir(case_dir)
    deck = read_deck(case_dir / "input.dcm", dialect="usaf")
    echoed = [ln[1:81].rstrip() for ln in echo_lines(case_dir / "datcom.out")
              if not (ln.startswith("  $END") and "MISSING NAMELIST" in ln)
              and "SURFACE DESIGNATION" not in ln]
    assert list(deck.cards) == echoed


@pytest.mark.parametrize("case_dir", _params(DECKS))
def test_case_cards_are_the_fortran_case_listing(case_dir):
    """Case.cards = the "LIST OF ALL INPUT CARDS FOR THIS CASE" page, for
    every case the Fortran reached (a crash ends its listing early)."""
    case_dir = _deck_dir(case_dir)
    deck = read_deck(case_dir / "input.dcm", dialect="usaf")
    listed = case_card_lists(case_dir / "datcom.out")
    if STATUS.get(case_dir.name) != "CRASH":
        assert len(deck.cases) == len(listed)
    assert [list(c.cards) for c in deck.cases[:len(listed)]] == listed


@pytest.mark.parametrize("case_dir", _params(
    [d for d in DECKS if STATUS.get(d.name) != "CRASH"]))  # a crash gives no per-case verdict
def test_cases_the_fortran_skips_are_not_runnable(case_dir):
    case_dir = _deck_dir(case_dir)
    deck = read_deck(case_dir / "input.dcm", dialect="usaf")
    skipped = cases_not_run(case_dir / "datcom.out")[:len(deck.cases)]
    assert [not c.runnable for c in deck.cases] == skipped


CLEAN = ("CLEAN", "CLEAN_BLANKCARD_WARN", "RAN_WITH_NAN")  # input accepted by the Fortran

@pytest.mark.parametrize("case_dir", _params(
    [d for d in oracle_cases(ORACLE) if STATUS.get(d.name) in CLEAN] + oracle_cases(ORACLE_GEN)))
def test_clean_decks_give_no_errors(case_dir):
    case_dir = _deck_dir(case_dir)
    assert read_deck(case_dir / "input.dcm").errors == ()  # auto dialect
    deck = read_deck(case_dir / "input.dcm", dialect="usaf")
    assert deck.errors == ()
    assert all(c.runnable for c in deck.cases)
    # a NACA card before a blank card: the Fortran ignores it without a mark
    # the case checks' warnings are ours (where the Fortran computes anyway:
    # lkampoli__ex1 NALPHA=11 with ten angles, do328jet SPANFO beyond SSPN)
    codes = {w.code for w in deck.warnings} - {"section-ignored"} - CODES
    if STATUS.get(case_dir.name) == "CLEAN_BLANKCARD_WARN":  # the Fortran warns, runs
        assert codes == {"blank-card"}
    else:
        assert codes == set()


def _comment_decks() -> list[Path]:
    return [d for d in oracle_cases(ORACLE)
            if any(ln.startswith("*") for ln in
                   (d / "input.dcm").read_text(encoding="latin-1").splitlines())]


@pytest.mark.parametrize("case_dir", _params(_comment_decks()))
def test_datcomplus_reads_comment_card_decks_without_errors(case_dir):
    case_dir = _deck_dir(case_dir)
    for dialect in ("datcomplus", "auto"):
        deck = read_deck(case_dir / "input.dcm", dialect=dialect)
        assert deck.dialect == "datcomplus"
        assert deck.errors == (), [e.render() for e in deck.errors]
        assert all(c.runnable for c in deck.cases)


@pytest.mark.parametrize("case_dir", _params(
    [d for d in _comment_decks() if (d.parent / f"{d.name}__nocomments").exists()]))
def test_datcomplus_reads_the_same_data_as_the_uncommented_deck(case_dir):
    """The corpus holds each DATCOM+ deck also with its comment cards removed
    (``<case>__nocomments``): both must give the same namelists."""
    case_dir = _deck_dir(case_dir)
    twin = case_dir.parent / f"{case_dir.name}__nocomments"
    ours = read_deck(case_dir / "input.dcm", dialect="datcomplus")
    plain = read_deck(twin / "input.dcm", dialect="datcomplus")
    assert [c.namelists for c in ours.cases] == [c.namelists for c in plain.cases]
    assert [
        [(s.component, s.series, s.designation) for s in c.sections] for c in ours.cases] == [
        [(s.component, s.series, s.designation) for s in c.sections] for c in plain.cases]


@pytest.mark.parametrize("case_dir", _params(DECKS))
def test_dim_and_scale_are_what_the_fortran_prints(case_dir):
    """Each case the Fortran ran prints "INPUT DIMENSIONS ARE IN xx, SCALE
    FACTOR IS s" (s to 4 decimals: tolerance half a unit, 5e-5)."""
    case_dir = _deck_dir(case_dir)
    deck = read_deck(case_dir / "input.dcm")
    printed = case_dimensions(case_dir / "datcom.out")
    for case, dims in zip(deck.cases, printed):
        if dims is None:
            continue
        assert case.dim == dims[0]
        assert case.get("SYNTHS", "SCALE", 1.0) == pytest.approx(dims[1], abs=5e-5)


def _namer_stops() -> list[Path]:
    return [d for d in DECKS if "NAMELIST INPUT ERROR" in
            (d / "datcom.out").read_text(encoding="latin-1")]


@pytest.mark.parametrize("case_dir", _params(_namer_stops()))
def test_the_card_that_stopped_the_fortran_namelist_reader_is_an_error(case_dir):
    """"*** NAMELIST INPUT ERROR. ..." is followed by the card; the Fortran's
    NAMER then stops the run: our reader reports an error on that card and
    the case is not runnable."""
    case_dir = _deck_dir(case_dir)
    lines = (case_dir / "datcom.out").read_text(encoding="latin-1").splitlines()
    at = next(i for i, ln in enumerate(lines) if "NAMELIST INPUT ERROR" in ln)
    card = lines[at + 1][1:].rstrip()
    deck = read_deck(case_dir / "input.dcm", dialect="usaf")
    lines_with_card = [i + 1 for i, c in enumerate(deck.cards) if c == card]
    hit = [e for e in deck.errors if e.line in lines_with_card]
    assert hit and hit[0].code in "ABCDEF"
    case = next(c for c in deck.cases if card in c.cards)
    assert not case.runnable



# Decks whose shipped DATCOM+ report (``shipped.out``) was made from this very
# deck; pydatcom__Citation's was made from an earlier version of it (repeated
# data where the deck now has SAVE), so it cannot serve.
SHIPPED_DATCOMPLUS = ["pydatcom__ASW-20", "pydatcom__B-737", "pydatcom__Citation_simple",
                      "pydatcom__Navion", "pydatcom__SenecaII", "pydatcom__canard"]


@pytest.mark.parametrize("name", SHIPPED_DATCOMPLUS)
def test_datcomplus_cards_are_the_datcom_plus_echo(name):
    """DATCOM+ (``shipped.out``) echoes the deck without its comment and
    blank cards; it rewrites CASEID texts ("TOTAL: ...") and may omit a
    final NEXT CASE, so those two are left out of the comparison."""
    case_dir = require_shared(ORACLE) / name

    def cards(seq):
        kept = [c for c in seq if not c.startswith("CASEID")]
        return kept[:-1] if kept and kept[-1] == "NEXT CASE" else kept

    deck = read_deck(case_dir / "input.dcm", dialect="datcomplus")
    shipped = [ln[1:81].rstrip() for ln in echo_lines(case_dir / "shipped.out")]
    assert cards(deck.cards) == cards(shipped)
