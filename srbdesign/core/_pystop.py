"""End stops in plain Python: the fallback of ``_ckernel_stop.inc.c``.

A statement-by-statement port of that file (same functions, same branch order, same
tolerances; the model and the algorithm are described there and in docs/end-stops.md): in the
stop zone the motion is the Taylor series of the closed-form damped-oscillator solution, its
events first roots of polynomials refined to round-off. The contact state (``state.stop`` and
``state.stop_on`` in C) is kept on the result object as ``side`` and ``on``.
"""

from __future__ import annotations

import math
from collections.abc import Sequence

from srbdesign.core._pycommon import Bearing, Result, RowCursor, Step, event_time
from srbdesign.core._pytaylor import (
    INV1,
    INV2,
    poly_at,
    poly_first_root,
    poly_monotone_root,
    poly_peak,
    series_end,
    taylor_terms,
    velocity_zero,
)
from srbdesign.core.kernel_contract import (
    END_BOUNDARY,
    END_NONE,
    END_STOP_EDGE,
    END_STOP_FORCE,
    END_VELOCITY_ZERO,
    EV_STOP_IMPACT,
    EV_STOP_RECONTACT,
    EV_STOP_RELEASE,
)

_sqrt = math.sqrt


def stop_event(p: Bearing, kind: int, x: float, v: float, mode: int, r: Result) -> int:
    """The contact state after an END_STOP_EDGE / END_STOP_FORCE event (``stop_event``);
    returns the event to log (0: none)."""
    if kind == END_STOP_EDGE:
        if r.side == 0:  # arrival at |x| = D_s: an impact
            r.side, r.on = mode, 1
            r.n_impacts += 1
            if abs(v) > r.peak_v_impact:
                r.peak_v_impact = abs(v)
            return EV_STOP_IMPACT
        was_on = r.on  # back at |x| = D_s: the stop zone is left
        r.side, r.on = 0, 0
        return EV_STOP_RELEASE if was_on else 0
    if r.on:  # F_s falls to zero beyond D_s: released
        r.on = 0
        return EV_STOP_RELEASE
    r.on = 1  # k_s delta + c_s delta' rises through zero beyond D_s
    return EV_STOP_RECONTACT


def product_integral(A: Sequence[float], na: int, B: Sequence[float], nb: int, tau: float) -> float:
    """int_0^tau A B du of two polynomials (``product_integral``)."""
    mp = na + nb - 1
    P = [0.0] * mp
    for i in range(na):
        for j in range(nb):
            P[i + j] += A[i] * B[j]
    total = 0.0
    for m in range(mp - 1, -1, -1):
        total = total * tau + P[m] * INV1[m]
    return total * tau


def _starts_negative(g0: float, g1: float, tol0: float, tol1: float) -> bool:
    return g0 < -tol0 or (g0 <= tol0 and g1 < -tol1)


def stop_slip(p: Bearing, f0: float, f1: float, hr: float, te: float, x: float, v: float, mode: int, zone: int,
              tc: float, r: Result) -> Step:
    """The record kernel's stop step, f = f0 + f1 tau (``stop_slip``)."""
    return stop_motion(p, (f0, f1), 0.0, hr, te, x, v, mode, zone, tc, r, None)


def stop_rate(p: Bearing, zone: int, r: Result) -> float:
    """Max |root| of M l^2 + c_s l + k + k_s in the stop zone (``stop_rate``)."""
    ks = p.stop_k if r.on else 0.0
    cs = p.stop_c if r.on else 0.0
    Km = ((p.k if zone == 0 else 0.0) + ks) / p.M
    Cm = cs / p.M
    disc = 0.25 * Cm * Cm - Km
    return 0.5 * Cm + _sqrt(disc) if disc > 0.0 else _sqrt(Km)


def stop_motion(p: Bearing, F: Sequence[float], wr: float, hr: float, te: float, x: float, v: float, mode: int,
                zone: int, tc: float, r: Result, rows: RowCursor | None) -> Step:
    """Slip in the stop zone under f = sum_k F[k] tau^k (``stop_motion``; ``wr`` the rate of the
    forcing's terms, ``rows`` the harmonic path's history cursor or None); returns ``(kind, tn,
    xn, vn, a_left, r_left, snew)`` as the other steps of :mod:`srbdesign.core._pykernel`."""
    nf = len(F)
    sd, sg = float(mode), float(r.side)
    on = r.on != 0
    ks = p.stop_k if on else 0.0
    cs = p.stop_c if on else 0.0
    Km = ((p.k if zone == 0 else 0.0) + ks) / p.M
    Cm = cs / p.M
    p0 = (-sd * p.F_D - (0.0 if zone == 0 else p.F_slope * float(zone)) + ks * sg * p.stop_D) / p.M
    cm = p.c / p.M
    disc = 0.25 * Cm * Cm - Km
    lam = 0.5 * Cm + _sqrt(disc) if disc > 0.0 else _sqrt(Km)
    he = 1.0 / lam if (lam > 0.0 and 1.0 / lam < hr) else hr
    n = taylor_terms(max(lam, wr) * he)
    nx = n + 2
    X = [x, v] + [0.0] * n
    for k in range(n):
        pk = -cm * F[k] if k < nf else 0.0
        if k == 0:
            pk += p0
        X[k + 2] = ((pk - Cm * float(k + 1) * X[k + 1]) - Km * X[k]) * INV2[k]
        if k == 0 and v == 0.0 and sd * X[2] < 0.0:
            X[2] = 0.0  # from rest x''(0) cannot oppose the motion (round-off at breakaway)
    V = [float(k + 1) * X[k + 1] for k in range(nx - 1)] + [0.0]
    Rl = [float((k + 1) * (k + 2)) * X[k + 2] for k in range(nx - 2)]
    Aa = [Rl[k] + (F[k] if k < nf else 0.0) for k in range(nx - 2)]
    Ff = [p.stop_k * X[k] + p.stop_c * V[k] for k in range(nx)]
    Ff[0] = p.stop_k * (X[0] - sg * p.stop_D) + p.stop_c * V[0]
    # its round-off: relative, and k_s times a few ulps of x (delta = |x| - D_s is a difference)
    tol_F = (1e-12 * (abs(p.stop_k * (X[0] - sg * p.stop_D)) + abs(p.stop_c * V[0]))
             + 1e-15 * p.stop_k * (abs(X[0]) + p.stop_D))
    tol_F1 = 1e-12 * (abs(p.stop_k * V[0]) + abs(p.stop_c * Rl[0]))  # of its slope
    # velocity zero: first root of s x'(tau)
    tau_v = velocity_zero(V, nx, sd, he)
    hb = tau_v if tau_v >= 0.0 else he
    # back at |x| = D_s
    tau_e = -1.0
    if mode == -r.side:
        g = [sg * c for c in X]
        g[0] = sg * X[0] - p.stop_D
        tau_e = 0.0 if g[0] <= 0.0 else poly_monotone_root(g, nx, hb)
    # the contact force: release, or re-contact when free
    tau_f = -1.0
    if not on or mode == -r.side:
        sf = sg if on else -sg
        g = [sf * c for c in Ff]
        if _starts_negative(g[0], g[1], tol_F, tol_F1):
            tau_f = 0.0
        elif g[0] <= tol_F:  # starting on the zero: the next crossing, past round-off
            tau_f = poly_first_root(g, nx, 1e-13 * he, he)
        else:
            tau_f = poly_first_root(g, nx, 0.0, he)
    # the arc/slope boundary |x| = d inside the stop zone
    tau_b = -1.0
    if (zone == 0 and mode == r.side) or (zone != 0 and mode == -zone):
        sb = -sd if zone == 0 else float(zone)
        g = [sb * c for c in X]
        g[0] = p.d - sd * X[0] if zone == 0 else float(zone) * X[0] - p.d
        tau_b = poly_monotone_root(g, nx, hb)
    tau, kind = he, END_NONE
    for tj, kj in ((tau_b, END_BOUNDARY), (tau_e, END_STOP_EDGE), (tau_f, END_STOP_FORCE),
                   (tau_v, END_VELOCITY_ZERO)):
        if tj >= 0.0 and (kind == END_NONE or tj < tau):
            tau, kind = tj, kj
    # x, x', x'' and x'' + f at tau, and the peaks inside
    xn, vn, r_left, a_left = series_end(X, V, Rl, Aa, nx, tau, tc, r)
    nv = nx - 1
    # work of the ground: -c int f x' dtau
    r.W_in -= p.c * product_integral(F, min(nf, n), V, nv, tau)
    r.E_f += p.F_D * abs(xn - x)
    if on:
        F_end = poly_at(Ff, nx, tau)
        if abs(Ff[0]) > r.peak_F_stop:
            r.peak_F_stop = abs(Ff[0])
        if abs(F_end) > r.peak_F_stop:
            r.peak_F_stop = abs(F_end)
        r.peak_F_stop = poly_peak(Ff, nx, tau, F_end, tc, r.peak_F_stop, 0.0)[0]
        r.W_stop += product_integral(Ff, nx, V, nv, tau)
    if kind == END_NONE:
        tn = te if he >= hr else tc + he
    else:
        tn = event_time(tc, tau, te)
    if rows is not None:
        rows.emit_rows(p, r, min(tn, te), X, V, nx, x, mode, zone, tc)
    return kind, tn, xn, vn, a_left, r_left, 0

