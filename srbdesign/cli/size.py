"""``srbdesign size``: the Section 4 sizing procedure (eq 10, beta search, eq 19)."""

# No ``from __future__ import annotations``: the typer signatures below are evaluated once, at
# import, rather than as strings (compiled and evaluated again each time typer reads the
# command's parameters: ~5 ms a command, docs/performance.md, seventh pass).

from pathlib import Path
from typing import Annotated, Optional

import typer

from srbdesign.cli.common import (
    DESIGN_OUT_HELP,
    ArcRadiusOpt,
    ArcRangeOpt,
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
    RollerMassOpt,
    StopDampingOpt,
    StopOpt,
    StopRatingOpt,
    StopRestitutionOpt,
    StopStiffnessOpt,
    Table,  # rich, imported when a table is drawn
    ThetaLOpt,
    ThetaUOpt,
    command_boundary,
    console,
    design_checks_table,
    option,
    parse_option,
    print_json,
    print_warnings,
)
from srbdesign.options import SIZE_DEFAULTS

# the flags of size alone, or declared here as size has them (common.option)
PgaOpt = Annotated[float, option("pga", required=True)]
TargetOpt = Annotated[Optional[float], option(
    "target", show_default="the eq (10) constant when slope and friction are both fixed")]
SrbsOpt = Annotated[Optional[int], option("srbs")]
PeriodOpt = Annotated[Optional[float], option("period", show_default=f"{SIZE_DEFAULTS['period']:g}")]
RampTimeOpt = Annotated[Optional[float], option("ramp_time")]
DurationOpt = Annotated[Optional[float], option("duration")]
SlopeStepOpt = Annotated[Optional[float], option("slope_step")]
BetaTolOpt = Annotated[Optional[float], option("beta_tol")]
BetaMaxOpt = Annotated[Optional[float], option("beta_max")]
GearRadiiOpt = Annotated[Optional[str], option("gear_radii")]
FlywheelMassOpt = Annotated[Optional[float], option("flywheel_mass")]
VerticalFactorOpt = Annotated[Optional[float], option("vertical_factor")]


def size_command(
    pga: PgaOpt,
    target: TargetOpt = None,
    mass: MassOpt = None,
    srbs: SrbsOpt = None,
    theta_u: ThetaUOpt = None, theta_l: ThetaLOpt = None,
    friction: FrictionOpt = None, friction_ratio: FrictionRatioOpt = None,
    arc_radius: ArcRadiusOpt = None, arc_range: ArcRangeOpt = None,
    roller_mass_ratio: RollerMassOpt = None,
    period: PeriodOpt = None,
    ramp_time: RampTimeOpt = None,
    duration: DurationOpt = None,
    slope_step: SlopeStepOpt = None,
    beta_tol: BetaTolOpt = None,
    beta_max: BetaMaxOpt = None,
    gear_radii: GearRadiiOpt = None,
    flywheel_mass: FlywheelMassOpt = None,
    friction_bounds: FrictionBoundsOpt = None,
    inertance_bounds: InertanceBoundsOpt = None,
    capacity: CapacityOpt = None,
    stop: StopOpt = None, stop_stiffness: StopStiffnessOpt = None,
    stop_restitution: StopRestitutionOpt = None, stop_damping: StopDampingOpt = None,
    stop_rating: StopRatingOpt = None,
    friction_model: FrictionModelOpt = None,
    vertical_factor: VerticalFactorOpt = None,
    friction_stiffness: FrictionStiffnessOpt = None,
    out: Annotated[Path, typer.Option("--out", help=DESIGN_OUT_HELP)] = Path("design.yaml"),
    no_out: Annotated[bool, typer.Option("--no-out", help="Do not write a design file.")] = False,
    force: ForceOpt = False,
    as_json: JsonOpt = False,
) -> None:
    """Size an ARI-SRB: eq (10) slope and friction, then the largest beta meeting the target
    under eq (16) harmonic excitation with amplitude = PGA demand (Section 4)."""
    flags = dict(locals())  # the size options as given (the flags are named as the options)
    from srbdesign.design.sizing import SizeOptions, size_design

    if not no_out:
        from srbdesign.io.files import guard_output  # hashlib, tempfile: only when a file is written

        guard_output(out, force=force, kind="design")  # fail before computing, not after
    opts = SizeOptions.from_options({
        **flags, "gear_radii": parse_option("gear_radii", gear_radii),
        "friction_bounds": parse_option("friction_bounds", friction_bounds),
        "inertance_bounds": parse_option("inertance_bounds", inertance_bounds),
        "friction_model": parse_option("friction_model", friction_model)})
    doc = size_design(opts).to_dict()
    note = None
    if not no_out:
        from srbdesign.design.design_file import write_design  # YAML, only when a file is written

        note = write_design(doc, out, force=force)
        doc["design_file"] = str(out)
    print_warnings(doc["warnings"])
    if note:
        print_warnings([note])
    if as_json:
        print_json(doc)
        return
    show_design(doc)
    if not no_out:
        console.print(f"design written to [bold]{out}[/bold]; next: srbdesign verify --records FF-7 NF-34"
                      + ("" if out == Path("design.yaml") else f" --design {out}"), highlight=False)


def show_design(doc: dict) -> None:
    """Rich summary of a design document."""
    b, e, h = doc["bearing"], doc["eq10"], doc["harmonic_check"]
    t = Table(title="ARI-SRB design (Section 4)", show_header=False)
    t.add_column("step")
    t.add_column("value", justify="right")
    t.add_row("PGA demand / target \\[g]", f"{doc['pga_g']:g} / {doc['target_g']:.4g}")
    t.add_row("mass \\[kg], friction bearings", f"{b['mass_kg']:g}, {b['srbs']}")
    solved = {"slope": "slope solved", "friction": "friction solved", "none": "both fixed"}[e["solved"]]
    t.add_row(f"eq (10) ({solved})", f"theta_u = {doc['theta_u_deg']:.4g} deg, theta_l = {doc['theta_l_deg']:.4g} deg")
    if e["theta_l_exact_deg"] is not None:
        t.add_row("  exact slope before rounding", f"{e['theta_l_exact_deg']:.4f} deg (step {e['slope_step_deg']:g})")
    t.add_row("  friction F_D per SRB / total \\[N]", f"{doc['F_D_N']:.4g} / {doc['F_D_total_N']:.4g} (mu* = {doc['mu_star']:.4f})")
    t.add_row("  constant acceleration achieved \\[g]", f"{doc['constant_acceleration_g']:.5f}")
    t.add_row("  recentring by the slope alone",
              f"{'yes' if e['recentres'] else 'no'} (g theta/2 = {e['slope_share_g']:.4f} g vs F_D/m = {e['friction_share_g']:.4f} g)")
    t.add_row("arc range R / d \\[m]", f"{b['arc_radius_m']:g} / {b['arc_range_m']:.5g}")
    t.add_row("roller mass ratio R_m", f"{b['roller_mass_ratio']:g}")
    t.add_row("[bold]inertance ratio beta[/bold]", f"[bold]{doc['beta']:.4f}[/bold] (b = {doc['inertance_kg']:.4g} kg)")
    t.add_row(f"harmonic check A_g = {h['A_g_g']:g} g, T_g = {h['T_g_s']:g} s",
              f"peak {h['peak_acceleration_g']:.5f} g, {h['peak_displacement_m']:.4f} m")
    t.add_row("  ground velocity the sine implies A_g T_g / 2 pi",
              f"{h['ground_velocity_mps']:.3f} m/s (records of higher PGV move further)")
    if b.get("stop_m") is not None:
        t.add_row("  end stops D_s \\[m]", f"{b['stop_m']:.4g} ("
                  + ("stays off them" if h["peak_displacement_m"] <= b["stop_m"] else "REACHES them") + ")")
    t.add_row("  roller left the arc range", "yes" if h["left_arc_range"] else "NO")
    hw = doc["hardware"]
    if "flywheel_mass_kg" in hw:
        t.add_row("eq (19) flywheel mass for the given gears", f"{hw['flywheel_mass_kg']:.4g} kg (gamma_m = {hw['gamma_m']:.4g})")
    if "gamma_m_needed" in hw:
        t.add_row("eq (19) gear ratio for the given flywheel", f"gamma_m = {hw['gamma_m_needed']:.4g}")
    console.print(t)
    tr = Table(title=f"beta search ({doc['beta_search']['runs']} harmonic runs)")
    for col in ("beta", "case", "peak acc. \\[g]", "peak disp. \\[m]", "meets target"):
        tr.add_column(col, justify="left" if col == "case" else "right")
    for p in doc["beta_search"]["trace"]:
        tr.add_row(f"{p['beta']:.4f}", p["case"], f"{p['peak_acceleration_g']:.5f}",
                   f"{p['peak_displacement_m']:.4f}", "yes" if p["feasible"] else "no")
    console.print(tr)
    show_checks(doc)
    show_vertical_factor(doc)


def show_vertical_factor(doc: dict) -> None:
    """The design under gravity g (1 + f) beside the nominal one (``size --vertical-factor``)."""
    v = doc.get("vertical_factor")
    if v is None:
        return
    t = Table(title=f"under gravity g (1 + f), f = {v['factor']:g} (ASCE 7-16 12.4.2.2; friction "
                    f"{v['friction_model']})")
    t.add_column("value")
    t.add_column("nominal (g)", justify="right")
    t.add_column(f"g (1 + {v['factor']:g})", justify="right")
    t.add_row("eq (10) constant acceleration \\[g]", f"{v['nominal_constant_acceleration_g']:.5f}",
              f"{v['constant_acceleration_g']:.5f}")
    t.add_row(f"harmonic check at beta = {v['design_beta']:.4f} \\[g]",
              f"{doc['harmonic_check']['peak_acceleration_g']:.5f}", f"{v['harmonic_peak_acceleration_g']:.5f}")
    t.add_row("  peak displacement \\[m]", f"{doc['harmonic_check']['peak_displacement_m']:.4f}",
              f"{v['harmonic_peak_displacement_m']:.4f}")
    t.add_row("largest beta meeting the target", f"{doc['beta']:.4f}",
              "none" if v["beta_max"] is None else f"{v['beta_max']:.4f}")
    console.print(t)


def show_checks(doc: dict) -> None:
    """The property cases at the design beta and the "design checks" table of a design document."""
    if "cases" not in doc:
        return
    cs = Table(title=f"property cases at beta = {doc['beta']:.4f}", caption=beta_interval_words(doc))
    for col in ("case", "F_D factor", "b factor", "peak acc. \\[g]", "peak disp. \\[m]", "inerter force \\[N]",
                "governs"):
        cs.add_column(col, justify="left" if col in ("case", "governs") else "right")
    gov = doc["governing"]
    for c in doc["cases"]:
        tags = [k for k, v in gov.items() if v == c["name"]]
        cs.add_row(c["name"], f"{c['friction_factor']:g}", f"{c['inertance_factor']:g}",
                   f"{c['peak_acceleration_g']:.5f}", f"{c['peak_displacement_m']:.4f}",
                   f"{c['peak_inerter_force_N']:.4g}", ", ".join(tags).replace("_", " ") or "-")
    console.print(cs)
    table, notes = design_checks_table(doc["design_checks"])
    console.print(table)
    for n in notes:
        console.print(f"  {n}", highlight=False)


def beta_interval_words(doc: dict) -> str:
    """The feasible betas of a design document in words: "beta up to 0.2937; no capacity given"
    or "beta from 0.1203 (capacity 0.15 m) up to 0.2937 (target 0.1 g)"."""
    lo, hi = doc["beta_interval"]
    if lo is None:
        return f"feasible: beta up to {hi:.4f} (target {doc['target_g']:.4g} g); no capacity given"
    return (f"feasible: beta from {lo:.4f} (capacity {doc['capacity_m']:g} m) up to {hi:.4f} "
            f"(target {doc['target_g']:.4g} g)")


def register(app: typer.Typer) -> None:
    """Add ``size`` to the main app."""
    app.command("size")(command_boundary(size_command))
