"""The stability result of a DIM M deck is the same from the engine (results
in feet) and from the Fortran report (results in metres): the units are
converted once, at the stability boundary (``datcom_results``), from each
``CaseResult.units`` to the mass file's.

Case: fixtures/dcm/damp/units_006.dcm (DIM M, DAMP) and its Fortran report
units_006.out, with fixtures/stability/units_006_mass.toml (SI units).
"""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest

from comparisons.parity import unit_of
from datcom_py.cli import main
from datcom_py.results import Cell, Flag
from datcom_py.stability import analysis, datcom_results as dr
from tests.support import FIXTURES

DECK = FIXTURES / "dcm" / "damp" / "units_006.dcm"
REPORT = FIXTURES / "dcm" / "damp" / "units_006.out"
MASS = FIXTURES / "stability" / "units_006_mass.toml"


def from_engine():
    from datcom_py.engine import run_deck
    from parsers.dcm import read_deck

    deck = read_deck(DECK)
    return run_deck(deck), {c.index: (c.deriv, c.dim) for c in deck.cases}


def from_report():
    from parsers.out import read_report

    return read_report(REPORT)


def metrics(results, mass, cards=None) -> np.ndarray:
    """Roots (real, |imag|) of the five modes, then n/alpha and CAP."""
    taken = dr.take_derivatives(results, mass, cards)
    result = analysis.analyse(dr.stability_case(taken, mass))
    values = []
    for name in ("short_period", "phugoid", "dutch_roll", "roll", "spiral"):
        root = result.modes[name].roots[0]
        values += [root.real, abs(root.imag)]
    return np.array(values + [result.n_alpha, result.cap])


def printed_uncertainty(results, mass) -> np.ndarray:
    """First-order bound of the metrics' change when every printed cell the
    result reads (flight condition, reference dimensions, the static and
    dynamic tables of the selected Mach) moves by its uncertainty: one unit
    of its last printed digit, or 0.5 % of it if larger (parity's rule,
    ``comparisons.parity``: half a unit for the Fortran's rounding, the rest
    for single-precision differences between the two programs). The bound
    is the sum over cells of |change| (each cell moved alone)."""
    base = metrics(results, mass)
    _, static, dynamic = dr.select_pages(results, mass)
    total = np.zeros_like(base)
    for page in (static, dynamic):
        for table in (page.condition, page.reference):
            for key, cell in list(table.items()):
                if cell.is_value and cell.text and key != "MACH":  # MACH selects the page
                    table[key] = _moved(cell)
                    total += np.abs(metrics(results, mass) - base)
                    table[key] = cell
        for block in page.blocks:
            for r, row in enumerate(list(block.rows)):
                for c, cell in enumerate(row):
                    if c == 0 or not cell.is_value or not cell.text:
                        continue  # the ALPHA key is exact
                    block.rows[r] = row[:c] + (_moved(cell),) + row[c + 1:]
                    total += np.abs(metrics(results, mass) - base)
                    block.rows[r] = row
    return total


def _moved(cell: Cell) -> Cell:
    step = max(unit_of(cell.text), 0.005 * abs(cell.value))
    return Cell(cell.value + step, Flag.VALUE, cell.text)


def test_results_carry_their_unit_system():
    """The engine's results are in feet (it converts DIM M on input); the
    report's are in metres, as the Fortran printed them."""
    ours, _ = from_engine()
    theirs = from_report()
    assert [c.units for c in ours.cases] == ["FT"]
    assert [c.units for c in theirs.cases] == ["M"]
    v_ft = next(p for p in ours.cases[0].pages if p.kind == "static").condition["VELOCITY"].value
    static = next(p for p in theirs.cases[0].pages if p.kind == "static")
    assert static.condition["VELOCITY"].text == "106.44"
    assert v_ft * 0.3048 == pytest.approx(106.44, abs=0.005)  # printed to 0.01 m/s


def test_units_006_stability_same_from_deck_and_from_report():
    """Flight and reference taken in the mass file's SI units from both
    routes: V = 106.44 m/s, rho = P/(R T) = 57752/(287.053 x 258.92) kg/m^3,
    S = 4.825 m^2 (the report's printed digits); then every mode root, n/alpha
    and CAP agree within the first-order effect of the report's printed
    digits (``printed_uncertainty``), and the levels and verdicts are equal.
    Before the fix the engine route used V = 349.2, rho = 0.00902, S = 51.94."""
    mass = dr.load_mass(MASS)
    ours, cards = from_engine()
    theirs = from_report()
    a = dr.take_derivatives(ours, mass, cards)
    b = dr.take_derivatives(theirs, mass)
    assert (a.units, a.source_units, b.source_units) == ("M", "FT", "M")
    for taken in (a, b):
        assert taken.flight.airspeed == pytest.approx(106.44, abs=0.005)
        assert taken.flight.density == pytest.approx(57752.0 / (287.053 * 258.92), rel=1e-4)
        assert taken.geometry.area == pytest.approx(4.825, abs=5e-4)
        assert taken.geometry.chord == pytest.approx(0.899, abs=5e-4)
        assert taken.geometry.span == pytest.approx(5.478, abs=5e-4)
    bound = printed_uncertainty(theirs, mass)
    difference = np.abs(metrics(ours, mass, cards) - metrics(theirs, mass))
    assert np.all(difference <= bound), (difference, bound)
    # The bound is 1-6 % of each nonzero metric, and it catches the old
    # mix-up: the engine's feet read as metres (V = 349.2, S = 51.94) fail it.
    reference = metrics(theirs, mass)
    nonzero = reference != 0.0
    assert np.all(bound[nonzero] < 0.1 * np.abs(reference[nonzero]))
    ours.cases[0].units = "M"
    assert not np.all(np.abs(metrics(ours, mass, cards) - reference) <= bound)
    ours.cases[0].units = "FT"
    ra = analysis.analyse(dr.stability_case(a, mass))
    rb = analysis.analyse(dr.stability_case(b, mass))
    assert {k: v.level for k, v in ra.levels.items()} == {k: v.level for k, v in rb.levels.items()}
    assert ra.verdicts == rb.verdicts


def test_a_mass_file_in_feet_gives_the_same_modes_from_a_metric_report():
    """The boundary converts to whichever units the mass file uses: the same
    airframe in ft, slug, lbf gives the same roots from the metric report."""
    si = dr.load_mass(MASS)
    lbf, slug_ft2, ft = 0.2248089, 1.0 / 1.3558179, 1.0 / 0.3048
    imperial = dataclasses.replace(
        si, units="FT", gravity=si.gravity * ft,
        mass=dataclasses.replace(si.mass, mass=si.mass.mass * si.gravity * lbf / (si.gravity * ft),
                                 ix=si.mass.ix * slug_ft2, iy=si.mass.iy * slug_ft2,
                                 iz=si.mass.iz * slug_ft2))
    theirs = from_report()
    taken = dr.take_derivatives(theirs, imperial)
    assert taken.flight.airspeed == pytest.approx(106.44 / 0.3048, rel=1e-6)
    # same roots within the 7-digit conversion constants (R, pressure, force)
    assert metrics(theirs, imperial) == pytest.approx(metrics(theirs, si), rel=2e-4, abs=1e-6)


def test_cli_prints_quantities_with_units(capsys):
    assert main(["stability", str(DECK), "--mass", str(MASS)]) == 0
    out = capsys.readouterr().out
    assert "V = 106.4 m/s" in out
    assert "MACH 0.330," in out and "0.3300000" not in out
    assert "V = 106.44 m/s" in out and "rho = 0.77704 kg/m^3" in out
    assert "S = 4.8252 m^2, cbar = 0.8995 m, b = 5.4783 m" in out
    assert "converted from the results' FT" in out
    assert "CLAD = 0 /rad from the mass file [derivatives]" in out
    assert main(["stability", str(REPORT), "--mass", str(MASS)]) == 0
    out = capsys.readouterr().out
    assert "V = 106.44 m/s" in out and "S = 4.825 m^2" in out


def test_supplied_derivative_the_results_already_give_is_refused(tmp_path):
    text = MASS.read_text().replace("CMAD = 0.0", "CMAD = 0.0\nCLP = -0.4")
    path = tmp_path / "mass.toml"
    path.write_text(text)
    with pytest.raises(ValueError, match="CLP: the results give it"):
        dr.take_derivatives(from_report(), dr.load_mass(path))


def test_toml_input_names_its_units_in_the_printout(tmp_path, capsys):
    """A derivatives TOML may say which unit set it uses ([flight] units);
    without it the speed is printed as in the input's own units."""
    text = (FIXTURES / "stability" / "navion.toml").read_text()
    assert main(["stability", str(FIXTURES / "stability" / "navion.toml")]) == 0
    assert "(input units)" in capsys.readouterr().out.splitlines()[0]
    marked = tmp_path / "navion_ft.toml"
    marked.write_text(text.replace("[flight]\n", '[flight]\nunits = "ft"\n', 1))
    assert main(["stability", str(marked)]) == 0
    assert capsys.readouterr().out.splitlines()[0].endswith(" ft/s")
    marked.write_text(text.replace("[flight]\n", '[flight]\nunits = "furlong"\n', 1))
    assert main(["stability", str(marked)]) == 1
    assert "units must be 'ft' or 'm'" in capsys.readouterr().err
