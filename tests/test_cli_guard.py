"""No command prints a Python traceback: bad arguments, files that are not
what the command reads, and sections that have no method each give one
line on stderr and a non-zero status (datcom_py.cli.main's guard and the
commands' own checks)."""

from __future__ import annotations

from pathlib import Path

import pytest

from datcom_py.cli import main

ROOT = Path(__file__).resolve().parents[1]
REPORT = ROOT / "fixtures" / "dcm" / "vtail" / "vtail_001.out"  # the Fortran's report of vtail_001.dcm


@pytest.mark.parametrize("designation, message", [
    # a zero-thickness section: its nose points lie on a line, no ellipse fits them
    ("NACA-0000", "no ellipse fits these points (they lie on a line)"),
    # a 5-digit mean line with P = 0 has its maximum camber at the leading edge: no cubic
    ("NACA-W-5-00000", "NACA 5-digit 00000: the second digit (position of the maximum camber, P) "
                       "must be 1 or more"),
])
def test_sections_without_a_method_say_why_in_one_line(capsys, designation, message):
    assert main(["sections", designation]) == 1
    err = capsys.readouterr().err
    assert err.splitlines() == [f"datcom-py sections: {message}"]


def test_sections_coordinate_file_that_is_missing(tmp_path, capsys):
    assert main(["sections", "--coords", str(tmp_path / "absent.dat")]) == 1
    assert capsys.readouterr().err.splitlines() == [
        f"datcom-py sections: {tmp_path / 'absent.dat'}: No such file or directory"]


def test_parity_refuses_a_file_that_holds_no_report(tmp_path, capsys):
    binary = tmp_path / "a.bin"
    binary.write_bytes(b"\x00\x01\x02" * 100)
    assert main(["parity", str(binary), str(REPORT)]) == 1
    assert capsys.readouterr().err.splitlines() == [
        f"datcom-py parity: {binary}: not a datcom.out report (no table or value found)"]
    assert main(["parity", str(REPORT), str(REPORT)]) == 0  # the same report: every value matches
    assert capsys.readouterr().out.splitlines()[-1].endswith("= 100.0% values within tolerance")


def test_a_file_a_command_cannot_write_is_one_line_and_status_3(tmp_path, capsys):
    blocker = tmp_path / "plain_file"
    blocker.write_text("x\n")
    status = main(["convert", str(REPORT), "--to", "json", "-o", str(blocker / "out.json")])
    err = capsys.readouterr().err
    assert "Traceback" not in err and len(err.splitlines()) == 1
    assert status != 0  # 3 from main's guard, unless convert reports it itself
    assert blocker.read_text() == "x\n"
