"""Exact eq (16) forcing in plain Python: the fallback of ``_ckernel_harmonic.inc.c``.

A statement-by-statement port of that file (same functions, same branch order, same
tolerances; the algorithm is described there): within one regime the closed-form motion under
``A(t) sin(2 pi t / T_g)`` is evaluated by its Taylor series on sub-steps of at most
``min(h_max, 1 / max(w, 2 pi / T_g))`` from the start or the last event, events are first roots
found by safe steps from a bound on the second derivative (``|x| = d`` as the one root of a
monotone function) and refined to round-off. The stick/slip bookkeeping is
:mod:`srbdesign.core._pykernel`'s.
"""

from __future__ import annotations

import math

import numpy as np

from srbdesign.core._pykernel import (
    _apply_event,
    _event_time,
    _overshoot,
    _Problem,
    _restoring,
    _Result,
    _slip_restart,
    _snap,
    _stick_end,
)
from srbdesign.core.excitation import harmonic_substep
from srbdesign.core.kernel_contract import (
    END_BOUNDARY,
    END_NONE,
    END_STOP_EDGE,
    END_VELOCITY_ZERO,
    STATUS_OK,
    STATUS_STALLED,
    STATUS_STOPPED,
    KernelResult,
)

HN_MAX = 26
_TWO_PI = 2.0 * 3.14159265358979323846
_INV1 = [1.0 / (m + 1) for m in range(2 * HN_MAX + 4)]
_KK1 = [float(k * (k - 1)) for k in range(HN_MAX + 4)]
_INV2 = [1.0 / ((m + 1) * (m + 2)) for m in range(HN_MAX + 2)]
_sin, _cos, _sqrt = math.sin, math.cos, math.sqrt


def _harmonic_f(A_g, T_g, T_0, t):
    """Eq (16) at time ``t``."""
    amp = A_g * (t / T_0) if (T_0 > 0.0 and t < T_0) else A_g
    return amp * _sin(_TWO_PI * t / T_g)


def _poly_at(g, n, tau):
    y = 0.0
    for k in range(n - 1, -1, -1):
        y = y * tau + g[k]
    return y


def _dpoly_at(g, n, tau):
    y = 0.0
    for k in range(n - 1, 0, -1):
        y = y * tau + float(k) * g[k]
    return y


def _poly_rows(g, n, tau):
    """``_poly_at`` at every element of the array ``tau`` (the same operations, elementwise)."""
    y = np.zeros_like(tau)
    for k in range(n - 1, -1, -1):
        y = y * tau + g[k]
    return y


class _Rows:
    """The history rows still to be written (``row_cursor``): ``t[j:]`` [s], eq (16) there."""

    __slots__ = ("t", "ag", "n", "j")

    def __init__(self, t, ag, n):
        self.t, self.ag, self.n, self.j = t, ag, n, 0

    def emit(self, p, r, tn, X, V, nx, x, mode, zone, tc):
        """The rows strictly inside (tc, tn), as ``emit_rows``: x and x' from the sub-step's
        polynomials at ``t - tc``, x'' + f from eq (10), or at rest at ``x`` when X is None."""
        j0 = j = self.j
        t = self.t
        while j0 < self.n and t[j0] <= tc:
            j0 += 1
        j = j0
        while j < self.n and t[j] < tn:
            j += 1
        self.j = j
        if j0 == j:
            return
        f = self.ag[j0:j]
        r.Ht.extend(t[j0:j].tolist())
        if X is None:
            r.Hx.extend([x] * (j - j0))
            r.Hv.extend([0.0] * (j - j0))
            r.Ha.extend(f.tolist())
            return
        tau = t[j0:j] - tc
        xs = _poly_rows(X, nx, tau)
        Fr = p.k * xs if zone == 0 else p.F_slope * float(zone)
        vs = _poly_rows(V, nx - 1, tau)
        if r.on:  # end stop in contact
            Fr = Fr + (p.stop_k * (xs - r.side * p.stop_D) + p.stop_c * vs)
        r.Hx.extend(xs.tolist())
        r.Hv.extend(vs.tolist())
        r.Ha.extend((-(float(mode) * p.F_D + p.c * f + Fr) / p.M + f).tolist())


def _curv_bound(g, n, hi):
    """``sum_k>=2 k (k-1) |g_k| hi^(k-2)`` >= max |g''| on [0, hi], by Horner."""
    L = 0.0
    for k in range(n - 1, 1, -1):
        L = L * hi + _KK1[k] * abs(g[k])
    return L


def _poly_refine(g, n, lo, hi, glo, gv, dg):
    """Root of g in [lo, hi] with g(lo) = glo >= 0 >= g(hi) = gv (g'(hi) = dg): safeguarded
    Newton to round-off; where its step leaves the bracket, the bracket's secant, and every other
    time its midpoint."""
    tau, ghi, fallbacks = hi, gv, 0
    for it in range(200):
        if it > 0:
            gv, dg = _poly_at(g, n, tau), _dpoly_at(g, n, tau)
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


def _poly_first_root(g, n, lo, hi):
    """First tau in (lo, hi] with g(tau) <= 0, or -1; g(lo) is taken as >= 0.

    From lo = 0 a cheap test first: g0 + g1 tau - sum_k>=2 |g_k| tau^k <= g(tau) is concave, so
    where it is positive at both ends (with a margin for round-off) g has no root at all.
    """
    L = 0.0  # L >= max |g''| on [0, hi], as _curv_bound (here beside the tail)
    if lo == 0.0 and g[0] > 0.0:
        tail = 0.0
        for k in range(n - 1, 1, -1):
            ak = abs(g[k])
            tail = tail * hi + ak
            L = L * hi + _KK1[k] * ak
        lin, tail_h = g[0] + g[1] * hi, tail * hi * hi
        if lin - tail_h > 1e-14 * (g[0] + abs(g[1]) * hi + tail_h):
            return -1.0
    else:
        L = _curv_bound(g, n, hi)
    a, ga, da = lo, max(_poly_at(g, n, lo), 0.0), _dpoly_at(g, n, lo)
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
        gb = _poly_at(g, n, b)
        if gb <= 0.0:
            return _poly_refine(g, n, a, b, ga, gb, _dpoly_at(g, n, b))
        if b >= hi:
            return -1.0
        a, ga, da = b, gb, _dpoly_at(g, n, b)
    return -1.0


def _poly_monotone_root(g, n, hi):
    """First root of g on (0, hi] where g is non-increasing (g(0) >= 0): none (-1) where
    g(hi) > 0, else the one root, refined in the bracket [0, hi]."""
    gb = _poly_at(g, n, hi)
    if gb > 0.0:
        return -1.0
    return _poly_refine(g, n, 0.0, hi, max(g[0], 0.0), gb, _dpoly_at(g, n, hi))


def _poly_peak(q, n, hi, q_end, tc, peak, t_peak):
    """``(peak, t_peak)`` updated with max |q| over the interior extrema of q on (0, hi) where
    one can exceed the peak and both ends (the window test of ``poly_peak``)."""
    L = _curv_bound(q, n, hi)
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
        r = _poly_first_root(g, n - 1, lo, hi)
        if r < 0.0 or r >= hi:
            break
        v = abs(_poly_at(q, n, r))
        if v > peak:
            peak, t_peak = v, tc + r
        lo = max(r, lo + 1e-15 * hi)
        sign = -sign
    return peak, t_peak


#: rho_n = (2e-17 n!)^(1/n) (to 17 digits, n >= 4), as rho_terms in _ckernel_harmonic.inc.c
_RHO_TERMS = (0.0, 0.0, 0.0, 0.0,
              0.00014801656089845705, 0.0011913578981670916, 0.0049324241486609402, 0.013910780714804479,
              0.03078355801572517, 0.05785092887164149, 0.096845468146142934, 0.14891072359220596,
              0.21467455927994268, 0.29435405568156881, 0.38785926282834514, 0.49488236006138392,
              0.61496882354020539, 0.74757170201143553, 0.89209170444118178, 1.0479060512750956,
              1.2143887369312413, 1.3909243797689896, 1.5769173656387399, 1.7717975850014432,
              1.9750237361287328, 2.1860849127779164, 2.4045010020791058)


def _taylor_terms(rho):
    """Taylor terms for a step of rho = max(w, W) h: the first n >= 4 with rho < rho_n, that is
    rho^n / n! < 2e-17 (``HN_MAX`` at most); the scan starts at 16 where rho is not below
    rho_15 (as ``taylor_terms``)."""
    n = 4 if rho < _RHO_TERMS[15] else 16
    while n < HN_MAX and not rho < _RHO_TERMS[n]:
        n += 1
    return n


def _product_terms(rho2, np_):
    """Terms of a product of two such series (``rho2`` = 2 rho): :func:`_taylor_terms`, at most
    ``np_`` (all of them where rho2 is beyond the table)."""
    m = _taylor_terms(rho2) if rho2 < _RHO_TERMS[HN_MAX - 1] else np_
    return min(m, np_)


def _harmonic_coeffs(A_g, T_g, T_0, ti, tc, n):
    """The first ``n`` Taylor coefficients of eq (16) about ``tc`` (``ti``: the knot before)."""
    W = _TWO_PI / T_g
    ramp = T_0 > 0.0 and ti < T_0
    beta = A_g / T_0 if ramp else 0.0
    base = beta * tc if ramp else A_g
    ph = W * tc
    S, C = _sin(ph), _cos(ph)
    cyc = (S, C, -S, -C)
    F = []
    sprev, sn = 0.0, 1.0
    for k in range(n):
        sk = sn * cyc[k & 3]
        F.append(base * sk + beta * sprev)
        sprev = sk
        sn *= W * _INV1[k]
    return F


def _harmonic_stick(p, F, hr, te, ag_end, Fr, x, tc, r, rows):
    """Stick under the sinusoidal holding force; returns ``(kind, tn, xn, vn, a_left, r_left, snew)``."""
    n = len(F)
    g1 = [-p.c * f for f in F]
    g2 = [p.c * f for f in F]
    H0 = p.c * F[0] + Fr
    g1[0] = p.F_D - H0
    g2[0] = p.F_D + H0
    tol_H = 1e-12 * (p.F_D + abs(p.c * F[0]) + abs(Fr))
    tau, snew = -1.0, 0
    if g1[0] < -tol_H or (g1[0] <= tol_H and g1[1] < 0.0):
        tau, snew = 0.0, -1
    elif g2[0] < -tol_H or (g2[0] <= tol_H and g2[1] < 0.0):
        tau, snew = 0.0, 1
    else:
        r1 = _poly_first_root(g1, n, 0.0, hr)
        r2 = _poly_first_root(g2, n, 0.0, hr)
        if r1 >= 0.0 and (r2 < 0.0 or r1 <= r2):
            tau, snew = r1, -1
        elif r2 >= 0.0:
            tau, snew = r2, 1
    tend = hr if tau < 0.0 else tau
    r.peak_a, r.t_peak_a = _poly_peak(F, n, tend, _poly_at(F, n, tend), tc, r.peak_a, r.t_peak_a)
    out = _stick_end(tau, hr, te, tc, x, ag_end, _poly_at(F, n, tau) if tau >= 0.0 else 0.0, snew)
    rows.emit(p, r, min(out[1], te), None, None, 0, x, 0, 0, tc)
    return out


def _harmonic_slip(p, w2, wr, F, hr, te, x, v, mode, zone, tc, r, rows):
    """Slip: the Taylor series of the closed-form motion (``wr`` = max(w, W), the rate of its
    terms); returns as :func:`_harmonic_stick`."""
    n = len(F)
    sd = float(mode)
    cm = p.c / p.M
    p0 = -sd * p.F_D / p.M if zone == 0 else (-sd * p.F_D - p.F_slope * float(zone)) / p.M
    X = [x, v] + [0.0] * n
    for k in range(n):
        pk = -cm * F[k] + (p0 if k == 0 else 0.0)
        X[k + 2] = (pk - w2 * X[k]) * _INV2[k]
        if k == 0 and v == 0.0 and sd * X[2] < 0.0:
            X[2] = 0.0  # from rest x''(0) cannot oppose the motion (round-off at breakaway)
    nx = n + 2
    V = [float(k + 1) * X[k + 1] for k in range(nx - 1)]
    Rl = [float((k + 1) * (k + 2)) * X[k + 2] for k in range(nx - 2)]
    Aa = [Rl[k] + (F[k] if k < n else 0.0) for k in range(nx - 2)]
    # velocity zero: first root of s x'(tau) (divided by tau while it starts at zero)
    lead = 0
    while lead < 2 and V[lead] == 0.0:
        lead += 1
    g = [sd * V[k + lead] for k in range(nx - 1 - lead)]
    tau_v = _poly_first_root(g, nx - 1 - lead, 0.0, hr)
    if tau_v == 0.0:
        tau_v = -1.0
    tau_b = -1.0
    if zone == 0 or mode == -zone:
        sg = -sd if zone == 0 else float(zone)
        g = [sg * c for c in X]
        g[0] = p.d - sd * X[0] if zone == 0 else float(zone) * X[0] - p.d
        tau_b = _poly_monotone_root(g, nx, tau_v if tau_v >= 0.0 else hr)  # monotone up to tau_v
    # end stop: |x| = D_s reached moving out
    tau_s = -1.0
    if p.stop_D > 0.0 and (zone == 0 or mode == zone):
        g = [-sd * c for c in X]
        g[0] = p.stop_D - sd * X[0]
        tau_s = _poly_monotone_root(g, nx, tau_v if tau_v >= 0.0 else hr)
    tau, kind = hr, END_NONE
    if tau_b >= 0.0:
        tau, kind = tau_b, END_BOUNDARY
    elif tau_v >= 0.0:
        tau, kind = tau_v, END_VELOCITY_ZERO
    if tau_s >= 0.0 and (kind == END_NONE or tau_s <= tau):
        tau, kind = tau_s, END_STOP_EDGE
    # from here on only [0, tau] counts: the terms that reach round-off there
    if tau < hr:
        n = min(_taylor_terms(wr * tau), n)
        nx = n + 2
    xn = _poly_at(X, nx, tau)
    vn = _poly_at(V, nx - 1, tau)
    r_left = _poly_at(Rl, nx - 2, tau)
    a_left = _poly_at(Aa, nx - 2, tau)
    r.peak_a, r.t_peak_a = _poly_peak(Aa, nx - 2, tau, a_left, tc, r.peak_a, r.t_peak_a)
    r.peak_v = _poly_peak(V, nx - 1, tau, vn, tc, r.peak_v, 0.0)[0]
    r.peak_rel_a = _poly_peak(Rl, nx - 2, tau, r_left, tc, r.peak_rel_a, 0.0)[0]
    # work of the ground: -c int f x' dtau, a polynomial product integrated exactly, to the
    # degree that reaches round-off (as _ckernel_harmonic.inc.c)
    nv = nx - 1
    mp = _product_terms(2.0 * wr * tau, n + nv - 1)
    P = [0.0] * mp
    for i in range(min(n, mp)):
        for j in range(min(nv, mp - i)):
            P[i + j] += F[i] * V[j]
    I = 0.0  # the integral
    for m in range(mp - 1, -1, -1):
        I = I * tau + P[m] * _INV1[m]
    I *= tau
    r.W_in -= p.c * I
    r.E_f += p.F_D * abs(xn - x)
    tn = te if kind == END_NONE else _event_time(tc, tau, te)
    rows.emit(p, r, min(tn, te), X, V, nx, x, mode, zone, tc)
    return kind, tn, xn, vn, a_left, r_left, 0


def integrate_harmonic(t, ag, A_g, T_g, T_0, M, c, F_D, k, F_slope, d, store, rows=None,
                       stop_above=0.0, h_max=None, stop=None, k0=0.0) -> KernelResult:
    """As :func:`srbdesign.core._kernel.integrate_harmonic` (``rows`` default: the knots,
    ``h_max`` :func:`~srbdesign.core.excitation.harmonic_substep`)."""
    p = _Problem(float(M), float(c), float(F_D), float(k), float(F_slope), float(d), stop, k0)
    if p.stop_D > 0.0:
        from srbdesign.core._pystop import stop_motion, stop_rate
    if p.k0 > 0.0:
        from srbdesign.core._pypreslip import preslip_motion, preslip_rate, preslip_restart
    A_g, T_g, T_0 = float(A_g), float(T_g), float(T_0)
    t = np.asarray(t, dtype=np.float64).tolist()
    ag = np.asarray(ag, dtype=np.float64).tolist()
    w = _sqrt(p.k / p.M)
    w2 = w * w
    W = 2.0 * 3.14159265358979323846 / T_g
    h_cap = 1.0 / max(w, W)
    h_max = harmonic_substep(T_g, w) if h_max is None else float(h_max)
    h_max = h_max if 0.0 < h_max < h_cap else h_cap
    r = _Result(t[0], ag[0])
    rows = (t, ag) if rows is None else rows
    row_t = np.asarray(rows[0], dtype=np.float64)
    cursor = _Rows(row_t, np.asarray(rows[1], dtype=np.float64), row_t.size if store else 0)
    if store:
        r.push_row(t[0], 0.0, 0.0, ag[0])
    x = v = 0.0
    mode = zone = 0
    status = STATUS_OK
    n_steps = 0
    for i in range(len(t) - 1):
        ti, tk = t[i], t[i + 1]
        tc = ti
        guard = 0
        guard_max = 100000 + int(min(2.0 * ((tk - ti) / h_max), 1e15))
        while tc < tk:
            guard += 1
            n_steps += 1
            if guard > guard_max:
                status = STATUS_STALLED
                break
            # f at a sub-step end only serves a stick step that ends there
            if tk - tc > h_max:
                te = tc + h_max
                ag_end = _harmonic_f(A_g, T_g, T_0, te) if mode == 0 else 0.0
            else:
                te, ag_end = tk, ag[i + 1]
            hr = te - tc
            wr = max(w if (mode != 0 and zone == 0) else 0.0, W)
            if r.side != 0 and mode != 0:  # end stop: the contact's rate as well
                wr = max(wr, stop_rate(p, zone, r))
            if p.k0 > 0.0 and mode == 0:  # pre-slip friction: the elastic regime's rate as well
                wr = max(wr, preslip_rate(p, zone))
            F = _harmonic_coeffs(A_g, T_g, T_0, ti, tc, _taylor_terms(wr * hr))
            f0, f1 = F[0], F[1]
            Fr = _restoring(p, r, x, v, zone)
            if mode == 0 and p.k0 > 0.0:  # pre-slip friction: the elastic regime (_pypreslip)
                restart, mode, zone = preslip_restart(p, f0, f1, Fr, x, v, zone, tc, r)
                if restart:
                    continue
                kind, tn, xn, vn, a_left, r_left, snew = preslip_motion(p, F, wr, hr, te, x, v, zone, tc, r,
                                                                        cursor)
            elif mode == 0:
                kind, tn, xn, vn, a_left, r_left, snew = _harmonic_stick(p, F, hr, te, ag_end, Fr, x, tc, r, cursor)
            else:
                restart, mode, zone = _slip_restart(p, f0, f1, Fr, x, v, mode, zone, tc, r)
                if restart:
                    continue
                if mode * v < 0.0:
                    v = 0.0
                    kind, tn, xn, vn, a_left, r_left, snew = _overshoot(p, f0, Fr, mode, x, tc)
                elif r.side != 0:
                    kind, tn, xn, vn, a_left, r_left, snew = stop_motion(
                        p, F, wr, hr, te, x, v, mode, zone, tc, r, cursor)
                else:
                    kind, tn, xn, vn, a_left, r_left, snew = _harmonic_slip(
                        p, w2 if zone == 0 else 0.0, wr, F, hr, te, x, v, mode, zone, tc, r, cursor)
            # a row at the end of the sub-step at an event, or where the grid has one
            on_row = bool(cursor.j < cursor.n and cursor.t[cursor.j] == min(tn, te))
            cursor.j += on_row
            x, v, tc = _snap(p, kind, xn, vn, mode, zone, tn, te, r.side)
            r.note_peak(a_left, r_left, x, v, tc)
            if store and (on_row or kind != END_NONE):
                r.push_row(tc, x, v, a_left)
            if kind != END_NONE:
                mode, zone = _apply_event(p, kind, snew, a_left, _harmonic_f(A_g, T_g, T_0, tc), x, v,
                                          mode, zone, tc, r, store)
            if r.stopped(stop_above):
                status = STATUS_STOPPED
                break
        if status != STATUS_OK:
            break
    return r.result(status, x, v, n_steps, mode, zone)
