"""Parameter sweeps (``pipeweld sweep``): many weld jobs over a grid or a Latin hypercube.

Above the weld job and below the CLI: it may import every layer up to pipeweld.weld.weld_job.
The SPEC (:mod:`.spec`) names the axes, :mod:`.points` makes the points, :mod:`.runner`
runs one point on a worker, :mod:`.execution` runs them on Dask, :mod:`.table` streams
the rows to Parquet and CSV, :mod:`.atlas` writes atlas.md, and :mod:`.sweep_job`
puts them together. Dask, distributed and pyarrow are imported only when a sweep runs.
"""

__all__ = [
    "atlas",
    "execution",
    "points",
    "progress",
    "runner",
    "spec",
    "sweep_job",
    "table",
    "worker",
]
