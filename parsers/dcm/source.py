"""A deck file's bytes as deck text: the one place where ``check`` and
``run`` turn a file into text.

Legacy decks are 8-bit text: every byte is read as Latin-1, so that a byte
means the same character in every command. What the Fortran would not read
as the file gives it is said, with its position:

* a UTF-8 byte-order mark at the start is removed (the Fortran would take it
  as characters of column 1, an illegal control card that loses the first
  case), with a warning;
* every other non-ASCII byte is a warning (line, column, the byte): the
  Fortran's character set has no such character, and in a namelist it is
  an error of its own (an unknown name or a constant that cannot be read).

What is not a deck at all raises :class:`NotADeck`: a folder, an empty file
(or one of blanks only), a binary file (a NUL byte, or mostly bytes that are
not text).
"""

from __future__ import annotations

from dataclasses import dataclass
from os import PathLike
from pathlib import Path

from datcom_py.errors import DeckError

BOM = b"\xef\xbb\xbf"
_TEXT_BYTES = frozenset(range(32, 127)) | {9, 10, 12, 13}
_MOST_NOT_TEXT = 0.3  # above this share of non-text bytes a file is binary
_MAX_NOTES = 20  # non-ASCII bytes reported one by one, then counted


class NotADeck(DeckError):
    """The input is not a deck at all (a folder, an empty or a binary
    file, a file that cannot be read): nothing can be checked or run."""

    def render(self) -> str:
        if self.line:
            return super().render()
        return f"{self.file}: error [{self.code}]: {self.message}"

    __str__ = render


@dataclass(frozen=True)
class DeckText:
    """A deck's text with the problems met turning its bytes into text
    (warnings; ``read_deck`` adds them to the deck's own)."""

    text: str
    file: str
    problems: tuple[DeckError, ...] = ()


def read_deck_text(path: str | PathLike) -> DeckText:
    """The text of the deck file ``path`` (see the module notes). Raises
    :class:`NotADeck` when it is not a deck; never another exception."""
    name = str(path)
    target = Path(path)
    if target.is_dir():
        raise NotADeck("is a folder, not a deck file", file=name, code="not-a-deck")
    try:
        data = target.read_bytes()
    except OSError as exc:
        raise NotADeck(f"cannot be read: {exc.strerror or exc}", file=name,
                       code="not-a-deck") from None
    return decode_deck(data, name)


def decode_deck(data: bytes, file: str = "<deck>") -> DeckText:
    """Deck bytes as text (Latin-1, the BOM removed) with the warnings on
    non-ASCII bytes; :class:`NotADeck` for an empty or a binary file."""
    problems: list[DeckError] = []
    if data.startswith(BOM):
        data = data[len(BOM):]
        problems.append(DeckError("UTF-8 byte-order mark at the start of the file removed "
                                  "(the Fortran would read it as text in column 1)",
                                  file=file, line=1, column=1, code="encoding",
                                  severity="warning"))
    if not data.strip():
        raise NotADeck("is empty: no card to read", file=file, code="not-a-deck")
    nul = data.find(b"\x00")
    if nul >= 0:
        line, column = _position(data, nul)
        raise NotADeck(f"is a binary file, not a deck (a NUL byte at line {line}, "
                       f"column {column})", file=file, line=line, column=column,
                       code="not-a-deck")
    sample = data[:65536]
    if sum(b not in _TEXT_BYTES for b in sample) > _MOST_NOT_TEXT * len(sample):
        raise NotADeck("is a binary file, not a deck (mostly bytes that are not text)",
                       file=file, code="not-a-deck")
    text = data.decode("latin-1")
    problems += _non_ascii(text, file)
    return DeckText(text, file, tuple(problems))


def _position(data: bytes, offset: int) -> tuple[int, int]:
    line = data.count(b"\n", 0, offset) + 1
    return line, offset - (data.rfind(b"\n", 0, offset) + 1) + 1


def _non_ascii(text: str, file: str) -> list[DeckError]:
    found: list[DeckError] = []
    count = 0
    for number, line in enumerate(text.split("\n"), start=1):
        if line.isascii():
            continue
        for column, char in enumerate(line, start=1):
            if ord(char) < 128:
                continue
            count += 1
            if count <= _MAX_NOTES:
                found.append(DeckError(
                    f"non-ASCII byte 0x{ord(char):02X} (read as {char!r}, Latin-1): not a "
                    "character of the Fortran's card set", file=file, line=number,
                    column=column, code="encoding", card=line.rstrip("\r"),
                    severity="warning"))
    if count > _MAX_NOTES:
        last = found[-1]
        found.append(DeckError(f"{count - _MAX_NOTES} more non-ASCII bytes not listed",
                               file=file, line=last.line, column=last.column,
                               code="encoding", severity="warning"))
    return found
