"""Speed of the Python package against the Rust library and the CLI (a benchmark, not a test).

    python benchmarks/bench.py [--variants 10000] [--skip-study] [--cli target/release/tirevib]

1. Python overhead of one ring mode call (n = 2, one speed, inextensible): the median of
   single Python calls minus the median of single library calls measured inside the extension
   (``tirevib._native._rust_seconds``), target ≤ 20 µs. Also the thread CPU time per call.
2. The full belt map (n = 0..36, 1..1000 Hz at 1 Hz, 37 000 solves) from Python against the
   same library sweep, target within 5 %: wall time (interleaved runs) and process CPU time
   (all threads); and against the CLI command writing the same map as JSON.
3. A study of bounce/breathing frequencies over ``--variants`` tyre variants: serial (the
   library's threads on all cores), serial with one library thread, and on a Dask
   LocalCluster of 1 and of 2 worker processes.

The machine is shared: medians of single calls and CPU times are robust to other processes,
wall times of long runs are not, so the load (``os.getloadavg``) is printed with each part.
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


def single_call_median(fn, calls):
    """The median wall time of single calls: a call that other processes preempt is an outlier
    here, not part of every batch."""
    pc = time.perf_counter
    times = []
    for _ in range(calls):
        t0 = pc()
        fn()
        times.append(pc() - t0)
    return statistics.median(times)


def cpu_per_call(fn, calls, clock=time.thread_time):
    t0 = clock()
    for _ in range(calls):
        fn()
    return (clock() - t0) / calls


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
    ap.add_argument("--scaling", action="store_true", help="also one library thread and one Dask worker")
    ap.add_argument("--cli", default=os.environ.get("TIREVIB_CLI", ""), help="the tirevib binary, for part 2")
    a = ap.parse_args()
    print(f"cores available: {st.cpu_count()}; load average {os.getloadavg()}")

    ring = tirevib.Tyre.preset("ring-wrangler")
    call = lambda: ring.ring.modes(speeds_rad_s=[0.0], n=[2], model="inextensible")  # noqa: E731
    for _ in range(1000):
        call()
    print(f"\n[1] ring mode call (load {load():.1f})")
    py = single_call_median(call, 40000)
    cpu = cpu_per_call(call, 40000)
    batch = median_time(call, repeats=11, inner=2000)
    rust = _native._rust_seconds("ring_modes", ring, repeats=40000)
    print(f"    Python call {py * 1e6:8.2f} µs (median of single calls; {cpu * 1e6:.2f} µs thread CPU per call; "
          f"{batch * 1e6:.2f} µs wall per call in batches)")
    print(f"    library call {rust * 1e6:7.2f} µs   overhead {(py - rust) * 1e6:8.2f} µs")

    belt = tirevib.Tyre.preset("wrangler-fig13")
    print(f"\n[2] full belt map n = 0..36 x 1..1000 Hz (load {load():.1f})")
    pys, rusts, pyc, rustc = [], [], [], []
    for _ in range(9):  # interleaved, so a change of load hits both alike
        c0, t0 = time.process_time(), time.perf_counter()
        belt.belt.map(nmax=36, fmax_hz=1000.0, df_hz=1.0)
        pys.append(time.perf_counter() - t0)
        pyc.append(time.process_time() - c0)
        c0 = time.process_time()
        rusts.append(_native._rust_seconds("belt_map", belt, repeats=1))
        rustc.append(time.process_time() - c0)
    py, rust = statistics.median(pys), statistics.median(rusts)
    print(f"    wall median: Python {py * 1e3:8.1f} ms   library {rust * 1e3:8.1f} ms   ratio {py / rust:6.3f}")
    print(f"    wall best:   Python {min(pys) * 1e3:8.1f} ms   library {min(rusts) * 1e3:8.1f} ms   ratio "
          f"{min(pys) / min(rusts):6.3f}")
    pc, rc = statistics.median(pyc), statistics.median(rustc)
    print(f"    CPU median:  Python {pc * 1e3:8.1f} ms   library {rc * 1e3:8.1f} ms   ratio {pc / rc:6.3f}")
    if a.cli:
        import subprocess

        cmd = [a.cli, "belt", "map", "--preset", "wrangler-fig13", "--nmax", "36", "--fmax", "1000", "--df", "1",
               "--format", "json", "--out", os.devnull]
        clis = []
        for _ in range(5):
            t0 = time.perf_counter()
            subprocess.run(cmd, check=True)
            clis.append(time.perf_counter() - t0)
        print(f"    CLI `tirevib belt map --format json` (process, JSON text): median {statistics.median(clis) * 1e3:.1f} ms, "
              f"best {min(clis) * 1e3:.1f} ms")

    if a.skip_study:
        return
    keys = ["belt.a11", "belt.a22", "belt.a12", "belt.g12", "belt.b11", "belt.b22", "belt.b12", "belt.h12",
            "sidewall.radius", "belt.pressure"]
    table = st.monte_carlo("wrangler-fig13", {k: ("scale", 0.9, 1.1) for k in keys}, samples=a.variants, seed=1)
    n = len(table)
    print(f"\n[3] {n}-variant bounce/breathing study (load {load():.1f})")
    t0 = time.perf_counter()
    serial = st.run(bounce_breathing, table)
    ts = time.perf_counter() - t0
    print(f"    serial, library threads on all cores  {ts:8.1f} s  {n / ts:7.1f} variants/s  (load {load():.1f})")
    if a.scaling:
        t1 = one_thread(n, keys)
        print(f"    serial, one library thread            {t1:8.1f} s  {n / t1:7.1f} variants/s  (load {load():.1f})")
    from dask.distributed import Client, LocalCluster

    for workers in (1, 2) if a.scaling else (2,):
        with LocalCluster(n_workers=workers, threads_per_worker=1, processes=True, dashboard_address=None) as cluster:
            with Client(cluster) as client:
                t0 = time.perf_counter()
                dist = st.run(bounce_breathing, table, client=client)
                td = time.perf_counter() - t0
        print(f"    Dask LocalCluster, {workers} worker(s)         {td:8.1f} s  {n / td:7.1f} variants/s  "
              f"(x{ts / td:.2f} of serial; load {load():.1f}); same values: {np.array_equal(serial, dist)}")


def one_thread(n, keys):
    """The serial study in a fresh process with one library thread (the thread pool is sized at
    its first use); its wall time [s]."""
    import subprocess
    import sys

    code = (
        "import time, tirevib.study as st, bench; "
        f"t = st.monte_carlo('wrangler-fig13', {{k: ('scale', 0.9, 1.1) for k in {keys!r}}}, samples={n}, seed=1); "
        "t0 = time.perf_counter(); st.run(bench.bounce_breathing, t); print(time.perf_counter() - t0)"
    )
    env = dict(os.environ, RAYON_NUM_THREADS="1", PYTHONPATH=os.path.dirname(os.path.abspath(__file__)))
    return float(subprocess.run([sys.executable, "-c", code], env=env, check=True, capture_output=True,
                                text=True).stdout.split()[-1])


if __name__ == "__main__":
    main()
