"""Axes reused across the figures of one layout, reset to the state of fresh axes.

Making an Axes costs a batch figure more than most of its drawing: ``Axes.__init__`` and its
``clear`` build the axes' children, and every tick of every axis is a ``Tick`` of three
``Line2D`` and two ``Text`` (the paper's 43 figures make ~1 600 of them, about a third of their
drawing time). A batch draws many figures of the same layout (23 loop figures, 12 peak figures),
so the figure of a layout key keeps its axes, and the next figure of that key gets them reset:

- the figure's own artists (suptitle, texts, legends, lines, patches, images) dropped and its
  subplot parameters reset, as ``Figure.clear`` does, and no layout engine (``tight_layout``
  leaves one);
- each axes cleared by matplotlib (``Axes.clear``: children, limits, scales, locators and
  formatters, labels, title, grid, margins, legend, patch), then given back what ``clear``
  keeps: its position from its subplot spec, an empty data box, its spines placed, and the tick
  parameters and label flags fresh axes of this layout had (recorded when the layout was first made, after ``subplots`` hid the
  shared axes' inner labels);
- the ticks: when an axis needs a tick, it takes one it had (``Axis._get_tick``) instead of
  making one, with the tick parameters of the moment applied, as a new tick is made with them;
  matplotlib then copies tick 0's properties to it and places it, as for a new tick.

A layout key names a plot function (and any mode of it that sets other axes state, a log axis)
whose figures make the same calls on their axes, only the data differing; so a kept tick has
had exactly the settings a new one gets. After each reset the plain state of the figure, its
axes, axes, spines, titles, locators and formatters (every str/number/bool/None attribute,
tick parameters, positions, limits, scales) is compared with the state recorded when the layout
was made: any difference (state this reset does not cover) drops the kept figure and makes a
fresh one. tests/test_figure_reuse.py draws mixed sequences of figures with reuse and without
and compares the PNGs byte for byte.
"""

from __future__ import annotations

from typing import Any, Callable

#: Whether layouts are reused (False: every figure gets fresh axes, as before this module).
ENABLED = True
#: layout key -> [figure, axes as ``subplots`` returned them, recorded fresh state]
_LAYOUTS: dict = {}
#: Figures drawn on a reused layout in this process (for tests and benchmarks).
reused = 0
#: Layouts kept at once (each holds one figure and its axes).
MAX_LAYOUTS = 8

_PLAIN = (str, int, float, bool, type(None))
#: Attributes left out of the comparison: drawing progress (stale), and the tick lists the
#: reuse keeps on purpose.
_VOLATILE = frozenset({"stale", "_stale", "_mouseover_set", "majorTicks", "minorTicks"})


def layout_subplots(key: tuple, new_figure: Callable, nrows: int, ncols: int, figsize, kw: dict):
    """``(figure, axes)`` of layout ``key``: the kept ones reset, or new ones."""
    hit = _LAYOUTS.pop(key, None)
    if hit is not None:
        fig, axs, fresh = hit
        _reset(fig, fresh)
        if state(fig) == fresh["state"]:
            _LAYOUTS[key] = hit
            global reused
            reused += 1
            return fig, axs
    fig = new_figure(figsize)
    axs = fig.subplots(nrows, ncols, **kw)
    fig._srbdesign_layout = True
    fresh = {"tick_kw": [(dict(axis._major_tick_kw), dict(axis._minor_tick_kw), axis.isDefault_label)
                         for ax in fig.axes for axis in _axes_axis(ax)],
             "state": state(fig)}
    for ax in fig.axes:
        for axis in _axes_axis(ax):
            _install_pool(axis)
    _LAYOUTS[key] = [fig, axs, fresh]
    while len(_LAYOUTS) > MAX_LAYOUTS:
        _LAYOUTS.pop(next(iter(_LAYOUTS)))
    return fig, axs


def forget() -> None:
    """Drop every kept layout (the next figure of each is made fresh)."""
    _LAYOUTS.clear()


def _axes_axis(ax) -> list:
    return list(ax._axis_map.values())


def _install_pool(axis) -> None:
    """Have ``axis`` take its new ticks from its pool of kept ticks (empty until a reset)."""
    make = axis._get_tick
    axis._srbdesign_pool = {True: [], False: []}

    def get_tick(major, make=make, pool=axis._srbdesign_pool, axis=axis):
        kept = pool[major]
        if not kept:
            return make(major)
        tick = kept.pop()
        # a new tick is made with the tick parameters of the moment: apply them
        tick._apply_params(**(axis._major_tick_kw if major else axis._minor_tick_kw))
        return tick

    axis._get_tick = get_tick


def _reset(fig, fresh: dict) -> None:
    """Reset ``fig`` and its axes to the state of a fresh figure of its layout."""
    from matplotlib.transforms import Bbox

    # the figure's own artists, as Figure.clear drops them
    fig.suppressComposite = None
    fig.artists, fig.lines, fig.patches, fig.texts, fig.images, fig.legends = [], [], [], [], [], []
    fig._suptitle = fig._supxlabel = fig._supylabel = None
    fig.subplotpars.reset()
    fig.set_layout_engine(None)  # tight_layout leaves a placeholder engine
    axes = list(fig.axes)
    for ax in axes:
        for axis in _axes_axis(ax):  # the ticks this axis had, last first out
            pool = axis._srbdesign_pool
            for major, name in ((True, "majorTicks"), (False, "minorTicks")):
                ticks = axis.__dict__.get(name, [])
                pool[major][:0] = reversed(ticks)
            # the tick parameters of an axis being made (Axis.clear sets gridOn from rcParams)
            axis._major_tick_kw.clear()
            axis._minor_tick_kw.clear()
    k = 0
    for ax in axes:
        projection = ax._projection_init  # set by add_subplot; clear drops it
        ax.clear()
        ax._projection_init = projection
        # the spines placed, as making the first tick of a fresh axes does (a kept tick is not
        # made); without their axis, whose tick lists placing a spine would drop
        for spine in ax.spines.values():
            owner, spine.axis = spine.axis, None
            try:
                spine._ensure_position_is_set()
            finally:
                spine.axis = owner
        ax._set_position(ax.get_subplotspec().get_position(fig))
        ax.dataLim = Bbox.null()
        for axis in _axes_axis(ax):
            # the kept ticks follow tick 0, in their order: the axis makes none (nor copies
            # tick 0's properties to it) until it needs more than it had
            pool = axis._srbdesign_pool
            for major, name in ((True, "majorTicks"), (False, "minorTicks")):
                ticks = axis.__dict__.get(name)
                if ticks is not None:
                    ticks.extend(reversed(pool[major]))
                    pool[major].clear()
        for axis in _axes_axis(ax):
            axis.__dict__.pop("_tick_position", None)  # set at the first draw (XAxis)
            # clear keeps whether a label was set (subplots sets the inner ones of shared axes)
            major, minor, axis.isDefault_label = fresh["tick_kw"][k]
            k += 1
            axis._major_tick_kw.clear()
            axis._major_tick_kw.update(major)
            axis._minor_tick_kw.clear()
            axis._minor_tick_kw.update(minor)
            for tick in axis.__dict__.get("majorTicks", []):
                tick._apply_params(**major)
            for tick in axis.__dict__.get("minorTicks", []):
                tick._apply_params(**minor)
    fig.stale = True


def _plain(obj) -> tuple:
    """``obj``'s type and its plain attributes (str, number, bool, None; dicts and tuples of
    them), sorted."""
    out: list[tuple[str, Any]] = []
    for k, v in vars(obj).items():
        if k in _VOLATILE:
            continue
        if isinstance(v, _PLAIN):
            out.append((k, v))
        elif isinstance(v, tuple) and all(isinstance(x, _PLAIN) for x in v):
            out.append((k, v))
        elif isinstance(v, dict) and all(isinstance(x, _PLAIN) for x in v.values()) \
                and all(isinstance(x, str) for x in v):
            out.append((k, tuple(sorted(v.items()))))
        elif isinstance(v, list):
            out.append((k, ("list", len(v))))
    return (type(obj).__name__, tuple(sorted(out)))


def state(fig) -> tuple:
    """The plain state of ``fig`` and its axes (see the module docstring)."""
    parts: list = [_plain(fig), _plain(fig.subplotpars), fig.get_layout_engine() is None]
    for ax in fig.axes:
        parts += [_plain(ax), _plain(ax.patch), _plain(ax.title), _plain(ax._left_title),
                  _plain(ax._right_title), tuple(ax._position.bounds),
                  tuple(ax._originalPosition.bounds), tuple(ax.viewLim.bounds),
                  tuple(ax.dataLim.bounds), len(ax._children), ax.legend_ is None,
                  ax.get_aspect(), ax.get_adjustable(), ax.get_anchor()]
        parts += [_plain(s) for s in ax.spines.values()]
        for axis in _axes_axis(ax):
            parts += [_plain(axis), _plain(axis.label), _plain(axis.offsetText), axis.get_scale(),
                      _plain(axis.major.locator), _plain(axis.major.formatter),
                      _plain(axis.minor.locator), _plain(axis.minor.formatter)]
    return tuple(parts)
