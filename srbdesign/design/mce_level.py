"""The MCE level of a verification (``verify --mce-scale F``): every motion of the suite run once
more scaled by F (1.5: the ASCE 7 ratio of MCE_R to the design earthquake) in every property case,
for the displacement, capacity and end-stop checks only (docs/end-stops.md). Edge units."""

from __future__ import annotations

import math
from dataclasses import replace
from typing import Any, Callable, Sequence

from srbdesign.core.models import Bearing
from srbdesign.design.check_table import limit_row
from srbdesign.design.motion_runs import PairResult, RecordChecks, RecordResult, run_pair, run_record
from srbdesign.io.pairs import RecordPair, scale_pair
from srbdesign.io.record import Record


def mce_level(bearing: Bearing, motions: Sequence[Record | RecordPair], scale: float,
               checks: RecordChecks, on_motion: Callable[[str], None] | None = None) -> tuple[dict, list[dict]]:
    """Every motion scaled by ``scale`` [-] (a pair: both components by it) in every property
    case (a pair: at every orientation), checked for the displacement capacity and the stop
    force only (no acceleration limit, no residual limit): the ``mce`` block and its
    design-check rows. ``on_motion(motion id)`` is called after each motion."""
    level = replace(checks, residual_limit_m=None, list_angles=False)
    out = []
    for motion in motions:
        if isinstance(motion, RecordPair):
            pair = scale_pair(motion, max(motion.first.pga_g, motion.second.pga_g) * scale)
            row: RecordResult | PairResult = run_pair(bearing, pair, math.inf, False, level)[0]
            doc: dict[str, Any] = {"id": row.id, "pga_g": row.pga_g}
        else:
            scaled = motion.scaled_to_pga(motion.pga_g * scale)
            row = run_record(bearing, scaled, math.inf, False, level)[0]
            doc = {"id": row.id, "pga_g": scaled.pga_g, "pgv_mps": scaled.pgv_mps}
        doc.update({"peak_displacement_m": row.governing_peak_displacement_m,
                    "displacement_ratio": row.displacement_ratio,
                    "peak_acceleration_g": row.governing_peak_acceleration_g, "passed": row.passed})
        if row.stop is not None:
            doc.update(row.stop)
        out.append(doc)
        if on_motion is not None:
            on_motion(row.id)
    D = max(r["peak_displacement_m"] for r in out)
    label = f"at MCE (x {scale:g})"
    rows = [limit_row(f"displacement / capacity {label}" if checks.capacity_m is not None
                      else f"displacement {label} (required capacity)", D, checks.capacity_m, "m",
                      "no --capacity given: the MCE-level peak is the capacity the bearing needs")]
    stop = bearing.stop
    F = None
    if stop is not None:
        F = max(r["peak_stop_force_N"] for r in out)
        rows.append(limit_row(f"stop force {label}", F, stop.rating, "N"))
    mce = {"scale": scale, "passed": all(r["passed"] for r in out), "records": out,
           "max_peak_displacement_m": D, "max_peak_stop_force_N": F,
           "reaching_stops": [r["id"] for r in out if r.get("impacts", 0) > 0]}
    return mce, rows
