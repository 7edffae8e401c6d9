"""The sweep engine: a grid over one bearing or excitation parameter, with curves ("series") and a
named baseline (Sections 2.3, 3.2 and 3.3 of the paper).

A sweep is planned as a list of independent tasks (:class:`SimTask`, :class:`MaxBetaTask`:
frozen, hashable, deduplicated), run anywhere (in this process or a worker: :func:`run_task`), and assembled into one plain
document (:func:`assemble`) in edge units (g, deg, N, kg, m, s). No files, no printing.

Indices against the baseline, per grid point:

- ``compare: err`` -- eqs (17), (18): ``Err_a = (A / A_base - 1) x 100 %``,
  ``Err_d = (D / D_base - 1) x 100 %`` (IRM-SRB against SRB in the paper);
- ``compare: r`` -- eqs (23), (24): ``R_a = (A / A_base - 1) x 100 %``,
  ``R_d = (1 - D / D_base) x 100 %`` (ARI-SRB against IRM-SRB).

With ``max_beta`` the Figure 11 read-out is added per series: the largest beta whose peak
acceleration under the series' harmonic stays at or below the target
(:func:`srbdesign.core.beta_search.find_max_beta`).
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import numpy as np

from srbdesign.core.excitation import DEFAULT_SAMPLES_PER_CYCLE, Harmonic, SampledExcitation
from srbdesign.design.analysis import bearing_from_options, merge_options
from srbdesign.errors import InputError
from srbdesign.options import BEARING_OPTIONS
from srbdesign.units import G

#: Eq (16) harmonic options (``srbdesign analyze harmonic``).
HARMONIC_OPTIONS = ("amplitude", "period", "ramp_time", "duration", "samples_per_cycle")

#: Sweepable parameters: option name -> (paper symbol, axis label with unit).
PARAMETERS: dict[str, tuple[str, str]] = {
    "mass": ("m", "mass m [kg]"),
    "theta_u": ("theta_u", "upper slope theta_u [deg]"),
    "theta_l": ("theta_l", "lower slope theta_l [deg]"),
    "friction": ("F_D", "friction F_D [N]"),
    "friction_ratio": ("mu_star", "friction ratio mu* [-]"),
    "arc_radius": ("R", "arc radius R [m]"),
    "arc_range": ("d", "arc range d [m]"),
    "roller_mass_ratio": ("R_m", "roller mass ratio R_m [-]"),
    "beta": ("beta", "inertance ratio beta [-]"),
    "friction_stiffness": ("k_0", "pre-slip friction stiffness k_0 [N/m]"),
    "amplitude": ("A_g", "harmonic amplitude A_g [g]"),
    "period": ("T_g", "harmonic period T_g [s]"),
    "ramp_time": ("T_0", "ramp time T_0 [s]"),
    "duration": ("T", "duration T [s]"),
    "scale_pga": ("PGA", "records scaled to PGA [g]"),
}
#: Paper symbol (or option name) -> option name.
ALIASES: dict[str, str] = {**{sym: opt for opt, (sym, _) in PARAMETERS.items()},
                           **{opt: opt for opt in PARAMETERS}}

COMPARE = {"err": ("Err_a_pct", "Err_d_pct", "eqs (17), (18)"),
           "r": ("R_a_pct", "R_d_pct", "eqs (23), (24)")}


def symbol(option: str) -> str:
    """Paper symbol of an option (``roller_mass_ratio`` -> ``R_m``)."""
    return PARAMETERS.get(option, (option, option))[0]


def axis_label(option: str) -> str:
    """Axis label with unit."""
    return PARAMETERS.get(option, (option, option))[1]


# --- options -> model objects ----------------------------------------------------------------

def harmonic_from_options(opts: dict) -> Harmonic:
    """Eq (16) from ``amplitude`` [g], ``period`` [s], ``ramp_time``/``duration`` [s]."""
    return Harmonic(opts["amplitude"] * G, opts["period"], opts.get("ramp_time"), opts.get("duration"),
                    int(opts.get("samples_per_cycle") or DEFAULT_SAMPLES_PER_CYCLE))


def _freeze(opts: dict, names) -> tuple[tuple[str, Any], ...]:
    return tuple((k, opts[k]) for k in names if opts.get(k) is not None)


@dataclass(frozen=True)
class SimTask:
    """One simulation of a sweep (hashable: planned once, looked up by value).

    ``bearing``: (option, value) pairs of the bearing (edge units); the excitation is the eq (16)
    harmonic of ``harmonic`` ((option, value) pairs) or, when ``record`` is set, that registry
    record; ``loops``: keep the response history for the loop figures.
    """

    bearing: tuple[tuple[str, Any], ...]
    harmonic: tuple[tuple[str, Any], ...] | None
    record: str | None
    loops: bool
    spectrum: Any = None  #: SpectrumOptions: also the platform spectrum of the run (records sweeps)
    #: [g] the record scaled to this PGA first (a sweep over ``scale_pga``, or a series setting it)
    scale_pga: float | None = None


@dataclass(frozen=True)
class MaxBetaTask:
    """One Figure 11 read-out: the beta search under the eq (16) harmonic ``harmonic`` for the
    bearing ``bearing`` (both (option, value) pairs; beta left out), target [g], search steps [-]."""

    bearing: tuple[tuple[str, Any], ...]
    harmonic: tuple[tuple[str, Any], ...]
    target_g: float
    beta_tol: float
    scan_step: float
    beta_max: float


def sim_task(opts: dict, record: str | None = None, loops: bool = False, spectrum: Any = None,
             scale_pga: float | None = None) -> SimTask:
    """The simulation of ``opts`` (bearing and harmonic options) or of ``opts``' bearing under
    the registry record ``record`` (scaled to ``scale_pga`` [g] first where given);
    ``spectrum`` (SpectrumOptions): with its platform spectrum."""
    return SimTask(_freeze(opts, BEARING_OPTIONS),
                   None if record is not None else _freeze(opts, HARMONIC_OPTIONS), record, bool(loops), spectrum,
                   None if record is None or scale_pga is None else float(scale_pga))


def max_beta_task(opts: dict, target_g: float, beta_tol: float, scan_step: float,
                  beta_max: float) -> MaxBetaTask:
    """The Figure 11 read-out (beta search under the harmonic of ``opts``)."""
    o = {k: v for k, v in opts.items() if k != "beta"}
    return MaxBetaTask(_freeze(o, BEARING_OPTIONS), _freeze(o, HARMONIC_OPTIONS), float(target_g),
                       float(beta_tol), float(scan_step), float(beta_max))


# --- running one task ------------------------------------------------------------------------

def last_cycles(resp, T_g: float, n: int = 3) -> dict:
    """The loops of the last ``n`` cycles: ``t >= T - n T_g`` (Figures 5-7, 10, 13, 16)."""
    sel = resp.t >= resp.t[-1] - n * T_g - 1e-12
    return {"x": resp.x[sel].copy(), "v": resp.v[sel].copy(), "a_g": resp.a_abs[sel] / G}


def run_task(task: SimTask | MaxBetaTask, registry: dict | None = None) -> dict:
    """Run one planned task. ``registry``: record key -> (name, dt [s], accel [m/s^2])."""
    if isinstance(task, SimTask):
        return _run_sim(task, registry or {})
    return _run_max_beta(task)


def _run_sim(task: SimTask, registry: dict) -> dict:
    from srbdesign.core.integrator import simulate

    bearing = bearing_from_options(dict(task.bearing))
    exc: Harmonic | SampledExcitation
    if task.record is None:
        assert task.harmonic is not None  # a task without a record is a harmonic one
        exc = harmonic_from_options(dict(task.harmonic))
    else:
        name, dt, acc, acc_g = registry[task.record]
        if task.scale_pga is not None:  # as Record.scaled_to_pga: the [g] values times PGA / PGA0
            pga0 = float(np.max(np.abs(acc_g)))
            if pga0 <= 0.0:
                raise InputError(f"{name}: an all-zero record has no PGA to scale to {task.scale_pga:g} g")
            acc = acc_g * (task.scale_pga / pga0) * G
        exc = SampledExcitation(dt, acc, name)
    r = simulate(bearing, exc, store_history=task.loops or task.spectrum is not None)
    out = {"peak_acceleration_g": r.peak_acceleration_g, "peak_displacement_m": r.peak_displacement,
           "left_arc_range": r.left_arc_range, "residual_displacement_m": r.x_end,
           **({} if task.scale_pga is None else {"scale_factor": task.scale_pga / pga0}),
           "model": bearing.describe()["model"], "warnings": list(bearing.warnings)}
    if task.spectrum is not None:
        from srbdesign.study.sweep_spectrum import run_spectrum

        out["spectrum"] = run_spectrum(r, task.spectrum)
    if task.loops:
        if isinstance(exc, Harmonic):
            out["loop"] = last_cycles(r, exc.T_g)
        else:
            out["loop"] = {"x": r.x.copy(), "v": r.v.copy(), "a_g": r.a_abs / G, "t": r.t.copy()}
    return out


def _run_max_beta(task: MaxBetaTask) -> dict:
    from srbdesign.core.beta_search import find_max_beta
    from srbdesign.errors import DesignError

    bearing = bearing_from_options(dict(task.bearing))
    exc = harmonic_from_options(dict(task.harmonic))
    try:
        s = find_max_beta(bearing, exc, task.target_g * G, beta_tol=task.beta_tol,
                          scan_step=task.scan_step, beta_max=task.beta_max)
    except DesignError as err:
        return {"beta": None, "reason": str(err)}
    return {"beta": s.beta, "target_g": task.target_g, "peak_acceleration_g": s.best.peak_acceleration / G,
            "peak_displacement_m": s.best.peak_displacement, "left_arc_range": s.best.left_arc_range,
            "capped_at_beta_max": s.capped, "runs": len(s.trace), "warnings": list(s.warnings),
            "trace": [{"beta": p.beta, "peak_acceleration_g": p.peak_acceleration / G,
                       "peak_displacement_m": p.peak_displacement,
                       "feasible": p.peak_acceleration <= s.target} for p in s.trace]}


# --- planning and assembling -----------------------------------------------------------------

def _points(job: dict):
    """(series index, series, value, point options) for every grid point, in order."""
    p = job["parameter"]
    for i, s in enumerate(job["series"]):
        for v in job["values"]:
            opts = merge_options(merge_options(job["base"], s["overrides"]), {p: v})
            yield i, s, v, opts


def _baseline_opts(job: dict, opts: dict) -> dict | None:
    b = job.get("baseline")
    return None if b is None else merge_options(opts, b["overrides"])


def _loops_wanted(job: dict, value: float) -> bool:
    if not job.get("loops", True):
        return False
    ranges = job.get("loops_ranges")
    return not ranges or any(lo <= value <= hi for lo, hi in ranges)


def plan(job: dict) -> list[SimTask | MaxBetaTask]:
    """The tasks a sweep needs, without duplicates, in a stable order."""
    tasks: list = []
    seen: set = set()

    def add(task):
        if task not in seen:
            seen.add(task)
            tasks.append(task)

    records = job.get("records")
    for _i, _s, v, opts in _points(job):
        base = _baseline_opts(job, opts)
        if records is None:
            lw = _loops_wanted(job, v)
            add(sim_task(opts, loops=lw))
            if base is not None:
                add(sim_task(base, loops=lw))
        else:
            for rk in records:
                for task in _record_tasks(job, opts, base, rk):
                    if task is not None:
                        add(task)
    if job.get("max_beta"):
        for s in job["series"]:
            opts = merge_options(job["base"], s["overrides"])
            add(max_beta_task(opts, _target_g(job, opts), job["beta_tol"], job["scan_step"], job["beta_max"]))
    return tasks


def _record_tasks(job: dict, opts: dict, base: dict | None, rk: str) -> tuple:
    """(the point's run, its IRM-SRB run for the platform spectrum or None, the baseline's run
    or None) on record ``rk``. With platform spectra the point's run keeps its spectrum, and a
    baseline that is the IRM-SRB (beta = 0) is the same task as the IRM-SRB run (run once). A
    point whose ``scale_pga`` is not the job's (the swept value, or a series') runs the record
    scaled to it (the registry holds the records as the job's own options resolved them)."""
    from srbdesign.study.sweep_spectrum import irm_options, spectrum_options

    lw = rk in job.get("loops_record_keys", ())
    spec = spectrum_options(job)

    def task(o: dict, spectrum=None) -> SimTask:
        scale = o.get("scale_pga")
        return sim_task(o, rk, loops=lw, spectrum=spectrum,
                        scale_pga=None if scale == job["base"].get("scale_pga") else scale)

    irm = None if spec is None else task(irm_options(opts), spec)
    b = None
    if base is not None:
        b = task(base)
        if irm is not None and task(base, spec) == irm:
            b = irm
    return task(opts, spec), irm, b


def _target_g(job: dict, opts: dict) -> float:
    if job.get("target") is not None:
        return float(job["target"])
    return bearing_from_options(opts).constant_acceleration / G


def _indices(compare: str, a: float, d: float, a0: float, d0: float) -> dict:
    from srbdesign.design.indices import Err_a, Err_d, R_a, R_d

    ka, kd, _ = COMPARE[compare]
    if compare == "err":  # eqs (17), (18)
        return {ka: Err_a(a, a0), kd: Err_d(d, d0)}
    return {ka: R_a(a, a0), kd: R_d(d, d0)}  # eqs (23), (24)


def _peaks(res: dict) -> dict:
    return {k: res[k] for k in ("peak_acceleration_g", "peak_displacement_m", "left_arc_range", "model")}


def assemble(job: dict, results: dict, record_info: dict | None = None) -> tuple[dict, dict]:
    """(document, plot data) of a sweep from the results of its tasks (task -> result).

    ``record_info``: record key -> {id, set, pga_g, pgv_mps} (records sweeps).
    The plot data holds the loops (arrays, not for JSON) keyed like the document's points.
    """
    sweep_doc = _head(job, record_info)
    plot: dict[str, Any] = {"loops": {}, "baseline_loops": {}}
    warnings: list[str] = []
    for s in job["series"]:
        sweep_doc["series"].append({"label": s["label"], "overrides": s["overrides"], "points": []})
    for i, _s, v, opts in _points(job):
        base = _baseline_opts(job, opts)
        if job.get("records") is None:
            point = _harmonic_point(job, results, i, v, opts, base, plot, warnings)
        else:
            assert record_info is not None  # a sweep over records has their columns
            point = _records_point(job, results, record_info, i, v, opts, base, plot)
        sweep_doc["series"][i]["points"].append(point)
    if job.get("records") is not None and job.get("platform_spectrum"):
        from srbdesign.study.sweep_spectrum import spectrum_options, summary

        sweep_doc["platform_spectrum_summary"] = summary(sweep_doc, spectrum_options(job))
    if job.get("max_beta"):
        for i, s in enumerate(job["series"]):
            opts = merge_options(job["base"], s["overrides"])
            task = max_beta_task(opts, _target_g(job, opts), job["beta_tol"], job["scan_step"], job["beta_max"])
            sweep_doc["series"][i]["max_beta"] = results[task]
            for w in results[task].get("warnings", []):
                warnings.append(f"{s['label'] or 'max beta'}: {w}")
    sweep_doc["warnings"] = warnings
    return sweep_doc, plot


def _head(job: dict, record_info: dict | None) -> dict:
    """The sweep document before its points: parameter, values, excitation, bearing, baseline."""
    p = job["parameter"]
    compare = job.get("compare")
    records = job.get("records")
    base_txt = job.get("baseline")
    return {
        "kind": "sweep",
        "parameter": p,
        "symbol": symbol(p),
        "axis": axis_label(p),
        "values": list(job["values"]),
        "excitation": ({"kind": "harmonic (eq 16)",
                        **{k: job["base"].get(k) for k in HARMONIC_OPTIONS if job["base"].get(k) is not None}}
                       if records is None else
                       {"kind": "records", "records": [(record_info or {})[k]["id"] for k in records],
                        "missing": list(job.get("missing", [])), "scale_pga": job["base"].get("scale_pga")}),
        "bearing": {k: job["base"][k] for k in BEARING_OPTIONS if job["base"].get(k) is not None},
        "baseline": None if base_txt is None else {"name": base_txt["label"], "overrides": base_txt["overrides"]},
        "compare": None if compare is None else {"indices": list(COMPARE[compare][:2]),
                                                 "equations": COMPARE[compare][2]},
        "target_g": job.get("target"),
        "series": [],
        "warnings": [],
    }


def _compared(job: dict, res: dict, b: dict) -> dict:
    """The indices of ``compare`` (eqs 17, 18 or 23, 24) of a result against its baseline."""
    if not job.get("compare"):
        return {}
    return _indices(job["compare"], res["peak_acceleration_g"], res["peak_displacement_m"],
                    b["peak_acceleration_g"], b["peak_displacement_m"])


def _harmonic_point(job: dict, results: dict, i: int, v: float, opts: dict, base: dict | None,
                    plot: dict, warnings: list) -> dict:
    """One grid point under the harmonic: peaks, the baseline's, indices; loops into ``plot``."""
    point: dict[str, Any] = {"value": v}
    lw = _loops_wanted(job, v)
    res = results[sim_task(opts, loops=lw)]
    point.update(_peaks(res))
    for w in res["warnings"]:
        if w not in warnings:
            warnings.append(w)
    if "loop" in res:
        plot["loops"][(i, v)] = res["loop"]
    if base is not None:
        b = results[sim_task(base, loops=lw)]
        point["baseline"] = _peaks(b)
        if "loop" in b:
            plot["baseline_loops"][(i, v)] = b["loop"]
        point.update(_compared(job, res, b))
    return point


def _records_point(job: dict, results: dict, record_info: dict, i: int, v: float, opts: dict,
                   base: dict | None, plot: dict) -> dict:
    """One grid point over records: a row per record and the per-set summary."""
    rows, ari_spectra, irm_spectra = [], [], []
    for rk in job["records"]:
        main, irm, b_task = _record_tasks(job, opts, base, rk)
        res = results[main]
        if irm is not None:
            ari_spectra.append(res["spectrum"])
            irm_spectra.append(results[irm]["spectrum"])
        row = {**record_info[rk], **{k: res[k] for k in ("peak_acceleration_g", "peak_displacement_m",
                                                          "left_arc_range")}}
        if "scale_factor" in res:  # the record as this point ran it (scaled to its scale_pga)
            row.update(pga_g=row["pga_g"] * res["scale_factor"], pgv_mps=row["pgv_mps"] * res["scale_factor"],
                       scale_factor=res["scale_factor"])
        if "loop" in res:
            plot["loops"][(i, v, rk)] = res["loop"]
        if b_task is not None:
            b = results[b_task]
            row["baseline_peak_acceleration_g"] = b["peak_acceleration_g"]
            row["baseline_peak_displacement_m"] = b["peak_displacement_m"]
            if "loop" in b:
                plot["baseline_loops"][(i, rk)] = b["loop"]
            row.update(_compared(job, res, b))
        rows.append(row)
    point = {"value": v, "records": rows, "summary": _record_summary(rows, job.get("compare"))}
    if ari_spectra:
        from srbdesign.study.sweep_spectrum import point_block, spectrum_options

        point["platform_spectrum"] = point_block(ari_spectra, irm_spectra, spectrum_options(job))
    return point


def _record_summary(rows: list[dict], compare: str | None) -> dict:
    """Mean / max / min of peaks and indices per record set and over all."""
    from srbdesign.design.indices import mean_max_min
    from srbdesign.design.verification import by_set

    keys = ["peak_acceleration_g", "peak_displacement_m"]
    if compare:
        keys += list(COMPARE[compare][:2])
    return {name: {"records": len(rs), **{k: mean_max_min(r.get(k) for r in rs) for k in keys}}
            for name, rs in by_set(rows).items()}
