"""Every key of a design file is honoured or refused.

- Unknown keys are errors, with the closest known key as a suggestion.
- One key is the single source of each quantity: the ``bearing`` block holds the bearing
  (friction in its first present form of ``F_D_total_N``, ``F_D_N``, ``mu_star``); the
  top-level summary values, the peaks and ``hardware.inertance_kg`` are copies of it or of
  ``harmonic_check``. A copy or a second friction form that no longer matches its source is
  refused, naming both keys; nothing is recomputed silently.
- The blocks that record the sizing run describe the file as srbdesign wrote it: when the file
  was edited since (its content hash no longer matches), they move under
  ``sizing_before_changes`` with a note, as they do when options override a design.
"""

from __future__ import annotations

import math
from dataclasses import MISSING, fields
from typing import Any

from srbdesign.core.checks import RestoringForceCheck, flywheel_mass, gear_ratio, gear_ratio_of
from srbdesign.core.models import friction_forms, make_bearing
from srbdesign.design.check_table import (
    CHECK_ROW_KEYS,
    CHECK_ROW_REQUIRED,
    GOVERNING_KEYS,
    SIZING_CHECK_KEYS,
    CaseResult,
)
from srbdesign.design.results import FILE_KEYS, SUMMARY_KEYS, BetaSearch, BetaTrial, Eq10Result, HarmonicCheck
from srbdesign.errors import SrbdesignError, closest_key
from srbdesign.options import DESIGN_CHECK_KEYS, OPTIONS, Y_LAYER_OPTIONS
from srbdesign.units import G


def _names(cls: type) -> tuple[str, ...]:
    return tuple(f.name for f in fields(cls))


def _required(cls: type) -> int:
    """How many fields of ``cls`` have no default (they come first in a dataclass)."""
    return sum(f.default is MISSING and f.default_factory is MISSING for f in fields(cls))


#: blocks of a sized design that describe the sizing run, not the bearing as it now is (the
#: eq (19) hardware is that of the sized inertance)
SIZING_BLOCKS = ("eq10", "harmonic_check", "beta_search", "peak_acceleration_g", "peak_displacement_m",
                 "hardware", *SIZING_CHECK_KEYS, "vertical_factor")
#: every top-level key of a design document (``Design.to_dict`` and the file's own keys)
TOP_KEYS = (*FILE_KEYS, *SUMMARY_KEYS,
            "peak_acceleration_g", "peak_displacement_m", "target_g", "pga_g", "inputs", "bearing",
            "eq10", "harmonic_check", "beta_search", "hardware", "warnings",
            "sizing_before_changes", "verification", *SIZING_CHECK_KEYS, *DESIGN_CHECK_KEYS,
            "vertical_factor")
#: the keys of the blocks that record the sizing run: the fields of their dataclasses, and the
#: derived values their ``to_dict`` writes too (the ground velocity of eq 16; the run count,
#: written before the trace)
BLOCK_KEYS = {
    "eq10": _names(Eq10Result),
    "harmonic_check": (*_names(HarmonicCheck), "ground_velocity_mps"),
    "beta_search": (*(n for n in _names(BetaSearch) if n != "trace"), "runs", "trace"),
    "beta_search.trace[]": _names(BetaTrial),
}
#: keys of those blocks that may be missing: the fields with a default, and the derived ground
#: velocity (files written before it was reported)
OPTIONAL_BLOCK_KEYS = (*(f.name for cls in (Eq10Result, HarmonicCheck, BetaSearch, BetaTrial)
                         for f in fields(cls)[_required(cls):]), "ground_velocity_mps")
#: the keys of the design-check blocks (ASCE 7-16 Chapter 17), ``(keys, how many of the first are
#: required)``: the fields of their dataclasses (``restoring_force``: the core's check,
#: ``cases[]``: each case), the keys of ``governing`` and of a ``design_checks[]`` row
CHECK_BLOCK_KEYS: dict[str, tuple[tuple[str, ...], int]] = {
    "restoring_force": (_names(RestoringForceCheck), len(fields(RestoringForceCheck))),
    "governing": (GOVERNING_KEYS, 2),
    "cases[]": (_names(CaseResult), _required(CaseResult)),
    "design_checks[]": (CHECK_ROW_KEYS, CHECK_ROW_REQUIRED),
}
#: keys of the other blocks srbdesign writes (``None``: any sub-keys; all optional)
OPEN_BLOCK_KEYS = {
    "inputs": ("given", "defaults_used"),
    "hardware": ("inertance_kg", "equation", "gear_radii_m", "gamma_m", "flywheel_mass_kg",
                 "flywheel_mass_given_kg", "gamma_m_needed"),
    "hardware.gear_radii_m": ("r_gw", "r_rp", "r_fp", "r_fw"),
    "verification": ("passed", "criterion", "suite_value_g", "limit_g", "target_g", "tolerance",
                     "records", "adjusted_beta", "angles_deg", "bearing_y"),
    "verification.bearing_y": Y_LAYER_OPTIONS,
    "sizing_before_changes": ("note", *SIZING_BLOCKS),
    # size --vertical-factor: the design under gravity g (1 + f) (design/sizing.py VerticalSizing)
    "vertical_factor": ("factor", "gravity_factor", "basis", "friction_model", "bearing", "constant_acceleration_g",
                        "nominal_constant_acceleration_g", "design_beta", "harmonic_peak_acceleration_g",
                        "harmonic_peak_displacement_m", "meets_target_at_design_beta", "beta_max", "beta_min",
                        "reason", "warnings"),
    "vertical_factor.bearing": ("theta_u_deg", "theta_l_deg", "F_D_N", "mu_star", "arc_radius_m", "arc_range_m"),
}
#: option names a sizing run records under ``inputs.given`` / ``inputs.defaults_used``
INPUT_KEYS = (*OPTIONS, "gear_radii", "samples_per_cycle")
FRICTION_KEYS = ("F_D_total_N", "F_D_N", "mu_star")
#: Each friction key -> its form in :func:`srbdesign.core.models.friction_forms`
FRICTION_FORMS = {"F_D_total_N": "total", "F_D_N": "per_bearing", "mu_star": "mu_star"}
#: relative tolerance of a copy: srbdesign writes floats exactly (repr), so only an edit differs
REL_TOL = 1e-9


def unknown(path: str, key: Any, known: tuple[str, ...] | list[str]) -> str:
    """``path.key: unknown key (did you mean ...?)``."""
    where = f"{path}.{key}" if path else str(key)
    close = closest_key(key, known)
    hint = f"did you mean '{close}'?" if close else "expected one of " + ", ".join(known)
    return f"{where}: unknown key ({hint})"


def key_problems(doc: dict, bearing_keys: tuple[str, ...]) -> list[str]:
    """Unknown and missing keys of the document and of its sizing blocks."""
    problems = [unknown("", k, TOP_KEYS) for k in doc if k not in TOP_KEYS]
    b = doc.get("bearing")
    if isinstance(b, dict):
        problems += [unknown("bearing", k, bearing_keys) for k in b if k not in bearing_keys]
    for name, keys in OPEN_BLOCK_KEYS.items():
        block = _block(doc, name)
        if isinstance(block, dict):
            problems += [unknown(name, k, keys) for k in block if k not in keys]
    inputs = doc.get("inputs")
    for part in ("given", "defaults_used"):
        block = inputs.get(part) if isinstance(inputs, dict) else None
        if isinstance(block, dict):
            problems += [unknown(f"inputs.{part}", k, INPUT_KEYS) for k in block if k not in INPUT_KEYS]
    for name, keys in BLOCK_KEYS.items():
        if name.endswith("[]"):
            block = doc.get("beta_search")
            items = block.get("trace") if isinstance(block, dict) else None
            blocks = [(f"beta_search.trace[{i}]", t) for i, t in enumerate(items or [])]
        else:
            blocks = [(name, doc.get(name))] if name in doc else []
        required = tuple(k for k in keys if k not in OPTIONAL_BLOCK_KEYS)
        for path, block in blocks:
            problems += _mapping_problems(path, block, keys, required)
    return problems + check_block_problems(doc)


def _mapping_problems(path: str, block: Any, keys: tuple[str, ...], required: tuple[str, ...]) -> list[str]:
    """A block srbdesign writes: a mapping with only ``keys``, ``required`` among them."""
    if not isinstance(block, dict):
        return [f"{path}: expected a mapping (as `srbdesign size` writes it)"]
    return [unknown(path, k, keys) for k in block if k not in keys] + [
        f"{path}.{k}: missing (the block `srbdesign size` writes has it)" for k in required if k not in block]


def check_block_problems(doc: dict) -> list[str]:
    """Unknown and missing inner keys of the design-check blocks (:data:`CHECK_BLOCK_KEYS`),
    and a ``beta_interval`` that is not ``[beta_min or null, beta_max]``."""
    problems = []
    for name, (keys, required) in CHECK_BLOCK_KEYS.items():
        key = name.removesuffix("[]")
        if key not in doc:
            continue
        if name.endswith("[]"):
            if not isinstance(doc[key], list):
                problems.append(f"{key}: expected a list of mappings (as `srbdesign size` writes it)")
                continue
            blocks = [(f"{key}[{i}]", item) for i, item in enumerate(doc[key])]
        else:
            blocks = [(key, doc[key])]
        for path, block in blocks:
            problems += _mapping_problems(path, block, keys, keys[:required])
    bi = doc.get("beta_interval", [None, 0.0])
    if not (isinstance(bi, list) and len(bi) == 2 and all(
            v is None or (isinstance(v, (int, float)) and not isinstance(v, bool)) for v in bi) and bi[1] is not None):
        problems.append(f"beta_interval: got {bi!r}, expected [beta_min (or null), beta_max]")
    return problems


def _block(doc: dict, path: str) -> Any:
    block: Any = doc
    for k in path.split("."):
        block = block.get(k) if isinstance(block, dict) else None
    return block


def _differs(a: Any, b: Any) -> bool:
    if isinstance(a, bool) or isinstance(b, bool) or not isinstance(a, (int, float)) \
            or not isinstance(b, (int, float)):
        return a != b
    return not math.isclose(a, b, rel_tol=REL_TOL, abs_tol=1e-12)


def _disagree(key: str, value: Any, source: str, expected: Any) -> str:
    return (f"{key}: {value!r} disagrees with {source} = {expected!r}, its source; edit the "
            f"source and delete {key} (or make them agree): a copy is never recomputed silently")


def copy_problems(doc: dict) -> list[str]:
    """Copies and second friction forms that no longer match their source (the bearing block
    has been checked value by value before)."""
    b = doc["bearing"]
    srbs = b.get("srbs", 1)
    given = [k for k in FRICTION_KEYS if b.get(k) is not None]
    problems: list[str] = []
    if given:
        src = given[0]
        friction = friction_forms(b["mass_kg"], srbs, **{FRICTION_FORMS[src]: b[src]})
        derived = {"F_D_total_N": friction.total, "F_D_N": friction.per_bearing, "mu_star": friction.mu_star}
        how = {"F_D_total_N": "", "F_D_N": f" with bearing.srbs = {srbs}",
               "mu_star": f" with bearing.mass_kg = {b['mass_kg']!r} and g = {G}"}
        for k in given[1:]:
            if _differs(b[k], derived[k]):
                problems.append(
                    f"bearing.{k}: {b[k]!r} disagrees with bearing.{src} = {b[src]!r}, which gives "
                    f"{k} = {derived[k]!r}{how[src] or how[k]}; give the friction once (delete the "
                    "other forms) or make them agree: a second form is never recomputed silently")
    if problems:
        return problems
    model = make_bearing(m=b["mass_kg"], theta_u_deg=b["theta_u_deg"], theta_l_deg=b["theta_l_deg"],
                         F_D=None if not given else derived["F_D_total_N"],
                         R=b.get("arc_radius_m"), d=b.get("arc_range_m"),
                         R_m=b["roller_mass_ratio"], beta=b["beta"],
                         friction_model=b.get("friction_model") or "constant")
    fsrc = f"bearing.{given[0]}" if given else "bearing (no friction: mu* = 0)"
    friction = friction_forms(model.m, srbs, total=model.F_D)  # the summary copies, from the model
    sources = {
        "theta_u_deg": ("bearing.theta_u_deg", b["theta_u_deg"]),
        "theta_l_deg": ("bearing.theta_l_deg", b["theta_l_deg"]),
        "beta": ("bearing.beta", b["beta"]),
        "mu_star": (fsrc, friction.mu_star), "F_D_N": (fsrc, friction.per_bearing),
        "F_D_total_N": (fsrc, friction.total),
        "constant_acceleration_g": ("eq (10) of bearing.theta_l_deg, theta_u_deg and friction",
                                    model.constant_acceleration / G),
        "inertance_kg": ("bearing.beta x bearing.mass_kg", model.inertance),
    }
    for k, (src, val) in sources.items():
        if k in doc and _differs(doc[k], val):
            problems.append(_disagree(k, doc[k], src, val))
    problems += _hardware_problems(doc.get("hardware"), model.inertance)
    hc = doc.get("harmonic_check")
    for k in ("peak_acceleration_g", "peak_displacement_m"):
        if k in doc and isinstance(hc, dict) and _differs(doc[k], hc.get(k)):
            problems.append(_disagree(k, doc[k], f"harmonic_check.{k}", hc.get(k)))
    return problems


def _hardware_problems(hw: Any, inertance: float) -> list[str]:
    """Eq (19) values of the ``hardware`` block against the design's inertance b = beta m."""
    if not isinstance(hw, dict):
        return []
    out = []
    if "inertance_kg" in hw and _differs(hw["inertance_kg"], inertance):
        out.append(_disagree("hardware.inertance_kg", hw["inertance_kg"],
                             "bearing.beta x bearing.mass_kg", inertance))
    try:
        if "gear_radii_m" in hw:
            gamma = gear_ratio_of(*(float(hw["gear_radii_m"][k]) for k in ("r_gw", "r_rp", "r_fp", "r_fw")))
            if _differs(hw.get("gamma_m"), gamma):
                out.append(_disagree("hardware.gamma_m", hw.get("gamma_m"), "hardware.gear_radii_m", gamma))
            elif _differs(hw.get("flywheel_mass_kg"), flywheel_mass(inertance, gamma)):
                out.append(_disagree("hardware.flywheel_mass_kg", hw.get("flywheel_mass_kg"),
                                     "eq (19) of hardware.gear_radii_m and the inertance",
                                     flywheel_mass(inertance, gamma)))
        if "flywheel_mass_given_kg" in hw:
            need = gear_ratio(inertance, float(hw["flywheel_mass_given_kg"]))
            if _differs(hw.get("gamma_m_needed"), need):
                out.append(_disagree("hardware.gamma_m_needed", hw.get("gamma_m_needed"),
                                     "eq (19) of hardware.flywheel_mass_given_kg and the inertance", need))
    except (TypeError, ValueError, KeyError, ZeroDivisionError, SrbdesignError) as exc:
        out.append(f"hardware: {exc} (expected the eq (19) block `srbdesign size` writes)")
    return out


def hardware_block(inertance: float, gear_radii: tuple[float, float, float, float] | None = None,
                   flywheel_mass_given: float | None = None) -> dict:
    """The ``hardware`` block, eq (19) ``b = beta m = (1/2) m_I gamma_m^2``: inertance [kg], and
    for given gear radii [m] their ratio and flywheel mass [kg], for a given flywheel mass [kg]
    the gear ratio it needs."""
    hardware: dict[str, Any] = {"inertance_kg": inertance, "equation": "b = beta m = (1/2) m_I gamma_m^2 (eq 19)"}
    if gear_radii is not None:
        r_gw, r_rp, r_fp, r_fw = gear_radii
        gamma = gear_ratio_of(r_gw, r_rp, r_fp, r_fw)
        hardware.update({"gear_radii_m": {"r_gw": r_gw, "r_rp": r_rp, "r_fp": r_fp, "r_fw": r_fw},
                         "gamma_m": gamma, "flywheel_mass_kg": flywheel_mass(inertance, gamma)})
    if flywheel_mass_given is not None:
        hardware.update({"flywheel_mass_given_kg": flywheel_mass_given,
                         "gamma_m_needed": gear_ratio(inertance, flywheel_mass_given)})
    return hardware


def set_aside_sizing(doc: dict, note: str) -> dict:
    """``doc`` with its sizing blocks moved under ``sizing_before_changes`` (with ``note``).

    The user's hardware inputs (gear radii, a given flywheel mass) are inputs, not sizing
    results: a new ``hardware`` block keeps them, with eq (19) for the bearing's inertance now."""
    old = {k: doc[k] for k in SIZING_BLOCKS if k in doc}
    if not old:
        return doc
    out = {k: v for k, v in doc.items() if k not in old and k != "sizing_before_changes"}
    out["sizing_before_changes"] = {"note": note, **old}
    hw, b = old.get("hardware"), doc.get("bearing") or {}
    radii = hw.get("gear_radii_m") if isinstance(hw, dict) else None
    given = hw.get("flywheel_mass_given_kg") if isinstance(hw, dict) else None
    if (radii is not None or given is not None) and None not in (b.get("beta"), b.get("mass_kg")):
        gears = None if radii is None else tuple(radii[k] for k in ("r_gw", "r_rp", "r_fp", "r_fw"))
        out["hardware"] = hardware_block(b["beta"] * b["mass_kg"], gears, given)
    return out
