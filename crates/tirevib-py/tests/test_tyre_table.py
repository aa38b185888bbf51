"""Tyre construction, tables and results."""

import pickle
import sys

import numpy as np
import pytest

import tirevib


def test_tyre_constructors_round_trip(tmp_path):
    t = tirevib.Tyre.preset("wrangler-fig13")
    assert t.sections == ["belt", "sidewall"] and t.origin == "preset wrangler-fig13"
    d = t.to_dict()
    assert d["belt"]["a22"] == 20e6
    assert tirevib.Tyre.from_dict(d) == t
    p = tmp_path / "t.toml"
    p.write_text(t.to_toml())
    u = tirevib.Tyre.from_toml(p)
    assert u == t and u.origin == str(p)
    v = t.with_values({"sidewall.radius": 0.1, "belt.a22": 22e6, "name": "changed"})
    assert v.get("sidewall.radius") == 0.1 and v.get("belt.a22") == 22e6 and v.name == "changed"
    assert t.get("belt.a22") == 20e6  # the original is unchanged
    assert pickle.loads(pickle.dumps(v)) == v


def test_shell_modes_table_columns():
    t = tirevib.Tyre.preset("shell-example")
    m = t.shell.modes(speed_rad_s=100.0, n=range(0, 17), fmax_hz=1500.0, edge_conditions="paper")
    for name, kind in [("f_hz", "f"), ("n", "i"), ("m", "i"), ("parity", "U"), ("direction", "U"),
                       ("f_fixed_hz", "f")]:
        col = getattr(m, name)
        assert isinstance(col, np.ndarray) and col.dtype.kind == kind and len(col) == len(m)
    assert set(m.direction) == {"forward", "backward", "standing"}
    rows = m.to_dicts()
    assert rows[5] == m[5] and set(rows[5]) == set(m.columns)
    assert m.meta == {"tyre": t.name, "edge_conditions": "paper", "fmax_hz": 1500.0, "warnings": []}
    fwd = m.where(direction="forward", n=9)
    assert len(fwd) > 0 and set(fwd.n) == {9}
    assert pickle.loads(pickle.dumps(m)).to_json() == m.to_json()
    # Love n = 9 at rest: 455.16 Hz (Table 2 / Fig. 3 of the shell paper).
    rest = t.shell.modes(n=[9], fmax_hz=500.0).where(m=0)
    assert abs(rest.f_hz[0] - 455.16) < 0.01


def test_to_pandas():
    pytest.importorskip("pandas")
    m = tirevib.Tyre.preset("shell-example").shell.modes(speed_rad_s=100.0, n=range(0, 17))
    df = m.to_pandas()
    assert list(df.columns) == list(m.columns) and len(df) == len(m)
    assert df["f_hz"].tolist() == m.f_hz.tolist() and df.attrs["tyre"] == m.meta["tyre"]


def test_pandas_is_optional(monkeypatch):
    """Without pandas everything but to_pandas() works, and that says what to install."""
    monkeypatch.setitem(sys.modules, "pandas", None)
    m = tirevib.Tyre.preset("ring-wrangler").ring.modes(n=[2])
    assert len(m.to_dicts()) == len(m) > 0
    with pytest.raises(ImportError, match="pip install pandas"):
        m.to_pandas()


def test_ring_same_table_type_and_empty_tables():
    t = tirevib.Tyre.preset("ring-wrangler")
    r = t.ring.modes(speeds_rad_s=[0, 50], n=range(2, 9), model="both")
    assert isinstance(r, tirevib.Table) and len(r) == 2 * 7 * 6
    c = t.ring.critical_speeds(n=[1])
    assert len(c) == 0 and list(c.columns) == ["n", "instability_rad_s", "standing_wave_rad_s",
                                               "standing_wave_kmh", "f0_hz", "note"]


def test_belt_map_and_mobility_shapes():
    t = tirevib.Tyre.preset("wrangler-fig13")
    b = t.belt.map(nmax=36, fmax_hz=1000.0, df_hz=1.0, speed_rad_s=0.0, force="radial", response="radial",
                   force_at_m=0.0, response_at_m=0.0)
    assert b.mobility.dtype == np.complex128 and b.mobility.shape == (len(b.n), len(b.f_hz)) == (37, 1000)
    assert list(b.n) == list(range(37)) and b.f_hz[0] == 1.0 and b.f_hz[-1] == 1000.0
    m = t.belt.mobility(theta_deg=[0, 45, 90, 180], nmax=36, fmax_hz=1000.0, df_hz=1.0)
    assert m.mobility.shape == (4, 1000) and m.mobility.dtype == np.complex128
    # θ synthesis = inverse DFT over n of the map (at rest ĝ(−n) = ĝ(n)).
    k = 86
    n = b.n
    y0 = (b.mobility[0, k] + 2 * b.mobility[1:, k].sum()) / (2 * np.pi)
    assert abs(m.mobility[0, k] - y0) <= 1e-12 * abs(y0)
    y90 = (b.mobility[0, k] + 2 * (b.mobility[1:, k] * np.cos(n[1:] * np.pi / 2)).sum()) / (2 * np.pi)
    assert abs(m.mobility[2, k] - y90) <= 1e-9 * abs(y0)
    cf = t.belt.closed_form()
    assert cf.value_of("breathing_eq93", "unit") == "Hz"


def test_rolling_special_point_is_the_paper_value():
    s = tirevib.Tyre.preset("input-i").rolling.special_point()
    # Input I: 92.019909 Hz, 152.55167 rad/s, 174.03705 km/h (rolling paper).
    assert abs(s["f_hz"] - 92.019909) < 1e-6 and abs(s["speed_rad_s"] - 152.55167) < 1e-5
    assert abs(s["speed_kmh"] - 174.03705) < 1e-5
