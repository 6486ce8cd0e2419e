"""The auxiliary page the Fortran prints at a transonic wing-body point
(BASIC BODY PROPERTIES, XCG relative to the MAC, BASIC PLANFORM PROPERTIES)
against its reports for the generated wing-body decks.

Source: ``shared/oracle-gen/gen_wingbody_NNN/datcom.out`` and
``gen_units_001`` (DIM M; gen_wingbody_004 has no subsonic point, so is
not run): the first "CONFIGURATION AUXILIARY AND PARTIAL
OUTPUT" page after each transonic WING-BODY page. The body row (E11.4,
F6.2, F5.2, F9.4 fields), the XCG line (F7.2) and the theoretical planform
row (E11.4/F6.3/F7.3/E10.3) must equal the Fortran's text: these are the
digits it prints, so the parity rule allows no other token. The exposed
row's zero-lift drag and friction coefficient (E10.3) come from the
transonic wing methods (``wing_transonic``: TRSONI's CD0 of the exposed
wing and Cf at M = 0.6): within the DESIGN.md section 5 rule of the
Fortran's E10.3 values (gen_wingbody_002: ours 0.781E-02 against 0.782E-02,
the wave-drag table's digits); the pages we do not make are named in the
marked note.
"""

from __future__ import annotations

import pytest

from datcom_py.report.notes import note_line
from datcom_py.engine import run_deck
from datcom_py.engine.wing_body import TRANSONIC_AUX_NOTE
from datcom_py.report import format_report
from parsers.dcm import read_deck
from tests.support import ORACLE_GEN, require_shared

AUX = "CONFIGURATION AUXILIARY AND PARTIAL OUTPUT"
DRAG_COLUMN = 104  # where the exposed row's ZERO LIFT DRAG field begins
DECKS = ("gen_wingbody_001", "gen_wingbody_002", "gen_wingbody_006",
         "gen_wingbody_007", "gen_units_001")


def _pages(text: str) -> list[list[str]]:
    """The body-and-planform auxiliary pages, in order."""
    pages, lines = [], text.split("\n")
    for i, line in enumerate(lines):
        if AUX in line and any("BASIC BODY PROPERTIES" in ln for ln in lines[i:i + 14]):
            end = next(j for j in range(i + 1, len(lines)) if lines[j].startswith("1"))
            pages.append(lines[i:end])
    return pages


def _find(page: list[str], text: str) -> int:
    return next(i for i, line in enumerate(page) if text in line)


@pytest.mark.parametrize("name", DECKS)
def test_transonic_wing_body_auxiliary_page_matches_the_fortran(name):
    folder = require_shared(ORACLE_GEN / name)
    deck = read_deck(folder / "input.dcm")
    ours = _pages(format_report(deck, run_deck(deck)))
    theirs = _pages((folder / "datcom.out").read_text())
    assert len(ours) == len(theirs) > 0
    for mine, ref in zip(ours, theirs):
        flight = _find(ref, "LONG.") + 2
        assert mine[flight].rstrip() == ref[flight].rstrip()  # the transonic flight point
        body = _find(ref, "WETTED AREA") + 1
        assert mine[_find(mine, "WETTED AREA") + 1].rstrip() == ref[body].rstrip()
        for label in ("XCG RELATIVE TO THEORETICAL", "TOTAL THEORITICAL"):
            i, j = _find(mine, label), _find(ref, label)
            assert mine[i].rstrip() == ref[j].rstrip()
            assert mine[i + 1].rstrip() == ref[j + 1].rstrip()
        exposed_ours = mine[_find(mine, "TOTAL EXPOSED") + 1]
        exposed_ref = ref[_find(ref, "TOTAL EXPOSED") + 1]
        assert exposed_ours[:DRAG_COLUMN] == exposed_ref[:DRAG_COLUMN]
        for mine_value, ref_value in zip(exposed_ours[DRAG_COLUMN:].split(), exposed_ref[DRAG_COLUMN:].split(),
                                         strict=True):
            unit = 10.0 ** (int(ref_value.split("E")[1]) - 3)  # one unit of the last printed digit (E10.3)
            assert abs(float(mine_value) - float(ref_value)) <= max(0.005 * abs(float(ref_value)), unit)
        assert note_line(TRANSONIC_AUX_NOTE) in mine
