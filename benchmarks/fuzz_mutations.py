"""Seeded mutations of a ``.dcm`` deck, the edits a user makes by hand.

Each operator takes the deck's lines (text decoded as Latin-1, so every byte
survives) and a ``random.Random``; it returns ``(new_lines, detail)`` or
``None`` when the deck offers nothing to apply it to. ``detail`` says where
and what changed (line numbers from 1), so a failure can be read without
re-running it. ``mutate(text, rng)`` picks an operator that applies.

The operators: a number scaled by a power of ten, negated, zeroed, made
huge (1.E300, 1.E400), tiny (1.E-300, 1.E-400) or not a number at all
(NaN-like text); a card deleted or duplicated; a namelist dropped; an array
count (NALPHA, NMACH, NX, ...) changed; a value added to or removed from a
list, or made equal to its neighbour (duplicate angles); an index changed;
a variable renamed to its neighbour in the namelist's table, or misspelt;
garbage characters inserted; a card cut, or pushed past column 80; a
repeat count (``N*value``); a byte-order mark; tabs; CRLF line ends; a
card in lower case; a blank card.
"""

from __future__ import annotations

import random
import re

from datcom_py.namelists import namelist_table

BOM = "\ufeff".encode("utf-8").decode("latin-1")  # the three bytes EF BB BF
NUMBER = re.compile(r"(?<![A-Za-z0-9_.])[-+]?(?:\d+\.\d*|\.\d+|\d+)(?:[EeDd][-+]?\d+)?(?![A-Za-z0-9_.])")
ASSIGN = re.compile(r"(?<![A-Za-z0-9_])([A-Z][A-Z0-9]*)\s*(?:\(\s*\d+\s*\))?\s*=")
OPEN = re.compile(r"[$&]([A-Z][A-Z0-9]*)")
HUGE = ("1.E300", "-1.E300", "1.E400", "-1.E400", "1.E38", "9.99E37")
TINY = ("1.E-300", "1.E-400", "-1.E-400", "1.E-38")
NOT_NUMBERS = ("NAN", "NaN", "INF", "-INF", "abc", "1.2.3", "--1.0", "1.E", ".", "1,0", "1..0",
               "T", ".TRUE.")
COUNTS = (0, 1, 2, 19, 20, 21, 25, 1000, -1)
REPEATS = (3, 25, 100_000, 100_000_000)
GARBAGE = "#@!?%&*()=,;:'\"\\~^[]{}<>|/$ \t0123456789ABCXYZabcxyz\xe9\xb0\x00\x0c"


def _data_lines(lines: list[str]) -> list[int]:
    """Lines holding namelist data: a blank or ``$``/``&`` in column 1 or
    2 (control cards start in column 1 with a letter)."""
    return [i for i, line in enumerate(lines)
            if line.strip() and (line[:1] in " \t$&" or line.lstrip()[:1] in "$&")]


def _namelist_at(lines: list[str]) -> list[str]:
    """The namelist open at the start of each line's last ``$NAME`` (or
    carried from the line before): a name per line, "" when none."""
    out, current = [], ""
    for line in lines:
        opened = OPEN.findall(line)
        if opened:
            current = opened[-1]
        out.append(current)
    return out


def _numbers(lines, rng, *, values=True):
    """A random number token (line, match): a value (not inside an index's
    parentheses) when ``values``, else an index."""
    found = []
    for i in _data_lines(lines):
        for m in NUMBER.finditer(lines[i]):
            in_index = lines[i][:m.start()].rstrip().endswith("(")
            if in_index != values:
                found.append((i, m))
    return rng.choice(found) if found else None


def _replace(lines, i, start, end, new):
    out = list(lines)
    out[i] = lines[i][:start] + new + lines[i][end:]
    return out


def _number_op(make):
    def op(lines, rng):
        hit = _numbers(lines, rng)
        if hit is None:
            return None
        i, m = hit
        new = make(m.group(), rng)
        return _replace(lines, i, m.start(), m.end(), new), f"line {i + 1} col {m.start() + 1}: {m.group()!r} -> {new!r}"
    return op


def _scaled(token, rng):
    k = rng.choice((-6, -3, -2, -1, 1, 2, 3, 6))
    try:
        value = float(token.replace("D", "E").replace("d", "e")) * 10.0 ** k
    except ValueError:
        return token
    return f"{value:.5E}"


def _negated(token, rng):
    return token[1:] if token.startswith("-") else "-" + token.lstrip("+")


def _number_ops():
    return {
        "number-scale": _number_op(_scaled),
        "number-negate": _number_op(_negated),
        "number-zero": _number_op(lambda t, rng: rng.choice(("0.0", "0.", "-0.0", "0"))),
        "number-huge": _number_op(lambda t, rng: rng.choice(HUGE)),
        "number-tiny": _number_op(lambda t, rng: rng.choice(TINY)),
        "number-text": _number_op(lambda t, rng: rng.choice(NOT_NUMBERS)),
        "repeat-count": _number_op(lambda t, rng: f"{rng.choice(REPEATS)}*{t}"),
    }


def card_delete(lines, rng):
    if len(lines) < 2:
        return None
    i = rng.randrange(len(lines))
    return lines[:i] + lines[i + 1:], f"line {i + 1} deleted: {lines[i]!r}"


def card_duplicate(lines, rng):
    if not lines:
        return None
    i = rng.randrange(len(lines))
    return lines[:i + 1] + [lines[i]] + lines[i + 1:], f"line {i + 1} duplicated: {lines[i]!r}"


def namelist_drop(lines, rng):
    """Remove one ``$NAME ... $`` block (the lines it spans)."""
    starts = [(i, m) for i, line in enumerate(lines) for m in OPEN.finditer(line)]
    if not starts:
        return None
    i, m = rng.choice(starts)
    j = i
    while j < len(lines) and "$" not in (lines[j][m.end():] if j == i else lines[j]):
        j += 1
    j = min(j, len(lines) - 1)
    return lines[:i] + lines[j + 1:], f"namelist {m.group()} dropped (lines {i + 1}-{j + 1})"


def _assignments(lines):
    names = _namelist_at(lines)
    return [(i, m, names[i]) for i in _data_lines(lines) for m in ASSIGN.finditer(lines[i])]


def count_change(lines, rng):
    """An integer count (a namelist ``int`` variable named N...) changed."""
    found = []
    for i, m, namelist in _assignments(lines):
        table = namelist_table(namelist) or {}
        var = table.get(m.group(1))
        if var is not None and var.type == "int" and m.group(1).startswith("N"):
            start = len(lines[i]) - len(lines[i][m.end():].lstrip())
            value = NUMBER.match(lines[i], start)
            if value:
                found.append((i, value))
    if not found:
        return None
    i, value = rng.choice(found)
    try:
        old = float(value.group())
    except ValueError:
        return None
    new = rng.choice(COUNTS + (old - 1, old + 1))
    text = f"{float(new):.1f}"
    return (_replace(lines, i, value.start(), value.end(), text),
            f"line {i + 1} col {value.start() + 1}: count {value.group()!r} -> {text!r}")


def value_add(lines, rng):
    hit = _numbers(lines, rng)
    if hit is None:
        return None
    i, m = hit
    extra = ",".join([m.group()] * rng.choice((1, 1, 2, 5, 25)))
    return (_replace(lines, i, m.end(), m.end(), "," + extra),
            f"line {i + 1} col {m.end() + 1}: values {extra!r} added after {m.group()!r}")


def value_remove(lines, rng):
    hit = _numbers(lines, rng)
    if hit is None:
        return None
    i, m = hit
    line, end = lines[i], m.end()
    if line[end:].lstrip().startswith(","):
        end = line.index(",", end) + 1
    return _replace(lines, i, m.start(), end, ""), f"line {i + 1} col {m.start() + 1}: value {m.group()!r} removed"


def value_repeat_neighbour(lines, rng):
    """A value made equal to the one before it on its card (duplicate angles,
    Mach numbers or body stations)."""
    found = []
    for i in _data_lines(lines):
        ms = [m for m in NUMBER.finditer(lines[i]) if not lines[i][:m.start()].rstrip().endswith("(")]
        found += [(i, a, b) for a, b in zip(ms, ms[1:]) if lines[i][a.end():b.start()].strip() == ","]
    if not found:
        return None
    i, a, b = rng.choice(found)
    return (_replace(lines, i, b.start(), b.end(), a.group()),
            f"line {i + 1} col {b.start() + 1}: {b.group()!r} -> {a.group()!r} (same as before)")


def index_change(lines, rng):
    hit = _numbers(lines, rng, values=False)
    if hit is None:
        return None
    i, m = hit
    new = str(rng.choice((0, 2, 3, 11, 20, 21, 50, 51, -1)))
    return _replace(lines, i, m.start(), m.end(), new), f"line {i + 1} col {m.start() + 1}: index {m.group()} -> {new}"


def name_swap(lines, rng):
    """A variable renamed to its neighbour in the namelist's table."""
    found = []
    for i, m, namelist in _assignments(lines):
        table = list(namelist_table(namelist) or ())
        if m.group(1) in table and len(table) > 1:
            found.append((i, m, table))
    if not found:
        return None
    i, m, table = rng.choice(found)
    k = table.index(m.group(1))
    new = table[k - 1] if (rng.random() < 0.5 and k > 0) or k == len(table) - 1 else table[k + 1]
    return (_replace(lines, i, m.start(1), m.end(1), new),
            f"line {i + 1} col {m.start(1) + 1}: variable {m.group(1)} -> {new}")


def name_typo(lines, rng):
    found = _assignments(lines)
    if not found:
        return None
    i, m, _ = rng.choice(found)
    name = m.group(1)
    k = rng.randrange(len(name))
    new = rng.choice((name[:k] + name[k + 1:] or "X", name + rng.choice("XS1"), name.lower()))
    return (_replace(lines, i, m.start(1), m.end(1), new),
            f"line {i + 1} col {m.start(1) + 1}: variable {name} -> {new}")


def garbage(lines, rng):
    if not lines:
        return None
    i = rng.randrange(len(lines))
    col = rng.randrange(len(lines[i]) + 1)
    junk = "".join(rng.choice(GARBAGE) for _ in range(rng.choice((1, 1, 2, 3))))
    return _replace(lines, i, col, col, junk), f"line {i + 1} col {col + 1}: {junk!r} inserted"


def card_cut(lines, rng):
    candidates = [i for i, line in enumerate(lines) if len(line.rstrip()) > 2]
    if not candidates:
        return None
    i = rng.choice(candidates)
    col = rng.randrange(1, len(lines[i].rstrip()))
    return _replace(lines, i, col, len(lines[i]), ""), f"line {i + 1} cut after column {col}"


def card_extend(lines, rng):
    """A card pushed past column 80: blanks inserted before its text, or a
    value appended beyond column 80."""
    candidates = _data_lines(lines)
    if not candidates:
        return None
    i = rng.choice(candidates)
    line = lines[i].rstrip()
    if rng.random() < 0.5:
        pad = max(1, 81 - len(line) + rng.randrange(0, 12))
        col = rng.randrange(len(line) + 1)
        return _replace(lines, i, col, col, " " * pad), f"line {i + 1}: {pad} blanks at column {col + 1}"
    tail = rng.choice((" 1.0,", "XCG=1.0,", "$", ",2.0,3.0"))
    new = line.ljust(rng.choice((79, 80, 85))) + tail
    return _replace(lines, i, 0, len(lines[i]), new), f"line {i + 1}: {tail!r} at column {len(new) - len(tail) + 1}"


def byte_order_mark(lines, rng):
    if not lines:
        return None
    return [BOM + lines[0]] + lines[1:], "UTF-8 byte-order mark before line 1"


def tabs(lines, rng):
    candidates = [i for i, line in enumerate(lines) if " " in line]
    if not candidates:
        return None
    i = rng.choice(candidates)
    blanks = [k for k, c in enumerate(lines[i]) if c == " "]
    k = rng.choice(blanks)
    return _replace(lines, i, k, k + 1, "\t"), f"line {i + 1} col {k + 1}: blank -> tab"


def crlf(lines, rng):
    return [line + "\r" for line in lines], "CRLF line ends"


def lowercase(lines, rng):
    if not lines:
        return None
    i = rng.randrange(len(lines))
    return _replace(lines, i, 0, len(lines[i]), lines[i].lower()), f"line {i + 1} in lower case"


def blank_card(lines, rng):
    i = rng.randrange(len(lines) + 1)
    return lines[:i] + [""] + lines[i:], f"blank card before line {i + 1}"


OPERATORS = {**_number_ops(),
             "card-delete": card_delete, "card-duplicate": card_duplicate,
             "namelist-drop": namelist_drop, "count-change": count_change,
             "value-add": value_add, "value-remove": value_remove,
             "value-duplicate": value_repeat_neighbour, "index-change": index_change,
             "name-swap": name_swap, "name-typo": name_typo, "garbage": garbage,
             "card-cut": card_cut, "card-extend": card_extend, "bom": byte_order_mark,
             "tab": tabs, "crlf": crlf, "lowercase": lowercase, "blank-card": blank_card}
# how often each is drawn: the number edits are what users do most
WEIGHTS = {name: 3 if name.startswith(("number-", "count-", "value-")) else 1 for name in OPERATORS}
WEIGHTS.update({"bom": 0.3, "crlf": 0.3, "repeat-count": 0.5})


def mutate(text: str, rng: random.Random, operator: str | None = None) -> tuple[str, str, str]:
    """``(mutated text, operator, detail)``; tries operators (weighted) until
    one applies to ``text``."""
    lines = text.split("\n")
    names = [operator] if operator else list(OPERATORS)
    for _ in range(50):
        name = names[0] if operator else rng.choices(names, [WEIGHTS[n] for n in names])[0]
        done = OPERATORS[name](lines, rng)
        if done is not None:
            new_lines, detail = done
            return "\n".join(new_lines), name, detail
    raise ValueError(f"no operator applies to this deck ({operator or 'any'})")
