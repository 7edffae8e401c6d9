"""The platform-spectrum options shared by ``verify`` and ``analyze record`` (declared once),
turned into :class:`~srbdesign.design.platform.SpectrumOptions` and a required spectrum."""

from __future__ import annotations

from pathlib import Path
from typing import Annotated, Optional

import typer

from srbdesign.errors import InputError

PlatformSpectrumOpt = Annotated[bool, typer.Option(
    "--platform-spectrum", help="Response spectra (PSA, SA) of the transmitted acceleration x_u'' + x_g'': what equipment on the isolated platform feels.")]
#: the response-spectrum flags, one help each, also of ``records spectrum`` (there plain values with
#: the same defaults, since it always computes spectra: its own declarations, these help texts)
DAMPING_HELP = "Response spectra: damping ratio of critical [-] (default 0.05)."
T_MIN_HELP = "Response spectra: shortest period [s] (default 0.01)."
T_MAX_HELP = "Response spectra: longest period [s] (default 5)."
N_PERIODS_HELP = "Response spectra: number of periods, log-spaced (default 100)."
DampingOpt = Annotated[Optional[float], typer.Option("--damping", help=DAMPING_HELP, show_default=False)]
TMinOpt = Annotated[Optional[float], typer.Option("--t-min", help=T_MIN_HELP, show_default=False)]
TMaxOpt = Annotated[Optional[float], typer.Option("--t-max", help=T_MAX_HELP, show_default=False)]
NPeriodsOpt = Annotated[Optional[int], typer.Option("--n-periods", help=N_PERIODS_HELP, show_default=False)]
RequiredSpectrumOpt = Annotated[Optional[Path], typer.Option(
    "--required-spectrum", help="Required (qualification) spectrum to compare with: CSV/YAML as --target-spectrum (period [s], or frequency [Hz] by a header such as 'frequency_hz', and SA [g]).")]
Ac156Opt = Annotated[Optional[str], typer.Option(
    "--ac156", metavar="S_DS,Z/H", help="Required spectrum: the ICC-ES AC156 horizontal RRS for S_DS [g] and the height ratio z/h [-] of the floor in the building, e.g. 1.0,0.5.")]
SubdivideOpt = Annotated[Optional[int], typer.Option(
    "--subdivide", help="Platform spectrum: take the peaks also at M equal parts of every interval between rows (the same piecewise-linear input; M times the work; default 1: at the rows, as records spectrum).", show_default=False)]
SpectrumCsvOpt = Annotated[Optional[Path], typer.Option(
    "--spectrum-csv", help="Write the platform spectra (suite mean and max, required spectrum, ratio, each record's SA) as CSV.")]


def spectrum_options(platform: bool, damping, t_min, t_max, n_periods, required_path=None, ac156=None,
                     spectrum_csv=None, subdivide=None):
    """(SpectrumOptions or None, RequiredSpectrum or None). An option of the spectra given
    without ``--platform-spectrum`` (or a required spectrum, which implies it) is refused."""
    if required_path is not None and ac156 is not None:
        raise InputError("--required-spectrum and --ac156 exclude each other: choose one")
    required = None
    if required_path is not None or ac156 is not None:
        from srbdesign.design.platform import parse_ac156, required_from_file

        required = required_from_file(required_path) if required_path is not None else parse_ac156(ac156)
    given = {"--damping": damping, "--t-min": t_min, "--t-max": t_max, "--n-periods": n_periods,
             "--spectrum-csv": spectrum_csv, "--subdivide": subdivide}
    if not platform and required is None:
        unused = [k for k, v in given.items() if v is not None]
        if unused:
            raise InputError(f"{', '.join(unused)}: options of the platform spectrum; add --platform-spectrum")
        return None, None
    from srbdesign.design.platform import SpectrumOptions  # the spectra's module: only when asked for

    defaults = SpectrumOptions()
    options = SpectrumOptions(
        damping=defaults.damping if damping is None else damping,
        t_min=defaults.t_min if t_min is None else t_min,
        t_max=defaults.t_max if t_max is None else t_max,
        n_periods=defaults.n_periods if n_periods is None else n_periods,
        subdivide=defaults.subdivide if subdivide is None else subdivide)
    from srbdesign.budgets import check_samples

    check_samples(options.n_periods, f"--n-periods {options.n_periods}", arrays=8)
    return options, required
