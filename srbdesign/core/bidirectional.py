"""Two horizontal components: decoupled x and y layers, orientation, resultant peaks.

An SRB isolation system has one roller layer along each principal horizontal direction
(Section 1 of the paper). The layers are decoupled: the x layer carries the protected mass along
x with the ground's x component as its base motion, the y layer likewise along y, each the
one-dimensional model of eqs (20)-(22) (:func:`srbdesign.core.integrator.simulate`) with its own
bearing. The pair of records is turned into the bearing axes by an angle ``theta`` (radians; 0:
the first component along x)::

    x_g,x'' =  a_1 cos(theta) + a_2 sin(theta)
    x_g,y'' = -a_1 sin(theta) + a_2 cos(theta)

(multiples of 90 deg use the exact 0 and +-1, so that 90 deg is exactly a swap of the layers).
The resultant peaks over time (:mod:`srbdesign.core.resultant`) are compared between the ARI-SRB
and its IRM-SRB baseline (the same layers with beta = 0) by eqs (23), (24).
"""

from __future__ import annotations

import dataclasses
import math
from collections.abc import Iterable
from dataclasses import dataclass, field

import numpy as np
from numpy.typing import ArrayLike

from srbdesign.core.excitation import SampledExcitation
from srbdesign.core.integrator import Response, simulate
from srbdesign.core.models import Bearing
from srbdesign.core.resultant import ResultantHistory, ResultantPeaks, resultant_history, resultant_peaks
from srbdesign.errors import ParameterError, require_number
from srbdesign.units import G
from srbdesign.value_checks import MAX_ANGLES, MAX_ANGLES_WHY, angle_count

_EMPTY = np.empty(0)
_EMPTY.setflags(write=False)


@dataclass(frozen=True, eq=False)
class PairExcitation:
    """Two horizontal ground-acceleration components on one time base.

    Attributes
    ----------
    dt : time step [s] (shared)
    accel_1, accel_2 : the two components [m/s^2], of equal length (read-only arrays)
    names : labels of the two components
    notes : what was done to make them a pair (zero padding)
    vertical : the vertical ground acceleration z_g'' [m/s^2] (up positive) on the same samples,
        which both layers feel (the same g_eff), or None
    """

    dt: float
    accel_1: np.ndarray
    accel_2: np.ndarray
    names: tuple[str, str] = ("1", "2")
    notes: tuple[str, ...] = field(default=())
    vertical: np.ndarray | None = None

    @property
    def npts(self) -> int:
        """Samples per component."""
        return int(self.accel_1.size)


def make_pair(dt_1: float, accel_1: ArrayLike, dt_2: float, accel_2: ArrayLike,
              names: tuple[str, str] = ("1", "2")) -> PairExcitation:
    """Pair two components [m/s^2] sampled at ``dt_1``, ``dt_2`` [s].

    The shorter component is padded with zeros to the length of the longer one (ground at
    rest after its record ends), with a note. Different time steps are an error naming both.

    Raises
    ------
    ParameterError : different time steps, or a component that is not a 1-d array of samples.
    """
    if dt_1 != dt_2:
        raise ParameterError(f"dt of {names[0]} and {names[1]}", (dt_1, dt_2),
                             "the same time step for both components of a pair [s] "
                             f"({names[0]}: {dt_1:g} s, {names[1]}: {dt_2:g} s)")
    comps = []
    for name, acc in zip(names, (accel_1, accel_2)):
        a = np.array(acc, dtype=float)
        if a.ndim != 1 or a.size < 2:
            raise ParameterError(f"record {name}", f"{a.size} samples", "at least 2 acceleration samples")
        comps.append(a)
    n = max(a.size for a in comps)
    notes = []
    for i, a in enumerate(comps):
        if a.size < n:
            notes.append(f"{names[i]} has {a.size} samples, {names[1 - i]} has {n}: "
                         f"{names[i]} padded with {n - a.size} zeros to {n} samples")
            comps[i] = np.concatenate([a, np.zeros(n - a.size)])
    for a in comps:
        a.setflags(write=False)
    return PairExcitation(float(dt_1), comps[0], comps[1], (str(names[0]), str(names[1])), tuple(notes))


def _cos_sin(angle: float) -> tuple[float, float]:
    """``cos, sin`` of ``angle`` [rad], exactly 0 and +-1 at multiples of pi/2."""
    quarter = round(angle / (0.5 * math.pi))
    if abs(angle - quarter * 0.5 * math.pi) <= 4e-16 * max(1.0, abs(angle)):
        return ((1.0, 0.0), (0.0, 1.0), (-1.0, 0.0), (0.0, -1.0))[quarter % 4]
    return math.cos(angle), math.sin(angle)


#: Largest orientation accepted [rad]: one turn either way holds every orientation (the
#: ``angle`` option's [-360, 360] deg); NaN or 1e300 rad is no orientation at all
MAX_ANGLE_RAD = 2.0 * math.pi


def check_angle(angle: float, name: str = "angle") -> float:
    """``angle`` [rad] as a float within one turn either way; else a ParameterError."""
    a = require_number(f"{name} [rad]", angle, "rad", positive=False)
    if abs(a) > MAX_ANGLE_RAD * (1.0 + 1e-12):
        raise ParameterError(f"{name} [rad]", angle, "an orientation within one turn, |angle| <= 2 pi rad")
    return a


def rotate(pair: PairExcitation, angle: float) -> tuple[SampledExcitation, SampledExcitation]:
    """The pair in the bearing axes: ``(x, y)`` ground accelerations [m/s^2] for ``angle`` [rad]."""
    c, s = _cos_sin(check_angle(angle))
    a1, a2 = pair.accel_1, pair.accel_2
    if (c, s) == (1.0, 0.0):
        ax, ay = a1, a2
    else:
        ax, ay = c * a1 + s * a2, c * a2 - s * a1
    # both layers carry the same mass on the same rollers: the same g_eff = g + z_g''
    return (SampledExcitation(pair.dt, ax, f"{pair.names[0]}@x", vertical=pair.vertical),
            SampledExcitation(pair.dt, ay, f"{pair.names[1]}@y", vertical=pair.vertical))


@dataclass(frozen=True)
class PairResponse:
    """Response of the two layers to one orientation of a pair.

    Attributes
    ----------
    angle : orientation [rad] (first component from the x axis towards y)
    x, y : the layers' 1-D responses (histories only where kept)
    resultant : resultant peaks over time [m/s^2], [m]
    history : both layers on their common time base (where kept; for orbit figures)
    """

    angle: float
    x: Response
    y: Response
    resultant: ResultantPeaks
    history: ResultantHistory | None = None

    @property
    def angle_deg(self) -> float:
        """Orientation [deg]."""
        return math.degrees(self.angle)

    @property
    def peak_resultant_acceleration_g(self) -> float:
        """``max_t sqrt(a_x^2 + a_y^2)`` [g]."""
        return self.resultant.acceleration / G

    @property
    def peak_resultant_displacement_m(self) -> float:
        """``max_t sqrt(x_x^2 + x_y^2)`` [m]."""
        return self.resultant.displacement


def _drop_history(resp: Response) -> Response:
    return dataclasses.replace(resp, t=_EMPTY, x=_EMPTY, v=_EMPTY, a_abs=_EMPTY)


def simulate_pair(bearing_x: Bearing, pair: PairExcitation, angle: float = 0.0, *,
                  bearing_y: Bearing | None = None, keep_history: bool = False) -> PairResponse:
    """Both layers under ``pair`` turned by ``angle`` [rad], and the resultant peaks.

    Parameters
    ----------
    bearing_x : the x layer; bearing_y : the y layer (default: the same as x)
    pair : the two components (:func:`make_pair`)
    keep_history : keep the layers' histories and the common-time-base history (for figures);
        else only their peaks and events
    """
    by = bearing_x if bearing_y is None else bearing_y
    ex, ey = rotate(pair, angle)
    rx, ry = simulate(bearing_x, ex), simulate(by, ey)
    peaks = resultant_peaks(rx, ex.samples(), ry, ey.samples())
    if keep_history:
        return PairResponse(float(angle), rx, ry, peaks,
                            resultant_history(rx, ex.samples(), ry, ey.samples()))
    return PairResponse(float(angle), _drop_history(rx), _drop_history(ry), peaks)


def _ratio_pct(num: float, den: float, sign: float) -> float | None:
    # eq (23) with sign +1: (A_ARI / A_IRM - 1) x 100; eq (24) with sign -1: (1 - D_ARI / D_IRM) x 100
    return sign * (num / den - 1.0) * 100.0 if den > 0 else None


@dataclass(frozen=True)
class PairCheck:
    """ARI-SRB and its IRM-SRB baseline (beta = 0 on both layers) at one orientation."""

    ari: PairResponse
    irm: PairResponse

    @property
    def angle(self) -> float:
        """Orientation [rad]."""
        return self.ari.angle

    @property
    def R_a_pct(self) -> float | None:
        """Eq (23) on the resultant peak accelerations [%] (None when the IRM peak is zero)."""
        return _ratio_pct(self.ari.resultant.acceleration, self.irm.resultant.acceleration, 1.0)

    @property
    def R_d_pct(self) -> float | None:
        """Eq (24) on the resultant peak displacements [%] (None when the IRM bearing never moved)."""
        return _ratio_pct(self.ari.resultant.displacement, self.irm.resultant.displacement, -1.0)


def check_pair(bearing_x: Bearing, pair: PairExcitation, angle: float = 0.0, *,
               bearing_y: Bearing | None = None, keep_history: bool = False) -> PairCheck:
    """The ARI-SRB layers and their IRM-SRB baseline (each layer with beta = 0) at ``angle`` [rad]."""
    by = bearing_x if bearing_y is None else bearing_y
    ari = simulate_pair(bearing_x, pair, angle, bearing_y=by, keep_history=keep_history)
    irm = simulate_pair(bearing_x.with_beta(0.0), pair, angle, bearing_y=by.with_beta(0.0),
                        keep_history=keep_history)
    return PairCheck(ari, irm)


def angle_grid(start: float, stop: float, step: float) -> tuple[float, ...]:
    """Angles ``start, start + step, ...`` below ``stop`` (``stop`` excluded: 180 deg is 0 deg
    turned), in the unit given ([rad] inside core; the edges call it with [deg]).

    Raises
    ------
    ParameterError : a step that is not positive, ``stop <= start``, or more than
        :data:`srbdesign.options.MAX_ANGLES` angles (counted before the grid is built).
    """
    for name, val in (("start", start), ("stop", stop), ("step", step)):
        if not (isinstance(val, (int, float)) and math.isfinite(val)):
            raise ParameterError(f"angles.{name}", val, "a finite angle")
    if step <= 0:
        raise ParameterError("angles.step", step, "a positive step")
    if stop <= start:
        raise ParameterError("angles.stop", stop, f"an angle above start = {start!r}")
    n = angle_count(start, stop, step)
    if n > MAX_ANGLES:
        raise ParameterError("angles", (start, stop, step), f"at most {MAX_ANGLES} angles (this gives "
                             f"{n:.4g}); {MAX_ANGLES_WHY}")
    return tuple(start + i * step for i in range(int(n)))


@dataclass(frozen=True)
class AngleSweep:
    """ARI and IRM at every orientation of a sweep; the worst is the largest ARI resultant acceleration.

    Attributes
    ----------
    cases : one :class:`PairCheck` per angle, in the order given
    worst_index : index of the worst case (the first of equal ones)
    """

    cases: tuple[PairCheck, ...]
    worst_index: int

    @property
    def worst(self) -> PairCheck:
        """The governing orientation (pass rule on the resultant peak acceleration)."""
        return self.cases[self.worst_index]


def sweep_angles(bearing_x: Bearing, pair: PairExcitation, angles: Iterable[float], *,
                 bearing_y: Bearing | None = None) -> AngleSweep:
    """:func:`check_pair` at every angle [rad] of ``angles`` (at least one); histories are not kept."""
    if isinstance(angles, str) or not hasattr(angles, "__iter__"):
        raise ParameterError("angles", angles, "a list of orientations [rad]")
    angles = tuple(check_angle(a, "angles") for a in angles)
    if not angles:
        raise ParameterError("angles", "[]", "at least one angle")
    cases = tuple(check_pair(bearing_x, pair, a, bearing_y=bearing_y) for a in angles)
    peaks = [c.ari.resultant.acceleration for c in cases]
    return AngleSweep(cases, int(np.argmax(peaks)))
