"""Bearing parameters and the coefficients of the equations of motion.

One parameter set covers the three models of the paper (Lai, Wang & Hsu 2023):

- SRB, eqs (10)-(12): ``R_m = 0``, ``beta = 0``;
- IRM-SRB (inherent rotational mass of the roller), eqs (13)-(15): ``beta = 0``;
- ARI-SRB (added rotational inerter), eqs (20)-(22).

All three are written as one equation (eq 20 with its arc-range forms 21/22)::

    M x_u'' = -F_D sgn(x_u') - c x_g'' - F_r(x_u)

with ``M = (1 + 3/8 R_m + beta) m`` (inertia, denominators of eqs 13-15, 20-22),
``c = (1 + R_m/2) m`` (ground-inertia term inside the brackets) and the restoring force

- sloped range ``|x_u| > d`` (eqs 10, 13, 20): ``F_r = m g [(theta_u + theta_l)/2 + R_m theta_l/2] sgn(x_u)``;
- arc range, both plates sloped (eqs 11, 14, 21): ``F_r = (1 + R_m/2) m g x_u / (2 R)``;
- arc range, one plate flat (eqs 12, 15, 22): ``F_r = (1 + R_m) m g x_u / (4 R)``.

Units: SI and radians throughout; :func:`make_bearing` takes degrees at the edge.
"""

from __future__ import annotations

import dataclasses
import math
from dataclasses import dataclass, field
from typing import Any, cast

from srbdesign.core.stops import EndStop
from srbdesign.errors import ParameterError, require_number
from srbdesign.options import OPTIONS, check_option
from srbdesign.units import G

#: Largest sloping angle accepted [deg]: eq (10) rests on small angles (sin theta ~ theta).
MAX_ANGLE_DEG = 15.0
#: How the friction damping force responds to the normal force: ``constant`` (a preloaded
#: damper, F_D fixed; the paper's device) or ``normal`` (F_D(t) = mu* m g_eff(t), proportional
#: to the normal force under vertical ground motion).
FRICTION_MODELS = ("constant", "normal")
#: Smallest arc radius and arc range accepted [m]: below these the arc-range frequency
#: sqrt(k/M) is so high that no physical bearing is meant (and the integrator would crawl).
MIN_R = 1e-3
MIN_D = 1e-4
#: Largest arc radius accepted [m]. A huge R is a flat surface, a legitimate limit that the
#: integrator follows to round-off (tests/verification/test_flat_limit.py); beyond 1e300 m the
#: arc frequency squared, about g/R, nears the smallest normal double.
MAX_R = 1e300
#: What the bearing options allow, in words (the keywords of make_bearing take these checks)
OPTIONS_EXPECTED = {name: cast(Any, OPTIONS[name].check).expected for name in
                    ("mass", "theta_u", "theta_l", "friction", "friction_ratio", "arc_radius",
                     "arc_range", "roller_mass_ratio", "beta")}
#: Relative jump of the restoring force at |x_u| = d above which a warning is issued.
FORCE_JUMP_WARN = 0.01


@dataclass(frozen=True)
class Bearing:
    """A sloped rolling-type bearing (SRB, IRM-SRB or ARI-SRB), SI units.

    Attributes
    ----------
    m : total mass of protected object and upper plate [kg]
    theta_u, theta_l : sloping angles of the upper and lower rolling surfaces [rad]
    F_D : friction damping force [N] (Coulomb)
    R : curvature radius of the arc rolling range [m]
    d : half-width of the arc rolling range, ``|x_u| <= d`` [m]
    R_m : roller mass ratio ``m_r / m`` [-] (eqs 13-15)
    beta : inertance ratio ``b / m`` of the added rotational inerter [-] (eq 19)
    warnings : messages produced while resolving the parameters
    friction_model : ``"constant"`` or ``"normal"`` (:data:`FRICTION_MODELS`); matters only
        under vertical ground motion
    stop : the end stops at ``|x_u| = D_s`` (:mod:`srbdesign.core.stops`), or None for a
        bearing whose stroke never ends
    friction_stiffness : pre-slip friction, the stiffness ``k_0`` [N/m] of the
        elastic-perfectly-plastic friction element (docs/model.md, "Pre-slip friction"), or None
        for ideal Coulomb friction
    """

    m: float
    theta_u: float
    theta_l: float
    F_D: float
    R: float
    d: float
    R_m: float = 0.0
    beta: float = 0.0
    warnings: tuple[str, ...] = field(default=(), compare=False)
    stop: EndStop | None = None
    friction_model: str = "constant"
    friction_stiffness: float | None = None

    def __post_init__(self) -> None:
        # whoever builds one (make_bearing, dataclasses.replace, by hand): nothing that divides
        # by zero (m, R, d: mu*, the arc stiffness, the arc period) or feeds the kernel a NaN
        for name, unit, zero in (("m", "kg", False), ("R", "m", False), ("d", "m", False),
                                 ("F_D", "N", True), ("R_m", "-", True), ("beta", "-", True)):
            value = getattr(self, name)
            if not (type(value) is float and 0.0 <= value < math.inf and (zero or value > 0.0)):
                require_number(f"Bearing.{name}", value, unit, allow_zero=zero)
        for name in ("theta_u", "theta_l"):
            value = require_number(f"Bearing.{name}", getattr(self, name), "rad", allow_zero=True)
            if value > math.radians(MAX_ANGLE_DEG):
                raise ParameterError(f"Bearing.{name}", value, f"an angle of at most {MAX_ANGLE_DEG:g} deg "
                                     f"({math.radians(MAX_ANGLE_DEG):.6g} rad)")
        if self.theta_u == 0.0 and self.theta_l == 0.0:
            raise ParameterError("Bearing.theta_u, theta_l", (self.theta_u, self.theta_l),
                                 "at least one sloping angle above 0 (eq 10 needs a slope)")
        if self.friction_model not in FRICTION_MODELS:
            raise ParameterError("Bearing.friction_model", self.friction_model,
                                 " or ".join(repr(m) for m in FRICTION_MODELS))
        if self.friction_stiffness is not None:
            check_option("friction_stiffness", self.friction_stiffness, "Bearing.friction_stiffness")
            if self.stop is not None:
                raise ParameterError("friction_stiffness with stop", (self.friction_stiffness, self.stop.D_s),
                                     "one of them: pre-slip friction (--friction-stiffness) and end stops "
                                     "(--stop) are not integrated together (docs/model.md)")

    # --- coefficients of the equation of motion -------------------------------------
    @property
    def one_plate_flat(self) -> bool:
        """True when theta_u or theta_l is zero: arc range follows eqs (12)/(15)/(22)."""
        return self.theta_u == 0.0 or self.theta_l == 0.0

    @property
    def M(self) -> float:
        """Effective inertia ``(1 + 3/8 R_m + beta) m`` [kg] (eqs 13-15, 20-22)."""
        return (1.0 + 0.375 * self.R_m + self.beta) * self.m

    @property
    def c(self) -> float:
        """Ground-inertia coefficient ``(1 + R_m/2) m`` [kg] (eqs 13-15, 20-22)."""
        return (1.0 + 0.5 * self.R_m) * self.m

    @property
    def k_arc(self) -> float:
        """Arc-range stiffness [N/m]: eq (21) ``(1+R_m/2) m g/(2R)`` or eq (22) ``(1+R_m) m g/(4R)``."""
        if self.one_plate_flat:
            return (1.0 + self.R_m) * self.m * G / (4.0 * self.R)
        return (1.0 + 0.5 * self.R_m) * self.m * G / (2.0 * self.R)

    @property
    def F_slope(self) -> float:
        """Sloped-range restoring force magnitude [N] (eq 20): ``m g [(theta_u+theta_l)/2 + R_m theta_l/2]``."""
        return self.m * G * (0.5 * (self.theta_u + self.theta_l) + 0.5 * self.R_m * self.theta_l)

    @property
    def mu_star(self) -> float:
        """Normalised friction ``F_D / (m g)`` [-] (Section 2.3.2; :func:`friction_forms`)."""
        return friction_forms(self.m, total=self.F_D).mu_star

    @property
    def inertance(self) -> float:
        """Inertance ``b = beta m`` [kg] (eq 19)."""
        return self.beta * self.m

    @property
    def constant_acceleration(self) -> float:
        """Eq (10): transmitted constant acceleration of the SRB in the sloped range [m/s^2]."""
        return G * 0.5 * (self.theta_u + self.theta_l) + self.F_D / self.m

    @property
    def arc_period(self) -> float:
        """Period of free, frictionless oscillation in the arc range, ``2 pi sqrt(M/k)`` [s]."""
        return 2.0 * math.pi * math.sqrt(self.M / self.k_arc)

    @property
    def force_jump(self) -> float:
        """Relative jump of the restoring force at ``|x_u| = d``: ``|k d - F_slope| / F_slope``."""
        return abs(self.k_arc * self.d - self.F_slope) / self.F_slope

    @property
    def recentres(self) -> bool:
        """True when the slope alone overcomes friction: ``g (theta_u+theta_l)/2 > F_D/m``."""
        return G * 0.5 * (self.theta_u + self.theta_l) > self.F_D / self.m

    def with_beta(self, beta: float) -> "Bearing":
        """The same bearing with another inertance ratio (validated)."""
        beta = _option("beta", "beta", beta)
        return dataclasses.replace(self, beta=beta)

    def with_stop(self, stop: EndStop | None) -> "Bearing":
        """The same bearing with end stops (None: none)."""
        return dataclasses.replace(self, stop=stop)

    def describe(self) -> dict[str, Any]:
        """Resolved parameters at the edge units (deg, N, m) for output."""
        return {
            "model": "SRB" if (self.R_m == 0 and self.beta == 0) else ("IRM-SRB" if self.beta == 0 else "ARI-SRB"),
            "m_kg": self.m,
            "theta_u_deg": round(math.degrees(self.theta_u), 12),
            "theta_l_deg": round(math.degrees(self.theta_l), 12),
            "F_D_N": self.F_D,
            "mu_star": self.mu_star,
            "R_m": self.R_m,
            "beta": self.beta,
            "inertance_kg": self.inertance,
            "R_m_roller_mass_kg": self.R_m * self.m,
            "arc_radius_m": self.R,
            "arc_range_m": self.d,
            "arc_form": "one plate flat (eqs 12, 15, 22)" if self.one_plate_flat
            else "both plates sloped (eqs 11, 14, 21)",
            "constant_acceleration_g": self.constant_acceleration / G,
            "arc_period_s": self.arc_period,
            **(self.stop.describe() if self.stop is not None else {}),
            # the defaults (constant, no pre-slip) are left out: every document without them stays as it was
            **({"friction_model": self.friction_model} if self.friction_model != "constant" else {}),
            **({"friction_stiffness_N_per_m": self.friction_stiffness}
               if self.friction_stiffness is not None else {}),
        }


def continuous_arc_range(R: float, theta_u: float, theta_l: float) -> float:
    """Arc range ``d`` [m] making the SRB restoring force continuous at ``|x_u| = d``.

    One plate flat (eq 12 vs eq 10): ``g d /(4R) = g theta/2`` -> ``d = 2 R (theta_u + theta_l)``;
    both sloped (eq 11 vs eq 10): ``g d /(2R) = g (theta_u+theta_l)/2`` -> ``d = R (theta_u + theta_l)``.
    """
    if theta_u == 0.0 or theta_l == 0.0:
        return 2.0 * R * (theta_u + theta_l)
    return R * (theta_u + theta_l)


def meeting_arc_range(R: float, theta_u: float, theta_l: float, R_m: float = 0.0) -> float:
    """Arc range ``d`` [m] at which the arc-range and sloped-range restoring forces meet, ``k d = F_slope``.

    From the equations actually integrated (``R`` [m], slopes [rad], ``R_m`` [-]; beta does not enter):

    - both plates sloped, eqs (14)/(21) against eqs (13)/(20):
      ``(1 + R_m/2) m g d/(2R) = m g [(theta_u+theta_l)/2 + R_m theta_l/2]``
      -> ``d = R [theta_u + theta_l + R_m theta_l] / (1 + R_m/2)``;
    - one plate flat, eqs (15)/(22) against eqs (13)/(20):
      ``(1 + R_m) m g d/(4R) = m g [(theta_u+theta_l)/2 + R_m theta_l/2]``
      -> ``d = 2 R [theta_u + theta_l + R_m theta_l] / (1 + R_m)``.

    With ``R_m = 0`` this is :func:`continuous_arc_range` (eqs 10-12).
    """
    slope = theta_u + theta_l + R_m * theta_l
    if theta_u == 0.0 or theta_l == 0.0:
        return 2.0 * R * slope / (1.0 + R_m)
    return R * slope / (1.0 + 0.5 * R_m)


def restoring_force(bearing: Bearing, x: float) -> float:
    """Restoring force ``F_r(x_u)`` [N] of eqs (10)-(15), (20)-(22) at displacement ``x`` [m] (friction excluded).

    Arc range ``|x| <= d``: ``k x`` (eq 21 or 22, :attr:`Bearing.k_arc`); sloped range ``|x| > d``:
    ``F_slope sgn(x)`` (eq 20, :attr:`Bearing.F_slope`). Odd in ``x``; the integrator uses the same
    convention at ``|x| = d`` (arc range).
    """
    if abs(x) <= bearing.d:
        return bearing.k_arc * x
    return math.copysign(bearing.F_slope, x)


@dataclass(frozen=True)
class Friction:
    """The friction damping force in its three forms (SI), made by :func:`friction_forms`:
    ``total``, the F_D of eqs (10)-(22) [N], shared by the ``srbs`` friction bearings that carry
    the mass ``m`` [kg] together; :attr:`per_bearing` [N] (the design example of Section 4: 550 N
    for each of four SRBs) and :attr:`mu_star` [-] (Section 2.3.2). The form given is kept as
    given (``given``, ``value``); the others are derived when asked for."""

    m: float
    srbs: int
    total: float
    given: str = "total"
    value: float | None = None

    @property
    def per_bearing(self) -> float:
        """F_D of one friction bearing [N]: ``total / srbs``."""
        return cast(float, self.value) if self.given == "per_bearing" else self.total / self.srbs

    @property
    def mu_star(self) -> float:
        """``F_D / (m g)`` [-] (Section 2.3.2)."""
        return cast(float, self.value) if self.given == "mu_star" else self.total / (self.m * G)


def friction_forms(m: float, srbs: int = 1, *, per_bearing: float | None = None,
                   total: float | None = None, mu_star: float | None = None) -> Friction:
    """The one conversion between the friction forms, from exactly one of them (values as
    given, unchecked): ``total = per_bearing srbs`` (the F_D of eq 10 is the sum over the
    ``srbs`` bearings), ``total = mu* m g`` (Section 2.3.2); and back ``per_bearing = total /
    srbs``, ``mu* = total / (m g)``. ``m`` [kg] is the total mass carried."""
    given = {k: v for k, v in (("per_bearing", per_bearing), ("total", total), ("mu_star", mu_star))
             if v is not None}
    if len(given) != 1:
        raise ValueError("friction_forms takes exactly one of per_bearing, total and mu_star")
    if per_bearing is not None:  # eq (10): the F_D of the system, srbs bearings of per_bearing each
        return Friction(m, srbs, per_bearing * srbs, "per_bearing", per_bearing)
    if mu_star is not None:  # Section 2.3.2: mu* = F_D / (m g)
        return Friction(m, srbs, mu_star * m * G, "mu_star", mu_star)
    return Friction(m, srbs, cast(float, total))


def make_bearing(
    *,
    m: float,
    theta_u_deg: float = 0.0,
    theta_l_deg: float,
    F_D: float | None = None,
    mu_star: float | None = None,
    R: float | None = None,
    d: float | None = None,
    R_m: float = 0.0,
    beta: float = 0.0,
    stop: EndStop | None = None,
    friction_model: str = "constant",
    friction_stiffness: float | None = None,
) -> Bearing:
    """Validate edge-unit inputs and resolve a :class:`Bearing`.

    Parameters
    ----------
    m : mass [kg]; theta_u_deg, theta_l_deg : slopes [deg] in [0, 15], not both zero;
    F_D : friction force [N] or mu_star : ``F_D/(m g)`` [-] (exactly one; default mu_star 0);
    R : arc radius [m] and/or d : arc range [m]. Where one is given the other is derived so
        that the SRB restoring force is continuous at ``|x_u| = d`` (:func:`continuous_arc_range`);
        where both are given they are used, with a warning if the force jumps by more than 1 %.
    R_m : roller mass ratio [-]; beta : inertance ratio [-]; stop : end stops
    (:func:`srbdesign.core.stops.make_stop`) or None; friction_model : ``constant`` or
    ``normal`` (:data:`FRICTION_MODELS`; matters only under vertical ground motion);
    friction_stiffness : pre-slip friction ``k_0`` [N/m] (docs/model.md, "Pre-slip friction"),
    or None for ideal Coulomb friction.

    Raises
    ------
    ParameterError : a value outside its allowed range (the message names it).
    """
    m = _option("mass", "m (mass)", m)
    tu, tl = _slopes(theta_u_deg, theta_l_deg)
    F = _friction(m, F_D, mu_star)
    R_m = _option("roller_mass_ratio", "R_m (roller mass ratio)", R_m)
    beta = _option("beta", "beta (inertance ratio)", beta)
    R, d = _arc(R, d, tu, tl)
    bearing = Bearing(m, tu, tl, F, R, d, R_m, beta)
    k0 = None if friction_stiffness is None else check_option("friction_stiffness", friction_stiffness,
                                                              "friction_stiffness")
    return Bearing(m, tu, tl, F, R, d, R_m, beta, _force_jump_warnings(bearing), stop,
                   friction_model=friction_model, friction_stiffness=k0)


def _option(option: str, name: str, value: object) -> float:
    """``value`` checked by the ``option`` of :data:`srbdesign.options.OPTIONS` (None refused:
    a model parameter has no "not given"), the refusal naming the keyword ``name``."""
    if value is None:
        raise ParameterError(name, value, OPTIONS_EXPECTED[option])
    checked: float = check_option(option, value, name)  # OPTIONS: a float option's value
    return checked


def _slopes(theta_u_deg: float, theta_l_deg: float) -> tuple[float, float]:
    """The slopes [rad] from degrees, each in [0, 15] deg (the ``theta_u``/``theta_l`` options),
    not both zero."""
    angles = {}
    for name, val in (("theta_u", theta_u_deg), ("theta_l", theta_l_deg)):
        angles[name] = math.radians(_option(name, name, val))
    if angles["theta_u"] == 0.0 and angles["theta_l"] == 0.0:
        raise ParameterError("theta_u, theta_l", (theta_u_deg, theta_l_deg),
                             "at least one sloping angle above 0 deg (eq 10 needs a slope)")
    return angles["theta_u"], angles["theta_l"]


def _friction(m: float, F_D: float | None, mu_star: float | None) -> float:
    """The friction force [N] from ``F_D`` [N] or ``mu_star`` [-] (at most one; default 0)."""
    if F_D is not None and mu_star is not None:
        raise ParameterError("F_D / mu_star", (F_D, mu_star), "only one of friction [N] and friction ratio")
    if F_D is not None:
        return _option("friction", "F_D (friction)", F_D)
    if mu_star is not None:
        return friction_forms(m, mu_star=_option("friction_ratio", "mu_star (friction ratio)", mu_star)).total
    return 0.0


def _arc(R: float | None, d: float | None, tu: float, tl: float) -> tuple[float, float]:
    """The arc radius R [m] and arc range d [m]: the one not given derived for a continuous
    restoring force (:func:`continuous_arc_range`, slopes [rad]), both within their limits."""
    if R is None and d is None:
        raise ParameterError("R, d", None, "an arc radius R [m] or an arc range d [m] (or both)")
    if R is not None:
        R = _option("arc_radius", "R (arc radius)", R)
        if R < MIN_R:
            raise ParameterError("R (arc radius)", R, f"at least {MIN_R:g} m")
        if R > MAX_R:
            raise ParameterError("R (arc radius)", R, f"at most {MAX_R:g} m (a flat surface is the limit "
                                 "R -> infinity, reached to round-off well before)")
    if d is not None:
        d = _option("arc_range", "d (arc range)", d)
        if d < MIN_D:
            raise ParameterError("d (arc range)", d, f"at least {MIN_D:g} m")
    if R is None:
        R = cast(float, d) / continuous_arc_range(1.0, tu, tl)   # d is given when R is not (above)
    if d is None:
        d = continuous_arc_range(R, tu, tl)
    if R < MIN_R:
        raise ParameterError("R (arc radius)", R, f"at least {MIN_R:g} m")
    if d < MIN_D:
        raise ParameterError("d (arc range)", d, f"at least {MIN_D:g} m")
    return R, d


def _force_jump_warnings(bearing: Bearing) -> tuple[str, ...]:
    """A warning when the restoring force jumps by more than 1 % at ``|x_u| = d``."""
    if bearing.force_jump <= FORCE_JUMP_WARN:
        return ()
    R, d = bearing.R, bearing.d
    d_meet = meeting_arc_range(R, bearing.theta_u, bearing.theta_l, bearing.R_m)
    return (
        f"the restoring force jumps by {100 * bearing.force_jump:.1f} % at |x_u| = d "
        f"(k d = {bearing.k_arc * d:.4g} N against {bearing.F_slope:.4g} N in the sloped range); "
        f"d = {d_meet:.5g} m would make it continuous for R = {R:g} m "
        f"(or R = {R * d / d_meet:.5g} m for d = {d:.5g} m)",
    )


# --- property bounds (ASCE 7 section 17.2.8.4 style) -----------------------------------------

@dataclass(frozen=True)
class PropertyCase:
    """One property-bound case: factors on the friction ``F_D`` and on the inertance ``b``.

    Attributes
    ----------
    name : ``"nominal"`` or a corner such as ``"friction-hi/inertance-lo"``
    friction_factor : factor on F_D [-]; inertance_factor : factor on b = beta m [-]
    """

    name: str
    friction_factor: float = 1.0
    inertance_factor: float = 1.0

    def apply(self, bearing: Bearing) -> Bearing:
        """The bearing of this case: ``F_D`` times the friction factor, ``beta`` times the inertance factor."""
        return dataclasses.replace(bearing, F_D=bearing.F_D * self.friction_factor,
                                   beta=bearing.beta * self.inertance_factor)


NOMINAL = PropertyCase("nominal")


def _bounds(name: str, bounds: tuple[float, float]) -> tuple[float, float]:
    try:
        lo, hi = (float(v) for v in bounds)
    except (TypeError, ValueError):
        raise ParameterError(name, bounds, "two factors LO,HI") from None
    if not (math.isfinite(lo) and math.isfinite(hi) and 0.0 < lo <= 1.0 <= hi):
        raise ParameterError(name, bounds, "factors LO,HI with 0 < LO <= 1 <= HI")
    return lo, hi


def property_cases(friction_bounds: tuple[float, float] = (1.0, 1.0),
                   inertance_bounds: tuple[float, float] = (1.0, 1.0)) -> tuple[PropertyCase, ...]:
    """``nominal`` and every distinct corner of the bounds (factors [-], ``0 < LO <= 1 <= HI``).

    A property whose bounds are ``1,1`` does not enter the names; a corner equal to the nominal
    case (both factors 1) is not repeated. Factors ``1,1`` and ``1,1`` give only ``nominal``;
    friction ``0.85,1.2`` alone gives ``nominal, friction-lo, friction-hi``.
    Order: nominal, then friction LO before HI, inertance LO before HI.

    Raises
    ------
    ParameterError : a bound that is not two finite factors with ``0 < LO <= 1 <= HI``.
    """
    levels = []
    for label, bounds in (("friction", friction_bounds), ("inertance", inertance_bounds)):
        lo, hi = _bounds(f"{label}_bounds", bounds)
        levels.append([(None, 1.0)] if lo == hi else [(f"{label}-lo", lo), (f"{label}-hi", hi)])
    cases = [NOMINAL]
    for f_name, f in levels[0]:
        for i_name, i in levels[1]:
            if f == 1.0 and i == 1.0:
                continue
            cases.append(PropertyCase("/".join(n for n in (f_name, i_name) if n), f, i))
    return tuple(cases)
