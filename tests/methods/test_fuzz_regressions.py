"""Engine bugs found by fuzzing the oracle decks (``benchmarks/fuzz_decks.py``),
each from its shrunk mutation: a legal deck that ended in an internal
exception. The decks are the project's own generated decks
(``shared/oracle-gen``, ours) with the one edit the mutation made.

Where no Fortran output exists for the edited deck, the value asserted is
the method's own limit: the same deck with the edited quantity moved by a
hair, whose numbers agree to the printed digits because the method is
continuous there.
"""

from __future__ import annotations

import math

import pytest

from datcom_py.engine import run_case
from datcom_py.methods.classical import wing_transonic_moment
from parsers.dcm import read_deck

# oracle-gen/gen_wing_006 (Mach 0.62 is transonic for its 15% thick wing)
WING_006 = """\
 $FLTCON NALPHA=6.0, ALSCHD(1)=-2.0, 0.0, 2.0, 6.0, 10.0, 14.0,
   NMACH=1.0, MACH(1)=0.62, RNNUB(1)=2.449E6$
 $OPTINS SREF=377.732, CBARR=8.9399, BLREF=42.32$
 $SYNTHS XCG=11.599, ZCG=0.0, XW=0.992, ZW=0.0, ALIW=2.1$
 $WGPLNF CHRDTP=8.3071, SSPNE=21.16, SSPN=21.16, CHRDR=9.5441,
   SAVSI={sweep}, CHSTAT=0.0, TWISTA=0.0, DHDADI=5.0, TYPE=1.0$
NACA-W-5-13015
CASEID WING 006 AR=4.74 TR=0.87 NACA 5-13015
NEXT CASE
"""


def _first_static_row(text: str) -> dict[str, float | None]:
    case = read_deck(text).cases[0]
    page = next(p for p in run_case(case).pages if p.kind == "static")
    block = page.blocks[0]
    return {name: cell.value for name, cell in zip(block.columns, block.rows[0])}


def test_unswept_wing_at_a_transonic_mach_fuzz_seed_11_id_151():
    """An unswept leading edge (SAVSI=0) made TRANCM's x_ac read
    sqrt(M^2-1)/tan(LE) at M 1.3-1.5: ZeroDivisionError. The Fortran's IEEE
    division gives an infinite ratio, so Fig. 4.1.4.2-26's supersonic
    branch is read at tan(LE)/beta = 0; a sweep of 0.001 deg gives the same
    CLA and CMA to the four digits printed."""
    unswept = _first_static_row(WING_006.format(sweep="0.0"))
    hair = _first_static_row(WING_006.format(sweep="0.001"))
    for name in ("CLA", "CMA", "XCP", "CD"):
        assert math.isfinite(unswept[name]), name
        assert unswept[name] == pytest.approx(hair[name], rel=5e-4), name


def test_supersonic_ac_chart_at_zero_sweep_is_the_limit_of_small_sweep():
    """``_ac_at`` at tan(LE) = 0 is the limit tan(LE) -> 0+ (Fig. 4.1.4.2-26
    beyond the sonic leading edge, read at tan(LE)/beta)."""
    for mach in (1.3, 1.4, 1.5):
        at_zero = wing_transonic_moment._ac_at(mach, 0.0, 0.0, 0.87)
        near = wing_transonic_moment._ac_at(mach, 1e-9, 1e-9, 0.87)
        assert at_zero == pytest.approx(near, rel=1e-6)
