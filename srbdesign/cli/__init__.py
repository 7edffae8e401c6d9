"""srbdesign command line (typer). Thin: parse options, call the layers below, print.

Exit codes: 0 success (and, for ``verify``/``run``, the design passes); 1 a user error
(bad input, missing file, no design meets the target) or a failing design; 2 a usage error.
"""

from __future__ import annotations

import typer

from srbdesign import __version__  # noqa: E402

#: Shared by every command and group: ``-h`` as well as ``--help``; help text shown as written
#: (no Rich markup: units in brackets such as "[kg]" stay visible).
SETTINGS = {"context_settings": {"help_option_names": ["-h", "--help"]}, "rich_markup_mode": None}

app = typer.Typer(
    name="srbdesign",
    help="Design sloped rolling-type bearings with an added rotational inerter (ARI-SRB).",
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

# --- sub-apps (each module owns its commands) ---
# (registered below; keep one line per module)
from srbdesign.cli.analyze import analyze_app  # noqa: E402

app.add_typer(analyze_app, name="analyze")
from srbdesign.cli.size import register as _register_size  # noqa: E402

_register_size(app)
from srbdesign.cli.verify import register as _register_verify  # noqa: E402

_register_verify(app)
from srbdesign.cli.records import records_app  # noqa: E402
from srbdesign.cli.records_motions import register as _register_records_motions  # noqa: E402

_register_records_motions(records_app)
app.add_typer(records_app, name="records")
from srbdesign.cli.run import register as _register_run  # noqa: E402

_register_run(app)
from srbdesign.cli.sweep import register as _register_sweep  # noqa: E402

_register_sweep(app)


def main() -> None:
    """Console-script entry point. Commands turn SrbdesignError into exit code 1 themselves
    (:func:`srbdesign.cli.common.command_boundary`); click keeps exit code 2 for usage errors."""
    app()
