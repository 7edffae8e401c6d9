"""Random bearings and records shared by the property tests (hypothesis strategies)."""

from __future__ import annotations

import numpy as np
from hypothesis import strategies as st

from srbdesign.units import G

#: make_bearing keywords over the ranges the property tests cover
bearings = st.fixed_dictionaries({
    "m": st.floats(100.0, 1e5),
    "theta_u_deg": st.sampled_from([0.0, 0.5, 2.0]),
    "theta_l_deg": st.floats(0.5, 10.0),
    "mu_star": st.floats(0.0, 0.15),
    "R": st.floats(0.02, 1.0),
    "R_m": st.sampled_from([0.0, 0.005, 0.2]),
    "beta": st.floats(0.0, 2.0),
})


def random_record(seed: int, pga: float, smooth: int) -> np.ndarray:
    """400 samples of white noise smoothed by a ``smooth``-point moving mean, scaled to a PGA of
    ``pga`` [g]; returned in [m/s^2]."""
    rng = np.random.default_rng(seed)
    a = np.convolve(rng.standard_normal(400), np.ones(smooth) / smooth, mode="same")
    return a / np.abs(a).max() * pga * G
