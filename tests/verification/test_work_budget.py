"""The work budget holds while a run runs: an end stop's contact and pre-slip's elastic regime.

In contact with an end stop the kernels cut each sub-step to ``1 / (c_s/M + sqrt((k + k_s)/M))``
(docs/end-stops.md), and in pre-slip's elastic regime to ``1 / sqrt((k_0 + k)/M)``: at the bounds
(k_s = 1e12 N/m, zeta_s = 100, M = 100 kg) that is 5e-8 s, and a stop held for most of a 100 s
run takes ~1.5e9 sub-steps (about 20 min of the C kernel), which no estimate before the run can
count, since whether and how long the stop is touched is the response's. The kernels (C and
its Python twins, record and exact eq (16) loops) end such a run at the first sub-step where the
sub-steps taken and the fewest the rest of the run needs (one a later sample interval, a knot
interval's length over h_max) exceed the steps budget, ``STATUS_BUDGET``, which ``simulate``
raises as a BudgetError naming ``SRBDESIGN_MAX_STEPS``. A small budget from the environment keeps
these tests fast in both kernels; the budget only decides that refusal (a run within it is the
same bit for bit), and the count of the fewest still needed is a true lower bound (a budget of
exactly the sub-steps a run takes lets it finish; one fewer refuses it).
"""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest
from typer.testing import CliRunner

from srbdesign.cli import app
from srbdesign.core import Harmonic, SampledExcitation, _kernel, make_bearing, simulate
from srbdesign.core.stops import make_stop
from srbdesign.design.analysis import bearing_from_options
from srbdesign.errors import BudgetError
from srbdesign.units import G

KERNELS = ["c", "python"]
#: the stops at the bounds of their options (k_s 1e12 N/m, zeta_s 100) on a light bearing: c_s/M
#: = 2e7 /s, held by a 1 g sine from t ~ 0.2 s on
LIGHT = dict(m=100.0, theta_u_deg=0.0, theta_l_deg=1.0, mu_star=0.0, R=1.0, R_m=0.0, beta=0.0)


def _extreme():
    b = make_bearing(**LIGHT)
    return b.with_stop(make_stop(b.d, 1e12, damping=100.0))


@pytest.fixture(params=KERNELS)
def kernel(request, monkeypatch):
    if request.param == "c" and _kernel.c_kernel_error() is not None:
        pytest.skip(f"the C kernel is not built: {_kernel.c_kernel_error()}")
    monkeypatch.setenv(_kernel.ENV, request.param)
    return request.param


def test_held_stop_on_the_exact_sine_is_refused(kernel, monkeypatch):
    """The extreme case (100 s: ~1.5e9 sub-steps, ~20 min in C) is refused at a budget of 2000
    sub-steps in both kernels, the message naming the budget, its variable and the stops' cut."""
    monkeypatch.setenv("SRBDESIGN_MAX_STEPS", "2000")
    with pytest.raises(BudgetError) as info:
        simulate(_extreme(), Harmonic(1.0 * G, 2.0, 0.0, 100.0), store_history=False)
    msg = str(info.value)
    assert "SRBDESIGN_MAX_STEPS=" in msg and "budget of 2e+03 integration steps" in msg, msg
    assert "end stops (k_s = 1e+12 N/m, zeta_s = 100)" in msg and "5e-08 s" in msg, msg


def test_held_stop_on_a_record_is_refused_not_stalled(kernel, monkeypatch):
    """The record path: held over a 0.01 s sample the stop takes 2e5 sub-steps there, which its
    stall guard (1e5 a sample) called "no progress" before; it counts sub-steps at the fastest
    rate now, and the budget refuses the run."""
    monkeypatch.setenv("SRBDESIGN_MAX_STEPS", "3000")
    t = np.arange(2001) * 0.01
    rec = SampledExcitation(0.01, G * np.sin(np.pi * t), name="sine")
    with pytest.raises(BudgetError, match="SRBDESIGN_MAX_STEPS=") as info:
        simulate(_extreme(), rec, store_history=False)
    assert "the run of 'sine' (2001 samples)" in str(info.value)
    if kernel == "c":  # past the 1e5 of a sample, where the stall guard used to stop it (0.2 s)
        monkeypatch.setenv("SRBDESIGN_MAX_STEPS", "3e5")
        with pytest.raises(BudgetError, match="budget of 3e[+]05 integration steps"):
            simulate(_extreme(), rec, store_history=False)


def test_preslip_elastic_regime_is_refused(kernel, monkeypatch):
    """Pre-slip friction at its bound (k_0 = 1e10 N/m) under a sine too weak to break away: the
    whole run is elastic, sub-steps of 1/sqrt((k_0 + k)/M) ~ 3e-4 s, ~3e5 in 100 s."""
    monkeypatch.setenv("SRBDESIGN_MAX_STEPS", "2000")
    b = dataclasses.replace(bearing_from_options({}), friction_stiffness=1e10)
    with pytest.raises(BudgetError, match="SRBDESIGN_MAX_STEPS=") as info:
        simulate(b, Harmonic(0.01 * G, 2.0, 0.0, 100.0), store_history=False)
    assert "pre-slip friction (k_0 = 1e+10 N/m)" in str(info.value)


def _moderate():
    """A stop held for a while that finishes in ~3000-5000 sub-steps (fast in Python): c_s/M = 2e3 /s."""
    b = make_bearing(**LIGHT)
    return b.with_stop(make_stop(b.d, 1e6, damping=10.0))


#: the exact sines of the budget's bit test: without a ramp (one knot interval) and with one (the
#: knots at T_0 = 1 s and T = 3 s, so the fewest sub-steps the later interval needs count too)
SINES = {"exact-sine": Harmonic(1.0 * G, 2.0, 0.0, 2.0), "exact-sine-ramped": Harmonic(1.0 * G, 2.0, 1.0, 3.0)}


def _harmonic_run(b, budget, h=SINES["exact-sine"]):
    t, ag = h.knots()
    return _kernel.integrate_harmonic(t, ag, h.A_g, h.T_g, h.ramp_time, b.M, b.c, b.F_D, b.k_arc, b.F_slope,
                                      b.d, True, h.samples(), 0.0, None, b.stop.kernel(b.M), budget=budget)


def _record_run(b, budget):
    t = np.arange(301) * 0.01
    ag = G * np.sin(np.pi * t)
    return _kernel.integrate(t, ag, b.M, b.c, b.F_D, b.k_arc, b.F_slope, b.d, True, 0.0, b.stop.kernel(b.M),
                             budget=budget)


def _fields(k):
    return {f.name: np.asarray(getattr(k, f.name)) for f in dataclasses.fields(k)}


@pytest.mark.parametrize("path", ["exact-sine", "exact-sine-ramped", "record"])
def test_budget_only_decides_refusal(path):
    """A run that takes N sub-steps (in contact for most of them) is the same bit for bit under
    the default budget and under a budget of exactly N (the count of the fewest still needed
    never overshoots), and is refused under N - 1 (the budget holds to the sub-step); the Python
    twin gives the same two results bit for bit (finished and refused)."""
    from srbdesign.core import _pyharmonic, _pykernel

    if _kernel.c_kernel_error() is not None:
        pytest.skip(f"the C kernel is not built: {_kernel.c_kernel_error()}")
    b = _moderate()
    if path in SINES:
        h = SINES[path]
        c_run, py_run = (lambda b, n: _harmonic_run(b, n, h)), (lambda n: _harmonic_twin(_pyharmonic, b, n, h))
    else:
        c_run, py_run = _record_run, (lambda n: _record_twin(_pykernel, b, n))
    full = c_run(b, None)
    n = full.n_substeps
    assert full.status == _kernel.STATUS_OK and full.n_impacts >= 1 and n > 2000
    exact, short = c_run(b, n), c_run(b, n - 1)
    assert _differ(exact, full) == []
    assert short.status == _kernel.STATUS_BUDGET and short.n_substeps <= n  # the refused one counted
    assert short.t_end < full.t_end
    assert _differ(py_run(n), full) == [] and _differ(py_run(n - 1), short) == []


def _differ(a, b):
    """The fields of two KernelResults that are not equal bit for bit."""
    fb = _fields(b)
    return [f for f, v in _fields(a).items() if not np.array_equal(v, fb[f])]


def _harmonic_twin(mod, b, budget, h=SINES["exact-sine"]):
    t, ag = h.knots()
    return mod.integrate_harmonic(t, ag, h.A_g, h.T_g, h.ramp_time, b.M, b.c, b.F_D, b.k_arc, b.F_slope, b.d,
                                  True, h.samples(), 0.0, h.max_substep(np.sqrt(b.k_arc / b.M)),
                                  b.stop.kernel(b.M), 0.0, budget)


def _record_twin(mod, b, budget):
    t = np.arange(301) * 0.01
    ag = G * np.sin(np.pi * t)
    return mod.integrate(t, ag, b.M, b.c, b.F_D, b.k_arc, b.F_slope, b.d, True, 0.0, b.stop.kernel(b.M), None,
                         0.0, budget)


def test_run_within_the_budget_is_unaffected(monkeypatch):
    """simulate under a budget of just what the run takes gives the default budget's Response
    (the kernel in use; the twins' equality under a budget is test_budget_only_decides_refusal's)."""
    b = _moderate()
    h = Harmonic(1.0 * G, 2.0, 0.0, 2.0)
    ref = simulate(b, h)
    monkeypatch.setenv("SRBDESIGN_MAX_STEPS", str(ref.n_substeps))
    r = simulate(b, h)
    assert r.n_substeps == ref.n_substeps and r.impacts == ref.impacts >= 1
    assert np.array_equal(r.x, ref.x) and np.array_equal(r.a_abs, ref.a_abs)
    assert (r.peak_acceleration, r.stop_work, r.input_work) == (ref.peak_acceleration, ref.stop_work,
                                                                ref.input_work)


@pytest.mark.parametrize("kernel", KERNELS)
def test_without_stop_or_preslip_the_exact_path_counts_no_running_budget(kernel, monkeypatch):
    """Without a stop or pre-slip no sub-step is cut below h_max, and the count before the run
    (T / h_max) holds the work; events start new sub-steps (here 407 against 320 counted), so a
    budget between the two must still let the run finish, bit for bit as under the default (the
    running budget, as the record loop's, applies only where a stop or pre-slip cuts sub-steps)."""
    if kernel == "c" and _kernel.c_kernel_error() is not None:
        pytest.skip(_kernel.c_kernel_error())
    monkeypatch.setenv("SRBDESIGN_KERNEL", kernel)
    b = make_bearing(m=1000.0, theta_u_deg=0.5, theta_l_deg=1.0, mu_star=0.1, R=0.5)
    h = Harmonic(0.4 * G, 1.0, 2.0, 40.0)
    ref = simulate(b, h, store_history=False)
    counted = h.duration / h.max_substep(np.sqrt(b.k_arc / b.M))
    assert ref.n_substeps > counted + 20  # the events' extra sub-steps
    monkeypatch.setenv("SRBDESIGN_MAX_STEPS", str(int(counted) + 10))
    r = simulate(b, h, store_history=False)
    assert (r.n_substeps, r.peak_displacement, r.peak_acceleration) == (ref.n_substeps, ref.peak_displacement,
                                                                        ref.peak_acceleration)


def test_cli_refuses_with_exit_1_and_one_line(monkeypatch):
    """``analyze harmonic`` with the stop options at their bounds: exit 1, ``Error:`` and the
    budget's variable on one line, no traceback."""
    monkeypatch.setenv("SRBDESIGN_MAX_STEPS", "5000")
    args = ["analyze", "harmonic", "--amplitude", "1", "--period", "2", "--ramp-time", "0", "--duration", "100", "--samples-per-cycle", "16",
            "--mass", "100", "--theta-u", "0", "--theta-l", "1", "--friction-ratio", "0", "--arc-radius", "1",
            "--stop", "0.0175", "--stop-stiffness", "1e12", "--stop-damping", "100", "--json"]
    r = CliRunner().invoke(app, args)
    assert r.exit_code == 1, r.output
    line = r.stderr.strip()
    assert line.startswith("Error: the eq (16) run") and "\n" not in line and "Traceback" not in r.stderr, line
    assert "SRBDESIGN_MAX_STEPS=" in line and "end stops" in line, line


def test_the_residual_analysis_shares_one_budget(monkeypatch):
    """The residual displacement runs the record, then zero tails of 15, 15, 30 and 60 s: one
    request, counted together before it runs (check_samples), so its runs share one work budget.
    With pre-slip (k_0 = 1e10 N/m: elastic sub-steps of 1/sqrt((k_0 + k)/M) = 0.3 ms) after a
    0.3 g sine of 5 s they take 626 + 46 944 + 48 000 + 96 298 + 193 159 = 385 027 sub-steps
    (measured, C kernel): each run fits a budget of 2e5, their sum does not, so it is refused,
    naming SRBDESIGN_MAX_STEPS with a value that covers the sum; under 4e5 the same analysis
    finishes with the default budget's result (the budget decides refusal only). C kernel only:
    the Python twin takes ~30 s here (the twins' budget equality is test_budget_only_decides_refusal's)."""
    from srbdesign.core import SampledExcitation
    from srbdesign.core.checks import residual_displacement

    if _kernel.c_kernel_error() is not None:
        pytest.skip(_kernel.c_kernel_error())
    monkeypatch.setenv("SRBDESIGN_KERNEL", "c")
    b = dataclasses.replace(bearing_from_options({}), friction_stiffness=1e10)
    t = np.arange(501) * 0.01
    rec = SampledExcitation(0.01, 0.3 * G * np.sin(2 * np.pi * t), name="sine")
    ref = residual_displacement(b, rec)
    monkeypatch.setenv("SRBDESIGN_MAX_STEPS", "2e5")
    with pytest.raises(BudgetError, match="SRBDESIGN_MAX_STEPS") as err:
        residual_displacement(b, rec)
    suggested = float(str(err.value).rsplit("SRBDESIGN_MAX_STEPS=", 1)[1].split()[0].rstrip(";,."))
    assert suggested >= 385_027
    monkeypatch.setenv("SRBDESIGN_MAX_STEPS", "4e5")
    assert residual_displacement(b, rec) == ref
