"""Supersonic wing alone (``methods.classical.wing_supersonic*``) against
the Fortran's printed WING ALONE pages and exact definitions.

Sources: ``shared/oracle/lkampoli__ex2`` case 1 (USAF Example Problem 2:
a straight-tapered wing with characteristics in $WGSCHR, M 1.4 with a
subsonic and M 2.5 with a supersonic leading edge), NACA TR 1135 (maximum
wedge deflection with an attached shock), and the linear-theory limit
beta CNa = 4 of a supersonic leading edge (Fig. 4.1.3.2-56, its right end).
Tolerance: the parity rule of DESIGN.md section 5 on the printed digits
(``tests.methods.wing_pages.matches``).
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from datcom_py.geometry.planform import Planform
from datcom_py.methods.classical import wing_supersonic_charts as charts
from datcom_py.methods.classical.wing_supersonic import supersonic_wing_alone
from datcom_py.methods.classical.wing_supersonic_lift import detachment_deflection
from datcom_py.methods.classical.wing_tables import MethodNotImplemented
from parsers.dcm import read_deck
from tests.methods.wing_pages import matches, wing_alone_pages
from tests.support import usaf_example

COMPUTED = ("CD", "CL", "CM", "CN", "CA", "CLA", "CMA", "CLB")


def _number(case, namelist, name, default=None):
    value = case.get(namelist, name)
    if isinstance(value, tuple):
        value = value[0]
    return default if value is None else float(value)


def _example_2():
    folder = usaf_example(2)
    deck = read_deck(folder.joinpath("input.dcm").read_text(), file="input.dcm")
    return deck.cases[0], folder.joinpath("datcom.out").read_text()


@pytest.mark.shared
@pytest.mark.parametrize("mach, reynolds", [("1.400", 2.6683e6), ("2.500", 4.2644e5)])
def test_datcom_example_2_case_1_supersonic_wing_alone(mach, reynolds):
    # Reynolds numbers per ft as the page prints them (40000 and 90000 ft)
    case, report = _example_2()
    theirs = next(t for m, t in wing_alone_pages(report) if m == mach)
    planform = Planform.from_namelist(dict(case.namelists["WGPLNF"]))
    alpha = [float(a) for a in theirs["ALPHA"]]
    result = supersonic_wing_alone(
        planform, delta_y=_number(case, "WGSCHR", "DELTAY"), leading_edge_radius=_number(case, "WGSCHR", "LERI"),
        mach=float(mach), reynolds_per_ft=reynolds, alpha_deg=alpha, sref=_number(case, "OPTINS", "SREF"),
        cbarr=_number(case, "OPTINS", "CBARR"), blref=_number(case, "OPTINS", "BLREF"),
        xcg=_number(case, "SYNTHS", "XCG"),
        xw=_number(case, "SYNTHS", "XW"), incidence_deg=_number(case, "SYNTHS", "ALIW"),
        thickness_ratio=_number(case, "WGSCHR", "TCEFF"))
    checked = 0
    for name in COMPUTED:
        values, flags = result.columns[name]
        for i, token in enumerate(theirs[name]):
            if token in ("", "NDM"):
                assert flags[i] != 0, (name, i, token)
                continue
            assert matches(values[i], token), (name, alpha[i], values[i], token)
            checked += 1
    assert checked == 8 * 11 - 4 - 10  # CM NDM from 12 deg (alpha + ALIW > 0.175 rad), CMA first row only
    assert result.columns["CYB"][1][0] == 2 and result.columns["CNB"][1][0] == 2  # NDM, as printed
    assert not result.missing


def test_detachment_deflection_matches_naca_tr_1135():
    # NACA TR 1135 oblique-shock charts: maximum deflection 22.97 deg at
    # M 2, 12.11 deg at M 1.5 (gamma 1.4); printed to 0.01 deg
    assert math.degrees(detachment_deflection(2.0)) == pytest.approx(22.97, abs=0.01)
    assert math.degrees(detachment_deflection(1.5)) == pytest.approx(12.11, abs=0.01)


@pytest.mark.parametrize("aspect_tan", [1.0, 3.0, 6.0])
@pytest.mark.parametrize("taper", [0.0, 0.5, 1.0])
def test_supersonic_edge_far_right_is_the_two_dimensional_limit(aspect_tan, taper):
    # beta CNa -> 4 (Ackeret) as the leading edge becomes highly supersonic
    assert charts.theoretical_normal_force(30.0, aspect_tan, taper) == pytest.approx(4.0, abs=1e-9)


def test_forward_swept_wings_are_declined():
    common = dict(delta_y=2.0, leading_edge_radius=0.01, mach=2.0, reynolds_per_ft=1e6, alpha_deg=[0.0, 2.0],
                  sref=10.0, cbarr=2.0, blref=4.0, xcg=2.0)
    forward = Planform.from_namelist(dict(CHRDTP=1.0, SSPNE=2.0, SSPN=2.0, CHRDR=2.0, SAVSI=-30.0, CHSTAT=0.0))
    with pytest.raises(MethodNotImplemented):
        supersonic_wing_alone(forward, **common)


def test_lift_is_odd_in_alpha_without_incidence():
    planform = Planform.from_namelist(dict(CHRDTP=3.0, SSPNE=9.0, SSPN=9.0, CHRDR=9.0, SAVSI=30.0, CHSTAT=0.0))
    alpha = np.array([-12.0, -6.0, 0.0, 6.0, 12.0])
    for mach in (1.5, 2.2, 3.2):
        r = supersonic_wing_alone(planform, delta_y=1.5, leading_edge_radius=0.005, mach=mach, reynolds_per_ft=2e6,
                                  alpha_deg=alpha, sref=108.0, cbarr=6.5, blref=18.0, xcg=5.0)
        cl = r.columns["CL"][0]
        np.testing.assert_allclose(cl, -cl[::-1], atol=1e-12)
        np.testing.assert_allclose(r.columns["CD"][0], r.columns["CD"][0][::-1], atol=1e-12)
