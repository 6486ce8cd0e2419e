"""The deck language, card by card, on small decks written here.

Sources: the Digital DATCOM User's Manual (AFFDL-TR-79-3032 Vol. I, section
3: namelist input, control cards) and the Fortran's reading routines it
documents (lkampoli/DATCOM ``DIGITAL/datcom.f``: ``CONERR``, ``TESTOR``,
``CCARD``, ``INPUT``, ``INPUTC``, ``NAMER``, ``CONV``).  Unit conversions
are exact definitions (1 ft = 12 in = 0.3048 m).
"""

from __future__ import annotations

import math

import pytest

from datcom_py.errors import DeckError
from parsers.dcm import check_deck, read_deck
from parsers.dcm.validate import CODES

FLT = " $FLTCON NMACH=1.0,MACH(1)=0.6,NALPHA=3.0,ALSCHD(1)=0.0,2.0,4.0$"


def one(text: str, **kw):
    deck = read_deck(text, **kw)
    assert len(deck.cases) == 1
    return deck, deck.cases[0]


def codes(deck) -> list[str]:
    """The reader's own error codes (the case checks of parsers.dcm.validate
    left out: these decks are fragments, not whole cases)."""
    return [e.code for e in deck.errors if e.code not in CODES]


# ------------------------------------------------------------------ values

def test_indexed_fill_fills_consecutive_elements_unlike_f90nml():
    """``X(k)=v1,v2,...`` fills X(k), X(k+1), ... (User's Manual, namelist
    rules; the Fortran's NAMER).  Regression: f90nml 1.5 reads
    ``&body x(2)=1.,2.,3. /`` as x(2)=1.0 and drops 2.0 and 3.0 with a
    warning ("Value 2.0 is not assigned to any variable"), which is why the
    deck reader has its own grammar."""
    _, case = one(" $BODY NX=4.0,X(2)=1.,2.,3.$\n")
    x = case.get("BODY", "X")
    assert math.isnan(x[0]) and x[1:] == (1.0, 2.0, 3.0)
    assert case.get("BODY", "NX") == 4 and isinstance(case.get("BODY", "NX"), int)


def test_unindexed_array_fills_from_the_first_element():
    _, case = one(" $BODY X=0.0,1.5,3.0$\n")
    assert case.get("BODY", "X") == (0.0, 1.5, 3.0)


def test_values_continue_on_the_next_card():
    _, case = one(" $FLTCON NALPHA=4.0,ALSCHD(1)=-2.0,0.0,\n   2.0,4.0,\n   NMACH=1.0$\n")
    assert case.get("FLTCON", "ALSCHD") == (-2.0, 0.0, 2.0, 4.0)
    assert case.get("FLTCON", "NMACH") == 1


def test_logicals_e_notation_and_repeat_counts():
    _, case = one(" $SYNTHS VERTUP=.FALSE.,XCG=1.5E+01$\n $OPTINS ROUGFC=0.25E-3$\n"
                  " $BODY R(1)=3*0.5$\n")
    assert case.get("SYNTHS", "VERTUP") is False
    assert case.get("SYNTHS", "XCG") == 15.0
    assert case.get("OPTINS", "ROUGFC") == 0.25e-3
    assert case.get("BODY", "R") == (0.5, 0.5, 0.5)


def test_repeated_blocks_of_one_namelist_merge():
    _, case = one(" $BODY NX=3.0,X(1)=0.0,1.0,2.0$\n $BODY X(2)=1.5,R(1)=0.1$\n")
    assert case.get("BODY", "X") == (0.0, 1.5, 2.0)
    assert case.get("BODY", "R") == (0.1,)
    assert case.get("BODY", "NX") == 3


def test_only_columns_1_to_80_are_read():
    card = " $OPTINS SREF=2.0,CBARR=3.0$"
    deck, case = one(card.ljust(80) + "BLREF=99.0\n")
    assert dict(case.namelists["OPTINS"]) == {"SREF": 2.0, "CBARR": 3.0}
    assert deck.errors == ()


# ------------------------------------------------------------------ units

@pytest.mark.parametrize("dim, length_ft, area_ft2", [
    ("FT", 24.0, 144.0), ("IN", 2.0, 1.0), ("M", 24.0 / 0.3048, 144.0 / 0.3048 ** 2),
    ("CM", 24.0 / 30.48, 144.0 / 30.48 ** 2)])
def test_dim_converts_lengths_and_areas_to_feet(dim, length_ft, area_ft2):
    """Exact definitions: 1 ft = 12 in = 0.3048 m = 30.48 cm."""
    _, case = one(f"DIM {dim}\n $OPTINS SREF=144.0,CBARR=24.0$\n $BODY X(1)=24.0$\n"
                  " $WGPLNF SAVSI=45.0,CHRDR=24.0$\n")
    assert case.dim == dim
    assert case.get("OPTINS", "CBARR") == pytest.approx(length_ft, rel=1e-12)
    assert case.get("OPTINS", "SREF") == pytest.approx(area_ft2, rel=1e-12)
    assert case.get("BODY", "X") == pytest.approx((length_ft,), rel=1e-12)
    assert case.get("WGPLNF", "CHRDR") == pytest.approx(length_ft, rel=1e-12)
    assert case.get("WGPLNF", "SAVSI") == 45.0  # angles are never converted


def test_dim_and_deriv_stay_in_force_over_later_cases():
    deck = read_deck("DIM IN\nDERIV RAD\n" + FLT + "\nNEXT CASE\n" + FLT + "\n")
    assert [(c.dim, c.deriv) for c in deck.cases] == [("IN", "RAD"), ("IN", "RAD")]


# ------------------------------------------------------------ cases, SAVE

def test_save_carries_data_into_the_next_case_only():
    deck = read_deck(FLT + "\n $OPTINS SREF=2.0$\nNACA-W-4-0012\nSAVE\nNEXT CASE\n"
                     " $OPTINS CBARR=3.0$\nNEXT CASE\n $OPTINS BLREF=4.0$\n")
    first, second, third = deck.cases
    assert first.save and not second.save
    assert dict(second.namelists["OPTINS"]) == {"SREF": 2.0, "CBARR": 3.0}
    assert second.has("FLTCON") and [s.designation for s in second.sections] == ["0012"]
    assert dict(third.namelists) == {"OPTINS": {"BLREF": 4.0}} and third.sections == ()


def test_final_case_without_next_case_runs_and_trailing_next_case_adds_none():
    assert len(read_deck(FLT + "\n").cases) == 1
    assert len(read_deck(FLT + "\nNEXT CASE\n").cases) == 1
    # after a SAVE case the Fortran runs one more case from the saved data
    assert len(read_deck(FLT + "\nSAVE\nNEXT CASE\n").cases) == 2


def test_control_cards_set_their_fields():
    deck, case = one("CASEID MY WING\nDAMP\nTRIM\nBUILD\nPART\nPLOT\nNAMELIST\n"
                     "DUMP CASE\nPRINT EXTRAP\n" + FLT + "\n")
    assert case.caseid == "MY WING"
    assert (case.damp, case.trim, case.build, case.part, case.plot, case.namelist_card) == \
        (True,) * 6
    assert case.dump == ("CASE",) and deck.errors == () and case.print_extrap


def test_control_cards_hold_for_their_case_only():
    deck = read_deck("DAMP\nPART\nCASEID ONE\n" + FLT + "\nNEXT CASE\n" + FLT + "\n")
    assert [(c.damp, c.part, c.caseid) for c in deck.cases] == [
        (True, True, "ONE"), (False, False, "")]


@pytest.mark.parametrize("card, component, series, designation", [
    ("NACA-W-4-0012", "W", "4", "0012"), ("NACA W 4 0012", "W", "4", "0012"),
    ("NACA-H-6-65A004", "H", "6", "65A004"), ("NACA V 5 23014", "V", "5", "23014"),
    ("NACA-F-6-63-210", "F", "6", "63-210"),
    ("NACA-W-S-4-45.0-2.0-50.0", "W", "S", "4-45.0-2.0-50.0")])
def test_naca_section_cards_in_all_spellings(card, component, series, designation):
    deck, case = one(FLT + "\n" + card + "\n")
    (section,) = case.sections
    assert (section.component, section.series, section.designation) == \
        (component, series, designation)
    assert section.line == 2 and deck.errors == ()


def test_naca_card_with_a_bad_surface_letter_is_flagged():
    deck, _ = one(FLT + "\nNACA-X-4-0012\n")
    assert codes(deck) == ["section-card"]


# --------------------------------------------------------------- dialects

def test_usaf_star_card_is_an_illegal_control_card_and_the_case_is_not_run():
    deck, case = one("* a comment\n" + FLT + "\n", dialect="usaf")
    assert codes(deck) == ["control-card"] and not case.runnable
    assert "datcomplus" in deck.errors[0].message


def test_datcomplus_accepts_comments_tabs_and_bang_comments():
    text = "* a comment\n" + FLT + "\n $OPTINS\tSREF=2.0 ! reference area\n  CBARR=1.0$\n"
    deck, case = one(text, dialect="datcomplus")
    assert deck.errors == () and case.runnable
    assert dict(case.namelists["OPTINS"]) == {"SREF": 2.0, "CBARR": 1.0}
    assert len(case.cards) == 3  # the comment card is not a card


def test_auto_dialect_detects_and_says_which():
    assert read_deck(FLT + "\n").dialect == "usaf"
    assert read_deck("* c\n" + FLT + "\n").dialect == "datcomplus"
    with pytest.raises(ValueError, match="usaf"):
        read_deck(FLT, dialect="fortran77")


def test_usaf_tab_in_column_1_is_an_illegal_control_card():
    deck, case = one(" $FLTCON NMACH=1.0,\n\tMACH(1)=0.6$\n", dialect="usaf")
    assert codes(deck) == ["control-card"] and not case.runnable


def test_usaf_namelist_in_column_1_is_an_error():
    deck, case = one("$OPTINS SREF=1.0$\n" + FLT + "\n", dialect="usaf")
    assert codes(deck) == ["control-card"] and not case.runnable


def test_usaf_space_before_comma_is_flagged_but_the_case_runs():
    deck, case = one(" $BODY NX=2.0, X(1)=1.0 ,2.0, R(1)=0.0,0.5$\n", dialect="usaf")
    assert [e.code for e in deck.errors] == ["F"] and case.runnable
    assert case.get("BODY", "X") == (1.0, 2.0)


def test_blank_card_after_a_namelist_only_warns():
    deck, case = one(FLT + "\n\n $OPTINS SREF=1.0$\n")
    assert deck.errors == () and [w.code for w in deck.warnings] == ["blank-card"]
    assert case.runnable and deck.warnings[0].line == 2


def test_missing_termination_is_added_as_the_fortran_does():
    deck, case = one(" $OPTINS SREF=1.0,\n $BODY X(1)=1.0$\n")
    assert [w.code for w in deck.warnings] == ["termination"]
    assert case.cards == (" $OPTINS SREF=1.0,", " $END", " $BODY X(1)=1.0$")
    assert case.get("OPTINS", "SREF") == 1.0


# ------------------------------------------------------------ error classes

@pytest.mark.parametrize("card, code, column", [
    (" $OPTINS SERF=1.0$", "A", 10),          # unknown variable
    (" $OPTINS SREF 1.0$", "B", 15),          # missing =
    (" $OPTINS SREF(2)=1.0$", "C", 14),       # index on a scalar
    (" $OPTINS SREF=1.0,2.0$", "D", 19),      # several values for a scalar
    (" $BODY X(20)=1.0,2.0$", "E", 18),       # more values than X(20) holds
    (" $OPTINS SREF=1.0.0$", "F", 15),        # syntax
])
def test_input_check_classes_a_to_f(card, code, column):
    deck, case = one(card + "\n")
    (error,) = [e for e in deck.errors if e.code not in CODES]
    assert (error.code, error.line, error.column) == (code, 1, column)
    assert error.namelist in ("OPTINS", "BODY") and error.card == card
    assert not case.runnable  # the Fortran's namelist reader stops on these


def test_unknown_variable_suggests_the_nearest_name_and_renders_with_a_caret():
    deck = read_deck(" $WGPLNF CHRDR=1.0,DHDAHI=0.0$\n", file="w.dcm")
    (error,) = [e for e in deck.errors if e.code not in CODES]
    assert error.suggestion == "DHDADI" and error.variable == "DHDAHI"
    text = error.render()
    assert text.startswith("w.dcm:1:20: error [A]:") and "did you mean DHDADI?" in text
    assert text.splitlines()[-1] == "    " + " " * 19 + "^"


def test_unknown_namelist_name_skips_the_case():
    deck, case = one(" $WINGPL CHRDR=1.0$\n" + FLT + "\n")
    assert codes(deck) == ["namelist"] and not case.runnable
    assert case.has("FLTCON") and not case.has("WINGPL")


def test_all_errors_of_a_deck_are_collected_and_other_cases_still_come_out():
    deck = read_deck(" $OPTINS SERF=1.0$\nNEXT CASE\n" + FLT + "\nNEXT CASE\n"
                     " $BODY X(1)=1.0 2.0$\n")
    assert codes(deck) == ["A", "F"]
    assert [c.runnable for c in deck.cases] == [False, True, False]
    assert all(isinstance(e, DeckError) for e in check_deck(" $OPTINS SERF=1.0$\n"))


def test_read_deck_accepts_a_path(tmp_path):
    path = tmp_path / "wing.dcm"
    path.write_text(FLT + "\n")
    deck = read_deck(path)
    assert deck.file == str(path) and deck.cases[0].get("FLTCON", "NALPHA") == 3


def test_dump_card_names_are_checked_against_the_fortran_array_list():
    deck, case = one("DUMP WB,IOM\nDUMP NOSUCH FLC\n" + FLT + "\n")
    assert codes(deck) == ["dump"] and deck.errors[0].column == 6
    assert case.dump == ("WB", "IOM", "FLC") and case.runnable
    assert one("DUMP ALL\n" + FLT + "\n")[1].dump == ("ALL",)


def test_namelist_beyond_column_2_is_ignored_by_usaf_and_read_by_datcomplus():
    text = "   $OPTINS SREF=1.0,SERF=2.0$\n" + FLT + "\n"
    deck, case = one(text, dialect="usaf")
    assert codes(deck) == ["no-namelist"] and not case.has("OPTINS")
    deck, case = one(text, dialect="datcomplus")
    assert case.get("OPTINS", "SREF") == 1.0
    assert [(e.code, e.column) for e in deck.errors] == [("A", 21)]  # columns as written


def test_text_after_the_closing_dollar_is_flagged_as_ignored():
    deck, case = one(" $OPTINS SREF=1.0$ $BODY X(1)=1.0$\n $OPTINS CBARR=2.0 $END\n")
    assert [(w.code, w.line, w.column) for w in deck.warnings] == [("after-end", 1, 19)]
    assert not case.has("BODY") and case.get("OPTINS", "CBARR") == 2.0


def test_unterminated_namelist_at_next_case_and_at_the_end_warns():
    deck = read_deck(" $OPTINS SREF=1.0,\nNEXT CASE\n $BODY NX=2.0, X(1)=0.0,1.0, R(1)=0.0,0.5,\n")
    assert [(w.code, w.line) for w in deck.warnings] == [("termination", 2),
                                                          ("termination", 3)]
    assert deck.errors == () and [c.runnable for c in deck.cases] == [True, True]
    assert deck.cases[0].get("OPTINS", "SREF") == 1.0


@pytest.mark.parametrize("card, code, severity, fatal", [
    (" $SYNTHS VERTUP=T$", "F", "error", True),        # the Fortran's TOLOG needs a point
    (" $SYNTHS VERTUP=.T.$", "F", "warning", False),   # read, but its checker objects
    (" $OPTINS SREF=ABC$", "F", "error", True),
    (" $OPTINS SREF=1.0E$", "F", "error", True),
])
def test_constants_that_are_not_of_the_variable_type(card, code, severity, fatal):
    deck = read_deck(card + "\n" + FLT + "\n")
    (problem,) = deck.errors + deck.warnings
    assert (problem.code, problem.severity, problem.column) == (code, severity, 17 if
                                                                 "VERTUP" in card else 15)
    assert deck.cases[0].runnable is not fatal


def test_changing_dim_in_a_save_case_warns_as_the_fortran_does():
    """INPUTC: "THIS IS A SAVE CASE AND THE DIMENSION SYSTEM HAS BEEN CHANGED"."""
    deck = read_deck("DIM IN\n $OPTINS CBARR=12.0$\nSAVE\nNEXT CASE\nDIM FT\n" + FLT + "\n")
    assert [(w.code, w.line) for w in deck.warnings] == [("dim-change", 5)]
    assert deck.cases[1].get("OPTINS", "CBARR") == 12.0  # now read as feet


def test_names_sharing_one_storage_are_filed_under_one_name():
    """XNAM1/XNAM5 (LOCn tables) and INPUT's EQUIVALENCE: ALPHA is ALSCHD,
    CM0 is CMO, ALPHA0 is ALPHAO; the later assignment wins."""
    _, case = one(" $FLTCON ALPHA(1)=1.0,2.0,ALSCHD(2)=5.0$\n $WGSCHR CM0=-0.1,ALPHA0=-2.0$\n")
    assert dict(case.namelists["FLTCON"]) == {"ALSCHD": (1.0, 5.0)}
    assert dict(case.namelists["WGSCHR"]) == {"CMO": -0.1, "ALPHAO": -2.0}
