#!/usr/bin/env python3
"""The headline figure from Python: 90,000 (and 800) candidates through crfrenet.Evaluator against the same
through frenetix-bench's BM_Evaluate/90000 and /800 (same arc, grid, vehicle and thread count), and what
the binding adds: the Python call with its argument conversion and the result's NumPy arrays.

    PYTHONPATH=build/python python3 python/bench/bench_evaluator.py --bench build/bin/frenetix-bench

Prints medians over the repetitions (wall time, the machine's other load included)."""

import argparse
import json
import math
import os
import platform
import statistics
import subprocess
import sys
import time

import numpy as np

import crfrenet


def linspace(lo: float, hi: float, n: int) -> list:
    step = (hi - lo) / (n - 1)
    return [lo + step * i for i in range(n - 1)] + [hi]


def bench_arc() -> np.ndarray:
    r, length, n = 500.0, 300.0, 600
    return np.array(
        [[r * math.sin(p), r - r * math.cos(p)] for p in (length / r * i / n for i in range(n + 1))]
    )


# BM_Evaluate's grids by candidate count: (end times, end speeds, end offsets).
SIZES = {800: (8, 10, 10), 90000: (25, 60, 60)}


def grid(n: int) -> dict:
    nt, nv, nd = SIZES[n]
    return dict(
        start=[10.0, 10.0, 0.0, 0.5, 0.0, 0.0],
        end_times=linspace(1.1, 3.0, nt),
        end_speeds=linspace(0.1, 20.0, nv),
        end_offsets=linspace(-3.0, 3.0, nd),
        desired_speed=15.0,
    )


def python_medians(n: int, threads: int, repetitions: int) -> dict:
    ev = crfrenet.Evaluator(bench_arc(), vehicle_type=2, threads=threads)
    g = grid(n)
    ev.evaluate(**g)  # warm-up: the arena is allocated once
    total, feasible = [], 0
    for _ in range(repetitions):
        t0 = time.perf_counter()
        c = ev.evaluate(**g)
        total.append(time.perf_counter() - t0)
        feasible = c.feasible
    return {"ms": 1e3 * statistics.median(total), "feasible": feasible}


def cpp_median(bench: str, n: int, threads: int, repetitions: int) -> dict:
    out = subprocess.run(
        [bench, f"--benchmark_filter=^BM_Evaluate/{n}/{threads}/", "--benchmark_format=json",
         f"--benchmark_repetitions={repetitions}", "--benchmark_report_aggregates_only=true"],
        capture_output=True, text=True, check=True).stdout
    rows = json.loads(out)["benchmarks"]
    median = next(r for r in rows if r.get("aggregate_name") == "median")
    return {"ms": median["real_time"], "feasible": int(median["feasible"])}


def main() -> int:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--bench", default=os.path.join("build", "bin", "frenetix-bench"))
    p.add_argument("--repetitions", type=int, default=30)
    p.add_argument("--threads", type=int, nargs="+", default=[1, 2])
    a = p.parse_args()
    print(f"machine: {platform.processor() or platform.machine()}, {os.cpu_count()} CPUs; "
          f"Python {platform.python_version()}, crfrenet {crfrenet.__version__}")
    print("candidates  threads  frenetix-bench (ms)  crfrenet (ms)  binding (ms)  feasible")
    for n in SIZES:
        for t in a.threads:
            cpp = cpp_median(a.bench, n, t, a.repetitions)
            py = python_medians(n, t, a.repetitions)
            if cpp["feasible"] != py["feasible"]:
                print(f"feasible differs: {cpp['feasible']} vs {py['feasible']}", file=sys.stderr)
                return 1
            print(f"{n:10d}  {t:7d}  {cpp['ms']:19.3f}  {py['ms']:13.3f}  "
                  f"{py['ms'] - cpp['ms']:12.3f}  {py['feasible']}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
