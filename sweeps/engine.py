"""Where the runs go: a dask.distributed cluster (a LocalCluster of one single-threaded worker
process per core by default, or the scheduler at an address), or one after the other in this
process (`sequential`, the reference the cluster's results are tested against).

Each run is one task; a task's result depends on its run only (run.py), so the order in which
workers finish changes nothing in the table. The sweeps package is shipped to the workers by value
(cloudpickle), so a real cluster's workers need numpy and dask but not this repository: they need
the binaries and the system at the same paths (a shared file system).
"""

import os
import sys
import time

from . import run as one


def sequential(tools, spec, runs, keep=None, progress=None):
    """Every run in this process, in order."""
    records = []
    for r in runs:
        records.append(one.execute(tools, spec, r, keep))
        if progress:
            progress(records[-1], len(records), len(runs))
    return records


def _client(scheduler, workers):
    from dask.distributed import Client, LocalCluster

    if scheduler:
        return Client(scheduler), None
    cluster = LocalCluster(
        n_workers=workers or os.cpu_count() or 1,
        threads_per_worker=1,
        processes=True,
        # Loopback only, and any free port: other sweeps (or anything on 8787) may be running.
        host="127.0.0.1",
        dashboard_address="127.0.0.1:0",
    )
    return Client(cluster), cluster


def distributed(tools, spec, runs, scheduler=None, workers=None, keep=None, progress=None):
    """Every run as a task on the cluster; returns (records in run order, cluster description)."""
    import cloudpickle
    from dask.distributed import as_completed

    cloudpickle.register_pickle_by_value(sys.modules[__package__])
    client, cluster = _client(scheduler, workers)
    try:
        described = {
            "scheduler": client.scheduler.address,
            "workers": len(client.scheduler_info().get("workers", {})),
            "local": cluster is not None,
        }
        started = time.monotonic()
        futures = {client.submit(one.execute, tools, spec, r, keep, pure=False): r for r in runs}
        records = {}
        for future in as_completed(futures):
            run = futures[future]
            try:
                record = future.result()
            except Exception as e:  # a worker lost, a task that could not be sent: this run only
                record = one.failed(run, f"on the cluster: {type(e).__name__}: {e}", time.monotonic() - started)
            records[run.index] = record
            if progress:
                progress(record, len(records), len(runs))
        described["wall_s"] = time.monotonic() - started
        return [records[r.index] for r in runs], described
    finally:
        client.close()
        if cluster is not None:
            cluster.close()
