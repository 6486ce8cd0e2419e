"""The symmetric-flap pages the engine makes for wing-body cases with
$SYMFLP, through the whole chain (deck -> engine -> report -> report
reader), against the Fortran's pages.

Source: ``../shared/oracle-gen/gen_flap_*`` and ``../shared/oracle/
th12345__DD2JSB_FlapExamples`` (deck ``input.dcm``, the Fortran's
``datcom.out``). Parity rule of DESIGN.md §5 (``comparisons.parity.
values_match``): one unit in the last printed decimal of the fixed-format
columns, one unit in the 4th significant digit for E-format ones.

The D(CDI) table prints E9.2 (three significant digits) while the rule's
unit is the 4th digit: a value on a rounding edge of the printed third
digit is allowed one unit of that digit; values below 1e-4 are a small
difference of two drags the Fortran forms in single precision
(``tests/methods/test_flap_oracle.cdi_parity``) and are allowed 5 %.
"""

from __future__ import annotations

import pytest

from comparisons.parity import values_match
from datcom_py.report.notes import note_line
from datcom_py.engine import run_deck
from datcom_py.report import format_report
from parsers.dcm import read_deck
from parsers.out import read_report
from tests.support import ORACLE, ORACLE_GEN, require_shared

GENERATED = ["gen_flap_003", "gen_flap_004", "gen_flap_006", "gen_flap_007"]


def _pages(results, kind="highlift"):
    return {(c.index, p.condition["MACH"].value): p for c in results.cases for p in c.pages
            if p.kind == kind}


def _chain(folder):
    deck = read_deck(folder / "input.dcm")
    ours = read_report(format_report(deck, run_deck(deck)))
    return read_report(folder / "datcom.out"), ours


def _cdi_close(ref, ours) -> bool:
    if values_match(ref, ours):
        return True
    if not (ref.is_value and ours is not None and ours.is_value):
        return False
    mantissa_unit = 10.0 ** (len(f"{abs(ref.value):.2E}".split("E")[0]) - 4) if ref.value else 0.0
    exponent = int(f"{ref.value:.2E}".split("E")[1])
    allowed = 0.05 * abs(ref.value) if abs(ref.value) < 1e-4 else mantissa_unit * 10.0 ** exponent * 1.0001
    return abs(ours.value - ref.value) <= allowed


def compare_pages(ref_page, our_page, columns=None):
    """(increment cells matched, total, D(CDI) cells close, total)."""
    ref_inc, our_inc = ref_page.blocks[0], our_page.blocks[0]
    assert ref_inc.columns == our_inc.columns
    assert len(ref_inc.rows) == len(our_inc.rows)
    matched = total = 0
    for ref_row, our_row in zip(ref_inc.rows, our_inc.rows):
        for name, ref_cell, our_cell in zip(ref_inc.columns, ref_row, our_row):
            if columns is None or name in columns:
                total += 1
                matched += values_match(ref_cell, our_cell)
    close = cells = 0
    if len(ref_page.blocks) > 1:
        ref_cdi, our_cdi = ref_page.blocks[1], our_page.blocks[1]
        assert ref_cdi.columns == our_cdi.columns and len(ref_cdi.rows) == len(our_cdi.rows)
        for ref_row, our_row in zip(ref_cdi.rows, our_cdi.rows):
            for ref_cell, our_cell in zip(ref_row, our_row):
                cells += 1
                close += _cdi_close(ref_cell, our_cell)
    return matched, total, close, cells


@pytest.mark.parametrize("name", GENERATED)
def test_generated_flap_deck_pages_match_the_fortran(name):
    """Every flap page of the deck (one per Mach number), every increment,
    derivative and D(CDI) value."""
    require_shared()
    ref, ours = _chain(ORACLE_GEN / name)
    ref_pages, our_pages = _pages(ref), _pages(ours)
    assert ref_pages and set(ref_pages) == set(our_pages)
    for key, ref_page in ref_pages.items():
        our_page = our_pages[key]
        assert our_page.configuration == ref_page.configuration
        assert our_page.caseid == ref_page.caseid
        matched, total, close, cells = compare_pages(ref_page, our_page)
        assert total > 0 and matched == total, f"{name} {key}: {matched}/{total}"
        assert cells > 0 and close == cells, f"{name} {key} D(CDI): {close}/{cells}"


@pytest.mark.parametrize("name", GENERATED)
def test_flap_page_follows_each_wing_body_page_as_in_the_fortran(name):
    require_shared()
    ref, ours = _chain(ORACLE_GEN / name)

    def order(results):
        return [(c.index, p.kind, p.configuration) for c in results.cases for p in c.pages
                if p.kind in ("static", "highlift")]
    assert order(ours) == order(ref)


def test_flap_examples_first_flap_call_matches_and_later_types_match_outside_the_threaded_columns():
    """th12345__DD2JSB_FlapExamples: one wing with a plain (case 1),
    single-slotted (case 2, no CPRMEI/CPRMEO) and split flap (case 4).
    The plain flap is the run's first flap call: every value matches.
    D(CM) and D(CDI) of later cases depend on FLAPCM's station table left by
    the previous cases of the run (flap_moment ERRATA), which the engine
    keeps within a case only, so they are left out there."""
    require_shared()
    ref, ours = _chain(ORACLE / "th12345__DD2JSB_FlapExamples")
    ref_pages, our_pages = _pages(ref), _pages(ours)
    unthreaded = ("DELTA", "D(CL)", "D(CL MAX)", "D(CD MIN)", "(CLA)D", "(CH)A", "(CH)D")
    for case, columns in ((1, None), (2, unthreaded), (4, unthreaded)):
        for mach in (0.1, 0.2):
            ref_page, our_page = ref_pages[(case, mach)], our_pages[(case, mach)]
            matched, total, close, cells = compare_pages(ref_page, our_page, columns)
            assert total > 0 and matched == total, f"case {case} M {mach}: {matched}/{total}"
            if columns is None:
                assert cells > 0 and close == cells, f"case {case} M {mach} D(CDI): {close}/{cells}"


def test_types_without_a_method_get_a_marked_note_not_numbers():
    """FTYPE 4 (double-slotted), 6 and 7 (leading-edge devices): no page,
    a DATCOM-PY note at each Mach number instead."""
    require_shared()
    deck = read_deck(ORACLE / "th12345__DD2JSB_FlapExamples" / "input.dcm")
    results = run_deck(deck)
    for case in results.cases:
        flap_type = int(deck.cases[case.index - 1].get("SYMFLP", "FTYPE"))
        highlift = [p for p in case.pages if p.kind == "highlift"]
        notes = [note_line(m) for p in case.pages if p.kind == "note" for m in p.marks
                 if "SYMMETRIC FLAP" in note_line(m)]
        if flap_type in (1, 2, 3, 5):
            assert len(highlift) == 2 and not notes
        else:
            assert not highlift and len(notes) == 2 and all(f"FTYPE={flap_type}" in n for n in notes)
