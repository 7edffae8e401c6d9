"""Section 3.3 and the last box of Figure 24: response-history verification of a design on
records, the IRM-SRB (same bearing, beta = 0) as baseline, and ``adjust``: lower beta until
the suite passes. Inputs and results in edge units; nothing here changes its inputs.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, fields, replace
from typing import Any, Callable, Sequence

from srbdesign.core.excitation import SampledExcitation
from srbdesign.core.integrator import Response, simulate
from srbdesign.core.models import Bearing
from srbdesign.design.indices import R_a, R_d, mean_max
from srbdesign.design.results import Design
from srbdesign.errors import ParameterError, require_number
from srbdesign.io.record import Record
from srbdesign.options import BETA_SEARCH_DEFAULTS, OPTIONS

#: Default pass tolerance: the paper calls 0.12 g against a 0.1 g target "almost comparable".
DEFAULT_TOLERANCE = OPTIONS["tolerance"].default
CRITERIA = ("auto", "max", "mean")
#: ``auto`` uses the suite mean from this many records on (ASCE 7 Ch. 17, EN 1998: 7 records).
MEAN_FROM_RECORDS = 7
#: Record sets of the catalog; any other record is in ``other``.
RECORD_SETS = ("far-field", "near-fault")
#: The per-record values summarised per set (mean and max).
SUMMARY_VALUES = ("peak_acceleration_g", "peak_displacement_m", "irm_peak_acceleration_g",
                  "irm_peak_displacement_m", "R_a_pct", "R_d_pct")


def record_set(record: Record) -> str:
    """``far-field``, ``near-fault`` or ``other``."""
    s = record.metadata.get("set")
    return s if s in RECORD_SETS else "other"


@dataclass(frozen=True)
class RecordResult:
    """One record: the ARI-SRB (design beta) and IRM-SRB (beta = 0) peaks [g] [m], R_a and R_d
    [%] (eqs 23, 24; None when the IRM-SRB never moved), and whether the record passes."""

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
    residual_displacement_m: float
    path: str | None
    passed: bool

    def to_dict(self) -> dict:
        return {f.name: getattr(self, f.name) for f in fields(self)}


#: The columns of the per-record CSV tables (``verify --csv``, batch verify jobs).
RECORD_CSV_COLUMNS = ("id", "set", "pga_g", "pgv_mps", "peak_acceleration_g", "peak_displacement_m",
                      "irm_peak_acceleration_g", "irm_peak_displacement_m", "R_a_pct", "R_d_pct",
                      "left_arc_range", "passed")


def run_record_pair(bearing: Bearing, record: Record, limit_g: float = math.inf,
                    keep_histories: bool = False) -> tuple[RecordResult, Response, Response]:
    """ARI-SRB (the bearing's beta) and IRM-SRB (beta = 0) on one record: (row, ari, irm)."""
    exc = SampledExcitation(record.dt_s, record.acceleration_mps2, record.name)
    ari = simulate(bearing, exc, store_history=keep_histories)
    irm = simulate(bearing.with_beta(0.0), exc, store_history=keep_histories)
    row = RecordResult(
        id=record.name, set=record_set(record), pga_g=record.pga_g, pgv_mps=record.pgv_mps,
        peak_acceleration_g=ari.peak_acceleration_g, peak_displacement_m=ari.peak_displacement,
        irm_peak_acceleration_g=irm.peak_acceleration_g, irm_peak_displacement_m=irm.peak_displacement,
        R_a_pct=R_a(ari.peak_acceleration, irm.peak_acceleration),
        R_d_pct=R_d(ari.peak_displacement, irm.peak_displacement),
        left_arc_range=ari.left_arc_range, irm_left_arc_range=irm.left_arc_range,
        residual_displacement_m=ari.x_end, path=record.path,
        passed=ari.peak_acceleration_g <= limit_g,
    )
    return row, ari, irm


def suite_value(peaks_g: Sequence[float], criterion: str) -> tuple[str, float]:
    """(criterion used, value [g]) of the ARI peak accelerations of a suite."""
    if criterion not in CRITERIA:
        raise ParameterError("--criterion", criterion, "one of auto, max, mean")
    used = criterion
    if criterion == "auto":
        used = "mean" if len(peaks_g) >= MEAN_FROM_RECORDS else "max"
    return used, (sum(peaks_g) / len(peaks_g) if used == "mean" else max(peaks_g))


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
class AdjustTrial:
    """One beta tried by ``adjust``: the suite value [g], pass, mean and max peak displacement [m]."""

    beta: float
    suite_value_g: float
    passed: bool
    mean_peak_displacement_m: float
    max_peak_displacement_m: float

    def to_dict(self) -> dict:
        return {f.name: getattr(self, f.name) for f in fields(self)}


@dataclass(frozen=True)
class Adjustment:
    """``verify --adjust``: whether lowering beta was needed, the adjusted beta (None: even
    beta = 0 fails, see ``reason``), every trial, and the displacement cost against the design."""

    needed: bool
    beta: float | None
    trace: tuple[AdjustTrial, ...]
    reason: str | None = None
    adjusted: AdjustTrial | None = None
    design_trial: AdjustTrial | None = None

    def to_dict(self) -> dict:
        doc: dict[str, Any] = {"needed": self.needed, "beta": self.beta}
        if self.adjusted is not None and self.needed:
            doc["suite_value_g"] = self.adjusted.suite_value_g
        doc["trace"] = [t.to_dict() for t in self.trace]
        if self.reason is not None:
            doc["reason"] = self.reason
            return doc
        a, d = self.adjusted, self.design_trial

        def pct(x, y):
            return (x / y - 1.0) * 100.0 if y > 0 else None
        doc.update({
            "suite_value_g": a.suite_value_g,
            "mean_peak_displacement_m": a.mean_peak_displacement_m,
            "max_peak_displacement_m": a.max_peak_displacement_m,
            "design_mean_peak_displacement_m": d.mean_peak_displacement_m,
            "design_max_peak_displacement_m": d.max_peak_displacement_m,
            "mean_displacement_increase_pct": pct(a.mean_peak_displacement_m, d.mean_peak_displacement_m),
            "max_displacement_increase_pct": pct(a.max_peak_displacement_m, d.max_peak_displacement_m),
        })
        return doc


def adjust_beta(bearing: Bearing, records: Sequence[Record], *, target_g: float,
                tolerance: float = DEFAULT_TOLERANCE, criterion: str = "auto",
                beta_tol: float = BETA_SEARCH_DEFAULTS["beta_tol"]) -> Adjustment:
    """Lower beta by bisection on the suite criterion until the design passes (Figure 24, last box)."""
    require_number("--beta-tol", beta_tol, "-")
    limit = target_g * (1.0 + tolerance)
    trace: list[AdjustTrial] = []

    def evaluate(beta: float) -> AdjustTrial:
        rows = [run_record_pair(bearing.with_beta(beta), rec)[0] for rec in records]
        _, value = suite_value([r.peak_acceleration_g for r in rows], criterion)
        disp = [r.peak_displacement_m for r in rows]
        trial = AdjustTrial(beta, value, value <= limit, sum(disp) / len(disp), max(disp))
        trace.append(trial)
        return trial

    hi = evaluate(bearing.beta)
    if hi.passed:
        return Adjustment(False, bearing.beta, tuple(trace), adjusted=hi, design_trial=hi)
    lo = evaluate(0.0)
    if not lo.passed:
        return Adjustment(True, None, tuple(trace), reason=(
            f"even without an inerter (beta = 0, the IRM-SRB) the suite value is "
            f"{lo.suite_value_g:.4g} g above the limit {limit:.4g} g: lowering beta cannot pass; "
            "revisit the slope and friction (eq 10) or the target"))
    while hi.beta - lo.beta > beta_tol:
        mid = evaluate(0.5 * (lo.beta + hi.beta))
        if mid.passed:
            lo = mid
        else:
            hi = mid
    return Adjustment(True, lo.beta, tuple(trace), adjusted=lo, design_trial=trace[0])


@dataclass(frozen=True)
class Verification:
    """A design checked on a suite of records (Section 3.3).

    ``passed``: the suite value [g] (``criterion``: max or mean of the ARI peaks) is at most
    ``limit_g`` = target (1 + tolerance); ``records`` has one :class:`RecordResult` per record;
    ``adjust`` (with ``adjust=True``) the :class:`Adjustment`; ``final_passed`` whether the
    design, adjusted where asked, passes; ``design`` the design after any adjustment.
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
        }
        if self.adjust is not None:
            doc["adjust"] = self.adjust.to_dict()
        doc.update({"final_passed": self.final_passed, "design_source": self.design_source,
                    "overridden": list(self.overridden), "missing": list(self.missing)})
        return doc


def _check_inputs(records: Sequence[Record], target_g: float | None, tolerance: float, criterion: str) -> None:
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
    return warnings


def verify_records(design: Design, records: Sequence[Record], *, tolerance: float = DEFAULT_TOLERANCE,
                   criterion: str = "auto", adjust: bool = False,
                   beta_tol: float = BETA_SEARCH_DEFAULTS["beta_tol"], keep_histories: bool = False,
                   progress: Callable[[str], None] | None = None, warnings: Sequence[str] = (),
                   **context: Any) -> Verification:
    """Verify ``design`` on ``records`` and, with ``adjust``, lower beta until it passes.

    The design is not changed: the result's ``design`` is the adjusted one. ``warnings`` come
    first in the result's warnings (e.g. from sizing or reading the records); ``context`` sets
    ``design_source``, ``overridden`` and ``missing``. ``keep_histories`` keeps the responses
    ``{id: (ari, irm)}`` in ``responses`` (for figures).
    """
    from srbdesign.design.overrides import with_beta

    _check_inputs(records, design.target_g, tolerance, criterion)
    bearing = design.model()
    limit = design.target_g * (1.0 + tolerance)
    rows, responses, notes = [], {}, []
    for rec in records:
        row, ari, irm = run_record_pair(bearing, rec, limit, keep_histories)
        rows.append(row)
        if keep_histories:
            responses[rec.name] = (ari, irm)
        notes += _record_warnings(row, rec, design.pga_g)
        if progress is not None:
            progress(rec.name)
    used, value = suite_value([r.peak_acceleration_g for r in rows], criterion)
    result = Verification(
        beta=bearing.beta, passed=value <= limit, criterion=used, criterion_option=criterion,
        suite_value_g=value, target_g=design.target_g, tolerance=tolerance, limit_g=limit,
        pga_demand_g=design.pga_g, records=tuple(rows),
        warnings=tuple(warnings) + tuple(bearing.warnings) + tuple(notes),
        bearing=design.bearing.to_dict(), final_passed=value <= limit, design=design,
        responses=responses if keep_histories else None, **context,
    )
    if not adjust:
        return result
    adj = adjust_beta(bearing, records, target_g=design.target_g, tolerance=tolerance,
                      criterion=criterion, beta_tol=beta_tol)
    final_design = design
    if adj.needed and adj.beta is not None:
        final_design = with_beta(design, adj.beta, f"beta adjusted by verify --adjust from "
                                                   f"{bearing.beta:.6g} to {adj.beta:.6g}")
    return replace(result, adjust=adj, final_passed=adj.beta is not None, design=final_design)
