"""Figures of ``srbdesign run`` jobs: which figures a job gets, and drawing them."""

from __future__ import annotations

from pathlib import Path

from srbdesign.design.analysis import bearing_from_options
from srbdesign.io.catalog import normalise_id
from srbdesign.units import G

# --- figures -----------------------------------------------------------------------------------

def _model_color(model: str, cmap: str, shade):
    from srbdesign.report import figures as plots

    if model == "SRB":
        return plots.SRB_COLOR
    if model == "IRM-SRB" and cmap == "Reds":
        return plots.IRM_COLOR
    return shade


def figure_specs(p: dict) -> list[tuple]:
    """A job's figures as (relative path, plots function name, args, kwargs): one task each."""
    from srbdesign.report import figures as plots

    rel_dir = Path("figures") / p["name"]
    specs: list[tuple] = []
    doc, plot, study = p["doc"], p["plot"] or {}, p["study"]

    def emit(stem: str, fn, *args, **kw):
        for fmt in p["formats"]:
            specs.append((str(rel_dir / f"{stem}.{fmt}"), fn.__name__, args, kw))

    kind = p["kind"]
    if kind == "size":
        emit("beta_search", plots.plot_beta_trace, f"{study}: beta search of {p['name']} (A_g = "
             f"{doc['pga_g']:g} g, T_g = {doc['harmonic_check']['T_g_s']:g} s)",
             doc["beta_search"]["trace"], doc["target_g"], doc["beta"])
        lp = plot["loops"]
        emit("harmonic_loops", plots.plot_shaded_loops, f"{study}: harmonic check of {p['name']}, last 3 cycles",
             [("IRM-SRB (beta = 0)", *plots_arrays(lp["IRM"]), plots.IRM_COLOR, "-"),
              (f"ARI-SRB (beta = {doc['beta']:.4g})", *plots_arrays(lp["ARI"]), plots.ARI_COLOR, "-")])
    elif kind == "verify":
        emit("peaks", plots.plot_verify_peaks, f"{study}: verification of {p['name']} (beta = {doc['beta']:.4g})",
             doc["records"], doc["target_g"], doc["limit_g"],
             "peak_resultant_acceleration_g" if doc.get("bidirectional") else "peak_acceleration_g")
        from srbdesign.report import pair_figures

        if "platform_spectrum" in doc:
            records = [(r["id"], r["platform_spectrum"]) for r in doc["records"]]
            emit("platform_spectrum", platform_spectrum_figure, doc["platform_spectrum"], records,
                 f"{study}: platform spectra of {p['name']} ({len(records)} records, damping "
                 f"{100 * doc['platform_spectrum']['damping']:g} %)")
            if plot.get("loops") or plot.get("pairs"):  # the job's record figures are on
                for rid, spectrum in records:
                    emit(f"platform_spectrum_{rid}", record_platform_spectrum_figure, rid, spectrum,
                         doc["platform_spectrum"])
        governing = {r["id"]: r["governing"]["acceleration"] for r in doc["records"] if r.get("governing")}
        for pid, check in plot.get("pairs", {}).items():
            case = governing.get(pid, "nominal")
            where = f"{study}: {pid} at {check.ari.angle_deg:g} deg" + (f", case {case}" if case != "nominal" else "")
            emit(f"orbits_{pid}", pair_figures.plot_pair_orbits, f"{where}, orbits", check,
                 doc["target_g"], doc["limit_g"])
            emit(f"resultant_{pid}", pair_figures.plot_resultant_histories,
                 f"{where}, resultant histories", check, doc["limit_g"])
        for rid, (t, ratio) in plot.get("vertical", {}).items():
            emit(f"normal_force_{rid}", plots.plot_normal_force,
                 f"{study}: {rid}, normal force g_eff / g (vertical component)", t, ratio)
        for rid, lp in plot.get("loops", {}).items():
            emit(f"loops_{rid}", plots.plot_shaded_loops, f"{study}: {rid}, hysteresis loops (cf. Figure 22)",
                 [("IRM-SRB (beta = 0)", *plots_arrays(lp["IRM"]), plots.IRM_COLOR, "-"),
                  (f"ARI-SRB (beta = {doc['beta']:.4g})", *plots_arrays(lp["ARI"]), plots.ARI_COLOR, "-")])
    elif kind == "analyze":
        b = doc["bearing"]
        what = doc["excitation"]["kind"]
        color = plots.ARI_COLOR if b["model"] == "ARI-SRB" else plots.IRM_COLOR
        emit("loops", plots.plot_shaded_loops, f"{study}: {p['name']}, {b['model']} under {what}"
             + (", last 3 cycles" if what.startswith("harmonic") else ""),
             [(f"{b['model']} (beta = {b['beta']:g}, R_m = {b['R_m']:g})", *plots_arrays(plot["loops"]), color, "-")])
        h = plot["history"]
        emit("histories", plots.plot_histories, f"{study}: {p['name']}, response histories",
             [(f"{b['model']}", h["t"], h["a_g"], h["x"], plots.ARI_COLOR)])
    elif kind == "sweep":
        if doc["excitation"]["kind"] == "records":
            _record_sweep_figures(p, emit)
        else:
            _harmonic_sweep_figures(p, emit)
    return specs


def platform_spectrum_figure(out: Path, suite: dict, records: list, title: str) -> Path:
    """The suite's platform-spectrum figure of a verify job."""
    from srbdesign.report.platform_figures import plot_suite_platform_spectrum

    return plot_suite_platform_spectrum(suite, records, out, fmt_title=title)


def record_platform_spectrum_figure(out: Path, name: str, spectrum: dict, suite: dict) -> Path:
    """One record's platform-spectrum figure of a verify job."""
    from srbdesign.report.platform_figures import plot_record_platform_spectrum

    return plot_record_platform_spectrum(name, spectrum, suite, out)


def sweep_platform_spectrum_figure(out: Path, title: str, labels: list, colors: list, blocks: list) -> Path:
    """The platform-spectrum figure of a records sweep: suite-mean SA per value."""
    from srbdesign.report.platform_figures import plot_sweep_platform_spectrum

    return plot_sweep_platform_spectrum(title, labels, colors, blocks, out)


def draw_figure(out: str, spec: tuple) -> str:
    """Draw one figure spec into the output folder ``out``; return its relative path."""
    from srbdesign.report import figures as plots
    from srbdesign.report import pair_figures

    rel, fn, args, kw = spec
    own = {f.__name__: f for f in (platform_spectrum_figure, record_platform_spectrum_figure,
                                   sweep_platform_spectrum_figure)}
    if fn in own:
        own[fn](Path(out) / rel, *args, **kw)
        return rel
    module = pair_figures if hasattr(pair_figures, fn) and not hasattr(plots, fn) else plots
    getattr(module, fn)(Path(out) / rel, *args, **kw)
    return rel


def plots_arrays(loop: dict):
    return loop["x"], loop["v"], loop["a_g"]


def _fmt_value(v: float) -> str:
    return f"{v:g}"


def _harmonic_sweep_figures(p: dict, emit) -> None:
    doc = p["doc"]
    models = {pt["model"] for ser in doc["series"] for pt in ser["points"]}
    cmap = "Reds" if "ARI-SRB" in models else "Blues"
    if p["sweep"].get("loops", True):
        _sweep_loop_figures(p, emit, cmap)
    _sweep_peak_figures(p, emit, cmap)


def _sweep_loop_figures(p: dict, emit, cmap: str) -> None:
    """The hysteresis loops, one figure per series (and per range of values)."""
    from srbdesign.report import figures as plots

    doc, plot, study = p["doc"], p["plot"], p["study"]
    sym, values = doc["symbol"], doc["values"]
    ranges = p["sweep"].get("loops_ranges") or [None]
    for i, ser in enumerate(doc["series"]):
        for j, rng in enumerate(ranges):
            vals = [v for v in values if rng is None or rng[0] <= v <= rng[1]]
            curves = _loop_curves(doc, plot, i, ser, vals, plots.shades(cmap, len(vals)), cmap)
            if not curves:
                continue
            stem = f"loops_{i + 1}" + (f"_{j + 1}" if rng is not None else "")
            where = f" ({ser['label']})" if ser["label"] else ""
            rtxt = f", {sym} {rng[0]:g} to {rng[1]:g}" if rng is not None else ""
            emit(stem, plots.plot_shaded_loops, f"{study}: hysteresis loops{where}{rtxt}, last 3 cycles",
                 curves, legend_title=f"darker = larger {sym}")


def _loop_curves(doc: dict, plot: dict, i: int, ser: dict, vals: list, colors: list, cmap: str) -> list:
    """The curves of series ``i`` at the values ``vals``: each point's loop and its baseline's
    (once, first, when the baseline overrides the swept parameter)."""
    sym = doc["symbol"]
    base_name = doc["baseline"]["name"] if doc["baseline"] else None
    curves: list[tuple] = []  # (label, *arrays, colour, line style)
    drawn_base = set()
    for v, c in zip(vals, colors):
        pt = next(q for q in ser["points"] if q["value"] == v)
        bl = plot["baseline_loops"].get((i, v))
        if bl is not None and doc["baseline"] and (
                doc["parameter"] in doc["baseline"]["overrides"]) and "base" not in drawn_base:
            drawn_base.add("base")
            curves.insert(0, (base_name, *plots_arrays(bl), _model_color(
                pt["baseline"]["model"], cmap, "k"), "-"))
        elif bl is not None and doc["baseline"] and doc["parameter"] not in doc["baseline"]["overrides"]:
            curves.append((f"{base_name}, {sym} = {_fmt_value(v)}", *plots_arrays(bl),
                           _model_color(pt["baseline"]["model"], cmap, "k"), "--"))
        lp = plot["loops"].get((i, v))
        same_as_base = "baseline" in pt and pt["baseline"]["peak_acceleration_g"] == pt[
            "peak_acceleration_g"] and pt["baseline"]["peak_displacement_m"] == pt["peak_displacement_m"]
        if lp is not None and not (same_as_base and "base" in drawn_base):
            curves.append((f"{sym} = {_fmt_value(v)}", *plots_arrays(lp),
                           _model_color(pt["model"], cmap, c), "-"))
    return curves


def _sweep_peak_figures(p: dict, emit, cmap: str) -> None:
    """The peak acceleration and the peak displacement against the swept parameter."""
    from srbdesign.report import figures as plots

    doc, study = p["doc"], p["study"]
    sym, axis, values = doc["symbol"], doc["axis"], doc["values"]
    scolors = _by_rank(plots.shades(cmap, len(doc["series"]), 0.5, 0.95), _series_keys(doc)) if len(doc["series"]) > 1 else [
        plots.ARI_COLOR if cmap == "Reds" else plots.IRM_COLOR]
    idx = doc["compare"]["indices"] if doc["compare"] else []
    logx = doc["parameter"] == "period" and max(values) / max(min(values), 1e-12) >= 20
    for qty, ylabel, ikey in (("peak_acceleration_g", "peak absolute acceleration [g]", 0),
                              ("peak_displacement_m", "peak displacement x_u [m]", 1)):
        lines, ann, pts = _peak_series(doc, qty, idx[ikey] if idx else None, scolors, cmap)
        hl = [_target_line(doc)] if qty == "peak_acceleration_g" else []
        note = f" ({idx[ikey].replace('_pct', '')} [%] labelled, {doc['compare']['equations']})" if ann else ""
        emit("peak_acceleration" if ikey == 0 else "peak_displacement",
             plots.plot_peaks_vs_parameter,
             f"{study}: {'peak acceleration' if ikey == 0 else 'peak displacement'} vs {sym}{note}",
             axis, ylabel, lines, ann, hl, pts, logx)


def _peak_series(doc: dict, qty: str, index: str | None, scolors: list, cmap: str) -> tuple[list, list, list]:
    """The lines of ``qty`` per series (and its baseline's, once per distinct baseline), the
    labels of the comparison ``index`` (up to two series) and the max-beta points."""
    base_name = doc["baseline"]["name"] if doc["baseline"] else None
    lines, ann, pts = [], [], []
    base_lines = {}
    for i, ser in enumerate(doc["series"]):
        col = scolors[i]
        label = ser["label"] or ", ".join(sorted({pt["model"] for pt in ser["points"]}))
        lines.append({"label": label, "x": [pt["value"] for pt in ser["points"]],
                      "y": [pt[qty] for pt in ser["points"]], "color": col})
        if doc["baseline"]:
            by = [pt["baseline"][qty] for pt in ser["points"]]
            key = tuple(by)
            if key not in base_lines:
                base_lines[key] = True
                lines.append({"label": f"{base_name}" + (f" ({ser['label']})" if ser["label"] and len(doc["series"]) > 1 else ""),
                              "x": [pt["value"] for pt in ser["points"]], "y": by,
                              "color": _model_color(ser["points"][0]["baseline"]["model"], cmap, "k"),
                              "ls": "--", "marker": "s"})
        if index and len(doc["series"]) <= 2:
            for pt in ser["points"]:
                val = pt.get(index)
                if val is not None:
                    ann.append((pt["value"], pt[qty], f"{val:.1f}%", col))
        if qty == "peak_acceleration_g" and "max_beta" in ser and ser["max_beta"].get("beta") is not None:
            mb = ser["max_beta"]
            pts.append((mb["beta"], mb["peak_acceleration_g"],
                        f"max beta {mb['beta']:.3f}" + (f" ({ser['label']})" if ser["label"] else "")))
    return lines, ann, pts


def _target_line(doc: dict) -> tuple[float, str]:
    """The horizontal line [g] of the acceleration figure: the target, else the eq (10) constant."""
    tgt = doc.get("target_g")
    if tgt is None and any("max_beta" in ser for ser in doc["series"]):
        tgt = doc["series"][0]["max_beta"].get("target_g")
    if tgt is None:
        tgt = _eq10_constant(doc)
    return tgt, f"target / eq (10) constant {tgt:.4g} g"


def _series_keys(doc: dict) -> list:
    """Sort keys of the series: their single overridden value where there is one, else their order."""
    ov = [s["overrides"] for s in doc["series"]]
    if all(len(o) == 1 for o in ov) and len({next(iter(o)) for o in ov}) == 1:
        return [next(iter(o.values())) for o in ov]
    return list(range(len(ov)))


def _by_rank(colors: list, keys: list) -> list:
    """Reorder light-to-dark colours so that a larger key gets a darker colour (as in the paper)."""
    order = sorted(range(len(keys)), key=lambda i: (keys[i], i))
    out = [None] * len(keys)
    for rank, i in enumerate(order):
        out[i] = colors[rank]
    return out


def _eq10_constant(doc: dict) -> float:
    b = bearing_from_options(doc["bearing"])
    return b.constant_acceleration / G


def _record_sweep_figures(p: dict, emit) -> None:
    from srbdesign.report import figures as plots

    doc, plot, study, s = p["doc"], p["plot"], p["study"], p["sweep"]
    sym = doc["symbol"]
    cmap = "Reds"
    flat = [(ser, pt) for ser in doc["series"] for pt in ser["points"]]
    colors = _by_rank(plots.shades(cmap, len(flat), 0.45, 0.95), [pt["value"] for _, pt in flat])
    labels = [((ser["label"] + ", ") if ser["label"] else "") + f"{sym} = {pt['value']:g}" for ser, pt in flat]
    if doc["compare"]:
        ka, kd = doc["compare"]["indices"]
        sets = sorted({r["set"] for _, pt in flat for r in pt["records"]},
                      key=lambda x: ("far-field", "near-fault", "other").index(x))
        for st in sets:
            series = [(lab, c, [r for r in pt["records"] if r["set"] == st])
                      for lab, c, (_, pt) in zip(labels, colors, flat)]
            fig_no = {"far-field": " (cf. Figure 20)", "near-fault": " (cf. Figure 21)"}.get(st, "")
            emit(f"indices_{st}", plots.plot_record_indices,
                 f"{study}: {ka.replace('_pct', '')} and {kd.replace('_pct', '')} ({doc['compare']['equations']}), "
                 f"{st} records{fig_no}", series, ka, kd, pga_lines=s.get("pga_lines"))
        allser = [(lab, c, pt["records"]) for lab, c, (_, pt) in zip(labels, colors, flat)]
        emit(f"{kd.replace('_pct', '')}_by_pga", plots.plot_indices_by_pga,
             f"{study}: {kd.replace('_pct', '')} against PGA, all records (cf. Figure 23)", allser, kd)
        emit(f"{ka.replace('_pct', '')}_by_pga", plots.plot_indices_by_pga,
             f"{study}: {ka.replace('_pct', '')} against PGA, all records", allser, ka)
    # loops per selected record (Figure 22)
    ids = {rk: rid for rk, rid in zip(s["records"], doc["excitation"]["records"])}
    for rk in [k for k in s["records"] if k in s.get("loops_record_keys", ())]:
        curves = []
        base = plot["baseline_loops"].get((0, rk))
        if base is not None:
            curves.append((doc["baseline"]["name"], *plots_arrays(base), plots.IRM_COLOR, "-"))
        for (i, v, _key), lp in sorted(((k, loop) for k, loop in plot["loops"].items() if k[2] == rk),
                                      key=lambda kv: (kv[0][0], doc["values"].index(kv[0][1]))):
            j = flat.index(next(f for f in flat if f[0] is doc["series"][i] and f[1]["value"] == v))
            curves.append((labels[j], *plots_arrays(lp), colors[j], "-"))
        emit(f"loops_{ids[rk]}", plots.plot_shaded_loops, f"{study}: {ids[rk]}, hysteresis loops (cf. Figure 22)",
             curves, legend_title=f"darker = larger {sym}")
    if "platform_spectrum_summary" in doc:
        emit("platform_spectrum", sweep_platform_spectrum_figure,
             f"{study}: platform spectra (suite mean SA) against {sym}", labels, colors,
             [pt["platform_spectrum"] for _, pt in flat])
    spectra = plot.get("spectra")
    if spectra:
        damp = plot["spectra_damping"]
        emit("spectra_all", plots.plot_spectra_curves,
             f"{study}: acceleration response spectra, {100 * damp:g} % damping (cf. Figure 19a)",
             [(n, sp["periods_s"], sp["psa_g"]) for n, sp in spectra.items()], labels=len(spectra) <= 10)
        chosen = [normalise_id(x) or x for x in p["options"].get("spectra_records", [])]
        sel = [(n, spectra[n]["periods_s"], spectra[n]["psa_g"]) for n in chosen if n in spectra]
        if sel:
            emit("spectra_selected", plots.plot_spectra_curves,
                 f"{study}: spectra of {', '.join(n for n, _, _ in sel)} (cf. Figure 19b)", sel)
