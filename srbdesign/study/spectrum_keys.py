"""Platform-spectrum keys of verify jobs in batch configs, as the ``verify`` options of the same
names: ``platform_spectrum`` (true, or a mapping of ``damping``, ``t_min``, ``t_max``,
``n_periods``), ``required_spectrum`` (a file, relative to the config) and ``ac156``
(``"S_DS,z/h"`` or ``[S_DS, z/h]``). Values are checked with the key table
(:data:`SPECTRUM_KEYS`); :func:`prepare_job_spectrum` reads the required spectrum and sets the
job's ``spectra`` (SpectrumOptions, RequiredSpectrum), every problem with its key path."""

from __future__ import annotations

from pathlib import Path
from typing import Any, Callable

from srbdesign.options import BadValue, text

_FIELDS = ("damping", "t_min", "t_max", "n_periods", "subdivide")


def platform_spectrum_key(value: Any):
    """``true``/``false`` or a mapping of the oscillators -> the mapping with every field
    (checked as :class:`~srbdesign.design.platform.SpectrumOptions`) or False."""
    from dataclasses import asdict

    from srbdesign.design.platform import SpectrumOptions
    from srbdesign.errors import ParameterError

    expected = ("true, false or a mapping of damping [-], t_min [s], t_max [s], n_periods, subdivide "
                "(defaults 0.05, 0.01, 5, 100, 1)")
    if isinstance(value, bool):
        return asdict(SpectrumOptions()) if value else False
    if not isinstance(value, dict) or any(k not in _FIELDS for k in value):
        raise BadValue(expected)
    for k, v in value.items():
        whole = k in ("n_periods", "subdivide")
        if isinstance(v, bool) or not isinstance(v, int if whole else (int, float)):
            raise BadValue(f"{expected}; {k}: {v!r} is not {'an integer' if whole else 'a number'}")
    given: dict[str, Any] = {k: (v if k in ("n_periods", "subdivide") else float(v)) for k, v in value.items()}
    try:
        return asdict(SpectrumOptions(**given))
    except ParameterError as err:
        raise BadValue(f"{expected}; {err.name}: {err.expected}") from None


def ac156_key(value: Any):
    """``"S_DS,z/h"`` or ``[S_DS, z/h]`` -> ``[S_DS, z/h]``, checked as the AC156 spectrum."""
    from srbdesign.design.platform import ac156_required
    from srbdesign.errors import ParameterError

    expected = "S_DS,z/h ([g], [-]) such as 1.0,0.5 or [1.0, 0.5]"
    parts = value.split(",") if isinstance(value, str) else value
    if not isinstance(parts, (list, tuple)) or len(parts) != 2:
        raise BadValue(expected)
    try:
        s, zh = (float(p) if isinstance(p, str) else p for p in parts)
        ac156_required(s, zh)
        return [float(s), float(zh)]
    except (ValueError, TypeError):
        raise BadValue(expected) from None
    except ParameterError as err:
        raise BadValue(f"{expected}; {err.name}: {err.expected}") from None


SPECTRUM_KEYS: dict[str, Callable] = {"platform_spectrum": platform_spectrum_key,
                                      "required_spectrum": text, "ac156": ac156_key}


def prepare_job_spectrum(col, job, where: dict, base: Path) -> None:
    """The job's ``spectra`` = (SpectrumOptions or None, RequiredSpectrum or None)."""
    from srbdesign.design.platform import SpectrumOptions, required_from_file
    from srbdesign.errors import InputError

    o = job.options
    if any(k in job.invalid for k in SPECTRUM_KEYS):
        return
    if "required_spectrum" in o and "ac156" in o:
        col.add(where["ac156"], f"one required spectrum: give required_spectrum or ac156, not both "
                f"(also {where['required_spectrum']})")
        return
    from srbdesign.design.platform import ac156_required

    required = ac156_required(*o["ac156"]) if "ac156" in o else None
    if "required_spectrum" in o:
        path = Path(o["required_spectrum"])
        try:
            required = required_from_file(path if path.is_absolute() else base / path)
        except InputError as err:
            col.add(where["required_spectrum"], str(err))
            return
    options = SpectrumOptions(**o["platform_spectrum"]) if o.get("platform_spectrum") else None
    if options is None and required is not None:
        options = SpectrumOptions()
    if required is not None and options is not None and abs(required.damping - options.damping) > 1e-12:
        col.add(where.get("platform_spectrum", where.get("ac156", where.get("required_spectrum"))),
                f"the required spectrum is at damping {required.damping:g}, the platform spectra at "
                f"{options.damping:g}: give platform_spectrum: {{damping: {required.damping:g}}}")
        return
    job.spectra = (options, required)
