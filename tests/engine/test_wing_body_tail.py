"""The wing-body-tail configurations through the whole chain (deck reader,
engine, report writer, report reader) against the Fortran's reports.

Source: ``shared/oracle-gen/<deck>/datcom.out`` and ``shared/oracle/<deck>/
datcom.out`` (the Fortran Digital DATCOM's pages); parity rule of DESIGN.md
section 5 (``comparisons.parity``), per configuration page (the static page
and the downwash table printed below it), over the subsonic flight points
the engine prints. Each floor is the fraction measured when it was written:
a value lost fails the test.
"""

from __future__ import annotations

import math

import pytest

from datcom_py.engine.wing_body_tail import downwash_method
from datcom_py.errors import UnsupportedConfiguration
from tests.engine.wbt_parity import configuration_parity
from tests.support import ORACLE, ORACLE_GEN, require_shared, usaf_example

WBVH = "WING-BODY-VERTICAL TAIL-HORIZONTAL TAIL"

# (matched, reference values) measured per (deck, page kind). Misses:
# gen_wbhv_004, gen_units_002/005, gen_flap_*: the downwash gradient and CM/CMA
# past the wing stall, where DWASH's float32 angle steps land on either side
# of a wing CL node by the last bits of the wing's zero-lift angle (ours
# -2.174745, the Fortran's -2.17477 on gen_units_002; its dumped inputs give
# its table exactly); gen_wbhv_001: one CMA;
# katiakms__for005: the wing alone (given $WGSCHR CLALPA with coordinates)
# differs already; Tsr2WingBodyTail*: the wing-body CLB of a wing with a
# dihedral break and the CNB of a cambered body are not computed (blank),
# the wing-body CD of its Jorgensen body differs; openpost__for005 (a rocket
# with a ventral fin, alpha to 180 deg): the wing-body CD, CA past 4 deg.
MEASURED = {
    ("oracle-gen", "gen_wbhv_001"): {"static": (154, 155), "downwash": (59, 59)},
    ("oracle-gen", "gen_wbhv_002"): {"static": (143, 143), "downwash": (55, 55)},
    ("oracle-gen", "gen_wbhv_003"): {"static": (476, 478), "downwash": (174, 174)},
    ("oracle-gen", "gen_wbhv_004"): {"static": (166, 167), "downwash": (60, 63)},
    ("oracle-gen", "gen_wbhv_005"): {"static": (119, 119), "downwash": (47, 47)},
    ("oracle-gen", "gen_wbhv_006"): {"static": (321, 321), "downwash": (129, 129)},
    ("oracle-gen", "gen_wbhv_007"): {"static": (502, 502), "downwash": (182, 182)},
    ("oracle-gen", "gen_flap_002"): {"static": (257, 262), "downwash": (99, 102)},
    ("oracle-gen", "gen_flap_005"): {"static": (236, 239), "downwash": (85, 87)},
    ("oracle-gen", "gen_units_002"): {"static": (272, 286), "downwash": (101, 110)},
    ("oracle-gen", "gen_units_003"): {"static": (143, 143), "downwash": (55, 55)},
    ("oracle-gen", "gen_units_005"): {"static": (212, 214), "downwash": (83, 86)},
    ("oracle", "arktools__for005"): {"static": (167, 167), "downwash": (63, 63)},
    ("oracle", "katiakms__for005"): {"static": (66, 191), "downwash": (39, 71)},
    ("oracle", "th12345__DD2JSB_Tsr2WingBodyTailDD"): {"static": (778, 1004), "downwash": (364, 364)},
    ("oracle", "th12345__DD2JSB_Tsr2WingBodyTailPitchDD"): {"static": (3662, 5052), "downwash": (1818, 1820)},
    ("oracle", "openpost__for005"): {"static": (4050, 5432)},
}
CONFIGURATION_OF = {"openpost__for005": "WING-BODY-VERTICAL TAIL-VENTRAL FIN"}


@pytest.mark.parametrize("where, name", list(MEASURED), ids=[n for _, n in MEASURED])
def test_configuration_pages_against_the_fortran(where, name):
    folder = require_shared((ORACLE if where == "oracle" else ORACLE_GEN) / name)
    measured = configuration_parity(folder)
    for kind, (matched, total) in MEASURED[(where, name)].items():
        got, ref = measured[(CONFIGURATION_OF.get(name, WBVH), kind)]
        assert ref == total, (kind, got, ref)  # the same pages are compared
        assert got >= matched, (kind, got, ref)


def test_generated_decks_without_stall_reach_full_parity():
    """gen_wbhv_002/005/006/007, gen_units_003: every value of every subsonic page."""
    for name in ("gen_wbhv_002", "gen_wbhv_005", "gen_wbhv_006", "gen_wbhv_007", "gen_units_003"):
        measured = configuration_parity(require_shared(ORACLE_GEN / name))
        assert all(m == t for m, t in measured.values()), (name, measured)


def test_transonic_point_gets_an_error_page_and_the_subsonic_one_its_page():
    """gen_wbhv_002: M 0.4 is subsonic, M 0.73 transonic (the Fortran prints
    NDM and a first-row downwash there): ours prints the page at 0.4 and a
    marked error page at 0.73."""
    from datcom_py.engine import run_deck
    from parsers.dcm import read_deck

    deck = read_deck(require_shared(ORACLE_GEN / "gen_wbhv_002") / "input.dcm")
    result = run_deck(deck).cases[0]
    static = [p for p in result.pages if p.kind == "static"]
    errors = [p for p in result.pages if p.kind == "error"]
    assert [p.condition["MACH"].value for p in static] == [pytest.approx(0.4)]
    assert [p.condition["MACH"].value for p in errors] == [pytest.approx(0.73)]
    assert [b.name for b in static[0].blocks] == ["static", "downwash"]
    assert any("transonic" in e for e in result.errors)


def test_example_problem_4_canard_is_refused():
    """lkampoli__ex4 case 1: the 'horizontal tail' spans 22.82 ft against
    the wing's 8.01 (a canard): downwash method 3, not built as an aft tail."""
    from datcom_py.engine import run_case
    from parsers.dcm import read_deck

    deck = read_deck(usaf_example(4) / "input.dcm")
    with pytest.raises(UnsupportedConfiguration, match="downwash method 3"):
        run_case(deck.cases[0])


class _Case:
    def __init__(self, dwash=None):
        self.dwash = dwash

    def get(self, namelist, name):
        return self.dwash if (namelist, name) == ("WGSCHR", "DWASH") else None


@pytest.mark.parametrize("dwash, ratio, method", [
    (None, 2.0, 1), (None, 1.4, 3), (None, 1.0, 3),  # unset: 3 below a span ratio of 1.5
    (1.0, 0.9, 3), (1.0, 1.2, 1),                    # 1 turns 3 at a ratio up to 1.0
    (2.0, 1.2, 3), (2.0, 2.0, 2), (2.0, 4.0, 1),     # 2: 3 below 1.25, 1 above 3.6
    (3.0, 1.4, 3), (3.0, 1.6, 1),                    # 3 turns 1 above 1.5
    (math.nan, 2.0, 1),
])
def test_downwash_method_follows_the_fortran_check(dwash, ratio, method):
    """Routine CHECK's DWASH rules (lkampoli/DATCOM DIGITAL/datcom.f)."""
    assert downwash_method(_Case(dwash), ratio, 1.0) == method


def test_downwash_table_layout_is_the_fortrans():
    """The table lines of gen_wbhv_002 at M 0.4 (INTERM's format), ours
    written from the parsed reference cells: the same text."""
    from datcom_py.report.static import downwash_lines
    from parsers.out import read_report

    folder = require_shared(ORACLE_GEN / "gen_wbhv_002")
    ref = read_report(folder / "datcom.out")
    page = next(p for c in ref.cases for p in c.pages if p.kind == "downwash")
    text = (folder / "datcom.out").read_text().splitlines()
    start = next(i for i, line in enumerate(text) if "Q/QINF" in line)
    assert downwash_lines(page.blocks[0]) == text[start:start + 2 + len(page.blocks[0].rows)]


def test_datcom_example_3_mach_zero_alpha_of_clmax():
    """A(127) = 26.4182 deg (``shared/oracle-dump/lkampoli__ex3``, DUMP CASE,
    6 digits): the Mach-0 pass with CLAMO = 0.105 (WGSCHR), the case having
    a transonic Mach number (0.8), and CLMAXL."""
    from datcom_py.engine import surface, wing_body_tail as wbt
    from datcom_py.flight import flight_conditions
    from parsers.dcm import read_deck
    from tests.support import ORACLE_DUMP

    case = read_deck(require_shared(ORACLE_DUMP / "lkampoli__ex3") / "input.dcm").cases[0]
    flight = flight_conditions(case)
    _, planform, data, ref, _ = surface.surface_setup(case, flight, "WING ALONE")
    clamo = wbt.transonic_section_slope(case, flight)
    assert clamo == 0.105
    alpha, alpha0 = wbt.mach_zero_alpha_clmax(planform, data(flight.points[0]), ref["SREF"], clamo)
    assert alpha == pytest.approx(26.4182, abs=5e-5) and alpha0 == 0.0


def test_ventral_fin_without_section_adds_its_drag_only():
    """openpost__for005 case 1, M 0.01: CD = 0.549 at alpha 0 is the
    wing-body's plus the vertical tail's and the fin's zero-lift drag (the
    fin has no section card, so SUBLAT's fin pass adds no sideslip terms:
    CYB -1.849E-01 and CNB 2.168E-01 are the wing-body's plus the vertical
    tail's), as printed by the Fortran."""
    from datcom_py.engine import run_deck
    from parsers.dcm import read_deck

    deck = read_deck(require_shared(ORACLE / "openpost__for005") / "input.dcm")
    page = next(p for p in run_deck(deck).cases[0].pages if p.kind == "static")
    assert page.configuration == "WING-BODY-VERTICAL TAIL-VENTRAL FIN"
    block = page.block("static")
    first = dict(zip(block.columns, block.rows[0]))
    assert abs(first["CD"].value - 0.549) <= 0.005 * 0.549
    assert abs(first["CYB"].value - -0.1849) <= 0.005 * 0.1849
    assert abs(first["CNB"].value - 0.2168) <= 0.005 * 0.2168
