"""The design checks an engineer signs (ASCE 7-16 Chapter 17), in edge units: property-bound cases, the
displacement capacity, the residual displacement, the restoring force (ASCE 7 section 17.2.4.4
form) and the inerter force; and the "design checks" table of ``size``, ``verify`` and the report.

The numerics are in :mod:`srbdesign.core.checks` and :func:`srbdesign.core.beta_search.find_beta_interval`;
this module turns their results into frozen edge-unit records and table rows.
"""

from __future__ import annotations

import inspect
from dataclasses import dataclass, fields
from typing import Any, Mapping, Sequence

from srbdesign.core.checks import RestoringForceCheck, inerter_demand
from srbdesign.core.models import PropertyCase, property_cases

#: Said wherever the restoring-force check is shown (ASCE 7-16 Chapter 17).
CONSTANT_FORCE_NOTE = (
    "an SRB is a constant-force system in its sloped range (eq 20): once D/2 > d the restoring force "
    "at D equals that at D/2, so the ASCE 7 17.2.4.4 check is not met by construction; the residual "
    "displacement after the records (verify) is the evidence of re-centring to bring instead")


def cases_of(friction_bounds: Sequence[float], inertance_bounds: Sequence[float]) -> tuple[PropertyCase, ...]:
    """The property cases of the bounds (factors [-]): ``nominal`` and every corner."""
    (f_lo, f_hi), (b_lo, b_hi) = friction_bounds, inertance_bounds
    return property_cases((f_lo, f_hi), (b_lo, b_hi))


@dataclass(frozen=True)
class CaseResult:
    """One property case's peaks: factors on F_D and b [-], peak acceleration [g], displacement
    [m] and inerter force [N] (None where not computed)."""

    name: str
    friction_factor: float
    inertance_factor: float
    peak_acceleration_g: float
    peak_displacement_m: float
    peak_inerter_force_N: float | None = None
    residual_displacement_m: float | None = None  #: |x_u| at rest after a record [m] (verify)
    residual_settled: bool | None = None  #: None: no residual computed (size)

    def to_dict(self) -> dict:
        doc = {f.name: getattr(self, f.name) for f in fields(self)}
        if self.residual_settled is None:
            del doc["residual_displacement_m"], doc["residual_settled"]
        return doc


#: the keys of :func:`governing`, the first two always there (inerter_force with an inerter force)
GOVERNING_KEYS = ("acceleration", "displacement", "inerter_force")


def governing(cases: Sequence[CaseResult]) -> dict:
    """The names of the cases with the largest peak acceleration and displacement (and inerter force)."""
    out = {"acceleration": max(cases, key=lambda c: c.peak_acceleration_g).name,
           "displacement": max(cases, key=lambda c: c.peak_displacement_m).name}
    forces = [(force, c.name) for c in cases if (force := c.peak_inerter_force_N) is not None]
    if forces:
        out["inerter_force"] = max(forces, key=lambda fc: fc[0])[1]
    return out


@dataclass(frozen=True)
class InerterForce:
    """Inerter and hardware demand of a response (eqs 19-22): ``b max|x_u''|`` [N], the peak
    relative velocity [m/s] and, with gear radii, the flywheel torque [N m] and speed [rad/s]."""

    peak_inerter_force_N: float
    peak_relative_velocity_mps: float
    flywheel_torque_Nm: float | None = None
    flywheel_speed_rad_s: float | None = None

    def to_dict(self) -> dict:
        doc: dict[str, float | None] = {"peak_inerter_force_N": self.peak_inerter_force_N,
                                        "peak_relative_velocity_mps": self.peak_relative_velocity_mps}
        if self.flywheel_torque_Nm is not None:
            doc.update(flywheel_torque_Nm=self.flywheel_torque_Nm,
                       flywheel_speed_rad_s=self.flywheel_speed_rad_s)
        return doc

    @classmethod
    def of(cls, response, excitation, gear_radii=None) -> "InerterForce":
        """From an integrator response (its exact peaks) and its excitation."""
        dem = inerter_demand(response, excitation, gear_radii=gear_radii)
        fw = dem.flywheel
        return cls(dem.peak_inerter_force, dem.peak_relative_velocity,
                   None if fw is None else fw.peak_torque, None if fw is None else fw.peak_angular_speed)

    @classmethod
    def worst(cls, forces: Sequence["InerterForce"]) -> "InerterForce":
        """The largest of each peak over several responses."""
        def top(name):
            vals = [getattr(f, name) for f in forces if getattr(f, name) is not None]
            return max(vals) if vals else None
        return cls(*(top(f.name) for f in fields(cls)))


def restoring_force_doc(chk: RestoringForceCheck) -> dict:
    """The ``restoring_force`` block: ``{D_m, F_D_over_W, F_half_over_W, delta_over_W, required, met,
    constant_force}`` (forces over W = m g [-])."""
    return {f.name: getattr(chk, f.name) for f in fields(chk)}


def _row(check: str, value: float | None, limit: float | None, unit: str, status: str,
         note: str | None = None) -> dict:
    row: dict[str, Any] = {"check": check, "value": value, "limit": limit, "unit": unit, "status": status}
    if note:
        row["note"] = note
    return row


#: the keys of a "design checks" row, the parameters of the one function that makes rows, and
#: how many of them every row has (``note`` only where there is one)
CHECK_ROW_KEYS = tuple(inspect.signature(_row).parameters)
CHECK_ROW_REQUIRED = sum(p.default is p.empty for p in inspect.signature(_row).parameters.values())


def _pass(value: float, limit: float) -> str:
    return "pass" if value <= limit else "fail"


def limit_row(check: str, value: float, limit: float | None, unit: str, note: str | None = None) -> dict:
    """A "design checks" row of ``value`` against ``limit`` (``pass`` / ``fail``; ``reported``
    with the ``note`` where no limit is given)."""
    if limit is None:
        return _row(check, value, None, unit, "reported", note)
    return _row(check, value, limit, unit, _pass(value, limit))


def format_check_row(row: Mapping) -> tuple[str, str, str, str]:
    """A "design checks" row as text: (check, value, limit, status), e.g. ``<= 0.1 g``."""
    unit = "x W" if row["unit"] == "W" else row["unit"]
    value = "-" if row["value"] is None else f"{row['value']:.4g} {unit}"
    sign = ">= " if row["status"] in ("met", "not met") else "<= "
    limit = "-" if row["limit"] is None else f"{sign}{row['limit']:.4g} {unit}"
    status = row["status"].upper() if row["status"] in ("fail", "not met") else row["status"]
    return row["check"], value, limit, status


def check_notes(rows: Sequence[Mapping]) -> list[str]:
    """The notes under a "design checks" table, one per row that has one."""
    return [f"{r['check']}: {r['note']}" for r in rows if r.get("note")]


def check_rows(*, accelerations: Sequence[tuple[str, float]], limit_g: float,
               displacement_m: float, capacity_m: float | None,
               restoring_force: Mapping | None, inerter_force_N: float | None,
               residual_m: float | None = None, residual_limit_m: float | None = None,
               residual_checked: bool = False, arc_range_m: float | None = None,
               stop_force_N: float | None = None, stop_rating_N: float | None = None) -> list[dict]:
    """The "design checks" table: ``{check, value, limit, unit, status[, note]}`` rows, status
    ``pass`` / ``fail`` (a limit), ``met`` / ``not met`` (the restoring force) or ``reported``
    (no limit given). ``accelerations``: (case name, peak [g]) against ``limit_g`` [g].
    ``stop_force_N``: the peak end-stop force [N] (None: no stops) against ``stop_rating_N``."""
    rows = [_row(f"acceleration ({name})", acc, limit_g, "g", _pass(acc, limit_g))
            for name, acc in accelerations]
    if capacity_m is None:
        rows.append(_row("displacement (required capacity)", displacement_m, None, "m", "reported",
                         "no --capacity given: the governing peak is the capacity the bearing needs"))
    else:
        rows.append(_row("displacement / capacity", displacement_m, capacity_m, "m",
                         _pass(displacement_m, capacity_m)))
    if residual_checked:
        if residual_m is None:
            rows.append(_row("residual displacement", None, residual_limit_m, "m",
                             "fail" if residual_limit_m is not None else "reported",
                             "the bearing did not come to rest within the time limit"))
        elif residual_limit_m is None:
            rows.append(_row("residual displacement", residual_m, None, "m", "reported"))
        else:
            rows.append(_row("residual displacement", residual_m, residual_limit_m, "m",
                             _pass(residual_m, residual_limit_m)))
    if restoring_force is not None:
        rf = restoring_force
        note = None
        if not rf["met"]:
            note = CONSTANT_FORCE_NOTE
            if rf["constant_force"] and arc_range_m is not None:
                note = f"D/2 = {rf['D_m'] / 2:.4g} m > d = {arc_range_m:.4g} m: " + note
        rows.append(_row(f"restoring force at D = {rf['D_m']:.4g} m (ASCE 7 17.2.4.4 form)",
                         rf["delta_over_W"], rf["required"], "W", "met" if rf["met"] else "not met", note))
    if stop_force_N is not None:
        if stop_rating_N is None:
            rows.append(_row("stop force", stop_force_N, None, "N", "reported",
                             "no --stop-rating given: the peak force the stops and their bumpers must carry"))
        else:
            rows.append(_row("stop force", stop_force_N, stop_rating_N, "N", _pass(stop_force_N, stop_rating_N)))
    if inerter_force_N is not None:
        rows.append(_row("inerter force b max|x_u''|", inerter_force_N, None, "N", "reported",
                         "the force the rack, gears and flywheel shaft must carry (eq 19)"))
    return rows





def _field_values(cls: type, doc: Mapping) -> dict[str, Any]:
    """The fields of dataclass ``cls`` read from a checked document (None where absent)."""
    return {f.name: doc.get(f.name) for f in fields(cls)}


@dataclass(frozen=True)
class SizingChecks:
    """The checks of a sizing run at the design beta (ASCE 7-16 Chapter 17).

    beta_interval : ``(beta_min, beta_max)`` [-] (beta_min None without a capacity); cases : each
    property case's harmonic peaks; governing : ``{acceleration, displacement, inerter_force: case}``;
    required_capacity_m : the governing peak displacement [m]; restoring_force : the
    :func:`restoring_force_doc` block at D = that peak; inerter : the governing inerter demand;
    design_checks : the table rows (:func:`check_rows`).
    """

    beta_interval: tuple[float | None, float]
    cases: tuple[CaseResult, ...]
    governing: Mapping
    required_capacity_m: float
    restoring_force: Mapping
    inerter: InerterForce
    design_checks: tuple[Mapping, ...]

    def to_dict(self) -> dict:
        return {"beta_interval": list(self.beta_interval), "cases": [c.to_dict() for c in self.cases],
                "governing": dict(self.governing), "required_capacity_m": self.required_capacity_m,
                "restoring_force": dict(self.restoring_force), **self.inerter.to_dict(),
                "design_checks": [dict(r) for r in self.design_checks]}

    @classmethod
    def from_dict(cls, doc: Mapping) -> "SizingChecks | None":
        """From a design document (None when it has no checks: an older file, or a changed bearing)."""
        if "cases" not in doc:
            return None
        return cls(tuple(doc["beta_interval"]), tuple(CaseResult(**c) for c in doc["cases"]),
                   dict(doc["governing"]), doc["required_capacity_m"], dict(doc["restoring_force"]),
                   InerterForce(**_field_values(InerterForce, doc)),
                   tuple(dict(r) for r in doc["design_checks"]))


#: the top-level keys of the design checks in a design document, in the order written
#: (:meth:`SizingChecks.to_dict`: the inerter's fields flat among them)
SIZING_CHECK_KEYS = tuple(name for f in fields(SizingChecks)
                          for name in ((g.name for g in fields(InerterForce)) if f.name == "inerter" else (f.name,)))


def worst_residual(cases: Sequence[CaseResult]) -> float | None:
    """The largest residual displacement [m] over cases; None when one did not come to rest."""
    if not all(c.residual_settled for c in cases):
        return None
    return max(r for c in cases if (r := c.residual_displacement_m) is not None)
