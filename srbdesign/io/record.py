"""The record type of srbdesign and the text helpers its readers share.

A record is converted once, when read: inside srbdesign it is a time step ``dt_s`` [s] and an
acceleration history in [g] (``Record.acceleration_g``; ``Record.acceleration_mps2`` gives [m/s^2]
with ``srbdesign.units.G``). Readers never print: anything a user should know (extra values dropped,
a PGA that differs from the paper's table) is returned in ``Record.warnings`` /
``RecordSet.warnings``. Bad input raises :class:`~srbdesign.errors.RecordFormatError` naming the
file and line, what was found and what was expected.
"""

from __future__ import annotations

import math
import re
from dataclasses import dataclass, field, replace
from pathlib import Path

import numpy as np

from srbdesign.errors import ParameterError, RecordFormatError, RecordNotFoundError
from srbdesign.options import check_option
from srbdesign.units import G


def show_found(text: str, limit: int = 60) -> str:
    """A found value for an error message: stripped, shortened, quoted."""
    text = text.strip()
    if len(text) > limit:
        text = text[: limit - 3] + "..."
    return repr(text)


#: [m/s] PGV above which a record is flagged: about 3x the largest recorded (near-fault pulses,
#: ~3 m/s), so that a record scaled to a large PGA is not flagged, while a dt in ms (x1000) is
MAX_PLAUSIBLE_PGV = 10.0


@dataclass(frozen=True, eq=False)
class Record:
    """One ground-motion acceleration history.

    Attributes
    ----------
    name : the catalog ID (``FF-7``) or the file stem
    dt_s : time step [s]
    acceleration_g : ground acceleration [g], a read-only float array
    path : the file it was read from, or None
    metadata : earthquake, station, component, year, set, source, table_pga_g, table_pgv_mps, ...
        where known
    warnings : messages for the user (never printed here)
    vertical : the vertical ground acceleration on the same samples [g], up positive, as a
        Record (:mod:`srbdesign.io.vertical`), or None; scaled with this record unless its own
        factor was given (``metadata["scale_fixed"]``)

    ``eq=False``: records compare by identity (an array field has no single truth value).
    """

    name: str
    dt_s: float
    acceleration_g: np.ndarray
    path: str | None = None
    metadata: dict = field(default_factory=dict)
    warnings: tuple[str, ...] = ()
    vertical: "Record | None" = None

    def __post_init__(self) -> None:
        accel = np.array(self.acceleration_g, dtype=float).reshape(-1)
        accel.setflags(write=False)
        object.__setattr__(self, "acceleration_g", accel)
        object.__setattr__(self, "warnings", tuple(self.warnings))
        object.__setattr__(self, "metadata", dict(self.metadata))
        dt = self.dt_s
        if isinstance(dt, bool) or not isinstance(dt, (int, float)) or not math.isfinite(dt) or dt <= 0:
            raise ParameterError("dt_s", dt, "a positive time step in s")
        object.__setattr__(self, "dt_s", float(dt))
        if accel.size == 0:
            raise ParameterError("acceleration_g", "[]", "at least one acceleration value")
        if not np.all(np.isfinite(accel)):
            raise ParameterError("acceleration_g", "non-finite values", "finite accelerations in g")
        note = self._pgv_note()
        if note and note not in self.warnings:
            object.__setattr__(self, "warnings", (*self.warnings, note))

    def _pgv_note(self) -> str | None:
        """A warning when the PGV is beyond any ground motion (187 km/s was once accepted
        silently): the time step or the units are then almost surely wrong."""
        pgv = self.pgv_mps
        if pgv <= MAX_PLAUSIBLE_PGV:
            return None
        return (f"{self.name}: PGV {pgv:.3g} m/s (integrated from the accelerations) is beyond any "
                f"recorded ground motion (the largest are about 3 m/s; warned above "
                f"{MAX_PLAUSIBLE_PGV:g} m/s): check the time step dt = {self.dt_s:g} s (a dt in ms, "
                "or a count, gives this) and the units of the file; the results use it as given")

    @property
    def npts(self) -> int:
        """Number of samples."""
        return int(self.acceleration_g.size)

    @property
    def duration(self) -> float:
        """Time of the last sample [s]: ``(npts - 1) * dt``."""
        return (self.npts - 1) * self.dt_s

    @property
    def time(self) -> np.ndarray:
        """Sample times [s], starting at 0."""
        return np.arange(self.npts) * self.dt_s

    @property
    def acceleration_mps2(self) -> np.ndarray:
        """Ground acceleration [m/s^2] (``acceleration_g * G``, G = 9.81)."""
        return self.acceleration_g * G

    @property
    def pga_g(self) -> float:
        """Peak ground acceleration, max |a| [g]."""
        return float(np.max(np.abs(self.acceleration_g)))

    @property
    def velocity_mps(self) -> np.ndarray:
        """Ground velocity [m/s]: trapezoid integration of ``acceleration_mps2`` from rest."""
        a = self.acceleration_mps2
        v = np.zeros_like(a)
        v[1:] = np.cumsum(0.5 * (a[1:] + a[:-1]) * self.dt_s)
        return v

    @property
    def pgv_mps(self) -> float:
        """Peak ground velocity [m/s] of the trapezoid-integrated (unfiltered) velocity."""
        return float(np.max(np.abs(self.velocity_mps)))

    def scaled_to_pga(self, pga_g: float) -> "Record":
        """A copy scaled so that its PGA is ``pga_g`` [g]; metadata gains ``scale_factor``."""
        check_scale_pga(pga_g)
        current = self.pga_g
        if current <= 0:
            raise ParameterError(f"{self.name}: PGA", current, "a record that is not all zeros "
                                 "(an all-zero record has no PGA to scale)")
        return self.scaled_by(float(pga_g) / current)

    def scaled_by(self, factor: float) -> "Record":
        """A copy with every acceleration times ``factor`` [-]; metadata gains ``scale_factor``."""
        meta = dict(self.metadata)
        meta["scale_factor"] = factor * float(meta.get("scale_factor", 1.0))
        old = self._pgv_note()  # the scaled copy makes its own
        return replace(self, acceleration_g=self.acceleration_g * factor, metadata=meta,
                       warnings=tuple(w for w in self.warnings if w != old),
                       vertical=vertical_times(self.vertical, factor))


def vertical_times(vertical: Record | None, factor: float) -> Record | None:
    """A horizontal's ``vertical`` after the horizontal was scaled by ``factor`` [-]: scaled by it
    too, unless the vertical has its own factor (``--vertical-scale``: ``scale_fixed``)."""
    if vertical is None or vertical.metadata.get("scale_fixed"):
        return vertical
    return vertical.scaled_by(factor)


def check_scale_pga(pga_g: object, name: str = "scale_pga") -> float:
    """``pga_g`` [g] as a target PGA of scaling, by the ``scale_pga`` option's check (positive,
    finite, at most 20 g: the ground motions the core accepts); else a ParameterError naming
    the option as ``name`` (the keyword; the command line spells it ``--scale-pga``)."""
    return check_option("scale_pga", pga_g, name)


@dataclass
class RecordSet:
    """The records a list of specs resolved to.

    records : in the order given (a set in catalog order), without duplicates
    missing : catalog IDs of a named set that have no file in the records directory
    warnings : every warning, including each record's own ``Record.warnings``
    """

    records: list[Record] = field(default_factory=list)
    missing: list[str] = field(default_factory=list)
    warnings: list[str] = field(default_factory=list)


# --------------------------------------------------------------------------------------------
# PEER AT2
# --------------------------------------------------------------------------------------------


def read_text(path: Path) -> str:
    """File -> text; missing, empty and binary files are errors."""
    if not path.exists():
        raise RecordNotFoundError(f"{path}: file not found")
    if path.is_dir():
        raise RecordFormatError(path, "is a directory, expected a record file")
    try:
        data = path.read_bytes()
    except OSError as exc:
        raise RecordFormatError(path, f"cannot be read ({exc.strerror or exc})") from None
    if not data.strip():
        raise RecordFormatError(path, "empty file, expected a ground-motion record")
    bad = re.search(rb"[\x00-\x08\x0e-\x1f\x7f]", data)
    if bad is not None:
        line = data.count(b"\n", 0, bad.start()) + 1
        raise RecordFormatError(
            path,
            f"binary content (byte 0x{data[bad.start()]:02x} at offset {bad.start()}), "
            "expected a text file",
            line,
        )
    try:
        return data.decode("utf-8")
    except UnicodeDecodeError:
        return data.decode("latin-1")


def split_lines(text: str) -> list[str]:
    """Lines without their ends (LF, CRLF or CR), a final empty piece dropped."""
    lines = re.split(r"\r\n|\r|\n", text)
    if lines and lines[-1] == "":
        lines.pop()
    return lines

