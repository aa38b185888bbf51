"""tirevib.plot draws Campbell diagrams, maps, Bode plots and impulse responses."""

import pytest

matplotlib = pytest.importorskip("matplotlib")
matplotlib.use("Agg")

import numpy as np  # noqa: E402

import tirevib  # noqa: E402
import tirevib.plot as tp  # noqa: E402


def test_campbell_diagrams(tmp_path):
    s = tirevib.Tyre.preset("shell-example").shell.campbell(speed_range=(0, 100, 5), n=[2, 3], fmax_hz=600.0)
    ax = tp.campbell(s)
    branches = len(set(s.branch))
    assert len(ax.lines) == branches > 0
    # Each line is one branch's (speed, f_hz) points.
    b0 = s.where(branch=0)
    assert np.array_equal(ax.lines[0].get_ydata(), b0.f_hz[np.argsort(b0.speed_rad_s, kind="stable")])
    ax.figure.savefig(tmp_path / "shell.png")
    r = tirevib.Tyre.preset("ring-wrangler").ring.modes(speeds_rad_s=np.linspace(0, 100, 11), n=[2, 3],
                                                         model="inextensible")
    ax = r.plot(frame="fixed")
    assert len(ax.lines) == 4
    rc = tirevib.Tyre.preset("input-i").rolling.campbell(speed_range=(0, 200, 21), fmax_hz=120.0)
    assert len(tp.campbell(rc).lines) == len(set(rc.branch))
    assert (tmp_path / "shell.png").stat().st_size > 1000


def test_map_bode_impulse(tmp_path):
    t = tirevib.Tyre.preset("wrangler-fig13")
    m = t.belt.map(nmax=10, fmax_hz=200.0, df_hz=2.0)
    ax = m.plot()
    assert ax.collections and ax.collections[0].get_array().size == m.mobility.size
    y = t.belt.mobility(theta_deg=[0, 90], nmax=10, fmax_hz=200.0, df_hz=2.0)
    mag, ph = tp.bode(y)
    assert len(mag.lines) == len(ph.lines) == 2
    assert np.allclose(mag.lines[0].get_ydata(), 20 * np.log10(np.abs(y.mobility[0])))
    i = t.belt.impulse(theta_deg=[0], nmax=10, fmax_hz=200.0, df_hz=2.0)
    assert len(i.plot().lines) == 1
    mag.figure.savefig(tmp_path / "bode.png")
