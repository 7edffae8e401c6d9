"""The suite criterion of a verification (max or mean of the ARI peaks, per property case) and
``adjust``: lower beta by bisection until the suite passes (Section 3.3, last box of Figure 24).
Inputs and results in edge units; nothing here changes its inputs.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, fields
from typing import Any, Callable, Sequence

from srbdesign.core.models import NOMINAL, Bearing, PropertyCase
from srbdesign.design.motion_runs import RecordChecks, suite_peaks
from srbdesign.errors import ParameterError
from srbdesign.options import BETA_SEARCH_DEFAULTS, OPTIONS, check_option

#: Default pass tolerance: the paper calls 0.12 g against a 0.1 g target "almost comparable".
DEFAULT_TOLERANCE = OPTIONS["tolerance"].default
CRITERIA = ("auto", "max", "mean")
#: ``auto`` uses the suite mean from this many records on (ASCE 7 Ch. 17, EN 1998: 7 records).
MEAN_FROM_RECORDS = 7


def suite_value(peaks_g: Sequence[float], criterion: str) -> tuple[str, float]:
    """(criterion used, value [g]) of the ARI peak accelerations of a suite."""
    if criterion not in CRITERIA:
        raise ParameterError("criterion", criterion, OPTIONS["criterion"].check.expected, option="criterion")
    used = criterion
    if criterion == "auto":
        used = "mean" if len(peaks_g) >= MEAN_FROM_RECORDS else "max"
    return used, (sum(peaks_g) / len(peaks_g) if used == "mean" else max(peaks_g))


def suite_cases(rows: Sequence, cases: Sequence[PropertyCase], criterion: str,
                 limit_g: float) -> list[dict]:
    """The suite criterion applied per property case: one row per case."""
    out = []
    for i, case in enumerate(cases):
        used, value = suite_value([r.cases[i].peak_acceleration_g for r in rows], criterion)
        out.append({"name": case.name, "friction_factor": case.friction_factor,
                    "inertance_factor": case.inertance_factor, "criterion": used,
                    "suite_value_g": value, "passed": value <= limit_g})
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
        if a is None or d is None:
            raise ValueError("an adjustment without a reason has its adjusted and its design trial")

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


def adjust_trials_bound(beta: float, beta_tol: float) -> int:
    """The most trials :func:`adjust_beta` runs from ``beta`` [-] to the tolerance ``beta_tol``
    [-]: the design beta, beta = 0, and the bisection halving ``beta`` until at most
    ``beta_tol`` (``ceil(log2(beta / beta_tol))`` steps), one more for the rounding of the
    midpoints."""
    steps = math.ceil(math.log2(beta / beta_tol)) + 1 if beta > beta_tol > 0 else 0
    return 2 + steps


def adjust_beta(bearing: Bearing, records: Sequence, *, target_g: float,
                tolerance: float = DEFAULT_TOLERANCE, criterion: str = "auto",
                beta_tol: float = BETA_SEARCH_DEFAULTS["beta_tol"],
                cases: Sequence[PropertyCase] = (NOMINAL,), angles_deg: Sequence[float] = (0.0,),
                bearing_y_at: Callable[[float], Bearing | None] | None = None,
                on_trial: Callable[[float], None] | None = None) -> Adjustment:
    """Lower beta by bisection on the suite criterion until the design passes in every property
    case (Figure 24, last box). A trial's suite value [g] is the largest over the cases, its
    displacements [m] the governing case's per record. ``records``: Records, or RecordPairs at
    ``angles_deg`` [deg] (a pair's peak: its largest resultant over them), the y layer at a beta
    of the x layer being ``bearing_y_at(beta)`` (None: the x layer's bearing). ``on_trial(beta)``
    is called after each trial (at most :func:`adjust_trials_bound` of them)."""
    beta_tol = check_option("beta_tol", beta_tol)
    limit = target_g * (1.0 + tolerance)
    trace: list[AdjustTrial] = []

    def evaluate(beta: float) -> AdjustTrial:
        by = None if bearing_y_at is None else bearing_y_at(beta)
        runs = suite_peaks(bearing.with_beta(beta), records,
                           RecordChecks(tuple(cases), angles_deg=tuple(angles_deg), bearing_y=by))
        value = max(suite_value([a for a, _ in rs], criterion)[1] for rs in runs)
        disp = [max(rs[i][1] for rs in runs) for i in range(len(records))]
        trial = AdjustTrial(beta, value, value <= limit, sum(disp) / len(disp), max(disp))
        trace.append(trial)
        if on_trial is not None:
            on_trial(beta)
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
    while hi.beta - lo.beta > beta_tol and lo.beta < 0.5 * (lo.beta + hi.beta) < hi.beta:
        # (the second test: no double left between them, as fine as beta can be told apart)
        mid = evaluate(0.5 * (lo.beta + hi.beta))
        if mid.passed:
            lo = mid
        else:
            hi = mid
    return Adjustment(True, lo.beta, tuple(trace), adjusted=lo, design_trial=trace[0])
