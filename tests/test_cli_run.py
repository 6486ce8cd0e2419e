"""``datcom-py deck.dcm``: writes datcom.out beside the deck (or -o PATH)
atomically, keeps going past a failing case, and exits with the status of
the contract in ``datcom_py.cli.run.EXIT_STATUS`` (tests/test_cli_status.py
asserts each status). Decks from ``shared/oracle*`` copied into tmp_path."""

from __future__ import annotations

import os
import re
import shutil

import pytest

from datcom_py.cli import main
from datcom_py.cli import run as run_module
from tests.support import ORACLE_GEN, require_shared, usaf_example


@pytest.fixture
def body_deck(tmp_path):
    src = require_shared(ORACLE_GEN / "gen_body_001") / "input.dcm"
    deck = tmp_path / "body.dcm"
    shutil.copyfile(src, deck)
    return deck


def test_run_writes_the_report_beside_the_deck(body_deck, capsys):
    assert main([str(body_deck)]) == 0
    report = body_deck.with_name("datcom.out").read_text()
    assert report.startswith(" THIS SOFTWARE AND ANY ACCOMPANYING DOCUMENTATION\n")
    assert "DATCOM BODY ALONE CONFIGURATION" in report
    assert report.rstrip().endswith("1 END OF JOB.")
    assert sorted(p.name for p in body_deck.parent.iterdir()) == ["body.dcm", "datcom.out"]
    mask = os.umask(0)
    os.umask(mask)
    assert body_deck.with_name("datcom.out").stat().st_mode & 0o777 == 0o666 & ~mask


def test_output_option_and_run_subcommand(body_deck, tmp_path):
    target = tmp_path / "out" / "report.txt"
    target.parent.mkdir()
    assert main(["run", str(body_deck), "-o", str(target), "--methods", "classical"]) == 0
    assert "END OF JOB" in target.read_text()
    assert not body_deck.with_name("datcom.out").exists()


def test_output_into_a_folder_that_does_not_exist_yet(body_deck, tmp_path):
    target = tmp_path / "new" / "deeper" / "datcom.out"
    assert main([str(body_deck), "-o", str(target)]) == 0
    assert target.read_text().rstrip().endswith("1 END OF JOB.")
    assert [p.name for p in target.parent.iterdir()] == ["datcom.out"]  # no temp file left


def test_output_under_a_file_is_reported_not_raised(body_deck, tmp_path, capsys):
    blocker = tmp_path / "plain_file"
    blocker.write_text("x\n")
    assert main([str(body_deck), "-o", str(blocker / "datcom.out")]) == 3
    assert "cannot write" in capsys.readouterr().err
    assert blocker.read_text() == "x\n"


def test_failed_run_keeps_the_old_report_and_leaves_no_temp_file(body_deck, monkeypatch, capsys):
    old = body_deck.with_name("datcom.out")
    old.write_text("previous report\n")

    def broken(deck, results):
        raise RuntimeError("writer failed half way")

    import datcom_py.report as report
    monkeypatch.setattr(report, "format_report", broken)
    assert main([str(body_deck)]) == 4  # a bug of the writer: an internal error
    err = capsys.readouterr().err
    assert "internal error while formatting the report: RuntimeError: writer failed half way" in err
    assert "Traceback" not in err
    assert old.read_text() == "previous report\n"
    assert sorted(p.name for p in body_deck.parent.iterdir()) == ["body.dcm", "datcom.out"]


def test_interrupted_write_removes_its_temporary_file(tmp_path, monkeypatch):
    target = tmp_path / "datcom.out"
    target.write_text("old\n")
    monkeypatch.setattr(os, "replace", lambda *a: (_ for _ in ()).throw(OSError("disk full")))
    with pytest.raises(OSError):
        run_module.write_atomically(target, "new\n")
    assert target.read_text() == "old\n"
    assert [p.name for p in tmp_path.iterdir()] == ["datcom.out"]


def test_a_bad_case_does_not_stop_the_others(tmp_path, capsys):
    # a body with one station (no body: the geometry refuses it) between
    # two good body cases
    parts = [require_shared(ORACLE_GEN / name).joinpath("input.dcm").read_text().rstrip("\n")
             for name in ("gen_body_001", "gen_body_004", "gen_body_004")]
    parts[1] = re.sub(r"NX=\d+\.0", "NX=1.0", parts[1])
    for n, part in enumerate(parts):
        if not part.endswith("NEXT CASE"):
            parts[n] = part + "\nNEXT CASE"
    deck = tmp_path / "mixed.dcm"
    deck.write_text("\n".join(parts) + "\n")
    assert main([str(deck)]) == 2  # refused for its input: NX=1 is no body
    # the deck boundary refuses NX=1 (parsers.dcm.validate), at its card
    report = deck.with_name("datcom.out").read_text()
    assert report.count(" ERROR(S),THIS CASE NOT RUN") == 1
    assert report.count("CHARACTERISTICS AT ANGLE OF ATTACK") == 4  # 3 Machs + 1 Mach
    assert report.index("THIS CASE NOT RUN") < report.rindex("CHARACTERISTICS AT ANGLE")
    err = capsys.readouterr().err
    line = 1 + parts[0].count("\n") + 1 + parts[1].splitlines().index(
        next(ln for ln in parts[1].splitlines() if "NX=1.0" in ln))
    assert f"{deck}:{line}:11: error [count]: NX = 1: a body needs at least two stations" in err


def test_datcom_example_1_runs_every_case(tmp_path):
    deck = tmp_path / "ex1.dcm"
    shutil.copyfile(usaf_example(1) / "input.dcm", deck)
    assert main([str(deck)]) == 0
    report = deck.with_name("datcom.out").read_text()
    assert report.count("CHARACTERISTICS AT ANGLE OF ATTACK") == 6


def test_deck_errors_go_to_stderr_compiler_style(tmp_path, capsys):
    deck = tmp_path / "bad.dcm"
    text = require_shared(ORACLE_GEN / "gen_body_001").joinpath("input.dcm").read_text()
    deck.write_text(text.replace("$OPTINS SREF", "$OPTINS SREFF"))
    main([str(deck)])
    err = capsys.readouterr().err
    assert f"{deck}:" in err and "SREFF" in err


def test_unknown_method_set_is_a_usage_error(body_deck, capsys):
    assert main([str(body_deck), "--methods", "improved"]) == 2
    assert "valid: classical" in capsys.readouterr().err
    assert not body_deck.with_name("datcom.out").exists()


def test_missing_deck_cannot_be_read_and_writes_nothing(tmp_path, capsys):
    assert main([str(tmp_path / "absent.dcm")]) == 3
    assert "absent.dcm" in capsys.readouterr().err
    assert list(tmp_path.iterdir()) == []


def test_wing_alone_deck_prints_its_section_and_wing_pages(tmp_path, capsys):
    # gen_wing_001 (M 0.28) runs; gen_wing_006 (M 0.62 > STMACH) runs the
    # transonic wing methods: its static page and the transonic auxiliary
    # page (every column of both computed), the data fairing page named in
    # a warning
    for name, pages in (("gen_wing_001", 1), ("gen_wing_006", 2)):
        deck = tmp_path / name / "wing.dcm"
        deck.parent.mkdir()
        shutil.copyfile(require_shared(ORACLE_GEN / name) / "input.dcm", deck)
        assert main([str(deck)]) == (0 if pages == 1 else 1)  # a page not printed is marked
        report = deck.with_name("datcom.out").read_text()
        assert report.count("WING ALONE CONFIGURATION") == pages
        assert report.count("WING SECTION DEFINITION") == 1
        assert report.count("DATCOM-PY ERROR") == 0
        warnings = [ln for ln in capsys.readouterr().err.splitlines() if "warning:" in ln]
        assert warnings == ([] if pages == 1 else [w for w in warnings if "DATA FAIRING PAGE NOT PRINTED" in w])
        assert len(warnings) == pages - 1
