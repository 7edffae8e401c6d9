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
from collections.abc import Sequence

import numpy as np

from srbdesign.core._pycommon import (
    Bearing,
    Floats,
    Result,
    RowCursor,
    Step,
    event_time,
    fastest_rate,
    restoring,
    run_budget,
    steps_allowed,
)
from srbdesign.core._pykernel import (
    Problem,
    apply_event,
    overshoot_step,
    slip_restart,
    snap,
    stick_end,
)
from srbdesign.core._pypreslip import preslip_motion, preslip_rate, preslip_restart
from srbdesign.core._pystop import stop_motion, stop_rate
from srbdesign.core._pytaylor import (
    INV1,
    INV2,
    poly_at,
    poly_first_root,
    poly_monotone_root,
    poly_peak,
    poly_rows,
    product_terms,
    series_end,
    taylor_terms,
    velocity_zero,
)
from srbdesign.core.excitation import harmonic_substep
from srbdesign.core.kernel_contract import (
    END_BOUNDARY,
    END_NONE,
    END_STOP_EDGE,
    END_VELOCITY_ZERO,
    STATUS_BUDGET,
    STATUS_OK,
    STATUS_STALLED,
    STATUS_STOPPED,
    KernelResult,
)

_TWO_PI = 2.0 * 3.14159265358979323846
_sin, _cos, _sqrt = math.sin, math.cos, math.sqrt


def _harmonic_f(A_g: float, T_g: float, T_0: float, t: float) -> float:
    """Eq (16) at time ``t``."""
    amp = A_g * (t / T_0) if (T_0 > 0.0 and t < T_0) else A_g
    return amp * _sin(_TWO_PI * t / T_g)



class _Rows:
    """The history rows still to be written (``row_cursor``): ``t[j:]`` [s], eq (16) there."""

    __slots__ = ("t", "ag", "n", "j")

    def __init__(self, t: Floats, ag: Floats, n: int) -> None:
        self.t, self.ag, self.n, self.j = t, ag, n, 0

    def emit_rows(self, p: Bearing, r: Result, tn: float, X: Sequence[float] | None, V: Sequence[float] | None, nx: int,
                  x: float, mode: int, zone: int, tc: float) -> None:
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
        xs = poly_rows(X, nx, tau)
        Fr = p.k * xs if zone == 0 else p.F_slope * float(zone)
        vs = poly_rows(V, nx - 1, tau)  # type: ignore[arg-type]  # V is None only with X (returned above)
        if r.on:  # end stop in contact
            Fr = Fr + (p.stop_k * (xs - r.side * p.stop_D) + p.stop_c * vs)
        r.Hx.extend(xs.tolist())
        r.Hv.extend(vs.tolist())
        r.Ha.extend((-(float(mode) * p.F_D + p.c * f + Fr) / p.M + f).tolist())


def _harmonic_coeffs(A_g: float, T_g: float, T_0: float, ti: float, tc: float, n: int) -> list[float]:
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
        sn *= W * INV1[k]
    return F


def _harmonic_stick(p: Bearing, F: Sequence[float], hr: float, te: float, ag_end: float, Fr: float, x: float, tc: float,
                    r: Result, rows: RowCursor) -> Step:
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
        # at the limit within round-off and not passing it (|g(0)| <= tol_H, g'(0) >= 0): the
        # root finder takes g(0) >= 0, and a g(0) of -1 ulp would make it find a breakaway at
        # once that slip_restart refuses, a sub-step of 1 ulp each (a stall at a sine's peak
        # with m A_g = F_D)
        g1[0] = max(g1[0], 0.0)
        g2[0] = max(g2[0], 0.0)
        r1 = poly_first_root(g1, n, 0.0, hr)
        r2 = poly_first_root(g2, n, 0.0, hr)
        if r1 >= 0.0 and (r2 < 0.0 or r1 <= r2):
            tau, snew = r1, -1
        elif r2 >= 0.0:
            tau, snew = r2, 1
    tend = hr if tau < 0.0 else tau
    r.peak_a, r.t_peak_a = poly_peak(F, n, tend, poly_at(F, n, tend), tc, r.peak_a, r.t_peak_a)
    out = stick_end(tau, hr, te, tc, x, ag_end, poly_at(F, n, tau) if tau >= 0.0 else 0.0, snew)
    rows.emit_rows(p, r, min(out[1], te), None, None, 0, x, 0, 0, tc)
    return out


def _harmonic_slip(p: Bearing, w2: float, wr: float, F: Sequence[float], hr: float, te: float, x: float, v: float,
                   mode: int, zone: int, tc: float, r: Result, rows: RowCursor) -> Step:
    """Slip: the Taylor series of the closed-form motion (``wr`` = max(w, W), the rate of its
    terms); returns as :func:`_harmonic_stick`."""
    n = len(F)
    sd = float(mode)
    cm = p.c / p.M
    p0 = -sd * p.F_D / p.M if zone == 0 else (-sd * p.F_D - p.F_slope * float(zone)) / p.M
    X = [x, v] + [0.0] * n
    for k in range(n):
        pk = -cm * F[k] + (p0 if k == 0 else 0.0)
        X[k + 2] = (pk - w2 * X[k]) * INV2[k]
        if k == 0 and v == 0.0 and sd * X[2] < 0.0:
            X[2] = 0.0  # from rest x''(0) cannot oppose the motion (round-off at breakaway)
    nx = n + 2
    V = [float(k + 1) * X[k + 1] for k in range(nx - 1)]
    Rl = [float((k + 1) * (k + 2)) * X[k + 2] for k in range(nx - 2)]
    Aa = [Rl[k] + (F[k] if k < n else 0.0) for k in range(nx - 2)]
    # velocity zero: first root of s x'(tau)
    tau_v = velocity_zero(V, nx, sd, hr)
    tau_b = -1.0
    if zone == 0 or mode == -zone:
        sg = -sd if zone == 0 else float(zone)
        g = [sg * c for c in X]
        g[0] = p.d - sd * X[0] if zone == 0 else float(zone) * X[0] - p.d
        tau_b = poly_monotone_root(g, nx, tau_v if tau_v >= 0.0 else hr)  # monotone up to tau_v
    # end stop: |x| = D_s reached moving out
    tau_s = -1.0
    if p.stop_D > 0.0 and (zone == 0 or mode == zone):
        g = [-sd * c for c in X]
        g[0] = p.stop_D - sd * X[0]
        tau_s = poly_monotone_root(g, nx, tau_v if tau_v >= 0.0 else hr)
    tau, kind = hr, END_NONE
    if tau_b >= 0.0:
        tau, kind = tau_b, END_BOUNDARY
    elif tau_v >= 0.0:
        tau, kind = tau_v, END_VELOCITY_ZERO
    if tau_s >= 0.0 and (kind == END_NONE or tau_s <= tau):
        tau, kind = tau_s, END_STOP_EDGE
    # from here on only [0, tau] counts: the terms that reach round-off there
    if tau < hr:
        n = min(taylor_terms(wr * tau), n)
        nx = n + 2
    # x, x', x'' and x'' + f at tau, and the peaks inside
    xn, vn, r_left, a_left = series_end(X, V, Rl, Aa, nx, tau, tc, r)
    # work of the ground: -c int f x' dtau, a polynomial product integrated exactly, to the
    # degree that reaches round-off (as _ckernel_harmonic.inc.c)
    nv = nx - 1
    mp = product_terms(2.0 * wr * tau, n + nv - 1)
    P = [0.0] * mp
    for i in range(min(n, mp)):
        for j in range(min(nv, mp - i)):
            P[i + j] += F[i] * V[j]
    I = 0.0  # the integral
    for m in range(mp - 1, -1, -1):
        I = I * tau + P[m] * INV1[m]
    I *= tau
    r.W_in -= p.c * I
    r.E_f += p.F_D * abs(xn - x)
    tn = te if kind == END_NONE else event_time(tc, tau, te)
    rows.emit_rows(p, r, min(tn, te), X, V, nx, x, mode, zone, tc)
    return kind, tn, xn, vn, a_left, r_left, 0


def integrate_harmonic(t: np.ndarray, ag: np.ndarray, A_g: float, T_g: float, T_0: float, M: float, c: float,
                       F_D: float, k: float, F_slope: float, d: float, store: bool,
                       rows: tuple[np.ndarray, np.ndarray] | None = None, stop_above: float = 0.0,
                       h_max: float | None = None, stop: tuple[float, float, float] | None = None,
                       k0: float = 0.0, max_steps: int = 0) -> KernelResult:
    """As :func:`srbdesign.core._kernel.integrate_harmonic` (``rows`` default: the knots,
    ``h_max`` :func:`~srbdesign.core.excitation.harmonic_substep`, ``max_steps`` 0: no budget)."""
    p = Problem(float(M), float(c), float(F_D), float(k), float(F_slope), float(d), stop, k0)
    A_g, T_g, T_0 = float(A_g), float(T_g), float(T_0)
    t = np.asarray(t, dtype=np.float64).tolist()
    ag = np.asarray(ag, dtype=np.float64).tolist()
    w = _sqrt(p.k / p.M)
    w2 = w * w
    W = 2.0 * 3.14159265358979323846 / T_g
    h_cap = 1.0 / max(w, W)
    h_max = harmonic_substep(T_g, w) if h_max is None else float(h_max)
    h_max = h_max if 0.0 < h_max < h_cap else h_cap
    r_fast = fastest_rate(p)
    r = Result(t[0], ag[0])
    rows = (t, ag) if rows is None else rows
    row_t = np.asarray(rows[0], dtype=np.float64)
    cursor = _Rows(row_t, np.asarray(rows[1], dtype=np.float64), row_t.size if store else 0)
    if store:
        r.push_row(t[0], 0.0, 0.0, ag[0])
    x = v = 0.0
    mode = zone = 0
    status = STATUS_OK
    n_steps = 0
    tc = t[0]
    for i in range(len(t) - 1):
        ti, tk = t[i], t[i + 1]
        tc = ti
        guard = 0
        guard_max = 100000 + int(min(2.0 * ((tk - ti) / h_max + (tk - ti) * r_fast), 1e15))
        # the running budget only where a stop or pre-slip cuts sub-steps (r_fast > 0), as the
        # record loop: without them the count before the run holds the work
        allowed = guard_max
        if r_fast > 0.0:
            rest = int(min((t[-1] - tk) / h_max * (1.0 - 1e-9), 1e15))
            allowed = steps_allowed(run_budget(max_steps) - rest - n_steps, guard_max)
        while tc < tk:
            guard += 1
            n_steps += 1
            if guard > allowed:
                status = STATUS_STALLED if guard > guard_max else STATUS_BUDGET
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
            F = _harmonic_coeffs(A_g, T_g, T_0, ti, tc, taylor_terms(wr * hr))
            f0, f1 = F[0], F[1]
            Fr = restoring(p, r, x, v, zone)
            if mode == 0 and p.k0 > 0.0:  # pre-slip friction: the elastic regime (_pypreslip)
                restart, mode, zone = preslip_restart(p, f0, f1, Fr, x, v, zone, tc, r)
                if restart:
                    continue
                kind, tn, xn, vn, a_left, r_left, snew = preslip_motion(p, F, wr, hr, te, x, v, zone, tc, r,
                                                                        cursor)
            elif mode == 0:
                kind, tn, xn, vn, a_left, r_left, snew = _harmonic_stick(p, F, hr, te, ag_end, Fr, x, tc, r, cursor)
            else:
                restart, mode, zone = slip_restart(p, f0, f1, Fr, x, v, mode, zone, tc, r)
                if restart:
                    continue
                if mode * v < 0.0:
                    v = 0.0
                    kind, tn, xn, vn, a_left, r_left, snew = overshoot_step(p, f0, Fr, mode, x, tc)
                elif r.side != 0:
                    kind, tn, xn, vn, a_left, r_left, snew = stop_motion(
                        p, F, wr, hr, te, x, v, mode, zone, tc, r, cursor)
                else:
                    kind, tn, xn, vn, a_left, r_left, snew = _harmonic_slip(
                        p, w2 if zone == 0 else 0.0, wr, F, hr, te, x, v, mode, zone, tc, r, cursor)
            # a row at the end of the sub-step at an event, or where the grid has one
            on_row = bool(cursor.j < cursor.n and cursor.t[cursor.j] == min(tn, te))
            cursor.j += on_row
            x, v, tc = snap(p, kind, xn, vn, mode, zone, tn, te, r.side)
            r.note_peak(a_left, r_left, x, v, tc)
            if store and (on_row or kind != END_NONE):
                r.push_row(tc, x, v, a_left)
            if kind != END_NONE:
                mode, zone = apply_event(p, kind, snew, a_left, _harmonic_f(A_g, T_g, T_0, tc), x, v,
                                          mode, zone, tc, r, store)
            if r.stopped(stop_above):
                status = STATUS_STOPPED
                break
        if status != STATUS_OK:
            break
    return r.result(status, x, v, n_steps, mode, zone, tc)
