"""``srbdesign records``: list the paper's catalog, show a record, compute response spectra.

Thin: parse options, call :mod:`srbdesign.io` and :mod:`srbdesign.core.spectrum`, print.
Warnings go to stderr in yellow; errors are ``Error: ...`` on stderr with exit code 1.
"""

from __future__ import annotations

from pathlib import Path
from typing import TYPE_CHECKING, Annotated, Any, Optional

import typer

from srbdesign.cli.common import (  # rich, imported when a table is drawn
    ForceOpt,
    JsonOpt,
    RecordsDirOpt,
    Table,
    Text,
    command_boundary,
    console,
    err_console,
    option,
    print_json,
)
from srbdesign.cli.platform_options import DAMPING_HELP, N_PERIODS_HELP, T_MAX_HELP, T_MIN_HELP
from srbdesign.units import G

if TYPE_CHECKING:
    import numpy as np
    from rich.text import Text as RichText

    from srbdesign.cli.plain_tables import TableSpec

records_app = typer.Typer(
    rich_markup_mode=None,
    help="Ground-motion records: the paper's 66-record catalog (Tables 2 and 3), PEER AT2 and "
    "YAML files, response spectra (Figure 19).",
    no_args_is_help=True,
)

ScaleOpt = Annotated[Optional[float], option("scale_pga")]


def _t(value: object) -> RichText:
    """A table cell or header as plain text (no rich markup: '[g]' stays '[g]')."""
    return Text(str(value))


def _warn(messages: list[str] | tuple[str, ...]) -> None:
    for message in messages:
        err_console.print(Text(f"Warning: {message}", style="yellow"), soft_wrap=True)


@records_app.command("list")
@command_boundary
def list_records(records_dir: RecordsDirOpt = None, json: JsonOpt = False) -> None:
    """The catalog of the paper's Tables 2 and 3 with each record's availability."""
    from srbdesign.io import lookup as rec
    from srbdesign.io.catalog import PEER_SOURCE

    directory = rec.records_dir(records_dir)
    rows: list[dict[str, Any]] = []
    available = rec.catalog_availability(directory)
    for entry, path in available:
        rows.append(
            {
                "id": entry.id,
                "set": entry.set,
                "earthquake": entry.earthquake,
                "year": entry.year,
                "station": entry.station,
                "component": entry.component,
                "table_pga_g": entry.pga_g,
                "table_pgv_mps": entry.pgv_mps,
                "peer_file": entry.peer_file,
                "source": entry.source.name,
                "available": path is not None,
                "file": None if path is None else str(path),
            }
        )
    n_ok = sum(r["available"] for r in rows)
    if json:
        print_json(
            {"records_dir": str(directory), "available": n_ok, "total": len(rows), "records": rows}
        )
        return
    table = Table(title=_t(f"Paper records (Tables 2 and 3) in {directory}"))
    for col, justify in (
        ("ID", "left"),
        ("Earthquake", "left"),
        ("Year", "right"),
        ("Station", "left"),
        ("Comp", "left"),
        ("PGA [g]", "right"),
        ("PGV [m/s]", "right"),
        ("File", "left"),
    ):
        table.add_column(_t(col), justify=justify, overflow="fold" if col == "File" else "ellipsis")
    for r in rows:
        if r["available"]:
            status = Text(Path(r["file"]).name, style="green")
        else:
            where = r["peer_file"] or (r["source"] if r["source"] != PEER_SOURCE else None)
            status = Text(f"missing ({where})" if where else "missing", style="red")
        table.add_row(
            *map(_t, (r["id"], r["earthquake"], r["year"], r["station"], r["component"])),
            _t(f"{r['table_pga_g']:.3f}"),
            _t(f"{r['table_pgv_mps']:.3f}"),
            status,
        )
    console.print(table)
    missing = [entry for entry, path in available if path is None]
    advice = f" Missing files: {rec.download_advice(missing, directory)}." if missing else ""
    console.print(f"{n_ok} of {len(rows)} records available in {directory}.{advice}", markup=False)


def _record_summary(record: Any) -> dict[str, Any]:
    meta = dict(record.metadata)
    return {
        "name": record.name,
        "path": record.path,
        "npts": record.npts,
        "dt_s": record.dt_s,
        "duration_s": record.duration,
        "pga_g": record.pga_g,
        "pga_mps2": record.pga_g * G,
        "pgv_mps": record.pgv_mps,
        "table_pga_g": meta.get("table_pga_g"),
        "table_pgv_mps": meta.get("table_pgv_mps"),
        "scale_factor": meta.get("scale_factor", 1.0),
        "metadata": meta,
        "warnings": list(record.warnings),
    }


@records_app.command("show")
@command_boundary
def show(
    spec: Annotated[str, typer.Argument(help="A record ID (FF-7), a file (.AT2, .yaml) or a glob.")],
    records_dir: RecordsDirOpt = None,
    json: JsonOpt = False,
    plot: Annotated[
        Optional[Path], typer.Option("--plot", help="Write acceleration and velocity to a PNG.")
    ] = None,
    scale_pga: ScaleOpt = None,
    force: ForceOpt = False,
) -> None:
    """One record: metadata, NPTS, DT, computed PGA and PGV."""
    from srbdesign.io.lookup import resolve_record

    record = resolve_record(spec, records_dir=records_dir, scale_pga=scale_pga)
    _warn(record.warnings)
    if plot is not None:
        from srbdesign.report.record_figures import plot_record

        plot_record(record.name, record.time, record.acceleration_g, record.velocity_mps, plot, force=force)
    summary = _record_summary(record)
    if json:
        print_json(summary)
        return
    table = Table(title=_t(f"Record {record.name}"), show_header=False)
    table.add_column("field")
    table.add_column("value")
    meta = record.metadata
    for key in ("earthquake", "year", "station", "component", "set", "header", "source", "format"):
        if key in meta:
            table.add_row(*map(_t, (key, str(meta[key]))))
    table.add_row(*map(_t, ("file", str(record.path))))
    table.add_row(*map(_t, ("NPTS", str(record.npts))))
    table.add_row(*map(_t, ("DT [s]", f"{record.dt_s:g}")))
    table.add_row(*map(_t, ("duration [s]", f"{record.duration:.2f}")))
    table.add_row(*map(_t, ("PGA [g]", f"{record.pga_g:.4f}")))
    table.add_row(*map(_t, ("PGV [m/s]", f"{record.pgv_mps:.3f}")))
    if "table_pga_g" in meta:
        table.add_row(*map(_t, (f"{meta.get('table', 'table')} PGA [g]", f"{meta['table_pga_g']:.3f}")))
        table.add_row(*map(_t, (f"{meta.get('table', 'table')} PGV [m/s]", f"{meta['table_pgv_mps']:.3f}")))
    if "scale_factor" in meta:
        table.add_row(*map(_t, ("scale factor", f"{meta['scale_factor']:.4f}")))
    console.print(table)
    if plot is not None:
        console.print(f"plot written to {plot}", markup=False)


_REPORT_PERIODS = (0.2, 0.5, 1.0, 2.0, 3.0)


@records_app.command("spectrum")
@command_boundary
def spectrum(
    specs: Annotated[
        list[str], typer.Argument(help="IDs, sets (far-field, near-fault, all), files or globs.")
    ],
    # the defaults are in the help texts (as of the platform spectrum's, which are None)
    damping: Annotated[float, typer.Option("--damping", help=DAMPING_HELP, show_default=False)] = 0.05,
    t_min: Annotated[float, typer.Option("--t-min", help=T_MIN_HELP, show_default=False)] = 0.01,
    t_max: Annotated[float, typer.Option("--t-max", help=T_MAX_HELP, show_default=False)] = 5.0,
    n_periods: Annotated[int, typer.Option("--n-periods", help=N_PERIODS_HELP, show_default=False)] = 100,
    records_dir: RecordsDirOpt = None,
    json: JsonOpt = False,
    plot: Annotated[
        Optional[Path], typer.Option("--plot", help="Write the spectra to a PNG (Figure 19).")
    ] = None,
    scale_pga: ScaleOpt = None,
    force: ForceOpt = False,
) -> None:
    """Pseudo-acceleration response spectra PSA and the absolute-acceleration ordinate SA
    (peak |u'' + a_g|) (exact piecewise-linear, Nigam-Jennings)."""
    from srbdesign.io.lookup import resolve_records

    periods = _spectrum_periods(damping, t_min, t_max, n_periods)
    result = resolve_records(specs, records_dir=records_dir, scale_pga=scale_pga)
    _warn(result.warnings)
    spectra = _spectra(result.records, periods, damping, n_periods)
    if plot is not None:
        from srbdesign.report.record_figures import plot_spectra

        plot_spectra(periods, [(r.name, psa) for r, psa, *_ in spectra], plot, damping, force=force)
    if json:
        print_json(
            {
                "damping": damping,
                "periods_s": periods,
                "records": [
                    {
                        "name": r.name,
                        "pga_g": r.pga_g,
                        "psa_g": psa,
                        "sd_m": sd,
                        "sa_g": sa,
                        "scale_factor": r.metadata.get("scale_factor", 1.0),
                    }
                    for r, psa, sd, sa in spectra
                ],
                "missing": result.missing,
                "warnings": result.warnings,
            }
        )
        return
    console.print(_spectrum_table(periods, spectra, damping))
    if plot is not None:
        console.print(f"plot written to {plot}", markup=False)


def _spectrum_periods(damping: float, t_min: float, t_max: float, n_periods: int) -> np.ndarray:
    """The log-spaced periods [s] of the spectra, after checking the options."""
    from srbdesign.budgets import check_samples
    from srbdesign.core.spectrum import default_periods
    from srbdesign.errors import ParameterError

    if not 0.0 <= damping < 1.0:
        raise ParameterError("--damping", damping, "a ratio of critical damping in [0, 1)")
    if not (t_min > 0 and t_max > t_min and n_periods >= 2):
        raise ParameterError(
            "--t-min/--t-max/--n-periods", (t_min, t_max, n_periods), "0 < t-min < t-max, n >= 2"
        )
    # each period keeps sd, psv, psa, sa and its histories' peaks: refuse before allocating
    check_samples(n_periods, f"--n-periods {n_periods}", arrays=8)
    return default_periods(t_min, t_max, n_periods)


def _spectra(records: list, periods: np.ndarray, damping: float, n_periods: int) -> list[tuple]:
    """(record, PSA [g], SD [m], SA [g]) of each record at the periods [s]."""
    from srbdesign.budgets import STEPS
    from srbdesign.core.spectrum import response_spectrum

    STEPS.check(n_periods * sum(r.npts for r in records),
                f"--n-periods {n_periods} oscillators on {len(records)} record(s)")
    spectra = []
    for record in records:
        s = response_spectrum(record.acceleration_mps2, record.dt_s, periods, damping)
        spectra.append((record, s.psa / G, s.sd, s.sa / G))
    return spectra


def _spectrum_table(periods: np.ndarray, spectra: list[tuple], damping: float) -> TableSpec:
    """The table of ``records spectrum``: each record's peak PSA [g] and PSA at a few periods [s]."""
    import numpy as np

    table = Table(title=_t(f"Pseudo-acceleration spectra [g], damping {damping:g}"))
    table.add_column("Record")
    table.add_column(_t("PGA [g]"), justify="right")
    table.add_column(_t("peak PSA [g]"), justify="right")
    table.add_column(_t("SA there [g]"), justify="right")
    table.add_column(_t("at T [s]"), justify="right")
    shown = [t for t in _REPORT_PERIODS if periods[0] <= t <= periods[-1]]
    for t in shown:
        table.add_column(f"T={t:g} s", justify="right")
    for record, psa, _, sa in spectra:
        k = int(np.argmax(psa))
        cells = [f"{np.interp(np.log(t), np.log(periods), psa):.3f}" for t in shown]
        table.add_row(
            *map(_t, (record.name, f"{record.pga_g:.3f}", f"{psa[k]:.3f}", f"{sa[k]:.3f}", f"{periods[k]:.3f}", *cells))
        )
    return table
