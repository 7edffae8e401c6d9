"""Units and the one gravity constant used everywhere in srbdesign.

Inside :mod:`srbdesign.core` everything is SI (m, s, kg, N) and angles are in radians;
conversions to g and degrees happen only at the edges (CLI, files, reports).
"""

from __future__ import annotations

#: Gravitational acceleration [m/s^2]. The paper's numbers match 9.81: 550 N on 1 t is
#: mu_star = 550 / (1000 * 9.81) = 0.0561 and eq (10) gives 0.0822 g for theta_l = 3 deg.
G = 9.81

