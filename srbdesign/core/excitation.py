"""Ground accelerations fed to the integrator, as piecewise-linear samples [m/s^2].

- :class:`Harmonic`: the unilateral harmonic ramp of eq (16),
  ``x_g'' = A_0(t) sin(2 pi t / T_g)``, ``A_0 = A_g t / T_0`` for ``t <= T_0``, ``A_g`` up to ``T``
  (defaults ``T_0 = 25 T_g``, ``T = 200 T_g``, Section 2.3.1). By default (``exact=True``) the
  integrator takes the sine as it is (closed form within each regime, see
  ``_ckernel_harmonic.inc.c``) and ``samples_per_cycle`` is only the density at which histories are
  kept. With ``exact=False`` the sine is sampled at ``samples_per_cycle`` points a cycle and
  integrated as piecewise linear (the node ``t = T_0`` where the ramp ends is always a sample),
  the path records take; the tests show the two agree as the sampling is refined.
- :class:`SampledExcitation`: a record, piecewise linear between its samples (exact).
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from functools import lru_cache

import numpy as np

from srbdesign.errors import ParameterError, require_number
from srbdesign.options import MAX_ACCEL_G, PERIOD_EXPECTED, PERIOD_LIMITS_S
from srbdesign.units import G

#: Default sampling of eq (16) [samples per cycle]; see the step-convergence tests.
DEFAULT_SAMPLES_PER_CYCLE = 800
#: Largest ground acceleration accepted [m/s^2] (20 g): beyond any recorded motion, and far
#: inside the range where the closed-form steps stay finite.
MAX_ACCEL = MAX_ACCEL_G * G


@dataclass(frozen=True)
class Harmonic:
    """Eq (16) harmonic excitation.

    Attributes
    ----------
    A_g : target acceleration amplitude [m/s^2]
    T_g : period [s]
    T_0 : ramp duration [s] (default ``25 T_g``)
    T : total duration [s] (default ``200 T_g``)
    samples_per_cycle : history density [points a cycle]; with ``exact=False`` also the sampling
        of the sine for the piecewise-linear integrator
    exact : integrate the sine exactly (default) rather than its piecewise-linear samples
    """

    A_g: float
    T_g: float
    T_0: float | None = None
    T: float | None = None
    samples_per_cycle: int = DEFAULT_SAMPLES_PER_CYCLE
    exact: bool = True

    def __post_init__(self) -> None:
        require_number("amplitude A_g", self.A_g, "m/s^2")
        if self.A_g > MAX_ACCEL:
            raise ParameterError("amplitude A_g", self.A_g, f"at most {MAX_ACCEL:g} m/s^2 (20 g)")
        # the period the run takes 200 cycles of: 1e6 s would never end (the size of its
        # sub-steps is bound by the arc-range frequency), 1e-9 s is no ground motion
        T_g = require_number("period T_g", self.T_g, "s")
        if not PERIOD_LIMITS_S[0] <= T_g <= PERIOD_LIMITS_S[1]:
            raise ParameterError("period T_g", self.T_g, PERIOD_EXPECTED)
        if self.T_0 is not None:
            require_number("ramp time T_0", self.T_0, "s", allow_zero=True)
        if self.T is not None:
            require_number("duration T", self.T, "s")
        spc = self.samples_per_cycle
        if isinstance(spc, bool) or not isinstance(spc, (int, np.integer)) or spc < 8:
            raise ParameterError("samples_per_cycle", spc, "a whole number of samples a cycle, at least 8")
        if not isinstance(self.exact, (bool, np.bool_)):
            raise ParameterError("exact", self.exact, "true or false")

    @property
    def ramp_time(self) -> float:
        """``T_0`` [s]."""
        return 25.0 * self.T_g if self.T_0 is None else float(self.T_0)

    @property
    def duration(self) -> float:
        """``T`` [s]."""
        return 200.0 * self.T_g if self.T is None else float(self.T)

    def accel(self, t: np.ndarray) -> np.ndarray:
        """Exact eq (16) ground acceleration [m/s^2] at times ``t`` [s]."""
        t = np.asarray(t, dtype=float)
        T0 = self.ramp_time
        amp = self.A_g * (np.minimum(t / T0, 1.0) if T0 > 0 else np.ones_like(t))
        ag: np.ndarray = amp * np.sin(2.0 * math.pi * t / self.T_g)
        return ag

    def samples(self) -> tuple[np.ndarray, np.ndarray]:
        """Sample times [s] and accelerations [m/s^2] for the integrator (cached, read-only)."""
        return _harmonic_samples(self)

    def knots(self) -> tuple[np.ndarray, np.ndarray]:
        """The times every sub-step of the exact path ends at [s] and eq (16) there [m/s^2]:
        the start, the ramp end ``T_0`` (where ``A_0`` has a kink) and the end. In between the
        kernel takes sub-steps of at most :meth:`max_substep` from the start or the last event;
        histories are kept on the grid :meth:`samples` (evaluated inside the sub-steps)."""
        return _harmonic_knots(self)

    def max_substep(self, w: float) -> float:
        """Longest sub-step of the exact path [s] (``w`` the arc-range frequency [rad/s]):
        :func:`harmonic_substep`."""
        return harmonic_substep(self.T_g, w)

    def _make_samples(self) -> tuple[np.ndarray, np.ndarray]:
        h = self.T_g / int(self.samples_per_cycle)
        n = max(1, int(math.ceil(self.duration / h - 1e-9)))
        t = np.arange(n + 1, dtype=float) * h
        t[-1] = self.duration
        T0 = self.ramp_time
        if 0.0 < T0 < self.duration:
            j = int(round(T0 / h))
            if abs(t[j] - T0) <= 1e-9 * h:
                t[j] = T0
            else:
                t = np.insert(t, np.searchsorted(t, T0), T0)
        a = self.accel(t)
        t.setflags(write=False)
        a.setflags(write=False)
        return t, a


@lru_cache(maxsize=8)
def _harmonic_samples(h: Harmonic) -> tuple[np.ndarray, np.ndarray]:
    # the beta search runs one excitation many times: sample the sine once
    return h._make_samples()


def harmonic_substep(T_g: float, w: float) -> float:
    """Longest sub-step [s] of the exact eq (16) path for period ``T_g`` [s] and arc-range
    frequency ``w`` [rad/s]: ``T_g / n`` with ``n = max(8, ceil(max(2 pi, w T_g)))``, so that
    ``max(w, 2 pi / T_g) h <= 1`` (the Taylor series of ``_ckernel_harmonic.inc.c`` reach round-off
    in at most 19 terms) and at least 8 a cycle (the cost per run is lowest near there)."""
    return T_g / max(8, math.ceil(max(2.0 * math.pi, w * T_g)))


@lru_cache(maxsize=16)
def _harmonic_knots(h: Harmonic) -> tuple[np.ndarray, np.ndarray]:
    # the start, the ramp end T_0 (where the grid of samples() has it: inside the run) and the
    # end, without building that grid (a run without histories never reads it)
    T0, T = h.ramp_time, h.duration
    t = np.array([0.0, T0, T] if 0.0 < T0 < T else [0.0, T])
    a = h.accel(t)
    t.setflags(write=False)
    a.setflags(write=False)
    return t, a


@dataclass(frozen=True)
class SampledExcitation:
    """A ground-motion record: accelerations [m/s^2] at ``t_i = i dt``, linear in between.

    Attributes
    ----------
    dt : sampling interval [s]
    accel : acceleration samples [m/s^2]
    name : label for output
    vertical : vertical ground acceleration ``z_g''`` [m/s^2], up positive, at the same samples,
        or None (gravity stays ``g``)
    """

    dt: float
    accel: np.ndarray
    name: str = "record"
    vertical: np.ndarray | None = None

    def __post_init__(self) -> None:
        if not (isinstance(self.dt, (int, float)) and math.isfinite(self.dt) and self.dt > 0):
            raise ParameterError("dt (record time step)", self.dt, "a positive, finite value [s]")
        a = np.asarray(self.accel, dtype=float)
        if a.ndim != 1 or a.size < 2:
            raise ParameterError("record", f"{a.size} samples", "at least 2 acceleration samples")
        if not np.all(np.isfinite(a)):
            bad = int(np.flatnonzero(~np.isfinite(a))[0])
            raise ParameterError("record", f"sample {bad} = {a[bad]}", "finite accelerations")
        if np.abs(a).max() > MAX_ACCEL:
            bad = int(np.argmax(np.abs(a)))
            raise ParameterError("record", f"sample {bad} = {a[bad] / G:g} g",
                                 "accelerations of at most 20 g (check the units of the file)")
        object.__setattr__(self, "accel", a)
        if self.vertical is not None:
            z = np.asarray(self.vertical, dtype=float)
            if z.shape != a.shape:
                raise ParameterError("vertical record", f"{z.size} samples",
                                     f"{a.size} samples, as the horizontal record")
            if not np.all(np.isfinite(z)):
                bad = int(np.flatnonzero(~np.isfinite(z))[0])
                raise ParameterError("vertical record", f"sample {bad} = {z[bad]}", "finite accelerations")
            if np.abs(z).max() > MAX_ACCEL:
                bad = int(np.argmax(np.abs(z)))
                raise ParameterError("vertical record", f"sample {bad} = {z[bad] / G:g} g",
                                     "accelerations of at most 20 g (check the units of the file)")
            object.__setattr__(self, "vertical", z)

    @property
    def duration(self) -> float:
        """Record length ``(n - 1) dt`` [s]."""
        return (self.accel.size - 1) * self.dt

    def samples(self) -> tuple[np.ndarray, np.ndarray]:
        """Sample times [s] and accelerations [m/s^2] for the integrator."""
        return np.arange(self.accel.size, dtype=float) * self.dt, self.accel
