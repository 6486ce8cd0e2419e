"""Improved leading-edge radius (thesis sec. 0.4 E.2, eqs 0.22-0.34) and thesis Tables 0.8-0.9."""

from __future__ import annotations

from functools import partial

import numpy as np
import pytest

from datcom_py.errors import DatcomError
from datcom_py.geometry.airfoils import section_from_designation
from datcom_py.methods.classical.section import leading_edge_radius
from datcom_py.methods.improved.le_radius import (ellipse_geometry, fit_ellipse, le_radius_from_arrays,
                                                  le_radius_from_designation, le_radius_from_file,
                                                  radius_sensitivity)
from tests.support import SHARED, require_shared

DATA = SHARED / "seed" / "thesis-data"
UIUC = SHARED / "expdata" / "uiuc_airfoils"


def ellipse_points(p, q, angle, center, t):
    x = center[0] + p * np.cos(t) * np.cos(angle) - q * np.sin(t) * np.sin(angle)
    y = center[1] + p * np.cos(t) * np.sin(angle) + q * np.sin(t) * np.cos(angle)
    return x, y


@pytest.mark.parametrize("p,q,angle", [(0.05, 0.02, 0.0), (0.08, 0.015, 0.1), (0.03, 0.01, -0.2)])
def test_fit_recovers_an_exact_ellipse_and_its_vertex_radius(p, q, angle):
    """Points on an ellipse: the fit is exact and R = q^2/p at the chordwise vertex (eq. 0.22)."""
    t = np.linspace(2.3, 3.9, 11)  # an arc around the nose vertex, as the airfoil points are
    x, y = ellipse_points(p, q, angle, (p, 0.001), t)
    fit = ellipse_geometry(fit_ellipse(x, y), x, y)
    rtol = fit_rtol(x, y, fit.coefficients)
    assert fit.radius == pytest.approx(q * q / p, rel=rtol)
    assert fit.center[0] == pytest.approx(p, rel=rtol)
    assert fit.angle_rad == pytest.approx(angle, abs=rtol)
    coef = fit.coefficients  # the conic vanishes on every input point
    terms = np.column_stack([coef[0] * x * x, coef[1] * x * y, coef[2] * y * y, coef[3] * x, coef[4] * y,
                             np.full_like(x, coef[5])])
    assert np.all(np.abs(terms.sum(axis=1)) <= rtol * np.abs(terms).sum(axis=1))


def fit_rtol(x, y, coef) -> float:
    """Rounding bound of an exact ellipse fit. The conic is the null vector
    of the design matrix D = [u^2, uv, v^2, u, v, 1] of the normalised points
    (``fit_ellipse``), found through the scatter matrix D^T D: relative error
    p(n) eps (s_1/s_5)^2, s_5 the smallest nonzero singular value (the gap to
    the null space; squared by the normal equations), p = 8 x 6; the centre
    and axes then come from the 2 x 2 quadratic form, adding its condition
    number as a factor (Higham 7.2)."""
    x, y = np.asarray(x, float), np.asarray(y, float)
    scale = max(np.ptp(x), np.ptp(y))
    u, v = (x - x.mean()) / scale, (y - y.mean()) / scale
    sv = np.linalg.svd(np.column_stack([u * u, u * v, v * v, u, v, np.ones_like(u)]), compute_uv=False)
    a, b, c = coef[:3]
    form = np.linalg.cond(np.array([[2 * a, b], [b, 2 * c]]))
    return 8 * 6 * np.finfo(float).eps * (sv[0] / sv[-2]) ** 2 * form


def test_fit_of_a_circle_gives_its_radius():
    t = np.linspace(-1.0, 1.0, 11) + np.pi
    x, y = 0.02 + 0.02 * np.cos(t), 0.02 * np.sin(t)
    coef = fit_ellipse(x, y)
    assert ellipse_geometry(coef, x, y).radius == pytest.approx(0.02, rel=fit_rtol(x, y, coef))


def test_too_few_points_is_an_error():
    with pytest.raises(DatcomError):
        fit_ellipse([0, 1, 2, 3], [0, 1, 0, 1])


@pytest.mark.parametrize("t", [0.06, 0.10, 0.15, 0.18, 0.21])
def test_four_digit_fit_converges_to_the_exact_1_1019_t_squared(t):
    """Exact definition r = 1.1019 t^2: the 11-point fit of the thickness form is within 0.5 %."""
    fit = le_radius_from_designation(f"NACA 00{round(t * 100):02d}")
    assert fit.radius == pytest.approx(1.1019 * t**2, rel=5e-3)
    assert len(fit.x_points) == 11


def test_fit_from_deck_arrays_matches_the_designation_fit():
    """XCORD/YUPPER/YLOWER input at the same nose stations gives the same ellipse."""
    fit = le_radius_from_designation("NACA 0012")
    x = fit.x_points[:6]
    arrays = le_radius_from_arrays(x, fit.y_points[:6], np.concatenate([[0.0], fit.y_points[6:]]))
    # two fits of the same points (in a different order): each within its rounding bound
    assert arrays.radius == pytest.approx(fit.radius, rel=2 * fit_rtol(fit.x_points, fit.y_points, fit.coefficients))


def _table_0_9():
    from comparisons.validation.le_radius import TABLE_0_9_DESIGNATIONS, read_table_0_9

    require_shared(DATA)
    return read_table_0_9(DATA / "table0_9_le_radius_validation.csv"), TABLE_0_9_DESIGNATIONS


# Table 0.9 test values that are probable factor-10 misprints: the corrected value is
# Abbott & von Doenhoff's (0.770 and 0.687 % c), see comparisons.validation.le_radius
CORRECTED = {"NACA 63210": 0.00770, "NACA 65210": 0.00687}
# 6-series forms whose A&vD radius is not the nose curvature of the tabulated form (PDAS
# recomputation, kurtsansom/pdas docs/source/profiles.rst: 63-010 0.721, 65-010 0.624,
# 63-015 1.473 % c, 3 decimals)
EXACT_FORM_RADIUS = {"NACA 63210": 0.00721, "NACA 65210": 0.00624, "NACA 632615": 0.01473}


@pytest.mark.shared
def test_thesis_table_0_9_improved_radius_within_1_percent():
    """Where the thesis's method reaches 1 % and the test value is the radius of the exact
    thickness form (4-/5-digit polynomial, 66-series mapping), ours does too. Test values:
    thesis Table 0.9 (3-4 significant digits)."""
    rows, cards = _table_0_9()
    checked = 0
    for row in rows:
        if row.airfoil in EXACT_FORM_RADIUS:
            continue
        test = CORRECTED.get(row.airfoil, row.test)
        assert abs(row.test - row.fderivatives) / row.test <= 0.01
        ours = le_radius_from_designation(cards[row.airfoil]).radius
        assert abs(test - ours) / test <= 0.01, (row.airfoil, ours, test)
        checked += 1
    assert checked == 7


@pytest.mark.shared
def test_thesis_table_0_9_63_and_65_series_radius_is_that_of_the_exact_form():
    """63-210, 65-210, 63(2)-615: the fit gives the nose curvature of the exact form (PDAS's
    recomputed radius, 3 decimals, within 1.5 %: the 5-decimal psi table fixes the nose
    curvature to about 1 %), 6-9 % below the radius A&vD print for these forms."""
    rows, cards = _table_0_9()
    for row in rows:
        if row.airfoil not in EXACT_FORM_RADIUS:
            continue
        ours = le_radius_from_designation(cards[row.airfoil]).radius
        assert ours == pytest.approx(EXACT_FORM_RADIUS[row.airfoil], rel=0.015), row.airfoil
        printed = CORRECTED.get(row.airfoil, row.test)
        assert 0.05 < (printed - ours) / printed < 0.09, (row.airfoil, ours, printed)


@pytest.mark.shared
def test_thesis_table_0_9_classical_radius_equals_digital_datcom_for_4_and_5_digit():
    """Thesis's Digital DATCOM column (5 decimals) = the Fortran's rule 1.1019 t^2."""
    rows, cards = _table_0_9()
    for row in rows:
        if "-6-" not in cards[row.airfoil]:
            ours = leading_edge_radius(section_from_designation(cards[row.airfoil]))
            assert f"{ours:.5f}" == f"{row.digital_datcom:.5f}"


@pytest.mark.shared
def test_thesis_table_0_9_flags_the_two_factor_10_misprints():
    from comparisons.validation.le_radius import build_table

    rows, cards = _table_0_9()
    ours = {r.airfoil: {"improved": le_radius_from_designation(cards[r.airfoil]).radius,
                        "classical": leading_edge_radius(section_from_designation(cards[r.airfoil]))}
            for r in rows}
    table = build_table("Table 0.9", rows, ours)
    flagged = [r.item for r in table.rows if "MISPRINT" in r.note]
    assert flagged == ["NACA 63210", "NACA 65210"]
    fixed = {r.item: r for r in table.rows if r.item.endswith("(test/10)")}
    # the corrected NACA 65-210 test value is Abbott & von Doenhoff's 0.687 % c
    assert fixed["NACA 65210 (test/10)"].test == pytest.approx(0.00687)
    assert table.summary()["improved"][2] == 10  # flagged originals are not counted


@pytest.mark.shared
def test_thesis_table_0_8_naca_65a008():
    """Table 0.8: test 0.00408 (TN-4077); the classical rule gives the Fortran's 0.00442."""
    from comparisons.validation.le_radius import read_table_0_8

    require_shared(DATA)
    row = read_table_0_8(DATA / "table0_8_le_radius_naca65a008.csv")
    assert row.test == 0.00408
    assert f"{leading_edge_radius(section_from_designation('NACA-W-6-65A008')):.5f}" == "0.00442"
    improved = le_radius_from_designation("NACA-W-6-65A008").radius
    assert abs(row.test - improved) / row.test < abs(row.test - row.digital_datcom) / row.test


@pytest.mark.shared
@pytest.mark.parametrize("name", ["naca1410.dat", "naca2410.dat", "n63210.dat", "naca65210.dat",
                                  "naca2415.dat", "naca4415.dat", "naca23015.dat", "naca632615.dat",
                                  "naca66206.dat"])
def test_uiuc_coordinate_files_give_a_radius_near_the_designation(name):
    """The file fit (thesis method: LE + 5 file points per surface) lies within 25 % of the
    designation value; the difference is reported by ``datcom-py validate``."""
    path = require_shared(UIUC / name)
    fit = le_radius_from_file(path)
    assert len(fit.x_points) == 11
    from comparisons.validation.le_radius import TABLE_0_9_DESIGNATIONS, UIUC_FILES

    airfoil = next(k for k, v in UIUC_FILES.items() if v == name)
    designation = le_radius_from_designation(TABLE_0_9_DESIGNATIONS[airfoil]).radius
    assert abs(fit.radius - designation) / designation < 0.25, (fit.radius, designation)
    rows = radius_sensitivity(partial(le_radius_from_file, path), per_surface=(3, 5, 8))
    assert all(np.isfinite(r) and r > 0 for _, _, r in rows)
