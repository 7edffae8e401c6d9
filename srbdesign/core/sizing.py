"""The Section 4 design procedure (Figure 24), first three boxes, in SI units.

1. Eq (10), ``a = g (theta_u + theta_l)/2 + F_D/m``, gives the slope or the friction for a target
   constant acceleration (:func:`solve_eq10`).
2. The largest inertance ratio ``beta`` whose peak absolute acceleration under the eq (16)
   harmonic excitation (amplitude = PGA demand) stays at or below the target
   (:func:`find_max_beta`): the peak falls, then rises with ``beta`` (Section 3.2.1), so the
   upper crossing is bracketed by a scan and then bisected. Over property-bound cases and with a
   displacement capacity, :func:`find_beta_interval` gives the feasible interval of beta.
3. Eq (19): the inerter as hardware (:func:`flywheel_mass`, :func:`gear_ratio`).

Angles are radians and accelerations m/s^2 here; the CLI converts at the edge.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

from srbdesign.core.excitation import Harmonic
from srbdesign.core.models import MAX_ANGLE_DEG, NOMINAL, Bearing, PropertyCase
from srbdesign.errors import DesignError, ParameterError, require_number
from srbdesign.units import G

#: mu* = 0.0561 (550 N per tonne), "frequently used in practice" (Section 2.3.2).
DEFAULT_MU_STAR = 550.0 / (1000.0 * G)


@dataclass(frozen=True)
class Eq10Solution:
    """Slope and friction satisfying eq (10).

    Attributes
    ----------
    theta_u, theta_l : slopes [rad]; F_D_total : friction of all SRBs together [N];
    n_srbs : number of friction bearings sharing it; m : total mass [kg];
    solved : which quantity eq (10) was solved for: ``"slope"``, ``"friction"`` or ``"none"``;
    theta_exact : the unrounded solved slope theta_l [rad] (when the slope was solved)
    friction_factor : the upper-bound factor on F_D eq (10) was solved with [-] (1: nominal)
    """

    m: float
    theta_u: float
    theta_l: float
    F_D_total: float
    n_srbs: int
    solved: str
    theta_exact: float | None = None
    friction_factor: float = 1.0

    @property
    def F_D_per_bearing(self) -> float:
        """Friction per SRB [N]."""
        return self.F_D_total / self.n_srbs

    @property
    def mu_star(self) -> float:
        """``F_D / (m g)`` of the system [-]."""
        return self.F_D_total / (self.m * G)

    @property
    def constant_acceleration(self) -> float:
        """Eq (10) constant actually achieved [m/s^2]."""
        return G * 0.5 * (self.theta_u + self.theta_l) + self.F_D_total / self.m

    @property
    def upper_bound_acceleration(self) -> float:
        """Eq (10) at upper-bound friction, ``g (theta_u+theta_l)/2 + HI F_D/m`` [m/s^2]."""
        return self.slope_share + self.friction_factor * self.friction_share

    @property
    def slope_share(self) -> float:
        """``g (theta_u + theta_l)/2`` [m/s^2]: the restoring share of eq (10)."""
        return G * 0.5 * (self.theta_u + self.theta_l)

    @property
    def friction_share(self) -> float:
        """``F_D / m`` [m/s^2]: the friction share of eq (10)."""
        return self.F_D_total / self.m

    @property
    def recentres(self) -> bool:
        """True when the slope alone overcomes friction (no residual offset at rest)."""
        return self.slope_share > self.friction_share


def solve_eq10(
    *,
    target: float,
    m: float,
    n_srbs: int = 1,
    theta_u: float = 0.0,
    theta_l: float | None = None,
    F_D_per_bearing: float | None = None,
    mu_star: float | None = None,
    slope_step: float = math.radians(0.5),
    friction_factor: float = 1.0,
) -> Eq10Solution:
    """Solve eq (10) for the unknown one of slope and friction.

    Parameters
    ----------
    target : target constant acceleration [m/s^2]
    m : total mass carried [kg]; n_srbs : friction bearings sharing F_D
    theta_u : upper slope [rad]; theta_l : lower slope [rad] or None (solved)
    F_D_per_bearing : [N] or mu_star : [-] (at most one; default mu* = 0.0561 when the slope
        is solved)
    slope_step : the solved theta_l is rounded down to a multiple of this [rad] (0: exact)
    friction_factor : upper-bound factor HI on F_D [-] (property bounds): eq (10) is solved for
        ``g (theta_u+theta_l)/2 + HI F_D/m = target`` (the returned F_D is the nominal one)

    Raises
    ------
    DesignError : no positive slope or friction solves eq (10), or the slope exceeds 15 deg, or
        (both fixed) eq (10) at upper-bound friction exceeds the target; at upper-bound friction
        and with both fixed, the message names the largest friction ratio that can meet it.
    """
    friction_factor = require_number("friction factor (upper friction bound)", friction_factor, "-")
    if friction_factor < 1.0:
        raise ParameterError("friction factor (upper friction bound)", friction_factor,
                             "an upper bound of at least 1")
    F_total = _given_friction(m, n_srbs, F_D_per_bearing, mu_star)
    if theta_l is None:
        if F_total is None:
            F_total = DEFAULT_MU_STAR * m * G
        return _solve_slope(target, m, n_srbs, theta_u, F_total, slope_step, friction_factor)
    if F_total is None:
        return _solve_friction(target, m, n_srbs, theta_u, theta_l, friction_factor)
    _check_fixed_eq10(target, theta_u, theta_l, F_total / (m * G), friction_factor)
    return Eq10Solution(m, theta_u, theta_l, F_total, n_srbs, "none", friction_factor=friction_factor)


def _given_friction(m: float, n_srbs: int, F_D_per_bearing: float | None,
                    mu_star: float | None) -> float | None:
    """The total friction [N] given as a force per SRB [N] or a ratio [-] (at most one of
    them; None: neither given)."""
    if F_D_per_bearing is not None and mu_star is not None:
        raise ParameterError("--friction / --friction-ratio", (F_D_per_bearing, mu_star),
                             "only one of them")
    if F_D_per_bearing is not None:
        return F_D_per_bearing * n_srbs
    if mu_star is not None:
        return mu_star * m * G
    return None


def _solve_slope(target: float, m: float, n_srbs: int, theta_u: float, F_total: float,
                 slope_step: float, friction_factor: float) -> Eq10Solution:
    """Eq (10) solved for theta_l [rad] at the total friction ``F_total`` [N] (times the
    upper-bound factor), rounded down to ``slope_step`` [rad] and at most 15 deg."""
    # eq (10): theta_u + theta_l = 2 (a - HI F_D/m) / g
    share = friction_factor * F_total / m
    theta_sum = 2.0 * (target - share) / G
    theta_exact = theta_sum - theta_u
    if friction_factor != 1.0 and theta_exact < max(slope_step, 0.0) * (1 - 1e-12):
        raise DesignError(_upper_friction_message(target, theta_u, F_total / (m * G),
                                                  friction_factor, slope_step))
    if theta_exact <= 0.0:
        raise DesignError(
            f"no positive slope solves eq (10): the target {target / G:.4g} g is at or below "
            f"the friction share F_D/m = {share / G:.4g} g"
            + (f" plus the upper slope share g theta_u/2 = {0.5 * theta_u:.4g} g" if theta_u else "")
            + "; lower the friction (--friction-ratio) or raise the target"
        )
    theta = _round_slope(theta_exact, slope_step)
    if theta > math.radians(MAX_ANGLE_DEG):
        raise DesignError(
            f"the solved slope theta_l = {math.degrees(theta):.4g} deg exceeds {MAX_ANGLE_DEG:g} deg "
            "(eq 10 rests on small angles); raise the friction or lower the target"
        )
    return Eq10Solution(m, theta_u, theta, F_total, n_srbs, "slope", theta_exact, friction_factor)


def _round_slope(theta_exact: float, slope_step: float) -> float:
    """``theta_exact`` [rad] rounded down to a multiple of ``slope_step`` [rad] (0: exact)."""
    if not slope_step > 0:
        return theta_exact
    theta = math.floor(theta_exact / slope_step * (1 + 1e-12)) * slope_step
    if theta <= 0.0:
        raise DesignError(
            f"the solved slope theta_l = {math.degrees(theta_exact):.4g} deg rounds down to 0 "
            f"with --slope-step {math.degrees(slope_step):g} deg; use a finer --slope-step "
            "(0 for no rounding)"
        )
    return theta


def _solve_friction(target: float, m: float, n_srbs: int, theta_u: float, theta_l: float,
                    friction_factor: float) -> Eq10Solution:
    """Eq (10) solved for the nominal total friction [N] at the slopes [rad]."""
    # eq (10): HI F_D/m = a - g (theta_u + theta_l)/2
    share = target - G * 0.5 * (theta_u + theta_l)
    if share < 0.0:
        raise DesignError(
            f"no non-negative friction solves eq (10): the slope share g(theta_u+theta_l)/2 = "
            f"{0.5 * (theta_u + theta_l):.4g} g already exceeds the target {target / G:.4g} g; "
            "lower the slope"
        )
    return Eq10Solution(m, theta_u, theta_l, share * m / friction_factor, n_srbs, "friction",
                        friction_factor=friction_factor)


def _check_fixed_eq10(target: float, theta_u: float, theta_l: float, mu: float, hi: float) -> None:
    """Slope and friction both fixed: eq (10) at upper-bound friction ``hi`` (1: nominal) must
    not exceed the target [m/s^2] (to a relative 1e-9, the rounding of a target derived from them)."""
    slope_g = 0.5 * (theta_u + theta_l)
    constant_g = slope_g + hi * mu
    if constant_g * G <= target * (1.0 + 1e-9):
        return
    where = "eq (10)" if hi == 1.0 else f"eq (10) at upper-bound friction ({hi:g} x mu*)"
    head = (f"{where}: g(theta_u+theta_l)/2 + {'' if hi == 1.0 else f'{hi:g} '}F_D/m = "
            f"{slope_g:.4g} g + {hi * mu:.4g} g = {constant_g:.4g} g exceeds the target {target / G:.4g} g")
    mu_max = (target / G - slope_g) / hi
    if mu_max <= 0.0:
        raise DesignError(head + "; the slope share alone reaches it: lower the slopes or raise the target")
    raise DesignError(head + f"; the largest friction ratio that can meet it is mu* = "
                      f"{_rounded_down(mu_max):.4g} "
                      "(--friction-ratio), or raise the target")


def _rounded_down(mu_max: float) -> float:
    """``mu_max`` [-] rounded down to 4 significant digits: the value shown can be used."""
    q = 10.0 ** (math.floor(math.log10(mu_max)) - 3)
    return math.floor(mu_max / q * (1 + 1e-12)) * q


def _upper_friction_message(target: float, theta_u: float, mu: float, hi: float, slope_step: float) -> str:
    """Eq (10) at upper-bound friction leaves no slope: say the largest friction ratio that can."""
    head = (f"eq (10) at upper-bound friction: {hi:g} x mu* {mu:.4g} = {hi * mu:.4g} g of friction "
            f"leaves no slope")
    step_deg = math.degrees(max(slope_step, 0.0))
    if slope_step > 0:
        head += f" of at least {step_deg:g} deg (--slope-step)"
    head += f" within the target {target / G:.4g} g"
    # largest mu with g (theta_u + step)/2 + hi mu g <= target
    mu_max = (target / G - 0.5 * (theta_u + max(slope_step, 0.0))) / hi
    if mu_max <= 0.0:
        return head + (f"; the upper slope share g theta_u/2 = {0.5 * theta_u:.4g} g leaves no room for "
                       "friction: lower theta_u or raise the target")
    bound = f"mu* = {_rounded_down(mu_max):.4g}" if slope_step > 0 else f"below mu* = {mu_max:.4g}"
    return head + (f"; the largest friction ratio that can meet it is {bound} (--friction-ratio), "
                   "or raise the target")


@dataclass(frozen=True)
class TrialPoint:
    """One harmonic run of the beta search."""

    beta: float
    peak_acceleration: float  #: [m/s^2]
    peak_displacement: float  #: [m]
    left_arc_range: bool

    def feasible(self, target: float) -> bool:
        """Peak at or below the target."""
        return self.peak_acceleration <= target


@dataclass(frozen=True)
class BetaSearch:
    """Result of :func:`find_max_beta`: the design beta and every trial on the way."""

    beta: float
    target: float  #: [m/s^2]
    trace: tuple[TrialPoint, ...]
    best: TrialPoint  #: the trial at the design beta
    capped: bool = False  #: feasible up to beta_max: the search stopped there
    warnings: tuple[str, ...] = field(default=())


def find_max_beta(
    bearing: Bearing,
    excitation: Harmonic,
    target: float,
    *,
    beta_tol: float = 1e-3,
    scan_step: float = 0.05,
    beta_max: float = 2.0,
) -> BetaSearch:
    """Largest beta with peak ``|x_u'' + x_g''| <= target`` under ``excitation`` (Section 4).

    The peak is not monotonic in beta (it falls, then rises; at beta = 0 it may exceed the target
    by a hair), so beta = 0, scan_step, 2 scan_step, ... is scanned until a feasible beta is
    followed by an infeasible one; the crossing between them is bisected to ``beta_tol``.
    The nominal-only case of :func:`find_beta_interval`.

    Raises
    ------
    DesignError : no scanned beta up to ``beta_max`` meets the target.
    """
    res = find_beta_interval(bearing, excitation, target, beta_tol=beta_tol, scan_step=scan_step,
                             beta_max=beta_max)
    trace = tuple(TrialPoint(r.beta, r.peak_acceleration, r.peak_displacement, r.left_arc_range)
                  for r in res.trace)
    best = next(p for p in trace if p.beta == res.beta)
    return BetaSearch(res.beta, target, trace, best, capped=res.capped, warnings=res.warnings)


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

    def passes(self, beta: float, criterion: str, ok) -> bool:
        """All cases pass ``ok`` at ``beta``; the first failing case is tried first next time.
        Runs for the target may stop early (their feasibility is that of the full run)."""
        order = self.order[criterion]
        for case in order:
            if not ok(self.run(case, beta, may_stop=criterion == "target")):
                order.remove(case)
                order.insert(0, case)
                return False
        return True

    def known(self, beta: float, ok) -> bool | None:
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
        bad = max((b for b in tried if runner.known(b, disp_ok) is False), default=None)
        if bad is None:
            if runner.passes(0.0, "capacity", disp_ok):
                return 0.0
            bad = 0.0
        good = min(b for b in tried if b > bad and runner.known(b, disp_ok))
    else:
        bad, good = beta_hi, None
        for j in range(1, int(math.floor((beta_max - beta_hi) / scan_step + 1e-9)) + 1):
            beta = round(beta_hi + j * scan_step, 12)
            if runner.passes(beta, "capacity", disp_ok):
                good = beta
                break
            bad = beta
        if good is None:
            raise DesignError(
                f"the target {target / G:.4g} g needs beta <= {beta_hi:.3g}, the capacity "
                f"{capacity:.3f} m needs beta > {beta_max:g} (the peak displacement stays above it up "
                "to beta_max): raise the capacity or the target, or --beta-max")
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


# --- eq (19): the inerter as hardware -----------------------------------------------------------

def gear_ratio_of(r_gw: float, r_rp: float, r_fp: float, r_fw: float) -> float:
    """Eq (19): ``gamma_m = (r_gw r_fw) / (r_rp r_fp)`` from the gear-wheel, rack-pinion,
    flywheel-pinion and flywheel radii [m]."""
    for name, r in (("r_gw", r_gw), ("r_rp", r_rp), ("r_fp", r_fp), ("r_fw", r_fw)):
        if not (math.isfinite(r) and r > 0):
            raise ParameterError(name, r, "a positive radius [m]")
    return (r_gw * r_fw) / (r_rp * r_fp)


def flywheel_mass(inertance: float, gamma_m: float) -> float:
    """Eq (19): ``b = (1/2) m_I gamma_m^2`` -> flywheel mass ``m_I = 2 b / gamma_m^2`` [kg]."""
    return 2.0 * inertance / gamma_m**2


def gear_ratio(inertance: float, m_I: float) -> float:
    """Eq (19) inverted: the gear ratio ``gamma_m = sqrt(2 b / m_I)`` a flywheel of mass m_I needs."""
    if not (math.isfinite(m_I) and m_I > 0):
        raise ParameterError("flywheel_mass", m_I, "a positive mass [kg]", option="flywheel_mass")
    return math.sqrt(2.0 * inertance / m_I)

