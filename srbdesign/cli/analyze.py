"""``srbdesign analyze harmonic|record``: one response-history analysis of one bearing."""

# No ``from __future__ import annotations``: the typer signatures below are evaluated once, at
# import, rather than as strings (compiled and evaluated again each time typer reads the
# command's parameters: ~5 ms a command, docs/performance.md, seventh pass).

from collections.abc import Iterator, MutableMapping
from pathlib import Path
from typing import Annotated, Any, Optional

import typer
from typer.core import TyperGroup

from srbdesign.cli.common import (
    ArcRadiusOpt,
    ArcRangeOpt,
    BetaOpt,
    FrictionModelOpt,
    FrictionOpt,
    FrictionRatioOpt,
    FrictionStiffnessOpt,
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
    VerticalFileOpt,
    VerticalScaleOpt,
    command_boundary,
    console,
    option,
    parse_option,
    print_json,
    print_warnings,
)
from srbdesign.cli.platform_options import (
    DampingOpt,
    NPeriodsOpt,
    PlatformSpectrumOpt,
    SubdivideOpt,
    TMaxOpt,
    TMinOpt,
)
from srbdesign.units import G

#: srbdesign.core.excitation.DEFAULT_SAMPLES_PER_CYCLE, repeated here so that ``-h`` loads no
#: numpy (tests/cli/test_startup.py holds the two equal).
DEFAULT_SAMPLES_PER_CYCLE = 800

#: the group's commands, registered here and built one at a time: ``analyze harmonic`` builds
#: no ``record`` (typer builds every command of a group it makes: ~7 ms of CPU for ``record``'s
#: 30 options); ``analyze -h`` builds both, and lists them as typer does
#: (tests/cli/test_startup.py compares it with the group built the eager way)
analyze_commands = typer.Typer(rich_markup_mode=None)


def _holder_stub() -> None:
    """Stand-in root of the app a command is built under."""


class _Subcommands(MutableMapping[str, Any]):
    """The commands of ``analyze``: names known at once, each built on first lookup."""

    def __init__(self) -> None:
        self.built: dict[str, Any] = {}

    def __getitem__(self, name: str) -> Any:
        if name not in self.built:
            info = next((i for i in analyze_commands.registered_commands if i.name == name), None)
            if info is None:
                raise KeyError(name)
            holder = typer.Typer(add_completion=False, rich_markup_mode=None)
            holder.callback()(_holder_stub)  # a group, so the command is built as a sub-command
            holder.registered_commands.append(info)
            self.built[name] = typer.main.get_group(holder).commands[name]
        return self.built[name]

    def __setitem__(self, name: str, command: Any) -> None:
        self.built[name] = command

    def __delitem__(self, name: str) -> None:
        del self.built[name]

    def __iter__(self) -> Iterator[str]:
        yield from (i.name for i in analyze_commands.registered_commands if i.name)

    def __len__(self) -> int:
        return len(analyze_commands.registered_commands)


class _LazyAnalyze(TyperGroup):
    """The ``analyze`` group with its commands built on demand (:class:`_Subcommands`)."""

    def __init__(self, **kwargs: Any) -> None:
        super().__init__(**kwargs)
        self.commands = _Subcommands()


analyze_app = typer.Typer(rich_markup_mode=None, help="Analyse one bearing under eq (16) harmonic excitation or a record.",
                          no_args_is_help=True, cls=_LazyAnalyze)


def _report(doc: dict, response, as_json: bool, history: Path | None) -> None:
    excitation_info = doc["excitation"]
    if history is not None:
        _write_history(response, history)
        doc["history_csv"] = str(history)
    print_warnings(doc["warnings"])
    if as_json:
        print_json(doc)
        return
    table = Table(title=f"{doc['bearing']['model']} under {excitation_info['kind']}", show_header=False)
    table.add_column("quantity")
    table.add_column("value", justify="right")
    table.add_row("peak |x_u'' + x_g''| \\[g]", f"{doc['peak_acceleration_g']:.5f}")
    table.add_row("peak |x_u| \\[m]", f"{doc['peak_displacement_m']:.5f}")
    table.add_row("left the arc range (peak |x_u| > d)", "yes" if doc["left_arc_range"] else "no")
    table.add_row("residual x_u at the end \\[m]", f"{doc['residual_displacement_m']:.5f}")
    table.add_row("eq (10) constant acceleration \\[g]", f"{doc['bearing']['constant_acceleration_g']:.5f}")
    ev = doc["events"]
    table.add_row("events", ", ".join(f"{k} {v}" for k, v in ev.items()))
    e = doc["energy_J"]
    table.add_row("input work / friction \\[J]", f"{e['input']:.4g} / {e['friction']:.4g}")
    if "impacts" in doc:  # end stops
        table.add_row("impacts on the stops", str(doc["impacts"]))
        table.add_row("peak impact velocity \\[m/s]", f"{doc['peak_impact_velocity_mps']:.4g}")
        table.add_row("peak stop force \\[N]", f"{doc['peak_stop_force_N']:.4g}")
        table.add_row("work on the stops \\[J]", f"{doc['stop_energy_J']:.4g}")
    ps = doc.get("platform_spectrum")
    if ps is not None:
        k = max(range(len(ps["periods_s"])), key=lambda i: ps["ari_sa_g"][i])
        table.add_row(f"platform spectrum: peak SA \\[g] (damping {ps['damping']:g})",
                      f"{ps['ari_sa_g'][k]:.4f} at {1.0 / ps['periods_s'][k]:.3g} Hz (beta = 0: "
                      f"{max(ps['irm_sa_g']):.4f})")
    console.print(table)
    b = doc["bearing"]
    console.print(
        f"m = {b['m_kg']:g} kg, theta_u = {b['theta_u_deg']:g} deg, theta_l = {b['theta_l_deg']:g} deg, "
        f"F_D = {b['F_D_N']:.4g} N (mu* = {b['mu_star']:.4f}), R = {b['arc_radius_m']:g} m, "
        f"d = {b['arc_range_m']:.5g} m, R_m = {b['R_m']:g}, beta = {b['beta']:g}",
        highlight=False,
    )
    if history is not None:
        console.print(f"histories written to {history}")


def _write_history(response, path: Path) -> None:
    import numpy as np

    from srbdesign.io.files import MARKER, atomic_open, guard_output

    note = guard_output(path, force=True)  # checked (without force) before the run
    cols = [response.t, response.x, response.v, response.a_abs / G]
    names = "t_s,x_u_m,v_mps,a_abs_g"
    if response.bearing.stop is not None:  # the contact force of the end stops
        cols.append(response.stop_force)
        names += ",stop_force_N"
    data = np.column_stack(cols)
    with atomic_open(path) as fh:
        np.savetxt(fh, data, delimiter=",", fmt="%.10g", comments="",
                   header=f"# {MARKER}: response history (times repeat at events with a jump)\n"
                          + names)
    if note:
        print_warnings([note])


def _check_history(path: Path | None) -> None:
    """Refuse, before computing, to overwrite a file srbdesign did not write."""
    if path is not None:
        from srbdesign.io.files import guard_output

        guard_output(path)


HistoryOpt = Annotated[Optional[Path], typer.Option("--history", help="Write t, x_u, velocity, absolute acceleration to this CSV.")]
# the flags declared here as analyze has them (common.option)
AmplitudeOpt = Annotated[float, option("amplitude", required=True)]
PeriodOpt = Annotated[float, option("period", required=True)]
RampTimeOpt = Annotated[Optional[float], option("ramp_time")]
DurationOpt = Annotated[Optional[float], option("duration")]
SamplesPerCycleOpt = Annotated[int, option("samples_per_cycle", show_default=True)]
ScalePgaOpt = Annotated[Optional[float], option("scale_pga")]


@analyze_commands.command("harmonic")
@command_boundary
def harmonic(
    amplitude: AmplitudeOpt,
    period: PeriodOpt,
    ramp_time: RampTimeOpt = None,
    duration: DurationOpt = None,
    samples_per_cycle: SamplesPerCycleOpt = DEFAULT_SAMPLES_PER_CYCLE,
    sampled: Annotated[bool, typer.Option("--sampled", help="Integrate the sine's piecewise-linear samples instead of the sine itself (closed form, the default).")] = False,
    mass: MassOpt = None, theta_u: ThetaUOpt = None, theta_l: ThetaLOpt = None,
    friction: FrictionOpt = None, friction_ratio: FrictionRatioOpt = None,
    arc_radius: ArcRadiusOpt = None, arc_range: ArcRangeOpt = None,
    roller_mass_ratio: RollerMassOpt = None, beta: BetaOpt = None,
    stop: StopOpt = None, stop_stiffness: StopStiffnessOpt = None,
    stop_restitution: StopRestitutionOpt = None, stop_damping: StopDampingOpt = None,
    stop_rating: StopRatingOpt = None,
    friction_stiffness: FrictionStiffnessOpt = None,
    history: HistoryOpt = None,
    as_json: JsonOpt = False,
) -> None:
    """Eq (16) harmonic ramp. Bearing defaults: the paper's Table 1 SRB (srbdesign.options.TABLE1_OPTIONS)."""
    from srbdesign.core.excitation import Harmonic
    from srbdesign.design.analysis import analyze, bearing_from_options, harmonic_info

    for name, value in (("amplitude", amplitude), ("period", period), ("ramp_time", ramp_time),
                        ("duration", duration), ("samples_per_cycle", samples_per_cycle)):
        parse_option(name, value)
    _check_history(history)
    bearing = bearing_from_options(dict(
        mass=mass, theta_u=theta_u, theta_l=theta_l, friction=friction, friction_ratio=friction_ratio,
        arc_radius=arc_radius, arc_range=arc_range, roller_mass_ratio=roller_mass_ratio, beta=beta,
        stop=stop, stop_stiffness=stop_stiffness, stop_restitution=stop_restitution,
        stop_damping=stop_damping, stop_rating=stop_rating, friction_stiffness=friction_stiffness))
    exc = Harmonic(amplitude * G, period, ramp_time, duration, samples_per_cycle, exact=not sampled)
    doc, r = analyze(bearing, exc, harmonic_info(exc), store_history=history is not None)
    _report(doc, r, as_json, history)


@analyze_commands.command("record")
@command_boundary
def record(
    spec: Annotated[str, typer.Argument(metavar="FILE-OR-ID", help="A record file (AT2/YAML) or a catalog ID such as FF-7.")],
    records_dir: RecordsDirOpt = None,
    scale_pga: ScalePgaOpt = None,
    mass: MassOpt = None, theta_u: ThetaUOpt = None, theta_l: ThetaLOpt = None,
    friction: FrictionOpt = None, friction_ratio: FrictionRatioOpt = None,
    arc_radius: ArcRadiusOpt = None, arc_range: ArcRangeOpt = None,
    roller_mass_ratio: RollerMassOpt = None, beta: BetaOpt = None,
    stop: StopOpt = None, stop_stiffness: StopStiffnessOpt = None,
    stop_restitution: StopRestitutionOpt = None, stop_damping: StopDampingOpt = None,
    stop_rating: StopRatingOpt = None,
    friction_model: FrictionModelOpt = None,
    vertical: VerticalFileOpt = None, vertical_scale: VerticalScaleOpt = None,
    friction_stiffness: FrictionStiffnessOpt = None,
    history: HistoryOpt = None,
    platform_spectrum: PlatformSpectrumOpt = False, damping: DampingOpt = None,
    t_min: TMinOpt = None, t_max: TMaxOpt = None, n_periods: NPeriodsOpt = None,
    subdivide: SubdivideOpt = None,
    as_json: JsonOpt = False,
) -> None:
    """A ground-motion record, piecewise linear between samples. Bearing defaults: Table 1 SRB.
    With --platform-spectrum: the spectra of the transmitted acceleration of this bearing
    (ari_*) and of the same bearing with beta = 0 (irm_*)."""
    from srbdesign.cli.platform_options import spectrum_options
    from srbdesign.design.analysis import analyze, bearing_from_options, excitation_info
    from srbdesign.io.lookup import resolve_record

    spectra, _ = spectrum_options(platform_spectrum, damping, t_min, t_max, n_periods, subdivide=subdivide)
    _check_history(history)
    rec = resolve_record(spec, records_dir, scale_pga=scale_pga)
    print_warnings(rec.warnings)
    if vertical is not None or vertical_scale is not None:
        from srbdesign.design.vertical_rows import record_with_vertical

        rec, notes = record_with_vertical(rec, parse_option("vertical", vertical), records_dir,
                                          parse_option("vertical_scale", vertical_scale))
        print_warnings(notes)
    bearing = bearing_from_options(dict(
        mass=mass, theta_u=theta_u, theta_l=theta_l, friction=friction, friction_ratio=friction_ratio,
        arc_radius=arc_radius, arc_range=arc_range, roller_mass_ratio=roller_mass_ratio, beta=beta,
        stop=stop, stop_stiffness=stop_stiffness, stop_restitution=stop_restitution,
        stop_damping=stop_damping, stop_rating=stop_rating,
        friction_model=parse_option("friction_model", friction_model), friction_stiffness=friction_stiffness))
    from srbdesign.design.vertical_rows import record_excitation

    exc = record_excitation(rec)
    doc, r = analyze(bearing, exc, {**excitation_info(rec), "path": rec.path}, store_history=history is not None,
                     platform_spectrum=spectra)
    if rec.vertical is not None:
        from srbdesign.design.vertical_rows import with_vertical_keys

        with_vertical_keys(doc, rec.vertical)
    _report(doc, r, as_json, history)
