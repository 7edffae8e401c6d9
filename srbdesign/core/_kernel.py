"""Event-driven closed-form integrator for the SRB / IRM-SRB / ARI-SRB equation of motion.

The kernel is written in C (``srbdesign/core/_ckernel.c``, built by ``pip install -e .`` as the
extension ``srbdesign.core._ckernel``) and called here through :mod:`ctypes`, which loads in
about a millisecond (numba's import and cache load cost ~0.7 s on every CLI call). This module
holds the event and status codes and the Python-facing :func:`integrate`.

The equation (see :mod:`srbdesign.core.models`; eqs 10-15 and 20-22 of the paper)::

    M x'' = -F_D s - c f(t) - F_r(x),    s = sgn(x'),   f = x_g''

is integrated exactly for a ground acceleration ``f`` that is piecewise linear between the
sample times ``t[i]``. Within one regime (stick, or slip with a fixed sign ``s`` in one range)
the equation is linear with linear forcing, so each step is closed form:

- sloped range (eq 20): ``x''`` is linear in time, ``x`` a cubic;
- arc range (eqs 21/22): ``M x'' + k x = -s F_D - c f``: a line plus a sinusoid of ``w = sqrt(k/M)``;
- stick (Sections 2.2, 3.1): ``x'' = 0`` while the holding force ``|c f + F_r(x)| <= F_D``.

Events are located in closed form or by a bracketed Newton iteration to round-off, and the
regime restarts there: velocity zero (reversal or stick), breakaway (``|H| = F_D``, a linear
equation), and arc/slope transitions (``|x| = d``). Coulomb friction is never smoothed.

Peaks are exact for the piecewise-linear forcing: ``|x|`` peaks at velocity zeros or step ends;
``|x'' + f|`` is linear in time in the sloped range and in stick, and in the arc range its
interior extrema are found in closed form. At every event both one-sided accelerations count.

The work done by the ground ``W_in = -c \\int f x' dt`` and the friction dissipation
``\\int F_D |x'| dt`` are accumulated in closed form for the energy-balance check.
"""

from __future__ import annotations

import ctypes
import importlib.util

import numpy as np

from srbdesign.errors import SrbdesignError

EV_STICK = 1
EV_BREAKAWAY = 2
EV_REVERSAL = 3
EV_ENTER_SLOPE = 4
EV_ENTER_ARC = 5

EVENT_NAMES = {
    EV_STICK: "stick",
    EV_BREAKAWAY: "breakaway",
    EV_REVERSAL: "reversal",
    EV_ENTER_SLOPE: "enter_slope",
    EV_ENTER_ARC: "enter_arc",
}

STATUS_OK = 0
STATUS_STALLED = 2
STATUS_FULL = 3

_MISSING = ("the compiled integrator kernel srbdesign/core/_ckernel is missing: "
            "reinstall with `pip install -e .` (needs a C compiler)")

_lib_integrate = None  # the C function, loaded on first use


def _load():
    """``srb_integrate`` from the compiled library, with its argument types."""
    global _lib_integrate
    if _lib_integrate is not None:
        return _lib_integrate
    try:
        spec = importlib.util.find_spec("srbdesign.core._ckernel")
    except (ImportError, ValueError):
        spec = None
    if spec is None or not spec.origin or not spec.has_location:
        raise SrbdesignError(_MISSING)
    try:
        lib = ctypes.CDLL(spec.origin)
        fn = lib.srb_integrate
    except (OSError, AttributeError) as exc:
        raise SrbdesignError(f"{_MISSING} ({exc})") from exc
    f8_in = np.ctypeslib.ndpointer(dtype=np.float64, ndim=1, flags="C_CONTIGUOUS")
    f8_out = np.ctypeslib.ndpointer(dtype=np.float64, ndim=1, flags="C_CONTIGUOUS,WRITEABLE")
    i8_out = np.ctypeslib.ndpointer(dtype=np.int64, ndim=1, flags="C_CONTIGUOUS,WRITEABLE")
    dbl, i64 = ctypes.c_double, ctypes.c_int64
    fn.argtypes = [
        f8_in, f8_in, i64,                       # t, ag, n_points
        dbl, dbl, dbl, dbl, dbl, dbl,            # M, c, F_D, k, K0, d
        ctypes.c_int,                            # store
        f8_out, f8_out, f8_out, f8_out, i64,     # Ht, Hx, Hv, Ha, hcap
        f8_out, i8_out, f8_out, f8_out, i64,     # Et, Ek, Ex, Ev, ecap
        f8_out, i8_out,                          # scalars[9], counts[2]
    ]
    fn.restype = ctypes.c_int
    _lib_integrate = fn
    return fn


def integrate(t, ag, M, c, F_D, k, K0, d, store, Ht, Hx, Hv, Ha, Et, Ek, Ex, Ev):
    """Integrate from rest at ``t[0]``; ``ag`` [m/s^2] piecewise linear on ``t`` [s].

    Parameters: ``M`` inertia [kg], ``c`` ground-inertia coefficient [kg], ``F_D`` [N],
    ``k`` arc stiffness [N/m], ``K0`` sloped-range force [N], ``d`` arc range [m],
    ``store`` keep the histories in ``Ht, Hx, Hv, Ha``; events go to ``Et, Ek, Ex, Ev``.
    All arrays are 1-d and C-contiguous, float64 except ``Ek`` (int64). The output arrays
    are preallocated by the caller (no allocation in the kernel); when one is full the kernel
    returns ``STATUS_FULL`` and the caller retries with larger arrays.

    Returns ``(status, scalars, n_history, n_events)`` with ``scalars = [peak_a, t_peak_a, peak_x, t_peak_x, x_end, v_end, W_in, E_f, n_steps]``.
    """
    fn = _load()
    n = t.size
    if n < 1 or ag.size != n:
        raise ValueError(f"t and ag need the same size >= 1 (got {t.size} and {ag.size})")
    hcap = min(Ht.size, Hx.size, Hv.size, Ha.size)
    if store and hcap < 1:
        raise ValueError("the history arrays need room for at least one sample")
    ecap = min(Et.size, Ek.size, Ex.size, Ev.size)
    scalars = np.empty(9)
    counts = np.zeros(2, dtype=np.int64)
    status = fn(t, ag, n, M, c, F_D, k, K0, d, 1 if store else 0,
                Ht, Hx, Hv, Ha, hcap, Et, Ek, Ex, Ev, ecap, scalars, counts)
    return int(status), scalars, int(counts[0]), int(counts[1])
