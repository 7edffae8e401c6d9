"""Target-spectrum scaling of a record suite (ASCE 7-16 11.4.6, 16.2.3 and 17.3.3; EN 1998-1 3.2.3.1).

A target is the ASCE 7-16 section 11.4.6 design spectrum (SDS, SD1, TL) or a file of points; the
records' spectra are the project's own (Nigam-Jennings, :mod:`srbdesign.core.spectrum`) at the
target's damping, at :func:`~srbdesign.core.scaling.band_periods` (100 log-spaced periods in the
band plus the target's own periods: the file's points, or the design spectrum's corners T0, TS,
TL). ``suite``: one factor; ``individual``: each record's least-squares fit on log Sa, then one
common factor (the ASCE 7-16 pattern); either way the suite mean is nowhere below the target in
the band and touches it somewhere. Horizontal pairs get one factor per pair on RotD100
(:func:`scale_pairs`).

Inputs and results in edge units: periods [s], spectral accelerations [g].
"""

from __future__ import annotations

from dataclasses import dataclass, replace
from typing import Any, Mapping, Sequence

import numpy as np

from srbdesign.core.bidirectional import make_pair
from srbdesign.core.scaling import (
    METHODS,
    band_periods,
    design_spectrum,
    interpolate_target,
    scale_to_target,
    secant_period,
)
from srbdesign.core.spectrum import response_spectrum, rotd100
from srbdesign.design.results import Design
from srbdesign.errors import InputError, ParameterError
from srbdesign.io.pairs import RecordPair
from srbdesign.io.record import Record, vertical_times
from srbdesign.io.target_spectrum import DEFAULT_DAMPING, TargetPoints
from srbdesign.options import DEFAULT_TL_S, OPTIONS, check_option
from srbdesign.units import G

DEFAULT_TL = DEFAULT_TL_S  #: [s] long-period transition when --design-spectrum gives only SDS, SD1
MAX_SCALE = OPTIONS["max_scale"].default  #: factors above this are a warning (ASCE 7 practice)


@dataclass(frozen=True)
class TargetSpectrum:
    """A target pseudo-acceleration spectrum [g] at ``damping`` [-].

    ``design`` = (SDS [g], SD1 [g], TL [s]) for the ASCE 7-16 shape, else ``points`` (periods [s],
    Sa [g]) interpolated log-log without extrapolation. ``description`` names where it comes from.
    """

    description: str
    damping: float = DEFAULT_DAMPING
    design: tuple[float, float, float] | None = None
    points: tuple[tuple[float, ...], tuple[float, ...]] | None = None

    def sa_g(self, periods: np.ndarray) -> np.ndarray:
        """Target Sa [g] at ``periods`` [s]."""
        if self.design is not None:
            return design_spectrum(periods, *self.design) / G
        periods_s, sa = self._points()
        return interpolate_target(periods, np.asarray(periods_s), np.asarray(sa))

    @property
    def own_periods(self) -> np.ndarray:
        """Periods [s] where the target has a point or a corner (kept among the band periods)."""
        if self.design is not None:
            SDS, SD1, TL = self.design
            return np.array([0.2 * SD1 / SDS, SD1 / SDS, TL])
        return np.asarray(self._points()[0], dtype=float)

    def _points(self) -> tuple[tuple[float, ...], tuple[float, ...]]:
        """``points``, which a target without ``design`` has (:func:`points_target`)."""
        if self.points is None:
            raise ValueError(f"{self.description}: a target spectrum needs design values or points")
        return self.points


def design_target(SDS: float, SD1: float, TL: float = DEFAULT_TL) -> TargetSpectrum:
    """The ASCE 7-16 section 11.4.6 design spectrum (SDS, SD1 [g], TL [s]) at 5 % damping."""
    design_spectrum(np.array([1.0]), SDS, SD1, TL)  # checks the values
    return TargetSpectrum(description=f"ASCE 7-16 11.4.6 design spectrum, SDS = {SDS:g} g, "
                                      f"SD1 = {SD1:g} g, TL = {TL:g} s",
                          design=(float(SDS), float(SD1), float(TL)))


def points_target(points: TargetPoints) -> TargetSpectrum:
    """A target read from a file (:func:`srbdesign.io.target_spectrum.read_target_spectrum`)."""
    return TargetSpectrum(description=f"{points.name} ({points.source})", damping=points.damping,
                          points=(points.periods_s, points.sa_g))


@dataclass(frozen=True)
class SuiteScaling:
    """A suite scaled to a target over a band.

    method : suite | individual; band_s : (T1, T2) [s]; factors : {id: factor [-]};
    min_mean_ratio : min over the band of the scaled suite mean / target [-] (1.0);
    periods_s : band periods [s]; target_g : target Sa [g] there; damping [-];
    spectra_g : {id: scaled Sa [g] at periods_s} (RotD100 for pairs); max_scale : warning limit;
    warnings : factors above max_scale.
    """

    method: str
    band_s: tuple[float, float]
    factors: dict[str, float]
    min_mean_ratio: float
    periods_s: tuple[float, ...]
    target_g: tuple[float, ...]
    damping: float
    target: str
    spectra_g: dict[str, tuple[float, ...]]
    max_scale: float
    warnings: tuple[str, ...] = ()
    pairs: bool = False

    @property
    def mean_g(self) -> np.ndarray:
        """Suite-mean scaled Sa [g] at ``periods_s``."""
        return np.mean(np.array(list(self.spectra_g.values())), axis=0)

    def apply(self, records: Sequence[Record]) -> list[Record]:
        """``records`` times their factors (by name); metadata ``scale_factor`` multiplies."""
        return [_times(r, self.factors[r.name]) for r in records]

    def apply_pairs(self, pairs: Sequence[RecordPair]) -> list[RecordPair]:
        """Both components of each pair times the pair's factor (by pair id ``A+B``)."""
        return [RecordPair(_times(p.first, self.factors[p.id]), _times(p.second, self.factors[p.id]),
                           vertical_times(p.vertical, self.factors[p.id]))
                for p in pairs]

    def to_dict(self) -> dict[str, Any]:
        """The ``scaling`` block of ``verify --json``."""
        return {"method": self.method, "band_s": list(self.band_s), "factors": dict(self.factors),
                "min_mean_ratio": self.min_mean_ratio, "target": self.target, "damping": self.damping,
                "spectrum": "RotD100 per pair" if self.pairs else "one per record",
                "max_scale": self.max_scale, "periods_s": list(self.periods_s),
                "target_sa_g": list(self.target_g), "mean_sa_g": self.mean_g.tolist()}


def _times(record: Record, factor: float) -> Record:
    """``record`` times ``factor`` [-]; its metadata ``scale_factor`` multiplies."""
    meta = dict(record.metadata)
    meta["scale_factor"] = factor * float(meta.get("scale_factor", 1.0))
    return replace(record, acceleration_g=record.acceleration_g * factor, metadata=meta,
                   vertical=vertical_times(record.vertical, factor))


def parse_band(text: str | tuple[float, float], name: str = "scale_band") -> tuple[float, float]:
    """``"T1:T2"`` (or ``(T1, T2)``) -> (T1, T2) [s], 0 < T1 < T2: the ``scale_band`` option's
    check, a refusal naming ``name``."""
    return check_option("scale_band", text, name)


def parse_design_spectrum(text: str, name: str = "design_spectrum") -> TargetSpectrum:
    """``"SDS,SD1[,TL]"`` [g, g, s] -> the design-spectrum target (the ``design_spectrum``
    option's check, a refusal naming ``name``)."""
    return design_target(*check_option("design_spectrum", text, name))


def _scale(spectra_g: Mapping[str, np.ndarray], periods: np.ndarray, target: TargetSpectrum,
           method: str, max_scale: float, max_scale_error: bool, pairs: bool) -> SuiteScaling:
    target_g = target.sa_g(periods)
    res = scale_to_target(spectra_g, periods, target_g, method)
    high = {i: f for i, f in res.factors.items() if f > max_scale}
    notes = []
    if high:
        listed = ", ".join(f"{i} x{f:.3g}" for i, f in high.items())
        message = (f"scale factors above {max_scale:g} ({listed}): records scaled this much change "
                   "their character; choose records closer to the target")
        if max_scale_error:
            raise InputError(f"--max-scale-error: {message}")
        notes.append(message)
    scaled = {i: tuple(float(v) for v in np.asarray(s) * res.factors[i]) for i, s in spectra_g.items()}
    return SuiteScaling(method=method, band_s=res.band_s, factors=res.factors,
                        min_mean_ratio=res.min_mean_ratio, periods_s=tuple(periods.tolist()),
                        target_g=tuple(target_g.tolist()), damping=target.damping,
                        target=target.description, spectra_g=scaled, max_scale=max_scale,
                        warnings=tuple(notes), pairs=pairs)


def _checked(band: tuple[float, float], method: str, max_scale: float, target: TargetSpectrum) -> np.ndarray:
    if method not in METHODS:
        raise ParameterError("scaling", method, " or ".join(METHODS), option="scaling")
    check_option("max_scale", max_scale)
    return band_periods(band[0], band[1], target.own_periods)


def scale_records(records: Sequence[Record], target: TargetSpectrum, band: tuple[float, float], *,
                  method: str = "individual", max_scale: float = MAX_SCALE,
                  max_scale_error: bool = False) -> SuiteScaling:
    """Factors for ``records`` so that their mean spectrum is nowhere below ``target`` in ``band``.

    band : (T1, T2) [s]; method : individual (default) or suite; factors above ``max_scale``
    are a warning, or with ``max_scale_error`` an InputError. Apply with ``SuiteScaling.apply``.
    """
    periods = _checked(band, method, max_scale, target)
    names = [r.name for r in records]
    if len(set(names)) != len(names):
        raise InputError(f"target-spectrum scaling: two records share a name ({', '.join(names)}); "
                         "each needs its own factor")
    spectra = {r.name: response_spectrum(r.acceleration_mps2, r.dt_s, periods, target.damping).psa / G
               for r in records}
    return _scale(spectra, periods, target, method, max_scale, max_scale_error, pairs=False)


def scale_pairs(pairs: Mapping[str, tuple[Record, Record]], target: TargetSpectrum,
                band: tuple[float, float], *, method: str = "individual", max_scale: float = MAX_SCALE,
                max_scale_error: bool = False) -> SuiteScaling:
    """One factor per horizontal pair ``{id: (component 1, component 2)}`` on its RotD100
    spectrum (same rules as :func:`scale_records`); both components get the pair's factor
    (apply with ``SuiteScaling.apply_pairs``). The shorter component is padded with zeros, as
    in the verification (:func:`srbdesign.core.bidirectional.make_pair`); different time steps
    are an error naming both."""
    periods = _checked(band, method, max_scale, target)
    spectra = {}
    for pid, (a, b) in pairs.items():
        exc = make_pair(a.dt_s, a.acceleration_mps2, b.dt_s, b.acceleration_mps2, (a.name, b.name))
        spectra[pid] = rotd100(exc.accel_1, exc.accel_2, exc.dt, periods, target.damping) / G
    return _scale(spectra, periods, target, method, max_scale, max_scale_error, pairs=True)


def secant_periods(design: Design, peak_displacements_m: Sequence[float],
                   suite_source: str = "suite mean peak displacement") -> list[dict[str, Any]]:
    """The secant period ``2 pi sqrt(m D / (F_r(D) + F_D))`` [s] at the design displacements:
    the harmonic check's peak (when the design has one) and the mean of ``peak_displacements_m``
    [m] (the suite's ARI peaks, of the governing property case: what ``suite_source`` says).
    A guide to the scaling band (docs/records.md, "Choosing the band")."""
    bearing = design.model()
    out = []
    candidates = [("harmonic check peak displacement", design.peak_displacement_m)]
    if peak_displacements_m:
        candidates.append((suite_source, float(np.mean(peak_displacements_m))))
    for source, D in candidates:
        if D is not None and D > 0:
            out.append({"from": source, "design_displacement_m": D, "T_s": secant_period(bearing, D)})
    return out


def check_scaling_choice(scale_pga: float | None, target) -> None:
    """``--scale-pga`` and target-spectrum scaling exclude each other (the second would undo
    the first)."""
    if scale_pga is not None and target is not None:
        raise InputError("--scale-pga and target-spectrum scaling (--target-spectrum, "
                         "--design-spectrum) exclude each other: choose one")
