"""tirevib: analytical tyre vibration models from Python.

The same library as the ``tirevib`` command line (Rust), with numpy results::

    import tirevib
    t = tirevib.Tyre.preset("shell-example")
    m = t.shell.modes(speed_rad_s=100.0, n=range(0, 17), fmax_hz=1500.0)
    m.f_hz, m.n, m.m, m.parity, m.direction, m.f_fixed_hz

Models (each a property of a ``Tyre``): ``t.ring`` (Tielking 1965), ``t.shell`` (free-edge
rotating shell), ``t.belt`` (belt + membrane sidewalls), ``t.rolling`` (loaded rolling tyre with
a contact patch). Every method mirrors a command (``t.ring.modes`` is ``tirevib ring modes``)
and its keyword arguments and result fields carry the command line's JSON names.

Conventions: SI units, frequencies in Hz (``*_hz``), speeds in rad/s (``*_rad_s``), time
e^{+iωt}, mobility = iω × receptance, forward/backward relative to the spin.

Invalid values raise ``ValueError`` with the command line's message (field, value, allowed
range); a numerical failure raises ``tirevib.NumericalError``. Long computations release the
GIL and stop on Ctrl-C (``KeyboardInterrupt``).

Submodules: ``tirevib.study`` (parameter grids, Monte Carlo, serial / process pool / Dask
runs), ``tirevib.plot`` (Campbell diagrams, maps, Bode plots; needs matplotlib).
"""

from ._native import (
    Belt,
    NumericalError,
    Ring,
    Rolling,
    Shell,
    Tyre,
    preset_toml,
    presets,
    report,
    version,
)
from ._table import Result, Table

__version__ = version()

__all__ = [
    "Tyre",
    "Ring",
    "Shell",
    "Belt",
    "Rolling",
    "Table",
    "Result",
    "NumericalError",
    "presets",
    "preset_toml",
    "report",
    "version",
    "__version__",
]
