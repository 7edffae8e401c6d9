"""Fault injection: runs killed at random points, full disks, a second run on the same
folder, a user's folder under --force, colliding table names, unwritable outputs.

What must hold after each fault: every file left is complete (JSON parses, CSV tables start with
the srbdesign marker, PNG ends with its IEND chunk) or absent, and a summary exists only for a
finished run, listing files that exist."""

from __future__ import annotations

import json
import os
import random
import signal
import subprocess
import sys
import textwrap
import time
from pathlib import Path

import pytest
from typer.testing import CliRunner

from srbdesign.cli import app
from srbdesign.errors import OutputExistsError
from srbdesign.study.outdir import prepare_output, release

REPO = Path(__file__).resolve().parents[1]
EXAMPLES = REPO / "records" / "examples"
CONFIG = textwrap.dedent(f"""
    name: faults
    defaults:
      records_dir: {EXAMPLES}
      bearing: {{theta_u: 0, theta_l: 3, friction: 550, arc_radius: 0.1, roller_mass_ratio: 0.005}}
      ramp_time: 2
      duration: 8
    jobs:
      - {{name: a1, kind: analyze, amplitude: 0.3, period: 1, beta: 0.2}}
      - {{name: v, kind: verify, beta: 0.2, target: 0.1, records: [pulse.yaml, sine-burst.yaml], tolerance: 5}}
      - {{name: s, kind: sweep, parameter: beta, values: [0, 0.2, 0.4], amplitude: 0.3, period: 1}}
""")


def _config(tmp_path, text=CONFIG):
    p = tmp_path / "faults.yaml"
    p.write_text(text)
    return p


def _run_cli(*args):
    return subprocess.run([sys.executable, "-m", "srbdesign", *map(str, args)],
                          capture_output=True, text=True, timeout=120)


def _complete(p: Path) -> bool:
    data = p.read_bytes()
    if p.suffix == ".json" or p.name == ".srbdesign-manifest":
        json.loads(data)
        return True
    if p.suffix == ".csv":
        return data.startswith(b"# written by srbdesign") and data.endswith(b"\n")
    if p.suffix == ".png":
        return data.endswith(b"IEND\xaeB`\x82")
    return True


def _check_folder(out: Path) -> None:
    for p in out.rglob("*"):
        if p.is_file() and not p.name.endswith(".tmp"):
            assert _complete(p), p
    summary = out / "summary.json"
    if summary.exists():
        body = json.loads(summary.read_text())
        for job in body["jobs"]:
            for f in job["files"]:
                assert (out / f).is_file(), f"summary lists {f}, which is not there"


def test_killed_reruns_leave_complete_files_and_no_stale_summary(tmp_path):
    """A complete run, then reruns SIGKILLed after random delays (seeded: reproducible)."""
    cfg, out = _config(tmp_path), tmp_path / "out"
    r = _run_cli("run", cfg, "--out", out, "--jobs", "1")
    assert r.returncode == 0, r.stderr
    rng = random.Random(14)
    for _ in range(3):
        proc = subprocess.Popen([sys.executable, "-m", "srbdesign", "run", str(cfg), "--out", str(out),
                                 "--jobs", "1"], stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        time.sleep(rng.uniform(0.5, 4.0))
        proc.send_signal(signal.SIGKILL)
        proc.wait()
        _check_folder(out)
    r = _run_cli("run", cfg, "--out", out, "--jobs", "1")
    assert r.returncode == 0, r.stderr
    assert not list(out.rglob(".*.tmp"))  # the next run clears what a killed one left
    _check_folder(out)


def test_a_second_run_on_the_same_folder_refuses_naming_the_first(tmp_path):
    out = tmp_path / "out"
    holder = subprocess.Popen(
        [sys.executable, "-c", "import sys, time; from srbdesign.study.outdir import prepare_output;"
         f"prepare_output({str(out)!r}); print('locked', flush=True); time.sleep(60)"],
        stdout=subprocess.PIPE, text=True)
    try:
        assert holder.stdout.readline().strip() == "locked"
        with pytest.raises(OutputExistsError, match=rf"another srbdesign run is writing into this "
                                                     rf"folder \(pid {holder.pid}, started "):
            prepare_output(out)
    finally:
        holder.kill()
        holder.wait()
    prepare_output(out)  # the lock dies with its process
    release(out)


def test_force_keeps_the_users_own_folders(tmp_path):
    """--force on a folder that was not srbdesign's writes the results but deletes nothing."""
    out = tmp_path / "mine"
    for sub in ("jobs", "tables", "figures"):
        (out / sub).mkdir(parents=True)
        (out / sub / "notes.txt").write_text("my own\n")
    r = _run_cli("run", _config(tmp_path), "--out", out, "--jobs", "1", "--force")
    assert r.returncode == 0, r.stderr
    assert all((out / sub / "notes.txt").read_text() == "my own\n" for sub in ("jobs", "tables", "figures"))
    # a rerun removes what srbdesign wrote (its manifest), still not the user's files
    r = _run_cli("run", _config(tmp_path), "--out", out, "--jobs", "1")
    assert r.returncode == 0, r.stderr
    assert (out / "jobs" / "notes.txt").exists() and (out / "tables" / "v_records.csv").exists()


def test_colliding_table_names_are_refused(tmp_path):
    """Jobs ``v`` (verify: tables/v_records.csv) and ``v_records`` (analyze: the same file)."""
    text = CONFIG + "  - {name: v_records, kind: analyze, amplitude: 0.3, period: 1, beta: 0.2}\n"
    r = _run_cli("run", _config(tmp_path, text), "--out", tmp_path / "o", "--jobs", "1")
    assert r.returncode == 1
    assert "jobs 'v' and 'v_records' would both write tables/v_records.csv" in r.stderr
    assert "Traceback" not in r.stderr


SIZE = ["size", "--pga", "0.4", "--target", "0.15", "--mass", "1000", "--theta-u", "0",
        "--friction-ratio", "0.05", "--period", "1"]


@pytest.mark.parametrize("out, message", [
    ("/dev/full", "Error: /dev/full: cannot write (No space left on device)"),
    ("/proc/srbdesign-x/design.yaml", "Error: /proc/srbdesign-x/design.yaml: cannot write"),
])
def test_unwritable_outputs_are_one_error_line(out, message):
    if not Path(out.split("/srbdesign-x")[0]).exists():
        pytest.skip(f"{out}: not on this system")
    r = CliRunner().invoke(app, [*SIZE, "--out", out])
    assert r.exit_code == 1 and r.stderr.strip().splitlines()[-1].startswith(message), r.stderr
    assert "Traceback" not in r.stderr


def test_size_keeps_an_edited_design_and_replaces_only_its_own(tmp_path):
    """size replaces its own sealed file, refuses an edited one and a user's notes (the words
    'written by srbdesign' in them notwithstanding), and --force overrides."""
    p = tmp_path / "design.yaml"
    runner = CliRunner()
    assert runner.invoke(app, [*SIZE, "--out", str(p)]).exit_code == 0
    assert runner.invoke(app, [*SIZE, "--out", str(p)]).exit_code == 0  # its own: replaced
    p.write_text(p.read_text().replace("mass_kg: 1000.0", "mass_kg: 1000.5"))
    r = runner.invoke(app, [*SIZE, "--out", str(p)])
    assert r.exit_code == 1 and "edited since" in r.stderr
    notes = tmp_path / "notes.yaml"
    notes.write_text("todo: compare with the design written by srbdesign\n")
    r = runner.invoke(app, [*SIZE, "--out", str(notes)])
    assert r.exit_code == 1 and "not written by srbdesign" in r.stderr
    assert runner.invoke(app, [*SIZE, "--out", str(p), "--force"]).exit_code == 0


def test_yaml_bomb_in_a_design_is_one_error_line(tmp_path):
    from tests.test_safe_files import BOMB

    p = tmp_path / "bomb.yaml"
    p.write_text(BOMB)
    r = CliRunner().invoke(app, ["verify", "--design", str(p), "--records", "FF-7"])
    assert r.exit_code == 1 and "alias bomb" in r.stderr and "Traceback" not in r.stderr


def test_jobs_above_the_cpu_count_are_capped(tmp_path):
    r = CliRunner().invoke(app, ["run", str(_config(tmp_path)), "--check", "--jobs", "1000"])
    assert r.exit_code == 0, r.output
    assert f"--jobs 1000: capped at the {os.cpu_count()} CPU cores" in r.stderr
