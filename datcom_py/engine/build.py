"""Component build-up: the configurations the Fortran prints for a case, in
its order, and the pages the engine can compute for each of them.

Reference: the Fortran's routine CHECK ("SET IOM PRINT FLAGS": PBODY,
PWING, PHT, PVT, PVF, PBW, PBH, PBV, PBWH, PBWV, PBWHV from BODY, WGPLNF,
HTPLNF, VTPLNF/TVTPAN, VFPLNF and BUILD), routine OUTPUT (per flight
point, one page per flag in the order body, wing, horizontal tail,
vertical tail, ventral fin, body-wing, body-horizontal tail, body-vertical
tail, body-wing-horizontal tail, body-wing-vertical tail, complete) and
the names routine HEADR prints (FORMATs 1280-1920), lkampoli/DATCOM
DIGITAL/datcom.f. Order checked on ``shared/oracle`` lkampoli__ex3 and
katiakms__for005: the section pages once (wing, horizontal tail, vertical
tail, ventral fin), then per flight point every configuration's page.

The loop over these pages is ``engine.configurations.build_up_pages``:
each configuration's page comes from its ``component_page`` builder in
``engine.configurations.CONFIGURATIONS`` (``engine.components``), the
section pages from ``engine.components.SECTION_BUILDERS``. A page without
a builder, or whose builder raises, prints as a marked error page naming
what is missing, never as invented numbers.
"""

from __future__ import annotations

from datcom_py.engine.components import SECTION_BUILDERS, Build, needs_section_page
from datcom_py.engine.pages import error_page
from datcom_py.errors import NoMethod, UnsupportedConfiguration
from datcom_py.results import Note, Page

# EXPRnn variables (experimental data replacing a method's result) and the
# components whose pages they change; a page containing one is not computed
EXPERIMENT_COMPONENTS = {
    "B": ("CDB", "CLB", "CMB", "CLAB", "CMAB"),
    "W": ("CDW", "CLW", "CMW", "CLAW", "CMAW", "ALPOW", "ALPLW", "ACLMW", "CLMW"),
    "H": ("CDH", "CLH", "CMH", "CLAH", "CMAH", "ALPOH", "ALPLH", "ACLMH", "CLMH"),
    "WB": ("CDWB", "CLWB", "CMWB", "CLAWB", "CMAWB"),
    "D": ("QOQINF", "EPSLON", "DEODA"),
    "V": ("CDV",),
}
# namelists that add pages of their own after the configurations' pages
EXTRA_PAGE_NAMELISTS = {"SYMFLP": "FLAP", "ASYFLP": "CONTROL", "PROPWR": "POWER EFFECTS",
                        "JETPWR": "POWER EFFECTS", "CONTAB": "CONTROL TAB"}
SURFACE_NAMES = (("WGPLNF", "WING"), ("HTPLNF", "HORIZONTAL TAIL"), ("VTPLNF", "VERTICAL TAIL"),
                 ("VFPLNF", "VENTRAL FIN"))


def _vertical_name(case, prefix: str, *, ventral: bool) -> str:
    """HEADR's name for a configuration with a vertical tail, a twin
    vertical panel ($TVTPAN) and/or a ventral fin (FORMATs 1320, 1450,
    1530-1560, 1640, 1660-1700, 1810-1920)."""
    vt, twin = case.has("VTPLNF"), case.has("TVTPAN")
    parts = [prefix] if prefix else []
    if vt:
        parts.append("VERTICAL TAIL")
    if ventral and case.has("VFPLNF"):
        parts.append("VENTRAL FIN")
    if twin:
        parts.append("TWIN VERTICAL PANEL")
    return "-".join(parts)


def _complete_name(case) -> str:
    """HEADR's name of the body-wing-horizontal tail-vertical tail page
    (ICONF 10): the vertical tail after the horizontal tail, unless a
    ventral fin or a twin panel puts it after (FORMATs 1450, 1550-1560, 1890-1920)."""
    if case.has("VFPLNF") or case.has("TVTPAN"):
        return _vertical_name(case, "WING-BODY-HORIZONTAL TAIL", ventral=True)
    return "WING-BODY-VERTICAL TAIL-HORIZONTAL TAIL"


def print_flags(case) -> dict[str, bool]:
    """CHECK's print flags, then OUTPUT's condition for each page (which adds
    every component page of the components present when BUILD is set)."""
    bo, wg, ht = case.has("BODY"), case.has("WGPLNF"), case.has("HTPLNF")
    vtpl, vf, build = case.has("VTPLNF"), case.has("VFPLNF"), case.build
    vt = vtpl or case.has("TVTPAN")
    p = dict.fromkeys(("B", "W", "H", "V", "F", "BW", "BH", "BV", "BWH", "BWV", "BWHV"), False)
    if not bo or build:
        p.update(B=bo, W=wg, H=ht, F=vf, V=vt)
    if bo:
        if not wg or build:
            p["BW"] |= wg
            p["BH"] |= ht
            p["BV"] |= vt
            p["BWH"] |= wg and ht
            p["BWV"] |= wg and vt
            p["B"] |= not ht and not vt
        if wg:
            p["BWHV"] |= ht and vt
            p["BWV"] |= not ht and vt
            p["BWH"] |= ht and not vt
            p["BW"] |= not ht and not vt
    also = {"B": bo, "W": wg, "H": ht, "V": vtpl, "F": vf, "BW": bo and wg, "BH": bo and ht,
            "BV": bo and vtpl, "BWH": bo and wg and ht, "BWV": bo and wg and vtpl, "BWHV": False}
    return {k: p[k] or (build and also[k]) for k in p}


def printed_configurations(case) -> list[str]:
    """The configurations whose pages the Fortran prints at each flight
    point of ``case``, in its order (routine OUTPUT)."""
    names = {"B": "BODY ALONE", "W": "WING ALONE", "H": "HORIZONTAL TAIL",
             "V": _vertical_name(case, "", ventral=False), "F": "VENTRAL FIN", "BW": "WING-BODY",
             "BH": "BODY-HORIZONTAL TAIL", "BV": _vertical_name(case, "BODY", ventral=True),
             "BWH": "WING-BODY-HORIZONTAL TAIL", "BWV": _vertical_name(case, "WING-BODY", ventral=True),
             "BWHV": _complete_name(case)}
    flags = print_flags(case)
    return [names[k] for k in names if flags[k] and names[k]]


def components_of(config: str) -> set[str]:
    """The component letters (B W H V F) of a configuration name."""
    text = config.replace("WING-BODY", "WING-BODY ").replace("BODY ALONE", "BODY")
    out = set()
    for word, letter in (("BODY", "B"), ("WING", "W"), ("HORIZONTAL", "H"), ("VERTICAL", "V"),
                         ("VENTRAL", "F")):
        if word in text:
            out.add(letter)
    return out


def experiment_blocks(case, config: str) -> list[str]:
    """The EXPRnn namelists whose experimental data replace results of
    ``config`` (a wing-body value changes every configuration with both)."""
    parts = components_of(config)
    found = []
    for name, values in case.namelists.items():
        if not name.startswith("EXPR"):
            continue
        for key, variables in EXPERIMENT_COMPONENTS.items():
            letters = {"WB": {"W", "B"}, "D": {"W", "H"}}.get(key, {key})
            if letters <= parts and any(v in values for v in variables):
                found.append(name)
                break
    return sorted(set(found))


def component_error(point, config: str, caseid: str, message: str) -> Page:
    page = error_page(point, config, caseid, message)
    page.title = "component"
    return page


def section_prologue(build: Build) -> tuple[list[Page], list[str]]:
    """The section pages of every surface present, in the Fortran's order;
    a marked note for one the engine cannot make."""
    pages, errors = [], []
    for namelist, name in SURFACE_NAMES:
        if not build.case.has(namelist):
            continue
        builder = SECTION_BUILDERS.get(name)
        try:
            if builder is None:
                if needs_section_page(build.case, namelist):
                    raise UnsupportedConfiguration("no section module for this surface yet")
                continue
            pages += builder(build)
        except NoMethod as exc:
            message = f"{name} SECTION DEFINITION: {exc}"
            errors.append(message)
            pages.append(Page(kind="error", configuration=f"{name} SECTION DEFINITION", title="component",
                              notes=[message]))
    return pages, errors


def blocked(build: Build, config: str) -> str | None:
    """Why the page of ``config`` cannot be made at all (experimental data
    replacing results, ground effects), or None."""
    expr = experiment_blocks(build.case, config)
    if expr:
        return f"experimental data ({', '.join(expr)}) replacing results is not implemented yet"
    if build.case.has("GRNDEF") and components_of(config) & {"W", "H"}:
        return "ground effects ($GRNDEF) are not implemented yet"
    return None


def extra_pages_note(case) -> list[Page]:
    """A marked line for the pages the Fortran adds after the configurations
    (flaps, controls, power, ground effect, trim, dynamic derivatives)."""
    kinds = sorted({label for name, label in EXTRA_PAGE_NAMELISTS.items() if case.has(name)})
    if case.trim:
        kinds.append("TRIM")
    if case.part:
        kinds.append("AUXILIARY AND PARTIAL OUTPUT")
    if not kinds:
        return []
    return [Page(kind="note", marks=[Note(f"{', '.join(kinds)} PAGES", "NOT IMPLEMENTED YET",
                                          verb="NOT PRINTED")])]
