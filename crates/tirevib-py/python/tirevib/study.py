"""Parameter studies: tables of tyre variants (grids, Monte Carlo) and running a function over
them serially, on local processes or on a Dask cluster.

::

    import tirevib.study as st
    table = st.monte_carlo("ring-wrangler", {"ring.youngs_modulus": ("scale", 0.9, 1.1)},
                           samples=200, seed=1)
    values = st.run(fn, table)                      # fn(tyre: tirevib.Tyre) -> float or array
    values = st.run(fn, table, processes=2)         # local worker processes
    values = st.run(fn, table, client=dask_client)  # a dask.distributed cluster

Keys are tyre-file keys ``"section.key"`` (``"belt.a22"``, ``"sidewall.radius"``). Every variant
is validated like a tyre file. The variants are evaluated in chunks (one task per chunk, each
doing at least ``min_task_seconds`` of work by default) and the results come back in table
order, so all three ways give the same values. Dask is an optional dependency: the serial and
process paths never import it.
"""

from __future__ import annotations

import itertools
import math
import os
import time
from typing import Any, Callable, Dict, Iterator, List, Mapping, Optional, Sequence, Tuple, Union

import numpy as np

from ._native import Tyre

__all__ = ["ParameterTable", "grid", "monte_carlo", "run"]

TyreLike = Union[str, Tyre]


def _tyre(preset_or_tyre: TyreLike) -> Tyre:
    if isinstance(preset_or_tyre, Tyre):
        return preset_or_tyre
    if isinstance(preset_or_tyre, str):
        return Tyre.preset(preset_or_tyre)
    raise TypeError(f"expected a preset name or a tirevib.Tyre, not {type(preset_or_tyre).__name__}")


class ParameterTable:
    """Tyre variants: a base tyre and, per varied key, one value per variant.

    ``len(table)`` variants; ``table[i]`` is variant i as a ``Tyre``; ``table.values[key]`` the
    numpy array of a key's values; ``table.to_pandas(results)`` a DataFrame of the parameters
    (and results). Picklable, so it travels to worker processes.
    """

    def __init__(self, base: TyreLike, values: Mapping[str, Sequence[float]]):
        self.base = _tyre(base)
        self.values: Dict[str, np.ndarray] = {k: np.asarray(v, dtype=float) for k, v in values.items()}
        lengths = {len(v) for v in self.values.values()}
        if len(lengths) > 1:
            raise ValueError(f"every key needs the same number of values, got {sorted(lengths)}")
        self._len = lengths.pop() if lengths else 0
        # Check every key exists in the base tyre (a ValueError names a missing one).
        for k in self.values:
            self.base.get(k)

    @property
    def keys(self) -> List[str]:
        return list(self.values)

    def __len__(self) -> int:
        return self._len

    def row(self, i: int) -> Dict[str, float]:
        """Variant i as ``{key: value}``."""
        return {k: float(v[i]) for k, v in self.values.items()}

    def __getitem__(self, i: int) -> Tyre:
        if not -self._len <= i < self._len:
            raise IndexError(f"variant {i} of {self._len}")
        return self.base.with_values(self.row(i))

    def __iter__(self) -> Iterator[Tyre]:
        for i in range(self._len):
            yield self[i]

    def block(self, start: int, stop: int) -> np.ndarray:
        """The values of variants start..stop as a (stop - start, len(keys)) array."""
        if not self.values:
            return np.zeros((stop - start, 0))
        return np.column_stack([v[start:stop] for v in self.values.values()])

    def to_pandas(self, results: Any = None):
        """The parameters as a ``pandas.DataFrame`` (one column per key), with ``results``
        (an array from ``run``, or a dict of arrays) as further columns."""
        import pandas as pd

        df = pd.DataFrame(dict(self.values))
        if results is None:
            return df
        if isinstance(results, dict):
            for k, v in results.items():
                df[k] = np.asarray(v).tolist() if np.ndim(v) > 1 else v
        else:
            arr = np.asarray(results)
            if arr.ndim == 1:
                df["value"] = arr
            else:
                for j in range(arr.shape[1]):
                    df[f"value_{j}"] = arr[:, j]
        return df

    def __repr__(self) -> str:
        return f"<tirevib.study.ParameterTable {self._len} variants of {self.base.name!r}; keys {self.keys}>"


def grid(preset_or_tyre: TyreLike, axes: Mapping[str, Any]) -> ParameterTable:
    """Every combination of the given values (the first key varies slowest).

    Each axis is a sequence of values, or ``("scale", factors)`` to multiply the base tyre's
    value: ``st.grid("ring-wrangler", {"ring.pressure": [1.5e5, 2e5], "ring.youngs_modulus":
    ("scale", [0.9, 1.0, 1.1])})`` has 6 variants.
    """
    base = _tyre(preset_or_tyre)
    levels: List[np.ndarray] = []
    for key, axis in axes.items():
        if isinstance(axis, tuple) and len(axis) == 2 and axis[0] == "scale":
            levels.append(float(base.get(key)) * np.asarray(axis[1], dtype=float))
        elif isinstance(axis, str) or not hasattr(axis, "__iter__"):
            raise ValueError(f"{key}: expected a sequence of values or ('scale', factors), got {axis!r}")
        else:
            levels.append(np.asarray(list(axis), dtype=float))
        if levels[-1].ndim != 1 or len(levels[-1]) == 0:
            raise ValueError(f"{key}: expected a non-empty list of values")
    combos = list(itertools.product(*levels)) if levels else []
    values = {k: np.array([c[j] for c in combos], dtype=float) for j, k in enumerate(axes)}
    return ParameterTable(base, values)


def monte_carlo(
    preset_or_tyre: TyreLike,
    distributions: Mapping[str, Tuple[Any, ...]],
    samples: int,
    seed: Optional[int] = None,
) -> ParameterTable:
    """Random variants: per key a distribution

    * ``("scale", lo, hi)``: the base value times a factor uniform in [lo, hi]
      (``("scale", 0.9, 1.1)`` is ±10 % scatter);
    * ``("uniform", lo, hi)``: uniform in [lo, hi];
    * ``("normal", mean, sd)``: normal.

    Keys are drawn in the given order from ``numpy.random.default_rng(seed)``, so a seed gives
    the same table every time.
    """
    if not isinstance(samples, (int, np.integer)) or samples < 1:
        raise ValueError(f"samples = {samples!r} is invalid: allowed range [1, ...)")
    base = _tyre(preset_or_tyre)
    rng = np.random.default_rng(seed)
    values: Dict[str, np.ndarray] = {}
    for key, dist in distributions.items():
        if not isinstance(dist, tuple) or len(dist) != 3:
            raise ValueError(f"{key}: expected ('scale'|'uniform'|'normal', a, b), got {dist!r}")
        kind, a, b = dist
        a, b = float(a), float(b)
        if kind in ("scale", "uniform"):
            if not (math.isfinite(a) and math.isfinite(b) and a <= b):
                raise ValueError(f"{key}: {kind} bounds ({a}, {b}) need finite lo <= hi")
            u = rng.uniform(a, b, samples)
            values[key] = float(base.get(key)) * u if kind == "scale" else u
        elif kind == "normal":
            if not (math.isfinite(a) and math.isfinite(b) and b >= 0):
                raise ValueError(f"{key}: normal({a}, {b}) needs a finite mean and sd >= 0")
            values[key] = rng.normal(a, b, samples)
        else:
            raise ValueError(f"{key}: unknown distribution {kind!r}; expected 'scale', 'uniform' or 'normal'")
    return ParameterTable(base, values)


def _evaluate(fn: Callable[[Tyre], Any], base_toml: str, origin: str, keys: List[str], block: np.ndarray,
              on_error: str, worker: bool = False) -> List[Any]:
    """Evaluate fn on the variants of one chunk (runs in the worker)."""
    if worker:
        # One thread per worker process: N workers use N cores instead of N x cores threads.
        # Read by the library's thread pool when it starts, i.e. at the worker's first call.
        os.environ.setdefault("RAYON_NUM_THREADS", "1")
    base = Tyre.from_toml_text(base_toml, origin)
    out: List[Any] = []
    for row in block:
        try:
            out.append(fn(base.with_values({k: float(v) for k, v in zip(keys, row)})))
        except (ValueError, ArithmeticError) as e:
            if on_error == "raise":
                raise
            out.append(_Failed(str(e)))
    return out


class _Failed:
    """A variant whose evaluation raised (with ``on_error="nan"``)."""

    __slots__ = ("message",)

    def __init__(self, message: str):
        self.message = message


def _chunk_size(fn: Callable[[Tyre], Any], table: ParameterTable, workers: int, min_task_seconds: float,
                on_error: str) -> Tuple[int, List[Any]]:
    """Time the first variant to size the chunks: each task should run at least
    ``min_task_seconds`` and there should be about four tasks per worker for balance."""
    t0 = time.perf_counter()
    first = _evaluate(fn, table.base.to_toml(), table.base.origin, table.keys, table.block(0, 1), on_error)
    dt = max(time.perf_counter() - t0, 1e-6)
    n = len(table)
    by_time = math.ceil(min_task_seconds / dt)
    by_balance = math.ceil((n - 1) / (4 * max(workers, 1))) if n > 1 else 1
    return max(1, min(max(by_time, by_balance), n)), first


def _stack(results: List[Any]) -> Any:
    """Results in table order as numpy: floats → (n,), arrays → (n, ...), dicts → dict of
    arrays. Failed variants are NaN."""
    good = next((r for r in results if not isinstance(r, _Failed)), None)
    if good is None:
        raise ValueError("every variant failed: " + (results[0].message if results else "no variants"))
    if isinstance(good, dict):
        return {k: _stack([r if isinstance(r, _Failed) else r[k] for r in results]) for k in good}
    shape = np.shape(good)
    nan = np.full(shape, np.nan)
    return np.asarray([nan if isinstance(r, _Failed) else np.asarray(r, dtype=float) for r in results])


def run(
    fn: Callable[[Tyre], Any],
    table: ParameterTable,
    client: Any = None,
    *,
    processes: Optional[int] = None,
    chunk_size: Optional[int] = None,
    min_task_seconds: float = 0.2,
    on_error: str = "raise",
) -> Any:
    """``fn(tyre)`` for every variant of ``table``, in table order.

    * serially (default);
    * ``processes=N``: on N local worker processes (``concurrent.futures`` with the *spawn*
      start method, so a script must guard its entry point with ``if __name__ ==
      "__main__":`` and ``fn`` must be importable or defined in ``__main__``);
    * ``client=``: a ``dask.distributed.Client`` (any cluster); ``fn`` travels by cloudpickle.

    Worker processes run the library with one thread each (``RAYON_NUM_THREADS=1`` unless the
    environment sets it), so N workers keep N cores busy; the serial path uses the library's
    own parallel sweeps on all cores. The variants go out in chunks of ``chunk_size`` (default: sized from the time of the first
    variant so that a task runs at least ``min_task_seconds``, with about four tasks per
    worker). ``fn`` returns a float, an array (all of one shape) or a dict of those; the result
    is a numpy array of shape (len(table), ...) or a dict of such arrays. ``on_error="nan"``
    turns a variant that raises ``ValueError`` (e.g. a drawn value outside its allowed range)
    into NaN instead of stopping the study.
    """
    if on_error not in ("raise", "nan"):
        raise ValueError(f"on_error = {on_error!r} is invalid: expected 'raise' or 'nan'")
    n = len(table)
    if n == 0:
        return np.zeros(0)
    if client is not None and processes is not None:
        raise ValueError("give client or processes, not both")
    base_toml, origin, keys = table.base.to_toml(), table.base.origin, table.keys
    if client is None and processes is None:
        return _stack(_evaluate(fn, base_toml, origin, keys, table.block(0, n), on_error))
    if client is not None:
        # Task slots: every thread of every worker runs a task at a time.
        workers = max(1, sum(client.nthreads().values()))
    else:
        if not isinstance(processes, (int, np.integer)) or processes < 1:
            raise ValueError(f"processes = {processes!r} is invalid: allowed range [1, ...)")
        workers = int(processes)
    first: List[Any] = []
    start = 0
    if chunk_size is None:
        chunk_size, first = _chunk_size(fn, table, workers, min_task_seconds, on_error)
        start = 1
    elif not isinstance(chunk_size, (int, np.integer)) or chunk_size < 1:
        raise ValueError(f"chunk_size = {chunk_size!r} is invalid: allowed range [1, ...)")
    bounds = [(a, min(a + chunk_size, n)) for a in range(start, n, chunk_size)]
    blocks = [table.block(a, b) for a, b in bounds]
    if client is not None:
        futures = client.map(
            _evaluate,
            [fn] * len(blocks),
            [base_toml] * len(blocks),
            [origin] * len(blocks),
            [keys] * len(blocks),
            blocks,
            [on_error] * len(blocks),
            [True] * len(blocks),
            pure=False,
        )
        parts = client.gather(futures)
    else:
        import concurrent.futures
        import multiprocessing

        ctx = multiprocessing.get_context("spawn")
        with concurrent.futures.ProcessPoolExecutor(max_workers=workers, mp_context=ctx) as pool:
            parts = list(
                pool.map(
                    _evaluate,
                    [fn] * len(blocks),
                    [base_toml] * len(blocks),
                    [origin] * len(blocks),
                    [keys] * len(blocks),
                    blocks,
                    [on_error] * len(blocks),
                    [True] * len(blocks),
                )
            )
    results = list(first)
    for p in parts:
        results.extend(p)
    return _stack(results)


def cpu_count() -> int:
    """Cores available to this process."""
    try:
        return len(os.sched_getaffinity(0))
    except AttributeError:  # pragma: no cover - not Linux
        return os.cpu_count() or 1
