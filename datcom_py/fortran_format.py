"""The Fortran's numeric edit descriptors as text: ``fixed`` for ``Fw.d``,
``sci`` for ``1PEw.d``, ``sci0`` for ``Ew.d``. Model level (it imports
nothing of ours), so the report writer (``datcom_py.report.fmt``) and the
input check (``datcom_py.checks``, whose messages print numbers as the
Fortran's CHECK does) share them without the check importing the report.

Reference: the FORMATs of lkampoli/DATCOM DIGITAL/datcom.f (SWRITE's
run-time FORMATs, CHECK's E12.5); these reproduce the output rules, not
the code.
"""

from __future__ import annotations

import math


def fixed(value: float, width: int, decimals: int) -> str:
    """``Fw.d``: right-justified, leading ``0`` kept when it fits, else dropped
    (``0.5`` in F4.3 is ``.500``); ``*`` fill when the number does not fit."""
    if value is None or not math.isfinite(value):
        return "NaN".rjust(width) if value is not None and math.isnan(value) else "*" * width
    text = f"{value:.{decimals}f}"
    if len(text) > width and text.lstrip("-").startswith("0."):
        text = text.replace("0.", ".", 1)
    if len(text) > width:
        return "*" * width
    return text.rjust(width)


def sci(value: float, width: int, decimals: int) -> str:
    """``1PEw.d``: one digit before the point, exponent ``E+nn``; a three-digit
    exponent drops the ``E`` (``1.000+100``) as Fortran does."""
    if value is None or not math.isfinite(value):
        return "NaN".rjust(width) if value is not None and math.isnan(value) else "*" * width
    mantissa, exponent = f"{value:.{decimals}E}".split("E")
    exp = int(exponent)
    if abs(exp) < 100:
        text = f"{mantissa}E{'-' if exp < 0 else '+'}{abs(exp):02d}"
    else:
        text = f"{mantissa}{'-' if exp < 0 else '+'}{abs(exp):03d}"
    if len(text) > width:
        return "*" * width
    return text.rjust(width)


def sci0(value: float, width: int, decimals: int) -> str:
    """``Ew.d`` without scale factor: ``0.dddE+nn`` (as in ``0.1837E+02``)."""
    if value is None or not math.isfinite(value):
        return "*" * width
    if value == 0:
        text = "0." + "0" * decimals + "E+00"
    else:
        exp = math.floor(math.log10(abs(value))) + 1
        mant = abs(value) / 10.0 ** exp
        digits = round(mant * 10 ** decimals)
        if digits >= 10 ** decimals:
            digits //= 10
            exp += 1
        sign = "-" if value < 0 else ""
        e = f"E{'-' if exp < 0 else '+'}{abs(exp):02d}" if abs(exp) < 100 else f"{'-' if exp < 0 else '+'}{abs(exp):03d}"
        text = f"{sign}0.{digits:0{decimals}d}{e}"
    return "*" * width if len(text) > width else text.rjust(width)
