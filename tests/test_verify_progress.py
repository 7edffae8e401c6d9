"""The progress of a verification covers every pass that runs motions (every long run keeps its
progress bar, docs/performance.md): the design level, the MCE level (``mce_scale``), the trials
of ``adjust`` and the adjusted design's own check. The counts are exact integers, so the
assertions are exact; the bound on the trials is the bisection's (``adjust_beta``)."""

from __future__ import annotations

import math

import pytest

import srbdesign
from records_fixtures import require_peer_dir
from srbdesign.design.adjust import adjust_trials_bound
from srbdesign.design.progress import Tally

RECORDS = ["FF-7", "FF-24", "NF-9"]


@pytest.fixture(scope="module")
def design():
    return srbdesign.size(pga=0.4, target=0.1, mass=4000, srbs=4)


def _calls(design, **kw) -> tuple[list[tuple[str, int, int]], srbdesign.Verification]:
    calls: list[tuple[str, int, int]] = []
    check = srbdesign.verify(design, RECORDS, records_dir=require_peer_dir(),
                             progress=lambda i, d, t: calls.append((i, d, t)), **kw)
    return calls, check


def _monotone_to_the_end(calls) -> None:
    done = [d for _, d, _ in calls]
    totals = [t for _, _, t in calls]
    assert done == sorted(done) and totals == sorted(totals)  # neither goes back
    assert all(d <= t for _, d, t in calls)
    assert calls[-1][1] == calls[-1][2]  # the bar ends full


def test_design_level_one_call_per_motion(design):
    calls, _ = _calls(design)
    assert calls == [(r, k + 1, 3) for k, r in enumerate(RECORDS)]


def test_mce_level_is_counted(design):
    # before: the bar stopped at 3 of 3 while the three scaled motions still ran
    calls, check = _calls(design, mce_scale=1.5)
    assert check.mce is not None
    assert [(d, t) for _, d, t in calls] == [(k, 6) for k in range(1, 7)]
    assert [i for i, _, _ in calls] == RECORDS * 2


def test_adjust_trials_and_final_check_are_counted(design):
    # beta 1.5 overrides the design's: too much inertance for the target, so adjust lowers it
    calls, check = _calls(design, adjust=True, beta=1.5, mce_scale=1.5)
    assert check.adjust is not None and check.adjust.needed
    trials = len(check.adjust.trace)
    bound = adjust_trials_bound(1.5, 1e-3)
    assert trials <= bound
    _monotone_to_the_end(calls)
    # first pass (3 motions, 2 levels), then the total grows once by the bound's runs
    assert {t for _, _, t in calls} == {6, 6 + 3 * bound + 6}
    # every trial is 3 motion runs in one step, the final check one step per motion per level
    steps = [b - a for a, b in zip([0] + [d for _, d, _ in calls], [d for _, d, _ in calls])]
    assert steps[:6] == [1] * 6 and steps[6:6 + trials] == [3] * trials
    assert steps[6 + trials:6 + trials + 6] == [1] * 6


def test_trials_bound_is_the_bisection_count():
    # the bisection halves [0, beta] until its width is at most beta_tol
    for beta, tol in ((1.5, 1e-3), (0.5, 0.1), (1.0, 0.25), (2.0, 1e-6)):
        assert adjust_trials_bound(beta, tol) == 2 + math.ceil(math.log2(beta / tol)) + 1
    assert adjust_trials_bound(1e-4, 1e-3) == 2  # no bisection step below the tolerance


def test_tally_never_passes_its_total():
    seen: list[tuple[str, int, int]] = []
    tally = Tally(lambda i, d, t: seen.append((i, d, t)), 2)
    tally.step("a")
    tally.step("b", 3)  # more than announced: the total follows
    tally.grow(5)
    tally.finish()
    assert seen == [("a", 1, 2), ("b", 4, 4), ("b", 9, 9)]


def test_cli_bar_follows_a_growing_total():
    """The command line's bar takes the new total when ``adjust`` grows it (rich keeps a task's
    total until told), and stays off for a few motions."""
    from srbdesign.cli.verify import ProgressBar

    bar = ProgressBar(quiet=False)
    bar("FF-7", 1, 3)
    assert bar.bar is None  # three motions: no bar
    bar("FF-7", 3, 30)
    bar("beta 0.75", 6, 60)
    try:
        task = bar.bar.tasks[0]
        assert (task.completed, task.total) == (6, 60)
    finally:
        bar.stop()
