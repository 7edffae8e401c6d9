"""matplotlib figures (PNG, or SVG on request). Imported lazily: only commands that plot pay for it.

Every figure has axis labels with units, a legend and a title naming the study.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

from srbdesign.units import G

ARI_COLOR = "#b2182b"  # red family for ARI-SRBs, as in the paper's figures
IRM_COLOR = "#2166ac"  # blue for the IRM-SRB baseline


def _plt():
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    return plt


def save(fig, path: Path) -> Path:
    """Save and close; the suffix of ``path`` chooses PNG or SVG."""
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(path, dpi=120, bbox_inches="tight")
    _plt().close(fig)
    return path


def plot_loops(path: Path, title: str, curves: list[tuple[str, object, str]]) -> Path:
    """Hysteresis loops as the paper's Figure 22: absolute acceleration [g] against relative
    displacement [m] and against relative velocity [m/s]. ``curves``: (label, Response, colour)."""
    plt = _plt()
    fig, (ax1, ax2) = plt.subplots(1, 2, figsize=(11, 4.2))
    for label, resp, color in curves:
        ax1.plot(resp.x, resp.a_abs / G, color=color, lw=0.8, label=label)
        ax2.plot(resp.v, resp.a_abs / G, color=color, lw=0.8, label=label)
    ax1.set_xlabel("relative displacement x_u [m]")
    ax2.set_xlabel("relative velocity x_u' [m/s]")
    for ax in (ax1, ax2):
        ax.set_ylabel("absolute acceleration x_u'' + x_g'' [g]")
        ax.grid(alpha=0.3)
        ax.legend(fontsize=8)
    fig.suptitle(title)
    return save(fig, path)


def plot_histories(path: Path, title: str, curves: list[tuple[str, object, str]],
                   ground: tuple[np.ndarray, np.ndarray] | None = None) -> Path:
    """Time histories: absolute acceleration [g] (with the ground's) and displacement [m]."""
    plt = _plt()
    fig, (ax1, ax2) = plt.subplots(2, 1, figsize=(11, 6), sharex=True)
    if ground is not None:
        ax1.plot(ground[0], ground[1], color="0.7", lw=0.6, label="ground x_g''")
    for label, resp, color in curves:
        ax1.plot(resp.t, resp.a_abs / G, color=color, lw=0.8, label=label)
        ax2.plot(resp.t, resp.x, color=color, lw=0.8, label=label)
    ax1.set_ylabel("acceleration [g]")
    ax2.set_ylabel("displacement x_u [m]")
    ax2.set_xlabel("time [s]")
    for ax in (ax1, ax2):
        ax.grid(alpha=0.3)
        ax.legend(fontsize=8, loc="upper right")
    fig.suptitle(title)
    return save(fig, path)


def verify_record_figures(out_dir: Path, record, ari, irm, beta: float, fmt: str = "png") -> list[Path]:
    """Per record: the loops (ARI and IRM overlaid) and the time histories."""
    out_dir = Path(out_dir)
    curves = [(f"IRM-SRB (beta = 0)", irm, IRM_COLOR), (f"ARI-SRB (beta = {beta:.3g})", ari, ARI_COLOR)]
    loops = plot_loops(out_dir / f"{record.name}_loops.{fmt}",
                       f"{record.name}: hysteresis loops (cf. Figure 22)", curves)
    hist = plot_histories(out_dir / f"{record.name}_histories.{fmt}",
                          f"{record.name}: response histories", curves,
                          ground=(record.time, np.asarray(record.accel_g)))
    return [loops, hist]
