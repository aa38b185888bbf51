"""Invalid keyword values raise ValueError with the CLI's message, naming the field, the value
and the allowed range."""

import pytest

import tirevib

RING = tirevib.Tyre.preset("ring-wrangler")
SHELL = tirevib.Tyre.preset("shell-example")
BELT = tirevib.Tyre.preset("wrangler-fig13")
ROLL = tirevib.Tyre.preset("input-i")

CASES = [
    (lambda: RING.ring.modes(speeds_rad_s=[0, 2e5]), "speeds_rad_s", "200000", "[-100000, 100000] rad/s"),
    (lambda: RING.ring.modes(n=[0]), "n", "0", "[1, 10000]"),
    (lambda: RING.ring.modes(model="stiff"), "model", "stiff", "inextensible, extensible, both"),
    (lambda: RING.ring.modes(speeds_rad_s=[float("nan")]), "speeds_rad_s", "NaN", "finite"),
    (lambda: RING.ring.modes(speeds_rad_s=[]), "speeds_rad_s", "[]", "empty"),
    (lambda: RING.ring.modes(n="2..8"), "n", "'2..8'", "integers"),
    (lambda: RING.ring.shape(points=1), "points", "1", "[2, 1000000]"),
    (lambda: RING.ring.shape(time_s=1e7), "time_s", "1e7", "[-1e6, 1e6] s"),
    # Negative integers are bad values (ValueError naming the field), not an OverflowError.
    (lambda: RING.ring.shape(points=-1), "points", "-1", "[2, 1000000]"),
    (lambda: RING.ring.shape(n=0), "n", "0", "[1, 10000]"),
    (lambda: RING.ring.shape(n=-2), "n", "-2", "[1, 10000]"),
    (lambda: SHELL.shell.shape(n=-1), "n", "-1", "[0, 200]"),
    (lambda: SHELL.shell.shape(m=-3), "m", "-3", "[-1, "),
    (lambda: SHELL.shell.shape(phi_points=-5, field=True), "phi_points", "-5", "[2, 10000]"),
    (lambda: BELT.belt.map(nmax=-1), "nmax", "-1", "[0, 2000]"),
    (lambda: BELT.belt.impulse(nmax=-1), "nmax", "-1", "[0, 2000]"),
    (lambda: ROLL.rolling.shape(speed_rad_s=0.0, f_hz=50.0, points=-3), "points", "-3", "[2, 1000000]"),
    (lambda: SHELL.shell.modes(fmax_hz=0.0), "fmax_hz", "0", "[0.001, 1e6] Hz"),
    (lambda: SHELL.shell.modes(n=[201]), "n", "201", "[0, 200]"),
    (lambda: SHELL.shell.modes(edge_conditions="clamped"), "edge_conditions", "clamped", "paper, natural"),
    (lambda: SHELL.shell.shape(direction="sideways"), "direction", "sideways", "forward, backward, standing"),
    (lambda: SHELL.shell.campbell(speed_range=(0, 100, 1)), "speed_range", "(0, 100, 1)", "[2, 1000000]"),
    (lambda: SHELL.shell.campbell(speeds_rad_s=[2e4]), "speeds_rad_s", "20000", "[-10000, 10000] rad/s"),
    (lambda: BELT.belt.map(nmax=5000), "nmax", "5000", "[0, 2000]"),
    (lambda: BELT.belt.map(df_hz=2000.0), "df_hz", "2000", "<= fmax_hz"),
    (lambda: BELT.belt.map(force="up"), "force", "up", "axial, circumferential, radial"),
    (lambda: BELT.belt.map(force_at_m=1.0), "force_at_m", "1", "belt.width"),
    (lambda: BELT.belt.mobility(theta_deg=[400]), "theta_deg", "400", "[-360, 360] deg"),
    # The automatic choice of N (nmax=None): its tolerance and cap, and not with a given nmax.
    (lambda: BELT.belt.mobility(nmax_tolerance=0.0), "nmax_tolerance", "0", "[1e-6, 1] (a fraction of the peak)"),
    (lambda: BELT.belt.mobility(nmax_tolerance=2.0), "nmax_tolerance", "2", "[1e-6, 1] (a fraction of the peak)"),
    (lambda: BELT.belt.mobility(nmax_tolerance=float("nan")), "nmax_tolerance", "NaN", "finite"),
    (lambda: BELT.belt.mobility(nmax_cap=20), "nmax_cap", "20", "[36, 2000]"),
    (lambda: BELT.belt.mobility(nmax_cap=5000), "nmax_cap", "5000", "[36, 2000]"),
    (lambda: BELT.belt.mobility_uff58("never.uff", nmax_cap=-1), "nmax_cap", "-1", "[36, 2000]"),
    (lambda: BELT.belt.mobility(nmax=10, nmax_cap=100), "nmax_cap", "100", "cannot be used with nmax = 10"),
    (lambda: BELT.belt.mobility_uff58("never.uff", nmax=10, nmax_tolerance=0.02), "nmax_tolerance", "0.02",
     "cannot be used with nmax = 10"),
    (lambda: BELT.belt.peaks(n=[3000]), "n", "3000", "[-2000, 2000]"),
    (lambda: BELT.belt.closed_form(phi_s_deg=95.0), "phi_s_deg", "95", "(0, 90) deg"),
    (lambda: BELT.belt.closed_form(breathing_frequency_hz=-1.0), "breathing_frequency_hz", "-1", "> 0 Hz"),
    (lambda: ROLL.rolling.modes(fmax_hz=6000.0), "fmax_hz", "6000", "(0, 5000] Hz"),
    (lambda: ROLL.rolling.modes(speeds_rad_s=[3000]), "speeds_rad_s", "3000", "[-2000, 2000] rad/s"),
    (lambda: ROLL.rolling.modes(which="some"), "which", "some", "loaded, unloaded, both"),
    (lambda: ROLL.rolling.discriminant(speed_rad_s=-5000.0), "speed_rad_s", "-5000", "[-2000, 2000] rad/s"),
    (lambda: ROLL.rolling.shape(speed_rad_s=0.0, f_hz=-3.0), "f_hz", "-3", "(0, 5000] Hz"),
    (lambda: ROLL.rolling.identify({"n": [2, 3, 4], "f_hz": [80.0, 90.0]}), "frequencies", "", "same length"),
    (lambda: ROLL.rolling.identify({"n": [2, 3, 4], "f_hz": [80.0, 90.0, 100.0]}, rho_r3=-1.0), "rho_r3", "-1", "> 0"),
]


@pytest.mark.parametrize("call,field,value,allowed", CASES, ids=[c[1] + "-" + str(i) for i, c in enumerate(CASES)])
def test_bad_keyword_raises_value_error(call, field, value, allowed):
    with pytest.raises(ValueError) as e:
        call()
    msg = str(e.value)
    assert msg.startswith(field + " ") or msg.startswith(field + "."), msg
    assert value in msg and allowed in msg, msg
    assert "\n" not in msg


def test_tyre_errors_name_the_field():
    with pytest.raises(ValueError, match=r"ring.youngs_modulus = -1 is out of range"):
        RING.with_values({"ring.youngs_modulus": -1.0})
    with pytest.raises(ValueError, match=r"unknown field `stiffness`"):
        RING.with_values({"ring.stiffness": 1.0})
    with pytest.raises(ValueError, match=r"unknown preset 'nope'; available: input-i"):
        tirevib.Tyre.preset("nope")
    with pytest.raises(ValueError, match=r"has no \[shell\] section"):
        RING.shell.modes()
    d = RING.to_dict()
    del d["ring"]["radius"]
    with pytest.raises(ValueError, match=r"^<dict>: .*missing field `radius`"):
        tirevib.Tyre.from_dict(d)
    with pytest.raises(OSError, match=r"cannot read tyre file /nonexistent.toml"):
        tirevib.Tyre.from_toml("/nonexistent.toml")


def test_numerical_error_is_its_own_class():
    assert issubclass(tirevib.NumericalError, RuntimeError)
    with pytest.raises(ValueError, match="no antisymmetric mode n = 9, m = 40"):
        SHELL.shell.shape(n=9, m=40)
