"""Batch configs for ``srbdesign run``: run the validated jobs in parallel and write
deterministic results (validation: :mod:`srbdesign.study.config`; figures:
:mod:`srbdesign.report.batch_figures`).

Execution: every job (and every sweep point) becomes a task; tasks run in a process pool
(``jobs`` workers) or in this process (``jobs=1``); results are merged by task key, so the
output does not depend on the number of workers or on the order tasks finish.
"""

from __future__ import annotations

import os
import sys
import traceback
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Callable

from srbdesign.errors import ConfigError, ParameterError, SrbdesignError
from srbdesign.io.catalog import normalise_id
from srbdesign.io.files import atomic_write
from srbdesign.report.batch_figures import draw_figure, figure_specs
from srbdesign.study import sweep as sw
from srbdesign.study.config import (  # noqa: F401 (load_config, config_from_dict re-exported)
    OUTPUT_MARKER_FILE,
    Config,
    Job,
    config_from_dict,
    load_config,
)
from srbdesign.study.executor import FIGURE_IMPORT_S, Executor
from srbdesign.study.job_budgets import check_config_budgets
from srbdesign.study.outdir import prepare_output, write_manifest  # noqa: F401 (re-exported)

# --- tasks -------------------------------------------------------------------------------------

def record_key(rec) -> str:
    """Registry key of a (possibly scaled, possibly floor) record."""
    floor = f"|floor {rec.metadata['modes']}" if "modes" in rec.metadata else ""
    return f"{rec.path or rec.name}|{rec.metadata.get('scale_factor', 1.0)!r}{floor}"


def record_columns(rec) -> dict:
    """Per-record columns of tables: id, set, PGA [g], PGV [m/s]."""
    from srbdesign.design.verification import record_set

    return {"id": rec.name, "set": record_set(rec), "pga_g": rec.pga_g, "pgv_mps": rec.pgv_mps}


_REGISTRY: dict = {}


def _init_worker(registry: dict) -> None:
    global _REGISTRY
    _REGISTRY = registry


def _run(task) -> tuple:
    """Worker entry: ("ok", result) or ("error", message, traceback or None)."""
    try:
        return ("ok", _dispatch(task))
    except ParameterError as err:
        return ("error", str(in_config(err, task)), None)
    except SrbdesignError as err:
        return ("error", str(err), None)
    except Exception as err:  # a bug: keep the other jobs, show the traceback
        return ("error", f"internal error ({type(err).__name__}: {err})", traceback.format_exc())


def in_config(err: ParameterError, task) -> ParameterError:
    """A refusal of the library naming an option by its keyword (``target``) named as the
    config spells it (``jobs[1].target``); any other message is kept."""
    if isinstance(task, JobTask) and err.option is not None and err.name == err.option:
        return err.spelled(f"jobs[{task.payload['index']}].{err.option}")
    return err


@dataclass(frozen=True)
class SpectrumTask:
    """The pseudo-acceleration spectrum of a registry record at a damping ratio [-]."""

    record: str
    damping: float


@dataclass(frozen=True, eq=False)
class JobTask:
    """One size, verify or analyze job: its payload (options, records, design source). Hashed by
    identity (every job runs once), pickled by value."""

    payload: dict


@dataclass(frozen=True, eq=False)
class FigureTask:
    """One figure to draw into the results folder ``out`` (a spec of
    :func:`srbdesign.report.batch_figures.figure_specs`)."""

    out: str
    spec: tuple


def _dispatch(task):
    if isinstance(task, (sw.SimTask, sw.MaxBetaTask)):
        return sw.run_task(task, _REGISTRY)
    if isinstance(task, SpectrumTask):
        from srbdesign.core.spectrum import response_spectrum

        name, dt, acc, _ = _REGISTRY[task.record]
        sp = response_spectrum(acc, dt, damping=task.damping)
        return {"periods_s": sp.periods.tolist(), "psa_g": (sp.psa / sw.G).tolist()}
    if isinstance(task, JobTask):
        return _run_job(task.payload)
    if isinstance(task, FigureTask):
        return draw_figure(task.out, task.spec)
    raise ValueError(f"unknown task {task!r}")  # a bug: tasks are made by _job_tasks and run_configs


def _run_job(payload: dict) -> dict:
    """One size, verify or analyze job (in edge units); the loops for the figures ride along."""
    from srbdesign.design.sizing import SizeOptions, size_design

    kind, o = payload["kind"], payload["options"]
    if kind == "size":
        design = size_design(SizeOptions.from_options(o))
        return {"doc": design.to_dict(), "plot": {"loops": _size_loops(design)}}
    if kind == "verify":
        return _run_verify(payload)
    if kind == "analyze":
        from srbdesign.core.excitation import Harmonic, SampledExcitation
        from srbdesign.design.analysis import analyze, excitation_info, harmonic_info
        from srbdesign.design.vertical_rows import record_excitation

        bearing = sw.bearing_from_options(o)
        exc: SampledExcitation | Harmonic
        period = None  # [s] of an eq (16) harmonic (its loops are its last cycles)
        if payload.get("record") is not None:
            rec = payload["record"]
            exc = record_excitation(rec)
            info = excitation_info(rec)
        else:
            harmonic = sw.harmonic_from_options(o)
            exc, info, period = harmonic, harmonic_info(harmonic), harmonic.T_g
        doc, r = analyze(bearing, exc, info)
        if payload.get("record") is not None:
            from srbdesign.design.vertical_rows import with_vertical_keys

            with_vertical_keys(doc, payload["record"].vertical)
        loop = sw.last_cycles(r, period) if period is not None else \
            {"x": r.x, "v": r.v, "a_g": r.a_abs / sw.G}
        hist = {"t": r.t, "x": r.x, "a_g": r.a_abs / sw.G}
        return {"doc": doc, "plot": {"loops": loop, "history": hist}}
    raise ValueError(kind)


def _size_loops(design) -> dict:
    """Loops (last 3 cycles) of the harmonic check at the design beta and at beta = 0.

    Run again with histories: the sizing runs keep peaks only, and keeping their histories
    would change the search's peaks in the last digits (the history samples split the steps)."""
    from srbdesign.core.integrator import simulate

    b = design.model()
    exc = design.harmonic_check.excitation()
    return {label: sw.last_cycles(simulate(b.with_beta(beta), exc), exc.T_g)
            for label, beta in (("ARI", b.beta), ("IRM", 0.0))}


def _run_verify(payload: dict) -> dict:
    """A verify job: its design chosen (a size job, a design file, sized here or as given), then
    :func:`srbdesign.design.verification.verify` on the job's prepared motions; the result formatted."""
    from srbdesign.design import Design, SizeOptions, resolve_design, size_design
    from srbdesign.design.motions import PreparedPairs, PreparedRecords
    from srbdesign.design.overrides import SIZING_OPTIONS
    from srbdesign.design.verification import verify
    from srbdesign.options import BEARING_OPTIONS, DESIGN_CHECK_OPTIONS, OPTIONS
    from srbdesign.study.record_resolver import is_pair_job

    o = payload["options"]
    source = payload["design"]
    notes: list[str] = []
    options = {k: o.get(k) for k in (*BEARING_OPTIONS, "target", "pga", *DESIGN_CHECK_OPTIONS)}
    given = None
    if "size_job" in source:
        given = size_design(SizeOptions.from_options(source["options"]))
        notes += given.warnings
    elif "design_file" in source:
        given = Design.from_dict(source["design_file"])
    sizing = {k: o.get(k) for k in SIZING_OPTIONS}
    checked, overridden, more = resolve_design(given, options, sizing)
    pairs = is_pair_job(o)
    motions = (PreparedPairs if pairs else PreparedRecords)(tuple(payload["records"]), payload["scaling"], ())
    result = verify(
        checked, motions, angle=o.get("angle"), angles=o.get("angles"), bearing_y=o.get("y"),
        tolerance=o.get("tolerance", OPTIONS["tolerance"].default),
        criterion=o.get("criterion", OPTIONS["criterion"].default), adjust=bool(o.get("adjust")),
        beta_tol=o.get("beta_tol", OPTIONS["beta_tol"].default), residual_limit=o.get("residual_limit"),
        gear_radii=o.get("gear_radii"), keep_histories=payload["record_figures"], warnings=notes + more,
        design_source=payload["design_source"], overridden=tuple(overridden), missing=payload["missing"],
        mce_scale=o.get("mce_scale"), **_spectrum_arguments(payload.get("spectra")))
    doc = result.to_dict()
    for row in doc["records"]:
        for item in (row["layers"].values() if pairs else (row,)):
            if item.get("path"):
                item["path"] = os.path.relpath(item["path"], payload["base"])
    doc["design"] = {"pga_g": result.design.pga_g, "target_g": result.design.target_g,
                     "beta": result.design.beta}
    responses = result.responses or {}
    if pairs:
        plot: dict = {"loops": {}, "pairs": responses}
    else:
        plot = {"loops": {rid: {"ARI": {"x": ari.x, "v": ari.v, "a_g": ari.a_abs / sw.G, "t": ari.t},
                                "IRM": {"x": irm.x, "v": irm.v, "a_g": irm.a_abs / sw.G, "t": irm.t}}
                          for rid, (ari, irm) in responses.items()}}
    if payload["record_figures"] and any(m.vertical is not None for m in result.motions):
        from srbdesign.report.figures import geff_history

        plot["vertical"] = {getattr(m, "id", None) or m.name: geff_history(m)
                            for m in result.motions if m.vertical is not None}
    return {"doc": doc, "plot": plot}


def _spectrum_arguments(spectra) -> dict:
    """The platform-spectrum keyword arguments of ``verify`` from a job's ``spectra``."""
    if spectra is None:
        return {}
    options, required = spectra
    return {"platform_spectrum": options or False, "required_spectrum": required}


# --- running -----------------------------------------------------------------------------------

@dataclass
class JobResult:
    """What a job produced: its document (JSON), status and the files written."""

    config: str
    name: str
    kind: str
    status: str = "ok"          # ok | error
    error: str | None = None
    traceback: str | None = None
    doc: dict | None = None
    plot: dict | None = None
    files: list = field(default_factory=list)

    @property
    def passed(self) -> bool | None:
        if self.kind != "verify" or self.doc is None:
            return None
        return bool(self.doc.get("final_passed", self.doc.get("passed")))


def _job_tasks(cfg: Config, job: Job) -> list:
    if job.kind == "sweep":
        assert job.sweep is not None  # a sweep job has its sweep definition (config)
        s = dict(job.sweep)
        if job.records:
            s["records"] = [record_key(r) for r in job.records]
            s["missing"] = job.missing
            wanted = {normalise_id(x) or x for x in job.options.get("loops_records", [])}
            s["loops_record_keys"] = {record_key(r) for r in job.records if r.name in wanted}
            job.sweep = s
        tasks: list = sw.plan(s)
        if job.records and s.get("spectra"):
            tasks += [SpectrumTask(record_key(r), float(s["spectra_damping"])) for r in job.records]
        return tasks
    payload = {"kind": job.kind, "options": job.options, "config": cfg.name, "job": job.name,
               "index": job.index, "base": str(cfg.directory)}
    if job.kind == "verify":
        payload.update(design=job.design, design_source=job.design_source, records=job.records,
                       missing=job.missing, scaling=job.scaling, spectra=job.spectra,
                       record_figures=job.options.get("record_figures", len(job.records) <= 8))
    if job.kind == "analyze":
        payload["record"] = job.records[0] if job.records else None
    return [JobTask(payload)]


def run_configs(configs: list[Config], outs: list[Path], n_workers: int = 1,
                progress: Callable[[str, int, int], None] | None = None, *,
                auto_pool: bool = False) -> list[list[JobResult]]:
    """Run every job of every config; write the results into ``outs`` (one folder per config).

    ``progress(stage, done_increment, total)`` is called as tasks finish. Up to ``n_workers``
    processes: one pool for the numerics and the figures; with ``auto_pool`` only when the work
    is large enough to gain from it (:class:`~srbdesign.study.executor.Executor`).
    Returns, per config, its job results (in config order).
    """
    from srbdesign.io.pairs import RecordPair

    registry: dict = {}
    plans: list[tuple[Config, Job, list]] = []
    for cfg in configs:
        check_table_names(cfg)
        check_config_budgets(cfg)
        for job in cfg.jobs:
            for item in job.records:
                for r in ((item.first, item.second) if isinstance(item, RecordPair) else (item,)):
                    # [m/s^2] as run, and [g] as read: a sweep over scale_pga scales the latter
                    registry[record_key(r)] = (r.name, r.dt_s, r.acceleration_mps2, r.acceleration_g)
            plans.append((cfg, job, _job_tasks(cfg, job)))
    unique: list = []
    index: dict = {}
    for _, _, tasks in plans:
        for t in tasks:
            if t not in index:
                index[t] = len(unique)
                unique.append(t)
    total = len(unique)
    tick = (lambda n: progress("running", n, total)) if progress else None
    ex = Executor(n_workers, _run, _init_worker, auto_pool=auto_pool)
    try:
        return _run_planned(configs, outs, plans, unique, index, registry, ex, tick, progress)
    finally:
        ex.close()


def _run_planned(configs, outs, plans, unique, index, registry, ex, tick, progress) -> list[list[JobResult]]:
    from srbdesign.report import document as report_mod

    raw = ex.run(unique, registry, tick)
    results_by_cfg: dict[str, list[JobResult]] = {c.name: [] for c in configs}
    fig_tasks, fig_owner = [], []
    for cfg, job, tasks in plans:
        jr = JobResult(cfg.name, job.name, job.kind)
        errs = [raw[index[t]] for t in tasks if raw[index[t]][0] == "error"]
        if errs:
            jr.status, jr.error, jr.traceback = "error", errs[0][1], errs[0][2]
        else:
            try:
                jr.doc, jr.plot = _assemble(cfg, job, tasks, [raw[index[t]][1] for t in tasks])
            except SrbdesignError as err:
                jr.status, jr.error = "error", str(err)
        results_by_cfg[cfg.name].append(jr)
        if jr.status == "ok":
            out = outs[configs.index(cfg)]
            try:
                specs = figure_specs({"kind": job.kind, "name": job.name, "title": job.title,
                                      "study": cfg.title, "doc": jr.doc, "plot": jr.plot,
                                      "formats": cfg.formats, "options": job.options, "sweep": job.sweep})
            except Exception as err:  # a bug in the figure code: keep the results
                jr.status, jr.error, jr.traceback = "error", f"figures: {err}", traceback.format_exc()
                specs = []
            for spec in specs:
                fig_tasks.append(FigureTask(str(out), spec))
                fig_owner.append(jr)
    if progress:
        total = len(unique) + len(fig_tasks)
        progress("figures", 0, total)
    fig_raw = ex.run(fig_tasks, {}, (lambda n: progress("figures", n, total)) if progress else None,
                     chunksize=1, import_s=0.0 if "matplotlib.figure" in sys.modules else FIGURE_IMPORT_S)
    for jr, res in zip(fig_owner, fig_raw):
        if res[0] == "ok":
            jr.files.append(res[1])
        elif jr.status == "ok":
            jr.status, jr.error, jr.traceback = "error", f"figures: {res[1]}", res[2]
    for cfg, out in zip(configs, outs):
        jrs = results_by_cfg[cfg.name]
        _write_outputs(cfg, Path(out), jrs)
        report_mod.write_report(cfg, Path(out), jrs)
        _write_summary(cfg, Path(out), jrs)
    return [results_by_cfg[c.name] for c in configs]


def _assemble(cfg: Config, job: Job, tasks: list, results: list) -> tuple[dict, dict]:
    head = {"name": job.name, "kind": job.kind, "title": job.title}
    if job.kind == "sweep":
        assert job.sweep is not None  # a sweep job has its sweep definition (config)
        by_key = dict(zip(tasks, results))
        info = {record_key(r): record_columns(r) for r in job.records}
        doc, plot = sw.assemble(job.sweep, by_key, info)
        doc["warnings"] = list(job.record_warnings) + doc["warnings"]
        if job.records and job.sweep.get("spectra"):
            plot["spectra"] = {r.name: by_key[SpectrumTask(record_key(r), float(job.sweep["spectra_damping"]))]
                               for r in job.records}
            plot["spectra_damping"] = job.sweep["spectra_damping"]
        return {**head, **doc}, plot
    res = results[0]
    doc = res["doc"]
    if job.kind in ("verify",):
        doc["warnings"] = list(job.record_warnings) + doc["warnings"]
        if job.missing:
            doc["warnings"].append("missing records (not run): " + ", ".join(job.missing))
    doc = {**head, "options": _plain_options(job.options), **doc}
    return doc, res["plot"]


def _plain_options(o: dict) -> dict:
    return {k: (list(v) if isinstance(v, tuple) else v) for k, v in o.items()}


def _write_outputs(cfg: Config, out: Path, jrs: list[JobResult]) -> None:
    from srbdesign.io.jsonio import dumps_json  # deterministic JSON (the same as --json)

    (out / "jobs").mkdir(parents=True, exist_ok=True)
    for jr in jrs:
        path = out / "jobs" / f"{jr.name}.json"
        body = jr.doc if jr.status == "ok" else {"name": jr.name, "kind": jr.kind, "status": "error",
                                                  "error": jr.error}
        atomic_write(path, dumps_json(body) + "\n")
        jr.files.insert(0, f"jobs/{jr.name}.json")
        if jr.status == "ok":
            jr.files[1:1] = _write_tables(out, jr)


def _csv(path: Path, header_note: str, columns, rows: list[dict]) -> None:
    from srbdesign.io.csvio import write_table

    write_table(path, header_note, columns, rows, lineterminator="\n")


def _write_tables(out: Path, jr: JobResult) -> list[str]:
    d, files = jr.doc, []
    assert d is not None  # a job that ran has its document
    t = out / "tables"
    if jr.kind == "size":
        p = t / f"{jr.name}_beta_search.csv"
        _csv(p, f"srbdesign run, job {jr.name}: beta search (harmonic runs in order)",
             ["beta", "peak_acceleration_g", "peak_displacement_m", "feasible", "case"], d["beta_search"]["trace"])
        files.append(f"tables/{p.name}")
    elif jr.kind == "verify":
        from srbdesign.design.verification import csv_columns

        what = "record pair" if d.get("bidirectional") else "record"
        p = t / f"{jr.name}_records.csv"
        _csv(p, f"srbdesign run, job {jr.name}: one row per {what}", csv_columns(bool(d.get("bidirectional")), d["records"]),
             d["records"])
        files.append(f"tables/{p.name}")
    elif jr.kind == "analyze":
        p = t / f"{jr.name}.csv"
        _csv(p, f"srbdesign run, job {jr.name}: peaks", ["peak_acceleration_g", "peak_displacement_m",
                                                          "left_arc_range", "residual_displacement_m"], [d])
        files.append(f"tables/{p.name}")
    elif jr.kind == "sweep":
        sym = d["symbol"]
        rows = []
        records = d["excitation"]["kind"] == "records"
        idx = d["compare"]["indices"] if d["compare"] else []
        for s in d["series"]:
            for pt in s["points"]:
                base = {"series": s["label"], sym: pt["value"]}
                if records:
                    for r in pt["records"]:
                        rows.append({**base, **r})
                else:
                    row = {**base, **{k: pt[k] for k in ("peak_acceleration_g", "peak_displacement_m",
                                                         "left_arc_range")}}
                    if "baseline" in pt:
                        row["baseline_peak_acceleration_g"] = pt["baseline"]["peak_acceleration_g"]
                        row["baseline_peak_displacement_m"] = pt["baseline"]["peak_displacement_m"]
                    for k in idx:
                        row[k] = pt.get(k)
                    rows.append(row)
        cols = ["series", sym] + (["id", "set", "pga_g", "pgv_mps"] if records else []) + [
            "peak_acceleration_g", "peak_displacement_m", "left_arc_range"]
        if d["baseline"]:
            cols += ["baseline_peak_acceleration_g", "baseline_peak_displacement_m"]
        cols += idx
        p = t / f"{jr.name}.csv"
        _csv(p, f"srbdesign run, job {jr.name}: sweep over {sym}", cols, rows)
        files.append(f"tables/{p.name}")
        mb = [{"series": s["label"], **{k: s["max_beta"].get(k) for k in (
            "beta", "target_g", "peak_acceleration_g", "peak_displacement_m", "capped_at_beta_max", "runs")}}
              for s in d["series"] if "max_beta" in s]
        if mb:
            p = t / f"{jr.name}_max_beta.csv"
            _csv(p, f"srbdesign run, job {jr.name}: largest beta meeting the target (Figure 11 read-out)",
                 ["series", "beta", "target_g", "peak_acceleration_g", "peak_displacement_m",
                  "capped_at_beta_max", "runs"], mb)
            files.append(f"tables/{p.name}")
        plot = jr.plot or {}
        spectra = plot.get("spectra")
        if spectra:
            names = list(spectra)
            periods = spectra[names[0]]["periods_s"]
            rows = [{"period_s": T, **{n: spectra[n]["psa_g"][i] for n in names}} for i, T in enumerate(periods)]
            p = t / f"{jr.name}_spectra.csv"
            _csv(p, f"srbdesign run, job {jr.name}: pseudo-acceleration spectra [g], damping "
                 f"{plot['spectra_damping']:g}", ["period_s"] + names, rows)
            files.append(f"tables/{p.name}")
    if jr.kind == "sweep" and "platform_spectrum_summary" in d:
        from srbdesign.study.sweep_spectrum import csv_rows as sweep_spectrum_rows

        ps = d["platform_spectrum_summary"]
        p = t / f"{jr.name}_platform_spectrum.csv"
        _csv(p, f"srbdesign run, job {jr.name}: platform spectra, largest suite ordinate "
             f"{ps['band_hz'][0]:g}-{ps['band_hz'][1]:g} Hz [g] per value, damping {ps['damping']:g}",
             *sweep_spectrum_rows(d))
        files.append(f"tables/{p.name}")
    if jr.kind == "verify" and "platform_spectrum" in d:
        from srbdesign.design.platform import csv_rows

        p = t / f"{jr.name}_platform_spectrum.csv"
        _csv(p, f"srbdesign run, job {jr.name}: platform spectra [g], one row per period", *csv_rows(d))
        files.append(f"tables/{p.name}")
    return files


#: the tables each kind of job may write, as suffixes of the job's name (see _write_tables)
TABLE_SUFFIXES = {"size": ("_beta_search",), "verify": ("_records",), "analyze": ("",),
                  "sweep": ("", "_max_beta", "_spectra", "_platform_spectrum")}


def check_table_names(cfg: Config) -> None:
    """Refuse a config where two jobs would write the same ``tables/*.csv`` (jobs ``v`` and
    ``v_records``: one would overwrite the other), naming both jobs."""
    owner: dict[str, str] = {}
    problems = []
    for job in cfg.jobs:
        for suffix in TABLE_SUFFIXES.get(job.kind, ()):
            name = f"{job.name}{suffix}.csv"
            if name in owner and owner[name] != job.name:
                problems.append(f"jobs {owner[name]!r} and {job.name!r} would both write tables/{name}; "
                                "rename one of them")
            owner.setdefault(name, job.name)
    if problems:
        raise ConfigError(problems, cfg.path)


def exit_code(jrs: list[JobResult]) -> int:
    """0 when every job ran and every verify job passed, else 1."""
    return 0 if all(j.status == "ok" and j.passed is not False for j in jrs) else 1


def _write_summary(cfg: Config, out: Path, jrs: list[JobResult]) -> None:
    from srbdesign.io.jsonio import dumps_json

    jobs = []
    for jr in jrs:
        entry: dict[str, Any] = {"name": jr.name, "kind": jr.kind, "status": jr.status}
        if jr.status == "error":
            entry["error"] = jr.error
        if jr.kind == "verify" and jr.doc is not None:
            entry["passed"] = jr.passed
            entry["suite_value_g"] = jr.doc["suite_value_g"]
            entry["limit_g"] = jr.doc["limit_g"]
            entry["missing"] = jr.doc["missing"]
        if jr.kind == "size" and jr.doc is not None:
            entry.update({k: jr.doc[k] for k in ("theta_l_deg", "mu_star", "F_D_N", "beta", "peak_acceleration_g")})
        if jr.kind == "sweep" and jr.doc is not None:
            mb = [s["max_beta"]["beta"] for s in jr.doc["series"] if "max_beta" in s]
            if mb:
                entry["max_beta"] = {s["label"]: s["max_beta"]["beta"] for s in jr.doc["series"]}
        entry["warnings"] = len(jr.doc.get("warnings", [])) if jr.doc else 0
        entry["files"] = list(jr.files)
        jobs.append(entry)
    code = exit_code(jrs)
    report = ["report.md", "report.html"]
    body = {"config": cfg.path.name, "name": cfg.name, "title": cfg.title, "ok": code == 0,
            "exit_code": code, "jobs": jobs, "report": report}
    write_manifest(out, [*report, *(f for j in jrs for f in j.files)])
    atomic_write(out / "summary.json", dumps_json(body) + "\n")  # last: only a finished run has one


