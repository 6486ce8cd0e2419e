"""The classical (Digital DATCOM) wing-alone CL(alpha) of a validation wing.

A ``neely_wing.WingCase`` is written as a wing-alone deck (``deck_text``);
the command (``datcom_py.cli.validate``) runs it through the one deck
boundary (``parsers.dcm.read_deck``) and the engine, and ``from_results``
takes the CL column, so the classical column of a validation table is what
``datcom-py`` prints for the same wing, not a formula of its own:

- $WGPLNF: CHRDR, CHRDTP and SSPN = b/2 of the case (lengths in ft), the
  quarter-chord line unswept (SAVSI = 0 at CHSTAT = 0.25, as the lifting
  line's straight quarter-chord line), TWISTA = the tip's linear twist,
  no dihedral; $OPTINS SREF = b^2/AR, CBARR = the mean aerodynamic chord,
  BLREF = b; $FLTCON MACH and RNNUB = Re / MAC (per ft).
- One section: DATCOM takes a single airfoil per wing, so the wing gets the
  section at the mean aerodynamic chord's station (thickness interpolated
  linearly between root and tip, rounded to the whole percent; camber digits
  of the root), e.g. NACA 4416 -> 4412 at eta 0.43 gives NACA 4414.
- Alpha: DATCOM holds 20 angles a case, so two cases: -6..12 deg by 1 deg
  and 12.5..22 deg by 0.5 deg (the stall region). CLmax is the CL of the
  first local maximum of the printed curve (the stall, 0.5 deg apart near
  it); DATCOM's curve past stall can rise again (thesis wing at M 0.35) and
  is not taken. No peak inside the schedule gives no CLmax (None, NDM).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

SCHEDULES = (tuple(float(a) for a in range(-6, 13)), tuple(12.5 + 0.5 * k for k in range(20)))


@dataclass(frozen=True)
class ClassicalWing:
    alpha_deg: np.ndarray
    lift_coefficient: np.ndarray
    clmax: float | None
    alpha_clmax_deg: float | None
    section: str
    deck: str


def mac_section(case) -> str:
    """The NACA 4-digit card of the section at the MAC station."""
    root, tip = case.root_airfoil.split("-")[-1], case.tip_airfoil.split("-")[-1]
    t_root, t_tip = int(root[2:]), int(tip[2:])
    thickness = round(t_root + (t_tip - t_root) * case.mac_eta)
    return f"NACA-W-4-{root[:2]}{thickness:02d}"


def deck_text(case) -> str:
    """The wing-alone deck of ``case`` (two cases, one per alpha schedule)."""
    cards = []
    for alphas in SCHEDULES:
        schedule = ", ".join(f"{a:.1f}" for a in alphas)
        cards += [f" $FLTCON NMACH=1.0, MACH(1)={case.mach:.4f}, NALPHA={len(alphas)}.0,",
                  *_wrapped(f"ALSCHD(1)={schedule},"),
                  f"   RNNUB(1)={case.reynolds / case.mac:.6E}$",
                  f" $OPTINS SREF={case.span ** 2 / case.aspect_ratio:.6f}, CBARR={case.mac:.6f}, "
                  f"BLREF={case.span:.6f}$",
                  " $SYNTHS XCG=0.0, XW=0.0, ZW=0.0, ALIW=0.0$",
                  f" $WGPLNF CHRDR={case.root_chord:.6f}, CHRDTP={case.tip_chord:.6f},",
                  f"   SSPN={case.span / 2:.6f}, SSPNE={case.span / 2:.6f}, SAVSI=0.0, CHSTAT=0.25,",
                  f"   TWISTA={case.geometric_twist_deg:.4f}, DHDADI=0.0, TYPE=1.0$",
                  mac_section(case),
                  f"CASEID CLASSICAL {case.label[:50].upper()}",
                  "NEXT CASE"]
    return "\n".join(cards) + "\n"


def _wrapped(text: str, width: int = 70) -> list[str]:
    lines, current = [], "  "
    for word in text.split(" "):
        if len(current) + len(word) + 1 > width:
            lines.append(current)
            current = "  "
        current += " " + word
    return lines + [current]


def from_results(case, results, text: str) -> ClassicalWing:
    """The wing-alone static page's CL column of both cases of ``results``
    (the engine's run of ``deck_text(case)``, read by the caller at the deck
    boundary); ``DatcomError`` when a case computed no static page."""
    from datcom_py.errors import DatcomError

    alpha, cl = [], []
    for result in results.cases:
        page = next((p for p in result.pages if p.kind == "static"), None)
        if page is None:
            raise DatcomError(f"classical deck for {case.label}, case {result.index}: no static page"
                              + (f" ({'; '.join(result.errors)})" if result.errors else ""))
        block = page.blocks[0]
        for a, c in zip(block.column("ALPHA"), block.column("CL")):
            if a.is_value and c.is_value:
                alpha.append(a.value)
                cl.append(c.value)
    order = np.argsort(alpha)
    a_sorted, cl_sorted = np.asarray(alpha)[order], np.asarray(cl)[order]
    keep = np.concatenate([[True], np.diff(a_sorted) > 0])  # 12 deg only once
    a_sorted, cl_sorted = a_sorted[keep], cl_sorted[keep]
    peaks = [i for i in range(1, len(cl_sorted) - 1)
             if cl_sorted[i] >= cl_sorted[i - 1] and cl_sorted[i] > cl_sorted[i + 1]]
    clmax = float(cl_sorted[peaks[0]]) if peaks else None
    alpha_clmax = float(a_sorted[peaks[0]]) if peaks else None
    return ClassicalWing(a_sorted, cl_sorted, clmax, alpha_clmax, mac_section(case), text)


def describe(wing: ClassicalWing) -> str:
    peak = ("no stall peak inside the schedule" if wing.clmax is None else
            f"CLmax = {wing.clmax:.4f} at alpha = {wing.alpha_clmax_deg:.1f} deg (first peak of the printed CL)")
    return f"classical: Digital DATCOM wing alone (engine), one section {wing.section} (the MAC station's); {peak}"
