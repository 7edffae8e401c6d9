"""srbdesign command line (typer). Thin: parse options, call the layers below, print.

Exit codes: 0 success (and, for ``verify``/``run``, the design passes); 1 a user error
(bad input, missing file, no design meets the target) or a failing design; 2 a usage error.

The commands are loaded on demand (docs/performance.md): the root group knows each command's
name, the module that defines it and the first paragraph of its help (what ``-h`` lists), and
imports a command's module only when that command is run or its help is shown. So
``srbdesign size ...`` imports ``srbdesign.cli.size`` and none of the other commands' modules.
``tests/cli/test_startup.py`` holds the table below equal to the commands' own help texts.
"""

from __future__ import annotations

import importlib
from collections.abc import Callable, Iterator, MutableMapping
from typing import TYPE_CHECKING, Any

import typer
from typer.core import TyperGroup

from srbdesign import __version__  # noqa: E402

if TYPE_CHECKING:  # types only
    from typing import TypedDict

    class Settings(TypedDict):
        """The keyword arguments of ``typer.Typer`` in :data:`SETTINGS`."""

        context_settings: dict[str, list[str]]
        rich_markup_mode: None

#: Shared by every command and group: ``-h`` as well as ``--help``; help text shown as written
#: (no Rich markup: units in brackets such as "[kg]" stay visible).
SETTINGS: Settings = {"context_settings": {"help_option_names": ["-h", "--help"]}, "rich_markup_mode": None}


def _register(module: str) -> Callable[[typer.Typer], None]:
    """A command module with ``register(app)`` (one command each)."""
    return lambda holder: importlib.import_module(module).register(holder)


def _add_analyze(holder: typer.Typer) -> None:
    from srbdesign.cli.analyze import analyze_app

    holder.add_typer(analyze_app, name="analyze")


def _add_records(holder: typer.Typer) -> None:
    from srbdesign.cli.records import records_app
    from srbdesign.cli.records_motions import register as register_records_motions

    if not any(info.name == "floor" for info in records_app.registered_commands):  # once a process
        register_records_motions(records_app)
    holder.add_typer(records_app, name="records")


#: Every command in the order ``-h`` lists them: how it is added to a typer app, and the first
#: paragraph of its help (words as the command's own help has them).
COMMANDS: dict[str, tuple[Callable[[typer.Typer], None], str]] = {
    "size": (_register("srbdesign.cli.size"),
             "Size an ARI-SRB: eq (10) slope and friction, then the largest beta meeting the target under "
             "eq (16) harmonic excitation with amplitude = PGA demand (Section 4)."),
    "verify": (_register("srbdesign.cli.verify"),
               "Verify (and with --adjust, adjust) an ARI-SRB design on ground-motion records; the IRM-SRB "
               "(same bearing, beta = 0) is the baseline (R_a, R_d of eqs 23, 24)."),
    "run": (_register("srbdesign.cli.run"),
            "Run batch configs: size, verify, analyze and sweep jobs, in parallel, with figures and a report."),
    "sweep": (_register("srbdesign.cli.sweep"),
              "A parameter study: peaks against one parameter (and Err/R indices against a baseline)."),
    "analyze": (_add_analyze, "Analyse one bearing under eq (16) harmonic excitation or a record."),
    "records": (_add_records,
                "Ground-motion records: the paper's 66-record catalog (Tables 2 and 3), PEER AT2 and YAML "
                "files, response spectra (Figure 19)."),
}

_LOADED: dict[str, Any] = {}  # click commands built, once a process


def load_command(name: str) -> Any:
    """The click command ``name`` as typer builds it under this app (built once a process)."""
    if name not in _LOADED:
        holder = typer.Typer(add_completion=False, **SETTINGS)
        holder.callback()(_root_stub)  # a group, so the command is built as a sub-command
        COMMANDS[name][0](holder)
        _LOADED[name] = typer.main.get_group(holder).commands[name]
    return _LOADED[name]


def _root_stub() -> None:
    """Stand-in root of the app a command is built under."""


class _Commands(MutableMapping[str, Any]):
    """The root group's commands: names known at once, each command built on first lookup."""

    def __init__(self) -> None:
        self._extra: dict[str, Any] = {}

    def __getitem__(self, name: str) -> Any:
        if name in self._extra:
            return self._extra[name]
        if name not in COMMANDS:
            raise KeyError(name)
        return load_command(name)

    def __setitem__(self, name: str, command: Any) -> None:
        self._extra[name] = command

    def __delitem__(self, name: str) -> None:
        del self._extra[name]

    def __iter__(self) -> Iterator[str]:
        yield from COMMANDS
        yield from (name for name in self._extra if name not in COMMANDS)

    def __len__(self) -> int:
        return len(set(COMMANDS) | set(self._extra))


class LazyGroup(TyperGroup):
    """The root group: commands built on demand; ``-h`` lists them from :data:`COMMANDS`
    (the same rows click makes from the commands themselves: ``make_default_short_help``)."""

    def __init__(self, **kwargs: Any) -> None:
        super().__init__(**kwargs)
        self.commands = _Commands()

    def format_commands(self, ctx: Any, formatter: Any) -> None:
        from typer._click.utils import make_default_short_help

        limit = formatter.width - 6 - max(len(name) for name in COMMANDS)
        with formatter.section("Commands"):
            formatter.write_dl([(name, make_default_short_help(help_text, limit).strip())
                                for name, (_, help_text) in COMMANDS.items()])


app = typer.Typer(
    name="srbdesign",
    help="Design sloped rolling-type bearings with an added rotational inerter (ARI-SRB).",
    cls=LazyGroup,
    no_args_is_help=True,
    add_completion=False,
    pretty_exceptions_enable=False,
    **SETTINGS,
)


def _version(value: bool) -> None:
    if value:
        typer.echo(f"srbdesign {__version__}")
        raise typer.Exit()


@app.callback()
def _root(version: bool = typer.Option(False, "--version", callback=_version, is_eager=True,
                                       help="Print the version and exit.")) -> None:
    """Design sloped rolling-type bearings with an added rotational inerter (ARI-SRB)."""


def main() -> None:
    """Console-script entry point. Commands turn SrbdesignError into exit code 1 themselves
    (:func:`srbdesign.cli.common.command_boundary`); click keeps exit code 2 for usage errors."""
    app()
