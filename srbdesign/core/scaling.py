"""Target-spectrum scaling of record suites (ASCE 7-16 11.4.6, 16.2.3), the ASCE 7-16 design spectrum, and the
secant period of a bearing at a design displacement.

Pure numerics in SI: periods [s], spectral pseudo-accelerations [m/s^2]. The callers compute the
records' spectra (:func:`srbdesign.core.spectrum.response_spectrum`, or
:func:`srbdesign.core.spectrum.rotd100` for horizontal pairs) at :func:`band_periods`.

Choices: a user target given as points is interpolated linearly in log T - log Sa (spectra are
close to power laws between points); it is not extrapolated, so the band must lie within its
periods. The least-squares fit of the individual method weighs every band period equally (they
are log-spaced, plus the target's own periods).
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike

from srbdesign.core.models import Bearing, restoring_force
from srbdesign.errors import ParameterError
from srbdesign.units import G

METHODS = ("suite", "individual")


def design_spectrum(periods: np.ndarray, SDS: float, SD1: float, TL: float = 8.0) -> np.ndarray:
    """ASCE 7-16 section 11.4.6 design spectrum Sa [m/s^2] at ``periods`` [s].

    SDS, SD1 : design spectral accelerations at short periods and 1 s [g]; TL : long-period
    transition [s]. With T0 = 0.2 SD1/SDS and TS = SD1/SDS:
    eq (11.4-5) T < T0: SDS (0.4 + 0.6 T/T0); T0 <= T <= TS: SDS; eq (11.4-6) TS < T <= TL: SD1/T;
    eq (11.4-7) T > TL: SD1 TL / T^2.
    """
    for name, v in (("SDS", SDS), ("SD1", SD1), ("TL", TL)):
        if not (isinstance(v, (int, float)) and math.isfinite(v) and v > 0):
            raise ParameterError(name, v, "a positive number ([g] for SDS, SD1; [s] for TL)")
    T = np.asarray(periods, dtype=float)
    if np.any(~np.isfinite(T)) or np.any(T < 0):
        raise ParameterError("periods", T.tolist()[:5], "finite periods >= 0 s")
    T0, TS = 0.2 * SD1 / SDS, SD1 / SDS
    if TL < TS:
        raise ParameterError("TL", TL, f"at least TS = SD1/SDS = {TS:g} s")
    sa = np.where(T < T0, SDS * (0.4 + 0.6 * T / T0), SDS)
    sa = np.where(T > TS, SD1 / np.where(T > 0, T, 1.0), sa)
    sa = np.where(T > TL, SD1 * TL / np.where(T > 0, T, 1.0) ** 2, sa)
    return G * sa


def interpolate_target(periods: np.ndarray, target_periods: np.ndarray, target_sa: np.ndarray) -> np.ndarray:
    """Target Sa [m/s^2] at ``periods`` [s], log-log linear between the points (no extrapolation)."""
    tp = np.asarray(target_periods, dtype=float)
    ts = np.asarray(target_sa, dtype=float)
    if tp.ndim != 1 or tp.size < 2 or tp.size != ts.size or np.any(tp <= 0) or np.any(ts <= 0) \
            or np.any(np.diff(tp) <= 0):
        raise ParameterError("target", f"{tp.size} points", "2 or more points, periods > 0 s increasing, Sa > 0")
    T = np.asarray(periods, dtype=float)
    if np.any(T < tp[0] * (1 - 1e-12)) or np.any(T > tp[-1] * (1 + 1e-12)):
        raise ParameterError("band", [float(T.min()), float(T.max())],
                             f"periods within the target's [{tp[0]:g}, {tp[-1]:g}] s")
    out: np.ndarray = np.exp(np.interp(np.log(T), np.log(tp), np.log(ts)))
    return out


def band_periods(t1: float, t2: float, target_periods: ArrayLike = (), n: int = 100) -> np.ndarray:
    """``n`` log-spaced periods [s] in [t1, t2] plus the target's own periods inside, sorted."""
    if not (isinstance(t1, (int, float)) and isinstance(t2, (int, float)) and 0 < t1 < t2
            and math.isfinite(t2)):
        raise ParameterError("band", (t1, t2), "0 < T1 < T2 [s]")
    if n < 100:
        raise ParameterError("n", n, "at least 100 band periods")
    tp = np.asarray(target_periods, dtype=float).reshape(-1)
    return np.unique(np.concatenate([np.geomspace(t1, t2, n), tp[(tp >= t1) & (tp <= t2)]]))


@dataclass(frozen=True)
class ScalingResult:
    """A suite scaled to a target over a period band.

    method : "suite" or "individual"; band_s : (T1, T2) [s]; factors : {record id: factor [-]};
    min_mean_ratio : min over the band of mean(scaled Sa) / target [-] (1.0 after scaling);
    periods : band periods used [s]; target : target Sa at those periods [m/s^2].
    """

    method: str
    band_s: tuple[float, float]
    factors: dict[str, float]
    min_mean_ratio: float
    periods: np.ndarray
    target: np.ndarray


def scale_to_target(
    spectra: Mapping[str, np.ndarray], periods: np.ndarray, target: np.ndarray, method: str = "individual"
) -> ScalingResult:
    """Scale factors so that the suite-mean spectrum is nowhere below ``target`` in the band.

    spectra : {id: Sa [m/s^2] at ``periods``} (one spectrum per record, or RotD100 per pair);
    periods : the band periods [s] (:func:`band_periods`); target : Sa [m/s^2] at them.

    "suite": one factor ``max_T target / mean(Sa)``, the smallest keeping the mean above the target.
    "individual" (ASCE 7-16 pattern): record i first gets its least-squares fit on log Sa,
    ``f_i = exp(mean_T(log target - log Sa_i))`` (the minimiser of sum_T (log f Sa_i - log target)^2),
    then all get one common factor ``c = max_T target / mean_i(f_i Sa_i)``; factor_i = c f_i.
    """
    if method not in METHODS:
        raise ParameterError("method", method, " or ".join(METHODS))
    if not spectra:
        raise ParameterError("spectra", {}, "at least one record")
    periods = np.asarray(periods, dtype=float)
    target = np.asarray(target, dtype=float)
    ids = list(spectra)
    sa = np.array([np.asarray(spectra[i], dtype=float) for i in ids])
    if sa.shape[1:] != periods.shape or target.shape != periods.shape:
        raise ParameterError("spectra", sa.shape, f"one value per band period ({periods.size})")
    if np.any(~(target > 0)):
        raise ParameterError("target", "a value <= 0", "positive spectral accelerations")
    for i, row in zip(ids, sa):
        if np.any(~(row > 0)):  # an all-zero record has no spectrum to fit: named
            raise ParameterError(f"spectrum of {i}", "a value <= 0", "positive spectral accelerations over "
                                 "the band (an all-zero record cannot be scaled to a target)")
    if method == "individual":
        fit = np.exp(np.mean(np.log(target) - np.log(sa), axis=1))
    else:
        fit = np.ones(len(ids))
    common = np.max(target / np.mean(fit[:, None] * sa, axis=0))
    factors = common * fit
    ratio = float(np.min(np.mean(factors[:, None] * sa, axis=0) / target))
    return ScalingResult(method=method, band_s=(float(periods[0]), float(periods[-1])),
                         factors={i: float(f) for i, f in zip(ids, factors)},
                         min_mean_ratio=ratio, periods=periods, target=target)


def secant_period(bearing: Bearing, D: float) -> float:
    """Secant period ``2 pi sqrt(m D / (F_r(D) + F_D))`` [s] at a design displacement D [m] > 0.

    F_r(D) [N] the restoring force of eqs (20)-(22) (:func:`srbdesign.core.models.restoring_force`:
    ``k_arc D`` in the arc range, ``F_slope`` in the sloped range); F_D [N] the friction; m [kg]
    the mass carried.
    """
    if not (isinstance(D, (int, float)) and math.isfinite(D) and D > 0):
        raise ParameterError("D", D, "a positive design displacement [m]")
    return 2.0 * math.pi * math.sqrt(bearing.m * D / (restoring_force(bearing, D) + bearing.F_D))
