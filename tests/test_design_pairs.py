"""The design layer on record pairs: one verification road for records and pairs. Typed rows,
the one-component row per layer, the reduction to one-component verification when the second
component is all zeros (every check, every property case, adjust), property bounds on pairs,
the layers' roles swapped at 90 deg, floor motions on both components, and mixed suites refused.
Records: synthetic pulses (no shared data needed)."""

from __future__ import annotations

import math

import numpy as np
import pytest

import srbdesign
from srbdesign.core.models import property_cases
from srbdesign.design import apply_overrides, verify_records
from srbdesign.errors import InputError
from srbdesign.io import Record

BOUNDS = dict(friction_bounds=(0.85, 1.2), inertance_bounds=(0.9, 1.1))
#: the design checks every property case of a row carries
CHECKS = dict(residual_limit=0.05, gear_radii=(0.1, 0.02, 0.02, 0.1))


@pytest.fixture(scope="module")
def design():
    return srbdesign.size(pga=0.4, target=0.1, mass=4000, srbs=4, theta_u=0)


@pytest.fixture(scope="module")
def bounded():
    """The design example with friction and inertance bounds (5 property cases) and a capacity."""
    return srbdesign.size(pga=0.4, target=0.1, mass=4000, srbs=4, theta_u=0, capacity=0.2, **BOUNDS)


def _record(name, seed, n=1500, amp=0.35):
    rng = np.random.default_rng(seed)
    t = np.arange(n) * 0.01
    a = np.sin(2 * math.pi * rng.uniform(0.3, 1.5) * t + rng.uniform(0, 6)) * np.exp(-((t - 5) / 2.5) ** 2)
    return Record(name, 0.01, amp * a / np.abs(a).max(), metadata={"set": "far-field"})


def _zero_pair(record):
    return srbdesign.RecordPair(record, Record(f"{record.name}-pair", 0.01, np.zeros(record.npts)))


def test_zero_second_component_reproduces_the_one_component_verification(bounded):
    """Bit for bit: with the second component all zeros the y layer never moves, so the resultant
    is the x layer's peak (core/resultant.py) and hypot(r, 0) = r. Every check of every property
    case (peaks, residual, inerter force and flywheel, capacity ratio, pass), the suite per case,
    the restoring force, the design-check table and --adjust (a tolerance of 0 makes it lower
    beta) are the one-component verification's, in the x layer's row and in the pair's own."""
    records = [_record("A", 1), _record("C", 5)]
    kw = dict(CHECKS, tolerance=0.0, adjust=True)
    one = verify_records(bounded, records, **kw)
    two = verify_records(bounded, [_zero_pair(r) for r in records], **kw)
    assert one.adjust.needed and one.adjust.beta < bounded.beta  # the test exercises adjust
    for single, pair in zip(one.records, two.records):
        assert pair.layers["x"].to_dict() == single.to_dict()
        assert pair.cases == single.cases and len(pair.cases) == 5
        assert pair.governing == single.governing
        assert (pair.displacement_ratio, pair.residual_displacement_m) == (
            single.displacement_ratio, single.residual_displacement_m)
        assert pair.inerter == single.inerter and pair.inerter.flywheel_torque_Nm is not None
        assert pair.peak_resultant_acceleration_g == single.peak_acceleration_g
        assert pair.peak_resultant_displacement_m == single.peak_displacement_m
        assert pair.irm_peak_resultant_acceleration_g == single.irm_peak_acceleration_g
        assert (pair.R_a_pct, pair.R_d_pct, pair.passed) == (single.R_a_pct, single.R_d_pct, single.passed)
    d1, d2 = one.to_dict(), two.to_dict()
    for key in ("passed", "criterion", "suite_value_g", "cases", "governing_case", "restoring_force",
                "design_checks", "peak_inerter_force_N", "adjust", "final_passed"):
        assert d1[key] == d2[key], key
    assert two.design.beta == one.design.beta == one.adjust.beta


def test_sweep_rows_and_the_worst_angle(design):
    """With a sweep the row lists every angle [deg]; the worst is the largest ARI resultant."""
    pair = srbdesign.RecordPair(_record("A", 2), _record("B", 3))
    result = verify_records(design, [pair], angles_deg=(0.0, 45.0, 90.0, 135.0), list_angles=True,
                            keep_histories=True)
    row = result.records[0]
    peaks = [a.peak_resultant_acceleration_g for a in row.by_angle]
    assert row.peak_resultant_acceleration_g == max(peaks)
    assert row.angle_deg == (0.0, 45.0, 90.0, 135.0)[peaks.index(max(peaks))]
    assert result.responses[pair.id].ari.angle_deg == pytest.approx(row.angle_deg, abs=1e-12)
    assert result.to_dict()["records"][0]["components"] == ["A", "B"]
    # the nominal case is the largest over the angles (the governing orientation's)
    assert row.cases[0].peak_acceleration_g == row.peak_resultant_acceleration_g
    assert row.cases[0].peak_displacement_m == max(a.peak_resultant_displacement_m for a in row.by_angle)


def test_bounds_on_pairs_list_every_case_and_the_worst_governs(bounded):
    """The cases are nominal and the corners of the bounds (core.models.property_cases); the
    governing case is the one of the largest suite value, per pair the largest resultant."""
    pairs = [srbdesign.RecordPair(_record("A", 2), _record("B", 3)),
             srbdesign.RecordPair(_record("C", 4), _record("D", 6))]
    result = verify_records(bounded, pairs, angles_deg=(0.0, 60.0, 120.0), **CHECKS)
    names = [c.name for c in property_cases(*BOUNDS.values())]
    assert [c["name"] for c in result.cases] == names and len(names) == 5
    for i, case in enumerate(result.cases):  # the suite rule per case, on the resultant peaks
        assert case["suite_value_g"] == max(r.cases[i].peak_acceleration_g for r in result.records)
    assert result.suite_value_g == max(c["suite_value_g"] for c in result.cases)
    assert result.governing_case == max(result.cases, key=lambda c: c["suite_value_g"])["name"]
    for row in result.records:
        assert [c.name for c in row.cases] == names
        assert row.governing["acceleration"] == max(row.cases, key=lambda c: c.peak_acceleration_g).name
        assert row.displacement_ratio == max(c.peak_displacement_m for c in row.cases) / 0.2
        # the envelope over the orientations is at least the governing orientation's layers
        assert row.inerter.peak_inerter_force_N >= max(
            c.peak_inerter_force_N for layer in row.layers.values() for c in layer.cases) > 0
        assert row.residual_displacement_m is not None and row.residual_displacement_m >= 0
    doc = result.to_dict()
    assert doc["bidirectional"] and doc["friction_bounds"] == [0.85, 1.2]
    assert {r["check"] for r in doc["design_checks"]} >= {"displacement / capacity", "residual displacement"}
    assert {"cases", "governing", "displacement_ratio", "residual_displacement_m",
            "peak_inerter_force_N"} <= set(doc["records"][0])


def test_adjust_on_pairs_ends_with_a_passing_suite_at_a_lower_beta(design):
    """--adjust on pairs: bisection on the suite criterion of the resultant peaks; the y layer's
    own beta scales with the x layer's (beta_y' = beta_y beta' / beta)."""
    pairs = [srbdesign.RecordPair(_record("A", 2, amp=0.5), _record("B", 3, amp=0.5))]
    result = verify_records(design, pairs, tolerance=0.5, adjust=True, bearing_y={"beta": 0.2})
    assert not result.passed and result.adjust.needed
    assert result.final_passed and result.design.beta == result.adjust.beta < design.beta
    beta_y = 0.2 * (result.adjust.beta / design.beta)
    again = verify_records(result.design, pairs, tolerance=0.5, bearing_y={"beta": beta_y})
    assert again.passed and again.suite_value_g == result.adjust.adjusted.suite_value_g
    assert result.design_record()["bearing_y"] == {"beta": beta_y}


def test_angle_90_swaps_the_layers_roles_exactly(design):
    """At 90 deg the x layer carries the second component and the y layer minus the first
    (core.bidirectional.rotate, exact 0 and 1): the same as 0 deg with the layers' bearings
    swapped, bit for bit (a symmetric bearing under -a mirrors its response under a)."""
    pair = srbdesign.RecordPair(_record("A", 1), _record("B", 2))
    turned = verify_records(design, [pair], angles_deg=(90.0,), bearing_y={"friction": 700}, **CHECKS)
    swapped_design = apply_overrides(design, {"friction": 700})[0]
    swapped = verify_records(swapped_design, [pair], angles_deg=(0.0,), bearing_y={"friction": 550}, **CHECKS)
    a, b = turned.records[0], swapped.records[0]
    for mine, other in (("x", "y"), ("y", "x")):
        for key in ("peak_acceleration_g", "peak_displacement_m", "irm_peak_acceleration_g",
                    "irm_peak_displacement_m", "R_a_pct", "R_d_pct", "residual_displacement_m", "cases"):
            assert getattr(a.layers[mine], key) == getattr(b.layers[other], key), (mine, key)
    assert a.cases == b.cases and a.peak_resultant_acceleration_g == b.peak_resultant_acceleration_g


def test_floor_motions_on_both_components(design):
    """modes: both components become floor motions; with a zero second component the x layer is
    the one-component floor record's row."""
    mode = srbdesign.design.modes_from(period=0.5)
    first = _record("A", 1)
    one = srbdesign.verify(design, [first], modes=mode).records[0]
    pair = srbdesign.verify(design, [_zero_pair(first)], modes=mode).records[0]
    assert pair.id == "A-floor+A-pair-floor"
    assert pair.layers["x"].to_dict() | {"path": None} == one.to_dict() | {"path": None}


def test_a_suite_of_records_and_pairs_is_refused(design):
    with pytest.raises(InputError, match="a suite is either single records or horizontal pairs, not both"):
        srbdesign.verify(design, [_record("A", 1), _zero_pair(_record("C", 5))])


def test_kept_histories_of_a_pair_are_its_governing_case(bounded):
    """For figures (orbits per governing case): with bounds the pair's runs kept with histories
    are those of its governing property case at that case's governing orientation; the row's
    own values stay the nominal ones."""
    pair = srbdesign.RecordPair(_record("A", 2), _record("B", 3))
    plain = verify_records(bounded, [pair], angles_deg=(0.0, 45.0, 90.0))
    kept = verify_records(bounded, [pair], angles_deg=(0.0, 45.0, 90.0), keep_histories=True)
    assert kept.records == plain.records
    row, check = kept.records[0], kept.responses[pair.id]
    case = next(c for c in property_cases(*BOUNDS.values()) if c.name == row.governing["acceleration"])
    assert check.ari.x.bearing == case.apply(bounded.model())
    assert check.ari.peak_resultant_acceleration_g == row.governing_peak_acceleration_g
    assert check.ari.x.t.size > 0
