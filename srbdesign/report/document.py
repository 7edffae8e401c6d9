"""The design report of ``srbdesign run``: Markdown and a self-contained HTML page.

A report is a list of blocks (headings, paragraphs, tables, figures, equations, lists) built from
the job documents, then rendered twice: ``report.md`` links the figures, ``report.html`` embeds
them (base64), so the page can be mailed or archived alone. No timestamps: reruns compare equal.

For size jobs: the inputs; eq (10) and its solution; the beta search trace (plot and table); the
harmonic check and its loops; eq (19) hardware; the choices and warnings. For verify jobs: the
design verified, the verification table, the suite verdict, the loops, missing records and
warnings. Sweeps and analyses get their tables and figures.
"""

from __future__ import annotations

import base64
import html
from pathlib import Path
from typing import Any

from srbdesign import __version__
from srbdesign.units import G

Block = tuple


def _f(v: Any, spec: str = ".4g") -> str:
    if v is None:
        return "-"
    if isinstance(v, bool):
        return "yes" if v else "no"
    if isinstance(v, (int, float)):
        return format(v, spec)
    return str(v)


def _figs(files: list[str], stem: str | None = None) -> list[str]:
    """PNG figures of a job (SVG where no PNG), optionally those whose name starts with ``stem``."""
    figs = [f for f in files if f.startswith("figures/")]
    png = [f for f in figs if f.endswith(".png")]
    chosen = png or [f for f in figs if f.endswith(".svg")]
    if stem is not None:
        chosen = [f for f in chosen if Path(f).name.startswith(stem)]
    return chosen


def _warnings(doc: dict) -> list[Block]:
    ws = doc.get("warnings") or []
    if not ws:
        return [("p", "No warnings.")]
    return [("list", list(ws))]


def _options_table(options: dict) -> Block:
    rows = [[k, _f(v) if not isinstance(v, (list, tuple)) else ", ".join(map(str, v))]
            for k, v in options.items()]
    return ("table", ["option", "value"], rows)


def _design_checks(doc: dict) -> list[Block]:
    """The "design checks" table of a size or verify document (ASCE 7-16 Chapter 17) and its notes."""
    from srbdesign.design.check_table import check_notes, format_check_row

    rows = doc.get("design_checks")
    if not rows:
        return []
    out: list[Block] = [("h", 3, "Design checks"),
                        ("table", ["check", "value", "limit", "status"], [list(format_check_row(r)) for r in rows])]
    notes = check_notes(rows)
    return out + ([("list", notes)] if notes else [])


def size_blocks(jr) -> list[Block]:
    d = jr.doc
    b, e, h, bs = d["bearing"], d["eq10"], d["harmonic_check"], d["beta_search"]
    out: list[Block] = [("h", 2, f"Design {jr.name} (srbdesign size, Section 4)")]
    out += [("h", 3, "Inputs"), _options_table(d.get("options", {}))]
    out += [("h", 3, "Eq (10): slope and friction"),
            ("eq", "x_u'' + x_g'' = -(g/2)(theta_u + theta_l) sgn(x_u) - (F_D/m) sgn(x_u')   (10)"),
            ("p", "In the sloped rolling range the transmitted acceleration is the constant "
                  "g (theta_u + theta_l)/2 + F_D/m; it is set equal to the target "
                  f"{_f(d['target_g'])} g (PGA demand {_f(d['pga_g'])} g)."),
            ("table", ["quantity", "value"], [
                ["solved for", {"slope": "the slope theta_l", "friction": "the friction F_D",
                                "none": "nothing (slope and friction both given)"}[e["solved"]]],
                ["theta_u [deg]", _f(d["theta_u_deg"])],
                ["theta_l [deg]", _f(d["theta_l_deg"]) + ("" if e["theta_l_exact_deg"] is None else
                                                          f" (exact {e['theta_l_exact_deg']:.4f}, rounded down to "
                                                          f"steps of {e['slope_step_deg']:g})")],
                ["F_D per SRB / total [N]", f"{_f(d['F_D_N'])} / {_f(d['F_D_total_N'])}"],
                ["mu* = F_D / (m g)", _f(d["mu_star"], ".4f")],
                ["slope share g (theta_u + theta_l)/2 [g]", _f(e["slope_share_g"], ".5f")],
                ["friction share F_D/m [g]", _f(e["friction_share_g"], ".5f")],
                ["constant acceleration achieved [g]", _f(e["constant_acceleration_g"], ".5f")],
                ["slope alone recentres", _f(e["recentres"])],
                ["arc radius R / arc range d [m]", f"{_f(b['arc_radius_m'])} / {_f(b['arc_range_m'], '.5g')}"],
                ["roller mass ratio R_m", _f(b["roller_mass_ratio"])],
            ])]
    out += [("h", 3, "Beta search (eqs 16, 20-22)"),
            ("p", f"Largest inertance ratio beta keeping the peak absolute acceleration under the eq (16) "
                  f"harmonic (A_g = {_f(h['A_g_g'])} g, T_g = {_f(h['T_g_s'])} s) at or below the target: "
                  f"beta = {d['beta']:.4f} (b = {_f(d['inertance_kg'])} kg), found in {bs['runs']} runs "
                  f"(scan step {_f(bs['scan_step'])}, bisection to {_f(bs['beta_tol'])}"
                  + (", capped at beta_max" if bs["capped_at_beta_max"] else "") + ").")]
    out += [("fig", f, "beta search trace") for f in _figs(jr.files, "beta_search")]
    out.append(("table", ["run", "beta", "case", "peak acc. [g]", "peak disp. [m]", "meets target"],
                [[str(i + 1), f"{p['beta']:.4f}", p["case"], f"{p['peak_acceleration_g']:.5f}",
                  f"{p['peak_displacement_m']:.4f}", _f(p["feasible"])] for i, p in enumerate(bs["trace"])]))
    out += [("h", 3, "Harmonic check"),
            ("table", ["quantity", "value"], [
                ["A_g [g] / T_g [s]", f"{_f(h['A_g_g'])} / {_f(h['T_g_s'])}"],
                ["T_0 [s] / T [s]", f"{_f(h['T_0_s'])} / {_f(h['T_s'])}"],
                ["peak absolute acceleration [g]", _f(h["peak_acceleration_g"], ".5f")],
                ["peak displacement [m]", _f(h["peak_displacement_m"], ".4f")],
                ["roller left the arc range", _f(h["left_arc_range"])],
            ])]
    out += [("fig", f, "hysteresis loops of the harmonic check (last 3 cycles)")
            for f in _figs(jr.files, "harmonic_loops")]
    hw = d["hardware"]
    rows = [["inertance b = beta m [kg]", _f(hw["inertance_kg"])]]
    if "flywheel_mass_kg" in hw:
        rows.append(["flywheel mass for the given gears [kg]", _f(hw["flywheel_mass_kg"])])
    if "gamma_m_needed" in hw:
        rows.append(["gear ratio gamma_m for the given flywheel", _f(hw["gamma_m_needed"])])
    out += [("h", 3, "Eq (19): the inerter as hardware"), ("eq", "b = beta m = (1/2) m_I gamma_m^2   (19)"),
            ("table", ["quantity", "value"], rows)]
    out += _design_checks(d)
    opts = d.get("options", {})
    choices = [
        f"harmonic period T_g = {_f(h['T_g_s'])} s" + (" (default, 'a sufficiently larger period', Section 4)"
                                                       if "period" not in opts else " (given)"),
        f"roller mass ratio R_m = {_f(b['roller_mass_ratio'])}" + (" (default, Sections 3-4)"
                                                                   if "roller_mass_ratio" not in opts else " (given)"),
        f"slope rounded down to steps of {_f(e['slope_step_deg'])} deg" if e["solved"] == "slope"
        else "slope given",
        f"arc radius R = {_f(b['arc_radius_m'])} m, d = {_f(b['arc_range_m'], '.5g')} m"
        + (" (d from continuity)" if "arc_range" not in opts else ""),
    ]
    out += [("h", 3, "Choices"), ("list", choices), ("h", 3, "Warnings")] + _warnings(d)
    return out


def _platform_blocks(jr) -> list[Block]:
    """The platform spectra of a verify job (docs/platform-spectrum.md): the comparison with the
    required spectrum, the suite figure, then each record's."""
    ps = jr.doc.get("platform_spectrum")
    if ps is None:
        return []
    out: list[Block] = [("h", 3, "Platform spectra (what equipment on the platform feels)")]
    what = ps.get("combination", "one per record")
    text = (f"Response spectra of the transmitted acceleration x_u'' + x_g'', damping {ps['damping']:g} "
            f"({what}): ARI-SRB SA peaks at {max(ps['max_ari_sa_g']):.3f} g (suite max), IRM-SRB at "
            f"{max(ps['max_irm_sa_g']):.3f} g.")
    if "required_spectrum" in ps:
        ratio = ps["spectrum_ratio_max"]
        text += (f" Against {ps['required_spectrum']['description']}: {ps['demand']} / required at most "
                 + ("- (no overlap)" if ratio is None else
                    f"{ratio:.3f} at {ps['frequency_of_ratio_max_hz']:.3g} Hz")
                 + f": {'passes' if ps['passed'] else 'FAILS'}.")
    out.append(("p", text))
    out += [("fig", f, "platform spectra of the suite") for f in _figs(jr.files, "platform_spectrum.")]
    out += [("fig", f, Path(f).stem.replace("platform_spectrum_", "") + ": platform spectra")
            for f in _figs(jr.files, "platform_spectrum_")]
    return out


def verify_blocks(jr) -> list[Block]:
    d = jr.doc
    verdict = "PASSES" if d["passed"] else "FAILS"
    out: list[Block] = [("h", 2, f"Verification {jr.name} (srbdesign verify, Section 3.3, Figure 24)")]
    b = d["bearing"]
    out += [("p", f"Design from {d['design_source']}: beta = {d['beta']:.4g}, theta_l = "
                  f"{_f(b.get('theta_l_deg'))} deg, F_D = {_f(b.get('F_D_N'))} N per SRB, m = {_f(b.get('mass_kg'))} kg. "
                  f"Target {_f(d['target_g'])} g, tolerance {100 * d['tolerance']:g} % -> pass limit "
                  f"{_f(d['limit_g'])} g; suite rule {d['criterion']} ({d['criterion_option']})."),
            ("p", f"**Verdict: the design {verdict}**: suite {d['criterion']} {d['suite_value_g']:.4f} g"
                  + (f" (case {d['governing_case']})" if len(d.get("cases", ())) > 1 else "")
                  + f" against {d['limit_g']:.4f} g (headroom {d['headroom_pct']:.1f} %).")]
    if d.get("overridden"):
        out += [("p", "Overridden from the design:"), ("list", list(d["overridden"]))]
    if d.get("missing"):
        out.append(("p", "Missing records (reported, not run): " + ", ".join(d["missing"]) + "."))
    out += [("h", 3, "Verification table"), _verification_table(d)]
    if d.get("bidirectional"):
        out.append(("p", "Orientations " + ", ".join(f"{a:g}" for a in d["angles_deg"]) + " deg; a pair's "
                    "peaks and R_a, R_d are at its governing orientation, each check of a property case "
                    "the largest over the orientations."))
    out += _design_checks(d)
    adj = d.get("adjust")
    if adj:
        if not adj["needed"]:
            out.append(("p", "Adjustment: not needed."))
        elif adj["beta"] is None:
            out.append(("p", f"Adjustment: no beta passes: {adj['reason']}"))
        else:
            out.append(("p", f"Adjustment: beta {d['beta']:.4g} -> {adj['beta']:.4g} (suite {adj['suite_value_g']:.4f} g)."))
    out += [("fig", f, "peak accelerations per record") for f in _figs(jr.files, "peaks")]
    out += [("h", 3, "Loops")] + [("fig", f, Path(f).stem.replace("loops_", "") + ": hysteresis loops")
                                  for f in _figs(jr.files, "loops_")]
    normal = _figs(jr.files, "normal_force_")  # motions with a vertical component (docs/vertical.md)
    if normal:
        out += [("h", 3, "Normal force (vertical component)")] + [
            ("fig", f, Path(f).stem.replace("normal_force_", "") + ": g_eff / g = N / (m g)") for f in normal]
    for prefix, what in (("orbits_", "orbits"), ("resultant_", "resultant histories")):
        out += [("fig", f, Path(f).stem.replace(prefix, "") + f": {what} at the worst orientation")
                for f in _figs(jr.files, prefix)]
    out += _platform_blocks(jr)
    out += [("h", 3, "Warnings")] + _warnings(d)
    return out


def analyze_blocks(jr) -> list[Block]:
    d = jr.doc
    b = d["bearing"]
    out: list[Block] = [("h", 2, f"Analysis {jr.name} ({b['model']} under {d['excitation']['kind']})"),
                        ("table", ["quantity", "value"], [
                            ["peak absolute acceleration [g]", _f(d["peak_acceleration_g"], ".5f")],
                            ["peak displacement [m]", _f(d["peak_displacement_m"], ".5f")],
                            ["left the arc range", _f(d["left_arc_range"])],
                            ["residual displacement [m]", _f(d["residual_displacement_m"], ".5f")],
                            ["eq (10) constant acceleration [g]", _f(b["constant_acceleration_g"], ".5f")]])]
    out += [("fig", f, Path(f).stem) for f in _figs(jr.files)]
    return out + [("h", 3, "Warnings")] + _warnings(d)


def sweep_blocks(jr) -> list[Block]:
    d = jr.doc
    sym = d["symbol"]
    out: list[Block] = [("h", 2, f"Sweep {jr.name}: {sym} = " + ", ".join(f"{v:g}" for v in d["values"]))]
    exc = d["excitation"]
    desc = ("eq (16) harmonic " + ", ".join(f"{k} = {v:g}" for k, v in exc.items() if k != "kind")
            if exc["kind"] != "records" else f"{len(exc['records'])} records")
    out.append(("p", "Bearing: " + ", ".join(f"{k} = {v:g}" for k, v in d["bearing"].items())
                + f"; excitation: {desc}."
                + (f" Baseline: {d['baseline']['name']} ({', '.join(f'{k} = {v:g}' for k, v in d['baseline']['overrides'].items())})."
                   if d["baseline"] else "")
                + (f" Indices {', '.join(d['compare']['indices'])} by {d['compare']['equations']}." if d["compare"] else "")))
    if exc["kind"] == "records" and exc.get("missing"):
        out.append(("p", "Missing records (reported, not run): " + ", ".join(exc["missing"]) + "."))
    idx = d["compare"]["indices"] if d["compare"] else []
    mb = [s for s in d["series"] if "max_beta" in s]
    if mb:
        out += [("h", 3, "Maximum beta (Figure 11 read-out)"),
                ("table", ["series", "max beta", "peak acc. [g]", "peak disp. [m]", "target [g]"],
                 [[s["label"] or "-", _f(s["max_beta"].get("beta"), ".3f"),
                   _f(s["max_beta"].get("peak_acceleration_g"), ".5f"),
                   _f(s["max_beta"].get("peak_displacement_m"), ".4f"), _f(s["max_beta"].get("target_g"))]
                  for s in mb])]
    if exc["kind"] != "records":
        head = ["series", sym, "peak acc. [g]", "peak disp. [m]", "left arc"]
        if d["baseline"]:
            head += ["baseline acc. [g]", "baseline disp. [m]"]
        head += [k.replace("_pct", " [%]") for k in idx]
        rows = []
        for s in d["series"]:
            for pt in s["points"]:
                r = [s["label"] or "-", f"{pt['value']:g}", _f(pt["peak_acceleration_g"], ".5f"),
                     _f(pt["peak_displacement_m"], ".4f"), _f(pt["left_arc_range"])]
                if d["baseline"]:
                    r += [_f(pt["baseline"]["peak_acceleration_g"], ".5f"), _f(pt["baseline"]["peak_displacement_m"], ".4f")]
                r += [_f(pt.get(k), ".1f") for k in idx]
                rows.append(r)
        out += [("h", 3, "Peaks"), ("table", head, rows)]
    else:
        rows = []
        for s in d["series"]:
            for pt in s["points"]:
                for st, summ in pt["summary"].items():
                    rows.append([s["label"] or "-", f"{pt['value']:g}", st, str(summ["records"]),
                                 _f(summ["peak_acceleration_g"]["mean"], ".4f"),
                                 _f(summ["peak_displacement_m"]["mean"], ".4f")]
                                + [f"{_f(summ[k]['mean'], '.1f')} / {_f(summ[k]['min'], '.1f')} / {_f(summ[k]['max'], '.1f')}"
                                   for k in idx])
        out += [("h", 3, "Summary per record set"),
                ("table", ["series", sym, "set", "n", "mean acc. [g]", "mean disp. [m]"]
                 + [k.replace("_pct", " mean/min/max [%]") for k in idx], rows)]
    ps = d.get("platform_spectrum_summary")
    if ps:  # records sweep with platform spectra: the band peaks per value
        out += [("h", 3, f"Platform spectra: largest suite ordinate {ps['band_hz'][0]:g}-{ps['band_hz'][1]:g} Hz "
                 f"[g], damping {ps['damping']:g}"),
                ("table", ["series", sym] + [f"{m} {o} mean / max" for m in ("ARI", "IRM") for o in ("PSA", "SA")],
                 [[r["series"] or "-", f"{r['value']:g}"]
                  + [f"{_f(r['mean_' + k], '.3f')} / {_f(r['max_' + k], '.3f')}"
                     for k in ("ari_psa_g", "ari_sa_g", "irm_psa_g", "irm_sa_g")] for r in ps["rows"]])]
    out += [("h", 3, "Figures")] + [("fig", f, Path(f).stem.replace("_", " ")) for f in _figs(jr.files)]
    out += [("h", 3, "Warnings")] + _warnings(d)
    return out


def build(cfg, jrs) -> list[Block]:
    """The report of one config as blocks."""
    blocks: list[Block] = [("h", 1, f"{cfg.title}"),
                           ("p", f"Config `{cfg.path.name}` (name `{cfg.name}`), srbdesign {__version__}. "
                                 f"Units: g, deg, N, kg, m, s (g = {G:g} m/s^2)."
                                 + (f" {cfg.description}" if cfg.description else ""))]
    rows = []
    for jr in jrs:
        res = ""
        if jr.status != "ok":
            res = f"ERROR: {jr.error}"
        elif jr.kind == "size":
            res = f"theta_l = {jr.doc['theta_l_deg']:g} deg, F_D = {jr.doc['F_D_N']:.4g} N, beta = {jr.doc['beta']:.4f}"
        elif jr.kind == "verify":
            res = ("passes" if jr.passed else "FAILS") + f" ({jr.doc['suite_value_g']:.4f} g vs {jr.doc['limit_g']:.4f} g)"
        elif jr.kind == "analyze":
            res = f"peak {jr.doc['peak_acceleration_g']:.4f} g, {jr.doc['peak_displacement_m']:.4f} m"
        elif jr.kind == "sweep":
            mb = [f"{s['label']}: {s['max_beta']['beta']:.3f}" for s in jr.doc["series"]
                  if "max_beta" in s and s["max_beta"].get("beta") is not None]
            res = f"{sum(len(s['points']) for s in jr.doc['series'])} points" + (
                "; max beta " + "; ".join(mb) if mb else "")
        rows.append([jr.name, jr.kind, jr.status, res])
    blocks += [("table", ["job", "kind", "status", "result"], rows)]
    for jr in jrs:
        if jr.status != "ok":
            blocks += [("h", 2, f"{jr.name} ({jr.kind}): error"), ("p", jr.error or "")]
            continue
        blocks += {"size": size_blocks, "verify": verify_blocks, "analyze": analyze_blocks,
                   "sweep": sweep_blocks}[jr.kind](jr)
    return blocks


def to_markdown(blocks: list[Block]) -> str:
    lines: list[str] = []
    for b in blocks:
        kind = b[0]
        if kind == "h":
            lines += ["#" * b[1] + " " + b[2], ""]
        elif kind == "p":
            lines += [b[1], ""]
        elif kind == "eq":
            lines += ["```", b[1], "```", ""]
        elif kind == "list":
            lines += [f"- {x}" for x in b[1]] + [""]
        elif kind == "table":
            head, rows = b[1], b[2]
            esc = lambda c: str(c).replace("|", "\\|")  # noqa: E731
            lines.append("| " + " | ".join(esc(h) for h in head) + " |")
            lines.append("|" + "|".join("---" for _ in head) + "|")
            lines += ["| " + " | ".join(esc(c) for c in r) + " |" for r in rows]
            lines.append("")
        elif kind == "fig":
            lines += [f"![{b[2]}]({b[1]})", ""]
    return "\n".join(lines)


CSS = """body{font-family:system-ui,sans-serif;max-width:1100px;margin:2em auto;padding:0 1em;color:#222}
table{border-collapse:collapse;margin:0.5em 0 1.2em;font-size:0.85em}th,td{border:1px solid #ccc;padding:3px 7px;text-align:right}
th{background:#f0f0f0}td:first-child,th:first-child{text-align:left}img{max-width:100%;border:1px solid #eee}
pre{background:#f7f7f7;padding:0.6em;overflow-x:auto}figure{margin:1em 0}figcaption{font-size:0.85em;color:#555}"""


def _inline(text: str) -> str:
    """Escape, then render **bold** and `code`."""
    import re

    t = html.escape(text)
    t = re.sub(r"\*\*(.+?)\*\*", r"<strong>\1</strong>", t)
    return re.sub(r"`(.+?)`", r"<code>\1</code>", t)


def to_html(blocks: list[Block], base: Path, title: str) -> str:
    parts = ["<!DOCTYPE html>", "<html lang=\"en\"><head><meta charset=\"utf-8\">",
             f"<title>{html.escape(title)}</title><style>{CSS}</style></head><body>",
             "<!-- written by srbdesign (srbdesign run) -->"]
    for b in blocks:
        kind = b[0]
        if kind == "h":
            parts.append(f"<h{b[1]}>{html.escape(b[2])}</h{b[1]}>")
        elif kind == "p":
            parts.append(f"<p>{_inline(b[1])}</p>")
        elif kind == "eq":
            parts.append(f"<pre>{html.escape(b[1])}</pre>")
        elif kind == "list":
            parts.append("<ul>" + "".join(f"<li>{_inline(x)}</li>" for x in b[1]) + "</ul>")
        elif kind == "table":
            head = "".join(f"<th>{html.escape(str(h))}</th>" for h in b[1])
            body = "".join("<tr>" + "".join(f"<td>{html.escape(str(c))}</td>" for c in r) + "</tr>" for r in b[2])
            parts.append(f"<table><thead><tr>{head}</tr></thead><tbody>{body}</tbody></table>")
        elif kind == "fig":
            path = base / b[1]
            mime = "image/svg+xml" if path.suffix.lower() == ".svg" else "image/png"
            data = base64.b64encode(path.read_bytes()).decode("ascii")
            parts.append(f"<figure><img alt=\"{html.escape(b[2])}\" src=\"data:{mime};base64,{data}\">"
                         f"<figcaption>{html.escape(b[2])}</figcaption></figure>")
    parts.append("</body></html>")
    return "\n".join(parts) + "\n"


def write_report(cfg, out: Path, jrs) -> list[Path]:
    """Write ``report.md`` and ``report.html`` (figures embedded) into ``out``."""
    from srbdesign.io.files import MARKER, atomic_write

    blocks = build(cfg, jrs)
    md = out / "report.md"
    atomic_write(md, f"<!-- {MARKER} (srbdesign run) -->\n\n" + to_markdown(blocks))
    page = out / "report.html"
    atomic_write(page, to_html(blocks, out, cfg.title))
    return [md, page]


def _verification_table(d: dict) -> Block:
    """The verification table: per record its peaks, or per pair its resultant peaks at the
    governing orientation; then for both kinds the same check columns (residual, displacement /
    capacity with a capacity, the governing case with property bounds) and the verdict."""
    if d.get("bidirectional"):
        head = ["pair", "set", "angle [deg]", "ARI resultant acc [g]", "ARI resultant disp [m]",
                "IRM resultant acc [g]", "IRM resultant disp [m]", "R_a [%]", "R_d [%]"]
        rows = [[r["id"], r["set"], _f(r["angle_deg"], "g"), _f(r["peak_resultant_acceleration_g"], ".4f"),
                 _f(r["peak_resultant_displacement_m"], ".4f"), _f(r["irm_peak_resultant_acceleration_g"], ".4f"),
                 _f(r["irm_peak_resultant_displacement_m"], ".4f"), _f(r["R_a_pct"], ".1f"),
                 _f(r["R_d_pct"], ".1f")] for r in d["records"]]
    else:
        head = ["record", "set", "PGA [g]", "PGV [m/s]", "ARI acc [g]", "ARI disp [m]", "IRM acc [g]",
                "IRM disp [m]", "R_a [%]", "R_d [%]", "left arc"]
        rows = [[r["id"], r["set"], _f(r["pga_g"], ".3f"), _f(r["pgv_mps"], ".3f"), _f(r["peak_acceleration_g"], ".4f"),
                 _f(r["peak_displacement_m"], ".4f"), _f(r["irm_peak_acceleration_g"], ".4f"),
                 _f(r["irm_peak_displacement_m"], ".4f"), _f(r["R_a_pct"], ".1f"), _f(r["R_d_pct"], ".1f"),
                 _f(r["left_arc_range"])] for r in d["records"]]
    capacity, cases = d.get("capacity_m") is not None, len(d.get("cases", ())) > 1
    head += ["residual [m]", *(["disp/capacity"] if capacity else []), *(["governing case"] if cases else []), "pass"]
    for row, r in zip(rows, d["records"]):
        row.append(_f(r.get("residual_displacement_m"), ".4f"))
        if capacity:
            row.append(_f(r.get("displacement_ratio"), ".3f"))
        if cases:
            row.append(r["governing"]["acceleration"])
        row.append("yes" if r["passed"] else "FAIL")
    return ("table", head, rows)
