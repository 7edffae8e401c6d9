"""Budgets: the most memory, work and input size one request may take before it is refused.

A request is estimated before anything is allocated; above its budget it is refused with a
:class:`~srbdesign.errors.BudgetError` that says how large it is, what the budget is, and how to
raise it: each budget has a default and an environment variable that overrides it. Work that
no estimate before a run can count (an end stop's contact, pre-slip's elastic regime: their
sub-steps last as long as the response stays there) is counted by the kernel as it runs,
against the same steps budget, and refused with :meth:`Budget.spent`.

========================  =============================  ==========
budget                    environment variable           default
========================  =============================  ==========
memory of one request     ``SRBDESIGN_MAX_MEMORY_MB``    2048 MB
work (integration steps)  ``SRBDESIGN_MAX_STEPS``        5e8 steps
design / config files     ``SRBDESIGN_MAX_FILE_MB``      4 MB
values of one sweep       ``SRBDESIGN_MAX_POINTS``       1e5 values
========================  =============================  ==========
"""

from __future__ import annotations

import math
import os
from dataclasses import dataclass

from srbdesign.errors import BudgetError


@dataclass(frozen=True)
class Budget:
    """One budget: ``name`` in words, its ``unit``, the ``env`` variable and its ``default``."""

    name: str
    unit: str
    env: str
    default: float

    def limit(self) -> float:
        """The budget in force: ``$env`` when set (a positive number), else the default."""
        raw = os.environ.get(self.env)
        if raw is None or raw.strip() == "":
            return self.default
        try:
            value = float(raw)
        except ValueError:
            raise BudgetError(f"${self.env} = {raw!r}: expected a positive number [{self.unit}]") from None
        if not value > 0 or value == float("inf"):
            raise BudgetError(f"${self.env} = {raw!r}: expected a positive number [{self.unit}]")
        return value

    def check(self, amount: float, what: str) -> None:
        """Refuse ``amount`` [unit] of this budget for ``what`` (the request, with the option
        the user typed) when it exceeds the limit."""
        limit = self.limit()
        if amount > limit:
            raise BudgetError(
                f"{what} needs about {amount:.3g} {self.unit} of {self.name}, above the budget of "
                f"{limit:.3g} {self.unit}; reduce it, or raise the budget with "
                f"{self.env}={_suggest(amount)}")


    def spent(self, taken: float, what: str, why: str, pace: float, most: float = 0.0) -> BudgetError:
        """The refusal of a request that spent this budget while it ran (the work of a run whose
        steps no estimate before it can count): ``taken`` [unit] when it was ended, ``why`` it
        takes that many (a clause), about ``pace`` in all at its pace so far and ``most`` were
        it to go on as it was when ended (0: not known); the value suggested is the larger."""
        return BudgetError(
            f"{what} spent the budget of {self.limit():.3g} {self.unit} of {self.name} ({taken:.3g} "
            f"taken){why}; at that pace it needs about {pace:.3g}"
            + (f", and up to about {most:.2g} going on as it was when ended" if most > pace else "")
            + f"; reduce it, or raise the budget with {self.env}={_suggest(max(pace, most))}")


def _suggest(amount: float) -> str:
    """A round value above ``amount`` for the message."""
    return f"{float(f'{amount * 1.1:.2g}'):g}"


MEMORY_MB = Budget("memory", "MB", "SRBDESIGN_MAX_MEMORY_MB", 2048.0)
STEPS = Budget("work", "integration steps", "SRBDESIGN_MAX_STEPS", 5e8)
FILE_MB = Budget("input file size", "MB", "SRBDESIGN_MAX_FILE_MB", 4.0)

#: bytes of one integration sample kept by a response history (t, x, v, a_abs, phase: float64)
BYTES_PER_SAMPLE = 8 * 8


def check_samples(n_samples: float, what: str, *, arrays: int = BYTES_PER_SAMPLE // 8) -> None:
    """Refuse a run of ``n_samples`` time steps (memory for ``arrays`` float64 histories, and
    the steps budget) before it is allocated."""
    STEPS.check(n_samples, what)
    MEMORY_MB.check(n_samples * 8 * arrays / 1e6, what)


def check_harmonic(duration_s: float, period_s: float, samples_per_cycle: float, *, runs: float = 1,
                   why: str = "the harmonic run", history: bool = True,
                   names: tuple[str, str] = ("--duration", "--samples-per-cycle")) -> None:
    """Refuse ``runs`` eq (16) runs of ``duration_s`` [s] at ``samples_per_cycle`` points a
    period of ``period_s`` [s] above the budgets: one run's history in memory (when it is
    kept), all runs' steps as work. The message names the options typed (``names``: the
    options or config keys of the duration and the samples per cycle)."""
    n = duration_s / period_s * samples_per_cycle
    what = (f"{why} ({names[0]} {duration_s:g} s = {duration_s / period_s:.3g} periods of "
            f"{names[1]} {samples_per_cycle:g}" + (f", {runs:.3g} runs)" if runs > 1 else ")"))
    STEPS.check(n * runs, what)
    if history:
        MEMORY_MB.check(n * BYTES_PER_SAMPLE / 1e6, what)


def count_range(start: float, stop: float, step: float) -> int:
    """How many values ``start, start + step, ... <= stop`` holds, without making them."""
    return int(math.floor((stop - start) / step + 1e-9)) + 1


#: the most values a sweep (or series) may list: each is at least one run
MAX_POINTS = Budget("sweep points", "values", "SRBDESIGN_MAX_POINTS", 1e5)


def check_file_size(path, size_bytes: int) -> None:
    """Refuse an input file (design, config) larger than the file budget."""
    size_mb, limit = size_bytes / 1e6, FILE_MB.limit()
    if size_mb > limit:
        raise BudgetError(f"{path}: {size_mb:.3g} MB, larger than the {limit:.3g} MB allowed for "
                          f"a design or config file; raise the limit with "
                          f"{FILE_MB.env}={_suggest(size_mb)} if the file is meant to be this large")
