"""Event-driven closed-form integrator for the SRB / IRM-SRB / ARI-SRB equation of motion.

The equation (see :mod:`srbdesign.core.models`; eqs 10-15 and 20-22 of the paper)::

    M x'' = -F_D s - c f(t) - F_r(x),    s = sgn(x'),   f = x_g''

is integrated exactly for a ground acceleration ``f`` that is piecewise linear between the
sample times ``t[i]``. Within one regime (stick, or slip with a fixed sign ``s`` in one range)
the equation is linear with linear forcing, so each step is closed form:

- sloped range (eq 20): ``x''`` is linear in time, ``x`` a cubic;
- arc range (eqs 21/22): ``M x'' + k x = -s F_D - c f``: a line plus a sinusoid of ``w = sqrt(k/M)``;
- stick (Sections 2.2, 3.1): ``x'' = 0`` while the holding force ``|c f + F_r(x)| <= F_D``.

Events are located in closed form or by a bracketed Newton iteration to round-off, and the
regime restarts there: velocity zero (reversal or stick), breakaway (``|H| = F_D``, a linear
equation), and arc/slope transitions (``|x| = d``). Coulomb friction is never smoothed.

Peaks are exact for the piecewise-linear forcing: ``|x|`` peaks at velocity zeros or step ends;
``|x'' + f|`` is linear in time in the sloped range and in stick, and in the arc range its
interior extrema are found in closed form. At every event both one-sided accelerations count.

The work done by the ground ``W_in = -c \\int f x' dt`` and the friction dissipation
``\\int F_D |x'| dt`` are accumulated in closed form for the energy-balance check.
"""

from __future__ import annotations

import math

import numpy as np
from numba import njit

EV_STICK = 1
EV_BREAKAWAY = 2
EV_REVERSAL = 3
EV_ENTER_SLOPE = 4
EV_ENTER_ARC = 5

EVENT_NAMES = {
    EV_STICK: "stick",
    EV_BREAKAWAY: "breakaway",
    EV_REVERSAL: "reversal",
    EV_ENTER_SLOPE: "enter_slope",
    EV_ENTER_ARC: "enter_arc",
}

STATUS_OK = 0
STATUS_STALLED = 2
STATUS_FULL = 3

_HALF_PI = 0.5 * math.pi


@njit(cache=True, error_model="numpy", inline="always")
def _quad_roots(c0, c1, c2):
    """Real roots of c0 + c1 u + c2 u^2 (numerically stable); NaN where absent."""
    nan = np.nan
    if c2 == 0.0:
        if c1 == 0.0:
            return nan, nan
        return -c0 / c1, nan
    if c0 == 0.0:
        return 0.0, -c1 / c2
    disc = c1 * c1 - 4.0 * c2 * c0
    if disc < 0.0:
        return nan, nan
    sq = math.sqrt(disc)
    q = -0.5 * (c1 + math.copysign(sq, c1))
    if q == 0.0:
        return 0.0, 0.0
    return q / c2, c0 / q


@njit(cache=True, error_model="numpy", inline="always")
def _first_root(c0, c1, c2, umin, umax):
    """Smallest root u of c0 + c1 u + c2 u^2 with umin < u <= umax, or -1."""
    r1, r2 = _quad_roots(c0, c1, c2)
    best = -1.0
    if r1 == r1 and umin < r1 <= umax:
        best = r1
    if r2 == r2 and umin < r2 <= umax and (best < 0.0 or r2 < best):
        best = r2
    return best


@njit(cache=True, error_model="numpy", inline="always")
def _x_slope(tau, x0, v0, a0, a1):
    return x0 + tau * (v0 + tau * (0.5 * a0 + tau * a1 / 6.0))


@njit(cache=True, error_model="numpy", inline="always")
def _v_slope(tau, v0, a0, a1):
    return v0 + tau * (a0 + 0.5 * a1 * tau)


@njit(cache=True, error_model="numpy", inline="always")
def _x_arc(tau, e0, e1, A, B, w):
    return e0 + e1 * tau + A * math.cos(w * tau) + B * math.sin(w * tau)


@njit(cache=True, error_model="numpy", inline="always")
def _v_arc(tau, e1, A, B, w):
    return e1 + w * (B * math.cos(w * tau) - A * math.sin(w * tau))


@njit(cache=True, error_model="numpy", inline="always")
def _solve_crossing(is_arc, target, lo, hi, x0, v0, a0, a1, e0, e1, A, B, w):
    """Time in [lo, hi] where x(tau) = target; x is monotone on the bracket.

    Newton's method safeguarded by bisection, iterated to round-off.
    """
    if is_arc:
        glo = _x_arc(lo, e0, e1, A, B, w) - target
    else:
        glo = _x_slope(lo, x0, v0, a0, a1) - target
    tau = 0.5 * (lo + hi)
    for _ in range(200):
        if is_arc:
            g = _x_arc(tau, e0, e1, A, B, w) - target
            dg = _v_arc(tau, e1, A, B, w)
        else:
            g = _x_slope(tau, x0, v0, a0, a1) - target
            dg = _v_slope(tau, v0, a0, a1)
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


@njit(cache=True, error_model="numpy")
def integrate(t, ag, M, c, F_D, k, K0, d, store, Ht, Hx, Hv, Ha, Et, Ek, Ex, Ev):
    """Integrate from rest at ``t[0]``; ``ag`` [m/s^2] piecewise linear on ``t`` [s].

    Parameters: ``M`` inertia [kg], ``c`` ground-inertia coefficient [kg], ``F_D`` [N],
    ``k`` arc stiffness [N/m], ``K0`` sloped-range force [N], ``d`` arc range [m],
    ``store`` keep the histories in ``Ht, Hx, Hv, Ha``; events go to ``Et, Ek, Ex, Ev``.
    These output arrays are preallocated by the caller (no allocation in the loop: arrays
    reassigned inside a numba loop cost reference counting on every pass); when one is full
    the kernel returns ``STATUS_FULL`` and the caller retries with larger arrays.

    Returns ``(status, scalars, n_history, n_events)`` with ``scalars = [peak_a, t_peak_a, peak_x, t_peak_x, x_end, v_end, W_in, E_f, n_steps]``.
    """
    n = t.size - 1
    w = math.sqrt(k / M)
    w2 = w * w
    w3 = w2 * w
    h_arc_max = _HALF_PI / w

    cap = Ht.size
    nh = 0
    ecap = Et.size
    ne = 0

    x = 0.0
    v = 0.0
    mode = 0  # 0 stick, +1/-1 slip direction
    zone = 0  # 0 arc range, +1/-1 sloped range on that side
    W_in = 0.0
    E_f = 0.0
    peak_a = abs(ag[0])
    t_pa = t[0]
    peak_x = 0.0
    t_px = t[0]
    status = STATUS_OK
    nsteps = 0

    if store:
        Ht[0] = t[0]
        Hx[0] = 0.0
        Hv[0] = 0.0
        Ha[0] = ag[0]
        nh = 1

    for i in range(n):
        ti = t[i]
        te = t[i + 1]
        f1 = (ag[i + 1] - ag[i]) / (te - ti)
        tc = ti
        guard = 0
        while tc < te:
            guard += 1
            nsteps += 1
            if guard > 100000:
                status = STATUS_STALLED
                break
            hr = te - tc
            f0 = ag[i] + f1 * (tc - ti)
            if zone == 0:
                Fr = k * x
            else:
                Fr = K0 * zone

            # kinds of things that can end this sub-step
            ev_kind = 0  # 0 none, 1 velocity zero, 2 boundary, 3 breakaway
            a_left = 0.0

            if mode == 0:
                # ---- stick: x'' = 0 while |c f + F_r(x)| <= F_D (Sections 2.2, 3.1) ----
                H0 = c * f0 + Fr
                dH = c * f1
                tau = -1.0
                snew = 0
                if H0 > F_D:
                    tau = 0.0
                    snew = -1
                elif H0 < -F_D:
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
                if tau < 0.0:
                    tn = te
                    a_left = ag[i + 1]
                    xn = x
                    vn = 0.0
                else:
                    tn = te if tau >= hr else tc + tau
                    a_left = f0 + f1 * tau
                    xn = x
                    vn = 0.0
                    ev_kind = 3
            else:
                s = mode
                # regime starts exactly on the boundary: switch range first (no time passes)
                if zone == 0 and s * x >= d:
                    zone = s
                    if ne == ecap:
                        status = STATUS_FULL
                        break
                    Et[ne] = tc
                    Ek[ne] = EV_ENTER_SLOPE
                    Ex[ne] = x
                    Ev[ne] = v
                    ne += 1
                    continue
                if zone != 0 and s == -zone and zone * x <= d:
                    zone = 0
                    if ne == ecap:
                        status = STATUS_FULL
                        break
                    Et[ne] = tc
                    Ek[ne] = EV_ENTER_ARC
                    Ex[ne] = x
                    Ev[ne] = v
                    ne += 1
                    continue
                if s * v < 0.0:
                    # round-off carried the velocity past zero: treat as a velocity zero now
                    v = 0.0
                    tn = tc
                    xn = x
                    vn = 0.0
                    a_left = -(s * F_D + c * f0 + Fr) / M + f0
                    ev_kind = 1
                elif zone == 0:
                    # ---- arc range, eqs (21)/(22): M x'' + k x = -s F_D - c f ----
                    he = min(hr, h_arc_max)
                    e0 = (-s * F_D - c * f0) / k
                    e1 = -c * f1 / k
                    A = x - e0
                    if v == 0.0 and s * A > 0.0:
                        # starting from rest the motion is in direction s: x''(0) = -w^2 A
                        # cannot oppose it (round-off at breakaway, where x''(0) = 0)
                        A = 0.0
                    B = (v - e1) / w
                    umax = math.tan(0.5 * w * he)
                    umin = 1e-13 * umax if v == 0.0 else 0.0
                    # v(tau) = 0 with u = tan(w tau / 2): (v) + (-2 A w) u + (2 e1 - v) u^2 = 0
                    u = _first_root(v, -2.0 * A * w, 2.0 * e1 - v, umin, umax)
                    tau_v = 2.0 * math.atan(u) / w if u >= 0.0 else -1.0
                    tau = tau_v if tau_v >= 0.0 else he
                    xe = _x_arc(tau, e0, e1, A, B, w)
                    if s * xe > d:
                        tau = _solve_crossing(True, s * d, 0.0, tau, 0.0, 0.0, 0.0, 0.0,
                                              e0, e1, A, B, w)
                        ev_kind = 2
                    elif tau_v >= 0.0:
                        ev_kind = 1
                    th = w * tau
                    cs = math.cos(th)
                    sn = math.sin(th)
                    xn = e0 + e1 * tau + A * cs + B * sn
                    vn = e1 + w * (B * cs - A * sn)
                    a_left = -w2 * (A * cs + B * sn) + f0 + f1 * tau
                    # interior extrema of |x'' + f|: (f1 - w3 B) + 2 w3 A u + (f1 + w3 B) u^2 = 0
                    ut = math.tan(0.5 * th)
                    r1, r2 = _quad_roots(f1 - w3 * B, 2.0 * w3 * A, f1 + w3 * B)
                    for r in (r1, r2):
                        if r == r and 0.0 < r < ut:
                            tm = 2.0 * math.atan(r) / w
                            am = abs(-w2 * (A * math.cos(w * tm) + B * math.sin(w * tm)) + f0 + f1 * tm)
                            if am > peak_a:
                                peak_a = am
                                t_pa = tc + tm
                    # work of the ground: -c * int f v dtau (closed form)
                    omc = 2.0 * math.sin(0.5 * th) ** 2  # 1 - cos
                    I = e1 * (f0 * tau + 0.5 * f1 * tau * tau)
                    I += B * (f0 * sn + f1 * (tau * sn - omc / w))
                    I -= A * (f0 * omc + f1 * (sn / w - tau * cs))
                    W_in -= c * I
                    E_f += F_D * abs(xn - x)
                    if ev_kind == 0:
                        tn = te if he >= hr else tc + he
                    else:
                        tn = tc + tau
                else:
                    # ---- sloped range, eq (20): x'' linear in time ----
                    sg = zone
                    a0 = (-s * F_D - c * f0 - K0 * sg) / M
                    a1 = -c * f1 / M
                    if v == 0.0 and s * a0 < 0.0:
                        a0 = 0.0  # as in the arc range: round-off at breakaway
                    umin = 1e-13 * hr if v == 0.0 else 0.0
                    tau_v = _first_root(v, a0, 0.5 * a1, umin, hr)
                    tau = tau_v if tau_v >= 0.0 else hr
                    if s == -sg:
                        xe = _x_slope(tau, x, v, a0, a1)
                        if sg * xe < d:
                            tau = _solve_crossing(False, sg * d, 0.0, tau, x, v, a0, a1,
                                                  0.0, 0.0, 0.0, 0.0, 1.0)
                            ev_kind = 2
                        elif tau_v >= 0.0:
                            ev_kind = 1
                    elif tau_v >= 0.0:
                        ev_kind = 1
                    xn = _x_slope(tau, x, v, a0, a1)
                    vn = _v_slope(tau, v, a0, a1)
                    a_left = a0 + a1 * tau + f0 + f1 * tau
                    I = tau * (f0 * v + tau * (0.5 * (f0 * a0 + f1 * v)
                                               + tau * ((0.5 * f0 * a1 + f1 * a0) / 3.0
                                                        + tau * f1 * a1 / 8.0)))
                    W_in -= c * I
                    E_f += F_D * abs(xn - x)
                    if ev_kind == 0:
                        tn = te
                    else:
                        tn = tc + tau

            # ---- advance to the end of the sub-step (left limits) ----
            if ev_kind == 2:
                xn = mode * d if zone == 0 else zone * d
            if ev_kind == 1:
                vn = 0.0
            if tn > te:
                tn = te
            x = xn
            v = vn
            tc = tn
            if abs(a_left) > peak_a:
                peak_a = abs(a_left)
                t_pa = tc
            if abs(x) > peak_x:
                peak_x = abs(x)
                t_px = tc
            if store:
                if nh == cap:
                    status = STATUS_FULL
                    break
                Ht[nh] = tc
                Hx[nh] = x
                Hv[nh] = v
                Ha[nh] = a_left
                nh += 1
            if ev_kind == 0:
                continue

            # ---- event: new regime and its right-limit acceleration ----
            fe = ag[i] + f1 * (tc - ti)
            if zone == 0:
                Fr = k * x
            else:
                Fr = K0 * zone
            kind = 0
            if ev_kind == 1:
                H = c * fe + Fr
                snew = 0
                if H > F_D:
                    snew = -1
                elif H < -F_D:
                    snew = 1
                if snew != 0 and snew == -mode:
                    kind = EV_REVERSAL
                    mode = snew
                else:
                    kind = EV_STICK
                    mode = 0
            elif ev_kind == 2:
                if zone == 0:
                    zone = mode
                    kind = EV_ENTER_SLOPE
                else:
                    zone = 0
                    kind = EV_ENTER_ARC
                if zone == 0:
                    Fr = k * x
                else:
                    Fr = K0 * zone
            else:  # breakaway
                if ne > 0 and Ek[ne - 1] == EV_STICK and Et[ne - 1] == tc:
                    # stuck for no time at all: it was a reversal
                    Ek[ne - 1] = EV_REVERSAL
                    kind = 0
                else:
                    kind = EV_BREAKAWAY
                mode = snew
            if kind != 0:
                if ne == ecap:
                    status = STATUS_FULL
                    break
                Et[ne] = tc
                Ek[ne] = kind
                Ex[ne] = x
                Ev[ne] = v
                ne += 1
            if mode == 0:
                a_right = fe
            else:
                a_right = -(mode * F_D + c * fe + Fr) / M + fe
            if abs(a_right) > peak_a:
                peak_a = abs(a_right)
                t_pa = tc
            if store and a_right != a_left:
                if nh == cap:
                    status = STATUS_FULL
                    break
                Ht[nh] = tc
                Hx[nh] = x
                Hv[nh] = v
                Ha[nh] = a_right
                nh += 1
        if status != STATUS_OK:
            break

    scalars = np.array([peak_a, t_pa, peak_x, t_px, x, v, W_in, E_f, float(nsteps)])
    return status, scalars, nh, ne
