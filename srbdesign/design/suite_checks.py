"""Checks of a suite of motions before and after their runs: one kind of motion (records or
pairs, ASCE 7-22 17.3.2), the work budgets, and the warnings a row's motion earns (PGA above the
demand, Sections 3.3 and 4; an arc-range-only run; end-stop impacts; lift-off)."""

from __future__ import annotations

from typing import Sequence

from srbdesign.budgets import STEPS, check_samples
from srbdesign.design.motion_runs import PairResult
from srbdesign.errors import InputError
from srbdesign.io.pairs import RecordPair


def check_one_kind(motions: Sequence) -> bool:
    """True for a suite of record pairs, False for one of records; a suite of both is refused:
    ASCE 7-22 17.3.2 applies every record of a suite as a pair (or none)."""
    pairs = sum(isinstance(m, RecordPair) for m in motions)
    if 0 < pairs < len(motions):
        singles = [m.name for m in motions if not isinstance(m, RecordPair)]
        raise InputError(
            f"--records: {pairs} record pair(s) and {len(singles)} single record(s) "
            f"({', '.join(singles[:3])}{', ...' if len(singles) > 3 else ''}): a suite is either "
            "single records or horizontal pairs, not both; pair every record (A+B, or --bidirectional) "
            "or verify the two suites apart")
    return pairs > 0


def motion_warnings(row, motion, pga_demand_g: float | None) -> list[str]:
    name = row.id
    pga = max(motion.first.pga_g, motion.second.pga_g) if isinstance(motion, RecordPair) else motion.pga_g
    warnings = []
    if pga_demand_g is not None and pga > pga_demand_g:
        warnings.append(
            f"{name}: PGA {pga:.3f} g exceeds the design PGA demand {pga_demand_g:g} g; "
            "the procedure assumes records at or below it (Sections 3.3 and 4); "
            "--scale-pga scales records to a PGA"
        )
    moved = (any(layer.left_arc_range for layer in row.layers.values()) if isinstance(row, PairResult)
             else row.left_arc_range)
    if not moved:
        warnings.append(f"{name}: the roller stayed in the arc range (peak x_u <= d)")
    stop = row.stop
    if stop is not None and stop["impacts"] > 0:
        pgv = (max(motion.first.pgv_mps, motion.second.pgv_mps) if isinstance(motion, RecordPair)
               else motion.pgv_mps)
        warnings.append(f"{name} (PGV {pgv:.3g} m/s) reaches the end stops: "
                        f"{stop['impacts']} impact(s), up to {stop['peak_impact_velocity_mps']:.3g} m/s, "
                        f"peak stop force {stop['peak_stop_force_N']:.4g} N")
    if row.vertical is not None and row.vertical.lift_off:
        warnings.append(row.vertical.reason(name))
    return warnings + [f"{name}: {n}" for n in getattr(row, "notes", ())]


def check_records_budget(records: Sequence, runs: int) -> None:
    """Refuse motions above the budgets before running them: the largest one's history in
    memory, and ``runs`` runs of every component's points as work (a pair: both components,
    at every orientation)."""
    comps = [r for m in records for r in ((m.first, m.second) if isinstance(m, RecordPair) else (m,))]
    if comps:
        big = max(comps, key=lambda r: r.npts)
        check_samples(big.npts, f"record {big.name} ({big.npts} points)")
        total = sum(r.npts for r in comps)
        STEPS.check(total * runs, f"{len(records)} record(s) of {total} points in all, {runs} runs "
                                  "each (the property cases, orientations and beta = 0)")
