"""Fault injection on the worker pool of ``srbdesign run``: a worker (or the fork server it
was forked from) killed mid-run fails only its own tasks (one retry, then reported), never a
BrokenProcessPool traceback; and workers and fork server never outlive a parent killed with
SIGKILL."""

from __future__ import annotations

import json
import os
import signal
import subprocess
import sys
import textwrap
import time
from pathlib import Path

import pytest

from srbdesign.study.pool import LOST, execute

LINUX = sys.platform.startswith("linux") and Path("/proc/self/stat").exists()


def _die_on(item):
    """Square ``item``; SIGKILL this worker for ``"die"``, and for ``("once", path)`` the first
    time only (the marker file records that it died once)."""
    if item == "die":
        os.kill(os.getpid(), signal.SIGKILL)
    if isinstance(item, tuple):
        marker = Path(item[1])
        if not marker.exists():
            marker.write_text("died once\n")
            os.kill(os.getpid(), signal.SIGKILL)
        return ("ok", "retried")
    return ("ok", item * item)


def test_a_worker_killed_once_is_retried_and_every_result_kept(tmp_path):
    items = [1, 2, ("once", str(tmp_path / "m")), 3, 4, 5]
    assert execute(_die_on, items, 2) == [("ok", 1), ("ok", 4), ("ok", "retried"),
                                          ("ok", 9), ("ok", 16), ("ok", 25)]


def test_a_task_that_always_kills_its_worker_fails_alone(tmp_path):
    """Chunks of 2: the task after "die" in its chunk never started, so it is not blamed."""
    items = [1, 2, "die", 3, 4, 5, 6]
    out = execute(_die_on, items, 2, chunksize=2)
    assert out[2] == ("error", LOST, None)
    assert [r for i, r in enumerate(out) if i != 2] == [("ok", x * x) for x in (1, 2, 3, 4, 5, 6)]


# --- end to end: srbdesign run with 2 workers ----------------------------------------------------

REPO = Path(__file__).resolve().parents[1]
# a sweep of 12 harmonic points and a quick analyze job: ~6 s of work in one process, so that
# the calling process (which runs the front of the task list while the pool starts) cannot
# finish it before a loaded machine's fork server has forked the workers (at 60 s a point,
# ~2 s of work, it once did: "no workers seen")
SLOW = textwrap.dedent("""
    name: workers
    defaults:
      bearing: {theta_u: 0, theta_l: 3, friction: 550, arc_radius: 0.1, roller_mass_ratio: 0.005}
      ramp_time: 2
      duration: 180
      samples_per_cycle: 2000
    jobs:
      - {name: a, kind: analyze, amplitude: 0.3, period: 1, beta: 0.2}
      - {name: s, kind: sweep, parameter: beta, values: [0, 0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8, 0.9, 1.0, 1.1], amplitude: 0.3, period: 1}
""")


def _procs() -> list[tuple[int, int, bytes]]:
    """(pid, parent pid, command line) of every process."""
    out = []
    for d in Path("/proc").iterdir():
        if d.name.isdigit():
            try:
                stat = (d / "stat").read_text()
                cmd = (d / "cmdline").read_bytes()
            except OSError:
                continue
            out.append((int(d.name), int(stat.rsplit(")", 1)[1].split()[1]), cmd))
    return out


def _server(pid: int) -> int | None:
    """The fork server ``pid`` started (its command line runs multiprocessing's forkserver)."""
    return next((p for p, ppid, cmd in _procs() if ppid == pid and b"forkserver" in cmd), None)


def _children(pid: int) -> list[int]:
    """Worker processes of ``pid``: forked from its fork server, or spawned (their command
    line runs multiprocessing's spawn)."""
    server = _server(pid)
    return [p for p, ppid, cmd in _procs()
            if (server is not None and ppid == server) or (ppid == pid and b"spawn_main" in cmd)]


def _alive(pid: int) -> bool:
    try:
        state = Path(f"/proc/{pid}/stat").read_text().rsplit(")", 1)[1].split()[0]
    except OSError:
        return False
    return state != "Z"


def _start_run(tmp_path) -> tuple[subprocess.Popen, list[int], Path]:
    cfg = tmp_path / "workers.yaml"
    cfg.write_text(SLOW)
    out = tmp_path / "out"
    # output to a file, not a pipe: orphaned workers would hold a pipe open
    with open(tmp_path / "stderr.txt", "w") as err:
        proc = subprocess.Popen([sys.executable, "-m", "srbdesign", "run", str(cfg), "--out", str(out),
                                 "--jobs", "2"], stdout=subprocess.DEVNULL, stderr=err)
    deadline = time.monotonic() + 60
    while len(kids := _children(proc.pid)) < 2:
        if proc.poll() is not None or time.monotonic() > deadline:
            proc.kill()
            pytest.fail(f"no workers seen: {(tmp_path / 'stderr.txt').read_text()}")
        time.sleep(0.05)
    return proc, kids, out


@pytest.mark.skipif(not LINUX, reason="reads the process table in /proc")
def test_a_worker_killed_by_pid_loses_nothing(tmp_path):
    """A worker SIGKILLed mid-run (as soon as it is seen: importing, or running its first
    tasks): its tasks are run again in a fresh pool; the run finishes, every job's result is
    there, and no traceback reaches the user."""
    proc, kids, out = _start_run(tmp_path)
    killed = None
    while killed is None and proc.poll() is None:  # at once: the harmonic runs take milliseconds
        for pid in _children(proc.pid) or kids:
            try:
                os.kill(pid, signal.SIGKILL)
                killed = pid
                break
            except ProcessLookupError:
                continue
    assert killed is not None, "the run ended before a worker could be killed"
    proc.wait(timeout=120)
    err = (tmp_path / "stderr.txt").read_text()
    assert "Traceback" not in err and "BrokenProcessPool" not in err, err
    assert proc.returncode == 0, err
    summary = json.loads((out / "summary.json").read_text())
    assert [(j["name"], j["status"]) for j in summary["jobs"]] == [("a", "ok"), ("s", "ok")]
    points = json.loads((out / "jobs" / "s.json").read_text())["series"][0]["points"]
    assert len(points) == 12


@pytest.mark.skipif(not LINUX, reason="reads the process table in /proc")
@pytest.mark.parametrize("method", ["forkserver", "spawn"])
def test_workers_die_with_a_killed_parent(tmp_path, monkeypatch, method):
    """SIGKILL of ``srbdesign run``: its workers (forked from the fork server, or spawned, the
    fallback where there is no fork server) and the fork server are gone within 2 s (the
    workers' thread waiting on their parent sentinel; the spawned ones' death signal), not
    after their tasks (~50 s of work left)."""
    monkeypatch.setenv("SRBDESIGN_START_METHOD", method)
    proc, kids, _ = _start_run(tmp_path)
    server = _server(proc.pid)
    assert (server is not None) == (method == "forkserver")
    proc.send_signal(signal.SIGKILL)
    proc.wait()
    watched = kids + ([server] if server is not None else [])
    deadline = time.monotonic() + 2.0
    while any(_alive(k) for k in watched) and time.monotonic() < deadline:
        time.sleep(0.05)
    assert not [k for k in watched if _alive(k)]


@pytest.mark.skipif(not LINUX, reason="reads the process table in /proc")
def test_a_killed_fork_server_loses_nothing(tmp_path):
    """SIGKILL of the fork server mid-run: its workers die with it (PR_SET_PDEATHSIG), the
    tasks they ran go to a fresh pool forked from a fresh server (multiprocessing starts one
    again), and the run finishes with every result and no traceback."""
    proc, kids, out = _start_run(tmp_path)
    server = _server(proc.pid)
    assert server is not None
    os.kill(server, signal.SIGKILL)
    deadline = time.monotonic() + 2.0
    while any(_alive(k) for k in kids) and time.monotonic() < deadline:
        time.sleep(0.05)
    assert not [k for k in kids if _alive(k)]  # the death signal: gone with the server
    proc.wait(timeout=120)
    err = (tmp_path / "stderr.txt").read_text()
    assert "Traceback" not in err and "BrokenProcessPool" not in err, err
    assert proc.returncode == 0, err
    points = json.loads((out / "jobs" / "s.json").read_text())["series"][0]["points"]
    assert len(points) == 12


def test_the_worker_initializer_travels_by_name():
    """Unpickling a function imports its module; the worker arms its death signal first, so a
    module-level initializer is sent as (module, name) and resolved after (a closure or lambda
    as itself)."""
    from srbdesign.study import pool, runner

    assert pool._by_name(runner._init_worker) == ("srbdesign.study.runner", "_init_worker")
    f = lambda registry: None  # noqa: E731
    assert pool._by_name(f) is f and pool._by_name(None) is None


def test_jobs_1_starts_no_server_and_no_pool(tmp_path, monkeypatch):
    """``--jobs 1`` runs everything in the calling process: neither the fork server nor a
    pool is started (both replaced by a failure here), and the run's results are complete."""
    from typer.testing import CliRunner

    from srbdesign.cli import app
    from srbdesign.study import pool

    def refuse(*args, **kwargs):
        raise AssertionError("--jobs 1 started a worker process")

    monkeypatch.setattr(pool, "start_server", refuse)
    monkeypatch.setattr(pool, "Pool", refuse)
    cfg = tmp_path / "one.yaml"
    cfg.write_text(SLOW.replace("duration: 180", "duration: 5"))
    res = CliRunner().invoke(app, ["run", str(cfg), "--out", str(tmp_path / "out"), "--jobs", "1"])
    assert res.exit_code == 0, res.output
    summary = json.loads((tmp_path / "out" / "summary.json").read_text())
    assert [(j["name"], j["status"]) for j in summary["jobs"]] == [("a", "ok"), ("s", "ok")]


def test_the_design_example_without_jobs_starts_no_server_and_no_pool(tmp_path, monkeypatch):
    """Without ``--jobs`` the design example (2 jobs, 4 figures) runs in the calling process:
    neither the fork server nor a pool is started (both replaced by a failure here). Starting the
    server at launch and drawing the figures in its workers was measured slower in wall time and
    dearer in CPU (docs/performance.md, sixth pass), so ``pool_pays`` decides alone; its largest
    estimate here, two figures of ~0.2 s of CPU left, is far below the 1.33 s a pool needs on 2
    cores, and it is measured in CPU seconds, so other processes' load does not raise it (no
    tolerance: a start is a failure)."""
    from typer.testing import CliRunner

    from srbdesign.cli import app
    from srbdesign.study import pool

    def refuse(*args, **kwargs):
        raise AssertionError("the design example without --jobs started a worker process")

    monkeypatch.setattr(pool, "start_server", refuse)
    monkeypatch.setattr(pool, "Pool", refuse)
    # as in a fresh ``srbdesign`` process: no fork server yet (an earlier test of this process
    # may have started one, which lowers the break-even to 0.33 s of work)
    monkeypatch.setattr(pool, "_SERVER_T0", None)
    monkeypatch.setattr(os, "cpu_count", lambda: 2)  # the reference machine: a pool is possible
    cfg = Path(__file__).resolve().parents[1] / "configs" / "paper-design-example.yaml"
    res = CliRunner().invoke(app, ["run", str(cfg), "--out", str(tmp_path / "out")])
    assert res.exit_code == 0, res.output
    summary = json.loads((tmp_path / "out" / "summary.json").read_text())
    assert [(j["name"], j["status"]) for j in summary["jobs"]] == [("size", "ok"), ("verify", "ok")]
    assert len(list((tmp_path / "out" / "figures").rglob("*.png"))) == 4  # 2 a job (size: search, loops; verify: peaks, FF-7)
