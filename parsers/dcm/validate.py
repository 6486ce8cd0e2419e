"""What a case's values must be for DATCOM's methods to take them: the
checks the reader makes on each case once its namelists are read, so that
``check`` and ``run`` refuse the same cases.

Every problem is located at the card and column where the value was given
(or where its partner was, when the value is missing). Severity follows the
Fortran: where it computes anyway and our engine gives finite numbers, the
problem is a warning and the case runs as there; where a method would
divide by zero, take the root of a negative number or overflow (the Fortran
prints NaN, garbage or stops), it is an error and the case is not run.

The limits are the Fortran's array sizes (lkampoli/DATCOM
``DIGITAL/datcom.f``, the namelist tables of ``datcom_py.namelists``):
NMACH, NALT, NALPHA and the body's NX at most 20, NPTS (airfoil points) at
most 50, NDELTA at most 9, NGH, HNDLTA and NT at most 10.
"""

from __future__ import annotations

import math
from typing import Iterator

from datcom_py.errors import DeckError
from datcom_py.namelists import namelist_table

CODES = frozenset({"value", "count", "limit", "missing"})  # the codes of these checks
UNUSED = 1.0e-30  # the Fortran's "no value" marker
# a length whose cube (a volume, a chord-squared integral over the span)
# still fits a REAL*4: 3.4028235e38 ** (1/3)
LENGTH_MAX = 6.9e12
VALUE_MAX = 1.8e19  # any other real: its square still fits a REAL*4
SQUARE_TINY = 1.1e-19
# geometric altitudes the 1962 standard atmosphere covers (datcom_py.atmosphere) [ft]
ALTITUDE_RANGE = (-16404.0, 2296588.0)  # below it the square of a value is 0 in REAL*4
PLANFORMS = ("WGPLNF", "HTPLNF", "VTPLNF", "VFPLNF")
SECTIONS = {"WGSCHR": "W", "HTSCHR": "H", "VTSCHR": "V", "VFSCHR": "F"}
# count variable -> (its limit, the arrays it counts, what one element is)
COUNTS = {
    "FLTCON": {"NALPHA": (20, ("ALSCHD",), "angles of attack"),
               "NMACH": (20, ("MACH", "VINF"), "Mach numbers"),
               "NALT": (20, ("ALT", "PINF"), "altitudes")},
    "BODY": {"NX": (20, ("X",), "body stations")},
    "SYMFLP": {"NDELTA": (9, ("DELTA",), "deflections")},
    "ASYFLP": {"NDELTA": (9, ("DELTAL", "DELTAR", "DELTAD", "DELTAS", "XSOC"),
                          "deflections")},
    "GRNDEF": {"NGH": (10, ("GRDHT",), "ground heights")},
    "HYPEFF": {"HNDLTA": (10, ("HDELTA",), "flap deflections")},
    "TRNJET": {"NT": (10, ("TIME",), "time values")},
}
# arrays whose missing elements the Fortran fills with its "unused" value
# and computes with (shared/oracle/lkampoli__ex1: NALPHA = 11, ten angles)
PADDED = {"ALSCHD": " (the Fortran takes each missing angle as 1E-30 deg and prints NDM "
                    "on its row)",
          "ALT": " (the Fortran takes each missing altitude as 0)"}
for _name in SECTIONS:
    COUNTS[_name] = {"NPTS": (50, ("XCORD",), "section points")}


class _Case:
    """One case's values and where they were given."""

    def __init__(self, case, where, file: str) -> None:
        self.case = case
        self.where = where
        self.file = file
        self.found: list[DeckError] = []

    def value(self, namelist: str, name: str):
        """A scalar as a float (``None`` when not given)."""
        value = self.case.get(namelist, name)
        if value is None or isinstance(value, bool):
            return None
        if isinstance(value, tuple):
            value = value[0] if value else math.nan
        value = float(value)
        return None if math.isnan(value) else value

    def elements(self, namelist: str, name: str) -> dict[int, float]:
        """The elements given of an array, 0-based index -> value."""
        value = self.case.get(namelist, name)
        if value is None or isinstance(value, bool):
            return {}
        seq = value if isinstance(value, tuple) else (value,)
        return {i: float(v) for i, v in enumerate(seq) if not math.isnan(float(v))}

    def add(self, message: str, namelist: str, name: str | None, index: int | None = None,
            code: str = "value", severity: str = "error") -> None:
        line, column, card = self._position(namelist, name, index)
        self.found.append(DeckError(message, file=self.file, line=line, column=column,
                                    namelist=namelist, variable=name, code=code, card=card,
                                    severity=severity))

    def _position(self, namelist: str, name: str | None, index: int | None):
        places = self.where.get(namelist, {}).get(name or "", {})
        if places:
            place = places.get(index) if index is not None else None
            return place or places[min(places)]
        for places in self.where.get(namelist, {}).values():  # the namelist's first value
            first = min(places.values())
            return first
        source = self.case.source
        return (source.line if source and source.line else 1), 1, ""


def validate_case(case, where, file: str) -> list[DeckError]:
    """Every problem of ``case`` (a ``model.Case``) that the namelist reader
    cannot see: counts, limits, values out of a method's domain, missing
    partners. ``where[namelist][variable][index]`` = (line, column, card)."""
    check = _Case(case, where, file)
    _magnitudes(check)
    for namelist, counts in COUNTS.items():
        if case.has(namelist):
            for name, spec in counts.items():
                _count(check, namelist, name, *spec)
    if case.has("FLTCON"):
        _flight(check)
    elif any(case.has(nl) for nl in ("LARWB", "TRNJET", "HYPEFF")):
        # DATCOM's MAJERR skips these cases; the flight check then finds no speed
        check.add("no flight conditions: the case needs FLTCON with a speed (MACH or VINF)",
                  "FLTCON", None, code="missing")
    if case.has("OPTINS"):
        for name, what in (("SREF", "reference area"), ("CBARR", "reference length"),
                           ("BLREF", "reference span")):
            _positive(check, "OPTINS", name, what)
    for namelist in PLANFORMS:
        if case.has(namelist):
            _planform(check, namelist)
    if case.has("BODY"):
        _body(check)
    for namelist in SECTIONS:
        if case.has(namelist):
            _coordinates(check, namelist)
    for namelist in ("SYMFLP", "ASYFLP"):
        if case.has(namelist):
            _flap(check, namelist)
    _transonic_section(check)
    return check.found


def _magnitudes(check: _Case) -> None:
    """Reals too large for the methods: angles beyond one turn (TWISTA =
    1E19 divided by zero), values whose square overflows a REAL*4 (DELTAY =
    1E30 printed NaN) and lengths whose cube does (the volumes and chord
    integrals: SSPN = 1E30, CHRDTP = 1E19). The Fortran prints garbage there,
    our engine overflows or divides by an overflowed 0."""
    for namelist in check.case.namelists:
        for name, variable in (namelist_table(namelist) or {}).items():
            if variable.type != "real" or variable.alias_of:
                continue
            for index, value in sorted(check.elements(namelist, name).items()):
                reason = _too_large(variable.unit, value)
                if reason:
                    label = f"{name}({index + 1})" if variable.is_array else name
                    check.add(f"{label} = {value:.4g}{reason}", namelist, name, index)
                    break


def _too_large(unit: str, value: float) -> str:
    if unit == "angle" and abs(value) > 360.0:
        return " deg: an angle beyond one turn (the methods take its sine and cosine)"
    if abs(value) > VALUE_MAX:
        return f": its square overflows the Fortran's REAL*4 (values up to {VALUE_MAX:.2g})"
    if unit == "length" and abs(value) > LENGTH_MAX:
        return (f" ft: the volumes formed from a length this large overflow the Fortran's "
                f"REAL*4 (lengths up to {LENGTH_MAX:.2g} ft)")
    return ""


# ----------------------------------------------------------------- counts


def _count(check: _Case, namelist: str, name: str, limit: int, arrays: tuple[str, ...],
           what: str) -> None:
    value = check.value(namelist, name)
    if value is None:
        return
    count = int(value + 0.5)
    if count > limit:
        check.add(f"{name} = {count}: DATCOM holds at most {limit} {what}", namelist, name,
                  code="limit")
        return
    if count < 1:
        check.add(f"{name} = {_show(value)}: at least one of the {what} is needed",
                  namelist, name, code="count")
        return
    given = [a for a in arrays if check.elements(namelist, a)]
    if not given:
        return  # which arrays are needed depends on the rest (checked there)
    array = given[0]
    elements = check.elements(namelist, array)
    missing = [i for i in range(count) if i not in elements]
    if missing:
        have = len([i for i in elements if i < count])
        message = (f"{name} = {count} but {array} gives {have} value(s): "
                   f"{array}({missing[0] + 1}) is not given")
        if array in PADDED:  # the Fortran computes with its "unused" value there
            check.add(message + PADDED[array], namelist, name, code="count", severity="warning")
        else:
            check.add(message, namelist, name, code="count")
    # values beyond the count are not used: common with SAVE (a case keeps
    # the MACH list of the one before and sets NMACH=1), so nothing is said


def _count_of(check: _Case, namelist: str, name: str, array: str) -> int:
    """The count in force for ``array``: ``name`` when given, else the
    number of elements given."""
    value = check.value(namelist, name)
    elements = check.elements(namelist, array)
    if value is not None:
        return max(0, int(value + 0.5))
    return (max(elements) + 1) if elements else 0


def _used(check: _Case, namelist: str, name: str, array: str) -> Iterator[tuple[int, float]]:
    count = _count_of(check, namelist, name, array)
    for index, value in sorted(check.elements(namelist, array).items()):
        if index < count:
            yield index, value


def _show(value: float) -> str:
    return f"{value:g}"


# ----------------------------------------------------------------- flight


def _flight(check: _Case) -> None:
    fl = "FLTCON"
    speeds = [("MACH", "Mach number")]
    if not check.elements(fl, "MACH"):
        speeds = [("VINF", "speed")]
    for name, what in speeds + [("RNNUB", "Reynolds number per unit length"),
                                ("PINF", "pressure"), ("TINF", "temperature")]:
        counter = "NALT" if name in ("PINF", "TINF") else "NMACH"
        for index, value in _used(check, fl, counter, name):
            if not _divisor(value):
                check.add(f"{name}({index + 1}) = {_show(value)}: the {what} must be "
                          f"positive{_tiny_note(value)}", fl, name, index)
    for index, value in _used(check, fl, "NALT", "ALT"):
        if not ALTITUDE_RANGE[0] <= value <= ALTITUDE_RANGE[1]:
            check.add(f"ALT({index + 1}) = {_show(value)} ft: beyond the 1962 standard "
                      f"atmosphere ({_show(ALTITUDE_RANGE[0])} to {_show(ALTITUDE_RANGE[1])} ft)",
                      fl, "ALT", index)
            break
    rnnub = check.elements(fl, "RNNUB")
    nmach = max(1, _count_of(check, fl, "NMACH", "MACH" if check.elements(fl, "MACH") else "VINF"))
    # (a count beyond DATCOM's 20 is the count check's error; never iterate over it)
    missing = [i for i in range(nmach) if i not in rnnub] if rnnub and nmach <= 20 else []
    if missing:  # the methods take log10 of the Reynolds number
        check.add(f"RNNUB gives {nmach - len(missing)} of the {nmach} Mach numbers' Reynolds "
                  f"numbers: RNNUB({missing[0] + 1}) is not given", fl, "RNNUB", code="count")
    _angles(check)


def _divisor(value: float) -> bool:
    """A value the methods may divide by, squared: positive, and its
    square a REAL*4 that is not 0."""
    return value >= SQUARE_TINY


def _tiny_note(value: float) -> str:
    return (f" (it is, but its square underflows to 0 in REAL*4, and the methods divide "
            f"by it)" if 0.0 < value < SQUARE_TINY else "")


def _angles(check: _Case) -> None:
    """Repeated angles of attack, the Fortran's 1E-30 deg included where
    NALPHA is larger than the angles given: the derivatives are differences
    between neighbouring angles, and a repeated angle makes them 0/0."""
    fl = "FLTCON"
    given = check.elements(fl, "ALSCHD")
    nalpha = _count_of(check, fl, "NALPHA", "ALSCHD")
    special = any(check.case.has(nl) for nl in ("LARWB", "TRNJET", "HYPEFF"))
    # (without SYNTHS, DATCOM's own check, MAJERR, aborts the case first and says so)
    components = any(check.case.has(nl) for nl in ("BODY",) + PLANFORMS)
    if not given and check.case.has(fl) and check.case.has("SYNTHS") and components \
            and not special:
        check.add("no angle of attack: FLTCON gives no ALSCHD (the methods tabulate over "
                  "the angles of attack)", fl, "NALPHA" if check.value(fl, "NALPHA") is not None
                  else None, code="missing")
        return
    if not given or nalpha > 20:
        return
    if nalpha == 1 and check.case.has("HTPLNF") and (check.case.has("WGPLNF")
                                                     or check.case.has("BODY")):
        check.add("one angle of attack with a horizontal tail: the tail's moment takes the "
                  "lift-curve slope ahead of it, a difference between two angles (0 with one)",
                  fl, "NALPHA" if check.value(fl, "NALPHA") is not None else "ALSCHD",
                  code="count")
        return
    if nalpha == 1 and check.case.damp and any(check.case.has(nl) for nl in PLANFORMS):
        check.add("one angle of attack with DAMP: the surfaces' dynamic derivatives take the "
                  "lift-curve slope, a difference between two angles (0 with one)",
                  fl, "NALPHA" if check.value(fl, "NALPHA") is not None else "ALSCHD",
                  code="count")
        return
    seen: dict[float, int] = {}
    for index in range(nalpha):
        alpha = given.get(index, UNUSED)
        if alpha in seen:
            first = seen[alpha]
            if index in given:
                check.add(f"ALSCHD({index + 1}) = {_show(alpha)} repeats ALSCHD({first + 1}): "
                          "the derivatives are differences between angles", fl, "ALSCHD",
                          index)
            else:
                check.add(f"NALPHA = {nalpha} but ALSCHD({first + 1}) and ALSCHD({index + 1}) "
                          "are not given: the Fortran takes both as 1E-30 deg, one angle twice "
                          "(its derivatives are then 0/0)", fl, "NALPHA", code="count")
            return
        seen[alpha] = index


def _positive(check: _Case, namelist: str, name: str, what: str) -> None:
    value = check.value(namelist, name)
    if value is not None and not _divisor(value):
        check.add(f"{name} = {_show(value)}: the {what} must be positive{_tiny_note(value)}",
                  namelist, name)


# --------------------------------------------------------------- planforms


def _planform(check: _Case, nl: str) -> None:
    _positive(check, nl, "CHRDR", "root chord")
    _positive(check, nl, "SSPN", "semi-span")
    _positive(check, nl, "SSPNE", "exposed semi-span")
    kind = check.value(nl, "TYPE")
    if kind is not None and round(kind) > 4:  # below 1 reads as straight (lkampoli__ex3: 0)
        check.add(f"TYPE = {_show(kind)}: the planform type is 1 (straight tapered), 2 "
                  "(double delta), 3 (cranked) or 4 (curved)", nl, "TYPE")
    _panels(check, nl, kind)
    lacking = [n for n in ("CHRDR", "CHRDTP", "SSPN") if check.value(nl, n) is None]
    if lacking:
        check.add(f"${nl} gives no {', '.join(lacking)}: a planform needs its root and tip "
                  "chords and its semi-span", nl, None, code="missing")
    for name, what in (("CHRDTP", "tip chord"), ("CHRDBP", "break chord"),
                       ("SSPNOP", "outboard semi-span")):
        value = check.value(nl, name)
        if value is not None and value < 0.0:
            check.add(f"{name} = {_show(value)}: the {what} must not be negative", nl, name)
    sspn, sspne = check.value(nl, "SSPN"), check.value(nl, "SSPNE")
    if sspn is not None and sspne is not None and sspne > sspn:
        check.add(f"SSPNE = {_show(sspne)} is larger than SSPN = {_show(sspn)}: the exposed "
                  "semi-span is part of the semi-span", nl, "SSPNE")
    sspnop = check.value(nl, "SSPNOP")
    if sspn is not None and sspnop is not None and sspnop > sspn:
        check.add(f"SSPNOP = {_show(sspnop)} is larger than SSPN = {_show(sspn)}", nl, "SSPNOP")
    for name in ("SAVSI", "SAVSO"):
        sweep = check.value(nl, name)
        if sweep is not None and abs(sweep) >= 90.0:
            check.add(f"{name} = {_show(sweep)} deg: a sweep angle must lie strictly between "
                      "-90 and 90 deg", nl, name)


def _panels(check: _Case, nl: str, kind: float | None) -> None:
    """An outboard panel needs both SSPNOP and CHRDBP; a cranked or double
    delta planform (TYPE 2, 3) has one. SSPNOP below ten times the Fortran's
    "unused" means one panel (its WTGEOM)."""
    outboard = check.value(nl, "SSPNOP")
    if outboard is not None and outboard < 10 * UNUSED:
        outboard = None
    if outboard is not None and check.value(nl, "CHRDBP") is None:
        check.add("SSPNOP is given without CHRDBP: an outboard panel needs its break chord",
                  nl, "SSPNOP", code="missing")
    if kind is not None and round(kind) in (2, 3) and outboard is None:
        label = "double delta" if round(kind) == 2 else "cranked"
        check.add(f"TYPE = {_show(kind)} ({label}) without SSPNOP and CHRDBP: the planform "
                  "needs its outboard panel", nl, "TYPE", code="missing")


# -------------------------------------------------------------------- body


def _pinched(check: _Case, name: str, sections: list[float]) -> None:
    """A section 0 between sections that are not: the nose and the tail may
    close (R = 0 at the ends), the body may not between them (the methods
    divide by the local section)."""
    for index in range(1, len(sections) - 1):
        if sections[index] <= 0.0 < max(sections[:index]):
            check.add(f"{name}({index + 1}) = {_show(sections[index])} inside the body: only "
                      "the first and the last station may have no cross section",
                      "BODY", name, index)
            return


def _body_sections(check: _Case, nx: int) -> None:
    """R, S, P, ZU and ZL at the NX stations: each given at every station
    (ZU, ZL only warned: shared/oracle/pydatcom__canard merges a second
    $BODY with NX = 19 into the ZU, ZL of 10 stations of the first, which
    the Fortran computes, its flight page printed), R, S and P not
    negative, and a cross section somewhere."""
    for name in ("R", "S", "P", "ZU", "ZL"):
        elements = check.elements("BODY", name)
        used = [v for i, v in elements.items() if i < nx]
        if elements and len(used) < nx:
            missing = min(i for i in range(nx) if i not in elements)
            message = (f"{name} gives {len(used)} of the NX = {nx} stations: "
                       f"{name}({missing + 1}) is not given")
            if name in ("ZU", "ZL"):  # the Fortran computes with its unused value there
                check.add(message + " (the Fortran computes with its unused value there; "
                          "datcom-py's body does not take a partial ZU, ZL yet)", "BODY", name,
                          code="count", severity="warning")
            else:
                check.add(message, "BODY", name, code="count")
        if name in ("ZU", "ZL"):
            continue
        negative = [i for i in sorted(elements) if i < nx and elements[i] < 0.0]
        if negative:
            check.add(f"{name}({negative[0] + 1}) = {_show(elements[negative[0]])} must not be "
                      "negative", "BODY", name, negative[0])
        if used and name != "P" and max(used) <= 0.0:
            what = "radius" if name == "R" else "area"
            check.add(f"every {name} is 0: the body has no cross section (the methods "
                      f"divide by its largest {what})", "BODY", name)
        elif name != "P" and len(used) == nx:
            _pinched(check, name, [elements[i] for i in range(nx)])


def _body(check: _Case) -> None:
    nx = _count_of(check, "BODY", "NX", "X")
    if check.elements("BODY", "X") and check.value("BODY", "NX") is None:
        check.add("X is given without NX, the number of body stations", "BODY", "X",
                  code="missing")
        return
    if 0 < nx < 2:
        check.add(f"NX = {nx}: a body needs at least two stations", "BODY", "NX",
                  code="count")
        return
    if nx > 20:
        return  # said by the limit check
    if nx >= 2 and not check.elements("BODY", "X"):
        check.add(f"NX = {nx} without the stations X: the body is not defined", "BODY", "NX",
                  code="missing")
        return
    stations = [v for i, v in sorted(check.elements("BODY", "X").items()) if i < nx]
    for i in range(1, len(stations)):
        if stations[i] < stations[i - 1]:
            check.add(f"X({i + 1}) = {_show(stations[i])} is ahead of X({i}) = "
                      f"{_show(stations[i - 1])}: the stations must not decrease",
                      "BODY", "X", i)
            break
    _body_sections(check, nx)
    _positive(check, "BODY", "BLN", "nose length")
    tail = check.value("BODY", "BLA")
    if tail is not None and tail < 0.0:
        check.add(f"BLA = {_show(tail)}: the afterbody length must not be negative", "BODY",
                  "BLA")
    given = {name for name in ("R", "S", "P") if check.elements("BODY", name)}
    if stations and given not in ({"R"}, {"S"}, {"R", "S", "P"}):
        have = ", ".join(sorted(given)) or "none of them"
        check.add(f"the body is not adequately defined: give R, or S, or R, S and P together "
                  f"with the stations X (this case gives {have})", "BODY", "X", code="missing")
    zu, zl = check.elements("BODY", "ZU"), check.elements("BODY", "ZL")
    if zu and zl and all(abs(zu.get(i, 0.0) - zl.get(i, 0.0)) <= 0.0 for i in range(nx)):
        # computed as given, finite (checked on shared/oracle/lkampoli__ex1 case 2)
        check.add("ZU and ZL are equal at every station: the body has no depth",
                  "BODY", "ZU", severity="warning")


# ---------------------------------------------------------------- sections


def _coordinates(check: _Case, nl: str) -> None:
    for name, what in (("LERI", "leading-edge radius"), ("TOVC", "thickness ratio")):
        value = check.value(nl, name)
        if value is not None and value < 0.0:  # the drag methods take its square root
            check.add(f"{name} = {_show(value)}: the {what} must not be negative", nl, name)
    for index, slope in sorted(check.elements(nl, "CLALPA").items()):
        if not _divisor(slope):
            check.add(f"CLALPA({index + 1}) = {_show(slope)}: the section lift-curve slope "
                      "must be positive (the methods divide by it)", nl, "CLALPA", index)
            break
    xcord = check.elements(nl, "XCORD")
    if not xcord:
        return
    npts = check.value(nl, "NPTS")
    used = sorted(xcord)[: int(round(npts))] if npts and npts >= 1 else sorted(xcord)
    if len(used) < 3:  # the mean-line slope is a difference over neighbouring points
        check.add(f"{'NPTS' if npts is not None else 'XCORD'} gives {len(used)} section "
                  "point(s): a section from coordinates needs at least 3", nl,
                  "NPTS" if npts is not None else "XCORD", code="count")
        return
    for before, after in zip(used, used[1:]):
        if not xcord[after] > xcord[before]:  # the section's slopes divide by the step
            check.add(f"XCORD({after + 1}) = {_show(xcord[after])} after XCORD({before + 1}) = "
                      f"{_show(xcord[before])}: the section stations must increase strictly",
                      nl, "XCORD", after)
            break
    # YUPPER and MEAN share one storage, as do YLOWER and THICK (TYPEIN says
    # which they are): shared/oracle/katiakms__for005 gives YUPPER with TYPEIN=2
    for names in (("YUPPER", "MEAN"), ("YLOWER", "THICK")):
        given = [n for n in names if check.elements(nl, n)]
        if not given:
            check.add(f"XCORD is given without {' or '.join(names)}: the section's contour "
                      "needs both", nl, "XCORD", code="missing")
            continue
        elements = check.elements(nl, given[0])
        chord = max(xcord.values()) - min(xcord.values())
        beyond = [i for i in sorted(elements) if abs(elements[i]) > chord]
        if beyond:
            check.add(f"{given[0]}({beyond[0] + 1}) = {_show(elements[beyond[0]])} is larger "
                      f"than the chord (the span of XCORD, {_show(chord)}): no airfoil section",
                      nl, given[0], beyond[0])
        if len(elements) != len(xcord):
            check.add(f"{given[0]} has {len(elements)} values and XCORD {len(xcord)}: the "
                      "coordinates must have the same length", nl, given[0], code="count")


# ------------------------------------------------------------------- flaps


def _flap(check: _Case, nl: str) -> None:
    surface = "HTPLNF" if check.case.has("HTPLNF") and not check.case.has("WGPLNF") \
        else "WGPLNF"
    sspn = check.value(surface, "SSPN")
    spanfi, spanfo = check.value(nl, "SPANFI"), check.value(nl, "SPANFO")
    if sspn is not None and spanfi is not None and spanfi >= sspn:
        check.add(f"SPANFI = {_show(spanfi)} is at or beyond the tip of the surface (${surface} "
                  f"SSPN = {_show(sspn)}): the flap has no span on it", nl, "SPANFI")
    elif sspn is not None and spanfo is not None and spanfo > sspn:
        # the Fortran computes (shared/oracle/do328__do328jet-1spd-1alt, SPANFO 33.2 > 32.6)
        check.add(f"SPANFO = {_show(spanfo)} is outboard of the surface (${surface} SSPN = "
                  f"{_show(sspn)}); the Fortran computes with it as given", nl, "SPANFO",
                  severity="warning")
    if spanfi is not None and spanfo is not None and spanfi > spanfo:
        check.add(f"SPANFI = {_show(spanfi)} is outboard of SPANFO = {_show(spanfo)}",
                  nl, "SPANFI")
    for name in ("CHRDFI", "CHRDFO"):
        value = check.value(nl, name)
        if value is not None and value < 0.0:
            check.add(f"{name} = {_show(value)}: a flap chord must not be negative", nl, name)


# ---------------------------------------------------------------- transonic


def _transonic_section(check: _Case) -> None:
    """The downwash at the horizontal tail of a case with a transonic Mach
    number takes the wing section's Mach-0 lift-curve slope CLAMO (the
    Fortran's CLMCH0 with TRANSN set): from the NACA card or the
    coordinates, else the deck must give it in $WGSCHR."""
    case = check.case
    if not (case.has("WGSCHR") and case.has("WGPLNF") and case.has("HTPLNF")):
        return
    if any(s.component == "W" for s in case.sections) or check.elements("WGSCHR", "XCORD"):
        return
    if check.value("WGSCHR", "CLAMO") is not None:
        return
    low = check.value("FLTCON", "STMACH") or 0.6
    high = check.value("FLTCON", "TSMACH") or 1.4
    for index, mach in _used(check, "FLTCON", "NMACH", "MACH"):
        if low < mach < high:
            check.add(f"MACH({index + 1}) = {_show(mach)} is transonic: the downwash at the "
                      "horizontal tail needs the wing section's Mach-0 lift-curve slope CLAMO "
                      "in $WGSCHR (no NACA card or coordinates give it)", "FLTCON", "MACH",
                      index, code="missing")
            return
