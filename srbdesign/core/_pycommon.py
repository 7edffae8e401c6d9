"""Helpers every Python kernel twin shares: the restoring force and the event time (the twins
of ``restoring`` and ``event_time`` in ``_ckernel.c``). A leaf: it imports nothing of srbdesign,
so the twins that call it import one way.
"""

from __future__ import annotations

import math


def restoring(p, r, x, v, zone):
    """``restoring``: eqs (20)-(22), and an end stop's F_s = k_s (x - s D_s) + c_s x' in contact."""
    Fr = p.k * x if zone == 0 else p.F_slope * zone
    if r.on:
        Fr += p.stop_k * (x - r.side * p.stop_D) + p.stop_c * v
    return Fr


def event_time(tc, tau, te):
    """The time of an event found ``tau > 0`` after ``tc``: ``tc + tau``, but never ``tc`` itself.

    An event closer than half an ulp of ``tc`` (a breakaway whose holding force is a few nN short
    of F_D while it changes by MN/s, a grazing root) would round back to ``tc``, where the same
    forcing finds it again and the integrator stalls; it is taken at the next representable
    time instead, where the regime it starts holds (an error below one ulp of the time).
    """
    tn = tc + tau
    return math.nextafter(tc, te) if (tau > 0.0 and tn <= tc) else tn
