"""tirevib.study: tables of variants and running functions over them serially, on local
processes and on a Dask cluster — the same values every way."""

import importlib.util
import os
import subprocess
import sys
import textwrap

import numpy as np
import pytest

import tirevib
import tirevib.study as st
from study_functions import bounce_breathing, ring_n2

HERE = os.path.dirname(os.path.abspath(__file__))


def test_monte_carlo_table():
    table = st.monte_carlo("ring-wrangler", {"ring.youngs_modulus": ("scale", 0.9, 1.1),
                                              "ring.pressure": ("uniform", 1.5e5, 2.5e5),
                                              "ring.density": ("normal", 1100.0, 10.0)}, samples=200, seed=1)
    assert len(table) == 200 and table.keys == ["ring.youngs_modulus", "ring.pressure", "ring.density"]
    e0 = tirevib.Tyre.preset("ring-wrangler").get("ring.youngs_modulus")
    e = table.values["ring.youngs_modulus"]
    assert e.min() >= 0.9 * e0 and e.max() <= 1.1 * e0 and e.std() > 0.04 * e0
    p = table.values["ring.pressure"]
    assert p.min() >= 1.5e5 and p.max() <= 2.5e5
    assert abs(table.values["ring.density"].mean() - 1100.0) < 3.0
    again = st.monte_carlo("ring-wrangler", {"ring.youngs_modulus": ("scale", 0.9, 1.1),
                                              "ring.pressure": ("uniform", 1.5e5, 2.5e5),
                                              "ring.density": ("normal", 1100.0, 10.0)}, samples=200, seed=1)
    assert all(np.array_equal(table.values[k], again.values[k]) for k in table.keys)
    assert table[7].get("ring.youngs_modulus") == e[7]
    if importlib.util.find_spec("pandas") is not None:
        df = table.to_pandas(np.arange(200.0))
        assert list(df.columns) == table.keys + ["value"]
    with pytest.raises(ValueError, match="unknown distribution 'lognormal'"):
        st.monte_carlo("ring-wrangler", {"ring.density": ("lognormal", 1.0, 2.0)}, samples=3)
    with pytest.raises(ValueError, match=r"has no \[nothing.x\]"):
        st.monte_carlo("ring-wrangler", {"nothing.x": ("uniform", 1.0, 2.0)}, samples=3)


def test_grid_and_serial_run_equal_direct_calls():
    table = st.grid("ring-wrangler", {"ring.pressure": [1.5e5, 2e5], "ring.youngs_modulus": ("scale", [0.9, 1.0, 1.1])})
    assert len(table) == 6
    assert list(table.values["ring.pressure"]) == [1.5e5] * 3 + [2e5] * 3
    values = st.run(ring_n2, table)
    assert values.shape == (6,)
    for i in range(6):
        assert values[i] == ring_n2(table[i])
    # Stiffer ring: higher frequency; higher pressure: higher frequency.
    assert values[0] < values[1] < values[2] and values[0] < values[3]


def test_on_error_nan():
    table = st.grid("ring-wrangler", {"ring.youngs_modulus": [5e8, -1.0, 6e8]})
    with pytest.raises(ValueError, match="ring.youngs_modulus = -1"):
        st.run(ring_n2, table)
    v = st.run(ring_n2, table, on_error="nan")
    assert np.isfinite(v[0]) and np.isnan(v[1]) and np.isfinite(v[2])


def test_processes_equal_serial():
    table = st.monte_carlo("wrangler-fig13", {"belt.a22": ("scale", 0.9, 1.1), "sidewall.radius": ("scale", 0.9, 1.1)},
                           samples=12, seed=3)
    serial = st.run(bounce_breathing, table)
    assert serial.shape == (12, 2)
    par = st.run(bounce_breathing, table, processes=2, chunk_size=4)
    assert np.array_equal(serial, par)


def test_dask_local_cluster_equals_serial():
    distributed = pytest.importorskip("distributed")
    table = st.monte_carlo("wrangler-fig13", {"belt.a22": ("scale", 0.9, 1.1), "sidewall.radius": ("scale", 0.9, 1.1),
                                               "belt.pressure": ("scale", 0.9, 1.1)}, samples=16, seed=5)
    serial = st.run(bounce_breathing, table)
    with distributed.LocalCluster(n_workers=2, threads_per_worker=1, processes=True, dashboard_address=None) as cluster:
        with distributed.Client(cluster) as client:
            assert len(client.scheduler_info()["workers"]) == 2
            on_dask = st.run(bounce_breathing, table, client=client, chunk_size=4)
            sized = st.run(bounce_breathing, table, client=client)
    assert np.array_equal(serial, on_dask) and np.array_equal(serial, sized)


def test_serial_path_needs_no_dask():
    code = textwrap.dedent(
        """
        import sys
        sys.modules["dask"] = None          # any import of dask now fails
        sys.modules["distributed"] = None
        sys.path.insert(0, %r)
        import tirevib.study as st
        from study_functions import ring_n2
        t = st.monte_carlo("ring-wrangler", {"ring.youngs_modulus": ("scale", 0.9, 1.1)}, samples=20, seed=1)
        v = st.run(ring_n2, t)
        assert v.shape == (20,)
        assert "dask" not in [m for m in sys.modules if sys.modules[m] is not None]
        print("ok", v[0])
        """
        % HERE
    )
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=120)
    assert out.returncode == 0, out.stderr
    assert out.stdout.startswith("ok")
