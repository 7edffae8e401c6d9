"""The runs of a verification and the rows they give (Section 3.3): every motion, a one-component
record or a horizontal pair, run once per property case and orientation, for the ARI-SRB and its
IRM-SRB baseline (beta = 0, nominal properties); every check reads from those runs.

- A record drives the x layer alone: its row is a :class:`RecordResult`.
- A pair (:class:`~srbdesign.io.pairs.RecordPair`) is turned into the bearing axes by each angle
  (:func:`srbdesign.core.bidirectional.rotate`) and drives both layers; its row is a
  :class:`PairResult`. In a property case a pair's values are the largest over the orientations
  (the record may arrive from any of them): the resultant peak acceleration and displacement
  (:mod:`srbdesign.core.resultant`), the larger layer's inerter force, and the resultant of the
  layers' residual displacements where both come to rest. The row's own peaks, R_a and R_d
  (eqs 23, 24) and layer rows are those of the governing orientation, the largest nominal ARI
  resultant acceleration.

A pair whose second component is zero gives its x layer's and its own values bit for bit equal
to the one-component row of the first component (the y layer never moves, so the resultant is the
x peak, ``hypot(r, 0) = r``). Edge units (g, m, N, deg); nothing here changes its inputs.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field, fields, replace
from typing import TYPE_CHECKING, Any, Mapping, Sequence

import numpy as np

from srbdesign.core.bidirectional import PairCheck, PairExcitation, PairResponse, make_pair, rotate
from srbdesign.core.checks import Residual
from srbdesign.core.excitation import SampledExcitation
from srbdesign.core.integrator import Response, simulate
from srbdesign.core.models import NOMINAL, Bearing, PropertyCase
from srbdesign.core.resultant import ResultantPeaks, resultant_peaks
from srbdesign.design.check_table import CaseResult, InerterForce, governing, worst_residual
from srbdesign.design.indices import R_a, R_d
from srbdesign.design.results import Design
from srbdesign.design.vertical_rows import VerticalMotion, record_excitation, residual_after, with_vertical_row
from srbdesign.errors import InputError, ParameterError
from srbdesign.io.pairs import RecordPair
from srbdesign.io.record import Record
from srbdesign.options import check_option

if TYPE_CHECKING:  # the platform spectra's module is imported only when they are asked for (with_spectra)
    from srbdesign.design.platform import PlatformSpectrum, SpectrumOptions
from srbdesign.units import G

#: Record sets of the catalog; any other record is in ``other``.
RECORD_SETS = ("far-field", "near-fault")


def record_set(record: Record) -> str:
    """``far-field``, ``near-fault`` or ``other``."""
    s = record.metadata.get("set")
    return s if s in RECORD_SETS else "other"


class _Checked:
    """The design-check values every row has (``cases``, ``governing``, ``inerter``): the
    governing peaks over the property cases, and their keys in the row's document."""

    #: the row's nominal peak acceleration [g] and displacement [m] fields (used without cases)
    nominal_fields = ("peak_acceleration_g", "peak_displacement_m")
    # the fields of the rows (RecordResult, PairResult) that these values are read from
    cases: tuple[CaseResult, ...]
    governing: Mapping
    inerter: InerterForce | None

    @property
    def governing_peak_acceleration_g(self) -> float:
        """The largest ARI peak acceleration over the property cases [g] (nominal without cases)."""
        return max((c.peak_acceleration_g for c in self.cases), default=getattr(self, self.nominal_fields[0]))

    @property
    def governing_peak_displacement_m(self) -> float:
        """The largest ARI peak displacement over the property cases [m] (nominal without cases)."""
        return max((c.peak_displacement_m for c in self.cases), default=getattr(self, self.nominal_fields[1]))

    def _check_keys(self, doc: dict) -> dict:
        doc["governing_peak_acceleration_g"] = self.governing_peak_acceleration_g
        doc["governing_peak_displacement_m"] = self.governing_peak_displacement_m
        doc["cases"] = [c.to_dict() for c in self.cases]
        doc["governing"] = dict(self.governing)
        if self.inerter is not None:
            doc.update(self.inerter.to_dict())
        return doc


@dataclass(frozen=True)
class RecordResult(_Checked):
    """One record: the ARI-SRB (design beta) and IRM-SRB (beta = 0) peaks [g] [m], R_a and R_d
    [%] (eqs 23, 24; None when the IRM-SRB never moved), whether the record passes, and the
    factor [-] it was scaled by (--scale-pga or target-spectrum scaling; 1 when unscaled).

    The ARI peaks ``peak_acceleration_g`` / ``peak_displacement_m`` are the nominal case's (the
    paper's numbers); ``cases`` has every property case's (ASCE 7-22 17.2.8.4 bounds), ``governing``
    names the case of the largest peak acceleration, displacement and inerter force, and
    ``governing_peak_acceleration_g`` / ``governing_peak_displacement_m`` are those largest
    peaks. ``residual_displacement_m``: ``|x_u|`` where the bearing comes to rest after the
    record (the largest over the cases; None when one did not settle within the time limit).
    ``displacement_ratio``: the governing peak displacement over the capacity (None without one).
    The record passes when every case meets the acceleration limit, the ratio is at most 1,
    the residual is within ``--residual-limit`` (where given) and, with end stops, the peak stop
    force is within the stop's rating (``stop``: :func:`stop_row`, its keys in the document).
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
    #: the spectra of the transmitted acceleration (``platform_spectrum=True``), else None
    platform_spectrum: PlatformSpectrum | None = None
    #: end stops: impacts, peak impact velocity, stop force and energy (worst case; :func:`stop_row`)
    stop: Mapping | None = None
    vertical: VerticalMotion | None = None  #: its vertical component, lift-off (docs/vertical.md)

    def to_dict(self) -> dict:
        doc = self._check_keys({f.name: getattr(self, f.name) for f in fields(self)
                                if f.name not in ("inerter", "platform_spectrum", "stop", "vertical")})
        if self.stop is not None:
            doc.update(self.stop)
        doc.update({} if self.vertical is None else self.vertical.keys())
        if self.platform_spectrum is not None:
            doc["platform_spectrum"] = self.platform_spectrum.to_dict()
        return doc


@dataclass(frozen=True)
class AngleResult:
    """Resultant peaks [g] [m] of the ARI-SRB and the IRM-SRB at one orientation [deg] (nominal)."""

    angle_deg: float
    peak_resultant_acceleration_g: float
    peak_resultant_displacement_m: float
    irm_peak_resultant_acceleration_g: float
    irm_peak_resultant_displacement_m: float

    def to_dict(self) -> dict:
        return {f.name: getattr(self, f.name) for f in fields(self)}


@dataclass(frozen=True)
class PairResult(_Checked):
    """One record pair: at its governing orientation ``angle_deg`` [deg] the resultant peaks [g]
    [m] of the ARI-SRB and IRM-SRB, R_a and R_d [%] on them and each layer's one-component row
    (``layers``: x and y, with their cases, residual and inerter force at that orientation); with
    a sweep the nominal peaks at every angle (``by_angle``); ``scale_factor`` [-]: the factor both
    components were scaled by (--scale-pga or target-spectrum scaling on RotD100; 1 when unscaled).

    The checks, per property case (``cases``, ``governing``) and over every orientation: the
    resultant peak acceleration against the limit, ``displacement_ratio`` (the largest resultant
    displacement over the capacity), ``residual_displacement_m`` (the resultant of both layers'
    residuals where both come to rest; None where one did not), ``inerter`` (the larger layer's
    force; the layers' own in ``layers``), ``stop`` (end stops: the largest over both layers,
    every case and orientation; the layers' own at the governing orientation in ``layers``).
    ``passed`` as for a record.
    """

    id: str
    set: str
    components: tuple[str, str]
    angle_deg: float
    pga_g: float
    peak_resultant_acceleration_g: float
    peak_resultant_displacement_m: float
    irm_peak_resultant_acceleration_g: float
    irm_peak_resultant_displacement_m: float
    R_a_pct: float | None
    R_d_pct: float | None
    layers: Mapping[str, RecordResult]
    passed: bool
    displacement_ratio: float | None = None
    notes: tuple[str, ...] = ()
    by_angle: tuple[AngleResult, ...] | None = None
    scale_factor: float = 1.0
    cases: tuple[CaseResult, ...] = ()
    governing: Mapping = field(default_factory=dict)
    residual_displacement_m: float | None = None
    inerter: InerterForce | None = None
    #: RotD100 of the two layers' platform spectra (``platform_spectrum=True``; nominal case at the
    #: governing orientation, each layer's in ``layers``), else None
    platform_spectrum: PlatformSpectrum | None = None
    #: end stops: the worst of the two layers' stop keys (:func:`stop_row`; each layer's in ``layers``)
    stop: Mapping | None = None
    vertical: VerticalMotion | None = None  #: the vertical both layers feel (docs/vertical.md)

    nominal_fields = ("peak_resultant_acceleration_g", "peak_resultant_displacement_m")

    def to_dict(self) -> dict:
        doc: dict[str, Any] = {f.name: getattr(self, f.name) for f in fields(self)
                               if f.name not in ("inerter", "platform_spectrum", "stop", "vertical")}
        if self.stop is not None:
            doc.update(self.stop)
        doc.update({} if self.vertical is None else self.vertical.keys())
        if self.platform_spectrum is not None:
            doc["platform_spectrum"] = {**self.platform_spectrum.to_dict(),
                                        "combination": "RotD100 of the two layers"}
        doc["components"] = list(self.components)
        doc["layers"] = {k: v.to_dict() for k, v in self.layers.items()}
        doc["notes"] = list(self.notes)
        if self.by_angle is None:
            del doc["by_angle"]
        else:
            doc["by_angle"] = [a.to_dict() for a in self.by_angle]
        return self._check_keys(doc)


@dataclass(frozen=True)
class RecordChecks:
    """What every motion is checked against: the property cases, the capacity [m], the residual
    limit [m], the gear radii [m] of eq (19), the orientations [deg] of pairs (``list_angles``:
    keep the nominal peaks at every angle) and the y layer's bearing (None: the x layer's)."""

    cases: tuple[PropertyCase, ...] = (NOMINAL,)
    capacity_m: float | None = None
    residual_limit_m: float | None = None
    gear_radii: tuple[float, float, float, float] | None = None
    angles_deg: tuple[float, ...] = (0.0,)
    list_angles: bool = False
    bearing_y: Bearing | None = None


@dataclass(frozen=True)
class LayerRun:
    """One layer in one property case at one orientation: the ARI response (peaks; histories
    where kept), its inerter demand, and where it comes to rest after the motion."""

    response: Response
    inerter: InerterForce
    residual: Residual


def _layer_run(bearing: Bearing, exc: SampledExcitation, checks: RecordChecks, keep: bool) -> LayerRun:
    r = simulate(bearing, exc, store_history=keep)
    return LayerRun(r, InerterForce.of(r, exc, checks.gear_radii), residual_after(bearing, exc, r))


def _layer_case(case: PropertyCase, run: LayerRun) -> CaseResult:
    r, rest = run.response, run.residual
    return CaseResult(case.name, case.friction_factor, case.inertance_factor, r.peak_acceleration_g,
                      r.peak_displacement, run.inerter.peak_inerter_force_N, rest.residual_displacement,
                      rest.settled)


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


def stop_ok(stop: Mapping | None) -> bool:
    """The peak end-stop force within the stop's rating (True without stops or a rating)."""
    return stop is None or stop.get("stop_force_ratio") is None or stop["stop_force_ratio"] <= 1.0


def _passes(cases: Sequence[CaseResult], limit_g: float, ratio: float | None, residual: float | None,
            checks: RecordChecks, stop: Mapping | None = None) -> bool:
    """Every case within the acceleration limit, the ratio at most 1, the residual within its
    limit, the stop force within the stop's rating."""
    return (all(c.peak_acceleration_g <= limit_g for c in cases) and (ratio is None or ratio <= 1.0)
            and (checks.residual_limit_m is None
                 or (residual is not None and residual <= checks.residual_limit_m))
            and stop_ok(stop))


def _ratio(cases: Sequence[CaseResult], checks: RecordChecks) -> float | None:
    return None if checks.capacity_m is None else max(c.peak_displacement_m for c in cases) / checks.capacity_m


def _layer_row(runs: Sequence[LayerRun], irm: Response, checks: RecordChecks, limit_g: float, *,
               record: Record, set_: str, scale_factor: float) -> RecordResult:
    """The one-component row of ``record`` from its runs (one per property case) and IRM run."""
    cases = tuple(_layer_case(c, run) for c, run in zip(checks.cases, runs))
    ratio = _ratio(cases, checks)
    residual = worst_residual(cases)
    stop = stop_row([run.response for run in runs])  # end stops: a pair's layer its own, along its axis
    return record_result(
        runs[0].response, irm, id=record.name, set=set_, pga_g=record.pga_g, pgv_mps=record.pgv_mps,
        path=record.path, passed=_passes(cases, limit_g, ratio, residual, checks, stop),
        residual_displacement_m=residual, scale_factor=scale_factor, cases=cases,
        governing=governing(cases), displacement_ratio=ratio,
        inerter=InerterForce.worst([run.inerter for run in runs]), stop=stop)


def _scale_factor(record: Record) -> float:
    return float(record.metadata.get("scale_factor", 1.0))


def run_record(bearing: Bearing, record: Record, limit_g: float = math.inf, keep_histories: bool = False,
               checks: RecordChecks = RecordChecks()) -> tuple[RecordResult, tuple[Response, Response]]:
    """ARI-SRB (the bearing's beta, every property case) and IRM-SRB (beta = 0, nominal) on one
    record: (row, (nominal ARI, IRM) responses; histories with ``keep_histories``)."""
    exc = record_excitation(record)
    runs = [_layer_run(c.apply(bearing), exc, checks, keep_histories and c is checks.cases[0])
            for c in checks.cases]
    irm = simulate(bearing.with_beta(0.0), exc, store_history=keep_histories)
    row = _layer_row(runs, irm, checks, limit_g, record=record, set_=record_set(record),
                     scale_factor=_scale_factor(record))
    return with_vertical_row(row, record.vertical, runs[0].response), (runs[0].response, irm)


# --- the orientations and the y layer of pairs ---------------------------------------------

def y_layer_design(design: Design, options: Mapping[str, Any] | None) -> tuple[Design | None, list[str]]:
    """The y layer's design: ``design`` with the y options (:data:`Y_LAYER_OPTIONS`) applied,
    or None (the same as x) when none is given. Returns (design, ``key: old -> new`` list)."""
    from srbdesign.design.overrides import apply_overrides

    if options is None or (isinstance(options, Mapping) and not any(v is not None for v in options.values())):
        return None, []
    if isinstance(options, Mapping):
        options = {k: v for k, v in options.items() if v is not None}
    options = check_option("bearing_y", options)  # the keys, and each value by its own option
    try:
        return apply_overrides(design, options)
    except ParameterError as err:  # a refusal of the y layer's bearing names the y layer
        raise ParameterError("bearing_y", options, f"a y layer whose bearing holds ({err.name} = "
                             f"{err.value!r}: expected {err.expected})", option="bearing_y") from None


def orientations_deg(angle: float | None, angles) -> tuple[tuple[float, ...], bool]:
    """(angles [deg], whether they are a sweep) from one angle [deg] or the sweep ``angles``:
    ``"START:STOP:STEP"``, ``{start, stop, step}`` or ``(start, stop, step)`` [deg] (stop
    excluded; not both; neither: 0 deg), each checked by its option. (:func:`verify_records`
    takes the angles themselves, ``angles_deg``.)"""
    from srbdesign.core.bidirectional import angle_grid

    if angle is not None and angles is not None:
        raise InputError("--angle / --angles: give one orientation or a sweep, not both")
    angle = check_option("angle", angle)
    if angles is not None:
        return angle_grid(*check_option("angles", angles)), True
    return (0.0 if angle is None else float(angle),), False


def y_options_at(options: Mapping[str, Any], beta: float, beta0: float) -> dict:
    """The y layer's options after beta moved from ``beta0`` to ``beta`` on the x layer: a y
    beta given scales by the same factor (beta_y' = beta_y beta / beta0, the layers' inertances
    keep their ratio); without one the y layer has the x layer's beta."""
    out = {k: v for k, v in options.items() if v is not None}
    if "beta" in out and beta0 > 0:
        out["beta"] = out["beta"] * (beta / beta0)
    return out


# --- pairs -------------------------------------------------------------------------------------

def pair_excitation(pair: RecordPair) -> PairExcitation:
    """The two components of ``pair`` on one time base (the shorter padded with zeros, noted),
    with the vertical both layers feel where the pair has one (on the same samples already)."""
    exc = make_pair(pair.first.dt_s, pair.first.acceleration_mps2, pair.second.dt_s,
                    pair.second.acceleration_mps2, pair.components)
    return exc if pair.vertical is None else replace(exc, vertical=pair.vertical.acceleration_mps2)


def _orientation(bx: Bearing, by: Bearing, ground: tuple[SampledExcitation, SampledExcitation],
                 checks: RecordChecks) -> tuple[LayerRun, LayerRun, ResultantPeaks]:
    """Both layers at one orientation (each run once, with the histories the resultant needs,
    then dropped) and their resultant peaks."""
    (ex, ey) = ground
    x, y = _layer_run(bx, ex, checks, True), _layer_run(by, ey, checks, True)
    peaks = resultant_peaks(x.response, ex.samples(), y.response, ey.samples())
    return _peaks_only(x), _peaks_only(y), peaks


def _peaks_only(run: LayerRun) -> LayerRun:
    empty = np.empty(0)
    return replace(run, response=replace(run.response, t=empty, x=empty, v=empty, a_abs=empty))


def _resultant(bx: Bearing, by: Bearing, ground: tuple[SampledExcitation, SampledExcitation]) -> ResultantPeaks:
    ex, ey = ground
    rx, ry = simulate(bx, ex), simulate(by, ey)
    return resultant_peaks(rx, ex.samples(), ry, ey.samples())


def _pair_case(case: PropertyCase, runs: Sequence[tuple[LayerRun, LayerRun]],
               peaks: Sequence[ResultantPeaks]) -> CaseResult:
    """A pair's values in one case: the largest over the orientations (see the module docstring)."""
    acc = max(p.acceleration for p in peaks) / G
    disp = max(p.displacement for p in peaks)
    force = max(max(x.inerter.peak_inerter_force_N, y.inerter.peak_inerter_force_N) for x, y in runs)
    settled = all(x.residual.settled and y.residual.settled for x, y in runs)
    rests = [(x.residual.residual_displacement, y.residual.residual_displacement) for x, y in runs]
    rest = max(math.hypot(rx, ry) for rx, ry in rests if rx is not None and ry is not None) if settled else None
    return CaseResult(case.name, case.friction_factor, case.inertance_factor, acc, disp, force, rest, settled)


def _layer_record(name: str, ground: SampledExcitation, source: Record) -> Record:
    """A layer's ground motion at an orientation as a record (its PGA, PGV; the source's path)."""
    return Record(name, ground.dt, ground.accel / G, path=source.path)


def run_pair(bearing: Bearing, pair: RecordPair, limit_g: float = math.inf, keep_histories: bool = False,
             checks: RecordChecks = RecordChecks()) -> tuple[PairResult, PairCheck]:
    """The ARI-SRB layers in every property case and the IRM-SRB (beta = 0 on both layers,
    nominal) on ``pair`` at every orientation of ``checks``: (row, the :class:`PairCheck` at the
    governing orientation, with histories where ``keep_histories``)."""
    exc = pair_excitation(pair)
    angles = checks.angles_deg
    grounds = [rotate(exc, math.radians(a)) for a in angles]
    by0 = bearing if checks.bearing_y is None else checks.bearing_y
    runs, peaks = [], []
    for case in checks.cases:
        bx, by = case.apply(bearing), case.apply(by0)
        at = [_orientation(bx, by, g, checks) for g in grounds]
        runs.append([(x, y) for x, y, _ in at])
        peaks.append([p for _, _, p in at])
    nominal = peaks[0]
    worst = max(range(len(angles)), key=lambda i: (nominal[i].acceleration, -i))
    irm_x, irm_y = bearing.with_beta(0.0), by0.with_beta(0.0)
    irm_at = {i: _irm(irm_x, irm_y, grounds[i]) for i in (range(len(angles)) if checks.list_angles else (worst,))}
    check = _pair_check(angles[worst], runs[0][worst], nominal[worst], irm_at[worst])
    cases = tuple(_pair_case(c, r, p) for c, r, p in zip(checks.cases, runs, peaks))
    kept = _governing_check(bearing, by0, exc, checks, cases, peaks) if keep_histories else check
    ratio = _ratio(cases, checks)
    residual = worst_residual(cases)
    layers = {axis: _layer_row([r[worst][k] for r in runs], irm_at[worst][k][0], checks, limit_g,
                               record=_layer_record(pair.components[k], grounds[worst][k],
                                                    (pair.first, pair.second)[k]),
                               set_=record_set(pair.first), scale_factor=_scale_factor(pair.first))
              for k, axis in enumerate("xy")}
    # end stops: the worst over both layers, every case and orientation (as the resultant peaks)
    stop = stop_row([run.response for r in runs for pa in r for run in pa])
    row = PairResult(
        id=pair.id, set=record_set(pair.first), components=pair.components, angle_deg=angles[worst],
        pga_g=max(pair.first.pga_g, pair.second.pga_g),
        peak_resultant_acceleration_g=check.ari.peak_resultant_acceleration_g,
        peak_resultant_displacement_m=check.ari.peak_resultant_displacement_m,
        irm_peak_resultant_acceleration_g=check.irm.peak_resultant_acceleration_g,
        irm_peak_resultant_displacement_m=check.irm.peak_resultant_displacement_m,
        R_a_pct=check.R_a_pct, R_d_pct=check.R_d_pct, layers=layers,
        passed=_passes(cases, limit_g, ratio, residual, checks, stop), displacement_ratio=ratio, notes=exc.notes,
        by_angle=tuple(_angle_result(a, nominal[i], irm_at[i][2]) for i, a in enumerate(angles))
        if checks.list_angles else None,
        scale_factor=_scale_factor(pair.first), cases=cases, governing=governing(cases),
        residual_displacement_m=residual,
        inerter=InerterForce.worst([run.inerter for r in runs for pa in r for run in pa]), stop=stop,
    )
    return with_vertical_row(row, pair.vertical, runs[0][worst][0].response), kept


def _governing_check(bearing: Bearing, by0: Bearing, exc: PairExcitation, checks: RecordChecks,
                     cases: Sequence[CaseResult], peaks: Sequence[Sequence[ResultantPeaks]]) -> PairCheck:
    """The pair's runs kept with histories, for figures: in its governing property case (the
    largest resultant acceleration) at that case's governing orientation, the ARI-SRB and its
    IRM-SRB (beta = 0, the case's friction); nominal properties without bounds."""
    from srbdesign.core.bidirectional import check_pair

    ci = max(range(len(cases)), key=lambda i: (cases[i].peak_acceleration_g, -i))
    ai = max(range(len(peaks[ci])), key=lambda i: (peaks[ci][i].acceleration, -i))
    case = checks.cases[ci]
    return check_pair(case.apply(bearing), exc, math.radians(checks.angles_deg[ai]),
                      bearing_y=None if checks.bearing_y is None else case.apply(by0), keep_history=True)


def _irm(bx: Bearing, by: Bearing, ground) -> tuple:
    """The IRM-SRB at one orientation: ((x response, ground), (y response, ground), resultant)."""
    ex, ey = ground
    rx, ry = simulate(bx, ex), simulate(by, ey)
    return (rx, ex), (ry, ey), resultant_peaks(rx, ex.samples(), ry, ey.samples())


def _pair_check(angle_deg: float, ari: tuple[LayerRun, LayerRun], ari_peaks: ResultantPeaks,
                irm: tuple) -> PairCheck:
    angle = math.radians(angle_deg)
    return PairCheck(PairResponse(angle, ari[0].response, ari[1].response, ari_peaks),
                     PairResponse(angle, irm[0][0], irm[1][0], irm[2]))


def _angle_result(angle_deg: float, ari: ResultantPeaks, irm: ResultantPeaks) -> AngleResult:
    return AngleResult(angle_deg, ari.acceleration / G, ari.displacement, irm.acceleration / G,
                       irm.displacement)


def suite_peaks(bearing: Bearing, motions: Sequence[Record | RecordPair],
                checks: RecordChecks) -> list[list[tuple[float, float]]]:
    """``[case][motion] -> (peak acceleration [g], peak displacement [m])`` of the ARI-SRB (a
    pair's: the largest resultant over the orientations), for the suite criterion of ``adjust``;
    the y layer's beta scales with the x layer's (``checks.bearing_y`` at the design beta)."""
    out = []
    excs = [record_excitation(m) if isinstance(m, Record) else pair_excitation(m) for m in motions]
    for case in checks.cases:
        bx = case.apply(bearing)
        by = case.apply(bearing if checks.bearing_y is None else checks.bearing_y)
        row = []
        for exc in excs:
            if isinstance(exc, SampledExcitation):
                r = simulate(bx, exc, store_history=False)
                row.append((r.peak_acceleration_g, r.peak_displacement))
                continue
            peaks = [_resultant(bx, by, rotate(exc, math.radians(a))) for a in checks.angles_deg]
            row.append((max(p.acceleration for p in peaks) / G, max(p.displacement for p in peaks)))
        out.append(row)
    return out


# --- the platform spectra of a row ---------------------------------------------------------

def with_spectra(row, kept, motion, bearing: Bearing, checks: RecordChecks, spectra: SpectrumOptions):
    """``row`` with its platform spectra: a record's from its nominal runs (``kept``), a pair's
    per layer and their RotD100 from its nominal runs at its governing orientation."""
    from srbdesign.design.platform import pair_platform_spectra
    from srbdesign.design.platform import platform_spectrum as record_platform_spectrum

    if isinstance(row, RecordResult):
        ari, irm = kept  # the nominal ARI-SRB and IRM-SRB responses (run_record)
        return replace(row, platform_spectrum=record_platform_spectrum(ari, irm, spectra))
    from srbdesign.core.bidirectional import check_pair

    c = check_pair(bearing, pair_excitation(motion), math.radians(row.angle_deg), bearing_y=checks.bearing_y,
                   keep_history=True)
    x, y, rotd = pair_platform_spectra(c.ari.x, c.ari.y, c.irm.x, c.irm.y, spectra)
    return replace(row, layers={"x": replace(row.layers["x"], platform_spectrum=x),
                                "y": replace(row.layers["y"], platform_spectrum=y)}, platform_spectrum=rotd)
