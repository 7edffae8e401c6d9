"""The Section 4 procedure as typed steps: ``size -> Design``, ``verify -> Verification``,
``adjust`` (lower beta until a suite passes), overrides of a design's values, one analysis.

Inputs in the edge units users type (g, deg, N, kg, m, s); keyword names are the CLI option
names with underscores; results are frozen dataclasses (``to_dict()`` at the edges).
"""

from __future__ import annotations

from pathlib import Path

from srbdesign.design.adjust import Adjustment, AdjustTrial, adjust_beta
from srbdesign.design.analysis import (
    analyze, bearing_from_options, excitation_info, harmonic_info, merge_options,
)
from srbdesign.design.indices import Err_a, Err_d, R_a, R_d
from srbdesign.design.overrides import apply_overrides, as_given_design, resolve_design, with_beta
from srbdesign.design.results import (
    BearingSpec, BetaSearch, BetaTrial, Design, Eq10Result, HarmonicCheck,
)
from srbdesign.design.sizing import SizeOptions, size, size_design
from srbdesign.design.motion_runs import AngleResult, PairResult, RecordResult, record_set
from srbdesign.design.verification import (
    Verification, check_scaling_choice, suite_summary, verify, verify_records,
)
from srbdesign.core.floor import Mode
from srbdesign.design.floor import floor_record, floor_records, modes_from, parse_modes
from srbdesign.design.motions import PreparedPairs, PreparedRecords, prepare_pairs, prepare_records
from srbdesign.design.scaling import (
    SuiteScaling, TargetSpectrum, design_target, parse_band, parse_design_spectrum, points_target,
    scale_pairs, scale_records, secant_periods,
)
from srbdesign.io.text_record import TextOptions


def load_design(path: str | Path) -> Design:
    """Read and check a design file (written by ``srbdesign size``) -> Design."""
    from srbdesign.io.design import read_design

    return Design.from_dict(read_design(path))


__all__ = [
    "AdjustTrial", "Adjustment", "AngleResult", "PairResult", "BearingSpec", "BetaSearch", "BetaTrial", "Design", "Eq10Result",
    "Err_a", "Err_d", "HarmonicCheck", "Mode", "PreparedPairs", "PreparedRecords", "R_a", "R_d", "RecordResult",
    "SizeOptions", "SuiteScaling", "TargetSpectrum", "TextOptions", "Verification",
    "adjust_beta", "analyze", "apply_overrides", "as_given_design", "bearing_from_options",
    "check_scaling_choice", "design_target", "excitation_info", "floor_record", "floor_records",
    "harmonic_info", "load_design", "merge_options", "modes_from", "parse_band",
    "parse_design_spectrum", "parse_modes", "points_target", "prepare_pairs", "prepare_records", "record_set",
    "resolve_design", "scale_pairs", "scale_records", "secant_periods", "size", "size_design",
    "suite_summary", "verify", "verify_records", "with_beta",
]
