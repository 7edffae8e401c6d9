"""Options of ground motions as engineers prepare them, shared by ``verify``,
``records convert`` and ``records floor``, each derived from :data:`srbdesign.options.OPTIONS`,
and their conversion to the library's typed values."""

from __future__ import annotations

from pathlib import Path
from typing import Annotated, Optional

from srbdesign.cli.common import option, parse_option
from srbdesign.errors import InputError, ParameterError
from srbdesign.options import OPTIONS

TargetSpectrumOpt = Annotated[Optional[Path], option("target_spectrum")]
DesignSpectrumOpt = Annotated[Optional[str], option("design_spectrum")]
ScaleBandOpt = Annotated[Optional[str], option("scale_band")]
# defaults None: resolved below (scaling_options, text_options), so a value given is told apart
ScalingOpt = Annotated[Optional[str], option("scaling")]
MaxScaleOpt = Annotated[Optional[float], option("max_scale")]
MaxScaleErrorOpt = Annotated[bool, option("max_scale_error")]
DtOpt = Annotated[Optional[float], option("dt")]
TimeColumnOpt = Annotated[Optional[str], option("time_column")]
ColumnOpt = Annotated[Optional[str], option("column")]
UnitsOpt = Annotated[Optional[str], option("units")]
SkipRowsOpt = Annotated[Optional[int], option("skip_rows")]


def _given(value, name: str):
    """``value`` as typed, or the option's default where not given (an empty text is given:
    ``--units ""`` is refused, not read as g)."""
    return OPTIONS[name].default if value is None else value


def text_options(dt, time_column, column, units, skip_rows):
    """The :class:`~srbdesign.io.text_record.TextOptions` of the text-record flags (None: not
    given, the default), and the flags given (for :func:`refuse_unused_text_options`)."""
    from srbdesign.io.text_record import TextOptions

    given = tuple(OPTIONS[name].flag for name, value in (
        ("dt", dt), ("time_column", time_column), ("column", column), ("units", units),
        ("skip_rows", skip_rows)) if value is not None)
    options = TextOptions(column=parse_option("column", _given(column, "column")),
                          dt=parse_option("dt", dt), time_column=parse_option("time_column", time_column),
                          units=parse_option("units", _given(units, "units")),
                          skip_rows=parse_option("skip_rows", OPTIONS["skip_rows"].default if skip_rows is None
                                            else skip_rows))
    return options, given


def refuse_unused_text_options(given: tuple[str, ...], records) -> None:
    """Text-record flags ``given`` with none of ``records`` (Records) read from a column text
    file would be silently ignored: refuse them."""
    if given and not any(r.metadata.get("format") == "text" for r in records):
        raise InputError(f"{', '.join(given)}: {'applies' if len(given) == 1 else 'apply'} to column "
                         "text records only (.csv, .tsv, .txt, .dat); none given")


def scaling_options(target, scaling: str | None, max_scale: float | None, max_scale_error: bool) -> dict:
    """``method``, ``max_scale`` and ``max_scale_error`` of target-spectrum scaling; given
    without a target they would be silently ignored: refused."""
    given = [flag for flag, value in (("--scaling", scaling), ("--max-scale", max_scale),
                                      ("--max-scale-error", max_scale_error)) if value not in (None, False)]
    if given and target is None:
        raise InputError(f"{', '.join(given)}: only with a target spectrum (--target-spectrum or "
                         "--design-spectrum, and --scale-band)")
    return dict(method=parse_option("scaling", _given(scaling, "scaling")),
                max_scale=parse_option("max_scale", OPTIONS["max_scale"].default if max_scale is None
                                  else max_scale),
                max_scale_error=max_scale_error)


def target_of(target_spectrum: Path | None, design_spectrum: str | None):
    """The target of ``--target-spectrum`` or ``--design-spectrum`` (not both), or None."""
    from srbdesign.design import parse_design_spectrum, points_target
    from srbdesign.io.target_spectrum import read_target_spectrum

    if target_spectrum is not None and design_spectrum is not None:
        raise ParameterError("--target-spectrum/--design-spectrum", (str(target_spectrum), design_spectrum),
                             "one target, not both")
    if target_spectrum is not None:
        return points_target(read_target_spectrum(target_spectrum))
    return None if design_spectrum is None else parse_design_spectrum(design_spectrum, "--design-spectrum")


def band_of(scale_band: str | None):
    """(T1, T2) [s] of ``--scale-band``, or None."""
    from srbdesign.design import parse_band

    return None if scale_band is None else parse_band(scale_band, "--scale-band")
