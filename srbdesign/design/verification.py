"""Section 3.3 and the last box of Figure 24: response-history verification of a design on
records, the IRM-SRB (same bearing, beta = 0) as baseline, and ``adjust`` (design/adjust.py):
lower beta until the suite passes. Inputs and results in edge units; nothing here changes its inputs.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field, fields, replace
from typing import Any, Callable, Mapping, Sequence

from srbdesign.budgets import STEPS, check_samples
from srbdesign.core.checks import residual_displacement, restoring_force_check
from srbdesign.core.excitation import SampledExcitation
from srbdesign.core.integrator import Response, simulate
from srbdesign.core.models import NOMINAL, Bearing, PropertyCase
from srbdesign.design.adjust import (
    CRITERIA, DEFAULT_TOLERANCE, Adjustment, adjust_beta, suite_cases,
)
from srbdesign.design.checks import (
    CaseResult, InerterForce, cases_of, check_rows, governing, restoring_force_doc, worst_residual,
)
from srbdesign.design.indices import R_a, R_d, mean_max
from srbdesign.design.results import Design
from srbdesign.design.scaling import SuiteScaling, secant_periods
from srbdesign.errors import ParameterError, require_number
from srbdesign.io.record import Record
from srbdesign.options import BETA_SEARCH_DEFAULTS

#: Record sets of the catalog; any other record is in ``other``.
RECORD_SETS = ("far-field", "near-fault")
#: The per-record values summarised per set (mean and max).
SUMMARY_VALUES = ("peak_acceleration_g", "peak_displacement_m", "governing_peak_acceleration_g",
                  "governing_peak_displacement_m", "irm_peak_acceleration_g",
                  "irm_peak_displacement_m", "R_a_pct", "R_d_pct", "residual_displacement_m",
                  "peak_inerter_force_N")


def record_set(record: Record) -> str:
    """``far-field``, ``near-fault`` or ``other``."""
    s = record.metadata.get("set")
    return s if s in RECORD_SETS else "other"


@dataclass(frozen=True)
class RecordResult:
    """One record: the ARI-SRB (design beta) and IRM-SRB (beta = 0) peaks [g] [m], R_a and R_d
    [%] (eqs 23, 24; None when the IRM-SRB never moved), whether the record passes, and the
    factor [-] it was scaled by (--scale-pga or target-spectrum scaling; 1 when unscaled).

    The ARI peaks ``peak_acceleration_g`` / ``peak_displacement_m`` are the nominal case's (the
    paper's numbers); ``cases`` has every property case's (issue 11), ``governing`` names the
    case of the largest peak acceleration, displacement and inerter force, and
    ``governing_peak_acceleration_g`` / ``governing_peak_displacement_m`` are those largest
    peaks. ``residual_displacement_m``: ``|x_u|`` where the bearing comes to rest after the record (the largest over the cases; None when one did not settle within the time limit).
    ``displacement_ratio``: the governing peak displacement over the capacity (None without one).
    The record passes when every case meets the acceleration limit, the ratio is at most 1 and
    the residual is within ``--residual-limit`` (where given).
    """

    id: str
    set: str
    pga_g: float
    pgv_mps: float
    peak_acceleration_g: float
    peak_displacement_m: float
    irm_peak_acceleration_g: float
    irm_peak_displacement_m: float
    R_a_pct: float | None
    R_d_pct: float | None
    left_arc_range: bool
    irm_left_arc_range: bool
    residual_displacement_m: float | None
    path: str | None
    passed: bool
    scale_factor: float = 1.0
    cases: tuple[CaseResult, ...] = ()
    governing: Mapping = field(default_factory=dict)
    displacement_ratio: float | None = None
    inerter: InerterForce | None = None
    stop: Mapping | None = None  #: end stops: impacts, peak impact velocity, stop force and energy (worst case)

    @property
    def governing_peak_acceleration_g(self) -> float:
        """The largest ARI peak acceleration over the property cases [g] (nominal without cases)."""
        return max((c.peak_acceleration_g for c in self.cases), default=self.peak_acceleration_g)

    @property
    def governing_peak_displacement_m(self) -> float:
        """The largest ARI peak displacement over the property cases [m] (nominal without cases)."""
        return max((c.peak_displacement_m for c in self.cases), default=self.peak_displacement_m)

    def to_dict(self) -> dict:
        doc = {f.name: getattr(self, f.name) for f in fields(self) if f.name not in ("inerter", "stop")}
        if self.stop is not None:
            doc.update(self.stop)
        doc["governing_peak_acceleration_g"] = self.governing_peak_acceleration_g
        doc["governing_peak_displacement_m"] = self.governing_peak_displacement_m
        doc["cases"] = [c.to_dict() for c in self.cases]
        doc["governing"] = dict(self.governing)
        if self.inerter is not None:
            doc.update(self.inerter.to_dict())
        return doc


@dataclass(frozen=True)
class RecordChecks:
    """What a record is checked against (issue 11): the property cases, the capacity [m], the
    residual limit [m], the gear radii [m] of eq (19)."""

    cases: tuple[PropertyCase, ...] = (NOMINAL,)
    capacity_m: float | None = None
    residual_limit_m: float | None = None
    gear_radii: tuple[float, float, float, float] | None = None


def _case_run(bearing: Bearing, case: PropertyCase, exc: SampledExcitation, keep: bool,
              checks: RecordChecks) -> tuple[CaseResult, Response, InerterForce]:
    b = case.apply(bearing)
    r = simulate(b, exc, store_history=keep)
    force = InerterForce.of(r, exc, checks.gear_radii)
    rest = residual_displacement(b, exc)
    return CaseResult(case.name, case.friction_factor, case.inertance_factor, r.peak_acceleration_g,
                      r.peak_displacement, force.peak_inerter_force_N, rest.residual_displacement,
                      rest.settled), r, force


#: The columns of the per-record CSV tables of batch verify jobs (``tables/<job>_records.csv``).
RECORD_CSV_COLUMNS = ("id", "set", "pga_g", "pgv_mps", "peak_acceleration_g", "peak_displacement_m",
                      "irm_peak_acceleration_g", "irm_peak_displacement_m", "R_a_pct", "R_d_pct",
                      "left_arc_range", "passed")
#: The columns of ``verify --csv``: those, then scaling and the design checks (issues 11, 13).
VERIFY_CSV_COLUMNS = RECORD_CSV_COLUMNS + ("scale_factor", "residual_displacement_m",
                                           "displacement_ratio", "peak_inerter_force_N")


def record_result(ari: Response, irm: Response, *, id: str, set: str, pga_g: float, pgv_mps: float,
                  path: str | None, passed: bool, residual_displacement_m: float | None,
                  **checks: Any) -> RecordResult:
    """The row of one record (or one layer of a pair) from its ARI-SRB and IRM-SRB responses;
    ``checks``: the design-check fields of :class:`RecordResult` (cases, displacement ratio, ...)."""
    return RecordResult(
        id=id, set=set, pga_g=pga_g, pgv_mps=pgv_mps,
        peak_acceleration_g=ari.peak_acceleration_g, peak_displacement_m=ari.peak_displacement,
        irm_peak_acceleration_g=irm.peak_acceleration_g, irm_peak_displacement_m=irm.peak_displacement,
        R_a_pct=R_a(ari.peak_acceleration, irm.peak_acceleration),
        R_d_pct=R_d(ari.peak_displacement, irm.peak_displacement),
        left_arc_range=ari.left_arc_range, irm_left_arc_range=irm.left_arc_range,
        residual_displacement_m=residual_displacement_m, path=path, passed=passed, **checks,
    )


def run_record_pair(bearing: Bearing, record: Record, limit_g: float = math.inf,
                    keep_histories: bool = False,
                    checks: RecordChecks = RecordChecks()) -> tuple[RecordResult, Response, Response]:
    """ARI-SRB (the bearing's beta, every property case) and IRM-SRB (beta = 0, nominal) on one
    record: (row, nominal ari, irm)."""
    exc = SampledExcitation(record.dt_s, record.acceleration_mps2, record.name)
    runs = [_case_run(bearing, c, exc, keep_histories and c is checks.cases[0], checks)
            for c in checks.cases]
    cases = tuple(c for c, _, _ in runs)
    ari = runs[0][1]
    irm = simulate(bearing.with_beta(0.0), exc, store_history=keep_histories)
    D = max(c.peak_displacement_m for c in cases)
    ratio = None if checks.capacity_m is None else D / checks.capacity_m
    residual = worst_residual(cases)
    stop = stop_row([r for _, r, _ in runs])
    passed = (all(c.peak_acceleration_g <= limit_g for c in cases) and (ratio is None or ratio <= 1.0)
              and (checks.residual_limit_m is None
                   or (residual is not None and residual <= checks.residual_limit_m))
              and (stop is None or stop.get("stop_force_ratio") is None or stop["stop_force_ratio"] <= 1.0))
    row = record_result(
        ari, irm, id=record.name, set=record_set(record), pga_g=record.pga_g, pgv_mps=record.pgv_mps,
        path=record.path, passed=passed, residual_displacement_m=residual,
        scale_factor=float(record.metadata.get("scale_factor", 1.0)),
        cases=cases, governing=governing(cases), displacement_ratio=ratio,
        inerter=InerterForce.worst([f for _, _, f in runs]), stop=stop,
    )
    return row, ari, irm


def stop_row(responses: Sequence[Response]) -> dict | None:
    """The end-stop keys of a verify row, the worst over the property cases: ``impacts``,
    ``peak_impact_velocity_mps``, ``peak_stop_force_N``, ``stop_energy_J`` and, with a rating,
    ``stop_force_ratio`` (peak force over rating); None for a bearing without stops."""
    stop = responses[0].bearing.stop
    if stop is None:
        return None
    rows = [r.stop_summary() for r in responses]
    out = {k: max(row[k] for row in rows) for k in rows[0]}
    if stop.rating is not None:
        out["stop_force_ratio"] = out["peak_stop_force_N"] / stop.rating
    return out


def by_set(rows: Sequence[dict]) -> dict[str, list[dict]]:
    """The rows of each record set (far-field, near-fault, other; by their ``set``) and ``all``,
    sets without rows left out."""
    groups = {name: [r for r in rows if r["set"] == name] for name in (*RECORD_SETS, "other")}
    groups["all"] = list(rows)
    return {name: rs for name, rs in groups.items() if rs}


def suite_summary(rows: Sequence[dict], values: Sequence[str] = SUMMARY_VALUES) -> dict:
    """Per set (far-field, near-fault, other, all): the number of records and the mean and max
    of each of ``values`` (None where no record has one)."""
    out: dict[str, dict] = {}
    for name, rs in by_set(rows).items():
        out[name] = {"records": len(rs)}
        for key in values:
            st = mean_max(r.get(key) for r in rs)
            out[name][f"mean_{key}"] = st["mean"]
            out[name][f"max_{key}"] = st["max"]
    return out


@dataclass(frozen=True)
class Verification:
    """A design checked on a suite of records (Section 3.3).

    ``passed``: the suite value [g] (``criterion``: max or mean of the ARI peaks) is at most
    ``limit_g`` = target (1 + tolerance); ``records`` has one :class:`RecordResult` per record;
    ``adjust`` (with ``adjust=True``) the :class:`Adjustment`; ``final_passed`` whether the
    design, adjusted where asked, passes; ``design`` the design after any adjustment;
    ``scaling`` the target-spectrum scaling of the records (None: not scaled to a target).

    Issue 11: the suite criterion is applied per property case (``cases``: one
    ``{name, friction_factor, inertance_factor, criterion, suite_value_g, passed}`` each);
    ``suite_value_g`` is the governing case's (``governing_case``); ``passed`` also needs every
    record within the capacity and the residual limit (where given). ``restoring_force`` is the
    ASCE 7 17.2.4.4-form check at the suite's governing peak displacement; ``design_checks``
    the table rows.
    """

    beta: float
    passed: bool
    criterion: str
    criterion_option: str
    suite_value_g: float
    target_g: float
    tolerance: float
    limit_g: float
    pga_demand_g: float | None
    records: tuple[RecordResult, ...]
    warnings: tuple[str, ...]
    bearing: dict
    final_passed: bool
    design: Design
    adjust: Adjustment | None = None
    design_source: str = "srbdesign.verify"
    overridden: tuple[str, ...] = ()
    missing: tuple[str, ...] = ()
    responses: dict | None = None
    scaling: SuiteScaling | None = None
    friction_bounds: tuple[float, float] = (1.0, 1.0)
    inertance_bounds: tuple[float, float] = (1.0, 1.0)
    capacity_m: float | None = None
    residual_limit_m: float | None = None
    cases: tuple[Mapping, ...] = ()
    governing_case: str = NOMINAL.name
    restoring_force: Mapping | None = None
    design_checks: tuple[Mapping, ...] = ()
    mce: Mapping | None = None  #: the suite scaled to the MCE level (``verify --mce-scale``), or None

    @property
    def headroom_g(self) -> float:
        return self.limit_g - self.suite_value_g

    @property
    def headroom_pct(self) -> float:
        return self.headroom_g / self.limit_g * 100.0

    @property
    def failed_records(self) -> list[str]:
        return [r.id for r in self.records if not r.passed]

    def to_dict(self) -> dict:
        """The document of ``verify --json`` (without the files the CLI adds)."""
        rows = [r.to_dict() for r in self.records]
        doc: dict[str, Any] = {
            "beta": self.beta, "passed": self.passed, "criterion": self.criterion,
            "criterion_option": self.criterion_option, "suite_value_g": self.suite_value_g,
            "target_g": self.target_g, "tolerance": self.tolerance, "limit_g": self.limit_g,
            "pga_demand_g": self.pga_demand_g, "headroom_g": self.headroom_g,
            "headroom_pct": self.headroom_pct, "failed_records": self.failed_records,
            "records": rows, "summary": suite_summary(rows), "warnings": list(self.warnings),
            "bearing": dict(self.bearing),
            "secant_periods": secant_periods(
                self.design, [r.governing_peak_displacement_m for r in self.records],
                "suite mean peak displacement" if all(len(r.cases) <= 1 for r in self.records)
                else "suite mean governing-case peak displacement"),
            "friction_bounds": list(self.friction_bounds), "inertance_bounds": list(self.inertance_bounds),
            "capacity_m": self.capacity_m, "residual_limit_m": self.residual_limit_m,
            "cases": [dict(c) for c in self.cases], "governing_case": self.governing_case,
            "restoring_force": None if self.restoring_force is None else dict(self.restoring_force),
            "peak_inerter_force_N": max(r.inerter.peak_inerter_force_N for r in self.records),
            "design_checks": [dict(r) for r in self.design_checks],
        }
        if self.mce is not None:
            doc["mce"] = dict(self.mce)
        if self.scaling is not None:
            doc["scaling"] = self.scaling.to_dict()
        if self.adjust is not None:
            doc["adjust"] = self.adjust.to_dict()
        doc.update({"final_passed": self.final_passed, "design_source": self.design_source,
                    "overridden": list(self.overridden), "missing": list(self.missing)})
        return doc


def check_inputs(records: Sequence, target_g: float | None, tolerance: float, criterion: str) -> None:
    """The target, tolerance and criterion of a verification, and at least one record (or pair)."""
    from srbdesign.errors import InputError

    if target_g is None:
        raise InputError("--target: no acceleration target (give --target, or a design file)")
    if not (math.isfinite(tolerance) and tolerance >= 0):
        raise ParameterError("--tolerance", tolerance, "zero or a positive fraction (0.2 = 20 %)")
    if not (math.isfinite(target_g) and target_g > 0):
        raise ParameterError("--target", target_g, "a positive acceleration [g]")
    if criterion not in CRITERIA:
        raise ParameterError("--criterion", criterion, "one of auto, max, mean")
    if not records:
        raise ParameterError("--records", "[]", "at least one record")


def _record_warnings(row: RecordResult, record: Record, pga_demand_g: float | None) -> list[str]:
    warnings = []
    if pga_demand_g is not None and record.pga_g > pga_demand_g:
        warnings.append(
            f"{record.name}: PGA {record.pga_g:.3f} g exceeds the design PGA demand {pga_demand_g:g} g; "
            "the procedure assumes records at or below it (Sections 3.3 and 4); "
            "--scale-pga scales records to a PGA"
        )
    if not row.left_arc_range:
        warnings.append(f"{record.name}: the roller stayed in the arc range (peak x_u <= d)")
    if row.stop is not None and row.stop["impacts"] > 0:
        warnings.append(f"{record.name} (PGV {record.pgv_mps:.3g} m/s) reaches the end stops: "
                        f"{row.stop['impacts']} impact(s), up to {row.stop['peak_impact_velocity_mps']:.3g} m/s, "
                        f"peak stop force {row.stop['peak_stop_force_N']:.4g} N")
    return warnings


def check_records_budget(records: Sequence[Record], runs: int) -> None:
    """Refuse records above the budgets before running them: the largest one's history in
    memory, and ``runs`` runs of every record's points as work."""
    if records:
        big = max(records, key=lambda r: r.npts)
        check_samples(big.npts, f"record {big.name} ({big.npts} points)")
        total = sum(r.npts for r in records)
        STEPS.check(total * runs, f"{len(records)} record(s) of {total} points in all, {runs} runs "
                                  "each (the property cases and beta = 0)")


def verify_records(design: Design, records: Sequence[Record], *, tolerance: float = DEFAULT_TOLERANCE,
                   criterion: str = "auto", adjust: bool = False,
                   beta_tol: float = BETA_SEARCH_DEFAULTS["beta_tol"], keep_histories: bool = False,
                   progress: Callable[[str], None] | None = None, warnings: Sequence[str] = (),
                   residual_limit: float | None = None,
                   gear_radii: tuple[float, float, float, float] | None = None,
                   mce_scale: float | None = None,
                   **context: Any) -> Verification:
    """Verify ``design`` on ``records`` and, with ``adjust``, lower beta until it passes.

    Every record runs in every property case of the design's bounds (``friction_bounds``,
    ``inertance_bounds``) and is checked against its ``capacity_m`` [m] and ``residual_limit``
    [m] (issue 11); ``gear_radii`` [m] (default: the design's) add the flywheel torque and speed.
    The design is not changed: the result's ``design`` is the adjusted one. ``warnings`` come
    first in the result's warnings (e.g. from sizing or reading the records); ``context`` sets
    ``design_source``, ``overridden`` and ``missing``. ``keep_histories`` keeps the responses
    ``{id: (ari, irm)}`` of the nominal case in ``responses`` (for figures). ``mce_scale`` F [-]:
    every record is also run scaled by F (e.g. 1.5, the ASCE 7 ratio of MCE_R to the design
    earthquake) for the displacement, capacity and stop checks only (the acceleration target
    stays at the design level): the result's ``mce``; the design passes only if those pass too.
    """
    check_inputs(records, design.target_g, tolerance, criterion)
    if residual_limit is not None:
        require_number("--residual-limit", residual_limit, "m")
    bearing = design.model()
    limit = design.target_g * (1.0 + tolerance)
    cases = cases_of(design.friction_bounds, design.inertance_bounds)
    if gear_radii is None:
        gear_radii = _design_gear_radii(design)
    checks = RecordChecks(cases, design.capacity_m, residual_limit, gear_radii)
    if mce_scale is not None:
        require_number("--mce-scale", mce_scale, "-")
    check_records_budget(records, (len(cases) + 1) * (2 if mce_scale is not None else 1))
    rows, responses, notes = _run_records(bearing, records, limit, keep_histories, checks,
                                          design.pga_g, progress)
    per_case = suite_cases(rows, cases, criterion, limit)
    gov = max(per_case, key=lambda c: c["suite_value_g"])
    passed = all(c["passed"] for c in per_case) and _records_pass(rows, residual_limit)
    rf, table = _design_checks(bearing, design, rows, per_case, limit, residual_limit)
    mce = None
    if mce_scale is not None:
        mce, mce_rows = _mce_level(bearing, records, mce_scale, checks, progress)
        passed = passed and mce["passed"]
        table = list(table) + mce_rows
    result = Verification(
        beta=bearing.beta, passed=passed, criterion=gov["criterion"], criterion_option=criterion,
        suite_value_g=gov["suite_value_g"], target_g=design.target_g, tolerance=tolerance, limit_g=limit,
        pga_demand_g=design.pga_g, records=tuple(rows),
        warnings=tuple(warnings) + tuple(bearing.warnings) + tuple(notes),
        bearing=design.bearing.to_dict(), final_passed=passed, design=design,
        responses=responses if keep_histories else None,
        friction_bounds=design.friction_bounds, inertance_bounds=design.inertance_bounds,
        capacity_m=design.capacity_m, residual_limit_m=residual_limit, cases=tuple(per_case),
        governing_case=gov["name"], restoring_force=rf, design_checks=tuple(table), mce=mce, **context,
    )
    if not adjust:
        return result
    return _adjusted(result, bearing, records, beta_tol, cases, residual_limit, gear_radii)


def _mce_level(bearing: Bearing, records: Sequence[Record], scale: float, checks: RecordChecks,
               progress: Callable[[str], None] | None) -> tuple[dict, list[dict]]:
    """Every record scaled by ``scale`` [-] in every property case, checked for the
    displacement capacity and the stop force only (no acceleration limit, no residual limit):
    the ``mce`` block and its design-check rows."""
    from srbdesign.design.checks import _pass, _row

    level = RecordChecks(checks.cases, checks.capacity_m, None, checks.gear_radii)
    out = []
    for rec in records:
        scaled = rec.scaled_to_pga(rec.pga_g * scale)
        row, _, _ = run_record_pair(bearing, scaled, math.inf, False, level)
        doc = {"id": rec.name, "pga_g": scaled.pga_g, "pgv_mps": scaled.pgv_mps,
               "peak_displacement_m": row.governing_peak_displacement_m,
               "displacement_ratio": row.displacement_ratio,
               "peak_acceleration_g": row.governing_peak_acceleration_g, "passed": row.passed}
        if row.stop is not None:
            doc.update(row.stop)
        out.append(doc)
        if progress is not None:
            progress(f"{rec.name} x {scale:g}")
    D = max(r["peak_displacement_m"] for r in out)
    label = f"at MCE (x {scale:g})"
    if checks.capacity_m is None:
        rows = [_row(f"displacement {label} (required capacity)", D, None, "m", "reported",
                     "no --capacity given: the MCE-level peak is the capacity the bearing needs")]
    else:
        rows = [_row(f"displacement / capacity {label}", D, checks.capacity_m, "m", _pass(D, checks.capacity_m))]
    stop = bearing.stop
    F = None
    if stop is not None:
        F = max(r["peak_stop_force_N"] for r in out)
        rows.append(_row(f"stop force {label}", F, stop.rating, "N",
                         "reported" if stop.rating is None else _pass(F, stop.rating)))
    mce = {"scale": scale, "passed": all(r["passed"] for r in out), "records": out,
           "max_peak_displacement_m": D, "max_peak_stop_force_N": F,
           "reaching_stops": [r["id"] for r in out if r.get("impacts", 0) > 0]}
    return mce, rows


def _design_gear_radii(design: Design) -> tuple[float, float, float, float] | None:
    """The gear radii [m] of the design's hardware (None without them)."""
    if design.hardware and "gear_radii_m" in design.hardware:
        return tuple(design.hardware["gear_radii_m"][k] for k in ("r_gw", "r_rp", "r_fp", "r_fw"))
    return None


def _run_records(bearing: Bearing, records: Sequence[Record], limit_g: float, keep: bool,
                 checks: RecordChecks, pga_demand_g: float | None,
                 progress: Callable[[str], None] | None) -> tuple[list, dict, list[str]]:
    """Every record on the ARI-SRB and the IRM-SRB: the rows, the nominal responses
    ``{id: (ari, irm)}`` (with ``keep``) and the records' warnings."""
    rows, responses, notes = [], {}, []
    for rec in records:
        row, ari, irm = run_record_pair(bearing, rec, limit_g, keep, checks)
        rows.append(row)
        if keep:
            responses[rec.name] = (ari, irm)
        notes += _record_warnings(row, rec, pga_demand_g)
        if progress is not None:
            progress(rec.name)
    return rows, responses, notes


def _records_pass(rows: Sequence[RecordResult], residual_limit: float | None) -> bool:
    """Every record within the displacement capacity and the residual limit [m] (where given)."""
    return all(
        (r.displacement_ratio is None or r.displacement_ratio <= 1.0)
        and (r.stop is None or r.stop.get("stop_force_ratio") is None or r.stop["stop_force_ratio"] <= 1.0)
        and (residual_limit is None or (r.residual_displacement_m is not None
                                        and r.residual_displacement_m <= residual_limit))
        for r in rows)


def _design_checks(bearing: Bearing, design: Design, rows: Sequence[RecordResult],
                   per_case: Sequence[dict], limit_g: float,
                   residual_limit: float | None) -> tuple[dict | None, list]:
    """The restoring-force check at the suite's governing peak displacement (None when no
    record moved the bearing) and the design-check table rows."""
    D = max(c.peak_displacement_m for r in rows for c in r.cases)
    rf = restoring_force_doc(restoring_force_check(bearing, D)) if D > 0 else None
    residuals = [r.residual_displacement_m for r in rows]
    table = check_rows(
        accelerations=[(c["name"], c["suite_value_g"]) for c in per_case], limit_g=limit_g,
        displacement_m=D, capacity_m=design.capacity_m, restoring_force=rf,
        inerter_force_N=max(r.inerter.peak_inerter_force_N for r in rows),
        residual_m=None if None in residuals else max(residuals), residual_limit_m=residual_limit,
        residual_checked=True, arc_range_m=bearing.d,
        stop_force_N=None if bearing.stop is None else max(r.stop["peak_stop_force_N"] for r in rows),
        stop_rating_N=None if bearing.stop is None else bearing.stop.rating)
    return rf, table


def _adjusted(result: Verification, bearing: Bearing, records: Sequence[Record], beta_tol: float,
              cases: Sequence[PropertyCase], residual_limit: float | None,
              gear_radii: tuple[float, float, float, float] | None) -> Verification:
    """``result`` with the adjust step: lower beta until the suite passes, then verify the
    adjusted design once more for its other checks (capacity, residual)."""
    from srbdesign.design.overrides import with_beta

    design = result.design
    adj = adjust_beta(bearing, records, target_g=design.target_g, tolerance=result.tolerance,
                      criterion=result.criterion_option, beta_tol=beta_tol, cases=cases)
    if not adj.needed:
        return replace(result, adjust=adj)
    if adj.beta is None:
        return replace(result, adjust=adj, final_passed=False)
    final_design = with_beta(design, adj.beta, f"beta adjusted by verify --adjust from "
                                               f"{bearing.beta:.6g} to {adj.beta:.6g}")
    final = verify_records(final_design, records, tolerance=result.tolerance,
                           criterion=result.criterion_option, residual_limit=residual_limit,
                           gear_radii=gear_radii,
                           mce_scale=None if result.mce is None else result.mce["scale"])
    more = () if final.passed else (
        f"--adjust: beta {adj.beta:.4g} meets the acceleration limit in every case, but the adjusted "
        "design fails another check (capacity or residual): see its design checks",)
    return replace(result, adjust=adj, final_passed=final.passed, design=final_design,
                   warnings=result.warnings + more)

