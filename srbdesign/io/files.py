"""Output files: written atomically, and nothing a user wrote is overwritten silently.

Every file srbdesign writes goes to a temporary name in the target's folder, is flushed and
fsync'ed, and is renamed into place (:func:`atomic_open`, :func:`atomic_write`): a kill or a full
disk leaves the previous file as it was (or no file), never a partial one. A write error is an
:class:`~srbdesign.errors.OutputWriteError` naming the path.

Every file srbdesign writes carries :data:`MARKER` at its start: on the first line (as a comment)
of text files, in the metadata of PNG (``Software``) and SVG (``Creator``) figures. Design files
also end with a content hash (:func:`seal`, ``# srbdesign-sha256: <hex>``) over every
line before it, so that a later edit and a truncation are both detected (:func:`seal_state`).
An existing file srbdesign wrote (marker at its start, hash intact where it has one) is
replaced (and the caller says so); any other existing file is refused with
:class:`~srbdesign.errors.OutputExistsError` unless ``force`` is given.
"""

from __future__ import annotations

import contextlib
import hashlib
import os
import re
import stat
import tempfile
from pathlib import Path
from typing import IO, Any, Iterator

from srbdesign.errors import OutputExistsError, OutputWriteError

MARKER = "written by srbdesign"
HASH_TAG = "srbdesign-sha256:"
_HASH_LINE = re.compile(rb"\n# srbdesign-sha256: ([0-9a-f]{64})\n?\Z")
#: how srbdesign's marker starts a text file it wrote (YAML/CSV comment, Markdown comment)
_TEXT_STARTS = (f"# {MARKER}".encode(), f"<!-- {MARKER}".encode())


def seal(text: str) -> str:
    """``text`` (ending in a newline) with its trailing content-hash line appended."""
    if not text.endswith("\n"):
        text += "\n"
    return text + f"# {HASH_TAG} {hashlib.sha256(text.encode('utf-8')).hexdigest()}\n"


def seal_state(data: bytes) -> str:
    """How the content of a file srbdesign may have written stands.

    ``"sealed"``: marker at the start, hash line intact and matching; ``"edited"``: the hash
    line is there but no longer matches the lines before it; ``"truncated"``: marker at the
    start of a sealed format (a design) but no hash line at the end (a cut can only remove the
    end); ``"unsealed"``: marker at the start of a format without a hash line (CSV tables,
    Markdown); ``"foreign"``: no srbdesign marker.
    """
    if not data.startswith(_TEXT_STARTS):
        return "foreign"
    m = _HASH_LINE.search(data)
    if m is None:
        return "truncated" if _looks_sealable(data) else "unsealed"
    body = data[: m.start() + 1]
    return "sealed" if hashlib.sha256(body).hexdigest() == m.group(1).decode() else "edited"


def _looks_sealable(data: bytes) -> bool:
    """YAML files of srbdesign (designs) are sealed; CSV tables and Markdown are not."""
    return b"\nsrbdesign_design:" in data[:4096]


def written_by_srbdesign(path: str | Path) -> bool:
    """True when ``path`` is a file srbdesign wrote and nobody changed: its marker at the start
    (text) or in the image metadata (PNG/SVG), and its content hash intact where it has one."""
    p = Path(path)
    try:
        with p.open("rb") as fh:
            head = fh.read(4096)
            if head.startswith(b"\x89PNG"):
                return b"tEXtSoftware\x00" + MARKER.encode() in head
            if head.lstrip().startswith((b"<?xml", b"<svg")):
                end = head.find(b"</metadata>")
                return end > 0 and MARKER.encode() in head[:end]
            if not head.startswith(_TEXT_STARTS):
                return False
            data = head + fh.read()
    except OSError:
        return False
    return seal_state(data) in ("sealed", "unsealed")


#: kinds of srbdesign YAML files, by a top-level key only that kind has
FILE_KINDS = {"design": re.compile(rb"^srbdesign_design:", re.M), "record": re.compile(rb"^acceleration:", re.M)}


def file_kind(path: str | Path) -> str | None:
    """``"design"`` or ``"record"`` for the srbdesign YAML files of that kind, else None."""
    try:
        data = Path(path).read_bytes()[: 1 << 20]
    except OSError:
        return None
    return next((kind for kind, key in FILE_KINDS.items() if key.search(data)), None)


def guard_output(path: str | Path, force: bool = False, kind: str | None = None) -> str | None:
    """Check that ``path`` may be written (as a file of ``kind``, one of :data:`FILE_KINDS`).

    Returns a note (``"replaced <path> (written by srbdesign earlier)"``) when an earlier
    srbdesign file is replaced, None when the path is new; raises OutputExistsError when the
    file exists, was not written by srbdesign (or was edited since), or (with ``kind``) is a
    srbdesign file of another kind -- a floor record must not replace a design -- and ``force``
    is false.
    """
    p = Path(path)
    if p.is_dir():
        raise OutputExistsError(f"{p}: is a directory, expected a file path")
    if not p.exists():
        return None
    if not p.is_file():  # /dev/null, /dev/full, a FIFO: written in place, nothing replaced
        return None
    if force:
        return f"replaced {p} (written by srbdesign earlier)" if written_by_srbdesign(p) else f"overwrote {p} (--force)"
    if written_by_srbdesign(p):
        existing = file_kind(p)
        if kind is None or existing == kind:
            return f"replaced {p} (written by srbdesign earlier)"
        raise OutputExistsError(f"{p}: a srbdesign {existing or 'output'} file, not a {kind} file; not "
                                "replacing it (choose another path, or pass --force)")
    try:
        state = seal_state(p.read_bytes()[: 1 << 20] if p.stat().st_size < 1 << 20 else b"")
    except OSError:
        state = "foreign"
    why = {"edited": "was written by srbdesign but edited since (its content hash no longer "
                     "matches)",
           "truncated": "is marked as srbdesign's but incomplete (truncated)"}.get(
        state, "exists and was not written by srbdesign")
    raise OutputExistsError(f"{p}: {why}; not overwriting it (choose another path, or pass --force)")


@contextlib.contextmanager
def atomic_open(path: str | Path, mode: str = "w", *, newline: str | None = None,
                encoding: str | None = "utf-8") -> Iterator[IO]:
    """A file object whose content replaces ``path`` only when the block ends without error.

    The data go to a temporary file in the same folder, flushed and fsync'ed, then renamed over
    ``path`` (``os.replace``). On any error the temporary file is removed, the previous file
    is left as it was, and an OSError becomes OutputWriteError naming ``path``. A ``path``
    that exists and is no regular file (``/dev/null``, ``/dev/full``) is written in place.
    """
    p = Path(path)
    binary = "b" in mode
    kwargs: dict[str, Any] = {} if binary else {"newline": newline, "encoding": encoding}
    try:
        if p.exists() and not stat.S_ISREG(p.stat().st_mode):
            with open(p, mode, **kwargs) as fh:
                yield fh
            return
        p.parent.mkdir(parents=True, exist_ok=True)
        fd, tmp = tempfile.mkstemp(prefix=f".{p.name}.", suffix=".tmp", dir=p.parent)
    except OSError as exc:
        raise _write_error(p, exc) from None
    try:
        with os.fdopen(fd, mode, **kwargs) as fh:
            yield fh
            fh.flush()
            os.fsync(fh.fileno())
        os.chmod(tmp, _default_mode())
        os.replace(tmp, p)
    except BaseException as exc:
        with contextlib.suppress(OSError):
            os.unlink(tmp)
        if isinstance(exc, OSError):
            raise _write_error(p, exc) from None
        raise
    _fsync_dir(p.parent)


def atomic_write(path: str | Path, data: str | bytes) -> None:
    """Write ``data`` (text as UTF-8) to ``path`` atomically (see :func:`atomic_open`)."""
    with atomic_open(path, "wb" if isinstance(data, bytes) else "w") as fh:
        fh.write(data)


def _write_error(p: Path, exc: OSError) -> OutputWriteError:
    reason = exc.strerror or str(exc)
    return OutputWriteError(f"{p}: cannot write ({reason}); any previous file there is left "
                            "as it was")


def _default_mode() -> int:
    """0o666 less the umask (mkstemp creates 0o600 files)."""
    mask = os.umask(0)
    os.umask(mask)
    return 0o666 & ~mask


def _fsync_dir(folder: Path) -> None:
    """Make the rename durable (POSIX; a no-op where folders cannot be opened)."""
    try:
        fd = os.open(folder, os.O_RDONLY)
    except OSError:
        return
    try:
        os.fsync(fd)
    except OSError:
        pass
    finally:
        os.close(fd)


#: the name main used for text writes before :func:`atomic_write` (kept for callers of it)
atomic_write_text = atomic_write
