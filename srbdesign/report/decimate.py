"""Plotted rows cut to what the pixels can show: a min/max envelope per pixel column.

A figure 1400 pixels wide cannot show more than a few points per pixel column; a 200-cycle
history holds 160 000. :func:`envelope` keeps, of every run of consecutive points that fall in
the same column of the horizontal axis, the first, the last, the lowest and the highest (the
"M4" reduction): the line drawn through them covers, column by column, the same vertical
extent as the line through every point, so every peak, every jump (events repeat a time with a
new acceleration) and every reversal stays where it was. Nothing is skipped by a stride.

It applies to curves drawn against time and to parametric ones (a hysteresis loop, drawn
against displacement or velocity): the runs follow the curve's own order, so a loop crossing a
column several times keeps each crossing. Pure numpy; no matplotlib.
"""

from __future__ import annotations

import numpy as np

#: Columns per pixel: two, so that a column is half a pixel wide wherever the axes sit.
OVERSAMPLE = 2


def envelope(x, y, columns: int):
    """``(x, y)`` reduced to the first, last, lowest and highest point of each run of points in
    the same one of ``columns`` equal columns of the range of ``x``, in their order. Curves with
    at most 4 points a column, or with values that are not finite, are returned as given."""
    x = np.asarray(x)
    y = np.asarray(y)
    n = x.size
    if n != y.size or n <= 4 * columns or columns < 1:
        return x, y
    lo, hi = np.min(x), np.max(x)
    if not (np.isfinite(lo) and np.isfinite(hi) and np.all(np.isfinite(y))) or hi <= lo:
        return x, y
    col = np.minimum(((x - lo) * (columns / (hi - lo))).astype(np.int64), columns - 1)
    starts = np.flatnonzero(np.diff(col)) + 1
    starts = np.concatenate(([0], starts))
    ends = np.concatenate((starts[1:] - 1, [n - 1]))
    run = np.repeat(np.arange(starts.size), np.diff(np.concatenate((starts, [n]))))
    keep = np.zeros(n, dtype=bool)
    keep[starts] = True
    keep[ends] = True
    for reduce in (np.minimum, np.maximum):
        extreme = reduce.reduceat(y, starts)
        hit = np.flatnonzero(y == extreme[run])
        first = np.concatenate(([True], run[hit][1:] != run[hit][:-1]))  # one point a run
        keep[hit[first]] = True
    return x[keep], y[keep]


def columns_of(width_in: float, dpi: float) -> int:
    """Envelope columns for a figure ``width_in`` [in] wide at ``dpi``: :data:`OVERSAMPLE` a
    pixel of the whole figure (an axes is narrower, so its columns are finer still)."""
    return int(OVERSAMPLE * width_in * dpi)
