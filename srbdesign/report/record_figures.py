"""Plots of ground-motion records and their response spectra (matplotlib, Agg backend).

matplotlib is imported inside the functions (through :mod:`srbdesign.report.figures`) so that the CLI
starts fast and ``core``/``io`` never load it. Inputs are already in the units shown: [s], [g], [m/s].
"""

from __future__ import annotations

from pathlib import Path
from typing import Sequence

import numpy as np

from srbdesign.errors import InputError
from srbdesign.report.figures import save, subplots, thin


def _check_out(out: str | Path) -> Path:
    out = Path(out)
    if out.suffix.lower() not in (".png", ".svg"):
        raise InputError(f"{out}: expected a .png or .svg file name for the plot")
    if not out.parent.is_dir():
        raise InputError(f"{out}: directory {out.parent} does not exist")
    return out


def plot_record(
    name: str,
    time_s: np.ndarray,
    accel_g: np.ndarray,
    velocity_mps: np.ndarray,
    out: str | Path,
    title: str | None = None,
    force: bool = False,
) -> Path:
    """Acceleration [g] and integrated velocity [m/s] histories of one record -> PNG/SVG."""
    out = _check_out(out)
    fig, (ax1, ax2) = subplots(2, 1, figsize=(8, 5), sharex=True)
    ax1.plot(*thin(fig, time_s, accel_g), lw=0.6, color="C0")
    ax1.set_ylabel("acceleration [g]")
    ax1.set_title(title or name)
    ax1.grid(alpha=0.3)
    ax2.plot(*thin(fig, time_s, velocity_mps), lw=0.8, color="C1")
    ax2.set_ylabel("velocity [m/s]")
    ax2.set_xlabel("time [s]")
    ax2.grid(alpha=0.3)
    return save(fig, out, force=force)


def plot_spectra(
    periods_s: np.ndarray,
    spectra_g: Sequence[tuple[str, np.ndarray]],
    out: str | Path,
    damping: float,
    force: bool = False,
) -> Path:
    """Pseudo-acceleration spectra [g] vs period [s], one line per record (paper Figure 19)."""
    out = _check_out(out)
    fig, ax = subplots(figsize=(8, 5))
    many = len(spectra_g) > 10
    for name, psa in spectra_g:
        ax.plot(periods_s, psa, lw=0.7 if many else 1.2, label=None if many else name)
    ax.set_xlabel("period T [s]")
    ax.set_ylabel("pseudo-spectral acceleration [g]")
    ax.set_title(f"Acceleration response spectra, damping {100 * damping:.0f} %")
    ax.set_xlim(0, float(np.max(periods_s)))
    ax.set_ylim(bottom=0)
    ax.grid(alpha=0.3)
    if not many:
        ax.legend()
    return save(fig, out, force=force)


def plot_scaling(scaling, out: str | Path, force: bool = False) -> Path:
    """Target-spectrum scaling (a :class:`~srbdesign.design.spectrum_scaling.SuiteScaling`): the target,
    each scaled spectrum and the suite mean over the band, Sa [g] vs period [s] -> PNG/SVG
    (the folder is made, as for the other verify figures)."""
    Path(out).parent.mkdir(parents=True, exist_ok=True)
    out = _check_out(out)
    T = np.asarray(scaling.periods_s)
    fig, ax = subplots(figsize=(8, 5))
    for sa in scaling.spectra_g.values():
        ax.plot(T, sa, lw=0.6, color="0.6", label=None)
    what = "pairs, RotD100" if scaling.pairs else "records"
    ax.plot([], [], lw=0.6, color="0.6", label=f"scaled {what} ({len(scaling.spectra_g)})")
    ax.plot(T, scaling.mean_g, lw=2.0, color="C0", label="suite mean")
    ax.plot(T, scaling.target_g, lw=2.0, ls="--", color="C3", label="target")
    ax.set_xscale("log")
    from matplotlib.ticker import ScalarFormatter

    ax.xaxis.set_major_formatter(ScalarFormatter())
    ax.set_xlabel("period T [s]")
    ax.set_ylabel("pseudo-spectral acceleration [g]")
    ax.set_title(f"{scaling.method} scaling, band {scaling.band_s[0]:g}-{scaling.band_s[1]:g} s, "
                 f"min mean/target {scaling.min_mean_ratio:.3f}")
    ax.grid(alpha=0.3, which="both")
    ax.legend()
    return save(fig, out, force=force)
