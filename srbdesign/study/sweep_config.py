"""Batch configs: the checks of a sweep job (parameter and values, series, baseline, records or
harmonic keys, every grid point) -> the normalised sweep definition in ``job.sweep``."""

from __future__ import annotations

from typing import Any

from srbdesign.io.catalog import normalise_id
from srbdesign.options import (
    BEARING_KEYS,
    BETA_SEARCH_DEFAULTS,
    OPTIONS,
    POS_G,
    BadValue,
    Checker,
    as_number,
)
from srbdesign.study import sweep as sw
from srbdesign.study.collector import check_value, dry_bearing, hint
from srbdesign.study.job_budgets import count_range, range_budget_problem

HARMONIC_KEYS: dict[str, Checker] = {
    **{k: OPTIONS[k].check for k in ("amplitude", "period", "ramp_time", "duration", "samples_per_cycle")},
}


def _values(col, path: str, raw: Any, checker) -> list | None:
    if isinstance(raw, dict):
        keys = set(raw)
        if keys != {"start", "stop", "step"}:
            col.bad(path, raw, "a list of numbers or {start, stop, step}")
            return None
        try:
            a, b, s = (as_number(raw[k]) for k in ("start", "stop", "step"))
        except BadValue:
            col.bad(path, raw, "numbers start, stop and step")
            return None
        if s <= 0 or b < a:
            col.bad(path, raw, "step > 0 and stop >= start")
            return None
        if problem := range_budget_problem(a, b, s):  # counted before making them
            return col.add(path, problem)
        raw = [round(a + j * s, 12) for j in range(count_range(a, b, s))]
    if not isinstance(raw, list) or not raw:
        col.bad(path, raw, "a non-empty list of numbers or {start, stop, step}")
        return None
    out, ok = [], True
    for j, v in enumerate(raw):
        good, x = check_value(col, f"{path}[{j}]", checker, v)
        ok &= good
        out.append(x)
    return out if ok else None


SWEEP_OVERRIDE_KEYS = {**BEARING_KEYS, **HARMONIC_KEYS, "scale_pga": POS_G}


def _overrides(col, path: str, block: Any, extra=("label",)) -> dict | None:
    if not isinstance(block, dict) or not block:
        col.bad(path, block, "a mapping of options (bearing or harmonic) and a label")
        return None
    out, ok = {}, True
    for key, val in block.items():
        if key in extra:
            if not isinstance(val, str):
                col.bad(f"{path}.{key}", val, "a text")
                ok = False
            continue
        opt = sw.ALIASES.get(key, key) if key not in SWEEP_OVERRIDE_KEYS else key
        if opt not in SWEEP_OVERRIDE_KEYS:
            col.unknown(path, key, list(SWEEP_OVERRIDE_KEYS) + list(extra))
            ok = False
            continue
        good, v = check_value(col, f"{path}.{key}", SWEEP_OVERRIDE_KEYS[opt], val)
        ok &= good
        out[opt] = v
    return out if ok else None


def _label(overrides: dict) -> str:
    return ", ".join(f"{sw.symbol(k)} = {v:g}" for k, v in overrides.items())


def check_sweep(col, job, where, jpath, resolver) -> None:
    """A sweep job: parameter and values, series, baseline, then the records or harmonic keys,
    then every grid point's bearing; the normalised definition goes to ``job.sweep``."""
    o = job.options
    grid = _sweep_grid(col, job, where, jpath)
    if grid is None:
        return
    opt, values = grid
    series = _sweep_series(col, o.get("series"), where)
    if not series:
        return
    s: dict[str, Any] = {"name": job.name, "parameter": opt, "values": values, "series": series}
    if "baseline" in o:
        ov = _overrides(col, where["baseline"], o["baseline"], extra=("name",))
        if ov is not None:
            s["baseline"] = {"label": o["baseline"].get("name") or _label(ov), "overrides": ov}
    s["compare"] = o.get("compare")
    if s["compare"] is not None and "baseline" not in o:
        col.add(where["compare"], "needs a baseline (the model the indices compare against)")
    s["base"] = {k: v for k, v in o.items() if k in BEARING_KEYS or k in HARMONIC_KEYS or k == "scale_pga"}
    s["target"] = o.get("target")
    for k, v in BETA_SEARCH_DEFAULTS.items():
        s[k] = o.get(k, v)
    s["loops"] = o.get("loops", True)
    if "records" in where:
        _check_records_sweep(col, job, where, resolver, s)
    else:
        _check_harmonic_sweep(col, o, where, jpath, s)
    if not job.invalid:
        _check_points(col, jpath, s)
    job.sweep = s


def _sweep_grid(col, job, where, jpath) -> tuple[str, list] | None:
    """The swept option and its values (None after reporting why not)."""
    o = job.options
    param = o.get("parameter")
    if "parameter" in job.invalid or "values" in job.invalid:
        return None
    if param is None:
        col.add(f"{jpath}.parameter", "missing, expected a parameter to sweep: "
                + ", ".join(sorted(set(sw.ALIASES))))
        return None
    opt = sw.ALIASES.get(param)
    if opt is None:
        col.bad(where["parameter"], param, "a parameter to sweep: " + ", ".join(sorted(set(sw.ALIASES)))
                + hint(param, sw.ALIASES))
        return None
    if "values" not in o:
        col.add(f"{jpath}.values", "missing, expected a list of numbers or {start, stop, step}")
        return None
    values = _values(col, where["values"], o["values"], SWEEP_OVERRIDE_KEYS[opt])
    return None if values is None else (opt, values)


def _sweep_series(col, series_raw: Any, where) -> list[dict]:
    """The curves of a sweep: one unlabelled curve, ``{parameter, values}`` or a list of overrides."""
    if series_raw is None:
        return [{"label": "", "overrides": {}}]
    series: list[dict] = []
    if isinstance(series_raw, dict) and set(series_raw) <= {"parameter", "values"} and "parameter" in series_raw:
        sp = sw.ALIASES.get(series_raw["parameter"])
        if sp is None or sp not in SWEEP_OVERRIDE_KEYS:
            col.bad(f"{where['series']}.parameter", series_raw["parameter"], "a parameter: "
                    + ", ".join(sorted(set(sw.ALIASES))))
        else:
            vals = _values(col, f"{where['series']}.values", series_raw.get("values"), SWEEP_OVERRIDE_KEYS[sp])
            if vals is not None:
                series = [{"label": _label({sp: v}), "overrides": {sp: v}} for v in vals]
    elif isinstance(series_raw, list) and series_raw:
        for j, entry in enumerate(series_raw):
            ov = _overrides(col, f"{where['series']}[{j}]", entry)
            if ov is not None:
                series.append({"label": entry.get("label") or _label(ov), "overrides": ov})
    else:
        col.bad(where["series"], series_raw, "{parameter, values} or a list of mappings of options (with a label)")
    return series


def _check_records_sweep(col, job, where, resolver, s: dict) -> None:
    """The keys of a sweep over records: no harmonic parameter or max-beta read-out; the records,
    and the records named for loops and spectra among them; spectra and PGA lines."""
    o, opt = job.options, s["parameter"]
    if opt in HARMONIC_KEYS:
        col.add(where["parameter"], f"got {o['parameter']!r}, expected a bearing parameter or scale_pga "
                "(a records sweep has no harmonic)")
    if o.get("max_beta"):
        col.add(where["max_beta"], "got True, expected false: the max-beta read-out needs a harmonic sweep")
    recs = None if "records" not in o else resolver.resolve(
        col, where["records"], o["records"], o, o.get("on_missing", "error"))
    if recs is not None:
        job.records, job.missing, job.record_warnings = recs
        if not job.records:
            col.bad(where["records"], o["records"], "at least one available record")
    names = {r.name for r in job.records} | set(job.missing)
    for key in ("loops_records", "spectra_records"):
        for rid in o.get(key, []):
            if recs is not None and (normalise_id(rid) or rid) not in names:
                col.bad(where[key], rid, "records of this sweep (by ID or name)")
    s["spectra"] = o.get("spectra", False)
    s["spectra_damping"] = o.get("spectra_damping", 0.05)
    if o.get("platform_spectrum"):  # checked by the key table: the mapping of SpectrumOptions
        s["platform_spectrum"] = dict(o["platform_spectrum"])
    s["pga_lines"] = o.get("pga_lines")
    if s["pga_lines"] is not None:
        s["pga_lines"] = _values(col, where["pga_lines"], s["pga_lines"], POS_G)


def _check_harmonic_sweep(col, o: dict, where, jpath, s: dict) -> None:
    """The keys of a sweep under the eq (16) harmonic: amplitude and period somewhere, no
    records-only keys; max-beta read-out and loop ranges."""
    opt = s["parameter"]
    if opt == "scale_pga":
        col.add(where["parameter"], "got 'scale_pga', expected a harmonic or bearing parameter "
                "(scale_pga needs records)")
    for k in ("loops_records", "spectra", "spectra_records", "spectra_damping", "pga_lines"):
        if k in o:
            col.add(where[k], "only for a records sweep (give records)")
    if o.get("platform_spectrum"):  # the platform spectra are those of the suite of records
        col.add(where["platform_spectrum"], "only for a records sweep (give records): the platform "
                "spectrum is the suite's, per record as verify --platform-spectrum")
    for k in ("amplitude", "period"):
        have = k in where or opt == k or all(k in ser["overrides"] for ser in s["series"])
        if not have:
            col.add(f"{jpath}.{k}", f"missing, expected {HARMONIC_KEYS[k].expected} (the eq (16) harmonic)")
    s["max_beta"] = o.get("max_beta", False)
    if "loops_ranges" in o:
        lr = o["loops_ranges"]
        ok = isinstance(lr, list) and lr and all(
            isinstance(r, list) and len(r) == 2 and all(isinstance(x, (int, float)) and not isinstance(x, bool)
                                                        for x in r) and r[0] <= r[1] for r in lr)
        if not ok:
            col.bad(where["loops_ranges"], lr, "a list of [low, high] value ranges, one loops figure each")
        else:
            s["loops_ranges"] = [tuple(float(x) for x in r) for r in lr]


def _check_points(col, jpath, s: dict) -> None:
    """Every grid point (and its baseline) must make a valid bearing; one problem per series."""
    seen = set()
    baseline = s.get("baseline", {}).get("overrides", {})
    for ser in s["series"]:
        for v in s["values"]:
            pt = sw.merge_options(sw.merge_options(s["base"], ser["overrides"]), {s["parameter"]: v})
            for label, opts in (("", pt), (" (baseline)", sw.merge_options(pt, baseline))):
                key = tuple(sorted((k, val) for k, val in opts.items() if k in BEARING_KEYS))
                if key in seen:
                    continue
                seen.add(key)
                before = len(col.problems)
                dry_bearing(col, jpath, opts, label)
                if len(col.problems) > before:
                    break
