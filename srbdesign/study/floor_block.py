"""The ``floor:`` block of a verify job in batch configs: building modes whose floor
motion replaces every record of the job (:func:`srbdesign.design.floor_records.floor_records`)."""

from __future__ import annotations

from typing import Any, Callable

from srbdesign.options import OPTIONS

FLOOR_KEYS = {"period": OPTIONS["floor_period"].check, "damping": OPTIONS["floor_damping"].check,
              "participation": OPTIONS["floor_participation"].check, "modes": OPTIONS["modes"].check}


def floor_modes(col, path: str, block: Any, check_value: Callable):
    """The building modes of a verify job's ``floor:`` block (period, damping, participation,
    or modes "T:Z:G,..."), or None after reporting its problems to the collector ``col``
    (``check_value`` the config's value check)."""
    from srbdesign.design.floor_records import modes_from_block
    from srbdesign.errors import ParameterError

    if not isinstance(block, dict):
        col.bad(path, block, "a mapping with period [s] and damping [-] (or modes: \"T1:Z1:G1,...\")")
        return None
    good = True
    for key, value in block.items():
        if key not in FLOOR_KEYS:
            col.unknown(path, key, FLOOR_KEYS)
            good = False
        else:
            good = check_value(col, f"{path}.{key}", FLOOR_KEYS[key], value)[0] and good
    if not good:
        return None
    try:
        return modes_from_block(block, path)
    except ParameterError as err:
        col.bad(path, block, f"{err.expected} ({err.name})")
        return None
