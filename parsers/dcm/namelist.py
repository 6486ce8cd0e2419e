"""Reading the body of one namelist block, card by card.

Reference: the Fortran's namelist emulator ``NAMER`` and its input checker
``TESTOR``/``VNAME``/``RVALUE``/``LVALUE`` (lkampoli/DATCOM
``DIGITAL/datcom.f``), re-implemented here:

* ``NAME=v1,v2,...`` and ``NAME(k)=v1,v2,...``: the values fill consecutive
  elements from ``k`` (1 when no index is given); ``n*v`` repeats ``v``.
* a constant runs to the next comma (or ``$``) on the same card; a card
  whose first non-blank character starts a number continues the list of the
  previous variable; ``$`` ends the block.
* reals need a decimal point or an exponent (``20770`` is read, but the
  Fortran's checker flags it, class F); logicals are ``.TRUE.``/``.FALSE.``.

Error classes (the Fortran's CONERR page): A unknown variable, B missing
``=``, C index on a scalar, D several values for a scalar, E more values than
the array holds, F syntax error.  A-E stop the Fortran's namelist reader
(the run ends), so they make the case not runnable; F only where the value
cannot be read at all.
"""

from __future__ import annotations

import difflib
import re
from dataclasses import dataclass, field
from typing import Mapping

from datcom_py.errors import DeckError
from datcom_py.model import DeckReal
from datcom_py.namelists import Variable

from .cards import Card, cut_message, cut_note

_NAME = re.compile(r"[A-Z][A-Z0-9]*")
_REAL = re.compile(r"^[+-]?(\d+\.\d*|\.\d+|\d+)([ED][+-]?\d+)?$")
_REAL_STRICT = re.compile(r"^[+-]?(\d+\.\d*|\.\d+)([ED][+-]?\d+)?$|^[+-]?\d+[ED][+-]?\d+$")
_LOGICAL = {".TRUE.": True, ".FALSE.": False, ".T.": True, ".F.": False}
_LOGICAL_CHECKED = (".TRUE.", ".FALSE.")  # the forms the Fortran's checker knows
_NUMBER_START = set("0123456789+-.")
_CONSTANT = re.compile(r"[^,$]*")  # a constant runs to the next comma or $
_DIGITS = re.compile(r"[0-9]+")
REAL4_MAX = 3.4028235e38  # the largest REAL*4: the Fortran reads every real as one
REAL4_TINY = 1.1754944e-38  # the smallest normal REAL*4
_MAX_COUNT = 10 ** 9  # a repeat count or index beyond any array: read no further


@dataclass
class BlockReader:
    """Reads one ``$NAME ... $`` block; ``values[var][index] = value``."""

    name: str
    table: Mapping[str, Variable]
    file: str
    errors: list[DeckError]
    values: dict[str, dict[int, object]] = field(default_factory=dict)
    # where each element was given: (line, column, card as written)
    where: dict[str, dict[int, tuple[int, int, str]]] = field(default_factory=dict)
    ended: bool = False
    fatal: bool = False
    _var: Variable | None = None
    _next: int = 0  # next 0-based element of _var to fill
    _known: bool = True
    _listing: bool = False  # a variable's value list is open
    _excess: bool = False  # "more values than it holds" said for this list

    # ------------------------------------------------------------ helpers
    def _error(self, card: Card, col: int, code: str, message: str,
               variable: str | None = None, suggestion: str | None = None,
               fatal: bool = True, severity: str = "error") -> None:
        self.errors.append(DeckError(
            message + cut_note(card, col), file=self.file, line=card.line,
            column=col + card.shift, namelist=self.name, variable=variable, code=code,
            card=card.raw, severity=severity, suggestion=suggestion))
        if fatal and severity == "error":
            self.fatal = True

    # --------------------------------------------------------------- feed
    def feed(self, card: Card, start: int) -> None:
        """Read ``card.text`` from 0-based column ``start``; text past
        column 80 is not read (a warning says what it was)."""
        self._feed(card, start)
        if card.cut.strip():
            variable = self._var.name if self._var is not None else None
            self._error(card, 81, "column-80", cut_message(card), variable=variable,
                        severity="warning")

    def _feed(self, card: Card, start: int) -> None:
        text = card.text
        pos = start
        while True:
            pos = _skip_blanks(text, pos)
            if pos >= len(text):
                return
            ch = text[pos]
            if ch == "$":
                self.ended = True
                rest = text[pos + 1:].strip()
                if rest and rest != "END":
                    self._error(card, pos + 2, "after-end",
                                f"text after the closing $ is ignored: {rest[:20]!r}",
                                severity="warning")
                return
            if ch in _NUMBER_START and self._listing:
                pos = self._read_values(card, pos)
            else:
                pos = self._read_assignment(card, pos)

    def _read_assignment(self, card: Card, pos: int) -> int:
        text = card.text
        m = _NAME.match(text, pos)
        if not m:
            end = _token_end(text, pos)
            self._error(card, pos + 1, "A", f"unknown variable name {text[pos:end]!r}")
            self._var, self._known, self._listing = None, False, True
            return _after_values(text, end)
        name = m.group(0)
        pos = m.end()
        index = None
        if pos < len(text) and text[pos] == "(":
            close = text.find(")", pos)
            digits = text[pos + 1:close].strip() if close > 0 else ""
            if close < 0 or not _DIGITS.fullmatch(digits) or _bounded_int(digits) < 1:
                self._error(card, pos + 1, "F", "invalid array element designation",
                            variable=name)
                pos = close + 1 if close > 0 else len(text)
            else:
                index = _bounded_int(digits)
                pos = close + 1
        var = self.table.get(name)
        if var is not None and var.alias_of:
            var = self.table[var.alias_of]
        if var is None:
            close_match = difflib.get_close_matches(name, list(self.table), n=1)
            self._error(card, m.start() + 1, "A", f"unknown variable name {name}",
                        variable=name, suggestion=close_match[0] if close_match else None)
        elif index is not None and not var.is_array:
            self._error(card, m.end() + 1, "C",
                        f"{name} is not an array but has an element designation",
                        variable=name)
        pos = _skip_blanks(text, pos)
        if pos >= len(text) or text[pos] != "=":
            self._error(card, pos + 1, "B", f"missing equal sign after {name}",
                        variable=name)
        else:
            pos += 1
        self._var = var
        self._known = var is not None
        self._listing = True
        self._excess = False
        self._next = (index or 1) - 1 if var is None or var.is_array else 0
        return self._read_values(card, pos, after_equal=True)

    def _read_values(self, card: Card, pos: int, after_equal: bool = False) -> int:
        """Read constants separated by commas until a name, ``$`` or card end;
        right after ``=`` whatever comes is a constant (to be checked)."""
        text = card.text
        while True:
            pos = _skip_blanks(text, pos)
            if pos >= len(text) or text[pos] == "$":
                return pos
            if text[pos] not in _NUMBER_START and not after_equal:
                return pos
            after_equal = False
            end = _CONSTANT.match(text, pos).end()
            token = text[pos:end]
            self._store(card, pos, token)
            if end < len(text) and text[end] == ",":
                end += 1
            pos = end

    def _store(self, card: Card, pos: int, token: str) -> None:
        var = self._var
        name = var.name if var else None
        stripped = token.strip()
        if stripped != token.rstrip() or (token != token.rstrip()
                                          and pos + len(token) < len(card.text)):
            self._error(card, pos + len(token.rstrip()) + 1, "F",
                        "blank inside a constant (space before a comma or $)",
                        variable=name, fatal=False)
        count, text = _split_repeat(stripped)
        if count is None:
            self._error(card, pos + 1, "F", f"invalid repeat count in {stripped!r}",
                        variable=name)
            return
        value = self._convert(card, pos, text, var)
        if value is None or not self._known or var is None:
            self._next = min(self._next + count, _MAX_COUNT)
            return
        # the elements that fit are stored; the excess is reported once, so
        # that a huge repeat count costs neither memory nor time
        if var.size == 1 and self._next + count > 1:
            self._error(card, pos + 1, "D", f"{name} is not an array but has several values",
                        variable=name)
        elif self._next + count > var.size and not self._excess:
            self._excess = True  # once for the list: the rest adds nothing
            extra = f" ({count} values from element {self._next + 1})" if count > 1 else ""
            self._error(card, pos + 1, "E", f"more values than {name}({var.size}) holds{extra}",
                        variable=name)
        for index in range(self._next, min(self._next + count, var.size)):
            self.values.setdefault(name, {})[index] = value
            self.where.setdefault(name, {})[index] = (card.line, pos + 1 + card.shift, card.raw)
        self._next = min(self._next + count, _MAX_COUNT)

    def _convert(self, card: Card, pos: int, text: str, var: Variable | None):
        name = var.name if var else None
        if var is not None and var.type == "logical":
            if text in _LOGICAL:
                if text not in _LOGICAL_CHECKED:
                    self._error(card, pos + 1, "F", f"{text} is read, but the Fortran's "
                                "input check knows only .TRUE. and .FALSE.",
                                variable=name, severity="warning")
                return _LOGICAL[text]
            self._error(card, pos + 1, "F", f"{text!r} is not a logical constant",
                        variable=name)
            return None
        if not _REAL.match(text):
            if text in _LOGICAL and var is None:
                return None
            self._error(card, pos + 1, "F", f"{text!r} is not a number", variable=name)
            return None
        if not _REAL_STRICT.match(text):
            self._error(card, pos + 1, "F",
                        f"real constant {text} has no decimal point", variable=name,
                        fatal=False)
        value = float(text.replace("D", "E"))
        if not abs(value) <= REAL4_MAX:
            self._error(card, pos + 1, "F", f"{text} overflows: the Fortran reads reals "
                        f"as REAL*4, whose largest value is {REAL4_MAX:.7g}", variable=name)
            return None
        if 0.0 <= abs(value) < REAL4_TINY and _nonzero_digits(text):
            self._error(card, pos + 1, "F", f"{text} underflows: it is read as 0 (the smallest "
                        f"REAL*4 is {REAL4_TINY:.7g})", variable=name, severity="warning")
            value, text = 0.0, "0.0"
        if var is not None and var.type == "int" and value.is_integer():
            return int(value)
        return DeckReal(value, text)  # the text too: the Fortran converts characters (TODEC)


def _nonzero_digits(text: str) -> bool:
    """A real constant whose mantissa is not zero."""
    mantissa = re.split("[ED]", text)[0]
    return any(c in "123456789" for c in mantissa)


_BLANKS = re.compile(r" *")


def _skip_blanks(text: str, pos: int) -> int:
    return _BLANKS.match(text, pos).end()


def _token_end(text: str, pos: int) -> int:
    while pos < len(text) and text[pos] not in " ,=$":
        pos += 1
    return pos


def _after_values(text: str, pos: int) -> int:
    """Skip an unreadable item up to the next comma (or ``$``)."""
    while pos < len(text) and text[pos] not in ",$":
        pos += 1
    return pos + 1 if pos < len(text) and text[pos] == "," else pos


def _bounded_int(digits: str) -> int:
    """The value of a string of digits, at most ``_MAX_COUNT``."""
    digits = digits.lstrip("0") or "0"
    return _MAX_COUNT if len(digits) > 10 else min(int(digits), _MAX_COUNT)


def _split_repeat(token: str) -> tuple[int | None, str]:
    if "*" not in token:
        return 1, token
    count, _, rest = token.partition("*")
    if not _DIGITS.fullmatch(count.strip()) or _bounded_int(count.strip()) < 1:
        return None, rest
    return _bounded_int(count.strip()), rest.strip()
