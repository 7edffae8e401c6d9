"""The progress of a verification over its passes (docs/verification.md, "Progress"): the
counts a progress bar shows, kept apart from what the runs compute."""

from __future__ import annotations

from typing import Callable


class Tally:
    """The progress of one verification over all its passes (the design level, the MCE level,
    the trials of ``adjust`` and the adjusted design's own verification): ``report(motion id,
    done, total)`` after each motion run, ``total`` the runs known so far. It grows once, when
    ``adjust`` starts, by the most runs its bisection can take (:func:`adjust_trials_bound`); a
    bisection that ends sooner jumps to the end (:meth:`finish`). ``done`` never passes
    ``total``, and neither goes back."""

    def __init__(self, report: Callable[[str, int, int], None] | None, total: int):
        self.report, self.total, self.done, self.last = report, total, 0, ""

    def step(self, motion_id: str, runs: int = 1) -> None:
        """``runs`` more motion runs done (the last of them ``motion_id``)."""
        self.done += runs
        self.total = max(self.total, self.done)
        self.last = motion_id
        if self.report is not None:
            self.report(motion_id, self.done, self.total)

    def grow(self, runs: int) -> None:
        """``runs`` more motion runs to come."""
        self.total += runs

    def finish(self) -> None:
        """Every run known is done (a bisection that ended before its bound)."""
        if self.done < self.total:
            self.step(self.last, self.total - self.done)
