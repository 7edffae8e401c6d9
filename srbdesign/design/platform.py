"""What the equipment feels: response spectra of the transmitted acceleration (the platform
spectra) per record and per suite, and their comparison with a required (qualification)
spectrum, the ICC-ES AC156 one or a file's. Edge units (g, s, Hz) in and out.

The platform spectrum of a run is :func:`srbdesign.core.platform_spectrum.history_spectrum` of
its rows ``(t, x_u'' + x_g'')``: exact for the rows as the kernel gives them, jumps included.
Equipment qualified on a shake table is accepted when its test response spectrum envelops the
demand (ASCE 7-22 13.2.2, AC156 Section 6.5); on an isolated floor the demand is the platform
spectrum, compared here as the absolute-acceleration ordinate SA (what the table's
accelerometer spectrum is) of the ARI-SRB, by the suite rule of the verification (mean from
seven records, else max).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Sequence

import numpy as np

from srbdesign.core.integrator import Response
from srbdesign.core.platform_spectrum import history_spectrum
from srbdesign.core.spectrum import default_periods
from srbdesign.errors import InputError, ParameterError
from srbdesign.units import G

#: AC156 Section 6.5.1 frequencies [Hz]: the flexible plateau from F_LOW to F_FLX, a straight
#: line (log-log) down to the rigid value at F_RIG and that value above
AC156_F_LOW, AC156_F_FLX, AC156_F_RIG = 1.3, 8.3, 33.3


@dataclass(frozen=True)
class SpectrumOptions:
    """The oscillators of a platform spectrum: damping [-], ``n_periods`` log-spaced periods
    from ``t_min`` to ``t_max`` [s] (as ``srbdesign records spectrum``); ``subdivide``: peaks
    also at that many equal parts of every interval between rows
    (:func:`~srbdesign.core.platform_spectrum.history_spectrum`; 1: at the rows)."""

    damping: float = 0.05
    t_min: float = 0.01
    t_max: float = 5.0
    n_periods: int = 100
    subdivide: int = 1

    def __post_init__(self) -> None:
        if not (isinstance(self.damping, (int, float)) and 0.0 <= self.damping < 1.0):
            raise ParameterError("--damping", self.damping, "a ratio of critical damping in [0, 1)")
        if not (isinstance(self.n_periods, int) and self.n_periods >= 2 and 0 < self.t_min < self.t_max
                and math.isfinite(self.t_max)):
            raise ParameterError("--t-min/--t-max/--n-periods", (self.t_min, self.t_max, self.n_periods),
                                 "0 < t-min < t-max, n >= 2")
        if isinstance(self.subdivide, bool) or not isinstance(self.subdivide, int) or not 1 <= self.subdivide <= 1000:
            raise ParameterError("--subdivide", self.subdivide, "an integer from 1 to 1000")

    @property
    def periods(self) -> np.ndarray:
        """The periods [s]."""
        return default_periods(self.t_min, self.t_max, self.n_periods)


@dataclass(frozen=True)
class PlatformSpectrum:
    """One record's platform spectra [g] at ``periods_s`` [s]: pseudo-acceleration (PSA) and
    absolute acceleration (SA) of the ARI-SRB and of the IRM-SRB (beta = 0)."""

    periods_s: tuple[float, ...]
    damping: float
    ari_psa_g: tuple[float, ...]
    irm_psa_g: tuple[float, ...]
    ari_sa_g: tuple[float, ...]
    irm_sa_g: tuple[float, ...]
    subdivide: int = 1  #: the parts of every interval where peaks were also taken

    def to_dict(self) -> dict[str, Any]:
        """The ``platform_spectrum`` block of a row of ``verify --json``."""
        return {"periods_s": list(self.periods_s), "damping": self.damping,
                "ari_psa_g": list(self.ari_psa_g), "irm_psa_g": list(self.irm_psa_g),
                "ari_sa_g": list(self.ari_sa_g), "irm_sa_g": list(self.irm_sa_g)}


def response_spectrum_g(response: Response, options: SpectrumOptions) -> tuple[np.ndarray, np.ndarray]:
    """(PSA, SA) [g] of one run's transmitted acceleration (its rows, histories kept)."""
    if response.t.size == 0:
        raise InputError("platform spectrum: the run kept no histories (simulate with store_history=True)")
    s = history_spectrum(response.t, response.a_abs, options.periods, options.damping, options.subdivide)
    return s.psa / G, s.sa / G


def platform_spectrum(ari: Response, irm: Response, options: SpectrumOptions) -> PlatformSpectrum:
    """The :class:`PlatformSpectrum` of a record from its ARI-SRB and IRM-SRB runs."""
    a_psa, a_sa = response_spectrum_g(ari, options)
    i_psa, i_sa = response_spectrum_g(irm, options)
    return PlatformSpectrum(tuple(options.periods.tolist()), options.damping, tuple(a_psa.tolist()),
                            tuple(i_psa.tolist()), tuple(a_sa.tolist()), tuple(i_sa.tolist()),
                            options.subdivide)


def pair_platform_spectra(ari_x: Response, ari_y: Response, irm_x: Response, irm_y: Response,
                          options: SpectrumOptions) -> tuple[PlatformSpectrum, PlatformSpectrum, PlatformSpectrum]:
    """A record pair's platform spectra: each layer's (x, y) and the RotD100 of the two layers
    (the largest over every horizontal direction of the platform,
    :func:`srbdesign.core.platform_spectrum.history_rotd100`), from the layers' runs with histories."""
    from srbdesign.core.platform_spectrum import history_rotd100

    x = platform_spectrum(ari_x, irm_x, options)
    y = platform_spectrum(ari_y, irm_y, options)
    periods = options.periods
    a_psa, a_sa = history_rotd100(ari_x.t, ari_x.a_abs, ari_y.t, ari_y.a_abs, periods, options.damping,
                                  options.subdivide)
    i_psa, i_sa = history_rotd100(irm_x.t, irm_x.a_abs, irm_y.t, irm_y.a_abs, periods, options.damping,
                                  options.subdivide)
    rotd = PlatformSpectrum(tuple(periods.tolist()), options.damping, tuple((a_psa / G).tolist()),
                            tuple((i_psa / G).tolist()), tuple((a_sa / G).tolist()), tuple((i_sa / G).tolist()),
                            options.subdivide)
    return x, y, rotd


def spectrum_options_of(platform_spectrum: bool | SpectrumOptions,
                        required: RequiredSpectrum | None) -> SpectrumOptions | None:
    """The platform-spectrum oscillators asked for (None: none); a required spectrum asks for
    them and must be at their damping."""
    if isinstance(platform_spectrum, SpectrumOptions):
        options = platform_spectrum
    elif platform_spectrum is True or required is not None:
        options = SpectrumOptions()
    elif platform_spectrum is False or platform_spectrum is None:
        return None
    else:
        raise ParameterError("platform_spectrum", platform_spectrum, "True, False or a SpectrumOptions")
    if required is not None and abs(required.damping - options.damping) > 1e-12:
        raise InputError(f"required spectrum {required.description}: damping {required.damping:g}, "
                         f"the platform spectra's is {options.damping:g}: give --damping {required.damping:g}")
    return options


# --- required spectra -------------------------------------------------------------------------

@dataclass(frozen=True)
class RequiredSpectrum:
    """A required (qualification) response spectrum [g] at ``damping`` [-]: ``ac156`` =
    (S_DS [g], z/h [-]) for the AC156 shape, else ``points`` (periods [s], SA [g]) interpolated
    log-log; no value (NaN) outside the points or below AC156's 1.3 Hz."""

    description: str
    damping: float = 0.05
    ac156: tuple[float, float] | None = None
    points: tuple[tuple[float, ...], tuple[float, ...]] | None = None

    def sa_g(self, periods: np.ndarray) -> np.ndarray:
        """Required SA [g] at ``periods`` [s] (NaN where the spectrum says nothing)."""
        T = np.asarray(periods, dtype=float)
        if self.ac156 is not None:
            return ac156_sa_g(1.0 / T, *self.ac156)
        if self.points is None:
            raise ValueError(f"{self.description}: a required spectrum needs AC156 values or points")
        tp, ts = (np.asarray(p, dtype=float) for p in self.points)
        out = np.full(T.shape, np.nan)
        inside = (T >= tp[0] * (1 - 1e-12)) & (T <= tp[-1] * (1 + 1e-12))
        out[inside] = np.exp(np.interp(np.log(T[inside]), np.log(tp), np.log(ts)))
        return out

    def to_dict(self, periods: np.ndarray) -> dict[str, Any]:
        doc: dict[str, Any] = {"description": self.description, "damping": self.damping}
        if self.ac156 is not None:
            s, zh = self.ac156
            doc.update({"S_DS_g": s, "z_over_h": zh, "A_FLX_H_g": ac156_plateaus(s, zh)[0],
                        "A_RIG_H_g": ac156_plateaus(s, zh)[1]})
        doc["sa_g"] = _nan_to_none(self.sa_g(periods))
        return doc


def ac156_plateaus(S_DS: float, z_over_h: float) -> tuple[float, float]:
    """AC156 Section 6.5.1 horizontal plateaus [g]: ``A_FLX-H = S_DS (1 + 2 z/h) <= 1.6 S_DS``
    (flexible) and ``A_RIG-H = 0.4 S_DS (1 + 2 z/h) <= 1.2 S_DS`` (rigid)."""
    amp = 1.0 + 2.0 * z_over_h
    return min(S_DS * amp, 1.6 * S_DS), min(0.4 * S_DS * amp, 1.2 * S_DS)


def ac156_sa_g(frequency_hz: np.ndarray, S_DS: float, z_over_h: float) -> np.ndarray:
    """The AC156 horizontal required response spectrum [g] at ``frequency_hz`` (5 % damping):
    A_FLX-H from 1.3 to 8.3 Hz, straight on log-log axes down to A_RIG-H at 33.3 Hz, A_RIG-H
    above; NaN below 1.3 Hz (the standard gives no ordinate there)."""
    f = np.asarray(frequency_hz, dtype=float)
    flx, rig = ac156_plateaus(S_DS, z_over_h)
    lf = np.log(np.clip(f, AC156_F_FLX, AC156_F_RIG))
    slope = (math.log(rig) - math.log(flx)) / (math.log(AC156_F_RIG) - math.log(AC156_F_FLX))
    out = np.exp(math.log(flx) + slope * (lf - math.log(AC156_F_FLX)))
    return np.where(f >= AC156_F_LOW * (1 - 1e-12), out, np.nan)


def ac156_required(S_DS: float, z_over_h: float) -> RequiredSpectrum:
    """The AC156 required spectrum for ``S_DS`` [g] > 0 and ``z/h`` in [0, 1]."""
    if not (isinstance(S_DS, (int, float)) and math.isfinite(S_DS) and S_DS > 0):
        raise ParameterError("--ac156 S_DS", S_DS, "a positive design spectral acceleration [g]")
    if not (isinstance(z_over_h, (int, float)) and 0.0 <= z_over_h <= 1.0):
        raise ParameterError("--ac156 z/h", z_over_h, "a height ratio in [0, 1] (0: grade, 1: roof)")
    return RequiredSpectrum(description=f"ICC-ES AC156 RRS, S_DS = {S_DS:g} g, z/h = {z_over_h:g}",
                            ac156=(float(S_DS), float(z_over_h)))


def parse_ac156(text: str) -> RequiredSpectrum:
    """``"S_DS,z/h"`` [g, -] -> :func:`ac156_required`."""
    parts = str(text).split(",")
    try:
        s, zh = (float(p) for p in parts)
    except ValueError:
        raise ParameterError("--ac156", text, "S_DS,z/h such as 1.0,0.5 ([g], [-])") from None
    return ac156_required(s, zh)


def required_from_file(path: str | Path) -> RequiredSpectrum:
    """A required spectrum from a file read as a target spectrum (period [s] or frequency
    [Hz] by the header, SA [g]; :func:`srbdesign.io.target_spectrum.read_target_spectrum`)."""
    from srbdesign.io.target_spectrum import read_target_spectrum

    pts = read_target_spectrum(path)
    return RequiredSpectrum(description=f"{pts.name} ({pts.source})", damping=pts.damping,
                            points=(pts.periods_s, pts.sa_g))


# --- the suite --------------------------------------------------------------------------------

def _nan_to_none(values: np.ndarray) -> list[float | None]:
    return [None if not math.isfinite(v) else float(v) for v in np.asarray(values, dtype=float)]


@dataclass(frozen=True)
class SuitePlatformSpectrum:
    """The suite's platform spectra [g] (mean and max over the records of each ordinate) and,
    with a required spectrum, the demand (ARI SA by ``criterion``) over it per period: the
    ratio, its maximum ``spectrum_ratio_max`` (None where the two never overlap) at
    ``frequency_of_ratio_max_hz``, and ``passed`` (ratio <= 1 wherever both are defined)."""

    periods_s: tuple[float, ...]
    damping: float
    criterion: str
    mean: dict
    max: dict
    required: RequiredSpectrum | None = None
    ratio: tuple[float, ...] = field(default=())
    spectrum_ratio_max: float | None = None
    frequency_of_ratio_max_hz: float | None = None
    subdivide: int = 1

    @property
    def passed(self) -> bool:
        return self.spectrum_ratio_max is None or self.spectrum_ratio_max <= 1.0

    @property
    def demand_g(self) -> np.ndarray:
        """The suite demand compared with the required spectrum: ARI SA [g] by the criterion."""
        return np.asarray((self.mean if self.criterion == "mean" else self.max)["ari_sa_g"])

    def to_dict(self) -> dict[str, Any]:
        """The ``platform_spectrum`` block of ``verify --json``."""
        doc: dict[str, Any] = {"periods_s": list(self.periods_s), "damping": self.damping,
                               "subdivide": self.subdivide}
        for key in KEYS:
            doc[f"mean_{key}"] = list(self.mean[key])
            doc[f"max_{key}"] = list(self.max[key])
        if self.required is not None:
            doc["demand"] = f"ARI-SRB SA, suite {self.criterion}"
            doc["required_spectrum"] = self.required.to_dict(np.asarray(self.periods_s))
            doc["spectrum_ratio"] = _nan_to_none(np.asarray(self.ratio))
            doc["spectrum_ratio_max"] = self.spectrum_ratio_max
            doc["frequency_of_ratio_max_hz"] = self.frequency_of_ratio_max_hz
            doc["passed"] = self.passed
        return doc


#: the ordinates of a platform spectrum
KEYS = ("ari_psa_g", "irm_psa_g", "ari_sa_g", "irm_sa_g")


def suite_platform_spectrum(spectra: Sequence[PlatformSpectrum], criterion: str,
                            required: RequiredSpectrum | None = None) -> SuitePlatformSpectrum:
    """Mean and max over ``spectra`` (one per record, same periods) and the comparison with
    ``required``; ``criterion`` (mean or max) picks the demand."""
    if not spectra:
        raise ParameterError("platform spectrum", "no records", "at least one record")
    periods = np.asarray(spectra[0].periods_s)
    mean = {k: tuple(np.mean([getattr(s, k) for s in spectra], axis=0).tolist()) for k in KEYS}
    mx = {k: tuple(np.max([getattr(s, k) for s in spectra], axis=0).tolist()) for k in KEYS}
    out = SuitePlatformSpectrum(tuple(periods.tolist()), spectra[0].damping, criterion, mean, mx,
                                subdivide=spectra[0].subdivide)
    if required is None:
        return out
    demand = out.demand_g
    ratio = demand / required.sa_g(periods)
    finite = np.isfinite(ratio)
    rmax = fmax = None
    if finite.any():
        k = int(np.flatnonzero(finite)[np.argmax(ratio[finite])])
        rmax, fmax = float(ratio[k]), float(1.0 / periods[k])
    return SuitePlatformSpectrum(out.periods_s, out.damping, criterion, mean, mx, required,
                                 tuple(ratio.tolist()), rmax, fmax, spectra[0].subdivide)


def check_row(suite: SuitePlatformSpectrum) -> dict:
    """The ``platform spectrum`` row of the design-checks table (a suite with a required spectrum)."""
    if suite.required is None:
        raise ValueError("the platform spectrum check needs a required spectrum")
    note = (f"{suite.demand_g.size} periods; demand ARI SA suite {suite.criterion} over "
            f"{suite.required.description}")
    if suite.spectrum_ratio_max is None:
        return {"check": "platform spectrum", "value": None, "limit": 1.0, "unit": "-",
                "status": "reported", "note": "the required spectrum does not overlap the periods: " + note}
    note += f"; largest at {suite.frequency_of_ratio_max_hz:.3g} Hz"
    return {"check": "platform spectrum", "value": suite.spectrum_ratio_max, "limit": 1.0, "unit": "-",
            "status": "pass" if suite.passed else "fail", "note": note}


#: the columns of the platform-spectrum CSV table before the per-record ones
CSV_COLUMNS = ("period_s", "frequency_hz", *(f"{s}_{k}" for k in KEYS for s in ("mean", "max")),
               "required_sa_g", "spectrum_ratio")


def csv_rows(doc: dict) -> tuple[list[str], list[dict]]:
    """(columns, rows) of the platform-spectrum table of a verification document (``verify
    --json``): one row per period, the suite values, the required spectrum and the ratio, then
    each record's ARI and IRM SA [g] (columns ``<id>:ari_sa_g``, ``<id>:irm_sa_g``)."""
    suite = doc["platform_spectrum"]
    records = [(r["id"], r["platform_spectrum"]) for r in doc["records"]]
    n = len(suite["periods_s"])
    req = suite.get("required_spectrum", {}).get("sa_g", [None] * n)
    ratio = suite.get("spectrum_ratio", [None] * n)
    rows = []
    for i, T in enumerate(suite["periods_s"]):
        row = {"period_s": T, "frequency_hz": 1.0 / T, "required_sa_g": req[i], "spectrum_ratio": ratio[i]}
        for k in KEYS:
            row[f"mean_{k}"] = suite[f"mean_{k}"][i]
            row[f"max_{k}"] = suite[f"max_{k}"][i]
        for name, s in records:
            row[f"{name}:ari_sa_g"] = s["ari_sa_g"][i]
            row[f"{name}:irm_sa_g"] = s["irm_sa_g"][i]
        rows.append(row)
    per = [f"{name}:{k}" for name, _ in records for k in ("ari_sa_g", "irm_sa_g")]
    return list(CSV_COLUMNS) + per, rows
