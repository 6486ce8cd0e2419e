"""``datcom-py validate --case CASE -o DIR``: validation cases.

``le-radius``: thesis Tables 0.8/0.9 with our values. Writes
``table0_8.csv/.md``, ``table0_9.csv/.md``, ``le_radius_eleven.csv/.md``
(both tables, summary over the eleven airfoils), ``le_radius_sensitivity.csv``
and one ``nose_<airfoil>.png`` per airfoil (fitted ellipse over the nose points).

``neely-wing``: NACA TN 1270 wing, improved wing lift (nonlinear lifting
line, CLmax) and the classical wing-alone CL of the engine for the same wing
(``comparisons.validation.classical_wing``) against the experiment. Writes ``neely_wing.csv/.md`` (CL at
each experimental alpha and CLmax), ``neely_thesis_clmax.csv/.md`` (the
thesis Table 2.2 wing: its eq 2.1/2.2 CLmax and ours), ``neely_sections.csv``
(section data per station), ``neely_classical_deck.dcm`` (the classical
wing's deck) and ``neely_wing_cl_alpha.png``.
"""

from __future__ import annotations

import argparse
import os
from pathlib import Path

import numpy as np

CASES = ("le-radius", "neely-wing")


def add_arguments(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("--case", required=True, choices=CASES, help="validation case")
    parser.add_argument("-o", "--output", required=True, help="output folder")
    parser.add_argument("--shared", default=None, help="reference material folder (default ../shared)")
    parser.add_argument("--no-plots", action="store_true", help="skip the PNG files")


def _shared(args) -> Path:
    if args.shared:
        return Path(args.shared)
    env = os.environ.get("DATCOM_SHARED")
    if env:
        return Path(env)
    beside_repo = Path(__file__).resolve().parents[3] / "shared"
    return beside_repo if beside_repo.exists() else Path.cwd().parent / "shared"


def our_values(designation: str, coords: Path | None) -> tuple[dict[str, float | None], dict]:
    """Classical and improved radii of one airfoil, and the fits (for plots)."""
    from datcom_py.geometry.airfoils import section_from_designation
    from datcom_py.methods.classical.section import leading_edge_radius
    from datcom_py.methods.improved.le_radius import le_radius_from_designation, le_radius_from_file

    fits = {"designation": le_radius_from_designation(designation)}
    values = {"classical (Fortran rule)": leading_edge_radius(section_from_designation(designation)),
              "improved (designation)": fits["designation"].radius,
              "improved (coordinate file)": None}
    if coords is not None and coords.exists():
        fits["coordinate file"] = le_radius_from_file(coords)
        values["improved (coordinate file)"] = fits["coordinate file"].radius
    return values, fits


def _plot(path: Path, title: str, fits: dict) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, axes = plt.subplots(1, len(fits), figsize=(5 * len(fits), 4.5), squeeze=False)
    for ax, (label, fit) in zip(axes[0], fits.items()):
        ex, ey = fit.outline()
        ax.plot(ex, ey, "-", lw=1, label=f"fitted ellipse, r/c = {fit.radius:.5f}")
        ax.plot(fit.x_points, fit.y_points, "o", ms=4, label=f"nose points ({len(fit.x_points)})")
        ax.set_aspect("equal")
        span = max(np.ptp(fit.x_points), np.ptp(fit.y_points)) if len(fit.x_points) else 0.01
        ax.set_xlim(fit.x_points.min() - 0.3 * span, fit.x_points.max() + 0.2 * span)
        ax.set_ylim(fit.y_points.min() - 0.2 * span, fit.y_points.max() + 0.2 * span)
        ax.set_title(f"{title}: {label}", fontsize=9)
        ax.set_xlabel("x/c")
        ax.set_ylabel("y/c")
        ax.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def run_le_radius(out: Path, shared: Path, plots: bool = True) -> dict:
    """Build both tables, write them (CSV + Markdown) and the plots; return the tables."""
    from functools import partial

    from comparisons.validation import le_radius as case
    from datcom_py.methods.improved.le_radius import (le_radius_from_designation, le_radius_from_file,
                                                      radius_sensitivity)

    data = shared / "seed" / "thesis-data"
    uiuc = shared / "expdata" / "uiuc_airfoils"
    out.mkdir(parents=True, exist_ok=True)
    ours, all_fits = {}, {}
    for name, card in case.TABLE_0_9_DESIGNATIONS.items():
        file = uiuc / case.UIUC_FILES[name] if name in case.UIUC_FILES else None
        ours[name], all_fits[name] = our_values(card, file)
    ours["NACA 65A008"], all_fits["NACA 65A008"] = our_values(case.TABLE_0_8_DESIGNATION, None)
    t9 = case.build_table("Thesis Table 0.9: leading-edge radius r/c", case.read_table_0_9(
        data / "table0_9_le_radius_validation.csv"), ours)
    row8 = case.read_table_0_8(data / "table0_8_le_radius_naca65a008.csv")
    t8 = case.build_table("Thesis Table 0.8: leading-edge radius r/c, NACA 65A008", [row8], ours)
    both = case.build_table("Tables 0.8 + 0.9: the eleven airfoils", case.read_table_0_9(
        data / "table0_9_le_radius_validation.csv") + [row8], ours)
    for stem, table in (("table0_8", t8), ("table0_9", t9), ("le_radius_eleven", both)):
        (out / f"{stem}.csv").write_text(table.to_csv())
        (out / f"{stem}.md").write_text(table.to_markdown())
    lines = ["# improved r/c vs points per surface (thesis: 5) and chord range of the points",
             "# source 'file': shared/expdata/uiuc_airfoils, its first points; 'designation': thickness form",
             "airfoil,source,points_per_surface,x_max,radius"]
    for name, file in case.UIUC_FILES.items():
        for n, _, r in radius_sensitivity(partial(le_radius_from_file, uiuc / file)):
            lines.append(f"{name},file {file},{n},,{r:.6f}")
    cards = {**case.TABLE_0_9_DESIGNATIONS, "NACA 65A008": case.TABLE_0_8_DESIGNATION}
    for name, card in cards.items():
        rows = radius_sensitivity(partial(le_radius_from_designation, card), per_surface=(3, 5, 8),
                                  x_max=(1e-4, 1e-3, 1e-2))
        lines += [f"{name},designation {card},{n},{xm:g},{r:.6f}" for n, xm, r in rows]
    (out / "le_radius_sensitivity.csv").write_text("\n".join(lines) + "\n")
    if plots:
        for name, fits in all_fits.items():
            _plot(out / f"nose_{name.replace(' ', '_')}.png", name, fits)
    return {"table0_8": t8, "table0_9": t9, "eleven": both}


def run(args) -> int:
    shared = _shared(args)
    if not (shared / "seed").exists():
        print(f"datcom-py validate: reference material not found at {shared} (use --shared)")
        return 2
    import sys

    from comparisons.error_table import ErrorTable
    from datcom_py.errors import DatcomError

    runner = run_neely_wing if args.case == "neely-wing" else run_le_radius
    try:
        tables = runner(Path(args.output), shared, plots=not args.no_plots)
    except (OSError, DatcomError) as exc:
        print(f"datcom-py validate --case {args.case}: {exc}", file=sys.stderr)
        return 1
    for table in tables.values():
        if isinstance(table, ErrorTable):  # the runners also return the method results
            print(table.to_text())
    print(f"written to {args.output}")
    return 0



def classical_wing_lift(case):
    """The engine's wing-alone CL(alpha) of a ``neely_wing.WingCase``
    (``comparisons.validation.classical_wing``: the deck and the column)."""
    from comparisons.validation import classical_wing
    from datcom_py.engine import run_deck
    from datcom_py.errors import DatcomError
    from parsers.dcm import read_deck

    text = classical_wing.deck_text(case)
    deck = read_deck(text, file=f"<classical deck: {case.label}>")
    if deck.errors:
        raise DatcomError(f"classical deck for {case.label}: " + "; ".join(map(str, deck.errors)))
    return classical_wing.from_results(case, run_deck(deck), text)


def improved_wing(case, shared: Path, alpha_deg) -> dict:
    """Improved CL(alpha), CLmax (lifting-line route and eqs 2.1/2.2) of a ``neely_wing.WingCase``."""
    from comparisons.experiment import load_experiment
    from comparisons.validation import neely_wing
    from datcom_py.methods.improved import clmax as pa
    from datcom_py.methods.improved.lifting_line import SectionCurve, trapezoidal_planform
    from datcom_py.methods.improved.wing import (four_digit_family_sections, improved_wing_lift,
                                                 thesis_section_stations)

    avd = load_experiment(neely_wing.SECTION_SHAPE, shared)
    shape = SectionCurve("Abbott & von Doenhoff NACA 4412", avd["alpha_deg"], avd["CL"])
    stations = four_digit_family_sections(
        root=case.root_airfoil, tip=case.tip_airfoil, eta=thesis_section_stations(case.mac_eta),
        root_chord=case.root_chord, tip_chord=case.tip_chord, reynolds_per_length=case.reynolds / case.mac,
        shape=shape)
    planform = trapezoidal_planform(span=case.span, root_chord=case.root_chord, tip_chord=case.tip_chord,
                                    tip_twist_deg=case.geometric_twist_deg, name=case.label)
    wing = improved_wing_lift(planform, [(s.eta, s.curve) for s in stations], alpha_deg, mach=case.mach)
    slope_rad = np.degrees(wing.lift_slope_per_deg)
    washout = -np.radians(wing.total_twist_deg)  # Phillips & Alley: washout positive
    factors = pa.lifting_line_factors(planform, section_lift_slope_per_rad=float(np.degrees(np.mean(
        [s.lift_slope_per_deg for s in stations]))) / np.sqrt(1 - case.mach**2), washout_rad=washout,
        section_clmax=wing.first_station_clmax)
    ratio = pa.cl_ratio_untwisted(aspect_ratio=case.aspect_ratio, taper_ratio=case.taper_ratio)
    eqs = pa.phillips_alley_clmax(section_clmax=wing.first_station_clmax, lift_slope_per_rad=slope_rad,
                                  washout_rad=washout, twist_factor=factors.twist_factor, cl_ratio=ratio,
                                  aspect_ratio=case.aspect_ratio)
    return {"wing": wing, "stations": stations, "phillips_alley": eqs, "factors": factors}


def _plot_neely(path: Path, exp_alpha, exp_cl, curves: dict, clmax: dict) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(figsize=(6.5, 4.8))
    ax.plot(exp_alpha, exp_cl, "ko", ms=4, label="experiment, NACA TN 1270 (digitized)")
    for name, (a, cl) in curves.items():
        ax.plot(a, cl, "-", lw=1.5, label=f"{name}, CLmax {clmax[name]:.3f}")
    ax.set_xlabel("alpha [deg]")
    ax.set_ylabel("CL")
    ax.set_title("NACA TN 1270 wing, AR 8, taper 2.5, NACA 4416-4412, -4.5 deg twist", fontsize=9)
    ax.grid(True, lw=0.3)
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def run_neely_wing(out: Path, shared: Path, plots: bool = True) -> dict:
    """Improved wing vs NACA TN 1270; thesis Table 2.2 CLmax for reference. Returns the tables."""
    from dataclasses import replace

    from comparisons.experiment import load_experiment
    from comparisons.validation import neely_wing as case
    from comparisons.validation.classical_wing import describe

    out.mkdir(parents=True, exist_ok=True)
    exp = load_experiment(case.EXPERIMENT_CL, shared)
    a_exp, cl_exp = exp["alpha_deg"], exp["CL"]
    grid = np.arange(np.floor(a_exp.min()), np.ceil(a_exp.max()) + 0.25, 0.25)
    ours = improved_wing(case.EXPERIMENT_WING, shared, np.union1d(grid, a_exp))
    wing, eqs = ours["wing"], ours["phillips_alley"]
    classical = classical_wing_lift(case.EXPERIMENT_WING)
    curves = {"improved": (wing.alpha_deg, wing.lift_coefficient),
              "classical": (classical.alpha_deg, classical.lift_coefficient)}
    clmax = {"improved": wing.clmax_first_station, "classical": classical.clmax}
    notes = (f"experiment: {exp.provenance}",
             f"improved: nonlinear lifting line, 40 stations, 10 defining sections ({ours['stations'][0].airfoil}"
             f" -> {ours['stations'][-1].airfoil}); CLmax where the first station reaches its clmax, at alpha = "
             f"{wing.alpha_first_station_deg:.2f} deg, eta = {wing.first_station_eta:.3f}; CL_alpha = "
             f"{wing.lift_slope_per_deg:.5f} /deg, alpha_0L = {wing.zero_lift_angle_deg:.3f} deg",
             f"improved eq 2.2 (Phillips & Alley, kappa_LOmega from the lifting line) = "
             f"{eqs.without_stall_factor:.4f}, eq 2.1 = {eqs.with_stall_factor:.4f}",
             "section data: alpha_0 thin-airfoil (improved set), cl_alpha Weber/Fortran at the station Re, clmax "
             "Fortran MAXCL at the station Re, cl(alpha) shape of Abbott & von Doenhoff NACA 4412 "
             "(shared/expdata/ubem2d_avd)",
             describe(classical) + f"; quarter chord unswept, TWISTA {case.EXPERIMENT_WING.geometric_twist_deg:g}"
             " deg (deck: neely_classical_deck.dcm)",
             "discrepancy: the experiment file is the AR-8 wing (4416 -> 4412, -4.5 deg, Re 4.32e6, M 0.13); thesis "
             "Table 2.2 is an AR-10.05 wing (4420 -> 4412, -3.5 deg, Re 3.49e6, M 0.35) with CLmax 1.37")
    main = case.build_table(alpha_test=a_exp, cl_test=cl_exp, clmax_test=float(cl_exp.max()),
                            method_curves=curves, method_clmax={**clmax, "improved eq 2.2": eqs.without_stall_factor,
                                                                "improved eq 2.1": eqs.with_stall_factor},
                            notes=notes, attached_limit_deg={"improved": wing.alpha_first_station_deg})
    data = shared / "seed" / "thesis-data"
    thesis_wing = case.read_thesis_wing(data / "table2_2_neely1947_wing.csv")
    thesis = case.read_thesis_clmax(data / "table2_2_clmax_results.csv")
    t_ours = improved_wing(thesis_wing, shared, np.arange(-6.0, 24.01, 0.5))
    tw, teq = t_ours["wing"], t_ours["phillips_alley"]
    # the thesis's total twist: geometric -3.5 plus its printed aerodynamic -3.4 deg, imposed as geometric
    total = replace(thesis_wing, geometric_twist_deg=thesis_wing.geometric_twist_deg + case.THESIS_AERODYNAMIC_TWIST)
    t_total = improved_wing(total, shared, np.arange(-6.0, 24.01, 0.5))["wing"]
    t_classical = classical_wing_lift(thesis_wing)
    side = case.build_thesis_clmax_table(thesis=thesis, ours={
        "improved (first station)": tw.clmax_first_station, "improved eq 2.2": teq.without_stall_factor,
        "improved eq 2.1": teq.with_stall_factor,
        "improved (first station), twist -6.9": t_total.clmax_first_station,
        "classical": t_classical.clmax}, notes=(
        "thesis wing per thesis Table 2.2 (aerodynamic twist from our sections, not the printed -3.4 deg; "
        "the last column imposes the thesis's total -6.9 deg as linear geometric twist)",
        f"ours: CL_alpha {tw.lift_slope_per_deg:.5f} /deg, total twist {tw.total_twist_deg:.3f} deg, "
        f"kappa_LOmega {t_ours['factors'].twist_factor:.4f}, kappa_Ls {teq.stall_factor:.4f}, "
        f"(CL/cl~max)_0 {teq.cl_ratio:.4f}, cl~max {teq.section_clmax:.4f}",
        describe(t_classical)))
    for stem, table in (("neely_wing", main), ("neely_thesis_clmax", side)):
        (out / f"{stem}.csv").write_text(table.to_csv())
        (out / f"{stem}.md").write_text(table.to_markdown())
    lines = ["wing,eta,airfoil,reynolds,alpha0_deg,cl_alpha_per_deg,clmax"]
    for label, res in (("experiment AR 8", ours), ("thesis AR 10.05", t_ours)):
        lines += [f"{label},{s.eta:.4f},{s.airfoil},{s.reynolds:.4g},{s.zero_lift_angle_deg:.4f},"
                  f"{s.lift_slope_per_deg:.5f},{s.clmax:.4f}" for s in res["stations"]]
    (out / "neely_sections.csv").write_text("\n".join(lines) + "\n")
    if plots:
        _plot_neely(out / "neely_wing_cl_alpha.png", a_exp, cl_exp, curves, clmax)
    (out / "neely_classical_deck.dcm").write_text(classical.deck)
    return {"neely_wing": main, "thesis_clmax": side, "improved": ours, "thesis_improved": t_ours,
            "thesis_total_twist": t_total, "classical": classical, "thesis_classical": t_classical}
