"""Units and the one gravity constant used everywhere in srbdesign.

Inside :mod:`srbdesign.core` everything is SI (m, s, kg, N) and angles are in radians;
conversions to g and degrees happen only at the edges (CLI, files, reports).
"""

from __future__ import annotations

import math

#: Gravitational acceleration [m/s^2]. The paper's numbers match 9.81: 550 N on 1 t is
#: mu_star = 550 / (1000 * 9.81) = 0.0561 and eq (10) gives 0.0822 g for theta_l = 3 deg.
G = 9.81


def g_to_mps2(a_g: float) -> float:
    """Acceleration [g] -> [m/s^2]."""
    return a_g * G


def mps2_to_g(a: float) -> float:
    """Acceleration [m/s^2] -> [g]."""
    return a / G


def deg_to_rad(angle_deg: float) -> float:
    """Angle [deg] -> [rad]."""
    return math.radians(angle_deg)


def rad_to_deg(angle_rad: float) -> float:
    """Angle [rad] -> [deg]."""
    return math.degrees(angle_rad)
