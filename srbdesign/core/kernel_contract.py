"""The integrator kernel's contract: its codes, its ABI version and its result types.

A leaf (no srbdesign imports) that the dispatcher :mod:`srbdesign.core._kernel` and the Python
twins (``_pykernel``, ``_pyharmonic``, ``_pystop``) all import, so that the codes are defined
once on the Python side. The C kernel (``_ckernel.c``) keeps its own ``#define``s;
tests/test_kernel_contract.py parses them and holds them equal to these.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

EV_STICK = 1
EV_BREAKAWAY = 2
EV_REVERSAL = 3
EV_ENTER_SLOPE = 4
EV_ENTER_ARC = 5
EV_STOP_IMPACT = 6  #: end stop: arrival at |x| = D_s, contact begins
EV_STOP_RELEASE = 7  #: end stop: contact ends (|x| = D_s or F_s = 0)
EV_STOP_RECONTACT = 8  #: end stop: contact resumes beyond D_s after a release at F_s = 0

EVENT_NAMES = {
    EV_STICK: "stick",
    EV_BREAKAWAY: "breakaway",
    EV_REVERSAL: "reversal",
    EV_ENTER_SLOPE: "enter_slope",
    EV_ENTER_ARC: "enter_arc",
    EV_STOP_IMPACT: "stop_impact",
    EV_STOP_RELEASE: "stop_release",
    EV_STOP_RECONTACT: "stop_recontact",
}

STATUS_OK = 0
STATUS_STOPPED = 1  #: the running peak acceleration passed ``stop_above``: the run ended there
STATUS_STALLED = 2
STATUS_FULL = 3
STATUS_LIFT_OFF = 4  #: vertical ground motion: g_eff reached 0 (lift-off): the run ended there
#: the work budget (``max_steps``) is spent: the sub-steps taken and the fewest the rest of the run
#: needs exceed it, and the run ended there (integrator.simulate raises a BudgetError)
STATUS_BUDGET = 5

#: how a sub-step ends (internal to the kernel twins, as in ``_ckernel.c``)
END_NONE = 0
END_VELOCITY_ZERO = 1
END_BOUNDARY = 2
END_BREAKAWAY = 3
END_STOP_EDGE = 4  # end stop: |x| = D_s
END_STOP_FORCE = 5  # end stop: k_s delta + c_s delta' crosses zero
END_ELASTIC_RANGE = 6  # pre-slip friction: |x| = d in the elastic regime

#: the ``SRB_ABI_VERSION`` of _ckernel.c whose structs ``_kernel`` mirrors
ABI_VERSION = 10


@dataclass(frozen=True)
class KernelResult:
    """Raw output of one kernel run (SI units; histories empty unless kept)."""

    status: int
    t: np.ndarray
    x: np.ndarray
    v: np.ndarray
    a_abs: np.ndarray
    event_t: np.ndarray
    event_kind: np.ndarray
    event_x: np.ndarray
    event_v: np.ndarray
    peak_acceleration: float  #: max |x'' + f| [m/s^2]
    t_peak_acceleration: float  #: [s]
    peak_displacement: float  #: max |x| [m]
    t_peak_displacement: float  #: [s]
    peak_velocity: float  #: max |x'| [m/s]
    peak_relative_acceleration: float  #: max |x''| [m/s^2]
    x_end: float  #: [m]
    v_end: float  #: [m/s]
    input_work: float  #: [J]
    friction_work: float  #: [J]
    n_substeps: int
    n_impacts: int = 0  #: end stop: arrivals at |x| = D_s
    peak_impact_velocity: float = 0.0  #: max |x'| at an arrival [m/s]
    peak_stop_force: float = 0.0  #: max |F_s| [N]
    stop_work: float = 0.0  #: work done on the stop, \int F_s x' dt [J]
    stop_end: int = 0  #: in contact at the end: the side (+1/-1), else 0
    mode_end: int = 0  #: regime at the end: 0 stick, +1/-1 slip direction
    zone_end: int = 0  #: range at the end: 0 arc, +1/-1 sloped range on that side
    stop_side_end: int = 0  #: end stop: the side while ``|x| >= D_s`` at the end, else 0
    anchor_x_end: float = 0.0  #: pre-slip friction: where the element last stuck [m]
    anchor_f_end: float = 0.0  #: pre-slip friction: its force there [N]
    #: vertical ground motion (``integrate_vertical``): the lift-off time [s] (first g_eff = 0,
    #: where the run ended) or None; the work of the vertical motion ``\int s'(t) V(x) dt`` [J]
    #: (``s = g_eff / g``, ``V`` the potential of eqs 20-22 at g); ``s`` where the run ended [-]
    #: (``vertical_work`` None: not asked for)
    t_lift_off: float | None = None
    vertical_work: float | None = 0.0
    s_end: float = 1.0
    #: the time the run reached [s]: its last sample (knot) where it finished, else where it ended
    #: (stopped, lifted off, refused at ``STATUS_BUDGET``); None in a result built by hand
    t_end: float | None = None

    def end_state(self, t_end: float) -> KernelState:
        """The state at the end (time ``t_end`` [s], the last sample's) that continues this run."""
        return KernelState(t_end, self.x_end, self.v_end, self.mode_end, self.zone_end,
                           self.stop_side_end, 1 if self.stop_end != 0 else 0, self.anchor_x_end,
                           self.anchor_f_end)


@dataclass(frozen=True)
class KernelState:
    """The integrator's whole state at a sample time: a run that starts from it over the samples
    after ``t`` continues the run that ended there bit for bit (the kernel is causal: a sample
    interval sees its two samples and this state only). At rest: ``KernelState(t, 0, 0, 0, 0, 0, 0)``.

    ``t`` [s]; ``x`` [m]; ``v`` [m/s]; ``mode`` 0 stick, +1/-1 slip direction; ``zone`` 0 arc
    range, +1/-1 sloped range on that side; ``stop_side`` end stop: the side while
    ``|x| >= D_s`` there, else 0; ``stop_on`` 1 while in contact with it; ``anchor_x`` [m],
    ``anchor_f`` [N] pre-slip friction: where the friction element last stuck and its force
    there (at rest from the start: 0, 0).
    """

    t: float
    x: float
    v: float
    mode: int
    zone: int
    stop_side: int = 0
    stop_on: int = 0
    anchor_x: float = 0.0
    anchor_f: float = 0.0
