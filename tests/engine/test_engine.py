"""Engine orchestration: method-set names, configuration naming, per-case
failure isolation, the Fortran's print-time XCP rule and DERIV RAD."""

from __future__ import annotations

from dataclasses import replace

import numpy as np
import pytest

from datcom_py.engine import (RAD, check_methods, configuration, fortran_xcp, lifting_surfaces,
                              run_case, run_deck, static_block)
from datcom_py.errors import UnsupportedConfiguration
from datcom_py.model import Case, Deck
from datcom_py.results import Cell, Flag
from parsers.dcm import read_deck
from tests.report.oracle_pages import oracle_deck_and_results
from tests.support import ORACLE, ORACLE_GEN, require_shared, usaf_example


def test_unknown_method_set_lists_the_valid_ones():
    assert check_methods("classical") == "classical"
    with pytest.raises(ValueError, match="valid: classical"):
        check_methods("improved")
    with pytest.raises(ValueError):
        run_deck(Deck(), methods="nonsense")


@pytest.mark.parametrize("namelists, expected", [
    ({"BODY"}, "BODY ALONE"), ({"WGPLNF"}, "WING ALONE"), ({"BODY", "WGPLNF"}, "WING-BODY"),
    ({"BODY", "WGPLNF", "HTPLNF"}, "WING-BODY-HORIZONTAL TAIL"),
    ({"BODY", "WGPLNF", "HTPLNF", "VTPLNF"}, "WING-BODY-VERTICAL TAIL-HORIZONTAL TAIL"),
    ({"BODY", "VTPLNF"}, "BODY-VERTICAL TAIL"),
])
def test_configuration_follows_the_namelists_as_datcom_names_it(namelists, expected):
    # names as the Fortran's HEADR prints them (FORMATs 1280-1660)
    case = Case(index=1, namelists={n: {} for n in namelists | {"FLTCON"}})
    assert configuration(case) == expected


@pytest.mark.parametrize("namelists, expected", [
    ({"BODY"}, 0), ({"BODY", "WGPLNF"}, 1), ({"BODY", "HTPLNF", "VTPLNF"}, 1),
    ({"BODY", "WGPLNF", "HTPLNF", "VTPLNF"}, 2),
])
def test_lifting_surfaces_counts_wing_and_horizontal_tail(namelists, expected):
    # body.body_alone's transonic interpolation runs once per WGPLNF/HTPLNF
    # (Fortran TRSONI/TRSONJ); a vertical tail does not count
    assert lifting_surfaces(Case(index=1, namelists={n: {} for n in namelists})) == expected


def test_a_configuration_without_methods_raises_for_that_case_only():
    # a wing-body-canard deck (Example Problem 4 case 1): no engine path for the canard yet
    folder = usaf_example(4)
    deck = read_deck(folder.joinpath("input.dcm").read_text(), file="ex4.dcm")
    with pytest.raises(UnsupportedConfiguration):
        run_case(deck.cases[0])
    body = read_deck(usaf_example(1).joinpath("input.dcm").read_text(), file="ex1.dcm")
    mixed = Deck(cases=(deck.cases[0], body.cases[0]), cards=deck.cards)
    results = run_deck(mixed)
    assert results.cases[0].errors and not results.cases[0].pages
    assert not results.cases[1].errors and results.cases[1].pages[0].kind == "static"


def test_datcom_example_1_case_3_xcp_switches_to_cma_over_cla():
    # Fortran INTERM: CM, CN are NDM at M=0.9, so XCP = CMA/CLA = 0.995
    folder = usaf_example(1)
    _, results = oracle_deck_and_results(folder)
    block = results.cases[2].pages[0].block("static")
    col = {name: block.column(name) for name in ("CM", "CN", "CMA", "CLA", "XCP")}
    ours = fortran_xcp(col["CM"], col["CN"], col["CMA"], col["CLA"])
    assert ours[0].value == pytest.approx(col["XCP"][0].value, abs=1e-3)
    assert [c.flag for c in ours[1:]] == [c.flag for c in col["XCP"][1:]]  # blanks


def test_xcp_of_a_zero_normal_force_overflows_like_the_fortran():
    one, zero = Cell.number(1.0), Cell.number(0.0)
    assert fortran_xcp([zero], [zero], [one], [one])[0].value == 1e20
    assert fortran_xcp([Cell.number(0.5)], [Cell.number(2.0)], [one], [one])[0].value == 0.25


def test_deriv_rad_converts_only_the_derivative_columns():
    alpha = np.array([0.0, 2.0])
    ones = (np.ones(2), np.zeros(2, dtype=int))
    columns = {name: ones for name in ("CD", "CL", "CM", "CN", "CA", "CLA", "CMA", "CYB", "CNB", "CLB")}
    deg = static_block(columns, alpha, np.array([True, True]), "DEG")
    rad = static_block(columns, alpha, np.array([True, True]), "RAD")
    for name in ("CLA", "CMA", "CYB", "CNB", "CLB"):
        assert rad.column(name)[0].value == pytest.approx(RAD * deg.column(name)[0].value)
    for name in ("CD", "CL", "CM"):
        assert rad.column(name)[1].value == deg.column(name)[1].value


def test_missing_alpha_rows_key_prints_ndm():
    alpha = np.array([0.0, 1e-30])
    columns = {"CL": (np.zeros(2), np.array([0, int(Flag.NDM)]))}
    block = static_block(columns, alpha, np.array([True, False]), "DEG")
    assert block.column("ALPHA")[1].flag is Flag.NDM
    assert block.column("CL")[1].flag is Flag.NDM
    assert block.column("CD")[0].flag is Flag.NDM  # column the method did not give


@pytest.mark.parametrize("name", ["jentron__wing01", "th12345__OpenDatcom_for005"])
def test_missing_namelists_abort_the_case_with_the_fortran_messages(name):
    # MAJERR's lines, then the abort note, printed before INPUT DIMENSIONS
    folder = require_shared(ORACLE / name)
    deck = read_deck(folder.joinpath("input.dcm").read_text(), file="x.dcm", dialect="usaf")
    result = run_deck(deck).cases[0]
    assert result.errors and result.errors[0].startswith("case aborted by the DATCOM input check")
    notes = result.pages[0].notes
    report = folder.joinpath("datcom.out").read_text().split("\n")
    start = report.index(notes[0])
    assert report[start:start + len(notes)] == notes
    assert report[start + len(notes)].startswith("0 INPUT DIMENSIONS ARE IN")


@pytest.mark.parametrize("namelist, expected", [
    ("LARWB", "LOW ASPECT RATIO WING-BODY"), ("TRNJET", "TRANSVERSE-JET CONTROL"),
    ("HYPEFF", "HYPERSONIC FLAP")])
def test_special_analyses_are_named_by_their_namelist(namelist, expected):
    # the USAF example problems 9-11 (arktools__sprob cases 21-23)
    case = Case(index=1, namelists={"FLTCON": {}, namelist: {}, "OPTINS": {}})
    assert configuration(case) == expected
    with pytest.raises(UnsupportedConfiguration, match=expected):
        run_case(Case(index=1, namelists={"FLTCON": {"MACH": (0.2,), "RNNUB": (1e6,)},
                                          namelist: {}}))


def test_build_with_a_body_alone_prints_the_body_page():
    # CHECK sets the body print flag for a lone body with or without BUILD
    folder = require_shared(ORACLE_GEN / "gen_body_004")
    deck = read_deck(folder.joinpath("input.dcm").read_text(), file="b.dcm")
    plain = run_case(deck.cases[0])
    built = run_case(replace(deck.cases[0], build=True))
    assert [p.kind for p in built.pages] == [p.kind for p in plain.pages]
    assert built.pages[0].block("static").rows == plain.pages[0].block("static").rows


def test_flap_inside_the_body_notes_match_every_fortran_report():
    # CHECK's "FLAP INBOARD SPAN ... INSIDE THE BODY" lines, in deck units,
    # over the corpus (danalex__for005 left out: the Fortran crashed on it
    # before reaching its flap case, INDEX.tsv status CRASH)
    from tests.support import oracle_cases
    require_shared()
    crashed = {line.split("\t")[0] for line in ORACLE.joinpath("INDEX.tsv").read_text().splitlines()
               if "\tCRASH\t" in line}
    seen = 0
    for folder in oracle_cases(ORACLE) + oracle_cases(ORACLE_GEN):
        if folder.name in crashed:
            continue
        ref = [l for l in folder.joinpath("datcom.out").read_text(errors="replace").split("\n")
               if "SPANI" in l]
        deck = read_deck(folder.joinpath("input.dcm").read_text(errors="replace"),
                         file="x.dcm", dialect="usaf")
        ours = [p.notes for c in run_deck(deck).cases for p in c.pages if p.kind == "input-check"]
        assert [l for notes in ours for l in notes if "SPANI" in l] == ref, folder.name
        seen += len(ref)
    assert seen >= 20
