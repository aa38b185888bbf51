"""Plots of tirevib results with matplotlib (an optional dependency: ``pip install matplotlib``).

* ``campbell(table)``: frequency against speed, one line per branch — for
  ``t.shell.campbell(...)``, ``t.rolling.campbell(...)`` and ``t.ring.modes(...)`` over speeds;
* ``wavenumber_map(result)``: the belt's frequency–wavenumber map ``t.belt.map(...)`` as
  20 log10 |mobility| in dB re 1 m/s/N;
* ``bode(result)``: magnitude and phase of ``t.belt.mobility(...)`` per angle θ;
* ``impulse(result)``: ``t.belt.impulse(...)`` velocity against time.

Each returns the matplotlib ``Axes`` (``bode``: a pair) and draws into ``ax`` when given.
Results plot themselves too: ``table.plot()`` / ``result.plot()`` pick the right one.
"""

from __future__ import annotations

from typing import Any, Optional, Sequence

import numpy as np

__all__ = ["campbell", "wavenumber_map", "bode", "impulse", "plot"]


def _plt():
    try:
        import matplotlib.pyplot as plt
    except ImportError as e:  # pragma: no cover - depends on the environment
        raise ImportError("tirevib.plot needs matplotlib: pip install matplotlib") from e
    return plt


def _axes(ax):
    if ax is not None:
        return ax
    _, ax = _plt().subplots()
    return ax


def _branch_columns(table) -> Sequence[str]:
    cols = table.columns
    if "branch" in cols and table.table_key in ("branches", "campbell"):
        return ["branch"]
    # Ring modes: one line per (model, branch, n, direction).
    return [c for c in ("model", "branch", "n", "direction", "parity", "m", "loaded") if c in cols]


def campbell(table, ax=None, frame: str = "rotating", label: bool = True, **line_kw: Any):
    """Campbell diagram: f against Ω for each branch of ``table``.

    ``frame="rotating"`` plots ``f_hz`` (ring: ``f_rotating_hz``), ``"fixed"`` plots
    ``f_fixed_hz`` where the table has it. Branch labels go in the legend when there are at
    most 12 branches.
    """
    ax = _axes(ax)
    cols = table.columns
    if frame == "fixed":
        ycol = "f_fixed_hz"
    elif frame == "rotating":
        ycol = "f_hz" if "f_hz" in cols else "f_rotating_hz"
    else:
        raise ValueError(f"frame = {frame!r} is invalid: expected 'rotating' or 'fixed'")
    if ycol not in cols:
        raise ValueError(f"this table has no {ycol} column")
    keys = _branch_columns(table)
    groups = {}
    for i in range(len(table)):
        k = tuple(table.columns[c][i] for c in keys)
        groups.setdefault(k, []).append(i)
    for k, idx in groups.items():
        idx = np.asarray(idx)
        x = np.asarray(cols["speed_rad_s"])[idx]
        y = np.asarray(cols[ycol])[idx]
        order = np.argsort(x, kind="stable")
        name = " ".join(f"{c}={v}" for c, v in zip(keys, k))
        ax.plot(x[order], y[order], label=name if label else None, **line_kw)
    ax.set_xlabel("speed Ω [rad/s]")
    ax.set_ylabel(f"{'fixed-frame' if frame == 'fixed' else 'rotating-frame'} frequency [Hz]")
    ax.set_title(f"Campbell diagram — {table.meta.get('tyre', '')}")
    if label and 0 < len(groups) <= 12:
        ax.legend(fontsize="small")
    ax.grid(True, alpha=0.3)
    return ax


def wavenumber_map(result, ax=None, cmap: str = "viridis", db_range: float = 80.0):
    """The belt's frequency–wavenumber map (``t.belt.map(...)``): 20 log10 |mobility| [dB re
    1 m/s/N] over f (x) and n (y), the top ``db_range`` dB shown."""
    ax = _axes(ax)
    mag = 20 * np.log10(np.maximum(np.abs(result.mobility), 1e-300))
    top = float(mag.max())
    mesh = ax.pcolormesh(result.f_hz, result.n, mag, shading="nearest", cmap=cmap, vmin=top - db_range, vmax=top)
    ax.figure.colorbar(mesh, ax=ax, label="|mobility| [dB re 1 m/s/N]")
    ax.set_xlabel("frequency [Hz]")
    ax.set_ylabel("circumferential order n")
    ax.set_title(f"{result.response} response to a {result.force} force — {result.tyre}")
    return ax


def bode(result, axes: Optional[Sequence[Any]] = None, which: Optional[Sequence[int]] = None):
    """Bode plot of transfer mobilities (``t.belt.mobility(...)``): |Y| in dB re 1 m/s/N and
    the phase in degrees against frequency, one line per angle θ (``which`` picks rows)."""
    if axes is None:
        _, axes = _plt().subplots(2, 1, sharex=True)
    mag_ax, ph_ax = axes
    rows = range(len(result.theta_deg)) if which is None else which
    for j in rows:
        y = result.mobility[j]
        lab = f"θ = {result.theta_deg[j]:g}°"
        mag_ax.plot(result.f_hz, 20 * np.log10(np.maximum(np.abs(y), 1e-300)), label=lab)
        ph_ax.plot(result.f_hz, np.degrees(np.angle(y)), label=lab)
    mag_ax.set_ylabel("|mobility| [dB re 1 m/s/N]")
    ph_ax.set_ylabel("phase [deg]")
    ph_ax.set_xlabel("frequency [Hz]")
    mag_ax.set_title(f"{result.response}/{result.force} mobility — {result.tyre}")
    mag_ax.legend(fontsize="small")
    for a in axes:
        a.grid(True, alpha=0.3)
    return mag_ax, ph_ax


def impulse(result, ax=None):
    """Velocity impulse responses (``t.belt.impulse(...)``) against time, one line per θ."""
    ax = _axes(ax)
    for j, th in enumerate(result.theta_deg):
        ax.plot(result.t_s, result.velocity[j], label=f"θ = {th:g}°")
    ax.set_xlabel("time [s]")
    ax.set_ylabel("velocity [m/s per N s]")
    ax.set_title(f"impulse response — {result.tyre}")
    ax.legend(fontsize="small")
    ax.grid(True, alpha=0.3)
    return ax


def plot(obj, **kw: Any):
    """The natural plot of a result: a Campbell diagram for tables over speeds, the map, the
    Bode plot or the impulse response for belt results."""
    from ._table import Result, Table

    if isinstance(obj, Table):
        return campbell(obj, **kw)
    if isinstance(obj, Result):
        if "velocity" in obj:
            return impulse(obj, **kw)
        if "theta_deg" in obj:
            return bode(obj, **kw)
        if "n" in obj and "mobility" in obj:
            return wavenumber_map(obj, **kw)
    raise TypeError(f"no plot for {type(obj).__name__}")
