"""Nigam-Jennings response spectra against closed forms and an independent matrix exponential."""

from __future__ import annotations

import math
import subprocess
import sys
import time

import numpy as np
import pytest
from records_fixtures import manifest_rows, require_peer_dir
from scipy.linalg import expm

from srbdesign.core.spectrum import (
    default_periods,
    nigam_jennings_coefficients,
    response_spectrum,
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
    # yaml is not checked: numba itself imports it (numba.core.config reads .numba_config.yaml)
    code = ("import sys, srbdesign.core.spectrum; print(sorted(m for m in "
            "('typer', 'rich', 'matplotlib', 'srbdesign.io', 'srbdesign.cli') if m in sys.modules))")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    assert out.stdout.strip() == "[]"


@pytest.mark.shared
def test_42_records_x_100_periods_take_seconds():
    from srbdesign.io import read_at2

    peer = require_peer_dir()
    records = [read_at2(peer / row["file"]) for row in manifest_rows()]
    response_spectrum(records[0].acceleration_mps2, records[0].dt_s)  # compile / load the cache
    start = time.perf_counter()
    for rec in records:
        s = response_spectrum(rec.acceleration_mps2, rec.dt_s, default_periods(), 0.05)
        assert np.all(np.isfinite(s.psa))
    assert time.perf_counter() - start < 10.0
