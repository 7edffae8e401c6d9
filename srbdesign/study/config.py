"""Batch configs for ``srbdesign run``: load and validate (every problem at once, with its
line and key path).

Schema (documented in ``docs/batch.md``)::

    name: my-study              # optional, default: the file's stem; names the output folder
    title: "..."                # optional, used in figure titles and the report
    formats: [png]              # figure formats: png and/or svg
    defaults:                   # options shared by every job (a job's own value wins)
      records_dir: ../records   # relative paths resolve against the config file's folder
      bearing: {theta_l: 3, friction: 550}
    jobs:
      - name: size-example      # [A-Za-z0-9._-], unique; default <kind>-<n>
        kind: size              # size | verify | analyze | sweep
        pga: 0.4                # the options of the CLI command of that name, underscores
        ...

Option names are the CLI option names with underscores (``theta_l`` for ``--theta-l``);
bearing options may also sit in a nested ``bearing:`` block. Validation collects unknown keys,
wrong types, values out of range and missing records, each with its key path, the value and what
was expected, and raises one :class:`~srbdesign.errors.ConfigError`.
"""

from __future__ import annotations

import difflib
import re
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Callable

from srbdesign.study import sweep as sw
from srbdesign.errors import ConfigError
from srbdesign.io.catalog import normalise_id
from srbdesign.study.records import RecordResolver, check_pair_keys, is_pair_job
from srbdesign.options import BETA_SEARCH_DEFAULTS
from srbdesign.study.floor_block import floor_modes
from srbdesign.study.budget_check import count_range, range_budget_problem

KINDS = ("size", "verify", "analyze", "sweep")
NAME_RE = re.compile(r"^[A-Za-z0-9][A-Za-z0-9._-]*$")
OUTPUT_MARKER_FILE = ".srbdesign-output"
FORMATS = ("png", "svg")


from srbdesign.options import (  # noqa: E402,F401 (value checks shared with design files)
    BEARING_KEYS, DESIGN_CHECK_OPTIONS, INVALID, NONNEG_S, OPTIONS, POS_G, POS_S, BadValue as _Bad,
    as_number, boolean, choice, gear_radii, integer, num, str_list, text,
)



HARMONIC_KEYS: dict[str, Callable] = {
    "amplitude": POS_G,
    "period": POS_S,
    "ramp_time": NONNEG_S,
    "duration": POS_S,
    "samples_per_cycle": integer("a whole number of samples per cycle, at least 8", 8),
}
RECORD_KEYS: dict[str, Callable] = {
    "records_dir": text,
    "scale_pga": POS_G,
    "on_missing": choice("error", "skip"),
}
COMMON_KEYS: dict[str, Callable] = {"name": text, "kind": choice(*KINDS), "title": text}
BETA_SEARCH_KEYS: dict[str, Callable] = {
    "beta_tol": num("a positive tolerance on beta", 0, lo_open=True),
    "beta_max": num("a positive largest beta", 0, lo_open=True),
    "scan_step": num("a positive scan step on beta", 0, lo_open=True),
}

#: issue 11: property bounds and the displacement capacity (as in design files)
CHECK_OPTION_KEYS = {k: OPTIONS[k].check for k in DESIGN_CHECK_OPTIONS}

SIZE_KEYS = {**COMMON_KEYS, **{k: v for k, v in BEARING_KEYS.items() if k != "beta"},
             "pga": POS_G, "target": POS_G, "period": POS_S, "ramp_time": NONNEG_S, "duration": POS_S,
             "slope_step": num("zero or a positive slope step [deg]", 0), **BETA_SEARCH_KEYS,
             "gear_radii": gear_radii, "flywheel_mass": num("a positive flywheel mass [kg]", 0, lo_open=True),
             **CHECK_OPTION_KEYS}
VERIFY_KEYS = {**COMMON_KEYS, **BEARING_KEYS, **RECORD_KEYS, "records": str_list, "design": text,
               "pga": POS_G, "target": POS_G, "period": POS_S, "ramp_time": NONNEG_S, "duration": POS_S,
               "slope_step": num("zero or a positive slope step [deg]", 0),
               "beta_max": num("a positive largest beta", 0, lo_open=True),
               "tolerance": num("zero or a positive fraction (0.2 = 20 %)", 0),
               "criterion": choice("auto", "max", "mean"), "adjust": boolean,
               "beta_tol": num("a positive tolerance on beta", 0, lo_open=True),
               "record_figures": boolean, "floor": None, **CHECK_OPTION_KEYS,
               "residual_limit": OPTIONS["residual_limit"].check, "gear_radii": gear_radii,
               "bidirectional": boolean, "angle": OPTIONS["angle"].check,
               "angles": OPTIONS["angles"].check, "y": OPTIONS["bearing_y"].check}
ANALYZE_KEYS = {**COMMON_KEYS, **BEARING_KEYS, **HARMONIC_KEYS, **RECORD_KEYS, "record": text}
SWEEP_KEYS = {**COMMON_KEYS, **BEARING_KEYS, **HARMONIC_KEYS, **RECORD_KEYS, **BETA_SEARCH_KEYS,
              "records": str_list, "parameter": text, "values": None, "series": None, "baseline": None,
              "compare": choice("err", "r"), "target": POS_G, "max_beta": boolean, "loops": boolean,
              "loops_ranges": None, "loops_records": str_list, "spectra": boolean,
              "spectra_records": str_list, "spectra_damping": num("a damping ratio in [0, 1)", 0, 0.99),
              "pga_lines": None}
KIND_KEYS = {"size": SIZE_KEYS, "verify": VERIFY_KEYS, "analyze": ANALYZE_KEYS, "sweep": SWEEP_KEYS}
TOP_KEYS = ("name", "title", "description", "formats", "defaults", "jobs")
ALL_JOB_KEYS = sorted({k for keys in KIND_KEYS.values() for k in keys} | {"bearing"})

#: Defaults of the beta search in sweeps (as ``srbdesign size``).
SWEEP_BETA_DEFAULTS = BETA_SEARCH_DEFAULTS


# --- config objects ----------------------------------------------------------------------------

@dataclass
class Job:
    """One validated job: its options (flat, bearing keys included) and resolved records."""

    index: int
    name: str
    kind: str
    options: dict
    title: str
    records: list = field(default_factory=list)       # Record objects (verify, sweep, analyze)
    missing: list = field(default_factory=list)       # catalog IDs reported missing (on_missing: skip)
    record_warnings: list = field(default_factory=list)
    design: dict | None = None                        # verify: design document or size-job reference
    design_source: str | None = None
    sweep: dict | None = None                         # sweep: the normalised sweep definition
    invalid: set = field(default_factory=set)         # keys given with a value that failed its check


@dataclass
class Config:
    """A validated config file."""

    path: Path
    name: str
    title: str
    description: str
    formats: tuple
    jobs: list

    @property
    def directory(self) -> Path:
        return self.path.parent


# --- validation --------------------------------------------------------------------------------

def _hint(key: str, allowed) -> str:
    if "-" in key and key.replace("-", "_") in allowed:
        return f" (option names use underscores: did you mean '{key.replace('-', '_')}'?)"
    close = difflib.get_close_matches(key, list(allowed), n=1)
    return f" (did you mean '{close[0]}'?)" if close else ""


class _Collector:
    """Every problem of a config, with its key path; :meth:`located` adds the lines."""

    def __init__(self):
        self.problems: list[str] = []
        self.paths: list[str] = []

    def add(self, path: str, message: str) -> None:
        self.problems.append(f"{path}: {message}")
        self.paths.append(path)

    def located(self, lines: dict[str, int]) -> list[str]:
        """``line N: key.path: message``, in file order."""
        from srbdesign.io.yamlio import line_of

        rows = [(line_of(lines, path), i, msg) for i, (path, msg) in enumerate(zip(self.paths, self.problems))]
        rows.sort(key=lambda r: (r[0] is None, r[0] or 0, r[1]))
        return [f"line {ln}: {msg}" if ln else msg for ln, _, msg in rows]

    def bad(self, path: str, value: Any, expected: str) -> None:
        self.add(path, f"got {value!r}, expected {expected}")

    def unknown(self, path: str, key: str, allowed) -> None:
        self.add(f"{path}.{key}" if path else str(key),
                 f"unknown key{_hint(str(key), allowed)}; expected one of: {', '.join(sorted(allowed))}")


def _check_value(col: _Collector, path: str, checker, value):
    try:
        return True, checker(value)
    except _Bad as bad:
        col.bad(path, value, str(bad))
        return False, None


def _read_mapping(col: _Collector, path: str, block: Any, allowed: dict) -> dict:
    """Check one mapping (a job or the defaults); return {key: (value, key path)} of valid keys,
    bearing keys of a nested ``bearing:`` block flattened."""
    out: dict[str, tuple[Any, str]] = {}
    if not isinstance(block, dict):
        col.bad(path, block, "a mapping of options")
        return out
    for key, value in block.items():
        kpath = f"{path}.{key}" if path else str(key)
        if key == "bearing":
            if not isinstance(value, dict):
                col.bad(kpath, value, "a mapping of bearing options (" + ", ".join(BEARING_KEYS) + ")")
                continue
            for bkey, bval in value.items():
                bpath = f"{kpath}.{bkey}"
                if bkey not in BEARING_KEYS or bkey not in allowed:
                    col.unknown(kpath, bkey, [k for k in BEARING_KEYS if k in allowed])
                    continue
                if bkey in block:
                    col.add(bpath, f"given twice (also {path}.{bkey}); keep one")
                    continue
                ok, v = _check_value(col, bpath, BEARING_KEYS[bkey], bval)
                out[bkey] = (v if ok else INVALID, bpath)
            continue
        if not isinstance(key, str) or key not in allowed:
            col.unknown(path, key, list(allowed) + ["bearing"])
            continue
        checker = allowed[key]
        if checker is None:  # structured keys, checked by their kind
            out[key] = (value, kpath)
            continue
        ok, v = _check_value(col, kpath, checker, value)
        out[key] = (v if ok else INVALID, kpath)
    if "friction" in out and "friction_ratio" in out:
        col.add(path or "defaults", "friction and friction_ratio both given; keep one")
    return out


def load_config(path: str | Path, records_dir: str | Path | None = None) -> Config:
    """Read and validate a config; raise ConfigError listing every problem.

    ``records_dir`` (``--records-dir``) overrides the config's ``records_dir``; without either,
    ``$SRBDESIGN_RECORDS``, else ``./records``.
    """
    from srbdesign.io.yamlio import load_yaml_with_lines

    p = Path(path)
    raw, lines = load_yaml_with_lines(p)
    return build_config(raw, p, records_dir, lines)


def config_from_dict(raw: dict, name: str, records_dir: str | Path | None = None) -> Config:
    """A config given as a mapping (``srbdesign sweep`` builds one from its options); relative
    paths resolve against the working directory. Validated exactly as a config file."""
    return build_config({"name": name, **raw}, Path.cwd() / f"{name} (command line)", records_dir, {})


def build_config(raw: Any, p: Path, records_dir: str | Path | None, lines: dict[str, int]) -> Config:
    """Validate a loaded config (``p``: its file, for names, relative paths and messages)."""
    col = _Collector()
    if not isinstance(raw, dict):
        raise ConfigError("expected a mapping with a 'jobs' list", p)
    for key in raw:
        if key not in TOP_KEYS:
            col.unknown("", key, TOP_KEYS)
    name = raw.get("name", p.stem)
    if not isinstance(name, str) or not NAME_RE.match(name):
        col.bad("name", name, "a name of letters, digits, '.', '_' or '-' (it names the output folder)")
        name = p.stem
    title = raw.get("title", name)
    if not isinstance(title, str):
        col.bad("title", title, "a text")
        title = name
    description = raw.get("description", "")
    if not isinstance(description, str):
        col.bad("description", description, "a text")
        description = ""
    formats = raw.get("formats", ["png"])
    if isinstance(formats, str):
        formats = [formats]
    if not isinstance(formats, list) or not formats or any(f not in FORMATS for f in formats):
        col.bad("formats", raw.get("formats"), "a list of figure formats: png, svg")
        formats = ["png"]
    all_keys = {k: v for keys in KIND_KEYS.values() for k, v in keys.items() if k not in COMMON_KEYS}
    all_keys["title"] = text
    defaults = _read_mapping(col, "defaults", raw.get("defaults", {}) or {}, all_keys)
    jobs_raw = raw.get("jobs")
    jobs: list[Job] = []
    if not isinstance(jobs_raw, list) or not jobs_raw:
        col.bad("jobs", jobs_raw, "a non-empty list of jobs (each a mapping with kind: size, verify, analyze or sweep)")
        jobs_raw = []
    names: dict[str, int] = {}
    resolver = RecordResolver(p.parent, records_dir)
    size_jobs: dict[str, dict] = {}
    pending_verify = []
    for i, jr in enumerate(jobs_raw):
        jpath = f"jobs[{i}]"
        if not isinstance(jr, dict):
            col.bad(jpath, jr, "a mapping with kind: size, verify, analyze or sweep")
            continue
        kind = jr.get("kind")
        if kind not in KINDS:
            if "kind" not in jr:
                col.add(f"{jpath}.kind", "missing, expected one of " + ", ".join(KINDS))
            else:
                col.bad(f"{jpath}.kind", kind, "one of " + ", ".join(KINDS))
            continue
        allowed = KIND_KEYS[kind]
        own = _read_mapping(col, jpath, jr, allowed)
        jname = jr.get("name", f"{kind}-{i + 1}")
        if not isinstance(jname, str) or not NAME_RE.match(jname):
            col.bad(f"{jpath}.name", jname, "a name of letters, digits, '.', '_' or '-' (it names the job's files)")
            jname = f"{kind}-{i + 1}"
        if jname in names:
            col.add(f"{jpath}.name", f"got {jname!r}, expected a name not used before (jobs[{names[jname]}] has it)")
        names[jname] = i
        merged = _merge(defaults, own, allowed)
        opts = {k: v for k, (v, _) in merged.items() if v is not INVALID}
        where = {k: w for k, (_, w) in merged.items()}
        job = Job(i, jname, kind, opts, str(opts.pop("title", title)))
        job.invalid = {k for k, (v, _) in merged.items() if v is INVALID}
        opts.pop("name", None)
        opts.pop("kind", None)
        checker = {"size": _check_size, "verify": _check_verify, "analyze": _check_analyze,
                   "sweep": _check_sweep}[kind]
        if kind == "verify":
            pending_verify.append((job, where, jpath))
        else:
            checker(col, job, where, jpath, resolver)
        if kind == "size":
            size_jobs[jname] = job.options
        jobs.append(job)
    for job, where, jpath in pending_verify:
        _check_verify(col, job, where, jpath, resolver, size_jobs)
    if col.problems:
        raise ConfigError(col.located(lines), p)
    return Config(p, name, title, description, tuple(formats), jobs)


def _merge(defaults: dict, own: dict, allowed: dict) -> dict:
    """Defaults the job's kind accepts, then the job's own options (alternatives such as
    friction/friction_ratio replace each other: :func:`srbdesign.design.analysis.merge_options`)."""
    from srbdesign.design.analysis import merge_options

    return merge_options({k: v for k, v in defaults.items() if k in allowed}, own)


def _dry_bearing(col: _Collector, jpath: str, opts: dict, label: str = "") -> None:
    from srbdesign.errors import ParameterError

    try:
        sw.bearing_from_options(opts)
    except ParameterError as err:
        col.add(jpath + label, str(err))


def _check_size(col, job: Job, where, jpath, resolver) -> None:
    if "pga" not in where:
        col.add(f"{jpath}.pga", "missing, expected the PGA demand [g] (a positive number)")


def _check_analyze(col, job: Job, where, jpath, resolver) -> None:
    o = job.options
    own_harmonic = [k for k in ("amplitude", "period") if k in where and not where[k].startswith("defaults")]
    if "record" in o:
        if own_harmonic:
            col.add(jpath, f"record and {'/'.join(own_harmonic)} both given; an analyze job runs one excitation")
        o.pop("amplitude", None)
        o.pop("period", None)
        recs = resolver.resolve(col, f"{jpath}.record", [o["record"]], o, "error")
        if recs is not None:
            job.records, job.missing, job.record_warnings = recs
            if len(job.records) != 1:
                col.bad(f"{jpath}.record", o["record"], "one record (an ID, a file or a glob matching one file)")
    else:
        for k in ("amplitude", "period"):
            if k not in where:
                col.add(f"{jpath}.{k}", f"missing, expected {HARMONIC_KEYS[k].expected} (or give record)")
    if not job.invalid:
        _dry_bearing(col, jpath, o)


def _check_verify(col, job: Job, where, jpath, resolver, size_jobs=None) -> None:
    o = job.options
    if "records" not in where:
        col.add(f"{jpath}.records", "missing, expected a list of records (IDs such as FF-7, sets, paths)")
    elif "records" in o and is_pair_job(o):
        check_pair_keys(col, where, o, True)
        pairs = resolver.resolve_pairs(col, where["records"], o["records"], o)
        if pairs is not None:
            job.records, job.record_warnings = pairs
    elif "records" in o:
        check_pair_keys(col, where, o, False)
        recs = resolver.resolve(col, where["records"], o["records"], o, o.get("on_missing", "error"))
        if recs is not None:
            job.records, job.missing, job.record_warnings = recs
            if not job.records:
                col.bad(where["records"], o["records"], "at least one available record")
    if "floor" in o:
        modes = floor_modes(col, where["floor"], o["floor"], _check_value)
        if modes is not None and job.records:
            from srbdesign.design.floor import floor_records

            job.records = floor_records(job.records, modes)
    if "design" in o:
        ref = o["design"]
        if size_jobs is not None and ref in size_jobs:
            job.design = {"size_job": ref, "options": dict(size_jobs[ref])}
            job.design_source = f"job {ref} (srbdesign size)"
        else:
            dpath = (resolver.base / ref) if not Path(ref).is_absolute() else Path(ref)
            if not dpath.is_file():
                col.bad(where["design"], ref, "the name of a size job of this config or a design file "
                        f"(no such job, and no file {dpath})")
            else:
                from srbdesign.io.design import read_design

                try:
                    job.design = {"document": read_design(dpath)}
                    job.design_source = ref
                except ConfigError as err:
                    col.add(where["design"], str(err))
    elif "pga" in where and "beta" not in where:
        if "target" not in where:
            col.add(f"{jpath}.target", "missing, expected the acceleration target [g] (to size with pga)")
        job.design = {"size_here": True}
        job.design_source = "sized here (srbdesign size)"
    elif "beta" in where:
        job.design = {"as_given": True}
        job.design_source = "bearing options"
        if not job.invalid:
            _dry_bearing(col, jpath, o)
    else:
        col.add(jpath, "no design to verify: give design (a size job's name or a design file), "
                "pga and target (to size first), or the bearing with beta")


def _values(col, path: str, raw: Any, checker) -> list | None:
    if isinstance(raw, dict):
        keys = set(raw)
        if keys != {"start", "stop", "step"}:
            col.bad(path, raw, "a list of numbers or {start, stop, step}")
            return None
        try:
            a, b, s = (as_number(raw[k]) for k in ("start", "stop", "step"))
        except _Bad:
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
        good, x = _check_value(col, f"{path}[{j}]", checker, v)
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
        good, v = _check_value(col, f"{path}.{key}", SWEEP_OVERRIDE_KEYS[opt], val)
        ok &= good
        out[opt] = v
    return out if ok else None


def _label(overrides: dict) -> str:
    return ", ".join(f"{sw.symbol(k)} = {v:g}" for k, v in overrides.items())


def _check_sweep(col, job: Job, where, jpath, resolver) -> None:
    o = job.options
    s: dict[str, Any] = {"name": job.name}
    param = o.get("parameter")
    if "parameter" in job.invalid or "values" in job.invalid:
        return
    if param is None:
        col.add(f"{jpath}.parameter", "missing, expected a parameter to sweep: "
                + ", ".join(sorted(set(sw.ALIASES))))
        return
    opt = sw.ALIASES.get(param)
    if opt is None:
        col.bad(where["parameter"], param, "a parameter to sweep: " + ", ".join(sorted(set(sw.ALIASES)))
                + _hint(param, sw.ALIASES))
        return
    s["parameter"] = opt
    if "values" not in o:
        col.add(f"{jpath}.values", "missing, expected a list of numbers or {start, stop, step}")
        return
    values = _values(col, where["values"], o["values"], SWEEP_OVERRIDE_KEYS[opt])
    if values is None:
        return
    s["values"] = values
    # series
    series_raw = o.get("series")
    series: list[dict] = []
    if series_raw is None:
        series = [{"label": "", "overrides": {}}]
    elif isinstance(series_raw, dict) and set(series_raw) <= {"parameter", "values"} and "parameter" in series_raw:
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
    if not series:
        return
    s["series"] = series
    # baseline
    if "baseline" in o:
        ov = _overrides(col, where["baseline"], o["baseline"], extra=("name",))
        if ov is not None:
            s["baseline"] = {"label": o["baseline"].get("name") or _label(ov), "overrides": ov}
    s["compare"] = o.get("compare")
    if s["compare"] is not None and "baseline" not in o:
        col.add(where["compare"], "needs a baseline (the model the indices compare against)")
    base = {k: v for k, v in o.items() if k in BEARING_KEYS or k in HARMONIC_KEYS or k == "scale_pga"}
    s["base"] = base
    s["target"] = o.get("target")
    for k, v in SWEEP_BETA_DEFAULTS.items():
        s[k] = o.get(k, v)
    s["loops"] = o.get("loops", True)
    records_mode = "records" in where
    if records_mode:
        if opt in HARMONIC_KEYS:
            col.add(where["parameter"], f"got {param!r}, expected a bearing parameter or scale_pga "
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
        s["pga_lines"] = o.get("pga_lines")
        if s["pga_lines"] is not None:
            s["pga_lines"] = _values(col, where["pga_lines"], s["pga_lines"], POS_G)
    else:
        if opt == "scale_pga":
            col.add(where["parameter"], "got 'scale_pga', expected a harmonic or bearing parameter "
                    "(scale_pga needs records)")
        for k in ("loops_records", "spectra", "spectra_records", "spectra_damping", "pga_lines"):
            if k in o:
                col.add(where[k], "only for a records sweep (give records)")
        for k in ("amplitude", "period"):
            have = k in where or opt == k or all(k in ser["overrides"] for ser in series)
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
    # every point must make a valid bearing
    if "series" in s and not job.invalid:
        seen = set()
        for ser in series:
            for v in values:
                pt = sw.merge_options(sw.merge_options(base, ser["overrides"]), {opt: v})
                for label, opts in (("", pt), (" (baseline)", sw.merge_options(pt, s.get("baseline", {}).get("overrides", {})))):
                    key = tuple(sorted((k, val) for k, val in opts.items() if k in BEARING_KEYS))
                    if key in seen:
                        continue
                    seen.add(key)
                    before = len(col.problems)
                    _dry_bearing(col, jpath, opts, label)
                    if len(col.problems) > before:
                        break
    job.sweep = s
