"""Functions evaluated by the study tests (importable by worker processes)."""


def bounce_breathing(tyre):
    """Belt bounce (highest n = 1 radial peak below 200 Hz) and breathing (highest n = 0 radial
    peak in 200..450 Hz) [Hz]."""
    p = tyre.belt.peaks(n=[0, 1], nmax=1, fmax_hz=450.0, df_hz=3.0)
    one, zero = p.where(n=1), p.where(n=0)
    one, zero = one[one.f_hz < 200.0], zero[zero.f_hz > 200.0]
    return [float(one.f_hz[one.height.argmax()]), float(zero.f_hz[zero.height.argmax()])]


def ring_n2(tyre):
    """The inextensible ring's n = 2 frequency at rest [Hz]."""
    return float(tyre.ring.modes(speeds_rad_s=[0.0], n=[2], model="inextensible").f_rotating_hz[0])
