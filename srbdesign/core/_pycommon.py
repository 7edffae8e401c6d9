"""Helpers every Python kernel twin shares: the restoring force and the event time (the twins
of ``restoring`` and ``event_time`` in ``_ckernel.c``), the result accumulator :class:`Result`
(``srb_result``) and the types the twins' signatures name. A leaf but for the kernel's contract
module (itself a leaf), so the twins that call it import one way.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from typing import Protocol

import numpy as np
import numpy.typing as npt

from srbdesign.core.kernel_contract import STATUS_BUDGET, STATUS_OK, STATUS_STALLED, KernelResult

#: how a sub-step ends: ``(kind, tn, xn, vn, a_left, r_left, snew)`` (as ``srb_step`` in C)
Step = tuple[int, float, float, float, float, float, int]
#: an array of float64 (a history column, the sample times of a record)
Floats = npt.NDArray[np.float64]
_INT64_MAX = 2**63 - 1  # INT64_MAX: no work budget


class Bearing(Protocol):
    """What the twins read of ``srb_problem``: the bearing (eqs 10-15), its end stop and pre-slip
    friction; ``_pykernel.Problem`` and the vertical twin's problem scaled to an instant."""

    M: float
    c: float
    F_D: float
    k: float
    F_slope: float
    d: float
    stop_D: float
    stop_k: float
    stop_c: float
    k0: float


class RowCursor(Protocol):
    """The harmonic path's history rows still to be written (``row_cursor``; ``_pyharmonic``)."""

    t: Floats
    ag: Floats
    n: int
    j: int

    def emit_rows(self, p: Bearing, r: Result, tn: float, X: Sequence[float] | None, V: Sequence[float] | None,
                  nx: int, x: float, mode: int, zone: int, tc: float) -> None: ...




class Result:
    """``srb_result``: the event log, the histories, the peaks and the energies."""

    __slots__ = ("Et", "Ek", "Ex", "Ev", "Ht", "Hx", "Hv", "Ha", "peak_a", "t_peak_a", "peak_x",
                 "t_peak_x", "peak_v", "peak_rel_a", "W_in", "E_f", "side", "on", "n_impacts",
                 "peak_v_impact", "peak_F_stop", "W_stop", "xa", "fa")
    Et: list[float]  # the event log: times [s], kinds (EV_*), x [m], x' [m/s]
    Ek: list[int]
    Ex: list[float]
    Ev: list[float]
    Ht: list[float]  # the histories: t [s], x [m], x' [m/s], x'' + f [m/s^2]
    Hx: list[float]
    Hv: list[float]
    Ha: list[float]

    def __init__(self, t0: float, a0: float) -> None:
        self.Et, self.Ek, self.Ex, self.Ev = [], [], [], []
        self.Ht, self.Hx, self.Hv, self.Ha = [], [], [], []
        self.peak_a, self.t_peak_a = abs(a0), t0
        self.peak_x, self.t_peak_x = 0.0, t0
        self.peak_v = 0.0
        self.peak_rel_a = 0.0
        self.W_in = 0.0
        self.E_f = 0.0
        # the end stop (state.stop, state.stop_on of _ckernel.c, kept here) and its results
        self.side = 0
        self.on = 0
        self.n_impacts = 0
        self.peak_v_impact = 0.0
        self.peak_F_stop = 0.0
        self.W_stop = 0.0
        self.xa = self.fa = 0.0  # pre-slip friction: the element's anchor (state.xa, state.fa in C)

    def push_event(self, t: float, kind: int, x: float, v: float) -> None:
        self.Et.append(t)
        self.Ek.append(kind)
        self.Ex.append(x)
        self.Ev.append(v)

    def push_row(self, t: float, x: float, v: float, a: float) -> None:
        self.Ht.append(t)
        self.Hx.append(x)
        self.Hv.append(v)
        self.Ha.append(a)

    def note_peak_a(self, a: float, t: float) -> None:
        if abs(a) > self.peak_a:
            self.peak_a = abs(a)
            self.t_peak_a = t

    def note_peak(self, a_left: float, r_left: float, x: float, v: float, t: float) -> None:
        """The peaks at the end of a sub-step (left limits)."""
        self.note_peak_a(a_left, t)
        if abs(x) > self.peak_x:
            self.peak_x = abs(x)
            self.t_peak_x = t
        if abs(v) > self.peak_v:
            self.peak_v = abs(v)
        if abs(r_left) > self.peak_rel_a:
            self.peak_rel_a = abs(r_left)

    def stopped(self, stop_above: float) -> bool:
        """The running peak acceleration has passed ``stop_above`` (``stopped`` in C)."""
        return stop_above > 0.0 and self.peak_a > stop_above

    def result(self, status: int, x_end: float, v_end: float, n_steps: int, mode: int = 0,
               zone: int = 0, t_end: float | None = None) -> KernelResult:
        """The :class:`KernelResult` (``t_end``: the time the run reached)."""
        f8 = np.float64
        return KernelResult(
            status, np.array(self.Ht, f8), np.array(self.Hx, f8), np.array(self.Hv, f8),
            np.array(self.Ha, f8), np.array(self.Et, f8), np.array(self.Ek, np.int64),
            np.array(self.Ex, f8), np.array(self.Ev, f8), self.peak_a, self.t_peak_a, self.peak_x,
            self.t_peak_x, self.peak_v, self.peak_rel_a, x_end, v_end, self.W_in, self.E_f, n_steps,
            self.n_impacts, self.peak_v_impact, self.peak_F_stop, self.W_stop, self.side if self.on else 0,
            int(mode), int(zone), int(self.side), self.xa, self.fa, t_end=t_end,
        )


def restoring(p: Bearing, r: Result, x: float, v: float, zone: int) -> float:
    """``restoring``: eqs (20)-(22), and an end stop's F_s = k_s (x - s D_s) + c_s x' in contact."""
    Fr = p.k * x if zone == 0 else p.F_slope * zone
    if r.on:
        Fr += p.stop_k * (x - r.side * p.stop_D) + p.stop_c * v
    return Fr


def fastest_rate(p: Bearing) -> float:
    """The fastest rate [1/s] a sub-step is cut to besides the interval and ``1/h_max`` (0 with
    neither): an end stop's contact (at most ``c_s/M + sqrt((k + k_s)/M)``) and the pre-slip
    elastic regime (at most ``sqrt((k_0 + k)/M)``); the stall guards count sub-steps at it too
    (``fastest_rate``)."""
    r = 0.0
    if p.stop_D > 0.0:
        r = p.stop_c / p.M + math.sqrt((p.k + p.stop_k) / p.M)
    if p.k0 > 0.0:
        r = max(r, math.sqrt((p.k0 + p.k) / p.M))
    return r


def run_budget(max_steps: int) -> int:
    """The work budget of the run in sub-steps (``run_budget``): ``max_steps`` (<= 0: none)."""
    return max_steps if max_steps > 0 else _INT64_MAX


def steps_allowed(left: int, guard_max: int) -> int:
    """How many sub-steps an interval may take (``steps_allowed``): its stall guard ``guard_max``,
    or ``left`` where fewer (the budget less the sub-steps taken and the fewest the later
    intervals need)."""
    return left if left < guard_max else guard_max


def past_allowed(guard: int, n_steps: int, cap_i: int, fast: float) -> tuple[int, int]:
    """A record interval's sub-step past its allowed count (``past_allowed``): ``(status,
    allowed)``, STATUS_BUDGET where ``n_steps`` pass ``cap_i``, STATUS_STALLED past the stall
    guard ``100000 + 2 fast`` (``fast = (te - ti) r_fast``), else STATUS_OK and the new count."""
    if n_steps > cap_i:
        return STATUS_BUDGET, 0
    guard_max = 100000 + int(min(2.0 * fast, 1e15))
    if guard > guard_max:
        return STATUS_STALLED, 0
    return STATUS_OK, steps_allowed(cap_i - (n_steps - guard), guard_max)


def event_time(tc: float, tau: float, te: float) -> float:
    """The time of an event found ``tau > 0`` after ``tc``: ``tc + tau``, but never ``tc`` itself.

    An event closer than half an ulp of ``tc`` (a breakaway whose holding force is a few nN short
    of F_D while it changes by MN/s, a grazing root) would round back to ``tc``, where the same
    forcing finds it again and the integrator stalls; it is taken at the next representable
    time instead, where the regime it starts holds (an error below one ulp of the time).
    """
    tn = tc + tau
    return math.nextafter(tc, te) if (tau > 0.0 and tn <= tc) else tn
