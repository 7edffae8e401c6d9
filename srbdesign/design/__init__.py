"""The Section 4 procedure as typed steps: ``size -> Design``, ``verify -> Verification``,
``adjust`` (lower beta until a suite passes), overrides of a design's values, one analysis.

Inputs in the edge units users type (g, deg, N, kg, m, s); keyword names are the CLI option
names with underscores; results are frozen dataclasses (``to_dict()`` at the edges).
"""

from __future__ import annotations

from pathlib import Path
from typing import Any, Sequence

from srbdesign.design.analysis import (
    analyze, bearing_from_options, excitation_info, harmonic_info, merge_options,
)
from srbdesign.design.indices import Err_a, Err_d, R_a, R_d
from srbdesign.design.overrides import apply_overrides, as_given_design, resolve_design, with_beta
from srbdesign.design.results import (
    BearingSpec, BetaSearch, BetaTrial, Design, Eq10Result, HarmonicCheck,
)
from srbdesign.design.sizing import SizeOptions, size, size_design
from srbdesign.design.verification import (
    Adjustment, AdjustTrial, RecordResult, Verification, adjust_beta, record_set, suite_summary,
    verify_records,
)
from srbdesign.io.record import Record
from srbdesign.options import BETA_SEARCH_DEFAULTS, OPTIONS


def load_design(path: str | Path) -> Design:
    """Read and check a design file (written by ``srbdesign size``) -> Design."""
    from srbdesign.io.design import read_design

    return Design.from_dict(read_design(path))


def verify(design: Design, records: Sequence[str | Record], *, records_dir: str | Path | None = None,
           scale_pga: float | None = None, tolerance: float = OPTIONS["tolerance"].default,
           criterion: str = OPTIONS["criterion"].default, adjust: bool = False,
           beta_tol: float = BETA_SEARCH_DEFAULTS["beta_tol"], **options: Any) -> Verification:
    """Verify a design on ground-motion records (Section 3.3): the ARI-SRB against the IRM-SRB
    (same bearing, beta = 0), R_a and R_d by eqs (23), (24).

    Parameters (the ``srbdesign verify`` options with underscores)
    ----------
    design : a :class:`Design` (from :func:`size` or :func:`load_design`)
    records : record IDs (``FF-7``), sets (``far-field``, ``near-fault``, ``all``), paths, globs
        (looked up in ``records_dir``, else ``$SRBDESIGN_RECORDS``, else ``./records``), or Records
    scale_pga : scale every record to this PGA [g]; tolerance : pass when the suite value is at
        most target (1 + tolerance); criterion : ``max``, ``mean`` or ``auto``
    adjust : lower beta (bisection to ``beta_tol``) until the suite passes
    options : bearing options, ``target`` [g] or ``pga`` [g] overriding the design's values

    Returns a frozen :class:`Verification`; the design given is not changed.
    """
    from srbdesign.io.lookup import resolve_records

    specs = [r for r in records if not isinstance(r, Record)]
    given = [r for r in records if isinstance(r, Record)]
    found = resolve_records(specs, records_dir, scale_pga=scale_pga) if specs else None
    if scale_pga is not None:
        given = [r.scaled_to_pga(scale_pga) for r in given]
    checked, overridden, _ = resolve_design(design, options)
    return verify_records(
        checked, given + (found.records if found else []), tolerance=tolerance, criterion=criterion,
        adjust=adjust, beta_tol=beta_tol, warnings=found.warnings if found else (),
        design_source="Design object", overridden=tuple(overridden),
        missing=tuple(found.missing) if found else ())


__all__ = [
    "AdjustTrial", "Adjustment", "BearingSpec", "BetaSearch", "BetaTrial", "Design", "Eq10Result",
    "Err_a", "Err_d", "HarmonicCheck", "R_a", "R_d", "RecordResult", "SizeOptions", "Verification",
    "adjust_beta", "analyze", "apply_overrides", "as_given_design", "bearing_from_options",
    "excitation_info", "harmonic_info", "load_design", "merge_options", "record_set",
    "resolve_design", "size", "size_design", "suite_summary", "verify", "verify_records", "with_beta",
]
