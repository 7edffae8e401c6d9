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
    assert _packages(mods) & {"numpy", "rich", "yaml", "matplotlib", "scipy", "PIL"} == set(), mods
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
    # the lazy command group: only the command that runs is imported
    assert {m for m in mods if m.startswith("srbdesign.cli.")} == {"srbdesign.cli.common", "srbdesign.cli.size"}


_COMMAND_MODULES = {"srbdesign.cli.analyze", "srbdesign.cli.size", "srbdesign.cli.verify", "srbdesign.cli.records",
                    "srbdesign.cli.records_motions", "srbdesign.cli.run", "srbdesign.cli.sweep"}


@pytest.mark.parametrize(("args", "expected"), [
    (["-h"], set()),
    (["size", "-h"], {"srbdesign.cli.size"}),
    (["analyze", "-h"], {"srbdesign.cli.analyze"}),
    (["records", "-h"], {"srbdesign.cli.records", "srbdesign.cli.records_motions"}),
], ids=["help", "size-help", "analyze-help", "records-help"])
def test_help_imports_only_the_command_shown(args, expected, tmp_path):
    """``-h`` lists the commands from the root group's table without importing any command
    module; a command's help imports that command's module and no other."""
    code, mods = _loaded(args, tmp_path)
    assert code == 0
    assert mods & _COMMAND_MODULES == expected


def test_command_table_is_the_commands_own_help():
    """The root group's table (names, order, the first paragraph ``-h`` shortens) equals what
    the commands themselves say: built the eager way (every command registered on one typer
    app, as typer does), the ``-h`` page is the same character for character, at two widths."""
    import typer
    from typer.testing import CliRunner

    from srbdesign.cli import COMMANDS, SETTINGS, _root, load_command

    eager = typer.Typer(name="srbdesign", no_args_is_help=True, add_completion=False,
                        help="Design sloped rolling-type bearings with an added rotational inerter (ARI-SRB).",
                        **SETTINGS)
    eager.callback()(_root)
    for add, _ in COMMANDS.values():
        add(eager)
    built = typer.main.get_command(eager)
    assert list(built.commands) == list(COMMANDS)
    for name, (_, first_paragraph) in COMMANDS.items():
        command = built.commands[name]
        assert " ".join(command.help.split("\n\n")[0].split()) == first_paragraph, name
        assert command.short_help is None and not command.hidden and not command.deprecated
        assert load_command(name).help == command.help
    from srbdesign.cli import app

    for width in (80, 200):
        lazy = CliRunner().invoke(app, ["-h"], terminal_width=width, env={"COLUMNS": str(width)})
        full = CliRunner().invoke(eager, ["-h"], terminal_width=width, env={"COLUMNS": str(width)})
        assert lazy.exit_code == full.exit_code == 0
        assert lazy.output == full.output


def test_analyze_default_sampling_matches_the_core():
    """The CLI repeats the core's default sampling of eq (16) (so that ``-h`` needs no numpy)."""
    from srbdesign.cli.analyze import DEFAULT_SAMPLES_PER_CYCLE as CLI_DEFAULT
    from srbdesign.core.excitation import DEFAULT_SAMPLES_PER_CYCLE

    assert CLI_DEFAULT == DEFAULT_SAMPLES_PER_CYCLE
