"""``srbdesign verify`` on record pairs (issue 12): ``--records A+B``, ``--bidirectional``,
``--angle`` / ``--angles``, ``--bearing-y``. Parses, calls :func:`srbdesign.design.bidirectional.verify_pairs`,
prints; the pass rule is on the resultant peak acceleration."""

from __future__ import annotations

from pathlib import Path

from rich.table import Table

from srbdesign.cli.common import console, parse_option
from srbdesign.cli.motions import refuse_unused_text_options
from srbdesign.cli.verify import (
    finish_verify, fmt, platform_figures, progress_bar, scaling_figure, show_platform_spectrum,
    show_scaling, verdict_of, write_csv, write_spectrum_csv,
)
from srbdesign.errors import InputError

def verify_pairs_command(specs, design, overridden, notes, source, *, records_dir: Path | None,
                         bidirectional: bool, scale_pga: float | None, angle: float | None,
                         angles: str | None, bearing_y: str | None, tolerance: float,
                         criterion: str, csv_path: Path | None, plot: Path | None, force: bool,
                         as_json: bool, motions: dict, text_options=None,
                         text_given: tuple[str, ...] = (), spectra: dict | None = None,
                         spectrum_csv: Path | None = None) -> None:
    """``motions``: the target-spectrum scaling options of
    :func:`srbdesign.design.motions.prepare_pairs` (one factor per pair on RotD100);
    ``text_options``: how column text components are read (``text_given``: the flags typed);
    ``spectra``: the platform-spectrum keyword arguments of ``verify_pairs`` (``spectrum_csv``:
    where their table goes)."""
    from srbdesign.design.bidirectional import PAIR_CSV_COLUMNS, orientations_deg, verify_pairs
    from srbdesign.design.motions import prepare_pairs
    from srbdesign.io.pairs import resolve_pairs

    if angle is not None and angles is not None:
        raise InputError("--angle / --angles: give one orientation or a sweep, not both")
    angles_deg, sweep = orientations_deg(parse_option("angle", angle), parse_option("angles", angles))
    y_options = parse_option("bearing_y", bearing_y)
    ps = resolve_pairs(specs, records_dir, bidirectional=bidirectional, scale_pga=scale_pga,
                       text_options=text_options)
    refuse_unused_text_options(text_given, [r for p in ps.pairs for r in (p.first, p.second)])
    prepared = prepare_pairs(ps.pairs, **motions)
    progress_cb, finish = progress_bar(len(prepared.pairs), as_json)
    try:
        result, worst = verify_pairs(design, prepared.pairs, angles_deg=angles_deg, sweep=sweep,
                                     bearing_y=y_options, tolerance=tolerance, criterion=criterion,
                                     keep_histories=plot is not None, progress=progress_cb,
                                     warnings=list(notes) + ps.warnings + list(prepared.warnings),
                                     design_source=source, overridden=tuple(overridden),
                                     scaling=prepared.scaling, **(spectra or {}))
    finally:
        finish()
    doc = result.to_dict()
    if csv_path is not None:
        write_csv(csv_path, doc["records"], PAIR_CSV_COLUMNS, "record pair")
        doc["csv"] = str(csv_path)
    if spectrum_csv is not None:
        write_spectrum_csv(spectrum_csv, doc)
        doc["spectrum_csv"] = str(spectrum_csv)
    if plot is not None:
        from srbdesign.report.pair_figures import pair_figures

        doc["figures"] = scaling_figure(result.scaling, plot, force) + platform_figures(doc, plot, force)
        doc["figures"] += [str(p) for pid, check in worst.items()
                           for p in pair_figures(plot, pid, check, result.target_g, result.limit_g, force=force)]
    finish_verify(doc, as_json, _show, result.final_passed)


def _show(res: dict) -> None:
    t = Table(title=f"bidirectional verification: beta = {res['beta']:.4g}, target "
                    f"{res['target_g']:.4g} g (pass <= {res['limit_g']:.4g} g on the resultant)")
    for col in ("pair", "angle \\[deg]", "ARI acc \\[g]", "ARI disp \\[m]", "IRM acc \\[g]",
                "IRM disp \\[m]", "R_a \\[%]", "R_d \\[%]", "x / y acc \\[g]", "pass"):
        t.add_column(col, justify="right")
    for r in res["records"]:
        lx, ly = r["layers"]["x"], r["layers"]["y"]
        t.add_row(r["id"], f"{r['angle_deg']:g}", f"{r['peak_resultant_acceleration_g']:.4f}",
                  f"{r['peak_resultant_displacement_m']:.4f}", f"{r['irm_peak_resultant_acceleration_g']:.4f}",
                  f"{r['irm_peak_resultant_displacement_m']:.4f}", fmt(r["R_a_pct"], ".1f"),
                  fmt(r["R_d_pct"], ".1f"),
                  f"{lx['peak_acceleration_g']:.4f} / {ly['peak_acceleration_g']:.4f}",
                  "yes" if r["passed"] else "FAIL", style=None if r["passed"] else "bold red")
    console.print(t)
    console.print(f"design (from {res['design_source']}) {verdict_of(res)}: suite {res['criterion']} "
                  f"{res['suite_value_g']:.4f} g against {res['limit_g']:.4f} g "
                  f"(headroom {res['headroom_pct']:.1f} %; angles "
                  f"{', '.join(f'{a:g}' for a in res['angles_deg'])} deg)", highlight=False)
    show_scaling(res)
    show_platform_spectrum(res)
    for o in res["overridden"]:
        console.print(f"  overridden: {o}", highlight=False)
    for o in res["bearing_y"]["overridden"]:
        console.print(f"  overridden in the y layer (--bearing-y): {o}", highlight=False)
    for key in ("csv", "spectrum_csv"):
        if key in res:
            console.print(f"  wrote {res[key]}", highlight=False)
    if "figures" in res:
        console.print(f"  wrote {len(res['figures'])} figures", highlight=False)
