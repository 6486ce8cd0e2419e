"""Stability derivatives taken from DATCOM results: a Fortran ``datcom.out``
with a DYNAMIC DERIVATIVES page (oracle pydatcom__Navion__nocomments: DAMP,
DERIV RAD, DIM FT), a report without DAMP (lkampoli__ex2), a deck through
the engine, and hand-built Results for the unit rules."""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest

from datcom_py.cli import main
from datcom_py.results import Block, CaseResult, Cell, Flag, Page, Results
from datcom_py.stability import analysis, datcom_results as dr
from datcom_py.stability import weight_functions as wfm
from tests.support import FIXTURES, ORACLE, require_shared, usaf_example

NAVION = ORACLE / "pydatcom__Navion__nocomments"
MASS = FIXTURES / "stability" / "navion_mass.toml"


def read_report(path):
    out = pytest.importorskip("parsers.out", reason="parsers.out (datcom.out reader) not on this branch")
    require_shared(path)
    return out.read_report(path)


def printed_rows(path, header: str) -> dict[str, list[str]]:
    """Rows of the first table under ``header`` in a datcom.out, split on
    white space (blank cells vanish), keyed by the alpha text."""
    lines = path.read_text(encoding="latin-1").splitlines()
    start = next(i for i, line in enumerate(lines) if header in line)
    rows = {}
    for line in lines[start + 2:]:
        tokens = line[1:].split()
        if not tokens:
            if rows:
                break
            continue
        rows[tokens[0]] = tokens[1:]
    return rows


def test_navion_report_derivatives_come_from_the_right_columns():
    """At alpha = 2 deg (a printed row) every derivative equals the report's
    text: static row '2.0' = CD CL CM CN CA XCP CLA CMA CLB (CYB, CNB print on
    the first row only), dynamic row '2.00' = CLAD CMAD CLP CYP CNP CNR CLR
    (CLQ, CMQ on the first row). DERIV RAD: no conversion."""
    results = read_report(NAVION / "datcom.out")
    mass = dataclasses.replace(dr.load_mass(MASS), alpha_deg=2.0)
    taken = dr.take_derivatives(results, mass)
    static = printed_rows(NAVION / "datcom.out", "0 ALPHA     CD       CL       CM")
    dynamic = printed_rows(NAVION / "datcom.out", "ALPHA       CLQ          CMQ")
    row, first = static["2.0"], static["-2.0"]
    expect = dict(CD=row[0], CL=row[1], CLA=row[6], CMA=row[7], CLB=row[8], CYB=first[8], CNB=first[9])
    drow, dfirst = dynamic["2.00"], dynamic["-2.00"]
    expect.update(CLQ=dfirst[0], CMQ=dfirst[1], CLAD=drow[0], CMAD=drow[1], CLP=drow[2], CYP=drow[3],
                  CNP=drow[4], CNR=drow[5], CLR=drow[6])
    assert set(expect) == set(dr.REQUIRED)
    for name, text in expect.items():
        assert taken.values[name] == float(text), name
    # CD_alpha: central difference of the printed CD at 1 and 4 deg around 2 deg
    cd = {a: float(static[a][0]) for a in ("1.0", "2.0", "4.0")}
    h1, h2 = np.radians(1.0), np.radians(2.0)
    slope = (cd["2.0"] - cd["1.0"]) / h1 * h2 / (h1 + h2) + (cd["4.0"] - cd["2.0"]) / h2 * h1 / (h1 + h2)
    assert taken.values["CD_alpha"] == pytest.approx(slope, rel=1e-12)


def test_navion_report_flight_condition_and_trim():
    """rho = P/(R T) from the printed 1967.6 lb/ft^2 and 511.57 R equals the
    standard atmosphere at 2000 ft, 0.0022409 slug/ft^3 (US 1976 table, 5
    digits: 2e-4 relative with the 5 printed digits of P); the trim alpha
    makes the interpolated CL equal W/(qbar S)."""
    results = read_report(NAVION / "datcom.out")
    mass = dr.load_mass(MASS)
    taken = dr.take_derivatives(results, mass)
    assert taken.flight.density == pytest.approx(0.0022409, rel=2e-4)
    assert taken.flight.airspeed == 175.17
    cl_trim = 2750.0 / (taken.flight.qbar * 184.0)
    assert taken.values["CL"] == pytest.approx(cl_trim, rel=1e-12)
    assert 0.0 < taken.alpha_deg < 1.0  # printed CL 0.341 at 0 deg, 0.442 at 1 deg


def test_navion_report_modes_are_physical():
    """Modes of the DATCOM Navion (derivatives of the Fortran report, Nelson's
    mass): each checked against its classical approximation (Nelson 1998
    §4.4, §5.x), which it must approach when the modes are well separated:
    roll root ~ Lp (single-DOF, within 3 %: the approximation neglects beta
    and r coupling, 0.1 % for Nelson's own Navion); short-period frequency
    ~ sqrt(Za Mq / u0 - Ma) (2-DOF, within 5 %); phugoid a lightly damped
    pair an order of magnitude slower. DATCOM prints CNB < 0 for this deck
    (directionally unstable): the 2-DOF Dutch-roll approximation then has a
    real positive root, which the full model reproduces within 10 %, and
    both verdicts are unstable."""
    results = read_report(NAVION / "datcom.out")
    mass = dr.load_mass(MASS)
    case = dr.stability_case(dr.take_derivatives(results, mass), mass)
    result = analysis.analyse(case)
    assert set(result.modes) == {"short_period", "phugoid", "dutch_roll", "roll", "spiral"}
    v = case.flight.airspeed
    lon, lat = case.longitudinal_dimensional(), case.lateral_dimensional()
    roll = result.modes["roll"].roots[0].real
    assert roll == pytest.approx(lat.lp, rel=0.03)
    za, ma = lon.zw * v, lon.mw * v
    sp = result.modes["short_period"].natural_frequency
    assert sp == pytest.approx(np.sqrt(za * lon.mq / v - ma), rel=0.05)
    ph = result.modes["phugoid"]
    assert ph.roots[0].imag != 0.0 and 0.0 < ph.damping_ratio < 0.2
    assert ph.natural_frequency < sp / 10.0
    assert result.verdicts["longitudinal"][0] == wfm.STABLE == result.verdicts["longitudinal"][2]
    assert case.lateral.cn_beta < 0.0
    b = -(lat.ybeta / v + lat.nr)
    c = (lat.ybeta * lat.nr - lat.nbeta * lat.yr + v * lat.nbeta) / v
    approx = (-b + np.sqrt(b * b - 4 * c)) / 2.0
    largest = max(r.real for m in result.modes.values() for r in m.roots)
    assert approx > 0.0 and largest == pytest.approx(approx, rel=0.10)
    assert result.verdicts["lateral"][0] == wfm.UNSTABLE == result.verdicts["lateral"][2]


def test_report_without_damp_names_every_dynamic_derivative():
    """lkampoli__ex2 (wing alone, no DAMP card): the static page is there,
    the nine dynamic derivatives are missing, each named with the DAMP card."""
    results = read_report(usaf_example(2) / "datcom.out")
    mass = dataclasses.replace(dr.load_mass(MASS), case=1, mach=0.6)
    with pytest.raises(dr.MissingDerivatives) as err:
        dr.take_derivatives(results, mass)
    assert [m[0] for m in err.value.missing] == list(dr.DYNAMIC)
    text = str(err.value)
    assert all(f"  {name}: no dynamic-derivative page; provided by the DAMP control card" in text
               for name in dr.DYNAMIC)


def test_cli_report_input_with_mass_file(capsys):
    require_shared(NAVION / "datcom.out")
    pytest.importorskip("parsers.out", reason="parsers.out (datcom.out reader) not on this branch")
    assert main(["stability", str(NAVION / "datcom.out"), "--mass", str(MASS)]) == 0
    out = capsys.readouterr().out
    for word in ("short_period", "phugoid", "dutch_roll", "roll", "spiral", "agree", "alpha = 0.928"):
        assert word in out
    assert "DISAGREE" not in out
    used = next(line for line in out.splitlines() if "derivatives used (per rad)" in line)
    assert all(f" {name} = " in used for name in dr.REQUIRED + ("CD_alpha",))
    assert " CYB = -0.2613," in used  # printed on the first alpha row: taken as printed


def test_cli_deck_with_damp_through_the_engine(capsys):
    """The Navion deck (DAMP, DERIV RAD) through parsers.dcm and the engine.
    While the engine cannot compute this wing-body-tail configuration, the
    command exits 2 naming all 16 derivatives, each with the deck card or
    namelist that provides it, and the engine's reason; once it can, the
    modes are printed."""
    require_shared(NAVION / "input.dcm")
    pytest.importorskip("parsers.dcm", reason="parsers.dcm (deck reader) not on this branch")
    engine = pytest.importorskip("datcom_py.engine", reason="engine not on this branch")
    from parsers.dcm import read_deck

    computed = engine.run_deck(read_deck(NAVION / "input.dcm"))
    has_static = any(p.kind == "static" for c in computed.cases for p in c.pages)
    code = main(["stability", str(NAVION / "input.dcm"), "--mass", str(MASS)])
    captured = capsys.readouterr()
    if not has_static:
        assert code == 2
        for name in dr.REQUIRED:
            assert f"  {name}: " in captured.err and dr.PROVIDERS[name] in captured.err
        assert all(e in captured.err for c in computed.cases for e in c.errors)
    else:
        assert code in (0, 2)
        assert ("short_period" in captured.out) if code == 0 else ("missing" in captured.err)


def _page(kind, columns, rows, note):
    cells = [tuple(Cell.parse(t) if t else Cell.marker(Flag.BLANK) for t in r) for r in rows]
    return Page(kind=kind, configuration="WING-BODY CONFIGURATION", notes=[note],
                condition={"MACH": Cell.number(0.2), "VELOCITY": Cell.number(200.0),
                           "PRESSURE": Cell.number(2116.2), "TEMPERATURE": Cell.number(518.67)},
                reference={"SREF": Cell.number(100.0), "CBARR": Cell.number(5.0),
                           "BLREF": Cell.number(20.0)},
                blocks=[Block("t", columns, cells)])


def test_per_degree_pages_are_converted_and_na_is_named():
    """A page printed PER DEGREE: angle and rate derivatives times 180/pi
    (CLA 0.1 /deg -> 5.7296 /rad); a CMQ printed NA at the selected alpha is
    named as missing with what was printed; a missing dynamic column too."""
    static = _page("static", ("ALPHA", "CD", "CL", "CLA", "CMA", "CYB", "CNB", "CLB"),
                   [("0.0", "0.02", "0.2", "0.1", "-0.01", "-0.005", "0.001", "-0.002"),
                    ("4.0", "0.03", "0.6", "0.1", "-0.01", "", "", "-0.002")],
                   "DERIVATIVE (PER DEGREE)")
    dynamic = _page("dynamic", ("ALPHA", "CLQ", "CMQ", "CLAD", "CMAD", "CLP", "CYP", "CNP", "CNR"),
                    [("0.0", "0.1", "NA", "0.02", "-0.1", "-0.008", "-0.001", "-0.0005", "-0.002"),
                     ("4.0", "", "NA", "0.02", "-0.1", "-0.008", "-0.001", "-0.0005", "-0.002")],
                    "DYNAMIC DERIVATIVES (PER DEGREE)")
    results = Results(cases=[CaseResult(index=1, pages=[static, dynamic])])
    mass = dataclasses.replace(dr.load_mass(MASS), alpha_deg=2.0)
    with pytest.raises(dr.MissingDerivatives) as err:
        dr.take_derivatives(results, mass)
    assert [(m[0], m[1]) for m in err.value.missing] == [
        ("CMQ", "printed 'NA' at alpha 0 deg"), ("CLR", "no CLR column on the dynamic page")]
    dynamic.blocks[0] = Block("t", dynamic.blocks[0].columns + ("CLR",),
                              [r[:2] + (Cell.parse("-0.2"),) + r[3:] + (Cell.parse("0.001"),)
                               for r in dynamic.blocks[0].rows])
    taken = dr.take_derivatives(results, mass)
    assert taken.values["CLA"] == pytest.approx(0.1 * 180.0 / np.pi, rel=1e-12)
    assert taken.values["CMQ"] == pytest.approx(-0.2 * 180.0 / np.pi, rel=1e-12)
    assert taken.values["CL"] == pytest.approx(0.4, rel=1e-12)  # no conversion, interpolated
    assert taken.values["CYB"] == pytest.approx(-0.005 * 180.0 / np.pi, rel=1e-12)
