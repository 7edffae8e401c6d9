"""Shared pieces of the command line: error boundary, JSON printing, consoles.

Every command body is wrapped in :func:`command_boundary`, which turns a
:class:`~srbdesign.errors.SrbdesignError` into ``Error: <message>`` on stderr and exit code 1
(never a traceback). Usage errors keep click's exit code 2.
"""

from __future__ import annotations

import functools
import os
import sys
from typing import Any, Callable

import typer
from rich.console import Console

from srbdesign.errors import SrbdesignError
from srbdesign.io.jsonio import dumps_json

def _width() -> int | None:
    # piped output (CI logs, files) gets a wide table rather than rich's 80-column default
    if os.environ.get("COLUMNS") or sys.stdout.isatty():
        return None
    return 140


console = Console(width=_width())
err_console = Console(stderr=True, width=_width())


def command_boundary(fn: Callable[..., Any]) -> Callable[..., Any]:
    """Decorator for typer commands: SrbdesignError -> message on stderr, exit code 1. So do the
    failures of the machine rather than the input (MemoryError, an OSError such as an
    unwritable or vanished path): one ``Error:`` line, never a traceback."""

    @functools.wraps(fn)
    def wrapper(*args: Any, **kwargs: Any) -> Any:
        try:
            return fn(*args, **kwargs)
        except SrbdesignError as exc:
            message = str(exc)
        except MemoryError:
            message = ("out of memory: the request is larger than this machine can hold; reduce "
                       "it (duration, samples per cycle, periods, points), or lower "
                       "$SRBDESIGN_MAX_MEMORY_MB so that srbdesign refuses it before allocating")
        except OSError as exc:
            where = f"{exc.filename}: " if exc.filename else ""
            message = f"{where}{exc.strerror or exc}"
        typer.echo(f"Error: {message}", err=True)
        raise typer.Exit(code=1) from None

    return wrapper


def print_json(obj: Any) -> None:
    """Print a JSON document on stdout (plain, no rich markup)."""
    typer.echo(dumps_json(obj))


# --- options shared by several commands, derived from srbdesign.options (one definition each) ---
from typing import Annotated, Optional  # noqa: E402

from srbdesign.options import OPTIONS  # noqa: E402

_TYPES = {"srbs": int, "criterion": str, "friction_bounds": str, "inertance_bounds": str,
          "angles": str, "bearing_y": str}


def option(name: str, help: str | None = None):
    """The typer option of :data:`srbdesign.options.OPTIONS` ``[name]`` (optional, no default
    shown); ``help`` replaces its help text where a command uses it differently."""
    opt = OPTIONS[name]
    return Annotated[Optional[_TYPES.get(name, float)], typer.Option(opt.flag, help=help or opt.help)]


MassOpt = option("mass")
ThetaUOpt = option("theta_u")
ThetaLOpt = option("theta_l")
FrictionOpt = option("friction")
FrictionRatioOpt = option("friction_ratio")
ArcRadiusOpt = option("arc_radius")
ArcRangeOpt = option("arc_range")
RollerMassOpt = option("roller_mass_ratio")
BetaOpt = option("beta")
AngleOpt = option("angle")
AnglesOpt = option("angles")
BearingYOpt = option("bearing_y")
BidirectionalOpt = Annotated[bool, typer.Option(OPTIONS["bidirectional"].flag, help=OPTIONS["bidirectional"].help)]
FrictionBoundsOpt = option("friction_bounds")
InertanceBoundsOpt = option("inertance_bounds")
CapacityOpt = option("capacity")
StopOpt = option("stop")
StopStiffnessOpt = option("stop_stiffness")
StopRestitutionOpt = option("stop_restitution")
StopDampingOpt = option("stop_damping")
StopRatingOpt = option("stop_rating")


def parse_option(name: str, value: Any) -> Any:
    """``value`` of option ``name`` as typed (``"0.85,1.2"``), checked by its definition in
    :data:`srbdesign.options.OPTIONS`; None stays None."""
    from srbdesign.errors import ParameterError
    from srbdesign.options import BadValue

    if value is None:
        return None
    try:
        return OPTIONS[name].check(value)
    except BadValue as bad:
        raise ParameterError(OPTIONS[name].flag, value, str(bad)) from None


def design_checks_table(rows: list[dict], title: str = "design checks (issue 11)"):
    """The "design checks" table (check, value, limit, status) and the notes under it."""
    from rich.table import Table

    from srbdesign.design.checks import check_notes, format_check_row

    t = Table(title=title)
    for col in ("check", "value", "limit", "status"):
        t.add_column(col, justify="left" if col == "check" else "right")
    for r in rows:
        t.add_row(*format_check_row(r), style="bold red" if r["status"] in ("fail", "not met") else None)
    return t, check_notes(rows)
JsonOpt = Annotated[bool, typer.Option("--json", help="Print a JSON document instead of tables.")]


def force_option(what: str):
    """``--force``: overwrite the named outputs even if srbdesign did not write them."""
    return Annotated[bool, typer.Option("--force", help=f"Overwrite {what} even if srbdesign did not write it.")]


FolderForceOpt = Annotated[bool, typer.Option("--force", help="Write into an existing folder srbdesign did not write.")]


def print_warnings(warnings) -> None:
    """Warnings go to stderr, one line each, so --json output stays clean."""
    for w in warnings:
        err_console.print(f"[yellow]Warning:[/yellow] {w}", highlight=False, soft_wrap=True)


def failed_checks(res: dict) -> str:
    """`` (failed: residual displacement, ...)`` for the design checks that fail, or ""."""
    failed = [r["check"] for r in res.get("design_checks", ()) if r.get("status") == "fail"]
    return f" (failed: {', '.join(failed)})" if failed else ""
