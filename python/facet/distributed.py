"""facet's jobs spread over a Dask cluster: the scheduling, retries and workers are Dask's.

    from distributed import Client
    import facet.distributed

    client = Client("scheduler:8786")     # or LocalCluster(), a SLURMCluster from dask-jobqueue ...
    results = facet.distributed.render_jobs(jobs, client)

Each job is a dict as a line of `facet batch`'s JSON Lines ({"model": ..., "output": ...,
"mode": "phong", "turntable": 36, ...}); each worker process renders its jobs one after another
with one kept renderer and the meshes it read last (facet.run_job), its outputs written where
the job says (a file system the workers share). The results come back in the jobs' order, one
dict a job: {"output", "ok", "error", "seconds", ...}; a failing job is a result with ok False
and its error, never an exception that stops the map.
"""

from typing import Any, Iterable


def _run(job: dict, resume: bool = False) -> dict:
    # Imported on the worker: the module and its renderer are the worker process's own.
    import facet

    try:
        return facet.run_job(job, resume=resume)
    except Exception as e:  # a job that is not even a dict of options
        output = job.get("output") if isinstance(job, dict) else None
        return {"output": output, "ok": False, "error": f"{type(e).__name__}: {e}", "seconds": 0.0}


def render_jobs(jobs: Iterable[dict], client: Any, *, resume: bool = False) -> list[dict]:
    """Maps the jobs over the client's workers (one task a job) and returns their results in
    the jobs' order. resume: skip the jobs whose outputs are all there."""
    futures = client.map(_run, list(jobs), resume=resume, pure=False)
    return client.gather(futures)
