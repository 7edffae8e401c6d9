"""Tables and lines written without rich are what rich writes (srbdesign/cli/plain_tables.py).

Source of every expected value: rich itself (``rich.console.Console`` on a file that is no
terminal, at the width given, printing the same ``rich.table.Table`` or text), run here on the
same input. Tolerance: none (the characters, exact). Where the plain renderer declines (None),
rich is used and nothing is compared; the tests also hold that it does not decline the shapes
the command line prints at the width of a non-terminal (140).
"""

from __future__ import annotations

import io
import random

import pytest

from srbdesign.cli import plain_tables
from srbdesign.cli.plain_tables import TableSpec, plain_print, plain_text, plain_width


@pytest.fixture(autouse=True)
def _no_terminal_env(monkeypatch):
    for name in ("FORCE_COLOR", "TTY_COMPATIBLE", "COLUMNS"):
        monkeypatch.delenv(name, raising=False)


def _rich(objects, kwargs, width: int) -> str:
    from rich.console import Console

    buf = io.StringIO()
    Console(file=buf, width=width).print(*(o.rich() if isinstance(o, TableSpec) else o for o in objects), **kwargs)
    return buf.getvalue()


def _same_or_declined(objects, kwargs, width: int) -> bool:
    """True where the plain renderer wrote something (and it equals rich's), False where it
    declined."""
    plain = plain_print(objects, kwargs, width)
    if plain is None:
        return False
    assert plain == _rich(objects, kwargs, width), (objects, kwargs, width)
    return True


class _Capture:
    """A console that keeps what the command line prints (tables and lines)."""

    def __init__(self):
        self.printed = []

    def print(self, *objects, **kwargs):
        self.printed.append((objects, kwargs))


def _size_doc(**extra):
    from srbdesign.design.sizing import SizeOptions, size_design

    return size_design(SizeOptions.from_options({"pga": 0.5, "target": 0.12, **extra})).to_dict()


def _cli_prints(monkeypatch, stops: bool = False):
    """What ``size`` (with a capacity and a vertical factor: every table it draws) and
    ``analyze harmonic`` (with end stops: every row) print, captured."""
    from srbdesign.cli import analyze, size
    from srbdesign.core.excitation import Harmonic
    from srbdesign.design.analysis import analyze as run
    from srbdesign.design.analysis import bearing_from_options, harmonic_info
    from srbdesign.units import G

    cap = _Capture()
    monkeypatch.setattr(size, "console", cap)
    monkeypatch.setattr(analyze, "console", cap)
    size.show_design(_size_doc(capacity=0.15, vertical_factor=0.2))
    size.show_design(_size_doc())
    bearing = bearing_from_options({"stop": 0.05, "stop_stiffness": 1e6} if stops else {})
    exc = Harmonic(0.6 * G, 1.5, None, None, 200, exact=True)
    doc, response = run(bearing, exc, harmonic_info(exc))
    analyze._report(doc, response, False, None)
    return cap.printed


def test_the_command_lines_tables_are_what_rich_writes(monkeypatch):
    """Every table and line ``size`` and ``analyze harmonic`` print (with end stops too, whose
    events row, 135 characters, rich wraps at 140 columns): at 140 columns (a non-terminal's
    width, common._width) all are written without rich and equal rich's; at narrower widths
    (COLUMNS), where columns are narrowed, cells, titles and notes wrap, each is equal where
    written and declined (rich) where not."""
    printed = _cli_prints(monkeypatch) + _cli_prints(monkeypatch, stops=True)
    assert sum(isinstance(o[0], TableSpec) for o, _ in printed) >= 16
    assert all(_same_or_declined(objects, kwargs, 140) for objects, kwargs in printed)
    written = declined = 0
    for width in (200, 120, 100, 80, 60, 40, 20):
        for objects, kwargs in printed:
            if _same_or_declined(objects, kwargs, width):
                written += 1
            else:
                declined += 1
    assert written > declined


_WORDS = ["a", "bb", "peak", "0.12345", "\\[g]", "\\[N]", "[bold]beta[/bold]", "x_u''", "|x|", "(eq 10)",
          "-", "=", "yes", "no", "1e-05", "a/b", "[1]", "[x", "long-word-without-blanks", "[red]no[/red]",
          "[bold green]PASSES[/bold green]", "[bold red]FAILS[/bold red]"]


def _text(rng: random.Random, n: int) -> str:
    words = [rng.choice(_WORDS) for _ in range(n)]
    sep = [rng.choice([" ", " ", " ", "  "]) for _ in words]
    lead = rng.choice(["", "", "  "]) if words else ""
    return lead + "".join(w + s for w, s in zip(words, sep)).rstrip()


def test_random_tables_are_what_rich_writes():
    """600 random tables (1-4 columns, left/right, with and without header, title and caption
    of 0-30 words, cells of 0-4 words with escapes, bold, brackets that are no tag, several
    blanks) at widths 10-160: equal wherever written; over 200 of them written, over 20 with
    a title wrapped."""
    rng = random.Random(20261224)
    written = wrapped = 0
    for _ in range(600):
        kwargs = {}
        if rng.random() < 0.8:
            kwargs["title"] = _text(rng, rng.randint(0, 30))
        if rng.random() < 0.3:
            kwargs["caption"] = _text(rng, rng.randint(0, 20))
        if rng.random() < 0.3:
            kwargs["show_header"] = False
        t = TableSpec(**kwargs)
        n = rng.randint(1, 4)
        for _ in range(n):
            t.add_column(_text(rng, rng.randint(0, 2)), justify=rng.choice(["left", "right"]))
        for _ in range(rng.randint(0, 8)):
            t.add_row(*(_text(rng, rng.randint(0, 4)) for _ in range(n)),
                      style=rng.choice([None, "bold red"]))
        width = rng.randint(10, 160)
        if _same_or_declined((t,), {}, width):
            written += 1
            wrapped += len(kwargs.get("title", "")) > t.plain(width).index("\n")
    assert written > 200 and wrapped > 20


def test_random_wide_tables_are_what_rich_writes():
    """400 random tables too wide for their width (1-9 columns, cells of 0-8 words with words
    longer than any cell, 10-160 columns): rich narrows the widest columns first, then all
    evenly, wraps the cells (headers aligned to the bottom, cells to the top) and cuts a word
    wider than its cell with an ellipsis; equal wherever written, most written, over 150 of
    them narrowed."""
    words = [*_WORDS, "averyveryverylongwordthatwillnotfit", "x" * 50, "mid-length-word"]
    rng = random.Random(2)

    def text(n: int) -> str:
        ws = [rng.choice(words) for _ in range(n)]
        lead = rng.choice(["", "", "  "]) if ws else ""
        return lead + "".join(w + rng.choice([" ", " ", "  "]) for w in ws).rstrip()

    written = narrowed = 0
    for _ in range(400):
        kwargs = {}
        if rng.random() < 0.7:
            kwargs["title"] = text(rng.randint(0, 12))
        if rng.random() < 0.3:
            kwargs["show_header"] = False
        t = TableSpec(**kwargs)
        n = rng.randint(1, 9)
        headers = [text(rng.randint(0, 3)) for _ in range(n)]
        for h in headers:
            t.add_column(h, justify=rng.choice(["left", "right"]))
        rows = [[text(rng.randint(0, 8)) for _ in range(n)] for _ in range(rng.randint(1, 6))]
        for r in rows:
            t.add_row(*r)
        width = rng.randint(10, 160)
        if _same_or_declined((t,), {}, width):
            written += 1
            shown = [headers, *rows] if kwargs.get("show_header", True) else rows
            narrowed += sum(max(len(plain_text(r[i])) for r in shown) + 3 for i in range(n)) + 1 > width
    assert written > 250 and narrowed > 150


def test_random_lines_are_what_rich_writes():
    """800 random lines (0-60 words, with markup on and off, highlight on and off) at widths
    10-160: wrapped as rich wraps them; equal wherever written, most written."""
    rng = random.Random(7)
    written = 0
    for _ in range(800):
        kwargs = rng.choice([{}, {"highlight": False}, {"markup": False}, {"highlight": False, "markup": True}])
        written += _same_or_declined((_text(rng, rng.randint(0, 60)),), kwargs, rng.randint(10, 160))
    assert written > 600


@pytest.mark.parametrize("text", [
    "a \u03b2 b", "wide \u6f22\u5b57", ":smile: and :x:", "a [blue]tag[/blue]", "a [/bold] close", "[bold]open", "[bold red]x[/bold]",
    "a\ttab", "two\nlines", "bell\x07", "ends with a blank ", "a [link=x]y[/link]", "two \\\\[g] backslashes",
])
def test_what_the_plain_renderer_declines(text):
    """Text it does not cover: non-ASCII (rich measures cells), emoji codes, other markup, a
    stray closing tag (rich refuses it), control characters, trailing blanks: declined as a
    line, as a cell and as a title, and so left to rich."""
    assert plain_text(text) is None
    assert plain_print((text,), {}, 140) is None
    t = TableSpec(title=text)
    t.add_column("c")
    t.add_row("x")
    assert t.plain(140) is None
    t = TableSpec()
    t.add_column("c")
    t.add_row(text)
    assert t.plain(140) is None


def test_other_table_options_and_print_options_are_declined():
    """A table option, column option or print option the plain renderer does not model, a
    rich object as a cell or title, a row style it does not know, an empty headerless table:
    all left to rich."""
    from rich.text import Text

    def table(**kw):
        t = TableSpec(**kw)
        t.add_column("c")
        t.add_row("x")
        return t

    assert table().plain(140) is not None
    assert table(box=None).plain(140) is None and table(expand=True).plain(140) is None
    assert table(title=Text("t")).plain(140) is None
    t = TableSpec()
    t.add_column("c", no_wrap=True)
    assert t.plain(140) is None
    t = TableSpec()
    t.add_column("c", justify="center")
    assert t.plain(140) is None
    t = TableSpec()
    t.add_column("c")
    t.add_row(Text("x"))
    assert t.plain(140) is None
    t = TableSpec()
    t.add_column("c")
    t.add_row("x", style="blink magenta")
    assert t.plain(140) is None
    t = TableSpec(show_header=False)
    t.add_column("c")
    assert t.plain(140) is None
    assert plain_print(("x",), {"style": "red"}, 140) is None
    assert plain_print(("x", "y"), {}, 140) is None
    assert plain_print(("x " * 10 + "y" * 30,), {}, 20) is None  # a word wider than the width: rich folds it


@pytest.mark.parametrize(("env", "expected"), [
    ({}, 140), ({"COLUMNS": ""}, 140), ({"COLUMNS": "80"}, 80), ({"COLUMNS": "200"}, 200),
    ({"COLUMNS": "abc"}, None), ({"COLUMNS": "5"}, None), ({"COLUMNS": "\u00b2"}, None),
    ({"FORCE_COLOR": "1"}, None), ({"FORCE_COLOR": ""}, None), ({"TTY_COMPATIBLE": "0"}, None),
])
def test_plain_width_is_the_width_rich_uses(env, expected, monkeypatch):
    """The width of a non-terminal: what rich's console (made as common makes it) reads, where
    the renderer is used; None (rich) where rich may write styles or reads the width otherwise."""
    from rich.console import Console

    from srbdesign.cli import common

    for k, v in env.items():
        monkeypatch.setenv(k, v)
    assert plain_width() == expected
    if expected is not None:
        console = Console(file=io.StringIO(), width=common._width())
        assert console.width == expected and not console.is_terminal


def test_a_terminal_or_another_encoding_goes_to_rich(monkeypatch):
    """A terminal (``isatty()``) and a non-UTF-8 encoding (rich draws an ASCII box) are rich's."""

    class Tty(io.StringIO):
        encoding = "utf-8"

        def isatty(self):
            return True

    class Latin(io.StringIO):
        encoding = "latin-1"

    monkeypatch.setattr(plain_tables.sys, "stdout", Tty())
    assert plain_width() is None
    monkeypatch.setattr(plain_tables.sys, "stdout", Latin())
    assert plain_width() is None


def test_console_print_writes_rich_characters_on_either_road(capsys):
    """``common.console.print`` of a covered table (no rich) and of one it declines (rich):
    both as rich's console writes them at the width of a non-terminal (140)."""
    from srbdesign.cli import common

    covered = common.Table(title="covered")
    covered.add_column("a")
    covered.add_row("\\[g] [bold]1[/bold]")
    declined = common.Table(title="declined \u03b2")
    declined.add_column("a")
    declined.add_row("x")
    for t in (covered, declined):
        common.console.print(t)
        assert capsys.readouterr().out == _rich((t,), {}, 140)


def test_once_rich_is_made_its_width_is_used(capsys, monkeypatch):
    """After a print went to rich (its console made at the width of that moment), the plain
    renderer writes at that console's width, as rich would, even where ``COLUMNS`` changed
    since (several commands in one process: the test runner)."""
    from srbdesign.cli import common

    monkeypatch.setattr(common.console, "_console", None)
    monkeypatch.setenv("COLUMNS", "100")
    rich_console = common.console.rich
    monkeypatch.setenv("COLUMNS", "60")
    text = " ".join(["word"] * 16)  # 79 characters: one line at 100 columns, two at 60
    assert plain_print((text,), {}, 60).count("\n") == 2
    common.console.print(text)
    plain = capsys.readouterr().out
    rich_console.print(text)
    assert plain == capsys.readouterr().out == text + "\n"
