"""``srbdesign sweep``: a parameter study from the command line (the ``sweep`` job of a batch
config, docs/batch.md, with the same options: validated and run by the same code).

    srbdesign sweep --parameter beta --values 0:0.45:0.05 --amplitude 0.3 --period 1 \\
        --roller-mass-ratio 0.005 --baseline beta=0 --compare r --target 0.0822 --max-beta

Results (JSON, CSV, figures, report) go to ``--out`` (default ``results/sweep-<parameter>/``).
Exit codes: 0 success, 1 an error, 2 a usage error.
"""

from __future__ import annotations

import os
from pathlib import Path
from typing import Annotated, List, Optional

import typer

from srbdesign.cli.common import (
    ArcRadiusOpt,
    ArcRangeOpt,
    BetaOpt,
    FolderForceOpt,
    FrictionOpt,
    FrictionRatioOpt,
    FrictionStiffnessOpt,
    JobsOpt,
    JsonOpt,
    MassOpt,
    RecordsDirOpt,
    RollerMassOpt,
    Table,  # rich, imported when a table is drawn
    ThetaLOpt,
    ThetaUOpt,
    command_boundary,
    console,
    option,
    print_json,
)
from srbdesign.cli.platform_options import (
    DampingOpt,
    NPeriodsOpt,
    PlatformSpectrumOpt,
    SubdivideOpt,
    TMaxOpt,
    TMinOpt,
)
from srbdesign.errors import ParameterError

# the flags declared here as sweep has them (common.option)
TargetOpt = Annotated[Optional[float], option("target")]
AmplitudeOpt = Annotated[Optional[float], option("amplitude")]
PeriodOpt = Annotated[Optional[float], option("period")]
RampTimeOpt = Annotated[Optional[float], option("ramp_time")]
DurationOpt = Annotated[Optional[float], option("duration")]


def parse_values(option: str, text: str):
    """``0:0.45:0.05`` -> {start, stop, step}; ``0.1,0.2,0.3`` -> a list of numbers."""
    try:
        if ":" in text:
            start, stop, step = (float(p) for p in text.split(":"))
            return {"start": start, "stop": stop, "step": step}
        return [float(p) for p in text.split(",") if p.strip()]
    except ValueError:
        raise ParameterError(option, text, "numbers as START:STOP:STEP or a comma-separated list") from None


def parse_assignments(option: str, text: str) -> dict:
    """``beta=0`` or ``beta=0,R_m=0.005`` -> {"beta": 0.0, "R_m": 0.005}."""
    out = {}
    for part in text.split(","):
        key, sep, value = part.partition("=")
        try:
            if not sep or not key.strip():
                raise ValueError
            out[key.strip()] = float(value)
        except ValueError:
            raise ParameterError(option, text, "NAME=VALUE pairs separated by commas, e.g. beta=0") from None
    return out


def sweep_command(
    parameter: Annotated[str, typer.Option("--parameter", help="What to vary: an option name or the paper's symbol (beta, R_m, A_g, T_g, theta_l, mu_star, ...).")],
    values: Annotated[str, typer.Option("--values", help="START:STOP:STEP or a comma-separated list.")],
    series: Annotated[Optional[str], typer.Option("--series", help="A second parameter, one curve per value: NAME=V1,V2,... (e.g. A_g=0.2,0.3).")] = None,
    baseline: Annotated[Optional[str], typer.Option("--baseline", help="Options that make the baseline, e.g. beta=0 (IRM-SRB) or R_m=0 (SRB).")] = None,
    compare: Annotated[Optional[str], typer.Option("--compare", help="Indices against the baseline: err (Err_a, Err_d, eqs 17-18) or r (R_a, R_d, eqs 23-24).")] = None,
    target: TargetOpt = None,
    max_beta: Annotated[bool, typer.Option("--max-beta", help="Per curve, the largest beta with peak <= target (Figure 11).")] = False,
    records: Annotated[Optional[List[str]], typer.Option("--records", help="Run on records (IDs, sets, paths, globs) instead of eq (16).")] = None,
    records_dir: RecordsDirOpt = None,
    amplitude: AmplitudeOpt = None,
    period: PeriodOpt = None,
    ramp_time: RampTimeOpt = None,
    duration: DurationOpt = None,
    mass: MassOpt = None, theta_u: ThetaUOpt = None, theta_l: ThetaLOpt = None,
    friction: FrictionOpt = None, friction_ratio: FrictionRatioOpt = None,
    arc_radius: ArcRadiusOpt = None, arc_range: ArcRangeOpt = None,
    roller_mass_ratio: RollerMassOpt = None, beta: BetaOpt = None,
    friction_stiffness: FrictionStiffnessOpt = None,
    platform_spectrum: PlatformSpectrumOpt = False, damping: DampingOpt = None,
    t_min: TMinOpt = None, t_max: TMaxOpt = None, n_periods: NPeriodsOpt = None,
    subdivide: SubdivideOpt = None,
    out: Annotated[Optional[Path], typer.Option("--out", help="Results folder (default results/sweep-<parameter>/).")] = None,
    jobs: JobsOpt = None,
    force: FolderForceOpt = False,
    as_json: JsonOpt = False,
) -> None:
    """A parameter study: peaks against one parameter (and Err/R indices against a baseline).

    With --platform-spectrum (records only): per value the suite's platform spectra, as verify's."""
    from dataclasses import asdict

    from srbdesign.cli.platform_options import spectrum_options
    from srbdesign.study.runner import config_from_dict, exit_code, prepare_output, run_configs

    spectra, _ = spectrum_options(platform_spectrum, damping, t_min, t_max, n_periods, subdivide=subdivide)

    job = {"name": "sweep", "kind": "sweep", "parameter": parameter, "values": parse_values("--values", values)}
    if series is not None:
        pairs = series.split("=", 1)
        if len(pairs) != 2:
            raise ParameterError("--series", series, "NAME=V1,V2,... (e.g. A_g=0.2,0.3)")
        job["series"] = {"parameter": pairs[0].strip(), "values": parse_values("--series", pairs[1])}
    if baseline is not None:
        over = parse_assignments("--baseline", baseline)
        job["baseline"] = {"name": "baseline (" + ", ".join(f"{k} = {v:g}" for k, v in over.items()) + ")", **over}
    options = dict(compare=compare, target=target, records=records, records_dir=records_dir and str(records_dir),
                   amplitude=amplitude, period=period, ramp_time=ramp_time, duration=duration, mass=mass,
                   theta_u=theta_u, theta_l=theta_l, friction=friction, friction_ratio=friction_ratio,
                   arc_radius=arc_radius, arc_range=arc_range, roller_mass_ratio=roller_mass_ratio, beta=beta,
                   friction_stiffness=friction_stiffness)
    job.update({k: v for k, v in options.items() if v is not None})
    if max_beta:
        job["max_beta"] = True
    if spectra is not None:
        job["platform_spectrum"] = asdict(spectra)
    name = f"sweep-{parameter}".replace("/", "_")
    cfg = config_from_dict({"jobs": [job]}, name, records_dir)
    n_workers = jobs if jobs is not None else (os.cpu_count() or 1)
    if n_workers < 1:
        raise ParameterError("--jobs", n_workers, "at least 1 worker")
    folder = out if out is not None else Path("results") / name
    prepare_output(folder, force=force)
    (jr,), = run_configs([cfg], [folder], n_workers)
    if jr.status != "ok":
        raise ParameterError("sweep", jr.error.splitlines()[0] if jr.error else "failed", "a study that runs")
    assert jr.doc is not None  # a job that ran has its document (srbdesign.study.runner)
    if as_json:
        print_json(jr.doc)
    else:
        _show(jr.doc)
        console.print(f"results in {folder} (jobs/sweep.json, tables/, figures/, report.html)", highlight=False)
    if exit_code([jr]) != 0:
        raise typer.Exit(code=1)


def _show(doc: dict) -> None:
    idx = doc["compare"]["indices"] if doc.get("compare") else []
    for ser in doc["series"]:
        t = Table(title=f"{doc['title'] or 'sweep'}: {ser['label'] or doc['symbol']}")
        t.add_column(doc["axis"].replace("[", "\\["), justify="right")
        t.add_column("peak acc. \\[g]", justify="right")
        t.add_column("peak disp. \\[m]", justify="right")
        for k in idx:
            t.add_column(k.replace("_pct", " \\[%]"), justify="right")
        for p in ser["points"]:
            if "summary" in p:  # a records sweep: the mean over all records
                st = p["summary"]["all"]
                row = [st["peak_acceleration_g"]["mean"], st["peak_displacement_m"]["mean"]]
                row += [st.get(k, {}).get("mean") for k in idx]
            else:
                row = [p["peak_acceleration_g"], p["peak_displacement_m"]] + [p.get(k) for k in idx]
            t.add_row(f"{p['value']:g}", *("-" if v is None else f"{v:.5g}" for v in row))
        console.print(t)
        mb = ser.get("max_beta")
        if mb:
            console.print(f"  largest beta with peak <= {mb['target_g']:.4g} g: "
                          + ("none" if mb.get("beta") is None else f"{mb['beta']:.4f}"), highlight=False)
    ps = doc.get("platform_spectrum_summary")
    if ps:
        lo, hi = ps["band_hz"]
        t = Table(title=f"platform spectrum, largest ordinate {lo:g}-{hi:g} Hz \\[g], damping {ps['damping']:g}")
        for c in ("series", doc["symbol"], "ARI PSA mean / max", "ARI SA mean / max", "IRM PSA mean / max",
                  "IRM SA mean / max"):
            t.add_column(c, justify="right")
        for r in ps["rows"]:
            t.add_row(r["series"] or "-", f"{r['value']:g}",
                      *(f"{_g(r['mean_' + k])} / {_g(r['max_' + k])}" for k in ("ari_psa_g", "ari_sa_g",
                                                                                  "irm_psa_g", "irm_sa_g")))
        console.print(t)
    if any("summary" in p for s in doc["series"] for p in s["points"]):
        console.print("  (records sweep: means over all records; per record and per set in the JSON)",
                      highlight=False)


def _g(v) -> str:
    return "-" if v is None else f"{v:.3f}"


def register(app: typer.Typer) -> None:
    """Add ``sweep`` to the main app."""
    app.command("sweep")(command_boundary(sweep_command))
