"""srbdesign: acceleration-based design of sloped rolling-type bearings with an added
rotational inerter (ARI-SRBs), after Y.-A. Lai, S.-J. Wang and T.-Y. Hsu, "Acceleration-Based
Design Procedure for Sloped Rolling-Type Bearings with an Added Rotational Inerter",
Shock and Vibration 2023.

Glossary (symbol, meaning, SI unit inside the core, equation of the paper):

=========  =====================================================  ==========  ===========
symbol     meaning                                                unit        equation
=========  =====================================================  ==========  ===========
m          mass of the protected object and upper plate           kg          (1)-(10)
theta_u    sloping angle of the upper rolling surface             rad         (10)
theta_l    sloping angle of the lower rolling surface             rad         (10)
F_D        friction damping force (Coulomb)                       N           (10)
mu_star    F_D / (m g)                                            -           Sec. 2.3.2
R          curvature radius of the arc rolling range              m           (11), (12)
d          half-width of the arc rolling range, |x_u| <= d        m           (11), (12)
R_m        roller mass ratio m_r / m                              -           (13)-(15)
beta       inertance ratio b / m                                  -           (19)-(22)
b          inertance of the added rotational inerter              kg          (19)
gamma_m    gear ratio (r_gw r_fw) / (r_rp r_fp)                   -           (19)
A_g        target amplitude of the harmonic excitation            m/s^2       (16)
T_g        period of the harmonic excitation                      s           (16)
T_0, T     ramp time and total duration of the harmonic           s           (16)
x_u        displacement of the upper plate relative to ground     m           (1)
x_g''      ground acceleration                                    m/s^2       (1)
R_a, R_d   ARI-SRB vs IRM-SRB acceleration / displacement index   %           (23), (24)
Err_a/d    IRM-SRB vs SRB acceleration / displacement error       %           (17), (18)
g          gravitational acceleration, 9.81                       m/s^2       srbdesign.units.G
=========  =====================================================  ==========  ===========

Three lines for a notebook::

    import srbdesign
    design = srbdesign.size(pga=0.4, target=0.1, mass=4000, srbs=4)        # -> srbdesign.Design
    check = srbdesign.verify(design, ["FF-7", "FF-24"], records_dir="...")  # -> srbdesign.Verification

Layers (each imports only those below it): ``units``, ``errors``, ``options`` < ``core`` (numerics,
SI) < ``io`` (files) < ``design`` (size, verify, adjust) < ``report`` (figures, Markdown/HTML)
< ``study`` (sweeps, batch runner) < ``cli`` (typer).
"""

from typing import Any

__version__ = "0.1.0"

#: Public name -> the module that defines it. Loaded on first use (PEP 562), so that
#: ``import srbdesign.core`` loads no file readers (YAML) and the CLI starts fast.
_EXPORTS = {
    "Harmonic": "srbdesign.core.excitation", "SampledExcitation": "srbdesign.core.excitation",
    "Response": "srbdesign.core.integrator", "simulate": "srbdesign.core.integrator",
    "Bearing": "srbdesign.core.models", "make_bearing": "srbdesign.core.models",
    "Adjustment": "srbdesign.design", "BearingSpec": "srbdesign.design", "Design": "srbdesign.design",
    "RecordResult": "srbdesign.design", "Verification": "srbdesign.design",
    "analyze": "srbdesign.design", "apply_overrides": "srbdesign.design",
    "bearing_from_options": "srbdesign.design", "load_design": "srbdesign.design",
    "size": "srbdesign.design", "verify": "srbdesign.design",
    "design_target": "srbdesign.design", "points_target": "srbdesign.design",
    "prepare_pairs": "srbdesign.design", "prepare_records": "srbdesign.design",
    "SpectrumOptions": "srbdesign.design", "ac156_required": "srbdesign.design",
    "required_from_file": "srbdesign.design",
    "history_spectrum": "srbdesign.core.platform_spectrum",
    "SrbdesignError": "srbdesign.errors",
    "Record": "srbdesign.io", "load_catalog": "srbdesign.io", "read_record": "srbdesign.io",
    "resolve_records": "srbdesign.io",
    "PairExcitation": "srbdesign.core.bidirectional", "make_pair": "srbdesign.core.bidirectional",
    "simulate_pair": "srbdesign.core.bidirectional", "check_pair": "srbdesign.core.bidirectional",
    "sweep_angles": "srbdesign.core.bidirectional",
    "PairResult": "srbdesign.design",
    "RecordPair": "srbdesign.io.pairs", "resolve_pairs": "srbdesign.io.pairs",
    "G": "srbdesign.units",
}
__all__ = ["__version__", *sorted(_EXPORTS)]


def __getattr__(name: str) -> Any:
    if name in _EXPORTS:
        import importlib

        value = getattr(importlib.import_module(_EXPORTS[name]), name)
        globals()[name] = value
        return value
    raise AttributeError(f"module 'srbdesign' has no attribute {name!r}")


def __dir__() -> list[str]:
    return sorted(set(globals()) | set(_EXPORTS))
