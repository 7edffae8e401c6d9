"""How figures are drawn (docs/performance.md): the min/max envelope that cuts plotted rows to
the pixel columns, the reused canvas, the one-pass tight crop, and when ``srbdesign run`` starts
a worker pool."""

from __future__ import annotations

import io

import numpy as np
import pytest

from srbdesign.report.decimate import envelope


def _column_extents(x, y, lo, hi, columns):
    """(min, max) of y in each of ``columns`` equal columns of [lo, hi] (empty columns left out)."""
    col = np.minimum(((x - lo) * (columns / (hi - lo))).astype(int), columns - 1)
    return {c: (y[col == c].min(), y[col == c].max()) for c in np.unique(col)}


def _history(n=160_000):
    """A 200-cycle record-like history with a jump (a time repeated, as at an event)."""
    rng = np.random.default_rng(7)
    t = np.linspace(0.0, 100.0, n)
    y = np.sin(2 * np.pi * t) * (1 + 0.3 * rng.standard_normal(n))
    t = np.insert(t, n // 2, t[n // 2])  # the event: same time, new value
    y = np.insert(y, n // 2, 5.0)
    return t, y


def test_envelope_keeps_every_column_extent_of_a_history():
    """Column by column, the reduced curve spans exactly the values of the full one: its min and
    max in every pixel column are the same numbers (so the drawn line covers the same pixels),
    the ends are kept, and the spike of the event (a single sample, 5.0) survives."""
    t, y = _history()
    columns = 2 * 1320
    tr, yr = envelope(t, y, columns)
    assert tr.size <= 4 * columns < t.size / 10
    assert (tr[0], yr[0], tr[-1], yr[-1]) == (t[0], y[0], t[-1], y[-1])
    assert _column_extents(tr, yr, t[0], t[-1], columns) == _column_extents(t, y, t[0], t[-1], columns)
    assert yr.max() == 5.0 and np.all(np.diff(tr) >= 0)  # the jump kept, the order kept


def test_envelope_of_a_loop_keeps_each_crossing():
    """A parametric curve (a loop drawn against displacement) is reduced along its own order:
    the points kept are a subsequence of the original, with its extreme accelerations exactly
    and its extreme displacements to within one column (a column is half a pixel)."""
    s = np.linspace(0.0, 6 * np.pi, 90_000)
    x, a = np.sin(s), np.cos(3 * s) + 0.1 * np.sign(np.cos(s))  # a jump at each reversal
    columns = 400
    xr, ar = envelope(x, a, columns)
    assert xr.size < x.size / 10
    k = 0
    for xi, ai in zip(xr, ar):  # each kept point found after the previous one
        while (x[k], a[k]) != (xi, ai):
            k += 1
    assert (ar.min(), ar.max()) == (a.min(), a.max())
    width = (x.max() - x.min()) / columns
    assert abs(xr.min() - x.min()) <= width and abs(xr.max() - x.max()) <= width


@pytest.mark.parametrize("n", [10, 4 * 100])
def test_envelope_leaves_short_curves_alone(n):
    """At most 4 points a column there is nothing to gain: the curve is drawn as given."""
    x = np.linspace(0, 1, n)
    xr, yr = envelope(x, x**2, 100)
    assert xr is not None and xr.size == n and np.array_equal(yr, x**2)


def test_envelope_leaves_non_finite_curves_alone():
    x = np.linspace(0, 1, 5000)
    y = np.where(x > 0.5, np.nan, x)
    xr, yr = envelope(x, y, 100)
    assert xr.size == 5000


def test_a_reused_figure_starts_blank(tmp_path):
    """The canvas of a size is reused: the next figure has no axes, no title and the default
    subplot spacing, whatever the last one set."""
    from matplotlib import rcParams

    from srbdesign.report.figures import figure, save, subplots

    fig, ax = subplots(figsize=(6, 4))
    fig.subplots_adjust(wspace=0.7, left=0.3)
    fig.suptitle("first")
    ax.plot([0, 1], [0, 1])
    save(fig, tmp_path / "a.png")
    again = figure((6, 4))
    assert again is fig and again.axes == [] and again._suptitle is None
    assert again.subplotpars.left == rcParams["figure.subplot.left"]
    assert again.subplotpars.wspace == rcParams["figure.subplot.wspace"]


def test_one_pass_crop_is_matplotlibs_tight_crop(tmp_path):
    """The PNG cropped to the bounding box of one layout pass has the pixels of matplotlib's
    ``bbox_inches="tight"`` (which draws the figure once more to find it), legend outside the
    axes included; and it carries the srbdesign marker."""
    from PIL import Image

    from srbdesign.io.files import MARKER
    from srbdesign.report.figures import DPI, save, subplots

    def draw():
        fig, (a1, a2) = subplots(1, 2, figsize=(8, 3))
        for k in range(6):
            a1.plot(np.arange(50), np.sin(np.arange(50) / (k + 2)), label=f"curve {k}")
        a2.plot([0, 1], [1, 0], label="line")
        a2.legend(loc="center left", bbox_to_anchor=(1.02, 0.5))
        a1.set_xlabel("time [s]")
        fig.suptitle("a title")
        return fig

    ours = save(draw(), tmp_path / "ours.png")
    fig = draw()
    buf = io.BytesIO()
    fig.savefig(buf, format="png", dpi=DPI, bbox_inches="tight")
    fig.clear()
    a = np.asarray(Image.open(ours).convert("RGB"))
    b = np.asarray(Image.open(buf).convert("RGB"))
    assert a.shape == b.shape and np.array_equal(a, b)
    assert Image.open(ours).info.get("Software") == MARKER


def _shared_rows(fig, axes, ids):
    """A small figure laid out as the records' indices (Figures 20-21): two rows of three axes,
    each row sharing its y axis, the first column's ticks the record IDs rotated 90 deg."""
    for row in range(2):
        for col in range(3):
            ax = axes[row][col]
            x = np.arange(len(ids)) if col == 0 else np.linspace(0.1, 0.9, len(ids))
            ax.plot(x, np.sin(x * (row + 2)) * 10 ** row, marker="o", ms=3, label=f"series {row}")
            if col == 0:
                ax.set_xticks(x)
                ax.set_xticklabels(ids, rotation=90, fontsize=6)
            ax.set_xlabel(("record (ordered by No.)", "PGA [g]", "PGV [m/s]")[col])
        axes[row][0].set_ylabel(f"R_{'ad'[row]} [%]")
    axes[0][2].legend(fontsize=7, loc="best")
    fig.suptitle("indices of a few records")


def test_tight_layout_without_its_engine_draws_the_same_png(tmp_path):
    """``figures.tight_layout`` (the tight layout's engine run on the figure, ticks placed once
    while it measures, each axes measured once, no engine left behind) gives the subplot
    parameters of matplotlib's ``Figure.tight_layout`` and, saved, the same PNG bytes as ``Figure.tight_layout`` followed
    by the save, whose savefig then draws the figure twice (once without rendering, for the
    placeholder engine ``tight_layout`` leaves). Exact: the same measurement and the same
    drawing (docs/performance.md, tenth pass). Fresh axes both times (no layout key), so
    neither figure inherits the other's ticks."""
    import matplotlib.axes
    import matplotlib.figure

    from srbdesign.report import figures

    ids = ["FF-1", "FF-12", "NF-3", "NF-27", "FF-40", "NF-9"]
    draws = []
    real_draw = matplotlib.figure.Figure.draw

    def counted(self, renderer):
        draws.append(self)
        return real_draw(self, renderer)

    measured = []
    real_box = matplotlib.axes.Axes.get_tightbbox

    def box(self, *args, **kw):
        measured.append(self)
        return real_box(self, *args, **kw)

    pngs, pars = [], []
    for ours in (True, False):  # ours first: the canvas of a size is reused, with its engine
        fig, axes = figures.subplots(2, 3, figsize=(6, 4), sharey="row")
        _shared_rows(fig, axes, ids)
        measured.clear()
        matplotlib.axes.Axes.get_tightbbox = box
        try:
            if ours:
                figures.tight_layout(fig)
                assert fig.get_layout_engine() is None
            else:
                fig.tight_layout()
                assert fig.get_layout_engine() is not None  # the placeholder
        finally:
            matplotlib.axes.Axes.get_tightbbox = real_box
        # each of the 6 axes measured once (an engine given a rect would measure them twice)
        assert len(measured) == 6 and set(measured) == set(fig.axes)
        pars.append(vars(fig.subplotpars).copy())
        draws.clear()
        matplotlib.figure.Figure.draw = counted
        try:
            pngs.append(figures.save(fig, tmp_path / f"{ours}.png").read_bytes())
        finally:
            matplotlib.figure.Figure.draw = real_draw
        assert len(draws) == (1 if ours else 2)
    assert pars[0] == pars[1]
    assert pngs[0] == pngs[1]


def _text_heavy(fig):
    """A figure with the texts the batch figures have: tick labels (some rotated 90 deg, as the
    record IDs of Figures 20-21), axis labels, a legend with a title outside the axes, a
    suptitle, annotations, markers."""
    a1, a2 = fig.subplots(1, 2)
    for k in range(5):
        a1.plot(np.linspace(0, 3, 40), np.sin(np.linspace(0, 3, 40) * (k + 1)), marker="o", ms=3,
                label=f"alpha = {k / 7:.3g}")
    a1.annotate("12.5%", (1.0, 0.5), textcoords="offset points", xytext=(0, 6), fontsize=6.5)
    a2.bar([0, 1, 2], [3, 1, 2])
    a2.set_xticks([0, 1, 2])
    a2.set_xticklabels(["FF-7", "NF-34", "FF-24"], rotation=90, fontsize=6)
    a1.set_xlabel("relative displacement x_u [m]")
    a2.set_ylabel("peak absolute acceleration [g]")
    a1.legend(fontsize=7, title="darker = larger beta", title_fontsize=7, loc="center left",
              bbox_to_anchor=(1.02, 0.5), ncol=2)
    fig.suptitle("a title, with glyphs: x_u'' [m/s^2] (cf. Figure 22)")


def test_cached_text_draws_matplotlibs_pixels():
    """The Agg canvas that measures, shapes and rasterises each text once a process
    (srbdesign.report.agg_text) draws the pixels of matplotlib's own FigureCanvasAgg, byte for
    byte, with its caches cold and warm (the second draw takes every extent, shape and glyph
    from them). Exact: each cached value is what matplotlib computes."""
    from matplotlib.backends.backend_agg import FigureCanvasAgg
    from matplotlib.figure import Figure

    from srbdesign.report import agg_text

    def pixels(canvas_class):
        fig = Figure(figsize=(7, 3), dpi=120)
        canvas = canvas_class(fig)
        _text_heavy(fig)
        canvas.draw()
        return np.asarray(canvas.buffer_rgba()).copy()

    agg_text.clear_caches()
    plain = pixels(FigureCanvasAgg)
    cold = pixels(agg_text.Canvas)
    assert len(agg_text._GLYPHS) > 50 or not agg_text.GLYPH_PATH  # the glyphs were cached
    warm = pixels(agg_text.Canvas)
    assert plain.shape == cold.shape == warm.shape
    assert np.array_equal(plain, cold) and np.array_equal(plain, warm)


# --- when srbdesign run starts a pool ------------------------------------------------------------

def test_pool_pays_only_above_its_start_up():
    """This process runs tasks while a pool's workers start (``start`` s); the rest, split over
    n workers each slowed by CONTENTION, ends sooner than here only when t seconds of serial
    work exceed start + FORK_START_S / (1 - CONTENTION / n) (executor.pool_pays, docs/
    performance.md). Checked 10 % either side of that break-even."""
    from srbdesign.study.executor import CONTENTION, FORK_START_S, POOL_START_S, pool_pays

    for start in (POOL_START_S, 0.0):  # the fork server still importing; done
        even = start + FORK_START_S / (1 - CONTENTION / 2)   # 2 workers
        assert not pool_pays(0.3, 3, int(0.9 * even / 0.1), 2, start)
        assert pool_pays(0.3, 3, int(1.1 * even / 0.1) + 1, 2, start)
    assert not pool_pays(10.0, 1, 100, 1)  # one worker: never
    assert not pool_pays(0.3, 3, 0, 2)     # nothing left


class _FakePool:
    """Stands in for srbdesign.study.pool.Pool: runs here, records that it was started."""

    started = 0

    def __init__(self, n_workers, **kw):
        type(self).started += 1
        self.polls = 0

    def warm_up(self):
        pass

    def ready(self):
        """Up after ``ready_after`` polls (the workers starting while this process works)."""
        self.polls += 1
        return self.polls > self.ready_after

    ready_after = 0

    def map(self, fn, items, *, progress=None, chunksize=1):
        out = []
        for t in items:
            out.append(fn(t))
            if progress:
                progress(1)
        return out

    def close(self):
        pass


@pytest.mark.parametrize("seconds_each, n_tasks, pooled", [(0.001, 20, False), (0.1, 40, True)],
                         ids=["small work: this process", "4 s of work: a pool"])
def test_auto_pool_starts_a_pool_only_for_large_work(monkeypatch, seconds_each, n_tasks, pooled):
    """Without --jobs: 20 ms of tasks run here; 4 s of tasks (above the 1.33 s break-even of 2
    workers and a fork server still importing) go to a pool after the 0.3 s pilot, and every
    result comes back in order. The tasks sleep, which takes no CPU, so the pilot's clock
    (executor.work_clock, CPU seconds) is read as wall time here."""
    import time

    from srbdesign.study import executor
    from srbdesign.study import pool as pool_mod
    from srbdesign.study.executor import Executor

    monkeypatch.setattr(executor, "work_clock", time.perf_counter)
    monkeypatch.setattr(pool_mod, "Pool", _FakePool)
    monkeypatch.setattr(_FakePool, "started", 0)
    ticks = []
    ex = Executor(2, lambda t: (time.sleep(seconds_each), ("ok", t))[1], lambda registry: None,
                  auto_pool=True)
    out = ex.run(list(range(n_tasks)), {}, ticks.append)
    assert out == [("ok", t) for t in range(n_tasks)] and len(ticks) == n_tasks
    assert (_FakePool.started == 1) is pooled
    # the figures that follow reuse the same pool: no second start-up
    ex.run(list(range(5)), {}, None)
    assert _FakePool.started == (1 if pooled else 0)


def test_the_pilot_counts_cpu_not_the_machines_load(monkeypatch):
    """The pilot's rate is this process's CPU time (executor.work_clock): 40 tasks that each
    wait 0.1 s without computing (what other processes' load does to a task's wall time) are
    4 s of wall, three times the 1.33 s break-even, yet almost no work, so no pool is started.
    On wall time the same run starts one (the case above); here no start is allowed at all."""
    import time

    from srbdesign.study import pool as pool_mod
    from srbdesign.study.executor import Executor

    monkeypatch.setattr(pool_mod, "Pool", _FakePool)
    monkeypatch.setattr(_FakePool, "started", 0)
    ex = Executor(2, lambda t: (time.sleep(0.1), t)[1], lambda registry: None, auto_pool=True)
    assert ex.run(list(range(40)), {}, None) == list(range(40))
    assert _FakePool.started == 0


def test_this_process_runs_tasks_until_the_pool_answers(monkeypatch):
    """--jobs 2: the pool is asked for at once, and until its workers answer (here: the 4th
    poll; one on entry, one before each task) this process runs the tasks from the front of the
    list (tasks 0 and 1); the pool gets only the rest (map is called with tasks 2..9), and the
    results come back in order, each task run once."""
    from srbdesign.study import executor
    from srbdesign.study import pool as pool_mod
    from srbdesign.study.executor import Executor

    monkeypatch.setattr(pool_mod, "Pool", _FakePool)
    monkeypatch.setattr(_FakePool, "ready_after", 3)
    # a fork server still importing (1 s left), whatever an earlier test in this process started
    monkeypatch.setattr(executor, "start_s", lambda: 1.0)
    given = []
    real_map = _FakePool.map

    def map_(self, fn, items, **kw):
        given.append(list(items))
        return real_map(self, fn, items, **kw)

    monkeypatch.setattr(_FakePool, "map", map_)
    ran = []
    ex = Executor(2, lambda t: (ran.append(t), ("ok", t))[1], lambda registry: None)
    assert ex.run(list(range(10)), {}, None) == [("ok", t) for t in range(10)]
    assert given == [list(range(2, 10))] and sorted(ran) == list(range(10))
