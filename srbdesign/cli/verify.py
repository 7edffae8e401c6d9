"""``srbdesign verify``: response-history verification on records (Section 3.3, Figure 24).

Which bearing is verified:

1. ``--design FILE``: that design, with any bearing option, ``--target`` or ``--pga`` given on the
   command line overriding the file (the output lists what was overridden);
2. else ``--pga`` (with ``--target``) and no ``--beta``: size first (``srbdesign size``), then verify;
3. else ``--beta`` given: the bearing as given by the options (defaults: Table 1 with R_m = 0.005);
4. else ``./design.yaml`` where it exists (the file ``srbdesign size`` writes by default).

Exit code 0 when the design passes (with ``--adjust``: when an adjusted beta passes), 1 when it
fails or on any error.
"""

from __future__ import annotations

from dataclasses import replace
from pathlib import Path
from typing import TYPE_CHECKING, Annotated, List, Optional

import typer

from srbdesign.cli.common import (
    DESIGN_OUT_HELP,
    AngleOpt,
    AnglesOpt,
    ArcRadiusOpt,
    ArcRangeOpt,
    BearingYOpt,
    BetaOpt,
    BidirectionalOpt,
    CapacityOpt,
    ForceOpt,
    FrictionBoundsOpt,
    FrictionModelOpt,
    FrictionOpt,
    FrictionRatioOpt,
    FrictionStiffnessOpt,
    InertanceBoundsOpt,
    JsonOpt,
    MassOpt,
    RecordsDirOpt,
    RollerMassOpt,
    StopDampingOpt,
    StopOpt,
    StopRatingOpt,
    StopRestitutionOpt,
    StopStiffnessOpt,
    Table,  # rich, imported when a table is drawn
    ThetaLOpt,
    ThetaUOpt,
    VerticalFlagOpt,
    VerticalScaleOpt,
    command_boundary,
    console,
    design_checks_table,
    err_console,
    failed_checks,
    option,
    parse_option,
    print_json,
    print_warnings,
)
from srbdesign.cli.motion_flags import (
    ColumnOpt,
    DesignSpectrumOpt,
    DtOpt,
    MaxScaleErrorOpt,
    MaxScaleOpt,
    ScaleBandOpt,
    ScalingOpt,
    SkipRowsOpt,
    TargetSpectrumOpt,
    TimeColumnOpt,
    UnitsOpt,
    band_of,
    scaling_options,
    target_of,
    text_options,
)
from srbdesign.cli.platform_options import (
    Ac156Opt,
    DampingOpt,
    NPeriodsOpt,
    PlatformSpectrumOpt,
    RequiredSpectrumOpt,
    SpectrumCsvOpt,
    SubdivideOpt,
    TMaxOpt,
    TMinOpt,
    spectrum_options,
)
from srbdesign.errors import InputError
from srbdesign.io.files import guard_output
from srbdesign.options import OPTIONS, SIZE_DEFAULTS

if TYPE_CHECKING:  # types only: rich is imported where the progress bar is shown
    from rich.progress import Progress, TaskID

DEFAULT_DESIGN = Path("design.yaml")

# the flags of verify alone, or declared here as verify has them (common.option)
PgaOpt = Annotated[Optional[float], option("pga")]
TargetOpt = Annotated[Optional[float], option("target")]
SrbsOpt = Annotated[Optional[int], option("srbs")]
PeriodOpt = Annotated[Optional[float], option("period", show_default=f"{SIZE_DEFAULTS['period']:g}")]
RampTimeOpt = Annotated[Optional[float], option("ramp_time")]
DurationOpt = Annotated[Optional[float], option("duration")]
SlopeStepOpt = Annotated[Optional[float], option("slope_step")]
BetaMaxOpt = Annotated[Optional[float], option("beta_max")]
ScalePgaOpt = Annotated[Optional[float], option("scale_pga")]
ToleranceOpt = Annotated[float, option("tolerance", show_default=True)]
CriterionOpt = Annotated[str, option("criterion", show_default=True)]
BetaTolOpt = Annotated[float, option("beta_tol")]
ResidualLimitOpt = Annotated[Optional[float], option("residual_limit")]
MceScaleOpt = Annotated[Optional[float], option("mce_scale")]
GearRadiiOpt = Annotated[Optional[str], option("gear_radii", show_default="the design's")]


def verify_command(
    records: Annotated[Optional[List[str]], typer.Option("--records", help="Record IDs, sets (far-field, near-fault, all), paths or globs; more may follow as arguments: --records FF-7 NF-34. Pairs of horizontal components: FF-7+FF-7-pair.")] = None,
    more_records: Annotated[Optional[List[str]], typer.Argument(metavar="[RECORDS]...", help="More records (after --records).", show_default=False)] = None,
    design: Annotated[Optional[Path], typer.Option("--design", help="Design file written by `srbdesign size` (default ./design.yaml where it exists).")] = None,
    pga: PgaOpt = None,
    target: TargetOpt = None,
    mass: MassOpt = None,
    srbs: SrbsOpt = None,
    theta_u: ThetaUOpt = None, theta_l: ThetaLOpt = None,
    friction: FrictionOpt = None, friction_ratio: FrictionRatioOpt = None,
    arc_radius: ArcRadiusOpt = None, arc_range: ArcRangeOpt = None,
    roller_mass_ratio: RollerMassOpt = None, beta: BetaOpt = None,
    period: PeriodOpt = None,
    ramp_time: RampTimeOpt = None,
    duration: DurationOpt = None,
    slope_step: SlopeStepOpt = None,
    beta_max: BetaMaxOpt = None,
    records_dir: RecordsDirOpt = None,
    scale_pga: ScalePgaOpt = None,
    tolerance: ToleranceOpt = OPTIONS["tolerance"].default,
    criterion: CriterionOpt = OPTIONS["criterion"].default,
    adjust: Annotated[bool, typer.Option("--adjust", help="If the design fails, lower beta (bisection on the suite rule) until it passes.")] = False,
    beta_tol: BetaTolOpt = OPTIONS["beta_tol"].default,
    out: Annotated[Optional[Path], typer.Option("--out", help=DESIGN_OUT_HELP)] = None,
    force: ForceOpt = False,
    csv_path: Annotated[Optional[Path], typer.Option("--csv", help="Write the per-record table as CSV.")] = None,
    plot: Annotated[Optional[Path], typer.Option("--plot", help="Write loops and histories per record (PNG) into this directory (and the scaling figure).")] = None,
    target_spectrum: TargetSpectrumOpt = None,
    design_spectrum: DesignSpectrumOpt = None,
    scale_band: ScaleBandOpt = None,
    scaling: ScalingOpt = None,
    max_scale: MaxScaleOpt = None,
    max_scale_error: MaxScaleErrorOpt = False,
    dt: DtOpt = None, time_column: TimeColumnOpt = None, column: ColumnOpt = None,
    units: UnitsOpt = None, skip_rows: SkipRowsOpt = None,
    friction_bounds: FrictionBoundsOpt = None,
    inertance_bounds: InertanceBoundsOpt = None,
    capacity: CapacityOpt = None,
    stop: StopOpt = None, stop_stiffness: StopStiffnessOpt = None,
    stop_restitution: StopRestitutionOpt = None, stop_damping: StopDampingOpt = None,
    stop_rating: StopRatingOpt = None,
    friction_stiffness: FrictionStiffnessOpt = None,
    residual_limit: ResidualLimitOpt = None,
    mce_scale: MceScaleOpt = None,
    gear_radii: GearRadiiOpt = None,
    bidirectional: BidirectionalOpt = False,
    vertical: VerticalFlagOpt = False, vertical_scale: VerticalScaleOpt = None,
    friction_model: FrictionModelOpt = None,
    angle: AngleOpt = None, angles: AnglesOpt = None, bearing_y: BearingYOpt = None,
    platform_spectrum: PlatformSpectrumOpt = False, damping: DampingOpt = None,
    t_min: TMinOpt = None, t_max: TMaxOpt = None, n_periods: NPeriodsOpt = None,
    required_spectrum: RequiredSpectrumOpt = None, ac156: Ac156Opt = None,
    spectrum_csv: SpectrumCsvOpt = None, subdivide: SubdivideOpt = None,
    as_json: JsonOpt = False,
) -> None:
    """Verify (and with --adjust, adjust) an ARI-SRB design on ground-motion records; the
    IRM-SRB (same bearing, beta = 0) is the baseline (R_a, R_d of eqs 23, 24).

    With a design (--design, or ./design.yaml), --pga, --target and the bearing options override
    its values. Without one, --pga and --target size first, as srbdesign size does (with
    --period, --ramp-time, --duration, --slope-step, --beta-max and --beta-tol); --beta alone
    verifies the bearing as given."""
    specs = list(records or []) + list(more_records or [])
    if not specs:
        raise InputError("--records: no record given (e.g. --records FF-7 NF-34, or far-field)")
    spectra, required = spectrum_options(platform_spectrum, damping, t_min, t_max, n_periods,
                                         required_spectrum, ac156, spectrum_csv, subdivide)
    for path, kind in ((out, "design"), (csv_path, None), (spectrum_csv, None)):
        if path is not None:
            guard_output(path, force=force, kind=kind)
    options = dict(mass=mass, srbs=srbs, theta_u=theta_u, theta_l=theta_l, friction=friction,
                   friction_ratio=friction_ratio, arc_radius=arc_radius, arc_range=arc_range,
                   roller_mass_ratio=roller_mass_ratio, beta=beta, target=target, pga=pga,
                   friction_bounds=parse_option("friction_bounds", friction_bounds),
                   inertance_bounds=parse_option("inertance_bounds", inertance_bounds), capacity=capacity,
                   stop=stop, stop_stiffness=stop_stiffness, stop_restitution=stop_restitution,
                   stop_damping=stop_damping, stop_rating=stop_rating,
                   friction_model=parse_option("friction_model", friction_model),
                   friction_stiffness=friction_stiffness)
    sizing = dict(period=period, ramp_time=ramp_time, duration=duration, slope_step=slope_step,
                  beta_max=beta_max, beta_tol=beta_tol)
    checked, overridden, notes, source = _choose_design(design, options, sizing)
    motions = _motion_options(scale_pga, target_spectrum, design_spectrum, scale_band, scaling,
                              max_scale, max_scale_error)
    texts, text_given = text_options(dt, time_column, column, units, skip_rows)
    if angle is not None and angles is not None:
        raise InputError("--angle / --angles: give one orientation or a sweep, not both")
    from srbdesign.design.verification import verify

    bar = ProgressBar(as_json)
    try:
        result = verify(
            checked, specs, records_dir=records_dir, bidirectional=bidirectional,
            angle=parse_option("angle", angle), angles=angles, bearing_y=parse_option("bearing_y", bearing_y),
            scale_pga=scale_pga, tolerance=tolerance, criterion=criterion, adjust=adjust, beta_tol=beta_tol,
            **motions, text_options=texts, text_flags=text_given, residual_limit=residual_limit,
            gear_radii=parse_option("gear_radii", gear_radii), keep_histories=plot is not None,
            progress=bar, warnings=notes, design_source=source, overridden=tuple(overridden),
            platform_spectrum=spectra or False, required_spectrum=required,
            mce_scale=parse_option("mce_scale", mce_scale), vertical=vertical,
            vertical_scale=parse_option("vertical_scale", vertical_scale))
    finally:
        bar.stop()
    doc = result.to_dict()
    _write_outputs(result, doc, out=out, csv_path=csv_path, plot=plot, force=force, spectrum_csv=spectrum_csv)
    finish_verify(doc, as_json, _show_pairs if result.bidirectional else _show, result.final_passed)


def _choose_design(design: Path | None, options: dict, sizing: dict) -> tuple:
    """(design checked, overridden, notes, source): the design file or ./design.yaml with the
    options overriding it, a design sized here, or the bearing as given (module docstring)."""
    from srbdesign.design import resolve_design

    document, source = _design_file(design, options)
    checked, overridden, notes = resolve_design(document, options, sizing)
    return checked, overridden, notes, source


def _motion_options(scale_pga, target_spectrum, design_spectrum, scale_band, scaling, max_scale,
                    max_scale_error) -> dict:
    """The target-spectrum scaling keyword arguments of :func:`srbdesign.verify`."""
    from srbdesign.design import check_scaling_choice

    target_sa = target_of(target_spectrum, design_spectrum)
    check_scaling_choice(scale_pga, target_sa)
    return dict(target_spectrum=target_sa, scale_band=band_of(scale_band),
                **{"scaling" if k == "method" else k: v
                   for k, v in scaling_options(target_sa, scaling, max_scale, max_scale_error).items()})


def _write_outputs(result, doc: dict, *, out, csv_path, plot, force, spectrum_csv=None) -> None:
    """``--out`` (the adjusted design, atomically), ``--csv`` and ``--plot``; their paths and any
    note go into ``doc``."""
    if out is not None:
        from srbdesign.design.design_file import write_design

        final = replace(result.design, verification=result.design_record())
        note = write_design(final.to_dict(), out, force=force, command="srbdesign verify")
        doc["design_file"] = str(out)
        if note:
            doc["warnings"].append(note)
    if csv_path is not None:
        from srbdesign.design.verification import csv_columns

        write_csv(csv_path, doc["records"], csv_columns(result.bidirectional, doc["records"]),
                  "record pair" if result.bidirectional else "record")
        doc["csv"] = str(csv_path)
    if spectrum_csv is not None:
        write_spectrum_csv(spectrum_csv, doc)
        doc["spectrum_csv"] = str(spectrum_csv)
    if plot is not None:
        doc["figures"] = (scaling_figure(result.scaling, plot, force) + platform_figures(doc, plot, force)
                          + _motion_figures(result, plot, force))



def _motion_figures(result, plot: Path, force: bool) -> list[str]:
    """Per record its loops and histories; per pair its orbits and resultant histories at the
    governing orientation."""
    if result.bidirectional:
        from srbdesign.report.pair_figures import pair_figures

        governing = {r.id: r.governing.get("acceleration") for r in result.records}
        return [str(p) for pid, check in result.responses.items()
                for p in pair_figures(plot, pid, check, result.target_g, result.limit_g, force=force,
                                      case=governing[pid])]
    from srbdesign.report.figures import verify_record_figures

    by_name = {r.name: r for r in result.motions}
    return [str(p) for rid, (ari, irm) in result.responses.items()
            for p in verify_record_figures(plot, by_name[rid], ari, irm, result.beta, force=force)]


def write_spectrum_csv(path: Path, doc: dict) -> None:
    """The platform-spectrum table of a verification document (one row per period)."""
    from srbdesign.design.platform import csv_rows
    from srbdesign.io.csvio import write_table

    columns, rows = csv_rows(doc)
    write_table(path, "srbdesign verify, platform spectra [g], one row per period", columns, rows)


def platform_figures(doc: dict, plot: Path, force: bool) -> list[str]:
    """The suite's platform-spectrum figure and one per record (none without the spectra)."""
    if "platform_spectrum" not in doc:
        return []
    from srbdesign.report.platform_figures import platform_spectrum_figures

    return [str(p) for p in platform_spectrum_figures(doc, plot, force=force)]


def scaling_figure(scaling, plot: Path, force: bool) -> list[str]:
    """``[path]`` of the target-spectrum scaling figure in ``plot`` (none when not scaled)."""
    if scaling is None:
        return []
    from srbdesign.report.record_figures import plot_scaling

    return [str(plot_scaling(scaling, plot / "scaling.png", force=force))]


def finish_verify(doc: dict, as_json: bool, show, passed: bool) -> None:
    """Warnings on stderr, then the JSON or the tables; exit 1 unless the design passes."""
    print_warnings(doc["warnings"])
    if as_json:
        print_json(doc)
    else:
        show(doc)
    if not passed:
        raise typer.Exit(code=1)


def verdict_of(res: dict) -> str:
    """PASSES, or FAILS with the checks that failed (the acceleration limit, a capacity, a residual)."""
    if res["passed"]:
        return "[bold green]PASSES[/bold green]"
    return "[bold red]FAILS[/bold red]" + failed_checks(res)


def _design_file(design: Path | None, options: dict):
    """(Design or None, where the design comes from), by the rules of the module docstring."""
    from srbdesign.design import load_design as read_design

    if design is not None:
        return read_design(design), str(design)
    if options["pga"] is not None and options["beta"] is None:
        return None, "sized here (srbdesign size)"
    if options["beta"] is not None:
        return None, "bearing options"
    if DEFAULT_DESIGN.exists():
        return read_design(DEFAULT_DESIGN), str(DEFAULT_DESIGN)
    return None, "none"


class ProgressBar:
    """A rich progress bar on stderr once more than a few motions are run (``(id, done,
    total)`` calls, as :func:`srbdesign.verify` makes them); quiet with ``--json``."""

    def __init__(self, quiet: bool):
        self.quiet = quiet
        self.bar: Progress | None = None
        self.task: TaskID  # the bar's one task: set with the bar

    def __call__(self, _id: str, done: int, total: int) -> None:
        if self.quiet or total <= 4:
            return
        if self.bar is None:
            from rich.progress import Progress

            self.bar = Progress(console=err_console.rich, transient=True)
            self.task = self.bar.add_task("records", total=total)
            self.bar.start()
        self.bar.update(self.task, completed=done, total=total)  # the total grows when --adjust starts

    def stop(self) -> None:
        if self.bar is not None:
            self.bar.stop()


def write_csv(path: Path, rows: list[dict], columns=None, what: str = "record") -> None:
    """The per-record (or per-pair) table as CSV (default columns: ``VERIFY_CSV_COLUMNS``)."""
    from srbdesign.design.verification import VERIFY_CSV_COLUMNS
    from srbdesign.io.csvio import write_table

    if columns is None:
        columns = VERIFY_CSV_COLUMNS
    write_table(path, f"srbdesign verify, one row per {what}", columns, rows)


def fmt(v, spec):
    return "-" if v is None else format(v, spec)


def _show_mce(res: dict, stops: bool) -> None:
    """The design level and the MCE level side by side (displacement, capacity, stops)."""
    mce = res["mce"]
    cap = res["capacity_m"] is not None
    t = Table(title=f"design level and MCE level (motions x {mce['scale']:g}): displacement, capacity"
                    + (" and stop checks" if stops else " checks") + " (the acceleration target: design level only)")
    for col in ("record", "PGV \\[m/s]", "PGV MCE \\[m/s]", "disp \\[m]", "disp MCE \\[m]",
                *(["disp/capacity MCE"] if cap else []),
                *(["impacts", "impacts MCE", "stop force \\[N]", "stop force MCE \\[N]"] if stops else []),
                "MCE pass"):
        t.add_column(col, justify="right")
    for r, m in zip(res["records"], mce["records"]):
        extra = [f"{m['displacement_ratio']:.3f}"] if cap else []
        if stops:
            extra += [str(r["impacts"]), str(m["impacts"]), f"{r['peak_stop_force_N']:.4g}",
                      f"{m['peak_stop_force_N']:.4g}"]
        t.add_row(r["id"], fmt(r.get("pgv_mps"), ".3f"), fmt(m.get("pgv_mps"), ".3f"),
                  f"{r['governing_peak_displacement_m']:.4f}", f"{m['peak_displacement_m']:.4f}", *extra,
                  "yes" if m["passed"] else "FAIL", style=None if m["passed"] else "bold red")
    console.print(t)


def _show(res: dict) -> None:
    """The tables of a verification on records."""
    t = Table(title=f"verification: beta = {res['beta']:.4g}, target {res['target_g']:.4g} g "
                    f"(pass <= {res['limit_g']:.4g} g)")
    for col in ("record", "PGA \\[g]", "PGV \\[m/s]", "ARI acc \\[g]", "ARI disp \\[m]", "IRM acc \\[g]",
                "IRM disp \\[m]", "R_a \\[%]", "R_d \\[%]", "left arc", "residual \\[m]",
                *_check_columns(res), "pass"):
        t.add_column(col, justify="right")
    for r in res["records"]:
        t.add_row(r["id"], f"{r['pga_g']:.3f}", f"{r['pgv_mps']:.3f}", f"{r['peak_acceleration_g']:.4f}",
                  f"{r['peak_displacement_m']:.4f}", f"{r['irm_peak_acceleration_g']:.4f}",
                  f"{r['irm_peak_displacement_m']:.4f}", fmt(r["R_a_pct"], ".1f"), fmt(r["R_d_pct"], ".1f"),
                  "yes" if r["left_arc_range"] else "no", fmt(r["residual_displacement_m"], ".4f"),
                  *_check_cells(res, r), "yes" if r["passed"] else "FAIL",
                  style=None if r["passed"] else "bold red")
    console.print(t)
    if res.get("mce") is not None:
        _show_mce(res, _has_stops(res))
    s = Table(title="summary per set")
    for col in ("set", "n", "mean/max ARI acc \\[g]", "mean/max ARI disp \\[m]", "mean/max R_a \\[%]", "mean/max R_d \\[%]"):
        s.add_column(col, justify="right")
    for name, st in res["summary"].items():
        s.add_row(name, str(st["records"]),
                  f"{fmt(st['mean_peak_acceleration_g'], '.4f')} / {fmt(st['max_peak_acceleration_g'], '.4f')}",
                  f"{fmt(st['mean_peak_displacement_m'], '.4f')} / {fmt(st['max_peak_displacement_m'], '.4f')}",
                  f"{fmt(st['mean_R_a_pct'], '.1f')} / {fmt(st['max_R_a_pct'], '.1f')}",
                  f"{fmt(st['mean_R_d_pct'], '.1f')} / {fmt(st['max_R_d_pct'], '.1f')}")
    console.print(s)
    _show_checks(res)


def _show_pairs(res: dict) -> None:
    """The tables of a verification on record pairs (the pass rule on the resultant)."""
    t = Table(title=f"bidirectional verification: beta = {res['beta']:.4g}, target "
                    f"{res['target_g']:.4g} g (pass <= {res['limit_g']:.4g} g on the resultant)")
    for col in ("pair", "angle \\[deg]", "ARI acc \\[g]", "ARI disp \\[m]", "IRM acc \\[g]",
                "IRM disp \\[m]", "R_a \\[%]", "R_d \\[%]", "x / y acc \\[g]", "residual \\[m]",
                *_check_columns(res), "pass"):
        t.add_column(col, justify="right")
    for r in res["records"]:
        lx, ly = r["layers"]["x"], r["layers"]["y"]
        t.add_row(r["id"], f"{r['angle_deg']:g}", f"{r['peak_resultant_acceleration_g']:.4f}",
                  f"{r['peak_resultant_displacement_m']:.4f}", f"{r['irm_peak_resultant_acceleration_g']:.4f}",
                  f"{r['irm_peak_resultant_displacement_m']:.4f}", fmt(r["R_a_pct"], ".1f"),
                  fmt(r["R_d_pct"], ".1f"),
                  f"{lx['peak_acceleration_g']:.4f} / {ly['peak_acceleration_g']:.4f}",
                  fmt(r["residual_displacement_m"], ".4f"), *_check_cells(res, r),
                  "yes" if r["passed"] else "FAIL", style=None if r["passed"] else "bold red")
    console.print(t)
    console.print(f"  angles {', '.join(f'{a:g}' for a in res['angles_deg'])} deg; every check of a "
                  "property case is its largest over the angles", highlight=False)
    if res.get("mce") is not None:
        _show_mce(res, _has_stops(res))
    _show_checks(res)
    for o in res["bearing_y"]["overridden"]:
        console.print(f"  overridden in the y layer (--bearing-y): {o}", highlight=False)


def _has_stops(res: dict) -> bool:
    """The bearing has end stops (its rows carry the stop keys)."""
    return bool(res["records"]) and "impacts" in res["records"][0]


def _check_columns(res: dict) -> list[str]:
    return [*(["disp/capacity"] if res["capacity_m"] is not None else []),
            *(["governing case"] if len(res["cases"]) > 1 else []),
            *(["impacts", "stop force \\[N]"] if _has_stops(res) else []),
            *(["vertical \\[g]", "min N/mg", "lift-off \\[s]"] if _has_vertical(res) else [])]


def _has_vertical(res: dict) -> bool:
    """The motions carry a vertical component (docs/vertical.md)."""
    return any("lift_off" in r for r in res["records"])


def _check_cells(res: dict, r: dict) -> list[str]:
    cells = [f"{r['displacement_ratio']:.3f}"] if res["capacity_m"] is not None else []
    if len(res["cases"]) > 1:
        cells.append(r["governing"]["acceleration"])
    if _has_stops(res):
        cells += [str(r["impacts"]), f"{r['peak_stop_force_N']:.4g}"]
    if _has_vertical(res):
        cells += ([f"{r['peak_vertical_acceleration_g']:.3f}", f"{r['min_normal_force_ratio']:.3f}",
                   "no" if not r["lift_off"] else f"{r['t_lift_off_s']:.4g}"] if "lift_off" in r else ["-"] * 3)
    return cells


def _show_checks(res: dict) -> None:
    """What follows the table of either kind of motion: the design checks, the verdict, scaling,
    overrides, the adjustment and the files written."""
    checks, notes = design_checks_table(res["design_checks"])
    console.print(checks)
    for n in notes:
        console.print(f"  {n}", highlight=False)
    console.print(f"design (from {res['design_source']}) {verdict_of(res)}: suite {res['criterion']} "
                  f"{res['suite_value_g']:.4f} g"
                  + (f" (case {res['governing_case']})" if len(res["cases"]) > 1 else "")
                  + f" against {res['limit_g']:.4f} g "
                  f"(headroom {res['headroom_pct']:.1f} %)", highlight=False)
    show_scaling(res)
    for o in res["overridden"]:
        console.print(f"  overridden: {o}", highlight=False)
    if res["missing"]:
        console.print(f"  missing records: {', '.join(res['missing'])}", highlight=False)
    adj = res.get("adjust")
    if adj:
        if not adj["needed"]:
            console.print(f"  --adjust: not needed; headroom {res['headroom_g']:.4f} g", highlight=False)
        elif adj["beta"] is None:
            console.print(f"  --adjust: [red]no beta passes[/red]: {adj['reason']}")
        else:
            console.print(
                f"  --adjust: beta {res['beta']:.4g} -> [bold]{adj['beta']:.4g}[/bold], suite "
                f"{adj['suite_value_g']:.4f} g; costs {fmt(adj['mean_displacement_increase_pct'], '.1f')} % mean "
                f"/ {fmt(adj['max_displacement_increase_pct'], '.1f')} % max peak displacement", highlight=False)
    show_platform_spectrum(res)
    for key in ("design_file", "csv", "spectrum_csv"):
        if key in res:
            console.print(f"  wrote {res[key]}", highlight=False)
    if "figures" in res:
        console.print(f"  wrote {len(res['figures'])} figures", highlight=False)


#: frequencies [Hz] of the platform-spectrum summary table (the equipment's 1-33 Hz)
_SPECTRUM_HZ = (1.0, 2.0, 5.0, 10.0, 20.0, 33.0)


def show_platform_spectrum(res: dict) -> None:
    """The suite's platform SA at a few frequencies, the required spectrum and the ratio."""
    ps = res.get("platform_spectrum")
    if ps is None:
        return
    import numpy as np

    f = 1.0 / np.asarray(ps["periods_s"])
    t = Table(title=f"platform spectrum SA \\[g], damping {ps['damping']:g}")
    for col in ("f \\[Hz]", "ARI mean", "ARI max", "IRM mean", "IRM max",
                *(["required", "ratio"] if "required_spectrum" in ps else [])):
        t.add_column(col, justify="right")
    for hz in _SPECTRUM_HZ:
        if not f.min() <= hz <= f.max():
            continue
        k = int(np.argmin(np.abs(np.log(f / hz))))
        cells = [f"{f[k]:.3g}", *(f"{ps[key][k]:.3f}" for key in ("mean_ari_sa_g", "max_ari_sa_g",
                                                                  "mean_irm_sa_g", "max_irm_sa_g"))]
        if "required_spectrum" in ps:
            cells += [fmt(ps["required_spectrum"]["sa_g"][k], ".3f"), fmt(ps["spectrum_ratio"][k], ".3f")]
        t.add_row(*cells)
    console.print(t)
    if "required_spectrum" in ps:
        where = ("" if ps["spectrum_ratio_max"] is None
                 else f" at {ps['frequency_of_ratio_max_hz']:.3g} Hz")
        console.print(f"  platform spectrum: {ps['demand']} / {ps['required_spectrum']['description']}: "
                      f"max {fmt(ps['spectrum_ratio_max'], '.3f')}{where}", highlight=False)


def show_scaling(res: dict) -> None:
    """Scale factors, the suite-mean / target ratio at its minimum, the secant periods."""
    sc = res.get("scaling")
    if sc is not None:
        t = Table(title=f"scaling ({sc['method']}), band {sc['band_s'][0]:g}-{sc['band_s'][1]:g} s")
        t.add_column("pair (RotD100)" if res.get("bidirectional") else "record")
        t.add_column("scale factor", justify="right")
        for rid, f in sc["factors"].items():
            t.add_row(rid, f"{f:.4f}", style="bold red" if f > sc["max_scale"] else None)
        console.print(t)
        console.print(f"  target: {sc['target']}, damping {sc['damping']:g}; suite-mean / target "
                      f"spectrum over the band: minimum {sc['min_mean_ratio']:.3f}", highlight=False)
    for s in res["secant_periods"]:
        console.print(f"  secant period {s['T_s']:.3f} s at D = {s['design_displacement_m']:.4f} m "
                      f"({s['from']})", highlight=False)


def register(app: typer.Typer) -> None:
    """Add ``verify`` to the main app."""
    app.command("verify")(command_boundary(verify_command))
