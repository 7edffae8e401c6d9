"""The value checkers of the options (:data:`srbdesign.options.OPTIONS`): each takes a value as
read (YAML, a keyword, a flag's text) and returns it normalised, or raises :class:`BadValue`
whose text is what was expected, in the edge units users write (g, deg, N, kg, m, s)."""

from __future__ import annotations

import math
from typing import Any, Callable, Protocol, cast

# --- value checks --------------------------------------------------------------------------------

INVALID = object()  #: placeholder of a value that failed its check (no follow-up "missing")


class BadValue(Exception):
    """A value that does not fit; ``str`` is what was expected."""


class Checker(Protocol):
    """A value check: called with a value as read, it returns it normalised or raises
    :class:`BadValue`; ``expected`` says what it allows, in words."""

    expected: str

    def __call__(self, value: Any, /) -> Any: ...


def expects(expected: str) -> Callable[[Callable[[Any], Any]], Checker]:
    """Decorator: the function itself, a :class:`Checker` whose ``expected`` is ``expected``."""
    def mark(fn: Callable[[Any], Any]) -> Checker:
        fn.__dict__["expected"] = expected  # a function attribute, as Checker declares it
        return cast(Checker, fn)
    return mark


def as_number(value: Any) -> float:
    if isinstance(value, bool) or not isinstance(value, (int, float)):
        if isinstance(value, str):
            try:
                float(value)
            except ValueError:
                pass
            else:
                raise BadValue("a number, not text (YAML reads 1.0e3 as text: write 1.0e+3)")
        raise BadValue("a number")
    v = float(value)
    if not math.isfinite(v):
        raise BadValue("a finite number")
    return v


def num(expected: str, lo: float | None = None, hi: float | None = None, lo_open: bool = False):
    """Checker of a number in [lo, hi] (``lo_open``: lo excluded)."""
    def check(value):
        try:
            v = as_number(value)
        except BadValue as bad:
            raise BadValue(f"{bad} ({expected})" if str(bad) != "a number" else expected) from None
        if lo is not None and (v < lo or (lo_open and v == lo)):
            raise BadValue(expected)
        if hi is not None and v > hi:
            raise BadValue(expected)
        return v
    return expects(expected)(check)


def integer(expected: str, lo: int):
    def check(value):
        if isinstance(value, bool) or not isinstance(value, int) or value < lo:
            raise BadValue(expected)
        return int(value)
    return expects(expected)(check)


def choice(*options: str):
    expected = "one of " + ", ".join(options)

    def check(value):
        if not isinstance(value, str) or value.lower() not in options:
            raise BadValue(expected)
        return value.lower()
    return expects(expected)(check)


@expects("true or false")
def boolean(value):
    if not isinstance(value, bool):
        raise BadValue("true or false")
    return value


@expects("a text")
def text(value):
    if not isinstance(value, str) or not value.strip():
        raise BadValue("a text")
    return value


@expects("a list of records")
def str_list(value):
    if isinstance(value, str):
        value = [value]
    if isinstance(value, tuple):
        value = list(value)
    if not isinstance(value, list) or not value or not all(isinstance(v, (str, int)) for v in value):
        raise BadValue("a record or a list of records (IDs such as FF-7, sets far-field / near-fault / all, paths, globs)")
    return [str(v) for v in value]


@expects("four radii [m]")
def gear_radii(value):
    if isinstance(value, str):
        value = [p.strip() for p in value.split(",")]
        try:
            value = [float(p) for p in value]
        except ValueError:
            raise BadValue("four radii r_gw, r_rp, r_fp, r_fw [m]") from None
    if isinstance(value, tuple):
        value = list(value)
    if not isinstance(value, list) or len(value) != 4:
        raise BadValue("four radii r_gw, r_rp, r_fp, r_fw [m]")
    out = []
    for v in value:
        try:
            x = as_number(v)
        except BadValue:
            raise BadValue("four radii r_gw, r_rp, r_fp, r_fw [m]") from None
        if x <= 0:
            raise BadValue("four positive radii r_gw, r_rp, r_fp, r_fw [m]")
        out.append(x)
    return tuple(out)


@expects("a column number counted from 1, or a header name")
def column_spec(value):
    """A column counted from 1 (``3`` or ``"3"``) or a header name -> int or str."""
    if isinstance(value, str) and value.strip().isdigit():
        value = int(value.strip())
    if isinstance(value, int) and not isinstance(value, bool):
        if value < 1:
            raise BadValue("a column number counted from 1, or a header name")
        return value
    if isinstance(value, str) and value.strip():
        return value.strip()
    raise BadValue("a column number counted from 1, or a header name")


@expects("two factors LO,HI with 0 < LO <= 1 <= HI")
def factor_bounds(value):
    """Property-modification factors ``LO,HI`` [-] (text ``"0.85,1.2"`` or a list of two)."""
    expected = "two factors LO,HI with 0 < LO <= 1 <= HI (e.g. 0.85,1.2)"
    if isinstance(value, str):
        try:
            value = [float(p) for p in value.split(",")]
        except ValueError:
            raise BadValue(expected) from None
    if not isinstance(value, (list, tuple)) or len(value) != 2:
        raise BadValue(expected)
    try:
        lo, hi = (as_number(v) for v in value)
    except BadValue:
        raise BadValue(expected) from None
    if not 0.0 < lo <= 1.0 <= hi:
        raise BadValue(expected)
    return (lo, hi)


@expects("T1:T2 [s], 0 < T1 < T2")
def period_band(value):
    """``"T1:T2"`` (text) or ``[T1, T2]`` [s] -> ``(T1, T2)`` with ``0 < T1 < T2`` finite."""
    expected = "T1:T2 or [T1, T2], two periods [s] with 0 < T1 < T2, such as 0.5:3"
    if isinstance(value, (int, float)) and not isinstance(value, bool):
        raise BadValue(expected + " (YAML reads an unquoted 1:3 as the base-60 number 63: quote it, "
                       "'1:3', or write [1, 3])")
    parts = value.split(":") if isinstance(value, str) else value
    if not isinstance(parts, (list, tuple)) or len(parts) != 2:
        raise BadValue(expected)
    try:
        t1, t2 = (float(p) if isinstance(p, str) else as_number(p) for p in parts)
    except (BadValue, ValueError):
        raise BadValue(expected) from None
    if not (0.0 < t1 < t2 < math.inf):
        raise BadValue(expected)
    return t1, t2


#: [s] the long-period transition TL of a design spectrum given as SDS,SD1 (ASCE 7-16 11.4.6)
DEFAULT_TL_S = 8.0


@expects("SDS,SD1[,TL] [g, g, s]")
def design_spectrum(value):
    """``"SDS,SD1[,TL]"`` (text) or ``[SDS, SD1(, TL)]`` [g, g, s] -> the numbers as given, each
    positive and finite, ``TL >= TS = SD1/SDS`` (the ASCE 7-16 11.4.6 shape)."""
    expected = "SDS,SD1 or SDS,SD1,TL ([g], [g], [s]) such as 1.0,0.6 or [1.0, 0.6]"
    parts = value.split(",") if isinstance(value, str) else value
    if not isinstance(parts, (list, tuple)) or len(parts) not in (2, 3):
        raise BadValue(expected)
    try:
        values = tuple(float(p) if isinstance(p, str) else as_number(p) for p in parts)
    except (BadValue, ValueError):
        raise BadValue(expected) from None
    if not all(0.0 < v < math.inf for v in values):
        raise BadValue(f"{expected}; each a positive number")
    TL = values[2] if len(values) == 3 else DEFAULT_TL_S
    if TL < values[1] / values[0]:
        raise BadValue(f"{expected}; TL at least TS = SD1/SDS = {values[1] / values[0]:g} s")
    return values




#: most orientations of one angle sweep, and why
MAX_ANGLES = 3600
MAX_ANGLES_WHY = ("each angle is two full analyses of every pair, and 0.1 deg steps over a turn "
                  "(3600 angles) already resolve a resultant that varies smoothly with the angle")


def angle_count(start: float, stop: float, step: float) -> float:
    """How many angles ``start, start + step, ...`` lie below ``stop`` (stop excluded), counted
    without making them (``inf`` for a step so small that the count overflows a double)."""
    n = (stop - start) / step - 1e-9
    return float(max(1, math.ceil(n))) if math.isfinite(n) else math.inf


@expects("START:STOP:STEP [deg]")
def angle_sweep(value):
    """``START:STOP:STEP`` [deg] (text) or ``{start, stop, step}`` -> ``(start, stop, step)``;
    stop excluded, a positive step."""
    expected = "START:STOP:STEP in deg with STOP > START and STEP > 0 (e.g. 0:180:15), or {start, stop, step}"
    if isinstance(value, str):
        parts = value.split(":")
        if len(parts) != 3:
            raise BadValue(expected)
        try:
            vals = [float(p) for p in parts]
        except ValueError:
            raise BadValue(expected) from None
    elif isinstance(value, dict) and set(value) == {"start", "stop", "step"}:
        try:
            vals = [as_number(value[k]) for k in ("start", "stop", "step")]
        except BadValue:
            raise BadValue(expected) from None
    elif isinstance(value, (tuple, list)) and len(value) == 3:  # as this check returns it
        try:
            vals = [as_number(v) for v in value]
        except BadValue:
            raise BadValue(expected) from None
    else:
        raise BadValue(expected)
    start, stop, step = vals
    if not all(math.isfinite(v) for v in vals) or step <= 0 or stop <= start:
        raise BadValue(expected)
    if max(abs(start), abs(stop)) > 360.0:
        raise BadValue(f"{expected}, within [-360, 360] deg (one turn holds every orientation)")
    n = angle_count(start, stop, step)
    if n > MAX_ANGLES:  # also a step of 1e-320 deg, whose count is no finite number
        raise BadValue(f"{expected}, at most {MAX_ANGLES} angles (this gives {n:.4g}); {MAX_ANGLES_WHY}")
    return start, stop, step
