"""Body-alone pages of the Fortran's reports vs ours, under the parity rule
of DESIGN.md §5 (|ours-ref| <= max(0.5 % |ref|, one unit in the last
printed digit); NDM, blank and ****** cells must be the same in ours)."""

from __future__ import annotations

import math

import pytest

from datcom_py.errors import UnsupportedConfiguration
from datcom_py.geometry.body import BodyGeometry
from datcom_py.methods.classical.body import body_alone
from datcom_py.results import Flag
from tests.methods.test_body_literals import read_deck_with_literals
from tests.methods.test_body_pages import (
    alpha_of,
    compare_page,
    read_body_pages,
)
from parsers.dcm import read_deck
from tests.support import ORACLE, ORACLE_GEN, require_shared, usaf_example

TARGET = 0.99  # share of the page's values within tolerance


def static_reynolds_scale(case) -> float:
    """Observed: for a DIM M deck that gives altitudes (no RNNUB), the
    Fortran's static body page (CD, CA, and through CL the slopes) matches
    only with the printed Reynolds number (per metre) read as per foot and
    converted once more, x 1/0.3048^2, while its PART page drags match the
    printed value converted once (see test_datcom_dim_m_part_page_*). The
    body method is checked on every column with that figure; the engine's
    flow decides which Reynolds number each page gets."""
    if case.dim == "M" and case.get("FLTCON", "RNNUB") is None:
        return 1.0 / 0.3048 ** 2
    return 1.0


def _surfaces(case) -> int:
    return ("WGPLNF" in case.namelists) + ("HTPLNF" in case.namelists)


def _page_results(folder, reynolds_scale: float | None = None):
    """(page, our BodyAlone or None when the method is missing) per page.

    Cases come from parsers.dcm.read_deck (DIM applied, SAVE carried), each
    real keeping its deck text (the hypersonic method's REAL*4 stations);
    the flight condition is the page's own (Mach, printed Reynolds number per
    unit length, converted to 1/ft), so decks that give altitudes need no
    atmosphere here."""
    require_shared(folder)
    cases = read_deck_with_literals(folder / "input.dcm").cases
    out = []
    for page in read_body_pages(folder / "datcom.out"):
        named = [c for c in cases if c.caseid.strip() == page.caseid.strip()]
        case = (named or list(cases))[-1]
        machs = list(case.get("FLTCON", "MACH"))
        k = next(i for i, m in enumerate(machs) if abs(m - page.mach) < 6e-4)
        scale = static_reynolds_scale(case) if reynolds_scale is None else reynolds_scale
        per_ft = page.reynolds * (0.3048 if case.dim == "M" else 1.0) * scale
        body = BodyGeometry.from_namelist(case.namelists["BODY"])
        try:
            result = body_alone(
                body, mach=machs[k], reynolds_per_ft=per_ft,
                alpha_deg=[alpha_of(r["ALPHA"]) for r in page.rows],
                sref=case.get("OPTINS", "SREF"), cbarr=case.get("OPTINS", "CBARR"),
                blref=case.get("OPTINS", "BLREF"), xcg=case.get("SYNTHS", "XCG", 0.0),
                zcg=case.get("SYNTHS", "ZCG", 0.0),
                hypersonic=bool(case.get("FLTCON", "HYPERS", False)),
                lifting_surfaces=_surfaces(case))
        except UnsupportedConfiguration:
            result = None
        out.append((page, result))
    return out


def _check(folder, mach_pages, reynolds_scale: float | None = None):
    """Every page listed (Mach, or (caseid prefix, Mach)) reaches the target."""
    results = _page_results(folder, reynolds_scale)
    for wanted in mach_pages:
        prefix, mach = wanted if isinstance(wanted, tuple) else ("", wanted)
        hits = [(p, r) for p, r in results
                if abs(p.mach - mach) < 1e-4 and p.caseid.startswith(prefix)]
        assert hits, f"no body-alone page at Mach {mach} in {folder.name}"
        for page, result in hits:
            assert result is not None, f"{folder.name} M={mach}: method missing"
            matched, total, misses = compare_page(page, result)
            assert matched / total >= TARGET, (
                f"{folder.name} M={mach}: {matched}/{total} matched; first misses: {misses[:5]}")


@pytest.mark.parametrize("name, machs", [
    ("gen_body_001", [0.38, 0.59, 0.60]),
    ("gen_body_002", [0.26]),
    ("gen_body_003", [0.31]),
    ("gen_body_004", [0.33]),
    ("gen_body_005", [0.59]),
    ("gen_body_007", [0.32]),
])
def test_generated_body_decks_subsonic(name, machs):
    _check(ORACLE_GEN / name, machs)


@pytest.mark.parametrize("name, machs", [
    ("gen_body_002", [0.64]),
    ("gen_body_003", [0.75]),
    ("gen_body_005", [0.64, 0.66]),
    ("gen_body_007", [0.63]),
])
def test_generated_body_decks_transonic(name, machs):
    _check(ORACLE_GEN / name, machs)


def test_datcom_example_1_case_3_transonic_page():
    _check(usaf_example(1), [("ASYMMETRIC (CAMBERED) BODY SOLUTION, EXAMPLE PROBLEM 1, CASE 3", 0.9)])


def test_datcom_example_1_case_1_axisymmetric_body():
    _check(usaf_example(1), [("APPROXIMATE AXISYMMETRIC", 0.6)])


def test_datcom_example_3_body_alone_page_subsonic():
    _check(usaf_example(3), [0.6])


def test_datcom_example_1_case_1_intermediate_quantities():
    """BD() of the Fortran's DUMP CASE for example 1 case 1 (oracle-dump):
    k2-k1 BD(9), eta BD(76), friction/base/zero-lift drag BD(59..61),
    Cf BD(92), wetted area BD(93), x0 BD(7); printed to 6 digits, so one
    unit in the 6th digit (the Fortran runs in single precision)."""
    folder = usaf_example(1)
    case = read_deck(folder / "input.dcm").cases[0]
    body = BodyGeometry.from_namelist(case.namelists["BODY"])
    r = body_alone(body, mach=0.6, reynolds_per_ft=4.28e6, alpha_deg=[0.0, 4.0],
                   sref=8.85, cbarr=2.48, blref=4.28, xcg=4.14, zcg=-0.2)
    d, p = r.details, r.properties
    assert d["K2_K1"] == pytest.approx(8.43444e-01, rel=1e-5)
    assert d["ETA"] == pytest.approx(6.21916e-01, rel=1e-5)
    assert d["X0"] == pytest.approx(5.66530, rel=1e-5)
    assert d["CF"] == pytest.approx(2.48495e-03, rel=2e-5)
    assert p["FRICTION DRAG"][0] == pytest.approx(7.12853e-03, rel=2e-5)
    assert p["BASE DRAG"][0] == pytest.approx(1.36774e-02, rel=2e-5)
    assert p["ZERO LIFT DRAG"][0] == pytest.approx(2.08059e-02, rel=2e-5)
    assert p["WETTED AREA"][0] == pytest.approx(1.83698e+01, rel=1e-5)
    assert r.columns["CLA"][0][0] == pytest.approx(3.43321e-03, rel=2e-5)
    assert r.columns["CMA"][0][0] == pytest.approx(3.41517e-03, rel=2e-5)
    assert math.isclose(r.columns["CM"][0][1], 1.36607e-02, rel_tol=2e-5)


def test_datcom_example_1_case_2_cambered_body():
    _check(usaf_example(1), [("ASYMMETRIC (CAMBERED) BODY SOLUTION, EXAMPLE PROBLEM 1, CASE 2", 0.6)])


@pytest.mark.parametrize("mach", [1.4, 2.5])
def test_datcom_example_1_case_3_supersonic_pages(mach):
    _check(usaf_example(1), [("ASYMMETRIC (CAMBERED) BODY SOLUTION, EXAMPLE PROBLEM 1, CASE 3", mach)])


def test_datcom_example_1_case_4_hypersonic_page():
    """Every cell, XCP at alpha = 0 and on the NDM row included: there the
    Fortran's CN and CM are single-precision residues (printed -0.000,
    -0.0000) whose ratio is the moment arm of the one station x = 2.59
    whose slope angle is a negative residue, (4.14 - 2.59)/2.48 = 0.625
    (see body_hypersonic's ERRATA)."""
    folder = usaf_example(1)
    (page, result), = [(p, r) for p, r in _page_results(folder) if p.caseid.startswith("HYPERSONIC")]
    matched, total, misses = compare_page(page, result)
    assert (matched, misses) == (total, [])
    xcp = result.columns["XCP"][0]
    assert xcp[3] == pytest.approx((4.14 - 2.59) / 2.48, rel=1e-4)
    assert result.columns["CN"][0][3] < 0.0 and result.columns["CM"][0][3] < 0.0


@pytest.mark.parametrize("name, xcp", [("lkampoli__exwin_EX1", 0.625), ("arktools__sprob", -0.441)])
def test_hypersonic_page_of_the_same_body_written_otherwise(name, xcp):
    """The same body in two other decks: exwin writes the stations as ex1
    ("2.590"), sprob as "2.59", so its residues sit on the last two
    stations instead, CM > 0 > CN and XCP = -0.441 at alpha = 0 (printed
    to 3 decimals: one unit). Every cell of the page."""
    folder = ORACLE / name
    (page, result), = [(p, r) for p, r in _page_results(folder) if p.caseid.startswith("HYPERSONIC")]
    matched, total, misses = compare_page(page, result)
    assert (matched, misses) == (total, [])
    zero = list(result.alpha_deg).index(0.0)
    assert result.columns["XCP"][0][zero] == pytest.approx(xcp, abs=1e-3)


def test_datcom_dim_m_cambered_body_katiakms():
    """A DIM M deck whose widest section is the first station (the
    Fortran's out-of-range read, reproduced) at Mach 0.047, DERIV RAD
    (Reynolds number: see ``static_reynolds_scale``)."""
    _check(ORACLE / "katiakms__for005", [0.047])


def test_datcom_dim_m_part_page_basic_body_properties_katiakms():
    """The PART page "BASIC BODY PROPERTIES" of the same deck, printed in
    m^2 (E10.4 / F-format digits): zero-lift, base and friction drag with
    the printed Reynolds number converted to 1/ft once."""
    folder = require_shared(ORACLE / "katiakms__for005")
    lines = (folder / "datcom.out").read_text().splitlines()
    at = next(i for i, line in enumerate(lines) if "BASIC BODY PROPERTIES" in line)
    wetted, _, _, base_area, cd0, cdb, cdf = lines[at + 3].split()[:7]
    case = read_deck(folder / "input.dcm").cases[0]
    body = BodyGeometry.from_namelist(case.namelists["BODY"])
    r = body_alone(body, mach=0.0466, reynolds_per_ft=9.5995e5 * 0.3048, alpha_deg=[0.0],
                   sref=case.get("OPTINS", "SREF"), cbarr=case.get("OPTINS", "CBARR"),
                   blref=case.get("OPTINS", "BLREF"), xcg=case.get("SYNTHS", "XCG"))
    p = r.properties
    m2 = 0.3048 ** 2
    assert p["WETTED AREA"][0] * m2 == pytest.approx(float(wetted), abs=0.0001e-1)
    assert p["BASE AREA"][0] * m2 == pytest.approx(float(base_area), abs=1e-4)
    for name, text in (("ZERO LIFT DRAG", cd0), ("BASE DRAG", cdb), ("FRICTION DRAG", cdf)):
        assert p[name][0] == pytest.approx(float(text), abs=float(text) * 1e-3), name
    assert p["PRESSURE DRAG"][1] == Flag.NA


def test_datcom_example_3_body_alone_page_supersonic_boattail():
    """Conical boattail at Mach 1.5: base pressure from Fig. 4.2.3.1-55."""
    _check(usaf_example(3), [1.5])


def test_three_variable_chart_reads_a_node_exactly():
    from datcom_py.methods.classical.body_tables import volume_value
    # Fig. 4.2.3.1-50 (ogive), M=2.0, d_base/d_max=0.4, l_b/d_1=2: -0.055 (DATA D4350)
    assert volume_value("fig4_2_3_1_50", 2.0, 0.4, 2.0) == -0.055


def test_datcom_example_3_body_alone_page_transonic_with_wing_and_tail():
    """Mach 0.8 with a wing and a horizontal tail: slopes interpolated
    between M 0.6 and 1.4 (twice, as TRSONI then TRSONJ do), CD0 from the
    transonic drag build-up (Figs. 4.2.3.1-24/26)."""
    _check(usaf_example(3), [0.8])


def _corpus_folders():
    folders = []
    for root in (ORACLE, ORACLE_GEN):
        if root.exists():
            for folder in sorted(root.iterdir()):
                out = folder / "datcom.out"
                if out.exists() and (folder / "input.dcm").exists() and read_body_pages(out):
                    folders.append(folder)
    return folders


def test_every_body_alone_page_of_the_corpus():
    """Every body-alone page of oracle/ and oracle-gen/ (the BODY ALONE
    pages of BUILD decks included): each page >= 99 % of its values."""
    require_shared(ORACLE)
    matched = total = pages = 0
    below = []
    for folder in _corpus_folders():
        for page, result in _page_results(folder):
            assert result is not None, f"{folder.name} M={page.mach}: method missing"
            m, t, misses = compare_page(page, result)
            matched, total, pages = matched + m, total + t, pages + 1
            if m / t < TARGET:
                below.append((folder.name, page.caseid, page.mach, m, t, misses[:3]))
    assert pages >= 50 and total > 6000
    assert not below, below
    assert matched / total >= TARGET


@pytest.mark.parametrize("folder, caseid, mach", [
    (usaf_example(1), "ASYMMETRIC (CAMBERED) BODY SOLUTION, EXAMPLE PROBLEM 1, CASE 3", 0.9),
    (ORACLE_GEN / "gen_body_002", "BODY 002 OGIVE NOSE, NO BOATTAIL, NX=9", 0.64),
])
def test_transonic_part_page_basic_body_properties(folder, caseid, mach):
    """Body-only transonic PART page: wetted and base area printed
    (E10.4 / F10.4), the drags NDM."""
    require_shared(folder)
    lines = (folder / "datcom.out").read_text().splitlines()
    at = next(i for i, line in enumerate(lines) if "BASIC BODY PROPERTIES" in line)
    fields = lines[at + 3].split()
    case = [c for c in read_deck(folder / "input.dcm").cases if c.caseid.strip() == caseid][-1]
    body = BodyGeometry.from_namelist(case.namelists["BODY"])
    r = body_alone(body, mach=mach, reynolds_per_ft=5e6, alpha_deg=[0.0],
                   sref=case.get("OPTINS", "SREF"), cbarr=case.get("OPTINS", "CBARR"),
                   blref=case.get("OPTINS", "BLREF"), xcg=case.get("SYNTHS", "XCG", 0.0))
    p = r.properties
    assert p["WETTED AREA"][0] == pytest.approx(float(fields[0]), rel=1e-4)
    assert p["BASE AREA"][0] == pytest.approx(float(fields[3]), abs=1e-4)
    assert fields[4:8] == ["NDM"] * 4
    assert [p[k][1] for k in ("ZERO LIFT DRAG", "BASE DRAG", "FRICTION DRAG", "PRESSURE DRAG")] == [Flag.NDM] * 4


