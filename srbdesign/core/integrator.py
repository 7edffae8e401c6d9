"""``simulate(bearing, excitation) -> Response``: the numerical core of srbdesign.

The work is done by the closed-form kernel in :mod:`srbdesign.core._kernel` (C, loaded with
ctypes, or its plain-Python twin where the C was not built); this module wraps it in result
objects.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from srbdesign.budgets import BYTES_PER_SAMPLE, MEMORY_MB, STEPS
from srbdesign.core import _kernel
from srbdesign.core.excitation import Harmonic, SampledExcitation
from srbdesign.core.models import Bearing
from srbdesign.errors import BudgetError, ParameterError, SrbdesignError
from srbdesign.units import G

Excitation = Harmonic | SampledExcitation


@dataclass(frozen=True)
class Event:
    """One regime change: ``kind`` in stick, breakaway, reversal, enter_slope, enter_arc."""

    t: float  #: time [s]
    kind: str
    x: float  #: displacement x_u [m]
    v: float  #: velocity x_u' [m/s]


@dataclass(frozen=True)
class Response:
    """Result of one response-history analysis.

    Histories are given at every excitation sample and at every event; at an event where the
    absolute acceleration jumps (friction reversal, stick) the time appears twice, with the
    left and the right limit.

    Attributes
    ----------
    t : times [s]; x : displacement x_u [m]; v : velocity [m/s];
    a_abs : absolute acceleration ``x_u'' + x_g''`` [m/s^2] (empty when histories were not kept)
    events : the event log
    peak_acceleration : ``max |x_u'' + x_g''|`` over the whole history [m/s^2], at ``t_peak_acceleration``
    peak_displacement : ``max |x_u|`` [m], at ``t_peak_displacement``
    peak_velocity : ``max |x_u'|`` [m/s]
    peak_relative_acceleration : ``max |x_u''|`` [m/s^2] (the inerter force is ``b`` times it)
    input_work : ``-c \\int x_g'' x_u' dt`` [J]; friction_work : ``\\int F_D |x_u'| dt`` [J]
    stopped : the run ended where its peak acceleration first exceeded ``simulate``'s
        ``stop_above``: every value is then that of the full run up to there
    kinetic_energy, potential_energy : at the end [J]
    """

    bearing: Bearing
    t: np.ndarray
    x: np.ndarray
    v: np.ndarray
    a_abs: np.ndarray
    event_t: np.ndarray
    event_kind: np.ndarray
    event_x: np.ndarray
    event_v: np.ndarray
    peak_acceleration: float
    t_peak_acceleration: float
    peak_displacement: float
    t_peak_displacement: float
    x_end: float
    v_end: float
    input_work: float
    friction_work: float
    n_substeps: int
    duration: float
    warnings: tuple[str, ...] = field(default=())
    peak_velocity: float | None = None  #: set by simulate; None where not computed
    peak_relative_acceleration: float | None = None
    stopped: bool = False  #: the run ended early, its peak acceleration past ``stop_above``
    impacts: int = 0  #: end stops: arrivals at ``|x_u| = D_s``
    peak_impact_velocity: float = 0.0  #: max ``|x_u'|`` at an arrival [m/s]
    peak_stop_force: float = 0.0  #: max ``|F_s|`` [N]
    stop_work: float = 0.0  #: work done on the stops, ``\int F_s x_u' dt`` [J] (dissipated + stored)
    stop_contact_end: int = 0  #: in contact at the end: the side (+1/-1), else 0
    #: the kernel's whole state at the last sample (None after a ``stop_above`` stop): a run from
    #: it over further samples continues this one bit for bit (``_kernel.integrate(start=...)``)
    end_state: _kernel.KernelState | None = None
    #: vertical ground motion (``SampledExcitation.vertical``; docs/vertical-model.md): the first time
    #: ``g_eff = g + z_g''`` reached 0 [s], where the run ended (nothing past it is computed), or None
    lift_off_time: float | None = None
    #: ``min g_eff / g`` over the run, exact on the piecewise-linear input [-] (None: no vertical)
    min_normal_force_ratio: float | None = None
    #: work of the vertical motion ``\int s'(t) V(x_u) dt``, ``s = g_eff/g`` [J]; None where
    #: ``simulate`` was not asked for it (``energy_terms``)
    vertical_work: float | None = 0.0
    normal_force_ratio_end: float = 1.0  #: ``g_eff / g`` where the run ended [-]

    @property
    def peak_acceleration_g(self) -> float:
        """``max |x_u'' + x_g''|`` [g]."""
        return self.peak_acceleration / G

    @property
    def peak_displacement_m(self) -> float:
        """``max |x_u|`` [m]."""
        return self.peak_displacement

    @property
    def left_arc_range(self) -> bool:
        """True when the roller entered the sloped rolling range (peak |x_u| > d)."""
        return self.peak_displacement > self.bearing.d

    @property
    def kinetic_energy(self) -> float:
        """``M v^2 / 2`` at the end [J] (translational, roller rotation and inerter)."""
        return 0.5 * self.bearing.M * self.v_end * self.v_end

    @property
    def potential_energy(self) -> float:
        """Energy stored by the restoring force at the end, ``\\int_0^x F_r dx`` [J] (under
        vertical motion at the gravity there: times ``normal_force_ratio_end``)."""
        return self.normal_force_ratio_end * potential_energy(self.bearing, self.x_end)

    @property
    def lift_off(self) -> bool:
        """True when ``g_eff`` reached 0 and the run ended there (``lift_off_time``)."""
        return self.lift_off_time is not None

    @property
    def friction_element_energy(self) -> float:
        """Pre-slip friction: the element's elastic energy ``f^2 / (2 k_0)`` at the end, else 0 [J]."""
        k0, s = self.bearing.friction_stiffness, self.end_state
        if k0 is None or s is None:
            return 0.0
        F_D = self.bearing.F_D
        f = s.mode * F_D if s.mode != 0 else min(max(s.anchor_f + k0 * (s.x - s.anchor_x), -F_D), F_D)
        return 0.5 * f * f / k0

    @property
    def stop_stored_energy(self) -> float:
        """``k_s (|x| - D_s)^2 / 2`` at the end, in contact, else 0 [J]."""
        stop = self.bearing.stop
        return 0.0 if stop is None else stop.stored_energy(self.x_end, self.stop_contact_end != 0)

    @property
    def stop_dissipated_energy(self) -> float:
        """Work the stops dissipated (their damping, and the spring energy of a release at
        ``F_s = 0``) [J]."""
        return self.stop_work - self.stop_stored_energy

    @property
    def stop_force(self) -> np.ndarray:
        """The contact force ``|F_s|`` at the history rows [N] (zeros without stops): ``k_s delta +
        c_s delta'`` where ``delta = |x| - D_s > 0`` and that is positive, the left limit 0 at an
        impact (the first of two rows at one time on ``|x| = D_s``)."""
        stop = self.bearing.stop
        if stop is None or self.x.size == 0:
            return np.zeros_like(self.x)
        sgn = np.sign(self.x)
        delta = np.abs(self.x) - stop.D_s
        F = stop.k_s * delta + stop.c_s(self.bearing.M) * sgn * self.v
        F = np.where((delta >= 0.0) & (F > 0.0), F, 0.0)
        first = np.zeros(self.t.size, dtype=bool)
        first[:-1] = (self.t[:-1] == self.t[1:]) & (delta[:-1] == 0.0)
        F[first] = 0.0
        return F

    @property
    def events(self) -> list[Event]:
        """The event log as objects."""
        names = _kernel.EVENT_NAMES
        return [Event(float(t), names[int(k)], float(x), float(v))
                for t, k, x, v in zip(self.event_t, self.event_kind, self.event_x, self.event_v)]

    def count(self, kind: str) -> int:
        """Number of events of one kind (``"reversal"``, ``"stick"``, ...)."""
        code = {v: k for k, v in _kernel.EVENT_NAMES.items()}[kind]
        return int(np.count_nonzero(self.event_kind == code))

    def summary(self) -> dict[str, Any]:
        """Peaks and counts for output (edge units)."""
        return {
            "peak_acceleration_g": self.peak_acceleration_g,
            "peak_displacement_m": self.peak_displacement,
            "t_peak_acceleration_s": self.t_peak_acceleration,
            "t_peak_displacement_s": self.t_peak_displacement,
            "left_arc_range": self.left_arc_range,
            "residual_displacement_m": self.x_end,
            "duration_s": self.duration,
            "events": {name: self.count(name) for code, name in _kernel.EVENT_NAMES.items()
                       if self.bearing.stop is not None or code < _kernel.EV_STOP_IMPACT},
            "energy_J": {
                "input": self.input_work,
                "friction": self.friction_work,
                "kinetic_end": self.kinetic_energy,
                "potential_end": self.potential_energy,
                **({"stop_dissipated": self.stop_dissipated_energy, "stop_stored_end": self.stop_stored_energy}
                   if self.bearing.stop is not None else {}),
                **({"vertical": self.vertical_work} if self.min_normal_force_ratio is not None else {}),
                **({"friction_element_end": self.friction_element_energy}
                   if self.bearing.friction_stiffness is not None else {}),
            },
            **({"lift_off": self.lift_off, "t_lift_off_s": self.lift_off_time,
                "min_normal_force_ratio": self.min_normal_force_ratio}
               if self.min_normal_force_ratio is not None else {}),
            **(self.stop_summary() if self.bearing.stop is not None else {}),
        }

    def stop_summary(self) -> dict[str, Any]:
        """The end-stop results at the edge units (JSON keys of every run and verify row)."""
        return {"impacts": self.impacts, "peak_impact_velocity_mps": self.peak_impact_velocity,
                "peak_stop_force_N": self.peak_stop_force, "stop_energy_J": self.stop_work}


def potential_energy(bearing: Bearing, x: float) -> float:
    """``\\int_0^x F_r(x') dx'`` [J] for the restoring force of eqs (20)-(22)."""
    ax = abs(x)
    k, d = bearing.k_arc, bearing.d
    if ax <= d:
        return 0.5 * k * ax * ax
    return 0.5 * k * d * d + bearing.F_slope * (ax - d)


def _check_harmonic_work(b: Bearing, h: Harmonic, store_history: bool) -> None:
    """Refuse an eq (16) run above the work or memory budget (:mod:`srbdesign.budgets`) before
    it starts, whoever the caller: the exact path takes ``T / max_substep`` sub-steps at least,
    the sampled one and every kept history ``samples_per_cycle`` points a cycle. An end stop's
    contact and pre-slip's elastic regime take sub-steps of ``1 / fastest rate`` besides, as
    long as the response stays there, which is not known before the run (a stop may never be
    touched): the kernel counts them against the same budget as it runs (:func:`budget_spent_error`)."""
    cycles = h.duration / h.T_g
    points = cycles * h.samples_per_cycle if (store_history or not h.exact) else 0.0
    substeps = h.duration / h.max_substep(math.sqrt(b.k_arc / b.M)) if h.exact else 0.0
    what = (f"the eq (16) run (T = {h.duration:g} s = {cycles:.3g} periods T_g = {h.T_g:g} s"
            f", {h.samples_per_cycle} samples a cycle)")
    STEPS.check(max(points, substeps), what)
    if store_history:
        MEMORY_MB.check(points * BYTES_PER_SAMPLE / 1e6, what)


def budget_spent_error(b: Bearing, k: _kernel.KernelResult, t: np.ndarray, fewest: float,
                       what: str, before: int = 0) -> BudgetError:
    """The refusal of a run the kernel ended at ``STATUS_BUDGET`` (its sub-steps taken and the
    fewest the rest needs past the steps budget): what it took by when, why its sub-steps are
    short (an end stop's contact, pre-slip's elastic regime: ``1 / fastest rate``), about how many
    it needs at the pace so far (at least ``fewest``, the count before the run) and, where it was
    in contact (elastic) when ended, how many going on so to the end; the message suggests the
    larger (both are estimates: the response decides). ``before``: sub-steps of the same budget
    taken by earlier runs of the request (the residual analysis's record and zero tails), added
    to every count."""
    t0, T = float(t[0]), float(t[-1])
    reached = (T if k.t_end is None else float(k.t_end)) - t0
    own = max(k.n_substeps - 1, 0)  # the kernel counts the refused sub-step, which it did not take
    taken = before + own
    pace = before + own * (T - t0) / reached if reached > 0.0 else 0.0
    fewest += before
    why, rate = [], 0.0
    if b.stop is not None:
        rate = b.stop.c_s(b.M) / b.M + math.sqrt((b.k_arc + b.stop.k_s) / b.M)
        held = ", in contact when ended" if k.stop_end != 0 else ""
        why.append(f"the end stops (k_s = {b.stop.k_s:.3g} N/m, zeta_s = {b.stop.zeta_s:.3g}) cut each sub-step "
                   f"in contact to 1/(c_s/M + sqrt((k + k_s)/M)) = {1.0 / rate:.2g} s{held}")
    if b.friction_stiffness is not None:
        elastic = math.sqrt((b.friction_stiffness + b.k_arc) / b.M)
        rate = max(rate, elastic)
        why.append(f"pre-slip friction (k_0 = {b.friction_stiffness:.3g} N/m) cuts each sub-step of its "
                   f"elastic regime to 1/sqrt((k_0 + k)/M) = {1.0 / elastic:.2g} s")
    # going on at the fastest rate where it was in contact (or elastic) when ended
    slow = k.stop_end != 0 or (b.friction_stiffness is not None and k.mode_end == 0)
    most = taken + rate * (T - t0 - reached) if slow else 0.0
    return STEPS.spent(taken, f"{what} by t = {t0 + reached:.4g} s of {T:.4g} s",
                       ": " + "; ".join(why) if why else "", max(pace, fewest, taken + 1.0), most)


def simulate(bearing: Bearing, excitation: Excitation, *, store_history: bool = True,
             stop_above: float | None = None, energy_terms: bool | None = None) -> Response:
    """Response of ``bearing`` to ``excitation``, from rest, with exact Coulomb stick-slip.

    Parameters
    ----------
    bearing : the SRB / IRM-SRB / ARI-SRB (:func:`srbdesign.core.models.make_bearing`)
    excitation : :class:`Harmonic` (eq 16) or :class:`SampledExcitation` (a record) [m/s^2]
    store_history : keep the time histories (off for sizing loops: only peaks are needed)
    stop_above : [m/s^2] or None; end the run as soon as the peak acceleration exceeds it
        (``Response.stopped``): a feasibility test ``peak <= stop_above`` needs no more
    energy_terms : compute every energy term: under vertical motion the vertical work
        (``Response.vertical_work``, else None), a diagnostic no motion depends on, which costs
        about a sixth of the run; None: with the histories (``store_history``)
    """
    b = bearing
    if not isinstance(b, Bearing):
        raise ParameterError("bearing", b, "a Bearing (srbdesign.make_bearing)")
    if not isinstance(excitation, (Harmonic, SampledExcitation)):
        raise ParameterError("excitation", excitation, "a Harmonic or a SampledExcitation")
    stop = 0.0 if stop_above is None else float(stop_above)
    if not stop >= 0.0:
        raise ParameterError("stop_above", stop_above, "a non-negative acceleration [m/s^2] or None")
    vertical = excitation.vertical if isinstance(excitation, SampledExcitation) else None
    if vertical is not None and b.stop is not None:
        raise ParameterError("end stops under the vertical record", getattr(excitation, "name", ""),
                             "a bearing without end stops: the end-stop model is not scaled with g_eff; "
                             "check the stops without the vertical (drop --vertical, keep --stop), or the "
                             "stroke with the vertical without them (drop --stop: compare the peak "
                             "displacement with the stop gap)")
    if vertical is not None and b.friction_stiffness is not None:
        raise ParameterError("pre-slip friction (friction_stiffness) under the vertical record",
                             getattr(excitation, "name", ""),
                             "ideal Coulomb friction (no friction_stiffness): the elastic-plastic element "
                             "is not integrated with g_eff(t)")
    stop_args = None if b.stop is None else b.stop.kernel(b.M)
    k0 = 0.0 if b.friction_stiffness is None else b.friction_stiffness  # pre-slip friction
    if isinstance(excitation, Harmonic):
        _check_harmonic_work(b, excitation, store_history)
    budget = _kernel.max_steps()  # the steps budget, once: its refusal (budget_spent_error) names the same
    if isinstance(excitation, Harmonic) and excitation.exact:
        t, ag = excitation.knots()
        h_max = excitation.max_substep(math.sqrt(b.k_arc / b.M))
        k = _kernel.integrate_harmonic(t, ag, excitation.A_g, excitation.T_g, excitation.ramp_time,
                                       b.M, b.c, b.F_D, b.k_arc, b.F_slope, b.d, bool(store_history),
                                       excitation.samples() if store_history else None, stop,
                                       h_max, stop_args, k0=k0, budget=budget)
        if k.status == _kernel.STATUS_BUDGET:
            raise budget_spent_error(b, k, t, excitation.duration / h_max,
                         f"the eq (16) run (T = {excitation.duration:g} s, T_g = {excitation.T_g:g} s)")
    elif vertical is not None:
        t, ag = excitation.samples()
        s = (G + vertical) / G  # g_eff / g at the samples, linear in between
        k = _kernel.integrate_vertical(t, np.ascontiguousarray(ag, dtype=np.float64), s,
                                       b.friction_model == "normal", b.M, b.c, b.F_D, b.k_arc, b.F_slope,
                                       b.d, bool(store_history), stop,
                                       energy=store_history if energy_terms is None else bool(energy_terms))
    else:
        t, ag = excitation.samples()
        k = _kernel.integrate(np.ascontiguousarray(t, dtype=np.float64), np.ascontiguousarray(ag, dtype=np.float64),
                              b.M, b.c, b.F_D, b.k_arc, b.F_slope, b.d, bool(store_history), stop, stop_args,
                              k0=k0, budget=budget)
        if k.status == _kernel.STATUS_BUDGET:
            name = repr(excitation.name) if isinstance(excitation, SampledExcitation) else "the sampled eq (16)"
            raise budget_spent_error(b, k, t, t.size - 1.0, f"the run of {name} ({t.size} samples)")
    if k.status not in (_kernel.STATUS_OK, _kernel.STATUS_STOPPED, _kernel.STATUS_LIFT_OFF):
        raise SrbdesignError(
            f"the integrator made no progress near t = {float(k.event_t[-1]) if k.event_t.size else 0.0:g} s "
            "(please report this case)"
        )
    return Response(
        bearing=b, t=k.t, x=k.x, v=k.v, a_abs=k.a_abs,
        event_t=k.event_t, event_kind=k.event_kind, event_x=k.event_x, event_v=k.event_v,
        peak_acceleration=k.peak_acceleration, t_peak_acceleration=k.t_peak_acceleration,
        peak_displacement=k.peak_displacement, t_peak_displacement=k.t_peak_displacement,
        x_end=k.x_end, v_end=k.v_end,
        input_work=k.input_work, friction_work=k.friction_work, n_substeps=k.n_substeps,
        duration=float(t[-1] - t[0]), warnings=b.warnings,
        peak_velocity=k.peak_velocity, peak_relative_acceleration=k.peak_relative_acceleration,
        stopped=k.status == _kernel.STATUS_STOPPED,
        impacts=k.n_impacts, peak_impact_velocity=k.peak_impact_velocity,
        peak_stop_force=k.peak_stop_force, stop_work=k.stop_work, stop_contact_end=k.stop_end,
        end_state=None if k.status != _kernel.STATUS_OK else k.end_state(float(t[-1])),
        **(_vertical_fields(k, t, s) if vertical is not None else {}),
    )


def _vertical_fields(k: _kernel.KernelResult, t: np.ndarray, s: np.ndarray) -> dict[str, Any]:
    """The :class:`Response` fields of a run under vertical motion: lift-off, ``min g_eff / g``
    over the run (at its samples and where it ended: the minimum of a piecewise-linear function),
    the vertical work and ``g_eff / g`` at the end."""
    t_end = float(k.t_end) if k.t_end is not None else float(t[-1])
    s_run = s if t_end >= t[-1] else s[t <= t_end]  # the whole record where the run reached its end
    return {"lift_off_time": k.t_lift_off, "vertical_work": k.vertical_work,
            "min_normal_force_ratio": min(float(s_run.min()), k.s_end),
            "normal_force_ratio_end": k.s_end}
