"""``check`` predicts ``run``: every input a method cannot take is reported
at its card (file:line:column, namelist, variable) by the deck boundary
(``parsers.dcm``), ``check`` exits 2 on it, and ``run`` refuses the case
(no number printed for it, no NaN or inf in the report) while the others
still run; what is not a deck exits 3 and leaves no report.

Decks: ``WING`` is shared/oracle-gen/gen_wing_001, ``FLAP``
gen_flap_001 and ``SCHR`` gen2_schr_001 (decks of this project, which may
be copied), changed one value at a time; the line and column of each
message are those of the changed value in the changed deck.
"""

from __future__ import annotations

import re
import time
import tracemalloc
from pathlib import Path

import pytest

from datcom_py.cli import main
from datcom_py.cli import run as run_module
from parsers.dcm import NotADeck, read_deck, read_deck_text

WING = """\
 $FLTCON NALPHA=13.0, ALSCHD(1)=-6.0, -4.0, -2.0, 0.0, 2.0, 4.0, 6.0,
   8.0, 10.0, 12.0, 14.0, 16.0, 18.0$
 $FLTCON NMACH=1.0, MACH(1)=0.28, RNNUB(1)=1.498E6$
 $OPTINS SREF=293.828, CBARR=7.0811, BLREF=42.845$
 $SYNTHS XCG=8.565, ZCG=0.0, XW=0.663, ZW=0.0, ALIW=0.2$
 $WGPLNF CHRDTP=4.715, SSPNE=21.4226, SSPN=21.4226, CHRDR=9.0008,
   SAVSI=30.2, CHSTAT=0.25, TWISTA=-2.5, DHDADI=5.0, TYPE=1.0$
NACA-W-4-1417
CASEID WING 001 AR=6.25 TR=0.52 SWP=30.2 NACA 4-1417
NEXT CASE
"""

BODY = """\
 $FLTCON NALPHA=5.0, ALSCHD(1)=-4.0, 0.0, 4.0, 8.0, 12.0,
   NMACH=1.0, MACH(1)=0.38, RNNUB(1)=2.698E6$
 $OPTINS SREF=1.4977, CBARR=1.3809, BLREF=1.3809$
 $SYNTHS XCG=5.183, ZCG=0.0$
 $BODY NX=6.0, BNOSE=2.0, BLN=2.1688, BLA=8.6093,
   X(1)=0.0, 0.5074, 1.0844, 2.1688, 5.6125, 10.7781,
   R(1)=0.0, 0.3025, 0.5303, 0.6905, 0.6905, 0.6905$
CASEID BODY 001 OGIVE NOSE
NEXT CASE
"""

FLAP = """\
 $FLTCON NALPHA=8.0, ALSCHD(1)=-2.0, 0.0, 2.0, 4.0, 6.0, 8.0, 10.0,
   12.0$
 $FLTCON NMACH=2.0, MACH(1)=0.18, 0.2, RNNUB(1)=1.278E6, 1.420E6$
 $OPTINS SREF=260.2379, CBARR=5.835, BLREF=44.6366$
 $SYNTHS XCG=22.3639, ZCG=-0.6813, XW=16.3529, ZW=1.4062, ALIW=1.1$
 $BODY NX=17.0, BNOSE=1.0, BTAIL=2.0, BLN=17.0786, BLA=18.3041,
   X(1)=0.0, 0.3282, 1.3, 2.8783, 5.0022, 7.5902, 10.5429, 13.7467,
   17.0786, 21.6546, 26.2306, 30.8066, 35.3827, 37.2111, 39.0396,
   40.868, 42.6965, R(1)=0.0, 0.054, 0.2141, 0.474, 0.8237, 1.2499,
   1.7361, 2.2637, 2.8123, 2.8123, 2.8123, 2.8123, 2.8123, 2.7668,
   2.6303, 2.4027, 2.0842$
 $WGPLNF CHRDTP=5.5393, SSPNE=19.506, SSPN=22.3183, CHRDR=6.1211,
   SAVSI=22.2, CHSTAT=0.25, TWISTA=0.0, DHDADI=6.0, TYPE=1.0$
NACA-W-5-23012
 $SYNTHS XH=36.7215, ZH=0.8219, ALIH=-0.8, XV=32.0519, ZV=0.0,
   VERTUP=.TRUE.$
 $HTPLNF CHRDTP=3.0144, SSPNE=5.1101, SSPN=7.8497, CHRDR=3.2432,
   SAVSI=10.1, CHSTAT=0.25, TWISTA=0.0, DHDADI=3.0, TYPE=1.0$
NACA-H-4-0009
 $VTPLNF CHRDTP=3.9072, SSPNE=6.3958, SSPN=9.2081, CHRDR=6.1896,
   SAVSI=44.7, CHSTAT=0.25, TYPE=1.0$
NACA-V-6-63A007
 $SYMFLP FTYPE=1.0, NDELTA=6.0, DELTA(1)=-15.0, -5.0, 0.0, 5.0, 10.0,
   15.0, SPANFI=2.959, SPANFO=5.6158, CHRDFI=0.8518, CHRDFO=0.831,
   NTYPE=2.0, CB=0.3278, TC=0.2874, PHETE=0.0606, PHETEP=0.0469$
CASEID TRIM ELEVATOR 001
NEXT CASE
"""

# gen2_schr_001 without its vertical tail, at a transonic Mach number and
# without the wing section's CLAMO
SCHR = """\
 $FLTCON NALPHA=7.0, ALSCHD(1)=-4.0, -2.0, 0.0, 4.0, 8.0, 12.0, 16.0$
 $FLTCON NMACH=1.0, MACH(1)=0.9, RNNUB(1)=1.926E6$
 $OPTINS SREF=95.751, CBARR=3.1578, BLREF=30.6598$
 $SYNTHS XCG=12.6058, ZCG=-0.3667, XW=11.2914, ZW=0.0, ALIW=0.5$
 $BODY NX=12.0, BNOSE=1.0, BLN=9.48, BLA=18.2478, X(1)=0.0, 0.323,
   1.2701, 2.7766, 4.74, 7.0264, 9.48, 13.1295, 16.7791, 20.4286,
   24.0782, 27.7278, R(1)=0.0, 0.0601, 0.2364, 0.5169, 0.8824, 1.308,
   1.7648, 1.7648, 1.7648, 1.7648, 1.7648, 1.7648$
 $WGPLNF CHRDTP=2.552, SSPNE=13.5652, SSPN=15.3299, CHRDR=3.694,
   SAVSI=1.9, CHSTAT=0.25, TWISTA=0.0, DHDADI=6.0, TYPE=1.0$
 $WGSCHR TOVC=0.1447, DELTAY=2.793, XOVC=0.447, CLI=0.199, ALPHAI=0.237,
   CLALPA(1)=0.1162, CLMAX(1)=1.228, CMO=-0.0504, LERI=0.0144,
   CLMAXL=1.465$
 $SYNTHS XH=21.8125, ZH=0.0, ALIH=-0.4$
 $HTPLNF CHRDTP=2.1555, SSPNE=4.4474, SSPN=6.2122, CHRDR=4.6242,
   SAVSI=1.8, CHSTAT=0.25, TWISTA=0.0, DHDADI=3.0, TYPE=1.0$
 $HTSCHR TOVC=0.0883, DELTAY=2.296, XOVC=0.296, CLI=0.0, ALPHAI=0.0,
   CLALPA(1)=0.1154, CLMAX(1)=1.15, CMO=0.0, LERI=0.0086, CLAMO=0.1077$
CASEID SECTION INPUT 001 WBH AR=9.82
NEXT CASE
"""

COORDINATES = (" $WGSCHR TYPEIN=1.0, NPTS=5.0, XCORD(1)=0.0, 0.25, 0.5, 0.75, 1.0,\n"
               "   YUPPER(1)=0.0, 0.06, 0.05, 0.03, 0.0,\n"
               "   YLOWER(1)=0.0, -0.04, -0.035, -0.02, 0.0$\n")
WING_COORDINATES = WING.replace("NACA-W-4-1417\n", COORDINATES)
DECKS = {"wing": WING, "body": BODY, "flap": FLAP, "schr": SCHR, "coord": WING_COORDINATES}

NOT_RUN = " ERROR(S),THIS CASE NOT RUN"
NUMBER_PAGE = "CHARACTERISTICS AT ANGLE OF ATTACK AND IN SIDESLIP"
NON_FINITE = re.compile(r"(?i)\b(nan|inf|infinity)\b")


def _write(tmp_path: Path, text: str, name: str = "deck.dcm") -> Path:
    deck = tmp_path / name
    deck.write_text(text, encoding="latin-1")
    return deck


def _check(deck: Path, capsys) -> tuple[int, str]:
    status = main(["check", str(deck)])
    captured = capsys.readouterr()
    return status, captured.out + captured.err


def _run(deck: Path, capsys) -> tuple[int, str | None, str]:
    """``run`` on a copy in its own folder: (status, report or None, stderr)."""
    status = main([str(deck)])
    report = deck.with_name("datcom.out")
    return status, report.read_text() if report.exists() else None, capsys.readouterr().err


def _contract_status_is_nonzero(status: int) -> None:
    """Run's status for a case refused for its input: 2 (the exit-status
    contract, ``datcom_py.cli.run.EXIT_STATUS``)."""
    assert status == run_module.INPUT_ERRORS == 2


def _position(text: str, old: str, new: str, at) -> tuple[int, int]:
    """Line and column (1-based) in the changed deck of ``at`` inside
    ``new``, or of ``at[1]`` after the text ``at[0]`` (a value the message
    points at that is not the one changed)."""
    changed = text.replace(old, new, 1)
    if isinstance(at, tuple):
        start = changed.index(at[0])
        offset = changed.index(at[1], start)
    else:
        offset = changed.index(new) + new.index(at)
    line = changed.count("\n", 0, offset) + 1
    return line, offset - (changed.rfind("\n", 0, offset) + 1) + 1


# (label, deck, old, new, where in new, code, namelist, variable, message)
REFUSED = [
    ("NALPHA beyond DATCOM's 20", "wing", "NALPHA=13.0", "NALPHA=25.0", "25.0", "limit",
     "FLTCON", "NALPHA", "NALPHA = 25: DATCOM holds at most 20 angles of attack"),
    ("NALPHA two more than the angles", "wing", "NALPHA=13.0", "NALPHA=15.0", "15.0",
     "count", "FLTCON", "NALPHA", "ALSCHD(14) and ALSCHD(15) are not given"),
    ("NMACH larger than the Mach numbers", "wing", "NMACH=1.0", "NMACH=2.0", "2.0",
     "count", "FLTCON", "NMACH", "NMACH = 2 but MACH gives 1 value(s): MACH(2) is not given"),
    ("NMACH beyond 20", "wing", "NMACH=1.0", "NMACH=21.0", "21.0", "limit", "FLTCON",
     "NMACH", "DATCOM holds at most 20 Mach numbers"),
    ("NALT beyond 20", "wing", "NMACH=1.0,", "NMACH=1.0, NALT=30.0,", "30.0", "limit",
     "FLTCON", "NALT", "DATCOM holds at most 20 altitudes"),
    ("body NX beyond 20", "body", "NX=6.0", "NX=25.0", "25.0", "limit", "BODY", "NX",
     "NX = 25: DATCOM holds at most 20 body stations"),
    ("airfoil points beyond 50", "coord", "NPTS=5.0", "NPTS=51.0", "51.0", "limit",
     "WGSCHR", "NPTS", "NPTS = 51: DATCOM holds at most 50 section points"),
    ("NDELTA beyond 9", "flap", "NDELTA=6.0", "NDELTA=10.0", "10.0", "limit", "SYMFLP",
     "NDELTA", "NDELTA = 10: DATCOM holds at most 9 deflections"),
    ("NDELTA larger than the deflections", "flap", "NDELTA=6.0", "NDELTA=7.0", "7.0",
     "count", "SYMFLP", "NDELTA", "DELTA(7) is not given"),
    ("MACH overflows", "wing", "MACH(1)=0.28", "MACH(1)=1.E400", "1.E400", "F", "FLTCON",
     "MACH", "1.E400 overflows: the Fortran reads reals as REAL*4"),
    ("XCG overflows", "wing", "XCG=8.565", "XCG=1.E400", "1.E400", "F", "SYNTHS", "XCG",
     "1.E400 overflows"),
    ("SREF overflows", "wing", "SREF=293.828", "SREF=1.E400", "1.E400", "F", "OPTINS",
     "SREF", "1.E400 overflows"),
    ("RNNUB underflows to 0", "wing", "RNNUB(1)=1.498E6", "RNNUB(1)=1.E-400", "1.E-400",
     "value", "FLTCON", "RNNUB", "RNNUB(1) = 0: the Reynolds number per unit length must be "
     "positive"),
    ("a value that cannot be read", "wing", "ALSCHD(1)=-6.0", "ALSCHD(1)=abc", "abc", "F",
     "FLTCON", "ALSCHD", "'abc' is not a number"),
    ("a span too large for its volumes", "wing", "SSPNE=21.4226, SSPN=21.4226",
     "SSPNE=21.4226, SSPN=1.E13", "1.E13", "value", "WGPLNF", "SSPN",
     "the volumes formed from a length this large overflow"),
    ("negative tip chord", "wing", "CHRDTP=4.715", "CHRDTP=-4.715", "-4.715", "value",
     "WGPLNF", "CHRDTP", "CHRDTP = -4.715: the tip chord must not be negative"),
    ("zero root chord", "wing", "CHRDR=9.0008", "CHRDR=0.0", "0.0", "value", "WGPLNF",
     "CHRDR", "CHRDR = 0: the root chord must be positive"),
    ("zero span", "wing", "SSPNE=21.4226, SSPN=21.4226", "SSPNE=21.4226, SSPN=0.0", "0.0",
     "value", "WGPLNF", "SSPN", "SSPN = 0: the semi-span must be positive"),
    ("SSPNE beyond SSPN", "wing", "SSPNE=21.4226", "SSPNE=25.0", "25.0", "value", "WGPLNF",
     "SSPNE", "SSPNE = 25 is larger than SSPN = 21.4226"),
    ("sweep of 90 deg", "wing", "SAVSI=30.2", "SAVSI=90.0", "90.0", "value", "WGPLNF",
     "SAVSI", "SAVSI = 90 deg: a sweep angle must lie strictly between -90 and 90 deg"),
    ("sweep beyond -90 deg", "wing", "SAVSI=30.2", "SAVSI=-95.0", "-95.0", "value",
     "WGPLNF", "SAVSI", "SAVSI = -95 deg"),
    ("zero reference area", "wing", "SREF=293.828", "SREF=0.0", "0.0", "value", "OPTINS",
     "SREF", "SREF = 0: the reference area must be positive"),
    ("zero reference length", "wing", "CBARR=7.0811", "CBARR=0.0", "0.0", "value",
     "OPTINS", "CBARR", "CBARR = 0: the reference length must be positive"),
    ("body radius 0 everywhere", "body", "R(1)=0.0, 0.3025, 0.5303, 0.6905, 0.6905, 0.6905",
     "R(1)=6*0.0", "6*0.0", "value", "BODY", "R", "every R is 0: the body has no cross "
     "section"),
    ("zero body diameter from its areas", "body",
     "R(1)=0.0, 0.3025, 0.5303, 0.6905, 0.6905, 0.6905", "S(1)=6*0.0", "6*0.0", "value",
     "BODY", "S", "every S is 0"),
    ("negative body radius", "body", "0.3025, 0.5303", "-0.3025, 0.5303", "-0.3025",
     "value", "BODY", "R", "R(2) = -0.3025 must not be negative"),
    ("body stations decreasing", "body", "0.5074, 1.0844, 2.1688", "0.5074, 3.0844, 2.1688",
     "2.1688", "value", "BODY", "X", "X(4) = 2.1688 is ahead of X(3) = 3.0844"),
    ("body with one station", "body", "NX=6.0", "NX=1.0", "1.0", "count", "BODY", "NX",
     "NX = 1: a body needs at least two stations"),
    ("body not defined by R or S", "body", "R(1)=", "ZU(1)=", ("X(1)=", "0.0"), "missing", "BODY",
     "X", "the body is not adequately defined"),
    ("a body radius 0 inside the body", "body", "0.3025, 0.5303", "0.3025, 0.0",
     ("0.3025, 0.0", "0.0"), "value", "BODY", "R",
     "R(3) = 0 inside the body: only the first and the last station may have no cross "
     "section"),
    ("zero nose length", "body", "BLN=2.1688", "BLN=0.0", "0.0", "value", "BODY", "BLN",
     "BLN = 0: the nose length must be positive"),
    ("planform type beyond 4", "wing", "TYPE=1.0", "TYPE=25.0", "25.0", "value", "WGPLNF",
     "TYPE", "TYPE = 25: the planform type is 1 (straight tapered)"),
    ("cranked planform without its outboard panel", "wing", "TYPE=1.0", "TYPE=3.0", "3.0",
     "missing", "WGPLNF", "TYPE", "TYPE = 3 (cranked) without SSPNOP and CHRDBP"),
    ("zero exposed semi-span", "wing", "SSPNE=21.4226", "SSPNE=0.0", "0.0", "value",
     "WGPLNF", "SSPNE", "SSPNE = 0: the exposed semi-span must be positive"),
    ("zero section lift-curve slope", "schr", "CLALPA(1)=0.1162", "CLALPA(1)=0.0", "0.0",
     "value", "WGSCHR", "CLALPA", "CLALPA(1) = 0: the section lift-curve slope must be "
     "positive"),
    ("one angle of attack with a horizontal tail", "flap", "NALPHA=8.0", "NALPHA=1.0", "1.0",
     "count", "FLTCON", "NALPHA", "one angle of attack with a horizontal tail"),
    ("an angle beyond one turn", "wing", "TWISTA=-2.5", "TWISTA=1.E19", "1.E19", "value",
     "WGPLNF", "TWISTA", "TWISTA = 1e+19 deg: an angle beyond one turn"),
    ("a section ordinate larger than the chord", "coord", "0.06, 0.05", "21.0, 0.05", "21.0",
     "value", "WGSCHR", "YUPPER", "YUPPER(2) = 21 is larger than the chord (the span of "
     "XCORD, 1): no airfoil section"),
    ("a section value whose square overflows", "schr", "DELTAY=2.793", "DELTAY=1.E30",
     "1.E30", "value", "WGSCHR", "DELTAY", "DELTAY = 1e+30: its square overflows the "
     "Fortran's REAL*4"),
    ("a nose length whose square underflows", "body", "BLN=2.1688", "BLN=1.E-20", "1.E-20",
     "value", "BODY", "BLN", "BLN = 1e-20: the nose length must be positive (it is, but its "
     "square underflows to 0 in REAL*4, and the methods divide by it)"),
    ("Mach 0", "wing", "MACH(1)=0.28", "MACH(1)=0.0", "0.0", "value", "FLTCON", "MACH",
     "MACH(1) = 0: the Mach number must be positive"),
    ("negative Mach", "wing", "MACH(1)=0.28", "MACH(1)=-0.5", "-0.5", "value", "FLTCON",
     "MACH", "MACH(1) = -0.5"),
    ("duplicate angles", "wing", "-4.0, -2.0", "-4.0, -4.0", ("-4.0, -4.0", "-4.0, 0.0"), "value", "FLTCON",
     "ALSCHD", "ALSCHD(3) = -4 repeats ALSCHD(2)"),
    ("XCORD without YUPPER", "coord", "   YUPPER(1)=0.0, 0.06, 0.05, 0.03, 0.0,\n", "",
     ("XCORD(1)=", "0.0"), "missing", "WGSCHR", "XCORD", "XCORD is given without YUPPER or MEAN"),
    ("coordinates of different lengths", "coord", "YLOWER(1)=0.0, -0.04, -0.035, -0.02, 0.0",
     "YLOWER(1)=0.0, -0.04, -0.035, 0.0", "0.0", "count", "WGSCHR", "YLOWER",
     "YLOWER has 4 values and XCORD 5: the coordinates must have the same length"),
    ("CLAMO missing at a transonic Mach", "schr", "MACH(1)=0.9", "MACH(1)=0.9", "0.9",
     "missing", "FLTCON", "MACH", "needs the wing section's Mach-0 lift-curve slope CLAMO"),
    ("flap outboard of the surface", "flap", "SPANFI=2.959, SPANFO=5.6158",
     "SPANFI=25.0, SPANFO=30.0", "25.0", "value", "SYMFLP", "SPANFI",
     "SPANFI = 25 is at or beyond the tip of the surface ($WGPLNF SSPN = 22.3183)"),
    # found by the fuzz harness (benchmarks/fuzz_decks.py --seed 7): each made
    # the engine refuse or raise after check had passed the deck
    ("section stations that do not increase", "coord", "XCORD(1)=0.0, 0.25, 0.5",
     "XCORD(1)=0.0, 0.5, 0.4", "0.4", "value", "WGSCHR", "XCORD",
     "XCORD(3) = 0.4 after XCORD(2) = 0.5: the section stations must increase strictly"),
    ("a negative leading-edge radius", "schr", "LERI=0.0144", "LERI=-0.0144", "-0.0144",
     "value", "WGSCHR", "LERI", "LERI = -0.0144: the leading-edge radius must not be negative"),
    ("an altitude beyond the standard atmosphere", "wing", "NMACH=1.0,",
     "NMACH=1.0, NALT=1.0, ALT(1)=7.E6,", "7.E6", "value", "FLTCON", "ALT",
     "ALT(1) = 7e+06 ft: beyond the 1962 standard atmosphere"),
    ("RNNUB for fewer Mach numbers than NMACH", "wing",
     "NMACH=1.0, MACH(1)=0.28, RNNUB(1)=1.498E6", "NMACH=2.0, MACH(1)=0.28, 0.3, RNNUB(1)=1.498E6",
     "1.498E6", "count", "FLTCON", "RNNUB",
     "RNNUB gives 1 of the 2 Mach numbers' Reynolds numbers: RNNUB(2) is not given"),
    ("no angle of attack", "body", "NALPHA=5.0, ALSCHD(1)=-4.0, 0.0, 4.0, 8.0, 12.0,",
     "NALPHA=5.0,", "5.0", "missing", "FLTCON", "NALPHA",
     "no angle of attack: FLTCON gives no ALSCHD"),
]


@pytest.mark.parametrize("label, base, old, new, at, code, namelist, variable, message",
                         REFUSED, ids=[r[0] for r in REFUSED])
def test_check_reports_it_at_its_card_and_run_refuses_the_case(
        tmp_path, capsys, label, base, old, new, at, code, namelist, variable, message):
    text = DECKS[base]
    assert old in text
    changed = text.replace(old, new, 1)
    # a second, good case after the bad one: it still runs
    deck = _write(tmp_path, changed + WING)
    status, out = _check(deck, capsys)
    assert status == 2
    line, column = _position(text, old, new, at)
    head = f"{deck}:{line}:{column}: error [{code}]: "
    found = [ln for ln in out.splitlines() if ln.startswith(head)]
    assert any(message in ln for ln in found), out
    assert any(f"(namelist ${namelist}, variable {variable})" in ln for ln in found)
    assert "case(s) 1 would not run" in out

    status, report, err = _run(deck, capsys)
    _contract_status_is_nonzero(status)
    assert report is not None and head in err
    refused, after = report.split(NOT_RUN, 1)
    assert NOT_RUN not in after  # the good case is not refused
    assert NUMBER_PAGE not in refused and "WING ALONE CONFIGURATION" not in refused
    assert "WING ALONE CONFIGURATION" in after  # the good case still computed
    assert not NON_FINITE.search(report)


# (label, deck, old, new, where in new, code, message): the Fortran computes
# anyway and our engine gives finite numbers: a warning, the case runs
WARNED = [
    ("NALPHA one more than the angles", "wing", "NALPHA=13.0", "NALPHA=14.0", "14.0",
     "count", "NALPHA = 14 but ALSCHD gives 13 value(s): ALSCHD(14) is not given (the "
     "Fortran takes each missing angle as 1E-30 deg"),
    ("flap tip outboard of the surface", "flap", "SPANFO=5.6158", "SPANFO=30.0", "30.0",
     "value", "SPANFO = 30 is outboard of the surface ($WGPLNF SSPN = 22.3183); the Fortran "
     "computes with it as given"),
    ("a real that underflows", "wing", "ZCG=0.0", "ZCG=1.E-400", "1.E-400", "F",
     "1.E-400 underflows: it is read as 0"),
]


@pytest.mark.parametrize("label, base, old, new, at, code, message", WARNED,
                         ids=[w[0] for w in WARNED])
def test_where_the_fortran_computes_anyway_it_is_a_warning_and_the_case_runs(
        tmp_path, capsys, label, base, old, new, at, code, message):
    text = DECKS[base]
    deck = _write(tmp_path, text.replace(old, new, 1))
    status, out = _check(deck, capsys)
    assert status == 0
    line, column = _position(text, old, new, at)
    assert f"{deck}:{line}:{column}: warning [{code}]: {message}" in out
    status, report, err = _run(deck, capsys)
    assert status in (0, 1)  # computed (1: a page the engine marks, not an input error)
    assert NOT_RUN not in report
    assert NUMBER_PAGE in report or "WING ALONE CONFIGURATION" in report
    assert not NON_FINITE.search(report)


# ------------------------------------------------------------ column 80


def _long_card(tail_at_80: str, rest: str) -> str:
    """A FLTCON card whose column 80 ends with ``tail_at_80``; ``rest`` is
    past it."""
    head = " $FLTCON NMACH=1.0, MACH(1)=0.28,"
    return head + " " * (80 - len(head) - len(tail_at_80)) + tail_at_80 + rest


def test_text_past_column_80_is_cut_as_the_fortran_does_with_a_warning(tmp_path, capsys):
    card = _long_card("RNNUB(1)=3.0", "E6$")
    assert len(card) == 83 and card[77:80] == "3.0"
    text = WING.replace(" $FLTCON NMACH=1.0, MACH(1)=0.28, RNNUB(1)=1.498E6$", card)
    deck = _write(tmp_path, text)
    status, out = _check(deck, capsys)
    assert status == 0  # read as the Fortran reads it: RNNUB = 3.0
    assert (f"{deck}:3:81: warning [column-80]: text past column 80 is not read: 'E6$' "
            "ignored; '3.0E6' is read as '3.0' (the Fortran reads columns 1-80 only) "
            "(namelist $FLTCON, variable RNNUB)") in out
    assert read_deck(deck).cases[0].get("FLTCON", "RNNUB") == (3.0,)


def test_a_name_cut_at_column_80_says_the_card_was_cut(tmp_path, capsys):
    card = _long_card("R", "NNUB(1)=1.498E6$")
    text = WING.replace(" $FLTCON NMACH=1.0, MACH(1)=0.28, RNNUB(1)=1.498E6$", card)
    deck = _write(tmp_path, text)
    status, out = _check(deck, capsys)
    assert status == 2
    assert (f"{deck}:3:80: error [A]: unknown variable name R; the card was cut at column 80 "
            "(namelist $FLTCON, variable R)") in out
    assert f"{deck}:3:81: warning [column-80]: text past column 80 is not read: " in out


# ------------------------------------------------------------ repeat counts


def test_a_huge_repeat_count_is_one_error_in_bounded_memory_and_time(tmp_path, capsys):
    text = WING.replace("ALSCHD(1)=-6.0, -4.0,", "ALSCHD(1)=100000000*2.0, -4.0,")
    deck = _write(tmp_path, text)
    tracemalloc.start()
    started = time.perf_counter()
    loaded = read_deck(deck)
    elapsed = time.perf_counter() - started
    peak = tracemalloc.get_traced_memory()[1]
    tracemalloc.stop()
    # one object per excess value was 10**8 objects (killed past 2 GB); the
    # whole deck now reads in what a deck of a few cards needs
    assert peak < 20e6 and elapsed < 10.0
    excess = [e for e in loaded.errors if e.code == "E"]
    assert len(excess) == 1 and not loaded.cases[0].runnable
    status, out = _check(deck, capsys)
    assert status == 2
    assert (f"{deck}:1:33: error [E]: more values than ALSCHD(20) holds (100000000 values "
            "from element 1) (namelist $FLTCON, variable ALSCHD)") in out
    status, report, _ = _run(deck, capsys)
    _contract_status_is_nonzero(status)
    assert NOT_RUN in report and NUMBER_PAGE not in report


# ------------------------------------------------------------- encodings


def test_a_utf8_byte_order_mark_is_removed_with_a_warning(tmp_path, capsys):
    deck = tmp_path / "bom.dcm"
    deck.write_bytes(b"\xef\xbb\xbf" + WING.encode("ascii"))
    status, out = _check(deck, capsys)
    assert status == 0
    assert f"{deck}:1:1: warning [encoding]: UTF-8 byte-order mark at the start" in out
    assert "1 case(s); 0 error(s)" in out
    status, report, _ = _run(deck, capsys)
    assert status in (0, 1) and "WING ALONE CONFIGURATION" in report  # case 1 is not lost
    assert NOT_RUN not in report


def test_latin1_bytes_read_the_same_in_check_and_run_with_their_position(tmp_path, capsys):
    deck = tmp_path / "latin.dcm"
    deck.write_bytes(WING.replace("CASEID WING 001", "CASEID WING \xe9T\xe9 001")
                     .encode("latin-1"))
    status, out = _check(deck, capsys)
    assert status == 0
    assert (f"{deck}:9:13: warning [encoding]: non-ASCII byte 0xE9 (read as 'é', Latin-1)"
            in out)
    # run reads the file through the same function
    from_file = read_deck(read_deck_text(deck))
    caseid = "WING \xe9T\xe9 001 AR=6.25 TR=0.52 SWP=30.2 NACA 4-1417"
    assert from_file.cases[0].caseid == caseid
    assert read_deck(deck.read_bytes(), file=str(deck)).cases[0].caseid == caseid
    status, report, err = _run(deck, capsys)
    assert f"{deck}:9:13: warning [encoding]" in err and NOT_RUN not in report


# ------------------------------------------------------------- not a deck


NOT_DECKS = [
    ("empty", b"", "is empty: no card to read"),
    ("blanks only", b"  \n\n   \n", "is empty: no card to read"),
    ("NUL bytes", b" $FLTCON NMACH=1.0\x00\x00$\n", "is a binary file, not a deck (a NUL "
     "byte at line 1, column 19)"),
    ("mostly not text", bytes(range(128, 256)) * 4, "is a binary file, not a deck (mostly "
     "bytes that are not text)"),
]


@pytest.mark.parametrize("label, data, message", NOT_DECKS, ids=[n[0] for n in NOT_DECKS])
def test_what_is_not_a_deck_exits_3_and_writes_nothing(tmp_path, capsys, label, data, message):
    deck = tmp_path / "x.dcm"
    deck.write_bytes(data)
    status, out = _check(deck, capsys)
    assert status == 3 and message in out and str(deck) in out
    with pytest.raises(NotADeck):
        read_deck_text(deck)
    status, report, err = _run(deck, capsys)
    assert status != 0 and report is None and message in err
    assert sorted(p.name for p in tmp_path.iterdir()) == ["x.dcm"]


def test_a_folder_is_not_a_deck(tmp_path, capsys):
    folder = tmp_path / "decks.dcm"
    folder.mkdir()
    status, out = _check(folder, capsys)
    assert status == 3 and f"{folder}: error [not-a-deck]: is a folder, not a deck file" in out
    status, report, _ = _run(folder, capsys)
    assert status != 0 and not (tmp_path / "datcom.out").exists()


def test_a_deck_without_a_case_exits_3(tmp_path, capsys):
    # the Fortran ends the job at a last case without any namelist
    deck = _write(tmp_path, "CASEID NOTHING BUT CONTROL CARDS\nDIM FT\n")
    status, out = _check(deck, capsys)
    assert status == 3 and "no case: the deck has no namelist to read" in out


def test_a_flight_condition_without_speed_is_refused_by_check_as_by_the_fortran(tmp_path,
                                                                                capsys):
    # the Fortran's CHECK: "NO SPEED REFERENCE IS INPUT MACH(1) = VINF(1) =
    # UNUSED ... THE NEXT CASE WILL BE ATTEMPTED" (datcom_py.flight.NO_SPEED)
    deck = _write(tmp_path, WING.replace("MACH(1)=0.28, ", "") + WING)
    status, out = _check(deck, capsys)
    assert status == 2
    assert (f"{deck}:1:1: error: case 1 (WING 001 AR=6.25 TR=0.52 SWP=30.2 NACA 4-1417) would "
            "be aborted by DATCOM: no speed reference is input: MACH(1) = VINF(1) = unused"
            in out)
    status, report, _ = _run(deck, capsys)
    assert "0*** ERROR *** NO SPEED REFERENCE IS INPUT MACH(1) = VINF(1) = UNUSED" in report
    assert report.count("WING ALONE CONFIGURATION") >= 1 and not NON_FINITE.search(report)


def test_a_partial_zu_is_warned_by_check_and_marked_not_computed_by_run(tmp_path, capsys):
    """ZU at fewer stations than NX: the Fortran computes with its unused
    value there (shared/oracle/pydatcom__canard, CLEAN), datcom-py's body
    does not take it yet. So check only warns (status 0) and run marks the
    case not computed (status 1, a declared no-method), never an input
    refusal that check did not predict (found by benchmarks/fuzz_decks.py)."""
    text = BODY.replace("R(1)=0.0,", "ZU(1)=0.0, 0.3, 0.5, R(1)=0.0,")
    deck = _write(tmp_path, text)
    status, out = _check(deck, capsys)
    assert status == 0 and "warning [count]: ZU gives 3 of the NX = 6 stations" in out
    status, report, err = _run(deck, capsys)
    assert status == run_module.MARKED == 1
    assert "not computed: $BODY ZU gives 3 of the NX=6 stations" in err and "(DATCOM section 4.2)" in err
    assert report is not None and not NON_FINITE.search(report)


# More inputs found by the fuzz harness (benchmarks/fuzz_decks.py --seed 7,
# ids 1716, 2953, 4726, 2364, 1636): check passed each, and run refused it
# for its input or raised. Each is now an error of check at its card, and
# run refuses the same case with status 2.
MORE_REFUSED = [
    ("two section points", "coord", "NPTS=5.0", "NPTS=2.0", "2.0", "WGSCHR", "NPTS",
     "NPTS gives 2 section point(s): a section from coordinates needs at least 3"),
    ("one angle of attack with DAMP", "wing",
     "NALPHA=13.0, ALSCHD(1)=-6.0, -4.0, -2.0, 0.0, 2.0, 4.0, 6.0,\n   8.0, 10.0, 12.0, 14.0, 16.0, 18.0$",
     "NALPHA=1.0, ALSCHD(1)=2.0$\nDAMP", "1.0", "FLTCON", "NALPHA",
     "one angle of attack with DAMP: the surfaces' dynamic derivatives take the lift-curve slope"),
    ("NX without the stations X", "body", "X(1)=0.0, 0.5074, 1.0844, 2.1688, 5.6125, 10.7781,",
     "S(1)=0.0, 0.5074, 1.0844, 2.1688, 5.6125, 10.7781,", ("NX=", "6.0"), "BODY", "NX",
     "NX = 6 without the stations X: the body is not defined"),
]


@pytest.mark.parametrize("label, name, old, new, at, namelist, variable, message", MORE_REFUSED,
                         ids=[r[0] for r in MORE_REFUSED])
def test_more_inputs_check_refuses_as_run_does(tmp_path, capsys, label, name, old, new, at,
                                                namelist, variable, message):
    text = DECKS[name]
    assert old in text
    deck = _write(tmp_path, text.replace(old, new, 1))
    status, out = _check(deck, capsys)
    line, column = _position(text, old, new, at)
    assert status == 2
    assert f"{deck}:{line}:{column}: error" in out and message in out
    assert f"(namelist ${namelist}, variable {variable})" in out
    status, report, err = _run(deck, capsys)
    assert status == 2 and report is not None and NUMBER_PAGE not in report


def test_a_section_card_the_methods_cannot_read_is_an_error_of_check(tmp_path, capsys):
    deck = _write(tmp_path, WING.replace("NACA-W-4-1417", "NACA-W-5-23"))
    status, out = _check(deck, capsys)
    line = WING.splitlines().index("NACA-W-4-1417") + 1
    assert status == 2
    assert f"{deck}:{line}:1: error [section-card]: case 1: not a NACA 4-digit" in out
    status, report, err = _run(deck, capsys)
    assert status == 2 and "not a NACA 4-digit" in err


def test_a_special_analysis_without_fltcon_is_an_error_of_check(tmp_path, capsys):
    # a transverse-jet case (DATCOM's MAJERR skips TRNJET cases) without FLTCON
    text = " $TRNJET NT=2.0, TIME(1)=0.0, 1.0$\nCASEID JET\nNEXT CASE\n"
    deck = _write(tmp_path, text)
    status, out = _check(deck, capsys)
    assert status == 2 and "no flight conditions: the case needs FLTCON with a speed" in out
    assert main([str(deck)]) == 2
