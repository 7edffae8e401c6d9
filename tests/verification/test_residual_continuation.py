"""The residual analysis continues the record's run over the zero tail, bit for bit the rerun.

:func:`srbdesign.core.checks.residual_displacement` analyses the zeros after a record from the
record run's end state (``Response.end_state``, the kernel's whole state at a sample: x, x',
stick/slip direction, range, end-stop side and contact) instead of rerunning ``record + zeros``
from rest. The kernel is causal (a sample interval sees its two samples and the state at its
start), so both must agree exactly: here ``==`` on floats, no tolerance, against the previous
rerun-from-rest algorithm kept below as the reference, on the shared PEER records, several
bearings (recentring, not recentring, ending in motion, with an end stop) and the property
cases; and the continued kernel runs C == Python bit for bit.
"""

from __future__ import annotations

import math
from dataclasses import fields

import numpy as np
import pytest

from srbdesign.core import SampledExcitation, _kernel, make_bearing, simulate
from srbdesign.core.checks import RESIDUAL_CHUNK, RESIDUAL_TIME_LIMIT, Residual, residual_displacement
from srbdesign.core.models import NOMINAL, property_cases, restoring_force
from srbdesign.core.stops import make_stop
from srbdesign.io.at2 import read_at2

#: (shared PEER file, scale): long and short records, near- and far-field, pulse-like
RECORDS = [("FF-1_RSN6_IMPVALL.I_I-ELC180.AT2", 1.0), ("FF-12_RSN1111_KOBE_NIS000.AT2", 0.5),
           ("FF-21_RSN1485_CHICHI_TCU045-N.AT2", 1.0), ("FF-10_RSN1003_NORTHR_STN020.AT2", 2.0)]

#: bearings: recentring, not recentring (friction above the slope), low friction (ends moving,
#: long free vibration), Table 1 with an inerter, and one with an end stop beyond the arc range
BEARINGS = {
    "recentring": dict(m=1000.0, theta_l_deg=8.0, mu_star=0.02, R=0.1, R_m=0.005, beta=0.3),
    "non-recentring": dict(m=1000.0, theta_l_deg=5.0, mu_star=0.0561, R=0.1, R_m=0.005, beta=0.3),
    "low-friction": dict(m=1000.0, theta_l_deg=3.0, mu_star=0.0004, R=0.1, R_m=0.005, beta=0.0),
    "frictionless": dict(m=1000.0, theta_l_deg=3.0, mu_star=0.0, R=0.1, R_m=0.005, beta=0.2),
    "table1": dict(m=1000.0, theta_u_deg=0.0, theta_l_deg=3.0, F_D=550.0, R=0.1, d=0.0105, beta=0.5),
}


def rerun_from_rest(bearing, record, time_limit=RESIDUAL_TIME_LIMIT, chunk=RESIDUAL_CHUNK) -> tuple[Residual, int]:
    """The previous algorithm: ``record + zeros`` run from rest, the zero tail doubled until
    rest; returns the residual and the number of runs of the record it took."""
    free, runs = min(chunk, time_limit), 0
    while True:
        n_free = int(math.ceil(free / record.dt - 1e-9))
        accel = np.concatenate([record.accel, np.zeros(n_free)])
        r = simulate(bearing, SampledExcitation(record.dt, accel, record.name), store_history=False)
        runs += 1
        free_time = n_free * record.dt
        last_stick = r.event_kind.size > 0 and r.events[-1].kind == "stick"
        at_rest = (last_stick or r.event_kind.size == 0) and r.v_end == 0.0
        if at_rest and abs(restoring_force(bearing, r.x_end)) <= bearing.F_D:
            t_rest = float(r.event_t[-1]) if last_stick else 0.0
            return Residual(True, abs(r.x_end), r.x_end, t_rest, r.x_end, r.v_end, free_time, time_limit), runs
        if free >= time_limit:
            return Residual(False, None, None, None, r.x_end, r.v_end, free_time, time_limit), runs
        free = min(2.0 * free, time_limit)


def _record(peer, name, scale, n_max=None) -> SampledExcitation:
    rec = read_at2(peer / name)
    a = rec.acceleration_mps2 * scale
    return SampledExcitation(rec.dt_s, a if n_max is None else a[:n_max], rec.name)


def _bearings():
    out = []
    for name, kw in BEARINGS.items():
        out.append((name, make_bearing(**kw)))
    out.append(("stop", make_bearing(**BEARINGS["recentring"]).with_stop(make_stop(0.06, 2e6, damping=0.1))))
    for case in property_cases((0.85, 1.2), (0.8, 1.2)):
        if case != NOMINAL:
            out.append((f"recentring-{case.name}", case.apply(make_bearing(**BEARINGS["recentring"]))))
    return out


def test_residual_continued_is_the_rerun_on_records(shared_peer_dir):
    """Every (record, bearing): the continued residual == the rerun's, given the record's run
    and without it; and at least some cases end in motion (the zero tail analysed, up to several
    doublings), some held at once, and one does not settle, so every branch is covered."""
    from srbdesign.core.checks import _held_after

    reruns = held = unsettled = moving = 0
    cases = 0
    for name, scale in RECORDS:
        rec = _record(shared_peer_dir, name, scale)
        for label, b in _bearings():
            ref, runs = rerun_from_rest(b, rec)
            run = simulate(b, rec, store_history=False)
            got = residual_displacement(b, rec, response=run)
            assert got == ref, (name, label, got, ref)
            assert residual_displacement(b, rec) == ref, (name, label)
            cases += 1
            reruns += runs
            is_held = _held_after(b, rec, run)
            held += is_held
            moving += not is_held and run.v_end != 0.0
            unsettled += not ref.settled
    print(f"{cases} cases: {held} held at the record's end, {moving} moving there, {unsettled} unsettled, "
          f"{reruns} record runs by the rerun algorithm")
    assert cases == len(RECORDS) * len(_bearings())
    assert reruns > cases   # the chunk had to double somewhere
    assert unsettled >= 1 and held >= 1 and moving >= 1


@pytest.mark.parametrize("split", [1, 137, 1000, 2499])
def test_split_run_is_the_whole_run(shared_peer_dir, split):
    """A record split at sample ``split``: the second part from the first part's end state ends
    where the whole run does (x, x', regime, range, stop state) and logs the whole run's events
    after the split, bit for bit."""
    rec = _record(shared_peer_dir, RECORDS[0][0], 1.5, n_max=2500)
    t, ag = rec.samples()
    for label, b in _bearings()[:5]:
        stop = None if b.stop is None else b.stop.kernel(b.M)
        args = (b.M, b.c, b.F_D, b.k_arc, b.F_slope, b.d, False)
        whole = _kernel.integrate(t, ag, *args, stop=stop)
        first = _kernel.integrate(t[:split + 1], ag[:split + 1], *args, stop=stop)
        rest = _kernel.integrate(t[split:], ag[split:], *args, stop=stop, start=first.end_state(float(t[split])))
        assert rest.end_state(float(t[-1])) == whole.end_state(float(t[-1])), label
        after = whole.event_t > t[split]
        keep = rest.event_t > t[split]
        for a, c in ((whole.event_t, rest.event_t), (whole.event_kind, rest.event_kind),
                     (whole.event_x, rest.event_x), (whole.event_v, rest.event_v)):
            np.testing.assert_array_equal(a[after], c[keep])


def test_continued_run_c_is_python(shared_peer_dir, monkeypatch):
    """The continued kernel run, C and Python: every field of the result equal bit for bit."""
    if _kernel.c_kernel_error() is not None:
        pytest.skip("the C kernel is not built")
    rec = _record(shared_peer_dir, RECORDS[1][0], 1.0, n_max=1500)
    t, ag = rec.samples()
    split = 600
    for label, b in _bearings()[:5]:
        stop = None if b.stop is None else b.stop.kernel(b.M)
        args = (b.M, b.c, b.F_D, b.k_arc, b.F_slope, b.d, False)
        out = {}
        for which in ("c", "python"):
            monkeypatch.setenv(_kernel.ENV, which)
            first = _kernel.integrate(t[:split + 1], ag[:split + 1], *args, stop=stop)
            out[which] = (first, _kernel.integrate(t[split:], ag[split:], *args, stop=stop,
                                                   start=first.end_state(float(t[split]))))
        for kc, kp in zip(out["c"], out["python"]):
            for f in fields(kc):
                a, p = getattr(kc, f.name), getattr(kp, f.name)
                if isinstance(a, np.ndarray):
                    np.testing.assert_array_equal(a, p, err_msg=f"{label} {f.name}")
                else:
                    assert a == p, (label, f.name, a, p)


def test_start_state_is_checked():
    """A given state starts at its own time and keeps no histories."""
    t, ag = np.arange(3.0) * 0.01, np.zeros(3)
    start = _kernel.KernelState(0.5, 0.0, 0.0, 0, 0)
    with pytest.raises(ValueError, match="starts at its time 0.5"):
        _kernel.integrate(t, ag, 1000.0, 0.0, 100.0, 1e4, 500.0, 0.01, False, start=start)
    with pytest.raises(ValueError, match="keeps no histories"):
        _kernel.integrate(t, ag, 1000.0, 0.0, 100.0, 1e4, 500.0, 0.01, True, start=_kernel.KernelState(0.0, 0, 0, 0, 0))


@pytest.mark.parametrize("seed", range(24))
def test_residual_continued_is_the_rerun_random(seed):
    """Random bearings (slope, friction from none to above the slope, inerter, some with an end
    stop) under random band-limited records that end at any level (mid-motion, mid-pulse,
    non-zero last sample): the continued residual == the rerun's, bit for bit."""
    rng = np.random.default_rng(seed)
    kw = dict(m=1000.0, theta_l_deg=float(rng.uniform(2.0, 9.0)), mu_star=float(rng.choice([0.0, rng.uniform(0.0, 0.08)])),
              R=0.1, R_m=0.005, beta=float(rng.uniform(0.0, 0.6)))
    b = make_bearing(**kw)
    if seed % 4 == 3:
        b = b.with_stop(make_stop(float(rng.uniform(0.02, 0.08)), 1e6, damping=float(rng.uniform(0.0, 0.3))))
    dt = float(rng.choice([0.005, 0.01, 0.02]))
    n = int(rng.integers(50, 1500))
    a = np.convolve(rng.normal(0.0, 3.0, n), np.ones(8) / 8.0, mode="same")
    rec = SampledExcitation(dt, a, f"random-{seed}")
    ref, _ = rerun_from_rest(b, rec, time_limit=40.0, chunk=2.0)
    assert residual_displacement(b, rec, time_limit=40.0, chunk=2.0,
                                 response=simulate(b, rec, store_history=False)) == ref
    assert residual_displacement(b, rec, time_limit=40.0, chunk=2.0) == ref


@pytest.mark.parametrize("seed", [0, 3, 5])
def test_residual_continued_python_kernel_is_c(seed, monkeypatch):
    """The whole continued residual analysis under the Python kernel == under the C one."""
    if _kernel.c_kernel_error() is not None:
        pytest.skip("the C kernel is not built")
    rng = np.random.default_rng(100 + seed)
    b = make_bearing(m=1000.0, theta_l_deg=float(rng.uniform(2.0, 9.0)), mu_star=float(rng.uniform(0.005, 0.06)),
                     R=0.1, R_m=0.005, beta=0.3)
    if seed == 3:
        b = b.with_stop(make_stop(0.03, 1e6, damping=0.1))
    rec = SampledExcitation(0.01, np.convolve(rng.normal(0.0, 3.0, 400), np.ones(8) / 8.0, mode="same"))
    got = {}
    for which in ("c", "python"):
        monkeypatch.setenv(_kernel.ENV, which)
        got[which] = residual_displacement(b, rec, time_limit=20.0, chunk=1.0,
                                           response=simulate(b, rec, store_history=False))
    assert got["c"] == got["python"]
