"""``datcom-py sections NACA-65A008 NACA-2415 ... [--coords FILE]``: section data, both method sets.

Classical: the Fortran's airfoil module (``methods.classical.section``).
Improved: thin-airfoil angles and cm (``methods.improved.section_theory``) and
the ellipse-fit leading-edge radius (``methods.improved.le_radius``; for the
6-series also the curvature radius of the exact form, ``geometry.naca_six``); where
the improved set has no method of its own, ``=classical`` is printed.
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

from datcom_py.errors import DatcomError

SAME = object()  # the improved set has no method of its own here: the classical one applies


def add_arguments(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("designations", nargs="*", help="NACA designations, e.g. NACA-65A008 NACA-W-6-63-210 2415")
    parser.add_argument("--coords", action="append", default=[], metavar="FILE",
                        help="airfoil coordinate file (Selig or Lednicer .dat); may repeat")
    parser.add_argument("--mach", type=float, action="append", default=[], help="Mach number for cl_alpha and x_ac")
    parser.add_argument("--reynolds", type=float, default=None,
                        help="section Reynolds number (cl_alpha at M > 0, clmax; default: clmax at 9e6)")


def _designation_lines(text: str, machs, reynolds) -> list[str]:
    from datcom_py.geometry.airfoils import section_from_designation
    from datcom_py.methods.classical.section import section_characteristics, section_clmax
    from datcom_py.methods.improved.le_radius import le_radius_from_designation
    from datcom_py.methods.improved.section_theory import thin_airfoil_from_designation

    sec = section_from_designation(text)
    cls = section_characteristics(sec, machs=machs, reynolds=reynolds)
    thin = thin_airfoil_from_designation(sec.designation)
    fit = le_radius_from_designation(sec.designation)
    clmax = section_clmax(sec, reynolds=[reynolds or 0.0])[0]
    rows = [(f"{sec.name}", "classical", "improved")] + _common_rows(cls, thin, fit.radius, clmax)
    rows[7:7] = _six_series_rows(sec.designation)
    return _render(rows)


def _six_series_rows(des) -> list:
    """6-series: nose curvature radius of the exact thickness form (geometry.naca_six)."""
    from datcom_py.geometry import naca_six

    if des.series != "6" or not naca_six.has_form(des.family, des.a_series):
        return []
    key = naca_six.family_key(des.family, des.a_series)
    return [("  exact-form nose curvature radius [c]", None, naca_six.le_radius(key, des.thickness))]


def _coords_lines(path: str, machs, reynolds) -> list[str]:
    from datcom_py.geometry.airfoils import read_coordinate_file, section_from_contour
    from datcom_py.methods.classical.section import section_characteristics, section_clmax
    from datcom_py.methods.improved.le_radius import le_radius_from_file
    from datcom_py.methods.improved.section_theory import thin_airfoil_from_section

    c = read_coordinate_file(path)
    sec = section_from_contour(c)
    cls = section_characteristics(sec, machs=machs, reynolds=reynolds)
    thin = thin_airfoil_from_section(sec)
    rows = [(f"{c.name} ({Path(path).name})", "classical", "improved")]
    clmax = section_clmax(sec, reynolds=[reynolds or 0.0])[0]
    rows += _common_rows(cls, thin, le_radius_from_file(path).radius, clmax)
    return _render(rows)


def _common_rows(cls, thin, improved_radius, clmax=None):
    rows = [("ideal angle of attack [deg]", cls.ideal_angle_deg, thin.ideal_angle_deg),
            ("zero-lift angle of attack [deg]", cls.zero_lift_angle_deg, thin.zero_lift_angle_deg),
            ("ideal lift coefficient", cls.ideal_lift_coefficient, thin.ideal_lift_coefficient),
            ("zero-lift cm about c/4", cls.cm0, thin.cm_quarter_chord),
            ("section lift-curve slope M=0 [1/deg]", cls.lift_slope_m0, SAME),
            ("leading-edge radius [c]", cls.le_radius, improved_radius),
            ("maximum thickness [c]", cls.thickness_ratio, SAME),
            ("delta-y [% c]", cls.delta_y_percent, SAME),
            ("trailing-edge angle [deg]", cls.trailing_edge_angle_deg, SAME),
            ("crest-critical Mach", cls.crest_critical_mach, SAME)]
    if clmax is not None:
        rows.append(("section clmax", clmax, SAME))
    for s in cls.mach_slopes:
        rows.append((f"M={s.mach:.3f} lift-curve slope [1/deg]", s.lift_slope, SAME))
        rows.append((f"M={s.mach:.3f} x_ac [c]", s.aerodynamic_center, SAME))
    return rows


def _render(rows) -> list[str]:
    def cell(v):
        if v is SAME:
            return "  =classical"
        return f"{v:>12s}" if isinstance(v, str) else ("         NDM" if v is None else f"{v:12.5f}")
    return [f"{rows[0][0]:40s}{cell(rows[0][1])}{cell(rows[0][2])}"] + \
        [f"  {name:38s}{cell(a)}{cell(b)}" for name, a, b in rows[1:]] + [""]


def run(args) -> int:
    if not args.designations and not args.coords:
        print("datcom-py sections: give NACA designations and/or --coords FILE", file=sys.stderr)
        return 2
    status = 0
    for text in args.designations:
        try:
            print("\n".join(_designation_lines(text, args.mach, args.reynolds)))
        except DatcomError as exc:
            print(f"datcom-py sections: {exc}", file=sys.stderr)
            status = 1
    for path in args.coords:
        try:
            print("\n".join(_coords_lines(path, args.mach, args.reynolds)))
        except (DatcomError, OSError) as exc:
            reason = exc.strerror if isinstance(exc, OSError) and exc.strerror else exc
            print(f"datcom-py sections: {path}: {reason}", file=sys.stderr)
            status = 1
    return status
