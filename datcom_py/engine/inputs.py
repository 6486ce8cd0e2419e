"""What the page builders read from a case, shared by every module of the
engine: a deck number with the engine's defaults (``number``), a surface's
airfoil section from its NACA card or coordinates (``deck_section``) and
the namelists of the wing and horizontal tail (``SURFACES``). The typed
aircraft model (issue 12, item 1) is to replace these readers; until then
they live here, below every builder, so no builder imports another to
read its inputs.
"""

from __future__ import annotations

import math

import numpy as np

from datcom_py.errors import CaseInputError, UnsupportedConfiguration
from datcom_py.geometry.airfoils import section_from_coordinates, section_from_designation

# configuration -> (planform, characteristics namelist, card letter, SYNTHS apex, incidence)
SURFACES = {
    "WING ALONE": ("WGPLNF", "WGSCHR", "W", "XW", "ALIW", "WING"),
    "HORIZONTAL TAIL": ("HTPLNF", "HTSCHR", "H", "XH", "ALIH", "HORIZONTAL TAIL"),
}


def number(case, namelist, name, default=None):
    """The deck's value of ``namelist`` ``name`` as a float (the first
    element of an array), ``default`` when it is not given."""
    value = case.get(namelist, name)
    if isinstance(value, tuple):
        value = value[0] if value else None
    if value is None or (isinstance(value, float) and math.isnan(value)):
        return default
    return float(value)


def deck_section(case, characteristics: str, letter: str):
    """The airfoil section of a surface: its NACA card, else the coordinates
    of its characteristics namelist (XCORD with YUPPER/YLOWER, or MEAN/THICK
    when TYPEIN = 2; LERI for the wing and horizontal tail)."""
    card = next((s for s in case.sections if s.component == letter), None)
    if card is not None:
        if card.series.upper() == "S":
            raise UnsupportedConfiguration("supersonic (NACA-S) section cards are not implemented yet")
        return section_from_designation(card.text or f"NACA-{letter}-{card.series}-{card.designation}")
    values = case.namelists.get(characteristics, {})
    if "XCORD" not in values:
        raise UnsupportedConfiguration(f"{characteristics} without coordinates (section characteristics "
                                       "given directly) is not implemented yet")
    x = [v for v in values["XCORD"] if not math.isnan(v)]
    n = int(round(number(case, characteristics, "NPTS", len(x))))
    leri = number(case, characteristics, "LERI")

    def arr(name):
        if name not in values:  # XCORD without its partner (parsers.dcm does not check it yet)
            raise CaseInputError(f"${characteristics} XCORD needs {name}")
        return np.asarray(values[name][:n], dtype=float)

    if number(case, characteristics, "TYPEIN", 1.0) == 2.0:
        mean = arr("MEAN" if "MEAN" in values else "YUPPER")
        thick = arr("THICK" if "THICK" in values else "YLOWER")
        return section_from_coordinates(x[:n], mean=mean, thickness=thick, le_radius=leri)
    return section_from_coordinates(x[:n], upper=arr("YUPPER"), lower=arr("YLOWER"), le_radius=leri)
