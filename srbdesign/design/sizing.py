"""Section 4, steps 1-2 (and eq 19): ``size(...) -> Design``.

Inputs are in the edge units users type (g, deg, N, kg, m, s); keyword names are the CLI option
names with underscores. No printing, no files.
"""

from __future__ import annotations

import math
from dataclasses import asdict, dataclass, fields, replace
from typing import Any, Mapping

from srbdesign.budgets import check_harmonic, count_range
from srbdesign.core.beta_search import BetaInterval, find_beta_interval
from srbdesign.core.checks import restoring_force_check
from srbdesign.core.eq10 import DEFAULT_MU_STAR, Eq10Solution, fixed_eq10_excess, solve_eq10
from srbdesign.core.excitation import DEFAULT_SAMPLES_PER_CYCLE, Harmonic
from srbdesign.core.integrator import simulate
from srbdesign.core.models import Bearing, friction_forms, make_bearing
from srbdesign.design.analysis import harmonic_notes, stop_from_options
from srbdesign.design.check_table import (
    CaseResult,
    InerterForce,
    SizingChecks,
    cases_of,
    check_rows,
    governing,
    restoring_force_doc,
)
from srbdesign.design.design_keys import hardware_block
from srbdesign.design.results import (
    BearingSpec,
    BetaSearch,
    BetaTrial,
    Design,
    Eq10Result,
    HarmonicCheck,
    stop_fields,
)
from srbdesign.errors import DesignError, ParameterError
from srbdesign.options import OPTIONS, SIZE_DEFAULTS, STOP_OPTIONS, check_keywords, check_options
from srbdesign.units import G


@dataclass(frozen=True)
class SizeOptions:
    """Everything ``srbdesign size`` takes (edge units); None = default or solved."""

    pga: float                      # [g] PGA demand = A_g of the harmonic check
    target: float | None = None     # [g] acceleration target (default: the eq-10 constant when both slope and friction are fixed)
    mass: float | None = None       # [kg]
    srbs: int | None = None
    theta_u: float | None = None    # [deg]
    theta_l: float | None = None    # [deg]
    friction: float | None = None   # [N] per SRB
    friction_ratio: float | None = None  # mu*
    arc_radius: float | None = None  # [m]
    arc_range: float | None = None   # [m]
    roller_mass_ratio: float | None = None
    period: float | None = None     # [s]
    ramp_time: float | None = None  # [s]
    duration: float | None = None   # [s]
    slope_step: float | None = None  # [deg]
    beta_tol: float | None = None
    beta_max: float | None = None
    scan_step: float | None = None
    samples_per_cycle: int = DEFAULT_SAMPLES_PER_CYCLE
    gear_radii: tuple[float, float, float, float] | None = None  # r_gw, r_rp, r_fp, r_fw [m]
    flywheel_mass: float | None = None  # [kg]
    friction_bounds: tuple[float, float] | None = None   # factors LO, HI on F_D [-] (default 1, 1)
    inertance_bounds: tuple[float, float] | None = None  # factors LO, HI on b [-] (default 1, 1)
    capacity: float | None = None   # [m] displacement capacity: a lower limit on beta
    stop: float | None = None       # [m] end stops at |x_u| = D_s (docs/end-stops.md)
    stop_stiffness: float | None = None  # [N/m]
    stop_restitution: float | None = None  # [-]
    stop_damping: float | None = None  # [-]
    stop_rating: float | None = None  # [N]
    friction_model: str | None = None  # constant (default) or normal: F_D under vertical motion
    vertical_factor: float | None = None  # [-] f: also size with gravity g (1 + f) (docs/vertical.md)
    friction_stiffness: float | None = None  # [N/m] pre-slip friction k_0 (docs/model.md)

    @classmethod
    def from_options(cls, values: Mapping[str, Any], **more: Any) -> "SizeOptions":
        """The size options among ``values`` (a command's flags, a batch job's keys: each field
        that is an option of :data:`srbdesign.options.OPTIONS`, :data:`OPTION_FIELDS`; absent or
        None: not given; other keys are not size options and are left out), ``more`` the other
        fields (``samples_per_cycle``)."""
        given: dict[str, Any] = {name: values.get(name) for name in OPTION_FIELDS}
        return cls(**given, **more)

    def get(self, name: str) -> Any:
        value = getattr(self, name)
        if value is None:
            return OPTIONS[name].default if name in BOUNDS or name not in SIZE_DEFAULTS else SIZE_DEFAULTS[name]
        return value


#: The property-bound options (factors LO, HI [-]; default 1, 1).
BOUNDS = ("friction_bounds", "inertance_bounds")
#: The fields of SizeOptions that are options of :data:`srbdesign.options.OPTIONS` and that a size
#: command or job gives; samples_per_cycle, an option of analyze, is the sizing runs' history
#: density here (no size flag or key: passed by name)
OPTION_FIELDS = tuple(f.name for f in fields(SizeOptions) if f.name in OPTIONS and f.name != "samples_per_cycle")


def _bounds(opts: SizeOptions) -> dict[str, Any]:
    """The property bounds (checked by :func:`_checked`), the default 1, 1 where not given."""
    return {name: tuple(opts.get(name)) for name in BOUNDS}


def _checked(opts: SizeOptions) -> SizeOptions:
    """``opts`` with every option checked (and normalised) by its definition in
    :data:`srbdesign.options.OPTIONS`, as on every other road; a refusal names the keyword."""
    if opts.pga is None:
        raise ParameterError("pga", None, OPTIONS["pga"].check.expected, option="pga")
    opts = replace(opts, **check_options({name: getattr(opts, name) for name in OPTION_FIELDS}))
    if opts.friction is not None and opts.friction_ratio is not None:
        raise ParameterError("friction / friction_ratio", (opts.friction, opts.friction_ratio),
                             "only one of them")
    stop_from_options({k: getattr(opts, k) for k in STOP_OPTIONS})  # the end-stop options together
    return opts


def _target_g(opts: SizeOptions) -> float:
    """The acceleration target [g]: given, or the eq (10) constant of a fixed slope and friction."""
    target_g = opts.target
    if target_g is None:
        if opts.theta_l is None or (opts.friction is None and opts.friction_ratio is None):
            raise ParameterError("target", None, "an acceleration target [g] (it may be omitted "
                                 "only when both the slope and the friction are fixed)", option="target")
        theta_u = math.radians(opts.get("theta_u"))
        hi = opts.get("friction_bounds")[1]   # eq (10) at upper-bound friction (ASCE 7-16 17.2.8.4)
        target_g = 0.5 * (theta_u + math.radians(opts.theta_l)) + hi * (
            opts.friction_ratio if opts.friction_ratio is not None
            else friction_forms(opts.get("mass"), opts.get("srbs"), per_bearing=opts.friction).mu_star)
    if target_g >= opts.pga:
        raise ParameterError("target", target_g, f"a target below the PGA demand {opts.pga:g} g "
                             "(otherwise there is nothing to isolate)", option="target")
    return target_g


def _solve_eq10(opts: SizeOptions, target_g: float) -> Eq10Solution:
    """Step 1, eq (10): the slope or the friction that gives the target."""
    return solve_eq10(
        target=target_g * G, m=opts.get("mass"), n_srbs=opts.get("srbs"),
        theta_u=math.radians(opts.get("theta_u")),
        theta_l=None if opts.theta_l is None else math.radians(opts.theta_l),
        F_D_per_bearing=opts.friction, mu_star=opts.friction_ratio,
        slope_step=math.radians(opts.get("slope_step")),
        friction_factor=opts.get("friction_bounds")[1],
    )


def _harmonic(opts: SizeOptions) -> Harmonic:
    """Step 2's excitation: eq (16) with A_g = the PGA demand."""
    exc = Harmonic(opts.pga * G, opts.get("period"), opts.ramp_time, opts.duration,
                   opts.samples_per_cycle)
    if exc.duration < exc.ramp_time + 3 * exc.T_g:
        raise ParameterError("duration", exc.duration,
                             f"at least the ramp time T_0 = {exc.ramp_time:g} s plus 3 periods, so that "
                             "the harmonic check reaches its full amplitude A_g (eq 16)", option="duration")
    # every run of the beta search counts as duration / T_g cycles of samples_per_cycle steps (the
    # sampled path's work; the exact one takes ~10 sub-steps a cycle, ~5x less time: conservative);
    # at most (beta_max / scan_step + 1) scan runs and ~log2(scan_step / beta_tol) bisections a case
    scan = count_range(0.0, opts.get("beta_max"), opts.get("scan_step"))
    bisect = max(0.0, math.log2(max(opts.get("scan_step") / opts.get("beta_tol"), 1.0))) + 1
    runs = (scan + 2 * bisect) * len(cases_of(opts.get("friction_bounds"), opts.get("inertance_bounds")))
    check_harmonic(exc.duration, exc.T_g, exc.samples_per_cycle, runs=runs,
                   why=f"the harmonic check and its beta search, scan_step {opts.get('scan_step'):g} up "
                       f"to beta_max {opts.get('beta_max'):g},")
    return exc


def _search_beta(opts: SizeOptions, bearing: Bearing, exc: Harmonic, target_g: float) -> BetaInterval:
    """Step 2: the largest beta whose harmonic peak meets the target in every property case
    (and, with a capacity, the smallest whose peak displacement stays within it)."""
    search = find_beta_interval(bearing, exc, target_g * G, cases_of(opts.get("friction_bounds"), opts.get("inertance_bounds")),
                                capacity=opts.capacity, beta_tol=opts.get("beta_tol"),
                                scan_step=opts.get("scan_step"), beta_max=opts.get("beta_max"))
    if search.capped:
        raise DesignError(
            f"the peak acceleration stays at or below the target up to beta_max = {opts.get('beta_max'):g}: "
            "the harmonic check does not bound beta (is the target close to the PGA demand, or the "
            "period so short that the roller stays in the arc range?); raise --beta-max, or revise "
            "the target or --period"
        )
    return search


def _warnings(bearing: Bearing, design: Bearing, search: BetaInterval, sol: Eq10Solution,
              exc: Harmonic) -> tuple[str, ...]:
    warnings = [w for w in (*bearing.warnings, _fixed_eq10_warning(sol, search.target), *search.warnings) if w]
    best = search.at_design[0]
    if not best.left_arc_range:
        warnings.append(
            f"the roller stayed in the arc range in the sizing run (peak x_u = {best.peak_displacement:.4g} m "
            f"<= d = {design.d:.4g} m): the period T_g = {exc.T_g:g} s is too short for the procedure "
            f"(Section 4); try --period {2 * exc.T_g:g} or longer"
        )
    warnings += harmonic_notes(exc.T_g, best.peak_displacement)
    if not sol.recentres:
        warnings.append(
            f"the slope alone does not recentre the bearing (g(theta_u+theta_l)/2 = "
            f"{sol.slope_share / G:.4f} g <= F_D/m = {sol.friction_share / G:.4f} g): a residual "
            "offset can remain after shaking"
        )
    return tuple(warnings)


def _fixed_eq10_warning(sol: Eq10Solution, target: float) -> str | None:
    """Slope and friction both fixed with eq (10) above the target [m/s^2]: say by how much, and
    that the beta search decided (None otherwise)."""
    excess = fixed_eq10_excess(sol, target)
    if sol.solved != "none" or excess == 0.0:
        return None
    hi = sol.friction_factor
    where = "eq (10)" if hi == 1.0 else f"eq (10) at upper-bound friction ({hi:g} x F_D)"
    return (f"{where}: g(theta_u+theta_l)/2 + {'' if hi == 1.0 else f'{hi:g} '}F_D/m = "
            f"{sol.slope_share / G:.4g} g + {hi * sol.friction_share / G:.4g} g = "
            f"{sol.upper_bound_acceleration / G:.5g} g exceeds the target {target / G:.5g} g by "
            f"{excess / G:.2g} g ({100 * excess / target:.2g} %); slope and friction are both fixed, so "
            "nothing is solved and the beta search decides: the inerter lowers the sloped-range term "
            "(F_D + F_r)/M, M = (1 + 3 R_m/8 + beta) m (eqs 20-22), below that constant")


def _hardware(opts: SizeOptions, inertance: float) -> dict:
    """Eq (19): b = beta m = (1/2) m_I gamma_m^2, for given gears or a given flywheel."""
    return hardware_block(inertance, opts.gear_radii, opts.flywheel_mass)


def _inputs(opts: SizeOptions, sol: Eq10Solution) -> dict:
    fixed_friction = opts.friction is not None or opts.friction_ratio is not None
    return {
        "given": {k: (list(v) if isinstance(v, tuple) else v)
                  for k, v in asdict(opts).items() if v is not None and k != "samples_per_cycle"},
        "defaults_used": {
            **{k: v for k, v in SIZE_DEFAULTS.items() if getattr(opts, k) is None},
            **({"friction_ratio": DEFAULT_MU_STAR} if sol.solved == "slope" and not fixed_friction else {}),
        },
    }


def _sizing_checks(opts: SizeOptions, design: Bearing, exc: Harmonic, search: BetaInterval) -> SizingChecks:
    """The design checks at the design beta: every case's peaks and inerter force (eq 19), the governing
    cases, the required capacity, the restoring force at D = the governing peak displacement."""
    cases, forces = [], []
    for case, run in zip(search.cases, search.at_design):
        # one more run per case for the inerter demand (the search keeps peaks, not responses)
        force = InerterForce.of(simulate(case.apply(design), exc, store_history=False), exc,
                                opts.gear_radii)
        forces.append(force)
        cases.append(CaseResult(case.name, case.friction_factor, case.inertance_factor,
                                run.peak_acceleration / G, run.peak_displacement,
                                force.peak_inerter_force_N))
    gov = governing(cases)
    D = search.required_capacity
    rf = restoring_force_doc(restoring_force_check(design, D))
    worst = InerterForce.worst(forces)
    rows = check_rows(accelerations=[(c.name, c.peak_acceleration_g) for c in cases],
                      limit_g=search.target / G, displacement_m=D, capacity_m=opts.capacity,
                      restoring_force=rf, inerter_force_N=worst.peak_inerter_force_N,
                      arc_range_m=design.d)
    return SizingChecks((search.beta_min, search.beta_max), tuple(cases), gov, D, rf, worst, tuple(rows))


def size_design(opts: SizeOptions) -> Design:
    """Run steps 1-2 (and eq 19) of Section 4 on ``opts``; see :func:`size`."""
    opts = _checked(opts)
    opts = replace(opts, **_bounds(opts))
    target_g = _target_g(opts)
    sol = _solve_eq10(opts, target_g)
    bearing = make_bearing(
        m=opts.get("mass"), theta_u_deg=math.degrees(sol.theta_u), theta_l_deg=math.degrees(sol.theta_l),
        F_D=sol.F_D_total, R=opts.arc_radius if (opts.arc_radius is not None or opts.arc_range is not None)
        else SIZE_DEFAULTS["arc_radius"], d=opts.arc_range, R_m=opts.get("roller_mass_ratio"), beta=0.0,
        friction_model=opts.get("friction_model"),
        friction_stiffness=opts.friction_stiffness,
    )
    stop = stop_from_options({k: getattr(opts, k) for k in STOP_OPTIONS})
    exc = _harmonic(opts)
    search = _search_beta(opts, bearing, exc, target_g)
    design = bearing.with_beta(search.beta)
    best = search.at_design[0]
    spec = BearingSpec(
        mass_kg=opts.get("mass"), srbs=opts.get("srbs"), theta_u_deg=math.degrees(design.theta_u),
        theta_l_deg=math.degrees(design.theta_l), F_D_N=sol.F_D_per_bearing, F_D_total_N=sol.F_D_total,
        mu_star=sol.mu_star, arc_radius_m=design.R, arc_range_m=design.d,
        roller_mass_ratio=design.R_m, beta=design.beta, **stop_fields(stop),
        friction_model=design.friction_model,
        friction_stiffness_N_per_m=opts.friction_stiffness,
    )
    vertical = {} if opts.vertical_factor is None else {
        "vertical_factor": vertical_sizing(opts, sol, bearing, design, exc, target_g).to_dict()}
    return Design(
        bearing=spec, pga_g=opts.pga, target_g=target_g,
        theta_u_deg=math.degrees(sol.theta_u), theta_l_deg=math.degrees(sol.theta_l),
        mu_star=sol.mu_star, F_D_N=sol.F_D_per_bearing, F_D_total_N=sol.F_D_total,
        constant_acceleration_g=sol.constant_acceleration / G, beta=search.beta,
        inertance_kg=design.inertance,
        eq10=Eq10Result(
            solved=sol.solved,
            theta_l_exact_deg=None if sol.theta_exact is None else math.degrees(sol.theta_exact),
            slope_step_deg=opts.get("slope_step"), slope_share_g=sol.slope_share / G,
            friction_share_g=sol.friction_share / G,
            constant_acceleration_g=sol.constant_acceleration / G, recentres=sol.recentres),
        harmonic_check=HarmonicCheck(
            A_g_g=opts.pga, T_g_s=exc.T_g, T_0_s=exc.ramp_time, T_s=exc.duration,
            samples_per_cycle=exc.samples_per_cycle, exact=exc.exact,
            peak_acceleration_g=best.peak_acceleration / G,
            peak_displacement_m=best.peak_displacement, left_arc_range=best.left_arc_range),
        beta_search=BetaSearch(
            beta_tol=opts.get("beta_tol"), scan_step=opts.get("scan_step"),
            beta_max=opts.get("beta_max"), capped_at_beta_max=search.capped,
            trace=tuple(BetaTrial(beta=p.beta, peak_acceleration_g=p.peak_acceleration / G,
                                  peak_displacement_m=p.peak_displacement,
                                  feasible=p.peak_acceleration <= search.target, case=p.case)
                        for p in search.trace)),
        checks=_sizing_checks(opts, design, exc, search),
        **_bounds(opts), capacity_m=opts.capacity,
        inputs=_inputs(opts, sol), hardware=_hardware(opts, design.inertance),
        warnings=_warnings(bearing, design, search, sol, exc) + _stop_warnings(stop, search, design, exc)
        + tuple(vertical["vertical_factor"]["warnings"] if vertical else ()),
        extra=vertical,
    )


@dataclass(frozen=True)
class VerticalSizing:
    """The design under gravity ``g (1 + f)`` (a vertical acceleration ``f g`` held constant, e.g.
    ``f = 0.2 S_DS`` after ASCE 7-16 12.4.2.2), beside the nominal one.

    By the exact identity of the model (eqs 10-15, 20-22, every gravity term ``m g``): gravity
    ``g (1 + f)`` is the nominal gravity with ``theta_u, theta_l`` times ``1 + f``, ``R`` divided
    by it, ``d`` as given and, with ``friction_model: normal``, ``F_D`` times it. ``bearing``: that
    equivalent bearing (edge units); ``constant_acceleration_g`` eq (10) under ``g (1 + f)`` [g];
    ``harmonic_*`` the eq (16) check at the nominal design beta; ``beta_max`` [-] the largest beta
    meeting the target under ``g (1 + f)`` (None: none does, ``reason``); ``beta_min`` [-] the
    smallest within the capacity (None without one)."""

    factor: float
    friction_model: str
    bearing: Mapping[str, Any]
    constant_acceleration_g: float
    nominal_constant_acceleration_g: float
    design_beta: float
    harmonic_peak_acceleration_g: float
    harmonic_peak_displacement_m: float
    meets_target_at_design_beta: bool
    beta_max: float | None
    beta_min: float | None
    reason: str | None
    warnings: tuple[str, ...] = ()

    def to_dict(self) -> dict:
        return {"factor": self.factor, "gravity_factor": 1.0 + self.factor,
                "basis": "gravity g (1 + f) in eq (10) and the eq (16) check; f = 0.2 S_DS after "
                         "ASCE 7-16 12.4.2.2 (vertical seismic load effect E_v = 0.2 S_DS D)",
                "friction_model": self.friction_model, "bearing": dict(self.bearing),
                "constant_acceleration_g": self.constant_acceleration_g,
                "nominal_constant_acceleration_g": self.nominal_constant_acceleration_g,
                "design_beta": self.design_beta,
                "harmonic_peak_acceleration_g": self.harmonic_peak_acceleration_g,
                "harmonic_peak_displacement_m": self.harmonic_peak_displacement_m,
                "meets_target_at_design_beta": self.meets_target_at_design_beta,
                "beta_max": self.beta_max, "beta_min": self.beta_min, "reason": self.reason,
                "warnings": list(self.warnings)}


def gravity_scaled(bearing: Bearing, factor: float) -> Bearing:
    """``bearing`` under gravity ``g (1 + factor)`` as a bearing under ``g`` (the exact identity of
    eqs 10-15 and 20-22: every restoring term is ``m g theta`` or ``m g x / R``): ``theta_u,
    theta_l`` [deg] times ``1 + factor``, ``R`` [m] divided by it, ``d`` [m] as given, ``F_D`` [N]
    times it with ``friction_model: normal`` (F_D = mu* m g_eff). Built as ``size`` builds a
    bearing (degrees in), so that a ``size`` run given these values is the same run."""
    k = 1.0 + factor
    return make_bearing(
        m=bearing.m, theta_u_deg=math.degrees(bearing.theta_u) * k,
        theta_l_deg=math.degrees(bearing.theta_l) * k,
        F_D=bearing.F_D * k if bearing.friction_model == "normal" else bearing.F_D,
        R=bearing.R / k, d=bearing.d, R_m=bearing.R_m, beta=bearing.beta, stop=bearing.stop,
        friction_model=bearing.friction_model)


def vertical_sizing(opts: SizeOptions, sol: Eq10Solution, bearing: Bearing, design: Bearing, exc: Harmonic,
                    target_g: float) -> VerticalSizing:
    """Eq (10) and the harmonic beta search of ``bearing`` (beta = 0, the nominal sizing's) under
    gravity ``g (1 + opts.vertical_factor)``; ``design``: the nominal design (its beta)."""
    f = float(opts.vertical_factor or 0.0)
    try:
        scaled = gravity_scaled(bearing, f)
    except ParameterError as err:
        raise ParameterError("vertical_factor", f, f"a factor whose equivalent bearing holds ({err.name} = "
                             f"{err.value!r}: expected {err.expected})", option="vertical_factor") from None
    at_design = simulate(scaled.with_beta(design.beta), exc, store_history=False)
    beta_max = beta_min = reason = None
    warnings = []
    try:
        search = _search_beta(opts, scaled, exc, target_g)
    except DesignError as err:
        reason = str(err)
    else:
        beta_max, beta_min = search.beta_max, search.beta_min
    meets = at_design.peak_acceleration <= target_g * G
    if not meets:
        warnings.append(
            f"under gravity g (1 + {f:g}) (vertical factor, ASCE 7-16 12.4.2.2) the design beta "
            f"{design.beta:.4g} gives {at_design.peak_acceleration_g:.4g} g in the harmonic check, above the "
            f"target {target_g:.4g} g (eq 10 rises from {sol.constant_acceleration / G:.4g} g to "
            f"{scaled.constant_acceleration / G:.4g} g); "
            + (f"beta up to {beta_max:.4g} meets it" if beta_max is not None else "no beta meets it"))
    return VerticalSizing(
        factor=f, friction_model=bearing.friction_model,
        bearing={k: v for k, v in scaled.describe().items() if k in (
            "theta_u_deg", "theta_l_deg", "F_D_N", "mu_star", "arc_radius_m", "arc_range_m")},
        constant_acceleration_g=scaled.constant_acceleration / G,
        nominal_constant_acceleration_g=bearing.constant_acceleration / G, design_beta=design.beta,
        harmonic_peak_acceleration_g=at_design.peak_acceleration_g,
        harmonic_peak_displacement_m=at_design.peak_displacement, meets_target_at_design_beta=meets,
        beta_max=beta_max, beta_min=beta_min, reason=reason, warnings=tuple(warnings))


def _stop_warnings(stop, search: BetaInterval, design: Bearing, exc: Harmonic) -> tuple[str, ...]:
    """With end stops: the design beta (the largest meeting the target) gives the smallest peak
    displacement (Section 3.2.1), so the sizing run stays off the stops if any feasible beta
    does (and is then the same with and without them); where it does not, say so, with the
    nominal run on the stops."""
    if stop is None or search.required_capacity <= stop.D_s:
        return ()
    hit = simulate(design.with_stop(stop), exc, store_history=False)
    return (f"the sizing run reaches the end stops: its peak |x_u| = {search.required_capacity:.4g} m > "
            f"D_s = {stop.D_s:.4g} m at the largest beta meeting the target ({search.beta:.4g}; a smaller beta "
            "moves more), so no beta keeps the harmonic check off them. The harmonic check above is the "
            f"bearing without stops; on them it gives {hit.peak_acceleration_g:.4g} g with {hit.impacts} "
            f"impact(s), a peak stop force of {hit.peak_stop_force:.4g} N: lengthen the stroke, raise the "
            "target, or verify the impacts on records",)


def size(pga: float, target: float | None = None, **options: Any) -> Design:
    """Size an ARI-SRB by Section 4: eq (10) slope and friction, then the largest beta meeting
    the target under eq (16) harmonic excitation with amplitude A_g = the PGA demand.

    Parameters (edge units; the ``srbdesign size`` options with underscores)
    ----------
    pga : PGA demand [g]; target : acceleration target [g]
    mass [kg], srbs, theta_u, theta_l [deg], friction [N per bearing] or friction_ratio [-],
    arc_radius, arc_range [m], roller_mass_ratio [-], period, ramp_time, duration [s],
    slope_step [deg], beta_tol, beta_max, scan_step [-], gear_radii (4 radii [m]),
    flywheel_mass [kg] (eq 19); friction_bounds, inertance_bounds (factors LO, HI [-]: eq 10 at
    HI friction, beta over every property case), capacity [m] (a lower limit on beta).

    Returns a frozen :class:`~srbdesign.design.results.Design`; raises ParameterError or
    DesignError with a message a user can act on.
    """
    check_keywords(options, [f.name for f in fields(SizeOptions)], "an option of size")
    return size_design(SizeOptions(pga=pga, target=target, **options))
