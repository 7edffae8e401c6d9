"""matplotlib figures (PNG, or SVG on request). Imported lazily: only commands that plot pay for it.

Every figure has axis labels with units, a legend and a title naming the study.
"""

from __future__ import annotations

from pathlib import Path
from typing import TYPE_CHECKING, Any, Sequence

import numpy as np

from srbdesign.report.mpl_import import import_matplotlib
from srbdesign.units import G

if TYPE_CHECKING:
    from srbdesign.core.integrator import Response

ARI_COLOR = "#b2182b"  # red family for ARI-SRBs, as in the paper's figures
IRM_COLOR = "#2166ac"  # blue for the IRM-SRB baseline


#: Resolution of every PNG [dots per inch]; figures are laid out at this resolution.
DPI = 120
#: savefig's margin around the tight bounding box [in] (matplotlib's default).
PAD_INCHES = 0.1
#: zlib level of the PNG encoder. The pixels do not depend on it (PNG is lossless); level 1
#: encodes these line figures about twice as fast as the default 6, for files about 6 % larger
#: (docs/performance.md).
PNG_OPTIONS = {"compress_level": 1}

#: figsize [in] -> this process's Figure of that size, on its own Agg canvas: made once, then
#: cleared and reused (no pyplot, no figure manager, one renderer a size).
_FIGURES: dict = {}
_MAX_FIGURES = 8


def pyplot():
    """matplotlib.pyplot on the Agg backend (for callers that want pyplot itself; the figures
    of this package are drawn without it: :func:`subplots`)."""
    import matplotlib

    matplotlib.use("Agg")
    import_matplotlib()
    import matplotlib.pyplot as plt

    return plt


def figure(figsize: tuple[float, float]):
    """A blank Figure of ``figsize`` [in] at :data:`DPI`, reused from the last figure of that
    size in this process (a batch draws dozens: matplotlib's set-up is paid once a size)."""
    figsize = (float(figsize[0]), float(figsize[1]))
    fig = _FIGURES.pop(figsize, None)
    if fig is None:
        fig = _new_figure(figsize)
    else:
        _clear(fig)
        fig.subplotpars.reset()  # a subplots_adjust or tight_layout of the last figure
    _FIGURES[figsize] = fig
    while len(_FIGURES) > _MAX_FIGURES:
        _FIGURES.pop(next(iter(_FIGURES)))
    return fig


def _clear(fig) -> None:
    """Empty ``fig`` for its next use: its axes dropped without being cleared first (what
    ``Figure.clear`` would do to each, to no purpose: they are discarded)."""
    for ax in list(fig.axes):
        fig.delaxes(ax)
    fig.clear()


def subplots(nrows: int = 1, ncols: int = 1, *, figsize: tuple[float, float], layout: tuple = (), **kw):
    """``(figure, axes)`` as ``pyplot.subplots`` returns them, on a reused :func:`figure`.

    ``layout``: a key naming the plot function (and any mode of it that sets different axes
    state, such as a log axis) whose every figure makes the same calls on its axes, with only
    the data differing: the figure *and its axes* are then reused from the last figure of
    that key, reset to the state fresh axes have (:mod:`srbdesign.report.reuse`), so their
    ticks are not made again. Empty: fresh axes on a reused canvas."""
    if layout:
        from srbdesign.report import reuse

        if reuse.ENABLED:
            key = (layout, float(figsize[0]), float(figsize[1]), nrows, ncols, tuple(sorted(kw.items())))
            return reuse.layout_subplots(key, _new_figure, nrows, ncols, figsize, kw)
    fig = figure(figsize)
    return fig, fig.subplots(nrows, ncols, **kw)


def _new_figure(figsize: tuple[float, float]):
    """A new Figure of ``figsize`` [in] at :data:`DPI` on this package's Agg canvas."""
    import_matplotlib()
    from matplotlib.figure import Figure

    from srbdesign.report.agg_text import Canvas

    fig = Figure(figsize=figsize, dpi=DPI)
    Canvas(fig)
    return fig


_LAYOUT_RENDERERS: dict = {}


def _layout_renderer(fig):
    """A renderer of ``fig``'s full size, kept for every figure of that size: text extents are
    cached per renderer, so the tick labels, axis labels and legend entries that figures share
    are measured once (the canvas's own renderer is remade at each cropped size)."""
    from srbdesign.report.agg_text import Renderer

    w, h = fig.canvas.get_width_height(physical=True)
    key = (w, h, fig.dpi)
    r = _LAYOUT_RENDERERS.get(key)
    if r is None:
        if len(_LAYOUT_RENDERERS) >= _MAX_FIGURES:
            _LAYOUT_RENDERERS.pop(next(iter(_LAYOUT_RENDERERS)))
        r = _LAYOUT_RENDERERS[key] = Renderer(w, h, fig.dpi)
    return r


def _ticks_once(fig) -> list:
    """Have each axis of ``fig`` place its ticks once for the layout pass and the drawing of
    one save (matplotlib places them again at every bounding box and every draw, several times
    a pass). The ticks depend on the view limits and the axes' size, which saving does not
    change (the crop only translates the figure); :func:`tight_layout` uses it for its
    measurement too. Returns the axes to restore (delete the instance attribute) after saving."""
    axes = [axis for ax in fig.axes for axis in (ax.xaxis, ax.yaxis)]
    for axis in axes:
        def once(place=axis._update_ticks, done: list = []):  # noqa: B006 (one list per axis)
            if not done:
                done.append(place())
            return done[0]
        axis._update_ticks = once
    return axes


def tight_layout(fig) -> None:
    """``fig.tight_layout()`` without the layout engine it leaves behind.

    ``Figure.tight_layout`` sets a ``TightLayoutEngine``, runs it (one measurement of every
    axes' tight box, then ``subplots_adjust``) and replaces it by a ``PlaceHolderLayoutEngine``,
    whose ``execute`` does nothing, but whose presence makes every ``savefig`` draw the whole
    figure once more (rendering disabled) before it draws it. Here the same engine, with the
    same pads and no ``rect`` (as ``Figure.tight_layout`` makes it: the engine's own default
    rect, the whole figure, would measure every axes a second time for the margins inside
    it), is run on the figure without being set on it: the same measurement and
    the same ``subplots_adjust`` (which checks only that no incompatible engine is set), and
    no engine left, so :func:`save` draws the figure once. During the run each axis places its
    ticks once (:func:`_ticks_once`: the measurement changes neither view limits nor axes
    sizes, and ``subplots_adjust`` places no tick); afterwards they are placed afresh for the
    new axes sizes."""
    from matplotlib.layout_engine import TightLayoutEngine

    axes = _ticks_once(fig)
    try:
        # Figure.tight_layout's engine: rect None, one measurement (matplotlib's stub types the
        # engine's rect as a tuple only; Figure.tight_layout passes its own default, None)
        no_rect: Any = None
        TightLayoutEngine(rect=no_rect).execute(fig)
    finally:
        for axis in axes:
            del axis._update_ticks


def thin(fig, x, y):
    """``(x, y)`` reduced to what ``fig``'s pixel columns can show, every peak and jump kept
    (:func:`srbdesign.report.decimate.envelope`)."""
    from srbdesign.report.decimate import columns_of, envelope

    return envelope(x, y, columns_of(fig.get_figwidth(), DPI))


def save(fig, path: Path, force: bool = False) -> Path:
    """Save (PNG or SVG by the suffix of ``path``) and clear the figure for its next use.

    The srbdesign marker goes into the image metadata, so a later run may replace the figure;
    an existing file srbdesign did not write is refused unless ``force`` (see
    :func:`srbdesign.io.files.guard_output`). No date is written, so reruns compare equal.
    The PNG is cropped to the figure's tight bounding box, found from one layout pass
    (``bbox_inches="tight"`` would draw the whole figure once more to find it).
    """
    from srbdesign.io.files import MARKER, atomic_open, guard_output

    path = Path(path)
    try:
        guard_output(path, force=force)
        svg = path.suffix.lower() == ".svg"
        if svg:
            with atomic_open(path, "wb") as fh:
                fig.savefig(fh, format="svg", dpi=DPI, bbox_inches="tight",
                            metadata={"Date": None, "Creator": MARKER})
        else:
            if fig.dpi != DPI:  # a figure made elsewhere (pyplot): lay it out as it is saved
                fig.set_dpi(DPI)
            axes = _ticks_once(fig)
            try:
                bbox = fig.get_tightbbox(_layout_renderer(fig)).padded(PAD_INCHES)
                with atomic_open(path, "wb") as fh:
                    fig.savefig(fh, format="png", dpi=DPI, bbox_inches=bbox,
                                metadata={"Software": MARKER}, pil_kwargs=PNG_OPTIONS)
            finally:
                for axis in axes:
                    del axis._update_ticks
    finally:
        if getattr(fig.canvas, "manager", None) is not None:
            pyplot().close(fig)
        elif not getattr(fig, "_srbdesign_layout", False):  # a layout's figure: reset at its next use
            _clear(fig)
    return path


def _stop_D(resp) -> float | None:
    """The end stops' D_s [m] of a response's bearing (None: none)."""
    stop = getattr(getattr(resp, "bearing", None), "stop", None)
    return None if stop is None else stop.D_s


def plot_loops(path: Path, title: str, curves: list[tuple[str, Response, str]], force: bool = False) -> Path:
    """Hysteresis loops as the paper's Figure 22: absolute acceleration [g] against relative
    displacement [m] and against relative velocity [m/s]. ``curves``: (label, Response, colour)."""
    fig, (ax1, ax2) = subplots(1, 2, figsize=(11, 4.2))
    for label, resp, color in curves:
        a_g = resp.a_abs / G
        ax1.plot(*thin(fig, resp.x, a_g), color=color, lw=0.8, label=label)
        ax2.plot(*thin(fig, resp.v, a_g), color=color, lw=0.8, label=label)
    stops = {D_s for _, resp, _ in curves if (D_s := _stop_D(resp)) is not None}
    for D_s in sorted(stops):  # the loop bends where the bearing meets its end stops
        for side in (-1.0, 1.0):
            ax1.axvline(side * D_s, color="0.45", ls="--", lw=0.7,
                        label=f"end stops |x_u| = {D_s:g} m" if side > 0 else None)
    ax1.set_xlabel("relative displacement x_u [m]")
    ax2.set_xlabel("relative velocity x_u' [m/s]")
    for ax in (ax1, ax2):
        ax.set_ylabel("absolute acceleration x_u'' + x_g'' [g]")
        ax.grid(alpha=0.3)
        ax.legend(fontsize=8)
    fig.suptitle(title)
    return save(fig, path, force=force)


def plot_histories(path: Path, title: str, curves: list[tuple],
                   ground: tuple[np.ndarray, np.ndarray] | None = None, force: bool = False,
                   stop_D: float | None = None, geff: tuple[np.ndarray, np.ndarray] | None = None) -> Path:
    """Time histories: absolute acceleration [g] (with the ground's) and displacement [m].

    ``curves``: (label, t [s], absolute acceleration [g], x_u [m], colour); ``stop_D`` [m]: the
    end stops, drawn on the displacement panel (None: none); ``geff``: (t [s], g_eff / g [-])
    of a vertical component, a third panel (docs/vertical.md)."""
    if geff is not None:
        fig, (ax1, ax2, ax3) = subplots(3, 1, figsize=(11, 8), sharex=True)
        normal_force_panel(fig, ax3, *geff)
    else:
        fig, (ax1, ax2) = subplots(2, 1, figsize=(11, 6), sharex=True)
    if ground is not None:
        ax1.plot(*thin(fig, ground[0], ground[1]), color="0.7", lw=0.6, label="ground x_g''")
    for label, t, a_g, x, color in curves:
        ax1.plot(*thin(fig, t, a_g), color=color, lw=0.8, label=label)
        ax2.plot(*thin(fig, t, x), color=color, lw=0.8, label=label)
    if stop_D is not None:
        for side in (-1.0, 1.0):
            ax2.axhline(side * stop_D, color="0.45", ls="--", lw=0.7,
                        label=f"end stops |x_u| = {stop_D:g} m" if side > 0 else None)
    ax1.set_ylabel("acceleration [g]")
    ax2.set_ylabel("displacement x_u [m]")
    ax2.set_xlabel("time [s]")
    for ax in (ax1, ax2):
        ax.grid(alpha=0.3)
        ax.legend(fontsize=8, loc="upper right")
    fig.suptitle(title)
    return save(fig, path, force=force)


def normal_force_panel(fig, ax, t: np.ndarray, ratio: np.ndarray) -> None:
    """``g_eff / g = N / (m g)`` [-] against time [s], with 1 (gravity alone) and 0 (lift-off)."""
    ax.plot(*thin(fig, t, ratio), color="C2", lw=0.7, label="g_eff / g = 1 + z_g''/g (normal force N / m g)")
    ax.axhline(1.0, color="0.6", lw=0.6)
    ax.axhline(0.0, color="C3", ls="--", lw=0.8, label="lift-off (g_eff = 0)")
    ax.set_ylabel("g_eff / g [-]")
    ax.set_xlabel("time [s]")
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8, loc="upper right")


def plot_normal_force(path: Path, title: str, t: np.ndarray, ratio: np.ndarray) -> Path:
    """The normal-force history ``g_eff / g`` [-] of a motion with a vertical component."""
    fig, ax = subplots(figsize=(11, 3.2))
    normal_force_panel(fig, ax, t, ratio)
    fig.suptitle(title)
    return save(fig, path)


def geff_history(record) -> tuple[np.ndarray, np.ndarray] | None:
    """(t [s], g_eff / g [-]) of a record's (or a pair's) vertical component, or None."""
    if getattr(record, "vertical", None) is None:
        return None
    base = getattr(record, "first", record)
    return base.time, (G + record.vertical.acceleration_mps2) / G


def verify_record_figures(out_dir: Path, record, ari, irm, beta: float, fmt: str = "png",
                          force: bool = False) -> list[Path]:
    """Per record: the loops (ARI and IRM overlaid) and the time histories."""
    out_dir = Path(out_dir)
    curves = [("IRM-SRB (beta = 0)", irm, IRM_COLOR), (f"ARI-SRB (beta = {beta:.3g})", ari, ARI_COLOR)]
    loops = plot_loops(out_dir / f"{record.name}_loops.{fmt}",
                       f"{record.name}: hysteresis loops (cf. Figure 22)", curves, force=force)
    hist = plot_histories(out_dir / f"{record.name}_histories.{fmt}",
                          f"{record.name}: response histories",
                          [(label, r.t, r.a_abs / G, r.x, color) for label, r, color in curves],
                          ground=(record.time, np.asarray(record.acceleration_g)), force=force,
                          stop_D=_stop_D(ari), geff=geff_history(record))
    return [loops, hist]


# --- study figures of ``srbdesign run`` (sweeps, design report) --------------------------------

SRB_COLOR = "black"  # the SRB model (R_m = 0, beta = 0), as in Figures 5-7


def shades(cmap: str, n: int, lo: float = 0.35, hi: float = 0.95) -> list:
    """``n`` colours of a matplotlib colormap from light to dark (darker = larger parameter)."""
    import matplotlib

    cm = matplotlib.colormaps[cmap]
    if n <= 1:
        return [cm(hi)]
    return [cm(lo + (hi - lo) * i / (n - 1)) for i in range(n)]


def plot_shaded_loops(path: Path, title: str, curves: list[tuple], legend_title: str | None = None) -> Path:
    """Hysteresis loops: absolute acceleration [g] against relative displacement [m] (left) and
    relative velocity [m/s] (right). ``curves``: (label, x [m], v [m/s], a [g], colour, linestyle)."""
    fig, (ax1, ax2) = subplots(1, 2, figsize=(12, 4.4), layout=("plot_shaded_loops",))
    fig.subplots_adjust(wspace=0.3)
    for label, x, v, a, color, ls in curves:
        ax1.plot(*thin(fig, x, a), color=color, lw=0.8, ls=ls, label=label)
        ax2.plot(*thin(fig, v, a), color=color, lw=0.8, ls=ls, label=label)
    ax1.set_xlabel("relative displacement x_u [m]")
    ax2.set_xlabel("relative velocity x_u' [m/s]")
    for ax in (ax1, ax2):
        ax.set_ylabel("absolute acceleration x_u'' + x_g'' [g]")
        ax.grid(alpha=0.3)
    ncol = 1 if len(curves) <= 12 else 2
    ax2.legend(fontsize=7, title=legend_title, title_fontsize=7, loc="center left",
               bbox_to_anchor=(1.02, 0.5), ncol=ncol)
    fig.suptitle(title)
    return save(fig, path)


def plot_peaks_vs_parameter(path: Path, title: str, xlabel: str, ylabel: str, lines: list[dict],
                            annotations: Sequence[tuple] = (), hlines: Sequence[tuple] = (),
                            points: Sequence[tuple] = (), logx: bool = False) -> Path:
    """Peaks against a swept parameter (Figures 5c-d, 6b-c, 7c-d, 11, 12, 14, 15, 17, 18).

    ``lines``: dicts with label, x, y, color and optional ls, marker; ``annotations``:
    (x, y, text, colour) such as the Err_a / Err_d numbers of eqs (17)-(18); ``hlines``:
    (y, label) such as the eq (10) constant acceleration; ``points``: (x, y, label) markers such as
    the Figure 11 maximum beta."""
    fig, ax = subplots(figsize=(7.5, 4.8), layout=("plot_peaks_vs_parameter", logx))
    for ln in lines:
        ax.plot(ln["x"], ln["y"], color=ln["color"], ls=ln.get("ls", "-"), marker=ln.get("marker", "o"),
                ms=3.5, lw=1.2, label=ln["label"])
    for x, y, txt, color in annotations:
        ax.annotate(txt, (x, y), textcoords="offset points", xytext=(0, 6), ha="center", fontsize=6.5,
                    color=color)
    for y, label in hlines:
        ax.axhline(y, color="0.3", ls=":", lw=1.0, label=label)
    for x, y, label in points:
        ax.plot([x], [y], marker="*", ms=11, color="gold", mec="k", ls="none", label=label)
    if logx:
        ax.set_xscale("log")
    ax.set_xlabel(xlabel)
    ax.set_ylabel(ylabel)
    ax.grid(alpha=0.3)
    ax.legend(fontsize=7, loc="best")
    ax.set_title(title, fontsize=10)
    return save(fig, path)


def beta_trace_lines(trace: list[dict]) -> tuple[dict[str, list[dict]], list[tuple[float, float, float]]]:
    """The beta search's runs as one line per property case (runs sorted by beta, in the order the
    cases first appear) and the governing envelope: at each beta where every case was run, the
    largest peak acceleration [g] and displacement [m] of the cases, ``(beta, acc, disp)`` (a beta
    rejected at its first failing case has no envelope point: its other cases were not run)."""
    lines: dict[str, list[dict]] = {}
    for p in trace:
        lines.setdefault(p.get("case", "nominal"), []).append(p)
    for rows in lines.values():
        rows.sort(key=lambda p: p["beta"])
    at: dict[float, list[dict]] = {}
    for p in trace:
        at.setdefault(p["beta"], []).append(p)
    env = [(b, max(p["peak_acceleration_g"] for p in ps), max(p["peak_displacement_m"] for p in ps))
           for b, ps in sorted(at.items()) if len(ps) == len(lines)]
    return lines, env


def plot_beta_trace(path: Path, title: str, trace: list[dict], target_g: float, beta: float) -> Path:
    """The beta search of ``size``: peak acceleration [g] against beta, one line per property case
    and the governing envelope (the largest of the cases at each beta), each run marked as meeting
    or missing the target; the envelope's peak displacement [m]; the target and the design beta
    (Section 4)."""
    fig, ax = subplots(figsize=(7.5, 4.6))
    lines, env = beta_trace_lines(trace)
    many = len(lines) > 1
    if many:
        ax.plot([e[0] for e in env], [e[1] for e in env], color="0.5", lw=5, alpha=0.35,
                solid_capstyle="round", label="governing envelope (largest case)")
    for k, (case, rows) in enumerate(lines.items()):
        ax.plot([p["beta"] for p in rows], [p["peak_acceleration_g"] for p in rows],
                color=ARI_COLOR if not many else f"C{k % 10}", lw=0.9 if many else 1.0,
                label=f"peak acceleration, {case}" if many else "peak acceleration")
    for i, p in enumerate(trace):
        ax.plot([p["beta"]], [p["peak_acceleration_g"]], marker="o" if p["feasible"] else "x", ms=4,
                color="tab:green" if p["feasible"] else "tab:red", ls="none",
                label=None if i else "run (o meets, x misses the target)")
    ax.axhline(target_g, color="0.3", ls=":", label=f"target {target_g:.4g} g")
    ax.axvline(beta, color="k", ls="--", lw=0.8, label=f"design beta = {beta:.4g}")
    at = [e for e in env if e[0] == beta]
    if at:
        ax.plot([beta], [at[0][1]], marker="*", ms=11, color="gold", mec="k", ls="none",
                label=f"governing peak at the design beta, {at[0][1]:.4g} g")
    ax.set_xlabel("inertance ratio beta [-]")
    ax.set_ylabel("peak absolute acceleration [g]")
    ax2 = ax.twinx()
    ax2.plot([e[0] for e in env], [e[2] for e in env], color=IRM_COLOR, lw=0.8, ls="-.",
             label="peak displacement" + (" (governing)" if many else ""))
    ax2.set_ylabel("peak displacement x_u [m]")
    h1, l1 = ax.get_legend_handles_labels()
    h2, l2 = ax2.get_legend_handles_labels()
    ax.legend(h1 + h2, l1 + l2, fontsize=7, loc="best")
    ax.grid(alpha=0.3)
    ax.set_title(title, fontsize=10)
    return save(fig, path)


def plot_record_indices(path: Path, title: str, series: list[tuple], ka: str, kd: str,
                        pga_lines: list[float] | None = None) -> Path:
    """R_a and R_d (eqs 23, 24) per record, ordered by No., PGA and PGV (Figures 20, 21).

    ``series``: (label, colour, rows) with rows of id, pga_g, pgv_mps and the two indices [%]."""
    from srbdesign.io.catalog import record_number

    fig, axes = subplots(2, 3, figsize=(15, 7.5), sharey="row", layout=("plot_record_indices",))
    for label, color, rows in series:
        for col, (order, xlab) in enumerate((("No.", "record (ordered by No.)"),
                                             ("pga_g", "PGA [g]"), ("pgv_mps", "PGV [m/s]"))):
            if order == "No.":
                rs = sorted(rows, key=lambda r: record_number(r["id"]))
                x = list(range(len(rs)))
            else:
                rs = sorted(rows, key=lambda r: (r[order], record_number(r["id"])))
                x = [r[order] for r in rs]
            for row, key in ((0, ka), (1, kd)):
                ax = axes[row][col]
                ax.plot(x, [r[key] if r[key] is not None else np.nan for r in rs], marker="o", ms=3,
                        lw=0.9, color=color, label=label)
                if order == "No.":
                    ax.set_xticks(x)
                    ax.set_xticklabels([r["id"] for r in rs], rotation=90, fontsize=6)
                ax.set_xlabel(xlab)
    for row, key in ((0, ka), (1, kd)):
        axes[row][0].set_ylabel(f"{key.replace('_pct', '')} [%]")
        for ax in axes[row]:
            ax.axhline(0.0, color="0.5", lw=0.6)
            ax.grid(alpha=0.3)
    for v in pga_lines or ():
        for row in (0, 1):
            axes[row][1].axvline(v, color="0.4", ls=":", lw=0.9)
    axes[0][2].legend(fontsize=7, loc="best")
    fig.suptitle(title)
    tight_layout(fig)
    return save(fig, path)


def plot_indices_by_pga(path: Path, title: str, series: list[tuple], key: str) -> Path:
    """One index against PGA over all records, far-field solid and near-fault dotted (Figure 23)."""
    fig, ax = subplots(figsize=(8, 4.8), layout=("plot_indices_by_pga",))
    for label, color, rows in series:
        for s, ls in (("far-field", "-"), ("near-fault", ":"), ("other", "--")):
            rs = sorted((r for r in rows if r["set"] == s and r[key] is not None), key=lambda r: r["pga_g"])
            if rs:
                ax.plot([r["pga_g"] for r in rs], [r[key] for r in rs], color=color, ls=ls, marker="o", ms=3,
                        lw=1.0, label=f"{label} ({s})")
    ax.set_xlabel("PGA [g]")
    ax.set_ylabel(f"{key.replace('_pct', '')} [%]")
    ax.grid(alpha=0.3)
    ax.legend(fontsize=7, ncol=2)
    ax.set_title(title, fontsize=10)
    return save(fig, path)


def plot_verify_peaks(path: Path, title: str, rows: list[dict], target_g: float, limit_g: float,
                      key: str = "peak_acceleration_g") -> Path:
    """Verification: ARI-SRB and IRM-SRB peak accelerations [g] per record against the target
    (``key``: ``peak_resultant_acceleration_g`` for record pairs)."""
    fig, ax = subplots(figsize=(max(5.0, 0.5 * len(rows) + 3), 4.2))
    x = np.arange(len(rows))
    ax.bar(x - 0.2, [r[f"irm_{key}"] for r in rows], 0.4, color=IRM_COLOR,
           label="IRM-SRB (beta = 0)")
    ax.bar(x + 0.2, [r[key] for r in rows], 0.4, color=ARI_COLOR, label="ARI-SRB")
    ax.axhline(target_g, color="0.2", ls=":", label=f"target {target_g:.4g} g")
    ax.axhline(limit_g, color="0.2", ls="--", label=f"pass limit {limit_g:.4g} g")
    ax.set_xticks(x)
    ax.set_xticklabels([r["id"] for r in rows], rotation=90 if len(rows) > 8 else 0)
    ax.set_xlabel("record")
    ax.set_ylabel("peak resultant absolute acceleration [g]" if "resultant" in key
                  else "peak absolute acceleration [g]")
    ax.grid(alpha=0.3, axis="y")
    ax.legend(fontsize=7)
    ax.set_title(title, fontsize=10)
    return save(fig, path)


def plot_spectra_curves(path: Path, title: str, curves: list[tuple], labels: bool = True) -> Path:
    """Pseudo-acceleration spectra [g] against period [s] (Figure 19); ``curves``: (label, T, PSA)."""
    fig, ax = subplots(figsize=(8, 4.8), layout=("plot_spectra_curves", labels))
    for label, T, psa in curves:
        ax.plot(T, psa, lw=0.7 if not labels else 1.1, label=label if labels else None)
    ax.set_xlabel("period T [s]")
    ax.set_ylabel("pseudo-spectral acceleration [g]")
    ax.set_xlim(left=0)
    ax.set_ylim(bottom=0)
    ax.grid(alpha=0.3)
    if labels:
        ax.legend(fontsize=7)
    else:
        ax.plot([], [], color="0.5", lw=0.7, label=f"{len(curves)} records")
        ax.legend(fontsize=7)
    ax.set_title(title, fontsize=10)
    return save(fig, path)
