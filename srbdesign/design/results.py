"""Typed, frozen results of the design procedure, in the edge units users read (g, deg, N, kg, m, s).

``to_dict()`` gives the JSON/YAML documents of ``size --json`` and ``verify --json``;
``Design.from_dict`` reads a design document back (a design file, after
:func:`srbdesign.design.design_file.read_design` has checked it). Dictionaries exist only there.
"""

from __future__ import annotations

from dataclasses import dataclass, field, fields, replace
from typing import Any, Mapping

from srbdesign.core.excitation import Harmonic
from srbdesign.core.models import Bearing, friction_forms, make_bearing
from srbdesign.design.check_table import SIZING_CHECK_KEYS, SizingChecks


def _plain(value: Any) -> Any:
    """Tuples -> lists, mappings -> dicts (copies), for documents."""
    if isinstance(value, Mapping):
        return {k: _plain(v) for k, v in value.items()}
    if isinstance(value, (list, tuple)):
        return [_plain(v) for v in value]
    return value


def _row_dict(obj: Any) -> dict:
    """A flat dataclass -> dict in field order."""
    return {f.name: _plain(getattr(obj, f.name)) for f in fields(obj)}


from srbdesign.options import DESIGN_OPTIONAL_KEYS as STOP_KEYS  # noqa: E402 (left out of a block where not given)


@dataclass(frozen=True)
class BearingSpec:
    """The bearing of a design in edge units (the ``bearing`` block of a design file).

    mass_kg [kg] carried by ``srbs`` friction bearings; theta_u_deg, theta_l_deg [deg] slopes
    (eq 10); F_D_N [N] friction per bearing, F_D_total_N [N] in total, mu_star [-] = F_D/(m g);
    arc_radius_m R [m] and arc_range_m d [m] (eqs 11, 12; None: from continuity); roller mass
    ratio R_m [-] (eqs 13-15); beta [-] inertance ratio (eqs 19-22); the end stops
    (docs/end-stops.md, None: none): stop_m D_s [m], stop_stiffness_N_per_m k_s [N/m],
    stop_restitution e or stop_damping zeta_s [-], stop_rating_N [N]; friction_stiffness_N_per_m
    k_0 [N/m] pre-slip friction (docs/model.md, None: ideal Coulomb).
    """

    mass_kg: float
    srbs: int
    theta_u_deg: float
    theta_l_deg: float
    F_D_N: float | None
    F_D_total_N: float | None
    mu_star: float | None
    arc_radius_m: float | None
    arc_range_m: float | None
    roller_mass_ratio: float
    beta: float
    stop_m: float | None = None
    stop_stiffness_N_per_m: float | None = None
    stop_restitution: float | None = None
    stop_damping: float | None = None
    stop_rating_N: float | None = None
    #: ``constant`` (a preloaded damper) or ``normal`` (F_D proportional to the normal force);
    #: matters only under vertical ground motion (docs/vertical.md)
    friction_model: str = "constant"
    friction_stiffness_N_per_m: float | None = None

    def stop(self):
        """The :class:`~srbdesign.core.stops.EndStop` of the block, or None."""
        from srbdesign.design.analysis import stop_from_options

        return stop_from_options({"stop": self.stop_m, "stop_stiffness": self.stop_stiffness_N_per_m,
                                  "stop_restitution": self.stop_restitution,
                                  "stop_damping": self.stop_damping, "stop_rating": self.stop_rating_N})

    def to_model(self) -> Bearing:
        """The core :class:`~srbdesign.core.models.Bearing` (SI), validated."""
        F_total = self.F_D_total_N
        if F_total is None and self.F_D_N is not None:
            F_total = friction_forms(self.mass_kg, self.srbs, per_bearing=self.F_D_N).total
        return make_bearing(
            m=self.mass_kg, theta_u_deg=self.theta_u_deg, theta_l_deg=self.theta_l_deg,
            F_D=F_total, mu_star=None if F_total is not None else self.mu_star,
            R=self.arc_radius_m, d=self.arc_range_m, R_m=self.roller_mass_ratio, beta=self.beta,
            stop=self.stop(), friction_model=self.friction_model or "constant",
            friction_stiffness=self.friction_stiffness_N_per_m,
        )

    def to_dict(self) -> dict:
        doc = _row_dict(self)
        for k in STOP_KEYS:  # a bearing without stops keeps the block it always had
            if doc.get(k) is None:
                doc.pop(k, None)
        if doc.get("friction_model") in (None, "constant"):  # the default: the block it always had
            doc.pop("friction_model", None)
        return doc

    @classmethod
    def from_dict(cls, block: Mapping) -> "BearingSpec":
        values: dict[str, Any] = {f.name: block.get(f.name) for f in fields(cls)}
        values |= {"srbs": block.get("srbs", 1), "friction_model": block.get("friction_model") or "constant"}
        return cls(**values)


@dataclass(frozen=True)
class Eq10Result:
    """Step 1 of Section 4, eq (10): which of slope and friction was solved, the exact slope
    before rounding [deg], the shares of the constant acceleration [g], recentring."""

    solved: str
    theta_l_exact_deg: float | None
    slope_step_deg: float
    slope_share_g: float
    friction_share_g: float
    constant_acceleration_g: float
    recentres: bool

    def to_dict(self) -> dict:
        return _row_dict(self)


@dataclass(frozen=True)
class HarmonicCheck:
    """Step 2 of Section 4: the eq (16) run at the design beta (A_g [g], T_g, T_0, T [s]) and
    its peaks [g], [m]; ``exact``: the sine integrated in closed form, else sampled
    at ``samples_per_cycle`` (design files written before the closed-form path were sampled)."""

    A_g_g: float
    T_g_s: float
    T_0_s: float
    T_s: float
    samples_per_cycle: int
    exact: bool
    peak_acceleration_g: float
    peak_displacement_m: float
    left_arc_range: bool

    def excitation(self) -> Harmonic:
        """The eq (16) excitation of this check (SI inside)."""
        from srbdesign.units import G

        return Harmonic(self.A_g_g * G, self.T_g_s, self.T_0_s, self.T_s, self.samples_per_cycle,
                        exact=self.exact)

    @property
    def ground_velocity_mps(self) -> float:
        """The ground velocity amplitude eq (16) implies, ``A_g T_g / (2 pi)`` [m/s]: a record of
        higher PGV moves a constant-force isolator further (as PGV^2, Newmark's sliding block)."""
        import math

        from srbdesign.units import G

        return self.A_g_g * G * self.T_g_s / (2.0 * math.pi)

    def to_dict(self) -> dict:
        return {**_row_dict(self), "ground_velocity_mps": self.ground_velocity_mps}


@dataclass(frozen=True)
class BetaTrial:
    """One harmonic run of the beta search: beta [-], peaks [g] [m], whether it meets the target,
    the property case run (ASCE 7-16 Chapter 17)."""

    beta: float
    peak_acceleration_g: float
    peak_displacement_m: float
    feasible: bool
    case: str = "nominal"

    def to_dict(self) -> dict:
        return _row_dict(self)


@dataclass(frozen=True)
class BetaSearch:
    """How beta was found: scan then bisection (tolerances [-]), every run in ``trace``."""

    beta_tol: float
    scan_step: float
    beta_max: float
    capped_at_beta_max: bool
    trace: tuple[BetaTrial, ...]

    @property
    def runs(self) -> int:
        return len(self.trace)

    def to_dict(self) -> dict:
        return {"beta_tol": self.beta_tol, "scan_step": self.scan_step, "beta_max": self.beta_max,
                "capped_at_beta_max": self.capped_at_beta_max, "runs": self.runs,
                "trace": [t.to_dict() for t in self.trace]}


#: keys of a design file that are the file's, not the design's (format, writer, path)
FILE_KEYS = ("srbdesign_design", "srbdesign_version", "design_file")
#: metadata of the summary fields of a Design: copies of its bearing and values derived from it
_SUMMARY = {"summary": True}


@dataclass(frozen=True)
class Design:
    """An ARI-SRB design (Section 4): the bearing, its demand and target, and how it was found.

    Summary values: theta_u_deg, theta_l_deg [deg], mu_star [-], F_D_N, F_D_total_N [N],
    constant_acceleration_g [g] (eq 10), beta [-], inertance_kg b = beta m [kg] (eq 19).
    ``eq10``, ``harmonic_check``, ``beta_search`` and ``checks`` describe the sizing run (None for
    a bearing given as is, or after its values were changed: then ``sizing_before_changes`` keeps
    them). ``friction_bounds``, ``inertance_bounds`` (factors LO, HI [-]) and ``capacity_m`` [m]
    are the design checks asked for (ASCE 7-16 Chapter 17): ``verify`` uses the same.
    """

    bearing: BearingSpec
    pga_g: float | None
    target_g: float | None
    theta_u_deg: float = field(metadata=_SUMMARY)
    theta_l_deg: float = field(metadata=_SUMMARY)
    mu_star: float = field(metadata=_SUMMARY)
    F_D_N: float = field(metadata=_SUMMARY)
    F_D_total_N: float = field(metadata=_SUMMARY)
    constant_acceleration_g: float = field(metadata=_SUMMARY)
    beta: float = field(metadata=_SUMMARY)
    inertance_kg: float = field(metadata=_SUMMARY)
    eq10: Eq10Result | None = None
    harmonic_check: HarmonicCheck | None = None
    beta_search: BetaSearch | None = None
    inputs: Mapping | None = None
    hardware: Mapping | None = None
    warnings: tuple[str, ...] = ()
    sizing_before_changes: Mapping | None = None
    verification: Mapping | None = None
    extra: Mapping = field(default_factory=dict)
    friction_bounds: tuple[float, float] = (1.0, 1.0)
    inertance_bounds: tuple[float, float] = (1.0, 1.0)
    capacity_m: float | None = None
    checks: SizingChecks | None = None

    def model(self) -> Bearing:
        """The bearing as a core :class:`~srbdesign.core.models.Bearing` (SI)."""
        return self.bearing.to_model()

    @property
    def peak_acceleration_g(self) -> float | None:
        """Peak acceleration of the harmonic check [g] (None without one)."""
        return None if self.harmonic_check is None else self.harmonic_check.peak_acceleration_g

    @property
    def peak_displacement_m(self) -> float | None:
        """Peak displacement of the harmonic check [m] (None without one)."""
        return None if self.harmonic_check is None else self.harmonic_check.peak_displacement_m

    def to_dict(self) -> dict:
        """The design document (``size --json``, the body of a design file)."""
        doc: dict[str, Any] = {k: getattr(self, k) for k in SUMMARY_KEYS}
        if self.harmonic_check is not None:
            doc["peak_acceleration_g"] = self.peak_acceleration_g
            doc["peak_displacement_m"] = self.peak_displacement_m
        doc["target_g"] = self.target_g
        doc["pga_g"] = self.pga_g
        doc["friction_bounds"] = list(self.friction_bounds)
        doc["inertance_bounds"] = list(self.inertance_bounds)
        doc["capacity_m"] = self.capacity_m
        if self.inputs is not None:
            doc["inputs"] = _plain(self.inputs)
        doc["bearing"] = self.bearing.to_dict()
        for name in ("eq10", "harmonic_check", "beta_search"):
            block = getattr(self, name)
            if block is not None:
                doc[name] = block.to_dict()
        if self.checks is not None:
            doc.update(self.checks.to_dict())
        if self.hardware is not None:
            doc["hardware"] = _plain(self.hardware)
        doc["warnings"] = list(self.warnings)
        for name in ("sizing_before_changes", "verification"):
            block = getattr(self, name)
            if block is not None:
                doc[name] = _plain(block)
        doc.update(_plain(self.extra))
        return doc

    @classmethod
    def from_dict(cls, doc: Mapping) -> "Design":
        """A design from its document (the summary values are derived where absent)."""
        spec = BearingSpec.from_dict(doc["bearing"])
        summary = {k: doc[k] for k in SUMMARY_KEYS if k in doc}
        if len(summary) < len(SUMMARY_KEYS):
            summary = summary_of(spec)
        hc, bs, eq = doc.get("harmonic_check"), doc.get("beta_search"), doc.get("eq10")
        known = set(SUMMARY_KEYS) | {f.name for f in fields(cls)} | {
            "peak_acceleration_g", "peak_displacement_m"} | set(FILE_KEYS) | set(SIZING_CHECK_KEYS)
        return cls(
            bearing=spec, pga_g=doc.get("pga_g"), target_g=doc.get("target_g"), **summary,
            eq10=None if eq is None else Eq10Result(**eq),
            harmonic_check=None if hc is None else HarmonicCheck(
                **{"exact": False, **{k: v for k, v in hc.items() if k != "ground_velocity_mps"}}),
            beta_search=None if bs is None else BetaSearch(
                beta_tol=bs["beta_tol"], scan_step=bs["scan_step"], beta_max=bs["beta_max"],
                capped_at_beta_max=bs["capped_at_beta_max"],
                trace=tuple(BetaTrial(**t) for t in bs["trace"])),
            inputs=doc.get("inputs"), hardware=doc.get("hardware"),
            warnings=tuple(doc.get("warnings") or ()),
            sizing_before_changes=doc.get("sizing_before_changes"),
            verification=doc.get("verification"),
            extra={k: v for k, v in doc.items() if k not in known},
            friction_bounds=_bounds(doc.get("friction_bounds")),
            inertance_bounds=_bounds(doc.get("inertance_bounds")),
            capacity_m=doc.get("capacity_m"), checks=SizingChecks.from_dict(doc),
        )


def _bounds(value: Any) -> tuple[float, float]:
    """Property-bound factors ``(LO, HI)`` of a document (1, 1: nominal only, where not given)."""
    lo, hi = value or (1.0, 1.0)
    return lo, hi


#: the summary values of a design document, in the order written (the Design fields so marked)
SUMMARY_KEYS = tuple(f.name for f in fields(Design) if f.metadata.get("summary"))


def summary_of(spec: BearingSpec) -> dict:
    """The summary values of a design with this bearing, derived from its model (consistent
    friction forms, d from continuity)."""
    from srbdesign.units import G

    model = spec.to_model()
    friction = friction_forms(model.m, spec.srbs, total=model.F_D)
    return {"theta_u_deg": spec.theta_u_deg, "theta_l_deg": spec.theta_l_deg,
            "mu_star": friction.mu_star, "F_D_N": friction.per_bearing, "F_D_total_N": friction.total,
            "constant_acceleration_g": model.constant_acceleration / G,
            "beta": model.beta, "inertance_kg": model.inertance}


def stop_fields(stop) -> dict:
    """The ``bearing`` block keys of an :class:`~srbdesign.core.stops.EndStop` (none for None)."""
    if stop is None:
        return {}
    damping = {"stop_restitution": stop.restitution} if stop.restitution is not None else {"stop_damping": stop.zeta_s}
    return {"stop_m": stop.D_s, "stop_stiffness_N_per_m": stop.k_s, **damping, "stop_rating_N": stop.rating}


def resolved_spec(spec: BearingSpec) -> BearingSpec:
    """``spec`` with the friction forms and R / d resolved by its model."""
    model = spec.to_model()
    friction = friction_forms(model.m, spec.srbs, total=model.F_D)
    return replace(spec, F_D_total_N=friction.total, F_D_N=friction.per_bearing, mu_star=friction.mu_star,
                   arc_radius_m=model.R, arc_range_m=model.d)


def design_of_bearing(bearing: Bearing, *, target_g: float, pga_g: float | None = None,
                      srbs: int = 1) -> Design:
    """A design for a core Bearing given as is (no sizing run): to verify it on records."""
    import math

    friction = friction_forms(bearing.m, srbs, total=bearing.F_D)
    spec = BearingSpec(
        mass_kg=bearing.m, srbs=srbs, theta_u_deg=math.degrees(bearing.theta_u),
        theta_l_deg=math.degrees(bearing.theta_l), F_D_N=friction.per_bearing, F_D_total_N=friction.total,
        mu_star=friction.mu_star, arc_radius_m=bearing.R, arc_range_m=bearing.d,
        roller_mass_ratio=bearing.R_m, beta=bearing.beta, **stop_fields(bearing.stop),
        friction_model=bearing.friction_model, friction_stiffness_N_per_m=bearing.friction_stiffness)
    return Design(bearing=spec, pga_g=pga_g, target_g=target_g, **summary_of(spec))
