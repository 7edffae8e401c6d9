"""Independent reference integrator for the sloped rolling-type bearing (SRB) models.

This module is the *independent second implementation* that the production
integrator of ``srbdesign`` is verified against in the test-suite.  It was
written from the paper only, without looking at the main code:

    Y.-A. Lai, S.-J. Wang, T.-Y. Hsu, "Acceleration-Based Design Procedure for
    Sloped Rolling-Type Bearings with an Added Rotational Inerter",
    Shock and Vibration, 2023.

Equations implemented (Sections 2.1, 2.2, 3.1 of the paper)
-----------------------------------------------------------
One parameter set covers all three models:

* SRB      : ``R_m = 0, beta = 0``  -> equations (10)-(12)
* IRM-SRB  : ``beta = 0``           -> equations (13)-(15)
* ARI-SRB  : general                -> equations (20)-(22)

With ``x = x_u`` (displacement relative to the ground / lower plate),
``s = sgn(x')``, ``M = (1 + 3/8 R_m + beta) m`` and ``c = (1 + R_m/2) m``::

    M x'' = -F_D s - c x_g''(t) - Fr(x)

    sloped range |x| > d            (eq. 20 / 13 / 10):
        Fr = m g [ (theta_u + theta_l)/2 + R_m theta_l / 2 ] sgn(x)
    arc range |x| <= d, both plates sloped (eq. 21 / 14 / 11):
        Fr = (1 + R_m/2) m g x / (2 R)
    arc range |x| <= d, one plate flat (theta_u == 0 or theta_l == 0;
    eq. 22 / 15 / 12):
        Fr = (1 + R_m) m g x / (4 R)

Angles in radians internally, g = 9.81 m/s^2.  The transmitted (absolute)
acceleration is ``a_abs = x'' + x_g''``.

Coulomb friction is treated *exactly* (no regularisation): the bearing is
stuck (``x' = 0``, ``x'' = 0``, ``a_abs = x_g''``) while the holding force
``|H(t)| = |c x_g''(t) + Fr(x)| <= F_D`` (the paper's "relative static state",
obtained by setting ``x_u'' = 0``); it breaks away when ``|H|`` exceeds
``F_D`` and slides with ``s = -sgn(H)``.  When the velocity returns to zero
during sliding the bearing sticks if ``|H| <= F_D`` and reverses otherwise.

Numerics: ``scipy.integrate.solve_ivp`` (DOP853 by default, rtol 1e-10) on
smooth pieces only.  Integration is restarted at every event (velocity zero,
``|x| = d``, breakaway) and at every kink of the excitation (``t = T_0`` of
the harmonic ramp, every sample of a piecewise-linear record).  Breakaway
times during sticking are found without the ODE solver (x is frozen): exactly
(linear root) for records, by a fine scan + Brent root for the harmonic.
The peak absolute acceleration includes both one-sided values at every event
and segment boundary, the values at every integrator step, and interior
extrema of ``a_abs`` located as (non-terminal) events of its time derivative
``d a_abs/dt = (-Fr'(x) x' + (M - c) x_g'''(t)) / M``; during sticking the
peak of ``|x_g''|`` over the stick interval is used.

End stops (docs/end-stops.md), optional: ``stop=(D_s, k_s, c_s)``.  In
contact (entered where |x| reaches D_s moving out) the Kelvin-Voigt force
``F_s = k_s (x - sD_s) + c_s x'`` (s the side) joins Fr; contact ends at the
first of |x| = D_s and F_s = 0 (it never pulls); after a release at F_s = 0
the bearing is free beyond D_s until |x| = D_s or until ``k_s (x - sD_s) +
c_s x'`` rises through zero (re-contact).  Each is a terminal event of
solve_ivp; while stuck in contact the holding force includes the stop's
spring.  Peaks of the stop force at every step, event and interior extremum
(the zeros of dF_s/dt = k_s x' + c_s x'').

Vertical ground motion (docs/vertical-model.md), optional for records: ``vertical=`` the
samples of z_g'' (up positive).  Gravity is g s(t), s = 1 + z_g''/g linear between the
samples, in every restoring term (Fr s(t)) and, with ``friction_model="normal"``, in the
friction (F_D s(t)); the stick test is |c x_g'' + s Fr| <= F_D(t), both sides linear between
samples with x frozen (breakaway: the root of a linear function).  The run ends at the first
s = 0 (lift-off, ``t_lift_off``), on its linear piece.  The work of the vertical motion is
not computed here (the core's energy balance is checked in test_vertical.py).

Slow but accurate; not meant for production use.
"""

from __future__ import annotations

import math

import numpy as np
from scipy.integrate import solve_ivp
from scipy.optimize import brentq, minimize_scalar

G = 9.81  # m/s^2

__all__ = ["reference_simulate", "G"]


# --------------------------------------------------------------------------
# excitations
# --------------------------------------------------------------------------
class _Harmonic:
    """x_g'' = A0(t) sin(2 pi t / T_g), eq. (16) of the paper."""

    def __init__(self, A_g_mps2, T_g, T_0=None, T=None):
        self.A_g = float(A_g_mps2)
        self.T_g = float(T_g)
        self.T_0 = 25.0 * self.T_g if T_0 is None else float(T_0)
        self.T = 200.0 * self.T_g if T is None else float(T)
        self.w = 2.0 * math.pi / self.T_g
        self.t_end = self.T
        self.scan_h = self.T_g / 2000.0

    def breakpoints(self):
        bp = []
        if 0.0 < self.T_0 < self.T:
            bp.append(self.T_0)
        bp.append(self.T)
        return bp

    def next_break(self, t):
        for b in self.breakpoints():
            if b > t * (1 + 1e-15) + 1e-14:
                return b
        return self.T

    def funcs(self, t0, t1):
        """(ag, agdot) closures valid on the smooth piece [t0, t1]."""
        A_g, w, T_0 = self.A_g, self.w, self.T_0
        tm = 0.5 * (t0 + t1)
        if T_0 > 0.0 and tm <= T_0:
            r = A_g / T_0

            def ag(t):
                return r * t * math.sin(w * t)

            def agd(t):
                return r * math.sin(w * t) + r * t * w * math.cos(w * t)
        else:

            def ag(t):
                return A_g * math.sin(w * t)

            def agd(t):
                return A_g * w * math.cos(w * t)

        return ag, agd

    def ag_vec(self, t):
        t = np.asarray(t, dtype=float)
        if self.T_0 > 0.0:
            A0 = np.where(t <= self.T_0, self.A_g * t / self.T_0, self.A_g)
        else:
            A0 = np.full_like(t, self.A_g)
        return A0 * np.sin(self.w * t)

    def ag(self, t):
        return float(self.ag_vec(np.array([t]))[0])

    normal = False

    def sfuncs(self, t0, t1):
        return _ONE, _ZERO

    def s_at(self, t):
        return 1.0


def _ONE(t):
    return 1.0


def _ZERO(t):
    return 0.0


class _Record:
    """Sampled record, piecewise linear between samples (np.interp semantics); with
    ``vertical`` the gravity ratio s = 1 + z_g''/g at the samples, the run ending at the first
    s = 0."""

    def __init__(self, dt, accel_mps2, vertical=None, normal=False):
        self.dt = float(dt)
        self.a = np.asarray(accel_mps2, dtype=float).ravel()
        if self.a.size < 2:
            raise ValueError("record needs at least two samples")
        self.times = np.arange(self.a.size) * self.dt
        self.t_end = float(self.times[-1])
        self.normal = bool(normal)
        self.s = None if vertical is None else 1.0 + np.asarray(vertical, dtype=float).ravel() / G
        self.t_lift = None
        if self.s is not None:
            down = np.nonzero(self.s <= 0.0)[0]
            if down.size:
                k = int(down[0])
                self.t_lift = 0.0 if k == 0 else float(
                    self.times[k - 1] + self.dt * self.s[k - 1] / (self.s[k - 1] - self.s[k]))
                self.t_end = self.t_lift

    def sfuncs(self, t0, t1):
        """(s, s') on the smooth piece [t0, t1]."""
        if self.s is None:
            return _ONE, _ZERO
        i = self._interval(0.5 * (t0 + t1))
        ti, si = self.times[i], float(self.s[i])
        slope = float((self.s[i + 1] - self.s[i]) / self.dt)
        return (lambda t: si + slope * (t - ti)), (lambda t: slope)

    def s_at(self, t):
        return 1.0 if self.s is None else float(np.interp(t, self.times, self.s))

    def next_break(self, t):
        k = int(np.searchsorted(self.times, t, side="right"))
        while k < self.times.size and self.times[k] - t <= 1e-9 * self.dt:
            k += 1
        if k >= self.times.size:
            return self.t_end
        return float(self.times[k])

    def _interval(self, t):
        i = int(math.floor(t / self.dt))
        return min(max(i, 0), self.a.size - 2)

    def funcs(self, t0, t1):
        i = self._interval(0.5 * (t0 + t1))
        ti = self.times[i]
        ai = float(self.a[i])
        slope = float((self.a[i + 1] - self.a[i]) / self.dt)

        def ag(t):
            return ai + slope * (t - ti)

        def agd(t):
            return slope

        return ag, agd

    def ag(self, t):
        return float(np.interp(t, self.times, self.a))


# --------------------------------------------------------------------------
# model
# --------------------------------------------------------------------------
class _Model:
    def __init__(self, m, theta_u_deg, theta_l_deg, F_D, R, d, R_m, beta):
        self.m = float(m)
        th_u = math.radians(float(theta_u_deg))
        th_l = math.radians(float(theta_l_deg))
        self.F_D = float(F_D)
        self.d = float(d)
        self.R_m = float(R_m)
        self.beta = float(beta)
        self.M = (1.0 + 3.0 / 8.0 * self.R_m + self.beta) * self.m
        self.c = (1.0 + 0.5 * self.R_m) * self.m
        # sloped-range restoring force magnitude (eq. 20 / 13 / 10)
        self.F_slope = self.m * G * (0.5 * (th_u + th_l) + 0.5 * self.R_m * th_l)
        # arc-range stiffness
        if th_u > 0.0 and th_l > 0.0:  # eq. 21 / 14 / 11
            self.k_arc = (1.0 + 0.5 * self.R_m) * self.m * G / (2.0 * float(R))
        else:  # eq. 22 / 15 / 12
            self.k_arc = (1.0 + self.R_m) * self.m * G / (4.0 * float(R))

    def Fr(self, x, zone):
        """zone 0: arc range; zone +-1: sloped range on that side."""
        if zone == 0:
            return self.k_arc * x
        return self.F_slope * zone


def _sgn(v):
    return 1.0 if v > 0 else (-1.0 if v < 0 else 0.0)


# --------------------------------------------------------------------------
# core
# --------------------------------------------------------------------------
def _simulate(model, exc, *, x0=0.0, v0=0.0, t0=0.0, rtol=1e-10, atol=1e-13,
              max_step=None, method="DOP853", window_start=None, stop=None):
    mdl = model
    F_D, M, c, d = mdl.F_D, mdl.M, mdl.c, mdl.d
    D_s, k_s, c_s = (None, 0.0, 0.0) if stop is None else (float(v) for v in stop)
    st = dict(side=0, free=0, impacts=0, v_imp=0.0, F=0.0)  # contact side; free beyond D_s: its side

    def Fs(x, v):
        """The stop force (0 out of contact)."""
        if st["side"] == 0:
            return 0.0
        return k_s * (x - st["side"] * D_s) + c_s * v

    def note_F(F):
        st["F"] = max(st["F"], abs(F))
    t_end = exc.t_end
    max_step = np.inf if max_step is None else float(max_step)

    events = []
    counts = dict(stick=0, breakaway=0, reversal=0, enter_slope=0, enter_arc=0, stop_impact=0,
                  stop_release=0, stop_recontact=0)
    peak = dict(a=0.0, t_a=t0, x=abs(x0), a_win=0.0)
    t_win = np.inf if window_start is None else float(window_start)

    def note_a(a, t):
        if abs(a) > peak["a"]:
            peak["a"] = abs(a)
            peak["t_a"] = t
        if t >= t_win and abs(a) > peak["a_win"]:
            peak["a_win"] = abs(a)

    def add_event(t, kind, x):
        events.append((float(t), kind, float(x)))
        counts[kind] += 1

    def FD_at(t):
        """The friction force at t: F_D s(t) with friction proportional to the normal force."""
        return F_D * exc.s_at(t) if exc.normal else F_D

    def H_of(t, x, zone):
        return c * exc.ag(t) + exc.s_at(t) * mdl.Fr(x, zone) + Fs(x, 0.0)

    t, x, v = float(t0), float(x0), float(v0)
    zone = 0 if abs(x) <= d else int(_sgn(x))
    if v == 0.0:
        mode, s = "stick", 0.0
    else:
        mode, s = "slip", _sgn(v)
    fresh = False  # v == 0 by construction (just broke away / reversed)

    def start_slip_zone_fix(t, x, s, zone):
        """Handle starting exactly on the arc/slope boundary."""
        if zone != 0 and abs(x) <= d and s == -zone:
            add_event(t, "enter_arc", x)
            zone = 0
        if zone == 0 and (d <= 0.0 or (abs(x) >= d and _sgn(x) == s)):
            add_event(t, "enter_slope", x)
            return int(s)
        return zone

    def velocity_zero(t, x, zone):
        """Decide stick or reversal at a velocity zero.  Returns (mode, s)."""
        H = H_of(t, x, zone)
        if abs(H) <= FD_at(t):
            add_event(t, "stick", x)
            note_a(exc.ag(t), t)  # after sticking a_abs = x_g''
            return "stick", 0.0
        s_new = -_sgn(H)
        add_event(t, "reversal", x)
        ag = exc.ag(t)
        note_a((-FD_at(t) * s_new - H) / M + ag, t)  # one-sided value after
        return "slip", s_new

    vert = getattr(exc, "s", None) is not None  # vertical ground motion (records only)
    stall = 0
    t_prev = None
    while t < t_end:
        # guard against a non-advancing loop (should never trigger)
        stall = stall + 1 if t == t_prev else 0
        t_prev = t
        if stall > 50:
            raise RuntimeError(f"reference integrator stalled at t={t}, x={x}, "
                               f"v={v}, mode={mode}, s={s}, zone={zone}, "
                               f"last events={events[-6:]}")
        if mode == "stick":
            if vert:
                tb, amax, tamax = _find_breakaway_vertical(exc, mdl, x, zone, t, t_end)
            else:
                tb, amax, tamax = _find_breakaway(exc, mdl, x, zone, t, t_end, Fs(x, 0.0))
            note_a(amax, tamax)
            if tb is None:
                t = t_end
                break
            t = tb
            H = H_of(t, x, zone)
            s = -_sgn(H)
            add_event(t, "breakaway", x)
            mode, fresh = "slip", True
            v = 0.0
            continue

        # ---------------- slip ----------------
        # starting exactly on the arc/slope boundary, moving across it
        zone = start_slip_zone_fix(t, x, s, zone)
        if not fresh and v * s <= 0.0:
            # velocity reached zero exactly at a segment boundary
            v = 0.0
            mode, s = velocity_zero(t, x, zone)
            fresh = mode == "slip"
            continue

        t_stop = min(exc.next_break(t), t_end)
        if t_stop <= t:
            t = t_end
            break
        ag, agd = exc.funcs(t, t_stop)
        Fr_zone = (lambda xx, k=mdl.k_arc: k * xx) if zone == 0 else \
            (lambda xx, F=mdl.F_slope * zone: F)
        fric = F_D * s
        k_zone = mdl.k_arc if zone == 0 else 0.0
        side = st["side"]
        ks_on, cs_on = (k_s, c_s) if side else (0.0, 0.0)
        xs0 = side * D_s if side else 0.0

        def rhs(tt, y, ag=ag, Fr_zone=Fr_zone, fric=fric, ks_on=ks_on, cs_on=cs_on, xs0=xs0):
            return [y[1], (-fric - c * ag(tt) - Fr_zone(y[0]) - ks_on * (y[0] - xs0) - cs_on * y[1]) / M]

        def a_abs(tt, xx, vv=0.0, ag=ag, Fr_zone=Fr_zone, fric=fric, ks_on=ks_on, cs_on=cs_on, xs0=xs0):
            a = ag(tt)
            return (-fric - c * a - Fr_zone(xx) - ks_on * (xx - xs0) - cs_on * vv) / M + a

        if vert:  # gravity g s(t): s F_r, and F_D s(t) with normal friction (no end stops)
            sv, svd = exc.sfuncs(t, t_stop)
            fs = 1.0 if exc.normal else 0.0

            def rhs(tt, y, ag=ag, Fr_zone=Fr_zone, fric=fric, sv=sv, fs=fs):
                st_ = sv(tt)
                return [y[1], (-fric * (fs * st_ + 1.0 - fs) - c * ag(tt) - st_ * Fr_zone(y[0])) / M]

            def a_abs(tt, xx, vv=0.0, ag=ag, Fr_zone=Fr_zone, fric=fric, sv=sv, fs=fs):
                a, st_ = ag(tt), sv(tt)
                return (-fric * (fs * st_ + 1.0 - fs) - c * a - st_ * Fr_zone(xx)) / M + a

        def ev_v(tt, y):
            return y[1]

        ev_v.terminal = True
        ev_v.direction = -s
        ev_list = [ev_v]
        if zone == 0:
            def ev_p(tt, y):
                return y[0] - d

            ev_p.terminal = True
            ev_p.direction = 1.0

            def ev_m(tt, y):
                return y[0] + d

            ev_m.terminal = True
            ev_m.direction = -1.0
            ev_list += [ev_p, ev_m]
            bnd_idx = {1: +1, 2: -1}
        else:
            def ev_b(tt, y, sig=zone):
                return y[0] - sig * d

            ev_b.terminal = True
            ev_b.direction = -zone
            ev_list += [ev_b]
            bnd_idx = {1: 0}
        # end stops: impact, release (edge or force), leaving the zone, re-contact
        stop_idx = {}
        if D_s is not None:
            def add_stop_event(kind, fn, direction, stop_idx=stop_idx, ev_list=ev_list):
                fn.terminal = True
                fn.direction = direction
                stop_idx[len(ev_list)] = kind
                ev_list.append(fn)

            if side:
                add_stop_event("edge", lambda tt, y, sg=side: sg * y[0] - D_s, -1.0)
                add_stop_event("force", lambda tt, y, sg=side: sg * (k_s * (y[0] - sg * D_s) + c_s * y[1]), -1.0)
            elif st["free"]:
                sg = st["free"]
                add_stop_event("leave", lambda tt, y, sg=sg: sg * y[0] - D_s, -1.0)
                add_stop_event("recontact", lambda tt, y, sg=sg: sg * (k_s * (y[0] - sg * D_s) + c_s * y[1]), 1.0)
            else:
                add_stop_event("impact+", lambda tt, y: y[0] - D_s, 1.0)
                add_stop_event("impact-", lambda tt, y: y[0] + D_s, -1.0)
        jerk_idx = None
        fpk_idx = None
        mc = M - c
        # d a_abs / dt = (-k v - c_s x'' + (M - c) ag'(t)) / M ; skip if identically 0
        jerk_trivial = (zone != 0 and side == 0 and (mc == 0.0 or
                                                     (isinstance(exc, _Record) and agd(t) == 0.0)))
        if not jerk_trivial:
            def ev_j(tt, y, k=k_zone + ks_on, agd=agd, mc=mc, cs_on=cs_on, rhs=rhs):
                return -k * y[1] - cs_on * rhs(tt, y)[1] + mc * agd(tt)

            if vert:
                def ev_j(tt, y, k=k_zone, agd=agd, mc=mc, sv=sv, svd=svd, fs=fs, fric=fric, Fr_zone=Fr_zone):
                    return -sv(tt) * k * y[1] - svd(tt) * (Fr_zone(y[0]) + fs * fric) + mc * agd(tt)

            ev_j.terminal = False
            ev_list.append(ev_j)
            jerk_idx = len(ev_list) - 1
        if side:
            def ev_fpk(tt, y):  # interior extrema of the stop force
                return k_s * y[1] + c_s * rhs(tt, y)[1]

            ev_fpk.terminal = False
            ev_list.append(ev_fpk)
            fpk_idx = len(ev_list) - 1

        # A terminal event function that is exactly zero at the segment start
        # (v = 0 after breakaway/reversal, x = +-d right after a transition)
        # would be "found" again at t0 if the function dips and returns within
        # the first step.  Use g(t, y) / (t - t0) instead: same zeros for
        # t > t0, and at t0 its limit (the time derivative of g) is nonzero.
        a0 = rhs(t, [x, v])[1]
        solve_events = list(ev_list)
        for i in range(len(bnd_idx) + 1):
            g0 = ev_list[i](t, [x, v])
            # (only when moving away from the zero, i.e. the event cannot
            # legitimately fire at t0; start_slip_zone_fix handled the rest)
            if g0 == 0.0 and (i == 0 or ev_list[i].direction * v < 0.0):
                solve_events[i] = _divided_event(ev_list[i], t,
                                                 a0 if i == 0 else v)
        note_a(a_abs(t, x, v), t)  # one-sided value at segment start
        if side:
            note_F(Fs(x, v))
        sol = solve_ivp(rhs, (t, t_stop), [x, v], method=method, rtol=rtol,
                        atol=atol, max_step=max_step, events=solve_events,
                        dense_output=bool(stop_idx))
        if not sol.success:
            raise RuntimeError(f"solve_ivp failed at t={t}: {sol.message}")
        xs, vs = sol.y
        t_new = float(sol.t[-1])
        x, v = float(xs[-1]), float(vs[-1])
        cut = None  # a stop's |x| = D_s that one solver step crossed twice before a velocity zero
        if sol.status == 1 and stop_idx and len(sol.t_events[0]) and sol.t_events[0][-1] == t_new:
            # the motion is monotone up to the velocity zero: one crossing, found on the dense output
            for i, kind in stop_idx.items():
                if kind in ("force", "recontact"):
                    continue
                g, dr = ev_list[i], ev_list[i].direction
                if g(t, [xs[0], vs[0]]) * dr < 0.0 and g(t_new, [x, v]) * dr >= 0.0:
                    t_new = brentq(lambda tt, g=g, sol=sol: g(tt, sol.sol(tt)), t, t_new, xtol=1e-15,
                                   rtol=4 * np.finfo(float).eps, maxiter=200)
                    x, v = (float(u) for u in sol.sol(t_new))
                    cut = i
                    break
        keep = sol.t <= t_new
        peak["x"] = max(peak["x"], float(np.max(np.abs(xs[keep]))), abs(x))
        for tt, xx, vv in zip(sol.t[keep], xs[keep], vs[keep]):
            note_a(a_abs(tt, xx, vv), tt)
            if side:
                note_F(Fs(xx, vv))
        if jerk_idx is not None:
            for tt, yy in zip(sol.t_events[jerk_idx], sol.y_events[jerk_idx]):
                if tt <= t_new:
                    note_a(a_abs(tt, yy[0], yy[1]), tt)
        if fpk_idx is not None:
            for tt, yy in zip(sol.t_events[fpk_idx], sol.y_events[fpk_idx]):
                if tt <= t_new:
                    note_F(Fs(yy[0], yy[1]))
        fresh = False

        if sol.status == 1:
            # find the terminal event that fired at t_new
            fired = cut
            for i, ev in enumerate(ev_list):
                if fired is None and getattr(ev, "terminal", False) and len(sol.t_events[i]) and \
                        sol.t_events[i][-1] == t_new:
                    fired = i
                    break
            if fired is None:
                raise RuntimeError("terminal event not identified")
            t = t_new
            note_a(a_abs(t, x, v), t)  # one-sided value before the event
            if side:
                note_F(Fs(x, v))
            if fired in stop_idx:
                kind = stop_idx[fired]
                if kind.startswith("impact"):
                    sg = 1 if kind == "impact+" else -1
                    x = sg * D_s
                    st["side"], st["impacts"] = sg, st["impacts"] + 1
                    st["v_imp"] = max(st["v_imp"], abs(v))
                    add_event(t, "stop_impact", x)
                elif kind == "edge":
                    x = side * D_s
                    st["side"], st["free"] = 0, 0
                    add_event(t, "stop_release", x)
                elif kind == "force":
                    st["side"], st["free"] = 0, side
                    add_event(t, "stop_release", x)
                elif kind == "leave":
                    x = st["free"] * D_s
                    st["free"] = 0
                else:  # re-contact
                    st["side"], st["free"] = st["free"], 0
                    add_event(t, "stop_recontact", x)
                peak["x"] = max(peak["x"], abs(x))
                # one-sided value after (the damper's jump at an impact)
                a = exc.ag(t)
                Fsa = Fs(x, v)
                note_F(Fsa)
                note_a((-FD_at(t) * s - c * a - exc.s_at(t) * mdl.Fr(x, zone) - Fsa) / M + a, t)
                continue
            if fired == 0:
                v = 0.0
                mode, s = velocity_zero(t, x, zone)
                fresh = mode == "slip"
            else:
                new_zone = bnd_idx[fired]
                x = d if x > 0 else -d
                peak["x"] = max(peak["x"], abs(x))
                if new_zone == 0:
                    add_event(t, "enter_arc", x)
                else:
                    add_event(t, "enter_slope", x)
                zone = new_zone
                # one-sided value after the transition
                note_a((-FD_at(t) * s - c * exc.ag(t) - exc.s_at(t) * mdl.Fr(x, zone) - Fs(x, v)) / M + exc.ag(t), t)
        else:
            t = t_new

    return dict(
        peak_acceleration_mps2=float(peak["a"]),
        t_peak_acceleration=float(peak["t_a"]),
        # peak |a_abs| over t >= window_start (harmonic: t >= T_0, i.e. after
        # the ramp); NaN when no window was requested
        peak_acceleration_after_ramp_mps2=(float(peak["a_win"]) if window_start
                                           is not None else float("nan")),
        peak_displacement_m=float(peak["x"]),
        n_reversals=counts["reversal"],
        n_sticks=counts["stick"],
        n_breakaways=counts["breakaway"],
        n_transitions=counts["enter_slope"] + counts["enter_arc"],
        t_end=float(t),
        x_end=float(x),
        v_end=float(v if mode == "slip" else 0.0),
        events=events,
        n_impacts=st["impacts"],
        peak_impact_velocity_mps=st["v_imp"],
        peak_stop_force_N=st["F"],
        t_lift_off=getattr(exc, "t_lift", None),
    )


def _divided_event(ev, t0, deriv0):
    """Event g(t, y)/(t - t0), continuous at t0 with value dg/dt(t0)."""

    def g(tt, y):
        dt_ = tt - t0
        if dt_ <= 0.0:
            return deriv0
        return ev(tt, y) / dt_

    g.terminal = getattr(ev, "terminal", False)
    g.direction = getattr(ev, "direction", 0.0)
    return g


def _find_breakaway_vertical(exc, mdl, x, zone, t_s, t_end):
    """First t >= t_s with |c ag(t) + s(t) Fr(x)| > F_D(t) on a record with a vertical (x frozen):
    both sides linear between samples (and up to t_end, a lift-off between samples), the root
    of sgn(H) H - F_D(t) between the last point inside and the first outside.

    Returns (t_b or None, max |ag| over the stick interval, time of that max).
    """
    F_D, c = mdl.F_D, mdl.c
    Fr = mdl.Fr(x, zone)

    def H(t):
        return c * exc.ag(t) + exc.s_at(t) * Fr

    def B(t):
        return F_D * exc.s_at(t) if exc.normal else F_D

    def excess(t):
        return abs(H(t)) - B(t)

    amax, tamax = abs(exc.ag(t_s)), t_s
    if excess(t_s) > 0.0:
        return t_s, amax, tamax
    times = exc.times[(exc.times > t_s) & (exc.times <= t_end)]
    if times.size == 0 or times[-1] < t_end:
        times = np.append(times, t_end)
    tp = t_s
    for tk in times:
        tk = float(tk)
        if excess(tk) > 0.0:
            sg = math.copysign(1.0, H(tk))
            phi_p, phi_k = sg * H(tp) - B(tp), sg * H(tk) - B(tk)
            tau = min(max(-phi_p / (phi_k - phi_p), 0.0), 1.0)
            tb = tp + tau * (tk - tp)
            for _ in range(64):  # make sure the bearing really is past the threshold
                if excess(tb) > 0.0 or tb >= tk:
                    break
                tb = float(np.nextafter(tb, np.inf))
            if abs(exc.ag(tb)) > amax:
                amax, tamax = abs(exc.ag(tb)), tb
            return tb, amax, tamax
        if abs(exc.ag(tk)) > amax:
            amax, tamax = abs(exc.ag(tk)), tk
        tp = tk
    return None, amax, tamax


def _find_breakaway(exc, mdl, x, zone, t_s, t_end, F_extra=0.0):
    """First t >= t_s with |c ag(t) + Fr(x) + F_extra| > F_D (x frozen; F_extra: a stop's spring).

    Returns (t_b or None, max |ag| over the stick interval, time of that max).
    """
    F_D, c = mdl.F_D, mdl.c
    Fr = mdl.Fr(x, zone) + F_extra

    def excess(t):
        return abs(c * exc.ag(t) + Fr) - F_D

    def nudge(tb):
        # make sure the bearing really is past the breakaway threshold
        for _ in range(64):
            if excess(tb) > 0.0 or tb >= t_end:
                return tb
            tb = np.nextafter(tb, np.inf)
        step = 1e-15 * max(1.0, abs(tb))
        while excess(tb) <= 0.0 and tb < t_end:
            tb += step
            step *= 2.0
        return min(tb, t_end)

    a0 = exc.ag(t_s)
    amax, tamax = abs(a0), t_s
    if excess(t_s) > 0.0:
        return t_s, amax, tamax

    if isinstance(exc, _Record):
        times, a = exc.times, exc.a
        k0 = int(np.searchsorted(times, t_s, side="right"))
        if k0 >= times.size:
            return None, amax, tamax
        H = c * a[k0:] + Fr
        over = np.nonzero(np.abs(H) > F_D)[0]
        if over.size == 0:
            seg = np.abs(a[k0:])
            j = int(np.argmax(seg))
            if seg[j] > amax:
                amax, tamax = float(seg[j]), float(times[k0 + j])
            return None, amax, tamax
        k = k0 + int(over[0])
        if k > k0:
            seg = np.abs(a[k0:k])
            j = int(np.argmax(seg))
            if seg[j] > amax:
                amax, tamax = float(seg[j]), float(times[k0 + j])
        tp = max(float(times[k - 1]), t_s)
        Hp = c * exc.ag(tp) + Fr
        Hk = float(H[k - k0])
        target = math.copysign(F_D, Hk)
        if Hk == Hp:
            tb = float(times[k])
        else:
            tau = (target - Hp) / (Hk - Hp)
            tau = min(max(tau, 0.0), 1.0)
            tb = tp + tau * (float(times[k]) - tp)
        tb = nudge(tb)
        ab = abs(exc.ag(tb))
        if ab > amax:
            amax, tamax = ab, tb
        return tb, amax, tamax

    # harmonic: fine scan + Brent
    h = exc.scan_h
    chunk = 4000
    t_lo = t_s
    while t_lo < t_end:
        tg = t_lo + h * np.arange(0, chunk + 1)
        tg = tg[tg < t_end]
        if t_lo + h * chunk >= t_end:
            tg = np.append(tg, t_end)
        if tg.size < 2:
            break
        agv = exc.ag_vec(tg)
        exc_v = np.abs(c * agv + Fr) - F_D
        over = np.nonzero(exc_v > 0.0)[0]
        last = int(over[0]) if over.size else tg.size - 1
        seg = np.abs(agv[: last + 1])
        j = int(np.argmax(seg))
        if seg[j] > amax:
            amax, tamax = float(seg[j]), float(tg[j])
            if 0 < j < last:  # refine the interior maximum of |ag|
                res = minimize_scalar(lambda tt: -abs(exc.ag(tt)),
                                      bounds=(tg[j - 1], tg[j + 1]),
                                      method="bounded",
                                      options=dict(xatol=1e-13))
                if -res.fun > amax:
                    amax, tamax = float(-res.fun), float(res.x)
        if over.size:
            i = int(over[0])
            a_, b_ = float(tg[i - 1]), float(tg[i])
            tb = brentq(excess, a_, b_, xtol=1e-15, rtol=4 * np.finfo(float).eps,
                        maxiter=200)
            tb = nudge(tb)
            ab = abs(exc.ag(tb))
            if ab > amax:
                amax, tamax = ab, tb
            return tb, amax, tamax
        t_lo = float(tg[-1])
        if t_lo >= t_end:
            break
    return None, amax, tamax


# --------------------------------------------------------------------------
# public API
# --------------------------------------------------------------------------
def reference_simulate(*, m, theta_u_deg, theta_l_deg, F_D, R, d, R_m=0.0,
                       beta=0.0, harmonic=None, record=None, rtol=1e-10,
                       atol=1e-13, max_step=None, method="DOP853", stop=None,
                       vertical=None, friction_model="constant"):
    """Reference time-history of an SRB / IRM-SRB / ARI-SRB, exact Coulomb friction.

    Parameters
    ----------
    m : mass of protected object + upper plate [kg]
    theta_u_deg, theta_l_deg : sloping angles of upper / lower plates [deg]
    F_D : friction damping force [N]
    R : arc curvature radius [m];  d : half-width of the arc rolling range [m]
    R_m : roller-to-object mass ratio m_r/m;  beta : inertance ratio b/m
    harmonic : dict(A_g_mps2=..., T_g=..., T_0=None, T=None), eq. (16);
               defaults T_0 = 25 T_g, T = 200 T_g.
    record : dict(dt=..., accel_mps2=array) -- piecewise linear between
             samples, simulation ends at the last sample.
    Exactly one of ``harmonic`` / ``record`` must be given.
    vertical : z_g'' [m/s^2] (up positive) at the record's samples, or None;
    friction_model : "constant" (F_D fixed) or "normal" (F_D times g_eff / g).
    Initial state: x = 0, x' = 0 (stuck) at t = 0.

    Returns a dict with keys peak_acceleration_mps2, peak_displacement_m,
    n_reversals, n_sticks, n_breakaways, n_transitions, t_end, x_end, v_end,
    events (list of (t, kind, x), kind in {"stick", "breakaway", "reversal",
    "enter_slope", "enter_arc"}), plus the extras t_peak_acceleration and
    peak_acceleration_after_ramp_mps2 (harmonic only: peak over t >= T_0;
    during a stick the max of |x_g''| is only tracked on the whole stick
    interval, so a stick straddling T_0 counts in the whole-history peak only).
    """
    if (harmonic is None) == (record is None):
        raise ValueError("give exactly one of harmonic= or record=")
    model = _Model(m, theta_u_deg, theta_l_deg, F_D, R, d, R_m, beta)
    if harmonic is not None:
        exc = _Harmonic(**harmonic)
    else:
        exc = _Record(record["dt"], record["accel_mps2"], vertical, friction_model == "normal")
    return _simulate(model, exc, rtol=rtol, atol=atol, max_step=max_step,
                     method=method, stop=stop,
                     window_start=exc.T_0 if harmonic is not None else None)


# --------------------------------------------------------------------------
# pre-slip friction (docs/model.md, "Pre-slip friction"), written from the model statement
# --------------------------------------------------------------------------
def reference_preslip(*, m, theta_u_deg, theta_l_deg, F_D, R, d, k0, R_m=0.0, beta=0.0,
                      harmonic=None, record=None, rtol=1e-10, atol=1e-13):
    """Reference time-history with an elastic-perfectly-plastic friction element of stiffness
    ``k0`` [N/m] in place of the ideal Coulomb one.

    The element force f is a third state: while |f| < F_D it is elastic, f' = k0 x'; when it
    reaches +-F_D with the motion loading it further, the element slips (f = F_D sgn x', Coulomb
    sliding); at the velocity zero of a slip it sticks again at f = +-F_D. The equation of motion
    is that of the paper with f in place of F_D sgn(x'):

        M x'' = -f - c x_g''(t) - Fr(x)

    Each smooth piece (between samples, events: f = +-F_D, x' = 0 in slip, |x| = d) is solved
    by solve_ivp (DOP853); peaks of |x'' + x_g''| at every solver step, every event and at the
    zeros of its derivative ((-f' - Fr'(x) x' + (M - c) x_g''')/M). Starts at rest, f = 0.
    Returns peak_acceleration_mps2, peak_displacement_m, x_end, v_end, f_end, events
    (list of (t, kind, x), kind in stick / breakaway / enter_slope / enter_arc).
    """
    if (harmonic is None) == (record is None):
        raise ValueError("give exactly one of harmonic= or record=")
    mdl = _Model(m, theta_u_deg, theta_l_deg, F_D, R, d, R_m, beta)
    exc = _Harmonic(**harmonic) if harmonic is not None else _Record(record["dt"], record["accel_mps2"])
    F_D, M, c, d, k0 = mdl.F_D, mdl.M, mdl.c, mdl.d, float(k0)
    t, x, v, f = 0.0, 0.0, 0.0, 0.0
    zone, s = 0, 0  # s: 0 elastic, +-1 slipping
    events = []
    peak = {"a": 0.0, "x": 0.0}

    def a_abs(tt, xx, ff, zz, ag):
        a = ag(tt)
        return (-ff - c * a - mdl.Fr(xx, zz)) / M + a

    while t < exc.t_end:
        t_stop = min(exc.next_break(t), exc.t_end)
        if t_stop <= t:
            break
        ag, agd = exc.funcs(t, t_stop)
        zz, ss = zone, s
        if len(events) > 3 and events[-1][0] == events[-3][0] == t:
            raise RuntimeError(f"stalled at {t}: {events[-4:]}, x={x}, v={v}, f={f}")
        kz = mdl.k_arc if zz == 0 else 0.0

        def rhs(tt, y, zz=zz, ss=ss, ag=ag):
            ff = y[2] if ss == 0 else F_D * ss
            return [y[1], (-ff - c * ag(tt) - mdl.Fr(y[0], zz)) / M, k0 * y[1] if ss == 0 else 0.0]

        evs = []
        if ss == 0:
            # the element reaches +F_D loading (f rising) or -F_D (f falling)
            def e_hi(tt, y):
                return y[2] - F_D

            def e_lo(tt, y):
                return y[2] + F_D

            e_hi.direction, e_lo.direction = 1.0, -1.0
            evs += [("slip+", e_hi), ("slip-", e_lo)]
        else:
            def e_v(tt, y, ss=ss):
                return y[1]

            e_v.direction = -ss
            evs.append(("stick", e_v))
        if zz == 0:
            def e_p(tt, y):
                return y[0] - d

            def e_m(tt, y):
                return y[0] + d

            e_p.direction, e_m.direction = 1.0, -1.0
            evs += [("slope+", e_p), ("slope-", e_m)]
        else:
            def e_b(tt, y, zz=zz):
                return y[0] - zz * d

            e_b.direction = -zz
            evs.append(("arc", e_b))
        for _, e in evs:
            e.terminal = True

        def e_j(tt, y, zz=zz, ss=ss, kz=kz, agd=agd):  # d a_abs / dt
            fd = k0 * y[1] if ss == 0 else 0.0
            return (-fd - kz * y[1] + (M - c) * agd(tt)) / M

        def e_x(tt, y):  # extrema of |x| (x' = 0: in the elastic regime no event of its own)
            return y[1]

        e_j.terminal = e_x.terminal = False
        sol = solve_ivp(rhs, (t, t_stop), [x, v, f], method="DOP853", rtol=rtol, atol=atol,
                        events=[e for _, e in evs] + [e_x, e_j])
        for y in sol.y_events[-2]:
            peak["x"] = max(peak["x"], abs(y[0]))
        for tt, y in zip(sol.t, sol.y.T):
            peak["a"] = max(peak["a"], abs(a_abs(tt, y[0], y[2] if ss == 0 else F_D * ss, zz, ag)))
            peak["x"] = max(peak["x"], abs(y[0]))
        for tt, y in zip(sol.t_events[-1], sol.y_events[-1]):
            peak["a"] = max(peak["a"], abs(a_abs(tt, y[0], y[2] if ss == 0 else F_D * ss, zz, ag)))
        t, (x, v, f) = float(sol.t[-1]), (float(u) for u in sol.y[:, -1])
        if ss != 0:
            f = F_D * ss
        if sol.status != 1:
            continue
        name = next(nm for (nm, _), te in zip(evs, sol.t_events) if len(te) and te[-1] == t)
        if name.startswith("slip"):
            s = 1 if name == "slip+" else -1
            f = F_D * s
            events.append((t, "breakaway", x))
        elif name == "stick":
            v, s = 0.0, 0
            events.append((t, "stick", x))
            # loaded on at once (the acceleration still in the slip direction): slip on
            if ss * rhs(t, [x, v, f], zone, 0)[1] > 0.0:
                s = ss
                events.append((t, "breakaway", x))
        elif name.startswith("slope"):
            x = d if name == "slope+" else -d
            zone = 1 if name == "slope+" else -1
            events.append((t, "enter_slope", x))
        else:
            x = zone * d
            zone = 0
            events.append((t, "enter_arc", x))
        peak["a"] = max(peak["a"], abs(a_abs(t, x, f if s == 0 else F_D * s, zone, ag)))
    return {"peak_acceleration_mps2": peak["a"], "peak_displacement_m": peak["x"], "x_end": x,
            "v_end": v, "f_end": f if s == 0 else F_D * s, "events": events}
