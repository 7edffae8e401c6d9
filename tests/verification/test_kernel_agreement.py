"""The two kernels agree: the compiled C kernel and its plain-Python fallback.

An independent-implementation check in the sense of the verification table: ``_pykernel`` is
a separate port of the algorithm of ``_ckernel.c`` (the fallback where no C compiler is found),
run on the same eq (16) harmonic (sampled, and exact: ``_ckernel_harmonic.inc.c`` against
``_pyharmonic``) and record cases, over random bearings (SRB, IRM-SRB with a
roller mass, ARI-SRB with an inerter, frictionless) and real PEER records where available.

Tolerance 1e-12 relative on the peaks and exact event counts: both kernels do the same IEEE
double operations in the same order (no fused multiply-add on either side), so they differ only
where the C library's cos/sin/tan/atan and Python's ``math`` (which calls it) could differ by
an ulp on another platform; one ulp at an event time moves a peak by ~1e-16 relative, and
1e-12 leaves room for a few such ulps to grow along a run while catching any change of branch.
This is the test cibuildwheel runs on every built wheel.
"""

from __future__ import annotations

import numpy as np
import pytest

from records_fixtures import PEER_DIR, manifest_rows
from srbdesign.core import Harmonic, SampledExcitation, _kernel, _pyharmonic, _pykernel, make_bearing
from srbdesign.units import G

PEAKS = ("peak_acceleration", "peak_displacement", "peak_velocity", "peak_relative_acceleration",
         "input_work", "friction_work")
RTOL = 1e-12


@pytest.fixture(autouse=True, scope="module")
def c_kernel():
    """The compiled kernel must be there (it is in every wheel); skip in a no-compiler install."""
    error = _kernel.c_kernel_error()
    if error is not None:
        pytest.skip(error)


def random_bearing(rng, kind: str):
    """A random admissible bearing of one kind: srb, irm (roller mass), ari (inerter), frictionless."""
    kw = dict(m=float(rng.uniform(200.0, 5e4)), theta_u_deg=float(rng.choice([0.0, 1.0])),
              theta_l_deg=float(rng.uniform(1.0, 8.0)), mu_star=float(rng.uniform(0.01, 0.12)),
              R=float(rng.uniform(0.05, 0.8)))
    if kind == "irm":
        kw["R_m"] = float(rng.uniform(0.005, 0.2))
    elif kind == "ari":
        kw.update(R_m=0.005, beta=float(rng.uniform(0.05, 1.5)))
    elif kind == "frictionless":
        kw.update(mu_star=0.0, beta=float(rng.uniform(0.0, 0.5)))
    return make_bearing(**kw)


def agree(b, excitation):
    """Both kernels on one case: the sampled path, or for an exact Harmonic the closed-form one
    (``_ckernel_harmonic.inc.c`` against ``_pyharmonic``)."""
    if isinstance(excitation, Harmonic) and excitation.exact:
        t, ag = excitation.knots()
        args = (t, ag, excitation.A_g, excitation.T_g, excitation.ramp_time, b.M, b.c, b.F_D,
                b.k_arc, b.F_slope, b.d, False)
        c = _kernel.integrate_harmonic(*args)
        p = _pyharmonic.integrate_harmonic(*args)
    else:
        t, ag = excitation.samples()
        args = (np.asarray(t, float), np.asarray(ag, float), b.M, b.c, b.F_D, b.k_arc, b.F_slope, b.d, False)
        c = _kernel._c_integrate(*args)
        p = _pykernel.integrate(*args)
    assert c.status == p.status == _kernel.STATUS_OK
    for name in PEAKS:
        vc, vp = getattr(c, name), getattr(p, name)
        assert abs(vc - vp) <= RTOL * max(abs(vc), 1e-300), (name, vc, vp)
    for code in _kernel.EVENT_NAMES:
        assert np.count_nonzero(c.event_kind == code) == np.count_nonzero(p.event_kind == code)
    return c


CASES = [(kind, seed) for kind in ("srb", "irm", "ari", "frictionless") for seed in range(3)]


@pytest.mark.parametrize("exact", [False, True], ids=["sampled", "exact"])
@pytest.mark.parametrize("kind,seed", CASES, ids=[f"{k}-{s}" for k, s in CASES])
def test_harmonic(kind, seed, exact):
    rng = np.random.default_rng(seed)
    b = random_bearing(rng, kind)
    T_g = float(rng.uniform(0.3, 3.0))
    h = Harmonic(float(rng.uniform(0.05, 1.0)) * G, T_g, 2.0 * T_g, 8.0 * T_g, samples_per_cycle=200,
                 exact=exact)
    agree(b, h)


@pytest.mark.parametrize("kind,seed", CASES, ids=[f"{k}-{s}" for k, s in CASES])
def test_synthetic_record(kind, seed):
    rng = np.random.default_rng(100 + seed)
    b = random_bearing(rng, kind)
    smooth = int(rng.integers(1, 12))
    a = np.convolve(rng.standard_normal(3000), np.ones(smooth) / smooth, mode="same")
    a[rng.integers(0, a.size, size=300)] = 0.0  # flat stretches: stick and breakaway at samples
    r = agree(b, SampledExcitation(0.01, a / np.abs(a).max() * float(rng.uniform(0.05, 1.2)) * G))
    assert r.event_t.size > 0  # the case moved the bearing


def _peer_params():
    rows = manifest_rows()[::10]
    if not rows:
        return [pytest.param(None, id="no-shared", marks=pytest.mark.skip(
            reason=f"PEER records not found at {PEER_DIR}"))]
    return [pytest.param(row, id=row["id"]) for row in rows]


@pytest.mark.shared
@pytest.mark.parametrize("row", _peer_params())
def test_peer_record(row):
    from srbdesign.io import read_at2

    rec = read_at2(PEER_DIR / row["file"])
    for kind in ("irm", "ari"):
        b = random_bearing(np.random.default_rng(len(row["id"])), kind)
        agree(b, SampledExcitation(rec.dt_s, np.asarray(rec.acceleration_g) * G))


@pytest.mark.parametrize("kind", ["srb", "irm", "ari", "frictionless"])
def test_exact_harmonic_histories(kind):
    """The history rows of the exact path (evaluated inside the sub-steps that cover them): the same rows from both kernels, to RTOL of each history's peak."""
    rng = np.random.default_rng(7)
    b = random_bearing(rng, kind)
    T_g = float(rng.uniform(0.3, 3.0))
    h = Harmonic(float(rng.uniform(0.05, 1.0)) * G, T_g, 2.0 * T_g, 8.0 * T_g, samples_per_cycle=200)
    t, ag = h.knots()
    args = (t, ag, h.A_g, h.T_g, h.ramp_time, b.M, b.c, b.F_D, b.k_arc, b.F_slope, b.d, True, h.samples())
    c, p = _kernel.integrate_harmonic(*args), _pyharmonic.integrate_harmonic(*args)
    assert c.t.size == p.t.size > h.samples()[0].size  # every grid row and the events
    for name in ("t", "x", "v", "a_abs", "event_t", "event_x", "event_v"):
        vc, vp = getattr(c, name), getattr(p, name)
        assert np.all(np.abs(vc - vp) <= RTOL * max(np.abs(vc).max(), 1e-300)), name
    assert np.array_equal(c.event_kind, p.event_kind)


@pytest.mark.parametrize("exact", [False, True], ids=["sampled", "exact"])
@pytest.mark.parametrize("kind", ["srb", "ari"])
def test_stop_above(kind, exact):
    """``stop_above`` (the sizing's early stop): both kernels stop at the same sub-step
    with the same values (1e-12 as above), and a stopped run is a prefix of the full run: its
    peak acceleration lies in (stop_above, full peak] and it made fewer sub-steps; a run that
    never passes its stop_above is the full run itself (bit for bit)."""
    b = random_bearing(np.random.default_rng(11), kind)
    h = Harmonic(0.4 * G, 0.7, 6.0, 30.0, exact=exact)
    full = agree(b, h)
    if exact:
        t, ag = h.knots()
        args = (t, ag, h.A_g, h.T_g, h.ramp_time, b.M, b.c, b.F_D, b.k_arc, b.F_slope, b.d, False)
        runs = (lambda s: _kernel.integrate_harmonic(*args, stop_above=s),
                lambda s: _pyharmonic.integrate_harmonic(*args, stop_above=s))
    else:
        t, ag = h.samples()
        args = (np.asarray(t, float), np.asarray(ag, float), b.M, b.c, b.F_D, b.k_arc, b.F_slope, b.d, False)
        runs = (lambda s: _kernel._c_integrate(*args, s), lambda s: _pykernel.integrate(*args, s))
    stop = 0.5 * full.peak_acceleration
    c, p = (run(stop) for run in runs)
    assert c.status == p.status == _kernel.STATUS_STOPPED
    assert c.n_substeps == p.n_substeps < full.n_substeps
    for name in PEAKS:
        vc, vp = getattr(c, name), getattr(p, name)
        assert abs(vc - vp) <= RTOL * max(abs(vc), 1e-300), (name, vc, vp)
    assert stop < c.peak_acceleration <= full.peak_acceleration
    for s in (0.0, float("inf"), full.peak_acceleration):
        same = runs[0](s)
        assert same.status == _kernel.STATUS_OK
        assert same.peak_acceleration == full.peak_acceleration
        assert same.peak_displacement == full.peak_displacement


# --- vertical ground motion (_ckernel_vertical.inc.c against _pyvertical) --------------------------

VERTICAL_FIELDS = ("t_lift_off", "s_end", "t_end")


def agree_vertical(b, dt, a, z, normal, store=False):
    """Both kernels under a vertical ``z`` [m/s^2] (gravity ratio ``1 + z/g``): RTOL on the peaks,
    the energies and the vertical work, exact event counts, the lift-off time and end ratio."""
    from srbdesign.core import _pyvertical

    t = np.arange(a.size) * dt
    args = (t, np.asarray(a, float), (G + np.asarray(z, float)) / G, normal, b.M, b.c, b.F_D, b.k_arc,
            b.F_slope, b.d, store)
    c = _kernel._c_integrate_vertical(*args)
    p = _pyvertical.integrate_vertical(*args)
    assert c.status == p.status in (_kernel.STATUS_OK, _kernel.STATUS_LIFT_OFF)
    for name in (*PEAKS, "vertical_work"):
        vc, vp = getattr(c, name), getattr(p, name)
        assert abs(vc - vp) <= RTOL * max(abs(vc), 1e-300), (name, vc, vp)
    for name in VERTICAL_FIELDS:
        assert getattr(c, name) == getattr(p, name), name
    for code in _kernel.EVENT_NAMES:
        assert np.count_nonzero(c.event_kind == code) == np.count_nonzero(p.event_kind == code)
    if store:
        for name in ("t", "x", "v", "a_abs", "event_t", "event_x", "event_v"):
            vc, vp = getattr(c, name), getattr(p, name)
            assert vc.size == vp.size and np.all(np.abs(vc - vp) <= RTOL * max(np.abs(vc).max(), 1e-300)), name
    return c


@pytest.mark.parametrize("normal", [False, True], ids=["constant", "normal"])
@pytest.mark.parametrize("kind,seed", CASES, ids=[f"{k}-{s}" for k, s in CASES])
def test_vertical_synthetic_record(kind, seed, normal):
    """Random bearings under random horizontal and vertical noise (the vertical up to 1.3 g, so
    that some runs end in lift-off), with histories on the first seed."""
    rng = np.random.default_rng(200 + seed)
    b = random_bearing(rng, kind)
    smooth = int(rng.integers(1, 12))
    a = np.convolve(rng.standard_normal(2000), np.ones(smooth) / smooth, mode="same")
    a[rng.integers(0, a.size, size=200)] = 0.0  # flat stretches: stick and breakaway at samples
    z = np.convolve(rng.standard_normal(2000), np.ones(smooth) / smooth, mode="same")
    r = agree_vertical(b, 0.01, a / np.abs(a).max() * float(rng.uniform(0.05, 1.2)) * G,
                       z / np.abs(z).max() * float(rng.uniform(0.1, 1.3)) * G, normal, store=seed == 0)
    assert r.event_t.size > 0


def _vertical_params():
    from vertical_cases import vertical_rows

    rows = vertical_rows()[::5]
    if not rows:
        return [pytest.param(None, id="no-shared", marks=pytest.mark.skip(
            reason="shared vertical records not found (../shared/records/vertical)"))]
    return [pytest.param(row, id=row["id"]) for row in rows]


@pytest.mark.shared
@pytest.mark.parametrize("row", _vertical_params())
def test_vertical_real_record(row):
    """Real three-component records (the shared PEER verticals), both friction models."""
    from vertical_cases import three_component

    dt, a, z = three_component(row)
    b = random_bearing(np.random.default_rng(len(row["id"])), "ari")
    for normal in (False, True):
        agree_vertical(b, dt, a, z, normal)


@pytest.mark.parametrize("normal", [False, True], ids=["constant", "normal"])
def test_vertical_stop_above(normal):
    """``stop_above`` under a vertical: both kernels stop at the same sub-step with the same values
    (RTOL as above), a prefix of the full run (fewer sub-steps, peak in (stop, full peak])."""
    from srbdesign.core import _pyvertical

    b = random_bearing(np.random.default_rng(11), "ari")
    rng = np.random.default_rng(12)
    a = np.convolve(rng.standard_normal(3000), np.ones(6) / 6, mode="same")
    z = np.convolve(rng.standard_normal(3000), np.ones(6) / 6, mode="same")
    full = agree_vertical(b, 0.01, a / np.abs(a).max() * 0.6 * G, z / np.abs(z).max() * 0.5 * G, normal)
    t = np.arange(a.size) * 0.01
    args = (t, a / np.abs(a).max() * 0.6 * G, (G + z / np.abs(z).max() * 0.5 * G) / G, normal, b.M, b.c, b.F_D,
            b.k_arc, b.F_slope, b.d, False, 0.5 * full.peak_acceleration)
    c, p = _kernel._c_integrate_vertical(*args), _pyvertical.integrate_vertical(*args)
    assert c.status == p.status == _kernel.STATUS_STOPPED
    assert c.n_substeps == p.n_substeps < full.n_substeps
    for name in (*PEAKS, "vertical_work", "s_end", "t_end"):
        vc, vp = getattr(c, name), getattr(p, name)
        assert abs(vc - vp) <= RTOL * max(abs(vc), 1e-300), (name, vc, vp)
    assert 0.5 * full.peak_acceleration < c.peak_acceleration <= full.peak_acceleration
def _bitwise(p, c):
    """Every field of two KernelResults equal bit for bit (arrays and scalars)."""
    return [f for f in p.__dataclass_fields__
            if not np.array_equal(np.asarray(getattr(p, f)), np.asarray(getattr(c, f)))]


@pytest.mark.parametrize("k0", [1e5, 1e7, 1e9])
@pytest.mark.parametrize("kind,seed", CASES[::2], ids=[f"{k}-{s}" for k, s in CASES[::2]])
def test_preslip_record_bit_identical(kind, seed, k0):
    """Pre-slip friction (_ckernel_preslip.inc.c against _pypreslip) on a record, histories kept:
    every output bit for bit (same operations in the same order; this platform's libm is the
    one both call)."""
    rng = np.random.default_rng(seed)
    b = random_bearing(rng, kind)
    a = np.convolve(rng.standard_normal(600), np.ones(5) / 5, mode="same")
    a = a / np.abs(a).max() * float(rng.uniform(0.1, 0.8)) * G
    t = np.arange(a.size) * 0.01
    args = (t, a, b.M, b.c, b.F_D, b.k_arc, b.F_slope, b.d, True)
    assert _bitwise(_pykernel.integrate(*args, k0=k0), _kernel._c_integrate(*args, k0=k0)) == []


@pytest.mark.parametrize("k0", [1e5, 1e8])
@pytest.mark.parametrize("kind", ["srb", "ari"])
def test_preslip_exact_harmonic_bit_identical(kind, k0):
    """The exact eq (16) path with pre-slip friction (_ckernel_harmonic.inc.c + _ckernel_preslip.inc.c
    against _pyharmonic + _pypreslip), histories on a 200-a-cycle grid: bit for bit."""
    b = random_bearing(np.random.default_rng(7), kind)
    h = Harmonic(0.4 * G, 0.8, 2.4, 6.4, samples_per_cycle=200)
    t, ag = h.knots()
    args = (t, ag, h.A_g, h.T_g, h.ramp_time, b.M, b.c, b.F_D, b.k_arc, b.F_slope, b.d, True, h.samples())
    c = _kernel.integrate_harmonic(*args, k0=k0)
    p = _pyharmonic.integrate_harmonic(*args, 0.0, None, None, k0)
    assert c.event_t.size > 0 and _bitwise(p, c) == []


def test_preslip_absent_is_coulomb_bit_for_bit():
    """k_0 absent (0) takes the Coulomb branches only: both kernels give today's result, and the
    C kernel's k0=0 equals its call without the argument."""
    b = random_bearing(np.random.default_rng(3), "ari")
    a = np.convolve(np.random.default_rng(3).standard_normal(500), np.ones(5) / 5, mode="same") * G
    t = np.arange(a.size) * 0.01
    args = (t, a, b.M, b.c, b.F_D, b.k_arc, b.F_slope, b.d, True)
    c = _kernel._c_integrate(*args)
    assert _bitwise(_kernel._c_integrate(*args, k0=0.0), c) == []
    assert _bitwise(_pykernel.integrate(*args), c) == []
