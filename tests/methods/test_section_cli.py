"""CLI ``sections`` and ``validate --case le-radius`` (outputs only in tmp_path)."""

from __future__ import annotations

import csv

import pytest

from datcom_py.cli import main
from tests.support import SHARED, require_shared


def test_sections_prints_both_method_sets(capsys):
    assert main(["sections", "NACA-65A008", "NACA-2415", "--mach", "0.2", "--reynolds", "1.532e6"]) == 0
    out = capsys.readouterr().out
    assert "NACA 65A008" in out and "NACA 2415" in out
    line = next(l for l in out.splitlines() if "leading-edge radius" in l and "0.0247" in l)
    assert line.split()[-2] == "0.02479"  # classical: the Fortran's 1.1019 t^2
    # Weber lift slope at M = 0.2 as the Fortran prints it for this section (oracle-gen 42415)
    assert any("M=0.200 lift-curve slope" in l and "0.09847" in l for l in out.splitlines())


def test_sections_rejects_an_unknown_designation(capsys):
    assert main(["sections", "NACA-7-123"]) == 1
    assert "not a NACA" in capsys.readouterr().err


@pytest.mark.shared
def test_sections_from_a_coordinate_file(capsys):
    path = require_shared(SHARED / "expdata" / "uiuc_airfoils" / "naca2415.dat")
    assert main(["sections", "--coords", str(path)]) == 0
    out = capsys.readouterr().out
    assert "leading-edge radius" in out and "zero-lift angle" in out


@pytest.mark.shared
def test_validate_le_radius_writes_tables_and_plots(tmp_path, capsys):
    require_shared(SHARED / "seed")
    assert main(["validate", "--case", "le-radius", "-o", str(tmp_path), "--shared", str(SHARED)]) == 0
    for stem in ("table0_8", "table0_9", "le_radius_eleven"):
        assert (tmp_path / f"{stem}.csv").stat().st_size > 0
        assert (tmp_path / f"{stem}.md").read_text().startswith("### ")
    pngs = sorted(p.name for p in tmp_path.glob("nose_*.png"))
    assert len(pngs) == 11
    assert (tmp_path / "nose_NACA_2415.png").read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    rows = list(csv.reader(l for l in (tmp_path / "table0_9.csv").read_text().splitlines()
                           if not l.startswith("#")))
    items = [r[0] for r in rows[1:]]
    assert "NACA 63210 (test/10)" in items and "NACA 65210 (test/10)" in items
    assert len([r for r in rows if "MISPRINT" in r[-1]]) == 2
    assert "Tables 0.8 + 0.9" in capsys.readouterr().out


def test_sections_prints_the_exact_six_series_form_radius(capsys):
    """NACA 63-210: the improved fit and the exact form's nose curvature (0.721 % c as PDAS
    recomputes it for the 63-010 form, 3 decimals); the classical set has no such value."""
    assert main(["sections", "NACA-W-6-63-210"]) == 0
    out = capsys.readouterr().out.splitlines()
    line = next(l for l in out if "exact-form nose curvature radius" in l)
    assert line.split()[-2] == "NDM"
    assert float(line.split()[-1]) == pytest.approx(0.00721, abs=1.5e-5)
    fit = next(l for l in out if l.strip().startswith("leading-edge radius"))
    assert float(fit.split()[-1]) == pytest.approx(0.00721, rel=0.01)
