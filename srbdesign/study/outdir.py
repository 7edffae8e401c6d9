"""A results folder (``run --out``): one run at a time, a summary only for a finished run, and
only srbdesign's own files ever removed.

- :func:`prepare_output` takes a lock (``fcntl.flock`` on ``.srbdesign-lock``, held until the
  process ends; the file names the holder's pid and start time), so a second run on the same
  folder refuses naming the first. It then removes ``summary.json`` first, so a run killed
  later leaves no stale ``ok: true``, and the files the last run listed in its manifest
  (``.srbdesign-manifest``, JSON), never anything else: a user's own ``jobs/``, ``tables/``
  or ``figures/`` stay, with or without ``--force``.
- :func:`write_manifest` lists what this run wrote; the runner writes it just before the
  summary, which comes last.
"""

from __future__ import annotations

import json
import os
import time
from pathlib import Path

from srbdesign.errors import OutputExistsError, OutputWriteError
from srbdesign.io.files import MARKER, atomic_write
from srbdesign.study.config import OUTPUT_MARKER_FILE

LOCK_FILE = ".srbdesign-lock"
MANIFEST_FILE = ".srbdesign-manifest"  # JSON; no .json suffix: not a result
SUMMARY_FILE = "summary.json"
#: the folders a results folder of srbdesign < 0.2 held (no manifest: cleared as before)
_LEGACY_FOLDERS = ("jobs", "tables", "figures")
_HELD: dict[str, int] = {}  # lock file -> open descriptor, for the life of the process


def _lock(out: Path) -> None:
    """Hold the folder's lock, or refuse naming the run that holds it."""
    path = out / LOCK_FILE
    if str(path) in _HELD:
        return
    try:
        import fcntl
    except ImportError:  # not POSIX (Windows): no lock, as before
        return
    try:
        fd = os.open(path, os.O_RDWR | os.O_CREAT, 0o644)
    except OSError as exc:
        raise OutputWriteError(f"{out}: cannot create its lock file ({exc.strerror or exc})") from None
    try:
        fcntl.flock(fd, fcntl.LOCK_EX | fcntl.LOCK_NB)
    except OSError:
        holder = os.read(fd, 200).decode("utf-8", "replace").strip() or "another process"
        os.close(fd)
        raise OutputExistsError(f"{out}: another srbdesign run is writing into this folder "
                                f"({holder}); wait for it to finish, or choose another --out") from None
    os.ftruncate(fd, 0)
    os.write(fd, f"pid {os.getpid()}, started {time.strftime('%Y-%m-%d %H:%M:%S')}\n".encode())
    _HELD[str(path)] = fd


def release(out: Path) -> None:
    """Release the lock of ``out`` (the process ending releases it too)."""
    fd = _HELD.pop(str(Path(out) / LOCK_FILE), None)
    if fd is not None:
        os.close(fd)


def _remove_listed(out: Path) -> None:
    """Remove the files the last run listed (and folders it left empty)."""
    try:
        listed = json.loads((out / MANIFEST_FILE).read_text(encoding="utf-8"))["files"]
    except (OSError, ValueError, KeyError, TypeError):
        listed = None
    if listed is None:
        if (out / OUTPUT_MARKER_FILE).is_file():
            import shutil

            for sub in _LEGACY_FOLDERS:
                if (out / sub).is_dir():
                    shutil.rmtree(out / sub)
        return
    root = out.resolve()
    for rel in listed:
        p = (out / str(rel)).resolve()
        if root in p.parents and p.is_file():
            p.unlink()
            for parent in p.parents:
                if parent == root:
                    break
                try:
                    parent.rmdir()
                except OSError:
                    break


def prepare_output(out: Path, force: bool = False) -> None:
    """Create ``out`` (marked as srbdesign's) and lock it; refuse a non-empty folder srbdesign
    did not write (unless ``force``: then files of the same name are overwritten, nothing else
    is removed). The previous summary, then the previous run's files, are removed."""
    out = Path(out)
    marker = out / OUTPUT_MARKER_FILE
    if out.exists():
        if not out.is_dir():
            raise OutputExistsError(f"{out}: exists and is not a folder")
        if any(out.iterdir()) and not marker.is_file() and not force:
            raise OutputExistsError(f"{out}: folder exists, is not empty and was not written by "
                                    "srbdesign; not writing into it (choose another --out, or pass --force)")
    try:
        out.mkdir(parents=True, exist_ok=True)
    except OSError as exc:
        raise OutputWriteError(f"{out}: cannot create the folder ({exc.strerror or exc})") from None
    _lock(out)
    (out / SUMMARY_FILE).unlink(missing_ok=True)
    if marker.is_file():  # temporary files of a write that a killed run left behind
        for tmp in out.rglob(".*.tmp"):
            tmp.unlink(missing_ok=True)
    _remove_listed(out)
    atomic_write(marker, f"{MARKER} (srbdesign run): results folder\n")


def write_manifest(out: Path, files: list[str]) -> None:
    """List the files this run wrote (relative to ``out``): the next run removes only these."""
    body = {"written_by": MARKER, "files": sorted(set(files) | {SUMMARY_FILE})}
    atomic_write(out / MANIFEST_FILE, json.dumps(body, indent=2) + "\n")
