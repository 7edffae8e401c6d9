"""Bad input to the core: a ParameterError naming the parameter, value and range."""

from __future__ import annotations

import math

import numpy as np
import pytest

from srbdesign.core import Harmonic, SampledExcitation, make_bearing
from srbdesign.errors import ParameterError

OK = dict(m=1000.0, theta_l_deg=3.0, F_D=550.0, R=0.1)


@pytest.mark.parametrize("change, match", [
    (dict(m=0.0), r"m \(mass\) = 0.0: expected a positive mass \[kg\]"),
    (dict(m=-1.0), r"m \(mass\) = -1.0"),
    (dict(R=0.0), r"R \(arc radius\) = 0.0: expected a positive arc radius \[m\]"),
    (dict(R=None, d=-0.01), r"d \(arc range\) = -0.01"),
    (dict(theta_l_deg=15.5), r"theta_l = 15.5: expected an angle in \[0, 15\] deg"),
    (dict(theta_u_deg=-1.0), r"theta_u = -1.0"),
    (dict(theta_l_deg=0.0), r"at least one sloping angle above 0 deg"),
    (dict(F_D=-1.0), r"F_D \(friction\) = -1.0: expected zero or a positive friction force"),
    (dict(F_D=None, mu_star=-0.1), r"mu_star \(friction ratio\) = -0.1"),
    (dict(R_m=-0.1), r"R_m \(roller mass ratio\) = -0.1"),
    (dict(beta=-0.5), r"beta \(inertance ratio\) = -0.5"),
    (dict(m=math.nan), r"m \(mass\) = nan: expected a finite number"),
    (dict(R=None, d=None), r"an arc radius R \[m\] or an arc range d \[m\]"),
])
def test_bad_bearing(change, match):
    with pytest.raises(ParameterError, match=match):
        make_bearing(**{**OK, **change})


def test_force_jump_warning():
    """Both R and d given and the restoring force jumps by > 1 % at |x_u| = d: a warning."""
    assert make_bearing(**OK, d=0.0105).warnings == ()  # Table 1: 0.27 %
    b = make_bearing(**OK, d=0.02)
    assert len(b.warnings) == 1 and "jumps by 91.0 %" in b.warnings[0]


@pytest.mark.parametrize("kw, match", [
    (dict(A_g=0.0, T_g=1.0), r"amplitude A_g = 0.0"),
    (dict(A_g=3.0, T_g=-1.0), r"period T_g = -1.0"),
    (dict(A_g=3.0, T_g=1.0, T=0.0), r"duration T = 0.0"),
    (dict(A_g=3.0, T_g=1.0, T_0=-2.0), r"ramp time T_0 = -2.0"),
])
def test_bad_harmonic(kw, match):
    with pytest.raises(ParameterError, match=match):
        Harmonic(**kw)


@pytest.mark.parametrize("dt, accel, match", [
    (0.01, [], r"record = '0 samples': expected at least 2"),
    (0.01, [0.0, np.nan, 1.0], r"record = 'sample 1 = nan': expected finite accelerations"),
    (0.01, [0.0, np.inf], r"sample 1 = inf"),
    (0.0, [0.0, 1.0], r"dt \(record time step\) = 0.0"),
])
def test_bad_record(dt, accel, match):
    with pytest.raises(ParameterError, match=match):
        SampledExcitation(dt, np.array(accel))


@pytest.mark.parametrize("stop", [-1.0, math.nan])
def test_bad_stop_above(stop):
    """``simulate(stop_above=)`` (the beta search's early stop) takes None, 0, inf or a positive
    acceleration; a negative or NaN one is refused, never read as "off"."""
    from srbdesign.core import simulate

    with pytest.raises(ParameterError, match=r"stop_above = .*: expected a non-negative acceleration"):
        simulate(make_bearing(**OK), Harmonic(0.3 * 9.81, 1.0, 1.0, 2.0), stop_above=stop)
