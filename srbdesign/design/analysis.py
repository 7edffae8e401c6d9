"""One bearing, one excitation: the bearing from options (Table 1 defaults) and the
``analyze`` document. Edge units in, edge units out."""

from __future__ import annotations

from srbdesign.budgets import check_harmonic, check_samples
from srbdesign.core.excitation import Harmonic
from srbdesign.core.integrator import Response, simulate
from srbdesign.core.models import Bearing, make_bearing
from srbdesign.errors import ParameterError
from srbdesign.io.record import Record
from srbdesign.options import BEARING_OPTIONS, TABLE1_OPTIONS
from srbdesign.units import G


def merge_options(base: dict, overrides: dict) -> dict:
    """``base`` updated by ``overrides``, keeping alternatives consistent: friction and
    friction_ratio replace each other; an arc radius (or a slope) given without an arc range
    lets d follow from continuity again, an arc range given alone lets R follow."""
    out = dict(base)
    out.update(overrides)
    if "friction" in overrides and "friction_ratio" not in overrides:
        out.pop("friction_ratio", None)
    if "friction_ratio" in overrides and "friction" not in overrides:
        out.pop("friction", None)
    if "arc_range" not in overrides:
        if "arc_radius" in overrides or "theta_u" in overrides or "theta_l" in overrides:
            if out.get("arc_radius") is not None:
                out.pop("arc_range", None)
    elif "arc_radius" not in overrides:
        out.pop("arc_radius", None)
    return out


def bearing_from_options(opts: dict, defaults: dict = TABLE1_OPTIONS) -> Bearing:
    """Bearing (SI) from edge-unit options (None = not given); unset options take ``defaults``.

    ``friction`` is per friction bearing (``srbs`` of them share the mass), as in ``size``.
    """
    given = {k: v for k, v in opts.items() if v is not None and k in BEARING_OPTIONS}
    if given.get("friction") is not None and given.get("friction_ratio") is not None:
        raise ParameterError("F_D / mu_star", (given["friction"], given["friction_ratio"]),
                             "only one of friction [N] and friction ratio")
    o = merge_options(defaults, given)
    srbs = int(o.get("srbs", 1))
    F_D = o["friction"] * srbs if o.get("friction") is not None else None
    return make_bearing(m=o["mass"], theta_u_deg=o["theta_u"], theta_l_deg=o["theta_l"], F_D=F_D,
                        mu_star=o.get("friction_ratio") if F_D is None else None,
                        R=o.get("arc_radius"), d=o.get("arc_range"),
                        R_m=o["roller_mass_ratio"], beta=o["beta"])


def analyze(bearing: Bearing, excitation, info: dict, store_history: bool = True) -> tuple[dict, Response]:
    """One response-history analysis: ``(document, response)``; the document has the keys of
    ``analyze --json`` (peaks, events, energy, the resolved bearing, the excitation)."""
    check_excitation(excitation, history=store_history)
    r = simulate(bearing, excitation, store_history=store_history)
    summary = r.summary()
    doc = {"peak_acceleration_g": summary.pop("peak_acceleration_g"),
           "peak_displacement_m": summary.pop("peak_displacement_m"), **summary,
           "bearing": bearing.describe(), "excitation": info, "warnings": list(r.warnings)}
    return doc, r


def check_excitation(excitation, history: bool = True) -> None:
    """Refuse a run above the memory (of a kept ``history``) or work budget before it starts
    (:mod:`srbdesign.budgets`): eq (16) by ``--duration`` and ``--samples-per-cycle``, a record
    by its points."""
    if isinstance(excitation, Harmonic):
        check_harmonic(excitation.duration, excitation.T_g, excitation.samples_per_cycle, history=history)
    else:
        check_samples(len(excitation.accel), f"record {excitation.name} ({len(excitation.accel)} points)")


def harmonic_info(exc: Harmonic) -> dict:
    """The ``excitation`` block of an eq (16) analysis (edge units)."""
    return {"kind": "harmonic (eq 16)", "A_g_g": round(exc.A_g / G, 12), "T_g_s": exc.T_g, "T_0_s": exc.ramp_time,
            "T_s": exc.duration, "samples_per_cycle": exc.samples_per_cycle, "exact": exc.exact}


def excitation_info(record: Record) -> dict:
    """The ``excitation`` block of a record analysis."""
    return {"kind": f"record {record.name}", "record": record.name, "npts": record.npts,
            "dt_s": record.dt_s, "pga_g": record.pga_g, "pgv_mps": record.pgv_mps}
