"""Ray, the engine the sweep's runs and a large dataset's pieces spread over (sweep.py,
synth.write_set). `connect` starts a local cluster on this machine's cores, or joins one at
`--address`; each run or piece is one task, and a task whose worker dies (a lost node, a
kill) is retried by Ray (`RETRIES`), resuming from what it wrote before.

On a cluster of several machines every node needs this repository's environment (the venv
of training/requirements.txt with homunculus_sim built into it) and the work directory at
the same path on a shared filesystem: the tasks read and write their datasets and runs
there. The `training` package itself travels with each job (Ray's py_modules)."""

import os
from pathlib import Path

RETRIES = 3  # a task's worker may die this many times before the run is reported failed


def connect(address: str | None, jobs: int, log=print):
    """Ray, initialised once per process: a local cluster of `jobs` CPUs, or the cluster at
    `address` ("auto": the one `ray start` made on this machine). Raises RuntimeError naming
    the address when it cannot be joined."""
    import ray

    import training

    if ray.is_initialized():
        return ray
    runtime_env = {"py_modules": [str(Path(training.__file__).parent)],
                   # Idle torch threads sleep instead of spinning (the tasks share the cores).
                   "env_vars": {"OMP_WAIT_POLICY": "PASSIVE", "PYTHONUNBUFFERED": "1"}}
    try:
        if address is None:
            ray.init(num_cpus=jobs, include_dashboard=False, runtime_env=runtime_env, logging_level="WARNING",
                     configure_logging=True)
        else:
            ray.init(address=address, runtime_env=runtime_env, logging_level="WARNING")
    except (ConnectionError, RuntimeError, ValueError) as e:
        raise RuntimeError(f"--address {address}: cannot join a Ray cluster there ({str(e).splitlines()[0]})"
                           if address else f"cannot start a local Ray cluster ({str(e).splitlines()[0]})") from e
    cpus = int(ray.cluster_resources().get("CPU", 0))
    log(f"ray: {'joined ' + address if address else 'local cluster'}, {cpus} CPUs on {len(ray.nodes())} node(s)")
    return ray


def cpus(ray) -> int:
    """The cluster's CPU count (at least 1)."""
    return max(1, int(ray.cluster_resources().get("CPU", 1)))


def as_completed(ray, refs: dict):
    """Yields (key, result or exception) for the submitted tasks `refs` (key → ObjectRef) as
    each finishes (the sweep's runs)."""
    yield from _drain(ray, [], dict(refs), None, 0)


def bounded(ray, keys, submit, in_flight: int):
    """Yields (key, result or exception) for `keys`, submitting each with `submit(key)` →
    ObjectRef, at most `in_flight` at a time, as each finishes (a dataset's pieces: their
    results wait in the object store until written, so only so many at once)."""
    if not (isinstance(in_flight, int) and in_flight >= 1):
        raise ValueError(f"in_flight must be an integer ≥ 1, got {in_flight!r}")
    yield from _drain(ray, list(keys), {}, submit, in_flight)


def _drain(ray, queue: list, pending: dict, submit, in_flight: int):
    while queue or pending:
        while queue and len(pending) < in_flight:
            key = queue.pop(0)
            pending[key] = submit(key)
        ready, _ = ray.wait(list(pending.values()), num_returns=1)
        key = next(k for k, r in pending.items() if r == ready[0])
        del pending[key]
        try:
            yield key, ray.get(ready[0])
        except ray.exceptions.RayError as e:  # a task that failed beyond its retries: the caller names it
            yield key, e


def worker_threads() -> int:
    """Torch threads for a task: the CPUs Ray gave it (one unless asked for more); outside a
    Ray worker (Ray not installed or not initialised), all of this machine's cores."""
    try:
        import ray
    except ImportError:
        return max(1, os.cpu_count() or 1)
    if not ray.is_initialized():
        return max(1, os.cpu_count() or 1)
    ids = ray.get_runtime_context().get_assigned_resources().get("CPU")
    return max(1, int(ids or 1))
