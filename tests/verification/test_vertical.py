"""Vertical ground motion (docs/vertical-model.md): the kernel of ``_ckernel_vertical.inc.c`` / ``_pyvertical``.

- An exact identity of the model: a constant vertical acceleration ``a0`` multiplies gravity by
  ``f = 1 + a0/g`` wherever it acts, which is the same as a bearing with ``theta_u, theta_l``
  times ``f``, ``R`` divided by ``f`` (``d`` given) and, with ``normal`` friction, ``F_D`` times
  ``f`` (eqs 10-15, 20-22: ``F_slope`` is linear in the slopes and in g, ``k_arc`` in g/R). The
  two runs share nothing in the arc range (the Taylor series of the Airy-type step against the
  record kernel's closed-form sinusoid), so they agree to round-off only.
- The energy balance with the vertical work term: ``W_in + W_v = E_f + M v^2/2 + s V(x)``.
- Lift-off located exactly on a synthetic vertical that crosses ``-g``.
"""

from __future__ import annotations

import dataclasses
import functools

import numpy as np
import pytest
from hypothesis import HealthCheck, example, given, settings
from hypothesis import strategies as st
from random_cases import bearings
from reference_ivp import reference_simulate
from vertical_cases import three_component, vertical_rows

from srbdesign.core import SampledExcitation, make_bearing, simulate
from srbdesign.errors import ParameterError
from srbdesign.units import G

BEARINGS = {
    # the design example's IRM/ARI form (one plate flat, eqs 13/15, 20/22) and both plates sloped
    "ari-flat": dict(m=1000.0, theta_u_deg=0.0, theta_l_deg=3.0, F_D=550.0, R=0.1, d=0.0105, R_m=0.005,
                     beta=0.24),
    "irm-sloped": dict(m=2000.0, theta_u_deg=1.5, theta_l_deg=2.5, F_D=500.0, R=0.15, d=0.012, R_m=0.2),
    "srb-recentring": dict(m=1000.0, theta_u_deg=0.0, theta_l_deg=8.0, F_D=200.0, R=0.1),
}


def noise(seed: int, n: int = 3000, dt: float = 0.01, pga_g: float = 0.5, smooth: int = 6) -> np.ndarray:
    """Smoothed white noise scaled to ``pga_g`` [g], in m/s^2."""
    rng = np.random.default_rng(seed)
    a = np.convolve(rng.standard_normal(n), np.ones(smooth) / smooth, mode="same")
    return a / np.abs(a).max() * pga_g * G


def bearing(name: str, friction_model: str = "constant"):
    return dataclasses.replace(make_bearing(**BEARINGS[name]), friction_model=friction_model)


@pytest.mark.parametrize("friction_model", ["constant", "normal"])
@pytest.mark.parametrize("a0_g", [0.4, 0.0, -0.3])
@pytest.mark.parametrize("name", list(BEARINGS))
def test_constant_vertical_is_the_scaled_bearing(name, a0_g, friction_model):
    """Tolerance 1e-10 relative on the peaks, the end state and every event time (event kinds
    exact): both runs solve the same equation to round-off (~1e-16 a step) by different
    arithmetic over ~3000 samples; an error grows at most through the event times, whose
    sensitivity to round-off is bounded by the ~1e3 ratio of the record's acceleration to its
    rate over a step. Seen: 4.3e-12 (peak acceleration), 6e-14 (event times)."""
    a = noise(7)
    b = bearing(name, friction_model)
    f = 1.0 + a0_g
    scaled = dataclasses.replace(b, theta_u=b.theta_u * f, theta_l=b.theta_l * f, R=b.R / f,
                                 F_D=b.F_D * f if friction_model == "normal" else b.F_D, friction_model="constant")
    rv = simulate(b, SampledExcitation(0.01, a, vertical=np.full(a.size, a0_g * G)))
    rs = simulate(scaled, SampledExcitation(0.01, a))
    assert rv.lift_off_time is None and rv.min_normal_force_ratio == pytest.approx(f, rel=1e-15)
    assert rv.event_t.size > 20 and rv.count("enter_slope") > 0  # it moved, into the sloped range
    np.testing.assert_array_equal(rv.event_kind, rs.event_kind)
    np.testing.assert_allclose(rv.event_t, rs.event_t, rtol=1e-10)
    scale = {"x": rs.peak_displacement, "v": rs.peak_velocity, "a": rs.peak_acceleration}
    for name_, unit in (("peak_acceleration", "a"), ("peak_displacement", "x"), ("peak_velocity", "v"),
                        ("peak_relative_acceleration", "a"), ("x_end", "x"), ("v_end", "v")):
        assert abs(getattr(rv, name_) - getattr(rs, name_)) <= 1e-10 * scale[unit], name_
    for name_ in ("input_work", "friction_work"):
        assert getattr(rv, name_) == pytest.approx(getattr(rs, name_), rel=1e-10)
    assert rv.vertical_work == 0.0  # s' = 0: no work on the vertical


def _energy_error(r) -> float:
    lhs = r.input_work + r.vertical_work
    rhs = r.friction_work + r.kinetic_energy + r.potential_energy
    return abs(lhs - rhs) / r.input_work


@pytest.mark.parametrize("friction_model", ["constant", "normal"])
@pytest.mark.parametrize("name", list(BEARINGS))
def test_energy_balance_with_vertical_work(name, friction_model):
    """``-c \\int x_g'' x' dt + \\int s' V(x) dt = \\int F_D(t) |x'| dt + M v^2/2 + s V(x)`` at the
    end (``s = g_eff/g``, ``V`` the potential of eqs 20-22): each term in closed form (the arc
    range's by the series' exact polynomial integrals). Tolerance 1e-9 of the input work (the
    core's energy tests take 1e-6, the brief's figure; seen ~1e-14 here). A vertical of 0.7 g
    changes the normal force by +-70 %: the vertical work is not negligible."""
    b = bearing(name, friction_model)
    r = simulate(b, SampledExcitation(0.01, noise(3, 4000, pga_g=0.6), vertical=noise(4, 4000, pga_g=0.7)),
                 store_history=False, energy_terms=True)
    assert r.lift_off_time is None and r.count("enter_slope") > 0
    assert abs(r.vertical_work) > 1e-5 * r.input_work
    assert _energy_error(r) <= 1e-9


def test_lift_off_is_located_on_the_linear_piece():
    """z_g'' = -1.5 g (t - 1)/1 s from t = 1 s: g_eff = g (1 - 1.5 (t - 1)) reaches 0 at
    t = 1 + 1/1.5 s exactly, inside the sample interval [1.66, 1.67]; the run ends there
    (1 ulp: one division and one product of the linear piece), reports it, ``min g_eff/g = 0``,
    no end state, and nothing after it (a run of the record cut at that time gives the same
    peaks). Tolerance: 4 ulp of the time."""
    dt = 0.01
    n = 301
    t = np.arange(n) * dt
    a = noise(5, n, pga_g=0.3)
    z = np.where(t > 1.0, -1.5 * G * (t - 1.0), 0.0)
    b = bearing("ari-flat", "normal")
    r = simulate(b, SampledExcitation(dt, a, vertical=z))
    t_lift = 1.0 + 1.0 / 1.5
    assert r.lift_off and r.lift_off_time == pytest.approx(t_lift, rel=4 * np.finfo(float).eps)
    assert r.min_normal_force_ratio == 0.0 and r.normal_force_ratio_end == 0.0
    assert r.end_state is None and r.t[-1] == r.lift_off_time and np.all(r.event_t <= t_lift)
    assert r.summary()["lift_off"] and r.summary()["t_lift_off_s"] == r.lift_off_time
    # nothing past it: the record up to the last sample before it gives the same history there
    i = int(np.searchsorted(t, t_lift)) - 1
    cut = simulate(b, SampledExcitation(dt, a[:i + 1], vertical=z[:i + 1]))
    assert cut.lift_off_time is None
    np.testing.assert_array_equal(cut.x, r.x[:cut.x.size])
    assert r.peak_displacement >= cut.peak_displacement


def test_lift_off_at_the_first_sample_and_no_stops():
    """g_eff <= 0 at t = 0 ends the run before it starts; end stops with a vertical are refused,
    naming the record (the stop model is not scaled with g_eff)."""
    a = noise(1, 100)
    r = simulate(bearing("ari-flat"), SampledExcitation(0.01, a, vertical=np.full(100, -1.2 * G)))
    assert r.lift_off_time == 0.0 and r.min_normal_force_ratio == pytest.approx(-0.2)
    assert r.event_t.size == 0 and r.peak_displacement == 0.0
    from srbdesign.core.stops import make_stop

    stopped = bearing("ari-flat").with_stop(make_stop(0.2, 1e6))
    with pytest.raises(ParameterError, match="end stops under the vertical record"):
        simulate(stopped, SampledExcitation(0.01, a, vertical=np.zeros(100), name="NF-9"))


def test_pre_slip_friction_under_a_vertical_is_refused():
    """The elastic-plastic friction element (docs/model.md, pre-slip friction) is not integrated
    with g_eff(t): a bearing with friction_stiffness under a vertical record is refused, naming
    both, rather than run as if the vertical were absent; without the vertical it runs."""
    a = noise(2, 100)
    pre = dataclasses.replace(bearing("ari-flat"), friction_stiffness=1e7)
    with pytest.raises(ParameterError, match="pre-slip friction .friction_stiffness. under the vertical record"):
        simulate(pre, SampledExcitation(0.01, a, vertical=np.zeros(100), name="NF-9"))
    assert simulate(pre, SampledExcitation(0.01, a)).peak_displacement > 0.0


def _real_params():
    rows = vertical_rows()[::7]
    if not rows:
        return [pytest.param(None, id="no-shared", marks=pytest.mark.skip(
            reason="shared vertical records not found (../shared/records/vertical)"))]
    return [pytest.param(row, id=row["id"]) for row in rows]


@pytest.mark.shared
@pytest.mark.parametrize("row", _real_params())
def test_energy_balance_on_real_verticals(row):
    """The same balance (1e-9 of the input work) on real three-component records."""
    dt, a, z = three_component(row)
    for friction_model in ("constant", "normal"):
        r = simulate(bearing("ari-flat", friction_model), SampledExcitation(dt, a, vertical=z),
                     store_history=False, energy_terms=True)
        assert r.lift_off_time is None
        assert _energy_error(r) <= 1e-9


@pytest.mark.parametrize("backend", ["c", "python"])
def test_vertical_work_only_when_asked_changes_nothing_else(backend, monkeypatch):
    """The vertical work is a diagnostic: a run that does not compute it (``energy_terms`` off,
    the default without histories) has every other number of the run that does, bit for bit
    (exact equality: no motion reads W_v), and reports it as None, never as a wrong 0; the
    default with histories computes it. Both kernels (the agreement tests compare them)."""
    from srbdesign.core import _kernel

    if backend == "c" and _kernel.backend() != "c":
        pytest.skip("C kernel not built")
    monkeypatch.setenv("SRBDESIGN_KERNEL", backend)
    a, z = noise(21, n=1500), noise(22, n=1500, pga_g=0.6)
    exc = SampledExcitation(0.01, a, vertical=z)
    for friction_model in ("constant", "normal"):
        b = bearing("irm-sloped", friction_model)
        on = simulate(b, exc, store_history=False, energy_terms=True)
        off = simulate(b, exc, store_history=False)
        assert off.vertical_work is None and on.vertical_work is not None and on.vertical_work != 0.0
        assert simulate(b, exc).vertical_work == on.vertical_work
        for f in dataclasses.fields(on):
            if f.name not in ("vertical_work", "bearing", "end_state"):
                np.testing.assert_array_equal(getattr(off, f.name), getattr(on, f.name), err_msg=f.name)
        assert off.end_state == on.end_state


# --- against the independent DOP853 reference (reference_ivp.py with g_eff(t)) ----------------

@functools.lru_cache(maxsize=None)
def _window(row_id: str) -> tuple[float, np.ndarray, np.ndarray]:
    """600 samples of one real three-component record around its vertical peak."""
    row = next(r for r in vertical_rows() if r["id"] == row_id)
    dt, a, z = three_component(row)
    i0 = max(0, int(np.argmax(np.abs(z))) - 300)
    return dt, a[i0:i0 + 600], z[i0:i0 + 600]


@pytest.mark.shared
@settings(max_examples=30, deadline=None, derandomize=True, suppress_health_check=[HealthCheck.too_slow])
@given(kw=bearings, which=st.integers(0, 10**6), friction_model=st.sampled_from(["constant", "normal"]),
       scale=st.floats(0.5, 2.0))
@example(kw={"m": 100.0, "theta_u_deg": 0.0, "theta_l_deg": 1.0, "mu_star": 0.015625, "R": 0.75, "R_m": 0.0,
             "beta": 0.0}, which=4, friction_model="constant", scale=1.0)  # FF-6: a 0.95 ms stick
def test_against_reference_with_real_verticals(kw, which, friction_model, scale):
    """Random bearings (random_cases.bearings) under 600 samples of a real horizontal and its
    vertical (the shared PEER verticals, scaled by 0.5-2, so that some reach lift-off) against
    the DOP853 reference extended with g_eff(t): the peaks to 1e-9 relative and the event times
    to 1e-9 s, the tolerances of the record cases of test_against_reference.py (both solve the
    same piecewise-linear forcing; the reference to rtol 1e-10), events and lift-off alike."""
    rows = vertical_rows()
    if not rows:
        pytest.skip("shared vertical records not found (../shared/records/vertical)")
    dt, a, z = _window(rows[which % len(rows)]["id"])
    b = dataclasses.replace(make_bearing(**kw), friction_model=friction_model)
    core = simulate(b, SampledExcitation(dt, a, vertical=scale * z))

    def reference(max_step):
        return reference_simulate(m=b.m, theta_u_deg=kw["theta_u_deg"], theta_l_deg=kw["theta_l_deg"], F_D=b.F_D,
                                  R=b.R, d=b.d, R_m=b.R_m, beta=b.beta, record=dict(dt=dt, accel_mps2=a),
                                  vertical=scale * z, friction_model=friction_model, max_step=max_step)

    ref = reference(dt / 4)
    if len(ref["events"]) != core.event_t.size:
        ref = reference(dt / 40)
    # max_step: the reference finds events as sign changes between its own steps, so two zeros of
    # one event function inside one step cancel and both are missed: a long step in a frictionless
    # stretch spanned two velocity zeros 7.9 ms apart (R = 0.02 m), and a 5 ms step (dt / 4) a
    # velocity zero and its return of the sliding motion around a stick 0.95 ms long (FF-6,
    # m = 100 kg, theta_l = 1 deg, mu* = 1/64, R = 0.75 m: 93 events against the core's 95; 95, equal
    # to 1e-12 s, at dt / 20). So a reference that counts other events than the core is run again at
    # a tenth of its step: it still finds every event itself (an event the core invents, or one it
    # misses, still fails the comparison below), only its resolution is finer.
    assert (core.lift_off_time is None) == (ref["t_lift_off"] is None)
    if core.lift_off_time is not None:
        assert core.lift_off_time == pytest.approx(ref["t_lift_off"], rel=1e-12)
    assert core.peak_acceleration == pytest.approx(ref["peak_acceleration_mps2"], rel=1e-9)
    assert core.peak_displacement == pytest.approx(ref["peak_displacement_m"], rel=1e-9, abs=1e-15)
    kinds = {"stick": 1, "breakaway": 2, "reversal": 3, "enter_slope": 4, "enter_arc": 5}
    np.testing.assert_array_equal(core.event_kind, [kinds[e[1]] for e in ref["events"]])
    np.testing.assert_allclose(core.event_t, [e[0] for e in ref["events"]], rtol=0, atol=1e-9)


def test_a_run_continues_from_its_end_state_bit_for_bit():
    """The vertical kernel is causal as the record kernel is (a sample interval sees its samples
    and the state only): a run over the first part of a record, continued from its
    ``end_state`` over the rest (``_kernel.integrate_vertical(start=...)``), ends where the whole
    run ends, with the same events after the split, bit for bit (both friction models)."""
    from srbdesign.core import _kernel

    dt, n, k = 0.01, 2000, 1234
    t = np.arange(n) * dt
    a, z = noise(11, n, pga_g=0.6), noise(12, n, pga_g=0.5)
    s = (G + z) / G
    b = bearing("ari-flat")
    for normal in (False, True):
        args = (b.M, b.c, b.F_D, b.k_arc, b.F_slope, b.d, False)
        whole = _kernel.integrate_vertical(t, a, s, normal, *args)
        first = _kernel.integrate_vertical(t[:k + 1], a[:k + 1], s[:k + 1], normal, *args)
        rest = _kernel.integrate_vertical(t[k:], a[k:], s[k:], normal, *args, start=first.end_state(float(t[k])))
        assert (rest.x_end, rest.v_end, rest.mode_end, rest.zone_end) == (whole.x_end, whole.v_end, whole.mode_end,
                                                                          whole.zone_end)
        after = whole.event_t > t[k]
        np.testing.assert_array_equal(rest.event_t[rest.event_t > t[k]], whole.event_t[after])
        assert first.s_end == s[k] and rest.s_end == whole.s_end
        assert first.vertical_work + rest.vertical_work == pytest.approx(whole.vertical_work, rel=1e-12)
