"""One bearing, one excitation: the bearing from options (Table 1 defaults) and the
``analyze`` document. Edge units in, edge units out."""

from __future__ import annotations

from typing import TYPE_CHECKING

from srbdesign.budgets import check_harmonic, check_samples
from srbdesign.core.excitation import Harmonic
from srbdesign.core.integrator import Response, simulate
from srbdesign.core.models import Bearing, friction_forms, make_bearing
from srbdesign.core.stops import EndStop, make_stop
from srbdesign.errors import ParameterError
from srbdesign.options import (  # noqa: F401 (PERIOD_LIMITS_S: re-exported)
    BEARING_OPTIONS,
    PERIOD_LIMITS_S,
    STOP_OPTIONS,
    TABLE1_OPTIONS,
    check_option,
    check_options,
)
from srbdesign.units import G

if TYPE_CHECKING:  # the record reader is not loaded for an eq (16) run (size, analyze harmonic)
    from srbdesign.io.record import Record

#: [s] eq (16) periods within which earthquake shaking and building periods lie (spectra are
#: given from 0.05 s, pulses and long-period motions reach ~10-20 s); a period outside is warned
PERIOD_RANGE_S = (0.05, 20.0)
#: [m] a peak displacement below 1 um is below any physical resolution of a rolling bearing
#: (the finish of its plates): its peaks and beta then mean nothing
RESOLUTION_M = 1e-6
#: [m] a peak displacement above 10 m is beyond the stroke of any isolation bearing
STROKE_M = 10.0


def check_period(T_g: float, flag: str = "period") -> None:
    """Refuse an eq (16) period ``T_g`` [s] outside :data:`~srbdesign.options.PERIOD_LIMITS_S`
    (the ``period`` option's check), naming ``flag``."""
    check_option("period", T_g, flag)


def harmonic_notes(T_g: float, peak_x: float, flag: str = "--period") -> list[str]:
    """Warnings where an eq (16) result cannot mean what the user thinks: a period ``T_g`` [s]
    outside :data:`PERIOD_RANGE_S`, a peak displacement ``peak_x`` [m] below
    :data:`RESOLUTION_M` or above :data:`STROKE_M`."""
    notes = []
    lo, hi = PERIOD_RANGE_S
    if not lo <= T_g <= hi:
        notes.append(f"{flag} {T_g:g} s is outside the {lo:g}-{hi:g} s of earthquake shaking and "
                     "building periods: the harmonic check may not stand for any earthquake")
    if peak_x < RESOLUTION_M:
        notes.append(f"the peak displacement {peak_x:.3g} m is below {RESOLUTION_M:g} m, the physical "
                     "resolution of a rolling bearing: the bearing does not move, and its peaks say "
                     f"nothing about its design (lengthen {flag})")
    elif peak_x > STROKE_M:
        notes.append(f"the peak displacement {peak_x:.3g} m is beyond the {STROKE_M:g} m stroke of any "
                     f"isolation bearing: the result is outside the model's meaning (shorten {flag} "
                     "or lower the amplitude)")
    return notes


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


def stop_from_options(opts: dict) -> EndStop | None:
    """The end stops of the options ``stop`` [m], ``stop_stiffness`` [N/m], ``stop_restitution``
    or ``stop_damping`` [-], ``stop_rating`` [N] (None = not given), or None without ``stop``."""
    if opts.get("stop") is None:
        for k in STOP_OPTIONS[1:]:
            if opts.get(k) is not None:
                raise ParameterError(k, opts[k], "--stop D_s [m] as well (the end stop it describes)", option=k)
        return None
    if opts.get("stop_stiffness") is None:
        raise ParameterError("stop", opts["stop"], "--stop-stiffness k_s [N/m] as well (the contact stiffness)",
                             option="stop")
    if opts.get("stop_restitution") is not None and opts.get("stop_damping") is not None:
        raise ParameterError("stop_restitution / stop_damping",
                             (opts["stop_restitution"], opts["stop_damping"]), "only one of them")
    return make_stop(opts["stop"], opts["stop_stiffness"], restitution=opts.get("stop_restitution"),
                     damping=opts.get("stop_damping"), rating=opts.get("stop_rating"))


def bearing_from_options(opts: dict, defaults: dict = TABLE1_OPTIONS) -> Bearing:
    """Bearing (SI) from edge-unit options (None = not given); unset options take ``defaults``.

    ``friction`` is per friction bearing (``srbs`` of them share the mass), as in ``size``.
    """
    given = check_options({k: v for k, v in opts.items() if v is not None and k in BEARING_OPTIONS})
    if given.get("friction") is not None and given.get("friction_ratio") is not None:
        raise ParameterError("friction / friction_ratio", (given["friction"], given["friction_ratio"]),
                             "only one of friction [N] and friction ratio")
    o = merge_options(defaults, given)
    srbs = int(o.get("srbs", 1))
    F_D = (friction_forms(o["mass"], srbs, per_bearing=o["friction"]).total
           if o.get("friction") is not None else None)
    return make_bearing(m=o["mass"], theta_u_deg=o["theta_u"], theta_l_deg=o["theta_l"], F_D=F_D,
                        mu_star=o.get("friction_ratio") if F_D is None else None,
                        R=o.get("arc_radius"), d=o.get("arc_range"),
                        R_m=o["roller_mass_ratio"], beta=o["beta"], stop=stop_from_options(given),
                        friction_model=o.get("friction_model") or "constant",
                        friction_stiffness=given.get("friction_stiffness"))


def analyze(bearing: Bearing, excitation, info: dict, store_history: bool = True,
            platform_spectrum=None) -> tuple[dict, Response]:
    """One response-history analysis: ``(document, response)``; the document has the keys of
    ``analyze --json`` (peaks, events, energy, the resolved bearing, the excitation).

    ``platform_spectrum`` (a :class:`~srbdesign.design.platform.SpectrumOptions`) adds the
    block ``platform_spectrum`` of verify's rows: ``ari_*`` the bearing as given, ``irm_*`` the
    same bearing with beta = 0 (one more run)."""
    harmonic = isinstance(excitation, Harmonic)  # its period is checked by Harmonic itself
    check_excitation(excitation, history=store_history)
    r = simulate(bearing, excitation, store_history=store_history or platform_spectrum is not None,
                 energy_terms=True)  # the document reports every energy term
    summary = r.summary()
    doc = {"peak_acceleration_g": summary.pop("peak_acceleration_g"),
           "peak_displacement_m": summary.pop("peak_displacement_m"), **summary,
           "bearing": bearing.describe(), "excitation": info, "warnings": list(r.warnings)}
    if harmonic:
        doc["warnings"] += harmonic_notes(excitation.T_g, doc["peak_displacement_m"])
    if platform_spectrum is not None:
        from srbdesign.design.platform import platform_spectrum as spectra_of

        irm = simulate(bearing.with_beta(0.0), excitation, store_history=True)
        doc["platform_spectrum"] = spectra_of(r, irm, platform_spectrum).to_dict()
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
