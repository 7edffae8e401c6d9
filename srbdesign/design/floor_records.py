"""Floor motions as records: equipment isolated on an upper floor sees the floor's
absolute acceleration ``a_g + sum_i G_i x_i''`` (:func:`srbdesign.core.floor.floor_motion`), not
the ground's. A floor record has the ground record's time step, acceleration in [g], and its
provenance in ``metadata`` (``derived_from`` keeps it from being taken for a catalog record).
"""

from __future__ import annotations

from typing import Any, Mapping, Sequence

import numpy as np

from srbdesign.core.excitation import MAX_ACCEL
from srbdesign.core.floor import Mode, floor_motion
from srbdesign.errors import ParameterError
from srbdesign.io.record import Record
from srbdesign.options import OPTIONS, check_option
from srbdesign.units import G

#: provenance keys copied from the ground record
_KEPT = ("earthquake", "year", "station", "component")


def mode_text(modes: Sequence[Mode]) -> str:
    """``"T:Z:G,..."`` [s, -, -], the ``--modes`` form."""
    return ",".join(f"{m.period:g}:{m.damping:g}:{m.participation:g}" for m in modes)


def parse_modes(text: str, name: str = "modes") -> tuple[Mode, ...]:
    """``"T1:Z1:G1,T2:Z2:G2"`` (period [s], damping [-], participation [-]) -> modes: the
    ``modes`` option's check, a refusal naming the option or key ``name``."""
    return tuple(Mode(*m) for m in check_option("modes", text, name))


#: the names users know the floor keys by: the options of ``records floor``
CLI_NAMES = {"period": "--period", "damping": "--damping", "participation": "participation",
             "modes": "--modes"}


def modes_from(period: float | None = None, damping: float | None = None,
               participation: float | None = None, modes: str | None = None,
               names: Mapping[str, str] = CLI_NAMES) -> tuple[Mode, ...]:
    """The modes of ``records floor`` / a batch ``floor:`` block: ``modes`` text, or one mode of
    ``period`` [s], ``damping`` [-] (default 0.05) and ``participation`` [-] (default 1);
    errors name the keys by ``names`` (the CLI's options, or a block's key paths)."""
    if modes is not None:
        if period is not None or participation is not None:
            raise ParameterError(names["modes"], modes, f"either {names['modes']} or {names['period']} "
                                 f"(with {names['damping']}), not both")
        return parse_modes(modes, names["modes"])
    if period is None:
        raise ParameterError(names["period"], None, f"a building period [s] (or {names['modes']})")
    try:
        return (Mode(period, OPTIONS["floor_damping"].default if damping is None else damping,
                     OPTIONS["floor_participation"].default if participation is None else participation),)
    except ParameterError as err:
        raise ParameterError(names[err.name], err.value, err.expected) from None


def floor_record(record: Record, modes: Sequence[Mode]) -> Record:
    """The floor motion of ``record`` under the building ``modes``, as a Record [g] named
    ``<name>-floor`` with the same dt and the provenance in metadata."""
    motion = floor_motion(record.acceleration_mps2, record.dt_s, modes)
    peak = float(np.abs(motion.accel_mps2).max())
    if not peak <= MAX_ACCEL:
        raise ParameterError(f"floor motion of {record.name} ({mode_text(modes)})", f"PGA {peak / G:.3g} g",
                             "a floor record of at most 20 g, as every record (lower the participation)")
    meta: dict[str, Any] = {k: record.metadata[k] for k in _KEPT if k in record.metadata}
    meta.update({
        "derived_from": record.name,
        "derived_from_file": record.path or "",
        "transformation": "floor motion a_g + sum_i G_i x_i'' of linear building modes "
                          "(exact piecewise-linear SDOF, srbdesign.core.floor)",
        "modes": mode_text(modes),
        "ground_pga_g": record.pga_g,
    })
    if "scale_factor" in record.metadata:
        meta["scale_factor"] = record.metadata["scale_factor"]
    return Record(name=f"{record.name}-floor", dt_s=record.dt_s, acceleration_g=motion.accel_mps2 / G,
                  path=None, metadata=meta)


def floor_records(records: Sequence[Record], modes: Sequence[Mode]) -> list[Record]:
    """:func:`floor_record` of each record."""
    return [floor_record(r, modes) for r in records]


def modes_from_block(block: Mapping[str, Any], path: str = "floor") -> tuple[Mode, ...]:
    """The modes of a batch ``floor:`` block (keys period, damping, participation, modes) at
    key path ``path`` (errors name ``path.key``)."""
    return modes_from(block.get("period"), block.get("damping"), block.get("participation"),
                      block.get("modes"), names={k: f"{path}.{k}" for k in CLI_NAMES})
