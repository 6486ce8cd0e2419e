"""Reading a Digital DATCOM report (``datcom.out``) into ``Results``.

``read_report(source)`` takes a path or the report text. Each printed page
becomes a ``Page`` (kinds documented in ``parsers.out.pages``); a case starts
at each "LIST OF ALL INPUT CARDS FOR THIS CASE" page, and the pages printed
before the first one (the CONERR input check) belong to the first case;
``CaseResult.errors`` holds the ERROR and "THIS CASE NOT RUN" lines printed
after the case's cards.
Tables are read by column position (``parsers.out.lines``), so a blank cell
is ``Flag.BLANK`` and every ``Cell`` keeps its printed text. A page whose
title is unknown is still read as plain tables and named in
``Results.warnings``; nothing is skipped silently.
``CaseResult.units`` is the DIM the Fortran printed the case in: the "INPUT
DIMENSIONS ARE IN ..." line, else the altitude unit of the FLIGHT CONDITIONS
unit line (FT, IN, M or CM); the report's numbers are kept as printed.
"""

from __future__ import annotations

import os
from pathlib import Path

from datcom_py.errors import ReportError
from datcom_py.results import CaseResult, Page, Results

from .deck_pages import CardCheck, conerr_cards, conerr_errors
from .pages import RESULT_KINDS, parse_page, split_pages

_DIMS = ("FT", "IN", "M", "CM")

__all__ = ["read_report", "count_values", "RESULT_KINDS", "CardCheck", "conerr_cards",
           "conerr_errors"]


def _text_of(source: str | os.PathLike) -> tuple[str, str]:
    if isinstance(source, os.PathLike) or (isinstance(source, str) and "\n" not in source
                                           and len(source) < 4096 and Path(source).is_file()):
        path = Path(source)
        try:
            return path.read_text(encoding="latin-1"), str(path)
        except OSError as exc:
            raise ReportError(f"cannot read report {path}: {exc}") from exc
    if isinstance(source, str):
        if "\n" not in source:
            raise ReportError(f"no such report file: {source}")
        return source, "<text>"
    raise ReportError(f"not a report path or text: {type(source).__name__}")


def _caseid(case: CaseResult) -> str:
    for page in case.pages:
        if page.caseid:
            return page.caseid
    for page in case.pages:
        if page.kind == "echo":
            for card in page.notes:
                if card.strip().startswith("CASEID"):
                    return card.strip()[6:].strip()
    return ""


def read_report(source: str | os.PathLike) -> Results:
    """Every page of a Digital DATCOM report, grouped by case."""
    text, name = _text_of(source)
    if not text.strip():
        raise ReportError(f"{name}: empty report")
    results = Results(source=name)
    pending: list[Page] = []
    current: CaseResult | None = None
    units: dict[int, str] = {}  # id(page) -> printed unit system
    for number, lines in enumerate(split_pages(text), start=1):
        try:
            pages, warning = parse_page(lines)
        except (ValueError, IndexError, StopIteration) as exc:
            raise ReportError(f"{name}: page {number} ({lines[0].strip()[:60]!r}): {exc}") from exc
        if warning:
            results.warnings.append(f"{name}: page {number}: {warning}")
        printed = _printed_units(lines)
        for page in pages:
            if printed:
                units[id(page)] = printed
            if page.kind == "echo":
                current = CaseResult(index=len(results.cases) + 1)
                current.pages.extend(pending)
                pending = []
                results.cases.append(current)
            if current is None:
                pending.append(page)
            else:
                current.pages.append(page)
    if pending:
        results.cases.append(CaseResult(index=len(results.cases) + 1, pages=pending))
    results.cases = [c for c in results.cases if _has_content(c)]
    for i, case in enumerate(results.cases, start=1):
        case.index = i
        case.caseid = _caseid(case)
        case.errors = _case_errors(case)
        case.units = next((units[id(p)] for p in case.pages if id(p) in units), "FT")
    return results


def _printed_units(lines: list[str]) -> str | None:
    """The unit system a page prints in: its "INPUT DIMENSIONS ARE IN ..."
    line, else the first word of the unit line under FLIGHT CONDITIONS."""
    for i, line in enumerate(lines):
        if "INPUT DIMENSIONS ARE IN" in line:
            word = line.split("INPUT DIMENSIONS ARE IN", 1)[1].split(",")[0].strip().upper()
            if word in _DIMS:
                return word
        if "FLIGHT CONDITIONS" in line and i + 3 < len(lines):
            words = lines[i + 3].split()
            if words and words[0].upper() in _DIMS:
                return words[0].upper()
    return None


def _case_errors(case: CaseResult) -> list[str]:
    """The ERROR and "CASE NOT RUN" lines the Fortran printed after the cards."""
    return [line[1:].strip() for page in case.pages
            if page.kind == "message" and page.title == "CASE MESSAGES"
            for line in page.notes if ("ERROR" in line or "NOT RUN" in line)
            and "ERROR IN CARD BELOW" not in line]


def _has_content(case: CaseResult) -> bool:
    return any(p.kind not in ("echo", "end", "message") or (p.kind == "echo" and p.notes)
               for p in case.pages)


def count_values(results: Results, kinds: tuple[str, ...] | None = None) -> int:
    """Number of numeric cells read (conditions, references, tables, scalars);
    a ``downwash`` page shares the flight condition of its static page."""
    total = 0
    for case in results.cases:
        for page in case.pages:
            if kinds is not None and page.kind not in kinds:
                continue
            cells = list(page.scalars.values())
            if page.kind != "downwash":  # its flight condition is its static page's
                cells += list(page.condition.values()) + list(page.reference.values())
            for block in page.blocks:
                for row in block.rows:
                    cells.extend(row)
            total += sum(1 for c in cells if c.is_value)
    return total
