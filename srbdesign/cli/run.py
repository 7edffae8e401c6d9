"""``srbdesign run CONFIG.yaml [more.yaml ...]``: batch configs (docs/batch.md).

Every config is validated before anything runs (all problems listed, with key paths). Results
go to ``--out`` (default ``results/<config name>/``; with several configs and ``--out DIR``,
``DIR/<config name>/``): one JSON per job, ``summary.json``, CSV tables, figures, and the report.

Exit codes: 0 when every job ran and every verify job passed; 1 on a validation error, a job
error or a failing verify job; 2 on a usage error.
"""

from __future__ import annotations

import functools
import os
import time
from pathlib import Path
from typing import Annotated, List, Optional

import typer

from srbdesign.cli.common import (
    FolderForceOpt,
    JobsOpt,
    JsonOpt,
    Table,  # rich, imported when a table is drawn
    command_boundary,
    console,
    err_console,
    failed_checks,
    print_json,
    print_warnings,
)
from srbdesign.errors import ConfigError, InputError


def run_command(
    configs: Annotated[List[Path], typer.Argument(metavar="CONFIG.yaml...", help="Batch configs (docs/batch.md).", show_default=False)],
    out: Annotated[Optional[Path], typer.Option("--out", help="Results folder (default results/<config name>/; with several configs DIR/<config name>/).")] = None,
    jobs: JobsOpt = None,
    # not the shared RecordsDirOpt: run's overrides the records_dir each config names
    records_dir: Annotated[Optional[Path], typer.Option("--records-dir", help="Records folder for every config (overrides the configs' records_dir; else $SRBDESIGN_RECORDS, else ./records).")] = None,
    force: FolderForceOpt = False,
    check: Annotated[bool, typer.Option("--check", help="Validate the configs only; run nothing.")] = False,
    as_json: JsonOpt = False,
) -> None:
    """Run batch configs: size, verify, analyze and sweep jobs, in parallel, with figures and a report."""
    from srbdesign.study.job_budgets import check_config_budgets
    from srbdesign.study.runner import exit_code, load_config, prepare_output, run_configs

    n_workers = jobs if jobs is not None else (os.cpu_count() or 1)
    cpus = os.cpu_count() or 1
    if n_workers > cpus:
        print_warnings([f"--jobs {n_workers}: capped at the {cpus} CPU cores of this machine "
                        "(more workers only compete for them)"])
        n_workers = cpus
    if n_workers < 1:
        raise InputError(f"--jobs: got {n_workers}, expected at least 1 worker")
    if jobs is not None and n_workers > 1 and not check:  # --jobs N: its imports overlap the configs' reading (docs/batch.md)
        from srbdesign.study.pool import start_server

        start_server()
    problems: list[str] = []
    loaded = []
    for path in configs:
        try:
            loaded.append(load_config(path, records_dir))
            check_config_budgets(loaded[-1])
        except ConfigError as err:
            problems.append(str(err))
    names = [c.name for c in loaded]
    dup = sorted({n for n in names if names.count(n) > 1})
    if dup:
        problems.append(f"config names used twice: {', '.join(dup)} (each names its results folder; set name:)")
    if problems:
        raise ConfigError("\n".join(problems) if len(problems) > 1 else problems[0])
    if check:
        console.print(f"{len(loaded)} config(s) valid: " + ", ".join(
            f"{c.name} ({len(c.jobs)} jobs)" for c in loaded), highlight=False)
        return
    if out is None:
        outs = [Path("results") / c.name for c in loaded]
    elif len(loaded) == 1:
        outs = [out]
    else:
        outs = [out / c.name for c in loaded]
    for o in outs:
        prepare_output(o, force=force)
    t0 = time.perf_counter()
    # no --jobs: up to all cores, with a pool only when the work gains from one (docs/performance.md)
    run = functools.partial(run_configs, auto_pool=jobs is None)
    results = _run_with_progress(run, loaded, outs, n_workers, quiet=as_json)
    elapsed = time.perf_counter() - t0
    all_jobs = [jr for rs in results for jr in rs]
    for jr in all_jobs:
        if jr.status != "ok":
            err_console.print(f"[red]Error[/red] in {jr.config}/{jr.name} ({jr.kind}): {jr.error}",
                              highlight=False, soft_wrap=True)
            if jr.traceback:
                err_console.print(jr.traceback, highlight=False, soft_wrap=True)
    if as_json:
        import json

        print_json([json.loads((o / "summary.json").read_text(encoding="utf-8")) for o in outs])
    else:
        _show(loaded, outs, results, elapsed, n_workers)
    if exit_code(all_jobs) != 0:
        raise typer.Exit(code=1)


def _run_with_progress(fn, loaded, outs, n_workers, quiet: bool):
    if quiet:
        return fn(loaded, outs, n_workers, None)
    from rich.progress import BarColumn, MofNCompleteColumn, Progress, TextColumn, TimeElapsedColumn

    with Progress(TextColumn("{task.description}"), BarColumn(), MofNCompleteColumn(), TimeElapsedColumn(),
                  console=err_console.rich, transient=True) as prog:
        task = prog.add_task("srbdesign run", total=None)

        def tick(stage: str, n: int, total: int) -> None:
            prog.update(task, total=total, advance=n, description=f"srbdesign run ({stage})")

        return fn(loaded, outs, n_workers, tick)


def _show(loaded, outs, results, elapsed: float, n_workers: int) -> None:
    for cfg, out, jrs in zip(loaded, outs, results):
        t = Table(title=f"{cfg.name}: {cfg.title}")
        for col in ("job", "kind", "status", "result"):
            t.add_column(col)
        for jr in jrs:
            res = ""
            if jr.status != "ok":
                res = jr.error.splitlines()[0] if jr.error else ""
            elif jr.kind == "size":
                res = f"beta = {jr.doc['beta']:.4f}, theta_l = {jr.doc['theta_l_deg']:g} deg"
            elif jr.kind == "verify":
                adj = jr.doc.get("adjust") or {}
                if adj.get("needed") and adj.get("beta") is not None:
                    res = (f"passes after --adjust: beta {jr.doc['beta']:.4g} -> {adj['beta']:.4g} "
                           f"({adj['suite_value_g']:.4f} g / {jr.doc['limit_g']:.4f} g)")
                else:
                    res = ("passes" if jr.passed else "FAILS" + failed_checks(jr.doc)) + \
                        f" ({jr.doc['suite_value_g']:.4f} g / {jr.doc['limit_g']:.4f} g)"
                if jr.doc.get("missing"):
                    res += f"; missing {', '.join(jr.doc['missing'])}"
            elif jr.kind == "analyze":
                res = f"{jr.doc['peak_acceleration_g']:.4f} g, {jr.doc['peak_displacement_m']:.4f} m"
            else:
                mb = [f"{s['max_beta']['beta']:.3f}" for s in jr.doc["series"]
                      if "max_beta" in s and s["max_beta"].get("beta") is not None]
                res = f"{sum(len(s['points']) for s in jr.doc['series'])} points" + (
                    f"; max beta {', '.join(mb)}" if mb else "")
            style = None if jr.status == "ok" and jr.passed is not False else "bold red"
            t.add_row(jr.name, jr.kind, jr.status, res, style=style)
        console.print(t)
        console.print(f"  results in {out} (summary.json, jobs/, tables/, figures/, report.html)", highlight=False)
    console.print(f"done in {elapsed:.1f} s with {n_workers} worker(s)", highlight=False)


def register(app: typer.Typer) -> None:
    """Add ``run`` to the main app."""
    app.command("run")(command_boundary(run_command))
