"""Speed of the Python package against the Rust library (a benchmark, not a test).

    python benchmarks/bench.py [--variants 10000] [--skip-study]

1. Python overhead of one ring mode call (n = 2, one speed, inextensible): the Python call's
   median time minus the library call's median time measured inside the extension
   (``tirevib._native._rust_seconds``), target ≤ 20 µs.
2. The full belt map (n = 0..36, 1..1000 Hz at 1 Hz, 37 000 solves) from Python against the
   same library sweep, target within 5 %.
3. A study of bounce/breathing frequencies over ``--variants`` tyre variants: serial against a
   Dask LocalCluster of 2 worker processes.

Prints the machine load (1-minute load average) before each part: other processes sharing the
cores change every number here.
"""

import argparse
import os
import statistics
import time

import numpy as np

import tirevib
import tirevib.study as st
from tirevib import _native


def load():
    return os.getloadavg()[0]


def median_time(fn, repeats, inner=1):
    times = []
    for _ in range(repeats):
        t0 = time.perf_counter()
        for _ in range(inner):
            fn()
        times.append((time.perf_counter() - t0) / inner)
    return statistics.median(times)


def bounce_breathing(tyre):
    """As examples/monte_carlo_belt.py: the highest n = 1 peak below 200 Hz, the highest n = 0
    peak in 200..450 Hz."""
    p = tyre.belt.peaks(n=[0, 1], fmax_hz=450.0, df_hz=2.0)
    one, zero = p.where(n=1), p.where(n=0)
    one, zero = one[one.f_hz < 200.0], zero[zero.f_hz > 200.0]
    return [float(one.f_hz[one.height.argmax()]), float(zero.f_hz[zero.height.argmax()])]


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--variants", type=int, default=10000)
    ap.add_argument("--skip-study", action="store_true")
    a = ap.parse_args()
    print(f"cores available: {st.cpu_count()}")

    ring = tirevib.Tyre.preset("ring-wrangler")
    call = lambda: ring.ring.modes(speeds_rad_s=[0.0], n=[2], model="inextensible")  # noqa: E731
    call()
    print(f"\n[1] ring mode call (load {load():.1f})")
    py = median_time(call, repeats=21, inner=2000)
    rust = _native._rust_seconds("ring_modes", ring, repeats=21 * 2000)
    print(f"    Python call {py * 1e6:8.2f} µs   library call {rust * 1e6:8.2f} µs   overhead {(py - rust) * 1e6:8.2f} µs")

    belt = tirevib.Tyre.preset("wrangler-fig13")
    print(f"\n[2] full belt map n = 0..36 x 1..1000 Hz (load {load():.1f})")
    pys, rusts = [], []
    for _ in range(9):  # interleaved, so a change of load hits both alike
        t0 = time.perf_counter()
        belt.belt.map(nmax=36, fmax_hz=1000.0, df_hz=1.0)
        pys.append(time.perf_counter() - t0)
        rusts.append(_native._rust_seconds("belt_map", belt, repeats=1))
    py, rust = statistics.median(pys), statistics.median(rusts)
    print(f"    median: Python {py * 1e3:8.1f} ms   library {rust * 1e3:8.1f} ms   ratio {py / rust:6.3f}")
    print(f"    best:   Python {min(pys) * 1e3:8.1f} ms   library {min(rusts) * 1e3:8.1f} ms   ratio "
          f"{min(pys) / min(rusts):6.3f}")

    if a.skip_study:
        return
    keys = ["belt.a11", "belt.a22", "belt.a12", "belt.g12", "belt.b11", "belt.b22", "belt.b12", "belt.h12",
            "sidewall.radius", "belt.pressure"]
    table = st.monte_carlo("wrangler-fig13", {k: ("scale", 0.9, 1.1) for k in keys}, samples=a.variants, seed=1)
    print(f"\n[3] {len(table)}-variant bounce/breathing study (load {load():.1f})")
    t0 = time.perf_counter()
    serial = st.run(bounce_breathing, table)
    ts = time.perf_counter() - t0
    print(f"    serial            {ts:8.1f} s  ({ts / len(table) * 1e3:.2f} ms per variant; load {load():.1f})")
    from dask.distributed import Client, LocalCluster

    with LocalCluster(n_workers=2, threads_per_worker=1, processes=True, dashboard_address=None) as cluster:
        with Client(cluster) as client:
            t0 = time.perf_counter()
            dist = st.run(bounce_breathing, table, client=client)
            td = time.perf_counter() - t0
    print(f"    Dask, 2 workers   {td:8.1f} s  (speed-up {ts / td:.2f}; load {load():.1f})")
    print(f"    same values: {np.array_equal(serial, dist)}")


if __name__ == "__main__":
    main()
