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
"""

from __future__ import annotations

import math
from typing import Any

import numpy as np
from matplotlib.backends.backend_agg import FigureCanvasAgg, RendererAgg, get_hinting_flag
from matplotlib.ft2font import FT2Font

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
    return value


def clear_caches() -> None:
    """Forget every cached extent, shape and glyph (after a change of fonts or rcParams)."""
    for c in (_EXTENTS, _SHAPES, _GLYPHS, _MATRICES, _HEIGHTS):
        c.clear()


class Renderer(RendererAgg):
    """matplotlib's Agg renderer with the process-wide text caches of this module."""

    def get_text_width_height_descent(self, s, prop, ismath):
        if ismath is not False:
            return super().get_text_width_height_descent(s, prop, ismath)
        key = (s, _prop_key(prop), self.dpi, get_hinting_flag())
        hit = _EXTENTS.get(key)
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
