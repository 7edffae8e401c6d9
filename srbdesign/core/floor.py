"""Floor motions: the absolute acceleration at a floor of a linear building under a ground record.

Pure numerics in SI. Each building mode i is a linear oscillator (period T_i [s], damping ratio
zeta_i [-]) driven by the ground acceleration a_g; its relative acceleration is x_i''. The floor's
absolute acceleration is

    a_f(t) = a_g(t) + sum_i G_i x_i''(t),

G_i [-] the participation factor times the mode shape at the floor. One mode with G = 1 gives the
oscillator's absolute acceleration x'' + a_g. Every x_i'' is the exact piecewise-linear
(Nigam-Jennings) solution of :mod:`srbdesign.core.spectrum` on the record's own time step, so the
floor history has the record's samples and its peak for one mode with G = 1 is that spectrum's
absolute-acceleration ordinate ``sa`` at (T, zeta).
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

from srbdesign.core.spectrum import sdof_absolute_acceleration
from srbdesign.errors import ParameterError
from srbdesign.options import FLOOR_PERIOD_EXPECTED, FLOOR_PERIOD_LIMITS_S

#: largest |G| [-]: participation factor times mode shape is about 1-1.6 at the roof of real
#: buildings (first mode), so 10 is beyond any building yet far from an overflowing floor motion
MAX_PARTICIPATION = 10.0
PARTICIPATION_EXPECTED = (f"a factor [-] with |G| <= {MAX_PARTICIPATION:g} (participation factor times mode "
                          "shape is about 1-1.6 at the roof of real buildings)")


@dataclass(frozen=True)
class Mode:
    """One building mode: period [s] > 0, damping ratio [-] in [0, 1), participation G [-] with
    ``|G| <=`` :data:`MAX_PARTICIPATION`."""

    period: float
    damping: float
    participation: float = 1.0

    def __post_init__(self) -> None:
        if not (isinstance(self.period, (int, float)) and not isinstance(self.period, bool)
                and FLOOR_PERIOD_LIMITS_S[0] <= self.period <= FLOOR_PERIOD_LIMITS_S[1]):
            raise ParameterError("period", self.period, FLOOR_PERIOD_EXPECTED)
        if not (isinstance(self.damping, (int, float)) and not isinstance(self.damping, bool)
                and 0.0 <= self.damping < 1.0):
            raise ParameterError("damping", self.damping, "a damping ratio in [0, 1)")
        if not (isinstance(self.participation, (int, float)) and not isinstance(self.participation, bool)
                and abs(self.participation) <= MAX_PARTICIPATION):
            raise ParameterError("participation", self.participation, PARTICIPATION_EXPECTED)


@dataclass(frozen=True)
class FloorMotion:
    """A floor's absolute acceleration history [m/s^2] every ``dt`` [s] and the modes used."""

    accel_mps2: np.ndarray
    dt: float
    modes: tuple[Mode, ...]


def floor_motion(accel_mps2: np.ndarray, dt: float, modes: Sequence[Mode]) -> FloorMotion:
    """``a_g + sum_i G_i x_i''`` [m/s^2] for ground acceleration ``accel_mps2`` [m/s^2] every dt [s].

    x_i'' = (x_i'' + a_g) - a_g, the absolute acceleration of mode i's oscillator from rest
    minus the ground's (both at the record's samples).
    """
    if not modes:
        raise ParameterError("modes", list(modes), "at least one mode (period, damping, G)")
    acc = np.asarray(accel_mps2, dtype=float).reshape(-1)
    floor = acc.copy()
    for mode in modes:
        absolute = sdof_absolute_acceleration(acc, dt, float(mode.period), float(mode.damping))
        floor += mode.participation * (absolute - acc)
    return FloorMotion(accel_mps2=floor, dt=float(dt), modes=tuple(modes))
