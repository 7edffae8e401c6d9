"""Target-spectrum scaling (ASCE 7-16 11.4.6, 16.2.3): ASCE 7-16 shape, suite / individual factors, RotD100,
secant period."""

from __future__ import annotations

import math

import numpy as np
import pytest

from srbdesign.core.models import Bearing
from srbdesign.core.scaling import (
    band_periods,
    design_spectrum,
    interpolate_target,
    scale_to_target,
    secant_period,
)
from srbdesign.core.spectrum import response_spectrum, rotd100
from srbdesign.errors import ParameterError
from srbdesign.units import G


def test_design_spectrum_corner_values():
    # ASCE 7-16 11.4.6 with SDS = 1.0, SD1 = 0.6, TL = 8: T0 = 0.12 s, TS = 0.6 s (exact shape)
    SDS, SD1, TL = 1.0, 0.6, 8.0
    T = np.array([0.0, 0.06, 0.12, 0.3, 0.6, 1.2, 8.0, 16.0])
    expected = np.array([0.4, 0.7, 1.0, 1.0, 1.0, 0.5, 0.075, 0.6 * 8 / 256]) * G
    np.testing.assert_allclose(design_spectrum(T, SDS, SD1, TL), expected, rtol=1e-15)
    with pytest.raises(ParameterError, match="TL"):
        design_spectrum(T, 1.0, 0.6, 0.5)


def test_band_periods_and_target_interpolation():
    tp = np.array([0.1, 0.7, 2.0, 4.0])
    p = band_periods(0.5, 3.0, tp)
    assert p.size == 102 and p[0] == 0.5 and p[-1] == 3.0 and {0.7, 2.0} <= set(p)
    # log-log interpolation is exact for a power law Sa = c T^-k between the points
    ts = 3.0 * tp**-1.2
    np.testing.assert_allclose(interpolate_target(p, tp, ts), 3.0 * p**-1.2, rtol=1e-13)
    with pytest.raises(ParameterError, match="band"):
        interpolate_target([5.0], tp, ts)
    with pytest.raises(ParameterError, match="at least 100"):
        band_periods(0.5, 3.0, n=50)


def _suite(n=5, seed=4):
    rng = np.random.default_rng(seed)
    p = band_periods(0.5, 3.0)
    spectra = {f"R{i}": G * rng.uniform(0.3, 1.5) * p**-rng.uniform(0.5, 1.5)
               * (1 + 0.2 * np.sin(rng.uniform(1, 5) * p)) for i in range(n)}
    return p, spectra, design_spectrum(p, 1.0, 0.6)


@pytest.mark.parametrize("method", ["suite", "individual"])
def test_scaled_mean_is_nowhere_below_and_somewhere_equal(method):
    # the common factor is the max of target / mean: mean >= target, equal at the argmax
    # (1e-12: one division and one multiplication of round-off)
    p, spectra, target = _suite()
    r = scale_to_target(spectra, p, target, method)
    mean = np.mean([r.factors[k] * spectra[k] for k in spectra], axis=0)
    ratio = mean / target
    assert np.all(ratio >= 1 - 1e-12) and abs(ratio.min() - 1) < 1e-12
    assert r.min_mean_ratio == pytest.approx(1.0, abs=1e-12) and r.method == method
    assert r.band_s == (0.5, 3.0) and set(r.factors) == set(spectra)
    if method == "suite":
        assert len(set(r.factors.values())) == 1


def test_individual_fits_minimise_the_log_misfit():
    # the ratios between individual factors are the per-record least-squares fits; a brute-force
    # scan of log f on a 1e-5 grid around each finds the same minimiser (to the grid step)
    p, spectra, target = _suite()
    r = scale_to_target(spectra, p, target, "individual")
    ids = list(spectra)
    common = r.factors[ids[0]] / np.exp(np.mean(np.log(target / spectra[ids[0]])))
    for k in ids:
        grid = np.linspace(-3, 3, 600_001)
        misfit = [np.sum((lf + np.log(spectra[k]) - np.log(target)) ** 2) for lf in grid[::1000]]
        coarse = grid[::1000][int(np.argmin(misfit))]
        fine = coarse + np.linspace(-1e-2, 1e-2, 2001)
        misfit = ((fine[:, None] + np.log(spectra[k])[None] - np.log(target)[None]) ** 2).sum(axis=1)
        best = fine[int(np.argmin(misfit))]
        assert math.log(r.factors[k] / common) == pytest.approx(best, abs=1e-5)


def test_rotd100_equals_an_explicit_angle_sweep():
    # rotate the pair's input to 3600 angles in [0, pi), take each rotated record's PSA and the
    # maximum: the sweep can only miss the peak angle by (pi/3600)^2 / 2 = 4e-7 relative
    rng = np.random.default_rng(8)
    dt, n = 0.01, 1500
    a1 = np.convolve(rng.normal(size=n), np.ones(5) / 5, mode="same")
    a2 = np.convolve(rng.normal(size=n), np.ones(9) / 9, mode="same")
    periods = np.array([0.2, 0.7, 2.0])
    got = rotd100(a1, a2, dt, periods, 0.05)
    theta = np.linspace(0, np.pi, 3600, endpoint=False)
    sweep = np.max([response_spectrum(np.cos(t) * a1 + np.sin(t) * a2, dt, periods, 0.05).psa
                    for t in theta], axis=0)
    assert np.all(got >= sweep * (1 - 1e-12))
    np.testing.assert_allclose(got, sweep, rtol=5e-7)
    with pytest.raises(ParameterError, match="samples"):
        rotd100(a1, a2[:-1], dt, periods)


def test_secant_period_in_both_ranges():
    # hand values from the formula 2 pi sqrt(m D / (F_r + F_D)) with F_r = k D (arc) or F_slope
    b = Bearing(m=1000.0, theta_u=0.0, theta_l=math.radians(5), F_D=550.0, R=1.0, d=0.02)
    k = 1000.0 * G / (4 * 1.0)  # eq (22), one plate flat, R_m = 0
    assert secant_period(b, 0.01) == pytest.approx(2 * math.pi * math.sqrt(10.0 / (k * 0.01 + 550)), rel=1e-15)
    F_s = 1000.0 * G * 0.5 * math.radians(5)  # eq (20)
    assert secant_period(b, 0.2) == pytest.approx(2 * math.pi * math.sqrt(200.0 / (F_s + 550)), rel=1e-15)
    with pytest.raises(ParameterError, match="D"):
        secant_period(b, 0.0)
