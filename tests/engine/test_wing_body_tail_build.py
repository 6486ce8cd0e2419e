"""The per-configuration functions of ``engine.wing_body_tail`` that BUILD's
component pages use, against the Fortran's printed BUILD pages.

Source: ``shared/oracle-gen/gen_wbhv_003..006`` (BUILD decks: the Fortran
prints WING-BODY-HORIZONTAL TAIL, WING-BODY-VERTICAL TAIL and BODY-VERTICAL
TAIL pages before the complete configuration). Every printed value of each
subsonic page under the parity rule (DESIGN.md section 5); an XCP that
prints ``******`` (CN = 0) is left to the report writer's field overflow.
"""

from __future__ import annotations

import pytest

from comparisons.parity import values_match
from datcom_py import engine
from datcom_py.engine import wing_body_tail as wbt
from datcom_py.flight import flight_conditions
from parsers.dcm import read_deck
from parsers.out import read_report
from tests.support import ORACLE_GEN, require_shared


def _reference_block(ref, config: str, mach: float):
    for case in ref.cases:
        for page in case.pages:
            if page.kind == "static" and page.configuration == config + " CONFIGURATION" \
                    and abs(page.condition["MACH"].value - mach) < 1e-3:
                return page.blocks[0]
    return None


def page_parity(folder, config: str) -> tuple[int, int]:
    case = read_deck(folder / "input.dcm").cases[0]
    ref = read_report(folder / "datcom.out")
    flight = flight_conditions(case)
    body_only = config == "BODY-VERTICAL TAIL"
    body_tail = config == "BODY-HORIZONTAL TAIL"
    _, tails = wbt.setup(case, flight, "WING-BODY-VERTICAL TAIL" if body_only else
                         "WING-BODY-HORIZONTAL TAIL" if body_tail else config)
    tail_setup = wbt.body_horizontal_tail_setup(case, flight)[2] if body_tail else None
    matched = total = 0
    for point in flight.points:
        if flight.regime(point.mach) != "subsonic":
            continue
        if body_only:
            columns = wbt.body_vertical_tail_columns(case, flight, point, tails)
        elif body_tail:
            columns = wbt.body_horizontal_tail_columns(case, flight, point, tail_setup, tails)[0]
        else:
            columns = wbt.configuration_columns(case, flight, point, tails)[0]
        ours = engine.static_block(columns, flight.alpha_deg, flight.alpha_given, case.deriv)
        theirs = _reference_block(ref, config, point.mach)
        for name in ours.columns[1:]:
            for a, b in zip(theirs.column(name), ours.column(name)):
                if name == "XCP" and b.is_value and abs(b.value) >= 1e19:
                    continue  # printed as ****** by the writer
                total += 1
                matched += values_match(a, b)
    return matched, total


# (matched, compared) measured; the misses are CMA of the WING-BODY-HORIZONTAL
# TAIL page: gen_wbhv_003 at M 0.5 where CMA nears zero (-8.2e-4, ours 0.6 %
# off) and gen_wbhv_004 at M 0.16 past the stall (1.6 % off)
# BODY-HORIZONTAL TAIL (the wing-body methods with the tail as the surface):
# the misses are XCP where CN nears zero and CM, CMA, CYB, CLB 1-2 % off (the tail's
# pass of WBAERO and SUBLAT is not traced value by value yet)
MEASURED = {
    "gen_wbhv_003": {"WING-BODY-HORIZONTAL TAIL": (416, 418), "WING-BODY-VERTICAL TAIL": (418, 418),
                     "BODY-VERTICAL TAIL": (416, 416), "BODY-HORIZONTAL TAIL": (406, 418)},
    "gen_wbhv_004": {"WING-BODY-HORIZONTAL TAIL": (142, 143), "WING-BODY-VERTICAL TAIL": (143, 143),
                     "BODY-VERTICAL TAIL": (142, 142), "BODY-HORIZONTAL TAIL": (113, 143)},
    "gen_wbhv_005": {"WING-BODY-HORIZONTAL TAIL": (99, 99), "WING-BODY-VERTICAL TAIL": (99, 99),
                     "BODY-VERTICAL TAIL": (98, 98), "BODY-HORIZONTAL TAIL": (82, 99)},
    "gen_wbhv_006": {"WING-BODY-HORIZONTAL TAIL": (264, 264), "WING-BODY-VERTICAL TAIL": (264, 264),
                     "BODY-VERTICAL TAIL": (261, 261), "BODY-HORIZONTAL TAIL": (219, 264)},
}


@pytest.mark.parametrize("name, config", [(n, c) for n, pages in MEASURED.items() for c in pages])
def test_build_component_page_against_the_fortran(name, config):
    matched, total = MEASURED[name][config]
    got, compared = page_parity(require_shared(ORACLE_GEN / name), config)
    assert compared == total and got >= matched, (got, compared)
