"""DAMP through the whole chain (deck -> engine -> report -> report reader):
our DYNAMIC DERIVATIVES pages against the Fortran's, page by page and cell
by cell under the parity rule of DESIGN.md section 5
(``comparisons.parity.values_match``), and the pages' order.

Source: ``fixtures/dcm/damp/*.dcm`` with the Fortran's reports beside them
(see fixtures/dcm/README.md): the body, wing, horizontal tail, wing-body
and wing-body with BUILD of generated deck gen_wbhv_006 at M 0.21, 0.48
and 0.51, DERIV DEG for the body, DERIV RAD for the rest but the BUILD
deck (DEG); ``body_mach`` an ogive-cylinder at M 0.3, 0.9, 1.2 and 2.0
(subsonic, transonic, supersonic DYNBOD) and ``delta_wing`` a delta wing
of aspect ratio 2 at M 0.2 and 0.5 (SUBPAW's acceleration derivatives of
a triangular planform)."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from comparisons.parity import values_match
from datcom_py.report.notes import note_line
from datcom_py.engine import run_deck
from datcom_py.engine.dynamic import UNUSED, dynamic_page, tail_without_wing
from datcom_py.flight import flight_conditions
from datcom_py.methods.classical.dynamic_body import DynamicDerivatives, first_row_column
from datcom_py.report import format_report
from datcom_py.results import Flag
from parsers.dcm import read_deck
from parsers.out import read_report

FIXTURES = Path(__file__).resolve().parents[2] / "fixtures" / "dcm" / "damp"
DECKS = ("body_alone", "wing_alone", "htail", "wing_body", "wing_body_build", "body_mach",
         "delta_wing")
PAGES = {"body_alone": 3, "wing_alone": 3, "htail": 3, "wing_body": 3, "wing_body_build": 9,
         "body_mach": 4, "delta_wing": 2}
ROWS = {"body_mach": 6, "delta_wing": 7}


def _chain(name: str, tmp_path):
    deck = read_deck(FIXTURES.joinpath(f"{name}.dcm").read_text(), file=f"{name}.dcm")
    ours = tmp_path / f"{name}.out"
    ours.write_text(format_report(deck, run_deck(deck)))
    return read_report(FIXTURES / f"{name}.out"), read_report(ours)


def _dynamic(results):
    return [p for c in results.cases for p in c.pages if p.kind == "dynamic"]


@pytest.mark.parametrize("name", DECKS)
def test_every_dynamic_page_matches_the_fortran(name, tmp_path):
    """Each dynamic page of ours, in the Fortran's order, equals the
    Fortran's on every cell (value within the parity rule, or the same
    NDM / blank); the share is printed per page (pytest -s)."""
    ref, ours = _chain(name, tmp_path)
    ref_pages, our_pages = _dynamic(ref), _dynamic(ours)
    assert len(ref_pages) == PAGES[name] == len(our_pages)
    for r, o in zip(ref_pages, our_pages):
        assert (r.configuration, r.condition["MACH"].value) == \
            (o.configuration, o.condition["MACH"].value)
        rb, ob = r.blocks[0], o.blocks[0]
        assert rb.columns == ob.columns and len(rb.rows) == len(ob.rows) == ROWS.get(name, 8)
        cells = [(a, b) for ra, oa in zip(rb.rows, ob.rows) for a, b in zip(ra, oa)]
        matched = sum(values_match(a, b) for a, b in cells)
        print(f"{name} {r.configuration} M={r.condition['MACH'].value}: {matched}/{len(cells)}")
        assert matched == len(cells), [(a.text, b.text) for a, b in cells if not values_match(a, b)]


@pytest.mark.parametrize("name", DECKS)
def test_page_order_and_warnings_follow_the_fortran(name, tmp_path):
    """Per flight point: DYNBOD's warning (body decks) before the point's
    first page, each dynamic page right after the static page of its
    configuration (BUILD: body, wing, then the wing-body)."""
    def order(results):
        out = []
        for page in (p for c in results.cases for p in c.pages):
            if page.kind in ("static", "dynamic"):
                out.append((page.kind, page.configuration))
        return out

    ref, ours = _chain(name, tmp_path)
    assert order(ours) == order(ref)
    ref_text = FIXTURES.joinpath(f"{name}.out").read_text()
    ours_text = (tmp_path / f"{name}.out").read_text()
    warning = " WARNING*** BODY ALONE DYNAMIC DERIVATIVE METHOD VALID FOR NOSE CYLINDER ONLY"
    assert ours_text.count(warning) == ref_text.count(warning)
    first = [ln for ln in ours_text.splitlines() if "WARNING***" in ln or "CHARACTERISTICS AT" in ln]
    ref_first = [ln for ln in ref_text.splitlines() if "WARNING***" in ln or "CHARACTERISTICS AT" in ln]
    assert first == ref_first


def test_per_radian_leaves_the_unused_marker_as_it_is():
    """HEADR converts to per radian every value but the Fortran's UNUSED
    marker (1.0E-30: a tail CLP that SUBHYW skipped prints 1.000E-30)."""
    deck = read_deck(FIXTURES.joinpath("htail.dcm").read_text(), file="htail.dcm")
    flight = flight_conditions(deck.cases[0])
    n = len(flight.alpha_deg)
    result = DynamicDerivatives(flight.alpha_deg, {
        "CLQ": first_row_column(n, 0.1), "CLP": (np.full(n, UNUSED), np.zeros(n, int))})
    page = dynamic_page(result, flight, "RAD", {"configuration": "HORIZONTAL TAIL"})
    block = page.block("dynamic")
    assert block.rows[0][1].value == pytest.approx(0.1 * 57.29578, rel=1e-12)
    assert [row[5].value for row in block.rows] == [UNUSED] * n
    assert block.rows[0][2].flag is Flag.BLANK  # a column absent from the result


def test_tail_without_wing_has_no_pitching_method():
    """M43O53 (SUBPAH) runs only with a wing: NDM for CLQ, CMQ (first row)
    and CLAD, CMAD (every row), as in fixtures/dcm/damp/htail.out."""
    n = 3
    result = DynamicDerivatives(np.zeros(n), {k: first_row_column(n, 1.0) for k in
                                              ("CLQ", "CMQ", "CLAD", "CMAD", "CYP", "CNP", "CNR")})
    out = tail_without_wing(result, n)
    assert list(out.columns["CLQ"][1]) == [Flag.NDM, Flag.BLANK, Flag.BLANK]
    assert list(out.columns["CLAD"][1]) == [Flag.NDM] * n


def test_dim_m_wing_body_pages_we_compute_match_the_fortran(tmp_path):
    """fixtures/dcm/damp/units_006: generated deck gen_units_006 (DIM M,
    LOOP 2, four Mach numbers, the last transonic) with DAMP. The three
    subsonic points' WING-BODY dynamic pages match the Fortran's on every
    cell and print its flight conditions in metres; the transonic point,
    whose static page we do not compute, has no dynamic page either."""
    ref, ours = _chain("units_006", tmp_path)
    ref_pages = {p.condition["MACH"].value: p for p in _dynamic(ref)}
    our_pages = _dynamic(ours)
    assert len(ref_pages) == 4 and len(our_pages) == 3
    for page in our_pages:
        r = ref_pages[page.condition["MACH"].value]
        for key in ("ALTITUDE", "VELOCITY", "PRESSURE", "REYNOLDS"):
            assert values_match(r.condition[key], page.condition[key]), key
        assert all(values_match(r.reference[k], page.reference[k]) for k in r.reference)
        cells = [(a, b) for ra, oa in zip(r.blocks[0].rows, page.blocks[0].rows)
                 for a, b in zip(ra, oa)]
        assert len(cells) == 70 and all(values_match(a, b) for a, b in cells)


def test_hypersonic_body_keeps_its_static_page_and_marks_the_dynamic_one():
    """DYNBOD's hypersonic method (Figs. 7.2.1.1-9a, 7.2.1.2-12) is not
    implemented: the point keeps its static page and, in place of the
    dynamic page, a marked note (no invented numbers)."""
    text = FIXTURES.joinpath("body_mach.dcm").read_text().replace(
        "NMACH=4.0, MACH(1)=0.3, 0.9, 1.2, 2.0, RNNUB(1)=2.0E6, 5.0E6, 6.0E6, 9.0E6$",
        "NMACH=1.0, MACH(1)=2.0, RNNUB(1)=9.0E6, HYPERS=.TRUE.$")
    assert "HYPERS" in text
    deck = read_deck(text, file="hypersonic.dcm")
    pages = run_deck(deck).cases[0].pages
    assert [p.kind for p in pages if p.kind in ("static", "dynamic", "note")] == ["static", "note"]
    assert "BODY ALONE DYNAMIC DERIVATIVES AT MACH 2.000 NOT PRINTED" in note_line(pages[-1].marks[0])
    report = format_report(deck, run_deck(deck))
    assert "CHARACTERISTICS AT ANGLE OF ATTACK" in report
    assert "DYNAMIC DERIVATIVES (PER" not in report and "0*** DATCOM-PY: BODY ALONE DYNAMIC" in report
