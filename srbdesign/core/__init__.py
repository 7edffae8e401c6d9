"""Pure numerics of srbdesign, in SI units and radians.

Nothing here opens a file, prints, or imports typer, rich, yaml or matplotlib.

- :mod:`srbdesign.core.models`: the bearing parameter set and the coefficients of eqs (10)-(15), (20)-(22)
- :mod:`srbdesign.core.excitation`: eq (16) harmonic ramp and sampled records
- :mod:`srbdesign.core.integrator`: ``simulate(bearing, excitation) -> Response`` (exact stick-slip)
"""

from srbdesign.core.excitation import Harmonic, SampledExcitation
from srbdesign.core.integrator import Response, simulate
from srbdesign.core.models import Bearing, make_bearing

__all__ = ["Bearing", "make_bearing", "Harmonic", "SampledExcitation", "Response", "simulate"]
