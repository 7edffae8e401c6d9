"""Shared pieces of the command line: error boundary, JSON printing, consoles.

Every command body is wrapped in :func:`command_boundary`, which turns a
:class:`~srbdesign.errors.SrbdesignError` into ``Error: <message>`` on stderr and exit code 1
(never a traceback). Usage errors keep click's exit code 2.
"""

from __future__ import annotations

import functools
import os
import re
import sys
from typing import TYPE_CHECKING, Any, Callable

import typer

from srbdesign.errors import ParameterError, SrbdesignError

if TYPE_CHECKING:  # types only: rich is imported where a table is drawn (docs/performance.md)
    from rich.console import Console
    from rich.text import Text as RichText
    from typer.models import OptionInfo

    from srbdesign.cli.plain_tables import TableSpec


def _width() -> int | None:
    # piped output (CI logs, files) gets a wide table rather than rich's 80-column default
    if os.environ.get("COLUMNS") or sys.stdout.isatty():
        return None
    return 140


class _LazyConsole:
    """A rich ``Console`` made on first use: a command that prints no table (``--version``,
    ``-h``, ``--json``) never imports rich."""

    def __init__(self, **kwargs: Any) -> None:
        self._kwargs = kwargs
        self._console: Console | None = None

    @property
    def rich(self) -> Console:
        """The ``rich.console.Console`` itself (for rich's own widgets: progress bars)."""
        if self._console is None:
            from rich.console import Console

            self._console = Console(width=_width(), **self._kwargs)
        return self._console

    def __getattr__(self, name: str) -> Any:
        return getattr(self.rich, name)

    def print(self, *objects: Any, **kwargs: Any) -> None:
        """``Console.print``; on a standard output that is no terminal, what rich would write
        is written without rich where srbdesign.cli.plain_tables covers it exactly (a table
        of :func:`Table`, a line of text), so that a command's tables load no rich."""
        if not self._kwargs:
            from srbdesign.cli.plain_tables import plain_print, plain_width

            width = plain_width()
            if width is not None and self._console is not None:
                width = self._console.width  # rich's console, once made, keeps its own width
            text = None if width is None else plain_print(objects, kwargs, width)
            if text is not None:
                sys.stdout.write(text)
                sys.stdout.flush()
                return
        from srbdesign.cli.plain_tables import TableSpec

        self.rich.print(*(o.rich() if isinstance(o, TableSpec) else o for o in objects), **kwargs)


console = _LazyConsole()
err_console = _LazyConsole(stderr=True)


def Table(*args: Any, **kwargs: Any) -> TableSpec:  # noqa: N802 (stands in for the class it returns)
    """A table to print with ``console.print``: ``rich.table.Table(...)`` when it is printed
    by rich (a terminal, or a table srbdesign.cli.plain_tables does not cover), else the same
    characters without rich."""
    from srbdesign.cli.plain_tables import TableSpec

    return TableSpec(*args, **kwargs)


def Text(*args: Any, **kwargs: Any) -> RichText:  # noqa: N802
    """``rich.text.Text(...)``, imported when first used."""
    from rich.text import Text as _Text

    return _Text(*args, **kwargs)


def command_boundary(fn: Callable[..., Any]) -> Callable[..., Any]:
    """Decorator for typer commands: SrbdesignError -> message on stderr, exit code 1. So do the
    failures of the machine rather than the input (MemoryError, an OSError such as an
    unwritable or vanished path): one ``Error:`` line, never a traceback."""

    @functools.wraps(fn)
    def wrapper(*args: Any, **kwargs: Any) -> Any:
        try:
            return fn(*args, **kwargs)
        except ParameterError as exc:
            message = str(on_the_command_line(exc))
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


def on_the_command_line(exc: ParameterError) -> ParameterError:
    """A refusal of the library, which names an option as its keyword (``capacity``), named as
    the command line spells it (``--capacity``); one the command already named is kept."""
    if exc.option is not None and exc.name == exc.option:
        from srbdesign.options import OPTIONS

        return exc.spelled(OPTIONS[exc.option].flag)
    return exc


def print_json(obj: Any) -> None:
    """Print a JSON document on stdout (plain, no rich markup)."""
    from srbdesign.io.jsonio import dumps_json

    typer.echo(dumps_json(obj))


# --- options shared by several commands, derived from srbdesign.options (one definition each) ---
from pathlib import Path  # noqa: E402
from typing import Annotated, Optional  # noqa: E402

from srbdesign.options import OPTIONS, boolean  # noqa: E402


def option(name: str, *, flag: str | None = None, required: bool = False,
           show_default: str | bool = False) -> OptionInfo:
    """The ``typer.Option`` of :data:`srbdesign.options.OPTIONS` ``[name]``, with its one help
    text: the metadata of a parameter's ``Annotated[<type>, option(name)]``, the type being what
    the flag's text becomes (``Optional[float]``, ``Optional[int]``, ``Optional[str]``; ``bool``
    for a ``boolean`` option, an on/off flag), which mypy checks the command's body against.
    The aliases below are the flags of the bearing and of many commands; the others are aliases
    in the modules of the commands that take them, so that a command evaluates only its own
    flags' declarations (docs/performance.md). tests/cli/test_flag_types.py holds every
    declaration of an option's flag to one type.

    ``required``: the parameter has no default (its type then no ``Optional``). ``flag`` names the
    option where a command spells it otherwise (``records floor --period`` is ``floor_period``).
    ``show_default`` is what the help says of the default: nothing (False), the command's
    parameter default itself (True: ``verify --tolerance``'s 0.2), or a text for a default that
    is no one value (``size --target``: the eq (10) constant of a fixed slope and friction)."""
    opt = OPTIONS[name]
    if opt.check is boolean:
        return typer.Option(flag or opt.flag, help=opt.help)
    return typer.Option(flag or opt.flag, help=opt.help, show_default=required or show_default)


MassOpt = Annotated[Optional[float], option("mass")]
ThetaUOpt = Annotated[Optional[float], option("theta_u")]
ThetaLOpt = Annotated[Optional[float], option("theta_l")]
FrictionOpt = Annotated[Optional[float], option("friction")]
FrictionRatioOpt = Annotated[Optional[float], option("friction_ratio")]
ArcRadiusOpt = Annotated[Optional[float], option("arc_radius")]
ArcRangeOpt = Annotated[Optional[float], option("arc_range")]
RollerMassOpt = Annotated[Optional[float], option("roller_mass_ratio")]
BetaOpt = Annotated[Optional[float], option("beta")]
AngleOpt = Annotated[Optional[float], option("angle")]
AnglesOpt = Annotated[Optional[str], option("angles")]
BearingYOpt = Annotated[Optional[str], option("bearing_y")]
BidirectionalOpt = Annotated[bool, option("bidirectional")]
FrictionBoundsOpt = Annotated[Optional[str], option("friction_bounds")]
InertanceBoundsOpt = Annotated[Optional[str], option("inertance_bounds")]
CapacityOpt = Annotated[Optional[float], option("capacity")]
StopOpt = Annotated[Optional[float], option("stop")]
StopStiffnessOpt = Annotated[Optional[float], option("stop_stiffness")]
StopRestitutionOpt = Annotated[Optional[float], option("stop_restitution")]
StopDampingOpt = Annotated[Optional[float], option("stop_damping")]
StopRatingOpt = Annotated[Optional[float], option("stop_rating")]
FrictionModelOpt = Annotated[Optional[str], option("friction_model")]
VerticalScaleOpt = Annotated[Optional[float], option("vertical_scale")]
#: ``verify --vertical``: each record X takes its X-up file; ``analyze record --vertical FILE``
VerticalFlagOpt = Annotated[bool, typer.Option(OPTIONS["vertical"].flag, help=OPTIONS["vertical"].help)]
VerticalFileOpt = Annotated[Optional[str], option("vertical")]
FrictionStiffnessOpt = Annotated[Optional[float], option("friction_stiffness")]


def parse_option(name: str, value: Any, flag: str | None = None) -> Any:
    """``value`` of option ``name`` as typed (``"0.85,1.2"``), checked by its definition in
    :data:`srbdesign.options.OPTIONS`; None stays None. A bad value is a ParameterError naming the
    flag (``flag`` where the command spells the option otherwise: ``--period`` of ``records floor``)."""
    from srbdesign.options import check_option

    return check_option(name, value, flag or OPTIONS[name].flag)


def design_checks_table(rows: list[dict], title: str = "design checks (ASCE 7-16 Chapter 17)"):
    """The "design checks" table (check, value, limit, status) and the notes under it."""
    from srbdesign.design.check_table import check_notes, format_check_row

    t = Table(title=title)
    for col in ("check", "value", "limit", "status"):
        t.add_column(col, justify="left" if col == "check" else "right")
    for r in rows:
        t.add_row(*format_check_row(r), style="bold red" if r["status"] in ("fail", "not met") else None)
    return t, check_notes(rows)
# --- flags shared by several commands that are no option of OPTIONS (no value to check: a switch,
# a path, a count of workers): one declaration and one help text each (tests/cli/test_help.py) ---
JsonOpt = Annotated[bool, typer.Option("--json", help="Print a JSON document instead of tables.")]
#: ``--records-dir`` of the commands that read records (``run`` has its own: it overrides the
#: configs' ``records_dir``)
RecordsDirOpt = Annotated[Optional[Path], typer.Option(
    "--records-dir", help="Directory with the record files, where record IDs are looked up "
    "(else $SRBDESIGN_RECORDS, else ./records).")]
#: ``--force`` of the commands that write files (``--out``, ``--csv``, ``--plot``)
ForceOpt = Annotated[bool, typer.Option("--force", help="Overwrite output files even if srbdesign did not write them.")]
#: ``--force`` of the commands that write a results folder (``run``, ``sweep``): another meaning,
#: so another name (a folder is written into, not overwritten)
FolderForceOpt = Annotated[bool, typer.Option("--force", help="Write into an existing folder srbdesign did not write.")]
JobsOpt = Annotated[Optional[int], typer.Option(
    "--jobs", help="Worker processes (default: all CPU cores; 1 = in this process).")]
#: ``--out`` of the commands that write a design file: ``size`` writes ./design.yaml unless told
#: otherwise, ``verify`` only when given (so two declarations, one help)
DESIGN_OUT_HELP = "Write the design file here (read back by verify --design)."


def print_warnings(warnings) -> None:
    """Warnings go to stderr, one line each, so --json output stays clean.

    Where rich would write plain text (stderr no terminal) and the warning holds nothing rich
    would change, it is written here without rich, the same characters (so ``--json`` loads
    no rich): see :func:`_plain_for_rich`."""
    for w in warnings:
        if _plain_for_rich(w):
            sys.stderr.write(f"Warning: {w}\n")
            sys.stderr.flush()
        else:
            err_console.print(f"[yellow]Warning:[/yellow] {w}", highlight=False, soft_wrap=True)


#: an emoji code as rich's markup reads one (rich._emoji_replace): ``:name:``
_EMOJI_CODE = re.compile(r"(:(\S*?)(?:(?:\-)(emoji|text))?:)")


def _plain_for_rich(text: str) -> bool:
    """True where ``err_console.print(f"[yellow]Warning:[/yellow] {text}", highlight=False,
    soft_wrap=True)`` writes exactly ``Warning: {text}`` and a newline: stderr is no terminal
    by rich's own tests (``Console.is_terminal``: no Jupyter or IDLE, no TTY_COMPATIBLE or
    FORCE_COLOR, ``isatty()`` false: no style is written), and ``text`` has nothing rich
    changes: no markup tag (``[``), no emoji code (``:name:``), only printable characters
    (no control code rich strips, no tab it expands, one line) and no trailing blank (soft
    wrap keeps the line whole). Anything else goes to rich (tests/cli/test_startup.py holds
    the two equal)."""
    import builtins

    if (sys.stderr is None or hasattr(builtins, "get_ipython")
            or "TTY_COMPATIBLE" in os.environ or "FORCE_COLOR" in os.environ
            or getattr(sys.stdin, "__module__", "").startswith("idlelib")):
        return False
    isatty = getattr(sys.stderr, "isatty", None)
    try:
        if isatty is None or isatty():
            return False
    except ValueError:
        return False
    return ("[" not in text and text.isprintable() and text == text.rstrip()
            and _EMOJI_CODE.search(text) is None)


def failed_checks(res: dict) -> str:
    """`` (failed: residual displacement, ...)`` for the design checks that fail, or ""."""
    failed = [r["check"] for r in res.get("design_checks", ()) if r.get("status") == "fail"]
    return f" (failed: {', '.join(failed)})" if failed else ""
