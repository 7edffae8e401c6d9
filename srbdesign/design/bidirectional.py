"""Two-component verification (issue 12): a design checked on horizontal record pairs.

Each pair is turned into the bearing axes by one angle or by every angle of a sweep
(:mod:`srbdesign.core.bidirectional`); the worst orientation is the one with the largest ARI-SRB
resultant peak acceleration, and the pass rule applies to that resultant. The IRM-SRB baseline
(beta = 0 on both layers) gives R_a and R_d (eqs 23, 24) on the resultant peaks. The y layer has
the design's bearing unless ``bearing_y`` gives it other values (the bearing options of the
command line, e.g. ``{"friction": 600}``). Edge units (g, m, deg); nothing here changes its inputs.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, fields
from typing import Any, Callable, Mapping, Sequence

from srbdesign.core.bidirectional import (
    AngleSweep, PairCheck, PairExcitation, check_pair, make_pair, rotate, sweep_angles,
)
from srbdesign.core.integrator import Response
from srbdesign.design.results import Design
from srbdesign.design.scaling import SuiteScaling, secant_periods
from srbdesign.design.adjust import DEFAULT_TOLERANCE, suite_value
from srbdesign.design.verification import (
    RecordResult, check_inputs, record_result, record_set, stop_row, suite_summary,
)
from srbdesign.errors import ParameterError
from srbdesign.io.pairs import RecordPair
from srbdesign.io.record import Record
from srbdesign.options import Y_LAYER_OPTIONS
from srbdesign.units import G

#: Columns of the per-pair CSV tables (``verify --csv``, batch ``tables/``).
PAIR_CSV_COLUMNS = ["id", "set", "angle_deg", "pga_g", "peak_resultant_acceleration_g",
                    "peak_resultant_displacement_m", "irm_peak_resultant_acceleration_g",
                    "irm_peak_resultant_displacement_m", "R_a_pct", "R_d_pct", "passed", "scale_factor"]
#: The per-pair values summarised per set (mean and max).
PAIR_SUMMARY_VALUES = ("peak_resultant_acceleration_g", "peak_resultant_displacement_m",
                       "irm_peak_resultant_acceleration_g", "irm_peak_resultant_displacement_m",
                       "R_a_pct", "R_d_pct")


@dataclass(frozen=True)
class AngleResult:
    """Resultant peaks [g] [m] of the ARI-SRB and the IRM-SRB at one orientation [deg]."""

    angle_deg: float
    peak_resultant_acceleration_g: float
    peak_resultant_displacement_m: float
    irm_peak_resultant_acceleration_g: float
    irm_peak_resultant_displacement_m: float

    def to_dict(self) -> dict:
        return {f.name: getattr(self, f.name) for f in fields(self)}


def _angle_result(check: PairCheck) -> AngleResult:
    return AngleResult(check.ari.angle_deg, check.ari.peak_resultant_acceleration_g,
                       check.ari.peak_resultant_displacement_m, check.irm.peak_resultant_acceleration_g,
                       check.irm.peak_resultant_displacement_m)


@dataclass(frozen=True)
class PairResult:
    """One record pair at its worst orientation ``angle_deg`` [deg]: the resultant peaks [g] [m]
    of the ARI-SRB and IRM-SRB, R_a and R_d [%] on them, each layer's one-component row, whether
    the pair passes (resultant acceleration), and with a sweep the peaks at every angle;
    ``scale_factor`` [-]: the factor both components were scaled by (--scale-pga or
    target-spectrum scaling on RotD100; 1 when unscaled)."""

    id: str
    set: str
    components: tuple[str, str]
    angle_deg: float
    pga_g: float
    peak_resultant_acceleration_g: float
    peak_resultant_displacement_m: float
    irm_peak_resultant_acceleration_g: float
    irm_peak_resultant_displacement_m: float
    R_a_pct: float | None
    R_d_pct: float | None
    layers: Mapping[str, RecordResult]
    passed: bool
    displacement_ratio: float | None = None
    notes: tuple[str, ...] = ()
    by_angle: tuple[AngleResult, ...] | None = None
    scale_factor: float = 1.0

    def to_dict(self) -> dict:
        doc: dict[str, Any] = {f.name: getattr(self, f.name) for f in fields(self)}
        doc["components"] = list(self.components)
        doc["layers"] = {k: v.to_dict() for k, v in self.layers.items()}
        doc["notes"] = list(self.notes)
        if self.by_angle is None:
            del doc["by_angle"]
        else:
            doc["by_angle"] = [a.to_dict() for a in self.by_angle]
        return doc


def _layer_row(pair: RecordPair, exc: PairExcitation, axis: int, check: PairCheck,
               limit_g: float) -> RecordResult:
    """The one-component row of the x (``axis`` 0) or y layer at the check's orientation."""
    ari: Response = (check.ari.x, check.ari.y)[axis]
    irm: Response = (check.irm.x, check.irm.y)[axis]
    ground = rotate(exc, check.angle)[axis]
    name = pair.components[axis]
    rec = Record(name, ground.dt, ground.accel / G)
    stop = stop_row([ari])  # end stops: each layer's own, along its axis
    ok_stop = stop is None or stop.get("stop_force_ratio") is None or stop["stop_force_ratio"] <= 1.0
    return record_result(ari, irm, id=name, set=record_set(pair.first), pga_g=rec.pga_g,
                         pgv_mps=rec.pgv_mps, path=(pair.first, pair.second)[axis].path,
                         passed=ari.peak_acceleration_g <= limit_g and ok_stop, residual_displacement_m=None,
                         scale_factor=_scale_factor(pair), stop=stop)


def _stop_ok(row: RecordResult) -> bool:
    """A layer's end-stop force within the stop's rating (True without stops or a rating)."""
    return row.stop is None or row.stop.get("stop_force_ratio") is None or row.stop["stop_force_ratio"] <= 1.0


def _scale_factor(pair: RecordPair) -> float:
    """The factor [-] both components of ``pair`` were scaled by (1 when unscaled)."""
    return float(pair.first.metadata.get("scale_factor", 1.0))


def check_record_pair(design: Design, pair: RecordPair, angles_deg: Sequence[float], *,
                      bearing_y: Design | None = None, limit_g: float = math.inf,
                      sweep: bool = False) -> tuple[PairResult, AngleSweep]:
    """One pair at ``angles_deg`` [deg]: (row at the worst angle, the sweep of core results).
    ``sweep``: keep the peaks at every angle in the row's ``by_angle``. The design's
    ``capacity_m`` [m], where set, bounds the resultant displacement."""
    exc = make_pair(pair.first.dt_s, pair.first.acceleration_mps2, pair.second.dt_s,
                    pair.second.acceleration_mps2, pair.components)
    by = None if bearing_y is None else bearing_y.model()
    result = sweep_angles(design.model(), exc, [math.radians(a) for a in angles_deg], bearing_y=by)
    worst = result.worst
    ari, irm = worst.ari, worst.irm
    ratio = None if design.capacity_m is None else ari.peak_resultant_displacement_m / design.capacity_m
    layers = {"x": _layer_row(pair, exc, 0, worst, limit_g), "y": _layer_row(pair, exc, 1, worst, limit_g)}
    row = PairResult(
        id=pair.id, set=record_set(pair.first), components=pair.components,
        angle_deg=angles_deg[result.worst_index], pga_g=max(pair.first.pga_g, pair.second.pga_g),
        peak_resultant_acceleration_g=ari.peak_resultant_acceleration_g,
        peak_resultant_displacement_m=ari.peak_resultant_displacement_m,
        irm_peak_resultant_acceleration_g=irm.peak_resultant_acceleration_g,
        irm_peak_resultant_displacement_m=irm.peak_resultant_displacement_m,
        R_a_pct=worst.R_a_pct, R_d_pct=worst.R_d_pct,
        layers=layers,
        passed=(ari.peak_resultant_acceleration_g <= limit_g and (ratio is None or ratio <= 1.0)
                and all(_stop_ok(layer) for layer in layers.values())),
        displacement_ratio=ratio, notes=exc.notes,
        by_angle=tuple(_angle_result(c) for c in result.cases) if sweep else None,
        scale_factor=_scale_factor(pair),
    )
    return row, result


@dataclass(frozen=True)
class PairVerification:
    """A design checked on record pairs: like :class:`~srbdesign.design.verification.Verification`,
    the suite value [g] over the pairs' resultant peak accelerations, one :class:`PairResult` each;
    ``scaling`` the target-spectrum scaling of the pairs (RotD100; None: not scaled to a target)."""

    beta: float
    passed: bool
    criterion: str
    criterion_option: str
    suite_value_g: float
    target_g: float
    tolerance: float
    limit_g: float
    pga_demand_g: float | None
    angles_deg: tuple[float, ...]
    records: tuple[PairResult, ...]
    warnings: tuple[str, ...]
    bearing: dict
    bearing_y: dict
    design: Design
    design_source: str = "srbdesign.verify"
    overridden: tuple[str, ...] = ()
    scaling: SuiteScaling | None = None

    @property
    def final_passed(self) -> bool:
        return self.passed

    def to_dict(self) -> dict:
        """The document of ``verify --json`` for pairs."""
        rows = [r.to_dict() for r in self.records]
        headroom = self.limit_g - self.suite_value_g
        doc = {
            "beta": self.beta, "passed": self.passed, "bidirectional": True,
            "criterion": self.criterion, "criterion_option": self.criterion_option,
            "suite_value_g": self.suite_value_g, "target_g": self.target_g,
            "tolerance": self.tolerance, "limit_g": self.limit_g, "pga_demand_g": self.pga_demand_g,
            "headroom_g": headroom, "headroom_pct": headroom / self.limit_g * 100.0,
            "angles_deg": list(self.angles_deg), "capacity_m": self.design.capacity_m,
            "failed_records": [r.id for r in self.records if not r.passed], "records": rows,
            "summary": suite_summary(rows, PAIR_SUMMARY_VALUES), "warnings": list(self.warnings),
            "bearing": dict(self.bearing), "bearing_y": dict(self.bearing_y),
            "final_passed": self.final_passed, "design_source": self.design_source,
            "overridden": list(self.overridden), "missing": [],
            "secant_periods": secant_periods(self.design, [r.peak_resultant_displacement_m
                                                           for r in self.records]),
        }
        if self.scaling is not None:
            doc["scaling"] = self.scaling.to_dict()
        return doc


def y_layer_design(design: Design, options: Mapping[str, Any] | None) -> tuple[Design | None, list[str]]:
    """The y layer's design: ``design`` with the y options (:data:`Y_LAYER_OPTIONS`) applied,
    or None (the same as x) when none is given. Returns (design, ``key: old -> new`` list)."""
    from srbdesign.design.overrides import apply_overrides

    options = {k: v for k, v in (options or {}).items() if v is not None}
    bad = sorted(set(options) - set(Y_LAYER_OPTIONS))
    if bad:
        raise ParameterError("--bearing-y", ", ".join(bad),
                             "bearing options of the y layer: " + ", ".join(Y_LAYER_OPTIONS))
    if not options:
        return None, []
    return apply_overrides(design, options)


def verify_pairs(design: Design, pairs: Sequence[RecordPair], *, angles_deg: Sequence[float] = (0.0,),
                 sweep: bool = False, bearing_y: Mapping[str, Any] | None = None,
                 tolerance: float = DEFAULT_TOLERANCE, criterion: str = "auto",
                 keep_histories: bool = False, progress: Callable[[str], None] | None = None,
                 warnings: Sequence[str] = (), **context: Any) -> tuple[PairVerification, dict]:
    """Verify ``design`` on record pairs at ``angles_deg`` [deg] (``sweep``: list every angle).

    Returns (the verification, ``{pair id: PairCheck}`` at each pair's worst orientation; with
    ``keep_histories`` rerun there keeping the histories, for figures).
    """
    check_inputs(pairs, design.target_g, tolerance, criterion)
    for name, bounds in (("friction_bounds", design.friction_bounds), ("inertance_bounds", design.inertance_bounds)):
        if bounds is not None and tuple(bounds) != (1.0, 1.0):
            raise ParameterError(name, tuple(bounds), "1,1 for record pairs (property bounds are not "
                                 "available for pairs yet)")
    angles = tuple(float(a) for a in angles_deg)
    if not angles:
        raise ParameterError("--angles", "[]", "at least one angle")
    design_y, changed_y = y_layer_design(design, bearing_y)
    limit = design.target_g * (1.0 + tolerance)
    rows, sweeps = [], {}
    for pair in pairs:
        row, result = check_record_pair(design, pair, angles, bearing_y=design_y, limit_g=limit,
                                        sweep=sweep)
        rows.append(row)
        worst = result.worst
        if keep_histories:
            exc = make_pair(pair.first.dt_s, pair.first.acceleration_mps2, pair.second.dt_s,
                            pair.second.acceleration_mps2, pair.components)
            worst = check_pair(design.model(), exc, worst.angle, keep_history=True,
                               bearing_y=None if design_y is None else design_y.model())
        sweeps[pair.id] = worst
        if progress is not None:
            progress(pair.id)
    used, value = suite_value([r.peak_resultant_acceleration_g for r in rows], criterion)
    notes = [f"{r.id}: {n}" for r in rows for n in r.notes]
    bearing = design.model()
    # the suite rule on the resultant accelerations; a capacity bounds every resultant displacement
    passed = value <= limit and all(r.displacement_ratio is None or r.displacement_ratio <= 1.0 for r in rows) \
        and all(_stop_ok(layer) for r in rows for layer in r.layers.values())
    return PairVerification(
        beta=bearing.beta, passed=passed, criterion=used, criterion_option=criterion,
        suite_value_g=value, target_g=design.target_g, tolerance=tolerance, limit_g=limit,
        pga_demand_g=design.pga_g, angles_deg=angles, records=tuple(rows),
        warnings=tuple(warnings) + tuple(bearing.warnings) + tuple(notes),
        bearing=design.bearing.to_dict(),
        bearing_y=(design_y or design).bearing.to_dict() | {"overridden": changed_y},
        design=design, **context,
    ), sweeps


def orientations_deg(angle: float | None, angles: tuple[float, float, float] | None) -> tuple[tuple[float, ...], bool]:
    """(angles [deg], whether they are a sweep) from one angle [deg] or ``(start, stop, step)``
    [deg] (not both; neither: 0 deg)."""
    from srbdesign.core.bidirectional import angle_grid

    if angle is not None and angles is not None:
        raise ParameterError("angle / angles", (angle, angles), "one orientation or a sweep, not both")
    if angles is not None:
        return angle_grid(*angles), True
    return (0.0 if angle is None else float(angle),), False
