"""One executor seam for parameter sweeps: serial, a local process pool, or dask.distributed.

Every sweep in the workbench (databank seeding, XFOIL/AVL batches, accretion sweeps of the holding
study) maps a top-level function over a list of keyword-argument dicts through :func:`run_sweep`:

* results are cached on disk by a hash of (function name, ``cache_version``, arguments), written
  atomically as each task finishes, so a rerun after an interruption redoes nothing finished;
* a task that raises is recorded as ``status="failed"`` with its traceback, never dropped; pass
  ``raise_on_error=True`` to stop at the first failure instead;
* a tqdm progress bar shows long runs;
* ``executor="dask"`` with ``scheduler="tcp://host:8786"`` sends the tasks to a dask cluster
  (``scheduler="local"`` starts a LocalCluster on this machine).

Example
-------
>>> from workbench.sweep import run_sweep
>>> results = run_sweep(pow, [{"base": 2, "exp": 3}], executor="serial", progress=False)
>>> results[0].value
8
"""

from __future__ import annotations

import hashlib
import json
import os
import pickle
import tempfile
import time
import traceback
from concurrent.futures import FIRST_COMPLETED, ProcessPoolExecutor, wait
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Callable, Iterable, Literal, Sequence

from tqdm.auto import tqdm

ExecutorKind = Literal["serial", "process", "dask"]


@dataclass
class SweepResult:
    """The outcome of one task of a sweep."""

    index: int
    kwargs: dict[str, Any]
    status: Literal["ok", "failed"]
    value: Any = None
    error: str | None = None
    seconds: float = 0.0
    cached: bool = False
    key: str = ""
    extra: dict[str, Any] = field(default_factory=dict)

    @property
    def ok(self) -> bool:
        return self.status == "ok"


class SweepError(RuntimeError):
    """A task failed and ``raise_on_error`` was set; carries the task's traceback."""


def _canonical(obj: Any) -> Any:
    """A JSON-able canonical form of task arguments, for hashing (paths -> str, numpy -> lists)."""
    if isinstance(obj, dict):
        return {str(k): _canonical(v) for k, v in sorted(obj.items(), key=lambda kv: str(kv[0]))}
    if isinstance(obj, (list, tuple)):
        return [_canonical(v) for v in obj]
    if isinstance(obj, os.PathLike):
        p = Path(obj)
        # A file's content, not only its name, decides the result.
        if p.is_file():
            return {"path": str(p), "sha256": hashlib.sha256(p.read_bytes()).hexdigest()}
        return str(p)
    if hasattr(obj, "tolist"):
        return obj.tolist()
    if hasattr(obj, "model_dump"):
        return _canonical(obj.model_dump())
    if hasattr(obj, "__dataclass_fields__"):
        return {"__dataclass__": type(obj).__qualname__, **_canonical(obj.__dict__)}
    if isinstance(obj, (str, int, float, bool)) or obj is None:
        return obj
    return repr(obj)


def source_version(*packages: Any) -> str:
    """A cache version from the source of the given modules/packages (SHA-256 over their ``.py`` files).

    Pass it as ``cache_version`` so that a change of the code a task runs never reuses results cached
    by the previous code.
    """
    h = hashlib.sha256()
    for pkg in packages:
        root = Path(pkg.__file__)
        files = sorted(root.parent.rglob("*.py")) if root.name == "__init__.py" else [root]
        for f in files:
            h.update(str(f.relative_to(root.parent)).encode())
            h.update(f.read_bytes())
    return h.hexdigest()[:16]


def task_key(func: Callable[..., Any], kwargs: dict[str, Any], cache_version: str = "1") -> str:
    """SHA-256 over the function's qualified name, the cache version and the canonical arguments."""
    payload = json.dumps(
        {"func": f"{func.__module__}.{func.__qualname__}", "version": cache_version, "kwargs": _canonical(kwargs)},
        sort_keys=True,
    )
    return hashlib.sha256(payload.encode()).hexdigest()[:32]


def _call(func: Callable[..., Any], kwargs: dict[str, Any]) -> tuple[str, Any, str | None, float]:
    """Run one task, capturing any exception with its traceback (runs inside the worker)."""
    t0 = time.perf_counter()
    try:
        return "ok", func(**kwargs), None, time.perf_counter() - t0
    except Exception:  # noqa: BLE001 - recorded, not swallowed: the caller sees status "failed"
        return "failed", None, traceback.format_exc(), time.perf_counter() - t0


def _store(cache_dir: Path, key: str, result: SweepResult) -> None:
    cache_dir.mkdir(parents=True, exist_ok=True)
    fd, tmp = tempfile.mkstemp(dir=cache_dir, suffix=".tmp")
    with os.fdopen(fd, "wb") as f:
        pickle.dump(result, f)
    os.replace(tmp, cache_dir / f"{key}.pkl")


def _load(cache_dir: Path, key: str) -> SweepResult | None:
    path = cache_dir / f"{key}.pkl"
    if not path.is_file():
        return None
    try:
        with path.open("rb") as f:
            return pickle.load(f)
    except Exception:  # noqa: BLE001 - a corrupt cache entry is recomputed
        return None


def run_sweep(
    func: Callable[..., Any],
    tasks: Sequence[dict[str, Any]],
    *,
    executor: ExecutorKind = "process",
    max_workers: int | None = None,
    scheduler: str | None = None,
    cache_dir: str | Path | None = None,
    cache_version: str = "1",
    cache_failures: bool = False,
    raise_on_error: bool = False,
    desc: str | None = None,
    progress: bool = True,
) -> list[SweepResult]:
    """Map ``func(**kwargs)`` over ``tasks``; results come back in task order.

    Parameters
    ----------
    func
        A module-level function (it must pickle for the process pool and dask).
    tasks
        One keyword-argument dict per task.
    executor
        ``"serial"`` (in this process), ``"process"`` (local pool, ``max_workers`` default = cores),
        ``"dask"`` (dask.distributed at ``scheduler``; ``"local"`` starts a LocalCluster).
    cache_dir
        Folder of the result cache; ``None`` disables caching. Failed tasks are not cached unless
        ``cache_failures`` (so a rerun retries them).
    raise_on_error
        Raise :class:`SweepError` at the first failed task instead of recording it.
    """
    cache = Path(cache_dir) if cache_dir is not None else None
    results: list[SweepResult | None] = [None] * len(tasks)
    keys = [task_key(func, kw, cache_version) for kw in tasks]
    todo: list[int] = []
    for i, key in enumerate(keys):
        hit = _load(cache, key) if cache is not None else None
        if hit is not None and (hit.ok or cache_failures):
            hit.index, hit.cached = i, True
            results[i] = hit
        else:
            todo.append(i)

    bar = tqdm(total=len(tasks), initial=len(tasks) - len(todo), desc=desc or func.__name__, disable=not progress)

    def finish(i: int, outcome: tuple[str, Any, str | None, float]) -> None:
        status, value, error, seconds = outcome
        res = SweepResult(index=i, kwargs=dict(tasks[i]), status=status, value=value, error=error, seconds=seconds, key=keys[i])  # type: ignore[arg-type]
        results[i] = res
        if cache is not None and (res.ok or cache_failures):
            _store(cache, keys[i], res)
        bar.update(1)
        if raise_on_error and not res.ok:
            raise SweepError(f"task {i} {tasks[i]} failed:\n{error}")

    try:
        if executor == "serial" or not todo:
            for i in todo:
                finish(i, _call(func, tasks[i]))
        elif executor == "process":
            with ProcessPoolExecutor(max_workers=max_workers or os.cpu_count() or 1) as pool:
                pending = {pool.submit(_call, func, tasks[i]): i for i in todo}
                while pending:
                    done, _ = wait(pending, return_when=FIRST_COMPLETED)
                    for fut in done:
                        finish(pending.pop(fut), fut.result())
        elif executor == "dask":
            _run_dask(func, tasks, todo, scheduler, finish)
        else:
            raise ValueError(f"unknown executor {executor!r}: serial, process or dask")
    finally:
        bar.close()
    return [r for r in results if r is not None]


def _run_dask(
    func: Callable[..., Any],
    tasks: Sequence[dict[str, Any]],
    todo: Iterable[int],
    scheduler: str | None,
    finish: Callable[[int, tuple[str, Any, str | None, float]], None],
) -> None:
    from distributed import Client, LocalCluster, as_completed

    cluster = None
    if scheduler in (None, "local"):
        cluster = LocalCluster(processes=True, threads_per_worker=1, dashboard_address=None)
        client = Client(cluster)
    else:
        client = Client(scheduler)
    try:
        futures = {client.submit(_call, func, tasks[i], pure=False): i for i in todo}
        for fut in as_completed(futures):
            finish(futures[fut], fut.result())
    finally:
        client.close()
        if cluster is not None:
            cluster.close()


def failures(results: Iterable[SweepResult]) -> list[SweepResult]:
    """The failed tasks of a sweep (to report them, never to hide them)."""
    return [r for r in results if not r.ok]
