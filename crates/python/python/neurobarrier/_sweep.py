"""Monte Carlo sweeps on this machine or on a Ray cluster: ``neurobarrier.sweep``.

One engine, two backends. The Rust crate ``neurobarrier-experiments`` owns the
plan (the canonical, overflow-checked run list: every combination of the
varied values times the seeds), the runs, the journal of finished runs and the
outputs. ``backend="local"`` runs the plan with rayon in this process;
``backend="ray"`` splits the pending runs into batches, each a Ray task that
runs its batch in the Rust core with the GIL released, gathers the results as
they complete (``ray.wait``), journals them, and writes the same outputs
through the same Rust writer. A run's result depends only on (scenario, varied
values, seed): both backends give the same records bit for bit (apart from
``real_time_factor``, a timing) and the same summary.

Ray is imported only for ``backend="ray"``. It attaches to ``address=`` or
``RAY_ADDRESS`` when given (a cluster: ``ray start --head`` on one node,
``ray start --address=HEAD:6379`` on the others), else to an already
initialised Ray in this process, else starts a local Ray (and shuts it down
afterwards). Every node must have this package installed (the same version:
a worker whose plan hash differs is refused) and the scenario's relative files
(the URDF) under the same path as the driver.
"""

from __future__ import annotations

import json
import math
import os
import socket
import sys
import time
from typing import Any, Callable, Dict, Iterable, List, Mapping, Optional, Sequence, Tuple, Union

from . import _native
from ._paths import fspath

#: Default largest number of runs (``sim::limits::DEFAULT_MAX_SWEEP_RUNS``).
DEFAULT_MAX_RUNS = 100_000

#: Largest batch the automatic batch size chooses (runs per Ray task). Ray's
#: overhead per task (scheduling, the result's round trip; measured in
#: docs/sweeps.md) is paid once per batch; batches are capped so that a
#: retried batch redoes little work and the progress stays live.
MAX_AUTO_BATCH = 16

#: Seconds a Ray cluster's address is given to accept a TCP connection
#: before ``backend="ray"`` gives up (Ray itself retries for minutes).
RAY_CONNECT_TIMEOUT_S = 10.0

#: Ray tasks kept in flight per cluster CPU (the driver submits more as
#: batches finish, so its memory does not grow with the sweep).
TASKS_PER_CPU = 4

#: Test hook: ``DIR:K`` makes the worker running batch ``K`` exit (a real
#: process death, ``os._exit``) after its first run, on the first attempt
#: only (``DIR`` holds the marker of that attempt); Ray must retry the batch.
KILL_ENV = "NEUROBARRIER_TEST_KILL_BATCH"

Progress = Union[bool, None, Callable[[int, int], Any]]
Vary = Union[Sequence[str], Mapping[str, Union[str, Iterable[Any]]]]


def _literal(v: Any) -> str:
    """One value as the TOML literal ``--vary`` reads."""
    if isinstance(v, bool):
        return "true" if v else "false"
    if isinstance(v, (int, float)):
        return repr(float(v)) if isinstance(v, float) else str(v)
    if isinstance(v, str):
        return json.dumps(v)
    if isinstance(v, (list, tuple)):
        return "[" + ", ".join(_literal(x) for x in v) + "]"
    raise TypeError(f"vary: cannot write {v!r} ({type(v).__name__}) as a TOML value")


def vary_specs(vary: Optional[Vary]) -> List[str]:
    """``vary`` as ``cargo xtask sweep --vary`` strings.

    A sequence of ``"key=v1,v2,…"`` strings is passed through; a mapping
    ``{"disturbance.noise_sigma": [0, 0.1], "robot.payloads.0.mass": "0,1"}``
    becomes one string per key (a string value is taken as written, a list's
    items are written as TOML literals).
    """
    if vary is None:
        return []
    if isinstance(vary, str):
        return [vary]
    if isinstance(vary, Mapping):
        out = []
        for key, values in vary.items():
            if isinstance(values, str):
                out.append(f"{key}={values}")
            else:
                vals = list(values)
                if not vals:
                    raise ValueError(f"vary: key {key!r} has no values")
                out.append(f"{key}=" + ",".join(_literal(x) for x in vals))
        return out
    return [str(v) for v in vary]


class _Bar:
    """tqdm when installed, else one line on stderr rewritten in place."""

    def __init__(self, total: int, done: int, label: str) -> None:
        self.total, self.done, self.label = total, done, label
        self._last = 0.0
        try:
            from tqdm import tqdm  # type: ignore[import-not-found]
        except ImportError:
            self._tqdm = None
        else:
            self._tqdm = tqdm(total=total, initial=done, desc=label, unit="run")

    def __call__(self, done: int, total: int) -> None:
        if self._tqdm is not None:
            self._tqdm.update(done - self._tqdm.n)
            return
        now = time.monotonic()
        if done < total and now - self._last < 1.0:
            return
        self._last = now
        end = "\n" if done >= total else ""
        sys.stderr.write(f"\r{self.label}: {done}/{total} runs{end}")
        sys.stderr.flush()

    def close(self) -> None:
        if self._tqdm is not None:
            self._tqdm.close()


def auto_batch_size(pending: int, cpus: int) -> int:
    """Runs per Ray task: about ``TASKS_PER_CPU`` tasks per CPU, at most
    ``MAX_AUTO_BATCH`` runs each, at least one."""
    return max(1, min(MAX_AUTO_BATCH, math.ceil(pending / max(1, cpus * TASKS_PER_CPU))))


def sweep(
    scenario: Union[str, "os.PathLike[str]"],
    seeds: int,
    vary: Optional[Vary] = None,
    first_seed: Optional[int] = None,
    duration: Optional[float] = None,
    out: Optional[Union[str, "os.PathLike[str]"]] = None,
    max_runs: int = DEFAULT_MAX_RUNS,
    *,
    backend: str = "local",
    address: Optional[str] = None,
    batch_size: Optional[int] = None,
    max_retries: int = 3,
    resume: bool = False,
    jobs: Optional[int] = None,
    progress: Progress = False,
    engine: str = "batched",
) -> Dict[str, Any]:
    """A Monte Carlo sweep of one scenario file: every combination of the
    ``vary`` values times ``seeds`` noise seeds, as ``cargo xtask sweep``.

    Args:
        scenario: the scenario file (TOML, docs/scenario-format.md).
        seeds: noise seeds per value combination (≥ 1), ``first_seed``,
            ``first_seed + 1``, … (default: the file's ``seed``).
        vary: ``["key=v1,v2,…", …]`` (dotted paths into the scenario TOML) or
            ``{"key": [v1, v2, …], …}``; several keys make a Cartesian product.
        duration: replaces the file's ``duration`` (s) in every run.
        out: output folder (default ``out/sweep/<name>``), replaced as a whole
            at the end; it keeps the journal ``journal.jsonl``.
        max_runs: a sweep of more runs is refused before anything starts.
        backend: ``"local"`` (rayon, this process) or ``"ray"``.
        address: the Ray cluster (``"ray://…"`` or ``"HOST:PORT"``; default
            ``RAY_ADDRESS``, else a running Ray of this process, else a new
            local one).
        batch_size: runs per Ray task (default ``auto_batch_size``).
        max_retries: times Ray reruns a task whose worker died.
        resume: skip the runs in the output folder's journal (the same sweep
            only: a journal of another plan is refused).
        jobs: worker threads of the local backend (default one per core).
        progress: ``True`` for a progress bar on stderr (tqdm if installed),
            a callable ``progress(done, total)``, or ``False``. A callable (or
            Ctrl-C) that raises stops the sweep: no new run starts, finished
            runs stay in the journal, and the exception propagates.
        engine: ``"batched"`` (default: the runs that share a structure step
            four at a time in the batched engine, on either backend; a Ray
            task runs its batch so) or ``"single"`` (one run at a time, the
            single-run engine). The records are the same within 1e-12
            (docs/sweeps.md); the plan's hash does not depend on it.

    Returns:
        ``{"out", "markdown", "summaries", "records", "wall_s", "journal"}``:
        ``records`` has one dict per run in canonical order (combination,
        then seed) with ``combo``, ``seed``, ``status`` (``completed``,
        ``stopped``, ``failed``), ``message`` and ``metrics``.

    Raises:
        NeurobarrierError: a bad argument, too many runs, an invalid
            combination or output folder (before anything runs), a journal of
            another sweep, a failed write, or a Ray task that failed after its
            retries (the finished runs are journaled: resume).
    """
    specs = vary_specs(vary)
    path = fspath(scenario, "scenario")
    outp = None if out is None else fspath(out, "out")
    if engine not in ("batched", "single"):
        raise ValueError(f"engine: expected 'batched' or 'single', not {engine!r}")
    if backend not in ("local", "ray"):
        raise ValueError(f"backend: expected 'local' or 'ray', not {backend!r}")
    if backend == "local":
        if address is not None or batch_size is not None:
            raise ValueError("address and batch_size apply to backend='ray' only")
        bar = _Bar(0, 0, "sweep") if progress is True else None
        cb = bar if bar is not None else (progress if callable(progress) else None)
        try:
            return _native.sweep(path, seeds, specs, first_seed, duration, outp, max_runs, resume, jobs, cb, engine)
        finally:
            if bar is not None:
                bar.close()
    if jobs is not None:
        raise ValueError("jobs applies to backend='local' only (Ray schedules by CPUs)")
    if batch_size is not None and batch_size < 1:
        raise ValueError(f"batch_size must be at least 1, not {batch_size}")
    if max_retries < 0:
        raise ValueError(f"max_retries must be at least 0, not {max_retries}")
    if address is None:
        address = os.environ.get("RAY_ADDRESS") or None
    if address is not None:
        # before the session opens the folder: an unreachable cluster changes nothing
        check_ray_address(address, RAY_CONNECT_TIMEOUT_S)
    session = _native.SweepSession(path, seeds, specs, first_seed, duration, outp, max_runs, resume, engine)
    return _run_on_ray(session, address, batch_size, max_retries, progress)


def check_ray_address(address: str, timeout_s: float) -> None:
    """Refuses a Ray ``address`` that cannot be resolved or that accepts no
    TCP connection within ``timeout_s`` seconds, with an error naming it.

    ``"HOST:PORT"`` (a cluster's GCS) and ``"ray://HOST:PORT"`` (Ray Client)
    are checked; ``"auto"`` and ``"local"`` are Ray's own and pass. Raises
    ``ValueError`` for an address of another shape and ``ConnectionError``
    (with the socket error as the cause) for one that does not answer.
    """
    if not isinstance(address, str):
        raise TypeError(f"address: expected a str such as 'HOST:PORT', got {type(address).__name__}")
    if address in ("auto", "local"):
        return
    shown = address if len(address) <= 200 else address[:120] + f"… ({len(address)} characters)"
    rest = address[len("ray://"):] if address.startswith("ray://") else address
    host, sep, port = rest.rpartition(":")
    if not sep or not host or not port.isdigit() or not 0 < int(port) < 65536:
        raise ValueError(f"address={shown!r}: expected 'HOST:PORT' or 'ray://HOST:PORT' (e.g. '127.0.0.1:6379')")
    host = host.strip("[]")
    try:
        socket.getaddrinfo(host, int(port), type=socket.SOCK_STREAM)
    except (socket.gaierror, UnicodeError) as e:
        raise ConnectionError(f"backend='ray': address={shown!r}: the host cannot be resolved ({e})") from e
    try:
        with socket.create_connection((host, int(port)), timeout=timeout_s):
            pass
    except OSError as e:
        raise ConnectionError(
            f"backend='ray': nothing accepted a connection at address={shown!r} within {timeout_s:g} s ({e}); "
            "start the cluster with `ray start --head` and pass its HOST:PORT, or leave address unset for a local Ray"
        ) from e


def _ray_batch(plan_json: str, plan_hash: str, indices: List[int], batch: int, kill: Optional[Tuple[str, int]]) -> List[str]:
    """The Ray task: one batch of runs in the Rust core (GIL released)."""
    from neurobarrier import _native as native

    if kill is not None and kill[1] == batch:
        marker = os.path.join(kill[0], f"killed-batch-{batch}")
        if not os.path.exists(marker):
            with open(marker, "w") as f:
                f.write(f"worker {os.getpid()} exits after its first run\n")
            native.sweep_run_batch(plan_json, plan_hash, indices[:1])
            os._exit(1)
    return native.sweep_run_batch(plan_json, plan_hash, indices)


def _kill_hook() -> Optional[Tuple[str, int]]:
    raw = os.environ.get(KILL_ENV)
    if not raw:
        return None
    d, _, k = raw.rpartition(":")
    return (d, int(k))


def _run_on_ray(session: Any, address: Optional[str], batch_size: Optional[int], max_retries: int, progress: Progress) -> Dict[str, Any]:
    try:
        import ray
    except ImportError as e:  # pragma: no cover - ray is a test requirement
        session.close()
        raise ImportError("backend='ray' needs the ray package: pip install 'ray>=2.40'") from e
    started = False
    try:
        if not ray.is_initialized():
            ray.init(address=address, log_to_driver=False) if address else ray.init(log_to_driver=False)
            started = address is None
        cpus = max(1, int(ray.cluster_resources().get("CPU", 1)))
        pending = session.pending()
        total, done = session.total, session.done
        bs = batch_size or auto_batch_size(len(pending), cpus)
        batches = [pending[i : i + bs] for i in range(0, len(pending), bs)]
        task = ray.remote(num_cpus=1, max_retries=max_retries)(_ray_batch)
        plan = ray.put(session.plan_json)
        kill = _kill_hook()
        bar = _Bar(total, done, "sweep (ray)") if progress is True else None
        report = bar if bar is not None else (progress if callable(progress) else None)
        window = cpus * TASKS_PER_CPU
        inflight: Dict[Any, int] = {}
        nxt = 0
        t0 = time.perf_counter()
        try:
            while nxt < len(batches) or inflight:
                while nxt < len(batches) and len(inflight) < window:
                    ref = task.remote(plan, session.plan_hash, batches[nxt], nxt, kill)
                    inflight[ref] = nxt
                    nxt += 1
                ready, _ = ray.wait(list(inflight), num_returns=1)
                for ref in ready:
                    del inflight[ref]
                    lines = ray.get(ref)
                    session.record(lines)
                    done += len(lines)
                    if report is not None:
                        report(done, total)
        except ray.exceptions.RayError as e:
            for ref in inflight:
                ray.cancel(ref, force=True)
            raise _native.NeurobarrierError(
                f"sweep: a Ray task failed (after up to {max_retries} retries): {e}\n{session.interrupted_message()}"
            ) from e
        except BaseException:
            for ref in inflight:
                ray.cancel(ref, force=True)
            raise
        finally:
            if bar is not None:
                bar.close()
        wall = time.perf_counter() - t0
        return session.finish("ray", cpus, wall)
    finally:
        session.close()
        if started:
            ray.shutdown()
