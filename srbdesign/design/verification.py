"""Section 3.3 and the last box of Figure 24: response-history verification of a design on a suite
of motions, one-component records or horizontal record pairs, the IRM-SRB (same bearing, beta = 0)
as baseline, and ``adjust`` (design/adjust.py): lower beta until the suite passes.

One road for both kinds of motion: :func:`verify` reads, scales and prepares the motions and
:func:`verify_records` runs each (motion, property case, orientation) once
(:mod:`srbdesign.design.motion_runs`) and applies every check to those runs. A suite is either
records or pairs, not both. Inputs and results in edge units; nothing here changes its inputs.
"""

from __future__ import annotations

from dataclasses import dataclass, field, replace
from pathlib import Path
from typing import TYPE_CHECKING, Any, Callable, Mapping, Sequence

from srbdesign.core.checks import restoring_force_check
from srbdesign.core.models import NOMINAL, Bearing
from srbdesign.design.adjust import DEFAULT_TOLERANCE, Adjustment, adjust_beta, adjust_trials_bound, suite_cases
from srbdesign.design.check_table import cases_of, check_rows, restoring_force_doc
from srbdesign.design.indices import mean_max
from srbdesign.design.mce_level import mce_level
from srbdesign.design.motion_runs import (  # noqa: F401 (RecordResult, record_result, record_set re-exported)
    RECORD_SETS,
    AngleResult,
    PairResult,
    RecordChecks,
    RecordResult,
    orientations_deg,
    record_result,
    record_set,
    run_pair,
    run_record,
    stop_ok,
    with_spectra,
    y_layer_design,
    y_options_at,
)
from srbdesign.design.motions import record_specs, records_given, resolve_motions  # noqa: F401 (re-exported)
from srbdesign.design.progress import Tally
from srbdesign.design.results import Design
from srbdesign.design.spectrum_scaling import SuiteScaling, check_scaling_choice, secant_periods
from srbdesign.design.suite_checks import check_one_kind, check_records_budget, motion_warnings
from srbdesign.errors import InputError, ParameterError
from srbdesign.io.pairs import RecordPair
from srbdesign.io.record import Record
from srbdesign.options import BETA_SEARCH_DEFAULTS, OPTIONS, check_keywords, check_option

if TYPE_CHECKING:  # the platform spectra's module is imported only when they are asked for
    from srbdesign.design.platform import RequiredSpectrum, SpectrumOptions, SuitePlatformSpectrum

#: The per-record values summarised per set (mean and max).
SUMMARY_VALUES = ("peak_acceleration_g", "peak_displacement_m", "governing_peak_acceleration_g",
                  "governing_peak_displacement_m", "irm_peak_acceleration_g",
                  "irm_peak_displacement_m", "R_a_pct", "R_d_pct", "residual_displacement_m",
                  "peak_inerter_force_N")
#: The per-pair values summarised per set (mean and max).
PAIR_SUMMARY_VALUES = ("peak_resultant_acceleration_g", "peak_resultant_displacement_m",
                       "irm_peak_resultant_acceleration_g", "irm_peak_resultant_displacement_m",
                       "R_a_pct", "R_d_pct", "governing_peak_acceleration_g",
                       "governing_peak_displacement_m", "residual_displacement_m", "peak_inerter_force_N")
#: The columns of the per-record CSV tables of batch verify jobs (``tables/<job>_records.csv``).
RECORD_CSV_COLUMNS = ("id", "set", "pga_g", "pgv_mps", "peak_acceleration_g", "peak_displacement_m",
                      "irm_peak_acceleration_g", "irm_peak_displacement_m", "R_a_pct", "R_d_pct",
                      "left_arc_range", "passed")
#: The columns of ``verify --csv``: those, then scaling and the design checks.
VERIFY_CSV_COLUMNS = RECORD_CSV_COLUMNS + ("scale_factor", "residual_displacement_m",
                                           "displacement_ratio", "peak_inerter_force_N")
#: The columns of the per-pair CSV tables (``verify --csv``, batch ``tables/``): the same design
#: checks as a record's after the resultant peaks.
PAIR_CSV_COLUMNS = ("id", "set", "angle_deg", "pga_g", "peak_resultant_acceleration_g",
                    "peak_resultant_displacement_m", "irm_peak_resultant_acceleration_g",
                    "irm_peak_resultant_displacement_m", "R_a_pct", "R_d_pct", "passed", "scale_factor",
                    "residual_displacement_m", "displacement_ratio", "peak_inerter_force_N")
#: The end-stop columns the CSV tables gain when the bearing has stops (docs/end-stops.md).
STOP_CSV_COLUMNS = ("impacts", "peak_impact_velocity_mps", "peak_stop_force_N", "stop_energy_J",
                    "stop_force_ratio")


#: The vertical-component columns the CSV tables gain when the motions have one (docs/vertical.md).
VERTICAL_CSV_COLUMNS = ("peak_vertical_acceleration_g", "min_normal_force_ratio", "lift_off", "t_lift_off_s")


def csv_columns(bidirectional: bool, rows: Sequence[Mapping] = ()) -> tuple[str, ...]:
    """The columns of a verification's per-motion CSV table (``verify --csv``, batch
    ``tables/<job>_records.csv``): the peaks of its kind, then the same design checks, then
    the end-stop columns the rows (their documents) carry."""
    base = PAIR_CSV_COLUMNS if bidirectional else VERIFY_CSV_COLUMNS
    return base + tuple(k for k in STOP_CSV_COLUMNS + VERTICAL_CSV_COLUMNS if rows and k in rows[0])


#: The keys of the ``verification`` block ``verify --out`` writes into a design file.
DESIGN_RECORD_KEYS = ("passed", "criterion", "suite_value_g", "limit_g", "target_g", "tolerance")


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
    """A design checked on a suite of motions (Section 3.3): one-component records or record pairs.

    ``passed``: the suite value [g] (``criterion``: max or mean of the ARI peaks; of a pair, its
    resultant peak) is at most ``limit_g`` = target (1 + tolerance) in every property case;
    ``records`` has one :class:`RecordResult` per record or one :class:`PairResult` per pair;
    ``adjust`` (with ``adjust=True``) the :class:`Adjustment`; ``final_passed`` whether the
    design, adjusted where asked, passes; ``design`` the design after any adjustment;
    ``scaling`` the target-spectrum scaling of the motions (None: not scaled to a target).

    The suite criterion is applied per property case (ASCE 7-22 17.2.8.4 bounds; ``cases``: one
    ``{name, friction_factor, inertance_factor, criterion, suite_value_g, passed}`` each);
    ``suite_value_g`` is the governing case's (``governing_case``); ``passed`` also needs every
    motion within the capacity and the residual limit (where given). ``restoring_force`` is the
    ASCE 7 17.2.4.4-form check at the suite's governing peak displacement; ``design_checks``
    the table rows. Pairs: ``angles_deg`` the orientations [deg], ``bearing_y`` the y layer's
    bearing and ``bearing_y_options`` the options that made it (all None for records). ``motions``: the records or pairs as verified (scaled,
    floor motions); ``responses``: with ``keep_histories``, per motion the nominal runs with
    histories (records: ``(ari, irm)``; pairs: the :class:`~srbdesign.core.bidirectional.PairCheck`
    at the governing orientation), for figures.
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
    records: tuple[RecordResult | PairResult, ...]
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
    angles_deg: tuple[float, ...] | None = None
    bearing_y: Mapping | None = None
    bearing_y_options: Mapping | None = None
    #: the suite's platform spectra and their comparison with a required spectrum (or None)
    platform_spectrum: SuitePlatformSpectrum | None = None
    motions: tuple = field(default=(), compare=False, repr=False)

    @property
    def bidirectional(self) -> bool:
        """True for a suite of record pairs."""
        return self.angles_deg is not None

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
        """The document of ``verify --json`` (without the files the CLI adds); pairs add
        ``bidirectional: true``, ``angles_deg`` and ``bearing_y``."""
        rows = [r.to_dict() for r in self.records]
        doc: dict[str, Any] = {"beta": self.beta, "passed": self.passed}
        if self.bidirectional:
            doc["bidirectional"] = True
        doc.update({
            "criterion": self.criterion,
            "criterion_option": self.criterion_option, "suite_value_g": self.suite_value_g,
            "target_g": self.target_g, "tolerance": self.tolerance, "limit_g": self.limit_g,
            "pga_demand_g": self.pga_demand_g, "headroom_g": self.headroom_g,
            "headroom_pct": self.headroom_pct})
        if self.angles_deg is not None:  # bidirectional
            doc["angles_deg"] = list(self.angles_deg)
        doc.update({
            "failed_records": self.failed_records, "records": rows,
            "summary": suite_summary(rows, PAIR_SUMMARY_VALUES if self.bidirectional else SUMMARY_VALUES),
            "warnings": list(self.warnings), "bearing": dict(self.bearing)})
        if self.bidirectional:
            doc["bearing_y"] = dict(self.bearing_y or {})
        doc.update({
            "secant_periods": secant_periods(
                self.design, [r.governing_peak_displacement_m for r in self.records],
                "suite mean peak displacement" if all(len(r.cases) <= 1 for r in self.records)
                else "suite mean governing-case peak displacement"),
            "friction_bounds": list(self.friction_bounds), "inertance_bounds": list(self.inertance_bounds),
            "capacity_m": self.capacity_m, "residual_limit_m": self.residual_limit_m,
            "cases": [dict(c) for c in self.cases], "governing_case": self.governing_case,
            "restoring_force": None if self.restoring_force is None else dict(self.restoring_force),
            "peak_inerter_force_N": max(r.inerter.peak_inerter_force_N for r in self.records if r.inerter is not None),
            "design_checks": [dict(r) for r in self.design_checks],
        })
        if self.mce is not None:
            doc["mce"] = dict(self.mce)
        if self.scaling is not None:
            doc["scaling"] = self.scaling.to_dict()
        if self.platform_spectrum is not None:
            doc["platform_spectrum"] = self.platform_spectrum.to_dict()
            if self.bidirectional:
                doc["platform_spectrum"]["combination"] = "RotD100 of the two layers"
        if self.adjust is not None:
            doc["adjust"] = self.adjust.to_dict()
        doc.update({"final_passed": self.final_passed, "design_source": self.design_source,
                    "overridden": list(self.overridden), "missing": list(self.missing)})
        return doc

    def design_record(self) -> dict:
        """The ``verification`` block ``verify --out`` writes into the (adjusted) design file:
        the verdict, the motions, the adjusted beta; for pairs the orientations [deg] and the y
        layer's options (``--bearing-y``, its beta adjusted with the x layer's)."""
        record: dict[str, Any] = {"passed": self.passed, "criterion": self.criterion,
                                  "suite_value_g": self.suite_value_g, "limit_g": self.limit_g,
                                  "target_g": self.target_g, "tolerance": self.tolerance,
                                  "records": [r.id for r in self.records]}
        if self.adjust is not None:
            record["adjusted_beta"] = self.adjust.beta
        if self.angles_deg is not None:  # bidirectional
            record["angles_deg"] = list(self.angles_deg)
            given = dict(self.bearing_y_options or {})
            if given and self.adjust is not None and self.adjust.beta is not None:
                given = y_options_at(given, self.adjust.beta, self.beta)
            if given:
                record["bearing_y"] = given
        return record


def check_inputs(records: Sequence, target_g: float | None, tolerance: float, criterion: str) -> float:
    """The target, tolerance and criterion of a verification, and at least one record (or pair);
    returns the target [g]."""
    if target_g is None:
        raise InputError("--target: no acceleration target (give --target, or a design file)")
    check_option("tolerance", tolerance)
    check_option("target", target_g)
    if check_option("criterion", criterion) != criterion:
        raise ParameterError("criterion", criterion, OPTIONS["criterion"].check.expected, option="criterion")
    if not records:
        raise ParameterError("records", "[]", "at least one record")
    return target_g


def verify_records(design: Design, records: Sequence[Record | RecordPair], *,
                   tolerance: float = DEFAULT_TOLERANCE, criterion: str = "auto", adjust: bool = False,
                   beta_tol: float = BETA_SEARCH_DEFAULTS["beta_tol"], keep_histories: bool = False,
                   progress: Callable[[str, int, int], None] | Tally | None = None,
                   warnings: Sequence[str] = (),
                   residual_limit: float | None = None,
                   gear_radii: tuple[float, float, float, float] | None = None,
                   angles_deg: Sequence[float] = (0.0,), list_angles: bool = False,
                   bearing_y: Mapping[str, Any] | None = None,
                   platform_spectrum: bool | SpectrumOptions = False,
                   required_spectrum: RequiredSpectrum | None = None,
                   mce_scale: float | None = None,
                   **context: Any) -> Verification:
    """Verify ``design`` on prepared ``records`` (one-component :class:`Record`\\ s, or
    :class:`RecordPair`\\ s at ``angles_deg`` [deg]) and, with ``adjust``, lower beta until it passes.

    Every motion runs in every property case of the design's bounds (``friction_bounds``,
    ``inertance_bounds``) and is checked against its ``capacity_m`` [m] and ``residual_limit``
    [m]; ``gear_radii`` [m] (default: the design's) add the flywheel torque and speed. Pairs:
    ``list_angles`` keeps the nominal peaks at every angle (``by_angle``); ``bearing_y`` the y
    layer's bearing options (:data:`srbdesign.options.Y_LAYER_OPTIONS`; default: the x layer's).
    The design is not changed: the result's ``design`` is the adjusted one. ``warnings`` come
    first in the result's warnings (e.g. from sizing or reading the records); ``context`` sets
    ``design_source``, ``overridden``, ``missing`` and ``scaling``. ``keep_histories`` keeps the
    nominal responses in ``responses`` (for figures).

    ``platform_spectrum`` (True, or the :class:`SpectrumOptions`) adds the response spectra of
    the transmitted acceleration of the nominal ARI-SRB and the IRM-SRB per motion (a pair: per
    layer and their RotD100, at its governing orientation) and per suite; ``required_spectrum``
    (implies them) compares the suite's with it, a design check that must pass
    (:mod:`srbdesign.design.platform`).

    ``mce_scale`` F [-]: every motion is also run scaled by F (e.g. 1.5, the ASCE 7 ratio of MCE_R
    to the design earthquake) for the displacement, capacity and stop checks only (the
    acceleration target stays at the design level): the result's ``mce``; the design passes
    only if those pass too.
    """
    target_g = check_inputs(records, design.target_g, tolerance, criterion)
    spectra = None
    if (platform_spectrum is not False and platform_spectrum is not None) or required_spectrum is not None:
        from srbdesign.design.platform import spectrum_options_of  # spectra asked for (None without)

        spectra = spectrum_options_of(platform_spectrum, required_spectrum)
    residual_limit = check_option("residual_limit", residual_limit)
    gear_radii = check_option("gear_radii", gear_radii)
    beta_tol = check_option("beta_tol", beta_tol)
    records = records_given(records, (Record, RecordPair), "records", "Records or RecordPairs")
    pairs = check_one_kind(records)
    angles = tuple(float(check_option("angle", a, "angles_deg")) for a in angles_deg) if pairs else (0.0,)
    if not angles:
        raise ParameterError("angles_deg", "[]", "at least one angle", option="angles")
    design_y, changed_y = y_layer_design(design, bearing_y) if pairs else (None, [])
    bearing = design.model()
    limit = target_g * (1.0 + tolerance)
    cases = cases_of(design.friction_bounds, design.inertance_bounds)
    if gear_radii is None:
        gear_radii = _design_gear_radii(design)
    checks = RecordChecks(cases, design.capacity_m, residual_limit, gear_radii, angles, list_angles,
                          None if design_y is None else design_y.model())
    mce_scale = check_option("mce_scale", mce_scale)
    runs = (len(cases) * 2 + 1) * len(angles) if pairs else len(cases) + 1
    passes = 2 if mce_scale is not None else 1
    check_records_budget(records, runs * passes)
    tally = progress if isinstance(progress, Tally) else Tally(progress, len(records) * passes)
    rows, responses, notes = [], {}, []
    for motion in records:
        run = run_pair if pairs else run_record
        row, kept = run(bearing, motion, limit, keep_histories or (spectra is not None and not pairs), checks)
        if spectra is not None:
            row = with_spectra(row, kept, motion, bearing, checks, spectra)
        rows.append(row)
        if keep_histories:
            responses[row.id] = kept
        notes += motion_warnings(row, motion, design.pga_g)
        tally.step(row.id)
    per_case = suite_cases(rows, cases, criterion, limit)
    gov = max(per_case, key=lambda c: c["suite_value_g"])
    passed = all(c["passed"] for c in per_case) and _records_pass(rows, residual_limit)
    layers = [bearing] if checks.bearing_y is None else [bearing, checks.bearing_y]  # the y layer's own
    rf, table = _design_checks(layers, design, rows, per_case, limit, residual_limit)
    suite_spectrum = None
    if spectra is not None:
        from srbdesign.design.platform import check_row, suite_platform_spectrum

        suite_spectrum = suite_platform_spectrum([s for r in rows if (s := r.platform_spectrum) is not None],
                                                 gov["criterion"],
                                                 required_spectrum)
        if required_spectrum is not None:
            table.append(check_row(suite_spectrum))
            passed = passed and suite_spectrum.passed
    mce = None
    if mce_scale is not None:
        mce, mce_rows = mce_level(bearing, records, mce_scale, checks, on_motion=tally.step)
        passed = passed and mce["passed"]
        table = list(table) + mce_rows
    y_doc = None
    if pairs:
        y_doc = (design_y or design).bearing.to_dict() | {"overridden": changed_y}
    result = Verification(
        beta=bearing.beta, passed=passed, criterion=gov["criterion"], criterion_option=criterion,
        suite_value_g=gov["suite_value_g"], target_g=target_g, tolerance=tolerance, limit_g=limit,
        pga_demand_g=design.pga_g, records=tuple(rows),
        warnings=tuple(warnings) + tuple(bearing.warnings) + tuple(notes),
        bearing=design.bearing.to_dict(), final_passed=passed, design=design,
        responses=responses if keep_histories else None,
        friction_bounds=design.friction_bounds, inertance_bounds=design.inertance_bounds,
        capacity_m=design.capacity_m, residual_limit_m=residual_limit, cases=tuple(per_case),
        governing_case=gov["name"], restoring_force=rf, design_checks=tuple(table),
        angles_deg=angles if pairs else None, bearing_y=y_doc,
        bearing_y_options={k: v for k, v in (bearing_y or {}).items() if v is not None} if pairs else None,
        platform_spectrum=suite_spectrum, motions=tuple(records), mce=mce, **context,
    )
    if not adjust:
        return result
    return _adjusted(result, bearing, records, beta_tol, checks, gear_radii, dict(bearing_y or {}),
                     dict(platform_spectrum=spectra or False, required_spectrum=required_spectrum), tally)


def _design_gear_radii(design: Design) -> tuple[float, float, float, float] | None:
    """The gear radii [m] of the design's hardware (None without them)."""
    if design.hardware and "gear_radii_m" in design.hardware:
        return tuple(design.hardware["gear_radii_m"][k] for k in ("r_gw", "r_rp", "r_fp", "r_fw"))
    return None


def _records_pass(rows: Sequence, residual_limit: float | None) -> bool:
    """Every motion within the displacement capacity, the stop rating and the residual limit [m]
    (where given), and none lifting off (docs/vertical.md)."""
    return all(
        (r.displacement_ratio is None or r.displacement_ratio <= 1.0)
        and stop_ok(r.stop)
        and not (r.vertical is not None and r.vertical.lift_off)  # the model holds only before lift-off
        and (residual_limit is None or (r.residual_displacement_m is not None
                                        and r.residual_displacement_m <= residual_limit))
        for r in rows)


def _design_checks(layers: Sequence[Bearing], design: Design, rows: Sequence, per_case: Sequence[dict],
                   limit_g: float, residual_limit: float | None) -> tuple[dict | None, list]:
    """The restoring-force check at the suite's governing peak displacement (None when no
    motion moved the bearing; with a y layer of its own, the layer with the smaller margin) and
    the design-check table rows."""
    D = max(c.peak_displacement_m for r in rows for c in r.cases)
    rf = None
    if D > 0:
        rf = restoring_force_doc(min((restoring_force_check(b, D) for b in layers),
                                     key=lambda chk: chk.delta_over_W))
    residuals = [r.residual_displacement_m for r in rows]
    stop = layers[0].stop  # the y layer's bearing is the x layer's with other options: the same stops
    table = check_rows(
        accelerations=[(c["name"], c["suite_value_g"]) for c in per_case], limit_g=limit_g,
        displacement_m=D, capacity_m=design.capacity_m, restoring_force=rf,
        inerter_force_N=max(r.inerter.peak_inerter_force_N for r in rows),
        residual_m=None if None in residuals else max(residuals), residual_limit_m=residual_limit,
        residual_checked=True, arc_range_m=min(b.d for b in layers),
        stop_force_N=None if stop is None else max(r.stop["peak_stop_force_N"] for r in rows),
        stop_rating_N=None if stop is None else stop.rating)
    return rf, table


def _adjusted(result: Verification, bearing: Bearing, records: Sequence, beta_tol: float,
              checks: RecordChecks, gear_radii, y_options: dict, spectra: Mapping | None = None,
              tally: Tally | None = None) -> Verification:
    """``result`` with the adjust step: lower beta until the suite passes (the y layer's beta
    with it, :func:`y_options_at`), then verify the adjusted design once more for its other
    checks (capacity, residual)."""
    from srbdesign.design.overrides import with_beta

    design = result.design
    pairs = result.bidirectional

    def y_at(beta: float) -> Bearing | None:
        if checks.bearing_y is None:
            return None
        return checks.bearing_y.with_beta(y_options_at(y_options, beta, bearing.beta).get("beta", beta))

    n, tally = len(records), tally or Tally(None, 0)
    tally.grow(n * adjust_trials_bound(bearing.beta, beta_tol) + n * (1 if result.mce is None else 2))
    adj = adjust_beta(bearing, records, target_g=result.target_g, tolerance=result.tolerance,
                      criterion=result.criterion_option, beta_tol=beta_tol, cases=checks.cases,
                      angles_deg=checks.angles_deg, bearing_y_at=y_at,
                      on_trial=lambda beta: tally.step(f"beta {beta:.4g}", n))
    if not adj.needed:
        tally.finish()
        return replace(result, adjust=adj)
    if adj.beta is None:
        tally.finish()
        return replace(result, adjust=adj, final_passed=False)
    final_design = with_beta(design, adj.beta, f"beta adjusted by verify --adjust from "
                                               f"{bearing.beta:.6g} to {adj.beta:.6g}")
    final_y = y_options_at(y_options, adj.beta, bearing.beta) if pairs else None
    final = verify_records(final_design, records, tolerance=result.tolerance,
                           criterion=result.criterion_option, residual_limit=checks.residual_limit_m,
                           gear_radii=gear_radii, mce_scale=None if result.mce is None else result.mce["scale"],
                           angles_deg=checks.angles_deg, bearing_y=final_y, progress=tally,
                           **(spectra or {}))
    tally.finish()
    more = () if final.passed else (
        f"--adjust: beta {adj.beta:.4g} meets the acceleration limit in every case, but the adjusted "
        "design fails another check (capacity, residual or platform spectrum): see its design checks",)
    return replace(result, adjust=adj, final_passed=final.passed, design=final_design,
                   warnings=result.warnings + more)


def verify(design: Design, records, *, records_dir: str | Path | None = None,
           bidirectional: bool = False, angle: float | None = None, angles=None,
           bearing_y: Mapping[str, Any] | None = None, scale_pga: float | None = None,
           tolerance: float = OPTIONS["tolerance"].default, criterion: str = OPTIONS["criterion"].default,
           adjust: bool = False, beta_tol: float = BETA_SEARCH_DEFAULTS["beta_tol"],
           target_spectrum=None, design_spectrum: Sequence[float] | None = None,
           scale_band: tuple[float, float] | None = None, scaling: str = OPTIONS["scaling"].default,
           max_scale: float = OPTIONS["max_scale"].default, max_scale_error: bool = False,
           modes=None, text_options=None, text_flags: Sequence[str] = (),
           residual_limit: float | None = None, gear_radii: tuple[float, float, float, float] | None = None,
           keep_histories: bool = False, progress: Callable[[str, int, int], None] | None = None,
           warnings: Sequence[str] = (), design_source: str = "Design object",
           overridden: Sequence[str] = (), missing: Sequence[str] = (),
           platform_spectrum: bool | SpectrumOptions = False, required_spectrum: RequiredSpectrum | None = None,
           mce_scale: float | None = None, vertical: bool = False, vertical_scale: float | None = None,
           **options: Any) -> Verification:
    """Verify a design on ground motions (Section 3.3): the ARI-SRB against the IRM-SRB (same
    bearing, beta = 0), R_a and R_d by eqs (23), (24), and every design check. The one road of
    the library, the CLI (``srbdesign verify``) and batch configs, for records and pairs.

    Parameters (the ``srbdesign verify`` options with underscores)
    ----------
    design : a :class:`Design` (from :func:`size` or :func:`load_design`)
    records : record IDs (``FF-7``), sets (``far-field``, ``near-fault``, ``all``), paths, globs
        (looked up in ``records_dir``, else ``$SRBDESIGN_RECORDS``, else ``./records``), pairs
        ``A+B`` (``FF-7+FF-7-pair``), Records, RecordPairs, or the result of
        :func:`prepare_records` / :func:`prepare_pairs` (verified as prepared); records or pairs, not both
    bidirectional : pair every plain spec with its ``X-pair`` file
    vertical : every motion ``X`` also takes its vertical component ``X-up`` (records directory,
        else ``../vertical`` beside it; a spec ``H^V`` names one explicitly): gravity
        ``g_eff = g + z_g''`` (docs/vertical.md); vertical_scale : the verticals' own scale
        factor [-] (default: their horizontal's)
    angle, angles : pairs' orientation [deg], or a sweep ``"START:STOP:STEP"``, ``{start, stop,
        step}`` or ``(start, stop, step)`` [deg], stop excluded (listed per pair in ``by_angle``);
        default 0 (:func:`verify_records` takes the angles themselves)
    bearing_y : the y layer's bearing options of pairs (``{"friction": 600}``; default: the x layer's)
    scale_pga : scale every record (a pair: its larger component) to this PGA [g];
        tolerance : pass when the suite value is at most target (1 + tolerance); criterion :
        ``max``, ``mean`` or ``auto``
    adjust : lower beta (bisection to ``beta_tol``) until the suite passes in every property case
        (a y layer's own beta by the same factor)
    target_spectrum, design_spectrum, scale_band : scale the motions to a target
        (:func:`design_target`, :func:`points_target`, or ``design_spectrum = (SDS, SD1[, TL])``)
        over (T1, T2) [s], by ``scaling`` (individual or suite; pairs on RotD100), warning about
        factors above ``max_scale`` (refusing them with ``max_scale_error``)
    modes : building modes: verify on the floor motions of the (scaled) records, both
        components of a pair
    text_options : how column text records (.csv, .tsv, .txt, .dat) are read; text_flags : the
        names of the text options the caller gave (refused when no record is a text file)
    residual_limit : largest residual displacement [m] after a motion (a pass condition);
        gear_radii : r_gw, r_rp, r_fp, r_fw [m] (eq 19; default: the design's)
    platform_spectrum : True (or :class:`SpectrumOptions`: damping, t_min, t_max, n_periods) for
        the response spectra of the transmitted acceleration per motion and per suite (pairs: per
        layer and RotD100); required_spectrum : compare the suite's with it
        (:func:`ac156_required`, :func:`required_from_file`), a design check
    mce_scale : also run every motion scaled by this factor [-] (1.5: the ASCE 7 ratio of MCE_R
        to the design earthquake) for the displacement, capacity and stop checks (``mce``)
    keep_histories : keep the nominal responses for figures (``responses``); progress :
        called ``(motion id, done, total)`` after each motion run of every pass (the design
        level, the MCE level, each trial of ``adjust``, the adjusted design's check; ``total``
        grows once, when ``adjust`` starts, and is reached at the end: :class:`Tally`)
    warnings, design_source, overridden, missing : go into the result as they are (first)
    options : bearing options, ``target`` [g], ``pga`` [g], ``friction_bounds``,
        ``inertance_bounds`` (factors LO, HI [-]) or ``capacity`` [m] overriding the design's values

    Returns a frozen :class:`Verification`; the design given is not changed.
    """
    from srbdesign.design.motions import PreparedPairs, PreparedRecords, prepare_pairs, prepare_records
    from srbdesign.design.overrides import OVERRIDE_OPTIONS, resolve_design
    from srbdesign.design.spectrum_scaling import design_target
    from srbdesign.io.text_record import TextOptions

    if not isinstance(records, (PreparedRecords, PreparedPairs)):
        records = record_specs(records)
    check_keywords(options, OVERRIDE_OPTIONS, "an option of the design to override")
    scale_pga = check_option("scale_pga", scale_pga)
    if text_options is not None and not isinstance(text_options, TextOptions):
        raise ParameterError("text_options", text_options, "a TextOptions (srbdesign.design.TextOptions) or None")
    angles_deg, sweep = orientations_deg(angle, angles)
    target = target_spectrum
    if design_spectrum is not None:
        if target_spectrum is not None:
            raise ParameterError("target_spectrum/design_spectrum", design_spectrum, "one target, not both")
        target = design_target(*design_spectrum)
    check_scaling_choice(scale_pga, target)
    notes, missing = list(warnings), list(missing)
    motions: list[Any]  # Records or RecordPairs (check_one_kind says which)
    if isinstance(records, (PreparedRecords, PreparedPairs)):
        prepared = records
        motions = list(prepared.pairs if isinstance(prepared, PreparedPairs) else prepared.records)
    else:
        motions, found_notes, not_found = resolve_motions(records, records_dir, bidirectional=bidirectional,
                                                        scale_pga=scale_pga, text_options=text_options,
                                                        text_flags=text_flags, vertical=vertical,
                                                        vertical_scale=vertical_scale)
        notes += found_notes
        missing += not_found
        pairs = check_one_kind(motions)
        prepare = prepare_pairs if pairs else prepare_records
        prepared = prepare(motions, target=target, band=scale_band, method=scaling, max_scale=max_scale,
                           max_scale_error=max_scale_error, modes=modes)
        notes += prepared.warnings
        motions = list(prepared.pairs if isinstance(prepared, PreparedPairs) else prepared.records)
    pairs = check_one_kind(motions)
    kept_y = (design.verification or {}).get("bearing_y")
    if pairs and bearing_y is None and kept_y:
        # a design written by verify --out on pairs keeps its y layer (its beta adjusted with x's)
        bearing_y = dict(kept_y)
        notes.append("the y layer of the design file's verification block: "
                     + ", ".join(f"{k}={v:g}" if isinstance(v, float) else f"{k}={v}"
                                 for k, v in bearing_y.items()) + " (--bearing-y to change it)")
    if not pairs:
        for flag, given in (("--angle", angle), ("--angles", angles), ("--bearing-y", bearing_y)):
            if given is not None:
                raise InputError(f"{flag}: applies to record pairs (--records A+B or --bidirectional)")
    checked, changed, _ = resolve_design(design, options)
    return verify_records(
        checked, motions, tolerance=tolerance, criterion=criterion, adjust=adjust, beta_tol=beta_tol,
        keep_histories=keep_histories, progress=progress, warnings=notes,
        residual_limit=residual_limit, gear_radii=gear_radii, angles_deg=angles_deg, list_angles=sweep,
        bearing_y=bearing_y, design_source=design_source, platform_spectrum=platform_spectrum,
        required_spectrum=required_spectrum, mce_scale=mce_scale,
        overridden=tuple(overridden) + tuple(changed), missing=tuple(missing), scaling=prepared.scaling)
