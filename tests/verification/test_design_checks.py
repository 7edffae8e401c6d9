"""Design checks (ASCE 7-16 Chapter 17; srbdesign.core.checks, find_beta_interval, eq 10 at upper-bound friction).

Sources: the paper's equations (10)-(22) and its Section 4 design example; ASCE 7 section 17.2.4.4
for the form of the restoring-force check; closed forms of the linear oscillator for the inerter
force. Each test states its tolerance and why.
"""

from __future__ import annotations

import math
import re
from types import SimpleNamespace

import numpy as np
import pytest

from srbdesign.core import Harmonic, SampledExcitation, make_bearing, simulate
from srbdesign.core.beta_search import find_beta_interval, find_max_beta
from srbdesign.core.checks import inerter_demand, residual_displacement, restoring_force_check
from srbdesign.core.eq10 import fixed_eq10_excess, solve_eq10
from srbdesign.core.models import NOMINAL, PropertyCase, property_cases, restoring_force
from srbdesign.errors import DesignError, ParameterError
from srbdesign.units import G

BOUNDS = dict(friction_bounds=(0.85, 1.2), inertance_bounds=(0.9, 1.1))


@pytest.fixture(scope="module")
def design_example():
    """Section 4: 4 t on four SRBs, PGA 0.4 g, target 0.1 g -> theta_l = 5 deg, F_D = 550 N each;
    R = 0.1 m and R_m = 0.005 as `srbdesign size --pga 0.4 --target 0.1` (docs/design.md); beta from eq (16)
    at T_g = 0.5 s."""
    sol = solve_eq10(target=0.1 * G, m=4000.0, n_srbs=4)
    b = make_bearing(m=4000.0, theta_l_deg=math.degrees(sol.theta_l), F_D=sol.F_D_total, R=0.1, R_m=0.005)
    h = Harmonic(0.4 * G, 0.5)
    search = find_max_beta(b, h, 0.1 * G)
    return b, h, search


# --- restoring force (ASCE 7 section 17.2.4.4 form) -------------------------------------------

def test_restoring_force_design_example(design_example):
    """ASCE 7-16 17.2.4.4 form: D = 0.0213 m, d = 0.0175 m gives 0.0439 - 0.0268 = 0.017 < 0.025: not met.
    The forces over W are recomputed here from the paper's equations: sloped range (eq 20)
    (theta_u+theta_l)/2 + R_m theta_l/2 at D; arc range with one plate flat (eq 22)
    (1 + R_m) (D/2)/(4R) at D/2. Computed vs equations: 1e-14 (same arithmetic, other order);
    vs the printed values: half a unit of the last printed digit."""
    b, h, search = design_example
    D = simulate(b.with_beta(search.beta), h, store_history=False).peak_displacement
    assert D == pytest.approx(0.0213, abs=5e-5) and b.d == pytest.approx(0.0175, abs=5e-5)
    chk = restoring_force_check(b.with_beta(search.beta), D)
    theta = b.theta_l
    assert chk.F_D_over_W == pytest.approx(0.5 * theta + 0.5 * 0.005 * theta, rel=1e-14)
    assert chk.F_half_over_W == pytest.approx((1 + 0.005) * (D / 2) / (4 * 0.1), rel=1e-14)
    assert chk.F_D_over_W == pytest.approx(0.0439, abs=5e-5)
    assert chk.F_half_over_W == pytest.approx(0.0268, abs=5e-5)
    assert chk.delta_over_W == pytest.approx(0.017, abs=5e-4)
    assert chk.required == 0.025 and not chk.met and not chk.constant_force


def test_restoring_force_constant_in_sloped_range():
    """Once D/2 > d both forces are the eq (20) plateau: delta = 0 exactly, not met by construction."""
    b = make_bearing(m=1000.0, theta_l_deg=5.0, R=0.1, R_m=0.005)
    chk = restoring_force_check(b, 3 * b.d)
    assert chk.delta_over_W == 0.0 and chk.constant_force and not chk.met
    # just past d with a steep slope (12 deg, d continuous): F_r(D/2) is about half the plateau,
    # delta = 0.1047 (1 - 0.505) = 0.0518 >= 0.025: met
    steep = make_bearing(m=1000.0, theta_l_deg=12.0, R=0.1)
    D = 1.01 * steep.d
    ok = restoring_force_check(steep, D)
    assert ok.met and ok.delta_over_W == pytest.approx(
        (restoring_force(steep, D) - restoring_force(steep, D / 2)) / (1000 * G), rel=1e-14)


# --- property bounds ---------------------------------------------------------------------------

@pytest.mark.parametrize("fb, ib, names", [
    ((1, 1), (1, 1), ["nominal"]),
    ((0.85, 1.2), (1, 1), ["nominal", "friction-lo", "friction-hi"]),
    ((1, 1), (0.9, 1.1), ["nominal", "inertance-lo", "inertance-hi"]),
    ((1, 1.2), (1, 1), ["nominal", "friction-hi"]),
    ((0.85, 1.2), (0.9, 1.1), ["nominal", "friction-lo/inertance-lo", "friction-lo/inertance-hi",
                               "friction-hi/inertance-lo", "friction-hi/inertance-hi"]),
    ((1, 1.2), (0.9, 1.1), ["nominal", "friction-lo/inertance-lo", "friction-lo/inertance-hi",
                            "friction-hi/inertance-lo", "friction-hi/inertance-hi"]),
])
def test_property_cases_names(fb, ib, names):
    """ASCE 7-16 17.2.8.4: nominal plus every corner, no duplicate of nominal, trivial bounds left out of names."""
    cases = property_cases(fb, ib)
    assert [c.name for c in cases] == names
    assert len({(c.friction_factor, c.inertance_factor) for c in cases}) == len(cases)
    for c in cases[1:]:
        assert c.friction_factor in fb and c.inertance_factor in ib


def test_property_case_bearing():
    """A case's bearing: F_D times the friction factor, b = beta m times the inertance factor (exact)."""
    b = make_bearing(m=1000.0, theta_l_deg=5.0, F_D=550.0, R=0.1, R_m=0.005, beta=0.3)
    c = PropertyCase("friction-hi/inertance-lo", 1.2, 0.9).apply(b)
    assert c.F_D == 550.0 * 1.2 and c.inertance == pytest.approx(0.3 * 0.9 * 1000.0, rel=1e-15)
    assert (c.m, c.theta_l, c.R, c.d, c.R_m) == (b.m, b.theta_l, b.R, b.d, b.R_m)
    assert NOMINAL.apply(b) == b


# --- eq (10) at upper-bound friction -----------------------------------------------------------

def test_eq10_at_upper_friction_solves_the_slope():
    """g (theta_u+theta_l)/2 + HI F_D/m <= target with the slope rounded down to 0.5 deg; one step
    more would exceed it. The friction returned is the nominal one (exact)."""
    sol = solve_eq10(target=0.1 * G, m=1000.0, friction_factor=1.2)
    mu = 550.0 / (1000.0 * G)
    assert sol.F_D_total == pytest.approx(550.0, rel=1e-15) and sol.friction_factor == 1.2
    assert sol.upper_bound_acceleration == pytest.approx(G * sol.theta_l / 2 + 1.2 * mu * G, rel=1e-15)
    assert sol.upper_bound_acceleration <= 0.1 * G
    assert G * (sol.theta_l + math.radians(0.5)) / 2 + 1.2 * mu * G > 0.1 * G


def test_eq10_at_upper_friction_solves_the_friction():
    """Slope given: the nominal friction is such that HI F_D/m fills the target (round-off)."""
    sol = solve_eq10(target=0.1 * G, m=1000.0, theta_l=math.radians(3.0), friction_factor=1.5)
    assert G * math.radians(3.0) / 2 + 1.5 * sol.F_D_total / 1000.0 == pytest.approx(0.1 * G, rel=1e-14)
    assert sol.upper_bound_acceleration == pytest.approx(0.1 * G, rel=1e-14)


def test_eq10_default_friction_fails_at_hi_1_8():
    """Eq (10) at upper-bound friction: 0.0561 x 1.8 = 0.101 g > 0.1 g: a DesignError naming the largest friction ratio
    that can, here (0.1 - 0.5 deg in rad / 2) / 1.8 rounded down to 4 digits; that ratio works and
    one unit more in its 4th digit does not."""
    step = math.radians(0.5)
    mu_max = (0.1 - step / 2) / 1.8
    shown = math.floor(mu_max * 1e5) / 1e5
    with pytest.raises(DesignError, match=re.escape(
            f"the largest friction ratio that can meet it is mu* = {shown:.4g} (--friction-ratio)")):
        solve_eq10(target=0.1 * G, m=1000.0, friction_factor=1.8)
    ok = solve_eq10(target=0.1 * G, m=1000.0, mu_star=shown, friction_factor=1.8)
    assert ok.theta_l == pytest.approx(step, rel=1e-12) and ok.upper_bound_acceleration <= 0.1 * G
    with pytest.raises(DesignError, match="upper-bound friction"):
        solve_eq10(target=0.1 * G, m=1000.0, mu_star=shown + 1e-5, friction_factor=1.8)


@pytest.mark.parametrize("hi, target_g", [(1.2, 0.1), (1.0, 0.09)], ids=["upper-bound", "nominal"])
def test_eq10_slope_and_friction_both_fixed_is_not_refused(hi, target_g):
    """Eq (10) with nothing solved for is not a lower bound on the ARI-SRB's peak (the inerter
    lowers the sloped-range term, eqs 20-22), so theta_l = 5 deg, mu* = 0.0561 fixed (eq 10 =
    0.111 g at HI 1.2, 0.0997 g nominal, above the target) are returned unsolved, and
    ``fixed_eq10_excess`` is eq (10) at HI minus the target (round-off: 1e-15 relative)."""
    theta = math.radians(5.0)
    sol = solve_eq10(target=target_g * G, m=1000.0, theta_l=theta, mu_star=0.0561, friction_factor=hi)
    assert sol.solved == "none" and sol.theta_l == theta and sol.mu_star == pytest.approx(0.0561, rel=1e-15)
    excess = fixed_eq10_excess(sol, target_g * G)
    assert excess == pytest.approx(G * (theta / 2 + hi * 0.0561 - target_g), rel=1e-12) and excess > 0
    # within the target (to the 1e-9 of a target derived from the same slope and friction): no excess
    assert fixed_eq10_excess(sol, sol.upper_bound_acceleration) == 0.0
    assert fixed_eq10_excess(sol, sol.upper_bound_acceleration * (1 - 1e-10)) == 0.0


def test_sloped_range_plateau_at_hi_friction():
    """Eq (10) at HI friction: an SRB (R_m = 0, beta = 0) in its sloped range transmits exactly
    g theta/2 + HI F_D/m; in the arc range (d continuous) and in stick it transmits less, so the
    run's peak is the plateau. Round-off of the closed form: 1e-12 relative."""
    b = make_bearing(m=1000.0, theta_l_deg=5.0, mu_star=0.0561, R=0.1)
    hi = PropertyCase("friction-hi", 1.2).apply(b)
    r = simulate(hi, Harmonic(0.4 * G, 1.0))
    assert r.left_arc_range
    assert r.peak_acceleration == pytest.approx(G * b.theta_l / 2 + 1.2 * b.F_D / b.m, rel=1e-12)
    sloped = (np.abs(r.x) > b.d) & (np.sign(r.x) == np.sign(r.v))
    assert np.abs(r.a_abs[sloped]).max() == pytest.approx(G * b.theta_l / 2 + 1.2 * b.F_D / b.m, rel=1e-12)


# --- beta interval over cases and capacity -----------------------------------------------------

@pytest.fixture(scope="module")
def interval(design_example):
    b, h, _ = design_example
    cases = property_cases(**BOUNDS)
    return b, h, cases, find_beta_interval(b, h, 0.1 * G, cases, capacity=0.025)


def test_beta_interval_brackets_target_and_capacity(interval):
    """beta_max meets the target in every case and beta_max + beta_tol fails in one; beta_min meets
    the capacity in every case and beta_min - beta_tol exceeds it in one (independent runs)."""
    b, h, cases, res = interval
    tol = 1e-3
    assert res.beta == res.beta_max and res.beta_min is not None and res.beta_min < res.beta_max

    def peaks(beta):
        rs = [simulate(c.apply(b.with_beta(beta)), h, store_history=False) for c in cases]
        return [r.peak_acceleration for r in rs], [r.peak_displacement for r in rs]

    acc, _ = peaks(res.beta_max)
    assert max(acc) <= 0.1 * G
    assert max(peaks(res.beta_max + tol)[0]) > 0.1 * G
    _, disp = peaks(res.beta_min)
    assert max(disp) <= 0.025
    assert max(peaks(res.beta_min - tol)[1]) > 0.025
    assert [r.case for r in res.at_design] == [c.name for c in cases]
    assert [r.peak_acceleration for r in res.at_design] == acc


def test_beta_interval_governing_and_run_count(interval, design_example):
    """At the design beta the most friction and inertance governs the acceleration (both raise it
    near the upper crossing) and the least governs the displacement (Section 3.2.1: it falls with
    beta; friction dissipates). Runs are reused: fewer than 5 cases x the nominal search's runs."""
    _, _, cases, res = interval
    assert res.governing_acceleration == "friction-hi/inertance-hi"
    assert res.governing_displacement == "friction-lo/inertance-lo"
    assert res.required_capacity == max(r.peak_displacement for r in res.at_design)
    b, h, search = design_example
    assert res.runs == len({(r.case, r.beta) for r in res.trace})  # no run made twice
    target_only = find_beta_interval(b, h, 0.1 * G, cases)
    assert target_only.beta == res.beta
    assert target_only.runs < len(cases) * len(search.trace)


@pytest.mark.parametrize("capacity", [None, 0.025], ids=["target", "target+capacity"])
def test_early_stop_finds_the_same_interval(interval, capacity):
    """Early-stopped feasibility runs decide exactly as full ones: a run stops only once
    its running peak, a lower bound of the full peak, exceeds the target. So the same betas, the
    same runs in the same order, bit-identical design runs, and every run that is not stopped
    equal to the full search's; the stopped ones are infeasible with fewer sub-steps spent."""
    b, h, cases, _ = interval
    full = find_beta_interval(b, h, 0.1 * G, cases, capacity=capacity)
    fast = find_beta_interval(b, h, 0.1 * G, cases, capacity=capacity, early_stop=True)
    assert (fast.beta, fast.beta_min, fast.beta_max) == (full.beta, full.beta_min, full.beta_max)
    assert fast.at_design == full.at_design
    assert [(r.case, r.beta) for r in fast.trace] == [(r.case, r.beta) for r in full.trace]
    stopped = [r for r in fast.trace if r.stopped]
    assert stopped and all(r.peak_acceleration > 0.1 * G for r in stopped)
    for f, s in zip(full.trace, fast.trace):
        assert s == f if not s.stopped else s.peak_acceleration <= f.peak_acceleration


def test_nominal_interval_is_find_max_beta(design_example):
    """With the nominal case only, the interval search is the Section 4 search (same betas)."""
    b, h, search = design_example
    res = find_beta_interval(b, h, 0.1 * G)
    assert res.beta == search.beta and res.beta_min is None
    assert [r.beta for r in res.trace] == [p.beta for p in search.trace]


def test_empty_interval_names_both_limits(interval):
    """A capacity below the displacement at the target's beta_max: DesignError with both limits."""
    b, h, cases, res = interval
    with pytest.raises(DesignError, match=r"the target 0\.1 g needs beta <= [0-9.]+, the capacity "
                                          r"0\.020 m needs beta >= [0-9.]+: no beta meets both"):
        find_beta_interval(b, h, 0.1 * G, cases, capacity=0.020)


# --- residual displacement ---------------------------------------------------------------------

def pulse(a: float, t_pulse: float, t_total: float, dt: float = 0.01) -> SampledExcitation:
    t = np.arange(int(round(t_total / dt)) + 1) * dt
    return SampledExcitation(dt, np.where((t > 0) & (t < t_pulse), a, 0.0), "pulse")


@pytest.mark.parametrize("theta_l, mu", [(5.0, 0.0561), (8.0, 0.02)], ids=["non-recentring", "recentring"])
def test_residual_is_the_rest_position(theta_l, mu):
    """The residual is where the integrator leaves the bearing: the last stick event's x of an
    independent run with a long zero tail (exact equality: the same closed-form steps), held by
    friction (|F_r(x)| <= F_D); chunked extension gives the same answer as one long tail."""
    b = make_bearing(m=1000.0, theta_l_deg=theta_l, mu_star=mu, R=0.1, R_m=0.005, beta=0.3)
    rec = pulse(2.0, 0.3, 0.3)       # the record ends while the bearing moves
    res = residual_displacement(b, rec, chunk=0.1)
    assert res.settled and res.free_time > 0.1 and res.t_rest > 0.4   # the chunk had to grow
    long = SampledExcitation(rec.dt, np.concatenate([rec.accel, np.zeros(6000)]))
    r = simulate(b, long)
    stick = [e for e in r.events if e.kind == "stick"][-1]
    assert r.events[-1] == stick and r.v_end == 0.0
    assert res.x_rest == stick.x == r.x_end and res.residual_displacement == abs(stick.x)
    assert res.t_rest == stick.t
    assert abs(restoring_force(b, res.x_rest)) <= b.F_D
    if b.recentres:   # a recentring bearing can only rest in the arc range, |k x| <= F_D
        assert res.residual_displacement <= b.F_D / b.k_arc


@pytest.mark.parametrize("theta_l, mu", [(5.0, 0.0561), (8.0, 0.02), (3.0, 0.08)])
@pytest.mark.parametrize("amplitude, t_pulse, t_total", [(2.0, 0.3, 0.3), (2.0, 0.3, 6.0), (0.3, 1.0, 4.0),
                                                         (4.0, 0.8, 3.0)])
def test_residual_from_the_records_own_run_is_the_rerun(theta_l, mu, amplitude, t_pulse, t_total):
    """Given the record's own run, residual_displacement skips the rerun from rest where the
    run ends stuck and held over the zero tail, and gives the rerun's values bit for bit (the
    kernel is causal, so the rerun repeats the run to the record's end and adds no event);
    where the record ends while the bearing moves it reruns."""
    b = make_bearing(m=1000.0, theta_l_deg=theta_l, mu_star=mu, R=0.1, R_m=0.005, beta=0.3)
    rec = pulse(amplitude, t_pulse, t_total)
    run = simulate(b, rec, store_history=False)
    assert residual_displacement(b, rec, response=run) == residual_displacement(b, rec)


def test_residual_rerun_only_where_the_record_ends_in_motion():
    """Both branches of the test above: a recentring bearing at rest after a quiet tail is held
    (no rerun); a record that ends while the bearing moves is not."""
    from srbdesign.core.checks import _held_after

    b = make_bearing(m=1000.0, theta_l_deg=8.0, mu_star=0.02, R=0.1, R_m=0.005, beta=0.3)
    quiet, moving = pulse(2.0, 0.3, 6.0), pulse(2.0, 0.3, 0.3)
    assert _held_after(b, quiet, simulate(b, quiet, store_history=False))
    assert not _held_after(b, moving, simulate(b, moving, store_history=False))


def test_frictionless_never_settles():
    """F_D = 0: nothing can hold the bearing off centre and nothing dissipates: it never sticks."""
    b = make_bearing(m=1000.0, theta_l_deg=5.0, mu_star=0.0, R=0.1, R_m=0.005, beta=0.3)
    res = residual_displacement(b, pulse(3.0, 0.5, 2.0), time_limit=20.0, chunk=5.0)
    assert not res.settled and res.residual_displacement is None and res.x_rest is None
    assert res.free_time == pytest.approx(20.0, abs=0.01) and res.v_end != 0.0


# --- inerter and hardware demand -------------------------------------------------------------

def test_inerter_force_frictionless_arc_range():
    """Frictionless, in the arc range the bearing is linear: M x'' + k x = -c x_g'' (eqs 20/22).
    Driven at w = 10 Omega (Omega = sqrt(k/M)) by eq (16), the steady state is x = X sin(w t),
    X = c A_g / (M (w^2 - Omega^2)), so the inerter force is b X w^2 and the velocity X w.
    Tolerance: the ramp leaves a free oscillation of amplitude at most 2|gamma|,
    gamma = 2 (c A_g/M) w / (T_0 (w^2 - Omega^2)^2) (the t sin(wt) particular solution at t = 0 and
    at T_0, where sin(w T_0) = 0), adding at most b Omega^2 2|gamma| to the force (Omega 2|gamma|
    to the velocity); sampling at 800 points a cycle adds < 1e-5 relative (1 - cos(pi/800) at the
    samples, sinc^2 of the piecewise-linear sine), allowed as 1e-4."""
    b = make_bearing(m=1000.0, theta_l_deg=5.0, mu_star=0.0, R=0.1, R_m=0.005, beta=0.3)
    Om = math.sqrt(b.k_arc / b.M)
    w = 10.0 * Om
    h = Harmonic(0.5 * G, 2 * math.pi / w)
    r = simulate(b, h)
    assert not r.left_arc_range
    F0, D2 = b.c * h.A_g / b.M, w * w - Om * Om
    X = F0 / D2
    gamma = 2 * F0 * w / (h.ramp_time * D2 * D2)
    dem = inerter_demand(r, h)
    force = b.inertance * X * w * w
    assert abs(dem.peak_inerter_force - force) <= b.inertance * Om**2 * 2 * gamma + 1e-4 * force
    assert abs(dem.peak_relative_velocity - X * w) <= Om * 2 * gamma + 1e-4 * X * w


def test_flywheel_demand_is_eq19():
    """Eq (19) with J = m_I r_fw^2/2: at the peak speed the flywheel's kinetic energy is b v^2/2, and
    the torque J alpha with alpha = gamma_m x_u''/r_fw equals b x_u'' r_fw/gamma_m (round-off)."""
    b = make_bearing(m=1000.0, theta_l_deg=5.0, mu_star=0.0561, R=0.1, R_m=0.005, beta=0.3)
    h = Harmonic(0.4 * G, 0.5)
    radii = (0.12, 0.02, 0.025, 0.15)
    dem = inerter_demand(simulate(b, h), h, gear_radii=radii)
    fw = dem.flywheel
    J = 0.5 * fw.flywheel_mass * radii[3] ** 2
    assert fw.gamma_m == pytest.approx(0.12 * 0.15 / (0.02 * 0.025), rel=1e-15)
    assert 0.5 * J * fw.peak_angular_speed**2 == pytest.approx(0.5 * b.inertance * dem.peak_relative_velocity**2, rel=1e-13)
    assert fw.peak_torque == pytest.approx(J * fw.gamma_m * dem.peak_relative_acceleration / radii[3], rel=1e-13)


def test_inerter_demand_takes_the_exact_fields():
    """The response's exact peaks are used as they are (no history needed); a response without
    them (not made by simulate) is refused rather than read off its histories."""
    b = make_bearing(m=1000.0, theta_l_deg=5.0, R=0.1, beta=0.3)
    resp = SimpleNamespace(bearing=b, peak_relative_acceleration=2.0, peak_velocity=0.25,
                           t=np.empty(0))
    dem = inerter_demand(resp, Harmonic(0.4 * G, 0.5))
    assert dem.peak_inerter_force == 300.0 * 2.0 and dem.peak_relative_velocity == 0.25
    with pytest.raises(ParameterError, match="no exact peaks"):
        inerter_demand(SimpleNamespace(bearing=b, peak_relative_acceleration=None, peak_velocity=None),
                       Harmonic(0.4 * G, 0.5))


# --- bad input ---------------------------------------------------------------------------------

@pytest.mark.parametrize("call, match", [
    (lambda: property_cases((1.2, 0.9)), r"friction_bounds = \(1\.2, 0\.9\): expected factors LO,HI with 0 < LO <= 1 <= HI"),
    (lambda: property_cases((1, 1), (0.0, 1.1)), r"inertance_bounds = \(0\.0, 1\.1\)"),
    (lambda: property_cases((1, 1), "x"), r"inertance_bounds = 'x': expected two factors LO,HI"),
    (lambda: restoring_force_check(make_bearing(m=1.0, theta_l_deg=5.0, R=0.1), 0.0),
     r"D \(design displacement\) = 0\.0: expected a positive displacement \[m\]"),
    (lambda: residual_displacement(make_bearing(m=1.0, theta_l_deg=5.0, R=0.1), pulse(1.0, 0.1, 0.2),
                                   time_limit=-1.0), r"residual time limit = -1\.0"),
    (lambda: solve_eq10(target=1.0, m=1.0, friction_factor=0.8), r"friction factor \(upper friction bound\) = 0\.8"),
    (lambda: find_beta_interval(make_bearing(m=1.0, theta_l_deg=5.0, R=0.1), Harmonic(3.0, 0.5), 1.0,
                                capacity=-0.01), r"^capacity = -0\.01"),
    (lambda: find_beta_interval(make_bearing(m=1.0, theta_l_deg=5.0, R=0.1), Harmonic(3.0, 0.5), 1.0,
                                (NOMINAL, NOMINAL)), r"each named once"),
])
def test_bad_input(call, match):
    """A ParameterError naming the value and what was expected (never a wrong number)."""
    from srbdesign.errors import ParameterError
    with pytest.raises(ParameterError, match=match):
        call()


def test_residual_tail_is_refused_by_the_budget_before_allocating():
    """review: a record at dt = 1e-300 s built np.zeros(ceil(15 / dt)) (ValueError); the longest
    tail (time_limit / dt samples) is now checked against srbdesign.budgets first."""
    from srbdesign.errors import BudgetError
    with pytest.raises(BudgetError, match=r"residual-displacement analysis .*'pulse'.*SRBDESIGN_MAX_STEPS="):
        residual_displacement(make_bearing(m=1.0, theta_l_deg=5.0, R=0.1), pulse(1.0, 1e-9, 2e-9, dt=1e-12))

