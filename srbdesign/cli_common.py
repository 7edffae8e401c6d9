"""Shared pieces of the command line: error boundary, JSON printing, consoles.

Every command body is wrapped in :func:`command_boundary`, which turns a
:class:`~srbdesign.errors.SrbdesignError` into ``Error: <message>`` on stderr and exit code 1
(never a traceback). Usage errors keep click's exit code 2.
"""

from __future__ import annotations

import functools
import json
import math
from typing import Any, Callable

import typer
from rich.console import Console

from srbdesign.errors import SrbdesignError

console = Console()
err_console = Console(stderr=True)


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
