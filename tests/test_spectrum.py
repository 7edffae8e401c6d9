"""Nigam-Jennings response spectra against closed forms and an independent matrix exponential."""

from __future__ import annotations

import math
import subprocess
import sys

import numpy as np
import pytest
from scipy.linalg import expm

from records_fixtures import manifest_rows, require_peer_dir
from srbdesign.core.spectrum import (
    default_periods,
    nigam_jennings_coefficients,
    response_spectrum,
    sdof_absolute_acceleration,
    sdof_response,
)
from srbdesign.errors import ParameterError


@pytest.mark.parametrize("zeta", [0.0, 0.05, 0.3])
def test_constant_acceleration_step_closed_form(zeta):
    # u'' + 2 z w u' + w^2 u = -a0 from rest:
    # u = -(a0/w^2) [1 - e^{-z w t} (cos wd t + z / sqrt(1-z^2) sin wd t)]
    T, dt, a0 = 0.7, 0.01, 1.3
    w = 2 * math.pi / T
    wd = w * math.sqrt(1 - zeta**2)
    t = np.arange(0, 10, dt)
    u, _ = sdof_response(np.full(t.size, a0), dt, T, zeta)
    exact = -(a0 / w**2) * (1 - np.exp(-zeta * w * t) * (np.cos(wd * t) + zeta / math.sqrt(1 - zeta**2) * np.sin(wd * t)))
    assert np.max(np.abs(u - exact)) / np.max(np.abs(exact)) < 1e-10
    if zeta == 0.0:  # undamped: SD = 2 a0 / w^2, PSA = 2 a0
        s = response_spectrum(np.full(t.size, a0), dt, [T], 0.0)
        assert s.psa[0] == pytest.approx(2 * a0, rel=1e-6)


@pytest.mark.parametrize("zeta", [0.0, 0.05])
def test_linear_ramp_closed_form(zeta):
    # a = r t: u = -r [t/w^2 - 2z/w^3 + e^{-z w t}((2z/w^3) cos wd t + ((2z^2-1)/(w^2 wd)) sin wd t)]
    T, dt, r = 1.3, 0.02, 0.8
    w = 2 * math.pi / T
    wd = w * math.sqrt(1 - zeta**2)
    t = np.arange(0, 8, dt)
    u, v = sdof_response(r * t, dt, T, zeta)
    e = np.exp(-zeta * w * t)
    exact = -r * (t / w**2 - 2 * zeta / w**3 + e * ((2 * zeta / w**3) * np.cos(wd * t)
                                                 + ((2 * zeta**2 - 1) / (w**2 * wd)) * np.sin(wd * t)))
    assert np.max(np.abs(u - exact)) / np.max(np.abs(exact)) < 1e-10


def test_undamped_resonance_closed_form():
    # a = A sin(w t), w the SDOF's: u = -(A / (2 w^2)) (sin w t - w t cos w t).
    # Sampled input is not piecewise linear: error O(dt^2); dt = T/200 gives ~1e-4.
    T, A = 0.5, 2.0
    w = 2 * math.pi / T
    dt = T / 200
    t = np.arange(0, 10 * T + dt / 2, dt)
    u, _ = sdof_response(A * np.sin(w * t), dt, T, 0.0)
    exact = -(A / (2 * w**2)) * (np.sin(w * t) - w * t * np.cos(w * t))
    err = np.max(np.abs(u - exact)) / np.max(np.abs(exact))
    assert err < 2e-4
    # halving dt cuts the error about four times (second order in dt)
    dt2 = dt / 2
    t2 = np.arange(0, 10 * T + dt2 / 2, dt2)
    u2, _ = sdof_response(A * np.sin(w * t2), dt2, T, 0.0)
    exact2 = -(A / (2 * w**2)) * (np.sin(w * t2) - w * t2 * np.cos(w * t2))
    err2 = np.max(np.abs(u2 - exact2)) / np.max(np.abs(exact2))
    assert 3.5 < err / err2 < 4.5


def test_damped_resonance_steady_state_amplitude():
    # steady state at resonance: |u| = A / (2 z w^2), so PSA = A / (2 z)
    T, A, zeta = 0.4, 1.0, 0.05
    w = 2 * math.pi / T
    dt = T / 400
    t = np.arange(0, 60 * T, dt)  # e^{-z w t} = e^{-2 pi z 60}: transient gone
    s = response_spectrum(A * np.sin(w * t), dt, [T], zeta)
    assert s.psa[0] == pytest.approx(A / (2 * zeta), rel=1e-3)


def _van_loan(omega, zeta, dt):
    """Independent exact discretisation: matrix exponential of the augmented system."""
    M = np.array([[0.0, 1.0], [-omega**2, -2 * zeta * omega]])
    b = np.array([0.0, -1.0])
    big = np.zeros((4, 4))
    big[:2, :2] = M * dt
    big[:2, 2] = b * dt  # load value f0 ...
    big[2, 3] = 1.0      # ... plus its slope over the step (tau / dt)
    E = expm(big)
    phi, g0, g1 = E[:2, :2], E[:2, 2], E[:2, 3]
    # load a(t) = a_i + (a_j - a_i) tau/dt: B = [g0 - g1, g1]
    return phi, np.column_stack([g0 - g1, g1])


@pytest.mark.parametrize("T, zeta, dt", [(0.05, 0.05, 0.01), (1.0, 0.02, 0.005), (4.0, 0.0, 0.02), (0.3, 0.5, 0.02)])
def test_coefficients_match_matrix_exponential(T, zeta, dt):
    a, b = nigam_jennings_coefficients(np.array([2 * math.pi / T]), zeta, dt)
    phi, gam = _van_loan(2 * math.pi / T, zeta, dt)
    np.testing.assert_allclose(a[0], phi, rtol=1e-10, atol=1e-14)
    np.testing.assert_allclose(b[0], gam, rtol=1e-9, atol=1e-16)


def test_spectrum_basics():
    rng = np.random.default_rng(1)
    acc = rng.normal(size=2000)
    periods = np.array([0.0, 0.1, 0.5, 2.0])
    s = response_spectrum(acc, 0.01, periods, 0.05)
    assert s.psa[0] == pytest.approx(np.max(np.abs(acc)))  # T = 0: PGA
    w = 2 * np.pi / periods[1:]
    np.testing.assert_allclose(s.psa[1:], w**2 * s.sd[1:])
    np.testing.assert_allclose(s.psv[1:], w * s.sd[1:])
    s3 = response_spectrum(3 * acc, 0.01, periods, 0.05)  # linear
    np.testing.assert_allclose(s3.psa, 3 * s.psa)
    assert default_periods().size == 100


@pytest.mark.parametrize("kwargs, name", [
    (dict(damping=1.0), "damping"), (dict(damping=-0.1), "damping"),
    (dict(dt=0.0), "dt"), (dict(periods=[-1.0]), "periods"),
])
def test_bad_arguments(kwargs, name):
    args = dict(accel_mps2=np.ones(10), dt=0.01, periods=[0.5], damping=0.05) | kwargs
    with pytest.raises(ParameterError, match=name):
        response_spectrum(**args)


def test_core_spectrum_loads_no_cli_or_file_libraries():
    # numba is no dependency and scipy.signal costs ~0.5 s of import: neither may load
    code = ("import sys, srbdesign.core.spectrum; print(sorted(m for m in "
            "('typer', 'rich', 'matplotlib', 'yaml', 'numba', 'scipy.signal', 'srbdesign.io', "
            "'srbdesign.cli') if m in sys.modules))")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    assert out.stdout.strip() == "[]"


@pytest.mark.shared
def test_42_records_x_100_periods_are_finite_and_bounded():
    # every shared record: finite ordinates, and Sa(T -> 0) tends to the PGA (the shortest
    # default period, 0.01 s, is far stiffer than any record's content: within 5 %).
    # Timing lives in tests/benchmarks/bench_core.py (no absolute times in tests).
    from srbdesign.io import read_at2

    peer = require_peer_dir()
    for row in manifest_rows():
        rec = read_at2(peer / row["file"])
        s = response_spectrum(rec.acceleration_mps2, rec.dt_s, default_periods(), 0.05)
        assert np.all(np.isfinite(s.psa)) and np.all(np.isfinite(s.sa))
        pga = float(np.max(np.abs(rec.acceleration_mps2)))
        assert s.sa[0] == pytest.approx(pga, rel=0.05)


@pytest.mark.parametrize("zeta", [0.0, 0.05, 0.3])
def test_absolute_acceleration_step_closed_form(zeta):
    # a_g = a0 from rest: u'' = -a0 e^{-z w t} (cos wd t - z / sqrt(1-z^2) sin wd t), so
    # u'' + a_g = a0 [1 - e^{-z w t} (cos wd t - z / sqrt(1-z^2) sin wd t)] (derivative of the
    # closed form above). Constant input is piecewise linear: only round-off, ~1e-14.
    T, dt, a0 = 0.7, 0.01, 1.3
    w = 2 * math.pi / T
    wd = w * math.sqrt(1 - zeta**2)
    t = np.arange(0, 10, dt)
    got = sdof_absolute_acceleration(np.full(t.size, a0), dt, T, zeta)
    exact = a0 * (1 - np.exp(-zeta * w * t) * (np.cos(wd * t) - zeta / math.sqrt(1 - zeta**2) * np.sin(wd * t)))
    assert np.max(np.abs(got - exact)) / np.max(np.abs(exact)) < 1e-12
    s = response_spectrum(np.full(t.size, a0), dt, [T], zeta)
    assert s.sa[0] == pytest.approx(np.max(np.abs(exact)), rel=1e-12)


@pytest.mark.parametrize("T, zeta", [(0.05, 0.05), (1.0, 0.02), (10.0, 0.0), (0.3, 0.5)])
def test_histories_match_the_plain_state_recurrence(T, zeta):
    # the modal, blocked scan against the plain 2 x 2 march [u, v]_{i+1} = A [u, v]_i + B [a_i, a_j]
    # (the numba loop it replaced; A, B checked against expm above) over a random input;
    # u'' + a_g = -(w^2 u + 2 z w v). Round-off only: measured <= 5e-13 of the peak on the 42
    # PEER records at 0.01-50 s against the numba version; 4000 steps here: 1e-12.
    rng = np.random.default_rng(7)
    dt, n = 0.005, 4000
    acc = rng.normal(size=n)
    w = 2 * math.pi / T
    a, b = nigam_jennings_coefficients(np.array([w]), zeta, dt)
    x = np.zeros((n, 2))
    for i in range(n - 1):
        x[i + 1] = a[0] @ x[i] + b[0] @ acc[i:i + 2]
    u, v = sdof_response(acc, dt, T, zeta)
    np.testing.assert_allclose(u, x[:, 0], rtol=0, atol=1e-12 * np.max(np.abs(x[:, 0])))
    np.testing.assert_allclose(v, x[:, 1], rtol=0, atol=1e-12 * np.max(np.abs(x[:, 1])))
    sa = -(w**2 * x[:, 0] + 2 * zeta * w * x[:, 1])
    got = sdof_absolute_acceleration(acc, dt, T, zeta)
    np.testing.assert_allclose(got, sa, rtol=0, atol=1e-12 * np.max(np.abs(sa)))


def test_peaks_between_samples_within_the_stated_bound():
    # The input is linear between samples, so sampling it 8 times finer gives the same exact
    # trajectory at more instants: its peaks are the true ones to ~1/64 of the coarse miss. A
    # C^2 function sampled every dt misses its peak by at most max|f"| dt^2 / 8: for u,
    # |u"| = |(u" + a_g) - a_g| <= SA + PGA. For u" + a_g = w" + a_g (w the free vibration within
    # a step, a_g linear) |w""| ~ w_f^2 (SA + PGA) / sqrt(1 - z^2), w_f the larger of the
    # oscillator's and the input's highest frequency (here 2 pi / 0.15 s).
    rng = np.random.default_rng(3)
    dt = 0.01
    t = np.arange(0, 20, dt)
    acc = sum(np.sin(2 * np.pi * t / p + rng.uniform(0, 2 * np.pi)) for p in (0.15, 0.4, 0.9, 2.0))
    fine_t = np.arange(0, t[-1] + dt / 16, dt / 8)
    fine = np.interp(fine_t, t, acc)
    periods = np.geomspace(20 * dt, 5.0, 40)
    s, f = response_spectrum(acc, dt, periods, 0.05), response_spectrum(fine, dt / 8, periods, 0.05)
    pga = np.max(np.abs(acc))
    miss_sd = 1 - s.sd / f.sd
    miss_sa = 1 - s.sa / f.sa
    # the samples are a subset of the fine ones: no negative miss beyond the two runs' round-off
    # (16000 vs 2000 steps, ~1e-12 each)
    assert np.all(miss_sd > -1e-10) and np.all(miss_sa > -1e-10)
    assert np.all(miss_sd <= (f.sa + pga) * dt**2 / (8 * f.sd))
    w_f = np.maximum(2 * np.pi / periods, 2 * np.pi / 0.15)
    bound_sa = (w_f * dt) ** 2 / 8 * (1 + pga / f.sa) / math.sqrt(1 - 0.05**2)
    assert np.all(miss_sa <= bound_sa)
    assert np.max(miss_sa) > 0  # the test can see a miss


@pytest.mark.parametrize("n", [1, 2, 3, 17])
def test_short_records(n):
    # the blocked scan against the plain recurrence on lengths that do not fill a block
    acc = np.linspace(0.3, -0.2, n)
    a, b = nigam_jennings_coefficients(np.array([2 * math.pi / 0.4]), 0.05, 0.01)
    x = np.zeros((n, 2))
    for i in range(n - 1):
        x[i + 1] = a[0] @ x[i] + b[0] @ acc[i:i + 2]
    u, v = sdof_response(acc, 0.01, 0.4, 0.05)
    np.testing.assert_allclose(u, x[:, 0], rtol=1e-13, atol=1e-300)
    np.testing.assert_allclose(v, x[:, 1], rtol=1e-13, atol=1e-300)


def test_absolute_acceleration_spectrum_limits():
    # T -> 0: a rigid oscillator moves with the ground, SA -> PGA; T = 0 is exactly the PGA.
    rng = np.random.default_rng(5)
    acc = rng.normal(size=3000)
    s = response_spectrum(acc, 0.01, [0.0, 1e-4, 1e3], 0.05)
    pga = np.max(np.abs(acc))
    assert s.sa[0] == pga
    assert s.sa[1] == pytest.approx(pga, rel=1e-6)  # free part ~ slope / w: (w dt)^-1 = 1.6e-5
