"""Sweeps of the closed loop on Dask (dask.distributed): many seeded `cosim run`s, one table.

A sweep is a JSON spec (spec.py): the system, the disturbance schedule's sequences, the seeds and the
start values to vary. Each run is one `cosim run` in its own temporary directory with its own seeded
disturbance table (the `disturbances` binary of the interface crate: the schedule's one
implementation), so a run's result depends on its seed and values only, wherever it runs
(run.py). The runs go to a LocalCluster by default or to a scheduler's address (engine.py); their
summary figures (figures.py) are gathered into one table and a distribution figure (report.py,
histogram.py).

    python -m sweeps run SPEC.json [--out DIR] [--scheduler tcp://host:port] [--workers N]
"""
