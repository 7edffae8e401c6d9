"""Output files: nothing a user wrote is overwritten silently.

Every file srbdesign writes carries :data:`MARKER` near its start: on the first line (as a
comment) of text files, in the metadata of PNG (``Software``) and SVG (``Creator``) figures.
An existing file with the marker is replaced (and the caller says so); any other existing
file is refused with :class:`~srbdesign.errors.OutputExistsError` unless ``force`` is given.
"""

from __future__ import annotations

import os
import tempfile
from pathlib import Path

from srbdesign.errors import OutputExistsError

MARKER = "written by srbdesign"


def written_by_srbdesign(path: str | Path) -> bool:
    """True when ``path`` exists and carries the srbdesign marker in its first 4 KiB."""
    p = Path(path)
    try:
        with p.open("rb") as fh:
            head = fh.read(4096)
    except OSError:
        return False
    return MARKER.encode() in head


def guard_output(path: str | Path, force: bool = False) -> str | None:
    """Check that ``path`` may be written.

    Returns a note (``"replaced <path> (written by srbdesign earlier)"``) when an earlier
    srbdesign file is replaced, None when the path is new; raises OutputExistsError when the
    file exists, was not written by srbdesign, and ``force`` is false.
    """
    p = Path(path)
    if p.is_dir():
        raise OutputExistsError(f"{p}: is a directory, expected a file path")
    if not p.exists():
        return None
    if written_by_srbdesign(p):
        return f"replaced {p} (written by srbdesign earlier)"
    if force:
        return f"overwrote {p} (--force)"
    raise OutputExistsError(
        f"{p}: exists and was not written by srbdesign; not overwriting it "
        "(choose another path, or pass --force)"
    )


def atomic_write_text(path: str | Path, text: str) -> None:
    """Write ``text`` (UTF-8) to ``path`` atomically: a temporary file in the same folder,
    flushed and fsynced, then ``os.replace``; a crash leaves the old file or the new one."""
    p = Path(path)
    p.parent.mkdir(parents=True, exist_ok=True)
    fd, tmp = tempfile.mkstemp(prefix=f".{p.name}.", suffix=".tmp", dir=p.parent)
    try:
        with os.fdopen(fd, "w", encoding="utf-8", newline="") as fh:
            fh.write(text)
            fh.flush()
            os.fsync(fh.fileno())
        os.replace(tmp, p)
    except BaseException:
        Path(tmp).unlink(missing_ok=True)
        raise
