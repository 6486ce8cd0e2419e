"""The exit-status contract of ``datcom-py DECK`` (datcom_py.cli.run.EXIT_STATUS,
decided in the project's contract notes), each status with a real deck:
``fixtures/dcm/body_ogive.dcm`` (a body alone at three Mach numbers) and
decks made from it and from ``fixtures/dcm/vtail/vtail_001.dcm`` in tmp_path.
Also: the summary line, ``-q``, no traceback on Ctrl-C, SIGTERM or a bug."""

from __future__ import annotations

import os
import re
from pathlib import Path
import signal
import subprocess
import sys

import numpy as np
import pytest

import datcom_py.engine as engine
import datcom_py.engine.body as engine_body  # where the body-alone pages call body_point
from datcom_py.cli import main
from datcom_py.cli import run as run_module
from datcom_py.errors import DatcomError, NoMethod, UnsupportedConfiguration

ROOT = Path(__file__).resolve().parents[1]
BODY = ROOT / "fixtures" / "dcm" / "body_ogive.dcm"
VTAIL = ROOT / "fixtures" / "dcm" / "vtail" / "vtail_001.dcm"
BODY_ID = "BODY 001 OGIVE NOSE, NO BOATTAIL, NX=20"
VTAIL_ID = "VTAIL 001 TYPE 1 NACA 0012 SWEPT 35 LE"


def _vtail_case(mach: str) -> str:
    """The first case of vtail_001 (a vertical tail alone at M 0.2, 0.4) at ``mach``."""
    first = VTAIL.read_text().split("NEXT CASE")[0]
    return first.replace("MACH(1)=0.2, 0.4", f"MACH(1)={mach}") + "NEXT CASE\n"


def _deck(tmp_path, text: str, name: str = "deck.dcm") -> Path:
    path = tmp_path / name
    path.write_text(text)
    return path


def _err_lines(capsys) -> list[str]:
    return capsys.readouterr().err.splitlines()


def _pages(report: str) -> int:
    return report.count("CHARACTERISTICS AT ANGLE OF ATTACK AND IN SIDESLIP")


def test_status_0_every_page_computed_and_the_summary_is_the_last_line(tmp_path, capsys):
    target = tmp_path / "datcom.out"
    assert main([str(BODY), "-o", str(target)]) == 0
    report = target.read_text()
    assert _pages(report) == 3  # NMACH=3: one static page per Mach number
    assert _err_lines(capsys) == [
        f"datcom-py: wrote {target}: 1 of 1 case run, 3 pages computed, 0 pages marked, 0 errors"]


def test_quiet_prints_no_summary(tmp_path, capsys):
    assert main([str(BODY), "-o", str(tmp_path / "datcom.out"), "-q"]) == 0
    assert capsys.readouterr().err == ""


def test_status_1_a_case_without_method_is_marked_and_the_others_run(tmp_path, capsys):
    # case 2: a vertical tail alone at M 2.0 and 2.5 (no supersonic vertical
    # tail method yet: UnsupportedConfiguration, a NoMethod)
    deck = _deck(tmp_path, BODY.read_text() + _vtail_case("2.0, 2.5"))
    assert main([str(deck)]) == 1
    report = deck.with_name("datcom.out").read_text()
    assert _pages(report) == 3
    assert "DATCOM-PY ERROR *** THIS CASE WAS NOT COMPUTED" in report
    err = _err_lines(capsys)
    assert err[0] == (f"{deck}: case 2 ({VTAIL_ID}): not computed: MACH 2.000: supersonic vertical tail methods "
                      "are not implemented yet; MACH 2.500: supersonic vertical tail methods are "
                      "not implemented yet")
    assert err[-1] == (f"datcom-py: wrote {deck.with_name('datcom.out')}: 2 of 2 cases run, "
                       "3 pages computed, 1 page marked, 0 errors")


def test_status_1_a_value_that_is_not_finite_is_marked_and_named(tmp_path, capsys, monkeypatch):
    # The deck boundary refuses the inputs known to give a non-finite value
    # (duplicate angles: tests/parsers/test_dcm_validate.py), so a method
    # returning one is simulated: the body's CLA made NaN at every angle.
    computed = engine.body_point

    def nan_lift_slope(*args, **kwargs):
        result = computed(*args, **kwargs)
        values, flags = result.columns["CLA"]
        result.columns["CLA"] = (np.full_like(values, np.nan), flags)
        return result

    monkeypatch.setattr(engine_body, "body_point", nan_lift_slope)
    deck = _deck(tmp_path, BODY.read_text())
    assert main([str(deck)]) == 1
    report = deck.with_name("datcom.out").read_text()
    tokens = re.findall(r"[-+]?\b(?:nan|inf|infinity)\b", report, re.IGNORECASE)
    assert tokens and set(tokens) == {"NaN"}  # gfortran's NaN, never a Python-formatted value
    err = _err_lines(capsys)
    for mach in ("0.380", "0.590", "0.600"):
        assert (f"{deck}: case 1 ({BODY_ID}): warning: static page BODY ALONE at MACH {mach}: "
                "CLA not finite (marked, not printed as a number)") in err
    assert err[-1].endswith("1 of 1 case run, 0 pages computed, 3 pages marked, 0 errors")


def test_duplicate_angles_are_refused_at_the_deck_boundary(tmp_path, capsys):
    # ALSCHD with -4.0 twice gave NaN derivatives (a zero alpha step); now
    # the case is refused for its input and nothing is computed for it
    deck = _deck(tmp_path, BODY.read_text().replace("-4.0, -3.0, -2.0", "-4.0, -4.0, -2.0"))
    assert main([str(deck)]) == 2
    assert "NaN" not in deck.with_name("datcom.out").read_text()


def test_status_2_an_input_error_is_named_and_the_report_written(tmp_path, capsys):
    deck = _deck(tmp_path, BODY.read_text().replace("$OPTINS SREF=", "$OPTINS SREFF="))
    assert main([str(deck)]) == 2
    err = _err_lines(capsys)
    assert err[0].startswith(f"{deck}:6:10: error [A]: unknown variable name SREFF")
    assert err[-1].endswith("0 of 1 case run, 0 pages computed, 0 pages marked, 1 error")
    assert deck.with_name("datcom.out").read_text().rstrip().endswith("1 END OF JOB.")


def test_status_2_an_input_refused_by_the_engine_beside_a_case_that_runs(tmp_path, capsys):
    # a body of one station (NX=1): the geometry refuses it (CaseInputError)
    bad = BODY.read_text().replace("NX=20.0", "NX=1.0")
    deck = _deck(tmp_path, bad + BODY.read_text())
    assert main([str(deck)]) == 2
    err = _err_lines(capsys)
    assert any(line.startswith(f"{deck}:8:11: error [count]: NX = 1: a body needs at least two stations")
               for line in err)
    assert err[-1].endswith("1 of 2 cases run, 3 pages computed, 0 pages marked, 1 error")


@pytest.mark.parametrize("content", [b"", b"   \n\n", b"\x7fELF\x02\x01\x01\x00" * 64],
                         ids=["empty", "blank", "binary"])
def test_status_3_not_a_deck_writes_nothing_and_keeps_the_old_report(tmp_path, capsys, content):
    deck = tmp_path / "deck.dcm"
    deck.write_bytes(content)
    old = tmp_path / "datcom.out"
    old.write_text("previous report\n")
    assert main([str(deck)]) == 3
    assert old.read_text() == "previous report\n"
    assert sorted(p.name for p in tmp_path.iterdir()) == ["datcom.out", "deck.dcm"]
    assert _err_lines(capsys)[-1] == ("datcom-py: nothing written: 0 of 0 cases run, 0 pages computed, "
                                      "0 pages marked, 1 error")


def test_status_3_a_folder_is_not_a_deck(tmp_path, capsys):
    assert main([str(tmp_path), "-o", str(tmp_path / "datcom.out")]) == 3
    err = _err_lines(capsys)
    assert err[0] == f"datcom-py: {tmp_path} is a folder, not a deck file"
    assert list(tmp_path.iterdir()) == []


def test_status_3_a_report_that_cannot_be_written_keeps_the_old_one(tmp_path, monkeypatch, capsys):
    target = tmp_path / "datcom.out"
    target.write_text("previous report\n")

    def full(*args):
        raise OSError(28, "No space left on device")

    monkeypatch.setattr(os, "replace", full)
    assert main([str(BODY), "-o", str(target)]) == 3
    assert target.read_text() == "previous report\n"
    assert [p.name for p in tmp_path.iterdir()] == ["datcom.out"]  # no temporary file left
    err = _err_lines(capsys)
    assert err[-2] == f"datcom-py: cannot write {target}: No space left on device"
    assert err[-1].startswith("datcom-py: nothing written: 1 of 1 case run")


def _zero_division(*args, **kwargs):
    return 1 / 0


def test_status_4_an_internal_error_names_the_case_and_the_others_run(tmp_path, monkeypatch, capsys):
    monkeypatch.setattr(engine, "STRICT", False)  # record the bug instead of raising it
    monkeypatch.setattr(engine_body, "body_point", _zero_division)
    deck = _deck(tmp_path, BODY.read_text() + _vtail_case("0.2, 0.4"))
    assert main([str(deck)]) == 4
    report = deck.with_name("datcom.out").read_text()
    assert report.count("VERTICAL TAIL CONFIGURATION") == 2  # case 2 ran at both Mach numbers
    assert report.count("VERTICAL TAIL SECTION DEFINITION") == 1  # and printed its section page
    assert "0    internal error (a bug in datcom-py): ZeroDivisionError: division by zero" in report
    err = capsys.readouterr().err
    assert f"{deck}: internal error in case 1 ({BODY_ID}): ZeroDivisionError: division by zero" in err
    assert "Traceback" not in err and "DATCOM_PY_DEBUG=1 prints its traceback" in err
    assert err.splitlines()[-1].endswith("1 of 2 cases run, 3 pages computed, 0 pages marked, 1 error")
    monkeypatch.setenv("DATCOM_PY_DEBUG", "1")  # then the case's traceback is printed
    assert main([str(deck)]) == 4
    err = capsys.readouterr().err
    assert "Traceback" in err and "_zero_division" in err


def test_strict_mode_raises_the_bug_and_records_it_otherwise(monkeypatch):
    from parsers.dcm import read_deck

    monkeypatch.setattr(engine_body, "body_point", _zero_division)
    deck = read_deck(BODY)
    with pytest.raises(ZeroDivisionError):
        engine.run_deck(deck, strict=True)
    case = engine.run_deck(deck, strict=False).cases[0]
    assert (case.internal_error.type, case.internal_error.message) == ("ZeroDivisionError", "division by zero")
    assert "_zero_division" in case.internal_error.traceback and case.errors == []


def test_no_method_names_what_why_and_the_handbook_section():
    error = NoMethod("CLB", "no method for a cranked wing", "5.1.2.1")
    assert str(error) == "CLB: no method for a cranked wing (DATCOM section 5.1.2.1)"
    assert (error.what, error.reason, error.section) == ("CLB", "no method for a cranked wing", "5.1.2.1")
    assert issubclass(UnsupportedConfiguration, NoMethod) and issubclass(NoMethod, DatcomError)
    assert str(UnsupportedConfiguration("as given")) == "as given"


def test_ctrl_c_returns_130_without_traceback_and_keeps_the_old_report(tmp_path, monkeypatch, capsys):
    target = tmp_path / "datcom.out"
    target.write_text("previous report\n")

    def interrupted(fd):
        raise KeyboardInterrupt

    monkeypatch.setattr(os, "fsync", interrupted)  # while the temporary report is written
    assert main([str(BODY), "-o", str(target)]) == 130
    err = capsys.readouterr().err
    assert err.splitlines()[-1] == "datcom-py: interrupted" and "Traceback" not in err
    assert target.read_text() == "previous report\n"
    assert [p.name for p in tmp_path.iterdir()] == ["datcom.out"]


def test_an_unexpected_exception_in_a_command_is_one_line_and_status_4(monkeypatch, capsys):
    def broken(args):
        raise TypeError("something no deck should cause")

    monkeypatch.setattr(run_module, "run", broken)
    assert main([str(BODY)]) == 4
    err = capsys.readouterr().err
    assert err.splitlines()[0] == "datcom-py: internal error: TypeError: something no deck should cause"
    assert "DATCOM_PY_DEBUG=1" in err and "Traceback" not in err
    monkeypatch.setenv("DATCOM_PY_DEBUG", "1")
    assert main([str(BODY)]) == 4
    assert "Traceback" in capsys.readouterr().err


def test_help_documents_the_exit_status(capsys):
    with pytest.raises(SystemExit):
        main(["run", "--help"])
    out = capsys.readouterr().out
    for status in ("0    every case ran", "1    the report was written", "2    input errors",
                   "3    the deck could not be read", "4    internal error", "130  interrupted"):
        assert status in out


SLOW_WRITE = """
import os, sys, time
from datcom_py.cli import main
real_fsync = os.fsync
def slow_fsync(fd):  # the temporary report exists: say so, then take long
    print("writing", flush=True)
    time.sleep(60)
    real_fsync(fd)
os.fsync = slow_fsync
sys.exit(main(sys.argv[1:]))
"""


def test_sigterm_while_writing_removes_the_temporary_file(tmp_path):
    target = tmp_path / "datcom.out"
    target.write_text("previous report\n")
    process = subprocess.Popen([sys.executable, "-c", SLOW_WRITE, str(BODY), "-o", str(target)],
                               stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, cwd=ROOT)
    try:
        assert process.stdout.readline() == "writing\n"
        assert any(p.name.endswith(".tmp") for p in tmp_path.iterdir())
        process.send_signal(signal.SIGTERM)
        _, err = process.communicate(timeout=30)
    finally:
        if process.poll() is None:
            process.kill()
    assert process.returncode == 130
    assert err.splitlines()[-1] == "datcom-py: terminated" and "Traceback" not in err
    assert target.read_text() == "previous report\n"
    assert [p.name for p in tmp_path.iterdir()] == ["datcom.out"]
