"""The blocked response spectra give the bits of the time-ordered algorithm they replaced.

Source: the algorithm itself. ``srbdesign.core.spectrum`` builds the Nigam-Jennings forcing, runs
the modal scan and takes the peaks in the block layout (L, p, nb); below is an independent copy
of the algorithm as it stood before (forcing in time order (p, m), zero padding, transposed block
copy, back to time order, peaks over the full complex arrays), kept here as the reference. The
change only moves data and reorders exact operations (max, abs, copies); every rounded operation
(numpy's complex multiply and add, exp) runs on the same operands, so the tolerance is zero:
``np.array_equal`` on sd, psv, psa, sa, RotD100 and the SDOF histories (and the sign bits of the
histories, which array_equal does not see).
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from records_fixtures import SHARED, require_peer_dir
from srbdesign.core import spectrum as sp
from srbdesign.io.at2 import read_at2
from srbdesign.units import G

# ---- the reference: the algorithm before the block layout, copied unchanged -----------------

REF_SCAN_SAMPLES = 2_000_000


def ref_scan(sdt, f):
    p, m = f.shape
    L = max(1, math.isqrt(m))
    nb = -(-m // L)
    fb = np.zeros((p, nb * L), dtype=complex)
    fb[:, :m] = f
    fb = np.ascontiguousarray(fb.reshape(p, nb, L).transpose(2, 0, 1))  # (L, p, nb)
    lam = np.exp(sdt)[:, None]
    for j in range(1, L):
        fb[j] += lam * fb[j - 1]
    carry = np.zeros((nb, p), dtype=complex)
    ends = np.ascontiguousarray(fb[L - 1].T)
    lam_l = np.exp(sdt * L)
    for k in range(1, nb):
        carry[k] = lam_l * carry[k - 1] + ends[k - 1]
    fb += np.exp(np.arange(1, L + 1)[:, None, None] * sdt[None, :, None]) * carry.T[None]
    r = fb.transpose(1, 2, 0).reshape(p, nb * L)
    q = np.zeros((p, m + 1), dtype=complex)
    q[:, 1:] = r[:, :m]
    return q


def ref_modal_histories(acc, omega, zeta, dt, scan_samples=REF_SCAN_SAMPLES):
    a, b = sp.nigam_jennings_coefficients(omega, zeta, dt)
    wd = omega * math.sqrt(1.0 - zeta**2)
    s = -zeta * omega + 1j * wd
    w = np.stack([-np.conj(s), np.ones_like(s)], axis=-1) / (2j * wd)[:, None]
    g0 = np.einsum("ni,ni->n", w, b[..., :, 0])
    g1 = np.einsum("ni,ni->n", w, b[..., :, 1])
    group = max(1, scan_samples // acc.size)
    for lo in range(0, omega.size, group):
        sl = slice(lo, lo + group)
        f = g0[sl, None] * acc[None, :-1] + g1[sl, None] * acc[None, 1:]
        yield sl, ref_scan(s[sl] * dt, f), s[sl, None]


def ref_response_spectrum(acc, dt, periods, damping):
    acc = np.ascontiguousarray(np.asarray(acc, dtype=float).reshape(-1))
    periods = np.asarray(periods, dtype=float).reshape(-1)
    pga = float(np.max(np.abs(acc)))
    sd = np.zeros(periods.size)
    psa = np.full(periods.size, pga)
    sa = np.full(periods.size, pga)
    pos = np.flatnonzero(periods > 0)
    omega = 2.0 * np.pi / periods[pos]
    for sl, q, s in ref_modal_histories(acc, omega, float(damping), float(dt)):
        sd[pos[sl]] = 2.0 * np.max(np.abs(q.real), axis=1)
        sa[pos[sl]] = 2.0 * np.max(np.abs((s * s * q).real), axis=1)
    psa[pos] = omega**2 * sd[pos]
    psv = np.where(periods > 0, psa * periods / (2.0 * np.pi), 0.0)
    return sd, psv, psa, sa


def ref_rotd100(acc1, acc2, dt, periods, damping):
    omega = 2.0 * np.pi / np.asarray(periods, dtype=float)
    out = np.empty(omega.size)
    pairs = zip(ref_modal_histories(acc1, omega, damping, dt), ref_modal_histories(acc2, omega, damping, dt))
    for (sl, q1, _), (_, q2, _) in pairs:
        out[sl] = 2.0 * np.sqrt(np.max(q1.real**2 + q2.real**2, axis=1))
    return omega**2 * out


def ref_one_period(acc, dt, period, damping):
    _, q, s = next(ref_modal_histories(acc, np.array([2.0 * math.pi / period]), damping, dt))
    q, s = q[0], s[0, 0]
    return 2.0 * q.real, 2.0 * (s * q).real, 2.0 * (s * s * q).real


# ---- comparisons ---------------------------------------------------------------------------


def bits(x):
    """The raw 64-bit patterns (tells -0.0 from 0.0)."""
    return np.ascontiguousarray(x, dtype=float).view(np.uint64)


def assert_spectrum_bits(acc, dt, periods, damping):
    new = sp.response_spectrum(acc, dt, periods, damping)
    for name, ref in zip(("sd", "psv", "psa", "sa"), ref_response_spectrum(acc, dt, periods, damping)):
        assert np.array_equal(bits(getattr(new, name)), bits(ref)), (name, acc.size, periods)


def assert_histories_bits(acc, dt, period, damping):
    u, v, a = ref_one_period(np.ascontiguousarray(acc, dtype=float), dt, period, damping)
    nu, nv = sp.sdof_response(acc, dt, period, damping)
    na = sp.sdof_absolute_acceleration(acc, dt, period, damping)
    for ref, new in ((u, nu), (v, nv), (a, na)):
        assert np.array_equal(bits(new), bits(ref)), (acc.size, period)


def synthetic(n, seed):
    """A record-like series: leading and trailing zero samples (signed-zero paths), noise."""
    rng = np.random.default_rng(seed)
    acc = rng.standard_normal(n) * np.exp(rng.uniform(-3, 3, n))
    acc[: n // 5] = 0.0
    acc[n - n // 7:] = 0.0
    return acc


@pytest.mark.parametrize("n", [1, 2, 3, 4, 5, 6, 10, 17, 26, 37, 50, 101, 122, 145, 401, 1000, 1024, 1025])
def test_short_and_square_series_keep_the_bits(n):
    # sample counts n = m + 1 around perfect squares m = L^2 (4, 9, 16, 25, 36, 100, 121, 144,
    # 400, 1024) and one past them (m = L^2 + 1: a last block with one real step), m < L^2 via
    # the padding, and the one-, two- and three-sample records (m = 0, 1, 2)
    periods = np.array([0.0, 0.02, 0.1, 0.37, 1.0, 4.0, 0.0, 12.0])
    for damping in (0.0, 0.05):
        assert_spectrum_bits(synthetic(n, n), 0.01, periods, damping)
    assert_histories_bits(synthetic(n, n + 1), 0.01, 0.3, 0.05)
    if n >= 2:  # rotd100 over two components
        a1, a2 = synthetic(n, 2 * n), synthetic(n, 2 * n + 1)
        new = sp.rotd100(a1, a2, 0.01, periods[periods > 0], 0.05)
        assert np.array_equal(bits(new), bits(ref_rotd100(a1, a2, 0.01, periods[periods > 0], 0.05)))


def test_many_periods_in_several_groups_and_slabs_keep_the_bits():
    # 30001 samples: 66 periods a group (_SCAN_SAMPLES // n) so 250 periods make four groups, the
    # last one short; L = 173, nb = 174, 5 block rows a slab and 71 real steps in the last block, so the padded tail of the
    # last block cuts through a slab. Constant input too (exact cancellations in the forcing).
    n = 30001
    periods = np.concatenate([[0.0], np.geomspace(0.005, 20.0, 249)])
    assert_spectrum_bits(synthetic(n, 7), 0.005, periods, 0.05)
    assert_spectrum_bits(np.full(4097, -1.5), 0.02, periods[:40], 0.02)
    new = sp.rotd100(synthetic(n, 8), synthetic(n, 9), 0.005, periods[1:], 0.05)
    assert np.array_equal(bits(new), bits(ref_rotd100(synthetic(n, 8), synthetic(n, 9), 0.005, periods[1:], 0.05)))


def peer_records():
    folder = require_peer_dir()
    files = sorted(folder.glob("*.AT2"))
    assert len(files) == 42, f"expected the 42 PEER records in {folder}, found {len(files)}"
    return [read_at2(f) for f in files]


def test_the_42_peer_records_keep_the_bits():
    # the records of the paper (Tables 2, 3) as the runner uses them: m/s^2, the default periods
    # (the paper-records spectra), 5 % damping; and one SDOF history per record
    for rec in peer_records():
        acc = rec.acceleration_g * G
        assert_spectrum_bits(acc, rec.dt_s, sp.default_periods(), 0.05)
    rec = peer_records()[0]
    assert_histories_bits(rec.acceleration_g * G, rec.dt_s, 0.8, 0.05)


def test_the_shared_pairs_keep_the_rotd100_bits():
    # the horizontal pairs (X and X-pair): RotD100 on the default periods, components cut to the
    # shorter length (rotd100 takes equal lengths)
    folder = SHARED / "records" / "pairs"
    firsts = sorted(f for f in folder.glob("*.AT2") if "-pair_" not in f.name) if folder.is_dir() else []
    if not firsts:
        pytest.skip(f"record pairs not found at {folder} (expected ../shared beside the clone)")
    periods = sp.default_periods()
    for first in firsts[:12]:
        tag = first.name.split("_", 1)[0]
        (second,) = folder.glob(f"{tag}-pair_*.AT2")
        r1, r2 = read_at2(first), read_at2(second)
        n = min(r1.acceleration_g.size, r2.acceleration_g.size)
        a1, a2 = r1.acceleration_g[:n] * G, r2.acceleration_g[:n] * G
        new = sp.rotd100(a1, a2, r1.dt_s, periods, 0.05)
        assert np.array_equal(bits(new), bits(ref_rotd100(a1, a2, r1.dt_s, periods, 0.05))), first.name
