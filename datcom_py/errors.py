"""Error types shared by every package of datcom-py.

A library never prints or exits: it raises one of these; only the CLI turns
them into messages and exit codes.
"""

from __future__ import annotations

from dataclasses import dataclass, field


class DatcomError(Exception):
    """Root of every error datcom-py raises on purpose."""


@dataclass(eq=False)
class DeckError(DatcomError, ValueError):
    """One problem in a ``.dcm`` deck, located to the character.

    ``code`` is the Digital DATCOM input-check class where one applies
    (``A`` unknown variable, ``B`` missing ``=``, ``C`` index on a scalar,
    ``D`` several values for a scalar, ``E`` more values than the array
    holds, ``F`` syntax error) and a lower-case word for problems the
    Fortran reports elsewhere (``control-card``, ``comment-card``, ...).
    ``line`` and ``column`` are 1-based; ``card`` is the text of the card.
    ``severity`` is ``"error"`` (the case cannot run) or ``"warning"``.
    """

    message: str
    file: str = "<deck>"
    line: int = 0
    column: int = 0
    namelist: str | None = None
    variable: str | None = None
    code: str | None = None
    card: str = ""
    severity: str = "error"
    suggestion: str | None = None

    def __post_init__(self) -> None:
        super().__init__(self.message)

    def location(self) -> str:
        return f"{self.file}:{self.line}:{self.column}"

    def render(self) -> str:
        """Compiler-style text: location, class, message, card and caret."""
        where = []
        if self.namelist:
            where.append(f"namelist ${self.namelist}")
        if self.variable:
            where.append(f"variable {self.variable}")
        head = f"{self.location()}: {self.severity}"
        if self.code:
            head += f" [{self.code}]"
        head += f": {self.message}"
        if where:
            head += f" ({', '.join(where)})"
        if self.suggestion:
            head += f"; did you mean {self.suggestion}?"
        lines = [head]
        if self.card:
            lines.append("    " + self.card.rstrip("\n"))
            if self.column > 0:
                lines.append("    " + " " * (self.column - 1) + "^")
        return "\n".join(lines)

    def __str__(self) -> str:
        return self.render()


@dataclass(eq=False)
class DeckErrors(DatcomError, ValueError):
    """All the problems found in one deck (raised when any is an error)."""

    errors: list[DeckError] = field(default_factory=list)

    def __post_init__(self) -> None:
        super().__init__(self.render())

    def render(self) -> str:
        return "\n".join(e.render() for e in self.errors)

    def __str__(self) -> str:
        return self.render()


class ReportError(DatcomError, ValueError):
    """A Digital DATCOM report (``datcom.out``) that cannot be read."""


class NoMethod(DatcomError):
    """A declared "no method here": the engine has no method (DATCOM's own
    or not implemented yet) for ``what`` in this configuration or regime.

    The only exception the engine turns into a marked "not computed" page
    or note; ``reason`` says why and ``section`` names the USAF DATCOM
    handbook section (e.g. ``"4.5.1.1"``) whose method is missing. With
    ``what`` alone the message is ``what`` as given (the marked texts of the
    report are built from it).
    """

    def __init__(self, what: str, reason: str = "", section: str = "") -> None:
        self.what, self.reason, self.section = what, reason, section
        super().__init__(self.render())

    def render(self) -> str:
        text = self.what
        if self.reason:
            text += f": {self.reason}"
        if self.section:
            text += f" (DATCOM section {self.section})"
        return text

    def __str__(self) -> str:
        return self.render()

    def __reduce__(self):  # picklable (pytest-xdist, multiprocessing)
        return type(self), (self.what, self.reason, self.section)


class UnsupportedConfiguration(NoMethod):
    """The engine has no implementation yet for this configuration or regime.

    Distinct from NDM: NDM is DATCOM's own "no method exists" and is printed
    in the report; this says datcom-py cannot compute the case (or page) yet.
    """


class CaseInputError(DatcomError, ValueError):
    """The engine refused a case for its input (zero or inconsistent
    geometry, missing partner variables) where the deck reader does not
    check it yet: the case is not run, as for a ``DeckError``."""
