"""The integrator kernel in plain Python: the fallback where ``_ckernel.c`` was not built.

A statement-by-statement port of ``srbdesign/core/_ckernel.c`` (same functions, same branch
order, same tolerances, same event codes; the algorithm is described there), run on Python
floats, which are IEEE doubles with no fused multiply-add: on the same C library (``math``
calls it for cos, sin, tan, atan, sqrt) the results are bit-identical to the C kernel;
tests/verification/test_kernel_agreement.py holds them to 1e-12 on any platform. It is about
two orders of magnitude slower, which the ``size`` command (13+ runs of 160,000 samples)
feels and a single record run does not.
"""

from __future__ import annotations

import math

import numpy as np

from srbdesign.core._pycommon import Bearing, Step, event_time, fastest_rate, past_allowed, restoring, run_budget
from srbdesign.core._pycommon import Result as Result  # the twins' srb_result, re-exported
from srbdesign.core._pypreslip import preslip_event, preslip_motion, preslip_restart, preslip_start
from srbdesign.core._pystop import stop_event, stop_slip
from srbdesign.core.kernel_contract import (
    END_BOUNDARY,
    END_BREAKAWAY,
    END_NONE,
    END_STOP_EDGE,
    END_VELOCITY_ZERO,
    EV_BREAKAWAY,
    EV_ENTER_ARC,
    EV_ENTER_SLOPE,
    EV_REVERSAL,
    EV_STICK,
    STATUS_OK,
    STATUS_STOPPED,
    KernelResult,
    KernelState,
)

_HALF_PI = 0.5 * math.pi
_NAN = math.nan
_cos, _sin, _tan, _atan = math.cos, math.sin, math.tan, math.atan


class Problem:
    """``srb_problem``: the bearing (eqs 10-15) and the arc constants derived from it."""

    __slots__ = ("M", "c", "F_D", "k", "F_slope", "d", "w", "w2", "h_arc_max", "stop_D", "stop_k",
                 "stop_c", "k0")

    def __init__(self, M: float, c: float, F_D: float, k: float, F_slope: float, d: float,
                 stop: tuple[float, float, float] | None = None, k0: float = 0.0) -> None:
        self.M, self.c, self.F_D, self.k, self.F_slope, self.d = M, c, F_D, k, F_slope, d
        self.k0 = float(k0)  # pre-slip friction stiffness k_0 (0: ideal Coulomb; _ckernel_preslip.inc.c)
        # an end stop at |x| = stop_D (0: none), k_s, c_s (_ckernel_stop.inc.c)
        self.stop_D, self.stop_k, self.stop_c = (float(v) for v in (stop or (0.0, 0.0, 0.0)))
        self.w = math.sqrt(k / M)
        self.w2 = self.w * self.w
        self.h_arc_max = _HALF_PI / self.w if self.w > 0.0 else math.inf  # as C: pi/2 / 0 = inf


def _quad_roots(c0: float, c1: float, c2: float) -> tuple[float, float]:
    """Real roots of c0 + c1 u + c2 u^2 (numerically stable); NaN where absent."""
    if c2 == 0.0:
        if c1 == 0.0:
            return _NAN, _NAN
        return -c0 / c1, _NAN
    if c0 == 0.0:
        return 0.0, -c1 / c2
    disc = c1 * c1 - 4.0 * c2 * c0
    if disc < 0.0:
        return _NAN, _NAN
    q = -0.5 * (c1 + math.copysign(math.sqrt(disc), c1))
    if q == 0.0:
        return 0.0, 0.0
    return q / c2, c0 / q


def first_root(c0: float, c1: float, c2: float, umin: float, umax: float) -> float:
    """Smallest root u of c0 + c1 u + c2 u^2 with umin < u <= umax, or -1."""
    r1, r2 = _quad_roots(c0, c1, c2)
    best = -1.0
    if r1 == r1 and umin < r1 <= umax:
        best = r1
    if r2 == r2 and umin < r2 <= umax and (best < 0.0 or r2 < best):
        best = r2
    return best


def x_slope(tau: float, x0: float, v0: float, a0: float, a1: float) -> float:
    # eq (20): sloped rolling range, x a cubic in tau
    return x0 + tau * (v0 + tau * (0.5 * a0 + tau * a1 / 6.0))


def v_slope(tau: float, v0: float, a0: float, a1: float) -> float:
    return v0 + tau * (a0 + 0.5 * a1 * tau)


# eqs (21)/(22): arc range, x'' + w^2 x = P0 + P1 tau about the start of the step (x0, v0,
# a0 = x''(0), j0 = x'''(0)), accurate as w -> 0 (see _ckernel_closed_form.inc.c):
#     x = x0 + v0 tau + a0 C2 + j0 C3,  x' = v0 + a0 S1 + j0 C2,  x'' = a0 cos(w tau) + j0 S1
def _sinc(th: float) -> float:
    return 1.0 if th == 0.0 else _sin(th) / th


def _g3_of(th: float) -> float:
    """(th - sin th)/th^3: Taylor series below th = 1, the direct form above."""
    if abs(th) >= 1.0:
        return (th - _sin(th)) / (th * th * th)
    t2, total, term = th * th, 0.0, 1.0 / 6.0
    for n in range(9):
        total += term
        term *= -t2 / ((2.0 * n + 4.0) * (2.0 * n + 5.0))
    return total


def _g4_of(th: float) -> float:
    """(th^2/2 - 1 + cos th)/th^4: Taylor series below th = 1, the direct form above."""
    if abs(th) >= 1.0:
        sh = _sin(0.5 * th)
        return (0.5 * th * th - 2.0 * sh * sh) / (th * th * th * th)
    t2, total, term = th * th, 0.0, 1.0 / 24.0
    for n in range(9):
        total += term
        term *= -t2 / ((2.0 * n + 5.0) * (2.0 * n + 6.0))
    return total


def _c2_of(tau: float, w: float) -> float:
    sc = _sinc(0.5 * w * tau)
    return 0.5 * tau * tau * sc * sc


def _x_arc(tau: float, x0: float, v0: float, a0: float, j0: float, w: float) -> float:
    return x0 + (v0 * tau + a0 * _c2_of(tau, w) + j0 * tau * tau * tau * _g3_of(w * tau))


def _v_arc(tau: float, v0: float, a0: float, j0: float, w: float) -> float:
    return v0 + a0 * tau * _sinc(w * tau) + j0 * _c2_of(tau, w)


def _r_arc(tau: float, a0: float, j0: float, w: float) -> float:
    return a0 * _cos(w * tau) + j0 * tau * _sinc(w * tau)


def _z_to_tau(z: float, w: float) -> float:
    """tau = 2 atan(w z / 2) / w (-> z as w -> 0)."""
    y = 0.5 * w * z
    return z if y == 0.0 else z * (_atan(y) / y)


def _z_of_tau(tau: float, w: float) -> float:
    """z = 2 tan(w tau / 2) / w (-> tau as w -> 0)."""
    y = 0.5 * w * tau
    return tau if y == 0.0 else tau * (_tan(y) / y)


def solve_crossing(is_arc: bool, target: float, lo: float, hi: float, x0: float, v0: float, a0: float, a1: float,
                   w: float) -> float:
    """Time in [lo, hi] where x(tau) = target; x is monotone on the bracket.

    Newton's method safeguarded by bisection, iterated to round-off.
    """
    glo = (_x_arc(lo, x0, v0, a0, a1, w) if is_arc else x_slope(lo, x0, v0, a0, a1)) - target
    tau = 0.5 * (lo + hi)
    for _ in range(200):
        if is_arc:
            g = _x_arc(tau, x0, v0, a0, a1, w) - target
            dg = _v_arc(tau, v0, a0, a1, w)
        else:
            g = x_slope(tau, x0, v0, a0, a1) - target
            dg = v_slope(tau, v0, a0, a1)
        if g == 0.0:
            return tau
        if (g > 0.0) == (glo > 0.0):
            lo = tau
            glo = g
        else:
            hi = tau
        if hi - lo <= 4e-16 * max(abs(hi), 1e-300):
            break
        step_ok = False
        if dg != 0.0:
            tn = tau - g / dg
            if lo < tn < hi:
                step_ok = True
                if abs(tn - tau) <= 1e-16 * abs(tau):
                    return tn
                tau = tn
        if not step_ok:
            tau = 0.5 * (lo + hi)
    return 0.5 * (lo + hi)


def _stick_step(p: Bearing, f0: float, f1: float, hr: float, te: float, ag_end: float, Fr: float, x: float,
                tc: float) -> Step:
    """Stick: x'' = 0 while |c f + F_r(x)| <= F_D (Sections 2.2, 3.1).

    Returns ``(kind, tn, xn, vn, a_left, r_left, snew)`` (left limits at ``tn``).
    """
    F_D = p.F_D
    H0 = p.c * f0 + Fr
    dH = p.c * f1
    tau = -1.0
    # |H0| within round-off of F_D: the direction dH decides (breakaway only if |H| grows)
    tol_H = 1e-12 * (F_D + abs(p.c * f0) + abs(Fr))
    snew = 0
    if H0 > F_D + tol_H:
        tau = 0.0
        snew = -1
    elif H0 < -F_D - tol_H:
        tau = 0.0
        snew = 1
    elif dH > 0.0:
        r = (F_D - H0) / dH
        if r <= hr:
            tau = max(r, 0.0)
            snew = -1
    elif dH < 0.0:
        r = (-F_D - H0) / dH
        if r <= hr:
            tau = max(r, 0.0)
            snew = 1
    return stick_end(tau, hr, te, tc, x, ag_end, f0 + f1 * tau, snew)


def stick_end(tau: float, hr: float, te: float, tc: float, x: float, ag_end: float, a_tau: float, snew: int) -> Step:
    """How a stick sub-step ends (``stick_end``): at the breakaway ``tau >= 0`` after ``tc``
    (``x'' + f = a_tau`` there), or at ``te`` where ``tau < 0``; returns as :func:`_stick_step`."""
    if tau < 0.0:
        return END_NONE, te, x, 0.0, ag_end, 0.0, snew
    return END_BREAKAWAY, te if tau >= hr else event_time(tc, tau, te), x, 0.0, a_tau, 0.0, snew


def slip_restart(p: Bearing, f0: float, f1: float, Fr: float, x: float, v: float, mode: int, zone: int, tc: float,
                 r: Result) -> tuple[bool, int, int]:
    """A slip regime on the arc/slope boundary switches range first; one from rest that is not
    pushed in its direction stops. Returns ``(restart, mode, zone)``."""
    sd = float(mode)
    if zone == 0 and sd * x >= p.d:
        r.push_event(tc, EV_ENTER_SLOPE, x, v)
        return True, mode, mode
    if zone != 0 and mode == -zone and zone * x <= p.d:
        r.push_event(tc, EV_ENTER_ARC, x, v)
        return True, mode, 0
    if v != 0.0:
        return False, mode, zone
    # From rest the bearing moves in direction s only if x''(0) pushes that way, or is zero and
    # about to: where |H| only touches F_D and turns back it stays.
    a_start = -(sd * p.F_D + p.c * f0 + Fr) / p.M  # Fr = the restoring force (with the stop's)
    jerk = -p.c * f1 / p.M
    tol_a = 1e-12 * (p.F_D + abs(p.c * f0) + abs(Fr)) / p.M
    if sd * a_start > tol_a or (sd * a_start >= -tol_a and sd * jerk > 0.0):
        return False, mode, zone
    if r.Et and r.Et[-1] == tc and r.Ek[-1] == EV_BREAKAWAY:
        for log in (r.Et, r.Ek, r.Ex, r.Ev):
            log.pop()  # it never broke away
    elif r.Et and r.Et[-1] == tc and r.Ek[-1] == EV_REVERSAL:
        r.Ek[-1] = EV_STICK  # it stopped rather than reversed
    else:
        r.push_event(tc, EV_STICK, x, v)
    if p.k0 > 0.0:  # pre-slip friction: the element sticks here at sd F_D
        r.xa, r.fa = x, sd * p.F_D
    return True, 0, zone


def _arc_step(p: Problem, f0: float, f1: float, hr: float, te: float, x: float, v: float, mode: int, tc: float,
              r: Result) -> Step:
    """Arc range, eqs (21)/(22): M x'' + k x = -s F_D - c f. Returns as :func:`_stick_step`."""
    sd = float(mode)
    w, w2 = p.w, p.w2
    he = min(hr, p.h_arc_max)
    a0 = (-sd * p.F_D - p.c * f0 - p.k * x) / p.M  # x''(0)
    j0 = -p.c * f1 / p.M - w2 * v  # x'''(0)
    if v == 0.0 and sd * a0 < 0.0:
        # starting from rest the motion is in direction s (round-off at breakaway)
        a0 = 0.0
    # velocity zero, z = 2 tan(w tau / 2) / w: v + a0 z + (v w^2/4 + j0/2) z^2 = 0
    q4 = 0.25 * w2
    zmax = _z_of_tau(he, w)
    zmin = 1e-13 * zmax if v == 0.0 else 0.0
    z = first_root(v, a0, v * q4 + 0.5 * j0, zmin, zmax)
    tau_v = min(_z_to_tau(z, w), he) if z >= 0.0 else -1.0
    tau = tau_v if tau_v >= 0.0 else he
    xe = _x_arc(tau, x, v, a0, j0, w)
    kind = END_NONE
    xb, kb = p.d, END_BOUNDARY
    if p.stop_D > 0.0 and p.stop_D <= xb:  # an end stop inside the arc range
        xb, kb = p.stop_D, END_STOP_EDGE
    if sd * xe > xb:
        tau = solve_crossing(True, sd * xb, 0.0, tau, x, v, a0, j0, w)
        kind = kb
    elif tau_v >= 0.0:
        kind = END_VELOCITY_ZERO
    th = w * tau
    S1, C2 = tau * _sinc(th), _c2_of(tau, w)
    C3, C4 = tau * tau * tau * _g3_of(th), tau * tau * tau * tau * _g4_of(th)
    dx = v * tau + a0 * C2 + j0 * C3
    xn = x + dx
    vn = v + a0 * S1 + j0 * C2
    r_left = a0 * _cos(th) + j0 * S1
    a_left = r_left + f0 + f1 * tau
    zt = _z_of_tau(tau, w)
    # interior extrema of |x'' + f|: (j0 + f1) - a0 w^2 z + (f1 - j0) w^2/4 z^2 = 0
    for root in _quad_roots(j0 + f1, -a0 * w2, (f1 - j0) * q4):
        if root == root and 0.0 < root < zt:
            tm = _z_to_tau(root, w)
            r.note_peak_a(_r_arc(tm, a0, j0, w) + f0 + f1 * tm, tc + tm)
    # interior extrema of |x'| (x'' = 0): a0 + j0 z - a0 w^2/4 z^2 = 0
    for root in _quad_roots(a0, j0, -a0 * q4):
        if root == root and 0.0 < root < zt:
            vm = abs(_v_arc(_z_to_tau(root, w), v, a0, j0, w))
            if vm > r.peak_v:
                r.peak_v = vm
    # interior extrema of |x''| (x''' = 0): j0 - a0 w^2 z - j0 w^2/4 z^2 = 0
    for root in _quad_roots(j0, -a0 * w2, -j0 * q4):
        if root == root and 0.0 < root < zt:
            am = abs(_r_arc(_z_to_tau(root, w), a0, j0, w))
            if am > r.peak_rel_a:
                r.peak_rel_a = am
    # work of the ground -c int (f0 + f1 tau) x' dtau: int x' = dx,
    # int tau x' = v tau^2/2 + a0 (tau C2 - C3) + j0 (tau C3 - C4)
    I = f0 * dx + f1 * (0.5 * v * tau * tau + a0 * (tau * C2 - C3) + j0 * (tau * C3 - C4))  # noqa: E741
    r.W_in -= p.c * I
    r.E_f += p.F_D * abs(dx)
    if kind == END_NONE:
        tn = te if he >= hr else tc + he
    else:
        tn = event_time(tc, tau, te)
    return kind, tn, xn, vn, a_left, r_left, 0


def slope_motion(p: Bearing, f0: float, f1: float, hr: float, x: float, v: float, mode: int, zone: int,
                 a0: float, a1: float, r: Result) -> tuple[int, float, float, float, float, float]:
    """The sloped range's motion x'' = a0 + a1 tau over the sub-step (eq 20; ``slope_motion``:
    :func:`_slope_step` and, with s(t) in a0 and a1, the vertical twin's): the event, its
    ``tau``, x, x' and the accelerations there; the peak |x'| inside and the ground's work."""
    sgd = float(zone)
    umin = 1e-13 * hr if v == 0.0 else 0.0
    tau_v = first_root(v, a0, 0.5 * a1, umin, hr)
    tau = tau_v if tau_v >= 0.0 else hr
    kind = END_NONE
    if mode == -zone:
        xe = x_slope(tau, x, v, a0, a1)
        if sgd * xe < p.d:
            tau = solve_crossing(False, sgd * p.d, 0.0, tau, x, v, a0, a1, 0.0)
            kind = END_BOUNDARY
        elif tau_v >= 0.0:
            kind = END_VELOCITY_ZERO
    elif p.stop_D > 0.0 and sgd * x_slope(tau, x, v, a0, a1) > p.stop_D:  # out onto the end stop
        tau = solve_crossing(False, sgd * p.stop_D, 0.0, tau, x, v, a0, a1, 0.0)
        kind = END_STOP_EDGE
    elif tau_v >= 0.0:
        kind = END_VELOCITY_ZERO
    xn = x_slope(tau, x, v, a0, a1)
    vn = v_slope(tau, v, a0, a1)
    a_left = a0 + a1 * tau + f0 + f1 * tau
    r_left = a0 + a1 * tau
    # interior extremum of |x'| (x'' = a0 + a1 tau = 0)
    if a1 != 0.0:
        tm = -a0 / a1
        if 0.0 < tm < tau:
            vm = abs(v_slope(tm, v, a0, a1))
            if vm > r.peak_v:
                r.peak_v = vm
    I = tau * (f0 * v + tau * (0.5 * (f0 * a0 + f1 * v)  # noqa: E741 (the integral)
                               + tau * ((0.5 * f0 * a1 + f1 * a0) / 3.0
                                        + tau * f1 * a1 / 8.0)))
    r.W_in -= p.c * I
    return kind, tau, xn, vn, a_left, r_left


def _slope_step(p: Bearing, f0: float, f1: float, hr: float, te: float, x: float, v: float, mode: int, zone: int,
                tc: float, r: Result) -> Step:
    """Sloped range, eq (20): x'' linear in time. Returns as :func:`_stick_step`."""
    sd, sgd = float(mode), float(zone)
    a0 = (-sd * p.F_D - p.c * f0 - p.F_slope * sgd) / p.M
    a1 = -p.c * f1 / p.M
    if v == 0.0 and sd * a0 < 0.0:
        a0 = 0.0  # as in the arc range: round-off at breakaway
    kind, tau, xn, vn, a_left, r_left = slope_motion(p, f0, f1, hr, x, v, mode, zone, a0, a1, r)
    r.E_f += p.F_D * abs(xn - x)
    return kind, te if kind == END_NONE else event_time(tc, tau, te), xn, vn, a_left, r_left, 0


def overshoot_step(p: Bearing, f0: float, Fr: float, mode: int, x: float, tc: float) -> Step:
    """Round-off carried the velocity past zero: a velocity zero now (returns as _stick_step)."""
    a_rel = -(mode * p.F_D + p.c * f0 + Fr) / p.M
    return END_VELOCITY_ZERO, tc, x, 0.0, a_rel + f0, a_rel, 0


def snap(p: Bearing, kind: int, xn: float, vn: float, mode: int, zone: int, tn: float, te: float,
         side: int = 0) -> tuple[float, float, float]:
    """``(x, v, t)`` at the end of a sub-step: on the boundary after a boundary event (on
    ``|x| = D_s`` at an end stop's edge, ``side`` the stop's while in its zone), at rest after a
    velocity zero, and never past the sample ``te``."""
    if kind == END_BOUNDARY:
        xn = mode * p.d if zone == 0 else zone * p.d
    elif kind == END_VELOCITY_ZERO:
        vn = 0.0
    elif kind == END_STOP_EDGE:
        xn = float(side if side != 0 else mode) * p.stop_D
    return xn, vn, (te if tn > te else tn)


def apply_event(p: Bearing, kind: int, snew: int, a_left: float, fe: float, x: float, v: float, mode: int, zone: int,
                tc: float, r: Result, store: bool) -> tuple[int, int]:
    """The new regime after an event at ``tc`` and its right-limit acceleration (``fe`` = f
    there). Returns ``(mode, zone)``."""
    if p.k0 > 0.0:  # pre-slip friction: its own rule (_pypreslip)
        return preslip_event(p, kind, snew, a_left, fe, x, v, mode, zone, tc, r, store)
    Fr = restoring(p, r, x, v, zone)
    logged = 0
    if kind == END_VELOCITY_ZERO:
        H = p.c * fe + Fr
        s_new = -1 if H > p.F_D else (1 if H < -p.F_D else 0)
        if s_new != 0 and s_new == -mode:
            logged = EV_REVERSAL
            mode = s_new
        else:
            logged = EV_STICK
            mode = 0
    elif kind == END_BOUNDARY:
        if zone == 0:
            zone = mode
            logged = EV_ENTER_SLOPE
        else:
            zone = 0
            logged = EV_ENTER_ARC
        Fr = restoring(p, r, x, v, zone)
    elif kind >= END_STOP_EDGE:
        logged = stop_event(p, kind, x, v, mode, r)
        Fr = restoring(p, r, x, v, zone)
    else:  # breakaway
        if r.Ek and r.Ek[-1] == EV_STICK and r.Et[-1] == tc:
            r.Ek[-1] = EV_REVERSAL  # stuck for no time at all: it was a reversal
        else:
            logged = EV_BREAKAWAY
        mode = snew
    if logged:
        r.push_event(tc, logged, x, v)
    r_right = 0.0 if mode == 0 else -(mode * p.F_D + p.c * fe + Fr) / p.M
    a_right = fe if mode == 0 else r_right + fe
    r.note_peak_a(a_right, tc)
    if abs(r_right) > r.peak_rel_a:
        r.peak_rel_a = abs(r_right)
    if store and a_right != a_left:
        r.push_row(tc, x, v, a_right)
    return mode, zone


def integrate(t: np.ndarray, ag: np.ndarray, M: float, c: float, F_D: float, k: float, F_slope: float, d: float,
              store: bool, stop_above: float = 0.0, stop: tuple[float, float, float] | None = None,
              start: KernelState | None = None, k0: float = 0.0, max_steps: int = 0) -> KernelResult:
    """Integrate from rest at ``t[0]`` (or from ``start``); as :func:`srbdesign.core._kernel.integrate`
    (``max_steps`` 0: no budget)."""
    p = Problem(float(M), float(c), float(F_D), float(k), float(F_slope), float(d), stop, k0)
    t = np.asarray(t, dtype=np.float64).tolist()
    ag = np.asarray(ag, dtype=np.float64).tolist()
    r = Result(t[0], ag[0])
    x = v = 0.0
    mode = zone = 0  # stick / arc range
    if start is not None:  # srb_problem x0, v0, mode0, zone0, stop0, stop_on0
        x, v, mode, zone = float(start.x), float(start.v), int(start.mode), int(start.zone)
        r.side, r.on = int(start.stop_side), int(start.stop_on)
        r.xa, r.fa = float(start.anchor_x), float(start.anchor_f)
    if store:
        r.push_row(t[0], x, v, ag[0])
    if p.k0 > 0.0 and mode == 0:
        preslip_start(p, r, x, v, zone, ag[0])
    r_fast = fastest_rate(p)
    cap = run_budget(max_steps) - max(len(t) - 2, 0)  # less the later intervals' one sub-step each
    status = STATUS_OK
    n_steps = 0
    tc = t[0]
    for i in range(len(t) - 1):
        ti, te, agi, ag_end = t[i], t[i + 1], ag[i], ag[i + 1]
        f1 = (ag_end - agi) / (te - ti)
        tc = ti
        # the stall guard and, where an end stop or pre-slip can cut sub-steps below the
        # samples, the budget (each later interval needs one sub-step at least); past_allowed
        # decides at 1e5 (steps_allowed inline: a call a sample costs 1 %)
        guard = 0
        allowed = 100000
        if r_fast > 0.0:
            allowed = cap + i - n_steps
            if allowed > 100000:
                allowed = 100000
        while tc < te:
            guard += 1
            n_steps += 1
            if guard > allowed:
                status, allowed = past_allowed(guard, n_steps, cap + i, (te - ti) * r_fast)
                if status != STATUS_OK:
                    break
            hr = te - tc
            f0 = agi + f1 * (tc - ti)
            Fr = restoring(p, r, x, v, zone)
            if mode == 0 and p.k0 > 0.0:  # pre-slip friction: the elastic regime (_pypreslip)
                restart, mode, zone = preslip_restart(p, f0, f1, Fr, x, v, zone, tc, r)
                if restart:
                    continue
                kind, tn, xn, vn, a_left, r_left, snew = preslip_motion(p, (f0, f1), 0.0, hr, te, x, v, zone, tc,
                                                                        r, None, store)
            elif mode == 0:
                kind, tn, xn, vn, a_left, r_left, snew = _stick_step(p, f0, f1, hr, te, ag_end, Fr, x, tc)
            else:
                restart, mode, zone = slip_restart(p, f0, f1, Fr, x, v, mode, zone, tc, r)
                if restart:
                    continue
                if mode * v < 0.0:
                    v = 0.0
                    kind, tn, xn, vn, a_left, r_left, snew = overshoot_step(p, f0, Fr, mode, x, tc)
                elif r.side != 0:
                    kind, tn, xn, vn, a_left, r_left, snew = stop_slip(p, f0, f1, hr, te, x, v, mode, zone, tc, r)
                elif zone == 0:
                    kind, tn, xn, vn, a_left, r_left, snew = _arc_step(p, f0, f1, hr, te, x, v, mode, tc, r)
                else:
                    kind, tn, xn, vn, a_left, r_left, snew = _slope_step(p, f0, f1, hr, te, x, v, mode, zone, tc, r)
            # advance to the end of the sub-step (left limits)
            x, v, tc = snap(p, kind, xn, vn, mode, zone, tn, te, r.side)
            r.note_peak(a_left, r_left, x, v, tc)
            if store:
                r.push_row(tc, x, v, a_left)
            if kind != END_NONE:
                mode, zone = apply_event(p, kind, snew, a_left, agi + f1 * (tc - ti), x, v, mode, zone,
                                          tc, r, store)
            if r.stopped(stop_above):
                status = STATUS_STOPPED
                break
        if status != STATUS_OK:
            break
    return r.result(status, x, v, n_steps, mode, zone, tc)
