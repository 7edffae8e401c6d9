"""The srbdesign exception tree.

Every error a user can cause derives from :class:`SrbdesignError`; the CLI catches it, prints
``Error: <message>`` to stderr and exits with code 1. Anything else is a bug.

Messages name the file, line, key path and value, and say what was expected.
"""

from __future__ import annotations

import difflib
from collections.abc import Iterable


class SrbdesignError(Exception):
    """Base class of all errors srbdesign reports to a user (exit code 1)."""


class InputError(SrbdesignError):
    """A parameter, option or file content that is not acceptable."""


class ParameterError(InputError):
    """A model or excitation parameter outside its allowed range.

    Parameters
    ----------
    name : the parameter's name as the user knows it (e.g. ``theta_l``)
    value : the offending value
    expected : what is allowed, in words (e.g. ``"between 0 and 15 deg"``)
    option : the :data:`srbdesign.options.OPTIONS` name whose check refused the value (None
        for other parameters); an edge re-spells it as its caller wrote it (:meth:`spelled`)
    """

    def __init__(self, name: str, value: object, expected: str, option: str | None = None):
        self.name = name
        self.value = value
        self.expected = expected
        self.option = option
        super().__init__(f"{name} = {value!r}: expected {expected}")

    def spelled(self, name: str) -> "ParameterError":
        """The same refusal naming the parameter ``name`` (``--capacity`` on the command line,
        ``jobs[1].capacity`` in a batch config)."""
        return ParameterError(name, self.value, self.expected, self.option)


class RecordFormatError(InputError):
    """A ground-motion record file that cannot be read (file and line in the message)."""

    def __init__(self, path: object, message: str, line: int | None = None):
        self.path = str(path)
        self.line = line
        where = f"{self.path}:{line}" if line is not None else self.path
        super().__init__(f"{where}: {message}")


class RecordNotFoundError(InputError):
    """A record named by ID, set or glob that is not available."""


class ConfigError(InputError):
    """A batch config or design file with one or more problems (all listed in the message)."""

    def __init__(self, problems: list[str] | str, path: object | None = None):
        if isinstance(problems, str):
            problems = [problems]
        self.problems = list(problems)
        self.path = None if path is None else str(path)
        head = f"{self.path}: " if self.path else ""
        if len(self.problems) == 1:
            msg = head + self.problems[0]
        else:
            msg = head + f"{len(self.problems)} problems:\n" + "\n".join(
                f"  - {p}" for p in self.problems
            )
        super().__init__(msg)


class DesignError(SrbdesignError):
    """The sizing procedure has no solution for the given demand and target."""


class OutputExistsError(InputError):
    """An output file exists that srbdesign did not write; it is not overwritten without --force."""


class OutputWriteError(SrbdesignError):
    """An output that could not be written (full disk, no permission); the previous file is kept."""


class BudgetError(InputError):
    """A request whose estimated memory or work exceeds its budget (the message says how to
    raise the budget)."""


def require_number(name: str, value: object, unit: str, *, allow_zero: bool = False,
                   positive: bool = True) -> float:
    """``value`` as a finite float, positive (or zero with ``allow_zero``); else ParameterError.

    Messages read ``m (mass) = -3.0: expected a positive value [kg]``.
    """
    if isinstance(value, bool):
        raise ParameterError(name, value, "a number")
    try:
        v = float(value)  # type: ignore[arg-type]
    except (TypeError, ValueError):
        raise ParameterError(name, value, "a number") from None
    if v != v or v in (float("inf"), float("-inf")):
        raise ParameterError(name, value, "a finite number")
    if positive and (v < 0 or (v == 0 and not allow_zero)):
        raise ParameterError(name, value, ("zero or a positive" if allow_zero else "a positive")
                             + f" value [{unit}]")
    return v


def closest_key(key: object, known: Iterable[str]) -> str | None:
    """The known key a misspelt ``key`` most likely meant (for "did you mean ...?"), or None."""
    close = difflib.get_close_matches(str(key), list(known), n=1, cutoff=0.6)
    return close[0] if close else None
