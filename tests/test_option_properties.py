"""Every option, every road, hostile values: the command line, a batch config and the Python
API give a result or one clear refusal (``Error: --flag = ...`` on one line, exit 1;
``jobs[i].key: got ...`` in a config; a ParameterError naming the keyword in the API), never a
traceback, a hang or a silently passing design.

The oracle is the option's one checker, :data:`srbdesign.options.OPTIONS` ``[name].check``:
what it refuses, every road refuses, naming the option as that road spells it; what it accepts,
every road takes to a result or to a refusal of the combination (a DesignError, a budget).
The batch-config road runs every option against every hostile value (one validation per road
collects them all); the command line and the API take bounded, derandomised hypothesis samples
(each accepted value is a full run) and every refused value once (refusals come before any run).
"""

from __future__ import annotations

import contextlib
import json
import math
import signal

import pytest
import yaml
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st
from typer.testing import CliRunner

import srbdesign
from records_fixtures import at2_text, synthetic_motion
from srbdesign.cli import app
from srbdesign.errors import ParameterError, SrbdesignError
from srbdesign.options import OPTIONS, BadValue

#: values a hostile caller passes (Python / YAML): signs, zero, non-finite, extremes, wrong types
HOSTILE = [-1, 0, -0.5, 0.5, 3, math.nan, math.inf, -math.inf, 1e300, 1e-300, -1e-300, "x", "",
           "1:2", True, [1], [1, 2, 3, 4], {"a": 1}]
#: what a hostile user types on the command line
TYPED = ["-1", "0", "0.5", "3", "nan", "inf", "-inf", "1e300", "1e-300", "x", "", "1,2", "1:2", "0:90:30"]

#: the command-line type of each option (typer), the rest are floats
CLI_TYPES = {"srbs": int, "skip_rows": int, "criterion": str, "friction_bounds": str, "inertance_bounds": str,
             "angles": str, "bearing_y": str, "gear_radii": str, "scale_band": str, "design_spectrum": str,
             "scaling": str, "units": str, "time_column": str, "column": str, "modes": str,
             "friction_model": str, "samples_per_cycle": int}

SIZE = ["mass", "srbs", "theta_u", "theta_l", "friction", "friction_ratio", "arc_radius", "arc_range",
        "roller_mass_ratio", "pga", "target", "period", "ramp_time", "duration", "slope_step", "beta_tol",
        "beta_max", "scan_step", "flywheel_mass", "gear_radii", "friction_bounds", "inertance_bounds", "capacity",
        "friction_model", "vertical_factor", "friction_stiffness"]
VERIFY = ["mass", "srbs", "theta_u", "theta_l", "friction", "friction_ratio", "arc_radius", "arc_range",
          "roller_mass_ratio", "beta", "pga", "target", "friction_bounds", "inertance_bounds", "capacity",
          "tolerance", "criterion", "scale_pga", "residual_limit", "gear_radii", "beta_tol", "mce_scale",
          "friction_model", "friction_stiffness"]
ANALYZE = ["amplitude", "period", "ramp_time", "duration", "samples_per_cycle"]
TEXT = ["dt", "time_column", "column", "units", "skip_rows"]
SCALING = ["design_spectrum", "scale_band", "scaling", "max_scale"]
PAIRS = ["angle", "angles", "bearing_y"]
FLOOR = ["floor_period", "floor_damping", "floor_participation", "modes"]
#: the end stops (docs/end-stops.md): each against a bearing with stops (the others given), so
#: that an accepted value runs the stop kernel; a size run (its harmonic check meets the stops)
STOPS = ["stop", "stop_stiffness", "stop_restitution", "stop_damping", "stop_rating"]
#: the end stop every value of the stops road completes (D_s [m], k_s [N/m])
STOP_BASE = {"stop": 0.02, "stop_stiffness": 1e6}
#: options no road of this module gives a value to, and why
ELSEWHERE = {"target_spectrum": "a file path (its reader is fuzzed in test_records_fuzz)",
             "max_scale_error": "a flag on the command line (a boolean key in configs, checked below)",
             "bidirectional": "a flag on the command line (a boolean key in configs, checked below)",
             "vertical": "a switch of verify, a file of analyze record (the loader and its refusals: "
                         "tests/test_vertical_inputs.py)",
             "vertical_scale": "applies only beside a vertical component (tests/test_vertical_inputs.py)"}
#: the command line's flags where a command spells an option otherwise
FLOOR_FLAGS = {"floor_period": "--period", "floor_damping": "--damping", "modes": "--modes"}
FLOOR_KEYS = {"floor_period": "period", "floor_damping": "damping", "floor_participation": "participation",
              "modes": "modes"}

CASES = {"config": 0, "cli": 0, "api": 0, "accepted": 0}


@pytest.fixture(scope="module", autouse=True)
def command_built_once():
    """typer builds the click command of the app on every invoke (~70 ms); here once, for the
    thousand invocations of this module."""
    import typer.testing

    built = typer.main.get_command(app)
    original = typer.testing._get_command
    with pytest.MonkeyPatch.context() as mp:
        mp.setattr(typer.testing, "_get_command", lambda a: built if a is app else original(a))
        yield


def test_every_option_has_a_road():
    roads = set(SIZE + VERIFY + ANALYZE + TEXT + SCALING + PAIRS + FLOOR + STOPS) | set(ELSEWHERE)
    assert roads == set(OPTIONS)


def accepted(name, value) -> bool:
    try:
        OPTIONS[name].check(value)
    except BadValue:
        return False
    return True


@contextlib.contextmanager
def no_hang(seconds: float = 60.0):
    """Fail (rather than hang the suite) when one case runs longer than ``seconds``."""
    def alarm(*_):
        raise TimeoutError(f"no result within {seconds:g} s: a hang")
    old = signal.signal(signal.SIGALRM, alarm)
    signal.setitimer(signal.ITIMER_REAL, seconds)
    try:
        yield
    finally:
        signal.setitimer(signal.ITIMER_REAL, 0)
        signal.signal(signal.SIGALRM, old)


@pytest.fixture(scope="module")
def site(tmp_path_factory):
    """A design file (sized once), a records folder with a short FF-7 and its pair, a CSV record."""
    root = tmp_path_factory.mktemp("options")
    recs = root / "records"
    recs.mkdir()
    (recs / "FF-7_SYNTH-N.AT2").write_text(at2_text(synthetic_motion(1, 600)))
    (recs / "FF-7-pair_SYNTH-E.AT2").write_text(at2_text(synthetic_motion(2, 600)))
    values = synthetic_motion(3, 600)
    (root / "t.csv").write_text("t,acc\n" + "".join(f"{0.01 * i:.2f},{v:.7E}\n" for i, v in enumerate(values)))
    design = root / "design.yaml"
    res = CliRunner().invoke(app, ["size", "--pga", "0.4", "--target", "0.1", "--out", str(design)])
    assert res.exit_code == 0, res.output
    LOADED["design"] = srbdesign.load_design(design)
    LOADED["pairs"] = srbdesign.resolve_pairs(["FF-7+FF-7-pair"], recs).pairs
    return root, recs, design


LOADED: dict = {}


# --- the batch-config road: every option, every hostile value --------------------------------

def _job(road: str, name: str, value, root):
    """(job mapping, the key path of the value inside the job)."""
    key, where = name, name
    if road == "size":
        job = {"kind": "size", "pga": 0.4, "target": 0.1}
    elif road == "stops":
        job = {"kind": "size", "pga": 0.4, "target": 0.1, **STOP_BASE}
    elif road == "analyze":
        job = {"kind": "analyze", "amplitude": 0.3, "period": 1.0}
    else:
        job = {"kind": "verify", "design": "s", "records": ["FF-7"]}
        if road == "text":
            job.update(records=["t.csv"], time_column=1, column=2)
            if name == "dt":
                del job["time_column"]
        elif road == "scaling":
            job.update(design_spectrum="1.0,0.6", scale_band="0.5:3")
        elif road == "pairs":
            job["records"] = ["FF-7+FF-7-pair"]
            key = where = "y" if name == "bearing_y" else name
        elif road == "floor":
            job["floor"] = {"period": 0.5} if name != "floor_period" else {}
            if name == "modes":
                job["floor"] = {}
            job["floor"][FLOOR_KEYS[name]] = value
            return job, f"floor.{FLOOR_KEYS[name]}"
    job[key] = value
    return job, where


ROADS = {"size": SIZE, "verify": VERIFY, "analyze": ANALYZE, "text": TEXT, "scaling": SCALING,
         "pairs": PAIRS, "floor": FLOOR, "stops": STOPS, "flags": ["max_scale_error", "bidirectional"]}


@pytest.mark.parametrize("road", list(ROADS))
def test_every_hostile_value_in_a_batch_config(site, road):
    """One config of one job per (option, value); its validation lists exactly the values the
    option's checker refuses, each by its key path (and never a traceback)."""
    root, _, _ = site
    # jobs[0] sizes the design every verify job names (read once, not a file a job)
    jobs, expect = [{"name": "s", "kind": "size", "pga": 0.4, "target": 0.1}], []
    for name in ROADS[road]:
        for value in HOSTILE:
            if road == "flags":
                job, where = {"kind": "verify", "design": "s", "records": ["FF-7"],
                              "design_spectrum": "1.0,0.6", "scale_band": "0.5:3", name: value}, name
            else:
                job, where = _job(road, name, value, root)
            jobs.append({"name": f"j{len(jobs)}", **job})
            expect.append((f"jobs[{len(jobs) - 1}].{where}", accepted(name, value), name, value))
    cfg = root / f"{road}.yaml"
    cfg.write_text(yaml.safe_dump({"name": road, "defaults": {"records_dir": "records"}, "jobs": jobs}))
    res = CliRunner().invoke(app, ["run", str(cfg), "--check"])
    assert "Traceback" not in res.output and res.exception is None or isinstance(res.exception, SystemExit)
    problems = res.stderr
    for path, ok, name, value in expect:
        CASES["config"] += 1
        said = f"{path}: got " in problems or f"{path}: " in problems
        assert said != ok, (path, name, value, [p for p in problems.splitlines() if path in p])


# --- the command line and the API ------------------------------------------------------------

def _cli_args(road: str, name: str, typed: str, site):
    root, recs, design = site
    flag = FLOOR_FLAGS.get(name, OPTIONS[name].flag)
    if road == "size":
        base = ["size", "--pga", "0.4", "--target", "0.1", "--no-out", "--json"]
    elif road == "stops":
        base = ["size", "--pga", "0.4", "--target", "0.1", "--no-out", "--json"]
        for key, value in STOP_BASE.items():
            base += [OPTIONS[key].flag, str(value)]
    elif road == "analyze":
        base = ["analyze", "harmonic", "--amplitude", "0.3", "--period", "1", "--json"]
    elif road == "text":
        base = ["records", "convert", str(root / "t.csv"), "--out", str(root / "t-out.yaml"), "--force",
                "--json", "--column", "2"] + ([] if name == "dt" else ["--time-column", "1"])
    elif road == "floor":
        base = ["records", "floor", "FF-7", "--records-dir", str(recs), "--json"] + (
            [] if name in ("floor_period", "modes") else ["--period", "0.5"])
    else:
        base = ["verify", "--design", str(design), "--records-dir", str(recs), "--json", "--records",
                "FF-7+FF-7-pair" if road == "pairs" else "FF-7"]
        if road == "scaling":
            base += ["--design-spectrum", "1.0,0.6", "--scale-band", "0.5:3"]
    args = [a for a in base if True]
    # an option the base gives is replaced, not repeated
    if flag in args:
        i = args.index(flag)
        del args[i:i + 2]
    return args + [flag, typed], flag


def _typed_value(name: str, typed: str):
    """The value typer hands over, or None where typer itself refuses it (a usage error, exit 2)."""
    kind = CLI_TYPES.get(name, float)
    try:
        return kind(typed)
    except ValueError:
        return None


#: options a command has no flag for (its config key and keyword take them)
NO_FLAG = {("size", "scan_step"), ("floor", "floor_participation")}


def check_cli(road: str, name: str, typed: str, site) -> None:
    if (road, name) in NO_FLAG:
        return
    args, flag = _cli_args(road, name, typed, site)
    value = _typed_value(name, typed)
    CASES["cli"] += 1
    with no_hang():
        res = CliRunner().invoke(app, args)
    assert "Traceback" not in res.output and (res.exception is None or isinstance(res.exception, SystemExit)), \
        (args, res.output)
    if value is None:
        assert res.exit_code == 2, (args, res.output)  # typer: "Invalid value for --srbs"
        return
    err = [ln for ln in res.stderr.splitlines() if ln.startswith("Error:")]
    if not accepted(name, value):
        assert res.exit_code == 1 and len(err) == 1 and err[0].startswith(f"Error: {flag} = "), (args, res.output)
        return
    CASES["accepted"] += 1
    assert res.exit_code in (0, 1), (args, res.output)
    if res.exit_code == 1 and not err:  # a verification that fails prints its result
        assert json.loads(res.stdout)["final_passed"] is False, (args, res.output)


def _api_call(road: str, name: str, value, site):
    """(callable, the name its refusal must start with)."""
    root, recs, design = site
    d = LOADED["design"]
    if road in ("size", "stops"):
        kw = {"pga": 0.4, "target": 0.1, "scan_step": 0.1, **(STOP_BASE if road == "stops" else {}), name: value}
        return (lambda: srbdesign.size(**kw)), name
    if road == "verify":
        return (lambda: srbdesign.verify(d, ["FF-7"], records_dir=recs, **{name: value})), name
    if road == "text":
        from srbdesign.design import TextOptions

        kw = {"column": 2, "time_column": None if name == "dt" else 1, name: value}
        return (lambda: srbdesign.read_record(root / "t.csv", TextOptions(**kw))), name
    if road == "scaling":
        if name == "design_spectrum":
            return (lambda: srbdesign.design.parse_design_spectrum(value)), name
        kw = {"target_spectrum": srbdesign.design_target(1.0, 0.6), "scale_band": (0.5, 3.0),
              {"scaling": "scaling", "max_scale": "max_scale", "scale_band": "scale_band"}[name]: value}
        return (lambda: srbdesign.verify(d, ["FF-7"], records_dir=recs, **kw)), name
    if road == "pairs":
        from srbdesign.design.motion_runs import orientations_deg

        pairs = LOADED["pairs"]
        if name == "angle":
            return (lambda: srbdesign.design.verify_records(d, pairs, angles_deg=[value])), "angles_deg"
        if name == "angles":
            return (lambda: orientations_deg(None, value)), name
        return (lambda: srbdesign.design.verify_records(d, pairs, bearing_y=value)), name
    if road == "floor":
        if name == "modes":
            return (lambda: srbdesign.verify(d, ["FF-7"], records_dir=recs, modes=value)), name
        mode = {"floor_period": 0.5, "floor_damping": 0.05, "floor_participation": 1.0, name: value}
        which = FLOOR_KEYS[name]
        return (lambda: srbdesign.verify(d, ["FF-7"], records_dir=recs, modes=[tuple(mode.values())])), \
            f"modes (mode 1) {which}"
    raise AssertionError(road)


def check_api(road: str, name: str, value, site) -> None:
    if road == "analyze":
        return  # amplitude [g] has no keyword API (Harmonic takes A_g in m/s^2); period & co: size
    call, spelled = _api_call(road, name, value, site)
    CASES["api"] += 1
    CASES["accepted"] += accepted(name, value)
    try:
        with no_hang():
            call()
    except ParameterError as err:
        if not accepted(name, value) and not (road == "floor" and name == "modes" and
                                              isinstance(value, (list, tuple))):
            assert str(err).startswith(f"{spelled} = "), (name, value, str(err))
        return
    except SrbdesignError:
        assert accepted(name, value) or (road == "floor" and name == "modes"), (name, value)
        return
    assert accepted(name, value) or (road == "floor" and name == "modes" and not isinstance(value, str)) \
        or (road == "pairs" and name == "bearing_y" and not value), (name, value, "accepted")


ROAD_CASES = [(road, name) for road, names in ROADS.items() if road != "flags" for name in names]


@pytest.mark.parametrize("road, name", ROAD_CASES, ids=[f"{r}-{n}" for r, n in ROAD_CASES])
def test_every_refused_value_is_refused_on_the_command_line_and_in_the_api(site, road, name):
    """Every typed value the option refuses, on the command line; every hostile Python value it
    refuses, in the API: refusals come before any run, so all of them are cheap."""
    for typed in TYPED:
        value = _typed_value(name, typed)
        if value is None or not accepted(name, value):
            check_cli(road, name, typed, site)
    for value in HOSTILE:
        if not accepted(name, value):
            check_api(road, name, value, site)


PROPERTY = settings(max_examples=40, deadline=None, derandomize=True,
                    suppress_health_check=[HealthCheck.too_slow, HealthCheck.function_scoped_fixture])
#: the hostile values each option accepts (every one of them a full run: sampled)
ACCEPTED_TYPED = [(road, name, typed) for road, name in ROAD_CASES for typed in TYPED
                  if (road, name) not in NO_FLAG and _typed_value(name, typed) is not None
                  and accepted(name, _typed_value(name, typed))]
ACCEPTED_VALUES = [(road, name, value) for road, name in ROAD_CASES if road != "analyze"
                   for value in HOSTILE if accepted(name, value)]


@PROPERTY
@given(case=st.sampled_from(ACCEPTED_TYPED))
def test_any_accepted_typed_value_is_a_result_or_one_error(site, case):
    """Accepted values run to the end: a result, a failing verification, or one Error line
    (a design that cannot be sized, a budget), never a traceback or a hang."""
    check_cli(case[0], case[1], case[2], site)


@PROPERTY
@given(case=st.sampled_from(ACCEPTED_VALUES))
def test_any_accepted_api_value_is_a_result_or_an_srbdesign_error(site, case):
    check_api(case[0], case[1], case[2], site)


def test_cases_run(site):
    """The number of cases this module ran (printed with -s; the report cites it)."""
    print(f"\noption property cases: {CASES}")
    assert sum(CASES.values()) > 0
