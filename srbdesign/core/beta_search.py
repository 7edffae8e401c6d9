"""The beta search of the Section 4 design procedure (Figure 24), in SI units.

The largest inertance ratio ``beta`` whose peak absolute acceleration under the eq (16) harmonic
excitation (amplitude = PGA demand) stays at or below the target (:func:`find_max_beta`): the
peak falls, then rises with ``beta`` (Section 3.2.1), so the upper crossing is bracketed by a
scan and then bisected. Over property-bound cases and with a displacement capacity,
:func:`find_beta_interval` gives the feasible interval of beta. Eq (10) is :mod:`srbdesign.core.eq10`,
eq (19) (the inerter as hardware) is in :mod:`srbdesign.core.checks`.

Accelerations are m/s^2 here; the CLI converts at the edge.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass, field

from srbdesign.core.excitation import Harmonic
from srbdesign.core.models import NOMINAL, Bearing, PropertyCase
from srbdesign.errors import DesignError, ParameterError
from srbdesign.units import G


def find_max_beta(
    bearing: Bearing,
    excitation: Harmonic,
    target: float,
    *,
    beta_tol: float = 1e-3,
    scan_step: float = 0.05,
    beta_max: float = 2.0,
) -> BetaInterval:
    """Largest beta with peak ``|x_u'' + x_g''| <= target`` under ``excitation`` (Section 4).

    The peak is not monotonic in beta (it falls, then rises; at beta = 0 it may exceed the target
    by a hair), so beta = 0, scan_step, 2 scan_step, ... is scanned until a feasible beta is
    followed by an infeasible one; the crossing between them is bisected to ``beta_tol``.
    The nominal-only case of :func:`find_beta_interval`, whose result it returns (``.best`` is
    the run at the design beta, ``.trace`` every run).

    Raises
    ------
    DesignError : no scanned beta up to ``beta_max`` meets the target.
    """
    return find_beta_interval(bearing, excitation, target, beta_tol=beta_tol, scan_step=scan_step,
                              beta_max=beta_max)


@dataclass(frozen=True)
class CaseRun:
    """One harmonic run of :func:`find_beta_interval`: one property case at one beta."""

    beta: float
    case: str  #: the :class:`srbdesign.core.models.PropertyCase` name
    peak_acceleration: float  #: [m/s^2]
    peak_displacement: float  #: [m]
    left_arc_range: bool
    #: an early-stopped feasibility run: its peaks are those up to where the peak acceleration
    #: first exceeded the target (lower bounds of the full run's)
    stopped: bool = False


@dataclass(frozen=True)
class BetaInterval:
    """Result of :func:`find_beta_interval`: the feasible betas, the design beta, every run.

    Attributes
    ----------
    beta : the design beta, ``beta_max`` [-]
    beta_min : smallest beta whose peak displacement stays within the capacity in every case [-]
        (None without a capacity)
    beta_max : largest beta whose peak acceleration stays at or below the target in every case [-]
    target : [m/s^2]; capacity : [m] or None
    cases : the property cases searched over
    at_design : every case's run at the design beta, in the order of ``cases``
    trace : every run in the order made (a beta where a case already failed lacks the cases
        not yet run there)
    capped : the target is met up to the search's ``beta_max``: the search stopped there
    """

    beta: float
    beta_min: float | None
    beta_max: float
    target: float
    capacity: float | None
    cases: tuple[PropertyCase, ...]
    at_design: tuple[CaseRun, ...]
    trace: tuple[CaseRun, ...]
    capped: bool = False
    warnings: tuple[str, ...] = field(default=())

    @property
    def governing_acceleration(self) -> str:
        """Name of the case with the largest peak acceleration at the design beta."""
        return max(self.at_design, key=lambda r: r.peak_acceleration).case

    @property
    def governing_displacement(self) -> str:
        """Name of the case with the largest peak displacement at the design beta."""
        return max(self.at_design, key=lambda r: r.peak_displacement).case

    @property
    def required_capacity(self) -> float:
        """The governing peak displacement at the design beta [m]."""
        return max(r.peak_displacement for r in self.at_design)

    @property
    def best(self) -> CaseRun:
        """The first case's run at the design beta (the nominal case's, where it is searched)."""
        return self.at_design[0]

    @property
    def runs(self) -> int:
        """Number of harmonic runs made."""
        return len(self.trace)


class _CaseRunner:
    """Harmonic runs of each case at each beta, made once, checked in a learning order."""

    def __init__(self, bearing: Bearing, excitation: Harmonic, cases: tuple[PropertyCase, ...],
                 stop_above: float | None = None):
        self.bearing, self.excitation, self.cases = bearing, excitation, cases
        self.stop_above = stop_above  #: [m/s^2] target runs may stop above it (None: never)
        self.done: dict[tuple[str, float], CaseRun] = {}
        self.trace: list[CaseRun] = []
        self.order = {"target": list(cases), "capacity": list(cases)}

    def run(self, case: PropertyCase, beta: float, may_stop: bool = False) -> CaseRun:
        """The run of ``case`` at ``beta``: full, or (``may_stop``) stopped past ``stop_above``.
        A stopped run asked for in full is run again and takes its place in the trace."""
        from srbdesign.core.integrator import simulate

        key = (case.name, beta)
        old = self.done.get(key)
        if old is None or (old.stopped and not may_stop):
            r = simulate(case.apply(self.bearing.with_beta(beta)), self.excitation, store_history=False,
                         stop_above=self.stop_above if may_stop else None)
            self.done[key] = CaseRun(beta, case.name, r.peak_acceleration, r.peak_displacement,
                                     r.left_arc_range, r.stopped)
            if old is None:
                self.trace.append(self.done[key])
            else:
                self.trace[self.trace.index(old)] = self.done[key]
        return self.done[key]

    def passes(self, beta: float, criterion: str, ok: Callable[[CaseRun], bool]) -> bool:
        """All cases pass ``ok`` at ``beta``; the first failing case is tried first next time.
        Runs for the target may stop early (their feasibility is that of the full run)."""
        order = self.order[criterion]
        for case in order:
            if not ok(self.run(case, beta, may_stop=criterion == "target")):
                order.remove(case)
                order.insert(0, case)
                return False
        return True

    def known(self, beta: float, ok: Callable[[CaseRun], bool]) -> bool | None:
        """``ok`` (a bound on a peak) at ``beta`` from the runs made: True (all cases pass), False
        (one fails), None. A stopped run's peaks are lower bounds: it can fail, not pass."""
        runs = [self.done.get((c.name, beta)) for c in self.cases]
        if any(r is not None and not ok(r) for r in runs):
            return False
        return True if all(r is not None and not r.stopped for r in runs) else None


def find_beta_interval(
    bearing: Bearing,
    excitation: Harmonic,
    target: float,
    cases: tuple[PropertyCase, ...] = (NOMINAL,),
    *,
    capacity: float | None = None,
    beta_tol: float = 1e-3,
    scan_step: float = 0.05,
    beta_max: float = 2.0,
    early_stop: bool = False,
) -> BetaInterval:
    """The feasible betas ``[beta_min, beta_max]`` over property cases and a displacement capacity.

    ``beta_max`` [-]: the largest beta whose eq (16) peak ``|x_u'' + x_g''|`` stays at or below
    ``target`` [m/s^2] in every case (the scan and bisection of :func:`find_max_beta`, with "feasible"
    meaning every case). ``beta_min`` [-]: with ``capacity`` [m], the smallest beta whose peak
    ``|x_u|`` stays within it in every case; the peak displacement falls as beta grows (Section
    3.2.1), so the crossing is bisected to ``beta_tol`` between the largest beta known to exceed
    the capacity and the design beta. The design takes ``beta_max``.

    Each (case, beta) is run once; at each beta the case that failed last is run first, and a beta
    is rejected at its first failing case. With ``early_stop`` a run made only to test the target
    ends as soon as its peak acceleration exceeds it (:class:`CaseRun` ``stopped``; the same beta
    is found): the design beta's runs and any run the capacity search reads are full, but the
    trace's infeasible runs may be stopped ones.

    Raises
    ------
    DesignError : no beta up to ``beta_max`` meets the target in every case, or the capacity needs
        a beta above the one the target allows (the message names both limits).
    """
    if not beta_tol > 0:
        raise ParameterError("beta_tol", beta_tol, "a positive tolerance", option="beta_tol")
    if capacity is not None and not (math.isfinite(capacity) and capacity > 0):
        raise ParameterError("capacity", capacity, "a positive displacement capacity [m]", option="capacity")
    cases = tuple(cases)
    names = [c.name for c in cases]
    if not cases or len(set(names)) != len(names):
        raise ParameterError("cases", names, "at least one property case, each named once")
    runner = _CaseRunner(bearing, excitation, cases, target if early_stop else None)

    def acc_ok(r: CaseRun) -> bool:
        return r.peak_acceleration <= target

    lo = hi = None
    for j in range(int(math.floor(beta_max / scan_step + 1e-9)) + 1):
        beta = round(j * scan_step, 12)
        if runner.passes(beta, "target", acc_ok):
            lo = beta
        elif lo is not None:
            hi = beta
            break
    if lo is None:
        raise DesignError(_no_beta_message(runner, bearing, target, beta_max))
    warnings: tuple[str, ...] = ()
    if hi is None:
        warnings = (f"the peak stays at or below the target up to beta_max = {beta_max:g}; the search "
                    "stopped there (raise --beta-max to look further)",)
    else:
        while hi - lo > beta_tol:
            mid = 0.5 * (lo + hi)
            if not lo < mid < hi:  # the doubles between them are used up (a beta_tol of 1e-300)
                break
            lo, hi = (mid, hi) if runner.passes(mid, "target", acc_ok) else (lo, mid)
    beta_min = None if capacity is None else _capacity_limit(runner, lo, capacity, target, beta_tol,
                                                            scan_step, beta_max)
    at_design = tuple(runner.run(c, lo) for c in cases)
    return BetaInterval(lo, beta_min, lo, target, capacity, cases, at_design, tuple(runner.trace),
                        capped=hi is None, warnings=warnings)


def _no_beta_message(runner: _CaseRunner, bearing: Bearing, target: float, beta_max: float) -> str:
    by_name = {c.name: c for c in runner.cases}
    for r in [r for r in runner.trace if r.stopped]:  # the lowest peak found needs full runs
        runner.run(by_name[r.case], r.beta)
    worst: dict[float, CaseRun] = {}
    for r in runner.trace:
        if r.beta not in worst or r.peak_acceleration > worst[r.beta].peak_acceleration:
            worst[r.beta] = r
    best = min(worst.values(), key=lambda q: q.peak_acceleration)
    multi = len(runner.cases) > 1
    return (
        f"no beta in [0, {beta_max:g}] keeps the peak acceleration at or below the target "
        f"{target / G:.4g} g{' in every property case' if multi else ''}: the lowest peak found is "
        f"{best.peak_acceleration / G:.4g} g at beta = {best.beta:g}"
        + (f" (case {best.case})" if multi else "")
        + f"; the target is below what the slope-plus-friction constant "
        f"({bearing.constant_acceleration / G:.4g} g) and an inerter can reach. Raise the target "
        "or reduce the slope or friction"
    )


def _capacity_limit(runner: _CaseRunner, beta_hi: float, capacity: float, target: float,
                    beta_tol: float, scan_step: float, beta_max: float) -> float:
    """Smallest beta [-] whose peak |x_u| stays within ``capacity`` [m] in every case.

    Raises DesignError when it lies above ``beta_hi``, the largest beta the target allows.
    """
    def disp_ok(r: CaseRun) -> bool:
        return r.peak_displacement <= capacity

    if runner.passes(beta_hi, "capacity", disp_ok):
        tried = {b for (_, b) in runner.done if b <= beta_hi}
        failed = max((b for b in tried if runner.known(b, disp_ok) is False), default=None)
        if failed is None:
            if runner.passes(0.0, "capacity", disp_ok):
                return 0.0
            failed = 0.0
        bad = failed
        good = min(b for b in tried if b > bad and runner.known(b, disp_ok))
    else:
        bad, passed = beta_hi, None
        for j in range(1, int(math.floor((beta_max - beta_hi) / scan_step + 1e-9)) + 1):
            beta = round(beta_hi + j * scan_step, 12)
            if runner.passes(beta, "capacity", disp_ok):
                passed = beta
                break
            bad = beta
        if passed is None:
            raise DesignError(
                f"the target {target / G:.4g} g needs beta <= {beta_hi:.3g}, the capacity "
                f"{capacity:.3f} m needs beta > {beta_max:g} (the peak displacement stays above it up "
                "to beta_max): raise the capacity or the target, or --beta-max")
        good = passed
    while good - bad > beta_tol:
        mid = 0.5 * (bad + good)
        if not bad < mid < good:  # no double between them: as fine as beta can be told apart
            break
        bad, good = (bad, mid) if runner.passes(mid, "capacity", disp_ok) else (mid, good)
    if good > beta_hi:
        raise DesignError(
            f"the target {target / G:.4g} g needs beta <= {beta_hi:.3g}, the capacity {capacity:.3f} m "
            f"needs beta >= {good:.3g}: no beta meets both; raise the capacity or the target")
    return good
