"""Linear SDOF response spectra by the exact piecewise-linear method of Nigam & Jennings (1969).

Pure numerics in SI: ground acceleration [m/s^2], time step [s], periods [s]; no files, no
printing. For each period T (omega = 2 pi / T) and damping ratio zeta the relative displacement u
of

    u'' + 2 zeta omega u' + omega^2 u = -a_g(t)

is advanced exactly over each step on which a_g is linear between samples:

    [u, v]_{i+1} = A [u, v]_i + B [a_g,i, a_g,i+1]

A and B are evaluated from the closed-form step solution (free vibration plus the particular
solution of a linear load), so the recurrence has no time-step error for piecewise-linear input
and is stable for any dt / T. The pseudo-spectral values follow from SD = max |u|:
PSV = omega SD, PSA = omega^2 SD.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from numba import njit

from srbdesign.errors import ParameterError


@dataclass(frozen=True)
class Spectrum:
    """A response spectrum.

    periods [s], sd [m] (peak relative displacement), psv [m/s] = omega sd,
    psa [m/s^2] = omega^2 sd (at T = 0: the PGA), damping [-] (ratio of critical).
    """

    periods: np.ndarray
    sd: np.ndarray
    psv: np.ndarray
    psa: np.ndarray
    damping: float


def default_periods(t_min: float = 0.01, t_max: float = 5.0, n: int = 100) -> np.ndarray:
    """``n`` periods [s] spaced evenly on a log scale from ``t_min`` to ``t_max``."""
    if not (t_min > 0 and t_max > t_min and n >= 2):
        raise ParameterError("periods", (t_min, t_max, n), "0 < t_min < t_max and n >= 2")
    return np.geomspace(t_min, t_max, int(n))


def _free_plus_ramp(u0, v0, f0, f1, omega, zeta, dt):
    """Exact state after one step of u'' + 2 zeta w u' + w^2 u = f(t), f linear f0 -> f1.

    Arrays broadcast over periods. Particular solution u_p = alpha + beta t with
    beta = s / w^2, alpha = (f0 - 2 zeta w beta) / w^2, s = (f1 - f0) / dt; the rest is free
    vibration from (u0 - alpha, v0 - beta).
    """
    wd = omega * np.sqrt(1.0 - zeta**2)
    s = (f1 - f0) / dt
    beta = s / omega**2
    alpha = (f0 - 2.0 * zeta * omega * beta) / omega**2
    w0 = u0 - alpha
    w0d = v0 - beta
    e = np.exp(-zeta * omega * dt)
    c = np.cos(wd * dt)
    sn = np.sin(wd * dt)
    w1 = e * (w0 * c + (w0d + zeta * omega * w0) / wd * sn)
    w1d = e * (w0d * c - (zeta * omega * w0d + omega**2 * w0) / wd * sn)
    return w1 + alpha + beta * dt, w1d + beta


def nigam_jennings_coefficients(omega: np.ndarray, zeta: float, dt: float) -> tuple[np.ndarray, np.ndarray]:
    """The step matrices A (n, 2, 2) and B (n, 2, 2) for ground acceleration input.

    ``[u, v]_{i+1} = A @ [u, v]_i + B @ [a_i, a_{i+1}]`` with the load f = -a_g.
    """
    omega = np.asarray(omega, dtype=float)
    one, zero = np.ones_like(omega), np.zeros_like(omega)
    a = np.empty(omega.shape + (2, 2))
    b = np.empty(omega.shape + (2, 2))
    for col, (u0, v0) in enumerate(((one, zero), (zero, one))):
        u1, v1 = _free_plus_ramp(u0, v0, zero, zero, omega, zeta, dt)
        a[..., 0, col], a[..., 1, col] = u1, v1
    for col, (f0, f1) in enumerate(((-one, zero), (zero, -one))):
        u1, v1 = _free_plus_ramp(zero, zero, f0, f1, omega, zeta, dt)
        b[..., 0, col], b[..., 1, col] = u1, v1
    return a, b


@njit(cache=True)
def _march(acc, a, b):  # pragma: no cover - compiled
    """Peak |u| per period and the last step's state; a, b are (n, 2, 2)."""
    n = a.shape[0]
    peaks = np.zeros(n)
    for k in range(n):
        a11, a12, a21, a22 = a[k, 0, 0], a[k, 0, 1], a[k, 1, 0], a[k, 1, 1]
        b11, b12, b21, b22 = b[k, 0, 0], b[k, 0, 1], b[k, 1, 0], b[k, 1, 1]
        u = 0.0
        v = 0.0
        peak = 0.0
        for i in range(acc.size - 1):
            ai = acc[i]
            aj = acc[i + 1]
            un = a11 * u + a12 * v + b11 * ai + b12 * aj
            v = a21 * u + a22 * v + b21 * ai + b22 * aj
            u = un
            if abs(u) > peak:
                peak = abs(u)
        peaks[k] = peak
    return peaks


@njit(cache=True)
def _history(acc, a, b):  # pragma: no cover - compiled
    u = np.zeros(acc.size)
    v = np.zeros(acc.size)
    for i in range(acc.size - 1):
        u[i + 1] = a[0, 0] * u[i] + a[0, 1] * v[i] + b[0, 0] * acc[i] + b[0, 1] * acc[i + 1]
        v[i + 1] = a[1, 0] * u[i] + a[1, 1] * v[i] + b[1, 0] * acc[i] + b[1, 1] * acc[i + 1]
    return u, v


def _check(accel_mps2: np.ndarray, dt: float, damping: float) -> np.ndarray:
    acc = np.ascontiguousarray(np.asarray(accel_mps2, dtype=float).reshape(-1))
    if acc.size == 0 or not np.all(np.isfinite(acc)):
        raise ParameterError("accel_mps2", f"{acc.size} values", "a non-empty finite series")
    if not (isinstance(dt, (int, float)) and math.isfinite(dt) and dt > 0):
        raise ParameterError("dt", dt, "a positive time step in s")
    if not (isinstance(damping, (int, float)) and 0.0 <= damping < 1.0):
        raise ParameterError("damping", damping, "a ratio of critical damping in [0, 1)")
    return acc


def sdof_response(
    accel_mps2: np.ndarray, dt: float, period: float, damping: float = 0.05
) -> tuple[np.ndarray, np.ndarray]:
    """Relative displacement u [m] and velocity v [m/s] histories of one SDOF from rest."""
    acc = _check(accel_mps2, dt, damping)
    if not (math.isfinite(period) and period > 0):
        raise ParameterError("period", period, "a positive period in s")
    a, b = nigam_jennings_coefficients(np.array([2.0 * math.pi / period]), float(damping), float(dt))
    return _history(acc, np.ascontiguousarray(a[0]), np.ascontiguousarray(b[0]))


def response_spectrum(
    accel_mps2: np.ndarray,
    dt: float,
    periods: np.ndarray | None = None,
    damping: float = 0.05,
) -> Spectrum:
    """Pseudo-acceleration response spectrum of a ground-acceleration history.

    accel_mps2 : ground acceleration [m/s^2] sampled every ``dt`` [s]
    periods : [s], >= 0 (T = 0 gives SD = 0 and PSA = PGA); default :func:`default_periods`
    damping : ratio of critical damping [-], 0 <= damping < 1
    """
    acc = _check(accel_mps2, dt, damping)
    periods = default_periods() if periods is None else np.asarray(periods, dtype=float).reshape(-1)
    if periods.size == 0 or not np.all(np.isfinite(periods)) or np.any(periods < 0):
        raise ParameterError("periods", periods.tolist()[:5], "finite periods >= 0 s")
    sd = np.zeros(periods.size)
    psa = np.zeros(periods.size)
    pos = periods > 0
    if np.any(pos):
        omega = 2.0 * np.pi / periods[pos]
        a, b = nigam_jennings_coefficients(omega, float(damping), float(dt))
        sd[pos] = _march(acc, np.ascontiguousarray(a), np.ascontiguousarray(b))
        psa[pos] = omega**2 * sd[pos]
    psa[~pos] = float(np.max(np.abs(acc)))
    psv = np.where(pos, psa * periods / (2.0 * np.pi), 0.0)
    return Spectrum(periods=periods, sd=sd, psv=psv, psa=psa, damping=float(damping))
