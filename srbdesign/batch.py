"""Batch configs for ``srbdesign run``: load, validate (every problem at once), run in parallel,
write deterministic results.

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

Execution: every job (and every sweep point) becomes a task; tasks run in a process pool
(``jobs`` workers) or in this process (``jobs=1``); results are merged by task key, so the
output does not depend on the number of workers or on the order tasks finish.
"""

from __future__ import annotations

import csv
import difflib
import math
import os
import re
import shutil
import traceback
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Callable

from srbdesign import sweep as sw
from srbdesign.errors import ConfigError, OutputExistsError, SrbdesignError
from srbdesign.io.files import MARKER

KINDS = ("size", "verify", "analyze", "sweep")
NAME_RE = re.compile(r"^[A-Za-z0-9][A-Za-z0-9._-]*$")
ID_RE = re.compile(r"^(FF|NF)-(\d+)$", re.IGNORECASE)
OUTPUT_MARKER_FILE = ".srbdesign-output"
FORMATS = ("png", "svg")


# --- value checks ------------------------------------------------------------------------------

INVALID = object()  #: placeholder of a value that failed its check (no follow-up "missing")


class _Bad(Exception):
    """A value that does not fit; ``str`` is what was expected."""


def _number(value: Any) -> float:
    if isinstance(value, bool) or not isinstance(value, (int, float)):
        if isinstance(value, str):
            try:
                float(value)
            except ValueError:
                pass
            else:
                raise _Bad("a number, not text (YAML reads 1.0e3 as text: write 1.0e+3)")
        raise _Bad("a number")
    v = float(value)
    if not math.isfinite(v):
        raise _Bad("a finite number")
    return v


def num(expected: str, lo: float | None = None, hi: float | None = None, lo_open: bool = False):
    """Checker of a number in [lo, hi] (``lo_open``: lo excluded)."""
    def check(value):
        try:
            v = _number(value)
        except _Bad as bad:
            raise _Bad(f"{bad} ({expected})" if str(bad) != "a number" else expected) from None
        if lo is not None and (v < lo or (lo_open and v == lo)):
            raise _Bad(expected)
        if hi is not None and v > hi:
            raise _Bad(expected)
        return v
    check.expected = expected
    return check


def integer(expected: str, lo: int):
    def check(value):
        if isinstance(value, bool) or not isinstance(value, int) or value < lo:
            raise _Bad(expected)
        return int(value)
    check.expected = expected
    return check


def choice(*options: str):
    expected = "one of " + ", ".join(options)

    def check(value):
        if not isinstance(value, str) or value.lower() not in options:
            raise _Bad(expected)
        return value.lower()
    check.expected = expected
    return check


def boolean(value):
    if not isinstance(value, bool):
        raise _Bad("true or false")
    return value


boolean.expected = "true or false"


def text(value):
    if not isinstance(value, str) or not value.strip():
        raise _Bad("a text")
    return value


text.expected = "a text"


def str_list(value):
    if isinstance(value, str):
        value = [value]
    if not isinstance(value, list) or not value or not all(isinstance(v, (str, int)) for v in value):
        raise _Bad("a record or a list of records (IDs such as FF-7, sets far-field / near-fault / all, paths, globs)")
    return [str(v) for v in value]


str_list.expected = "a list of records"


def gear_radii(value):
    if isinstance(value, str):
        value = [p.strip() for p in value.split(",")]
        try:
            value = [float(p) for p in value]
        except ValueError:
            raise _Bad("four radii r_gw, r_rp, r_fp, r_fw [m]") from None
    if not isinstance(value, list) or len(value) != 4:
        raise _Bad("four radii r_gw, r_rp, r_fp, r_fw [m]")
    out = []
    for v in value:
        try:
            x = _number(v)
        except _Bad:
            raise _Bad("four radii r_gw, r_rp, r_fp, r_fw [m]") from None
        if x <= 0:
            raise _Bad("four positive radii r_gw, r_rp, r_fp, r_fw [m]")
        out.append(x)
    return tuple(out)


gear_radii.expected = "four radii [m]"


POS_G = num("a positive acceleration [g]", 0, lo_open=True)
POS_S = num("a positive time [s]", 0, lo_open=True)
NONNEG_S = num("zero or a positive time [s]", 0)
ANGLE = num("an angle in [0, 15] deg", 0, 15)

BEARING_KEYS: dict[str, Callable] = {
    "mass": num("a positive mass [kg]", 0, lo_open=True),
    "srbs": integer("a whole number of friction bearings, at least 1", 1),
    "theta_u": ANGLE,
    "theta_l": ANGLE,
    "friction": num("zero or a positive friction force per bearing [N]", 0),
    "friction_ratio": num("zero or a positive friction ratio mu* [-]", 0),
    "arc_radius": num("a positive arc radius [m]", 0, lo_open=True),
    "arc_range": num("a positive arc range [m]", 0, lo_open=True),
    "roller_mass_ratio": num("zero or a positive roller mass ratio R_m [-]", 0),
    "beta": num("zero or a positive inertance ratio beta [-]", 0),
}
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

SIZE_KEYS = {**COMMON_KEYS, **{k: v for k, v in BEARING_KEYS.items() if k != "beta"},
             "pga": POS_G, "target": POS_G, "period": POS_S, "ramp_time": NONNEG_S, "duration": POS_S,
             "slope_step": num("zero or a positive slope step [deg]", 0), **BETA_SEARCH_KEYS,
             "gear_radii": gear_radii, "flywheel_mass": num("a positive flywheel mass [kg]", 0, lo_open=True)}
VERIFY_KEYS = {**COMMON_KEYS, **BEARING_KEYS, **RECORD_KEYS, "records": str_list, "design": text,
               "pga": POS_G, "target": POS_G, "period": POS_S,
               "tolerance": num("zero or a positive fraction (0.2 = 20 %)", 0),
               "criterion": choice("auto", "max", "mean"), "adjust": boolean,
               "beta_tol": num("a positive tolerance on beta", 0, lo_open=True),
               "record_figures": boolean}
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
SWEEP_BETA_DEFAULTS = {"beta_tol": 1e-3, "scan_step": 0.05, "beta_max": 2.0}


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
    resolver = _RecordResolver(p.parent, records_dir)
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
    friction/friction_ratio replace each other: :func:`srbdesign.workflow.merge_options`)."""
    from srbdesign.workflow import merge_options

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
    elif "records" in o:
        recs = resolver.resolve(col, where["records"], o["records"], o, o.get("on_missing", "error"))
        if recs is not None:
            job.records, job.missing, job.record_warnings = recs
            if not job.records:
                col.bad(where["records"], o["records"], "at least one available record")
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
            a, b, s = (_number(raw[k]) for k in ("start", "stop", "step"))
        except _Bad:
            col.bad(path, raw, "numbers start, stop and step")
            return None
        if s <= 0 or b < a:
            col.bad(path, raw, "step > 0 and stop >= start")
            return None
        n = int(math.floor((b - a) / s + 1e-9))
        raw = [round(a + j * s, 12) for j in range(n + 1)]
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
                if recs is not None and (_norm_id(rid) or rid) not in names:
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


def _norm_id(spec: str) -> str | None:
    m = ID_RE.fullmatch(str(spec).strip())
    return None if m is None else f"{m.group(1).upper()}-{int(m.group(2))}"


class _RecordResolver:
    """Resolve record specs once per (directory, spec); relative directories against the config's folder."""

    def __init__(self, base: Path, override: str | Path | None):
        self.base = base
        self.override = override
        self._cache: dict = {}

    def directory(self, opts: dict) -> Path:
        from srbdesign.io.records import records_dir

        if self.override is not None:
            return Path(self.override)
        rd = opts.get("records_dir")
        if rd is not None:
            rp = Path(rd)
            return rp if rp.is_absolute() else self.base / rp
        return records_dir(None)

    def resolve(self, col: _Collector, path: str, specs: list[str], opts: dict, on_missing: str):
        """(records, missing IDs, warnings), or None after adding problems."""
        from srbdesign.errors import InputError
        from srbdesign.io.records import catalog_by_id, resolve_records

        directory = self.directory(opts)
        records, missing, warnings, ok = [], [], [], True
        seen = set()
        for spec in specs:
            key = (str(directory), spec)
            if key not in self._cache:
                try:
                    self._cache[key] = resolve_records([spec], directory)
                except InputError as err:
                    self._cache[key] = err
            res = self._cache[key]
            if isinstance(res, Exception):
                ident = _norm_id(spec)
                if on_missing == "skip" and ident is not None and ident in catalog_by_id():
                    missing.append(ident)
                    continue
                col.add(path, str(res))
                ok = False
                continue
            for m in res.missing:
                if m not in missing:
                    missing.append(m)
            warnings.extend(res.warnings)
            for rec in res.records:
                k = rec.path or rec.name
                if k not in seen:
                    seen.add(k)
                    records.append(rec)
        if not ok:
            return None
        scale = opts.get("scale_pga")
        if scale is not None:
            records = [r.scaled_to_pga(scale) for r in records]
        present = {r.name for r in records}
        return records, [m for m in missing if m not in present], warnings


# --- tasks -------------------------------------------------------------------------------------

def record_key(rec) -> str:
    """Registry key of a (possibly scaled) record."""
    return f"{rec.path or rec.name}|{rec.metadata.get('scale_factor', 1.0)!r}"


def record_info(rec) -> dict:
    """Per-record columns of tables: id, set, PGA [g], PGV [m/s]."""
    from srbdesign.workflow import record_set

    return {"id": rec.name, "set": record_set(rec), "pga_g": rec.pga_g, "pgv_mps": rec.pgv_mps}


_REGISTRY: dict = {}


def _init_worker(registry: dict) -> None:
    global _REGISTRY
    _REGISTRY = registry


def _run(task: tuple) -> tuple:
    """Worker entry: ("ok", result) or ("error", message, traceback or None)."""
    try:
        return ("ok", _dispatch(task))
    except SrbdesignError as err:
        return ("error", str(err), None)
    except Exception as err:  # a bug: keep the other jobs, show the traceback
        return ("error", f"internal error ({type(err).__name__}: {err})", traceback.format_exc())


def _dispatch(task: tuple):
    kind = task[0]
    if kind in ("sim", "max_beta"):
        return sw.run_task(task, _REGISTRY)
    if kind == "spectrum":
        from srbdesign.core.spectrum import response_spectrum

        name, dt, acc = _REGISTRY[task[1]]
        sp = response_spectrum(acc, dt, damping=task[2])
        return {"periods_s": sp.periods.tolist(), "psa_g": (sp.psa / sw.G).tolist()}
    if kind == "job":
        return _run_job(task[1])
    if kind == "figure":
        return draw_figure(task[1], task[2])
    raise ValueError(f"unknown task {kind!r}")


def _size_options(o: dict):
    from srbdesign.workflow import SizeOptions

    return SizeOptions(**{k: o.get(k) for k in (
        "pga", "target", "mass", "srbs", "theta_u", "theta_l", "friction", "friction_ratio", "arc_radius",
        "arc_range", "roller_mass_ratio", "period", "ramp_time", "duration", "slope_step", "beta_tol",
        "beta_max", "scan_step", "gear_radii", "flywheel_mass")})


def _run_job(payload: dict) -> dict:
    """One size, verify or analyze job (in edge units); the loops for the figures ride along."""
    from srbdesign.workflow import size

    kind, o = payload["kind"], payload["options"]
    if kind == "size":
        doc = size(_size_options(o))
        loops = _size_loops(doc)
        return {"doc": doc, "plot": {"loops": loops}}
    if kind == "verify":
        return _run_verify(payload)
    if kind == "analyze":
        from srbdesign.core.excitation import SampledExcitation
        from srbdesign.workflow import analyze, harmonic_info, record_info

        bearing = sw.bearing_from_options(o)
        if payload.get("record") is not None:
            rec = payload["record"]
            exc = SampledExcitation(rec.dt, rec.accel_mps2, rec.name)
            info = record_info(rec)
        else:
            exc = sw.harmonic_from_options(o)
            info = harmonic_info(exc)
        doc, r = analyze(bearing, exc, info)
        loop = sw._last_cycles(r, exc.T_g) if payload.get("record") is None else \
            {"x": r.x, "v": r.v, "a_g": r.a_abs / sw.G}
        hist = {"t": r.t, "x": r.x, "a_g": r.a_abs / sw.G}
        return {"doc": doc, "plot": {"loops": loop, "history": hist}}
    raise ValueError(kind)


def _size_loops(doc: dict) -> dict:
    """Loops (last 3 cycles) of the harmonic check at the design beta and at beta = 0."""
    from srbdesign.core.excitation import Harmonic
    from srbdesign.core.integrator import simulate
    from srbdesign.workflow import bearing_block_to_bearing

    b = bearing_block_to_bearing(doc["bearing"])
    h = doc["harmonic_check"]
    exc = Harmonic(h["A_g_g"] * sw.G, h["T_g_s"], h["T_0_s"], h["T_s"], h["samples_per_cycle"])
    out = {}
    for label, beta in (("ARI", b.beta), ("IRM", 0.0)):
        out[label] = sw._last_cycles(simulate(b.with_beta(beta), exc), exc.T_g)
    return out


def _run_verify(payload: dict) -> dict:
    from srbdesign.workflow import resolve_design, size, verify_design

    o = payload["options"]
    design = payload["design"]
    notes: list[str] = []
    options = {k: o.get(k) for k in ("mass", "srbs", "theta_u", "theta_l", "friction", "friction_ratio",
                                     "arc_radius", "arc_range", "roller_mass_ratio", "beta", "target", "pga")}
    document = None
    if "size_job" in design:
        document = size(_size_options(design["options"]))
        notes += document["warnings"]
    elif "document" in design:
        document = design["document"]
    sizing = {k: o.get(k) for k in ("period", "ramp_time", "duration", "slope_step", "beta_max", "beta_tol")}
    doc_design, overridden, more = resolve_design(document, options, sizing)
    records = payload["records"]
    result, responses = verify_design(
        doc_design, records, tolerance=o.get("tolerance", 0.2), criterion=o.get("criterion", "auto"),
        adjust=bool(o.get("adjust")), beta_tol=o.get("beta_tol", 1e-3), keep_histories=payload["record_figures"])
    for row in result["records"]:
        if row.get("path"):
            row["path"] = os.path.relpath(row["path"], payload["base"])
    result.update({"design_source": payload["design_source"], "overridden": overridden,
                   "missing": payload["missing"], "warnings": notes + more + result["warnings"],
                   "design": {k: doc_design.get(k) for k in ("pga_g", "target_g", "beta")}})
    loops = {}
    for rid, (ari, irm) in responses.items():
        loops[rid] = {"ARI": {"x": ari.x, "v": ari.v, "a_g": ari.a_abs / sw.G, "t": ari.t},
                      "IRM": {"x": irm.x, "v": irm.v, "a_g": irm.a_abs / sw.G, "t": irm.t}}
    return {"doc": result, "plot": {"loops": loops}}


# --- running -----------------------------------------------------------------------------------

@dataclass
class JobResult:
    """What a job produced: its document (JSON), status and the files written."""

    config: str
    name: str
    kind: str
    status: str = "ok"          # ok | error
    error: str | None = None
    traceback: str | None = None
    doc: dict | None = None
    plot: dict | None = None
    files: list = field(default_factory=list)

    @property
    def passed(self) -> bool | None:
        if self.kind != "verify" or self.doc is None:
            return None
        return bool(self.doc.get("final_passed", self.doc.get("passed")))


def _job_tasks(cfg: Config, job: Job) -> list[tuple]:
    if job.kind == "sweep":
        s = dict(job.sweep)
        if job.records:
            s["records"] = [record_key(r) for r in job.records]
            s["missing"] = job.missing
            wanted = {_norm_id(x) or x for x in job.options.get("loops_records", [])}
            s["loops_record_keys"] = {record_key(r) for r in job.records if r.name in wanted}
            job.sweep = s
        tasks = sw.plan(s)
        if job.records and s.get("spectra"):
            tasks += [("spectrum", record_key(r), float(s["spectra_damping"])) for r in job.records]
        return tasks
    payload = {"kind": job.kind, "options": job.options, "config": cfg.name, "job": job.name,
               "base": str(cfg.directory)}
    if job.kind == "verify":
        payload.update(design=job.design, design_source=job.design_source, records=job.records,
                       missing=job.missing,
                       record_figures=job.options.get("record_figures", len(job.records) <= 8))
    if job.kind == "analyze":
        payload["record"] = job.records[0] if job.records else None
    return [("job", _Frozen(payload))]


class _Frozen:
    """A payload that can sit in a task tuple: hashed by identity, pickled by value."""

    def __init__(self, payload: dict):
        self.payload = payload

    def __getitem__(self, key):
        return self.payload[key]

    def get(self, key, default=None):
        return self.payload.get(key, default)


def _as_payload(task):
    return task if not isinstance(task, tuple) or task[0] != "job" else ("job", task[1].payload)


def _execute(tasks: list, n_workers: int, registry: dict, progress: Callable | None,
             chunksize: int | None = None) -> list:
    """Run tasks; results in the order of ``tasks``, whatever the number of workers."""
    if n_workers <= 1 or len(tasks) <= 1:
        _init_worker(registry)
        out = []
        for t in tasks:
            out.append(_run(_as_payload(t)))
            if progress:
                progress(1)
        return out
    from concurrent.futures import ProcessPoolExecutor
    import multiprocessing

    ctx = multiprocessing.get_context("spawn")
    results: list = [None] * len(tasks)
    with ProcessPoolExecutor(max_workers=n_workers, mp_context=ctx, initializer=_init_worker,
                             initargs=(registry,)) as pool:
        chunk = chunksize or max(1, min(16, len(tasks) // (4 * n_workers)))
        for i, res in enumerate(pool.map(_run, [_as_payload(t) for t in tasks], chunksize=chunk)):
            results[i] = res
            if progress:
                progress(1)
    return results


def prepare_output(out: Path, force: bool = False) -> None:
    """Create ``out`` (marked as srbdesign's); refuse a non-empty folder srbdesign did not write.
    A folder srbdesign wrote gets its jobs/, tables/ and figures/ cleared (no stale results)."""
    out = Path(out)
    marker = out / OUTPUT_MARKER_FILE
    if out.exists():
        if not out.is_dir():
            raise OutputExistsError(f"{out}: exists and is not a folder")
        if any(out.iterdir()) and not marker.is_file() and not force:
            raise OutputExistsError(f"{out}: folder exists, is not empty and was not written by "
                                    "srbdesign; not writing into it (choose another --out, or pass --force)")
        for sub in ("jobs", "tables", "figures"):
            if (out / sub).is_dir():
                shutil.rmtree(out / sub)
    out.mkdir(parents=True, exist_ok=True)
    marker.write_text(f"{MARKER} (srbdesign run): results folder\n", encoding="utf-8")


def run_configs(configs: list[Config], outs: list[Path], n_workers: int = 1,
                progress: Callable[[str, int, int], None] | None = None) -> list[list[JobResult]]:
    """Run every job of every config; write the results into ``outs`` (one folder per config).

    ``progress(stage, done_increment, total)`` is called as tasks finish.
    Returns, per config, its job results (in config order).
    """
    from srbdesign import report as report_mod

    registry: dict = {}
    plans: list[tuple[Config, Job, list]] = []
    for cfg in configs:
        for job in cfg.jobs:
            for r in job.records:
                registry[record_key(r)] = (r.name, r.dt, r.accel_mps2)
            plans.append((cfg, job, _job_tasks(cfg, job)))
    unique: list = []
    index: dict = {}
    for _, _, tasks in plans:
        for t in tasks:
            if t not in index:
                index[t] = len(unique)
                unique.append(t)
    total = len(unique)
    tick = (lambda n: progress("running", n, total)) if progress else None
    raw = _execute(unique, n_workers, registry, tick)
    results_by_cfg: dict[str, list[JobResult]] = {c.name: [] for c in configs}
    fig_tasks, fig_owner = [], []
    for cfg, job, tasks in plans:
        jr = JobResult(cfg.name, job.name, job.kind)
        errs = [raw[index[t]] for t in tasks if raw[index[t]][0] == "error"]
        if errs:
            jr.status, jr.error, jr.traceback = "error", errs[0][1], errs[0][2]
        else:
            try:
                jr.doc, jr.plot = _assemble(cfg, job, tasks, [raw[index[t]][1] for t in tasks])
            except SrbdesignError as err:
                jr.status, jr.error = "error", str(err)
        results_by_cfg[cfg.name].append(jr)
        if jr.status == "ok":
            out = outs[configs.index(cfg)]
            try:
                specs = figure_specs({"kind": job.kind, "name": job.name, "title": job.title,
                                      "study": cfg.title, "doc": jr.doc, "plot": jr.plot,
                                      "formats": cfg.formats, "options": job.options, "sweep": job.sweep})
            except Exception as err:  # a bug in the figure code: keep the results
                jr.status, jr.error, jr.traceback = "error", f"figures: {err}", traceback.format_exc()
                specs = []
            for spec in specs:
                fig_tasks.append(("figure", str(out), spec))
                fig_owner.append(jr)
    if progress:
        total = len(unique) + len(fig_tasks)
        progress("figures", 0, total)
    fig_raw = _execute(fig_tasks, n_workers, {}, (lambda n: progress("figures", n, total)) if progress else None,
                       chunksize=1)
    for jr, res in zip(fig_owner, fig_raw):
        if res[0] == "ok":
            jr.files.append(res[1])
        elif jr.status == "ok":
            jr.status, jr.error, jr.traceback = "error", f"figures: {res[1]}", res[2]
    for cfg, out in zip(configs, outs):
        jrs = results_by_cfg[cfg.name]
        _write_outputs(cfg, Path(out), jrs)
        report_mod.write_report(cfg, Path(out), jrs)
        _write_summary(cfg, Path(out), jrs)
    return [results_by_cfg[c.name] for c in configs]


def _assemble(cfg: Config, job: Job, tasks: list, results: list) -> tuple[dict, dict]:
    head = {"name": job.name, "kind": job.kind, "title": job.title}
    if job.kind == "sweep":
        by_key = dict(zip(tasks, results))
        info = {record_key(r): record_info(r) for r in job.records}
        doc, plot = sw.assemble(job.sweep, by_key, info)
        doc["warnings"] = list(job.record_warnings) + doc["warnings"]
        if job.records and job.sweep.get("spectra"):
            plot["spectra"] = {r.name: by_key[("spectrum", record_key(r), float(job.sweep["spectra_damping"]))]
                               for r in job.records}
            plot["spectra_damping"] = job.sweep["spectra_damping"]
        return {**head, **doc}, plot
    res = results[0]
    doc = res["doc"]
    if job.kind in ("verify",):
        doc["warnings"] = list(job.record_warnings) + doc["warnings"]
        if job.missing:
            doc["warnings"].append("missing records (not run): " + ", ".join(job.missing))
    doc = {**head, "options": _plain_options(job.options), **doc}
    return doc, res["plot"]


def _plain_options(o: dict) -> dict:
    return {k: (list(v) if isinstance(v, tuple) else v) for k, v in o.items()}


def _write_outputs(cfg: Config, out: Path, jrs: list[JobResult]) -> None:
    from srbdesign.cli_common import dumps_json  # deterministic JSON (the same as --json)

    (out / "jobs").mkdir(parents=True, exist_ok=True)
    for jr in jrs:
        path = out / "jobs" / f"{jr.name}.json"
        body = jr.doc if jr.status == "ok" else {"name": jr.name, "kind": jr.kind, "status": "error",
                                                  "error": jr.error}
        path.write_text(dumps_json(body) + "\n", encoding="utf-8")
        jr.files.insert(0, f"jobs/{jr.name}.json")
        if jr.status == "ok":
            jr.files[1:1] = _write_tables(out, jr)


def _csv(path: Path, header_note: str, columns: list[str], rows: list[dict]) -> None:
    path.parent.mkdir(parents=True, exist_ok=True)
    with path.open("w", newline="", encoding="utf-8") as fh:
        fh.write(f"# {MARKER}: {header_note}\n")
        w = csv.DictWriter(fh, fieldnames=columns, extrasaction="ignore", lineterminator="\n")
        w.writeheader()
        for r in rows:
            w.writerow({k: ("" if r.get(k) is None else r.get(k)) for k in columns})


VERIFY_COLUMNS = ["id", "set", "pga_g", "pgv_mps", "peak_acceleration_g", "peak_displacement_m",
                  "irm_peak_acceleration_g", "irm_peak_displacement_m", "R_a_pct", "R_d_pct",
                  "left_arc_range", "passed"]


def _write_tables(out: Path, jr: JobResult) -> list[str]:
    d, files = jr.doc, []
    t = out / "tables"
    if jr.kind == "size":
        p = t / f"{jr.name}_beta_search.csv"
        _csv(p, f"srbdesign run, job {jr.name}: beta search (harmonic runs in order)",
             ["beta", "peak_acceleration_g", "peak_displacement_m", "feasible"], d["beta_search"]["trace"])
        files.append(f"tables/{p.name}")
    elif jr.kind == "verify":
        p = t / f"{jr.name}_records.csv"
        _csv(p, f"srbdesign run, job {jr.name}: one row per record", VERIFY_COLUMNS, d["records"])
        files.append(f"tables/{p.name}")
    elif jr.kind == "analyze":
        p = t / f"{jr.name}.csv"
        _csv(p, f"srbdesign run, job {jr.name}: peaks", ["peak_acceleration_g", "peak_displacement_m",
                                                          "left_arc_range", "residual_displacement_m"], [d])
        files.append(f"tables/{p.name}")
    elif jr.kind == "sweep":
        sym = d["symbol"]
        rows = []
        records = d["excitation"]["kind"] == "records"
        idx = d["compare"]["indices"] if d["compare"] else []
        for s in d["series"]:
            for pt in s["points"]:
                base = {"series": s["label"], sym: pt["value"]}
                if records:
                    for r in pt["records"]:
                        rows.append({**base, **r})
                else:
                    row = {**base, **{k: pt[k] for k in ("peak_acceleration_g", "peak_displacement_m",
                                                         "left_arc_range")}}
                    if "baseline" in pt:
                        row["baseline_peak_acceleration_g"] = pt["baseline"]["peak_acceleration_g"]
                        row["baseline_peak_displacement_m"] = pt["baseline"]["peak_displacement_m"]
                    for k in idx:
                        row[k] = pt.get(k)
                    rows.append(row)
        cols = ["series", sym] + (["id", "set", "pga_g", "pgv_mps"] if records else []) + [
            "peak_acceleration_g", "peak_displacement_m", "left_arc_range"]
        if d["baseline"]:
            cols += ["baseline_peak_acceleration_g", "baseline_peak_displacement_m"]
        cols += idx
        p = t / f"{jr.name}.csv"
        _csv(p, f"srbdesign run, job {jr.name}: sweep over {sym}", cols, rows)
        files.append(f"tables/{p.name}")
        mb = [{"series": s["label"], **{k: s["max_beta"].get(k) for k in (
            "beta", "target_g", "peak_acceleration_g", "peak_displacement_m", "capped_at_beta_max", "runs")}}
              for s in d["series"] if "max_beta" in s]
        if mb:
            p = t / f"{jr.name}_max_beta.csv"
            _csv(p, f"srbdesign run, job {jr.name}: largest beta meeting the target (Figure 11 read-out)",
                 ["series", "beta", "target_g", "peak_acceleration_g", "peak_displacement_m",
                  "capped_at_beta_max", "runs"], mb)
            files.append(f"tables/{p.name}")
        spectra = (jr.plot or {}).get("spectra")
        if spectra:
            names = list(spectra)
            periods = spectra[names[0]]["periods_s"]
            rows = [{"period_s": T, **{n: spectra[n]["psa_g"][i] for n in names}} for i, T in enumerate(periods)]
            p = t / f"{jr.name}_spectra.csv"
            _csv(p, f"srbdesign run, job {jr.name}: pseudo-acceleration spectra [g], damping "
                 f"{jr.plot['spectra_damping']:g}", ["period_s"] + names, rows)
            files.append(f"tables/{p.name}")
    return files


def exit_code(jrs: list[JobResult]) -> int:
    """0 when every job ran and every verify job passed, else 1."""
    return 0 if all(j.status == "ok" and j.passed is not False for j in jrs) else 1


def _write_summary(cfg: Config, out: Path, jrs: list[JobResult]) -> None:
    from srbdesign.cli_common import dumps_json

    jobs = []
    for jr in jrs:
        entry: dict[str, Any] = {"name": jr.name, "kind": jr.kind, "status": jr.status}
        if jr.status == "error":
            entry["error"] = jr.error
        if jr.kind == "verify" and jr.doc is not None:
            entry["passed"] = jr.passed
            entry["suite_value_g"] = jr.doc["suite_value_g"]
            entry["limit_g"] = jr.doc["limit_g"]
            entry["missing"] = jr.doc["missing"]
        if jr.kind == "size" and jr.doc is not None:
            entry.update({k: jr.doc[k] for k in ("theta_l_deg", "mu_star", "F_D_N", "beta", "peak_acceleration_g")})
        if jr.kind == "sweep" and jr.doc is not None:
            mb = [s["max_beta"]["beta"] for s in jr.doc["series"] if "max_beta" in s]
            if mb:
                entry["max_beta"] = {s["label"]: s["max_beta"]["beta"] for s in jr.doc["series"]}
        entry["warnings"] = len(jr.doc.get("warnings", [])) if jr.doc else 0
        entry["files"] = list(jr.files)
        jobs.append(entry)
    code = exit_code(jrs)
    body = {"config": cfg.path.name, "name": cfg.name, "title": cfg.title, "ok": code == 0,
            "exit_code": code, "jobs": jobs,
            "report": ["report.md", "report.html"]}
    (out / "summary.json").write_text(dumps_json(body) + "\n", encoding="utf-8")


# --- figures -----------------------------------------------------------------------------------

def _model_color(model: str, cmap: str, shade):
    from srbdesign import plots

    if model == "SRB":
        return plots.SRB_COLOR
    if model == "IRM-SRB" and cmap == "Reds":
        return plots.IRM_COLOR
    return shade


def figure_specs(p: dict) -> list[tuple]:
    """A job's figures as (relative path, plots function name, args, kwargs): one task each."""
    from srbdesign import plots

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
             doc["records"], doc["target_g"], doc["limit_g"])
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
        emit("histories", plots.plot_time_histories, f"{study}: {p['name']}, response histories",
             h["t"], h["a_g"], h["x"])
    elif kind == "sweep":
        if doc["excitation"]["kind"] == "records":
            _record_sweep_figures(p, emit)
        else:
            _harmonic_sweep_figures(p, emit)
    return specs


def draw_figure(out: str, spec: tuple) -> str:
    """Draw one figure spec into the output folder ``out``; return its relative path."""
    from srbdesign import plots

    rel, fn, args, kw = spec
    getattr(plots, fn)(Path(out) / rel, *args, **kw)
    return rel


def plots_arrays(loop: dict):
    return loop["x"], loop["v"], loop["a_g"]


def _fmt_value(v: float) -> str:
    return f"{v:g}"


def _harmonic_sweep_figures(p: dict, emit) -> None:
    from srbdesign import plots

    doc, plot, study, s = p["doc"], p["plot"], p["study"], p["sweep"]
    sym, axis = doc["symbol"], doc["axis"]
    models = {pt["model"] for ser in doc["series"] for pt in ser["points"]}
    cmap = "Reds" if "ARI-SRB" in models else "Blues"
    base_name = doc["baseline"]["name"] if doc["baseline"] else None
    values = doc["values"]
    ranges = s.get("loops_ranges") or [None]
    # loops, one figure per series (and per range of values)
    if s.get("loops", True):
        for i, ser in enumerate(doc["series"]):
            for j, rng in enumerate(ranges):
                vals = [v for v in values if rng is None or rng[0] <= v <= rng[1]]
                colors = plots.shades(cmap, len(vals))
                curves = []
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
                if not curves:
                    continue
                stem = f"loops_{i + 1}" + (f"_{j + 1}" if rng is not None else "")
                where = f" ({ser['label']})" if ser["label"] else ""
                rtxt = f", {sym} {rng[0]:g} to {rng[1]:g}" if rng is not None else ""
                emit(stem, plots.plot_shaded_loops, f"{study}: hysteresis loops{where}{rtxt}, last 3 cycles",
                     curves, legend_title=f"darker = larger {sym}")
    # peaks against the parameter
    scolors = _by_rank(plots.shades(cmap, len(doc["series"]), 0.5, 0.95), _series_keys(doc)) if len(doc["series"]) > 1 else [
        plots.ARI_COLOR if cmap == "Reds" else plots.IRM_COLOR]
    idx = doc["compare"]["indices"] if doc["compare"] else []
    logx = doc["parameter"] == "period" and max(values) / max(min(values), 1e-12) >= 20
    for qty, ylabel, ikey in (("peak_acceleration_g", "peak absolute acceleration [g]", 0),
                              ("peak_displacement_m", "peak displacement x_u [m]", 1)):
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
            if idx and len(doc["series"]) <= 2:
                for pt in ser["points"]:
                    val = pt.get(idx[ikey])
                    if val is not None:
                        ann.append((pt["value"], pt[qty], f"{val:.1f}%", col))
            if qty == "peak_acceleration_g" and "max_beta" in ser and ser["max_beta"].get("beta") is not None:
                mb = ser["max_beta"]
                pts.append((mb["beta"], mb["peak_acceleration_g"],
                            f"max beta {mb['beta']:.3f}" + (f" ({ser['label']})" if ser["label"] else "")))
        hl = []
        if qty == "peak_acceleration_g":
            tgt = doc.get("target_g")
            if tgt is None and any("max_beta" in ser for ser in doc["series"]):
                tgt = doc["series"][0]["max_beta"].get("target_g")
            if tgt is None:
                tgt = _eq10_constant(doc)
            hl.append((tgt, f"target / eq (10) constant {tgt:.4g} g"))
        note = f" ({idx[ikey].replace('_pct', '')} [%] labelled, {doc['compare']['equations']})" if ann else ""
        emit("peak_acceleration" if ikey == 0 else "peak_displacement",
             plots.plot_peaks_vs_parameter,
             f"{study}: {'peak acceleration' if ikey == 0 else 'peak displacement'} vs {sym}{note}",
             axis, ylabel, lines, ann, hl, pts, logx)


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
    b = sw.bearing_from_options(doc["bearing"])
    return b.constant_acceleration / sw.G


def _record_sweep_figures(p: dict, emit) -> None:
    from srbdesign import plots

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
        for (i, v, key), lp in sorted(((k, l) for k, l in plot["loops"].items() if k[2] == rk),
                                      key=lambda kv: (kv[0][0], doc["values"].index(kv[0][1]))):
            j = flat.index(next(f for f in flat if f[0] is doc["series"][i] and f[1]["value"] == v))
            curves.append((labels[j], *plots_arrays(lp), colors[j], "-"))
        emit(f"loops_{ids[rk]}", plots.plot_shaded_loops, f"{study}: {ids[rk]}, hysteresis loops (cf. Figure 22)",
             curves, legend_title=f"darker = later {sym} in the list")
    spectra = plot.get("spectra")
    if spectra:
        damp = plot["spectra_damping"]
        emit("spectra_all", plots.plot_spectra_curves,
             f"{study}: acceleration response spectra, {100 * damp:g} % damping (cf. Figure 19a)",
             [(n, sp["periods_s"], sp["psa_g"]) for n, sp in spectra.items()], labels=len(spectra) <= 10)
        chosen = [_norm_id(x) or x for x in p["options"].get("spectra_records", [])]
        sel = [(n, spectra[n]["periods_s"], spectra[n]["psa_g"]) for n in chosen if n in spectra]
        if sel:
            emit("spectra_selected", plots.plot_spectra_curves,
                 f"{study}: spectra of {', '.join(n for n, _, _ in sel)} (cf. Figure 19b)", sel)
