"""End stops: the finite stroke of an isolator and the bumper it ends on (docs/end-stops.md).

A stop at ``|x_u| = D_s`` on each side. Past it the bearing presses on a Kelvin-Voigt contact,
``F_s = k_s (|x_u| - D_s) sgn x_u + c_s x_u'``, that never pulls: contact ends where ``|x_u|``
returns to ``D_s`` or where ``F_s`` falls to zero, whichever comes first. In contact the equation
of motion of eqs (20)-(22) gains ``F_s`` on the restoring side and stays linear: a damped
oscillator ``M x'' + c_s x' + (k + k_s) x = ...`` with the rest of the forcing, integrated by the
kernel in closed form (``_ckernel_stop.inc.c``).

The damping is given as the contact's damping ratio ``zeta_s = c_s / (2 sqrt(k_s M))`` (``M``
of eq 20, the inerter's inertance included: the mass that strikes the stop) or as a coefficient
of restitution ``e``, the ratio of rebound to impact velocity of a free impact. For a contact
that never pulls that ratio is (Section "Restitution" of docs/end-stops.md)

    e = exp(-zeta (pi - 2 asin zeta) / sqrt(1 - zeta^2))    (zeta < 1; its continuation above),

the velocity at the instant ``F_s`` reaches zero; the classical relation
``zeta = -ln e / sqrt(pi^2 + ln^2 e)`` (Anagnostopoulos 1988) is that of a contact that may pull
until ``|x_u| = D_s`` and gives a rebound above ``e v0`` here (``anagnostopoulos_zeta``).
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any

from srbdesign.errors import ParameterError


def restitution_of_zeta(zeta: float) -> float:
    """Rebound over impact velocity of a free impact on a contact of damping ratio ``zeta``
    [-] that never pulls (the velocity where ``F_s`` returns to zero) [-]."""
    if zeta <= 0.0:
        return 1.0
    # pi - 2 asin(zeta) = 2 acos(zeta), written so that it stays accurate near zeta = 1
    if zeta < 1.0:
        phase = 2.0 * math.acos(zeta) / math.sqrt((1.0 - zeta) * (1.0 + zeta))
    elif zeta == 1.0:
        phase = 2.0
    else:
        phase = 2.0 * math.acosh(zeta) / math.sqrt((zeta - 1.0) * (zeta + 1.0))
    return math.exp(-zeta * phase)


def zeta_of_restitution(e: float) -> float:
    """The damping ratio ``zeta_s`` [-] whose free impact rebounds at ``e`` times the impact
    velocity (the inverse of :func:`restitution_of_zeta`, by bisection to round-off)."""
    if not 0.0 < e <= 1.0:
        raise ParameterError("stop restitution e", e, "a coefficient of restitution in (0, 1]")
    if e == 1.0:
        return 0.0
    lo, hi = 0.0, 1.0
    while restitution_of_zeta(hi) > e:  # e(zeta) decreases from 1 (zeta 0) to 0 (zeta -> inf)
        lo, hi = hi, 2.0 * hi
    for _ in range(200):
        mid = 0.5 * (lo + hi)
        if mid in (lo, hi):
            break
        if restitution_of_zeta(mid) > e:
            lo = mid
        else:
            hi = mid
    return hi if abs(restitution_of_zeta(hi) - e) <= abs(restitution_of_zeta(lo) - e) else lo


def anagnostopoulos_zeta(e: float) -> float:
    """``-ln e / sqrt(pi^2 + ln^2 e)`` [-] (Anagnostopoulos 1988): the damping ratio of a contact
    that may pull until it separates at ``D_s``; for reference (the kernel's never pulls)."""
    ln = math.log(e)
    return -ln / math.sqrt(math.pi * math.pi + ln * ln)


@dataclass(frozen=True)
class EndStop:
    """A stop at ``|x_u| = D_s`` on each side of the bearing, SI units.

    Attributes
    ----------
    D_s : free stroke to the stop [m]
    k_s : contact stiffness [N/m]
    zeta_s : contact damping ratio ``c_s / (2 sqrt(k_s M))`` [-]
    restitution : the coefficient of restitution ``zeta_s`` was derived from [-] (None: given
        as a damping ratio)
    rating : force capacity of the stop [N] (None: not given)
    """

    D_s: float
    k_s: float
    zeta_s: float = 0.0
    restitution: float | None = None
    rating: float | None = None

    def c_s(self, M: float) -> float:
        """Contact damping ``2 zeta_s sqrt(k_s M)`` [N s/m] for the inertia ``M`` [kg] of eq (20)."""
        return 2.0 * self.zeta_s * math.sqrt(self.k_s * M)

    def kernel(self, M: float) -> tuple[float, float, float]:
        """``(D_s, k_s, c_s)`` as the kernel takes them."""
        return (self.D_s, self.k_s, self.c_s(M))

    def stored_energy(self, x: float, in_contact: bool) -> float:
        """``k_s (|x| - D_s)^2 / 2`` in contact, else 0 [J]."""
        delta = abs(x) - self.D_s
        return 0.5 * self.k_s * delta * delta if in_contact else 0.0

    def describe(self) -> dict[str, Any]:
        """The stop at the edge units for output."""
        return {"stop_m": self.D_s, "stop_stiffness_N_per_m": self.k_s, "stop_damping": self.zeta_s,
                "stop_restitution": (self.restitution if self.restitution is not None
                                     else restitution_of_zeta(self.zeta_s)),
                "stop_rating_N": self.rating}


def make_stop(D_s: float, k_s: float | None, *, restitution: float | None = None,
              damping: float | None = None, rating: float | None = None) -> EndStop:
    """Validate and build an :class:`EndStop`: ``D_s`` [m] > 0, ``k_s`` [N/m] > 0, one of
    ``restitution`` e in (0, 1] or ``damping`` zeta_s >= 0 (neither: e = 1, no damping),
    ``rating`` [N] > 0 or None."""
    from srbdesign.options import check_option

    def checked(option: str, name: str, value: object) -> float:
        # the option's one check (docs/input-checks.md), the refusal naming the keyword
        if value is None:
            raise ParameterError(name, None, _expected(option), option=option)
        return float(check_option(option, value, name))

    D_s = checked("stop", "D_s", D_s)
    k_s = checked("stop_stiffness", "k_s", k_s)
    if restitution is not None and damping is not None:
        raise ParameterError("restitution / damping", (restitution, damping), "one of them, not both")
    if damping is not None:
        zeta, e = checked("stop_damping", "damping", damping), None
    elif restitution is not None:
        e = checked("stop_restitution", "restitution", restitution)
        zeta = zeta_of_restitution(e)
    else:
        zeta, e = 0.0, None
    if rating is not None:
        rating = checked("stop_rating", "rating", rating)
    return EndStop(D_s, k_s, zeta, e, rating)


def _expected(option: str) -> str:
    from srbdesign.options import OPTIONS

    check: Any = OPTIONS[option].check
    return str(check.expected)
