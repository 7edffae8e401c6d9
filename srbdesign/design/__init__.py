"""The Section 4 procedure as typed steps: ``size -> Design``, ``verify -> Verification``,
``adjust`` (lower beta until a suite passes), overrides of a design's values, one analysis.

Inputs in the edge units users type (g, deg, N, kg, m, s); keyword names are the CLI option
names with underscores; results are frozen dataclasses (``to_dict()`` at the edges).
"""

from __future__ import annotations

from pathlib import Path
from typing import TYPE_CHECKING

from srbdesign.exports import lazy_exports

if TYPE_CHECKING:
    from srbdesign.design.results import Design

# Public name -> the module that defines it, loaded on first use (PEP 562): ``srbdesign size``
# loads the sizing steps without the verification, scaling and record readers.
_EXPORTS = {
    **{name: "srbdesign.design.platform" for name in (
        "PlatformSpectrum", "RequiredSpectrum", "SpectrumOptions", "SuitePlatformSpectrum",
        "ac156_required", "required_from_file")},
    "Adjustment": "srbdesign.design.adjust", "AdjustTrial": "srbdesign.design.adjust",
    "adjust_beta": "srbdesign.design.adjust",
    "analyze": "srbdesign.design.analysis", "bearing_from_options": "srbdesign.design.analysis",
    "excitation_info": "srbdesign.design.analysis", "harmonic_info": "srbdesign.design.analysis",
    "merge_options": "srbdesign.design.analysis",
    "Err_a": "srbdesign.design.indices", "Err_d": "srbdesign.design.indices",
    "R_a": "srbdesign.design.indices", "R_d": "srbdesign.design.indices",
    "apply_overrides": "srbdesign.design.overrides",
    "as_given_design": "srbdesign.design.overrides", "resolve_design": "srbdesign.design.overrides",
    "with_beta": "srbdesign.design.overrides",
    "BearingSpec": "srbdesign.design.results", "BetaSearch": "srbdesign.design.results",
    "BetaTrial": "srbdesign.design.results", "Design": "srbdesign.design.results",
    "Eq10Result": "srbdesign.design.results", "HarmonicCheck": "srbdesign.design.results",
    "SizeOptions": "srbdesign.design.sizing", "size": "srbdesign.design.sizing",
    "size_design": "srbdesign.design.sizing",
    "AngleResult": "srbdesign.design.motion_runs", "PairResult": "srbdesign.design.motion_runs",
    "RecordResult": "srbdesign.design.motion_runs", "record_set": "srbdesign.design.motion_runs",
    "Verification": "srbdesign.design.verification", "suite_summary": "srbdesign.design.verification",
    "verify": "srbdesign.design.verification", "verify_records": "srbdesign.design.verification",
    "check_scaling_choice": "srbdesign.design.spectrum_scaling",
    "Mode": "srbdesign.core.floor",
    "floor_record": "srbdesign.design.floor_records", "floor_records": "srbdesign.design.floor_records",
    "modes_from": "srbdesign.design.floor_records", "parse_modes": "srbdesign.design.floor_records",
    "PreparedPairs": "srbdesign.design.motions", "PreparedRecords": "srbdesign.design.motions",
    "prepare_pairs": "srbdesign.design.motions", "prepare_records": "srbdesign.design.motions",
    "SuiteScaling": "srbdesign.design.spectrum_scaling", "TargetSpectrum": "srbdesign.design.spectrum_scaling",
    "design_target": "srbdesign.design.spectrum_scaling", "parse_band": "srbdesign.design.spectrum_scaling",
    "parse_design_spectrum": "srbdesign.design.spectrum_scaling",
    "points_target": "srbdesign.design.spectrum_scaling", "scale_pairs": "srbdesign.design.spectrum_scaling",
    "scale_records": "srbdesign.design.spectrum_scaling", "secant_periods": "srbdesign.design.spectrum_scaling",
}

_EXPORTS.update({"Record": "srbdesign.io.record", "TextOptions": "srbdesign.io.text_record"})


def load_design(path: str | Path) -> Design:
    """Read and check a design file (written by ``srbdesign size``) -> Design."""
    from srbdesign.design.design_file import read_design
    from srbdesign.design.results import Design

    return Design.from_dict(read_design(path))


__all__ = [
    "AdjustTrial", "Adjustment", "AngleResult", "PairResult", "PlatformSpectrum", "RequiredSpectrum",
    "SpectrumOptions", "SuitePlatformSpectrum", "ac156_required", "required_from_file", "BearingSpec",
    "BetaSearch", "BetaTrial", "Design", "Eq10Result",
    "Err_a", "Err_d", "HarmonicCheck", "Mode", "PreparedPairs", "PreparedRecords", "R_a", "R_d", "RecordResult",
    "SizeOptions", "SuiteScaling", "TargetSpectrum", "TextOptions", "Verification",
    "adjust_beta", "analyze", "apply_overrides", "as_given_design", "bearing_from_options",
    "check_scaling_choice", "design_target", "excitation_info", "floor_record", "floor_records",
    "harmonic_info", "load_design", "merge_options", "modes_from", "parse_band",
    "parse_design_spectrum", "parse_modes", "points_target", "prepare_pairs", "prepare_records", "record_set",
    "resolve_design", "scale_pairs", "scale_records", "secant_periods", "size", "size_design",
    "suite_summary", "verify", "verify_records", "with_beta",
]


__getattr__, __dir__ = lazy_exports(__name__, _EXPORTS, globals())
