"""Every model of every preset: the Python result equals the CLI's JSON (same field names,
numbers to 1e-12 relative)."""

import math

import numpy as np
import pytest

import tirevib
from conftest import assert_same, cli_json, cli_json_warned

PRESETS = tirevib.presets()


def sections(name):
    return tirevib.Tyre.preset(name).sections


def with_section(section):
    return [p for p in PRESETS if section in sections(p)]


def test_presets_list_and_toml():
    assert PRESETS == sorted(PRESETS) and "ring-wrangler" in PRESETS
    import subprocess
    from conftest import cli_path

    for name in PRESETS:
        shown = subprocess.run([str(cli_path()), "presets", "--show", name], capture_output=True, text=True)
        assert shown.returncode == 0
        assert tirevib.preset_toml(name) == shown.stdout
        # The preset read back from its own TOML is the same tyre.
        t = tirevib.Tyre.preset(name)
        assert tirevib.Tyre.from_toml_text(t.to_toml()) == t


@pytest.mark.parametrize("preset", with_section("ring"))
def test_ring(preset):
    t = tirevib.Tyre.preset(preset)
    py = t.ring.modes(speeds_rad_s=[0, 50, 100], n=range(2, 9), model="both").to_json()
    assert_same(py, cli_json_warned("ring", "modes", "--preset", preset, "--speeds", "0,50,100", "--n", "2..8"))
    py = t.ring.modes(speeds_rad_s=[-30.0], n=[1, 3], model="extensible").to_json()
    assert_same(py, cli_json_warned("ring", "modes", "--preset", preset, "--speeds=-30", "--n", "1,3", "--model", "extensible"))
    assert_same(t.ring.critical_speeds(n=range(1, 9)).to_json(),
                cli_json_warned("ring", "critical-speeds", "--preset", preset, "--n", "1..8"))
    py = t.ring.modes(speeds_rad_s=[0, 80], n=range(2, 5), spin_tension=True).to_json()
    assert_same(py, cli_json_warned("ring", "modes", "--preset", preset, "--speeds", "0,80", "--n", "2..4", "--spin-tension"))
    assert_same(t.ring.critical_speeds(n=range(2, 6), spin_tension=True).to_json(),
                cli_json_warned("ring", "critical-speeds", "--preset", preset, "--n", "2..5", "--spin-tension"))
    assert_same(t.ring.shape(n=3, speed_rad_s=20.0, time_s=0.01, points=37).to_json(),
                cli_json("ring", "shape", "--preset", preset, "--n", "3", "--speed", "20", "--time", "0.01",
                         "--points", "37"))


@pytest.mark.parametrize("preset", with_section("shell"))
def test_shell(preset):
    t = tirevib.Tyre.preset(preset)
    py = t.shell.modes(speed_rad_s=[0.0, 100.0], n=range(0, 17), fmax_hz=1500.0).to_json()
    assert_same(py, cli_json_warned("shell", "modes", "--preset", preset, "--speeds", "0,100", "--n", "0..16",
                             "--fmax", "1500"))
    py = t.shell.modes(speed_rad_s=[0.0, 100.0], n=range(0, 6), fmax_hz=600.0, theory="sanders").to_json()
    assert py["theory"] == "sanders"
    # Sanders: the n = 1 rigid translation at Ω = 100 rad/s is a double mode at Ω/2π in the
    # rotating frame (a two-dimensional null space), which the CLI flags.
    assert_same(py, cli_json_warned("shell", "modes", "--preset", preset, "--speeds", "0,100", "--n", "0..5",
                                              "--fmax", "600", "--theory", "sanders",
                                              expected=[("ill-conditioned", 1, 100.0 / (2 * np.pi))]))
    assert_same(t.shell.shape(n=2, m=0, points=21, theory="sanders").to_json(),
                cli_json_warned("shell", "shape", "--preset", preset, "--n", "2", "--m", "0", "--points", "21",
                         "--theory", "sanders"))
    py = t.shell.modes(speed_rad_s=50.0, n=range(0, 5), fmax_hz=900.0, verify=True).to_json()
    assert_same(py, cli_json_warned("shell", "modes", "--preset", preset, "--speeds", "50", "--n", "0..4",
                             "--fmax", "900", "--verify"))
    py = t.shell.campbell(speed_range=(0, 100, 6), n=range(2, 5), fmax_hz=800.0).to_json()
    assert_same(py, cli_json_warned("shell", "campbell", "--preset", preset, "--speed-range", "0:100:6", "--n", "2..4",
                             "--fmax", "800"))
    py = t.shell.shape(n=9, m=0, speed_rad_s=30.0, direction="forward", points=21).to_json()
    assert_same(py, cli_json_warned("shell", "shape", "--preset", preset, "--n", "9", "--m", "0", "--speed", "30",
                             "--direction", "forward", "--points", "21"))
    py = t.shell.shape(n=4, m=-1, field=True, points=5, phi_points=7, time_s=0.001).to_json()
    assert_same(py, cli_json_warned("shell", "shape", "--preset", preset, "--n", "4", "--m=-1", "--field", "--points", "5",
                             "--phi-points", "7", "--time", "0.001"))


BELT_ARGS = dict(nmax=8, fmax_hz=300.0, df_hz=2.0)
BELT_CLI = ["--nmax", "8", "--fmax", "300", "--df", "2"]


@pytest.mark.parametrize("preset", with_section("belt"))
def test_belt(preset):
    t = tirevib.Tyre.preset(preset)
    assert_same(t.belt.map(**BELT_ARGS).to_json(), cli_json_warned("belt", "map", "--preset", preset, *BELT_CLI))
    py = t.belt.map(speed_rad_s=40.0, force="circumferential", response="axial", force_at_m=0.02,
                    response_at_m=-0.03, **BELT_ARGS).to_json()
    assert_same(py, cli_json_warned("belt", "map", "--preset", preset, *BELT_CLI, "--speed", "40", "--force",
                             "circumferential", "--response", "axial", "--force-at", "0.02", "--response-at=-0.03"))
    py = t.belt.mobility(theta_deg=[0, 45, 90, 180], **BELT_ARGS).to_json()
    assert_same(py, cli_json_warned("belt", "mobility", "--preset", preset, *BELT_CLI, "--theta", "0,45,90,180"))
    py = t.belt.peaks(n=[0, 1, 2], **BELT_ARGS).to_json()
    assert_same(py, cli_json_warned("belt", "peaks", "--preset", preset, *BELT_CLI, "--n", "0..2"))
    py = t.belt.impulse(theta_deg=[0, 90], **BELT_ARGS).to_json()
    assert_same(py, cli_json_warned("belt", "impulse", "--preset", preset, *BELT_CLI, "--theta", "0,90"))
    assert_same(t.belt.closed_form().to_json(), cli_json_warned("belt", "closed-form", "--preset", preset))
    py = t.belt.closed_form(phi_s_deg=33.0, rotation_frequency_hz=53.5, arc_length_m=0.11,
                            bandwidth_hz=(53.5, 2.1), breathing_frequency_hz=376.0, bending_n=[9, 12]).to_json()
    assert_same(py, cli_json_warned("belt", "closed-form", "--preset", preset, "--phi-s", "33", "--rotation-frequency",
                             "53.5", "--arc-length", "0.11", "--bandwidth", "53.5,2.1", "--breathing-frequency",
                             "376", "--bending-n", "9,12"))


def test_flagged_results_carry_the_cli_warnings(tmp_path):
    """Results the diagnostics flag: the Python meta["warnings"] is the CLI JSON's, and the
    rolling shape's warning is also a Python warning (the CLI's stderr line)."""
    t = tirevib.Tyre.preset("input-i")
    with pytest.warns(UserWarning, match="50 Hz is not a natural frequency at 100 rad/s"):
        py = t.rolling.shape(speed_rad_s=100.0, f_hz=50.0, points=7).to_json()
    cli = cli_json_warned("rolling", "shape", "--preset", "input-i", "--speed", "100", "--f", "50", "--points", "7",
                          expected=[("residual", None, 50.0)])
    assert_same(py, cli)
    # The special point of a contact angle 1e-3 short of 2 pi: f1(x) of Eq (3.14) cancels.
    near = tirevib.Tyre.preset("input-i").with_values({"rolling.contact_angle": 2 * math.pi - 1e-3})
    path = tmp_path / "near.toml"
    path.write_text(near.to_toml())
    py = near.rolling.special_point()
    cli = cli_json_warned("rolling", "special-point", "--tire", str(path),
                          expected=[("cancellation", None, py["f_hz"])])
    assert "Eq (3.14)" in py["warnings"][0]["message"]
    assert_same(py, cli)
    t = tirevib.Tyre.preset("wrangler-fig13")
    py = t.belt.closed_form(phi_s_deg=0.001).to_json()
    cli = cli_json("belt", "closed-form", "--preset", "wrangler-fig13", "--phi-s", "0.001")
    assert [w["kind"] for w in cli["warnings"]] == ["cancellation", "cancellation"], cli["warnings"]
    assert_same(py, cli)


AUTO_ARGS = dict(fmax_hz=300.0, df_hz=3.0, theta_deg=[0, 90])
AUTO_CLI = ["--fmax", "300", "--df", "3", "--theta", "0,90"]


def cli_notes(*args):
    """The `note: ` lines `tirevib ARGS --format json` prints on stderr, with the options
    under their Python keyword names (`--nmax-cap` → `nmax_cap`)."""
    import subprocess
    from conftest import cli_path

    out = subprocess.run([str(cli_path()), *args, "--format", "json"], capture_output=True, text=True, timeout=300)
    assert out.returncode == 0, out.stderr
    notes = [line.removeprefix("note: ") for line in out.stderr.splitlines() if line.startswith("note: ")]
    return [n.replace("--nmax-cap", "nmax_cap").replace("--nmax-tolerance", "nmax_tolerance").replace("--nmax", "nmax")
            for n in notes]


@pytest.mark.parametrize("preset", with_section("belt"))
@pytest.mark.parametrize("steer", [{}, {"nmax_tolerance": 0.004, "nmax_cap": 1000},
                                   {"nmax_tolerance": 1e-6, "nmax_cap": 100}], ids=["default", "tight", "capped"])
def test_belt_mobility_automatic_n(preset, steer):
    """nmax=None is `tirevib belt mobility` without --nmax: the same N, the same selection
    fields (nmax_tolerance, nmax_cap, nmax_converged, nmax_tried) and numbers, and the CLI's
    notes as warnings."""
    t = tirevib.Tyre.preset(preset)
    cli_steer = [a for k, v in steer.items() for a in ("--" + k.replace("_", "-"), repr(v))]
    with pytest.warns(UserWarning) as caught:
        py = t.belt.mobility(**AUTO_ARGS, **steer).to_json()
    cli = cli_json_warned("belt", "mobility", "--preset", preset, *AUTO_CLI, *cli_steer)
    assert cli["nmax_selection"] == "auto" and py["nmax_selection"] == "auto"
    assert_same(py, cli)
    assert [str(w.message) for w in caught] == cli_notes("belt", "mobility", "--preset", preset, *AUTO_CLI, *cli_steer)
    assert py["nmax_tolerance"] == steer.get("nmax_tolerance", 0.01)
    assert py["nmax_cap"] == steer.get("nmax_cap", 576)
    assert py["nmax_converged"] == (steer.get("nmax_cap") != 100)


def test_belt_mobility_automatic_n_is_the_given_n_once_chosen():
    """The automatic result equals the result with its N given (the CLI's `--nmax N`), apart
    from how N was chosen."""
    t = tirevib.Tyre.preset("wrangler-fig13")
    with pytest.warns(UserWarning, match="chosen automatically"):
        auto = t.belt.mobility(**AUTO_ARGS)
    assert auto.nmax > 36 and auto.nmax_tried[0][0] == 36 and auto.nmax_tried[-1][0] == auto.nmax
    given = t.belt.mobility(nmax=auto.nmax, **AUTO_ARGS)
    assert given.nmax_selection == "given" and not hasattr(given, "nmax_tried")
    assert np.array_equal(auto.mobility, given.mobility)
    assert auto.truncation == given.truncation


def test_belt_mobility_uff58_automatic_n(tmp_path):
    import subprocess
    from conftest import cli_path

    t = tirevib.Tyre.preset("wrangler-fig13")
    with pytest.warns(UserWarning, match="chosen automatically"):
        t.belt.mobility_uff58(tmp_path / "py.uff", **AUTO_ARGS)
    out = subprocess.run([str(cli_path()), "belt", "mobility", "--preset", "wrangler-fig13", *AUTO_CLI,
                          "--format", "uff58"], capture_output=True, text=True)
    assert out.returncode == 0, out.stderr
    py_lines = (tmp_path / "py.uff").read_text().splitlines()
    cli_lines = out.stdout.splitlines()
    assert len(py_lines) == len(cli_lines) > 20
    diff = [i for i, (a, b) in enumerate(zip(py_lines, cli_lines)) if a != b]
    assert all(py_lines[i].strip().count(":") == 2 for i in diff), [py_lines[i] for i in diff]


def test_belt_mobility_uff58(tmp_path):
    import subprocess
    from conftest import cli_path

    t = tirevib.Tyre.preset("wrangler-fig13")
    t.belt.mobility_uff58(tmp_path / "py.uff", theta_deg=[0, 90], **BELT_ARGS)
    out = subprocess.run([str(cli_path()), "belt", "mobility", "--preset", "wrangler-fig13", *BELT_CLI,
                          "--theta", "0,90", "--format", "uff58"], capture_output=True, text=True)
    py_lines = (tmp_path / "py.uff").read_text().splitlines()
    cli_lines = out.stdout.splitlines()
    assert len(py_lines) == len(cli_lines) > 20
    # Identical except the creation date line of each dataset.
    diff = [i for i, (a, b) in enumerate(zip(py_lines, cli_lines)) if a != b]
    assert all(py_lines[i].strip().count(":") == 2 for i in diff), [py_lines[i] for i in diff]


@pytest.mark.parametrize("preset", with_section("rolling"))
def test_rolling(preset, tmp_path):
    t = tirevib.Tyre.preset(preset)
    py = t.rolling.modes(speeds_rad_s=[0, 152.55], fmax_hz=200.0).to_json()
    assert_same(py, cli_json_warned("rolling", "modes", "--preset", preset, "--speeds", "0,152.55", "--fmax", "200"))
    py = t.rolling.modes(speeds_kmh=[50, 120], fmax_hz=150.0, which="unloaded").to_json()
    assert_same(py, cli_json_warned("rolling", "modes", "--preset", preset, "--speeds-kmh", "50,120", "--fmax", "150",
                             "--which", "unloaded"))
    assert_same(t.rolling.special_point(), cli_json_warned("rolling", "special-point", "--preset", preset))
    assert_same(t.rolling.discriminant(speed_rad_s=150.0, fmax_hz=200.0),
                cli_json_warned("rolling", "discriminant", "--preset", preset, "--speed", "150", "--fmax", "200"))
    assert_same(t.rolling.campbell(speed_range=(0, 200, 41), fmax_hz=150.0).to_json(),
                cli_json_warned("rolling", "campbell", "--preset", preset, "--speed-range", "0:200:41", "--fmax", "150"))
    f = float(t.rolling.modes(speeds_rad_s=[100.0], which="loaded").f_hz[0])
    assert_same(t.rolling.shape(speed_rad_s=100.0, f_hz=f, points=19).to_json(),
                cli_json_warned("rolling", "shape", "--preset", preset, "--speed", "100", "--f", repr(f), "--points", "19"))
    unloaded = t.rolling.modes(speeds_rad_s=[0.0], which="unloaded")
    unloaded = unloaded[np.unique(unloaded.n, return_index=True)[1]]
    assert len(unloaded) >= 3
    csv = tmp_path / "f.csv"
    csv.write_text("n,f_hz\n" + "".join(f"{int(n)},{float(fr)!r}\n" for n, fr in zip(unloaded.n, unloaded.f_hz)))
    py = t.rolling.identify(str(csv))
    py["residuals"] = py["residuals"].to_dicts()
    cli = cli_json_warned("rolling", "identify", "--preset", preset, "--frequencies", str(csv))
    assert_same(py, cli)
    py2 = t.rolling.identify({"n": unloaded.n.astype(int), "f_hz": unloaded.f_hz})
    py2["residuals"] = py2["residuals"].to_dicts()
    assert_same(py2, cli)
