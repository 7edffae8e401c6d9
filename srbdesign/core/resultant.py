"""Exact resultant (vector) peaks of two decoupled layers on their common time base.

Each layer's :class:`~srbdesign.core.integrator.Response` holds rows at its own excitation
samples and its own events (left and right limits where the acceleration jumps). The two
layers share the samples but not the events, so the resultant is evaluated on the union of
their row times, each layer in closed form between its own rows:

- between two rows a layer is in one regime with a linear ground acceleration ``f`` (rows sit
  at every sample and every event);
- stick and sloped range (eq 20): ``x`` is a cubic (constant in stick) and ``x'' + f`` is linear
  in time, so the cubic Hermite interpolant of the row values ``(x, x')`` and the linear
  interpolant of ``x'' + f`` are exact;
- arc range (eqs 21/22): ``x'' + w^2 x = q0 + q1 tau`` with ``w^2 = k/M``, ``q1 = -c f'/M`` and
  ``q0 = x''(0) + w^2 x(0)`` from the right-limit row, so ``x = e0 + e1 tau + A cos + B sin``
  (the kernel's own closed form, restarted at the row).

Between two union times both layers are smooth, so a maximum of ``|r|^2 = r_x^2 + r_y^2`` inside
one union interval is a root of ``d|r|^2/dt = 2 r . r'`` that changes sign from + to -; it is
located on the closed forms by Newton steps safeguarded by bisection. A pair of roots inside one interval
(a maximum and a minimum within one sample step, same sign at both ends) is not searched; the
dense-sampling tests bound what that leaves out. The 1-D peaks of both layers (exact in the
kernel) are lower bounds and are included, so the resultant is never below the larger layer
peak, and where one layer is identically at rest it equals the other layer's peak bit for bit.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from srbdesign.core.integrator import Response
from srbdesign.core.models import Bearing

#: Newton steps for an interior maximum stop below this fraction of the interval (see :func:`_interior`).
STEP_TOL = 1e-10
#: At most this many Newton/bisection steps (bisection alone would reach STEP_TOL in 34).
MAX_ITER = 60
#: ``|r . r'|`` below this fraction of ``|r| |r'|`` counts as zero (a few ulps of the products).
ZERO_RATE = 1e-13


@dataclass(frozen=True)
class ResultantPeaks:
    """Resultant peaks over time of two layers.

    Attributes
    ----------
    acceleration : ``max_t sqrt(a_x^2 + a_y^2)`` of the absolute accelerations [m/s^2], at ``t_acceleration`` [s]
    displacement : ``max_t sqrt(x_x^2 + x_y^2)`` of the bearing displacements [m], at ``t_displacement`` [s]
    """

    acceleration: float
    t_acceleration: float
    displacement: float
    t_displacement: float


class _Track:
    """One layer's history as closed-form pieces between its distinct row times."""

    def __init__(self, resp: Response, t_g: np.ndarray, a_g: np.ndarray) -> None:
        b: Bearing = resp.bearing
        t, x, v, a = resp.t, resp.x, resp.v, resp.a_abs
        new = np.empty(t.size, dtype=bool)
        new[0] = True
        np.not_equal(t[1:], t[:-1], out=new[1:])
        first = np.flatnonzero(new)
        last = np.empty_like(first)
        last[:-1] = first[1:] - 1
        last[-1] = t.size - 1
        self.u = t[first]
        #: left and right limits ``(x, v, a)`` at each distinct row time
        self.left = (x[first], v[first], a[first])
        self.right = (x[last], v[last], a[last])
        x0, v0, a0 = (r[:-1] for r in self.right)
        x1, v1, a1 = (r[1:] for r in self.left)
        h = np.diff(self.u)
        seg = np.clip(np.searchsorted(t_g, self.u[:-1], side="right") - 1, 0, t_g.size - 2)
        f1 = (a_g[seg + 1] - a_g[seg]) / (t_g[seg + 1] - t_g[seg])
        f0 = a_g[seg] + f1 * (self.u[:-1] - t_g[seg])
        stick = (v0 == 0.0) & (v1 == 0.0) & (x0 == x1)
        arc = ~stick & (0.5 * (np.abs(x0) + np.abs(x1)) < b.d)
        self.w = w = float(np.sqrt(b.k_arc / b.M))
        q0 = (a0 - f0) + w * w * x0          # eqs (21)/(22) at the right-limit row
        e0, e1 = q0 / (w * w), -b.c * f1 / b.k_arc
        A, B = x0 - e0, (v0 - e1) / w
        self.piece = (arc, x0, v0, a0, x1, v1, a1, h, f0, f1, e0, e1, A, B)
        # the rate of x'' + f at both ends of each piece (used at this layer's own row times)
        self.jerk0 = (a1 - a0) / h
        self.jerk1 = self.jerk0.copy()
        i = np.flatnonzero(arc)
        w3 = w * w * w
        self.jerk0[i] = f1[i] - w3 * B[i]
        self.jerk1[i] = w3 * (A[i] * np.sin(w * h[i]) - B[i] * np.cos(w * h[i])) + f1[i]

    def gather(self, k: np.ndarray) -> tuple[np.ndarray, ...]:
        """The closed-form coefficients of pieces ``k``."""
        return tuple(p[k] for p in self.piece)

    def at(self, piece: tuple[np.ndarray, ...], tau: np.ndarray, which: int) -> tuple[np.ndarray, ...]:
        """``(r, r', r'')`` at ``tau`` [s] after the start of the gathered pieces (inside them), for
        the displacement ``r = x`` [m] (``which`` 0) or the absolute acceleration ``r = x'' + f``
        [m/s^2] (``which`` 2)."""
        arc, x0, v0, a0, x1, v1, a1, h, f0, f1, e0, e1, A, B = piece
        w = self.w
        any_arc = arc.any()
        if any_arc:
            cs, sn = np.cos(w * tau), np.sin(w * tau)
            wave = A * cs + B * sn
        slope = (a1 - a0) / h
        if which == 2:
            # stick and sloped range: x'' + f linear in time (exact)
            r, r1, r2 = a0 + slope * tau, slope, np.zeros_like(tau)
            if any_arc:
                # eqs (21)/(22): x'' + f = -w^2 (A cos + B sin) + f0 + f1 tau
                r = np.where(arc, -w * w * wave + f0 + f1 * tau, r)
                r1 = np.where(arc, w * w * w * (A * sn - B * cs) + f1, r1)
                r2 = np.where(arc, w ** 4 * wave, r2)
            return r, r1, r2
        # stick and sloped range: cubic Hermite of (x, x') at the rows (exact for a cubic)
        s = tau / h
        r = ((2 * s - 3) * s * s + 1) * x0 + (((s - 2) * s + 1) * s * h) * v0 \
            + ((3 - 2 * s) * s * s) * x1 + ((s - 1) * s * s * h) * v1
        r1 = (6 * (s - 1) * s / h) * (x0 - x1) + ((3 * s - 4) * s + 1) * v0 + ((3 * s - 2) * s) * v1
        r2 = a0 + slope * tau - (f0 + f1 * tau)
        if any_arc:
            # eqs (21)/(22): x = e0 + e1 tau + A cos(w tau) + B sin(w tau)
            r = np.where(arc, e0 + e1 * tau + wave, r)
            r1 = np.where(arc, e1 + w * (B * cs - A * sn), r1)
            r2 = np.where(arc, -w * w * wave, r2)
        return r, r1, r2

    def idle(self, k: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Pieces where the acceleration, and where the displacement, is identically zero."""
        arc, x0, v0, a0, x1, v1, a1 = (p[k] for p in self.piece[:7])
        flat = ~arc
        return flat & (a0 == 0) & (a1 == 0), flat & (x0 == 0) & (x1 == 0) & (v0 == 0) & (v1 == 0)

    def on(self, T: np.ndarray) -> tuple[tuple[np.ndarray, ...], tuple[np.ndarray, ...], np.ndarray]:
        """Left and right limits ``(x, v, a, a')`` at the times ``T`` inside the history (at its
        row times the rows themselves), and the piece that starts at or contains each."""
        n = self.u.size
        if n < 2:
            vals = tuple(np.full(T.size, r[0]) for r in self.right) + (np.zeros(T.size),)
            return vals, vals, np.zeros(T.size, dtype=np.intp)
        p = np.searchsorted(self.u, T)
        own = (p < n) & (self.u[np.minimum(p, n - 1)] == T)
        k = np.clip(np.where(own, p, p - 1), 0, n - 2)
        pi = np.minimum(p, n - 1)
        right = [r[pi] for r in self.right] + [self.jerk0[k]]
        left = [r[pi] for r in self.left] + [self.jerk1[np.maximum(p - 1, 0)]]
        q = np.flatnonzero(~own)
        if q.size:
            kq = k[q]
            piece, tau = self.gather(kq), T[q] - self.u[kq]
            ev = self.at(piece, tau, 0)[:2] + self.at(piece, tau, 2)[:2]
            for i in range(4):
                right[i][q] = ev[i]
                left[i][q] = ev[i]
        return tuple(left), tuple(right), k


def _interior(tx: _Track, ty: _Track, kx: np.ndarray, ky: np.ndarray, t0: np.ndarray, t1: np.ndarray,
              which: int) -> tuple[np.ndarray, np.ndarray]:
    """The maximum of ``|r|`` inside ``(t0, t1)``, where ``g = r . r'`` goes from + to -.

    Newton's method on ``g`` (``g' = r'.r' + r.r''``), safeguarded by bisection on the bracket,
    until every step is below ``STEP_TOL`` of its interval. ``|r|`` is stationary at the
    maximum, so the peak value is off by the square of that step (far below round-off).
    ``which``: 0 displacement, 2 acceleration.
    """
    px, py = tx.gather(kx), ty.gather(ky)
    ux, uy = tx.u[kx], ty.u[ky]
    lo, hi = t0.copy(), t1.copy()
    tol = STEP_TOL * (t1 - t0)
    t = 0.5 * (lo + hi)
    for _ in range(MAX_ITER):
        (xr, xr1, xr2), (yr, yr1, yr2) = tx.at(px, t - ux, which), ty.at(py, t - uy, which)
        g = xr * xr1 + yr * yr1
        dg = xr1 * xr1 + yr1 * yr1 + xr * xr2 + yr * yr2
        up = g > 0
        lo = np.where(up, t, lo)
        hi = np.where(up, hi, t)
        with np.errstate(divide="ignore", invalid="ignore"):
            tn = t - g / dg
        tn = np.where((tn >= lo) & (tn <= hi), tn, 0.5 * (lo + hi))
        done = (np.abs(tn - t) <= tol) | (hi - lo <= tol)
        t = tn
        if done.all():
            break
    xr, yr = tx.at(px, t - ux, which)[0], ty.at(py, t - uy, which)[0]
    return np.hypot(xr, yr), t


def _significant(g: np.ndarray, px: np.ndarray, py: np.ndarray) -> np.ndarray:
    """``g = px + py`` beyond round-off of zero (``ZERO_RATE`` of its terms)."""
    out: np.ndarray = np.abs(g) > ZERO_RATE * (np.abs(px) + np.abs(py))
    return out


def _best(values: list[np.ndarray], times: list[np.ndarray]) -> tuple[float, float]:
    val, tim = np.concatenate(values), np.concatenate(times)
    i = int(np.argmax(val))
    return float(val[i]), float(tim[i])


def resultant_peaks(resp_x: Response, ground_x: tuple[np.ndarray, np.ndarray],
                    resp_y: Response, ground_y: tuple[np.ndarray, np.ndarray]) -> ResultantPeaks:
    """Resultant peak acceleration and displacement of two layers (exact for the closed forms).

    Parameters
    ----------
    resp_x, resp_y : the layers' responses, simulated with ``store_history=True``
    ground_x, ground_y : each layer's excitation samples ``(t [s], x_g'' [m/s^2])``
    """
    tx, ty = _Track(resp_x, *ground_x), _Track(resp_y, *ground_y)
    T = np.union1d(tx.u, ty.u)
    lx, rx, kx = tx.on(T)
    ly, ry, ky = ty.on(T)
    peaks = []
    for which, layer_peaks in ((2, ((resp_x.peak_acceleration, resp_x.t_peak_acceleration),
                                    (resp_y.peak_acceleration, resp_y.t_peak_acceleration))),
                               (0, ((resp_x.peak_displacement, resp_x.t_peak_displacement),
                                    (resp_y.peak_displacement, resp_y.t_peak_displacement)))):
        values = [np.hypot(lx[which], ly[which]), np.hypot(rx[which], ry[which]),
                  np.array([p for p, _ in layer_peaks])]
        times = [T, T, np.array([t for _, t in layer_peaks])]
        # d|r|^2/dt > 0 just after T[j] and < 0 just before T[j+1]: an interior maximum
        # (a sign within round-off of zero is a maximum at the union time itself, counted above)
        (gxr, gyr), (gxl, gyl) = ((r[0][which] * r[0][which + 1], r[1][which] * r[1][which + 1])
                                  for r in ((rx, ry), (lx, ly)))
        g_right, g_left = gxr + gyr, gxl + gyl
        j = np.flatnonzero((g_right[:-1] > 0) & (g_left[1:] < 0))
        j = j[_significant(g_right[j], gxr[j], gyr[j]) & _significant(g_left[j + 1], gxl[j + 1], gyl[j + 1])]
        if j.size:
            # where one layer is identically zero the resultant is the other layer, whose
            # interior peaks are in its exact 1-D peak (included above)
            idle_x, idle_y = tx.idle(kx[j]), ty.idle(ky[j])
            sel = 0 if which == 2 else 1
            j = j[~(idle_x[sel] | idle_y[sel])]
        if j.size:
            val, tm = _interior(tx, ty, kx[j], ky[j], T[j], T[j + 1], which)
            values.append(val)
            times.append(tm)
        peaks.append(_best(values, times))
    (pa, ta), (pd, td) = peaks
    return ResultantPeaks(pa, ta, pd, td)


@dataclass(frozen=True, eq=False)
class ResultantHistory:
    """Both layers on their common time base: the union of their row times, with the left and
    the right limit where either layer's acceleration jumps (the time then appears twice).

    Attributes
    ----------
    t : times [s]; x_x, x_y : displacements [m]; a_x, a_y : absolute accelerations [m/s^2]
    """

    t: np.ndarray
    x_x: np.ndarray
    x_y: np.ndarray
    a_x: np.ndarray
    a_y: np.ndarray

    @property
    def displacement(self) -> np.ndarray:
        """``sqrt(x_x^2 + x_y^2)`` [m]."""
        out: np.ndarray = np.hypot(self.x_x, self.x_y)
        return out

    @property
    def acceleration(self) -> np.ndarray:
        """``sqrt(a_x^2 + a_y^2)`` [m/s^2]."""
        out: np.ndarray = np.hypot(self.a_x, self.a_y)
        return out


def resultant_history(resp_x: Response, ground_x: tuple[np.ndarray, np.ndarray],
                      resp_y: Response, ground_y: tuple[np.ndarray, np.ndarray]) -> ResultantHistory:
    """The two layers on the union of their row times (arguments as :func:`resultant_peaks`)."""
    tx, ty = _Track(resp_x, *ground_x), _Track(resp_y, *ground_y)
    T = np.union1d(tx.u, ty.u)
    (lx, rx, _), (ly, ry, _) = tx.on(T), ty.on(T)
    cols = [np.column_stack([left, right]).ravel() for left, right in
            ((T, T), (lx[0], rx[0]), (ly[0], ry[0]), (lx[2], rx[2]), (ly[2], ry[2]))]
    keep = np.ones(cols[0].size, dtype=bool)
    keep[1::2] = (lx[2] != rx[2]) | (ly[2] != ry[2])
    return ResultantHistory(*(c[keep] for c in cols))


def layer_state(resp: Response, ground: tuple[np.ndarray, np.ndarray],
                times: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """One layer's ``x`` [m], ``x'`` [m/s] and ``x'' + x_g''`` [m/s^2] at ``times`` [s] inside its
    history, from the closed forms between its rows (right limits at its own row times)."""
    _, right, _ = _Track(resp, *ground).on(np.asarray(times, dtype=float))
    return right[0], right[1], right[2]
