"""Tables and lines written without rich where rich would write the same characters.

On a standard output that is no terminal (CI logs, pipes, a notebook capturing output) rich
writes no style, only characters; for the shapes the command line prints (a table of plain text
cells with a title and caption, one line of text) those characters follow from a few rules of
rich's own (``rich.table.Table``, ``rich.text.Text``, ``rich.markup``), written out here. A
table or line that these rules cover exactly is rendered here and rich is never imported (its
import and first table cost ~0.05 s, docs/performance.md); anything else, and every terminal,
goes to rich. tests/cli/test_plain_tables.py holds the two equal, byte for byte, against rich's
own rendering.

What is covered (anything outside it returns None: the caller uses rich):

- the text: printable ASCII after markup (one cell per character, no control code, tab or
  newline), no trailing blank, no emoji code (``:name:``), and as markup tags only the styles
  the command line writes (``[bold]``, ``[red]``, ...: no style survives on a non-terminal),
  each closed, besides escapes (``\\[``);
- a table: rich's default ``Table`` (box ``HEAVY_HEAD``, ``SQUARE`` without a header, padding
  one blank each side, no expand, no lines, no footer) with only ``title``, ``caption`` and
  ``show_header`` given, columns of ``justify`` left or right, rows of ``str`` cells with only
  a row ``style`` (no style is written); columns at their widest where they fit, else
  narrowed as rich narrows them (the widest first, then all evenly), cells wrapped at words
  (headers aligned to the bottom, cells to the top, a word wider than its cell cut with an
  ellipsis), titles and captions centred and wrapped (no word wider than the table);
- a line: ``print(text)`` with only ``highlight`` or ``markup`` given, wrapped at words (no
  word wider than the width).
"""

from __future__ import annotations

import os
import re
import sys
from typing import TYPE_CHECKING, Any

if TYPE_CHECKING:  # types only: this module draws tables without rich
    from rich.table import Table as RichTable

#: a markup tag as rich.markup reads one (RE_TAGS): backslashes, ``[``, a tag, ``]``
_TAG = re.compile(r"(\\*)\[([a-z#/@][^[]*?)]")
#: the style tags the command line writes (no style is written on a non-terminal); their
#: closing tags close them (rich.markup: by name, the last one opened)
_STYLE_TAGS = ("bold", "red", "green", "yellow", "bold red", "bold green")
#: an emoji code as rich's markup reads one (rich._emoji_replace): ``:name:``
_EMOJI_CODE = re.compile(r"(:(\S*?)(?:(?:\-)(emoji|text))?:)")

# rich.box.HEAVY_HEAD (a table with a header) and rich.box.SQUARE (without: rich's
# get_plain_headed_box); the rows: top, header row, under the header, body row, bottom
_HEAVY_HEAD = ("┏━┳┓", "┃ ┃┃", "┡━╇┩", "│ ││", "└─┴┘")
_SQUARE = ("┌─┬┐", "│ ││", "├─┼┤", "│ ││", "└─┴┘")
#: the row styles the command line gives (rich refuses a style it cannot read: only these here)
_ROW_STYLES = (None, "bold red")


def plain_width() -> int | None:
    """The width rich's stdout console would use where it writes no style, or None where it
    may write styles or where its width is not known here (then rich is used).

    rich's console is no terminal (``Console.is_terminal``) when no Jupyter or IDLE runs it, no
    ``TTY_COMPATIBLE`` or ``FORCE_COLOR`` is set and ``isatty()`` is false; on Windows it may
    substitute the box, and an encoding other than UTF-8 draws an ASCII box: both go to rich.
    The width is common._width's 140 unless ``COLUMNS`` is set, then rich's own reading of it
    (its digits) where it is a number from 10 up."""
    import builtins

    out = sys.stdout
    if (out is None or sys.platform == "win32" or hasattr(builtins, "get_ipython")
            or "TTY_COMPATIBLE" in os.environ or "FORCE_COLOR" in os.environ
            or getattr(sys.stdin, "__module__", "").startswith("idlelib")):
        return None
    if not (getattr(out, "encoding", "utf-8") or "utf-8").lower().startswith("utf"):
        return None
    isatty = getattr(out, "isatty", None)
    try:
        if isatty is None or isatty():
            return None
    except ValueError:
        return None
    columns = os.environ.get("COLUMNS")
    if not columns:
        return 140
    if columns.isascii() and columns.isdigit() and 10 <= int(columns) <= 10_000:
        return int(columns)
    return None


def plain_text(markup: str, *, markup_on: bool = True) -> str | None:
    """The characters rich writes for ``markup`` (console markup, emoji codes on), or None where
    it may write others than this reading gives (see the module's rules)."""
    if not isinstance(markup, str) or _EMOJI_CODE.search(markup) is not None:
        return None
    if markup_on and "[" in markup:
        # rich.markup.render and _parse: text between tags with each ``\\[`` made ``[``; a tag
        # after 2k + 1 backslashes is k backslashes and the tag's own text; after 2k, k
        # backslashes and the tag itself (here only the style tags of _STYLE_TAGS and their closing tags)
        parts: list[str] = []
        position = 0
        open_tags: list[str] = []
        for match in _TAG.finditer(markup):
            parts.append(markup[position:match.start()].replace("\\[", "["))
            backslashes, escaped = divmod(len(match.group(1)), 2)
            parts.append("\\" * backslashes)
            tag = match.group(2)
            if escaped:
                parts.append(f"[{tag}]")
            elif tag in _STYLE_TAGS:
                open_tags.append(tag)
            elif tag.startswith("/") and tag[1:] in open_tags:  # closes the last tag of that style
                del open_tags[len(open_tags) - 1 - open_tags[::-1].index(tag[1:])]
            else:
                return None
            position = match.end()
        if open_tags:
            return None
        text = "".join(parts) + markup[position:].replace("\\[", "[")
    else:
        text = markup
    if not (text.isascii() and text.isprintable()) or text != text.rstrip():
        return None
    return text


class TableSpec:
    """A table as the command line builds one (``Table(title=...)``, ``add_column``,
    ``add_row``): the calls are kept, to be replayed on ``rich.table.Table`` where rich draws
    it (:meth:`rich`) or drawn here (:meth:`plain`)."""

    def __init__(self, *args: Any, **kwargs: Any) -> None:
        self._args = args
        self._kwargs = kwargs
        self._columns: list[tuple[tuple[Any, ...], dict[str, Any]]] = []
        self._rows: list[tuple[tuple[Any, ...], dict[str, Any]]] = []

    def add_column(self, *args: Any, **kwargs: Any) -> None:
        self._columns.append((args, kwargs))

    def add_row(self, *args: Any, **kwargs: Any) -> None:
        self._rows.append((args, kwargs))

    def rich(self) -> RichTable:
        """The same table as ``rich.table.Table``."""
        from rich.table import Table

        table = Table(*self._args, **self._kwargs)
        for args, kwargs in self._columns:
            table.add_column(*args, **kwargs)
        for args, kwargs in self._rows:
            table.add_row(*args, **kwargs)
        return table

    def plain(self, width: int) -> str | None:
        """The characters rich writes for this table at console width ``width`` on a console
        that writes no style, or None where the module's rules do not cover it."""
        kw = self._kwargs
        if self._args or set(kw) - {"title", "caption", "show_header"} or not self._columns:
            return None
        show_header = kw.get("show_header", True)
        if show_header not in (True, False):
            return None
        headers: list[str] = []
        justify: list[str] = []
        for args, ckw in self._columns:
            if len(args) > 1 or set(ckw) - {"justify"} or ckw.get("justify", "left") not in ("left", "right"):
                return None
            header = plain_text(args[0] if args else "")
            if header is None:
                return None
            headers.append(header)
            justify.append(ckw.get("justify", "left"))
        rows: list[list[str]] = []
        for args, rkw in self._rows:
            if len(args) != len(headers) or set(rkw) - {"style"} or rkw.get("style") not in _ROW_STYLES:
                return None
            cells = [text for text in map(plain_text, args) if text is not None]
            if len(cells) != len(args):  # a cell the module does not cover
                return None
            rows.append(cells)
        shown = [headers, *rows] if show_header else rows
        if not shown:  # rich draws an empty column as wide as the console
            return None
        widths = column_widths([max(len(row[i]) for row in shown) for i in range(len(headers))], width)
        if widths is None:
            return None
        table_width = sum(widths) + len(widths) + 1
        lines: list[str | None] = []
        for key in ("title", "caption"):
            if kw.get(key) is None or kw.get(key) == "":
                lines.append(None)
                continue
            text = plain_text(kw[key])
            wrapped = None if text is None else wrap(text, table_width)
            if wrapped is None:
                return None
            # Lines.justify "center": each line without its trailing blanks, the left half of
            # the spare width before it, the rest after
            centred = []
            for line in wrapped:
                line = line.rstrip()
                left = (table_width - len(line)) // 2
                centred.append(" " * left + line + " " * (table_width - len(line) - left))
            lines.append("\n".join(centred))
        title, caption = lines
        box = _HEAVY_HEAD if show_header else _SQUARE

        def rule(chars: str) -> str:
            return chars[0] + chars[2].join(chars[1] * w for w in widths) + chars[3]

        def row(chars: str, cells: list[str], header: bool) -> list[str]:
            # each cell wrapped in its column (a blank each side), the row as high as its
            # highest cell: a header's cells aligned to the bottom, a body's to the top
            wrapped = [cell_lines(c, w - 2, j) for c, w, j in zip(cells, widths, justify)]
            height = max(len(c) for c in wrapped)
            blocks = []
            for c, w in zip(wrapped, widths):
                blank = [" " * (w - 2)] * (height - len(c))
                blocks.append(blank + c if header else c + blank)
            return [chars[0] + chars[2].join(" " + block[k] + " " for block in blocks) + chars[3]
                    for k in range(height)]

        out = [] if title is None else [title]
        out.append(rule(box[0]))
        if show_header:
            out.extend(row(box[1], headers, True))
            out.append(rule(box[2]))
        for cells in rows:
            out.extend(row(box[3], cells, False))
        out.append(rule(box[4]))
        if caption is not None:
            out.append(caption)
        return "\n".join(out) + "\n"


def plain_print(objects: tuple[Any, ...], kwargs: dict[str, Any], width: int) -> str | None:
    """What ``Console.print(*objects, **kwargs)`` writes at width ``width`` on a console that
    writes no style, or None where the module's rules do not cover it."""
    if len(objects) != 1 or set(kwargs) - {"highlight", "markup"}:
        return None
    (obj,) = objects
    if isinstance(obj, TableSpec):
        return obj.plain(width)
    markup = kwargs.get("markup", True)
    if markup not in (True, False) or not isinstance(obj, str):
        return None
    text = plain_text(obj, markup_on=markup)
    lines = None if text is None else wrap(text, width)
    return None if lines is None else "\n".join(lines) + "\n"


def column_widths(longest: list[int], width: int) -> list[int] | None:
    """The widths (a blank each side included) rich's ``Table`` gives columns whose longest
    lines are ``longest`` on a console ``width`` wide (``Table._calculate_column_widths``
    without expand or fixed widths): each at its widest where they fit; else the widest
    columns narrowed first (``_collapse_widths``), then all evenly (``ratio_reduce``). None
    where a column would be under 3 (rich's cells of no width: not done here)."""
    max_width = width - len(longest) - 1  # the borders: 2 edges, n - 1 dividers
    if max_width < 1:
        return None
    widths = [min(n + 2, max_width) for n in longest]  # Measurement.with_maximum
    if sum(widths) > max_width:
        excess = sum(widths) - max_width
        while excess > 0:  # _collapse_widths (every column may wrap)
            widest = max(widths)
            second = max((w for w in widths if w != widest), default=0)
            if not widest - second:
                break
            ratios = [1 if w == widest else 0 for w in widths]
            widths = _ratio_reduce(excess, ratios, [min(excess, widest - second)] * len(widths), widths)
            excess = sum(widths) - max_width
        if excess > 0:  # the last resort: every column evenly
            widths = _ratio_reduce(excess, [1] * len(widths), widths, widths)
        # measured again at its width: a column no wider than its longest line
        widths = [min(w, n + 2) for w, n in zip(widths, longest)]
    if min(widths) < 3:
        return None
    return widths


def _ratio_reduce(total: int, ratios: list[int], maximums: list[int], values: list[int]) -> list[int]:
    """rich._ratio.ratio_reduce: ``total`` taken from ``values`` in proportion to ``ratios``,
    at most ``maximums`` each (Python's ``round``, half to even, as there)."""
    ratios = [r if m else 0 for r, m in zip(ratios, maximums)]
    total_ratio = sum(ratios)
    if not total_ratio:
        return values[:]
    remaining = total
    result = []
    for ratio, maximum, value in zip(ratios, maximums, values):
        if ratio and total_ratio > 0:
            distributed = min(maximum, round(ratio * remaining / total_ratio))
            result.append(value - distributed)
            remaining -= distributed
            total_ratio -= ratio
        else:
            result.append(value)
    return result


def cell_lines(text: str, width: int, justify: str) -> list[str]:
    """``text`` in a table cell ``width`` wide, as rich renders it there (``Text.wrap`` with
    the column's overflow ``ellipsis``: a word wider than the cell on a line of its own, cut
    with ``…``; ``Lines.justify`` left or right), each line exactly ``width`` long."""
    breaks = []
    offset = 0
    position = 0
    while (match := _WORD.match(text, position)) is not None:  # divide_line, fold=False
        start, position = match.span()
        word = match.group(0)
        length = len(word.rstrip())
        if width - offset >= length:
            offset += len(word)
        elif length > width:
            if start:
                breaks.append(start)
            offset = len(word)
        elif offset and start:
            breaks.append(start)
            offset = len(word)
    lines = []
    for a, b in zip([0, *breaks], [*breaks, len(text)]):
        line = text[a:b]
        if len(line) > width:  # rstrip_end
            line = line[:len(line) - min(len(line) - len(line.rstrip()), len(line) - width)]
        if justify == "right":
            line = line.rstrip()
        if len(line) > width:  # truncate, overflow "ellipsis"
            line = line[:width - 1] + "\u2026"
        lines.append(line.ljust(width) if justify == "left" else line.rjust(width))
    return lines


#: a word as rich's wrapping reads one (rich._wrap.re_word): its blanks before and after
_WORD = re.compile(r"\s*\S+\s*")


def wrap(text: str, width: int) -> list[str] | None:
    """``text`` (one line of one-cell characters) in lines of at most ``width`` as rich wraps
    it (rich._wrap.divide_line, then Text.rstrip_end), or None where a word is wider than the
    width (rich folds it: not done here)."""
    breaks = []
    offset = 0
    position = 0
    while (match := _WORD.match(text, position)) is not None:
        start, position = match.span()
        word = match.group(0)
        length = len(word.rstrip())
        if width - offset >= length:  # the word fits on this line
            offset += len(word)
        elif length > width:
            return None
        elif offset and start:  # to the next line
            breaks.append(start)
            offset = len(word)
    lines = []
    for a, b in zip([0, *breaks], [*breaks, len(text)]):
        line = text[a:b]
        if len(line) > width:  # rstrip_end: the blanks beyond the width go
            excess = len(line) - width
            blanks = len(line) - len(line.rstrip())
            line = line[:len(line) - min(blanks, excess)]
            if len(line) > width:
                return None
        lines.append(line)
    return lines
