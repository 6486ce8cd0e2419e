"""``read_deck``: a ``.dcm`` deck into a :class:`datcom_py.model.Deck`.

Reference: the Fortran's input pass (``CONERR`` card check, ``INPUT`` /
``INPUTC`` case assembly, ``NAMER`` namelist reading; lkampoli/DATCOM
``DIGITAL/datcom.f``), re-implemented: cases end at ``NEXT CASE`` (a final
case without it still runs); ``SAVE`` carries a case's namelists and section
cards into the next case, which otherwise starts from nothing; ``DIM`` and
``DERIV`` stay in force until changed; the other control cards hold for
their case only.  An illegal control card or an unknown namelist name makes
the Fortran skip the case (``runnable=False``).
"""

from __future__ import annotations

import math
import re
from dataclasses import dataclass, field, replace
from os import PathLike
from pathlib import Path
from types import MappingProxyType

from datcom_py import units
from datcom_py.errors import DeckError
from datcom_py.model import Case, Deck, SectionCard, SourceRef
from datcom_py.namelists import namelist_table

from .cards import (Card, classify_control, cut_message, looks_datcomplus, make_card,
                    parse_section_card, split_lines)
from .namelist import BlockReader
from .source import DeckText, decode_deck, read_deck_text
from .validate import validate_case

DIALECTS = ("usaf", "datcomplus", "auto")
_NAMELIST_HEAD = re.compile(r" \$([A-Z0-9]*)")


@dataclass
class _CaseState:
    """What one case has read so far (deck units, sparse arrays)."""

    data: dict[str, dict[str, dict[int, object]]] = field(default_factory=dict)
    # where each element was given: where[namelist][variable][index] = (line, column, card)
    where: dict[str, dict[str, dict[int, tuple]]] = field(default_factory=dict)
    sections: list[SectionCard] = field(default_factory=list)
    cards: list[str] = field(default_factory=list)
    controls: dict[str, object] = field(default_factory=dict)
    dump: list[str] = field(default_factory=list)
    writes: list[str] = field(default_factory=list)
    runnable: bool = True
    first_line: int = 0
    content: bool = False  # any non-blank card
    saved_dim: str = ""  # the DIM of the SAVE case this one continues

    def carried(self) -> "_CaseState":
        """The state a case following a ``SAVE`` case starts from."""
        data = {nl: {v: dict(ix) for v, ix in block.items()} for nl, block in self.data.items()}
        where = {nl: {v: dict(ix) for v, ix in block.items()} for nl, block in self.where.items()}
        return _CaseState(data=data, where=where, sections=list(self.sections))

    def merge(self, name: str, values: dict[str, dict[int, object]],
              where: dict[str, dict[int, tuple]]) -> None:
        block = self.data.setdefault(name, {})
        for var, elements in values.items():
            block.setdefault(var, {}).update(elements)
        places = self.where.setdefault(name, {})
        for var, elements in where.items():
            places.setdefault(var, {}).update(elements)

    def add_section(self, section: SectionCard) -> None:
        self.sections = [s for s in self.sections if s.component != section.component]
        self.sections.append(section)


class _Reader:
    def __init__(self, file: str, dialect: str) -> None:
        self.file = file
        self.dialect = dialect
        self.problems: list[DeckError] = []
        self.cases: list[Case] = []
        self.state = _CaseState()
        self.block: BlockReader | None = None
        self.skipping = False  # inside an unknown namelist
        self.seen_namelist = False
        self.dim = "FT"
        self.deriv = "DEG"
        self.last_line = 0
        self.told: set[tuple[int, int, str]] = set()  # case checks already reported

    # ----------------------------------------------------------- problems
    def problem(self, card: Card, message: str, code: str, column: int = 1,
                severity: str = "error", fatal: bool = False, **kw) -> None:
        self.problems.append(DeckError(message, file=self.file, line=card.line,
                                       column=column, code=code, card=card.raw,
                                       severity=severity, **kw))
        if fatal:
            self.state.runnable = False

    # --------------------------------------------------------------- flow
    def read(self, cards: list[Card]) -> None:
        for i, card in enumerate(cards):
            self.last_line = card.line
            if not self.state.first_line:
                self.state.first_line = card.line
            if card.text.strip():
                self.state.content = True
            kind = card.kind
            if card.cut.strip() and (kind == "control" or (
                    kind == "continuation" and self.block is None and not self.skipping)):
                self.problem(card, cut_message(card), "column-80", column=81 + card.shift,
                             severity="warning")
            if kind == "control":
                following = cards[i + 1] if i + 1 < len(cards) else None
                self.control(card, blank_next=following is not None and not following.text.strip())
            elif kind == "namelist":
                self.state.cards.append(card.text)
                self.open_block(card)
            else:
                self.state.cards.append(card.text)
                self.continuation(card)
        self.end_case(final=True)

    def close_block(self) -> None:
        if self.block is not None:
            if self.block.fatal:
                self.state.runnable = False
            self.state.merge(self.block.name, self.block.values, self.block.where)
        self.block = None
        self.skipping = False

    def open_block(self, card: Card) -> None:
        if self.block is not None and not self.block.ended:
            self.problem(card, "missing namelist termination; $END added before this card",
                         "termination", severity="warning", namelist=self.block.name)
            self.state.cards.insert(len(self.state.cards) - 1, " $END")
        self.close_block()
        m = _NAMELIST_HEAD.match(card.text)
        name = m.group(1) if m else ""
        after = m.end() if m else 2
        if name == "END":
            return
        self.seen_namelist = True
        table = namelist_table(name)
        if table is None or (after < len(card.text) and card.text[after] != " "):
            self.problem(card, f"unknown namelist name ${name}", "namelist", column=3,
                         fatal=True, namelist=name or None)
            self.skipping = "$" not in card.text[after:]
            return
        self.block = BlockReader(name, table, self.file, self.problems)
        self.block.feed(card, after)
        if self.block.ended:
            self.close_block()

    def continuation(self, card: Card) -> None:
        if self.skipping:
            self.skipping = "$" not in card.text
            return
        if self.block is not None:
            self.block.feed(card, 0)
            if self.block.ended:
                self.close_block()
            return
        if not card.text.strip():
            if self.seen_namelist:
                self.problem(card, "blank card after a namelist end ($)", "blank-card",
                             severity="warning")
            return
        column = len(card.text) - len(card.text.lstrip()) + 1
        message = "card outside any namelist (no namelist name after $); ignored"
        if card.text.lstrip().startswith("$"):
            message = ("namelist card with $ beyond column 2: the Fortran ignores this "
                       "block (the datcomplus dialect reads it)")
        self.problem(card, message, "no-namelist", column=column)

    def control(self, card: Card, blank_next: bool = False) -> None:
        ctl = classify_control(card.text, self.dialect)
        self.state.cards.append(card.text)
        if ctl.error:
            self.problem(card, ctl.error, ctl.code, column=ctl.column, fatal=ctl.fatal,
                         severity=ctl.severity)
            if ctl.keyword is None:
                return
        kw, arg, st = ctl.keyword, ctl.argument, self.state
        if kw == "NEXT CASE":
            self.end_case(final=False, card=card)
        elif kw == "CASEID":
            st.controls["caseid"] = arg
        elif kw in ("SAVE", "TRIM", "DAMP", "BUILD", "PART", "PLOT"):
            st.controls[kw.lower()] = True
        elif kw == "DUMP":
            st.dump.extend(arg.replace(",", " ").split())
        elif kw == "DERIV":
            self.deriv = arg
        elif kw == "DIM":
            if st.saved_dim and arg != st.saved_dim:
                self.problem(card, f"this case continues a SAVE case read in DIM "
                             f"{st.saved_dim}: the saved values are now taken as {arg}",
                             "dim-change", severity="warning")
            self.dim = arg
        elif kw == "NAMELIST":
            st.controls["namelist_card"] = True
        elif kw == "PRINT EXTRAP":
            st.controls["print_extrap"] = True
        elif kw == "WRITE":
            st.writes.append(arg)
        elif kw == "NACA":
            section = parse_section_card(card.text, card.line)
            if section is not None and blank_next and self.dialect == "usaf":
                # observed on every such card of the oracle corpus (e.g. the
                # Citation and Glider decks): the Fortran echoes the card but
                # keeps no section, so MAJERR then aborts a case whose wing or
                # horizontal tail has no other section data
                self.problem(card, "NACA card followed by a blank card: the Fortran ignores "
                             "this section card", "section-ignored", severity="warning")
            elif section is None:
                self.problem(card, "NACA card not understood", "section-card", column=1,
                             fatal=True)
            else:
                st.add_section(section)

    # ---------------------------------------------------------- cases
    def end_case(self, final: bool, card: Card | None = None) -> None:
        if self.block is not None and not self.block.ended:
            where = "the end of the deck" if card is None else "NEXT CASE"
            self.problems.append(DeckError(
                f"namelist ${self.block.name} not terminated by $ before {where}",
                file=self.file, line=card.line if card else self.last_line, column=1,
                code="termination", namelist=self.block.name, severity="warning",
                card=card.raw if card else ""))
        self.close_block()
        st = self.state
        if final and not (st.data or st.sections):
            return  # the Fortran ends the job: no namelist read for this case
        self.cases.append(self.build(st, len(self.cases) + 1))
        self.state = st.carried() if st.controls.get("save") else _CaseState()
        if st.controls.get("save"):
            self.state.saved_dim = self.dim

    def build(self, st: _CaseState, index: int) -> Case:
        namelists = {}
        for name, block in st.data.items():
            table = namelist_table(name)
            namelists[name] = MappingProxyType(
                {var: _value(table[var], elements, self.dim) for var, elements in block.items()})
        c = st.controls
        case = Case(
            index=index, caseid=str(c.get("caseid", "")),
            namelists=MappingProxyType(namelists), sections=tuple(st.sections),
            save=bool(c.get("save")), dump=tuple(st.dump), damp=bool(c.get("damp")),
            build=bool(c.get("build")), part=bool(c.get("part")), trim=bool(c.get("trim")),
            plot=bool(c.get("plot")), deriv=self.deriv, dim=self.dim,
            writes=tuple(st.writes), namelist_card=bool(c.get("namelist_card")),
            cards=tuple(st.cards), runnable=st.runnable,
            source=SourceRef(self.file, st.first_line, 1),
            print_extrap=bool(c.get("print_extrap")))
        found = validate_case(case, st.where, self.file)
        # a case continuing a SAVE case meets the same values again: say it once
        self.problems.extend(p for p in found if (p.line, p.column, p.message) not in self.told)
        self.told.update((p.line, p.column, p.message) for p in found)
        if any(p.severity == "error" for p in found):
            case = replace(case, runnable=False)
        return case


def _value(var, elements: dict[int, object], dim: str):
    """Deck elements of one variable, as the model holds them (internal units)."""
    f = units.factor(var.unit, dim)

    def conv(v):
        if isinstance(v, bool) or f == 1.0:
            return v
        return float(v) * f

    if var.size == 1:
        return conv(elements[0]) if 0 in elements else conv(next(iter(elements.values())))
    top = max(elements) + 1
    return tuple(conv(elements[i]) if i in elements else math.nan for i in range(top))


# ------------------------------------------------------------------ public


def _is_path(source) -> bool:
    if isinstance(source, PathLike):
        return True
    if not isinstance(source, str) or "\n" in source or len(source) > 4096:
        return False
    try:
        return Path(source).is_file()
    except (OSError, ValueError):
        return False


def _load(source, file: str | None) -> DeckText:
    """The deck text, its name and the problems of reading its bytes: a
    path is read by ``read_deck_text`` and bytes by ``decode_deck`` (Latin-1,
    see ``parsers.dcm.source``); deck text is used as given."""
    if isinstance(source, DeckText):
        return DeckText(source.text, file or source.file, source.problems)
    if _is_path(source):
        loaded = read_deck_text(source)
        return DeckText(loaded.text, file or loaded.file, loaded.problems)
    if isinstance(source, bytes):
        return decode_deck(source, file or "<deck>")
    return DeckText(str(source), file or "<deck>")


def resolve_dialect(lines: list[str], dialect: str) -> str:
    if dialect not in DIALECTS:
        raise ValueError(f"unknown dialect {dialect!r}; valid: {', '.join(DIALECTS)}")
    if dialect == "auto":
        return "datcomplus" if looks_datcomplus(lines) else "usaf"
    return dialect


def read_deck(source, *, file: str | None = None, dialect: str = "auto") -> Deck:
    """Read a deck (a path, its bytes, a ``DeckText`` or the deck text).
    Deck problems never raise: they are collected as :class:`DeckError` in
    ``deck.errors`` (severity ``error``) and ``deck.warnings``, and a case
    with an error is not runnable; ``deck.dialect`` is the dialect used.
    A file or bytes that are not a deck at all (empty, binary, a folder)
    raise :class:`parsers.dcm.source.NotADeck`."""
    loaded = _load(source, file)
    name = loaded.file
    lines = split_lines(loaded.text)
    used = resolve_dialect(lines, dialect)
    cards = [c for c in (make_card(i + 1, ln, used) for i, ln in enumerate(lines)) if c]
    reader = _Reader(name, used)
    reader.problems.extend(replace(p, file=name) for p in loaded.problems)
    reader.read(cards)
    errors = tuple(p for p in reader.problems if p.severity == "error")
    warnings = tuple(p for p in reader.problems if p.severity != "error")
    return Deck(cases=tuple(reader.cases), file=name, dialect=used, warnings=warnings,
                errors=errors, cards=tuple(c.text for c in cards))


def check_deck(source, *, file: str | None = None, dialect: str = "auto") -> list[DeckError]:
    """Every problem of the deck (errors and warnings), in deck order."""
    deck = read_deck(source, file=file, dialect=dialect)
    return sorted(deck.errors + deck.warnings, key=lambda e: (e.line, e.column))
