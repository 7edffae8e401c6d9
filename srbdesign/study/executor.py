"""Where the tasks of ``srbdesign run`` run: in the calling process, or in one worker pool
(:class:`srbdesign.study.pool.Pool`) kept for the whole run, started only when the work gains
from it (docs/performance.md). While a pool's workers start, this process runs tasks itself."""

from __future__ import annotations

import time
from collections.abc import Callable
from typing import TYPE_CHECKING, Any

if TYPE_CHECKING:
    from srbdesign.study.pool import Pool

#: CPU seconds of work run in this process before deciding whether a pool pays (``auto_pool``).
PILOT_S = 0.3
#: Seconds from asking for a pool to its workers' first answer when the fork server (or, where
#: there is none, a spawned worker) has yet to import numpy, srbdesign and matplotlib: 0.8-1.2 s
#: on the 2-core reference machine of docs/performance.md.
POOL_START_S = 1.0
#: Seconds to fork the workers from a fork server that has finished its imports, and their first
#: tasks' extra (the registry unpickled, fonts and text caches filled): 0.07-0.1 s measured.
FORK_START_S = 0.1
#: How much longer a task takes when ``n`` processes run at once on ``n`` cores than alone (the
#: memory bandwidth and caches the cores share; 1.35-1.5 measured on the 2 vCPUs).
CONTENTION = 1.4
#: Seconds this process's first figure spends importing matplotlib and loading its fonts, which
#: the workers forked from the fork server have done: 0.5-0.6 s measured.
FIGURE_IMPORT_S = 0.5


def work_clock() -> float:
    """The clock the pilot's rate is measured on: this process's CPU seconds. Wall time would
    count other processes' load as work: on a machine they keep busy, a small run (the design
    example's figures) looked large enough for a pool, which cannot gain there."""
    return time.process_time()


def start_s() -> float:
    """Seconds until a pool asked for now answers: what is left of the fork server's imports
    (:data:`POOL_START_S` from its start), or a spawned pool's :data:`POOL_START_S`."""
    from srbdesign.study.pool import server_age, start_method

    age = server_age() if start_method() == "forkserver" else None
    return POOL_START_S if age is None else max(0.0, POOL_START_S - age)


def pool_pays(elapsed_s: float, done: int, left: int, n_workers: int, start: float = POOL_START_S) -> bool:
    """Whether ``left`` more tasks, at the rate of the ``done`` ones (``elapsed_s`` CPU seconds
    in this process, :func:`work_clock`), finish sooner with a pool of ``n_workers`` whose
    workers answer in ``start`` seconds. This process goes on with the tasks until then, so
    ``t`` seconds of serial work take about ``start + FORK_START_S + (t - start) * CONTENTION
    / n`` with the pool, which is less than ``t`` when ``t > start + FORK_START_S / (1 -
    CONTENTION / n)``: 1.33 s of work for 2 workers and a fork server still importing, 0.33 s
    once it has."""
    if n_workers <= 1 or left <= 0 or done <= 0 or CONTENTION >= n_workers:
        return False
    return elapsed_s / done * left > start + FORK_START_S / (1 - CONTENTION / n_workers)


class Executor:
    """Runs the task lists of a run (its numerics, then its figures) in this process or in one
    pool of ``n_workers`` kept for the whole run. With ``auto_pool`` (no ``--jobs`` given) the
    pool is started only when the work is large enough to gain from it: tasks run here for
    :data:`PILOT_S` CPU seconds first (after a first task, which pays the imports and is not
    timed), and a pool is started when :func:`pool_pays` at their rate. Either way, until the
    pool's workers answer this process keeps running tasks (from the front of the list); the
    rest goes to the pool."""

    def __init__(self, n_workers: int, fn: Callable[[Any], Any], initializer: Callable[[dict], None],
                 *, auto_pool: bool = False):
        self.n_workers = n_workers
        self.fn = fn              # task -> result; never raises (it returns its errors)
        self.initializer = initializer  # registry -> None: here, and in each worker
        self.auto_pool = auto_pool
        self.pool: Pool | None = None  # made when the tasks are worth one (run)

    def _make_pool(self, registry: dict) -> None:
        from srbdesign.study.pool import Pool

        self.pool = Pool(self.n_workers, initializer=self.initializer, initargs=(registry,))
        self.pool.warm_up()

    def run(self, tasks: list, registry: dict, progress: Callable | None, chunksize: int | None = None,
            *, import_s: float = 0.0) -> list:
        """Results in the order of ``tasks``, whatever the number of workers. ``import_s``: the
        seconds the first of these tasks would spend here on imports a started pool's workers
        have made (this process waits for a starting pool rather than pay less than that)."""
        out: list = [None] * len(tasks)
        done = 0
        if self.pool is None and self.n_workers > 1 and len(tasks) > 1 and not self.auto_pool:
            self._make_pool(registry)  # --jobs N: a pool at once
        if self.pool is None or (not self.pool.ready() and start_s() > import_s):
            self.initializer(registry)
            t0 = 0.0
            for t in tasks:
                if self.pool is not None and self.pool.ready():
                    break
                out[done] = self.fn(t)
                done += 1
                if progress:
                    progress(1)
                if done == 1:  # the first task pays the imports (numerics, matplotlib): not timed
                    t0 = work_clock()
                elif self.pool is None and self.auto_pool and done < len(tasks) \
                        and (elapsed := work_clock() - t0) >= PILOT_S \
                        and pool_pays(elapsed, done - 1, len(tasks) - done, self.n_workers, start_s()):
                    self._make_pool(registry)
            if done == len(tasks):
                return out
        assert self.pool is not None  # the loop above ends early only for a pool that answered
        rest = tasks[done:]
        chunk = chunksize or max(1, min(16, len(rest) // (4 * self.n_workers)))
        out[done:] = self.pool.map(self.fn, rest, progress=progress, chunksize=chunk)
        return out

    def close(self) -> None:
        if self.pool is not None:
            self.pool.close()
            self.pool = None
