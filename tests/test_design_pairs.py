"""The design layer on record pairs: typed rows, the one-component row per layer, and
the reduction to one-component verification when the second component is all zeros."""

from __future__ import annotations

import math

import numpy as np
import pytest

import srbdesign
from srbdesign.design import verify_records
from srbdesign.io import Record


@pytest.fixture(scope="module")
def design():
    return srbdesign.size(pga=0.4, target=0.1, mass=4000, srbs=4, theta_u=0)


def _record(name, seed, n=1500):
    rng = np.random.default_rng(seed)
    t = np.arange(n) * 0.01
    a = np.sin(2 * math.pi * rng.uniform(0.3, 1.5) * t + rng.uniform(0, 6)) * np.exp(-((t - 5) / 2.5) ** 2)
    return Record(name, 0.01, 0.35 * a / np.abs(a).max(), metadata={"set": "far-field"})


def test_zero_second_component_reproduces_the_one_component_verification(design):
    """Bit for bit: the x layer's row and the resultant peaks equal verify's row."""
    first = _record("A", 1)
    zero = Record("A-pair", 0.01, np.zeros(first.npts))
    one = verify_records(design, [first]).records[0]
    result, _ = srbdesign.verify_pairs(design, [srbdesign.RecordPair(first, zero)])
    row = result.records[0]
    # the peaks, indices and pass of the x layer are the one-component row's; the design checks
    # of ASCE 7-16 Chapter 17 (cases, residual, inerter force) are not run on layers of pairs
    for key in ("id", "set", "pga_g", "pgv_mps", "peak_acceleration_g", "peak_displacement_m",
                "irm_peak_acceleration_g", "irm_peak_displacement_m", "R_a_pct", "R_d_pct",
                "left_arc_range", "irm_left_arc_range", "passed"):
        assert getattr(row.layers["x"], key) == getattr(one, key), key
    assert row.peak_resultant_acceleration_g == one.peak_acceleration_g
    assert row.peak_resultant_displacement_m == one.peak_displacement_m
    assert row.irm_peak_resultant_acceleration_g == one.irm_peak_acceleration_g
    assert (row.R_a_pct, row.R_d_pct) == (one.R_a_pct, one.R_d_pct)
    assert result.suite_value_g == verify_records(design, [first]).suite_value_g


def test_sweep_rows_and_the_worst_angle(design):
    """With a sweep the row lists every angle [deg]; the worst is the largest ARI resultant."""
    pair = srbdesign.RecordPair(_record("A", 2), _record("B", 3))
    result, sweeps = srbdesign.verify_pairs(design, [pair], angles_deg=(0.0, 45.0, 90.0, 135.0), sweep=True)
    row = result.records[0]
    peaks = [a.peak_resultant_acceleration_g for a in row.by_angle]
    assert row.peak_resultant_acceleration_g == max(peaks)
    assert row.angle_deg == (0.0, 45.0, 90.0, 135.0)[peaks.index(max(peaks))]
    assert sweeps[pair.id].ari.angle_deg == pytest.approx(row.angle_deg, abs=1e-12)
    assert result.to_dict()["records"][0]["components"] == ["A", "B"]
