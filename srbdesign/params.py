"""Checks of option values in the edge units users write (g, deg, N, kg, m, s), shared by
batch configs (:mod:`srbdesign.batch_config`) and design files (:mod:`srbdesign.io.design`):
one table of what each bearing option must be.

A checker takes the value as read from YAML and returns it normalised, or raises
:class:`BadValue` whose text is what was expected.
"""

from __future__ import annotations

import math
from typing import Any, Callable

# --- value checks --------------------------------------------------------------------------------

INVALID = object()  #: placeholder of a value that failed its check (no follow-up "missing")


class BadValue(Exception):
    """A value that does not fit; ``str`` is what was expected."""


def _number(value: Any) -> float:
    if isinstance(value, bool) or not isinstance(value, (int, float)):
        if isinstance(value, str):
            try:
                float(value)
            except ValueError:
                pass
            else:
                raise BadValue("a number, not text (YAML reads 1.0e3 as text: write 1.0e+3)")
        raise BadValue("a number")
    v = float(value)
    if not math.isfinite(v):
        raise BadValue("a finite number")
    return v


def num(expected: str, lo: float | None = None, hi: float | None = None, lo_open: bool = False):
    """Checker of a number in [lo, hi] (``lo_open``: lo excluded)."""
    def check(value):
        try:
            v = _number(value)
        except BadValue as bad:
            raise BadValue(f"{bad} ({expected})" if str(bad) != "a number" else expected) from None
        if lo is not None and (v < lo or (lo_open and v == lo)):
            raise BadValue(expected)
        if hi is not None and v > hi:
            raise BadValue(expected)
        return v
    check.expected = expected
    return check


def integer(expected: str, lo: int):
    def check(value):
        if isinstance(value, bool) or not isinstance(value, int) or value < lo:
            raise BadValue(expected)
        return int(value)
    check.expected = expected
    return check


def choice(*options: str):
    expected = "one of " + ", ".join(options)

    def check(value):
        if not isinstance(value, str) or value.lower() not in options:
            raise BadValue(expected)
        return value.lower()
    check.expected = expected
    return check


def boolean(value):
    if not isinstance(value, bool):
        raise BadValue("true or false")
    return value


boolean.expected = "true or false"


def text(value):
    if not isinstance(value, str) or not value.strip():
        raise BadValue("a text")
    return value


text.expected = "a text"


def str_list(value):
    if isinstance(value, str):
        value = [value]
    if not isinstance(value, list) or not value or not all(isinstance(v, (str, int)) for v in value):
        raise BadValue("a record or a list of records (IDs such as FF-7, sets far-field / near-fault / all, paths, globs)")
    return [str(v) for v in value]


str_list.expected = "a list of records"


def gear_radii(value):
    if isinstance(value, str):
        value = [p.strip() for p in value.split(",")]
        try:
            value = [float(p) for p in value]
        except ValueError:
            raise BadValue("four radii r_gw, r_rp, r_fp, r_fw [m]") from None
    if not isinstance(value, list) or len(value) != 4:
        raise BadValue("four radii r_gw, r_rp, r_fp, r_fw [m]")
    out = []
    for v in value:
        try:
            x = _number(v)
        except BadValue:
            raise BadValue("four radii r_gw, r_rp, r_fp, r_fw [m]") from None
        if x <= 0:
            raise BadValue("four positive radii r_gw, r_rp, r_fp, r_fw [m]")
        out.append(x)
    return tuple(out)


gear_radii.expected = "four radii [m]"


POS_G = num("a positive acceleration [g]", 0, lo_open=True)
POS_S = num("a positive time [s]", 0, lo_open=True)
NONNEG_S = num("zero or a positive time [s]", 0)
ANGLE = num("an angle in [0, 15] deg", 0, 15)

#: What each bearing option must be (option names as on the command line, underscores).
BEARING_KEYS: dict[str, Callable] = {
    "mass": num("a positive mass [kg]", 0, lo_open=True),
    "srbs": integer("a whole number of friction bearings, at least 1", 1),
    "theta_u": ANGLE,
    "theta_l": ANGLE,
    "friction": num("zero or a positive friction force per bearing [N]", 0),
    "friction_ratio": num("zero or a positive friction ratio mu* [-]", 0),
    "arc_radius": num("a positive arc radius [m]", 0, lo_open=True),
    "arc_range": num("a positive arc range [m]", 0, lo_open=True),
    "roller_mass_ratio": num("zero or a positive roller mass ratio R_m [-]", 0),
    "beta": num("zero or a positive inertance ratio beta [-]", 0),
}

#: Keys of a design file's ``bearing`` block -> bearing options (same checks, other names).
DESIGN_BEARING_KEYS = {"mass_kg": "mass", "srbs": "srbs", "theta_u_deg": "theta_u",
                       "theta_l_deg": "theta_l", "F_D_N": "friction", "F_D_total_N": "friction",
                       "mu_star": "friction_ratio", "arc_radius_m": "arc_radius",
                       "arc_range_m": "arc_range", "roller_mass_ratio": "roller_mass_ratio",
                       "beta": "beta"}
