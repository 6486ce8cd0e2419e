"""``datcom-py check`` reports the cases DATCOM itself would abort for
missing essential namelists (the Fortran's MAJERR), with the same
messages as the Fortran's report for that deck."""

from __future__ import annotations

import re

import pytest

from datcom_py.cli import main
from tests.support import ORACLE, oracle_cases, require_shared

MAJERR = re.compile(r"^0((?:ERROR-|MISSING ).*\*[A-Z]+\*)\s*$")


def _fortran_aborts(report: str) -> list[str]:
    return [m.group(1).strip() for line in report.splitlines() if (m := MAJERR.match(line))]


# Known difference, kept visible (strict: the test fails once it is fixed):
# in this deck the three section cards W, H, V are followed by a blank card
# and the Fortran loses the H card, not the V card our reader drops.
NOT_YET = {
    "pydatcom__B-737__nocomments": "the Fortran loses the NACA-H card before the V card "
                                   "and a blank card; our reader drops the V card",
}


def _folders():
    for folder in oracle_cases(ORACLE):
        reason = NOT_YET.get(folder.name)
        marks = [pytest.mark.xfail(strict=True, reason=reason)] if reason else []
        yield pytest.param(folder, marks=marks, id=folder.name)


@pytest.mark.parametrize("folder", list(_folders()))
def test_check_reports_the_fortran_aborts(folder, capsys):
    require_shared(ORACLE)
    expected = _fortran_aborts((folder / "datcom.out").read_text(errors="replace"))
    status = main(["check", str(folder / "input.dcm"), "--dialect", "usaf"])
    out = capsys.readouterr().out
    got = [line.split("would be aborted by DATCOM: ", 1)[1].strip()
           for line in out.splitlines() if "would be aborted by DATCOM: " in line]
    assert got == expected
    if expected:
        assert status == 2


def test_check_names_the_missing_flight_conditions(capsys):
    deck = require_shared(ORACLE / "jentron__wing01") / "input.dcm"
    assert main(["check", str(deck), "--dialect", "usaf"]) == 2
    out = capsys.readouterr().out
    assert f"{deck}:1:1: error: case 1 would be aborted by DATCOM: " \
           "ERROR-FLIGHT CONDITIONS NOT PRESENT-MISSING NAME*FLTCON*" in out
    assert out.rstrip().endswith("case(s) 1 would not run")
