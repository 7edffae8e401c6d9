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

import re
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Callable

from srbdesign.errors import ConfigError
from srbdesign.options import (
    BEARING_KEYS,
    DESIGN_CHECK_OPTIONS,
    INVALID,
    OPTIONS,
    Checker,
    boolean,
    choice,
    gear_radii,
    num,
    str_list,
    text,
)
from srbdesign.study.collector import Collector, check_value, dry_bearing
from srbdesign.study.motion_keys import MOTION_KEYS, prepare_job_records
from srbdesign.study.record_resolver import RecordResolver, check_pair_keys, is_pair_job
from srbdesign.study.spectrum_keys import SPECTRUM_KEYS, prepare_job_spectrum
from srbdesign.study.sweep_config import HARMONIC_KEYS, check_sweep

KINDS = ("size", "verify", "analyze", "sweep")
NAME_RE = re.compile(r"^[A-Za-z0-9][A-Za-z0-9._-]*$")
OUTPUT_MARKER_FILE = ".srbdesign-output"
FORMATS = ("png", "svg")


def _checks(*names: str) -> dict[str, Checker]:
    """The checks of options defined in :data:`srbdesign.options.OPTIONS` (one definition each)."""
    return {name: OPTIONS[name].check for name in names}


RECORD_KEYS: dict[str, Callable] = {"records_dir": text, **_checks("scale_pga"),
                                    "on_missing": choice("error", "skip")}
COMMON_KEYS: dict[str, Callable] = {"name": text, "kind": choice(*KINDS), "title": text}
BETA_SEARCH_KEYS: dict[str, Checker] = _checks("beta_tol", "beta_max", "scan_step")
#: Options of the harmonic check when a job sizes (size jobs, verify jobs sizing first).
SIZING_KEYS = _checks("pga", "target", "period", "ramp_time", "duration", "slope_step")

#: property bounds (ASCE 7-16 17.2.8.4) and the displacement capacity (as in design files)
CHECK_OPTION_KEYS = _checks(*DESIGN_CHECK_OPTIONS)

#: each key of a job -> its check (None: a block checked by its own code: values, series, floor, ...)
KeyChecks = dict[str, Callable[[Any], Any] | None]
SIZE_KEYS: KeyChecks = {**COMMON_KEYS, **{k: v for k, v in BEARING_KEYS.items() if k != "beta"}, **SIZING_KEYS,
             **BETA_SEARCH_KEYS, "gear_radii": gear_radii, **_checks("flywheel_mass", "vertical_factor"),
             **CHECK_OPTION_KEYS}
VERIFY_KEYS: KeyChecks = {**COMMON_KEYS, **BEARING_KEYS, **RECORD_KEYS, "records": str_list, "design": text,
               **SIZING_KEYS, **_checks("beta_max", "tolerance", "criterion"), "adjust": boolean,
               **_checks("beta_tol"), "record_figures": boolean, "floor": None, **CHECK_OPTION_KEYS,
               **_checks("residual_limit", "mce_scale"), "gear_radii": gear_radii, "bidirectional": boolean,
               **_checks("angle", "angles"), "y": OPTIONS["bearing_y"].check,
               **MOTION_KEYS, **SPECTRUM_KEYS, "vertical": boolean, **_checks("vertical_scale")}
ANALYZE_KEYS: KeyChecks = {**COMMON_KEYS, **BEARING_KEYS, **HARMONIC_KEYS, **RECORD_KEYS, "record": text,
                           "vertical": lambda v: v if isinstance(v, bool) else text(v),
                           **_checks("vertical_scale")}
SWEEP_KEYS: KeyChecks = {**COMMON_KEYS, **BEARING_KEYS, **HARMONIC_KEYS, **RECORD_KEYS, **BETA_SEARCH_KEYS,
              "records": str_list, "parameter": text, "values": None, "series": None, "baseline": None,
              "compare": choice("err", "r"), **_checks("target"), "max_beta": boolean, "loops": boolean,
              "loops_ranges": None, "loops_records": str_list, "spectra": boolean,
              "spectra_records": str_list, "spectra_damping": num("a damping ratio in [0, 1)", 0, 0.99),
              "pga_lines": None, "platform_spectrum": SPECTRUM_KEYS["platform_spectrum"]}
KIND_KEYS: dict[str, KeyChecks] = {"size": SIZE_KEYS, "verify": VERIFY_KEYS, "analyze": ANALYZE_KEYS, "sweep": SWEEP_KEYS}
TOP_KEYS = ("name", "title", "description", "formats", "defaults", "jobs")
ALL_JOB_KEYS = sorted({k for keys in KIND_KEYS.values() for k in keys} | {"bearing"})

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
    design: dict | None = None                        # verify: {design_file: document}, {size_job, options}, ...
    design_source: str | None = None
    sweep: dict | None = None                         # sweep: the normalised sweep definition
    invalid: set = field(default_factory=set)         # keys given with a value that failed its check
    scaling: Any = None                               # verify: the target-spectrum SuiteScaling
    spectra: Any = None                               # verify: (SpectrumOptions, RequiredSpectrum) or None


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

def _read_mapping(col: Collector, path: str, block: Any, allowed: dict) -> dict:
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
                ok, v = check_value(col, bpath, BEARING_KEYS[bkey], bval)
                out[bkey] = (v if ok else INVALID, bpath)
            continue
        if not isinstance(key, str) or key not in allowed:
            col.unknown(path, key, list(allowed) + ["bearing"])
            continue
        checker = allowed[key]
        if checker is None:  # structured keys, checked by their kind
            out[key] = (value, kpath)
            continue
        ok, v = check_value(col, kpath, checker, value)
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
    col = Collector()
    if not isinstance(raw, dict):
        raise ConfigError("expected a mapping with a 'jobs' list", p)
    for key in raw:
        if key not in TOP_KEYS:
            col.unknown("", key, TOP_KEYS)
    name, title, description, formats = _top_level(col, raw, p)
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
        read = _read_job(col, i, jr, defaults, title, names)
        if read is None:
            continue
        job, where = read
        checker = {"size": _check_size, "verify": _check_verify, "analyze": _check_analyze,
                   "sweep": check_sweep}[job.kind]
        if job.kind == "verify":
            pending_verify.append((job, where, jpath))
        else:
            checker(col, job, where, jpath, resolver)
        if job.kind == "size":
            size_jobs[job.name] = job.options
        jobs.append(job)
    for job, where, jpath in pending_verify:
        _check_verify(col, job, where, jpath, resolver, size_jobs)
    if col.problems:
        raise ConfigError(col.located(lines), p)
    return Config(p, name, title, description, tuple(formats), jobs)


def _top_level(col: Collector, raw: dict, p: Path) -> tuple[str, str, str, list[str]]:
    """The config's name, title, description and figure formats (defaults where a value is bad)."""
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
    return name, title, description, formats


def _read_job(col: Collector, i: int, jr: Any, defaults: dict, title: str,
              names: dict[str, int]) -> tuple[Job, dict[str, str]] | None:
    """Job ``i``: its kind, options (the defaults it accepts, then its own) and name (recorded
    in ``names``), and where each option was given; None when it has no valid kind."""
    jpath = f"jobs[{i}]"
    if not isinstance(jr, dict):
        col.bad(jpath, jr, "a mapping with kind: size, verify, analyze or sweep")
        return None
    kind = jr.get("kind")
    if kind not in KINDS:
        if "kind" not in jr:
            col.add(f"{jpath}.kind", "missing, expected one of " + ", ".join(KINDS))
        else:
            col.bad(f"{jpath}.kind", kind, "one of " + ", ".join(KINDS))
        return None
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
    return job, where


def _merge(defaults: dict, own: dict, allowed: dict) -> dict:
    """Defaults the job's kind accepts, then the job's own options (alternatives such as
    friction/friction_ratio replace each other: :func:`srbdesign.design.analysis.merge_options`)."""
    from srbdesign.design.analysis import merge_options

    return merge_options({k: v for k, v in defaults.items() if k in allowed}, own)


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
                _job_verticals(col, job, where, resolver)
    else:
        for k in ("amplitude", "period"):
            if k not in where:
                col.add(f"{jpath}.{k}", f"missing, expected {HARMONIC_KEYS[k].expected} (or give record)")
    if not job.invalid:
        dry_bearing(col, jpath, o)


def _resolve_carets(col, where, o: dict, resolver, pairs: bool):
    """A verify job's ``records`` as :meth:`RecordResolver.resolve` (``resolve_pairs`` for a
    pair job) resolves them, in their order, where an entry ``H^V`` (``A+B^V``) names one record
    (pair) ``H`` with the vertical ``V`` (as on the command line, docs/vertical.md): the
    resolved motions, missing IDs and warnings, or None after adding the problems."""
    from srbdesign.errors import InputError
    from srbdesign.io.vertical import read_vertical, split_spec, with_vertical

    path, on_missing = where["records"], o.get("on_missing", "error")
    run = resolver.resolve_pairs if pairs else resolver.resolve
    groups: list[tuple[list[str], str | None]] = []  # runs of plain specs, and each caret spec alone
    for spec in o["records"]:
        try:
            h, v = split_spec(spec)
        except InputError as err:
            col.add(path, str(err))
            return None
        if v is None and groups and groups[-1][1] is None:
            groups[-1][0].append(h)
        else:
            groups.append(([h], v))
    motions: list = []
    missing: list = []
    warnings: list[str] = []
    for specs, v in groups:
        found = run(col, path, specs, o, on_missing if v is None else "error")
        if found is None:
            return None
        if v is not None:
            if len(found[0]) != 1:
                col.bad(path, f"{specs[0]}^{v}", f"one {'record pair' if pairs else 'record'} before the "
                        f"^ (a vertical goes with one motion; {specs[0]} names {len(found[0])})")
                return None
            try:
                up, notes = read_vertical(v, resolver.directory(o))
                one, more = with_vertical(found[0][0], up, o.get("vertical_scale"))
            except InputError as err:
                col.add(path, f"{specs[0]}^{v}: {err}")
                return None
            found = ([one], found[1], [*found[2], *notes, *more])
        motions.extend(found[0])
        missing.extend(m for m in found[1] if m not in missing)
        warnings.extend(found[2])
    return motions, missing, warnings


def _job_verticals(col, job: Job, where, resolver) -> None:
    """``vertical`` (verify: true, each record's ``X-up`` file; analyze: true or a file) and
    ``vertical_scale``: the job's records with their vertical components (docs/vertical.md)."""
    from srbdesign.errors import InputError
    from srbdesign.io.vertical import attach_own_verticals, read_vertical, with_vertical

    o = job.options
    v = o.get("vertical")
    if v is None or v is False:
        if "vertical_scale" in o and not any(getattr(m, "vertical", None) is not None for m in job.records):
            col.bad(where["vertical_scale"], o["vertical_scale"], "only with vertical (a vertical component)")
        return
    if not job.records or job.invalid:
        return
    directory = resolver.directory(o)
    try:
        if v is True:  # those without an explicit H^V vertical take their own X-up
            given = {i: m for i, m in enumerate(job.records) if getattr(m, "vertical", None) is not None}
            rest, notes = attach_own_verticals([m for i, m in enumerate(job.records) if i not in given],
                                               directory, o.get("vertical_scale"))
            it = iter(rest)
            records = [given[i] if i in given else next(it) for i in range(len(job.records))]
        else:
            up, notes = read_vertical(str(v), directory)
            one, more = with_vertical(job.records[0], up, o.get("vertical_scale"))
            records, notes = [one], notes + more
    except InputError as err:
        col.add(where["vertical"], str(err))
        return
    job.records = records
    job.record_warnings = list(job.record_warnings) + notes


def _check_verify(col, job: Job, where, jpath, resolver, size_jobs=None) -> None:
    o = job.options
    if "records" not in where:
        col.add(f"{jpath}.records", "missing, expected a list of records (IDs such as FF-7, sets, paths)")
    elif "records" in o and is_pair_job(o):
        check_pair_keys(col, where, o, True)
        pairs = _resolve_carets(col, where, o, resolver, True)
        if pairs is not None:
            job.records, job.missing, job.record_warnings = pairs
            if not job.records:
                col.bad(where["records"], o["records"], "at least one available record pair")
    elif "records" in o:
        check_pair_keys(col, where, o, False)
        recs = _resolve_carets(col, where, o, resolver, False)
        if recs is not None:
            job.records, job.missing, job.record_warnings = recs
            if not job.records:
                col.bad(where["records"], o["records"], "at least one available record")
    _job_verticals(col, job, where, resolver)
    prepare_job_records(col, job, where, resolver.base, check_value)
    prepare_job_spectrum(col, job, where, resolver.base)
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
                from srbdesign.design.design_file import read_design

                try:
                    job.design = {"design_file": read_design(dpath)}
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
            dry_bearing(col, jpath, o)
    else:
        col.add(jpath, "no design to verify: give design (a size job's name or a design file), "
                "pga and target (to size first), or the bearing with beta")
