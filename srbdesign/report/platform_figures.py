"""Figures of the platform spectra (matplotlib through :mod:`srbdesign.report.figures`): SA [g]
against frequency [Hz] (log axis; what an equipment engineer reads), the required spectrum
over them and the demand/required ratio below. Inputs are the ``platform_spectrum`` blocks of
a verification document (``verify --json``), so that batch runs draw them from their JSON."""

from __future__ import annotations

from pathlib import Path
from typing import Sequence

import numpy as np

from srbdesign.report.figures import pyplot, save


def _nan(values) -> np.ndarray:
    return np.array([np.nan if v is None else v for v in values], dtype=float)


def _required(ax, suite: dict, f: np.ndarray) -> None:
    req = suite.get("required_spectrum")
    if req is not None:
        ax.plot(f, _nan(req["sa_g"]), color="k", lw=2.0, ls="--", label=f"required: {req['description']}")


def plot_suite_platform_spectrum(suite: dict, records: Sequence[tuple[str, dict]], out: str | Path,
                                 force: bool = False, fmt_title: str | None = None) -> Path:
    """The suite's platform spectra: each record's ARI SA (thin), the mean and max of the
    ARI-SRB and the IRM-SRB, the required spectrum; below, the ratio demand / required."""
    f = 1.0 / np.asarray(suite["periods_s"], dtype=float)
    with_ratio = "required_spectrum" in suite
    fig, axes = pyplot().subplots(2 if with_ratio else 1, 1, figsize=(8, 7 if with_ratio else 5),
                                  sharex=True, squeeze=False,
                                  gridspec_kw={"height_ratios": [3, 1]} if with_ratio else None)
    ax = axes[0, 0]
    for _, s in records:
        ax.plot(f, s["ari_sa_g"], color="C0", lw=0.5, alpha=0.35)
    ax.plot(f, suite["mean_ari_sa_g"], color="C0", lw=2.0, label="ARI-SRB mean")
    ax.plot(f, suite["max_ari_sa_g"], color="C0", lw=1.2, ls=":", label="ARI-SRB max")
    ax.plot(f, suite["mean_irm_sa_g"], color="C1", lw=2.0, label="IRM-SRB mean")
    ax.plot(f, suite["max_irm_sa_g"], color="C1", lw=1.2, ls=":", label="IRM-SRB max")
    _required(ax, suite, f)
    ax.set_xscale("log")
    ax.set_ylabel("platform SA [g]")
    ax.set_ylim(bottom=0)
    ax.set_title(fmt_title or f"Platform spectra of {len(records)} record(s), damping {100 * suite['damping']:g} %")
    ax.grid(alpha=0.3, which="both")
    ax.legend(fontsize=8, loc="best")
    if with_ratio:
        r = axes[1, 0]
        r.plot(f, _nan(suite["spectrum_ratio"]), color="C3")
        r.axhline(1.0, color="k", lw=0.8)
        r.set_ylabel("demand / required")
        r.grid(alpha=0.3, which="both")
    axes[-1, 0].set_xlabel("frequency [Hz]")
    return save(fig, Path(out), force=force)


def plot_record_platform_spectrum(name: str, spectrum: dict, suite: dict, out: str | Path,
                                  force: bool = False) -> Path:
    """One record's platform spectra: SA and PSA of the ARI-SRB and the IRM-SRB [g]."""
    f = 1.0 / np.asarray(spectrum["periods_s"], dtype=float)
    fig, ax = pyplot().subplots(figsize=(8, 5))
    ax.plot(f, spectrum["ari_sa_g"], color="C0", lw=1.6, label="ARI-SRB SA")
    ax.plot(f, spectrum["ari_psa_g"], color="C0", lw=0.9, ls=":", label="ARI-SRB PSA")
    ax.plot(f, spectrum["irm_sa_g"], color="C1", lw=1.6, label="IRM-SRB SA")
    ax.plot(f, spectrum["irm_psa_g"], color="C1", lw=0.9, ls=":", label="IRM-SRB PSA")
    _required(ax, suite, f)
    ax.set_xscale("log")
    ax.set_xlabel("frequency [Hz]")
    ax.set_ylabel("platform spectrum [g]")
    ax.set_ylim(bottom=0)
    ax.set_title(f"{name}: platform spectra, damping {100 * spectrum['damping']:g} %")
    ax.grid(alpha=0.3, which="both")
    ax.legend(fontsize=8, loc="best")
    return save(fig, Path(out), force=force)


def platform_spectrum_figures(doc: dict, out_dir: Path, fmt: str = "png", force: bool = False,
                              per_record: bool = True, prefix: str = "") -> list[Path]:
    """``<prefix>platform_spectrum.<fmt>`` for the suite and ``<prefix><id>_platform_spectrum.<fmt>``
    per record (``per_record``) of a verification document, in ``out_dir``."""
    suite = doc["platform_spectrum"]
    records = [(r["id"], r["platform_spectrum"]) for r in doc["records"]]
    paths = [plot_suite_platform_spectrum(suite, records, Path(out_dir) / f"{prefix}platform_spectrum.{fmt}",
                                          force=force)]
    if per_record:
        paths += [plot_record_platform_spectrum(name, s, suite,
                                                Path(out_dir) / f"{prefix}{name}_platform_spectrum.{fmt}", force=force)
                  for name, s in records]
    return paths


def plot_sweep_platform_spectrum(title: str, labels: Sequence[str], colors: Sequence, blocks: Sequence[dict],
                                 out: str | Path, force: bool = False) -> Path:
    """A records sweep's platform spectra: the suite-mean SA [g] against frequency, one line per
    swept value (``labels``, ``colors``, its ``platform_spectrum`` block), the ARI-SRB above and
    the IRM-SRB below, the summary band shaded."""
    fig, axes = pyplot().subplots(2, 1, figsize=(8, 8), sharex=True)
    for ax, (key, model) in zip(axes, (("mean_ari_sa_g", "ARI-SRB"), ("mean_irm_sa_g", "IRM-SRB"))):
        for lab, c, b in zip(labels, colors, blocks):
            ax.plot(1.0 / np.asarray(b["periods_s"], dtype=float), b[key], color=c, lw=1.4, label=lab)
        band = blocks[0].get("band", {}).get("band_hz") if blocks else None
        if band:
            ax.axvspan(band[0], band[1], color="0.85", alpha=0.5, lw=0)
        ax.set_xscale("log")
        ax.set_ylabel(f"{model} suite-mean SA [g]")
        ax.set_ylim(bottom=0)
        ax.grid(alpha=0.3, which="both")
        ax.legend(fontsize=7, loc="best", title=model, title_fontsize=8)
    axes[0].set_title(title + (f", damping {100 * blocks[0]['damping']:g} %" if blocks else ""))
    axes[-1].set_xlabel("frequency [Hz]")
    return save(fig, Path(out), force=force)
