"""Response spectra of a response history: what equipment on the isolated platform feels.

Pure numerics in SI. The integrator (:func:`srbdesign.core.integrator.simulate`) gives the
transmitted (absolute) acceleration ``x_u'' + x_g''`` as rows: every excitation sample and every
event, and at an event where the acceleration jumps (friction reversal, stick onset: a jump of
``2 F_D / M`` and ``F_D / M``) the time twice, with the left and the right limit.
:func:`history_spectrum` takes those rows as they are: the input is piecewise linear between
rows and jumps where a time repeats, and an exact recursive filter (the closed-form step of a
linear load, Nigam & Jennings 1969, over each interval of its own length; nothing is done across
a jump, where u and u' are continuous) gives the oscillator's state at every row with no
time-step error. Nothing is resampled: a jump stays a jump, which is what excites a stiff
oscillator most (a step ``D`` gives a peak ``D (1 + exp(-pi zeta / sqrt(1 - zeta^2)))``, Chopra,
Dynamics of Structures, Section 4.3).

The filter is ``srbdesign/core/_cspectrum.c`` (loaded with ctypes; about 1 ns per row and
period) or, where it was not built, the same steps in numpy here (vectorised over periods, one
Python step per row: ~30x slower). ``SRBDESIGN_KERNEL=python`` chooses the numpy one, as it does
for the integrator.

Where the history is not piecewise linear between rows (the arc range, eqs 21/22, where
``x_u`` is a sinusoid of the bearing's period), the filter is exact for the linear interpolant
of the rows: the interpolation error of the input is at most ``max|a'''| h^2 / 8`` between
rows ``h`` apart (~1e-5 of the arc-range part at 800 rows a bearing period), far below the
jump content that governs the short periods.
"""

from __future__ import annotations

import ctypes
import math
import sys
from typing import Any

import numpy as np

from srbdesign.core._kernel import ENV, extension_path, kernel_choice
from srbdesign.core.spectrum import Spectrum, default_periods
from srbdesign.errors import ParameterError, SrbdesignError

#: ``SRB_SPECTRUM_ABI`` of _cspectrum.c that this module calls
_ABI = 3
_c_filter: Any = None  # srb_history_spectrum once loaded
_c_rotd100: Any = None  # srb_history_rotd100


def _load() -> str | None:
    """Load the compiled filter; None when it can be used, else why not (looked for again on
    the next call: only a loaded library is kept)."""
    global _c_filter, _c_rotd100
    if _c_filter is not None:
        return None
    path = extension_path("srbdesign.core._cspectrum")
    if path is None:
        return "the compiled spectrum filter srbdesign.core._cspectrum is not built"
    try:
        lib = ctypes.CDLL(path)
        abi, fn, fr = lib.srb_spectrum_abi, lib.srb_history_spectrum, lib.srb_history_rotd100
    except (OSError, AttributeError) as exc:
        return f"{path} cannot be loaded ({exc})"
    abi.argtypes, abi.restype = [], ctypes.c_int64
    if int(abi()) != _ABI:
        return f"{path} is a stale build (ABI {int(abi())}, need {_ABI}): rebuild with `pip install -e .`"
    p = ctypes.c_void_p
    fn.argtypes = [p, p, ctypes.c_int64, p, ctypes.c_int64, ctypes.c_double, ctypes.c_double,
                   ctypes.c_double, ctypes.c_int64, p, p, p]
    fn.restype = fr.restype = ctypes.c_int
    fr.argtypes = [p, p, p, ctypes.c_int64, p, ctypes.c_int64, ctypes.c_double, ctypes.c_double,
                   ctypes.c_double, ctypes.c_int64, p, p, p]
    _c_filter, _c_rotd100 = fn, fr
    return None


def filter_backend() -> str:
    """``"c"`` or ``"numpy"``: the filter :func:`history_spectrum` uses now."""
    choice = kernel_choice()
    if choice == "python":
        return "numpy"
    why = _load()
    if why is None:
        return "c"
    if choice == "c":
        raise SrbdesignError(f"{ENV}=c but {why}: reinstall with a C compiler available")
    return "numpy"


def step_coefficients(omega: np.ndarray, zeta: float, h: float) -> np.ndarray:
    """The (n, 8) coefficients ``[A00, A01, B00, B01, A10, A11, B10, B11]`` of
    ``[u, v]_{i+1} = A [u, v]_i + B [a_0, a_1]`` over a step ``h`` [s] (load ``-a``, linear from
    ``-a_0`` to ``-a_1``), at circular frequencies ``omega`` [rad/s], damping ``zeta`` [-]; the same
    operations as ``coefficients`` of _cspectrum.c."""
    w = np.asarray(omega, dtype=float)
    wd = w * math.sqrt(1.0 - zeta * zeta)
    zw, w2 = zeta * w, w * w
    e, c, s = np.exp(-zw * h), np.cos(wd * h), np.sin(wd * h)
    k = np.empty(w.shape + (8,))
    a00, a01 = e * (c + zw / wd * s), e * s / wd
    a10, a11 = -e * (w2 / wd * s), e * (c - zw / wd * s)
    k[..., 0], k[..., 1], k[..., 4], k[..., 5] = a00, a01, a10, a11
    for col, (f0, f1) in enumerate(((-1.0, 0.0), (0.0, -1.0))):
        beta = (f1 - f0) / h / w2
        alpha = (f0 - 2.0 * zw * beta) / w2
        k[..., 2 + col] = -(a00 * alpha + a01 * beta) + alpha + beta * h
        k[..., 6 + col] = -(a10 * alpha + a11 * beta) + beta
    return k


def _parts(a0: Any, a1: Any, m: int) -> Any:
    """The input at the ends of the m equal parts of an interval (as _cspectrum.c)."""
    for sub in range(m):
        yield a0 + (a1 - a0) * (sub / m), a1 if sub + 1 == m else a0 + (a1 - a0) * ((sub + 1) / m)


def _intervals(t: np.ndarray, omega: np.ndarray, zeta: float, h_main: float, h_tol: float,
               m: int) -> Any:
    """(i, k) for every interval i of positive length, k its (8, n) step coefficients for a
    part h / m: one set kept for h_main, one for the last other length (as _cspectrum.c)."""
    k_main = step_coefficients(omega, zeta, h_main / m).T.copy() if h_main > 0 else None
    k_other, h_other = None, -1.0
    for i in range(t.size - 1):
        h = t[i + 1] - t[i]
        if h == 0.0:
            continue  # a jump: left and right limit at one time, u and v continuous
        if k_main is not None and abs(h - h_main) <= h_tol:
            yield i, k_main
            continue
        if not abs(h - h_other) <= h_tol:
            k_other, h_other = step_coefficients(omega, zeta, h / m).T.copy(), h
        yield i, k_other


def _step(k: np.ndarray, u: np.ndarray, v: np.ndarray, a0: Any, a1: Any) -> Any:
    """``[u, v] <- A [u, v] + B [a0, a1]`` for every period."""
    return k[0] * u + k[1] * v + k[2] * a0 + k[3] * a1, k[4] * u + k[5] * v + k[6] * a0 + k[7] * a1


def _numpy_filter(t: np.ndarray, a: np.ndarray, omega: np.ndarray, zeta: float, h_main: float,
                  h_tol: float, m: int = 1) -> Any:
    """The steps of ``srb_history_spectrum`` in numpy: (sd, sa) over the rows."""
    u, v, sd, sa = (np.zeros(omega.size) for _ in range(4))
    c, d = 2.0 * zeta * omega, omega * omega
    for i, k in _intervals(t, omega, zeta, h_main, h_tol, m):
        for a0, a1 in _parts(float(a[i]), float(a[i + 1]), m):
            u, v = _step(k, u, v, a0, a1)
            np.maximum(sd, np.abs(u), out=sd)
            np.maximum(sa, np.abs(c * v + d * u), out=sa)
    return sd, sa


def _numpy_rotd100(t: np.ndarray, a: np.ndarray, b: np.ndarray, omega: np.ndarray, zeta: float,
                   h_main: float, h_tol: float, m: int = 1) -> Any:
    """The steps of ``srb_history_rotd100`` in numpy: (max u1^2 + u2^2, max |u'' + a|^2)."""
    u, v, p, q, sd2, sa2 = (np.zeros(omega.size) for _ in range(6))
    c, d = 2.0 * zeta * omega, omega * omega
    for i, k in _intervals(t, omega, zeta, h_main, h_tol, m):
        for (a0, a1), (b0, b1) in zip(_parts(float(a[i]), float(a[i + 1]), m),
                                      _parts(float(b[i]), float(b[i + 1]), m)):
            u, v = _step(k, u, v, a0, a1)
            p, q = _step(k, p, q, b0, b1)
            e1, e2 = c * v + d * u, c * q + d * p
            np.maximum(sd2, u * u + p * p, out=sd2)
            np.maximum(sa2, e1 * e1 + e2 * e2, out=sa2)
    return sd2, sa2


def _limits(t: np.ndarray, a: np.ndarray, times: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """(left, right) values at ``times`` of the history with rows ``(t, a)``: its first and last
    row where it has rows there, else the linear interpolation between its neighbouring rows
    (continuous there: the right limit before and the left limit after)."""
    lo = np.searchsorted(t, times, side="left")
    hi = np.searchsorted(t, times, side="right")
    has = hi > lo
    left = np.empty(times.size)
    right = np.empty(times.size)
    left[has], right[has] = a[lo[has]], a[hi[has] - 1]
    j = hi[~has]
    t0, t1 = t[j - 1], t[j]
    x = a[j - 1] + (a[j] - a[j - 1]) * ((times[~has] - t0) / (t1 - t0))
    left[~has] = right[~has] = x
    return left, right


def common_rows(t1: np.ndarray, a1: np.ndarray, t2: np.ndarray, a2: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Two histories with rows of their own (jumps as repeated times) on common rows ``(t, a, b)``:
    every time of either, twice where either jumps (the left, then the right limit of each; a
    history continuous there gives its value twice). Both span the same interval."""
    t1, a1 = _rows(t1, a1)
    t2, a2 = _rows(t2, a2)
    if t1[0] != t2[0] or t1[-1] != t2[-1]:
        raise ParameterError("history pair", (t1[0], t1[-1], t2[0], t2[-1]), "two histories over the same times")
    times = np.union1d(t1, t2)
    l1, r1 = _limits(t1, a1, times)
    l2, r2 = _limits(t2, a2, times)
    twice = (l1 != r1) | (l2 != r2) | _repeated(t1, times) | _repeated(t2, times)
    n = times.size + int(np.count_nonzero(twice))
    idx = np.arange(times.size) + np.concatenate([[0], np.cumsum(twice)[:-1]])
    t, a, b = np.empty(n), np.empty(n), np.empty(n)
    t[idx], a[idx], b[idx] = times, l1, l2
    t[idx + twice], a[idx + twice], b[idx + twice] = times, r1, r2
    return t, a, b


def _repeated(t: np.ndarray, times: np.ndarray) -> np.ndarray:
    """Whether each of ``times`` is a repeated row time of ``t`` (a jump, even of zero size)."""
    return (np.searchsorted(t, times, side="right") - np.searchsorted(t, times, side="left")) > 1


def _subdivide(subdivide: Any) -> int:
    if isinstance(subdivide, bool) or not isinstance(subdivide, int) or not 1 <= subdivide <= 1000:
        raise ParameterError("subdivide", subdivide, "an integer from 1 to 1000 (parts of every interval)")
    return subdivide


def history_rotd100(t1: np.ndarray, a1: np.ndarray, t2: np.ndarray, a2: np.ndarray, periods: np.ndarray, damping: float = 0.05,
                    subdivide: int = 1) -> tuple[np.ndarray, np.ndarray]:
    """RotD100 (PSA, SA) [m/s^2] of two orthogonal components given as rows of their own
    (the two layers of a pair): PSA = w^2 max_t |(u1, u2)|, SA = max_t |(u1'' + a1, u2'' + a2)|
    over the common rows (:func:`common_rows`), the maximum over every horizontal direction
    (the oscillator is linear: the input turned by theta gives ``e_theta . (u1, u2)``; its peak
    over theta is the vector's length, Cauchy-Schwarz). periods [s] > 0; damping [-];
    subdivide as for :func:`history_spectrum`."""
    m = _subdivide(subdivide)
    t, a, b = common_rows(t1, a1, t2, a2)
    if not (isinstance(damping, (int, float)) and 0.0 <= damping < 1.0):
        raise ParameterError("damping", damping, "a ratio of critical damping in [0, 1)")
    periods = np.asarray(periods, dtype=float).reshape(-1)
    if periods.size == 0 or not np.all(np.isfinite(periods)) or np.any(periods <= 0):
        raise ParameterError("periods", periods.tolist()[:5], "finite periods > 0 s")
    omega = np.ascontiguousarray(2.0 * np.pi / periods)
    h_main = main_step(t)
    h_tol = 64.0 * sys.float_info.epsilon * max(abs(t[0]), abs(t[-1]), h_main)
    if filter_backend() == "c":
        sd2, sa2 = np.empty(omega.size), np.empty(omega.size)
        work = np.empty(22 * omega.size)
        _c_rotd100(t.ctypes.data, a.ctypes.data, b.ctypes.data, t.size, omega.ctypes.data, omega.size,
                   float(damping), h_main, h_tol, m, sd2.ctypes.data, sa2.ctypes.data, work.ctypes.data)
    else:
        sd2, sa2 = _numpy_rotd100(t, a, b, omega, float(damping), h_main, h_tol, m)
    return omega**2 * np.sqrt(sd2), np.sqrt(sa2)


def _rows(t: np.ndarray, a: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    t = np.ascontiguousarray(np.asarray(t, dtype=float).reshape(-1))
    a = np.ascontiguousarray(np.asarray(a, dtype=float).reshape(-1))
    if t.size == 0 or a.size != t.size:
        raise ParameterError("history", f"{t.size} times and {a.size} accelerations",
                             "one acceleration per time, at least one row")
    if not (np.all(np.isfinite(t)) and np.all(np.isfinite(a))):
        raise ParameterError("history", "non-finite values", "finite times and accelerations")
    if np.any(np.diff(t) < 0):
        bad = int(np.flatnonzero(np.diff(t) < 0)[0])
        raise ParameterError("history", f"t[{bad + 1}] = {t[bad + 1]!r} after {t[bad]!r}",
                             "non-decreasing times (a repeated time is a jump)")
    return t, a


def main_step(t: np.ndarray) -> float:
    """The most common interval length of the rows [s] (a record's dt; 0 for none)."""
    h = np.diff(t)
    h = h[h > 0]
    return float(np.median(h)) if h.size else 0.0


def history_spectrum(t: np.ndarray, a: np.ndarray, periods: np.ndarray | None = None,
                     damping: float = 0.05, subdivide: int = 1) -> Spectrum:
    """Response spectrum of the history ``a`` [m/s^2] at rows ``t`` [s] (non-decreasing; a
    repeated time is a jump, its two rows the left and the right limit).

    periods [s] >= 0 (default :func:`default_periods`; at T = 0 PSA = SA = max |a|);
    damping [-] in [0, 1). Returns a :class:`~srbdesign.core.spectrum.Spectrum`: SD = max |u|,
    PSA = omega^2 SD, SA = max |u'' + a| over the rows, the oscillator starting from rest at t[0].
    Exact for input piecewise linear between the rows (module docstring). ``subdivide`` m:
    the peaks are taken also at m - 1 equally spaced times inside every interval (the input is
    linear there: the same input, the same recurrence, m times the work), which bounds what a
    peak between rows can add to ``1 - cos(w h / (2 m))`` of an oscillation at the
    oscillator's frequency (a jump's ringing); m = 1: at the rows only, as ``records spectrum``.
    """
    m = _subdivide(subdivide)
    t, a = _rows(t, a)
    if not (isinstance(damping, (int, float)) and 0.0 <= damping < 1.0):
        raise ParameterError("damping", damping, "a ratio of critical damping in [0, 1)")
    periods = default_periods() if periods is None else np.asarray(periods, dtype=float).reshape(-1)
    if periods.size == 0 or not np.all(np.isfinite(periods)) or np.any(periods < 0):
        raise ParameterError("periods", periods.tolist()[:5], "finite periods >= 0 s")
    peak = float(np.max(np.abs(a)))
    sd = np.zeros(periods.size)
    sa = np.full(periods.size, peak)
    pos = np.flatnonzero(periods > 0)
    omega = np.ascontiguousarray(2.0 * np.pi / periods[pos])
    if pos.size:
        h_main = main_step(t)
        # interval lengths differ from h_main by the round-off of the times: a few ulps of t
        h_tol = 64.0 * sys.float_info.epsilon * max(abs(t[0]), abs(t[-1]), h_main)
        if filter_backend() == "c":
            s_d, s_a = np.empty(pos.size), np.empty(pos.size)
            work = np.empty(20 * pos.size)
            status = _c_filter(t.ctypes.data, a.ctypes.data, t.size, omega.ctypes.data, pos.size,
                               float(damping), h_main, h_tol, m, s_d.ctypes.data, s_a.ctypes.data,
                               work.ctypes.data)
            if status != 0:  # _rows refused decreasing times already
                raise ParameterError("history", "decreasing times", "non-decreasing times")
        else:
            s_d, s_a = _numpy_filter(t, a, omega, float(damping), h_main, h_tol, m)
        sd[pos], sa[pos] = s_d, s_a
    psa = np.full(periods.size, peak)
    psa[pos] = omega**2 * sd[pos]
    psv = np.where(periods > 0, psa * periods / (2.0 * np.pi), 0.0)
    return Spectrum(periods=periods, sd=sd, psv=psv, psa=psa, damping=float(damping), sa=sa)
