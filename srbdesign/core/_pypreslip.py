"""Pre-slip friction in plain Python: the fallback of ``_ckernel_preslip.inc.c``.

A statement-by-statement port of that file (same functions, same branch order, same
tolerances; the model and the algorithm are described there and in docs/model.md, "Pre-slip
friction"): the friction element is elastic-perfectly-plastic, ``f = f_a + k_0 (x - x_a)`` while
``|f| < F_D`` (anchored at ``(x_a, f_a)`` where it last stuck), Coulomb sliding at ``F_D sgn x'``
otherwise. In the elastic regime the motion is the closed-form solution of a linear oscillator
(stiffness ``k_0`` plus that of the range, eqs 20-22) evaluated by its Taylor series about the
sub-step's start, as the end stops' (``_pystop``) and the exact harmonic path's; its events (the
element reaching ``+-F_D``: slip starts; ``|x| = d``) are first roots of polynomials refined to
round-off. The anchor (``state.xa``, ``state.fa`` in C) is kept on the result object.
"""

from __future__ import annotations

import math
from collections.abc import Sequence

from srbdesign.core._pycommon import Bearing, Result, RowCursor, Step, event_time, restoring
from srbdesign.core._pystop import product_integral
from srbdesign.core._pytaylor import (
    INV2,
    poly_at,
    poly_first_root,
    poly_peak,
    poly_rows,
    series_end,
    taylor_terms,
)
from srbdesign.core.kernel_contract import (
    END_BOUNDARY,
    END_BREAKAWAY,
    END_ELASTIC_RANGE,
    END_NONE,
    END_VELOCITY_ZERO,
    EV_BREAKAWAY,
    EV_ENTER_ARC,
    EV_ENTER_SLOPE,
    EV_STICK,
)

_sqrt = math.sqrt
PRESLIP_ROWS = 8  # a record's history rows inside an elastic sub-step (_ckernel_preslip.inc.c)


def slip_limits(p: Bearing, r: Result) -> tuple[float, float]:
    """``(x_lo, x_hi)``: where the element force ``f_a + k_0 (x - x_a)`` reaches ``-F_D``, ``+F_D``."""
    return r.xa + (-p.F_D - r.fa) / p.k0, r.xa + (p.F_D - r.fa) / p.k0


def element_force(p: Bearing, r: Result, x: float) -> float:
    """The friction element's force at ``x`` in the elastic regime, ``|f| <= F_D``."""
    x_lo, x_hi = slip_limits(p, r)
    if x >= x_hi:
        return p.F_D
    if x <= x_lo:
        return -p.F_D
    return r.fa + p.k0 * (x - r.xa)


def anchor(p: Bearing, r: Result, x: float, mode: int) -> None:
    """The element sticks at ``x`` after sliding in direction ``mode``: ``f_a = F_D mode``."""
    r.xa, r.fa = x, float(mode) * p.F_D


def preslip_start(p: Bearing, r: Result, x: float, v: float, zone: int, ag0: float) -> None:
    """At t[0] in the elastic regime the transmitted acceleration is eq (20)-(22)'s with the
    element force, not the ground's (``preslip_start``): the first peak and history row."""
    a0 = -(element_force(p, r, x) + p.c * ag0 + restoring(p, r, x, v, zone)) / p.M + ag0
    r.peak_a = abs(a0)
    if r.Ha:
        r.Ha[0] = a0


def preslip_rate(p: Bearing, zone: int) -> float:
    """``sqrt((k_0 + k)/M)``: the rate of the elastic regime's motion (k = 0 in a sloped range)."""
    return _sqrt((p.k0 + (p.k if zone == 0 else 0.0)) / p.M)


def preslip_restart(p: Bearing, f0: float, f1: float, Fr: float, x: float, v: float, zone: int, tc: float,
                    r: Result) -> tuple[bool, int, int]:
    """Before an elastic step: the range switches where the motion leaves it, and slip starts
    where the element is at ``+-F_D`` and the motion goes on loading it (no time passes).
    Returns ``(restart, mode, zone)``."""
    K = p.k0 + (p.k if zone == 0 else 0.0)
    a0 = -(element_force(p, r, x) + p.c * f0 + Fr) / p.M
    j0 = -(p.c * f1 + K * v) / p.M
    tol_a = 1e-12 * (p.F_D + abs(p.c * f0) + abs(Fr)) / p.M  # as slip_restart's
    if v != 0.0:
        dirn = 1 if v > 0.0 else -1
    elif a0 > tol_a:
        dirn = 1
    elif a0 < -tol_a:
        dirn = -1
    else:
        dirn = 1 if j0 > 0.0 else (-1 if j0 < 0.0 else 0)
    sx = 1 if x > 0.0 else -1
    if zone == 0 and abs(x) >= p.d and dirn == sx:
        r.push_event(tc, EV_ENTER_SLOPE, x, v)
        return True, 0, sx
    if zone != 0 and zone * x <= p.d and dirn == -zone:
        r.push_event(tc, EV_ENTER_ARC, x, v)
        return True, 0, 0
    x_lo, x_hi = slip_limits(p, r)
    if (dirn > 0 and x >= x_hi) or (dirn < 0 and x <= x_lo):
        r.push_event(tc, EV_BREAKAWAY, x, v)
        return True, dirn, zone
    return False, 0, zone


def _first_crossing(g: Sequence[float], nx: int, he: float) -> float:
    """First root of g on (0, he] (g(0) >= 0), past round-off where it starts on zero."""
    return poly_first_root(g, nx, 1e-13 * he if g[0] <= 0.0 else 0.0, he)


def preslip_motion(p: Bearing, F: Sequence[float], wr: float, hr: float, te: float, x: float, v: float, zone: int,
                   tc: float, r: Result, rows: RowCursor | None, store: bool = False) -> Step:
    """The elastic regime under f = sum_k F[k] tau^k (``preslip_motion``; ``wr`` the rate of the
    forcing's terms, ``rows`` the harmonic path's history cursor or None, ``store``: a record's
    rows inside the sub-step); returns ``(kind, tn,
    xn, vn, a_left, r_left, snew)`` as the other steps of :mod:`srbdesign.core._pykernel`."""
    nf = len(F)
    Km = (p.k0 + (p.k if zone == 0 else 0.0)) / p.M
    lam = _sqrt(Km)
    he = 1.0 / lam if 1.0 / lam < hr else hr
    n = taylor_terms(max(lam, wr) * he)
    nx = n + 2
    Fr = p.k * x if zone == 0 else p.F_slope * float(zone)
    cm = p.c / p.M
    X = [x, v] + [0.0] * n
    # eqs (20)-(22) with the element force: M x'' = -f - c x_g'' - F_r, f = f_a + k_0 (x - x_a)
    X[2] = (-(element_force(p, r, x) + p.c * F[0] + Fr) / p.M) * INV2[0]
    for k in range(1, n):
        X[k + 2] = (-cm * (F[k] if k < nf else 0.0) - Km * X[k]) * INV2[k]
    V = [float(k + 1) * X[k + 1] for k in range(nx - 1)] + [0.0]
    Rl = [float((k + 1) * (k + 2)) * X[k + 2] for k in range(nx - 2)]
    Aa = [Rl[k] + (F[k] if k < nf else 0.0) for k in range(nx - 2)]
    x_lo, x_hi = slip_limits(p, r)
    # the range boundary |x| = d (END_ELASTIC_RANGE), then the element at +F_D and -F_D
    cands = []
    if zone == 0:
        cands.append(([p.d - x] + [-c for c in X[1:]], END_ELASTIC_RANGE, p.d, 0))
        cands.append(([p.d + x] + X[1:], END_ELASTIC_RANGE, -p.d, 0))
    else:
        cands.append(([float(zone) * x - p.d] + [float(zone) * c for c in X[1:]], END_ELASTIC_RANGE,
                      float(zone) * p.d, 0))
    cands.append(([x_hi - x] + [-c for c in X[1:]], END_BREAKAWAY, x_hi, 1))
    cands.append(([x - x_lo] + X[1:], END_BREAKAWAY, x_lo, -1))
    tau, kind, x_ev, snew = he, END_NONE, 0.0, 0
    for g, kj, xj, sj in cands:
        tj = _first_crossing(g, nx, he)
        if tj >= 0.0 and (kind == END_NONE or tj < tau):
            tau, kind, x_ev, snew = tj, kj, xj, sj
    # x, x', x'' and x'' + f at tau, and the peaks inside; x at an event is the crossing's
    # level, and |x| (which here need not peak at an end) has its interior peaks too, last
    xn, vn, r_left, a_left = series_end(X, V, Rl, Aa, nx, tau, tc, r)
    if kind != END_NONE:
        xn = x_ev
    r.peak_x, r.t_peak_x = poly_peak(X, nx, tau, xn, tc, r.peak_x, r.t_peak_x)
    # work of the ground: -c int f x' dtau (the element dissipates nothing while elastic)
    r.W_in -= p.c * product_integral(F, min(nf, n), V, nx - 1, tau)
    if kind == END_NONE:
        tn = te if he >= hr else tc + he
    else:
        tn = event_time(tc, tau, te)
    if rows is None and store:  # a record's rows inside the sub-step
        for j in range(1, PRESLIP_ROWS):
            tj = tau * float(j) / float(PRESLIP_ROWS)
            r.push_row(tc + tj, poly_at(X, nx, tj), poly_at(V, nx - 1, tj), poly_at(Aa, nx - 2, tj))
    if rows is not None:
        preslip_rows(p, r, rows, min(tn, te), X, V, nx, zone, tc)
    return kind, tn, xn, vn, a_left, r_left, snew


def preslip_rows(p: Bearing, r: Result, rows: RowCursor, tn: float, X: Sequence[float], V: Sequence[float], nx: int,
                 zone: int, tc: float) -> None:
    """The harmonic path's rows strictly inside (tc, tn) of an elastic sub-step (as
    ``_Rows.emit_rows``, x'' + f with the element force)."""
    t = rows.t
    j0 = rows.j
    while j0 < rows.n and t[j0] <= tc:
        j0 += 1
    j = j0
    while j < rows.n and t[j] < tn:
        j += 1
    rows.j = j
    if j0 == j:
        return
    f = rows.ag[j0:j]
    tau = t[j0:j] - tc
    xs = poly_rows(X, nx, tau)
    vs = poly_rows(V, nx - 1, tau)
    Fr = p.k * xs if zone == 0 else p.F_slope * float(zone)
    fel = r.fa + p.k0 * (xs - r.xa)
    r.Ht.extend(t[j0:j].tolist())
    r.Hx.extend(xs.tolist())
    r.Hv.extend(vs.tolist())
    r.Ha.extend((-(fel + p.c * f + Fr) / p.M + f).tolist())


def preslip_event(p: Bearing, kind: int, snew: int, a_left: float, fe: float, x: float, v: float, mode: int, zone: int,
                  tc: float, r: Result, store: bool) -> tuple[int, int]:
    """The new regime after an event at ``tc`` with pre-slip friction (``preslip_event``, in place
    of ``apply_event``'s stick/reversal rule): a velocity zero while sliding anchors the element
    (``EV_STICK``), ``+-F_D`` reached starts slip (``EV_BREAKAWAY``). Returns ``(mode, zone)``."""
    logged = 0
    if kind == END_VELOCITY_ZERO:
        anchor(p, r, x, mode)
        mode = 0
        logged = EV_STICK
    elif kind == END_BOUNDARY:
        if zone == 0:
            zone = mode
            logged = EV_ENTER_SLOPE
        else:
            zone = 0
            logged = EV_ENTER_ARC
    elif kind == END_ELASTIC_RANGE:
        if zone == 0:
            zone = 1 if x > 0.0 else -1
            logged = EV_ENTER_SLOPE
        else:
            zone = 0
            logged = EV_ENTER_ARC
    else:  # END_BREAKAWAY: the element reached +-F_D
        mode = snew
        logged = EV_BREAKAWAY
    r.push_event(tc, logged, x, v)
    Fr = restoring(p, r, x, v, zone)
    f_el = element_force(p, r, x) if mode == 0 else float(mode) * p.F_D
    r_right = -(f_el + p.c * fe + Fr) / p.M
    a_right = r_right + fe
    r.note_peak_a(a_right, tc)
    if abs(r_right) > r.peak_rel_a:
        r.peak_rel_a = abs(r_right)
    if store and a_right != a_left:
        r.push_row(tc, x, v, a_right)
    return mode, zone
