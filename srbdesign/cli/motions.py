"""Options of ground motions as engineers prepare them (issue 13), shared by ``verify``,
``records convert`` and ``records floor``, each derived from :data:`srbdesign.options.OPTIONS`,
and their conversion to the library's typed values."""

from __future__ import annotations

from pathlib import Path
from typing import Annotated, Optional

import typer

from srbdesign.errors import ParameterError
from srbdesign.options import OPTIONS, BadValue


def _opt(name: str, kind, flag: str | None = None):
    o = OPTIONS[name]
    return Annotated[Optional[kind], typer.Option(flag or o.flag, help=o.help)]


TargetSpectrumOpt = _opt("target_spectrum", Path)
DesignSpectrumOpt = _opt("design_spectrum", str)
ScaleBandOpt = _opt("scale_band", str)
ScalingOpt = Annotated[str, typer.Option("--scaling", help=OPTIONS["scaling"].help)]
MaxScaleOpt = Annotated[float, typer.Option("--max-scale", help=OPTIONS["max_scale"].help)]
MaxScaleErrorOpt = Annotated[bool, typer.Option("--max-scale-error", help=OPTIONS["max_scale_error"].help)]
DtOpt = _opt("dt", float)
TimeColumnOpt = _opt("time_column", str)
ColumnOpt = _opt("column", str)
UnitsOpt = Annotated[str, typer.Option("--units", help=OPTIONS["units"].help)]
SkipRowsOpt = Annotated[int, typer.Option("--skip-rows", help=OPTIONS["skip_rows"].help)]


def checked(name: str, value, flag: str | None = None):
    """``value`` through the option's check; a bad one is a ParameterError naming the flag
    (``flag`` when the command spells the option otherwise, e.g. ``--period`` of ``records floor``)."""
    if value is None:
        return None
    try:
        return OPTIONS[name].check(value)
    except BadValue as bad:
        raise ParameterError(flag or OPTIONS[name].flag, value, str(bad)) from None


def text_options(dt, time_column, column, units, skip_rows):
    """The :class:`~srbdesign.io.text_record.TextOptions` of the text-record flags."""
    from srbdesign.io.text_record import TextOptions

    return TextOptions(column=checked("column", column or OPTIONS["column"].default),
                       dt=checked("dt", dt), time_column=checked("time_column", time_column),
                       units=checked("units", units), skip_rows=checked("skip_rows", skip_rows))


def target_of(target_spectrum: Path | None, design_spectrum: str | None):
    """The target of ``--target-spectrum`` or ``--design-spectrum`` (not both), or None."""
    from srbdesign.design import parse_design_spectrum, points_target
    from srbdesign.io.target_spectrum import read_target_spectrum

    if target_spectrum is not None and design_spectrum is not None:
        raise ParameterError("--target-spectrum/--design-spectrum", (str(target_spectrum), design_spectrum),
                             "one target, not both")
    if target_spectrum is not None:
        return points_target(read_target_spectrum(target_spectrum))
    return None if design_spectrum is None else parse_design_spectrum(design_spectrum)


def band_of(scale_band: str | None):
    """(T1, T2) [s] of ``--scale-band``, or None."""
    from srbdesign.design import parse_band

    return None if scale_band is None else parse_band(scale_band)
