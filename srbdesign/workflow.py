"""The Section 4 procedure as one call per step, shared by the CLI and batch configs.

Inputs here are in the edge units users type (g, deg, N, kg, m, s); results are plain
dictionaries in those units, ready for JSON, YAML, tables and reports. No printing, no files.
"""

from __future__ import annotations

import math
from dataclasses import asdict, dataclass
from typing import Any

from srbdesign.core.excitation import DEFAULT_SAMPLES_PER_CYCLE, Harmonic
from srbdesign.core.models import make_bearing
from srbdesign.core.sizing import (
    DEFAULT_MU_STAR, find_max_beta, flywheel_mass, gear_ratio, gear_ratio_of, solve_eq10,
)
from srbdesign.errors import DesignError, InputError, ParameterError, require_number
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

    def get(self, name: str) -> Any:
        value = getattr(self, name)
        return SIZE_DEFAULTS[name] if value is None else value


def _positive(option: str, value: float | None, unit: str, allow_zero: bool = False) -> None:
    if value is not None:
        require_number(option, value, unit, allow_zero=allow_zero)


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
    if exc.duration < exc.ramp_time + 3 * exc.T_g:
        raise ParameterError("--duration", exc.duration,
                             f"at least the ramp time T_0 = {exc.ramp_time:g} s plus 3 periods, so that "
                             "the harmonic check reaches its full amplitude A_g (eq 16)")
    search = find_max_beta(bearing, exc, target_g * G, beta_tol=opts.get("beta_tol"),
                           scan_step=opts.get("scan_step"), beta_max=opts.get("beta_max"))
    if search.capped:
        raise DesignError(
            f"the peak acceleration stays at or below the target up to beta_max = {opts.get('beta_max'):g}: "
            "the harmonic check does not bound beta (is the target close to the PGA demand, or the "
            "period so short that the roller stays in the arc range?); raise --beta-max, or revise "
            "the target or --period"
        )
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
        "inputs": {
            "given": {k: (list(v) if isinstance(v, tuple) else v)
                      for k, v in asdict(opts).items() if v is not None and k != "samples_per_cycle"},
            "defaults_used": {
                **{k: v for k, v in SIZE_DEFAULTS.items() if getattr(opts, k) is None},
                **({"friction_ratio": DEFAULT_MU_STAR} if sol.solved == "slope" and not fixed_friction else {}),
            },
        },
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
            "exact": exc.exact,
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


# --- verification on records (Section 3.3, last box of Figure 24) ------------------------------

#: Default pass tolerance: the paper calls 0.12 g against a 0.1 g target "almost comparable".
DEFAULT_TOLERANCE = 0.2
CRITERIA = ("auto", "max", "mean")
#: ``auto`` uses the suite mean from this many records on (ASCE 7 Ch. 17, EN 1998: 7 records).
MEAN_FROM_RECORDS = 7


def R_a(A_ari: float, A_irm: float) -> float | None:
    """Eq (23): ``R_a = (A_ARI / A_IRM - 1) x 100 %`` (None when the IRM peak is zero)."""
    return (A_ari / A_irm - 1.0) * 100.0 if A_irm > 0 else None


def R_d(D_ari: float, D_irm: float) -> float | None:
    """Eq (24): ``R_d = (1 - D_ARI / D_IRM) x 100 %`` (None when the IRM bearing never moved)."""
    return (1.0 - D_ari / D_irm) * 100.0 if D_irm > 0 else None


def Err_a(A_irm: float, A_srb: float) -> float | None:
    """Eq (17): ``Err_a = (A_IRM-SRB / A_SRB - 1) x 100 %`` (None when the SRB peak is zero)."""
    return (A_irm / A_srb - 1.0) * 100.0 if A_srb > 0 else None


def Err_d(D_irm: float, D_srb: float) -> float | None:
    """Eq (18): ``Err_d = (D_IRM-SRB / D_SRB - 1) x 100 %`` (None when the SRB never moved)."""
    return (D_irm / D_srb - 1.0) * 100.0 if D_srb > 0 else None


def record_set(record) -> str:
    s = record.metadata.get("set")
    return s if s in ("far-field", "near-fault") else "other"


def run_record_pair(bearing, record, keep_histories: bool = False):
    """ARI-SRB (the bearing's beta) and IRM-SRB (beta = 0) on one record: (row, ari, irm)."""
    from srbdesign.core.excitation import SampledExcitation
    from srbdesign.core.integrator import simulate

    exc = SampledExcitation(record.dt_s, record.acceleration_mps2, record.name)
    ari = simulate(bearing, exc, store_history=keep_histories)
    irm = simulate(bearing.with_beta(0.0), exc, store_history=keep_histories)
    row = {
        "id": record.name,
        "set": record_set(record),
        "pga_g": record.pga_g,
        "pgv_mps": record.pgv_mps,
        "peak_acceleration_g": ari.peak_acceleration_g,
        "peak_displacement_m": ari.peak_displacement,
        "irm_peak_acceleration_g": irm.peak_acceleration_g,
        "irm_peak_displacement_m": irm.peak_displacement,
        "R_a_pct": R_a(ari.peak_acceleration, irm.peak_acceleration),
        "R_d_pct": R_d(ari.peak_displacement, irm.peak_displacement),
        "left_arc_range": ari.left_arc_range,
        "irm_left_arc_range": irm.left_arc_range,
        "residual_displacement_m": ari.x_end,
        "path": record.path,
    }
    return row, ari, irm


def suite_value(rows: list[dict], criterion: str) -> tuple[str, float]:
    """(criterion used, value [g]) of the ARI peak accelerations over a suite."""
    if criterion not in CRITERIA:
        raise ParameterError("--criterion", criterion, "one of auto, max, mean")
    used = criterion
    if criterion == "auto":
        used = "mean" if len(rows) >= MEAN_FROM_RECORDS else "max"
    peaks = [r["peak_acceleration_g"] for r in rows]
    return used, (sum(peaks) / len(peaks) if used == "mean" else max(peaks))


def _stats(values: list[float]) -> dict:
    vals = [v for v in values if v is not None]
    if not vals:
        return {"mean": None, "max": None}
    return {"mean": sum(vals) / len(vals), "max": max(vals)}


def suite_summary(rows: list[dict]) -> dict:
    """Per set (far-field, near-fault, other, all): mean and max of peaks, R_a and R_d."""
    out: dict[str, dict] = {}
    groups = {name: [r for r in rows if r["set"] == name] for name in ("far-field", "near-fault", "other")}
    groups["all"] = rows
    for name, rs in groups.items():
        if not rs:
            continue
        out[name] = {"records": len(rs)}
        for key in ("peak_acceleration_g", "peak_displacement_m", "irm_peak_acceleration_g",
                    "irm_peak_displacement_m", "R_a_pct", "R_d_pct"):
            st = _stats([r[key] for r in rs])
            out[name][f"mean_{key}"] = st["mean"]
            out[name][f"max_{key}"] = st["max"]
    return out


def verify(bearing, records, *, target_g: float, pga_demand_g: float | None = None,
           tolerance: float = DEFAULT_TOLERANCE, criterion: str = "auto",
           keep_histories: bool = False, progress=None) -> tuple[dict, dict]:
    """Response-history verification of an ARI-SRB on a suite of records (Section 3.3, Fig. 24).

    Parameters
    ----------
    bearing : the ARI-SRB (its beta); the IRM-SRB baseline is the same bearing with beta = 0
    records : list of :class:`srbdesign.io.record.Record`
    target_g : acceleration target [g]; a record passes when its ARI peak <= target (1 + tolerance)
    pga_demand_g : the design PGA demand [g]: records above it get a warning (Sections 3.3, 4)
    criterion : suite rule ``max``, ``mean`` or ``auto`` (mean from 7 records, else max)
    keep_histories : also return the responses ``{id: (ari, irm)}`` (for plots)
    progress : optional callable(record_id) called after each record

    Returns (document, responses).
    """
    if not (math.isfinite(tolerance) and tolerance >= 0):
        raise ParameterError("--tolerance", tolerance, "zero or a positive fraction (0.2 = 20 %)")
    if not (math.isfinite(target_g) and target_g > 0):
        raise ParameterError("--target", target_g, "a positive acceleration [g]")
    if criterion not in CRITERIA:
        raise ParameterError("--criterion", criterion, "one of auto, max, mean")
    if not records:
        raise ParameterError("--records", "[]", "at least one record")
    limit = target_g * (1.0 + tolerance)
    rows, responses, warnings = [], {}, []
    for rec in records:
        row, ari, irm = run_record_pair(bearing, rec, keep_histories)
        row["passed"] = row["peak_acceleration_g"] <= limit
        rows.append(row)
        if keep_histories:
            responses[rec.name] = (ari, irm)
        if pga_demand_g is not None and rec.pga_g > pga_demand_g:
            warnings.append(
                f"{rec.name}: PGA {rec.pga_g:.3f} g exceeds the design PGA demand {pga_demand_g:g} g; "
                "the procedure assumes records at or below it (Sections 3.3 and 4); "
                "--scale-pga scales records to a PGA"
            )
        if not row["left_arc_range"]:
            warnings.append(f"{rec.name}: the roller stayed in the arc range (peak x_u <= d)")
        if progress is not None:
            progress(rec.name)
    used, value = suite_value(rows, criterion)
    doc = {
        "beta": bearing.beta,
        "passed": value <= limit,
        "criterion": used,
        "criterion_option": criterion,
        "suite_value_g": value,
        "target_g": target_g,
        "tolerance": tolerance,
        "limit_g": limit,
        "pga_demand_g": pga_demand_g,
        "headroom_g": limit - value,
        "headroom_pct": (limit - value) / limit * 100.0,
        "failed_records": [r["id"] for r in rows if not r["passed"]],
        "records": rows,
        "summary": suite_summary(rows),
        "warnings": warnings,
    }
    return doc, responses


def adjust_beta(bearing, records, *, target_g: float, tolerance: float = DEFAULT_TOLERANCE,
                criterion: str = "auto", beta_tol: float = 1e-3) -> dict:
    """Lower beta by bisection on the suite criterion until the design passes (Figure 24, last box).

    Returns a dict with the adjusted ``beta`` (None when even beta = 0 fails), its suite value,
    and the displacement cost against the design beta; every trial is kept in ``trace``.
    """
    require_number("--beta-tol", beta_tol, "-")
    limit = target_g * (1.0 + tolerance)
    trace = []

    def evaluate(beta: float) -> dict:
        rows = [run_record_pair(bearing.with_beta(beta), rec)[0] for rec in records]
        used, value = suite_value(rows, criterion)
        disp = [r["peak_displacement_m"] for r in rows]
        point = {"beta": beta, "suite_value_g": value, "passed": value <= limit,
                 "mean_peak_displacement_m": sum(disp) / len(disp), "max_peak_displacement_m": max(disp)}
        trace.append(point)
        return point

    hi = evaluate(bearing.beta)
    if hi["passed"]:
        return {"needed": False, "beta": bearing.beta, "trace": trace, **_cost(hi, hi)}
    lo = evaluate(0.0)
    if not lo["passed"]:
        return {"needed": True, "beta": None, "trace": trace, "reason": (
            f"even without an inerter (beta = 0, the IRM-SRB) the suite value is "
            f"{lo['suite_value_g']:.4g} g above the limit {limit:.4g} g: lowering beta cannot pass; "
            "revisit the slope and friction (eq 10) or the target")}
    while hi["beta"] - lo["beta"] > beta_tol:
        mid = evaluate(0.5 * (lo["beta"] + hi["beta"]))
        if mid["passed"]:
            lo = mid
        else:
            hi = mid
    return {"needed": True, "beta": lo["beta"], "suite_value_g": lo["suite_value_g"],
            "trace": trace, **_cost(lo, trace[0])}


def _cost(adjusted: dict, design: dict) -> dict:
    """Displacement cost of the adjusted beta against the design beta."""
    def pct(a, b):
        return (a / b - 1.0) * 100.0 if b > 0 else None
    return {
        "suite_value_g": adjusted["suite_value_g"],
        "mean_peak_displacement_m": adjusted["mean_peak_displacement_m"],
        "max_peak_displacement_m": adjusted["max_peak_displacement_m"],
        "design_mean_peak_displacement_m": design["mean_peak_displacement_m"],
        "design_max_peak_displacement_m": design["max_peak_displacement_m"],
        "mean_displacement_increase_pct": pct(adjusted["mean_peak_displacement_m"], design["mean_peak_displacement_m"]),
        "max_displacement_increase_pct": pct(adjusted["max_peak_displacement_m"], design["max_peak_displacement_m"]),
    }


#: CLI bearing options -> keys of a design file's ``bearing`` block
OVERRIDE_KEYS = {
    "mass": "mass_kg", "srbs": "srbs", "theta_u": "theta_u_deg", "theta_l": "theta_l_deg",
    "friction": "F_D_N", "friction_ratio": "mu_star", "arc_radius": "arc_radius_m",
    "arc_range": "arc_range_m", "roller_mass_ratio": "roller_mass_ratio", "beta": "beta",
}

#: Bearing verified "as given" when no design is named: Table 1 with R_m = 0.005 (Section 3.3)
SECTION33_BEARING = {"mass_kg": 1000.0, "srbs": 1, "theta_u_deg": 0.0, "theta_l_deg": 3.0,
                     "F_D_N": 550.0, "arc_radius_m": 0.1, "arc_range_m": None,
                     "roller_mass_ratio": 0.005, "beta": 0.0}


def apply_overrides(design: dict, options: dict) -> tuple[dict, list[str]]:
    """Override a design document's values with the options given (not None).

    Returns the new, consistent document (:func:`sync_design`) and the list
    ``"key: old -> new"`` of what was overridden. Friction given as F_D (per bearing) or mu*
    replaces the other; R or d given alone makes the other follow from continuity
    (:func:`srbdesign.core.models.continuous_arc_range`).
    """
    if options.get("friction") is not None and options.get("friction_ratio") is not None:
        raise ParameterError("--friction / --friction-ratio",
                             (options["friction"], options["friction_ratio"]), "only one of them")
    doc = {**design, "bearing": dict(design["bearing"])}
    b = doc["bearing"]
    changed = []
    for opt, key in OVERRIDE_KEYS.items():
        val = options.get(opt)
        if val is None:
            continue
        old = b.get(key)
        if old != val:
            changed.append(f"{key}: {old!r} -> {val!r}")
        b[key] = val
    if options.get("friction") is not None or options.get("srbs") is not None or options.get("mass") is not None:
        if options.get("friction_ratio") is None and b.get("F_D_N") is not None:
            b["F_D_total_N"] = b["F_D_N"] * b.get("srbs", 1)
            b["mu_star"] = b["F_D_total_N"] / (b["mass_kg"] * G)
    if options.get("friction_ratio") is not None:
        b["F_D_total_N"] = b["mu_star"] * b["mass_kg"] * G
        b["F_D_N"] = b["F_D_total_N"] / b.get("srbs", 1)
    if options.get("arc_radius") is not None and options.get("arc_range") is None:
        b["arc_range_m"] = None
    if options.get("arc_range") is not None and options.get("arc_radius") is None:
        b["arc_radius_m"] = None
    if (options.get("theta_u") is not None or options.get("theta_l") is not None) and \
            options.get("arc_range") is None and b.get("arc_radius_m") is not None:
        b["arc_range_m"] = None  # new slope: d follows from R again
    for key in ("target", "pga"):
        val = options.get(key)
        if val is not None:
            dkey = f"{key}_g"
            if doc.get(dkey) != val:
                changed.append(f"{dkey}: {doc.get(dkey)!r} -> {val!r}")
            doc[dkey] = val
    if any(options.get(opt) is not None for opt in OVERRIDE_KEYS):
        sync_design(doc, note="bearing values overridden after sizing: " + "; ".join(changed))
    return doc, changed


#: blocks of a sized design that describe the sizing run, not the bearing as it now is
SIZING_BLOCKS = ("eq10", "harmonic_check", "beta_search", "peak_acceleration_g", "peak_displacement_m")


def sync_design(doc: dict, note: str | None = None) -> dict:
    """Resolve the ``bearing`` block (R/d and friction forms) and rebuild the top-level summary
    keys from it, so that a design written back is consistent. With ``note`` the sizing blocks
    (which describe another bearing now) move under ``sizing_before_changes``."""
    b = doc["bearing"]
    bearing = bearing_block_to_bearing(b)
    b.update({"F_D_total_N": bearing.F_D, "F_D_N": bearing.F_D / b.get("srbs", 1),
              "mu_star": bearing.mu_star, "arc_radius_m": bearing.R, "arc_range_m": bearing.d})
    doc.update({
        "theta_u_deg": b["theta_u_deg"], "theta_l_deg": b["theta_l_deg"], "mu_star": b["mu_star"],
        "F_D_N": b["F_D_N"], "F_D_total_N": b["F_D_total_N"],
        "constant_acceleration_g": bearing.constant_acceleration / G,
        "beta": bearing.beta, "inertance_kg": bearing.inertance,
    })
    if note:
        old = {k: doc.pop(k) for k in SIZING_BLOCKS if k in doc}
        if old:
            doc["sizing_before_changes"] = {"note": note, **old}
    return doc


def bearing_block_to_bearing(b: dict):
    """A design ``bearing`` block (edge units) -> Bearing (SI), validated."""
    F_total = b.get("F_D_total_N")
    if F_total is None:
        F_total = b["F_D_N"] * b.get("srbs", 1) if b.get("F_D_N") is not None else None
    mu = None if F_total is not None else b.get("mu_star")
    return make_bearing(
        m=b["mass_kg"], theta_u_deg=b["theta_u_deg"], theta_l_deg=b["theta_l_deg"],
        F_D=F_total, mu_star=mu, R=b.get("arc_radius_m"), d=b.get("arc_range_m"),
        R_m=b["roller_mass_ratio"], beta=b["beta"],
    )


def as_given_design(options: dict) -> dict:
    """A design document for a bearing given only by options (Section 3.3 defaults)."""
    doc = {"bearing": dict(SECTION33_BEARING), "pga_g": None, "target_g": None}
    doc, _ = apply_overrides(doc, options)
    sync_design(doc)
    if doc["target_g"] is None:
        doc["target_g"] = doc["constant_acceleration_g"]
    return doc


def resolve_design(document: dict | None, options: dict, sizing: dict | None = None):
    """The design a verification checks (issue 5), as ``(design document, overridden, notes)``.

    - ``document`` given (a design file, or a size job's result): it, with the bearing options,
      ``target`` and ``pga`` in ``options`` overriding its values;
    - else ``options["pga"]`` without ``options["beta"]``: size first, with ``sizing``
      (period, ramp_time, duration, slope_step, beta_max, beta_tol);
    - else ``options["beta"]``: the bearing as given (Section 3.3 defaults for the rest).
    """
    if document is not None:
        doc, changed = apply_overrides(document, options)
        return doc, changed, []
    if options.get("pga") is not None and options.get("beta") is None:
        keys = ("pga", "target", "mass", "srbs", "theta_u", "theta_l", "friction", "friction_ratio",
                "arc_radius", "arc_range", "roller_mass_ratio")
        sized = size(SizeOptions(**{k: options.get(k) for k in keys}, **(sizing or {})))
        return sized, [], list(sized["warnings"])
    if options.get("beta") is not None:
        return as_given_design(options), [], []
    raise InputError(
        "no design to verify: give --design FILE, run `srbdesign size --pga ... --target ...` first "
        "(it writes ./design.yaml), give --pga and --target to size here, or give the bearing with --beta"
    )


def verify_design(doc_design: dict, records, *, tolerance: float = DEFAULT_TOLERANCE,
                  criterion: str = "auto", adjust: bool = False, beta_tol: float = 1e-3,
                  keep_histories: bool = False, progress=None) -> tuple[dict, dict]:
    """Verify a design document on records and, with ``adjust``, lower beta until it passes.

    Returns ``(result, responses)``: the result has the keys of ``verify --json`` (``beta``,
    ``passed``, ``criterion``, ``records``, ``summary``, ``suite_value_g``, ``limit_g``, ...,
    ``adjust``, ``final_passed``, ``bearing``, ``warnings``); with an adjusted beta the design
    document is updated in place (:func:`sync_design`).
    """
    bearing = bearing_block_to_bearing(doc_design["bearing"])
    target_g = doc_design.get("target_g")
    if target_g is None:
        raise InputError("--target: no acceleration target (give --target, or a design file)")
    doc, responses = verify(bearing, records, target_g=target_g, pga_demand_g=doc_design.get("pga_g"),
                            tolerance=tolerance, criterion=criterion, keep_histories=keep_histories,
                            progress=progress)
    warnings = list(bearing.warnings) + doc.pop("warnings")
    result = {"beta": doc["beta"], "passed": doc["passed"], "criterion": doc["criterion"], **doc,
              "warnings": warnings, "bearing": dict(doc_design["bearing"])}
    final = doc["passed"]
    if adjust:
        adj = adjust_beta(bearing, records, target_g=target_g, tolerance=tolerance,
                          criterion=criterion, beta_tol=beta_tol)
        result["adjust"] = adj
        final = adj["beta"] is not None
        if adj["needed"] and adj["beta"] is not None:
            doc_design["bearing"]["beta"] = adj["beta"]
            sync_design(doc_design, note=f"beta adjusted by verify --adjust from {doc['beta']:.6g} "
                                         f"to {adj['beta']:.6g}")
    result["final_passed"] = final
    return result, responses


# --- options (edge units) -> bearing; one analysis ------------------------------------------------

#: Bearing options, named as on the command line (``--theta-l`` -> ``theta_l``).
BEARING_OPTIONS = ("mass", "srbs", "theta_u", "theta_l", "friction", "friction_ratio",
                   "arc_radius", "arc_range", "roller_mass_ratio", "beta")

#: Table 1 of the paper: the bearing of ``analyze`` and ``sweep`` when an option is not given.
TABLE1_OPTIONS: dict[str, Any] = {"mass": 1000.0, "srbs": 1, "theta_u": 0.0, "theta_l": 3.0,
                                  "friction": 550.0, "arc_radius": 0.1, "roller_mass_ratio": 0.0,
                                  "beta": 0.0}


def merge_options(base: dict, overrides: dict) -> dict:
    """``base`` updated by ``overrides``, keeping alternatives consistent: friction and
    friction_ratio replace each other; an arc radius (or a slope) given without an arc range
    lets d follow from continuity again, an arc range given alone lets R follow."""
    out = dict(base)
    out.update(overrides)
    if "friction" in overrides and "friction_ratio" not in overrides:
        out.pop("friction_ratio", None)
    if "friction_ratio" in overrides and "friction" not in overrides:
        out.pop("friction", None)
    if "arc_range" not in overrides:
        if "arc_radius" in overrides or "theta_u" in overrides or "theta_l" in overrides:
            if out.get("arc_radius") is not None:
                out.pop("arc_range", None)
    elif "arc_radius" not in overrides:
        out.pop("arc_radius", None)
    return out


def bearing_from_options(opts: dict, defaults: dict = TABLE1_OPTIONS):
    """Bearing (SI) from edge-unit options (None = not given); unset options take ``defaults``.

    ``friction`` is per friction bearing (``srbs`` of them share the mass), as in ``size``.
    """
    given = {k: v for k, v in opts.items() if v is not None and k in BEARING_OPTIONS}
    if given.get("friction") is not None and given.get("friction_ratio") is not None:
        raise ParameterError("F_D / mu_star", (given["friction"], given["friction_ratio"]),
                             "only one of friction [N] and friction ratio")
    o = merge_options(defaults, given)
    srbs = int(o.get("srbs", 1))
    F_D = o["friction"] * srbs if o.get("friction") is not None else None
    return make_bearing(m=o["mass"], theta_u_deg=o["theta_u"], theta_l_deg=o["theta_l"], F_D=F_D,
                        mu_star=o.get("friction_ratio") if F_D is None else None,
                        R=o.get("arc_radius"), d=o.get("arc_range"),
                        R_m=o["roller_mass_ratio"], beta=o["beta"])


def analyze(bearing, excitation, info: dict, store_history: bool = True):
    """One response-history analysis: ``(document, response)``; the document has the keys of
    ``analyze --json`` (peaks, events, energy, the resolved bearing, the excitation)."""
    from srbdesign.core.integrator import simulate

    r = simulate(bearing, excitation, store_history=store_history)
    summary = r.summary()
    doc = {"peak_acceleration_g": summary.pop("peak_acceleration_g"),
           "peak_displacement_m": summary.pop("peak_displacement_m"), **summary,
           "bearing": bearing.describe(), "excitation": info, "warnings": list(r.warnings)}
    return doc, r


def harmonic_info(exc) -> dict:
    """The ``excitation`` block of an eq (16) analysis (edge units)."""
    return {"kind": "harmonic (eq 16)", "A_g_g": round(exc.A_g / G, 12), "T_g_s": exc.T_g, "T_0_s": exc.ramp_time,
            "T_s": exc.duration, "samples_per_cycle": exc.samples_per_cycle, "exact": exc.exact}


def record_info(record) -> dict:
    """The ``excitation`` block of a record analysis."""
    return {"kind": f"record {record.name}", "record": record.name, "npts": record.npts,
            "dt_s": record.dt_s, "pga_g": record.pga_g, "pgv_mps": record.pgv_mps}


__all__ = ["SizeOptions", "SIZE_DEFAULTS", "size", "verify", "adjust_beta", "R_a", "R_d",
           "Err_a", "Err_d", "record_set", "suite_value", "suite_summary", "run_record_pair",
           "apply_overrides", "sync_design", "bearing_block_to_bearing", "as_given_design",
           "resolve_design", "verify_design", "BEARING_OPTIONS", "TABLE1_OPTIONS",
           "merge_options", "bearing_from_options", "analyze", "harmonic_info", "record_info"]
