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
from collections.abc import Callable, Iterable, Iterator
from dataclasses import dataclass
from functools import partial

import numpy as np

from srbdesign.errors import ParameterError


@dataclass(frozen=True)
class Spectrum:
    """A response spectrum.

    periods [s], sd [m] (peak relative displacement), psv [m/s] = omega sd,
    psa [m/s^2] = omega^2 sd (at T = 0: the PGA), damping [-] (ratio of critical),
    sa [m/s^2]: peak absolute acceleration ``max |u'' + a_g|`` (at T = 0: the PGA).

    Peaks are over the samples, where the recurrence is exact. Between two samples the exact
    response (a C^2 function) can exceed them by at most ``max|f"| dt^2 / 8``: relative to SD at
    most ``(sa + PGA) dt^2 / (8 sd)``; relative to SA about
    ``(omega_f dt)^2 / 8 (1 + PGA / sa) / sqrt(1 - zeta^2)``, omega_f the larger of 2 pi / T and the
    record's highest significant frequency (~1.2 % (1 + PGA / sa) at T = 20 dt).
    Tested against 8-fold sub-sampling of the same piecewise-linear input.
    """

    periods: np.ndarray
    sd: np.ndarray
    psv: np.ndarray
    psa: np.ndarray
    damping: float
    sa: np.ndarray


def default_periods(t_min: float = 0.01, t_max: float = 5.0, n: int = 100) -> np.ndarray:
    """``n`` periods [s] spaced evenly on a log scale from ``t_min`` to ``t_max``."""
    if not (t_min > 0 and t_max > t_min and n >= 2):
        raise ParameterError("periods", (t_min, t_max, n), "0 < t_min < t_max and n >= 2")
    return np.geomspace(t_min, t_max, int(n))


def _free_plus_ramp(u0: np.ndarray, v0: np.ndarray, f0: np.ndarray, f1: np.ndarray, omega: np.ndarray,
                    zeta: float, dt: float) -> tuple[np.ndarray, np.ndarray]:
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


#: periods handled together in one vectorised scan (bounds the work arrays to ~2e6 samples)
_SCAN_SAMPLES = 2_000_000
#: values in one slab of block rows when the scan is finished and the peaks taken (~1 MB of
#: complex numbers, so that a slab and its temporaries stay in cache)
_CHUNK_SAMPLES = 65_536


def _block_shape(m: int) -> tuple[int, int]:
    """(L, nb): m steps cut into nb blocks of L ~ sqrt(m) steps (the last one padded)."""
    L = max(1, math.isqrt(m))
    return L, -(-m // L)


def _block_inputs(acc: np.ndarray, L: int, nb: int) -> tuple[np.ndarray, np.ndarray]:
    """a_n and a_{n+1} of the steps n = k L + j < m = acc.size - 1 at [j, 0, k] of (L, 1, nb).

    Cast to complex as numpy casts ``acc`` in ``g0 * acc`` (imaginary part +0); the padded steps
    n >= m hold 0.
    """
    m = acc.size - 1
    grid = np.zeros((2, nb * L), dtype=complex)
    grid[0, :m] = acc[:-1]
    grid[1, :m] = acc[1:]
    a0, a1 = (np.ascontiguousarray(row.reshape(nb, L).T)[:, None, :] for row in grid)
    return a0, a1


def _slabs(L: int, p: int, nb: int) -> list[slice]:
    """Slices of the block rows j, about _CHUNK_SAMPLES values of (L, p, nb) each."""
    rows = max(1, _CHUNK_SAMPLES // max(1, p * nb))
    return [slice(j, min(j + rows, L)) for j in range(0, L, rows)]


def _scan_blocks(sdt: np.ndarray, g0: np.ndarray, g1: np.ndarray, a0: np.ndarray, a1: np.ndarray,
                 fb: np.ndarray) -> Iterator[slice]:
    """``q_0 = 0, q_{n+1} = exp(sdt) q_n + f_n``, ``f_n = g0 a_n + g1 a_{n+1}``, into fb (L, p, nb).

    q_{n+1} of step n = k L + j lands at fb[j, :, k]; a0, a1 from :func:`_block_inputs`. numpy
    only (scipy.signal's lfilter costs ~0.5 s of import on every CLI call). Time is cut into nb
    blocks of L ~ sqrt(m) samples: the recurrence runs inside all blocks at once (L vectorised
    steps, the forcing of a row made just before its step), then across blocks (nb steps, the
    carry ``exp(sdt L) c + r_end``), and each block adds its carry times ``exp(sdt (j + 1))``.
    Every factor has modulus <= 1: no growth of round-off. A generator: it yields the slabs of
    rows (:func:`_slabs`) as they are finished, so that the caller reads each one while it is
    in cache; fb is complete when it is exhausted.

    The padded steps n >= m are the end of the last block: a step feeds only the later steps of
    its block and, through the block's end, the carries of later blocks, and the last block's
    end is never carried, so the padding changes no real step. The rounded operations are
    those of the time-ordered form ``f = g0 * acc[:-1] + g1 * acc[1:]``, ``fb[j] += lam *
    fb[j - 1]``, ``fb += exp(...) * carry``: numpy's complex multiply and add, operand for
    operand (their bits do not depend on memory layout or broadcasting: measured, see
    docs/performance.md; tests/test_spectrum_bits.py compares with the time-ordered form).
    """
    L, p, nb = fb.shape
    # every operand of a row as a contiguous (p, nb) array: numpy's complex loops are about twice
    # as fast on contiguous operands as on broadcast ones (and give the same bits)
    g0, g1, lam = (np.ascontiguousarray(np.broadcast_to(x[:, None], (p, nb))) for x in (g0, g1, np.exp(sdt)))
    a, tmp = np.empty((p, nb), dtype=complex), np.empty((p, nb), dtype=complex)
    for j in range(L):  # in place: fb[j] becomes the state after step j of every block
        np.copyto(a, a0[j])
        np.multiply(g0, a, out=fb[j])
        np.copyto(a, a1[j])
        np.add(fb[j], np.multiply(g1, a, out=tmp), out=fb[j])
        if j:
            np.add(fb[j], np.multiply(lam, fb[j - 1], out=tmp), out=fb[j])
    carry = np.zeros((nb, p), dtype=complex)
    ends = np.ascontiguousarray(fb[L - 1].T)
    lam_l = np.exp(sdt * L)
    for k in range(1, nb):
        carry[k] = lam_l * carry[k - 1] + ends[k - 1]
    growth = np.exp(np.arange(1, L + 1)[:, None, None] * sdt[None, :, None])  # (L, p, 1)
    carry_t = np.ascontiguousarray(carry.T)[None]  # (1, p, nb)
    for rows in _slabs(L, p, nb):
        np.add(fb[rows], np.multiply(growth[rows], carry_t), out=fb[rows])
        yield rows


def _block_peaks(shape: tuple[int, ...], m: int, slabs: Iterable[slice],
                 values: tuple[Callable[[slice], np.ndarray], ...]) -> list[np.ndarray]:
    """Per period and per ``value``, the largest value over the steps 1..m of a block layout.

    ``value(rows)`` returns a new real array (len(rows), p, nb) >= 0 for those block rows of q
    (read as each slab is finished), zero where q = 0: the padded steps n >= m are set to 0 after
    it, and 0 is also the value of q_0 = 0, so neither changes a maximum (max is exact, so the
    order in which it meets the samples is free).
    """
    L, p, nb = shape
    peaks = [np.zeros((p, max(nb, 1))) for _ in values]
    last = m - (nb - 1) * L  # real steps in the last block, 1..L
    for rows in slabs:
        for value, peak in zip(values, peaks if nb else []):  # nb = 0: one sample, q_0 only
            v = value(rows)
            if rows.stop > last:
                v[max(0, last - rows.start):, :, nb - 1] = 0.0
            np.maximum(peak, v.max(axis=0), out=peak)
    return [peak.max(axis=1) for peak in peaks]


def _abs_u(q: np.ndarray, rows: slice) -> np.ndarray:
    """|Re q| (= |u| / 2) on block rows, as ``np.abs(q.real)`` of the time-ordered q."""
    out: np.ndarray = np.abs(q[rows].real)
    return out


def _abs_acc(q: np.ndarray, s2: np.ndarray, rows: slice) -> np.ndarray:
    """|Re(s^2 q)| (= |u'' + a_g| / 2) on block rows: the same complex multiply ``(s * s) * q``."""
    out: np.ndarray = np.abs((s2 * q[rows]).real)
    return out


def _radius2(q1: np.ndarray, q2: np.ndarray, rows: slice) -> np.ndarray:
    """(Re q1)^2 + (Re q2)^2 (= |u|^2 / 4 of a horizontal pair) on block rows."""
    out: np.ndarray = q1[rows].real**2 + q2[rows].real**2
    return out


def _modal_histories(acc: np.ndarray, omega: np.ndarray, zeta: float,
                     dt: float) -> Iterator[tuple[slice, np.ndarray, np.ndarray, Iterator[slice]]]:
    """Yield groups of periods: (slice, modal coordinates q_1..q_m in the block layout (L, p, nb)
    of :func:`_scan_blocks`, eigenvalues s (p, 1), the slabs that finish q as they are iterated);
    m = acc.size - 1 and q_0 = 0.

    The recurrence ``x_{n+1} = A x_n + B0 a_n + B1 a_{n+1}`` (x = [u, v]) is diagonalised: the
    oscillator's eigenvalues are ``s = -zeta omega +- i omega_d`` with right eigenvectors
    ``[1, s]``; the left eigenvector ``w = [-conj(s), 1] / (2 i omega_d)`` has ``w [1, s] = 1`` and
    ``w [1, conj(s)] = 0``, and ``w A = exp(s dt) w`` (A = expm(M dt) shares M's eigenvectors).
    So ``q = w x`` obeys the first-order recurrence

        q_{n+1} = exp(s dt) q_n + (w B0) a_n + (w B1) a_{n+1},   q_0 = 0 (from rest)

    and ``u = 2 Re q``, ``u' = 2 Re(s q)``, ``u'' + a_g = -(omega^2 u + 2 zeta omega u') = 2 Re(s^2 q)``
    (since ``s^2 + 2 zeta omega s + omega^2 = 0``). The same numbers as the 2 x 2 recurrence, and
    the eigenvectors stay well conditioned for any dt / T (unlike the equivalent direct-form
    second-order filter, whose round-off grows as (omega dt)^-2: 3e-11 at T = 10 s, dt = 0.005 s).
    """
    a, b = nigam_jennings_coefficients(omega, zeta, dt)
    wd = omega * math.sqrt(1.0 - zeta**2)
    s = -zeta * omega + 1j * wd
    w = np.stack([-np.conj(s), np.ones_like(s)], axis=-1) / (2j * wd)[:, None]
    g0 = np.einsum("ni,ni->n", w, b[..., :, 0])
    g1 = np.einsum("ni,ni->n", w, b[..., :, 1])
    L, nb = _block_shape(acc.size - 1)
    a0, a1 = _block_inputs(acc, L, nb)
    group = max(1, _SCAN_SAMPLES // acc.size)
    for lo in range(0, omega.size, group):
        sl = slice(lo, lo + group)
        fb = np.empty((L, s[sl].size, nb), dtype=complex)
        yield sl, fb, s[sl, None], _scan_blocks(s[sl] * dt, g0[sl], g1[sl], a0, a1, fb)


def _check(accel_mps2: np.ndarray, dt: float, damping: float) -> np.ndarray:
    acc = np.ascontiguousarray(np.asarray(accel_mps2, dtype=float).reshape(-1))
    if acc.size == 0 or not np.all(np.isfinite(acc)):
        raise ParameterError("accel_mps2", f"{acc.size} values", "a non-empty finite series")
    if not (isinstance(dt, (int, float)) and math.isfinite(dt) and dt > 0):
        raise ParameterError("dt", dt, "a positive time step in s")
    if not (isinstance(damping, (int, float)) and 0.0 <= damping < 1.0):
        raise ParameterError("damping", damping, "a ratio of critical damping in [0, 1)")
    return acc


def _one_period(accel_mps2: np.ndarray, dt: float, period: float, damping: float) -> tuple[np.ndarray, complex]:
    acc = _check(accel_mps2, dt, damping)
    if not (isinstance(period, (int, float)) and math.isfinite(period) and period > 0):
        raise ParameterError("period", period, "a positive period in s")
    omega = np.array([2.0 * math.pi / period])
    _, fb, s, slabs = next(_modal_histories(acc, omega, float(damping), float(dt)))
    for _ in slabs:  # finish the scan
        pass
    L, p, nb = fb.shape
    q = np.zeros(acc.size, dtype=complex)
    q[1:] = fb[:, 0, :].T.reshape(nb * L)[: acc.size - 1]  # time order: step k L + j at [j, 0, k]
    return q, s[0, 0]


def sdof_response(
    accel_mps2: np.ndarray, dt: float, period: float, damping: float = 0.05
) -> tuple[np.ndarray, np.ndarray]:
    """Relative displacement u [m] and velocity v [m/s] histories of one SDOF from rest.

    accel_mps2 : ground acceleration [m/s^2] every ``dt`` [s]; period [s] > 0; damping [-].
    """
    q, s = _one_period(accel_mps2, dt, period, damping)
    return 2.0 * q.real, 2.0 * (s * q).real


def sdof_absolute_acceleration(
    accel_mps2: np.ndarray, dt: float, period: float, damping: float = 0.05
) -> np.ndarray:
    """Absolute acceleration ``u'' + a_g = -(2 zeta omega u' + omega^2 u)`` [m/s^2] from rest.

    Same samples as the input: ground acceleration [m/s^2] every ``dt`` [s]; period [s] > 0;
    damping [-]. Exact at the samples for input linear between them.
    """
    q, s = _one_period(accel_mps2, dt, period, damping)
    sd: np.ndarray = 2.0 * (s * s * q).real
    return sd


def response_spectrum(
    accel_mps2: np.ndarray,
    dt: float,
    periods: np.ndarray | None = None,
    damping: float = 0.05,
) -> Spectrum:
    """Pseudo- and absolute-acceleration response spectra of a ground-acceleration history.

    accel_mps2 : ground acceleration [m/s^2] sampled every ``dt`` [s]
    periods : [s], >= 0 (T = 0 gives SD = 0 and PSA = SA = PGA); default :func:`default_periods`
    damping : ratio of critical damping [-], 0 <= damping < 1

    Peaks are taken over the samples, where the recurrence is exact (see :class:`Spectrum`).
    """
    acc = _check(accel_mps2, dt, damping)
    periods = default_periods() if periods is None else np.asarray(periods, dtype=float).reshape(-1)
    if periods.size == 0 or not np.all(np.isfinite(periods)) or np.any(periods < 0):
        raise ParameterError("periods", periods.tolist()[:5], "finite periods >= 0 s")
    pga = float(np.max(np.abs(acc)))
    sd = np.zeros(periods.size)
    psa = np.full(periods.size, pga)
    sa = np.full(periods.size, pga)
    pos = np.flatnonzero(periods > 0)
    omega = 2.0 * np.pi / periods[pos]
    m = acc.size - 1
    for sl, fb, s, slabs in _modal_histories(acc, omega, float(damping), float(dt)):
        s2 = np.ascontiguousarray(np.broadcast_to((s * s)[None], (1,) + fb.shape[1:]))  # (1, p, nb)
        u_peak, acc_peak = _block_peaks(fb.shape, m, slabs, (partial(_abs_u, fb), partial(_abs_acc, fb, s2)))
        sd[pos[sl]] = 2.0 * u_peak
        sa[pos[sl]] = 2.0 * acc_peak
    psa[pos] = omega**2 * sd[pos]
    psv = np.where(periods > 0, psa * periods / (2.0 * np.pi), 0.0)
    return Spectrum(periods=periods, sd=sd, psv=psv, psa=psa, damping=float(damping), sa=sa)


def rotd100(
    accel1_mps2: np.ndarray,
    accel2_mps2: np.ndarray,
    dt: float,
    periods: np.ndarray,
    damping: float = 0.05,
) -> np.ndarray:
    """RotD100 pseudo-acceleration [m/s^2] of a horizontal pair (two orthogonal components).

    accel1_mps2, accel2_mps2 : the components [m/s^2], same length, every ``dt`` [s];
    periods [s] > 0; damping [-].

    RotD100 = omega^2 max_t sqrt(u1(t)^2 + u2(t)^2). Proof: the oscillator is linear, so the
    input rotated to angle theta, ``a1 cos theta + a2 sin theta``, has the response
    ``u_theta = u1 cos theta + u2 sin theta = e_theta . u`` with ``u = (u1, u2)``. Then
    ``max_theta max_t |u_theta| = max_t max_theta |e_theta . u(t)| = max_t |u(t)|`` by
    Cauchy-Schwarz, with equality for e_theta along u(t); times omega^2 gives the PSA.
    """
    acc1 = _check(accel1_mps2, dt, damping)
    acc2 = _check(accel2_mps2, dt, damping)
    if acc1.size != acc2.size:
        raise ParameterError("accel2_mps2", f"{acc2.size} samples", f"{acc1.size} samples like the first component")
    periods = np.asarray(periods, dtype=float).reshape(-1)
    if periods.size == 0 or not np.all(np.isfinite(periods)) or np.any(periods <= 0):
        raise ParameterError("periods", periods.tolist()[:5], "finite periods > 0 s")
    omega = 2.0 * np.pi / periods
    out = np.empty(periods.size)
    pairs = zip(_modal_histories(acc1, omega, float(damping), float(dt)),
                _modal_histories(acc2, omega, float(damping), float(dt)))
    for (sl, q1, _, slabs1), (_, q2, _, slabs2) in pairs:
        both = (rows for rows, _ in zip(slabs1, slabs2))  # each slab finished in both components
        (peak,) = _block_peaks(q1.shape, acc1.size - 1, both, (partial(_radius2, q1, q2),))
        out[sl] = 2.0 * np.sqrt(peak)
    psa: np.ndarray = omega**2 * out
    return psa
