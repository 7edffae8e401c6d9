"""The integrator kernel: the compiled C one, or the same algorithm in plain Python.

The algorithm (event-driven, closed form; eqs 10-15 and 20-22 of the paper) is described in
``srbdesign/core/_ckernel.c``. That file is built by ``pip install`` as the extension
``srbdesign.core._ckernel`` when a C compiler is available and called here through
:mod:`ctypes` (it loads in about a millisecond and uses no Python C API). Without it,
:mod:`srbdesign.core._pykernel` runs the same steps in Python (bit-identical, ~100x slower),
and a note on stderr says so once.

``SRBDESIGN_KERNEL`` chooses: ``c`` (the compiled kernel, an error if it is missing),
``python`` (the fallback, silently), or unset / ``auto`` (C if built, else the fallback).

A library whose interface differs from this module's (``srb_abi_version`` and the struct sizes,
checked on load: a stale build left in place by an editable install or a ``build/`` folder) is
never called: it counts as missing, and the note names the file and how to rebuild it.
"""

from __future__ import annotations

import ctypes
import importlib.util
import math
import os
import sys
from collections.abc import Callable
from typing import TypedDict

import numpy as np

from srbdesign.budgets import STEPS
from srbdesign.core.excitation import harmonic_substep

# the contract, re-exported: callers use _kernel.EV_STICK, _kernel.KernelResult, ...
from srbdesign.core.kernel_contract import ABI_VERSION as ABI_VERSION
from srbdesign.core.kernel_contract import EV_BREAKAWAY as EV_BREAKAWAY
from srbdesign.core.kernel_contract import EV_ENTER_ARC as EV_ENTER_ARC
from srbdesign.core.kernel_contract import EV_ENTER_SLOPE as EV_ENTER_SLOPE
from srbdesign.core.kernel_contract import EV_REVERSAL as EV_REVERSAL
from srbdesign.core.kernel_contract import EV_STICK as EV_STICK
from srbdesign.core.kernel_contract import EV_STOP_IMPACT as EV_STOP_IMPACT
from srbdesign.core.kernel_contract import EV_STOP_RECONTACT as EV_STOP_RECONTACT
from srbdesign.core.kernel_contract import EV_STOP_RELEASE as EV_STOP_RELEASE
from srbdesign.core.kernel_contract import EVENT_NAMES as EVENT_NAMES
from srbdesign.core.kernel_contract import STATUS_BUDGET as STATUS_BUDGET
from srbdesign.core.kernel_contract import STATUS_FULL as STATUS_FULL
from srbdesign.core.kernel_contract import STATUS_LIFT_OFF as STATUS_LIFT_OFF
from srbdesign.core.kernel_contract import STATUS_OK as STATUS_OK
from srbdesign.core.kernel_contract import STATUS_STALLED as STATUS_STALLED
from srbdesign.core.kernel_contract import STATUS_STOPPED as STATUS_STOPPED
from srbdesign.core.kernel_contract import KernelResult as KernelResult
from srbdesign.core.kernel_contract import KernelState as KernelState
from srbdesign.errors import SrbdesignError

ENV = "SRBDESIGN_KERNEL"

_MISSING = ("the compiled integrator kernel srbdesign.core._ckernel is not built (no C compiler "
            "at install time?)")
_SLOW_NOTE = ("srbdesign: using the slow Python integrator kernel (the C kernel was not built); "
              "for the fast one install a C compiler and run "
              "`pip install --force-reinstall --no-deps srbdesign` (or `pip install -e .` in a clone)\n")
_STALE = ("{path} is a stale build of the C kernel ({why}); rebuild it (`pip install -e .` or "
          "`python setup.py build_ext --inplace` in a clone, after deleting any build/ folder) or delete it")


# pointer fields are passed as addresses (ints): c_void_p has the layout of double * and
# int64_t *, and an array's address costs one lookup where data_as costs two
_ptr = ctypes.c_void_p


class _Problem(ctypes.Structure):
    """``srb_problem`` of ``_ckernel.c`` (same fields, same order)."""

    _fields_ = [("M", ctypes.c_double), ("c", ctypes.c_double), ("F_D", ctypes.c_double),
                ("k", ctypes.c_double), ("F_slope", ctypes.c_double), ("d", ctypes.c_double),
                ("t", _ptr), ("ag", _ptr), ("n_points", ctypes.c_int64), ("store", ctypes.c_int64),
                ("stop_above", ctypes.c_double), ("stop_D", ctypes.c_double),
                ("stop_k", ctypes.c_double), ("stop_c", ctypes.c_double),
                ("x0", ctypes.c_double), ("v0", ctypes.c_double), ("mode0", ctypes.c_int64),
                ("zone0", ctypes.c_int64), ("stop0", ctypes.c_int64), ("stop_on0", ctypes.c_int64),
                ("k0", ctypes.c_double), ("xa0", ctypes.c_double), ("fa0", ctypes.c_double),
                ("max_steps", ctypes.c_int64)]


class _Result(ctypes.Structure):
    """``srb_result`` of ``_ckernel.c`` (same fields, same order)."""

    _fields_ = [("Ht", _ptr), ("Hx", _ptr), ("Hv", _ptr), ("Ha", _ptr),
                ("hcap", ctypes.c_int64), ("n_history", ctypes.c_int64),
                ("Et", _ptr), ("Ek", _ptr), ("Ex", _ptr), ("Ev", _ptr),
                ("ecap", ctypes.c_int64), ("n_events", ctypes.c_int64),
                ("peak_a", ctypes.c_double), ("t_peak_a", ctypes.c_double),
                ("peak_x", ctypes.c_double), ("t_peak_x", ctypes.c_double),
                ("peak_v", ctypes.c_double), ("peak_rel_a", ctypes.c_double),
                ("x_end", ctypes.c_double), ("v_end", ctypes.c_double),
                ("W_in", ctypes.c_double), ("E_f", ctypes.c_double), ("n_steps", ctypes.c_int64),
                ("n_impacts", ctypes.c_int64), ("peak_v_impact", ctypes.c_double),
                ("peak_F_stop", ctypes.c_double), ("W_stop", ctypes.c_double),
                ("stop_end", ctypes.c_int64), ("mode_end", ctypes.c_int64),
                ("zone_end", ctypes.c_int64), ("stop_side_end", ctypes.c_int64),
                ("xa_end", ctypes.c_double), ("fa_end", ctypes.c_double), ("t_end", ctypes.c_double)]


class _Harmonic(ctypes.Structure):
    """``srb_harmonic`` of ``_ckernel_harmonic.inc.c``: eq (16)."""

    _fields_ = [("A_g", ctypes.c_double), ("T_g", ctypes.c_double), ("T_0", ctypes.c_double),
                ("row_t", _ptr), ("row_ag", _ptr), ("n_rows", ctypes.c_int64), ("h_max", ctypes.c_double)]


class _Vertical(ctypes.Structure):
    """``srb_vertical`` of ``_ckernel_vertical.inc.c``: the gravity ratio at the samples, the friction
    model, and the lift-off time, the vertical work, ``s`` and the time where the run ended (out)."""

    _fields_ = [("s", _ptr), ("normal", ctypes.c_int64), ("energy", ctypes.c_int64), ("t_lift", ctypes.c_double),
                ("W_v", ctypes.c_double), ("s_end", ctypes.c_double), ("t_end", ctypes.c_double)]


#: a loaded C function (restype c_int: ctypes returns it as an int), called with byref() pointers
_CFunction = Callable[..., int]

_c_function: _CFunction | None = None  # srb_integrate, loaded on first use
_c_harmonic: _CFunction | None = None  # srb_integrate_harmonic
_c_vertical: _CFunction | None = None  # srb_integrate_vertical
_c_error: str | None = None  # why the compiled kernel cannot be used, once found
_noted_slow = False


class _VerticalFields(TypedDict, total=False):
    """The further :class:`KernelResult` fields of a vertical run (read after it)."""

    t_lift_off: float | None
    vertical_work: float | None
    s_end: float
    t_end: float | None


def _loaded(fn: _CFunction | None, name: str) -> _CFunction:
    """``fn``, a C function :func:`c_kernel_error` loaded (it loads all three or none)."""
    if fn is None:
        raise RuntimeError(f"the C kernel's {name} is not loaded (call backend() first)")
    return fn


def extension_path(module: str = "srbdesign.core._ckernel") -> str | None:
    """The file of the built extension ``module`` (the kernel, or the spectrum filter
    ``srbdesign.core._cspectrum``), or None."""
    try:
        spec = importlib.util.find_spec(module)
    except (ImportError, ValueError):
        return None
    if spec is None or not spec.origin or not spec.has_location:
        return None
    return spec.origin


def _stale_reason(lib: ctypes.CDLL) -> str | None:
    """Why ``lib`` does not have this module's interface, or None when it has."""
    try:
        version, size = lib.srb_abi_version, lib.srb_struct_size
    except AttributeError:
        return f"no srb_abi_version: built from an older srbdesign, this one needs ABI version {ABI_VERSION}"
    version.argtypes, version.restype = [], ctypes.c_int64
    size.argtypes, size.restype = [ctypes.c_int64], ctypes.c_int64
    found = int(version())
    if found != ABI_VERSION:
        return f"ABI version {found}, this srbdesign needs {ABI_VERSION}"
    for which, (name, struct) in enumerate((("srb_problem", _Problem), ("srb_result", _Result),
                                            ("srb_harmonic", _Harmonic))):
        if int(size(which)) != ctypes.sizeof(struct):
            return f"{name} is {int(size(which))} bytes there, {ctypes.sizeof(struct)} here"
    try:
        vsize = lib.srb_vertical_struct_size
    except AttributeError:
        return "no srb_integrate_vertical: built from an older srbdesign"
    vsize.argtypes, vsize.restype = [], ctypes.c_int64
    if int(vsize()) != ctypes.sizeof(_Vertical):
        return f"srb_vertical is {int(vsize())} bytes there, {ctypes.sizeof(_Vertical)} here"
    return None


def c_kernel_error() -> str | None:
    """Why the compiled kernel cannot be used (not built, or a stale build), or None when it can."""
    global _c_function, _c_harmonic, _c_vertical, _c_error
    if _c_function is not None:
        return None
    if _c_error is not None:
        return _c_error
    path = extension_path()
    if path is None:
        return _MISSING
    try:
        lib = ctypes.CDLL(path)
        fn, fh = lib.srb_integrate, lib.srb_integrate_harmonic
    except (OSError, AttributeError) as exc:
        return f"{_MISSING} ({exc})"
    why = _stale_reason(lib)
    if why is not None:
        _c_error = _STALE.format(path=path, why=why)
        return _c_error
    fn.argtypes = [ctypes.POINTER(_Problem), ctypes.POINTER(_Result)]
    fh.argtypes = [ctypes.POINTER(_Problem), ctypes.POINTER(_Harmonic), ctypes.POINTER(_Result)]
    fv = lib.srb_integrate_vertical  # there: srb_vertical_struct_size was (_stale_reason)
    fv.argtypes = [ctypes.POINTER(_Problem), ctypes.POINTER(_Vertical), ctypes.POINTER(_Result)]
    fn.restype = fh.restype = fv.restype = ctypes.c_int
    _c_function, _c_harmonic, _c_vertical = fn, fh, fv
    return None


def kernel_choice() -> str:
    """``SRBDESIGN_KERNEL``: ``"auto"`` (unset or empty), ``"c"`` or ``"python"``; anything else is
    an error. The compiled spectrum filter follows the same choice."""
    choice = os.environ.get(ENV, "auto").strip().lower() or "auto"
    if choice not in ("c", "python", "auto"):
        raise SrbdesignError(f"{ENV}={os.environ[ENV]!r}: expected 'c', 'python' or 'auto'")
    return choice


def backend() -> str:
    """``"c"`` or ``"python"``: the kernel :func:`integrate` uses now (see ``SRBDESIGN_KERNEL``)."""
    global _noted_slow
    choice = kernel_choice()
    if choice == "python":
        return "python"
    error = c_kernel_error()
    if error is None:
        return "c"
    if choice == "c":
        raise SrbdesignError(f"{ENV}=c but {error}: reinstall with a C compiler available")
    if not _noted_slow:
        _noted_slow = True
        stale = error is _c_error  # a stale build names its file and how to rebuild it
        sys.stderr.write(f"srbdesign: using the slow Python integrator kernel: {error}\n" if stale else _SLOW_NOTE)
    return "python"


def max_steps(limit: float | None = None) -> int:
    """The kernel's work budget in sub-steps: ``limit``, or the steps budget in force
    (:data:`srbdesign.budgets.STEPS`, ``SRBDESIGN_MAX_STEPS``) where None."""
    value = STEPS.limit() if limit is None else float(limit)
    return max(1, int(min(value, 2.0**62)))  # 0 would mean no budget: a limit below 1 is 1


def integrate(t: np.ndarray, ag: np.ndarray, M: float, c: float, F_D: float, k: float,
              F_slope: float, d: float, store: bool, stop_above: float = 0.0,
              stop: tuple[float, float, float] | None = None,
              start: KernelState | None = None, k0: float = 0.0,
              budget: float | None = None) -> KernelResult:
    """Integrate from rest at ``t[0]`` (or from ``start``); ``ag`` [m/s^2] piecewise linear on ``t`` [s].

    Parameters: ``M`` inertia [kg], ``c`` ground-inertia coefficient [kg], ``F_D`` [N],
    ``k`` arc stiffness [N/m], ``F_slope`` sloped-range force [N], ``d`` arc range [m],
    ``store`` keep the histories. ``t`` and ``ag`` are float64 arrays of one size >= 1.
    ``stop_above`` [m/s^2]: when positive, the run ends (status ``STATUS_STOPPED``) at the end of
    the sub-step where the running peak ``|x'' + f|`` first exceeds it; everything up to there is
    the full run's (0 or inf: never stop).
    ``stop``: an end stop ``(D_s [m], k_s [N/m], c_s [N s/m])`` at ``|x| = D_s`` (see
    ``_ckernel_stop.inc.c``), or None for none.
    ``start``: the state at ``t[0]`` (``start.t == t[0]``), a previous run's
    :meth:`KernelResult.end_state`: the run continues that one bit for bit (its event log, peaks
    and energies are those of the continuation alone); None: from rest. Not with ``store``.
    ``k0`` [N/m]: pre-slip friction, the elastic-perfectly-plastic friction element's stiffness
    (``_ckernel_preslip.inc.c``); 0: ideal Coulomb friction. Not with ``stop``.
    ``budget``: the most sub-steps the run may take (None: the steps budget, :func:`max_steps`);
    the run ends with ``STATUS_BUDGET`` at the first sub-step where those taken and the fewest
    the rest needs (one a later sample interval) exceed it. The budget decides that status
    alone: a run that finishes is the same bit for bit under any budget it fits.
    """
    if t.size < 1 or ag.size != t.size:
        raise ValueError(f"t and ag need the same size >= 1 (got {t.size} and {ag.size})")
    if start is not None and (store or start.t != float(t[0])):
        raise ValueError(f"a run from a given state starts at its time {start.t!r} (t[0] = {float(t[0])!r}) "
                         "and keeps no histories")
    if backend() == "python":
        from srbdesign.core import _pykernel

        return _pykernel.integrate(t, ag, M, c, F_D, k, F_slope, d, store, stop_above, stop, start, k0,
                                   max_steps(budget))
    return _c_integrate(t, ag, M, c, F_D, k, F_slope, d, store, stop_above, stop=stop, start=start, k0=k0,
                        max_steps=max_steps(budget))


def integrate_harmonic(t: np.ndarray, ag: np.ndarray, A_g: float, T_g: float, T_0: float, M: float,
                       c: float, F_D: float, k: float, F_slope: float, d: float,
                       store: bool, rows: tuple[np.ndarray, np.ndarray] | None = None,
                       stop_above: float = 0.0, h_max: float | None = None,
                       stop: tuple[float, float, float] | None = None, k0: float = 0.0,
                       budget: float | None = None) -> KernelResult:
    """Integrate from rest at ``t[0]`` under eq (16) exactly (``A_g`` [m/s^2], ``T_g`` [s],
    ramp ``T_0`` [s], 0 for none); ``t`` are the knots [s] every sub-step ends at (``T_0`` and
    the last time among them, see :meth:`Harmonic.knots`), ``ag`` eq (16) at ``t``. Between
    knots a sub-step lasts at most ``h_max`` [s] from the start or the last event (default
    :func:`~srbdesign.core.excitation.harmonic_substep`; never more than ``1/max(w, 2 pi/T_g)``).
    With ``store`` histories are kept at the times ``rows[0]`` [s] (increasing, from ``t[0]``;
    ``rows[1]`` eq (16) there [m/s^2]), each evaluated inside the sub-step that covers it, and
    at events; ``rows`` defaults to the knots (then only they and the events are rows; pass
    :meth:`Harmonic.samples` for a grid). The other parameters (``stop_above`` too) as for
    :func:`integrate` (``stop``, ``k0`` and ``budget`` too; a later knot interval needs its
    length over ``h_max`` sub-steps at least)."""
    if t.size < 1 or ag.size != t.size:
        raise ValueError(f"t and ag need the same size >= 1 (got {t.size} and {ag.size})")
    row_t, row_ag = (t, ag) if rows is None else rows
    if row_t.size < 1 or row_ag.size != row_t.size or row_t[0] != t[0]:
        raise ValueError(f"the rows need times and accelerations of one size >= 1 from t[0] "
                         f"(got {row_t.size} and {row_ag.size})")
    if h_max is None:
        h_max = harmonic_substep(T_g, math.sqrt(k / M))
    if backend() == "python":
        from srbdesign.core import _pyharmonic

        return _pyharmonic.integrate_harmonic(t, ag, A_g, T_g, T_0, M, c, F_D, k, F_slope, d, store,
                                              (row_t, row_ag), stop_above, h_max, stop, k0, max_steps(budget))
    row_t = np.ascontiguousarray(row_t, dtype=np.float64)
    row_ag = np.ascontiguousarray(row_ag, dtype=np.float64)
    harmonic = _Harmonic(A_g, T_g, T_0, row_t.ctypes.data, row_ag.ctypes.data, row_t.size,
                         h_max)
    c_harmonic = _loaded(_c_harmonic, "srb_integrate_harmonic")
    return _c_integrate(t, ag, M, c, F_D, k, F_slope, d, store, stop_above,
                        lambda pr, res: c_harmonic(pr, ctypes.byref(harmonic), res), row_t.size,
                        int(min((t[-1] - t[0]) / h_max, 1e6)) if h_max > 0.0 else 0, stop, k0=k0,
                        max_steps=max_steps(budget))


def integrate_vertical(t: np.ndarray, ag: np.ndarray, s: np.ndarray, normal: bool, M: float, c: float,
                       F_D: float, k: float, F_slope: float, d: float, store: bool,
                       stop_above: float = 0.0, start: KernelState | None = None,
                       energy: bool = True) -> KernelResult:
    """:func:`integrate` under vertical ground motion (``_ckernel_vertical.inc.c``): ``s`` [-] the
    gravity ratio ``g_eff / g = 1 + z_g''/g`` at the times ``t`` (linear in between, float64 of
    ``t``'s size), ``normal`` friction ``F_D s(t)`` (else ``F_D`` fixed). The run ends at the
    first ``s = 0`` with ``STATUS_LIFT_OFF`` (``KernelResult.t_lift_off``). No end stops.
    ``energy``: compute the vertical work (``vertical_work``, else None; a diagnostic only)."""
    if t.size < 1 or ag.size != t.size or s.size != t.size:
        raise ValueError(f"t, ag and s need the same size >= 1 (got {t.size}, {ag.size} and {s.size})")
    if start is not None and (store or start.t != float(t[0])):
        raise ValueError(f"a run from a given state starts at its time {start.t!r} (t[0] = {float(t[0])!r}) "
                         "and keeps no histories")
    if backend() == "python":
        from srbdesign.core import _pyvertical

        return _pyvertical.integrate_vertical(t, ag, s, normal, M, c, F_D, k, F_slope, d, store, stop_above,
                                              start, energy)
    return _c_integrate_vertical(t, ag, s, normal, M, c, F_D, k, F_slope, d, store, stop_above, start, energy)


def _c_integrate_vertical(t: np.ndarray, ag: np.ndarray, s: np.ndarray, normal: bool, M: float, c: float,
                          F_D: float, k: float, F_slope: float, d: float, store: bool, stop_above: float = 0.0,
                          start: KernelState | None = None, energy: bool = True) -> KernelResult:
    """The C kernel's ``srb_integrate_vertical`` (:func:`integrate_vertical`)."""
    s = np.ascontiguousarray(s, dtype=np.float64)
    vertical = _Vertical(s.ctypes.data, 1 if normal else 0, 1 if energy else 0)
    c_vertical = _loaded(_c_vertical, "srb_integrate_vertical")

    def fields() -> _VerticalFields:  # the vertical run's own outputs, read after it
        t_lift = float(vertical.t_lift)
        return {"t_lift_off": None if math.isnan(t_lift) else t_lift,
                "vertical_work": float(vertical.W_v) if energy else None, "s_end": float(vertical.s_end),
                "t_end": float(vertical.t_end)}

    return _c_integrate(t, ag, M, c, F_D, k, F_slope, d, store, stop_above,
                        lambda pr, res: c_vertical(pr, ctypes.byref(vertical), res), start=start, fields=fields)


def _c_integrate(t: np.ndarray, ag: np.ndarray, M: float, c: float, F_D: float, k: float, F_slope: float,
                 d: float, store: bool, stop_above: float = 0.0, run: _CFunction | None = None, n_rows: int = 0,
                 n_steps: int = 0, stop: tuple[float, float, float] | None = None,
                 start: KernelState | None = None, k0: float = 0.0,
                 fields: Callable[[], _VerticalFields] | None = None, max_steps: int = 0) -> KernelResult:
    """The C kernel (``run(problem, result)``, default ``srb_integrate``), retried with larger
    output arrays while one fills up (``n_rows`` history rows expected besides those at ``t``
    and at events; ``n_steps`` sub-steps expected besides those at ``t``, which bound the events
    a run can have in all but contrived cases, so that a long run fits the first time);
    ``fields()`` the result's further fields of a variant kernel (read after the run);
    ``max_steps`` the work budget in sub-steps (0: none)."""
    t = np.ascontiguousarray(t, dtype=np.float64)
    ag = np.ascontiguousarray(ag, dtype=np.float64)
    n = t.size
    problem = _Problem(M, c, F_D, k, F_slope, d, t.ctypes.data, ag.ctypes.data, n, 1 if store else 0, stop_above,
                       *(stop or (0.0, 0.0, 0.0)))
    problem.k0 = k0
    problem.max_steps = max_steps
    if start is not None:
        problem.x0, problem.v0, problem.mode0, problem.zone0 = start.x, start.v, start.mode, start.zone
        problem.stop0, problem.stop_on0 = start.stop_side, start.stop_on
        problem.xa0, problem.fa0 = start.anchor_x, start.anchor_f
    run = run or _loaded(_c_function, "srb_integrate")
    hcap = 2 * max(n, n_rows) + 1024 if store else 1
    ecap = max(n // 4, n_steps) + 4096
    while True:
        # one buffer: four history columns of hcap, then four event columns of ecap (the kinds
        # as int64 in the same 8-byte slots)
        buf = np.empty(4 * (hcap + ecap))
        at = buf.ctypes.data
        hist = [buf[i * hcap:(i + 1) * hcap] for i in range(4)]
        e0 = 4 * hcap
        evs = [buf[e0 + i * ecap:e0 + (i + 1) * ecap] for i in range(4)]
        evs[1] = evs[1].view(np.int64)
        res = _Result(*(at + 8 * i * hcap for i in range(4)), hcap, 0,
                      *(at + 8 * (e0 + i * ecap) for i in range(4)), ecap, 0)
        status = run(ctypes.byref(problem), ctypes.byref(res))
        if status != STATUS_FULL:
            break
        hcap = 2 * hcap if store else 1
        ecap *= 2
    nh, ne = res.n_history, res.n_events
    return KernelResult(
        status=int(status), t=hist[0][:nh], x=hist[1][:nh], v=hist[2][:nh], a_abs=hist[3][:nh],
        event_t=evs[0][:ne], event_kind=evs[1][:ne], event_x=evs[2][:ne], event_v=evs[3][:ne],
        peak_acceleration=float(res.peak_a), t_peak_acceleration=float(res.t_peak_a),
        peak_displacement=float(res.peak_x), t_peak_displacement=float(res.t_peak_x),
        peak_velocity=float(res.peak_v), peak_relative_acceleration=float(res.peak_rel_a),
        x_end=float(res.x_end), v_end=float(res.v_end), input_work=float(res.W_in),
        friction_work=float(res.E_f), n_substeps=int(res.n_steps), n_impacts=int(res.n_impacts),
        peak_impact_velocity=float(res.peak_v_impact), peak_stop_force=float(res.peak_F_stop),
        stop_work=float(res.W_stop), stop_end=int(res.stop_end), mode_end=int(res.mode_end),
        zone_end=int(res.zone_end), stop_side_end=int(res.stop_side_end),
        anchor_x_end=float(res.xa_end), anchor_f_end=float(res.fa_end),
        **(fields() if fields is not None else _VerticalFields(t_end=float(res.t_end))),
    )
