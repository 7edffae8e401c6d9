"""Budgets of batch jobs, checked with the config (``run --check``) before anything
runs: the values of a sweep, and the memory and work of its eq (16) runs and of an analyze job's
(:mod:`srbdesign.budgets`)."""

from __future__ import annotations

from srbdesign.budgets import MAX_POINTS, STEPS, check_harmonic, count_range
from srbdesign.core.excitation import DEFAULT_SAMPLES_PER_CYCLE
from srbdesign.design.analysis import check_period
from srbdesign.errors import BudgetError, ConfigError, ParameterError


def _harmonic_steps(opts: dict, why: str) -> float:
    """Steps of one eq (16) run of ``opts`` (edge units), refused above the per-run budgets."""
    period = opts["period"]
    check_period(period, "period")
    duration = opts.get("duration") or 200.0 * period  # the default T of eq (16)
    spc = opts.get("samples_per_cycle") or DEFAULT_SAMPLES_PER_CYCLE
    check_harmonic(duration, period, spc, why=why, names=("duration", "samples_per_cycle"))
    return duration / period * spc


def range_budget_problem(start: float, stop: float, step: float) -> str | None:
    """Why ``{start, stop, step}`` holds too many values to make, or None (counted, not made:
    ``{start: 0, stop: 1, step: 1e-9}`` is 1e9 values)."""
    try:
        MAX_POINTS.check(count_range(start, stop, step), f"{{start: {start:g}, stop: {stop:g}, step: {step:g}}}")
    except BudgetError as err:
        return str(err)
    return None


def check_config_budgets(config) -> None:
    """Refuse a validated config whose jobs are above a budget: a ConfigError listing each,
    ``jobs[i] (name): ...``."""
    problems = [f"jobs[{job.index}] ({job.name}): {p}" for job in config.jobs if (p := job_budget_problem(job))]
    if problems:
        raise ConfigError(problems, config.path)


def job_budget_problem(job) -> str | None:
    """Why ``job`` (a validated :class:`~srbdesign.study.config.Job`) is above a budget (or has
    a period no earthquake has, :func:`~srbdesign.design.analysis.check_period`), or None."""
    try:
        if job.kind == "analyze" and not job.records and "period" in job.options:
            _harmonic_steps(job.options, f"job {job.name}")
        elif job.kind == "sweep" and job.sweep and "series" in job.sweep:
            _sweep(job)
    except (BudgetError, ParameterError) as err:
        return str(err)
    return None


def _sweep(job) -> None:
    s = job.sweep
    points = len(s["values"]) * len(s["series"]) * (2 if "baseline" in s else 1)
    MAX_POINTS.check(points, f"sweep {job.name} ({len(s['values'])} values x {len(s['series'])} series)")
    if job.records:
        total = sum(r.npts for r in job.records)
        STEPS.check(points * total, f"sweep {job.name} ({points} points on {len(job.records)} records)")
        return
    steps = 0.0
    for ser in s["series"]:
        for v in s["values"]:
            opts = {**s["base"], **ser["overrides"], s["parameter"]: v}
            if "period" in opts and "amplitude" in opts:
                steps += _harmonic_steps(opts, f"sweep {job.name} at {s['parameter']} = {v:g}")
    STEPS.check(steps * (2 if "baseline" in s else 1), f"sweep {job.name} ({points} harmonic runs)")
