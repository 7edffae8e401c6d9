"""The Section 4 procedure as typed steps: ``size -> Design``, ``verify -> Verification``,
``adjust`` (lower beta until a suite passes), overrides of a design's values, one analysis.

Inputs in the edge units users type (g, deg, N, kg, m, s); keyword names are the CLI option
names with underscores; results are frozen dataclasses (``to_dict()`` at the edges).
"""

from __future__ import annotations

from pathlib import Path
from typing import TYPE_CHECKING, Any, Sequence

from srbdesign.errors import InputError, ParameterError
from srbdesign.options import BETA_SEARCH_DEFAULTS, OPTIONS, check_keywords, check_option

if TYPE_CHECKING:
    from srbdesign.core.floor import Mode
    from srbdesign.design.platform import RequiredSpectrum, SpectrumOptions
    from srbdesign.design.results import Design
    from srbdesign.design.spectrum_scaling import TargetSpectrum
    from srbdesign.design.verification import Verification
    from srbdesign.io.record import Record
    from srbdesign.io.text_record import TextOptions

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
    "RecordResult": "srbdesign.design.results",
    "Verification": "srbdesign.design.verification", "record_set": "srbdesign.design.verification",
    "suite_summary": "srbdesign.design.verification",
    "verify_records": "srbdesign.design.verification",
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
    from srbdesign.design.results import Design
    from srbdesign.io.design import read_design

    return Design.from_dict(read_design(path))


def verify(design: Design, records: Sequence[str | Record], *, records_dir: str | Path | None = None,
           scale_pga: float | None = None, tolerance: float = OPTIONS["tolerance"].default,
           criterion: str = OPTIONS["criterion"].default, adjust: bool = False,
           beta_tol: float = BETA_SEARCH_DEFAULTS["beta_tol"], target_spectrum: TargetSpectrum | None = None,
           scale_band: tuple[float, float] | None = None, scaling: str = OPTIONS["scaling"].default,
           max_scale: float = OPTIONS["max_scale"].default, max_scale_error: bool = False,
           modes: Sequence[Mode] | None = None, text_options: TextOptions | None = None,
           residual_limit: float | None = None,
           gear_radii: tuple[float, float, float, float] | None = None,
           platform_spectrum: bool | SpectrumOptions = False,
           required_spectrum: RequiredSpectrum | None = None,
           **options: Any) -> Verification:
    """Verify a design on ground-motion records (Section 3.3): the ARI-SRB against the IRM-SRB
    (same bearing, beta = 0), R_a and R_d by eqs (23), (24).

    Parameters (the ``srbdesign verify`` options with underscores)
    ----------
    design : a :class:`Design` (from :func:`size` or :func:`load_design`)
    records : record IDs (``FF-7``), sets (``far-field``, ``near-fault``, ``all``), paths, globs
        (looked up in ``records_dir``, else ``$SRBDESIGN_RECORDS``, else ``./records``), or Records
    scale_pga : scale every record to this PGA [g]; tolerance : pass when the suite value is at
        most target (1 + tolerance); criterion : ``max``, ``mean`` or ``auto``
    adjust : lower beta (bisection to ``beta_tol``) until the suite passes in every property case
    target_spectrum, scale_band : scale the records to this target (:func:`design_target`,
        :func:`points_target`) over (T1, T2) [s], by ``scaling`` (individual or suite), warning
        about factors above ``max_scale`` (refusing them with ``max_scale_error``)
    modes : building modes: verify on the floor motions of the (scaled) records
    text_options : how column text records (.csv, .tsv, .txt, .dat) are read
    residual_limit : largest residual displacement [m] after a record (a pass condition);
        gear_radii : r_gw, r_rp, r_fp, r_fw [m] (eq 19; default: the design's)
    platform_spectrum : True (or :class:`SpectrumOptions`: damping, t_min, t_max, n_periods) for
        the response spectra of the transmitted acceleration per record and per suite;
        required_spectrum : compare the suite's with it (:func:`ac156_required`,
        :func:`required_from_file`), a design check
    options : bearing options, ``target`` [g], ``pga`` [g], ``friction_bounds``,
        ``inertance_bounds`` (factors LO, HI [-]) or ``capacity`` [m] overriding the design's values

    Returns a frozen :class:`Verification`; the design given is not changed.
    """
    from srbdesign.design.motions import prepare_records, records_given
    from srbdesign.design.overrides import OVERRIDE_OPTIONS, resolve_design
    from srbdesign.design.verification import verify_records
    from srbdesign.io.lookup import resolve_records
    from srbdesign.io.record import Record
    from srbdesign.io.text_record import TextOptions

    records = records_given(records, (str, Path, Record), "records",
                            "record IDs (FF-7), sets, paths, globs or Records")
    if not records:
        raise ParameterError("records", records, "at least one record")
    check_keywords(options, OVERRIDE_OPTIONS, "an option of the design to override")
    scale_pga = check_option("scale_pga", scale_pga)
    if text_options is not None and not isinstance(text_options, TextOptions):
        raise ParameterError("text_options", text_options, "a TextOptions (srbdesign.design.TextOptions) or None")
    specs = [r for r in records if not isinstance(r, Record)]
    given = [r for r in records if isinstance(r, Record)]
    check_scaling_choice(scale_pga, target_spectrum)
    found = resolve_records(specs, records_dir, scale_pga=scale_pga, text_options=text_options) if specs else None
    if scale_pga is not None:
        given = [r.scaled_to_pga(scale_pga) for r in given]
    prepared = prepare_records(given + (found.records if found else []), target=target_spectrum,
                               band=scale_band, method=scaling, max_scale=max_scale,
                               max_scale_error=max_scale_error, modes=modes)
    checked, overridden, _ = resolve_design(design, options)
    return verify_records(
        checked, prepared.records, tolerance=tolerance, criterion=criterion,
        adjust=adjust, beta_tol=beta_tol,
        warnings=tuple(found.warnings if found else ()) + prepared.warnings,
        residual_limit=residual_limit, gear_radii=gear_radii,
        platform_spectrum=platform_spectrum, required_spectrum=required_spectrum,
        design_source="Design object", overridden=tuple(overridden),
        missing=tuple(found.missing) if found else (), scaling=prepared.scaling)


def check_scaling_choice(scale_pga: float | None, target: TargetSpectrum | None) -> None:
    """``--scale-pga`` and target-spectrum scaling exclude each other (the second would undo
    the first)."""
    if scale_pga is not None and target is not None:
        raise InputError("--scale-pga and target-spectrum scaling (--target-spectrum, "
                         "--design-spectrum) exclude each other: choose one")


__all__ = [
    "AdjustTrial", "Adjustment", "PlatformSpectrum", "RequiredSpectrum", "SpectrumOptions",
    "SuitePlatformSpectrum", "ac156_required", "required_from_file", "BearingSpec", "BetaSearch", "BetaTrial", "Design", "Eq10Result",
    "Err_a", "Err_d", "HarmonicCheck", "Mode", "PreparedPairs", "PreparedRecords", "R_a", "R_d", "RecordResult",
    "SizeOptions", "SuiteScaling", "TargetSpectrum", "TextOptions", "Verification",
    "adjust_beta", "analyze", "apply_overrides", "as_given_design", "bearing_from_options",
    "check_scaling_choice", "design_target", "excitation_info", "floor_record", "floor_records",
    "harmonic_info", "load_design", "merge_options", "modes_from", "parse_band",
    "parse_design_spectrum", "parse_modes", "points_target", "prepare_pairs", "prepare_records", "record_set",
    "resolve_design", "scale_pairs", "scale_records", "secant_periods", "size", "size_design",
    "suite_summary", "verify", "verify_records", "with_beta",
]


def __getattr__(name: str):
    if name in _EXPORTS:
        import importlib

        value = getattr(importlib.import_module(_EXPORTS[name]), name)
        globals()[name] = value
        return value
    raise AttributeError(f"module 'srbdesign.design' has no attribute {name!r}")


def __dir__() -> list[str]:
    return sorted(set(globals()) | set(_EXPORTS))
