"""The vertical component of a verified motion: its row keys and lift-off (docs/vertical.md).

Gravity acts as ``g_eff(t) = g + z_g''(t)`` (up positive) in every gravity term of the model;
the normal force on the rollers is ``N(t) = m g_eff(t)``, so ``N / (m g) = g_eff / g``. The
samples are joined linearly (as the kernel reads them), so ``g_eff`` is piecewise linear in time
and its extremes and first zero follow exactly from the samples:

- ``min_normal_force_ratio`` = min over the samples of ``g_eff / g``;
- ``lift_off``: ``g_eff <= 0`` somewhere (the rollers unload, the model no longer holds), first at
  ``t_lift_off_s``: the zero of the linear piece where ``g_eff`` first reaches 0;
- ``peak_vertical_acceleration_g``: the transmitted vertical acceleration, equal to the
  ground's (the bearing is rigid vertically: not isolated), max ``|z_g''| / g``.
"""

from __future__ import annotations

from dataclasses import dataclass, replace
from pathlib import Path
from typing import cast

import numpy as np

from srbdesign.core.checks import Residual, residual_displacement
from srbdesign.core.excitation import SampledExcitation
from srbdesign.errors import InputError
from srbdesign.io.record import Record
from srbdesign.units import G


@dataclass(frozen=True)
class VerticalMotion:
    """A motion's vertical component and what it does to the normal force (edge units).

    id : its name (``FF-7-up``); pga_g [g]; path : its file; scale_factor [-]; label : the
    component label of its file (``UP``, ``DWN``, ``V``; None where the format has none);
    peak_vertical_acceleration_g [g]; min_normal_force_ratio [-] = min ``g_eff / g``; lift_off ;
    t_lift_off_s [s] (None without lift-off).
    """

    id: str
    pga_g: float
    path: str | None
    scale_factor: float
    label: str | None
    peak_vertical_acceleration_g: float
    min_normal_force_ratio: float
    lift_off: bool
    t_lift_off_s: float | None

    def keys(self) -> dict:
        """The keys a verify row gains (``vertical`` and the four values)."""
        return {"vertical": {"id": self.id, "pga_g": self.pga_g, "path": self.path,
                             "scale_factor": self.scale_factor, "label": self.label},
                "peak_vertical_acceleration_g": self.peak_vertical_acceleration_g,
                "min_normal_force_ratio": self.min_normal_force_ratio,
                "lift_off": self.lift_off, "t_lift_off_s": self.t_lift_off_s}

    def reason(self, name: str) -> str:
        """Why the motion fails with lift-off (for the warnings)."""
        return (f"{name}: lift-off at t = {self.t_lift_off_s:.6g} s: g_eff = g + z_g'' reaches 0 (the "
                f"vertical {self.id}, min g_eff/g = {self.min_normal_force_ratio:.4g}); the rollers "
                "unload and the model no longer holds, so the record fails the pass rule")


def lift_off_time(dt: float, z: np.ndarray) -> float | None:
    """The first time [s] where ``g_eff = G + z`` [m/s^2] reaches 0, the samples ``z`` joined
    linearly (exact for the piecewise-linear ``g_eff``); None if it stays above 0."""
    geff = G + np.asarray(z, dtype=float)
    hit = np.flatnonzero(geff <= 0.0)
    if hit.size == 0:
        return None
    i = int(hit[0])
    if i == 0:
        return 0.0
    a, b = geff[i - 1], geff[i]  # a > 0 >= b: the zero of the piece between samples i-1 and i
    return (i - 1 + a / (a - b)) * dt


def vertical_motion(vertical: Record) -> VerticalMotion:
    """The row values of ``vertical`` (up positive, on the horizontal's samples)."""
    z = vertical.acceleration_mps2
    t = lift_off_time(vertical.dt_s, z)
    return VerticalMotion(
        id=vertical.name, pga_g=vertical.pga_g, path=vertical.path,
        scale_factor=float(vertical.metadata.get("scale_factor", 1.0)),
        label=vertical.metadata.get("vertical_label") or None,
        peak_vertical_acceleration_g=float(np.max(np.abs(z))) / G,
        min_normal_force_ratio=float(np.min(G + z)) / G, lift_off=t is not None, t_lift_off_s=t)


def record_with_vertical(record: Record, vertical: str | bool | None, records_dir: str | Path | None = None,
                         scale: float | None = None) -> tuple[Record, list[str]]:
    """``record`` with the vertical ``vertical`` (a file, or ``X-up``; True: the record's own
    ``X-up``) on its samples, scaled as the record or by ``scale`` [-]: ``(record, notes)``
    (``analyze record --vertical FILE``)."""
    from srbdesign.io.lookup import records_dir as directory_of
    from srbdesign.io.vertical import own_vertical, read_vertical, with_vertical

    if vertical is None or vertical is False:
        if scale is not None:
            raise InputError("--vertical-scale: applies to a vertical component (--vertical FILE); none given")
        return record, []
    directory = directory_of(records_dir)
    up, notes = own_vertical(record, directory) if vertical is True else read_vertical(str(vertical), directory)
    out, more = with_vertical(record, up, scale)
    return cast(Record, out), notes + more  # a Record in, a Record out (with_vertical keeps the kind)


def record_excitation(record: Record) -> SampledExcitation:
    """The excitation of a record [m/s^2], with its vertical component where it has one."""
    return SampledExcitation(record.dt_s, record.acceleration_mps2, record.name,
                             vertical=None if record.vertical is None else record.vertical.acceleration_mps2)


def with_vertical_row(row, vertical: Record | None, response=None):
    """``row`` (a verify row) with the keys of its motion's vertical component; lift-off fails
    it (the model no longer holds past it: never a number passed silently). Where the kernel's
    ``response`` (a run on this vertical) reports lift-off and the smallest ``g_eff / g`` (up to
    where the run ended), those are the row's; they agree with the series' (tests)."""
    if vertical is None:
        return row
    v = vertical_motion(vertical)
    if response is not None and getattr(response, "min_normal_force_ratio", None) is not None:
        v = replace(v, min_normal_force_ratio=response.min_normal_force_ratio,
                    lift_off=response.lift_off_time is not None, t_lift_off_s=response.lift_off_time)
    return replace(row, vertical=v, passed=row.passed and not v.lift_off)


def residual_after(bearing, exc: SampledExcitation, response) -> Residual:
    """Where the bearing comes to rest after ``exc`` (:func:`residual_displacement`); after a
    lift-off nothing past it is computed: not settled (the row fails on the lift-off)."""
    if getattr(response, "lift_off_time", None) is not None:
        return Residual(False, None, None, None, response.x_end, response.v_end, 0.0, 0.0)
    return residual_displacement(bearing, exc, response=response)


def with_vertical_keys(doc: dict, vertical: Record | None) -> dict:
    """An ``analyze`` document with the vertical keys (the kernel's where its summary has them)
    and, after a lift-off, a warning that the run ended there."""
    if vertical is None:
        return doc
    v = vertical_motion(vertical)
    for key, value in v.keys().items():
        doc.setdefault(key, value)
    if doc["lift_off"]:
        doc.setdefault("warnings", []).append(
            replace(v, t_lift_off_s=doc["t_lift_off_s"]).reason(vertical.name.removesuffix("-up"))
            .replace("so the record fails the pass rule", "so the run ended there"))
    return doc
