"""What a command imports: the cheap commands load only what they use (docs/performance.md).

Each case runs the command in a fresh interpreter (a subprocess: this test process has loaded
everything already) and lists the modules loaded when it exits. Import cost, not time, is what
is held here: a module that is not loaded costs nothing on any machine.
"""

from __future__ import annotations

import json
import subprocess
import sys

import pytest

# Runs the CLI as ``python -m srbdesign ARGS`` would and prints the loaded top-level packages and
# srbdesign modules as JSON on the last line, whatever the exit code.
_PROBE = """
import atexit, json, runpy, sys
def _report():
    mods = sorted(m for m in sys.modules if m.split(".")[0] in
                  ("numpy", "rich", "yaml", "matplotlib", "srbdesign", "scipy", "PIL", "typer"))
    sys.stdout.write("\\n" + json.dumps(mods) + "\\n")
atexit.register(_report)
sys.argv = ["srbdesign", *json.loads(sys.argv[1])]
runpy.run_module("srbdesign", run_name="__main__", alter_sys=True)
"""


def _loaded(args: list[str], tmp_path) -> tuple[int, set[str]]:
    res = subprocess.run([sys.executable, "-c", _PROBE, json.dumps(args)], cwd=tmp_path,
                         capture_output=True, text=True, timeout=120)
    return res.returncode, set(json.loads(res.stdout.strip().splitlines()[-1]))


def _packages(mods: set[str]) -> set[str]:
    return {m.split(".")[0] for m in mods}


@pytest.mark.parametrize("args", [["--version"], ["-h"], ["size", "-h"]], ids=["version", "help", "size-help"])
def test_version_and_help_load_no_numerics(args, tmp_path):
    """``--version`` and ``-h`` read no file and compute nothing: no numpy, no rich, no YAML, no
    plotting, and none of srbdesign's numerics, readers or figures."""
    code, mods = _loaded(args, tmp_path)
    assert code == 0
    assert _packages(mods) & {"numpy", "rich", "yaml", "matplotlib", "scipy", "PIL"} == set(), mods
    heavy = {m for m in mods if m.startswith(("srbdesign.core", "srbdesign.design", "srbdesign.report",
                                              "srbdesign.study"))}
    assert heavy == set()


def test_version_is_answered_before_the_command_line_is_imported(tmp_path):
    """``srbdesign --version`` alone loads neither typer nor any srbdesign module but the
    package itself, and prints exactly what the typer ``--version`` option prints (the option
    still answers ``--version`` given with other arguments)."""
    from typer.testing import CliRunner

    from srbdesign.cli import app

    code, mods = _loaded(["--version"], tmp_path)
    assert code == 0 and "typer" not in mods
    assert {m for m in mods if m.startswith("srbdesign.")} <= {"srbdesign.__main__", "srbdesign.exports"}
    fast = subprocess.run([sys.executable, "-m", "srbdesign", "--version"], cwd=tmp_path, capture_output=True,
                          text=True, timeout=60)
    assert fast.returncode == 0 and fast.stderr == ""
    assert fast.stdout == CliRunner().invoke(app, ["--version"]).stdout
    code, mods = _loaded(["-h"], tmp_path)
    assert code == 0 and "typer" in mods


def test_size_json_loads_no_tables_yaml_or_plotting(tmp_path):
    """``size --no-out --json`` needs the numerics (numpy, the kernel) and JSON, nothing else: no
    rich tables, no YAML (no design file is written), no matplotlib, no verification or records."""
    code, mods = _loaded(["size", "--pga", "0.4", "--target", "0.1", "--no-out", "--json"], tmp_path)
    assert code == 0
    assert "numpy" in mods and "srbdesign.design.sizing" in mods  # it did run the sizing
    assert _packages(mods) & {"yaml", "matplotlib", "scipy", "PIL", "pydantic"} == set()
    assert "rich.table" not in mods
    for unused in ("srbdesign.design.verification", "srbdesign.design.spectrum_scaling", "srbdesign.io.catalog",
                   "srbdesign.design.design_file", "srbdesign.report", "srbdesign.study"):
        assert unused not in mods


def test_analyze_default_sampling_matches_the_core():
    """The CLI repeats the core's default sampling of eq (16) (so that ``-h`` needs no numpy)."""
    from srbdesign.cli.analyze import DEFAULT_SAMPLES_PER_CYCLE as CLI_DEFAULT
    from srbdesign.core.excitation import DEFAULT_SAMPLES_PER_CYCLE

    assert CLI_DEFAULT == DEFAULT_SAMPLES_PER_CYCLE
