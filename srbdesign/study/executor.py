"""Where the tasks of ``srbdesign run`` run: in the calling process, or in one worker pool
(:class:`srbdesign.study.pool.Pool`) kept for the whole run, started only when the work gains
from it (docs/performance.md)."""

from __future__ import annotations

import time
from collections.abc import Callable
from typing import TYPE_CHECKING, Any

if TYPE_CHECKING:
    from srbdesign.study.pool import Pool

#: Seconds of work run in this process before deciding whether a pool pays (``auto_pool``).
PILOT_S = 0.3
#: Seconds a pool of spawned workers takes before its first result (start-up, imports), on the
#: 2-core reference machine of docs/performance.md.
POOL_START_S = 1.0


def pool_pays(elapsed_s: float, done: int, left: int, n_workers: int) -> bool:
    """Whether ``left`` more tasks, at the rate of the ``done`` ones (``elapsed_s`` seconds in
    this process), finish sooner in a pool of ``n_workers``: ``t`` seconds of serial work take
    about ``POOL_START_S + t / n`` in a pool, which is less than ``t`` when
    ``t > POOL_START_S * n / (n - 1)`` (2 s of work for 2 workers)."""
    if n_workers <= 1 or left <= 0 or done <= 0:
        return False
    return elapsed_s / done * left > POOL_START_S * n_workers / (n_workers - 1)


class Executor:
    """Runs the task lists of a run (its numerics, then its figures) in this process or in one
    pool of ``n_workers`` kept for the whole run. With ``auto_pool`` (no ``--jobs`` given) the
    pool is started only when the work is large enough to gain from it: tasks run here for
    :data:`PILOT_S` seconds first (after a first task, which pays the imports and is not
    timed), and the rest goes to a pool when :func:`pool_pays` at their rate."""

    def __init__(self, n_workers: int, fn: Callable[[Any], Any], initializer: Callable[[dict], None],
                 *, auto_pool: bool = False):
        self.n_workers = n_workers
        self.fn = fn              # task -> result; never raises (it returns its errors)
        self.initializer = initializer  # registry -> None: here, and in each worker
        self.auto_pool = auto_pool
        self.pool: Pool | None = None  # made when the tasks are worth one (run)

    def run(self, tasks: list, registry: dict, progress: Callable | None, chunksize: int | None = None) -> list:
        """Results in the order of ``tasks``, whatever the number of workers."""
        out: list = [None] * len(tasks)
        done = 0
        if self.pool is None and (self.n_workers <= 1 or len(tasks) <= 1 or self.auto_pool):
            self.initializer(registry)
            t0 = 0.0
            for t in tasks:
                out[done] = self.fn(t)
                done += 1
                if progress:
                    progress(1)
                if done == 1:  # the first task pays the imports (numerics, matplotlib): not timed
                    t0 = time.perf_counter()
                elif self.auto_pool and done < len(tasks) and (elapsed := time.perf_counter() - t0) >= PILOT_S \
                        and pool_pays(elapsed, done - 1, len(tasks) - done, self.n_workers):
                    break
            if done == len(tasks):
                return out
        if self.pool is None:
            from srbdesign.study.pool import Pool

            self.pool = Pool(self.n_workers, initializer=self.initializer, initargs=(registry,))
        rest = tasks[done:]
        chunk = chunksize or max(1, min(16, len(rest) // (4 * self.n_workers)))
        out[done:] = self.pool.map(self.fn, rest, progress=progress, chunksize=chunk)
        return out

    def close(self) -> None:
        if self.pool is not None:
            self.pool.close()
            self.pool = None
