"""The ``.dcm`` deck language: reader, checker and canonical writer.

* ``read_deck(source, *, file=None, dialect="auto") -> Deck``: ``source`` is
  a path, bytes, a ``DeckText`` or the deck text; never raises for deck
  problems (an unknown ``dialect`` name is a ``ValueError``; a file or bytes
  that are not a deck at all raise ``NotADeck``).
* ``check_deck(...) -> list[DeckError]``: every problem, in deck order.
* ``write_deck(deck) -> str``: canonical deck text that reads back equal.
* ``read_deck_text(path) -> DeckText``: a deck file's bytes as text, the
  one way ``check`` and ``run`` read a file (Latin-1, a UTF-8 byte-order
  mark removed, non-ASCII bytes reported); ``NotADeck`` (a ``DeckError``)
  for a folder, an empty or a binary file.

Every case is validated once read (``parsers.dcm.validate``): counts
against the values given and DATCOM's limits, numbers a REAL*4 cannot
hold, geometry a method cannot take, missing partners. An error makes the
case not runnable; where the Fortran computes anyway it is a warning.

Dialects: ``usaf`` reads as the Fortran Digital DATCOM does (a ``*`` card is
an illegal control card, tabs are not blanks, namelists need ``$`` in column
2); ``datcomplus`` also accepts ``*`` comment cards, ``!`` trailing comments,
tabs, ``$`` beyond column 2 and ``WRITE`` cards, and drops blank cards; ``auto`` picks
``datcomplus`` when a ``*`` card or a ``!`` comment is present.

``DeckError.code`` values: ``A``-``F`` (the Fortran's input-check classes:
unknown variable, missing ``=``, index on a scalar, several values for a
scalar, too many values, syntax), ``control-card`` (illegal control card:
the case is not run), ``namelist`` (unknown namelist name: not run),
``section-card`` (bad NACA card), ``dump`` (bad DUMP array name),
``termination`` (missing ``$``, warning), ``blank-card`` (blank card after a
namelist, warning), ``no-namelist`` (data outside any namelist, ignored),
``after-end`` (text after the closing ``$``, warning), ``dim-change`` (DIM
changed in a case continuing a SAVE case, warning), ``column-80`` (text
past column 80, not read, warning), ``encoding`` (byte-order mark or
non-ASCII byte, warning), ``value`` / ``count`` / ``limit`` / ``missing``
(the case checks of ``validate``), ``not-a-deck`` (``NotADeck``).
"""

from .reader import DIALECTS, check_deck, read_deck
from .source import DeckText, NotADeck, decode_deck, read_deck_text
from .writer import write_deck

__all__ = ["DIALECTS", "DeckText", "NotADeck", "check_deck", "decode_deck", "read_deck",
           "read_deck_text", "write_deck"]
