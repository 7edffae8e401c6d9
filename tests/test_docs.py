"""The manual fits the tool (STYLE.md, "Docs that fit"): the command reference is generated from
the CLI itself (docs/hooks/cli_reference.py, run by ``mkdocs build``), so it names every command
and every option that ``--help`` does; every command is also described in the hand-written pages;
and the README stays a front door (at most ~200 lines) that cites no tracker numbers."""

import importlib.util
import re
from pathlib import Path

import typer

from srbdesign.cli import app

ROOT = Path(__file__).resolve().parents[1]
DOCS = ROOT / "docs"


def _hook():
    spec = importlib.util.spec_from_file_location("cli_reference", DOCS / "hooks" / "cli_reference.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def _command_paths(command, path=("srbdesign",)):
    yield " ".join(path), command
    for name, sub in sorted((getattr(command, "commands", None) or {}).items()):
        if not sub.hidden:
            yield from _command_paths(sub, (*path, name))


COMMANDS = dict(_command_paths(typer.main.get_command(app)))


def test_the_reference_has_every_command_and_option():
    text = _hook().reference()
    for path, command in COMMANDS.items():
        assert f"`{path}`" in text, path
        for param in command.params:
            for opt in getattr(param, "opts", []):
                if opt.startswith("--"):
                    assert f"`{opt}" in text or f", {opt}" in text, (path, opt)


def test_the_reference_page_holds_the_marker():
    assert _hook().MARKER in (DOCS / "cli.md").read_text()


def test_every_command_is_described_in_the_manual():
    pages = "\n".join(p.read_text() for p in DOCS.glob("*.md") if p.name != "cli.md")
    leaves = [path for path, command in COMMANDS.items() if not getattr(command, "commands", None)]
    assert leaves and all(path.count(" ") >= 1 for path in leaves)
    missing = [path for path in leaves if path not in pages]
    assert missing == []


def test_readme_is_a_front_door_without_tracker_numbers():
    text = (ROOT / "README.md").read_text()
    assert len(text.splitlines()) <= 200
    assert not re.search(r"\bissues? \d", text, re.I)
    for link in re.findall(r"\]\((docs/[^)#]+)", text):
        assert (ROOT / link).is_file(), link


def test_no_tracker_numbers_in_source_tests_or_docs():
    """Code and docs cite the equation, section or standard they implement, never a tracker
    number a reader cannot resolve ("issue 11" -> "ASCE 7-16 17.2.8.4 property bounds")."""
    pattern = re.compile(r"\bissues? #?\d+", re.I)
    here = Path(__file__).resolve()
    found = []
    for folder in ("srbdesign", "tests", "docs", ".ci", "configs"):
        for path in sorted((ROOT / folder).rglob("*")):
            if path.is_file() and path != here and path.suffix in (".py", ".md", ".c", ".h", ".yaml", ".sh", ""):
                text = path.read_text(errors="replace")
                found += [f"{path.relative_to(ROOT)}:{n}" for n, line in enumerate(text.splitlines(), 1)
                          if pattern.search(line)]
    assert found == []
