"""Benchmark of the databank core: batch throughput and single-state latency (thesis 3.1 build-up).

Run: ``.venv/bin/python benchmarks/bench_databank.py [--n 100000]``. Uses the synthetic analytic
databank (``workbench.databank.synthetic``: 9 components, 4 propellers, every effect of thesis
3.5/3.6 active, 62 tables) and random full states inside its grids. Prints one line per figure;
times are wall-clock medians on one core (the kernel is single-threaded).

Figures:
* batch throughput [states/s], N states, compiled kernel, totals only and with the breakdown;
* single-state median latency [us] of ``CompiledDatabank.evaluate_one`` (the 6DOF-loop path) and
  of the bare kernel call;
* "before compilation": the same kernel run as plain Python (``evaluate_kernel.py_func``);
* the layout-specialised generated kernel (``compile(..., specialise=True)``, workbench.databank.codegen):
  its one-time compile (cached on disk under $WORKBENCH_CACHE, default ~/.cache/workbench), batch
  throughput and single-state latency. Skip with ``--no-specialised``;
* "before": the generic kernel of an earlier revision (``--before-rev``, default 8f628e5: one cell
  search per lookup axis, state-outer output loops), loaded from git and run on the same compiled
  arrays, for a before/after comparison on the same machine and load. Skip with ``--before-rev ''``.

One core: numba threading is pinned to one thread (NUMBA_NUM_THREADS=1, set before numba loads);
the kernels are serial loops anyway. CPU-time figures (process time, minimum of the repeats) leave
out the time the process waits for a core on this shared machine; wall-clock figures include it.
"""

from __future__ import annotations

import argparse
import importlib.util
import os
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

os.environ["NUMBA_NUM_THREADS"] = "1"  # one core (before numba is imported)

REPO = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(REPO))

import numpy as np  # noqa: E402

from workbench.databank import kernel as K  # noqa: E402
from workbench.databank.state import FlightState  # noqa: E402
from workbench.databank.synthetic import full_state_batch, synthetic_databank  # noqa: E402


def median_time(fn, repeats: int) -> float:
    """Median wall-clock time of ``fn()``."""
    ts = []
    for _ in range(repeats):
        t0 = time.perf_counter()
        fn()
        ts.append(time.perf_counter() - t0)
    return statistics.median(ts)


def cpu_time(fn, repeats: int) -> float:
    """Minimum process CPU time of ``fn()`` (less sensitive to other jobs on a shared machine)."""
    ts = []
    for _ in range(repeats):
        t0 = time.process_time()
        fn()
        ts.append(time.process_time() - t0)
    return min(ts)


def before_kernel(rev: str):
    """``evaluate_kernel`` of ``workbench/databank/kernel.py`` at git revision ``rev`` (or None),
    with the ``frames`` and ``local_angles`` modules of that revision (their signatures changed)."""
    d = Path(tempfile.mkdtemp(prefix="bench_databank_before_"))
    sources = {}
    for name in ("kernel", "frames", "local_angles"):
        try:
            sources[name] = subprocess.run(["git", "-C", str(REPO), "show", f"{rev}:workbench/databank/{name}.py"],
                                           check=True, capture_output=True, text=True, timeout=30).stdout
        except (OSError, subprocess.SubprocessError) as exc:
            print(f"before: revision {rev!r} not available ({exc}); skipped")
            return None
    tag = f"before_{rev}"
    for name in ("frames", "local_angles"):
        (d / f"{name}_{tag}.py").write_text(sources[name])
    src = sources["kernel"].replace("from workbench.databank import frames as _frames",
                                    f"import frames_{tag} as _frames")
    src = src.replace("from workbench.databank import local_angles as _la", f"import local_angles_{tag} as _la")
    path = d / f"kernel_{tag}.py"
    path.write_text(src)
    sys.path.insert(0, str(d))
    spec = importlib.util.spec_from_file_location(path.stem, path)
    mod = importlib.util.module_from_spec(spec)  # type: ignore[arg-type]
    spec.loader.exec_module(mod)  # type: ignore[union-attr]
    return mod.evaluate_kernel


def run_before(fn, comp, S):
    """Run a pre-AXD/LKA generic kernel on the arrays of ``comp`` (totals only)."""
    n = S.shape[0]
    ncomp = len(comp.component_names) - 1
    W, ST, B = np.zeros((n, 6)), np.zeros((n, 6)), np.zeros((n, 6))
    AIR, LOC = np.zeros((n, 4)), np.zeros((n, ncomp, 2))
    BD = np.zeros((0, comp.n_cells, 6))  # full routing: the old kernels sum every breakdown cell
    counts = np.zeros((comp.n_lookups, K.MAXAX), np.int64)
    err = np.zeros(4, np.int64)
    fn(S, comp._geo, comp._ckind, comp._avar, comp._bvar, comp._cpos, comp._clag, comp.n_var, comp.n_prop,
       comp._LK, comp._grid, comp._data, comp._OI, comp._OF, comp._msrc, comp._mdst, comp._mcomp, -1,
       W, ST, B, AIR, LOC, BD, counts, err)
    return W, B


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--n", type=int, default=100_000, help="batch size (default 1e5)")
    ap.add_argument("--repeats", type=int, default=5)
    ap.add_argument("--no-specialised", action="store_true", help="skip the generated (specialised) kernel")
    ap.add_argument("--before-rev", default="8f628e5", help="git revision of the 'before' kernel ('' to skip)")
    args = ap.parse_args()
    db = synthetic_databank()
    t0 = time.perf_counter()
    comp = db.compile(db.geometry)
    t_compile = time.perf_counter() - t0
    n_out = int(comp._LK[:, K.LK_NOUT].sum())
    print(f"databank: {len(db.components)} components, {len(db.propellers)} propellers, {len(db.tables)} tables, "
          f"{comp.n_lookups} fused lookups and {n_out} interpolated outputs per state")
    state = FlightState.make(len(db.propellers), **full_state_batch(args.n))
    S = state.matrix()
    t0 = time.perf_counter()
    comp.run(S[:4])
    print(f"first kernel call (numba compile or cache load): {time.perf_counter() - t0:.2f} s; build-up compile {t_compile * 1e3:.1f} ms")

    t = median_time(lambda: comp.run(S), args.repeats)
    tc = cpu_time(lambda: comp.run(S), args.repeats)
    print(f"batch N={args.n}: {args.n / t:,.0f} states/s wall-clock median ({t * 1e9 / args.n:.0f} ns/state), "
          f"{args.n / tc:,.0f} states/s by CPU time; totals in 3 frames, compiled kernel, one thread")
    if args.before_rev:
        fn = before_kernel(args.before_rev)
        if fn is not None:
            t0 = time.perf_counter()
            run_before(fn, comp, S[:4])
            print(f"before ({args.before_rev}) generic kernel: compile {time.perf_counter() - t0:.1f} s")
            Wb, Bb = run_before(fn, comp, S)
            Wn, _, Bn = comp.run(S)[:3]
            tb = median_time(lambda: run_before(fn, comp, S), args.repeats)
            tbc = cpu_time(lambda: run_before(fn, comp, S), args.repeats)
            print(f"before ({args.before_rev}) batch N={args.n}: {args.n / tb:,.0f} states/s wall-clock median, "
                  f"{args.n / tbc:,.0f} states/s by CPU time; now/before by CPU time x{tbc / tc:.2f} "
                  f"(max |difference| of the totals {max(np.max(np.abs(Wb - Wn)), np.max(np.abs(Bb - Bn))):.1e})")
    # what limits it: cost grows with the number of lookups per state
    from workbench.databank import Databank
    for effects in (("baseline",), ("baseline", "sideslip", "mach")):
        sub = Databank("subset", db.components, db.tables, [t for t in db.buildup if t.effect in effects],
                       propellers=db.propellers, mach_reference=db.mach_reference)
        csub = sub.compile(db.geometry)
        csub.run(S[:4])
        tc = cpu_time(lambda: csub.run(S), args.repeats)
        print(f"  subset {'+'.join(effects)}: {csub.n_lookups} lookups/state -> {args.n / tc:,.0f} states/s by CPU time "
              f"({tc * 1e9 / args.n / max(csub.n_lookups, 1):.0f} ns per lookup incl. per-state overhead)")
    nb = min(args.n, 20_000)
    t = median_time(lambda: comp.run(S[:nb], breakdown=True), args.repeats)
    print(f"batch N={nb} with breakdown (component x effect): {nb / t:,.0f} states/s")
    t = median_time(lambda: comp.evaluate(state, breakdown=False), max(1, args.repeats // 2))
    print(f"batch N={args.n} via evaluate() (FlightState + pandas/xarray result): {args.n / t:,.0f} states/s")

    kw = dict(alpha_deg=4.0, mach=0.24, altitude_m=500.0, beta_deg=2.0, rudder_deg=3.0, aileron_left_deg=-2.0,
              aileron_right_deg=2.0, elevator_deg=-3.0, p_rad_s=0.1, q_rad_s=0.05, r_rad_s=0.02, flap_deg=15.0,
              gear=1.0, alpha_dot_deg_s=1.0, beta_dot_deg_s=0.5, wind_w_ms=1.0, power_coefficient=[0.3, 0.3, 0.3, 0.3])
    for _ in range(200):
        comp.evaluate_one(**kw)
    lat = []
    for _ in range(20):
        t0 = time.perf_counter()
        for _ in range(500):
            comp.evaluate_one(**kw)
        lat.append((time.perf_counter() - t0) / 500)
    print(f"single state evaluate_one: median {statistics.median(lat) * 1e6:.1f} us (compiled kernel)")
    row = S[:1].copy()
    t = median_time(lambda: [comp.run(row) for _ in range(500)], 9) / 500
    print(f"single state run() (array in, arrays out): median {t * 1e6:.1f} us")

    npy = 50
    t = median_time(lambda: comp.run(S[:npy], compiled=False), 3)
    print(f"before compilation (plain-Python kernel): batch {npy / t:,.0f} states/s, "
          f"single state {t / npy * 1e6:,.0f} us")

    if args.no_specialised:
        return
    t0 = time.perf_counter()
    spec = db.compile(db.geometry, specialise=True)
    spec.run(S[:4])
    print(f"specialised kernel: generate + compile (or cache load) {time.perf_counter() - t0:.1f} s")
    err = float(np.max(np.abs(spec.run(S[:2000])[2] - comp.run(S[:2000])[2])))
    t = median_time(lambda: spec.run(S), args.repeats)
    tc = cpu_time(lambda: spec.run(S), args.repeats)
    print(f"specialised batch N={args.n}: {args.n / t:,.0f} states/s wall-clock median, {args.n / tc:,.0f} states/s "
          f"by CPU time (max |difference| to the generic kernel {err:.1e})")
    for _ in range(200):
        spec.evaluate_one(**kw)
    lat = []
    for _ in range(20):
        t0 = time.perf_counter()
        for _ in range(500):
            spec.evaluate_one(**kw)
        lat.append((time.perf_counter() - t0) / 500)
    print(f"specialised single state evaluate_one: median {statistics.median(lat) * 1e6:.1f} us")


if __name__ == "__main__":
    main()
