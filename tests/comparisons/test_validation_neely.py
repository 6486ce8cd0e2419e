"""Validation case neely-wing (comparisons.validation.neely_wing, datcom-py validate --case neely-wing).

Sources: thesis Table 2.2 (shared/seed/thesis-data/table2_2_*.csv: CLmax
1.37 experiment, 1.251 eq 2.1, 1.373 eq 2.2, errors 8.7 % and 0.22 %) and the
digitized NACA TN 1270 AR-8 curve (shared/expdata/wing_iff). Our inputs do
not reproduce the thesis's (its wing is AR 10.05 with -3.4 deg of
aerodynamic twist our sections do not give, and the thesis's factor charts
are unavailable), so our values are asserted against the experiment with the
errors we actually get (documented in each test), not against the thesis's.
"""

from __future__ import annotations

import numpy as np
import pytest

from comparisons.validation import neely_wing as case
from tests.support import SHARED, require_shared

DATA = SHARED / "seed" / "thesis-data"


@pytest.fixture(scope="module")
def run(tmp_path_factory):
    require_shared(SHARED / "expdata")
    from datcom_py.cli.validate import run_neely_wing

    out = tmp_path_factory.mktemp("neely")
    return out, run_neely_wing(out, SHARED, plots=True)


def test_thesis_table_2_2_read_and_its_errors_recomputed():
    require_shared(DATA)
    thesis = case.read_thesis_clmax(DATA / "table2_2_clmax_results.csv")
    assert thesis == {"experiment": 1.37, "eq 2.1": 1.251, "eq 2.2": 1.373}
    t = case.build_thesis_clmax_table(thesis=thesis, ours={})
    row = t.rows[0]
    # the thesis prints 8.7 % and 0.22 % (|e|, two digits): reproduced to the printed digits
    assert abs(t.error(row, "thesis eq 2.1")) == pytest.approx(0.087, abs=5e-4)
    assert abs(t.error(row, "thesis eq 2.2")) == pytest.approx(0.0022, abs=5e-5)
    wing = case.read_thesis_wing(DATA / "table2_2_neely1947_wing.csv")
    assert wing.aspect_ratio == pytest.approx(10.05, abs=5e-3)  # 15^2 / 22.39
    assert wing.taper_ratio == pytest.approx(0.4)
    assert (wing.root_airfoil, wing.tip_airfoil, wing.mach) == ("NACA-W-4-4420", "NACA-W-4-4412", 0.35)


def test_table_builder_takes_any_method_by_name():
    """The slot for the classical set: a method equal to the test points has zero error everywhere."""
    a = np.array([0.0, 5.0, 10.0])
    cl = np.array([0.2, 0.6, 1.0])
    t = case.build_table(alpha_test=a, cl_test=cl, clmax_test=1.0,
                         method_curves={"improved": (a, cl * 0.9), "classical": (a, cl)},
                         method_clmax={"improved": 0.9, "classical": None})
    assert t.methods == ("improved", "classical")
    assert t.summary()["classical"][:2] == (0.0, 0.0)
    assert t.summary()["improved"][0] == pytest.approx(0.1)
    assert t.rows[-1].values["classical"] is None and "NDM" in t.to_markdown()
    outside = case.build_table(alpha_test=np.array([-8.0]), cl_test=np.array([-0.5]), clmax_test=1.0,
                               method_curves={"improved": (a, cl)}, method_clmax={})
    assert outside.rows[0].values["improved"] is None  # no extrapolation of a method's curve


def test_neely_wing_outputs_written(run):
    out, _ = run
    for name in ("neely_wing.csv", "neely_wing.md", "neely_thesis_clmax.csv", "neely_thesis_clmax.md",
                 "neely_sections.csv", "neely_wing_cl_alpha.png"):
        assert (out / name).stat().st_size > 0
    assert (out / "neely_wing.md").read_text().count("| CL at alpha =") == 26


def test_neely_wing_clmax_against_experiment(run):
    """Measured: improved CLmax 1.443 (first station at alpha 17.05 deg, eta 0.27) vs 1.538: e = +6.2 %.

    Asserted within +/-1 % of that error (the digitized points scatter by
    about 0.01 in CL). The wing CLmax cannot exceed the clmax of its first
    stalling station, 1.48 (Fortran MAXCL at the station Reynolds number),
    while the test wing reaches 1.54: the section clmax estimate bounds it.
    """
    _, tables = run
    table = tables["neely_wing"]
    row = table.rows[-1]
    assert row.item == "CLmax" and row.test == pytest.approx(1.5380505)
    e = table.error(row, "improved")
    assert 0.052 < e < 0.072
    wing = tables["improved"]["wing"]
    assert 16.0 < wing.alpha_first_station_deg < 18.0 and wing.first_station_eta < 0.5


def test_neely_wing_lift_slope_and_curve_errors(run):
    """Measured: CL_alpha 0.0873 /deg vs 0.0822 /deg (least squares, test points with -0.2 <= CL <= 0.6):
    +6.2 %; alpha_0L -2.07 deg vs -2.82 deg; mean |e| 8.0 % up to our stall angle (18 rows),
    dominated by the low-CL rows where the 0.75 deg zero-lift offset matters most.
    """
    _, tables = run
    from comparisons.experiment import load_experiment

    exp = load_experiment(case.EXPERIMENT_CL, SHARED)
    keep = (exp["CL"] >= -0.2) & (exp["CL"] <= 0.6)
    slope_test, intercept = np.polyfit(exp["alpha_deg"][keep], exp["CL"][keep], 1)
    wing = tables["improved"]["wing"]
    assert wing.lift_slope_per_deg / slope_test - 1 == pytest.approx(0.062, abs=0.01)
    assert wing.zero_lift_angle_deg - (-intercept / slope_test) == pytest.approx(0.75, abs=0.1)
    table = tables["neely_wing"]
    attached = [abs(table.error(r, "improved")) for a, r in zip(exp["alpha_deg"], table.rows)
                if r.in_summary and a <= wing.alpha_first_station_deg]
    assert len(attached) == 18 and np.mean(attached) == pytest.approx(0.080, abs=0.01)
    # between CL 0.65 and 1.4 the curve is within 2.5 % of every test point (measured max 2.1 %; 3.8 % at CL 0.60)
    mid = [abs(table.error(r, "improved")) for r in table.rows[:-1] if 0.65 <= r.test <= 1.4]
    assert max(mid) < 0.025


def test_thesis_wing_clmax_ours_against_table_2_2(run):
    """Measured: our first-station CLmax of the Table 2.2 wing 1.303 vs 1.37 (e = +4.9 %), 1.258
    (e = +8.2 %) with the thesis's total twist -6.9 deg; the thesis's eq 2.2 gives 1.373. Asserted
    within 1 % of our errors; eq 2.1 / eq 2.2 of ours differ by kappa_Ls. The gap: our section
    clmax of the first stalling station is 1.30, where eq 2.2 with the thesis's CLmax needs ~1.45.
    """
    _, tables = run
    t = tables["thesis_clmax"]
    row = t.rows[0]
    assert row.test == 1.37
    assert t.error(row, "improved (first station)") == pytest.approx(0.049, abs=0.01)
    assert t.error(row, "improved (first station), twist -6.9") == pytest.approx(0.082, abs=0.01)
    assert tables["thesis_improved"]["phillips_alley"].section_clmax == pytest.approx(1.30, abs=0.01)
    eqs = tables["thesis_improved"]["phillips_alley"]
    assert eqs.with_stall_factor / eqs.without_stall_factor == pytest.approx(eqs.stall_factor, rel=1e-12)


def test_cli_knows_the_case_and_reports_missing_reference(tmp_path, capsys):
    from datcom_py.cli import main

    code = main(["validate", "--case", "neely-wing", "-o", str(tmp_path / "out"),
                 "--shared", str(tmp_path / "absent"), "--no-plots"])
    assert code == 2 and "reference material not found" in capsys.readouterr().out
    with pytest.raises(SystemExit):
        main(["validate", "--case", "no-such-case", "-o", str(tmp_path)])


def _csv_rows(path):
    import csv

    lines = [ln for ln in path.read_text().splitlines() if not ln.startswith("#")]
    return list(csv.DictReader(lines))


def test_cli_neely_wing_exits_0_with_a_classical_column(tmp_path, capsys):
    """``datcom-py validate --case neely-wing -o DIR`` (it used to die after
    writing, on a dict without ``to_text``): exit 0, every file written, and
    a classical column (the engine's wing-alone CL for the same wing) with a
    value on every experimental alpha row. The column is what ``datcom-py``
    prints for the deck it wrote (neely_classical_deck.dcm): the report's CL
    is printed to 3 decimals, the table to 4, so they agree within 5e-4 +
    5e-5. Its lift slope is the DATCOM (Polhamus) slope of the planform
    (Datcom 4.1.3.2, AR 8, unswept quarter chord, beta = sqrt(1 - 0.13^2)),
    2 pi A / (2 + sqrt(A^2 beta^2 / kappa^2 (1 + tan^2 L_c/2 / beta^2) + 4)),
    for a section slope ratio kappa between 0.95 and 1.10."""
    require_shared(SHARED / "expdata")
    from datcom_py.cli import main
    from parsers.out import read_report

    out = tmp_path / "neely"
    assert main(["validate", "--case", "neely-wing", "-o", str(out), "--no-plots"]) == 0
    assert "classical" in capsys.readouterr().out
    for name in ("neely_wing.csv", "neely_wing.md", "neely_thesis_clmax.csv", "neely_thesis_clmax.md",
                 "neely_sections.csv", "neely_classical_deck.dcm"):
        assert (out / name).stat().st_size > 0, name
    rows = _csv_rows(out / "neely_wing.csv")
    alpha_rows = [r for r in rows if r["item"].startswith("CL at alpha")]
    assert len(alpha_rows) == 26 and all(r["classical"] not in ("", "NDM") for r in alpha_rows)
    clmax_row = next(r for r in rows if r["item"] == "CLmax")
    assert clmax_row["classical"] not in ("", "NDM")
    assert any(r["classical"] not in ("", "NDM") for r in _csv_rows(out / "neely_thesis_clmax.csv")
               if r["item"].startswith("CLmax"))
    # the column is the report datcom-py writes for the same deck
    report = tmp_path / "classical.out"
    assert main([str(out / "neely_classical_deck.dcm"), "-o", str(report)]) == 0
    printed = {}
    for case_result in read_report(report).cases:
        page = next(p for p in case_result.pages if p.kind == "static")
        for a, c in zip(page.blocks[0].column("ALPHA"), page.blocks[0].column("CL")):
            printed[a.value] = c.value
    alphas = np.array(sorted(printed))
    cls = np.array([printed[a] for a in alphas])
    from comparisons.experiment import load_experiment

    exp_alpha = load_experiment(case.EXPERIMENT_CL, SHARED)["alpha_deg"]  # the rows' unrounded alphas
    for a, r in zip(exp_alpha, alpha_rows):
        assert float(r["classical"]) == pytest.approx(np.interp(a, alphas, cls), abs=5e-4 + 5e-5), r["item"]
    assert float(clmax_row["classical"]) == pytest.approx(cls[: int(np.argmax(cls)) + 1].max(), abs=5.5e-4)
    linear = (alphas >= -4.0) & (alphas <= 4.0)
    slope_rad = np.polyfit(np.radians(alphas[linear]), cls[linear], 1)[0]
    beta2, ar = 1 - 0.13 ** 2, 8.0
    tan_half = -(4 / ar) * 0.25 * (1 - 0.4) / (1 + 0.4)
    polhamus = [2 * np.pi * ar / (2 + np.sqrt(ar**2 * beta2 / k**2 * (1 + tan_half**2 / beta2) + 4))
                for k in (0.95, 1.10)]
    assert polhamus[0] <= slope_rad <= polhamus[1]


def test_cli_le_radius_still_writes_its_tables(tmp_path, capsys):
    require_shared(SHARED / "seed")
    from datcom_py.cli import main

    out = tmp_path / "le"
    assert main(["validate", "--case", "le-radius", "-o", str(out), "--no-plots"]) == 0
    assert "Table 0.9" in capsys.readouterr().out
    for name in ("table0_8.csv", "table0_9.csv", "le_radius_eleven.md", "le_radius_sensitivity.csv"):
        assert (out / name).stat().st_size > 0, name
    header = _csv_rows(out / "table0_9.csv")[0]
    assert "classical (Fortran rule)" in header and "improved (designation)" in header
