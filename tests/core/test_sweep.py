"""The sweep executor: order, caching (a rerun redoes nothing), failures recorded, dask path."""

from __future__ import annotations

from pathlib import Path

import pytest

from workbench.sweep import SweepError, failures, run_sweep, source_version

CALLS_FILE = "calls.txt"


def square_and_log(x: float, log: str) -> float:
    with open(log, "a") as f:
        f.write(f"{x}\n")
    if x < 0:
        raise ValueError(f"negative input {x}")
    return x * x


@pytest.mark.parametrize("executor", ["serial", "process"])
def test_order_cache_and_failures(tmp_path: Path, executor: str) -> None:
    log = str(tmp_path / CALLS_FILE)
    tasks = [{"x": float(x), "log": log} for x in (3, -1, 2, 5)]
    res = run_sweep(square_and_log, tasks, executor=executor, cache_dir=tmp_path / "cache", progress=False, max_workers=2)
    assert [r.index for r in res] == [0, 1, 2, 3]
    assert [r.value for r in res if r.ok] == [9.0, 4.0, 25.0]
    bad = failures(res)
    assert len(bad) == 1 and bad[0].kwargs["x"] == -1.0 and "negative input" in bad[0].error
    n_calls = len(Path(log).read_text().split())
    # Rerun: finished tasks come from the cache; only the failed one is retried.
    res2 = run_sweep(square_and_log, tasks, executor=executor, cache_dir=tmp_path / "cache", progress=False)
    assert [r.cached for r in res2] == [True, False, True, True]
    assert len(Path(log).read_text().split()) == n_calls + 1


def test_raise_on_error(tmp_path: Path) -> None:
    with pytest.raises(SweepError, match="negative input"):
        run_sweep(square_and_log, [{"x": -2.0, "log": str(tmp_path / "l")}], executor="serial", raise_on_error=True, progress=False)


def test_changed_file_content_invalidates_cache(tmp_path: Path) -> None:
    data = tmp_path / "in.txt"
    data.write_text("1")
    log = str(tmp_path / CALLS_FILE)
    kw = [{"x": 2.0, "log": log, "path": data}]

    run_sweep(_with_path, kw, executor="serial", cache_dir=tmp_path / "c", progress=False)
    data.write_text("2")
    res = run_sweep(_with_path, kw, executor="serial", cache_dir=tmp_path / "c", progress=False)
    assert not res[0].cached


def _with_path(x: float, log: str, path: Path) -> float:
    return square_and_log(x, log) + float(Path(path).read_text())


def test_dask_local_cluster(tmp_path: Path) -> None:
    pytest.importorskip("distributed")
    log = str(tmp_path / CALLS_FILE)
    res = run_sweep(square_and_log, [{"x": 4.0, "log": log}, {"x": -4.0, "log": log}], executor="dask", scheduler="local", progress=False)
    assert res[0].value == 16.0 and res[1].status == "failed"


def test_source_version_changes_with_the_code(tmp_path: Path) -> None:
    import importlib
    import sys

    pkg = tmp_path / "fakepkg"
    pkg.mkdir()
    (pkg / "__init__.py").write_text("")
    (pkg / "model.py").write_text("K = 1\n")
    sys.path.insert(0, str(tmp_path))
    try:
        mod = importlib.import_module("fakepkg")
        v1 = source_version(mod)
        assert source_version(mod) == v1
        (pkg / "model.py").write_text("K = 2\n")
        assert source_version(mod) != v1
    finally:
        sys.path.remove(str(tmp_path))
        sys.modules.pop("fakepkg", None)
