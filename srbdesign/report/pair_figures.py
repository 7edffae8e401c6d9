"""Figures of record pairs: the orbits of the transmitted acceleration (a_y against
a_x) and of the bearing displacement, ARI-SRB and IRM-SRB overlaid, with the target circle; the
resultant acceleration and displacement against time at the worst orientation."""

from __future__ import annotations

from pathlib import Path

import numpy as np

from srbdesign.core.bidirectional import PairCheck
from srbdesign.report.figures import ARI_COLOR, IRM_COLOR, save, subplots, thin
from srbdesign.units import G


def plot_pair_orbits(path: Path, title: str, check: PairCheck, target_g: float, limit_g: float,
                     force: bool = False) -> Path:
    """Acceleration orbit [g] with the target and pass-limit circles, displacement orbit [m]."""
    fig, (ax_a, ax_x) = subplots(1, 2, figsize=(10, 5))
    for label, resp, color in (("IRM-SRB (beta = 0)", check.irm, IRM_COLOR),
                               (f"ARI-SRB (beta = {check.ari.x.bearing.beta:.3g})", check.ari, ARI_COLOR)):
        h = resp.history
        if h is None:
            raise ValueError("pair figures need the pair run with its histories (keep_history=True)")
        ax_a.plot(*thin(fig, h.a_x / G, h.a_y / G), color=color, lw=0.6, label=label)
        ax_x.plot(*thin(fig, h.x_x, h.x_y), color=color, lw=0.6, label=label)
    phi = np.linspace(0, 2 * np.pi, 361)
    for radius, ls, name in ((target_g, ":", "target"), (limit_g, "--", "pass limit")):
        ax_a.plot(radius * np.cos(phi), radius * np.sin(phi), color="0.2", ls=ls, lw=0.9,
                  label=f"{name} {radius:.4g} g")
    for ax, unit, what in ((ax_a, "g", "absolute acceleration"), (ax_x, "m", "displacement x_u")):
        ax.set_aspect("equal", adjustable="datalim")
        ax.set_xlabel(f"x layer: {what} [{unit}]")
        ax.set_ylabel(f"y layer: {what} [{unit}]")
        ax.grid(alpha=0.3)
        ax.legend(fontsize=7, loc="upper right")
    fig.suptitle(title, fontsize=10)
    return save(fig, path, force=force)


def plot_resultant_histories(path: Path, title: str, check: PairCheck, limit_g: float,
                             force: bool = False) -> Path:
    """``sqrt(a_x^2 + a_y^2)`` [g] and ``sqrt(x_x^2 + x_y^2)`` [m] against time [s], ARI and IRM."""
    fig, (ax_a, ax_x) = subplots(2, 1, figsize=(9, 6), sharex=True)
    for label, resp, color in (("IRM-SRB (beta = 0)", check.irm, IRM_COLOR),
                               ("ARI-SRB", check.ari, ARI_COLOR)):
        h = resp.history
        if h is None:
            raise ValueError("pair figures need the pair run with its histories (keep_history=True)")
        ax_a.plot(*thin(fig, h.t, h.acceleration / G), color=color, lw=0.6, label=label)
        ax_x.plot(*thin(fig, h.t, h.displacement), color=color, lw=0.6, label=label)
    ax_a.axhline(limit_g, color="0.2", ls="--", lw=0.9, label=f"pass limit {limit_g:.4g} g")
    ax_a.set_ylabel("resultant acceleration [g]")
    ax_x.set_ylabel("resultant displacement [m]")
    ax_x.set_xlabel("time [s]")
    for ax in (ax_a, ax_x):
        ax.grid(alpha=0.3)
        ax.legend(fontsize=7, loc="upper right")
    fig.suptitle(title, fontsize=10)
    return save(fig, path, force=force)


def pair_figures(out_dir: Path, pair_id: str, check: PairCheck, target_g: float, limit_g: float,
                 fmt: str = "png", force: bool = False, case: str | None = None) -> list[Path]:
    """Per pair at its worst orientation (of its governing property ``case``, named where not
    nominal): the orbits and the resultant histories."""
    out_dir = Path(out_dir)
    where = f"{pair_id} at {check.ari.angle_deg:g} deg" + (f", case {case}" if case not in (None, "nominal") else "")
    return [plot_pair_orbits(out_dir / f"{pair_id}_orbits.{fmt}", f"{where}: orbits", check,
                             target_g, limit_g, force=force),
            plot_resultant_histories(out_dir / f"{pair_id}_resultant.{fmt}",
                                     f"{where}: resultant histories", check, limit_g, force=force)]
