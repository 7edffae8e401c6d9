"""Shared pieces of the command line: error boundary, JSON printing, consoles.

Every command body is wrapped in :func:`command_boundary`, which turns a
:class:`~srbdesign.errors.SrbdesignError` into ``Error: <message>`` on stderr and exit code 1
(never a traceback). Usage errors keep click's exit code 2.
"""

from __future__ import annotations

import functools
import json
import math
import os
import sys
from typing import Any, Callable

import typer
from rich.console import Console

from srbdesign.errors import SrbdesignError

def _width() -> int | None:
    # piped output (CI logs, files) gets a wide table rather than rich's 80-column default
    if os.environ.get("COLUMNS") or sys.stdout.isatty():
        return None
    return 140


console = Console(width=_width())
err_console = Console(stderr=True, width=_width())


def command_boundary(fn: Callable[..., Any]) -> Callable[..., Any]:
    """Decorator for typer commands: SrbdesignError -> message on stderr, exit code 1."""

    @functools.wraps(fn)
    def wrapper(*args: Any, **kwargs: Any) -> Any:
        try:
            return fn(*args, **kwargs)
        except SrbdesignError as exc:
            typer.echo(f"Error: {exc}", err=True)
            raise typer.Exit(code=1) from None

    return wrapper


def _clean(obj: Any) -> Any:
    """Make an object JSON-safe: numpy scalars/arrays to Python, NaN/inf to None."""
    try:
        import numpy as np
    except ImportError:  # pragma: no cover
        np = None
    if isinstance(obj, dict):
        return {str(k): _clean(v) for k, v in obj.items()}
    if isinstance(obj, (list, tuple)):
        return [_clean(v) for v in obj]
    if np is not None:
        if isinstance(obj, np.ndarray):
            return [_clean(v) for v in obj.tolist()]
        if isinstance(obj, np.generic):
            obj = obj.item()
    if isinstance(obj, float) and not math.isfinite(obj):
        return None
    return obj


def dumps_json(obj: Any) -> str:
    """Deterministic JSON text (keys kept in insertion order, 2-space indent)."""
    return json.dumps(_clean(obj), indent=2, allow_nan=False)


def print_json(obj: Any) -> None:
    """Print a JSON document on stdout (plain, no rich markup)."""
    typer.echo(dumps_json(obj))


# --- bearing options, named the same for every command -------------------------------------
from typing import Annotated, Optional  # noqa: E402

MassOpt = Annotated[Optional[float], typer.Option("--mass", help="Total mass carried, m [kg].")]
ThetaUOpt = Annotated[Optional[float], typer.Option("--theta-u", help="Upper-plate slope theta_u [deg] (0 = flat).")]
ThetaLOpt = Annotated[Optional[float], typer.Option("--theta-l", help="Lower-plate slope theta_l [deg].")]
FrictionOpt = Annotated[Optional[float], typer.Option("--friction", help="Friction damping force F_D [N].")]
FrictionRatioOpt = Annotated[Optional[float], typer.Option(
    "--friction-ratio", help="Friction ratio mu* = F_D/(m g) [-] (instead of --friction).")]
ArcRadiusOpt = Annotated[Optional[float], typer.Option("--arc-radius", help="Arc curvature radius R [m].")]
ArcRangeOpt = Annotated[Optional[float], typer.Option(
    "--arc-range", help="Arc rolling range d [m] (|x_u| <= d); derived from R for continuity if omitted.")]
RollerMassOpt = Annotated[Optional[float], typer.Option(
    "--roller-mass-ratio", help="Roller mass ratio R_m = m_r/m [-] (eqs 13-15).")]
BetaOpt = Annotated[Optional[float], typer.Option("--beta", help="Inertance ratio beta = b/m [-] (eqs 19-22).")]
JsonOpt = Annotated[bool, typer.Option("--json", help="Print a JSON document instead of tables.")]


def print_warnings(warnings) -> None:
    """Warnings go to stderr, one line each, so --json output stays clean."""
    for w in warnings:
        err_console.print(f"[yellow]Warning:[/yellow] {w}", highlight=False, soft_wrap=True)
