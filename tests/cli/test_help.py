"""CLI conventions (POSIX/GNU: --version, -h/--help): ``--version``; ``-h`` and ``--help`` on every command and group;
units in brackets visible in every help text (Rich markup used to swallow "[kg]")."""

from __future__ import annotations

import re

import pytest
import typer
from typer.testing import CliRunner

from srbdesign import __version__
from srbdesign.cli import app


def _commands():
    root = typer.main.get_command(app)
    out = []

    def walk(cmd, path):
        out.append(path)
        if hasattr(cmd, "commands"):
            for name, sub in cmd.commands.items():
                walk(sub, path + [name])
    walk(root, [])
    return out


def test_version():
    r = CliRunner().invoke(app, ["--version"])
    assert r.exit_code == 0 and r.stdout.strip() == f"srbdesign {__version__}"


@pytest.mark.parametrize("path", _commands(), ids=lambda p: " ".join(p) or "srbdesign")
def test_help_and_h_on_every_command(path):
    long = CliRunner().invoke(app, [*path, "--help"])
    short = CliRunner().invoke(app, [*path, "-h"])
    assert long.exit_code == 0 and short.exit_code == 0 and short.stdout == long.stdout
    assert "Usage:" in long.stdout
    # every bracketed unit written in an option's help reaches the screen
    cmd = typer.main.get_command(app)
    for name in path:
        cmd = cmd.commands[name]
    text = " ".join(long.stdout.split())
    for param in cmd.params:
        for unit in re.findall(r"\[[a-z/^0-9-]+\]", getattr(param, "help", "") or ""):
            assert unit in text, (path, param.name, unit)


def test_size_help_shows_units():
    text = " ".join(CliRunner().invoke(app, ["size", "--help"]).stdout.split())
    for fragment in ("Total mass carried, m [kg]", "theta_l [deg]", "PGA demand [g]", "T_0 [s]", "R [m]"):
        assert fragment in text


#: flags a command spells otherwise than their option (``records floor --period`` is the building
#: period, option floor_period; its --damping, floor_damping, is no option's flag)
RESPELLED = {("records", "floor", "--period"): "floor_period"}


def test_every_flag_an_option_defines_has_the_options_one_help_text():
    """Every flag of every command whose name is a flag of srbdesign.options.OPTIONS says that
    option's help, word for word (one help text per option; the layer test forbids the inline
    declarations, this holds the texts on the click commands themselves, however declared)."""
    from srbdesign.options import OPTIONS

    by_flag = {o.flag: o for o in OPTIONS.values()}
    found: list[str] = []
    wrong: list[tuple[str, str, str | None]] = []

    def walk(cmd, path):
        for param in getattr(cmd, "params", ()):
            for flag in (f for f in getattr(param, "opts", ()) if f in by_flag):
                opt = OPTIONS[RESPELLED.get((*path, flag), by_flag[flag].name)]
                found.append(flag)
                if param.help != opt.help:
                    wrong.append((" ".join(path), flag, param.help))
        for name, sub in getattr(cmd, "commands", {}).items():
            walk(sub, (*path, name))

    walk(typer.main.get_command(app), ())
    assert wrong == []
    assert len(found) >= 100, len(found)  # the commands' option flags were reached (135 when written)


#: (command, flag) that say something else than the other commands' same flag, and why; every
#: other flag used by two or more commands has one help text everywhere (one declaration each:
#: srbdesign.options.OPTIONS, srbdesign/cli/common.py, motion_flags.py, platform_options.py)
OWN_MEANING = {
    ("run", "--out"): "a results folder, default results/<config name>/ (not a design file)",
    ("sweep", "--out"): "a results folder, default results/sweep-<parameter>/ (not a design file)",
    ("records", "floor", "--out"): "a YAML record (not a design file)",
    ("records", "convert", "--out"): "a YAML record (not a design file)",
    ("run", "--force"): "writes into a results folder (the file writers overwrite files)",
    ("sweep", "--force"): "writes into a results folder (the file writers overwrite files)",
    ("run", "--records-dir"): "overrides the records_dir each batch config names",
    ("sweep", "--records"): "records instead of eq (16); no more records as arguments, no pairs",
    ("records", "floor", "--period"): "the building mode's period (option floor_period), not T_g",
    ("records", "floor", "--damping"): "the building mode's damping (option floor_damping)",
    ("records", "show", "--plot"): "a PNG of the record (verify: a folder of figures)",
    ("records", "spectrum", "--plot"): "a PNG of the spectra (verify: a folder of figures)",
}


def test_a_flag_of_several_commands_has_one_help_text():
    """Every flag that two or more commands take says the same help text on each (one declaration,
    one text), but for the reasoned exceptions of OWN_MEANING."""
    uses: dict[str, list[tuple[tuple[str, ...], str | None]]] = {}

    def walk(cmd, path):
        for param in getattr(cmd, "params", ()):
            for flag in (f for f in getattr(param, "opts", ()) if f.startswith("--")):
                uses.setdefault(flag, []).append((path, param.help))
        for name, sub in getattr(cmd, "commands", {}).items():
            walk(sub, (*path, name))

    walk(typer.main.get_command(app), ())
    shared = {flag: u for flag, u in uses.items() if len(u) > 1}
    texts = {flag: {h for path, h in u if (*path, flag) not in OWN_MEANING} for flag, u in shared.items()}
    assert {flag: t for flag, t in texts.items() if len(t) > 1} == {}
    # the exceptions exist and do differ (an exception whose text became the shared one leaves the list)
    help_of = {(*path, flag): h for flag, u in shared.items() for path, h in u}
    for key in OWN_MEANING:
        assert key in help_of, key
        assert help_of[key] not in texts[key[-1]], key
    assert len(shared) >= 50, len(shared)  # the shared flags were reached (52, in 196 places, when written)
