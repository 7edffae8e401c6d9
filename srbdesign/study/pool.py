"""The process pool of ``srbdesign run``: a lost worker fails only its own tasks, and
workers never outlive the run.

A worker that dies (killed, out of memory, a crash in C) breaks a
:class:`~concurrent.futures.ProcessPoolExecutor`: every unfinished task then fails with
``BrokenProcessPool``. :func:`execute` keeps the results already in, and runs the unfinished
tasks again in a fresh pool. Each worker marks the tasks it starts in a shared byte array, so
the tasks that were running when a pool broke are known: each of them gets one retry; one that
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
_STARTED: Any = None
_FN: Callable | None = None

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


def _init(parent: int, started, fn: Callable, initializer: Callable | None, initargs: tuple) -> None:
    global _STARTED, _FN
    _die_with_parent(parent)
    _STARTED, _FN = started, fn
    if initializer is not None:
        initializer(*initargs)


def _call_chunk(chunk: Sequence[tuple[int, Any]]) -> list:
    out = []
    for index, item in chunk:
        _STARTED[index] = 1
        out.append(_FN(item))  # type: ignore[misc]
    return out


def execute(fn: Callable[[Any], Any], items: list, n_workers: int, *,
            initializer: Callable | None = None, initargs: tuple = (),
            progress: Callable[[int], None] | None = None, chunksize: int = 1) -> list:
    """``[fn(item) for item in items]`` in ``n_workers`` spawned processes, in the order of
    ``items``. ``fn`` must not raise (it returns its errors); an item whose worker died in
    :data:`ATTEMPTS` pools is ``("error", LOST, None)``. ``progress(n)`` after each result."""
    import multiprocessing

    ctx = multiprocessing.get_context("spawn")
    started = ctx.Array("b", len(items), lock=False)
    results: list = [None] * len(items)
    attempts = [0] * len(items)
    todo = list(range(len(items)))
    while todo:
        for i in todo:
            started[i] = 0
        todo = _one_pool(ctx, fn, items, todo, results, started, n_workers, chunksize,
                         (initializer, initargs), progress)
        suspects = [i for i in todo if started[i]] or todo  # nothing marked: all count
        for i in suspects:
            attempts[i] += 1
        for i in [i for i in todo if attempts[i] >= ATTEMPTS]:
            results[i] = ("error", LOST, None)
            if progress:
                progress(1)
        todo = [i for i in todo if attempts[i] < ATTEMPTS]
    return results


def _one_pool(ctx, fn, items, todo, results, started, n_workers, chunksize, init, progress) -> list:
    """Run ``todo`` (indices) in one fresh pool; the indices left unfinished when it broke."""
    chunks = [todo[k:k + chunksize] for k in range(0, len(todo), chunksize)]
    left = set(todo)
    pool = ProcessPoolExecutor(max_workers=n_workers, mp_context=ctx, initializer=_init,
                               initargs=(os.getpid(), started, fn, *init))
    try:
        futures = {pool.submit(_call_chunk, [(i, items[i]) for i in c]): c for c in chunks}
        pending = set(futures)
        while pending:
            done, pending = wait(pending, return_when=FIRST_COMPLETED)
            for fut in done:
                try:
                    values = fut.result()
                except BrokenProcessPool:
                    continue
                for i, value in zip(futures[fut], values):
                    results[i] = value
                    left.discard(i)
                    if progress:
                        progress(1)
    finally:
        pool.shutdown(wait=True, cancel_futures=True)
    return [i for i in todo if i in left]
