"""Floor motions against closed forms, the rigid limit and the spectrum's ordinate."""

from __future__ import annotations

import math

import numpy as np
import pytest

from srbdesign.core.floor import FloorMotion, Mode, floor_motion
from srbdesign.core.spectrum import response_spectrum
from srbdesign.errors import ParameterError


def _step_absolute(a0, T, zeta, t):
    # a_g = a0 from rest (u'' + 2 z w u' + w^2 u = -a0): differentiating the closed form
    # u = -(a0/w^2)[1 - e^{-z w t}(cos wd t + z/sqrt(1-z^2) sin wd t)] twice gives
    # u'' + a_g = a0 [1 - e^{-z w t} (cos wd t - z / sqrt(1-z^2) sin wd t)]
    w = 2 * math.pi / T
    wd = w * math.sqrt(1 - zeta**2)
    e = np.exp(-zeta * w * t)
    return a0 * (1 - e * (np.cos(wd * t) - zeta / math.sqrt(1 - zeta**2) * np.sin(wd * t)))


@pytest.mark.parametrize("G", [1.0, 0.7, -1.3])
def test_one_mode_is_the_closed_form_absolute_acceleration(G):
    # constant input is piecewise linear, so the recurrence is exact: round-off only (1e-12)
    T, zeta, dt, a0 = 0.5, 0.05, 0.01, 2.0
    t = np.arange(0, 8, dt)
    f = floor_motion(np.full(t.size, a0), dt, [Mode(T, zeta, G)])
    exact = a0 + G * (_step_absolute(a0, T, zeta, t) - a0)
    assert isinstance(f, FloorMotion) and f.accel_mps2.size == t.size and f.dt == dt
    assert np.max(np.abs(f.accel_mps2 - exact)) < 1e-12 * np.max(np.abs(exact))


def test_two_modes_superpose():
    # a_g + G1 x1'' + G2 x2'' with each x_i'' from its own closed form (1e-12: round-off)
    dt, a0 = 0.005, 1.0
    t = np.arange(0, 5, dt)
    modes = [Mode(0.8, 0.05, 1.4), Mode(0.25, 0.02, -0.5)]
    f = floor_motion(np.full(t.size, a0), dt, modes)
    exact = a0 + sum(m.participation * (_step_absolute(a0, m.period, m.damping, t) - a0) for m in modes)
    assert np.max(np.abs(f.accel_mps2 - exact)) < 1e-12 * np.max(np.abs(exact))


def test_very_stiff_mode_returns_the_ground_motion():
    # T -> 0: the oscillator follows the ground; the free part is ~ slope / w, relative to the
    # PGA about T / (2 pi dt) = 1.6e-4 for T = 1e-5 s at dt = 0.01 s. The record starts at 0:
    # from rest the absolute acceleration at t = 0 is 0 whatever a_g(0) is.
    rng = np.random.default_rng(11)
    acc = rng.normal(size=2000)
    acc[0] = 0.0
    f = floor_motion(acc, 0.01, [Mode(1e-5, 0.05, 1.0)])
    assert np.max(np.abs(f.accel_mps2 - acc)) < 2e-4 * np.max(np.abs(acc))


@pytest.mark.parametrize("T, zeta", [(0.5, 0.05), (1.5, 0.02), (0.1, 0.1)])
def test_peak_of_one_mode_is_the_absolute_acceleration_ordinate(T, zeta):
    # same recurrence, same samples: equal to round-off of the two vectorisations (1e-12)
    rng = np.random.default_rng(2)
    acc = np.convolve(rng.normal(size=4000), np.ones(8) / 8, mode="same")
    f = floor_motion(acc, 0.01, [Mode(T, zeta)])
    s = response_spectrum(acc, 0.01, [T], zeta)
    assert np.max(np.abs(f.accel_mps2)) == pytest.approx(s.sa[0], rel=1e-12)


@pytest.mark.parametrize("kwargs, name", [
    (dict(period=0.0, damping=0.05), "period"), (dict(period=0.5, damping=1.0), "damping"),
    (dict(period=0.5, damping=0.05, participation=float("nan")), "participation"),
    # review: G = 1e300 wrote a 5.6e299 g record; |G| <= MAX_PARTICIPATION = 10
    (dict(period=0.5, damping=0.05, participation=-10.5), r"participation = -10.5: expected a factor \[-\] with \|G\| <= 10"),
])
def test_bad_modes(kwargs, name):
    with pytest.raises(ParameterError, match=name):
        Mode(**kwargs)
    with pytest.raises(ParameterError, match="modes"):
        floor_motion(np.ones(5), 0.01, [])
