"""Two-component verification (one roller layer per horizontal axis, eqs 20-22 each): decoupled x and y layers, orientation, resultant peaks.

Sources: the two-layer model (each layer the 1-D eqs 20-22, rotation into the bearing axes),
the kernel itself as the independent reference on a refined time grid (it is exact for
piecewise-linear forcing, so extra grid points change nothing but round-off), and the
triangle inequalities ``max(|a_x|, |a_y|) <= |a| <= sqrt(max|a_x|^2 + max|a_y|^2)``.
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from srbdesign.core import SampledExcitation, make_bearing, simulate
from srbdesign.core.bidirectional import (
    angle_grid,
    check_pair,
    make_pair,
    rotate,
    simulate_pair,
    sweep_angles,
)
from srbdesign.core.resultant import layer_state, resultant_peaks
from srbdesign.errors import ParameterError
from srbdesign.units import G

#: the Section 4 design example (4 t, theta_l = 5 deg, 550 N on each of 4 SRBs, beta found by size)
DESIGN = dict(m=4000.0, theta_u_deg=0.0, theta_l_deg=5.0, F_D=2200.0, R=0.1, R_m=0.005, beta=0.29375)
#: round-off between a record and its mirror image (-a) or a refined grid: the kernel takes
#: ~10^4 steps, each exact to a few ulps; 1e-9 of a peak leaves a wide margin above that
ROUND_OFF = 1e-9
#: the closed forms between rows against the kernel's own rows: measured <= 3e-14 of the peak
#: (a few ulps of the restart at each row); 1e-12 keeps a margin of 30
STATE_TOL = 1e-12


def synthetic_pair(seed: int, npts: int = 3000, dt: float = 0.01, pga_g: float = 0.45):
    """Two correlated, enveloped multi-sine components [m/s^2] (this project's own test motion)."""
    rng = np.random.default_rng(seed)
    t = np.arange(npts) * dt
    env = (t / 3.0) ** 2 * np.exp(2.0 - 2.0 * t / 3.0)
    comps = []
    for _ in range(2):
        f = rng.uniform(0.2, 3.0, 12)
        a = env * (rng.uniform(0.3, 1.0, 12)[:, None]
                   * np.sin(2 * np.pi * f[:, None] * t + rng.uniform(0, 2 * np.pi, 12)[:, None])).sum(0)
        comps.append(a * pga_g * G / np.abs(a).max())
    return make_pair(dt, comps[0], dt, comps[1] * 0.8, ("A", "B"))


@pytest.fixture(scope="module")
def design():
    return make_bearing(**DESIGN)


@pytest.fixture(scope="module", params=[1, 2, 3], ids=lambda s: f"synthetic-{s}")
def pair(request):
    return synthetic_pair(request.param)


def test_zero_second_component_is_the_one_component_result_bit_for_bit(design, pair):
    """Two components: a pair whose second component is all zeros gives, on the x layer and in the
    resultant, exactly the 1-D result of the first component (==, no tolerance)."""
    zero = make_pair(pair.dt, pair.accel_1, pair.dt, np.zeros(pair.npts))
    one = simulate(design, SampledExcitation(pair.dt, pair.accel_1))
    pr = simulate_pair(design, zero, keep_history=True)
    for name in ("t", "x", "v", "a_abs", "event_t", "event_kind"):
        assert np.array_equal(getattr(pr.x, name), getattr(one, name)), name
    assert pr.x.peak_acceleration == one.peak_acceleration
    assert pr.resultant.acceleration == one.peak_acceleration
    assert pr.resultant.displacement == one.peak_displacement
    assert pr.y.peak_acceleration == 0.0 and pr.y.peak_displacement == 0.0


def test_ninety_degrees_swaps_the_layers_and_180_changes_nothing(design, pair):
    """Two components: with identical bearings, 90 deg puts component 2 on x (bit for bit: the rotation
    uses the exact 0 and 1) and -component 1 on y (the mirror image: equal peaks up to round-off,
    the model being odd in x); 180 deg mirrors both."""
    p0, p90, p180 = (simulate_pair(design, pair, math.radians(a)) for a in (0, 90, 180))
    assert p90.x.peak_acceleration == p0.y.peak_acceleration
    assert p90.x.peak_displacement == p0.y.peak_displacement
    for a, b in ((p90.y, p0.x), (p180.x, p0.x), (p180.y, p0.y)):
        assert a.peak_acceleration == pytest.approx(b.peak_acceleration, rel=ROUND_OFF)
        assert a.peak_displacement == pytest.approx(b.peak_displacement, rel=ROUND_OFF)
    for p in (p90, p180):
        assert p.resultant.acceleration == pytest.approx(p0.resultant.acceleration, rel=ROUND_OFF)
        assert p.resultant.displacement == pytest.approx(p0.resultant.displacement, rel=ROUND_OFF)


@pytest.mark.parametrize("angle_deg", [0.0, 20.0, 45.0, 117.0])
def test_resultant_between_larger_layer_peak_and_root_sum_square(design, pair, angle_deg):
    """|a_x(t)| <= |a(t)| <= sqrt(max|a_x|^2 + max|a_y|^2) at every t (triangle inequalities);
    the upper bound tests that the closed forms never overshoot (1e-12: round-off of hypot)."""
    check = check_pair(design, pair, math.radians(angle_deg))
    for pr in (check.ari, check.irm):
        for res, px, py in ((pr.resultant.acceleration, pr.x.peak_acceleration, pr.y.peak_acceleration),
                            (pr.resultant.displacement, pr.x.peak_displacement, pr.y.peak_displacement)):
            assert max(px, py) <= res <= math.hypot(px, py) * (1 + 1e-12)


def test_angle_sweep_finds_a_worst_case_at_least_as_large_as_every_angle(design, pair):
    """Two components: ``--angles 0:180:15`` (12 orientations) reports a worst case >= every angle,
    each angle recomputed on its own."""
    angles = angle_grid(0.0, math.pi, math.radians(15))
    assert len(angles) == 12
    sweep = sweep_angles(design, pair, angles)
    worst = sweep.worst.ari.resultant.acceleration
    for angle in angles:
        alone = check_pair(design, pair, angle).ari.resultant.acceleration
        assert worst >= alone
    assert worst == max(c.ari.resultant.acceleration for c in sweep.cases)


def test_layer_state_between_rows_matches_the_kernel_on_a_refined_grid(design, pair):
    """Independent check of the closed forms between rows: the kernel run on the record refined
    8 times (linear interpolation, the same forcing) gives the state at the new points itself."""
    for angle in (0.0, 0.7):
        ex, _ = rotate(pair, angle)
        coarse = simulate(design, ex)
        t, a = ex.samples()
        fine_dt = ex.dt / 8
        tf = np.arange(8 * (t.size - 1) + 1) * fine_dt
        fine = simulate(design, SampledExcitation(fine_dt, np.interp(tf, t, a)))
        single = np.r_[True, fine.t[1:] != fine.t[:-1]] & np.r_[fine.t[1:] != fine.t[:-1], True]
        between = single & ~np.isin(fine.t, coarse.t)
        x, v, acc = layer_state(coarse, ex.samples(), fine.t[between])
        assert between.sum() > 5 * t.size
        assert np.abs(x - fine.x[between]).max() <= STATE_TOL * coarse.peak_displacement
        assert np.abs(v - fine.v[between]).max() <= STATE_TOL * np.abs(coarse.v).max()
        assert np.abs(acc - fine.a_abs[between]).max() <= STATE_TOL * coarse.peak_acceleration


def test_resultant_peaks_match_refined_grids_and_dense_sampling(design, pair):
    """The resultant peak is exact: (1) refining both records 16 times and taking the resultant
    at the kernel's own common samples approaches it from below (missing only the interior
    maxima between fine samples: measured <= 3.5e-7 relative, converging as the grid is refined
    4, 16, 64 times; 1e-5 allows for other records); (2) the
    closed forms sampled densely never exceed it (no interior maximum missed)."""
    angle = 0.4
    ex, ey = rotate(pair, angle)
    pr = simulate_pair(design, pair, angle)
    fine = []
    for e in (ex, ey):
        t, a = e.samples()
        tf = np.arange(16 * (t.size - 1) + 1) * (e.dt / 16)
        fe = SampledExcitation(e.dt / 16, np.interp(tf, t, a))
        fine.append((simulate(design, fe), fe.samples()))
    common = np.intersect1d(fine[0][0].t, fine[1][0].t)
    xs = [layer_state(f, ground, common) for f, ground in fine]
    for k, res in ((0, pr.resultant.displacement), (2, pr.resultant.acceleration)):
        lower = np.hypot(xs[0][k], xs[1][k]).max()
        assert lower <= res * (1 + ROUND_OFF)
        assert res - lower <= 1e-5 * res
    rx, ry = simulate(design, ex), simulate(design, ey)
    assert resultant_peaks(rx, ex.samples(), ry, ey.samples()) == pr.resultant
    dense = np.linspace(0.0, ex.duration, 40 * pair.npts + 1)
    sx, sy = layer_state(rx, ex.samples(), dense), layer_state(ry, ey.samples(), dense)
    assert np.hypot(sx[0], sy[0]).max() <= pr.resultant.displacement * (1 + 1e-12)
    assert np.hypot(sx[2], sy[2]).max() <= pr.resultant.acceleration * (1 + 1e-12)


def test_second_layer_bearing_is_its_own(design, pair):
    """A different y bearing changes the y layer only; the IRM baseline drops beta on both."""
    stiff = make_bearing(**{**DESIGN, "F_D": 3000.0})
    base = check_pair(design, pair, 0.3)
    other = check_pair(design, pair, 0.3, bearing_y=stiff)
    assert other.ari.x.peak_acceleration == base.ari.x.peak_acceleration
    assert other.ari.y.bearing == stiff and other.irm.y.bearing == stiff.with_beta(0.0)
    assert other.irm.x.bearing.beta == 0.0
    assert other.ari.y.peak_acceleration != base.ari.y.peak_acceleration


def test_R_a_and_R_d_use_the_resultant_peaks(design, pair):
    """Eqs (23), (24) on the resultant peaks of the ARI-SRB and its IRM-SRB baseline."""
    check = check_pair(design, pair, 0.5)
    ari, irm = check.ari.resultant, check.irm.resultant
    assert check.R_a_pct == pytest.approx((ari.acceleration / irm.acceleration - 1) * 100, rel=1e-15)
    assert check.R_d_pct == pytest.approx((1 - ari.displacement / irm.displacement) * 100, rel=1e-15)


def test_rotation_keeps_the_ground_vector():
    """Rotating a pair keeps |a_g(t)| at every sample (an orthogonal transform; 1e-15 round-off)."""
    pair = synthetic_pair(7)
    ex, ey = rotate(pair, 1.1)
    assert np.allclose(np.hypot(ex.accel, ey.accel), np.hypot(pair.accel_1, pair.accel_2),
                       rtol=1e-15, atol=1e-15)


def test_unequal_lengths_are_padded_and_different_steps_rejected():
    """Components of different length are zero-padded with a note; different dt name both."""
    p = make_pair(0.01, np.ones(5), 0.01, np.ones(3), ("FF-6", "FF-6-pair"))
    assert p.npts == 5 and list(p.accel_2) == [1, 1, 1, 0, 0]
    assert p.notes == ("FF-6-pair has 3 samples, FF-6 has 5: FF-6-pair padded with 2 zeros to 5 samples",)
    with pytest.raises(ParameterError, match=r"FF-6: 0.01 s, FF-6-pair: 0.02 s"):
        make_pair(0.01, np.ones(5), 0.02, np.ones(5), ("FF-6", "FF-6-pair"))


def test_angle_grid():
    """0:180:15 deg is 12 orientations (180 deg is 0 deg mirrored: excluded); bad steps name the key."""
    assert [round(math.degrees(a), 9) for a in angle_grid(0, math.pi, math.radians(15))] == \
        [15.0 * i for i in range(12)]
    assert angle_grid(0.0, 1.0, 2.0) == (0.0,)
    with pytest.raises(ParameterError, match="angles.step"):
        angle_grid(0.0, 1.0, 0.0)
    with pytest.raises(ParameterError, match="angles.stop"):
        angle_grid(1.0, 1.0, 0.1)


def test_angle_grid_counts_before_building():
    """review: a 1e15-angle grid was built (SIGKILL); the count is checked first (MAX_ANGLES)."""
    from srbdesign.core.bidirectional import angle_grid
    from srbdesign.errors import ParameterError
    from srbdesign.options import MAX_ANGLES
    assert len(angle_grid(0.0, 360.0, 360.0 / MAX_ANGLES)) == MAX_ANGLES
    with pytest.raises(ParameterError, match=r"at most 3600 angles \(this gives 1e\+15\)"):
        angle_grid(0.0, 1e9, 1e-6)
