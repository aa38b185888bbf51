"""Monte Carlo study of the belt + sidewall model: how ±10 % scatter of the belt stiffnesses,
the sidewall radius and the inflation pressure spreads the bounce and breathing frequencies.

    python examples/monte_carlo_belt.py                       # 2000 variants, serial
    python examples/monte_carlo_belt.py --workers 2           # on a 2-worker Dask LocalCluster
    python examples/monte_carlo_belt.py --scheduler tcp://host:8786   # on an existing cluster

Bounce = the highest resonance peak of the n = 1 Fourier component below 200 Hz, breathing =
the highest of n = 0 between 200 and 450 Hz, radial force and response at the belt centre (the
peaks of ``tirevib belt peaks``), for the Fig. 13 parameter set of the belt paper (preset
``wrangler-fig13``: 86.3 Hz and 369.3 Hz). The highest, not the first, peak: in some variants a
weaker n = 0 resonance appears below the breathing one (near 300 Hz).
Writes a histogram PNG and prints the statistics.
"""

import argparse
import time

import numpy as np

import tirevib
import tirevib.study as st

PRESET = "wrangler-fig13"
SCATTER = ("scale", 0.9, 1.1)  # ±10 %, uniform
KEYS = [
    # belt membrane and bending stiffnesses
    "belt.a11", "belt.a22", "belt.a12", "belt.g12", "belt.b11", "belt.b22", "belt.b12", "belt.h12",
    "sidewall.radius",
    "belt.pressure",
]


def highest_peak(peaks, n, lo_hz, hi_hz):
    """The frequency [Hz] of the highest peak of order n in [lo_hz, hi_hz]."""
    p = peaks.where(n=n)
    p = p[(p.f_hz >= lo_hz) & (p.f_hz <= hi_hz)]
    if len(p) == 0:
        raise ValueError(f"no n = {n} peak between {lo_hz} and {hi_hz} Hz")
    return float(p.f_hz[np.argmax(p.height)])


def bounce_breathing(tyre):
    """(bounce, breathing) frequencies [Hz] of one tyre variant."""
    p = tyre.belt.peaks(n=[0, 1], fmax_hz=450.0, df_hz=2.0)
    return {"bounce_hz": highest_peak(p, 1, 0.0, 200.0), "breathing_hz": highest_peak(p, 0, 200.0, 450.0)}


def histograms(values, nominal, path, title):
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, axes = plt.subplots(1, 2, figsize=(10, 4))
    for ax, key, label in zip(axes, ["bounce_hz", "breathing_hz"], ["bounce (n = 1)", "breathing (n = 0)"]):
        v = values[key][np.isfinite(values[key])]
        ax.hist(v, bins=40, color="#4477aa", edgecolor="white")
        ax.axvline(nominal[key], color="#cc3311", lw=2, label=f"nominal {nominal[key]:.1f} Hz")
        ax.axvline(v.mean(), color="black", ls="--", lw=1, label=f"mean {v.mean():.1f} Hz, sd {v.std(ddof=1):.1f} Hz")
        ax.set_xlabel(f"{label} frequency [Hz]")
        ax.set_ylabel("variants")
        ax.legend(fontsize="small")
    fig.suptitle(title)
    fig.tight_layout()
    fig.savefig(path, dpi=120)
    plt.close(fig)


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--samples", type=int, default=2000)
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--workers", type=int, default=0, help="Dask LocalCluster workers (0: serial)")
    ap.add_argument("--scheduler", help="address of an existing Dask scheduler")
    ap.add_argument("--out", default="monte_carlo_belt.png")
    a = ap.parse_args()

    table = st.monte_carlo(PRESET, {k: SCATTER for k in KEYS}, samples=a.samples, seed=a.seed)
    nominal = bounce_breathing(tirevib.Tyre.preset(PRESET))
    t0 = time.perf_counter()
    if a.scheduler or a.workers:
        from dask.distributed import Client, LocalCluster

        if a.scheduler:
            client, cluster = Client(a.scheduler), None
        else:
            cluster = LocalCluster(n_workers=a.workers, threads_per_worker=1, processes=True, dashboard_address=None)
            client = Client(cluster)
        with client:
            values = st.run(bounce_breathing, table, client=client, on_error="nan")
        if cluster is not None:
            cluster.close()
        how = f"Dask ({a.scheduler or f'{a.workers} local workers'})"
    else:
        values = st.run(bounce_breathing, table, on_error="nan")
        how = "serial"
    dt = time.perf_counter() - t0

    print(f"{len(table)} variants of {PRESET} ({', '.join(KEYS)} each ±10 % uniform), {how}: {dt:.1f} s")
    for key in ["bounce_hz", "breathing_hz"]:
        v = values[key]
        ok = v[np.isfinite(v)]
        print(f"{key:13s} nominal {nominal[key]:8.2f}  mean {ok.mean():8.2f}  sd {ok.std(ddof=1):6.2f}  "
              f"5 % {np.percentile(ok, 5):8.2f}  95 % {np.percentile(ok, 95):8.2f}  failed {len(v) - len(ok)}")
    ok = np.isfinite(values["bounce_hz"]) & np.isfinite(values["breathing_hz"])
    print("correlation of each input with      bounce  breathing")
    for k in KEYS:
        x = table.values[k][ok]
        c = [np.corrcoef(x, values[f][ok])[0, 1] for f in ["bounce_hz", "breathing_hz"]]
        print(f"  {k:32s} {c[0]:+7.2f} {c[1]:+10.2f}")
    histograms(values, nominal, a.out,
               f"{PRESET}: {len(table)} variants, belt stiffnesses, sidewall radius, pressure ±10 %")
    print(f"histogram: {a.out}")


if __name__ == "__main__":
    main()
