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


def _loaded(args: list[str], tmp_path, env: dict | None = None) -> tuple[int, set[str]]:
    res = subprocess.run([sys.executable, "-c", _PROBE, json.dumps(args)], cwd=tmp_path,
                         capture_output=True, text=True, timeout=120, env=env)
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


#: srbdesign's modules an eq (16) run needs: the package, the options, the kernel and its
#: contract, the bearing, excitation, end stops and integrator, the budgets, one analysis, JSON
_EQ16_MODULES = {
    "srbdesign", "srbdesign.exports", "srbdesign.errors", "srbdesign.units", "srbdesign.options",
    "srbdesign.value_checks", "srbdesign.budgets", "srbdesign.cli", "srbdesign.cli.common",
    "srbdesign.core", "srbdesign.core._kernel", "srbdesign.core.kernel_contract", "srbdesign.core.models",
    "srbdesign.core.excitation", "srbdesign.core.stops", "srbdesign.core.integrator",
    "srbdesign.design", "srbdesign.design.analysis", "srbdesign.io", "srbdesign.io.jsonio"}


def test_size_json_loads_no_tables_yaml_or_plotting(tmp_path):
    """``size --no-out --json`` needs the numerics (numpy, the kernel) and JSON, nothing else: no
    rich at all (its warning goes to stderr as the plain text rich would write: see
    test_plain_warnings_are_what_rich_writes), no YAML (no design file is written), no
    matplotlib, no verification or records, and not the file writer (hashlib, tempfile) nor
    the record reader. The exact set of srbdesign's modules is held: a module added to this
    road is a choice to make here, with its reason."""
    code, mods = _loaded(["size", "--pga", "0.4", "--target", "0.1", "--no-out", "--json"], tmp_path)
    assert code == 0
    assert "numpy" in mods and "srbdesign.design.sizing" in mods  # it did run the sizing
    assert _packages(mods) & {"yaml", "matplotlib", "scipy", "PIL", "pydantic", "rich"} == set()
    # the lazy command group: only the command that runs is imported; and the sizing's own modules
    # (eq 10, the beta search, the checks and their table, the results and the design keys)
    assert {m for m in mods if m.startswith("srbdesign")} == _EQ16_MODULES | {
        "srbdesign.cli.size", "srbdesign.core.eq10", "srbdesign.core.beta_search", "srbdesign.core.checks",
        "srbdesign.design.sizing", "srbdesign.design.check_table", "srbdesign.design.results",
        "srbdesign.design.design_keys"}


def test_analyze_harmonic_json_loads_no_rich(tmp_path):
    """``analyze harmonic --json``: one eq (16) run, so the same road without the sizing's
    modules, and no rich (tables only without ``--json``)."""
    code, mods = _loaded(["analyze", "harmonic", "--amplitude", "0.3", "--period", "1", "--json"], tmp_path)
    assert code == 0
    assert _packages(mods) & {"yaml", "matplotlib", "scipy", "PIL", "pydantic", "rich"} == set()
    assert {m for m in mods if m.startswith("srbdesign")} == _EQ16_MODULES | {
        "srbdesign.cli.analyze", "srbdesign.cli.platform_options"}


#: the tables' road: the JSON writer gives way to the plain table renderer
_TABLE_MODULES = _EQ16_MODULES - {"srbdesign.io", "srbdesign.io.jsonio"} | {"srbdesign.cli.plain_tables"}


def test_size_and_analyze_tables_load_no_rich(tmp_path):
    """``size --no-out`` and ``analyze harmonic`` print their tables on a standard output that
    is no terminal (this test's pipe) without rich: the plain renderer writes rich's own
    characters (tests/cli/test_plain_tables.py); no JSON writer either. The exact sets of
    srbdesign's modules are held. Run at the width of a non-terminal without ``COLUMNS``
    (140; the suite's conftest sets 120, where the design checks table no longer fits and
    goes to rich)."""
    import os

    env = {k: v for k, v in os.environ.items() if k != "COLUMNS"}
    code, mods = _loaded(["size", "--pga", "0.4", "--target", "0.1", "--no-out"], tmp_path, env)
    assert code == 0
    assert _packages(mods) & {"yaml", "matplotlib", "scipy", "PIL", "pydantic", "rich"} == set()
    assert {m for m in mods if m.startswith("srbdesign")} == _TABLE_MODULES | {
        "srbdesign.cli.size", "srbdesign.core.eq10", "srbdesign.core.beta_search", "srbdesign.core.checks",
        "srbdesign.design.sizing", "srbdesign.design.check_table", "srbdesign.design.results",
        "srbdesign.design.design_keys"}
    code, mods = _loaded(["analyze", "harmonic", "--amplitude", "0.3", "--period", "1"], tmp_path, env)
    assert code == 0
    assert _packages(mods) & {"yaml", "matplotlib", "scipy", "PIL", "pydantic", "rich"} == set()
    assert {m for m in mods if m.startswith("srbdesign")} == _TABLE_MODULES | {
        "srbdesign.cli.analyze", "srbdesign.cli.platform_options"}


@pytest.mark.parametrize(("text", "plain"), [
    ("the slope alone does not recentre the bearing (g(theta_u+theta_l)/2 = 0.0436 g <= F_D/m = 0.0561 g)", True),
    ("T_g = 30 s: outside 0.05-20 s; d = 0.1 m, unicode \u03b2 \u2264 1", True), ("", True),
    ("ends with a blank ", False), ("a [bold]tag[/bold] and [kg]", False), ("a \\[kg] escape", False),
    (":smile: and :x:", False), ("a:b:c", False), ("a\ttab", False), ("two\nlines", False),
    ("a carriage\rreturn", False), ("a bell\x07", False),
], ids=["plain", "unicode", "empty", "trailing-blank", "markup", "escape", "emoji", "colons", "tab", "newline",
        "cr", "bell"])
def test_plain_warnings_are_what_rich_writes(text, plain, capsys, monkeypatch):
    """``print_warnings`` writes a warning without rich where rich would write plain text;
    every text, on either road, comes out as rich's ``err_console.print`` writes it on a
    stderr that is no terminal (what this test's captured stderr is). Source: rich's own
    rendering, run here on the same text; exact comparison (the characters)."""
    import io

    from rich.console import Console

    from srbdesign.cli import common

    for name in ("FORCE_COLOR", "TTY_COMPATIBLE"):
        monkeypatch.delenv(name, raising=False)
    expected = io.StringIO()
    Console(file=expected, width=140).print(f"[yellow]Warning:[/yellow] {text}", highlight=False, soft_wrap=True)
    common.print_warnings([text])
    assert capsys.readouterr().err == expected.getvalue()
    assert common._plain_for_rich(text) is plain  # the road each took (plain: no rich needed)
    monkeypatch.setenv("FORCE_COLOR", "1")  # rich would style it: rich's road
    assert common._plain_for_rich(text) is False


def test_cli_process_runs_blas_on_one_thread_unless_told(tmp_path):
    """The command-line process sets OPENBLAS_NUM_THREADS=1 (its start-up: docs/performance.md)
    unless one of OpenBLAS's own variables is given, which is obeyed; the collector's first
    threshold is raised there. No number depends on the thread count: ``size --json`` is
    byte-identical run on one and on two threads (exact comparison of the output)."""
    import os

    probe = ("import atexit, gc, os, runpy, sys\n"
             "atexit.register(lambda: sys.stderr.write('\\n' + str(os.environ.get('OPENBLAS_NUM_THREADS')) + ' '"
             " + str(gc.get_threshold()[0]) + '\\n'))\n"
             "sys.argv = ['srbdesign', 'size', '--pga', '0.4', '--target', '0.1', '--no-out', '--json']\n"
             "runpy.run_module('srbdesign', run_name='__main__', alter_sys=True)\n")
    env = {k: v for k, v in os.environ.items() if k not in ("OPENBLAS_NUM_THREADS", "GOTO_NUM_THREADS", "OMP_NUM_THREADS")}
    outs = []
    for extra, threads in (({}, "1"), ({"OMP_NUM_THREADS": "2"}, "None"), ({"OPENBLAS_NUM_THREADS": "2"}, "2")):
        res = subprocess.run([sys.executable, "-c", probe], cwd=tmp_path, capture_output=True, text=True,
                             timeout=120, env={**env, **extra})
        assert res.returncode == 0, res.stderr
        assert res.stderr.splitlines()[-1] == f"{threads} 100000"
        outs.append(res.stdout)
    assert outs[0] == outs[1] == outs[2]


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


def test_records_list_loads_no_numpy_and_no_reader(tmp_path):
    """``records list`` finds files (the catalog, a directory listing) and reads none: no numpy,
    no record reader, no rich with ``--json``."""
    code, mods = _loaded(["records", "list", "--json", "--records-dir", str(tmp_path)], tmp_path)
    assert code == 0
    assert _packages(mods) & {"numpy", "rich", "matplotlib", "scipy"} == set(), mods
    assert {m for m in mods if m.startswith("srbdesign.io.")} == {
        "srbdesign.io.catalog", "srbdesign.io.lookup", "srbdesign.io.yamlio", "srbdesign.io.jsonio"}


def test_lookup_text_suffixes_are_the_text_readers():
    """``srbdesign.io.lookup`` repeats the text reader's suffixes (so that finding files loads no
    reader): the two are equal."""
    from srbdesign.io import lookup, text_record

    assert lookup.TEXT_SUFFIXES == text_record.TEXT_SUFFIXES
    assert lookup.RECORD_SUFFIXES == (".at2", ".yaml", ".yml", *text_record.TEXT_SUFFIXES)


def test_verify_without_spectra_or_sizing_loads_neither(tmp_path):
    """``verify --design FILE`` without ``--platform-spectrum`` (or a required spectrum) neither
    sizes nor computes platform spectra: it loads neither the sizing (eq 10, the beta search)
    nor the platform spectra's modules, and with its tables on a pipe no rich; with
    ``--platform-spectrum`` it loads the spectra's."""
    from records_fixtures import at2_text, synthetic_motion

    (tmp_path / "r.AT2").write_text(at2_text(synthetic_motion(3, 600)))
    code, _ = _loaded(["size", "--pga", "0.4", "--target", "0.1", "--out", "d.yaml"], tmp_path)
    assert code == 0
    lazy = {"srbdesign.design.sizing", "srbdesign.core.beta_search", "srbdesign.core.eq10",
            "srbdesign.design.platform", "srbdesign.core.platform_spectrum"}
    code, mods = _loaded(["verify", "--design", "d.yaml", "--records", "r.AT2", "--json"], tmp_path)
    assert code in (0, 1) and "srbdesign.design.verification" in mods  # it did verify (pass or fail)
    assert mods & lazy == set()
    import os

    env = {k: v for k, v in os.environ.items() if k != "COLUMNS"}  # a non-terminal's 140 columns
    code, mods = _loaded(["verify", "--design", "d.yaml", "--records", "r.AT2"], tmp_path, env)
    assert code in (0, 1) and mods & lazy == set()
    assert "rich" not in _packages(mods)  # its tables too are written as rich writes them (test_plain_tables)
    code, mods = _loaded(["verify", "--design", "d.yaml", "--records", "r.AT2", "--json", "--platform-spectrum",
                          "--n-periods", "5"], tmp_path)
    assert code in (0, 1) and {"srbdesign.design.platform", "srbdesign.core.platform_spectrum"} <= mods


def test_analyze_builds_only_the_command_run_and_lists_both_as_typer_does():
    """``analyze harmonic`` builds the harmonic command alone (not ``record``: its 30 options
    cost ~7 ms); the group's help pages, a command's help, an unknown command and a near miss
    are character for character those of the group built the eager way (both commands
    registered on one typer group, as typer builds it), at two widths."""
    import typer
    from typer.testing import CliRunner

    from srbdesign.cli import SETTINGS, _root, app
    from srbdesign.cli import analyze as analyze_module

    assert analyze_module.analyze_app.registered_commands == []
    eager_group = typer.Typer(rich_markup_mode=None, no_args_is_help=True,
                              help="Analyse one bearing under eq (16) harmonic excitation or a record.")
    eager_group.registered_commands.extend(analyze_module.analyze_commands.registered_commands)
    eager = typer.Typer(name="srbdesign", no_args_is_help=True, add_completion=False,
                        help="Design sloped rolling-type bearings with an added rotational inerter (ARI-SRB).",
                        **SETTINGS)
    eager.callback()(_root)
    eager.add_typer(eager_group, name="analyze")
    for args in (["analyze", "-h"], ["analyze"], ["analyze", "harmonic", "-h"], ["analyze", "record", "-h"],
                 ["analyze", "bogus"], ["analyze", "harmoni"]):
        for width in (80, 200):
            lazy = CliRunner().invoke(app, args, terminal_width=width, env={"COLUMNS": str(width)})
            full = CliRunner().invoke(eager, args, terminal_width=width, env={"COLUMNS": str(width)})
            assert (lazy.exit_code, lazy.output) == (full.exit_code, full.output), args
    group = analyze_module._LazyAnalyze(name="analyze")
    assert list(group.commands) == ["harmonic", "record"] and group.commands.built == {}
    group.commands["harmonic"]
    assert list(group.commands.built) == ["harmonic"]
