"""Running many independent pieces of a sweep (blocks of a chart, batches of Monte
Carlo samples) in this process, on the local cores or on a Dask cluster, with the
results in task order whatever the executor: the same tasks give the same results.

``local`` uses a process pool of the machine's cores (one task runs in this process
when there is one task or one worker); ``dask`` submits the tasks to the
``dask.distributed`` scheduler at ``scheduler`` (an address such as
``tcp://10.0.0.5:8786``; none: a local cluster for the duration of the call). Dask is
an optional extra, ``pip install 'forcestab[dask]'``; every worker needs forcestab
installed. A progress bar goes to stderr when it is a terminal.
"""
from __future__ import annotations

import os
from collections.abc import Callable, Sequence
from concurrent.futures import ProcessPoolExecutor, as_completed

from . import progress

EXECUTORS = ("local", "dask")


def check_executor(executor: str, scheduler: str | None) -> None:
    """ValueError for an unknown executor or a scheduler without Dask."""
    if executor not in EXECUTORS:
        raise ValueError(f"unknown executor {executor!r}; known: {', '.join(EXECUTORS)}")
    if scheduler is not None and executor != "dask":
        raise ValueError("--scheduler goes with --executor dask")


def run(function: Callable, tasks: Sequence, executor: str = "local", scheduler: str | None = None,
        workers: int | None = None, weights: Sequence[int] | None = None, progress: bool | None = None,
        label: str = "points") -> list:
    """``[function(task) for task in tasks]``, spread over ``executor``. ``function``
    must be importable by the workers (a module-level function) and the tasks
    picklable. ``weights`` are the units of each task for the progress bar (default
    1 each); ``progress`` None shows it when stderr is a terminal."""
    check_executor(executor, scheduler)
    weights = list(weights) if weights is not None else [1] * len(tasks)
    bar = _bar(sum(weights), label, progress)
    try:
        if executor == "dask":
            return _dask(function, tasks, scheduler, weights, bar)
        workers = workers or os.cpu_count() or 1
        if workers == 1 or len(tasks) <= 1:
            results = []
            for task, weight in zip(tasks, weights):
                results.append(function(task))
                bar(weight)
            return results
        results = [None] * len(tasks)
        with ProcessPoolExecutor(max_workers=min(workers, len(tasks))) as pool:
            futures = {pool.submit(function, task): i for i, task in enumerate(tasks)}
            for future in as_completed(futures):
                i = futures[future]
                results[i] = future.result()
                bar(weights[i])
        return results
    finally:
        bar(None)


def _dask(function, tasks, scheduler, weights, bar) -> list:
    try:
        from dask.distributed import Client, LocalCluster
        from dask.distributed import as_completed as dask_completed
    except ImportError:
        raise ValueError("the dask executor needs dask.distributed: pip install 'forcestab[dask]'") from None
    cluster = None if scheduler else LocalCluster(processes=True, dashboard_address=None)
    try:
        with Client(scheduler or cluster) as client:
            futures = client.map(function, list(tasks), pure=False)
            index = {f.key: i for i, f in enumerate(futures)}
            results = [None] * len(tasks)
            for future in dask_completed(futures):
                i = index[future.key]
                results[i] = future.result()
                bar(weights[i])
            return results
    finally:
        if cluster is not None:
            cluster.close()


def _bar(total: int, label: str, show: bool | None):
    """A callable advancing a progress bar on stderr (:mod:`derive.progress`)."""
    return progress.bar(total, "", show, unit=label)
