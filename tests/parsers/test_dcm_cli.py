"""``datcom-py check``: compiler-style errors, the dialect used, exit status.

Sources: ``shared/oracle/lkampoli__ex4`` (the Fortran flags class F on card
17, "1.84 ,": its CONERR page), ``lkampoli__ex1`` (clean), and a deck written
here.
"""

from __future__ import annotations

from datcom_py.cli import main
from tests.support import usaf_example


def test_check_prints_each_error_compiler_style_and_exits_2(capsys):
    deck = usaf_example(4) / "input.dcm"
    assert main(["check", str(deck), "--dialect", "usaf"]) == 2
    out = capsys.readouterr().out
    assert f"{deck}:17:26: error [F]:" in out
    assert "           7.21,  4.72,  1.84 , 0.0," in out
    assert out.rstrip().splitlines()[-1].startswith(f"{deck}: dialect usaf; 2 case(s); 1 error(s)")


def test_check_of_a_clean_deck_exits_0_and_names_the_dialect(capsys):
    deck = usaf_example(1) / "input.dcm"
    assert main(["check", str(deck)]) == 0
    # one warning: NALPHA = 11 with ten angles (the Fortran computes the
    # eleventh at 1E-30 deg and prints NDM there), said once for the four cases
    out = capsys.readouterr().out
    assert "dialect usaf; 4 case(s); 0 error(s), 1 warning(s)" in out
    assert f"{deck}:1:46: warning [count]: NALPHA = 11 but ALSCHD gives 10 value(s)" in out


def test_check_dialects_on_a_comment_card_deck(tmp_path, capsys):
    deck = tmp_path / "c.dcm"
    deck.write_text("* comment card\n $OPTINS SREF=1.0$\n $FLTCON NMACH=1.0, MACH(1)=0.2$\n"
                    " $SYNTHS XCG=0.0$\n")
    assert main(["check", str(deck), "--dialect", "usaf"]) == 2
    out = capsys.readouterr().out
    assert "2:1" not in out and f"{deck}:1:1: error [control-card]" in out
    assert "case(s) 1 would not run" in out
    assert main(["check", str(deck)]) == 0
    assert "dialect datcomplus" in capsys.readouterr().out


def test_check_warnings_alone_exit_0(tmp_path, capsys):
    deck = tmp_path / "w.dcm"
    deck.write_text(" $OPTINS SREF=1.0$\n\n $BODY NX=2.0, X(1)=0.0,1.0, R(1)=0.0,0.5$\n"
                    " $FLTCON NMACH=1.0, MACH(1)=0.2, NALPHA=2.0, ALSCHD(1)=0.0, 2.0$\n"
                    " $SYNTHS XCG=0.0$\n")
    assert main(["check", str(deck)]) == 0
    assert f"{deck}:2:1: warning [blank-card]" in capsys.readouterr().out


def test_check_of_a_missing_file_exits_3(tmp_path, capsys):
    assert main(["check", str(tmp_path / "none.dcm")]) == 3
    assert "cannot be read" in capsys.readouterr().err
