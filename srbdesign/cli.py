"""srbdesign command line (typer). Thin: parse options, call the layers below, print.

Exit codes: 0 success (and, for ``verify``/``run``, the design passes); 1 a user error
(bad input, missing file, no design meets the target) or a failing design; 2 a usage error.
"""

from __future__ import annotations

import sys

import typer

from srbdesign.errors import SrbdesignError

app = typer.Typer(
    name="srbdesign",
    help="Design sloped rolling-type bearings with an added rotational inerter (ARI-SRB).",
    no_args_is_help=True,
    add_completion=False,
    pretty_exceptions_enable=False,
)

# --- sub-apps (each module owns its commands) ---
# (registered below; keep one line per module)
from srbdesign.cli_records import records_app  # noqa: E402
app.add_typer(records_app, name="records")


def main() -> None:
    """Console-script entry point: run the app, turning SrbdesignError into exit code 1."""
    try:
        app(standalone_mode=False)
    except SrbdesignError as exc:
        typer.echo(f"Error: {exc}", err=True)
        sys.exit(1)
    except typer.Exit as exc:
        sys.exit(exc.exit_code)
    except typer.Abort:
        typer.echo("Aborted.", err=True)
        sys.exit(1)
    except Exception as exc:  # click usage errors
        import click

        if isinstance(exc, click.exceptions.ClickException):
            exc.show()
            sys.exit(exc.exit_code)
        raise
