"""The Section 4 procedure as one call per step, shared by the CLI and batch configs.

Inputs here are in the edge units users type (g, deg, N, kg, m, s); results are plain
dictionaries in those units, ready for JSON, YAML, tables and reports. No printing, no files.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import Any

from srbdesign.core.excitation import DEFAULT_SAMPLES_PER_CYCLE, Harmonic
from srbdesign.core.models import make_bearing
from srbdesign.core.sizing import (
    DEFAULT_MU_STAR, find_max_beta, flywheel_mass, gear_ratio, gear_ratio_of, solve_eq10,
)
from srbdesign.errors import ParameterError
from srbdesign.units import G

#: Defaults of ``srbdesign size`` (Section 4 and the paper's design example).
SIZE_DEFAULTS: dict[str, Any] = {
    "mass": 1000.0,          # [kg] total mass carried
    "srbs": 1,               # friction bearings sharing F_D
    "theta_u": 0.0,          # [deg] flat upper plate, as in the design example
    "arc_radius": 0.1,       # [m] Table 1
    "roller_mass_ratio": 0.005,  # Sections 3 and 4
    "period": 0.5,           # [s] "a sufficiently larger period (e.g., 0.5 s)"
    "slope_step": 0.5,       # [deg]
    "beta_tol": 1e-3,
    "beta_max": 2.0,
    "scan_step": 0.05,
}


@dataclass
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
    extra: dict = field(default_factory=dict)

    def get(self, name: str) -> Any:
        value = getattr(self, name)
        return SIZE_DEFAULTS[name] if value is None else value


def _positive(option: str, value: float | None, unit: str, allow_zero: bool = False) -> None:
    if value is None:
        return
    ok = math.isfinite(value) and (value >= 0 if allow_zero else value > 0)
    if not ok:
        raise ParameterError(option, value, ("zero or a positive" if allow_zero else "a positive")
                             + f" value [{unit}]")


def size(opts: SizeOptions) -> dict:
    """Run steps 1-2 (and eq 19) of Section 4; return the design document (edge units).

    Raises ParameterError / DesignError with a message a user can act on.
    """
    _positive("--pga", opts.pga, "g")
    _positive("--target", opts.target, "g")
    _positive("--mass", opts.mass, "kg")
    _positive("--period", opts.period, "s")
    _positive("--friction", opts.friction, "N", allow_zero=True)
    _positive("--friction-ratio", opts.friction_ratio, "-", allow_zero=True)
    _positive("--slope-step", opts.slope_step, "deg", allow_zero=True)
    _positive("--beta-tol", opts.beta_tol, "-")
    _positive("--beta-max", opts.beta_max, "-")
    _positive("--roller-mass-ratio", opts.roller_mass_ratio, "-", allow_zero=True)
    srbs = opts.get("srbs")
    if not (isinstance(srbs, int) and srbs >= 1):
        raise ParameterError("--srbs", srbs, "a whole number of bearings, at least 1")
    for name, val in (("--theta-u", opts.theta_u), ("--theta-l", opts.theta_l)):
        if val is not None and not (math.isfinite(val) and 0 <= val <= 15):
            raise ParameterError(name, val, "an angle between 0 and 15 deg")
    if opts.friction is not None and opts.friction_ratio is not None:
        raise ParameterError("--friction / --friction-ratio", (opts.friction, opts.friction_ratio),
                             "only one of them")

    m = opts.get("mass")
    theta_u = math.radians(opts.get("theta_u"))
    fixed_slope = opts.theta_l is not None
    fixed_friction = opts.friction is not None or opts.friction_ratio is not None
    target_g = opts.target
    if target_g is None:
        if not (fixed_slope and fixed_friction):
            raise ParameterError("--target", None, "an acceleration target [g] (it may be omitted "
                                 "only when both the slope and the friction are fixed)")
        target_g = 0.5 * (theta_u + math.radians(opts.theta_l)) + (
            opts.friction_ratio if opts.friction_ratio is not None else opts.friction * srbs / (m * G))
    if target_g >= opts.pga:
        raise ParameterError("--target", target_g, f"a target below the PGA demand {opts.pga:g} g "
                             "(otherwise there is nothing to isolate)")
    sol = solve_eq10(
        target=target_g * G, m=m, n_srbs=srbs, theta_u=theta_u,
        theta_l=None if opts.theta_l is None else math.radians(opts.theta_l),
        F_D_per_bearing=opts.friction, mu_star=opts.friction_ratio,
        slope_step=math.radians(opts.get("slope_step")),
    )
    bearing = make_bearing(
        m=m, theta_u_deg=math.degrees(sol.theta_u), theta_l_deg=math.degrees(sol.theta_l),
        F_D=sol.F_D_total, R=opts.arc_radius if (opts.arc_radius is not None or opts.arc_range is not None)
        else SIZE_DEFAULTS["arc_radius"], d=opts.arc_range, R_m=opts.get("roller_mass_ratio"), beta=0.0,
    )
    exc = Harmonic(opts.pga * G, opts.get("period"), opts.ramp_time, opts.duration,
                   opts.samples_per_cycle)
    search = find_max_beta(bearing, exc, target_g * G, beta_tol=opts.get("beta_tol"),
                           scan_step=opts.get("scan_step"), beta_max=opts.get("beta_max"))
    design = bearing.with_beta(search.beta)
    best = search.best
    warnings = list(bearing.warnings) + list(search.warnings)
    if not best.left_arc_range:
        warnings.append(
            f"the roller stayed in the arc range in the sizing run (peak x_u = {best.peak_displacement:.4g} m "
            f"<= d = {design.d:.4g} m): the period T_g = {exc.T_g:g} s is too short for the procedure "
            f"(Section 4); try --period {2 * exc.T_g:g} or longer"
        )
    if not sol.recentres:
        warnings.append(
            f"the slope alone does not recentre the bearing (g(theta_u+theta_l)/2 = "
            f"{sol.slope_share / G:.4f} g <= F_D/m = {sol.friction_share / G:.4f} g): a residual "
            "offset can remain after shaking"
        )
    inertance = design.inertance
    hardware: dict[str, Any] = {"inertance_kg": inertance, "equation": "b = beta m = (1/2) m_I gamma_m^2 (eq 19)"}
    if opts.gear_radii is not None:
        r_gw, r_rp, r_fp, r_fw = opts.gear_radii
        gamma = gear_ratio_of(r_gw, r_rp, r_fp, r_fw)
        hardware.update({"gear_radii_m": {"r_gw": r_gw, "r_rp": r_rp, "r_fp": r_fp, "r_fw": r_fw},
                         "gamma_m": gamma, "flywheel_mass_kg": flywheel_mass(inertance, gamma)})
    if opts.flywheel_mass is not None:
        hardware.update({"flywheel_mass_given_kg": opts.flywheel_mass,
                         "gamma_m_needed": gear_ratio(inertance, opts.flywheel_mass)})
    trace = [{"beta": p.beta, "peak_acceleration_g": p.peak_acceleration / G,
              "peak_displacement_m": p.peak_displacement, "feasible": p.feasible(search.target)}
             for p in search.trace]
    return {
        # the public keys (issue: size --json)
        "theta_u_deg": math.degrees(sol.theta_u),
        "theta_l_deg": math.degrees(sol.theta_l),
        "mu_star": sol.mu_star,
        "F_D_N": sol.F_D_per_bearing,
        "F_D_total_N": sol.F_D_total,
        "constant_acceleration_g": sol.constant_acceleration / G,
        "beta": search.beta,
        "inertance_kg": inertance,
        "peak_acceleration_g": best.peak_acceleration / G,
        "peak_displacement_m": best.peak_displacement,
        "target_g": target_g,
        "pga_g": opts.pga,
        "bearing": {
            "mass_kg": m,
            "srbs": srbs,
            "theta_u_deg": math.degrees(design.theta_u),
            "theta_l_deg": math.degrees(design.theta_l),
            "F_D_N": sol.F_D_per_bearing,
            "F_D_total_N": sol.F_D_total,
            "mu_star": sol.mu_star,
            "arc_radius_m": design.R,
            "arc_range_m": design.d,
            "roller_mass_ratio": design.R_m,
            "beta": design.beta,
        },
        "eq10": {
            "solved": sol.solved,
            "theta_l_exact_deg": None if sol.theta_exact is None else math.degrees(sol.theta_exact),
            "slope_step_deg": opts.get("slope_step"),
            "slope_share_g": sol.slope_share / G,
            "friction_share_g": sol.friction_share / G,
            "constant_acceleration_g": sol.constant_acceleration / G,
            "recentres": sol.recentres,
        },
        "harmonic_check": {
            "A_g_g": opts.pga,
            "T_g_s": exc.T_g,
            "T_0_s": exc.ramp_time,
            "T_s": exc.duration,
            "samples_per_cycle": exc.samples_per_cycle,
            "peak_acceleration_g": best.peak_acceleration / G,
            "peak_displacement_m": best.peak_displacement,
            "left_arc_range": best.left_arc_range,
        },
        "beta_search": {
            "beta_tol": opts.get("beta_tol"),
            "scan_step": opts.get("scan_step"),
            "beta_max": opts.get("beta_max"),
            "capped_at_beta_max": search.capped,
            "runs": len(trace),
            "trace": trace,
        },
        "hardware": hardware,
        "warnings": warnings,
    }


def bearing_from_design(doc: dict, beta: float | None = None):
    """The ARI-SRB (Bearing, SI) described by a design document's ``bearing`` block."""
    b = doc["bearing"]
    return make_bearing(
        m=b["mass_kg"], theta_u_deg=b["theta_u_deg"], theta_l_deg=b["theta_l_deg"],
        F_D=b["F_D_total_N"], R=b["arc_radius_m"], d=b["arc_range_m"],
        R_m=b["roller_mass_ratio"], beta=b["beta"] if beta is None else beta,
    )


__all__ = ["SizeOptions", "SIZE_DEFAULTS", "size", "bearing_from_design", "DEFAULT_MU_STAR"]
