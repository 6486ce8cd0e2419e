"""The "<SURFACE> SECTION DEFINITION" page of the airfoil-section module.

Layout copied from the Fortran's reports (``shared/oracle-gen/gen_wing_*``,
``gen_section_*``, ``gen_cranked_005``): each label right-aligned to an
``=`` in column 57 and its value in F10.5, one MACH line per Mach number
(F7.4, then slope and XAC in F10.5), or the crest-critical block once a
Mach number exceeds the section's crest-critical Mach number.
"""

from __future__ import annotations

import math

from datcom_py.results import Flag, Page

TITLE = "1" + " " * 29 + "AUTOMATED STABILITY AND CONTROL METHODS PER APRIL 1976 VERSION OF DATCOM   "
# the Fortran's title columns per surface
TITLES = {"WING": 56, "HORIZONTAL TAIL": 51, "VERTICAL TAIL": 52, "VENTRAL FIN": 53}
EQUALS = 56  # 0-based column of the "=" of each labelled line
SCALARS = (("IDEAL ANGLE OF ATTACK", "DEG."), ("ZERO LIFT ANGLE OF ATTACK", "DEG."),
           ("IDEAL LIFT COEFFICIENT", ""), ("ZERO LIFT PITCHING MOMENT COEFFICIENT", ""),
           ("MACH ZERO LIFT-CURVE-SLOPE", "/DEG."), ("LEADING EDGE RADIUS", "FRACTION CHORD"),
           ("MAXIMUM AIRFOIL THICKNESS", "FRACTION CHORD"), ("DELTA-Y", "PERCENT CHORD"))
CREST = (("CREST CRITICAL MACH", ""), ("LOCATION", "FRACTION CHORD"), ("LIFT-CURVE-SLOPE", "/DEG."))
EXCEEDED = "0" + " " * 36 + "*** CREST CRITICAL MACH NUMBER EXCEEDED ***"


def _f(cell, width: int, decimals: int) -> str:
    """A value in Fw.d; a missing one blank (``NDM`` where DATCOM has no
    method), as the Fortran prints this page; a value that is not finite
    prints as a missing one, never as a number."""
    if cell is None or not cell.is_value or not math.isfinite(cell.value):
        text = "NDM" if cell is not None and cell.flag is Flag.NDM else ""
        return text.rjust(width)
    text = f"{cell.value:{width}.{decimals}f}"
    return text if len(text) <= width else "*" * width


def labelled(label: str, cell, unit: str, control: str = " ") -> str:
    line = control + label.rjust(EQUALS - 2) + " =" + _f(cell, 10, 5)
    return line + (" " + unit if unit else "")


def section_lines(page: Page) -> list[str]:
    name = page.configuration
    lines = [TITLE, " " * TITLES.get(name, 56 - len(name) // 2) + f"{name} SECTION DEFINITION"]
    for k, (label, unit) in enumerate(SCALARS):
        lines.append(labelled(label, page.scalars.get(label), unit, "0" if k == 0 else " "))
        lines.append("")
    lines.append("")
    for mach, slope, xac in page.block("mach").rows:
        lines.append("0" + " " * 25 + "MACH=" + _f(mach, 7, 4) + " LIFT-CURVE-SLOPE =" + _f(slope, 10, 5)
                     + " /DEG.      XAC =" + _f(xac, 10, 5))
    if "CREST CRITICAL MACH" in page.scalars:
        lines.append(EXCEEDED)
        for label, unit in CREST:
            lines += ["", labelled(label, page.scalars[label], unit)]
    return lines
