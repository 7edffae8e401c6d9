"""An Agg canvas that measures, shapes and rasterises each piece of text once a process.

matplotlib's Agg renderer spends most of a line figure's time on text: measuring every label
for the layout (once per renderer, and the canvas makes a new renderer at every cropped size),
shaping it again when it is drawn (``FT2Font._layout``: one call per label and per draw), and
rendering each glyph through FreeType at its sub-pixel position. A batch draws the same tick
labels, axis labels and legend entries dozens of times. :class:`Renderer` keeps, for the whole
process:

- the extent of each (text, font properties, dpi): what ``get_text_width_height_descent``
  returns does not depend on the renderer's size;
- the glyphs of each shaped text (font, glyph index, offset), as ``draw_text`` computes them;
- the coverage bitmap of each glyph at each sub-pixel phase of its position: FreeType
  rasterises the outline translated by the position in 1/64 pixel, and a translation by whole
  pixels moves the bitmap by as many pixels without changing it, so the bitmap is rendered at
  the fractional part and placed at the whole part.

Every cached value is the one matplotlib would compute, so the pixels are the same
(tests/test_report_drawing.py compares a figure drawn both ways byte for byte). The shaping and
glyph caches use matplotlib's private Agg text path (matplotlib 3.11: ``FT2Font._layout`` and
``RendererAgg._draw_text_glyphs_and_boxes``); with a matplotlib that has no such path only the
extents are cached and the drawing is matplotlib's own.

The caches are also kept between processes, in a file of matplotlib's cache folder (below:
"the caches kept between processes"), so a process's first figures find the labels measured,
shaped and rasterised by earlier runs (tests/test_text_cache.py).
"""

from __future__ import annotations

import math
from typing import Any

import numpy as np

from srbdesign.report.mpl_import import import_matplotlib

import_matplotlib()  # before the imports below: matplotlib as the figures import it (also in a fork server)

from matplotlib import ft2font as ft2font_module  # noqa: E402
from matplotlib.backends.backend_agg import FigureCanvasAgg, RendererAgg, get_hinting_flag  # noqa: E402
from matplotlib.ft2font import FT2Font  # noqa: E402

#: Whether this matplotlib draws text through the private path the shaping and glyph caches
#: mirror (see the module docstring).
GLYPH_PATH = hasattr(RendererAgg, "_draw_text_glyphs_and_boxes") and hasattr(FT2Font, "_layout") \
    and hasattr(FT2Font, "_render_glyph") and hasattr(FT2Font, "_set_transform")

#: Entries each cache holds before it is emptied (a bound on memory in a long-lived process:
#: a glyph bitmap is a few hundred bytes, a batch of the paper's figures uses ~30 000).
MAX_ENTRIES = 200_000

_EXTENTS: dict = {}
_SHAPES: dict = {}
_GLYPHS: dict = {}
_MATRICES: dict = {}
_HEIGHTS: dict = {}


def _prop_key(prop) -> tuple:
    """What a text's font depends on (the fields ``FontProperties.__hash__`` hashes)."""
    return (tuple(prop.get_family()), prop.get_slant(), prop.get_variant(), prop.get_weight(),
            prop.get_stretch(), prop.get_size(), prop.get_file(), prop.get_math_fontfamily())


def _put(cache: dict, key, value):
    if len(cache) >= MAX_ENTRIES:
        cache.clear()
    cache[key] = value
    if not _DISK["dirty"] and cache is not _MATRICES:  # the matrices are not kept in the file
        _mark_dirty()
    return value


def clear_caches() -> None:
    """Forget every cached extent, shape and glyph (after a change of fonts or rcParams)."""
    for c in (_EXTENTS, _SHAPES, _GLYPHS, _MATRICES, _HEIGHTS):
        c.clear()
    _DISK.update(loaded=False, dirty=False, file=None, header=None, fonts=None)  # the file is read again


# --- the caches kept between processes ---------------------------------------------------------
#
# A process's first figures measure, shape and rasterise every label afresh (about 0.1 s of CPU
# for the design example's four figures, 0.5-0.9 s for the paper's 43). The extents, shapes and
# glyph bitmaps are functions of the text, the font file, its size, the dpi and the hinting and
# rendering settings only, so they are written to a file in matplotlib's cache folder when a
# process that computed new ones ends, and the next process reads them. The file is used only
# when it was written for the same matplotlib, FreeType, font list, ``font.*`` and ``text.*``
# rcParams and font files (the size and modification time of every font in matplotlib's list
# and of each one used; a process whose fonts changed while it ran writes none); anything else
# (another version, a changed font, a truncated or foreign file) is ignored and the caches start
# empty. JSON and raw bytes, no pickle. An entry of the file is decoded when a lookup first
# misses the in-memory cache, so a process pays for the entries it uses (and the parse).
# ``SRBDESIGN_TEXT_CACHE``: ``0`` neither reads nor writes a file, a path names the file.

#: The environment variable naming the file (``0``: none).
CACHE_ENV = "SRBDESIGN_TEXT_CACHE"
_MAGIC = b"srbdesign text cache 4\n"
#: Glyph bitmaps a cache file holds at most (a few hundred bytes each); past it a process
#: writes its own entries only (and of its glyphs the first this many).
MAX_FILE_GLYPHS = 40_000
_NAMES = ("extents", "heights", "shapes", "glyphs")
#: loaded: the file was read (once a process); dirty: a value was computed since; hooked: the
#: write at exit is registered; file: the file's entries not yet decoded, by cache, with its
#: glyph bytes ("blob") and fonts; header: the settings when it was read; fonts: the font
#: files' states then (:func:`_font_states`).
_DISK: dict = {"loaded": False, "dirty": False, "hooked": False, "file": None, "header": None, "fonts": None}
_FLAGS: dict = {}
_SCALARS = frozenset((str, int, float, bool, type(None)))
#: FreeType's load flags (an enum from matplotlib 3.10; ints before, which JSON holds as they are)
_LoadFlags: Any = getattr(ft2font_module, "LoadFlags", None)


def cache_path():
    """The file the caches are kept in between processes, or None (``SRBDESIGN_TEXT_CACHE=0``)."""
    import os
    from pathlib import Path

    given = os.environ.get(CACHE_ENV)
    if given == "0":
        return None
    if given:
        return Path(given)
    import matplotlib

    return Path(matplotlib.get_cachedir()) / "srbdesign-text-cache.bin"


def _header() -> dict:
    """What every cached value depends on besides its key (the font files are checked apart)."""
    import matplotlib
    from matplotlib import ft2font
    from matplotlib.font_manager import fontManager

    params = matplotlib.rcParams  # only these keys read: reading "backend" would resolve the backend
    rc = {k: repr(params[k]) for k in sorted(params.keys()) if k.startswith(("font.", "text."))}
    return {"matplotlib": matplotlib.__version__, "freetype": ft2font.__freetype_version__,
            "rc": rc, "fonts": repr(fontManager.ttflist), "agg_text": 4}


class _Unwritable(Exception):
    """A key or value JSON cannot hold as it is (left out of the file)."""


def _enc(obj):
    """``obj`` as JSON writes it and :func:`_dec` reads it back equal: str, int, float, bool and
    None as they are, tuples as lists, FreeType's load flags as ``{"LoadFlags": value}``."""
    kind = type(obj)
    if kind is tuple:  # most keys: flat tuples of scalars, encoded in one pass
        return [o if type(o) in _SCALARS else _enc(o) for o in obj]
    if kind in _SCALARS:
        return obj
    if kind is _LoadFlags:
        return {"LoadFlags": obj.value}
    if isinstance(obj, (str, bool, int, float)):
        return obj
    if isinstance(obj, tuple):
        return [_enc(o) for o in obj]
    raise _Unwritable(kind.__name__)


def _dec(obj):
    """The value :func:`_enc` wrote."""
    kind = type(obj)
    if kind is list:
        return tuple([_dec(o) if type(o) in (list, dict) else o for o in obj])
    if kind is dict:
        flags = _FLAGS.get(obj["LoadFlags"])
        if flags is None:
            flags = _FLAGS[obj["LoadFlags"]] = _LoadFlags(obj["LoadFlags"])
        return flags
    return obj


def _key(key) -> str:
    """A key as the file names it (the same JSON text for equal keys)."""
    import json

    return json.dumps(_enc(key), separators=(",", ":"), allow_nan=False)


def _file_state(fname: str):
    import os

    try:
        st = os.stat(fname)
    except OSError:
        return None
    return [st.st_size, st.st_mtime_ns]


def _read(path) -> dict | None:
    """The entries of the file at ``path`` (undecoded, by cache; "blob": its glyph bytes), or
    None where it is absent, unreadable, foreign, truncated or written for other fonts or
    settings."""
    import json

    try:
        data = path.read_bytes()
    except OSError:
        return None
    if not data.startswith(_MAGIC):
        return None
    end = data.find(b"\n", len(_MAGIC))
    try:
        body = json.loads(data[len(_MAGIC):end])
        if body["header"] != _header() or len(data) - end - 1 != body["blob"]:
            return None
        if any(_file_state(f) != state for f, state in body["files"].items()):
            return None
        if not all(isinstance(body[name], dict) for name in _NAMES) or \
                not all(isinstance(t, dict) for t in body["glyphs"].values()):
            return None
    except (ValueError, KeyError, TypeError):
        return None
    got = {name: body[name] for name in _NAMES}
    got["blob"] = bytearray(data[end + 1:])
    got["fonts"] = {}
    return got


def _load() -> None:
    """Read the file of :func:`cache_path` (once a process)."""
    _DISK["loaded"] = True
    _DISK["header"] = _header()
    path = cache_path()
    if path is not None:
        _DISK["fonts"] = _font_states()  # before any value is computed (save_caches compares)
        _DISK["file"] = _read(path)


def _font_states(used=()) -> dict:
    """Size and modification time of every font file matplotlib knows (its font list) and of
    ``used``: what every cached value of a font depends on besides its key."""
    from matplotlib.font_manager import fontManager

    return {f: _file_state(f) for f in sorted({e.fname for e in fontManager.ttflist} | set(used))}


def _stored(name: str, key):
    """The value the file holds for ``key`` in the cache ``name`` (decoded once, then kept in
    the in-memory cache), or None."""
    if not _DISK["loaded"]:
        _load()
    got = _DISK["file"]
    if got is None:
        return None
    try:
        if name == "glyphs":  # by font file, each key without it
            table = got[name].get(key[0])
            raw = None if table is None else table.pop(_key(key[1:]), None)
        else:
            raw = got[name].pop(_key(key), None)
    except _Unwritable:
        return None
    if raw is None:
        return None
    value: Any
    try:
        if name == "glyphs":
            left, top, rows, cols, offset = raw
            value = (np.frombuffer(got["blob"], np.uint8, rows * cols, offset).reshape(rows, cols), left, top)
        elif name == "shapes":
            fonts = [_font(got, f) for f in raw[0]]
            value = tuple([(fonts[g[0]], *g[1:]) for g in raw[1]])
        else:
            value = _dec(raw)
    except (ValueError, TypeError, IndexError, KeyError, OSError, RuntimeError):  # a damaged entry
        return None
    cache = {"extents": _EXTENTS, "heights": _HEIGHTS, "shapes": _SHAPES, "glyphs": _GLYPHS}[name]
    if len(cache) >= MAX_ENTRIES:
        cache.clear()
    cache[key] = value
    return value


def _font(got: dict, fname: str):
    font = got["fonts"].get(fname)
    if font is None:
        from matplotlib.font_manager import get_font

        font = got["fonts"][fname] = get_font(fname)
    return font


def _mark_dirty() -> None:
    """Note that the caches hold values the file may not; have them written when this process
    ends (a worker of a process pool ends through multiprocessing's finalizers, not atexit)."""
    _DISK["dirty"] = True
    if _DISK["hooked"]:
        return
    _DISK["hooked"] = True
    import atexit
    import sys

    atexit.register(save_caches)
    mp = sys.modules.get("multiprocessing")
    if mp is not None and mp.parent_process() is not None:
        from multiprocessing import util

        util.Finalize(None, save_caches, exitpriority=0)


def _shape(glyphs: tuple) -> list:
    """A shaped text's glyphs for the file: ``[font files, rows]``, each row a glyph's (font,
    size, index, slant, extend, x, y) with the font's place in the list and scalars only (read
    back as they are)."""
    fnames: list = []
    rows = []
    for font, *rest in glyphs:
        if not all(isinstance(v, (int, float)) and not isinstance(v, bool) for v in rest):
            raise _Unwritable("glyph")
        if font.fname not in fnames:
            fnames.append(font.fname)
        rows.append([fnames.index(font.fname), *rest])
    return [fnames, rows]


def _glyph(value) -> tuple:
    buf, left, top = value
    if not isinstance(buf, np.ndarray) or buf.dtype != np.uint8 or buf.ndim != 2:
        raise _Unwritable("bitmap")
    return [int(left), int(top), buf.shape[0], buf.shape[1]], np.ascontiguousarray(buf).tobytes()


def _own_entries() -> dict:
    """This process's caches as the file holds them: by cache, key text -> JSON value (glyphs
    by font file, each (meta, bytes)); values JSON cannot hold are left out."""
    entries: dict = {name: {} for name in _NAMES}
    own = {"extents": (_EXTENTS, _enc), "heights": (_HEIGHTS, _enc), "shapes": (_SHAPES, _shape),
           "glyphs": (_GLYPHS, _glyph)}
    for name, (cache, enc) in own.items():
        for k, v in list(cache.items()):
            try:
                if name == "glyphs":
                    entries[name].setdefault(k[0], {})[_key(k[1:])] = enc(v)
                else:
                    entries[name][_key(k)] = enc(v)
            except _Unwritable:
                continue
    return entries


def _file_entries(got: dict) -> dict:
    """The entries :func:`_read` returned (those not yet decoded) as :func:`_own_entries` holds
    them (each glyph's bytes cut from the file's blob)."""
    blob = got["blob"]
    glyphs = {fname: {k: (v[:4], bytes(blob[v[4]:v[4] + v[2] * v[3]])) for k, v in table.items()}
              for fname, table in got["glyphs"].items()}
    return {"extents": got["extents"], "heights": got["heights"], "shapes": got["shapes"], "glyphs": glyphs}


def _merge(into: dict, entries: dict) -> None:
    """``entries`` added to ``into`` (the later value of a key wins; glyphs merged per font)."""
    for name in _NAMES:
        if name == "glyphs":
            for fname, table in entries[name].items():
                into[name].setdefault(fname, {}).update(table)
        else:
            into[name].update(entries[name])


def _glyph_count(entries: dict) -> int:
    return sum(len(t) for t in entries["glyphs"].values())


def _capped(entries: dict) -> dict:
    """``entries`` with at most MAX_FILE_GLYPHS glyphs (the first ones, font by font)."""
    glyphs, room = {}, MAX_FILE_GLYPHS
    for fname, table in entries["glyphs"].items():
        glyphs[fname] = dict(list(table.items())[:max(room, 0)])
        room -= len(table)
    return {**entries, "glyphs": glyphs}


def save_caches() -> None:
    """Write the caches, merged with what the file holds now (other processes may have added
    to it), to the file of :func:`cache_path`, atomically (a temporary file renamed over it).
    A cache: a failure to write is ignored, and nothing is written when no value was computed."""
    import json
    import os
    import tempfile

    if not _DISK["dirty"]:
        return
    _DISK["dirty"] = False
    path = cache_path()
    if path is None or _DISK.get("header") != _header():  # settings changed since: not written
        return
    if any(_file_state(f) != was for f, was in (_DISK["fonts"] or {}).items()):
        return  # a font file changed while this process ran: its values may be the old font's
    try:
        mine = _own_entries()
        union: dict = {name: {} for name in _NAMES}
        for part in [*(_file_entries(old) for old in (_read(path), _DISK["file"]) if old is not None), mine]:
            _merge(union, part)  # the file as it is now, as this process read it, and its own values
        entries = union if _glyph_count(union) <= MAX_FILE_GLYPHS else _capped(mine)
        files = {f for v in entries["shapes"].values() for f in v[0]} | set(entries["glyphs"])
        chunks: list = []
        glyphs: dict = {}
        offset = 0
        for fname, table in entries["glyphs"].items():
            out = glyphs[fname] = {}
            for k, (meta, data) in table.items():
                out[k] = [*meta, offset]
                chunks.append(data)
                offset += len(data)
        states = _font_states(files)
        if any(states[f] is None for f in files):
            return
        body = {"header": _header(), "blob": offset, "files": states, "extents": entries["extents"],
                "heights": entries["heights"], "shapes": entries["shapes"], "glyphs": glyphs}
        text = json.dumps(body, separators=(",", ":"), allow_nan=False).encode()
        path.parent.mkdir(parents=True, exist_ok=True)
        fd, tmp = tempfile.mkstemp(prefix=f".{path.name}.", suffix=".tmp", dir=path.parent)
        try:
            with os.fdopen(fd, "wb") as fh:
                fh.write(_MAGIC + text + b"\n")
                fh.writelines(chunks)
            os.replace(tmp, path)
        except BaseException:
            os.unlink(tmp)
            raise
    except (OSError, ValueError, TypeError, IndexError):
        return


class Renderer(RendererAgg):
    """matplotlib's Agg renderer with the process-wide text caches of this module."""

    def get_text_width_height_descent(self, s, prop, ismath):
        if ismath is not False:
            return super().get_text_width_height_descent(s, prop, ismath)
        key = (s, _prop_key(prop), self.dpi, get_hinting_flag())
        hit = _EXTENTS.get(key)
        if hit is None:
            hit = _stored("extents", key)
        if hit is None:
            hit = _put(_EXTENTS, key, super().get_text_width_height_descent(s, prop, ismath))
        return hit

    def _get_font_height_metrics(self, prop):
        # The hook Text._get_layout asks a renderer for a font's (ascent, descent, line gap)
        # [px]; without it Text reads them from the font's tables for every text at every
        # layout. Computed here as Text does (its figure's dpi is this renderer's: savefig
        # draws a figure at the renderer's dpi), once a font and size.
        key = (_prop_key(prop), self.dpi)
        hit = _HEIGHTS.get(key)
        if hit is None:
            hit = _stored("heights", key)
        if hit is None:
            hit = _put(_HEIGHTS, key, _font_heights(prop, self.dpi))
        return hit

    if GLYPH_PATH:
        def draw_text(self, gc, x, y, s, prop, angle, ismath=False, mtext=None):
            if ismath:
                return super().draw_text(gc, x, y, s, prop, angle, ismath, mtext)
            features = mtext.get_fontfeatures() if mtext is not None else None
            language = mtext.get_language() if mtext is not None else None
            flags = get_hinting_flag()
            try:
                key = (s, _prop_key(prop), self.dpi, flags, features, language)
                glyphs = _SHAPES.get(key)
            except TypeError:  # unhashable features or language: matplotlib's own path
                return super().draw_text(gc, x, y, s, prop, angle, ismath, mtext)
            if glyphs is None:
                glyphs = _stored("shapes", key)
            if glyphs is None:
                font = self._prepare_font(prop)
                items = font._layout(s, flags=flags, features=features, language=language)
                size = prop.get_size_in_points()
                glyphs = _put(_SHAPES, key, tuple((item.ft_object, size, item.glyph_index, 0, 1, item.x, item.y)
                                                  for item in items))
            self._draw_text_glyphs_and_boxes(gc, x, y, angle, glyphs, [])

        def _draw_text_glyphs_and_boxes(self, gc, x, y, angle, glyphs, boxes):
            # matplotlib's RendererAgg._draw_text_glyphs_and_boxes (3.11), each glyph's bitmap
            # rendered once per sub-pixel phase. y is downwards; FreeType's is upwards.
            if boxes:
                return super()._draw_text_glyphs_and_boxes(gc, x, y, angle, glyphs, boxes)
            cos = math.cos(math.radians(angle))
            sin = math.sin(math.radians(angle))
            load_flags = get_hinting_flag()
            aa = bool(gc.get_antialiased())
            height = self.height
            rows = int(height)
            draw = self._renderer.draw_text_image
            for font, size, glyph_index, slant, extend, dx, dy in glyphs:
                tx = round(0x40 * (x + dx * cos - dy * sin))
                ty = round(0x40 * (height - y + dx * sin + dy * cos))
                key = (font.fname, size, self.dpi, glyph_index, angle, slant, extend, tx & 63, ty & 63,
                       load_flags, aa)
                hit = _GLYPHS.get(key)
                if hit is None:
                    hit = _stored("glyphs", key)
                if hit is None:
                    hit = _put(_GLYPHS, key, self._render(font, size, glyph_index, angle, cos, sin, slant,
                                                          extend, tx & 63, ty & 63, load_flags, aa))
                buffer, left, top = hit
                # draw_text_image's y is downwards & the bitmap bottom side.
                draw(buffer, left + (tx >> 6), rows - (top + (ty >> 6)) + buffer.shape[0], 0, gc)

        def _render(self, font, size, glyph_index, angle, cos, sin, slant, extend, fx, fy, load_flags, aa):
            """A glyph's coverage bitmap at the sub-pixel phase ``(fx, fy)`` [1/64 px] and its
            offset (left, top) from the whole-pixel position, as matplotlib renders it."""
            from matplotlib.ft2font import RenderMode

            mkey = (angle, slant, extend)
            matrix = _MATRICES.get(mkey)
            if matrix is None:
                matrix = _put(_MATRICES, mkey, (0x10000 * np.array([[cos, -sin], [sin, cos]])
                                                @ [[extend, extend * slant], [0, 1]]).round().astype(int))
            font.set_size(size, self.dpi)
            font._set_transform(matrix, [fx, fy])
            bitmap = font._render_glyph(glyph_index, load_flags, RenderMode.NORMAL if aa else RenderMode.MONO)
            buffer = np.array(bitmap.buffer, copy=True)
            if not aa:
                buffer *= 0xff
            return buffer, bitmap.left, bitmap.top


def _font_heights(prop, dpi: float) -> tuple:
    """``(ascent, descent, line gap)`` [px] of ``prop``'s font at ``dpi`` from its OS/2 or hhea
    table, as ``matplotlib.text.Text._get_layout`` computes them; ``(None, None, None)`` (Text
    then measures "lp") when the font has neither table."""
    from matplotlib.font_manager import fontManager, get_font

    font = get_font(fontManager._find_fonts_by_props(prop))
    tables: dict[str, Any] = {"OS/2": font.get_sfnt_table("OS/2"), "hhea": font.get_sfnt_table("hhea")}
    for table_name, linegap_key, ascent_key, descent_key in (
            ("OS/2", "sTypoLineGap", "sTypoAscender", "sTypoDescender"), ("hhea", "lineGap", "ascent", "descent")):
        table = tables[table_name]
        if table is None:
            continue
        head = font.get_sfnt_table("head")
        assert head is not None  # a font with an OS/2 or hhea table has a head table
        scale = 1 / head["unitsPerEm"] * prop.get_size_in_points() * dpi / 72
        return table[ascent_key] * scale, -table[descent_key] * scale, table[linegap_key] * scale
    return None, None, None


class Canvas(FigureCanvasAgg):
    """``FigureCanvasAgg`` drawing with :class:`Renderer`."""

    def get_renderer(self):
        w, h = self.get_width_height(physical=True)
        key = w, h, self.figure.dpi
        if self._lastKey != key:
            self.renderer = Renderer(w, h, self.figure.dpi)
            self._lastKey = key
        return self.renderer
