"""datcom-py's own marked lines: a ``results.Note`` on a page says what was
not computed or not printed, and why.

Printed ``0*** DATCOM-PY: <WHAT> <VERB> (<WHY>)`` (column 1 ``0``: double
space), after the page's NDM / NA footnotes and before its other notes.
The handbook section a note names is kept in the ``Note`` for programs;
the printed text carries only what the reason says.
"""

from __future__ import annotations

PREFIX = "0*** DATCOM-PY: "


def note_line(note) -> str:
    text = f"{PREFIX}{note.what} {note.verb}"
    return text + (f" ({note.why})" if note.why else "")


def mark_lines(page) -> list[str]:
    """The page's marks, one line each."""
    return [note_line(note) for note in page.marks]
