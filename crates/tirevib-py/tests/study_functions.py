"""Functions evaluated by the study tests (importable by worker processes)."""


def bounce_breathing(tyre):
    """Belt bounce (first n = 1 radial peak) and breathing (first n = 0 radial peak) [Hz]."""
    p = tyre.belt.peaks(n=[0, 1], nmax=1, fmax_hz=450.0, df_hz=3.0)
    return [float(p.where(n=1).f_hz[0]), float(p.where(n=0).f_hz[0])]


def ring_n2(tyre):
    """The inextensible ring's n = 2 frequency at rest [Hz]."""
    return float(tyre.ring.modes(speeds_rad_s=[0.0], n=[2], model="inextensible").f_rotating_hz[0])
