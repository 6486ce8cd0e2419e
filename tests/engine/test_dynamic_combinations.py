"""The tail-combination entry of engine.dynamic (for the integrator's
vertical-tail and wing-body-tail page builders) against the Fortran's
pages of the BUILD decks gen_wbhv_003..006: its components' printed
dynamic pages in, the combination page out, every cell under the parity
rule of DESIGN.md section 5; the vertical tail from its printed static CYB
and the deck's levers. The BODY-HORIZONTAL TAIL pitching uses K_H(B),
K_B(H) of Fig. 4.3.1.2-10 at the tail's d/b. Measured: 2266 of 2268
cells of the subsonic BH, BV and WBV pages, the two others sums of rounded parts."""

from __future__ import annotations

from types import SimpleNamespace

import numpy as np
import pytest

from datcom_py.report.notes import note_line
from datcom_py.engine.dynamic import (combination_derivatives, tail_combination_dynamic,
                                      vertical_tail_derivatives)
from datcom_py.flight import flight_conditions
from datcom_py.geometry.planform import Planform
from datcom_py.methods.classical.wing_body_lift import interference_factors
from parsers.dcm import read_deck
from tests.methods.test_dynamic_combinations import NAMES, as_result
from tests.methods.test_dynamic_pages import compare_dynamic, read_pages, static_page_for
from tests.support import ORACLE_GEN, require_shared

FOLDERS = [ORACLE_GEN / f"gen_wbhv_00{k}" for k in (3, 4, 5, 6)]
CONFIGS = {"BH": "BODY-HORIZONTAL TAIL", "BV": "BODY-VERTICAL TAIL",
           "WBV": "WING-BODY-VERTICAL TAIL"}


def _by_mach(folder):
    by_mach: dict = {}
    for page in read_pages(folder / "datcom.out", "dynamic"):
        if page.configuration in NAMES:
            by_mach.setdefault(page.mach, {})[NAMES[page.configuration]] = page
    return by_mach


def _tail_factors(case):
    semispan, exposed = case.get("HTPLNF", "SSPN"), case.get("HTPLNF", "SSPNE")
    f = interference_factors(body_diameter=2.0 * (semispan - exposed), semispan=semispan)
    return f.k_wing_body, f.k_body_wing


@pytest.mark.parametrize("folder", FOLDERS, ids=lambda p: p.name)
def test_body_tail_and_wing_body_vertical_tail_pages_from_components(folder):
    require_shared(folder)
    case = read_deck(folder / "input.dcm").cases[0]
    matched = total = 0
    for mach, pages in _by_mach(folder).items():
        if mach > 0.6:  # subsonic pages (the transonic tail pitching is not covered)
            continue
        parts = {k: as_result(p) for k, p in pages.items() if k in ("B", "WB", "H", "V")}
        for code, config in CONFIGS.items():
            ours = combination_derivatives(config, parts, tail_body_factors=_tail_factors(case))
            m, t, misses = compare_dynamic(pages[code], ours)
            print(f"{folder.name} M={mach} {code}: {m}/{t}", misses[:2])
            matched, total = matched + m, total + t
    # sums of parts printed with 4 digits: the last digit of a sum can
    # exceed the parity unit (measured: 2 of 2268 cells, CYP of WBV)
    assert total and matched / total >= 0.99


@pytest.mark.parametrize("folder", FOLDERS, ids=lambda p: p.name)
def test_vertical_tail_derivatives_from_its_static_side_force(folder):
    """VERTICAL TAIL pages at subsonic Mach numbers from the printed static
    CYB of the tail page (per degree) and the deck's XV, ZV, VERTUP."""
    require_shared(folder)
    case = read_deck(folder / "input.dcm").cases[0]
    flight = flight_conditions(case)
    out = folder / "datcom.out"
    statics = read_pages(out, "static")
    planform = Planform.from_namelist(dict(case.namelists["VTPLNF"]), vertical=True)
    ref = {k: case.get(nl, k, 0.0) for nl, k in (("OPTINS", "BLREF"), ("SYNTHS", "XCG"),
                                                  ("SYNTHS", "ZCG"))}
    checked = 0
    for point in flight.points:
        if point.mach > 0.6:
            continue
        page = _by_mach(folder)[point.mach]["V"]
        static = static_page_for(page, statics)
        cyb = static.rows[0]["CYB"].value * (np.pi / 180.0 if static.per_radian else 1.0)
        result = SimpleNamespace(columns={"CYB": (np.array([cyb]), np.array([0]))})
        ours = vertical_tail_derivatives(case, flight, point, planform, result, ref)
        m, t, misses = compare_dynamic(page, ours)
        assert m == t, misses
        checked += 1
    assert checked


def test_wing_body_horizontal_tail_without_its_pitching_inputs_is_a_marked_note():
    """DNPWBT needs the downwash and the tail's factors: without them the
    page is a DATCOM-PY note, not invented numbers."""
    folder = require_shared(ORACLE_GEN / "gen_wbhv_006")
    case = read_deck(folder / "input.dcm").cases[0]
    flight = flight_conditions(case)
    pages = _by_mach(folder)[0.21]
    parts = {k: as_result(pages[k]) for k in ("WB", "H")}
    out = tail_combination_dynamic("WING-BODY-HORIZONTAL TAIL", flight.points[0], flight, "RAD",
                                   {"configuration": "WING-BODY-HORIZONTAL TAIL"}, parts)
    assert [p.kind for p in out] == ["note"] and "DNPWBT" in note_line(out[0].marks[0])
