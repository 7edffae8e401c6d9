"""Vertical ground motion in plain Python: the fallback of ``_ckernel_vertical.inc.c``.

A statement-by-statement port of that file (same functions, same branch order, same
tolerances; the model and the algorithm are described there and in docs/vertical-model.md): gravity
``g_eff(t) = g s(t)``, ``s`` piecewise linear between the samples, scales the restoring force of
eqs (20)-(22) and, with ``normal`` friction, ``F_D``; stick and the sloped range stay closed form,
the arc range (an Airy-type equation) is its Taylor series; the run ends at the first ``s = 0``
(lift-off). The stick/slip bookkeeping is :mod:`srbdesign.core._pykernel`'s, run on the problem
scaled to the instant.
"""

from __future__ import annotations

import dataclasses
import math

import numpy as np

from srbdesign.core._pycommon import event_time as _event_time
from srbdesign.core._pykernel import Problem as _Problem
from srbdesign.core._pykernel import Result as _Result
from srbdesign.core._pykernel import apply_event as _apply_event
from srbdesign.core._pykernel import overshoot_step as _overshoot
from srbdesign.core._pykernel import slip_restart as _slip_restart
from srbdesign.core._pykernel import slope_motion as _slope_motion
from srbdesign.core._pykernel import snap as _snap
from srbdesign.core._pykernel import stick_end as _stick_end
from srbdesign.core._pytaylor import INV1 as _INV1
from srbdesign.core._pytaylor import INV2 as _INV2
from srbdesign.core._pytaylor import KK1 as _KK1
from srbdesign.core._pytaylor import poly_monotone_root as _poly_monotone_root
from srbdesign.core._pytaylor import series_end as _series_end
from srbdesign.core._pytaylor import velocity_zero as _velocity_zero
from srbdesign.core.kernel_contract import (
    END_BOUNDARY,
    END_NONE,
    END_VELOCITY_ZERO,
    STATUS_LIFT_OFF,
    STATUS_OK,
    STATUS_STALLED,
    STATUS_STOPPED,
    KernelResult,
    KernelState,
)

NV_TERMS = 28
#: ``(s0, s1, fd0, fd1)``: s = s0 + s1 tau, F_D(t) = fd0 + fd1 tau over a sub-step (``vsub``)
Gravity = tuple[float, float, float, float]
#: how a sub-step ends: ``(kind, tn, xn, vn, a_left, r_left, snew)``, as in _pykernel
Step = tuple[int, float, float, float, float, float, int]
_INF = math.inf


class _Scaled:
    """``scaled_problem``: the problem at an instant where the gravity ratio is ``sv``."""

    __slots__ = ("M", "c", "F_D", "k", "F_slope", "d", "stop_D", "stop_k", "stop_c", "k0")

    def __init__(self, p: _Problem, sv: float, normal: bool) -> None:
        self.M, self.c, self.d = p.M, p.c, p.d
        self.k0 = p.k0  # pre-slip friction: 0 under a vertical (simulate refuses the pair)
        self.stop_D, self.stop_k, self.stop_c = p.stop_D, p.stop_k, p.stop_c
        self.k = p.k * sv
        self.F_slope = p.F_slope * sv
        self.F_D = p.F_D * sv if normal else p.F_D


def _v_potential(p: _Problem, x: float, zone: int) -> float:
    """V(x) = int_0^x F_r of eqs (20)-(22) at g."""
    if zone == 0:
        return 0.5 * p.k * x * x
    return 0.5 * p.k * p.d * p.d + p.F_slope * (float(zone) * x - p.d)


class _Acc:
    """The vertical run's own output (``srb_vertical``'s out fields; ``W_v`` accumulated only
    where ``energy`` asks for it)."""

    __slots__ = ("W_v", "energy")

    def __init__(self, energy: bool) -> None:
        self.W_v = 0.0
        self.energy = energy


def _vertical_stick(p: _Problem, f0: float, f1: float, hr: float, te: float, ag_end: float, Fr: float, x: float,
                    zone: int, tc: float, g: Gravity, vt: _Acc) -> Step:
    """Stick: x'' = 0 while |H| <= F_D(t), both linear in tau (``vertical_stick``)."""
    s0, s1, fd0, fd1 = g
    Fr1 = (p.k * x if zone == 0 else p.F_slope * float(zone)) * s1
    H0 = p.c * f0 + Fr
    dH = p.c * f1 + Fr1
    g1, d1 = fd0 - H0, fd1 - dH
    g2, d2 = fd0 + H0, fd1 + dH
    tol_H = 1e-12 * (fd0 + abs(p.c * f0) + abs(Fr))
    tau, snew = -1.0, 0
    if g1 < -tol_H:
        tau, snew = 0.0, -1
    elif g2 < -tol_H:
        tau, snew = 0.0, 1
    else:
        r1 = g1 / -d1 if d1 < 0.0 else _INF
        r2 = g2 / -d2 if d2 < 0.0 else _INF
        if r1 <= hr and r1 <= r2:
            tau, snew = max(r1, 0.0), -1
        elif r2 <= hr:
            tau, snew = max(r2, 0.0), 1
    out = _stick_end(tau, hr, te, tc, x, ag_end, f0 + f1 * tau, snew)
    dt = hr if tau < 0.0 else min(tau, hr)
    if vt.energy:
        vt.W_v += s1 * _v_potential(p, x, zone) * dt
    return out


def _vertical_slope(p: _Problem, f0: float, f1: float, hr: float, te: float, x: float, v: float, mode: int,
                    zone: int, tc: float, g: Gravity, r: _Result, vt: _Acc) -> Step:
    """Sloped range, eq (20) with s(t) (``vertical_slope``)."""
    s0, s1, fd0, fd1 = g
    sd, sgd = float(mode), float(zone)
    a0 = (-sd * fd0 - p.c * f0 - p.F_slope * s0 * sgd) / p.M
    a1 = (-sd * fd1 - p.c * f1 - p.F_slope * s1 * sgd) / p.M
    if v == 0.0 and sd * a0 < 0.0:
        a0 = 0.0
    # slope_motion: the event, x, x' there, the peak |x'| and the ground's work (no end stops
    # under a vertical: simulate refuses them, so p.stop_D is 0)
    kind, tau, xn, vn, a_left, r_left = _slope_motion(p, f0, f1, hr, x, v, mode, zone, a0, a1, r)
    t2, dx = tau * tau, xn - x
    Itx = t2 * (0.5 * v + tau * (a0 / 3.0 + tau * a1 / 8.0))
    r.E_f += abs(fd0 * dx + fd1 * Itx)
    Ix = tau * (x + tau * (0.5 * v + tau * (a0 / 6.0 + tau * a1 / 24.0)))
    if vt.energy:
        vt.W_v += s1 * ((0.5 * p.k * p.d * p.d - p.F_slope * p.d) * tau + p.F_slope * sgd * Ix)
    return kind, te if kind == END_NONE else _event_time(tc, tau, te), xn, vn, a_left, r_left, 0


def _square_integral(X: list[float], K: int, m1: int, tau: float) -> float:
    """int_0^tau x(u)^2 du of x = sum_{k<K} X_k u^k without the products of two terms from m1 on
    (``square_integral``)."""
    mp = m1 + K - 1
    P = [0.0] * mp
    for i in range(m1):
        P[2 * i] += X[i] * X[i]
        xi2 = 2.0 * X[i]
        for j in range(i + 1, K):
            P[i + j] += xi2 * X[j]
    total = 0.0
    for m in range(mp - 1, -1, -1):
        total = total * tau + P[m] * _INV1[m]
    return total * tau


def _vertical_series(w2: float, g: Gravity, P0: float, P1: float, sd: float, x: float, v: float, h: float,
                     X: list[float]) -> tuple[bool, int, float, int]:
    """The Taylor coefficients of the arc-range motion into X; ``(ok, nx, reach, m1)``
    (``vertical_series``)."""
    a, b = w2 * g[0], w2 * g[1]
    X[0] = x
    X[1] = v
    X[2] = (P0 - a * x) * _INV2[0]
    if v == 0.0 and sd * X[2] < 0.0:
        X[2] = 0.0
    X[3] = (P1 - a * v - b * x) * _INV2[1]
    hk, B, C, total = 1.0, 0.0, 0.0, 0.0  # hk = h^k
    bt = [0.0] * NV_TERMS  # |X_k| h^k
    for k in range(4):
        bt[k] = abs(X[k]) * hk
        B = max(B, bt[k])
        C = max(C, _KK1[k] * bt[k])
        total += bt[k] if k > 0 else 0.0
        hk *= h
    ah, bh = abs(a) * h * h, abs(b) * h * h * h
    for k in range(4, NV_TERMS):
        X[k] = -(a * X[k - 2] + b * X[k - 3]) * _INV2[k - 2]
        bt[k] = abs(X[k]) * hk
        total += bt[k]
        B = max(B, bt[k])
        C = max(C, _KK1[k] * bt[k])
        if bt[k] <= 1e-17 * B and _KK1[k] * bt[k] <= 1e-17 * C:
            e1 = (ah * bt[k - 1] + bh * bt[k - 2]) * _INV2[k - 1]
            e2 = (ah * bt[k] + bh * bt[k - 1]) * _INV2[k]
            if e1 <= 1e-17 * B and e2 <= 1e-17 * B and _KK1[k + 1] * e1 <= 1e-17 * C and _KK1[k + 2] * e2 <= 1e-17 * C:
                m = k
                while m > 0 and bt[m - 1] <= 3.2e-9 * B:
                    m -= 1
                return True, k + 1, total + e1 + e2 + 1e-17 * B, m
        hk *= h
    return False, NV_TERMS, _INF, NV_TERMS


def _vertical_arc(p: _Problem, f0: float, f1: float, hr_in: float, te: float, x: float, v: float, mode: int,
                  tc: float, g: Gravity, r: _Result, vt: _Acc, w: float, s_max: float) -> Step:
    """Arc range, eqs (21)/(22) with s(t): the Taylor series (``vertical_arc``)."""
    s0, s1, fd0, fd1 = g
    sd, w2 = float(mode), p.k / p.M
    den = w * math.sqrt(2.0 * s_max)
    h_cap = 1.0 / den if den != 0.0 else _INF
    X = [0.0] * (NV_TERMS + 2)
    P0 = (-sd * fd0 - p.c * f0) / p.M
    P1 = (-sd * fd1 - p.c * f1) / p.M
    hr = min(hr_in, h_cap)
    nx, reach, m1 = NV_TERMS, _INF, NV_TERMS
    for _ in range(64):
        ok, n_ok, reach_ok, m1_ok = _vertical_series(w2, g, P0, P1, sd, x, v, hr, X)
        if ok:
            nx, reach, m1 = n_ok, reach_ok, m1_ok
            break
        hr *= 0.5
    V = [float(k + 1) * X[k + 1] for k in range(nx - 1)]
    Rl = [float((k + 1) * (k + 2)) * X[k + 2] for k in range(nx - 2)]
    Aa = list(Rl)
    Aa[0] += f0
    Aa[1] += f1
    # velocity zero: first root of s x'(tau)
    tau_v = _velocity_zero(V, nx, sd, hr)
    tau_b = -1.0
    if sd * X[0] + reach >= p.d * (1.0 - 1e-12):
        gg = [-sd * X[k] for k in range(nx)]
        gg[0] = p.d - sd * X[0]
        tau_b = _poly_monotone_root(gg, nx, tau_v if tau_v >= 0.0 else hr)
    tau, kind = hr, END_NONE
    if tau_b >= 0.0:
        tau, kind = tau_b, END_BOUNDARY
    elif tau_v >= 0.0:
        tau, kind = tau_v, END_VELOCITY_ZERO
    # x, x', x'' and x'' + f at tau, and the peaks inside
    xn, vn, r_left, a_left = _series_end(X, V, Rl, Aa, nx, tau, tc, r)
    Itx = 0.0
    for k in range(nx - 2, -1, -1):
        Itx = Itx * tau + V[k] * _INV1[k + 1]
    Itx = Itx * (tau * tau)
    dx = xn - x
    r.W_in -= p.c * (f0 * dx + f1 * Itx)
    r.E_f += abs(fd0 * dx + fd1 * Itx)
    if vt.energy and s1 != 0.0:
        vt.W_v += s1 * 0.5 * p.k * _square_integral(X, nx - 1, min(m1, nx - 1), tau)
    if kind == END_NONE:
        tn = te if hr >= hr_in else tc + hr
    else:
        tn = _event_time(tc, tau, te)
    return kind, tn, xn, vn, a_left, r_left, 0


def integrate_vertical(t: np.ndarray, ag: np.ndarray, s: np.ndarray, normal: bool, M: float, c: float, F_D: float,
                       k: float, F_slope: float, d: float, store: bool, stop_above: float = 0.0,
                       start: KernelState | None = None, energy: bool = True) -> KernelResult:
    """As :func:`srbdesign.core._kernel.integrate_vertical`."""
    p = _Problem(float(M), float(c), float(F_D), float(k), float(F_slope), float(d))
    normal = bool(normal)
    t = np.asarray(t, dtype=np.float64).tolist()
    ag = np.asarray(ag, dtype=np.float64).tolist()
    S = np.asarray(s, dtype=np.float64).tolist()
    w = math.sqrt(p.k / p.M)
    r = _Result(t[0], ag[0])
    vt = _Acc(energy)
    x = v = 0.0
    mode = zone = 0
    if start is not None:
        x, v, mode, zone = float(start.x), float(start.v), int(start.mode), int(start.zone)
    if store:
        r.push_row(t[0], x, v, ag[0])
    status = STATUS_OK
    n_steps = 0
    t_lift, s_end, tc = math.nan, S[0], t[0]
    n = len(t) - 1
    if not S[0] > 0.0:
        status, t_lift, n = STATUS_LIFT_OFF, t[0], 0
    for i in range(n):
        ti, te, agi, ag_end = t[i], t[i + 1], ag[i], ag[i + 1]
        f1 = (ag_end - agi) / (te - ti)
        s1 = (S[i + 1] - S[i]) / (te - ti)
        lift = not S[i + 1] > 0.0
        if lift:
            te = ti + (te - ti) * (S[i] / (S[i] - S[i + 1]))
            ag_end = agi + f1 * (te - ti)
        s_max = max(S[i], 0.0 if lift else S[i + 1])
        tc = ti
        guard = 0
        while tc < te:
            guard += 1
            n_steps += 1
            if guard > 100000:
                status = STATUS_STALLED
                break
            hr = te - tc
            f0 = agi + f1 * (tc - ti)
            s0 = S[i] + s1 * (tc - ti)
            g = (s0, s1, p.F_D * s0 if normal else p.F_D, p.F_D * s1 if normal else 0.0)
            Fr = (p.k * s0) * x if zone == 0 else (p.F_slope * s0) * float(zone)  # _restoring, scaled to tc
            if mode == 0:
                kind, tn, xn, vn, a_left, r_left, snew = _vertical_stick(p, f0, f1, hr, te, ag_end, Fr, x, zone,
                                                                         tc, g, vt)
            else:
                Fr1 = (p.k * x if zone == 0 else p.F_slope * float(zone)) * s1
                f1r = f1 + (float(mode) * g[3] + Fr1) / p.c
                ps = _Scaled(p, s0, normal)
                restart, mode, zone = _slip_restart(ps, f0, f1r, Fr, x, v, mode, zone, tc, r)
                if restart:
                    continue
                if mode * v < 0.0:
                    v = 0.0
                    kind, tn, xn, vn, a_left, r_left, snew = _overshoot(ps, f0, Fr, mode, x, tc)
                elif zone == 0:
                    kind, tn, xn, vn, a_left, r_left, snew = _vertical_arc(p, f0, f1, hr, te, x, v, mode, tc, g, r,
                                                                           vt, w, s_max)
                else:
                    kind, tn, xn, vn, a_left, r_left, snew = _vertical_slope(p, f0, f1, hr, te, x, v, mode, zone,
                                                                             tc, g, r, vt)
            x, v, tc = _snap(p, kind, xn, vn, mode, zone, tn, te)
            r.note_peak(a_left, r_left, x, v, tc)
            if store:
                r.push_row(tc, x, v, a_left)
            if kind != END_NONE:
                pe = _Scaled(p, S[i] + s1 * (tc - ti), normal)
                mode, zone = _apply_event(pe, kind, snew, a_left, agi + f1 * (tc - ti), x, v, mode, zone,
                                          tc, r, store)
            if r.stopped(stop_above):
                status = STATUS_STOPPED
                break
        s_end = 0.0 if (lift and tc >= te) else S[i] + s1 * (tc - ti)
        if lift and status == STATUS_OK:
            status, t_lift = STATUS_LIFT_OFF, te
        if status != STATUS_OK:
            break
    res = r.result(status, x, v, n_steps, mode, zone, tc)
    return dataclasses.replace(res, t_lift_off=None if math.isnan(t_lift) else t_lift, vertical_work=vt.W_v if energy else None,
                               s_end=s_end, t_end=tc)
