"""Platform spectra of a sweep over records: per swept value, the suite mean and max of the
response spectra (PSA, SA [g]) of the transmitted acceleration ``x_u'' + x_g''`` of the ARI-SRB
(the point's bearing) and of the IRM-SRB (the same bearing with beta = 0), the same numbers as
``srbdesign verify --platform-spectrum`` of that bearing and those records
(:mod:`srbdesign.design.platform`), and per value the peaks of those spectra in the band
:data:`BAND_HZ` (the 5-20 Hz of an equipment's internals).

Each run's spectrum is taken in the worker that ran it, from its own rows (the history is kept
for that run only and not sent back): the sweep's own run of the point is the ARI-SRB one; the
IRM-SRB run is a task of the plan like any other, so a baseline ``beta = 0`` (or a point at beta
= 0) is that same run, never run twice.
"""

from __future__ import annotations

from typing import Any

#: The band [Hz] whose largest ordinate summarises a value's spectrum (both ends included).
BAND_HZ = (5.0, 20.0)

#: The columns of the per-value summary (the CSV ``tables/<job>_platform_spectrum.csv``).
SUMMARY_KEYS = ("mean_ari_psa_g", "max_ari_psa_g", "mean_ari_sa_g", "max_ari_sa_g",
                "mean_irm_psa_g", "max_irm_psa_g", "mean_irm_sa_g", "max_irm_sa_g")


def spectrum_options(job: dict):
    """The :class:`~srbdesign.design.platform.SpectrumOptions` of a sweep definition (its
    ``platform_spectrum``: the checked mapping) or None."""
    raw = job.get("platform_spectrum")
    if not raw:
        return None
    from srbdesign.design.platform import SpectrumOptions

    return SpectrumOptions(**raw)


def irm_options(opts: dict) -> dict:
    """The IRM-SRB of a point: its bearing options with beta = 0 (as verify's
    ``bearing.with_beta(0.0)``: beta is the only field that changes)."""
    return {**opts, "beta": 0.0}


def run_spectrum(response, options) -> dict:
    """The spectrum of one run [g] (its rows, history kept): ``{psa_g, sa_g}``."""
    from srbdesign.design.platform import response_spectrum_g

    psa, sa = response_spectrum_g(response, options)
    return {"psa_g": psa.tolist(), "sa_g": sa.tolist()}


def point_block(ari: list[dict], irm: list[dict], options) -> dict:
    """The ``platform_spectrum`` block of one sweep value from the records' ARI-SRB and IRM-SRB
    run spectra (same order): verify's suite block (mean and max over the records,
    :func:`~srbdesign.design.platform.suite_platform_spectrum`) and its ``band`` peaks."""
    from srbdesign.design.platform import PlatformSpectrum, suite_platform_spectrum

    periods = tuple(options.periods.tolist())
    spectra = [PlatformSpectrum(periods, options.damping, tuple(a["psa_g"]), tuple(i["psa_g"]),
                                tuple(a["sa_g"]), tuple(i["sa_g"]), options.subdivide)
               for a, i in zip(ari, irm)]
    doc = suite_platform_spectrum(spectra, "mean").to_dict()
    doc["band"] = band_peaks(doc)
    return doc


def band_peaks(block: dict, band_hz: tuple[float, float] = BAND_HZ) -> dict:
    """The largest ordinate of each suite spectrum of ``block`` at the periods whose frequency
    lies in ``band_hz`` (None for all where none does)."""
    lo, hi = band_hz
    inside = [j for j, T in enumerate(block["periods_s"]) if lo * (1 - 1e-12) <= 1.0 / T <= hi * (1 + 1e-12)]
    out: dict[str, Any] = {"band_hz": [lo, hi], "periods_in_band": len(inside)}
    for k in SUMMARY_KEYS:
        out[k] = max(block[k][j] for j in inside) if inside else None
    return out


def summary(doc: dict, options) -> dict:
    """The compact table of a sweep document: one row per series and value, the band peaks and
    the suite's peak transmitted acceleration (mean, max [g])."""
    rows = []
    for ser in doc["series"]:
        for pt in ser["points"]:
            allr = pt["summary"]["all"]["peak_acceleration_g"]
            rows.append({"series": ser["label"], "value": pt["value"],
                         **{k: pt["platform_spectrum"]["band"][k] for k in SUMMARY_KEYS},
                         "mean_peak_acceleration_g": allr["mean"], "max_peak_acceleration_g": allr["max"]})
    return {"band_hz": list(BAND_HZ), "damping": options.damping, "n_periods": options.n_periods,
            "t_min": options.t_min, "t_max": options.t_max, "subdivide": options.subdivide,
            "columns": ["series", "value", *SUMMARY_KEYS, "mean_peak_acceleration_g", "max_peak_acceleration_g"],
            "rows": rows}


def csv_rows(doc: dict) -> tuple[list[str], list[dict]]:
    """(columns, rows) of ``tables/<job>_platform_spectrum.csv``: the summary, the swept
    parameter's symbol as the value's column."""
    s = doc["platform_spectrum_summary"]
    sym = doc["symbol"]
    cols = ["series", sym, *s["columns"][2:]]
    return cols, [{**{k: v for k, v in r.items() if k != "value"}, sym: r["value"]} for r in s["rows"]]

