"""Axes reused across figures of one layout (srbdesign.report.reuse) draw the PNGs fresh axes
draw, byte for byte.

The reference is the drawing without reuse (``reuse.ENABLED = False``: every figure gets new
axes on a reused canvas, as before the module). Exact comparison: the reset must leave no state
of the last figure that shows in a pixel or in the file.
"""

from __future__ import annotations

import random

import numpy as np
import pytest

from srbdesign.report import figures as plots
from srbdesign.report import reuse


def _loop(n: int, amp: float, phase: float = 0.0):
    """A hysteresis-like loop: x [m], v [m/s], a [g] of ``n`` points."""
    t = np.linspace(0.0, 6 * np.pi, n)
    x = amp * np.sin(t + phase)
    v = amp * np.cos(t + phase)
    a = 0.1 * np.sign(v) + 0.3 * x
    return x, v, a


def _figures() -> list:
    """(name, draw(path)) of figures like the batch's, different data, tick counts, scales,
    legend sizes; and figures of other layouts (twin axes, shared rows, tight_layout) between."""
    out = []
    for k, (n_curves, amp) in enumerate(((2, 0.05), (14, 0.3), (5, 2.0), (26, 0.01))):
        curves = [(f"beta = {j / 10:g}", *_loop(400 + 50 * j, amp * (1 + j / 5), j), f"C{j % 10}",
                   "--" if j % 3 == 0 else "-") for j in range(n_curves)]
        title = None if k % 2 else f"darker = larger beta ({k})"
        out.append((f"loops{k}", lambda p, c=curves, t=title: plots.plot_shaded_loops(
            p, f"loops {len(c)}", c, legend_title=t)))
    for k, (logx, scale) in enumerate(((False, 1.0), (True, 1e-3), (False, 250.0), (True, 40.0))):
        x = np.geomspace(0.1, 30.0, 7) if logx else np.linspace(0.0, 3.0, 9)
        lines = [{"label": "ARI-SRB", "x": x, "y": scale * (1 + np.sin(x)), "color": "C0"},
                 {"label": "IRM-SRB", "x": x, "y": scale * (1.5 + np.cos(x)), "color": "k", "ls": "--",
                  "marker": "s"}]
        ann = [(x[1], scale * (1 + np.sin(x[1])), "12.5%", "C0")] if k % 2 == 0 else []
        hl = [(scale * 1.2, "target 1.2 g")] if k < 3 else []
        pts = [(x[2], scale * 2.0, "max beta")] if k == 1 else []
        out.append((f"peaks{k}", lambda p, a=(lines, ann, hl, pts, logx): plots.plot_peaks_vs_parameter(
            p, "peaks", "T_g [s]" if a[4] else "A_g [g]", "peak [g]", *a)))
    rows = [{"id": f"FF-{i}", "pga_g": 0.1 + 0.05 * i, "pgv_mps": 0.2 + 0.01 * i, "set": "far-field",
             "R_a_pct": 10.0 - i, "R_d_pct": 3.0 * i - 5} for i in range(1, 9)]
    rows += [{"id": f"NF-{i}", "pga_g": 0.3 + 0.02 * i, "pgv_mps": 0.5, "set": "near-fault",
              "R_a_pct": -2.0 * i, "R_d_pct": None} for i in range(1, 4)]
    series = [("beta = 0.1", "C1", rows), ("beta = 0.2", "C3", rows[:6])]
    for key in ("R_a_pct", "R_d_pct"):
        out.append((f"pga_{key}", lambda p, k=key, s=series: plots.plot_indices_by_pga(p, k, s, k)))
    T = np.linspace(0.02, 4.0, 120)
    for k, labels in enumerate((True, False, True)):
        curves = [(f"R{j}", T, (j + 1) * np.exp(-T) / (k + 1)) for j in range(3 + 9 * k)]
        out.append((f"spectra{k}", lambda p, c=curves, lab=labels: plots.plot_spectra_curves(
            p, "spectra", c, labels=lab)))
    trace = [{"beta": b, "peak_acceleration_g": 0.2 - b / 10, "peak_displacement_m": 0.1 + b,
              "feasible": b > 0.3} for b in (0.1, 0.3, 0.5)]
    out.append(("trace", lambda p: plots.plot_beta_trace(p, "beta search", trace, 0.17, 0.5)))
    for k, (rs, pga) in enumerate(((rows[:8], None), (rows, [0.2, 0.35]), (rows[2:7], None))):
        out.append((f"indices{k}", lambda p, r=rs, v=pga: plots.plot_record_indices(
            p, "indices", [("beta = 0.1", "C1", r), ("beta = 0.3", "C4", r[1:])], "R_a_pct", "R_d_pct",
            pga_lines=v)))
    return out


def _draw_all(tmp_path, order, enabled: bool) -> dict:
    reuse.forget()
    reuse.ENABLED = enabled
    try:
        figs = dict(_figures())
        out = {}
        for i, name in enumerate(order):
            path = tmp_path / f"{'on' if enabled else 'off'}_{i}_{name}.png"
            plots_path = figs[name](path)
            out[i, name] = plots_path.read_bytes()
        return out
    finally:
        reuse.ENABLED = True
        reuse.forget()


def test_reused_axes_draw_the_pngs_of_fresh_axes(tmp_path):
    """A shuffled sequence of figures (every reused layout several times, with other layouts
    between; linear and log axes, shared rows laid out by tight_layout with 5 to 11 rotated
    tick labels, 2 to 26 legend entries, titled and untitled legends, labelled
    and unlabelled spectra, annotations, lines, markers) gives the same PNG bytes with reuse and
    without. Exact: any leaked state (limits, scale, ticks, labels, legend, texts) shows."""
    names = [name for name, _ in _figures()]
    order = names + names[:6]
    random.Random(7).shuffle(order)
    before = reuse.reused
    with_reuse = _draw_all(tmp_path, order, True)
    assert reuse.reused - before >= 10  # most figures were drawn on reused axes
    without = _draw_all(tmp_path, order, False)
    assert with_reuse.keys() == without.keys()
    differ = [k for k in with_reuse if with_reuse[k] != without[k]]
    assert differ == []
    assert len(set(with_reuse.values())) > len(names) // 2  # the figures do differ from each other


def test_a_layout_is_reused_and_a_reset_it_does_not_cover_makes_fresh_axes(tmp_path):
    """The second figure of a layout gets the first one's figure and axes back (so their
    ticks); state the reset does not restore (here an aspect ratio set on the axes) fails the
    comparison with the layout's recorded fresh state, and the next figure is made fresh."""
    reuse.forget()
    fig, ax = plots.subplots(figsize=(5, 3), layout=("test",))
    ax.plot([0, 1], [0, 2])
    plots.save(fig, tmp_path / "a.png")
    ticks = list(ax.xaxis.majorTicks)
    assert len(ticks) > 3
    fig2, ax2 = plots.subplots(figsize=(5, 3), layout=("test",))
    assert fig2 is fig and ax2 is ax and len(ax2.lines) == 0 and ax2.get_xlim() == (0.0, 1.0)
    assert ax2.xaxis.majorTicks[1:] == ticks[1:len(ax2.xaxis.majorTicks)]  # the kept ticks
    ax2.set_aspect(2.0)  # not reset by Axes.clear: the layout must not be reused
    plots.save(fig2, tmp_path / "b.png")
    fig3, ax3 = plots.subplots(figsize=(5, 3), layout=("test",))
    assert fig3 is not fig and ax3.get_aspect() == "auto"
    reuse.forget()


@pytest.mark.parametrize("logx", [False, True])
def test_a_plot_after_another_layouts_figure_is_unchanged(tmp_path, logx):
    """A reused layout's figure drawn after figures of the same size but another layout (the
    canvas of a size is shared by the non-reused figures) is its fresh drawing."""
    x = np.linspace(1, 5, 6)
    lines = [{"label": "a", "x": x, "y": x ** 2, "color": "C0"}]

    def draw(path):
        plots.plot_peaks_vs_parameter(path, "p", "x", "y", lines, logx=logx)
        return path.read_bytes()

    reuse.forget()
    first = draw(tmp_path / "1.png")
    fig, ax = plots.subplots(figsize=(7.5, 4.8))
    ax.set_xscale("log")
    ax.plot([1, 10], [1, 10])
    plots.save(fig, tmp_path / "other.png")
    assert draw(tmp_path / "2.png") == first
    reuse.forget()


_DRAW = """
import sys
{first}
from srbdesign.report import figures as plots
x = [0.1, 0.3, 1.0, 3.0]
plots.plot_peaks_vs_parameter(sys.argv[1], "peaks", "T_g [s]", "peak [g]",
                              [{{"label": "ARI-SRB", "x": x, "y": [1, 3, 2, 4], "color": "C0"}}],
                              hlines=[(2.5, "target")], logx=True)
import inspect
import matplotlib.artist, matplotlib.lines
from srbdesign.report import mpl_import
print(matplotlib.artist.kwdoc is mpl_import._no_kwdoc, "markerfacecolor" in (matplotlib.lines.Line2D.set.__doc__ or ""))
print(matplotlib.artist.Artist._update_set_signature_and_docstring.__func__ is mpl_import._plain_set,
      "markerfacecolor" in str(inspect.signature(matplotlib.lines.Line2D.set)))
line = matplotlib.lines.Line2D([0, 1], [0, 1])
line.set(mfc="b", linewidth=2)  # set() takes properties and aliases alike
print(line.get_markerfacecolor(), line.get_linewidth())
"""


def test_matplotlib_imported_without_set_docstrings_draws_the_same_png(tmp_path):
    """Importing matplotlib.figure with the ``set()`` property lists left out of the docstrings
    and signatures (mpl_import.import_matplotlib) draws the PNG bytes of the plain import; kwdoc
    and the signature builder are put back after the import, the docstrings and signatures are
    what it left out (the proof the import took that path), and ``set()`` still takes every
    property and alias. Fresh interpreters: the import happens once a process."""
    import subprocess
    import sys

    out = {}
    for name, first in (("ours", ""), ("plain", "import matplotlib.figure")):
        path = tmp_path / f"{name}.png"
        res = subprocess.run([sys.executable, "-c", _DRAW.format(first=first), str(path)],
                             capture_output=True, text=True, check=True)
        out[name] = (path.read_bytes(), res.stdout.split())
    assert out["ours"][0] == out["plain"][0]
    # kwdoc and the signature builder restored; Line2D.set without its property list or keywords
    assert out["ours"][1] == ["False", "False", "False", "False", "b", "2.0"]
    # the plain import's docstring and signature list them; set() behaves the same
    assert out["plain"][1] == ["False", "True", "False", "True", "b", "2.0"]
