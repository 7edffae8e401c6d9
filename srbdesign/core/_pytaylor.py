"""The Taylor machinery of the Python kernel twins: the twin of ``_ckernel_taylor.inc.c``.

The coefficient tables, polynomial evaluation, the safe-step first-root search and its Newton
refinement, the velocity zero of a step, interior peaks, the end of a step (``series_end``) and
the number of Taylor terms, shared by the exact eq (16) path
(:mod:`srbdesign.core._pyharmonic`), end stops, pre-slip friction and vertical ground motion. A
leaf: it imports nothing of srbdesign, so the twins that share it import one way.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from typing import Protocol

import numpy as np
import numpy.typing as npt

HN_MAX = 26  # Taylor terms at most (rho <= 1: 1/22! < 1e-21), as in _ckernel_taylor.inc.c
INV1 = [1.0 / (m + 1) for m in range(2 * HN_MAX + 4)]
KK1 = [float(k * (k - 1)) for k in range(HN_MAX + 4)]
INV2 = [1.0 / ((m + 1) * (m + 2)) for m in range(HN_MAX + 2)]
_sqrt = math.sqrt


def poly_at(g: Sequence[float], n: int, tau: float) -> float:
    y = 0.0
    for k in range(n - 1, -1, -1):
        y = y * tau + g[k]
    return y


def dpoly_at(g: Sequence[float], n: int, tau: float) -> float:
    y = 0.0
    for k in range(n - 1, 0, -1):
        y = y * tau + float(k) * g[k]
    return y


def poly_rows(g: Sequence[float], n: int, tau: npt.NDArray[np.float64]) -> npt.NDArray[np.float64]:
    """``poly_at`` at every element of the array ``tau`` (the same operations, elementwise)."""
    y = np.zeros_like(tau)
    for k in range(n - 1, -1, -1):
        y = y * tau + g[k]
    return y


def curv_bound(g: Sequence[float], n: int, hi: float) -> float:
    """``sum_k>=2 k (k-1) |g_k| hi^(k-2)`` >= max |g''| on [0, hi], by Horner."""
    L = 0.0
    for k in range(n - 1, 1, -1):
        L = L * hi + KK1[k] * abs(g[k])
    return L


def poly_refine(g: Sequence[float], n: int, lo: float, hi: float, glo: float, gv: float, dg: float) -> float:
    """Root of g in [lo, hi] with g(lo) = glo >= 0 >= g(hi) = gv (g'(hi) = dg): safeguarded
    Newton to round-off; where its step leaves the bracket, the bracket's secant, and every other
    time its midpoint."""
    tau, ghi, fallbacks = hi, gv, 0
    for it in range(200):
        if it > 0:
            gv, dg = poly_at(g, n, tau), dpoly_at(g, n, tau)
        if gv == 0.0:
            return tau
        if gv > 0.0:
            lo, glo = tau, gv
        else:
            hi, ghi = tau, gv
        if hi - lo <= 4e-16 * max(abs(hi), 1e-300):
            break
        tn = tau - gv / dg if dg != 0.0 else lo - 1.0
        if not lo < tn < hi:
            tn = lo + (hi - lo) * (glo / (glo - ghi)) if fallbacks % 2 == 0 else lo - 1.0
            fallbacks += 1
            if not lo < tn < hi:
                tn = 0.5 * (lo + hi)
        tau = tn
    return hi


def poly_first_root(g: Sequence[float], n: int, lo: float, hi: float) -> float:
    """First tau in (lo, hi] with g(tau) <= 0, or -1; g(lo) is taken as >= 0.

    From lo = 0 a cheap test first: g0 + g1 tau - sum_k>=2 |g_k| tau^k <= g(tau) is concave, so
    where it is positive at both ends (with a margin for round-off) g has no root at all.
    """
    L = 0.0  # L >= max |g''| on [0, hi], as curv_bound (here beside the tail)
    if lo == 0.0 and g[0] > 0.0:
        tail = 0.0
        for k in range(n - 1, 1, -1):
            ak = abs(g[k])
            tail = tail * hi + ak
            L = L * hi + KK1[k] * ak
        lin, tail_h = g[0] + g[1] * hi, tail * hi * hi
        if lin - tail_h > 1e-14 * (g[0] + abs(g[1]) * hi + tail_h):
            return -1.0
    else:
        L = curv_bound(g, n, hi)
    a, ga, da = lo, max(poly_at(g, n, lo), 0.0), dpoly_at(g, n, lo)
    floor_step = 1e-15 * max(hi, 1e-300)
    for _ in range(100000):
        if L == 0.0:
            if da >= 0.0:
                return -1.0
            r = a - ga / da
            return r if r <= hi else -1.0
        if da >= 0.0:
            s_pos = (da + _sqrt(da * da + 2.0 * L * ga)) / L
        else:
            s_pos = 2.0 * ga / (-da + _sqrt(da * da + 2.0 * L * ga))
        s_mono = -da / L if da < 0.0 else 0.0
        s = max(s_pos, s_mono)
        if s < floor_step:  # steps shrink to round-off: g grazes zero here
            return a if a > lo else lo + floor_step
        b = min(a + s, hi)
        gb = poly_at(g, n, b)
        if gb <= 0.0:
            return poly_refine(g, n, a, b, ga, gb, dpoly_at(g, n, b))
        if b >= hi:
            return -1.0
        a, ga, da = b, gb, dpoly_at(g, n, b)
    return -1.0


def poly_monotone_root(g: Sequence[float], n: int, hi: float) -> float:
    """First root of g on (0, hi] where g is non-increasing (g(0) >= 0): none (-1) where
    g(hi) > 0, else the one root, refined in the bracket [0, hi]."""
    gb = poly_at(g, n, hi)
    if gb > 0.0:
        return -1.0
    return poly_refine(g, n, 0.0, hi, max(g[0], 0.0), gb, dpoly_at(g, n, hi))


def poly_peak(q: Sequence[float], n: int, hi: float, q_end: float, tc: float, peak: float,
              t_peak: float) -> tuple[float, float]:
    """``(peak, t_peak)`` updated with max |q| over the interior extrema of q on (0, hi) where
    one can exceed the peak and both ends (the window test of ``poly_peak``)."""
    L = curv_bound(q, n, hi)
    if n < 3 or not L > 0.0:
        return peak, t_peak
    P = max(peak, max(abs(q[0]), abs(q_end)))
    if _sqrt(2.0 * (P - abs(q[0])) / L) + _sqrt(2.0 * (P - abs(q_end)) / L) >= hi:
        return peak, t_peak
    dq = [float(k + 1) * q[k + 1] for k in range(n - 1)]
    lo = 0.0
    sign = 1.0 if dq[0] >= 0.0 else -1.0
    for _ in range(4 * HN_MAX):
        if not lo < hi:
            break
        g = [sign * c for c in dq]
        r = poly_first_root(g, n - 1, lo, hi)
        if r < 0.0 or r >= hi:
            break
        v = abs(poly_at(q, n, r))
        if v > peak:
            peak, t_peak = v, tc + r
        lo = max(r, lo + 1e-15 * hi)
        sign = -sign
    return peak, t_peak


class Peaks(Protocol):
    """The running peaks :func:`series_end` carries (those of ``_pycommon.Result``)."""

    peak_a: float
    t_peak_a: float
    peak_v: float
    peak_rel_a: float


def series_end(X: Sequence[float], V: Sequence[float], Rl: Sequence[float], Aa: Sequence[float], nx: int,
               tau: float, tc: float, r: Peaks) -> tuple[float, float, float, float]:
    """The end of a Taylor step at tau (``series_end``): ``(xn, vn, r_left, a_left)``, x, x',
    x'' and x'' + f there from their series X (nx terms), V (nx - 1), Rl and Aa (nx - 2); the
    running peaks of |x'' + f| (and its time tc + tau), |x'| and |x''| inside [0, tau] updated
    in r (:func:`poly_peak`, in that order)."""
    xn = poly_at(X, nx, tau)
    vn = poly_at(V, nx - 1, tau)
    r_left = poly_at(Rl, nx - 2, tau)
    a_left = poly_at(Aa, nx - 2, tau)
    r.peak_a, r.t_peak_a = poly_peak(Aa, nx - 2, tau, a_left, tc, r.peak_a, r.t_peak_a)
    r.peak_v = poly_peak(V, nx - 1, tau, vn, tc, r.peak_v, 0.0)[0]
    r.peak_rel_a = poly_peak(Rl, nx - 2, tau, r_left, tc, r.peak_rel_a, 0.0)[0]
    return xn, vn, r_left, a_left


#: rho_n = (2e-17 n!)^(1/n) (to 17 digits, n >= 4), as rho_terms in _ckernel_harmonic.inc.c
RHO_TERMS = (0.0, 0.0, 0.0, 0.0,
              0.00014801656089845705, 0.0011913578981670916, 0.0049324241486609402, 0.013910780714804479,
              0.03078355801572517, 0.05785092887164149, 0.096845468146142934, 0.14891072359220596,
              0.21467455927994268, 0.29435405568156881, 0.38785926282834514, 0.49488236006138392,
              0.61496882354020539, 0.74757170201143553, 0.89209170444118178, 1.0479060512750956,
              1.2143887369312413, 1.3909243797689896, 1.5769173656387399, 1.7717975850014432,
              1.9750237361287328, 2.1860849127779164, 2.4045010020791058)


def taylor_terms(rho: float) -> int:
    """Taylor terms for a step of rho = max(w, W) h: the first n >= 4 with rho < rho_n, that is
    rho^n / n! < 2e-17 (``HN_MAX`` at most); the scan starts at 16 where rho is not below
    rho_15 (as ``taylor_terms``)."""
    n = 4 if rho < RHO_TERMS[15] else 16
    while n < HN_MAX and not rho < RHO_TERMS[n]:
        n += 1
    return n


def product_terms(rho2: float, np_: int) -> int:
    """Terms of a product of two such series (``rho2`` = 2 rho): :func:`taylor_terms`, at most
    ``np_`` (all of them where rho2 is beyond the table)."""
    m = taylor_terms(rho2) if rho2 < RHO_TERMS[HN_MAX - 1] else np_
    return min(m, np_)


def velocity_zero(V: Sequence[float], nx: int, sd: float, h: float) -> float:
    """Velocity zero of a Taylor step: the first root in (0, h] of s x'(tau), x' given by its
    series V[0..nx-2] and s = sd the direction of motion, divided by tau while it starts at zero
    (its leading zero coefficients, at most two, skipped); -1 when there is none (a root at 0
    counts as none)."""
    lead = 0
    while lead < 2 and V[lead] == 0.0:
        lead += 1
    g = [sd * V[k + lead] for k in range(nx - 1 - lead)]
    tau_v = poly_first_root(g, nx - 1 - lead, 0.0, h)
    return -1.0 if tau_v == 0.0 else tau_v
