"""The platform-spectrum filter (srbdesign.core.platform_spectrum): analytic solutions, the
record spectrum of the ground motion itself, a frictionless arc range under a sine, and the
compiled filter against its numpy twin.
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from srbdesign.core import Harmonic, SampledExcitation, make_bearing, simulate
from srbdesign.core import platform_spectrum as ps
from srbdesign.core.spectrum import default_periods, response_spectrum


def chopra_step_peak(D, zeta):
    """Peak |u| omega^2 of an SDOF from rest under a step D of base acceleration (Chopra,
    Dynamics of Structures, Section 4.3): D (1 + exp(-pi zeta / sqrt(1 - zeta^2))) at the first
    velocity zero, t = pi / omega_d after the step."""
    return D * (1.0 + math.exp(-math.pi * zeta / math.sqrt(1.0 - zeta * zeta)))


@pytest.mark.parametrize("zeta", [0.0, 0.02, 0.05, 0.2])
@pytest.mark.parametrize("period", [0.02, 0.1, 0.5, 2.0])
def test_step_of_base_acceleration_gives_chopra_peak(zeta, period):
    # a jump row (two rows at t1, 0 then D), the input constant after it, and a row at the peak
    # time t1 + pi / omega_d: the filter is exact there, so the peak is Chopra's to round-off
    # (1e-12: a few operations of relative error eps each on O(1) numbers)
    D, t1 = 2.5, 0.3
    w = 2 * math.pi / period
    t_peak = t1 + math.pi / (w * math.sqrt(1 - zeta * zeta))
    t = np.array([0.0, 0.1, t1, t1, t_peak, t_peak + 0.37 * period])
    a = np.array([0.0, 0.0, 0.0, D, D, D])
    s = ps.history_spectrum(t, a, np.array([period]), zeta)
    assert s.psa[0] == pytest.approx(chopra_step_peak(D, zeta), rel=1e-12)
    assert s.sd[0] * w * w == pytest.approx(s.psa[0], rel=1e-15)


def test_a_jump_is_not_a_ramp():
    # the same rows without the repeated time (the step spread over 1 ms) excite a 0.01 s
    # oscillator less: the jump rows are taken as a jump, not smoothed
    period, zeta, D = 0.01, 0.05, 1.0
    w = 2 * math.pi / period
    tp = 0.3 + math.pi / (w * math.sqrt(1 - zeta**2))
    jump = ps.history_spectrum([0, 0.3, 0.3, tp, 1.0], [0, 0, D, D, D], [period], zeta).psa[0]
    ramp = ps.history_spectrum([0, 0.3, 0.301, tp, 1.0], [0, 0, D, D, D], [period], zeta).psa[0]
    assert jump == pytest.approx(chopra_step_peak(D, zeta), rel=1e-12)
    assert ramp < 0.99 * jump


def synthetic_record(n=3000, dt=0.01, seed=4):
    rng = np.random.default_rng(seed)
    t = np.arange(n) * dt
    return rng.normal(0.0, 1.0, n) * np.sin(np.pi * t / t[-1]) ** 2


@pytest.mark.parametrize("damping", [0.0, 0.05, 0.2])
def test_ground_motion_rows_give_the_record_spectrum(damping):
    # the rows of a record itself (t = k dt, no events): the same spectrum as `records spectrum`
    # (Nigam-Jennings in modal form there, the 2 x 2 recurrence here; both exact: they differ by
    # round-off, ~1e-12 seen over 3000 steps, held to 1e-10)
    acc, dt = synthetic_record(), 0.01
    periods = np.concatenate([[0.0], default_periods(0.01, 5.0, 60)])
    ref = response_spectrum(acc, dt, periods, damping)
    got = ps.history_spectrum(np.arange(acc.size) * dt, acc, periods, damping)
    np.testing.assert_allclose(got.psa, ref.psa, rtol=1e-10)
    np.testing.assert_allclose(got.sa, ref.sa, rtol=1e-10)
    np.testing.assert_allclose(got.sd, ref.sd, rtol=1e-10, atol=0)


@pytest.mark.shared
def test_a_peer_record_gives_its_record_spectrum(shared_peer_dir):
    from srbdesign.io.lookup import resolve_records

    rec = resolve_records(["FF-24"], shared_peer_dir).records[0]
    periods = default_periods()
    ref = response_spectrum(rec.acceleration_mps2, rec.dt_s, periods)
    got = ps.history_spectrum(np.arange(rec.npts) * rec.dt_s, rec.acceleration_mps2, periods)
    np.testing.assert_allclose(got.psa, ref.psa, rtol=1e-10)
    np.testing.assert_allclose(got.sa, ref.sa, rtol=1e-10)


def test_frictionless_arc_range_under_a_sine_gives_the_transfer_function():
    # F_D = 0 and |x_u| < d: M x'' + k x = -c A sin(W t) (eqs 21/22), whose steady transmitted
    # acceleration x'' + x_g'' is the sine times H = (k - (M - c) W^2) / (k - M W^2). Filtered
    # by the SDOF (period T, zeta), its steady peak absolute acceleration is H A |G(W)| with
    # |G(W)| = sqrt(w^4 + (2 zeta w W)^2) / sqrt((w^2 - W^2)^2 + (2 zeta w W)^2), and the pseudo
    # acceleration w^2 |u| = H A w^2 / sqrt((w^2 - W^2)^2 + (2 zeta w W)^2).
    b = make_bearing(m=1000.0, theta_l_deg=3.0, mu_star=0.0, R=0.5, R_m=0.1, beta=0.3)
    A, T_g = 0.02 * 9.81, 0.8
    exc = Harmonic(A, T_g, T_0=160 * T_g, T=200 * T_g)  # a slow ramp: little free vibration left
    r = simulate(b, exc)
    assert r.peak_displacement < b.d and r.count("reversal") > 0
    W = 2 * math.pi / T_g
    H = (b.k_arc - (b.M - b.c) * W * W) / (b.k_arc - b.M * W * W)
    # what is left of the bearing's free vibration after the ramp, from the kernel's own rows
    late = r.t > exc.ramp_time
    free = np.max(np.abs(r.a_abs[late] - H * A * np.sin(W * r.t[late])))
    assert free < 1e-3 * H * A  # (3.8e-4 seen; a free vibration at the bearing's frequency)
    wb = math.sqrt(b.k_arc / b.M)
    for T, zeta in ((T_g, 0.05), (0.3, 0.05), (2.5, 0.1), (0.05, 0.05)):
        w = 2 * math.pi / T
        def den(f, w=w, zeta=zeta):
            return math.sqrt((w * w - f * f) ** 2 + (2 * zeta * w * f) ** 2)

        def g_abs(f, w=w, zeta=zeta, den=den):
            return math.sqrt(w**4 + (2 * zeta * w * f) ** 2) / den(f)
        s = ps.history_spectrum(r.t, r.a_abs, np.array([T]), zeta)
        # tolerance: the bearing's free vibration (amplitude <= free, at its frequency wb)
        # passed by the oscillator, twice (the ramp's end at T_0 changes that free vibration,
        # and the oscillator's own transient from the change is of the same size: 0.2-1.3 of
        # the single bound seen), plus the rows' sampling of the peak and of the input
        # ((W h)^2 / 8 each at 800 rows a cycle)
        tol = 2 * free * g_abs(wb) / g_abs(W) / (H * A) + 2 * (2 * math.pi / 800) ** 2 / 8
        assert s.sa[0] == pytest.approx(H * A * g_abs(W), rel=tol)
        tol_psa = 2 * free * den(W) / den(wb) / (H * A) + 2 * (2 * math.pi / 800) ** 2 / 8
        assert s.psa[0] == pytest.approx(H * A * w * w / den(W), rel=tol_psa)


def kernel_history(beta=0.3, seed=2):
    b = make_bearing(m=1000.0, theta_l_deg=3.0, F_D=550.0, R=0.1, d=0.0105, R_m=0.005, beta=beta)
    acc = synthetic_record(2000, 0.01, seed) * 3.0
    return simulate(b, SampledExcitation(0.01, acc, "synthetic"))


def test_kernel_rows_have_jumps_and_the_filter_uses_them():
    r = kernel_history()
    jumps = np.flatnonzero(np.diff(r.t) == 0)
    assert jumps.size > 10  # reversals and sticks: a left and a right limit each
    s = ps.history_spectrum(r.t, r.a_abs, default_periods())
    assert s.psa[0] == pytest.approx(np.max(np.abs(r.a_abs)), rel=0.05)  # T = 0.01 s: rigid
    assert np.all(s.sa > 0) and np.all(np.isfinite(s.psa))


def test_compiled_and_numpy_filters_agree_bit_for_bit(monkeypatch):
    # the same operations in the same order, IEEE double without fused multiply-add on both
    # sides (the vectorised C loop runs the periods as independent lanes): identical bits
    if ps.filter_backend() != "c":
        pytest.skip("the compiled spectrum filter is not built")
    r = kernel_history()
    periods = np.concatenate([[0.0], default_periods(0.01, 5.0, 37)])
    c = ps.history_spectrum(r.t, r.a_abs, periods, 0.05)
    monkeypatch.setenv("SRBDESIGN_KERNEL", "python")
    assert ps.filter_backend() == "numpy"
    p = ps.history_spectrum(r.t, r.a_abs, periods, 0.05)
    assert np.array_equal(c.psa, p.psa) and np.array_equal(c.sa, p.sa)


def test_bad_rows_are_refused():
    from srbdesign.errors import ParameterError

    with pytest.raises(ParameterError, match="non-decreasing times"):
        ps.history_spectrum([0.0, 0.2, 0.1], [0.0, 1.0, 0.0], [0.5])
    with pytest.raises(ParameterError, match="one acceleration per time"):
        ps.history_spectrum([0.0, 0.2], [0.0], [0.5])
    with pytest.raises(ParameterError, match="damping"):
        ps.history_spectrum([0.0, 0.2], [0.0, 1.0], [0.5], 1.0)


# --- two layers: RotD100 on common rows ---------------------------------------------------------

def test_common_rows_keep_each_layers_jumps_and_interpolate_the_other():
    # x jumps at 0.3 (rows 0.3 twice); y has a row at 0.5 only: on common rows y is interpolated
    # at 0.3 (continuous there: its value twice) and x at 0.5
    t, a, b = ps.common_rows([0, 0.3, 0.3, 1.0], [0, 0, 1.0, 1.0], [0, 0.5, 1.0], [0, 1.0, 0])
    assert t.tolist() == [0, 0.3, 0.3, 0.5, 1.0]
    assert a.tolist() == [0, 0, 1.0, 1.0, 1.0]
    assert b == pytest.approx([0, 0.6, 0.6, 1.0, 0])


def test_rotd100_of_ground_rows_gives_the_record_rotd100():
    # two components on the record's own rows: the same as srbdesign.core.spectrum.rotd100 (used
    # by target-spectrum scaling of pairs); different algebra, both exact: 1e-10
    from srbdesign.core.spectrum import rotd100

    a, b, dt = synthetic_record(seed=5), synthetic_record(seed=6), 0.01
    t = np.arange(a.size) * dt
    periods = default_periods(0.02, 5.0, 25)
    psa, _ = ps.history_rotd100(t, a, t, b, periods)
    np.testing.assert_allclose(psa, rotd100(a, b, dt, periods), rtol=1e-10)


def test_rotd100_of_one_history_turned_is_its_spectrum():
    # the layers (a cos th, a sin th) of one kernel history (jump rows included): the vector
    # response is u (cos th, sin th), its length |u|: RotD100 = the one-component spectrum
    r = kernel_history()
    periods = default_periods(0.01, 5.0, 20)
    th = 0.7
    psa, sa = ps.history_rotd100(r.t, math.cos(th) * r.a_abs, r.t, math.sin(th) * r.a_abs, periods)
    one = ps.history_spectrum(r.t, r.a_abs, periods)
    np.testing.assert_allclose(psa, one.psa, rtol=1e-12)
    np.testing.assert_allclose(sa, one.sa, rtol=1e-12)


def test_rotd100_of_two_kernel_layers_compiled_and_numpy_agree(monkeypatch):
    if ps.filter_backend() != "c":
        pytest.skip("the compiled spectrum filter is not built")
    rx, ry = kernel_history(seed=2), kernel_history(beta=0.1, seed=3)
    periods = default_periods(0.01, 5.0, 15)
    c = ps.history_rotd100(rx.t, rx.a_abs, ry.t, ry.a_abs, periods)
    monkeypatch.setenv("SRBDESIGN_KERNEL", "python")
    p = ps.history_rotd100(rx.t, rx.a_abs, ry.t, ry.a_abs, periods)
    assert np.array_equal(c[0], p[0]) and np.array_equal(c[1], p[1])
    # and never below either layer's own spectrum (the directions of the layers are among all)
    for r in (rx, ry):
        one = ps.history_spectrum(r.t, r.a_abs, periods)
        assert np.all(c[0] >= one.psa * (1 - 1e-12)) and np.all(c[1] >= one.sa * (1 - 1e-12))


# --- peaks between rows: subdivide ---------------------------------------------------------------

def test_subdivide_equals_the_same_input_on_refined_rows():
    # m equal parts of every interval with the input linear on each are rows of the same
    # piecewise-linear input: the spectrum of the explicitly refined rows (1e-10: the part
    # lengths differ from h / m by the round-off of the refined times, which the step's
    # particular solution amplifies as eps / (w h)^2 at long periods: 2e-12 seen at T = 3.6 s)
    r = kernel_history()
    m = 4
    t, a = [r.t[0]], [r.a_abs[0]]
    for i in range(r.t.size - 1):
        h = r.t[i + 1] - r.t[i]
        if h == 0:
            t.append(r.t[i + 1])
            a.append(r.a_abs[i + 1])
            continue
        for sub in range(1, m + 1):
            t.append(r.t[i] + h * sub / m if sub < m else r.t[i + 1])
            a.append(r.a_abs[i] + (r.a_abs[i + 1] - r.a_abs[i]) * (sub / m) if sub < m else r.a_abs[i + 1])
    periods = default_periods(0.01, 5.0, 20)
    fine = ps.history_spectrum(np.array(t), np.array(a), periods)
    sub = ps.history_spectrum(r.t, r.a_abs, periods, subdivide=m)
    np.testing.assert_allclose(sub.psa, fine.psa, rtol=1e-10)
    np.testing.assert_allclose(sub.sa, fine.sa, rtol=1e-10)
    rows = ps.history_spectrum(r.t, r.a_abs, periods)
    assert np.all(sub.psa >= rows.psa * (1 - 1e-10)) and np.all(sub.sa >= rows.sa * (1 - 1e-10))


@pytest.mark.parametrize("m", [1, 4, 16, 64])
def test_subdivide_bounds_the_peak_a_row_misses(m):
    # the Chopra step (zeta = 0: u w^2 = D (1 - cos w t) after it) with no row at the peak time
    # t_j + pi / w (rows every h, offset after the jump): the peak seen misses the true 2 D by at
    # most D (1 - cos(w h / (2 m))), the phase of half a part
    period, D, h, tj = 0.02, 1.0, 0.005, 0.3
    t = np.concatenate([np.arange(0, 61) * h * (tj / (60 * h)), [tj], tj + 0.0013 + np.arange(0, 40) * h])
    a = np.concatenate([np.zeros(61), [D], np.full(40, D)])
    s = ps.history_spectrum(t, a, [period], 0.0, subdivide=m)
    w = 2 * math.pi / period
    exact = chopra_step_peak(D, 0.0)
    bound = D * (1 - math.cos(w * h / (2 * m)))
    assert exact - bound * (1 + 1e-9) <= s.psa[0] <= exact * (1 + 1e-12)
    if m == 1:
        assert s.psa[0] < exact * (1 - 0.01)  # the rows alone miss the peak (by 8 % here)
