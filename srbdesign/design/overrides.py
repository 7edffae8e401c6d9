"""Which design a verification checks, and changes to a design after sizing: options that
override a design's values, an adjusted beta, a bearing given only by options. Every function
returns a new :class:`~srbdesign.design.results.Design`; none changes its input.

The override rules work on the design document (edge units), as a user edits a design file.
"""

from __future__ import annotations

from typing import Any, Mapping

from srbdesign.core.models import friction_forms
from srbdesign.design.design_keys import set_aside_sizing
from srbdesign.design.results import Design, resolved_spec, summary_of
from srbdesign.errors import InputError, ParameterError
from srbdesign.options import (
    BEARING_OPTIONS,
    DESIGN_CHECK_KEYS,
    DESIGN_CHECK_OPTIONS,
    SECTION33_BEARING,
    check_options,
)

#: CLI bearing options -> keys of a design file's ``bearing`` block
OVERRIDE_KEYS = {
    "mass": "mass_kg", "srbs": "srbs", "theta_u": "theta_u_deg", "theta_l": "theta_l_deg",
    "friction": "F_D_N", "friction_ratio": "mu_star", "arc_radius": "arc_radius_m",
    "arc_range": "arc_range_m", "roller_mass_ratio": "roller_mass_ratio", "beta": "beta",
    "stop": "stop_m", "stop_stiffness": "stop_stiffness_N_per_m", "stop_restitution": "stop_restitution",
    "stop_damping": "stop_damping", "stop_rating": "stop_rating_N", "friction_model": "friction_model",
    "friction_stiffness": "friction_stiffness_N_per_m",
}
#: options of ``size`` that a verification passes on when it sizes first
SIZING_OPTIONS = ("period", "ramp_time", "duration", "slope_step", "beta_max", "beta_tol")


def synced(doc: dict, note: str | None = None) -> Design:
    """The design of a document whose ``bearing`` block was edited: friction forms and R / d
    resolved, the summary values rebuilt from the bearing. With ``note`` the sizing blocks
    (which describe another bearing now) move under ``sizing_before_changes``."""
    design = Design.from_dict(doc)
    spec = resolved_spec(design.bearing)
    out = {**design.to_dict(), **summary_of(spec), "bearing": spec.to_dict()}
    return Design.from_dict(set_aside_sizing(out, note) if note else out)


def with_beta(design: Design, beta: float, note: str) -> Design:
    """``design`` with another beta (the sizing run moves under ``sizing_before_changes``)."""
    doc = design.to_dict()
    doc["bearing"] = {**doc["bearing"], "beta": beta}
    return synced(doc, note)


def _edit_bearing(b: dict, options: Mapping[str, Any]) -> list[str]:
    """Apply the bearing options to a ``bearing`` block (a copy); returns ``key: old -> new``."""
    changed = []
    for opt, key in OVERRIDE_KEYS.items():
        val = options.get(opt)
        if val is None:
            continue
        old = b.get(key)
        if old != val:
            changed.append(f"{key}: {old!r} -> {val!r}")
        b[key] = val
    if options.get("friction") is not None or options.get("srbs") is not None or options.get("mass") is not None:
        if options.get("friction_ratio") is None and b.get("F_D_N") is not None:
            friction = friction_forms(b["mass_kg"], b.get("srbs", 1), per_bearing=b["F_D_N"])
            b["F_D_total_N"], b["mu_star"] = friction.total, friction.mu_star
    if options.get("friction_ratio") is not None:
        friction = friction_forms(b["mass_kg"], b.get("srbs", 1), mu_star=b["mu_star"])
        b["F_D_total_N"], b["F_D_N"] = friction.total, friction.per_bearing
    if options.get("arc_radius") is not None and options.get("arc_range") is None:
        b["arc_range_m"] = None
    if options.get("arc_range") is not None and options.get("arc_radius") is None:
        b["arc_radius_m"] = None
    # the stop's damping is given one way: a new one replaces the other
    if options.get("stop_restitution") is not None and options.get("stop_damping") is None:
        b.pop("stop_damping", None)
    if options.get("stop_damping") is not None and options.get("stop_restitution") is None:
        b.pop("stop_restitution", None)
    if (options.get("theta_u") is not None or options.get("theta_l") is not None) and \
            options.get("arc_range") is None and b.get("arc_radius_m") is not None:
        b["arc_range_m"] = None  # new slope: d follows from R again
    return changed


#: the options that override a design's values (``verify``'s overrides, a verify job's keys)
OVERRIDE_OPTIONS = (*OVERRIDE_KEYS, "target", "pga", *DESIGN_CHECK_OPTIONS)


def check_overrides(options: Mapping[str, Any]) -> dict[str, Any]:
    """The overriding options checked by their definitions in :data:`srbdesign.options.OPTIONS`
    (the same check as ``size``, a design file and a batch config: a capacity of -1 or NaN, a
    PGA of inf, 0 bearings are refused, never verified); friction in one form only."""
    options = check_options(options)
    if options.get("friction") is not None and options.get("friction_ratio") is not None:
        raise ParameterError("friction / friction_ratio",
                             (options["friction"], options["friction_ratio"]), "only one of them")
    return options


def override_document(doc: dict, options: Mapping[str, Any]) -> tuple[dict, list[str]]:
    """A design document with the options given (not None) replacing its values; the document
    given is not changed. Returns (new document, ``key: old -> new`` list)."""
    options = check_overrides(options)
    out = {**doc, "bearing": dict(doc["bearing"])}
    changed = _edit_bearing(out["bearing"], options)
    for key, dkey in {"target": "target_g", "pga": "pga_g", **{o: k for k, o in DESIGN_CHECK_KEYS.items()}}.items():
        val = options.get(key)
        if val is not None:
            val = list(val) if isinstance(val, tuple) else val
            if out.get(dkey) != val:
                changed.append(f"{dkey}: {out.get(dkey)!r} -> {val!r}")
            out[dkey] = val
    return out, changed


def apply_overrides(design: Design, options: Mapping[str, Any]) -> tuple[Design, list[str]]:
    """``design`` with the options given (not None) overriding its values, made consistent
    (friction given as F_D per bearing or mu* replaces the other; R or d given alone makes the
    other follow from continuity). Returns (new design, ``key: old -> new`` list)."""
    options = check_overrides(options)
    doc, changed = override_document(design.to_dict(), options)
    # the friction model changes no nominal number (it acts under vertical motion only): the
    # sizing run still describes the bearing
    if any(options.get(opt) is not None for opt in (*OVERRIDE_KEYS, *DESIGN_CHECK_OPTIONS) if opt != "friction_model"):
        return synced(doc, note="bearing values overridden after sizing: " + "; ".join(changed)), changed
    return Design.from_dict(doc), changed


def as_given_design(options: Mapping[str, Any]) -> Design:
    """A design for a bearing given only by options (Section 3.3 defaults for the rest); the
    target defaults to its eq (10) constant acceleration."""
    doc, _ = override_document({"bearing": dict(SECTION33_BEARING), "pga_g": None, "target_g": None},
                               options)
    design = synced(doc)
    if design.target_g is None:
        design = Design.from_dict({**design.to_dict(), "target_g": design.constant_acceleration_g})
    return design


def resolve_design(design: Design | None, options: Mapping[str, Any],
                   sizing: Mapping[str, Any] | None = None) -> tuple[Design, list[str], list[str]]:
    """The design a verification checks (Section 4 step 3), as ``(design, overridden, notes)``.

    - ``design`` given (a design file, or a size job's result): it, with the bearing options,
      ``target`` and ``pga`` in ``options`` overriding its values;
    - else ``options["pga"]`` without ``options["beta"]``: size first, with ``sizing``
      (period, ramp_time, duration, slope_step, beta_max, beta_tol);
    - else ``options["beta"]``: the bearing as given (Section 3.3 defaults for the rest).
    """
    options = check_overrides(options)
    if design is not None:
        new, changed = apply_overrides(design, options)
        return new, changed, []
    if options.get("pga") is not None and options.get("beta") is None:
        keys = ("pga", "target", *DESIGN_CHECK_OPTIONS) + tuple(k for k in BEARING_OPTIONS if k != "beta")
        given: dict[str, Any] = {k: options.get(k) for k in keys}
        from srbdesign.design.sizing import SizeOptions, size_design  # only where verify sizes first

        sized = size_design(SizeOptions(**given, **(sizing or {})))
        return sized, [], list(sized.warnings)
    if options.get("beta") is not None:
        return as_given_design(options), [], []
    raise InputError(
        "no design to verify: give --design FILE, run `srbdesign size --pga ... --target ...` first "
        "(it writes ./design.yaml), give --pga and --target to size here, or give the bearing with --beta"
    )
