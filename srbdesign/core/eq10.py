"""Eq (10), the first box of the Section 4 design procedure (Figure 24), in SI units.

``a = g (theta_u + theta_l)/2 + F_D/m`` gives the slope or the friction for a target constant
acceleration (:func:`solve_eq10`), at the upper-bound friction when property bounds are given.
Angles are radians and accelerations m/s^2 here; the CLI converts at the edge.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

from srbdesign.core.models import MAX_ANGLE_DEG, friction_forms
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
        """Friction per SRB [N] (:func:`~srbdesign.core.models.friction_forms`)."""
        return friction_forms(self.m, self.n_srbs, total=self.F_D_total).per_bearing

    @property
    def mu_star(self) -> float:
        """``F_D / (m g)`` of the system [-] (Section 2.3.2)."""
        return friction_forms(self.m, self.n_srbs, total=self.F_D_total).mu_star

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
    DesignError : no positive slope or friction solves eq (10), or the slope exceeds 15 deg; at
        upper-bound friction the message names the largest friction ratio that can meet it.
        With both slope and friction fixed nothing is solved and nothing is refused here: the
        beta search decides (see :func:`fixed_eq10_excess`).
    """
    friction_factor = require_number("friction factor (upper friction bound)", friction_factor, "-")
    if friction_factor < 1.0:
        raise ParameterError("friction factor (upper friction bound)", friction_factor,
                             "an upper bound of at least 1")
    F_total = _given_friction(m, n_srbs, F_D_per_bearing, mu_star)
    if theta_l is None:
        if F_total is None:
            F_total = friction_forms(m, n_srbs, mu_star=DEFAULT_MU_STAR).total
        return _solve_slope(target, m, n_srbs, theta_u, F_total, slope_step, friction_factor)
    if F_total is None:
        return _solve_friction(target, m, n_srbs, theta_u, theta_l, friction_factor)
    return Eq10Solution(m, theta_u, theta_l, F_total, n_srbs, "none", friction_factor=friction_factor)


def _given_friction(m: float, n_srbs: int, F_D_per_bearing: float | None,
                    mu_star: float | None) -> float | None:
    """The total friction [N] given as a force per SRB [N] or a ratio [-] (at most one of
    them; None: neither given)."""
    if F_D_per_bearing is not None and mu_star is not None:
        raise ParameterError("--friction / --friction-ratio", (F_D_per_bearing, mu_star),
                             "only one of them")
    if F_D_per_bearing is None and mu_star is None:
        return None
    return friction_forms(m, n_srbs, per_bearing=F_D_per_bearing, mu_star=mu_star).total


def _solve_slope(target: float, m: float, n_srbs: int, theta_u: float, F_total: float,
                 slope_step: float, friction_factor: float) -> Eq10Solution:
    """Eq (10) solved for theta_l [rad] at the total friction ``F_total`` [N] (times the
    upper-bound factor), rounded down to ``slope_step`` [rad] and at most 15 deg."""
    # eq (10): theta_u + theta_l = 2 (a - HI F_D/m) / g
    share = friction_factor * F_total / m
    theta_sum = 2.0 * (target - share) / G
    theta_exact = theta_sum - theta_u
    if friction_factor != 1.0 and theta_exact < max(slope_step, 0.0) * (1 - 1e-12):
        raise DesignError(_upper_friction_message(target, theta_u, friction_forms(m, total=F_total).mu_star,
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


def fixed_eq10_excess(sol: Eq10Solution, target: float) -> float:
    """Slope and friction both fixed: by how much eq (10) at upper-bound friction exceeds the
    target [m/s^2] (0 when it does not, to a relative 1e-9: the rounding of a target derived from
    them).

    With nothing solved for, eq (10) is not a lower bound on the ARI-SRB's peak: in the sloped
    range (eqs 13-15, 20-22) ``a_t = -(F_D sgn x_u' + F_r)/M + (1 - c/M) x_g''`` with
    ``M = (1 + 3 R_m/8 + beta) m``, so the inerter lowers the first term below the constant; the
    beta search decides (the paper's Figure 11 read-out: 0.08225 g against 0.0822 g).
    """
    excess = sol.upper_bound_acceleration - target
    return excess if excess > target * 1e-9 else 0.0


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
