"""The Section 4 design procedure (Figure 24), first three boxes, in SI units.

1. Eq (10), ``a = g (theta_u + theta_l)/2 + F_D/m``, gives the slope or the friction for a target
   constant acceleration (:func:`solve_eq10`).
2. The largest inertance ratio ``beta`` whose peak absolute acceleration under the eq (16)
   harmonic excitation (amplitude = PGA demand) stays at or below the target
   (:func:`find_max_beta`): the peak falls, then rises with ``beta`` (Section 3.2.1), so the
   upper crossing is bracketed by a scan and then bisected.
3. Eq (19): the inerter as hardware (:func:`flywheel_mass`, :func:`gear_ratio`).

Angles are radians and accelerations m/s^2 here; the CLI converts at the edge.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

from srbdesign.core.excitation import Harmonic
from srbdesign.core.models import MAX_ANGLE_DEG, Bearing
from srbdesign.errors import DesignError, ParameterError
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
    """

    m: float
    theta_u: float
    theta_l: float
    F_D_total: float
    n_srbs: int
    solved: str
    theta_exact: float | None = None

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

    Raises
    ------
    DesignError : no positive slope or friction solves eq (10), or the slope exceeds 15 deg.
    """
    if F_D_per_bearing is not None and mu_star is not None:
        raise ParameterError("--friction / --friction-ratio", (F_D_per_bearing, mu_star),
                             "only one of them")
    if F_D_per_bearing is not None:
        F_total = F_D_per_bearing * n_srbs
    elif mu_star is not None:
        F_total = mu_star * m * G
    else:
        F_total = None
    max_theta = math.radians(MAX_ANGLE_DEG)
    if theta_l is None:
        if F_total is None:
            F_total = DEFAULT_MU_STAR * m * G
        share = F_total / m
        theta_sum = 2.0 * (target - share) / G
        theta_exact = theta_sum - theta_u
        if theta_exact <= 0.0:
            raise DesignError(
                f"no positive slope solves eq (10): the target {target / G:.4g} g is at or below "
                f"the friction share F_D/m = {share / G:.4g} g"
                + (f" plus the upper slope share g theta_u/2 = {0.5 * theta_u:.4g} g" if theta_u else "")
                + "; lower the friction (--friction-ratio) or raise the target"
            )
        theta = theta_exact
        if slope_step > 0:
            theta = math.floor(theta_exact / slope_step * (1 + 1e-12)) * slope_step
            if theta <= 0.0:
                raise DesignError(
                    f"the solved slope theta_l = {math.degrees(theta_exact):.4g} deg rounds down to 0 "
                    f"with --slope-step {math.degrees(slope_step):g} deg; use a finer --slope-step "
                    "(0 for no rounding)"
                )
        if theta > max_theta:
            raise DesignError(
                f"the solved slope theta_l = {math.degrees(theta):.4g} deg exceeds {MAX_ANGLE_DEG:g} deg "
                "(eq 10 rests on small angles); raise the friction or lower the target"
            )
        return Eq10Solution(m, theta_u, theta, F_total, n_srbs, "slope", theta_exact)
    if F_total is None:
        share = target - G * 0.5 * (theta_u + theta_l)
        if share < 0.0:
            raise DesignError(
                f"no non-negative friction solves eq (10): the slope share g(theta_u+theta_l)/2 = "
                f"{0.5 * (theta_u + theta_l):.4g} g already exceeds the target {target / G:.4g} g; "
                "lower the slope"
            )
        return Eq10Solution(m, theta_u, theta_l, share * m, n_srbs, "friction")
    return Eq10Solution(m, theta_u, theta_l, F_total, n_srbs, "none")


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

    Raises
    ------
    DesignError : no scanned beta up to ``beta_max`` meets the target.
    """
    from srbdesign.core.integrator import simulate

    if not beta_tol > 0:
        raise ParameterError("--beta-tol", beta_tol, "a positive tolerance")
    trace: list[TrialPoint] = []

    def run(beta: float) -> TrialPoint:
        r = simulate(bearing.with_beta(beta), excitation, store_history=False)
        p = TrialPoint(beta, r.peak_acceleration, r.peak_displacement, r.left_arc_range)
        trace.append(p)
        return p

    lo: TrialPoint | None = None
    hi: TrialPoint | None = None
    nsteps = int(math.floor(beta_max / scan_step + 1e-9))
    for j in range(nsteps + 1):
        p = run(round(j * scan_step, 12))
        if p.feasible(target):
            lo = p
        elif lo is not None:
            hi = p
            break
    if lo is None:
        best = min(trace, key=lambda q: q.peak_acceleration)
        raise DesignError(
            f"no beta in [0, {beta_max:g}] keeps the peak acceleration at or below the target "
            f"{target / G:.4g} g: the lowest peak found is {best.peak_acceleration / G:.4g} g at "
            f"beta = {best.beta:g}; the target is below what the slope-plus-friction constant "
            f"({bearing.constant_acceleration / G:.4g} g) and an inerter can reach. Raise the target "
            "or reduce the slope or friction"
        )
    if hi is None:
        return BetaSearch(lo.beta, target, tuple(trace), lo, capped=True, warnings=(
            f"the peak stays at or below the target up to beta_max = {beta_max:g}; the search "
            "stopped there (raise --beta-max to look further)",))
    while hi.beta - lo.beta > beta_tol:
        mid = run(0.5 * (lo.beta + hi.beta))
        if mid.feasible(target):
            lo = mid
        else:
            hi = mid
    return BetaSearch(lo.beta, target, tuple(trace), lo)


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
        raise ParameterError("--flywheel-mass", m_I, "a positive mass [kg]")
    return math.sqrt(2.0 * inertance / m_I)

