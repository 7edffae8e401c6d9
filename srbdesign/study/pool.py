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

Workers die with the parent: on Linux ``prctl(PR_SET_PDEATHSIG, SIGKILL)``, and on every
platform a thread in each worker that ends it within :data:`ORPHAN_POLL_S` once its parent is
gone (``os.getppid()`` changes).
"""

from __future__ import annotations

import os
import sys
import threading
from collections.abc import Callable, Sequence
from concurrent.futures import FIRST_COMPLETED, ProcessPoolExecutor, wait
from concurrent.futures.process import BrokenProcessPool
from typing import Any

#: seconds between two checks of a worker that its parent is still alive (portable fallback)
ORPHAN_POLL_S = 0.5

#: how many times a task may be running in a pool that breaks before it is reported failed
ATTEMPTS = 2

_PR_SET_PDEATHSIG = 1
_SLOTS: Any = None   # per worker: the id of the task it is running, -1 between tasks
_SLOT = -1           # this worker's index in _SLOTS

LOST = ("the worker process running it died (killed, out of memory or crashed) in two attempts; "
        "the other tasks' results are kept")


def _die_with_parent(parent: int) -> None:
    """End this worker when ``parent`` ends: the kernel's death signal where there is one, and
    a polling thread everywhere (it also covers a parent thread's exit racing the prctl)."""
    if sys.platform.startswith("linux"):
        import ctypes
        import signal

        try:
            ctypes.CDLL(None, use_errno=True).prctl(_PR_SET_PDEATHSIG, int(signal.SIGKILL), 0, 0, 0)
        except (OSError, AttributeError):
            pass  # no prctl in this libc: the thread below still ends the worker
    if os.getppid() != parent:  # the parent died before the signal was armed
        os._exit(1)

    def watch() -> None:
        while True:
            threading.Event().wait(ORPHAN_POLL_S)
            if os.getppid() != parent:
                os._exit(1)

    threading.Thread(target=watch, name="srbdesign-orphan-watch", daemon=True).start()


def _init(parent: int, slots, counter, initializer: Callable | None, initargs: tuple) -> None:
    global _SLOTS, _SLOT
    _die_with_parent(parent)
    with counter.get_lock():
        _SLOT = counter.value
        counter.value += 1
    _SLOTS = slots
    if initializer is not None:
        initializer(*initargs)


def _call_chunk(fn: Callable, chunk: Sequence[tuple[int, Any]]) -> list:
    out = []
    for task_id, item in chunk:
        _SLOTS[_SLOT] = task_id
        out.append(fn(item))
    _SLOTS[_SLOT] = -1
    return out


class Pool:
    """``n_workers`` spawned processes kept for several :meth:`map` calls (the numerics of a
    run, then its figures: one start-up paid once). A pool that breaks (a worker died) is
    replaced by a fresh one for the unfinished tasks. Use as a context manager."""

    def __init__(self, n_workers: int, *, initializer: Callable | None = None, initargs: tuple = ()):
        import multiprocessing

        self.n_workers = n_workers
        self._ctx = multiprocessing.get_context("spawn")
        self._init = (initializer, initargs)
        self._executor: ProcessPoolExecutor | None = None
        self._slots: Any = None
        self._next_id = 0

    def _start(self) -> ProcessPoolExecutor:
        if self._executor is None:
            self._slots = self._ctx.Array("q", self.n_workers, lock=False)
            for k in range(self.n_workers):
                self._slots[k] = -1
            counter = self._ctx.Value("i", 0)
            self._executor = ProcessPoolExecutor(
                max_workers=self.n_workers, mp_context=self._ctx, initializer=_init,
                initargs=(os.getpid(), self._slots, counter, *self._init))
        return self._executor

    def close(self) -> None:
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
        pool = self._start()
        broken = False
        futures = {pool.submit(_call_chunk, fn, [(base + i, items[i]) for i in c]): c for c in chunks}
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
    """``[fn(item) for item in items]`` in ``n_workers`` spawned processes (one :class:`Pool`
    for this call), in the order of ``items``; see :meth:`Pool.map`."""
    with Pool(n_workers, initializer=initializer, initargs=initargs) as pool:
        return pool.map(fn, items, progress=progress, chunksize=chunksize)
