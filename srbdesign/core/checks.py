"""Design checks an engineer signs (ASCE 7-16 Chapter 17), in SI units: pure numerics, no files, no printing.

- Property bounds (ASCE 7 section 17.2.8.4 style): :func:`srbdesign.core.models.property_cases`
  (used by :func:`srbdesign.core.beta_search.find_beta_interval`).
- Restoring force (ASCE 7 section 17.2.4.4 style): :func:`restoring_force_check`,
  ``[F_r(D) - F_r(D/2)] / W >= 0.025`` with ``F_r`` of eqs (10)-(15), (20)-(22).
- Re-centring: :func:`residual_displacement`, where the bearing comes to rest after a record.
- Inerter and hardware demand: :func:`inerter_demand`, ``b max|x_u''|`` and, through eq (19), the
  flywheel torque and speed; eq (19) itself: :func:`gear_ratio_of`, :func:`flywheel_mass`,
  :func:`gear_ratio`.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import TYPE_CHECKING

import numpy as np

from srbdesign.budgets import check_samples
from srbdesign.core import _kernel
from srbdesign.core.excitation import Harmonic, SampledExcitation
from srbdesign.core.models import Bearing, restoring_force
from srbdesign.errors import ParameterError, SrbdesignError
from srbdesign.units import G

if TYPE_CHECKING:
    from srbdesign.core.integrator import Response

#: ASCE 7 section 17.2.4.4: the restoring force at D exceeds that at D/2 by at least 0.025 W.
RESTORING_FORCE_REQUIRED = 0.025


# --- restoring force, ASCE 7 section 17.2.4.4 style -------------------------------------------

@dataclass(frozen=True)
class RestoringForceCheck:
    """``delta = [F_r(D) - F_r(D/2)] / W >= required``, W = m g; forces over W are [-].

    Attributes
    ----------
    D_m : design displacement D [m]; F_D_over_W : ``F_r(D)/W``; F_half_over_W : ``F_r(D/2)/W``;
    delta_over_W : their difference; required : 0.025; met : ``delta_over_W >= required``;
    constant_force : True when D/2 is already in the sloped range (``D/2 > d``): an SRB is a
    constant-force system there, so ``delta = 0`` and the check is not met by construction;
    the residual displacement is then the evidence of re-centring to bring instead.
    """

    D_m: float
    F_D_over_W: float
    F_half_over_W: float
    delta_over_W: float
    required: float
    met: bool
    constant_force: bool


def restoring_force_check(bearing: Bearing, D: float,
                          required: float = RESTORING_FORCE_REQUIRED) -> RestoringForceCheck:
    """The restoring-force check at design displacement ``D`` [m] (friction cancels in the difference).

    ``F_r`` is :func:`srbdesign.core.models.restoring_force` (eqs 10-15, 20-22); ``W = m g``.

    Raises
    ------
    ParameterError : D not a positive displacement.
    """
    if not (math.isfinite(D) and D > 0.0):
        raise ParameterError("D (design displacement)", D, "a positive displacement [m]")
    W = bearing.m * G
    full = restoring_force(bearing, D) / W
    half = restoring_force(bearing, 0.5 * D) / W
    delta = full - half
    return RestoringForceCheck(D, full, half, delta, required, delta >= required, 0.5 * D > bearing.d)


# --- re-centring: residual displacement ------------------------------------------------------

#: Default free-vibration time allowed after a record for the bearing to come to rest [s].
RESIDUAL_TIME_LIMIT = 120.0
#: First chunk of zero ground acceleration appended to a record [s]; doubled until the limit.
RESIDUAL_CHUNK = 15.0


@dataclass(frozen=True)
class Residual:
    """Where the bearing comes to rest after a record.

    Attributes
    ----------
    settled : True when the bearing stuck for good within the time limit (stuck, and the static
        restoring force ``|F_r(x)| <= F_D`` holds it with no ground motion)
    residual_displacement : ``|x_u|`` at rest [m]; None when it did not settle
    x_rest : signed rest position [m]; None when it did not settle
    t_rest : time it stuck for good [s] from the record's start; None when it did not settle
    x_end, v_end : state at the end of the last analysis [m], [m/s]
    free_time : zero-acceleration time analysed after the record [s]
    time_limit : the limit on that time [s]
    """

    settled: bool
    residual_displacement: float | None
    x_rest: float | None
    t_rest: float | None
    x_end: float
    v_end: float
    free_time: float
    time_limit: float


#: Relative margin on F_D by which the holding force must stay inside it for
#: :func:`residual_displacement` to take a run that ends stuck as at rest for good.
HOLD_MARGIN = 1e-9


def _held_after(bearing: Bearing, record: SampledExcitation, response: Response) -> bool:
    """Whether ``response`` (``simulate(bearing, record)`` from rest) ends stuck such that the
    zero tail cannot move it: stuck at the end (the last event a stick, or never moved, at zero
    velocity) and the holding force ``|c x_g'' + F_r(x)|`` within ``F_D (1 - HOLD_MARGIN)`` over
    the ramp of the ground acceleration from its last sample to zero and after it (eqs 20-22;
    ``F_r`` taken as the larger of both ranges' forces near ``|x| = d``)."""
    if response.v_end != 0.0 or response.stopped:
        return False
    if response.event_kind.size and int(response.event_kind[-1]) != _kernel.EV_STICK:
        return False
    x = response.x_end
    Fr = bearing.k_arc * abs(x)
    if abs(x) >= (1.0 - 1e-9) * bearing.d:
        Fr = max(Fr, bearing.F_slope)
    hold = bearing.F_D * (1.0 - HOLD_MARGIN)
    return Fr + bearing.c * abs(float(record.accel[-1])) <= hold and abs(restoring_force(bearing, x)) <= bearing.F_D


def residual_displacement(bearing: Bearing, record: SampledExcitation, *,
                          time_limit: float = RESIDUAL_TIME_LIMIT,
                          chunk: float = RESIDUAL_CHUNK, response: Response | None = None) -> Residual:
    """Continue ``record`` with zero ground acceleration until the bearing sticks for good.

    The record is followed by ``chunk`` [s] of zeros at its own time step, analysed with the
    kernel of :func:`srbdesign.core.integrator.simulate`; while the bearing is still moving at
    the end, the zero tail is doubled, up to ``time_limit`` [s] after the record. The bearing is
    at rest for good when its last event is a stick (or it never moved) and the static
    restoring force ``|F_r(x)| <= F_D``. Frictionless bearings never settle.

    The record runs once: the zeros are analysed from the record run's end state
    (:attr:`Response.end_state`), each doubling from the previous tail's end. The kernel is
    causal (each sample interval sees only its two samples and the state at its start), so this
    is, bit for bit, the run of ``record + zeros`` from rest. ``response``: the record's own run
    from rest (:func:`simulate`, no ``stop_above``), where at hand; else it is run here. Where it
    ends stuck with a holding force inside F_D over the zero tail (:func:`_held_after`) the zeros
    add no event, and its end is returned without analysing them (the same values).

    Raises
    ------
    ParameterError : a chunk or time limit that is not positive.
    BudgetError : the record and its longest zero tail (``time_limit`` at the record's step)
        above the memory or steps budget, refused before anything is allocated.
    """
    from srbdesign.core.integrator import budget_spent_error, simulate

    for name, value in (("residual time limit", time_limit), ("residual chunk", chunk)):
        if not (math.isfinite(value) and value > 0.0):
            raise ParameterError(name, value, "a positive time [s]")
    n = record.accel.size
    n_most = n + math.ceil(time_limit / record.dt)
    check_samples(n_most, f"the residual-displacement analysis ({time_limit:g} s of free vibration "
                  f"after record {record.name!r} at dt = {record.dt:g} s)", arrays=1)
    free = min(chunk, time_limit)
    t_last = float(np.float64(n - 1) * record.dt)
    if response is None or response.end_state is None or response.end_state.t != t_last:
        response = simulate(bearing, record, store_history=False)
    if _held_after(bearing, record, response):
        n_free = int(math.ceil(free / record.dt - 1e-9))
        t_rest = float(response.event_t[-1]) if response.event_kind.size else 0.0
        x = response.x_end
        return Residual(True, abs(x), x, t_rest, x, response.v_end, n_free * record.dt, time_limit)
    b = bearing
    stop = None if b.stop is None else b.stop.kernel(b.M)
    state = response.end_state
    assert state is not None  # a run without stop_above has one
    last = (int(response.event_kind[-1]), float(response.event_t[-1])) if response.event_kind.size else None
    done = 0  # zero samples analysed so far
    # one work budget for the analysis: the record's run and every zero tail share it, as the
    # count before the run (check_samples above) counts the record and its longest tail together
    spent = response.n_substeps
    last_accel = float(record.accel[-1])
    while True:
        n_free = int(math.ceil(free / record.dt - 1e-9))
        # samples n - 1 + done .. n - 1 + n_free of record + zeros, times as SampledExcitation's
        t = np.arange(n - 1 + done, n + n_free, dtype=float) * record.dt
        ag = np.zeros(t.size)
        if done == 0:
            ag[0] = last_accel
        k = _kernel.integrate(t, ag, b.M, b.c, b.F_D, b.k_arc, b.F_slope, b.d, False, stop=stop, start=state,
                              k0=0.0 if b.friction_stiffness is None else b.friction_stiffness,
                              budget=_kernel.max_steps() - spent)  # all spent: _kernel.max_steps makes it 1
        if k.status == _kernel.STATUS_BUDGET:  # the steps budget spent (an end stop held, say)
            raise budget_spent_error(b, k, t, t.size - 1.0, f"record {record.name!r} and its free vibration "
                                     "(the residual displacement)", before=spent)
        spent += k.n_substeps
        if k.status != _kernel.STATUS_OK:
            raise SrbdesignError(f"the integrator made no progress after record {record.name!r} "
                                 "(please report this case)")
        state, done = k.end_state(float(t[-1])), n_free
        if k.event_kind.size:
            last = (int(k.event_kind[-1]), float(k.event_t[-1]))
        free_time = n_free * record.dt
        last_stick = last is not None and last[0] == _kernel.EV_STICK
        at_rest = (last_stick or last is None) and k.v_end == 0.0
        if at_rest and abs(restoring_force(bearing, k.x_end)) <= bearing.F_D:
            t_rest = last[1] if last is not None else 0.0
            return Residual(True, abs(k.x_end), k.x_end, t_rest, k.x_end, k.v_end, free_time, time_limit)
        if free >= time_limit:
            return Residual(False, None, None, None, k.x_end, k.v_end, free_time, time_limit)
        free = min(2.0 * free, time_limit)


# --- inerter and hardware demand -------------------------------------------------------------

@dataclass(frozen=True)
class FlywheelDemand:
    """The inerter hardware of eq (19) under a response.

    Kinematics of the rack / gear train of Figure 8: the rack pinion turns by ``x_u / r_rp``, the
    gear wheel on its shaft drives the flywheel pinion, so the flywheel turns at
    ``omega = gamma_m x_u' / r_fw`` with ``gamma_m = r_gw r_fw / (r_rp r_fp)``; a disc of mass
    ``m_I`` has ``J = m_I r_fw^2 / 2``, whose kinetic energy ``J omega^2 / 2 = b x_u'^2 / 2`` is
    eq (19), ``b = m_I gamma_m^2 / 2``. The torque on the flywheel shaft is
    ``J omega' = b x_u'' r_fw / gamma_m`` (power ``T omega = b x_u'' x_u'``).

    Attributes
    ----------
    gamma_m : gear ratio [-]; flywheel_mass : m_I [kg]
    peak_torque : ``b max|x_u''| r_fw / gamma_m`` [N m]
    peak_angular_speed : ``gamma_m max|x_u'| / r_fw`` [rad/s]
    """

    gamma_m: float
    flywheel_mass: float
    peak_torque: float
    peak_angular_speed: float


@dataclass(frozen=True)
class InerterDemand:
    """Peak inerter force and relative motion of one response.

    Attributes
    ----------
    inertance : b = beta m [kg]
    peak_relative_acceleration : ``max|x_u''|`` [m/s^2]; peak_relative_velocity : ``max|x_u'|`` [m/s]
    peak_inerter_force : ``b max|x_u''|`` [N]
    flywheel : the eq (19) hardware demand (with gear radii), else None
    """

    inertance: float
    peak_relative_acceleration: float
    peak_relative_velocity: float
    peak_inerter_force: float
    flywheel: FlywheelDemand | None = None


def inerter_demand(response: Response, excitation: Harmonic | SampledExcitation, *,
                   gear_radii: tuple[float, float, float, float] | None = None) -> InerterDemand:
    """Peak inerter force ``b max|x_u''|`` [N] and relative velocity [m/s] (eqs 19-22).

    ``gear_radii = (r_gw, r_rp, r_fp, r_fw)`` [m], as in
    :func:`gear_ratio_of`, adds the flywheel torque [N m] and angular speed
    [rad/s] they imply through eq (19) (see :class:`FlywheelDemand`).

    Raises
    ------
    ParameterError : a radius that is not positive; a response without the integrator's exact
    peaks (``peak_relative_acceleration``, ``peak_velocity``: every :func:`simulate` sets them).
    """
    acc, vel = response.peak_relative_acceleration, response.peak_velocity
    if acc is None or vel is None:
        raise ParameterError("response", "no exact peaks", "a response of srbdesign.core.simulate")
    b = response.bearing.inertance
    force = b * acc
    flywheel = None
    if gear_radii is not None:
        r_fw = gear_radii[3]
        gamma = gear_ratio_of(*gear_radii)
        flywheel = FlywheelDemand(gamma, flywheel_mass(b, gamma), force * r_fw / gamma, gamma * vel / r_fw)
    return InerterDemand(b, acc, vel, force, flywheel)


# --- eq (19): the inerter as hardware -----------------------------------------------------------

def gear_ratio_of(r_gw: float, r_rp: float, r_fp: float, r_fw: float) -> float:
    """Eq (19): ``gamma_m = (r_gw r_fw) / (r_rp r_fp)`` from the gear-wheel, rack-pinion,
    flywheel-pinion and flywheel radii [m]."""
    for name, r in (("r_gw", r_gw), ("r_rp", r_rp), ("r_fp", r_fp), ("r_fw", r_fw)):
        if not (math.isfinite(r) and r > 0):
            raise ParameterError(name, r, "a positive radius [m]")
    return (r_gw * r_fw) / (r_rp * r_fp)


def flywheel_mass(inertance: float, gamma_m: float) -> float:
    """Eq (19): ``b = (1/2) m_I gamma_m^2`` -> flywheel mass ``m_I = 2 b / gamma_m^2`` [kg]."""
    return 2.0 * inertance / gamma_m**2


def gear_ratio(inertance: float, m_I: float) -> float:
    """Eq (19) inverted: the gear ratio ``gamma_m = sqrt(2 b / m_I)`` a flywheel of mass m_I needs."""
    if not (math.isfinite(m_I) and m_I > 0):
        raise ParameterError("flywheel_mass", m_I, "a positive mass [kg]", option="flywheel_mass")
    return math.sqrt(2.0 * inertance / m_I)
