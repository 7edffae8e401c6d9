"""The process pool of ``srbdesign run``: a lost worker fails only its own tasks, and
workers never outlive the run.

A worker that dies (killed, out of memory, a crash in C) breaks a
:class:`~concurrent.futures.ProcessPoolExecutor`: every unfinished task then fails with
``BrokenProcessPool``. :class:`Pool` (and :func:`execute`, one pool for one list of tasks)
keeps the results already in, and runs the unfinished tasks again in a fresh pool. Each worker
notes the task it is running in its slot of a shared array, so the tasks that were running
when a pool broke are known: each of them gets one retry; one that
is running again when a second pool breaks is reported failed (``("error", message, None)``),
while the tasks that never started are run again without counting against them.

Where the platform has one (Linux, macOS, the BSDs) the workers are forked from a fork server
(multiprocessing's ``forkserver``) that has imported numpy, srbdesign's runner and matplotlib's
figure and Agg canvas once (:data:`PRELOAD`): :func:`start_server` starts it without waiting, so
those imports overlap the calling process's work, and a worker then starts in milliseconds with
them done. Elsewhere (Windows) workers are spawned and import them each. :meth:`Pool.warm_up`
starts the workers from a thread, so the calling process goes on with its own tasks meanwhile.

Workers never outlive the process that made the pool: each waits, in a thread, on its parent
sentinel (the end of a pipe that process holds; a process handle on Windows), ready the moment
that process is gone however it ended, and exits. On Linux ``prctl(PR_SET_PDEATHSIG, SIGKILL)``
also ends a worker with its parent process: the calling process for a spawned worker, the fork
server for a forked one (the server itself exits once the calling process and its workers are
gone: they hold its "alive" pipe).
"""

from __future__ import annotations

import os
import sys
import threading
import time
from collections.abc import Callable, Sequence
from concurrent.futures import FIRST_COMPLETED, ProcessPoolExecutor, wait
from concurrent.futures.process import BrokenProcessPool
from typing import Any

#: how many times a task may be running in a pool that breaks before it is reported failed
ATTEMPTS = 2

_PR_SET_PDEATHSIG = 1
_SLOTS: Any = None   # per worker: the id of the task it is running, -1 between tasks
_SLOT = -1           # this worker's index in _SLOTS

LOST = ("the worker process running it died (killed, out of memory or crashed) in two attempts; "
        "the other tasks' results are kept")


#: what the fork server imports once, before it forks any worker: the numerics, the batch
#: runner and the figures (matplotlib's Figure and Agg canvas), so a worker starts in milliseconds
PRELOAD = ("numpy", "srbdesign.study.runner", "srbdesign.report.batch_figures",
           "srbdesign.report.figures", "srbdesign.report.agg_text", "matplotlib.figure",
           "matplotlib.backends.backend_agg")


def start_method() -> str:
    """``forkserver`` where the platform has it (Linux, the BSDs, macOS), else ``spawn``
    (Windows). ``SRBDESIGN_START_METHOD`` (``spawn``, ``forkserver``) overrides it, for the
    measurements of docs/performance.md."""
    import multiprocessing

    wanted = os.environ.get("SRBDESIGN_START_METHOD")
    methods = multiprocessing.get_all_start_methods()
    if wanted in ("spawn", "forkserver") and wanted in methods:
        return wanted
    return "forkserver" if "forkserver" in methods else "spawn"


def _context():
    import multiprocessing

    ctx = multiprocessing.get_context(start_method())
    if ctx.get_start_method() == "forkserver":
        ctx.set_forkserver_preload(list(PRELOAD))
    return ctx


_SERVER_T0: float | None = None  # time.monotonic() when this process started its fork server


def start_server() -> bool:
    """Start the fork server now, without waiting for it: its imports (:data:`PRELOAD`, about
    a second of CPU) overlap this process's own work, and a pool made later forks its workers
    from it. False (nothing started) where there is no fork server."""
    global _SERVER_T0
    ctx = _context()
    if ctx.get_start_method() != "forkserver":
        return False
    from multiprocessing import forkserver

    forkserver.ensure_running()
    if _SERVER_T0 is None:
        _SERVER_T0 = time.monotonic()
    return True


def server_age() -> float | None:
    """Seconds since :func:`start_server` started the fork server (None: not started)."""
    return None if _SERVER_T0 is None else time.monotonic() - _SERVER_T0


def _die_with_parent() -> None:
    """End this worker when the process that made the pool ends.

    That process holds the write end of a pipe whose read end is this worker's parent sentinel
    (``multiprocessing.parent_process().sentinel``, a process handle on Windows): it is ready
    when that process is gone, however it ended. A thread waits on it. A forked worker's parent
    is the fork server, not the caller: the server outlives a killed caller while its workers
    hold its pipe, so the death signal (``prctl(PR_SET_PDEATHSIG)`` on Linux) only covers a
    killed server; a spawned worker's parent is the caller, and the signal ends it at once."""
    import multiprocessing
    from multiprocessing.connection import wait as wait_for

    if sys.platform.startswith("linux"):
        import ctypes
        import signal

        try:
            ctypes.CDLL(None, use_errno=True).prctl(_PR_SET_PDEATHSIG, int(signal.SIGKILL), 0, 0, 0)
        except (OSError, AttributeError):
            pass  # no prctl in this libc: the thread below still ends the worker
    parent = multiprocessing.parent_process()
    sentinel = parent.sentinel if parent is not None else None
    if sentinel is None:
        return
    if wait_for([sentinel], timeout=0):  # the caller died before the thread started
        os._exit(1)

    def watch() -> None:
        wait_for([sentinel])
        os._exit(1)

    threading.Thread(target=watch, name="srbdesign-orphan-watch", daemon=True).start()


def _by_name(fn: Callable | None) -> Callable | tuple[str, str] | None:
    """A module-level function as its ``(module, name)``: unpickling a function imports its
    module, and the worker must arm its death signal before paying that import (``srbdesign.study.
    runner`` takes most of a second), so the initializer travels by name."""
    if fn is None or "." in getattr(fn, "__qualname__", ".") or not getattr(fn, "__module__", None):
        return fn
    return (fn.__module__, fn.__qualname__)


def _init(slots, counter, initializer: Callable | tuple[str, str] | None,
          initargs: tuple) -> None:
    global _SLOTS, _SLOT
    _die_with_parent()
    with counter.get_lock():
        _SLOT = counter.value
        counter.value += 1
    _SLOTS = slots
    if isinstance(initializer, tuple):
        import importlib

        initializer = getattr(importlib.import_module(initializer[0]), initializer[1])
    if initializer is not None:
        initializer(*initargs)


def _ready() -> None:
    """A no-op: its answer says a worker is up."""


def _call_chunk(fn: Callable, chunk: Sequence[tuple[int, Any]]) -> list:
    out = []
    for task_id, item in chunk:
        _SLOTS[_SLOT] = task_id
        out.append(fn(item))
    _SLOTS[_SLOT] = -1
    return out


class Pool:
    """``n_workers`` processes (forked from the fork server, else spawned) kept for several
    :meth:`map` calls (the numerics of a run, then its figures: one start-up paid once). A pool
    that breaks (a worker died) is replaced by a fresh one for the unfinished tasks. Use as a
    context manager."""

    def __init__(self, n_workers: int, *, initializer: Callable | None = None, initargs: tuple = ()):
        self.n_workers = n_workers
        self._ctx = _context()
        self._init = (_by_name(initializer), initargs)
        self._executor: ProcessPoolExecutor | None = None
        self._slots: Any = None
        self._next_id = 0
        self._starting: threading.Thread | None = None
        self._probes: list = []

    def _start(self) -> ProcessPoolExecutor:
        if self._executor is None:
            self._slots = self._ctx.Array("q", self.n_workers, lock=False)
            for k in range(self.n_workers):
                self._slots[k] = -1
            counter = self._ctx.Value("i", 0)
            self._executor = ProcessPoolExecutor(
                max_workers=self.n_workers, mp_context=self._ctx, initializer=_init,
                initargs=(self._slots, counter, *self._init))
        return self._executor

    def warm_up(self) -> None:
        """Start the workers in a thread: starting a process blocks until the fork server has
        imported :data:`PRELOAD` (or a spawned worker has started), so this process can go on
        with its own tasks meanwhile; :meth:`ready` says when a worker has answered."""
        if self._starting is None and self._executor is None:
            start_server()

            def start() -> None:
                try:
                    ex = self._start()
                    self._probes = [ex.submit(_ready) for _ in range(self.n_workers)]
                except Exception:  # noqa: BLE001 (a failed start: map starts the pool again)
                    self._probes = []

            self._starting = threading.Thread(target=start, name="srbdesign-pool-start", daemon=True)
            self._starting.start()

    def ready(self) -> bool:
        """Whether the workers :meth:`warm_up` started have answered (True once :meth:`map` ran)."""
        if self._starting is not None and self._starting.is_alive():
            return False
        return self._executor is not None and (not self._probes or any(f.done() for f in self._probes))

    def _joined(self) -> None:
        if self._starting is not None:
            self._starting.join()
            self._starting = None
            if not self._probes:  # the start failed in the thread: the next _start tries again
                self.close()

    def _submit(self, chunk: list) -> Any:
        """Submit a chunk; a pool that broke before (a worker died while starting) is replaced."""
        try:
            return self._start().submit(_call_chunk, *chunk)
        except BrokenProcessPool:
            self.close()
            return self._start().submit(_call_chunk, *chunk)

    def close(self) -> None:
        self._joined()
        self._probes = []
        if self._executor is not None:
            self._executor.shutdown(wait=True, cancel_futures=True)
            self._executor = None

    def __enter__(self) -> "Pool":
        return self

    def __exit__(self, *exc) -> None:
        self.close()

    def map(self, fn: Callable[[Any], Any], items: list, *,
            progress: Callable[[int], None] | None = None, chunksize: int = 1) -> list:
        """``[fn(item) for item in items]`` in the workers, in the order of ``items``. ``fn``
        must not raise (it returns its errors); an item whose worker died in :data:`ATTEMPTS`
        pools is ``("error", LOST, None)``. ``progress(n)`` after each result."""
        results: list = [None] * len(items)
        attempts = [0] * len(items)
        todo = list(range(len(items)))
        while todo:
            todo, running = self._one_pool(fn, items, todo, results, chunksize, progress)
            suspects = [i for i in todo if i in running] or todo  # nothing marked: all count
            for i in suspects:
                attempts[i] += 1
            for i in [i for i in todo if attempts[i] >= ATTEMPTS]:
                results[i] = ("error", LOST, None)
                if progress:
                    progress(1)
            todo = [i for i in todo if attempts[i] < ATTEMPTS]
        return results

    def _one_pool(self, fn, items, todo, results, chunksize, progress) -> tuple[list, set]:
        """Run ``todo`` (indices) in the pool; the indices left unfinished if it broke (it is
        then shut down, the next call starts a fresh one) and those that were running."""
        base = self._next_id
        self._next_id += len(items)
        chunks = [todo[k:k + chunksize] for k in range(0, len(todo), chunksize)]
        left = set(todo)
        self._joined()
        broken = False
        futures = {self._submit([fn, [(base + i, items[i]) for i in c]]): c for c in chunks}
        pending = set(futures)
        while pending:
            done, pending = wait(pending, return_when=FIRST_COMPLETED)
            for fut in done:
                try:
                    values = fut.result()
                except BrokenProcessPool:
                    broken = True
                    continue
                for i, value in zip(futures[fut], values):
                    results[i] = value
                    left.discard(i)
                    if progress:
                        progress(1)
        running: set = set()
        if broken:
            running = {int(t) - base for t in self._slots if base <= t < base + len(items)}
            self.close()
        return [i for i in todo if i in left], running


def execute(fn: Callable[[Any], Any], items: list, n_workers: int, *,
            initializer: Callable | None = None, initargs: tuple = (),
            progress: Callable[[int], None] | None = None, chunksize: int = 1) -> list:
    """``[fn(item) for item in items]`` in ``n_workers`` worker processes (one :class:`Pool`
    for this call), in the order of ``items``; see :meth:`Pool.map`."""
    with Pool(n_workers, initializer=initializer, initargs=initargs) as pool:
        return pool.map(fn, items, progress=progress, chunksize=chunksize)
