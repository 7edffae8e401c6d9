"""One definition per option: name, unit, allowed range, default and help text, in the edge
units users write (g, deg, N, kg, m, s).

From :data:`OPTIONS` derive the command-line options (:mod:`srbdesign.cli.options`), the checks
of batch configs (:mod:`srbdesign.study.config`) and of design files
(:mod:`srbdesign.design.design_file`), and the design-file keys (:data:`DESIGN_BEARING_KEYS`).

A checker takes a value as read (YAML, a keyword) and returns it normalised, or raises
:class:`BadValue` whose text is what was expected. :func:`check_option` is the one road every
entry takes (the command line, batch configs, design files, the Python API): a refusal is a
:class:`~srbdesign.errors.ParameterError` naming the option as its caller spelled it.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any, Mapping, Sequence

from srbdesign.errors import ParameterError
from srbdesign.value_checks import (  # noqa: F401 (the checkers, re-exported: options are built of them)
    DEFAULT_TL_S,
    INVALID,
    MAX_ANGLES,
    MAX_ANGLES_WHY,
    BadValue,
    Checker,
    angle_count,
    angle_sweep,
    as_number,
    boolean,
    choice,
    column_spec,
    design_spectrum,
    expects,
    factor_bounds,
    gear_radii,
    integer,
    num,
    period_band,
    str_list,
    text,
)


@expects("modes T1:Z1:G1,...")
def building_modes(value):
    """``"T1:Z1:G1,T2:Z2:G2"`` (period [s], damping [-], participation [-]) -> ``((T, Z, G), ...)``,
    each value by its own option (``floor_period``, ``floor_damping``, ``floor_participation``)."""
    expected = "modes T1:Z1:G1[,T2:Z2:G2...] (period [s], damping [-], participation [-]) such as 0.5:0.05:1.3"
    if not isinstance(value, str) or not value.strip():
        raise BadValue(expected)
    modes = []
    for k, part in enumerate(value.split(","), start=1):
        fields = part.strip().split(":")
        if len(fields) != 3:
            raise BadValue(f"{expected} (mode {k}: {part.strip()!r})")
        mode = []
        for name, field in zip(("floor_period", "floor_damping", "floor_participation"), fields):
            try:
                number = float(field)
            except ValueError:
                raise BadValue(f"{expected} (mode {k}: {part.strip()!r})") from None
            try:
                mode.append(OPTIONS[name].check(number))
            except BadValue as bad:
                raise BadValue(f"mode {k}'s {name.split('_')[1]} ({number!r}) to be {bad}") from None
        modes.append(tuple(mode))
    return tuple(modes)


#: Bearing options the y layer of a pair may change (same mass, same bearings).
Y_LAYER_OPTIONS = ("theta_u", "theta_l", "friction", "friction_ratio", "arc_radius", "arc_range",
                   "roller_mass_ratio", "beta")


@expects("y-layer bearing options KEY=VALUE")
def y_bearing(value):
    """``KEY=VALUE,...`` (text) or a mapping of y-layer bearing options -> ``{option: value}``."""
    expected = ("bearing options of the y layer as KEY=VALUE[,KEY=VALUE] with KEY one of "
                + ", ".join(Y_LAYER_OPTIONS))
    if isinstance(value, str):
        items = {}
        for part in filter(None, (p.strip() for p in value.split(","))):
            key, eq, val = part.partition("=")
            if not eq:
                raise BadValue(expected)
            name = key.strip().replace("-", "_")
            if name in items:
                raise BadValue(f"{expected}, each KEY once (found {key.strip()!r} twice)")
            try:
                items[name] = float(val)
            except ValueError:
                raise BadValue(f"{expected} (found {part!r})") from None
        value = items
    if not isinstance(value, dict) or not value:
        raise BadValue(expected)
    out = {}
    for key, val in value.items():
        if key not in Y_LAYER_OPTIONS:
            raise BadValue(f"{expected} (found {key!r})")
        try:
            out[key] = OPTIONS[key].check(val)
        except BadValue as bad:  # named as the y layer's, not the x layer's option
            raise BadValue(f"the y layer's {key} to be {bad}") from None
    return out




#: Largest ground acceleration accepted [g]: beyond any recorded motion
#: (:data:`srbdesign.core.excitation.MAX_ACCEL` in m/s^2)
MAX_ACCEL_G = 20.0
POS_G = num(f"a positive acceleration [g] of at most {MAX_ACCEL_G:g} g, beyond any recorded ground motion",
            0, MAX_ACCEL_G, lo_open=True)
#: [s] eq (16) periods refused: no ground shaking is this fast or slow (a 1e6 s "cycle" has a
#: ground displacement of 1e11 m, and its run never ends; 1e-6 s moves the bearing by 1e-13 m)
PERIOD_LIMITS_S = (1e-3, 1e3)
PERIOD_EXPECTED = (f"a period between {PERIOD_LIMITS_S[0]:g} and {PERIOD_LIMITS_S[1]:g} s: the harmonic "
                   "check stands for ground shaking, and no earthquake shakes this fast or slow")
PERIOD = num(PERIOD_EXPECTED, *PERIOD_LIMITS_S)
POS_S = num("a positive time [s]", 0, lo_open=True)
#: [s] building mode periods accepted: no building sways slower than 1000 s (a 1e300 s mode has
#: omega^2 = 0 in doubles and a NaN floor motion); 1e-6 s is far stiffer than any structure, its
#: floor already the ground motion to round-off (the rigid limit, tests/test_floor.py)
FLOOR_PERIOD_LIMITS_S = (1e-6, 1e3)
FLOOR_PERIOD_EXPECTED = (f"a building period between {FLOOR_PERIOD_LIMITS_S[0]:g} and "
                         f"{FLOOR_PERIOD_LIMITS_S[1]:g} s")
NONNEG_S = num("zero or a positive time [s]", 0)
#: time steps of text records [s]: accelerographs sample at 1e-3 to 0.02 s; below 1e-6 s
#: (1 MHz) a record is no ground motion but a budget blow-up (its zero tail alone has
#: 1e8 samples), above 1 s it cannot carry the 0.1-5 s periods the bearing responds to
TEXT_DT_RANGE_S = (1e-6, 1.0)
TEXT_DT_EXPECTED = ("a time step between 1e-06 and 1 s (accelerographs sample at 0.001-0.02 s; "
                    "a smaller step is no ground motion, a larger one cannot carry the 0.1-5 s "
                    "periods an isolator responds to)")
#: eq (10): slopes between 0 and 15 deg (srbdesign.core.models.MAX_ANGLE_DEG)
ANGLE = num("an angle in [0, 15] deg", 0, 15)


@dataclass(frozen=True)
class Option:
    """One option: ``name`` (``theta_l``; the flag is ``--theta-l``), its ``unit``, the
    ``check`` of its value (range and type; ``check.expected`` says what is allowed in words),
    its ``help`` text (units in brackets) and its ``default`` (None: not given / solved)."""

    name: str
    unit: str
    check: Checker
    help: str
    default: Any = None

    @property
    def flag(self) -> str:
        return "--" + self.name.replace("_", "-")


def _options(*opts: Option) -> dict[str, Option]:
    return {o.name: o for o in opts}


#: Every option shared by several commands, batch configs and design files.
OPTIONS: dict[str, Option] = _options(
    Option("mass", "kg", num("a positive mass [kg]", 0, lo_open=True), "Total mass carried, m [kg]."),
    Option("srbs", "-", integer("a whole number of friction bearings, at least 1", 1),
           "Number of friction bearings sharing F_D (default 1)."),
    Option("theta_u", "deg", ANGLE, "Upper-plate slope theta_u [deg] (0 = flat)."),
    Option("theta_l", "deg", ANGLE, "Lower-plate slope theta_l [deg]."),
    Option("friction", "N", num("zero or a positive friction force per bearing [N]", 0),
           "Friction damping force F_D [N] per friction bearing."),
    Option("friction_ratio", "-", num("zero or a positive friction ratio mu* [-]", 0),
           "Friction ratio mu* = F_D/(m g) [-] (instead of --friction)."),
    Option("arc_radius", "m", num("a positive arc radius [m]", 0, lo_open=True),
           "Arc curvature radius R [m]."),
    Option("arc_range", "m", num("a positive arc range [m]", 0, lo_open=True),
           "Arc rolling range d [m] (|x_u| <= d); derived from R for continuity if omitted."),
    Option("roller_mass_ratio", "-", num("zero or a positive roller mass ratio R_m [-]", 0),
           "Roller mass ratio R_m = m_r/m [-] (eqs 13-15)."),
    Option("beta", "-", num("zero or a positive inertance ratio beta [-]", 0),
           "Inertance ratio beta = b/m [-] (eqs 19-22)."),
    Option("pga", "g", POS_G, "PGA demand [g]: amplitude A_g of the eq (16) harmonic check."),
    Option("target", "g", POS_G, "Acceleration target [g]."),
    Option("amplitude", "g", POS_G, "Eq (16) amplitude A_g [g]."),
    Option("period", "s", PERIOD, "Period T_g of the eq (16) harmonic excitation [s]."),
    Option("ramp_time", "s", NONNEG_S, "T_0 [s] (default 25 T_g)."),
    Option("duration", "s", POS_S, "T [s] (default 200 T_g)."),
    # the history density of an eq (16) run (at least 8 points a cycle, as core.excitation.Harmonic
    # asks); no default here: analyze harmonic's flag and a batch job's key take the kernel's 800
    Option("samples_per_cycle", "-", integer("a whole number of samples per cycle, at least 8", 8),
           "History points a cycle; with --sampled also the sampling of the sine."),
    Option("slope_step", "deg", num("zero or a positive slope step [deg]", 0),
           "Round the solved slope down to this step [deg] (default 0.5; 0 = exact).", 0.5),
    Option("beta_tol", "-", num("a positive tolerance on beta", 0, lo_open=True),
           "Bisection tolerance on beta (default 1e-3).", 1e-3),
    Option("beta_max", "-", num("a positive largest beta", 0, lo_open=True),
           "Largest beta scanned (default 2).", 2.0),
    Option("scan_step", "-", num("a positive scan step on beta", 0, lo_open=True),
           "Scan step of the beta search (default 0.05).", 0.05),
    Option("scale_pga", "g", POS_G, "Scale each record to this PGA [g]."),
    Option("tolerance", "-", num("zero or a positive fraction (0.2 = 20 %)", 0),
           "Pass when peak <= target x (1 + tolerance).", 0.2),
    Option("criterion", "-", choice("auto", "max", "mean"),
           "Suite rule: max, mean, or auto (mean from 7 records, else max).", "auto"),
    Option("flywheel_mass", "kg", num("a positive flywheel mass [kg]", 0, lo_open=True),
           "Flywheel mass m_I [kg] (eq 19): report the gear ratio needed."),
    # --- ground motions as engineers prepare them: scaling (ASCE 7-16 11.4.6, 16.2.3), floor motions, text records ---
    Option("target_spectrum", "-", text,
           "Scale the records to this target spectrum: CSV or YAML of period [s], Sa [g] "
           "(5 % damping unless the file says otherwise)."),
    Option("design_spectrum", "g", design_spectrum,
           "Scale the records to the ASCE 7-16 11.4.6 design spectrum SDS,SD1[,TL] [g, g, s]."),
    Option("scale_band", "s", period_band,
           "Period band T1:T2 [s] the scaled suite mean must match (e.g. around the secant period)."),
    Option("scaling", "-", choice("individual", "suite"),
           "individual: each record fitted, then one common factor (ASCE 7-16); suite: one factor.",
           "individual"),
    Option("max_scale", "-", num("a positive scale factor", 0, lo_open=True),
           "Warn about scale factors above this (default 4).", 4.0),
    Option("max_scale_error", "-", boolean, "Refuse scale factors above --max-scale.", False),
    Option("floor_period", "s", num(FLOOR_PERIOD_EXPECTED, *FLOOR_PERIOD_LIMITS_S),
           "Building mode period T [s] (the floor's oscillator)."),
    Option("floor_damping", "-", num("a damping ratio in [0, 1)", 0, 0.999999),
           "Building mode damping ratio [-] (0.05 = 5 %).", 0.05),
    Option("floor_participation", "-", num("a participation factor [-] with |G| <= 10 (about 1-1.6 at the "
                                           "roof of real buildings)", -10.0, 10.0),
           "Participation factor times mode shape at the floor, G [-].", 1.0),
    Option("modes", "-", building_modes,
           "Several building modes \"T1:Z1:G1,T2:Z2:G2\" (period [s], damping [-], participation [-])."),
    Option("dt", "s", num(TEXT_DT_EXPECTED, *TEXT_DT_RANGE_S), "Text records: time step [s] (or --time-column)."),
    Option("time_column", "-", column_spec, "Text records: the column of times [s], a number from 1 or a header name."),
    Option("column", "-", column_spec, "Text records: the acceleration column, a number from 1 or a header name.", 1),
    Option("units", "-", choice("g", "m/s2", "cm/s2", "gal"), "Text records: units of the acceleration column.", "g"),
    Option("skip_rows", "-", integer("a number of lines >= 0", 0), "Text records: lines skipped at the top.", 0),
    Option("gear_radii", "m", gear_radii,
           "r_gw,r_rp,r_fp,r_fw [m] (eq 19): flywheel mass, torque and speed."),
    # the design checks an engineer signs (ASCE 7-16 Chapter 17)
    Option("friction_bounds", "-", factor_bounds,
           "Property bounds LO,HI on the friction F_D [-] (ASCE 7 17.2.8.4; default 1,1: nominal only).",
           (1.0, 1.0)),
    Option("inertance_bounds", "-", factor_bounds,
           "Property bounds LO,HI on the inertance b [-] (inerter tolerance; default 1,1).", (1.0, 1.0)),
    Option("capacity", "m", num("a positive displacement capacity [m]", 0, lo_open=True),
           "Displacement capacity D [m] of the bearing, |x_u| <= D (size: a lower limit on beta)."),
    Option("residual_limit", "m", num("a positive residual displacement [m]", 0, lo_open=True),
           "Largest residual displacement |x_u| at rest after a record [m] (a pass condition)."),
    Option("bidirectional", "-", boolean,
           "Pair every record X with the file X-pair_*.AT2 in the records directory (two layers)."),
    # vertical ground motion (docs/vertical.md): g_eff(t) = g + z_g''(t) in every gravity term
    Option("vertical", "-", text, "Add the vertical ground motion z_g'' (up positive): verify: each "
           "record X takes X-up_*.AT2 (records directory, else ../vertical); analyze record: the FILE."),
    Option("vertical_scale", "-", num("a positive scale factor [-] of at most 20", 0, 20, lo_open=True),
           "Scale factor of the vertical component [-] (default: the horizontal's own factor)."),
    Option("vertical_factor", "-", num("a factor f [-] with -1 < f <= 1 (gravity g (1 + f) > 0)", -1.0, 1.0, True),
           "Also size under gravity g (1 + f), e.g. f = 0.2 S_DS (ASCE 7-16 12.4.2.2), beside the nominal design."),
    Option("friction_model", "-", choice("constant", "normal"), "Friction under vertical motion: constant "
           "(preloaded damper, F_D fixed; default) or normal (F_D(t) = mu* m g_eff(t)).", "constant"),
    Option("angle", "deg", num("an angle in [-360, 360] deg (one turn holds every orientation)", -360.0, 360.0),
           "Orientation of record pairs [deg]: the first component's angle from the x bearings.", 0.0),
    Option("angles", "deg", angle_sweep,
           "Sweep the orientation of record pairs START:STOP:STEP [deg] (stop excluded; 0:180:15) "
           "and report the worst."),
    # end stops (docs/end-stops.md): a finite stroke and the bumper it ends on
    Option("stop", "m", num("a positive stroke to the end stop [m]", 0, lo_open=True),
           "End stop at |x_u| = D_s on each side [m] (a finite stroke; default: none)."),
    # k_s at most 1e12 N/m (a steel block of 1 m^2 and 0.2 m: E A / L = 1e12 N/m; stiffer is rigid,
    # and the contact's time pi sqrt(M/k_s) nears the round-off of the record's time);
    # zeta_s at most 100 and e at least 1e-4 (zeta_s ~ 25): beyond, a dashpot, not a bumper
    Option("stop_stiffness", "N/m", num("a positive contact stiffness of at most 1e12 N/m", 0, 1e12, lo_open=True),
           "Contact stiffness k_s of the end stop [N/m] (with --stop)."),
    Option("stop_restitution", "-", num("a coefficient of restitution in [1e-4, 1]", 1e-4, 1),
           "Coefficient of restitution e of an impact on the stop [-] (default 1; or --stop-damping)."),
    Option("stop_damping", "-", num("a damping ratio in [0, 100] [-]", 0, 100),
           "Damping ratio zeta_s = c_s/(2 sqrt(k_s M)) of the stop contact [-] (or --stop-restitution)."),
    Option("stop_rating", "N", num("a positive force [N]", 0, lo_open=True),
           "Force capacity of the end stop [N]: the 'stop force' design check."),
    # pre-slip friction (docs/model.md): k_0 at most 1e10 N/m (elastic sub-steps sqrt(M/k_0): 0.3 ms on 1 t)
    Option("friction_stiffness", "N/m", num("a positive pre-slip stiffness of at most 1e10 N/m", 0, 1e10, lo_open=True),
           "Pre-slip stiffness k_0 of the friction element [N/m] (elastic-perfectly-plastic friction; "
           "default: ideal Coulomb)."),
    Option("mce_scale", "-", num("a positive scale factor (1.5: the ASCE 7 ratio of MCE_R to the design earthquake)",
                                 0, 20, lo_open=True),
           "Also run every record scaled by this factor (MCE level) for the displacement, capacity and "
           "stop checks; the acceleration target stays at the design level."),
    Option("bearing_y", "-", y_bearing,
           "The y layer's own bearing values, KEY=VALUE[,...] (theta_l, friction, beta, ...); "
           "default: the same as x."),
)


def check_option(name: str, value: Any, spelled: str | None = None) -> Any:
    """``value`` of option ``name`` checked (and normalised) by its definition in
    :data:`OPTIONS`, the one check every entry uses; None stays None (not given).

    Raises
    ------
    ParameterError : naming the option as ``spelled`` (``--capacity``, ``jobs[1].capacity``;
        default the option's own name, as the Python API spells it), with ``.option = name``.
    """
    if value is None:
        return None
    try:
        return OPTIONS[name].check(value)
    except BadValue as bad:
        raise ParameterError(spelled or name, value, str(bad), option=name) from None
    except (TypeError, ValueError, OverflowError):  # a type no checker foresaw: still a refusal
        raise ParameterError(spelled or name, value, OPTIONS[name].check.expected, option=name) from None


def check_keywords(given: Mapping[str, Any], known: Sequence[str], what: str) -> None:
    """Refuse a keyword of ``given`` that is none of ``known`` (a typo such as ``capcity`` would
    be ignored silently), suggesting the closest; ``what`` says what a keyword must be."""
    from srbdesign.errors import closest_key

    for key in given:
        if key not in known:
            close = closest_key(key, known)
            raise ParameterError(str(key), given[key], what + (f" (did you mean {close}?)" if close
                                                              else ": " + ", ".join(known)))


def check_options(values: Mapping[str, Any]) -> dict[str, Any]:
    """``{name: value}`` with every option among ``values`` checked by :func:`check_option`
    (keys that are not options pass through unchanged; None stays None)."""
    return {k: check_option(k, v) if k in OPTIONS else v for k, v in values.items()}


#: The design checks (ASCE 7-16 17.2.8.4 property bounds, displacement capacity), kept in a design file.
DESIGN_CHECK_OPTIONS = ("friction_bounds", "inertance_bounds", "capacity")
#: Their design-file keys -> options (optional keys; null = not given).
DESIGN_CHECK_KEYS = {"friction_bounds": "friction_bounds", "inertance_bounds": "inertance_bounds",
                     "capacity_m": "capacity"}

#: The end-stop options (docs/end-stops.md), part of the bearing.
STOP_OPTIONS = ("stop", "stop_stiffness", "stop_restitution", "stop_damping", "stop_rating")

#: Bearing options, named as on the command line (``--theta-l`` -> ``theta_l``).
BEARING_OPTIONS = ("mass", "srbs", "theta_u", "theta_l", "friction", "friction_ratio",
                   "arc_radius", "arc_range", "roller_mass_ratio", "beta", *STOP_OPTIONS, "friction_model",
                   "friction_stiffness")

#: What each bearing option must be (option names as on the command line, underscores).
BEARING_KEYS: dict[str, Checker] = {k: OPTIONS[k].check for k in BEARING_OPTIONS}

#: The beta search of ``size`` (and ``verify --adjust``): tolerance, scan step, largest beta [-].
BETA_SEARCH_DEFAULTS = {k: OPTIONS[k].default for k in ("beta_tol", "scan_step", "beta_max")}

#: Defaults of ``srbdesign size`` (Section 4 and the paper's design example).
SIZE_DEFAULTS: dict[str, Any] = {
    "mass": 1000.0,          # [kg] total mass carried
    "srbs": 1,               # friction bearings sharing F_D
    "theta_u": 0.0,          # [deg] flat upper plate, as in the design example
    "arc_radius": 0.1,       # [m] Table 1
    "roller_mass_ratio": 0.005,  # Sections 3 and 4
    "period": 0.5,           # [s] "a sufficiently larger period (e.g., 0.5 s)"
    "slope_step": OPTIONS["slope_step"].default,  # [deg]
    "beta_tol": BETA_SEARCH_DEFAULTS["beta_tol"],
    "beta_max": BETA_SEARCH_DEFAULTS["beta_max"],
    "scan_step": BETA_SEARCH_DEFAULTS["scan_step"],
}

#: Table 1 of the paper: the bearing of ``analyze`` and ``sweep`` when an option is not given.
TABLE1_OPTIONS: dict[str, Any] = {"mass": 1000.0, "srbs": 1, "theta_u": 0.0, "theta_l": 3.0,
                                  "friction": 550.0, "arc_radius": 0.1, "roller_mass_ratio": 0.0,
                                  "beta": 0.0}

#: Bearing verified "as given" when no design is named: Table 1 with R_m = 0.005 (Section 3.3)
SECTION33_BEARING = {"mass_kg": 1000.0, "srbs": 1, "theta_u_deg": 0.0, "theta_l_deg": 3.0,
                     "F_D_N": 550.0, "arc_radius_m": 0.1, "arc_range_m": None,
                     "roller_mass_ratio": 0.005, "beta": 0.0}

#: Keys of a design file's ``bearing`` block -> bearing options (same checks, other names).
DESIGN_BEARING_KEYS = {"mass_kg": "mass", "srbs": "srbs", "theta_u_deg": "theta_u",
                       "theta_l_deg": "theta_l", "F_D_N": "friction", "F_D_total_N": "friction",
                       "mu_star": "friction_ratio", "arc_radius_m": "arc_radius",
                       "arc_range_m": "arc_range", "roller_mass_ratio": "roller_mass_ratio",
                       "beta": "beta", "stop_m": "stop", "stop_stiffness_N_per_m": "stop_stiffness",
                       "stop_restitution": "stop_restitution", "stop_damping": "stop_damping",
                       "stop_rating_N": "stop_rating", "friction_model": "friction_model",
                       "friction_stiffness_N_per_m": "friction_stiffness"}
#: The end-stop keys of a design's ``bearing`` block (optional, left out without stops).
DESIGN_STOP_KEYS = ("stop_m", "stop_stiffness_N_per_m", "stop_restitution", "stop_damping", "stop_rating_N")
#: The optional keys of a design's ``bearing`` block (left out when not given): the end stops' and
#: the pre-slip friction stiffness k_0 (docs/model.md).
DESIGN_OPTIONAL_KEYS = (*DESIGN_STOP_KEYS, "friction_stiffness_N_per_m")
