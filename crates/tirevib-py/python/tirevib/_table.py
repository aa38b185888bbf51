"""Result containers: `Table` (rows of modes, one numpy array per column) and `Result` (a JSON
object of the command line whose arrays are numpy arrays: maps, mobilities, impulse
responses).

Column and field names are the JSON names of the command line (``tirevib ... --format json``);
``to_json()`` gives back exactly that JSON structure (complex numbers as ``[re, im]``).
"""

from __future__ import annotations

import math
from typing import Any, Dict, Iterator, List, Optional

import numpy as np

__all__ = ["Table", "Result"]


def _plain(value: Any) -> Any:
    """numpy values and arrays as JSON-like Python values (complex as [re, im], NaN as None)."""
    if isinstance(value, np.ndarray):
        return [_plain(v) for v in value.tolist()] if value.dtype != object else [_plain(v) for v in value]
    if isinstance(value, (complex, np.complexfloating)):
        return [float(value.real), float(value.imag)]
    if isinstance(value, np.generic):
        value = value.item()
    if isinstance(value, float) and math.isnan(value):
        return None
    if isinstance(value, list):
        return [_plain(v) for v in value]
    if isinstance(value, dict):
        return {k: _plain(v) for k, v in value.items()}
    if isinstance(value, Table):
        return value.to_json()
    return value


class Table:
    """Rows of a result as columns: ``table.f_hz`` (or ``table["f_hz"]``) is a numpy array with
    one entry per row. Numeric columns are ``float64`` or ``int64``, labels are numpy string
    arrays (``table.direction == "forward"`` is a boolean mask), and a numeric column with
    missing values (JSON ``null``) is ``float64`` with NaN there.

    ``meta`` holds the other top-level fields of the command line's JSON (``tyre``, ``fmax_hz``,
    ``unstable``, ...); ``table_key`` is the name of the rows' array in that JSON (``"modes"``).
    ``absent`` marks, per column, the rows whose JSON object leaves that field out (the ring's
    critical-speed ``note``); ``to_dicts()`` leaves them out too.
    """

    __slots__ = ("table_key", "columns", "meta", "absent")

    def __init__(self, table_key: str, columns: Dict[str, np.ndarray], meta: Dict[str, Any],
                 absent: Optional[Dict[str, np.ndarray]] = None):
        # Plain slot assignments: this runs once per result, and a ring mode call is ~20 µs.
        self.table_key = table_key
        self.columns = columns
        self.meta = meta
        self.absent = absent if absent is not None else {}

    def __getattr__(self, name: str) -> np.ndarray:
        columns = object.__getattribute__(self, "columns")
        try:
            return columns[name]
        except KeyError:
            raise AttributeError(
                f"no column {name!r}; columns: {', '.join(columns)}"
            ) from None

    def __getitem__(self, key: Any) -> Any:
        """``t["f_hz"]``: a column; ``t[3]``: one row as a dict; ``t[mask]`` or ``t[2:5]``: a
        Table of those rows."""
        if isinstance(key, str):
            return self.columns[key]
        if isinstance(key, (int, np.integer)):
            return {k: _plain(v[key]) for k, v in self.columns.items()
                    if not (k in self.absent and self.absent[k][key])}
        return Table(self.table_key, {k: v[key] for k, v in self.columns.items()}, dict(self.meta),
                     {k: v[key] for k, v in self.absent.items()})

    def __len__(self) -> int:
        for v in self.columns.values():
            return len(v)
        return 0

    def __iter__(self) -> Iterator[Dict[str, Any]]:
        return iter(self.to_dicts())

    def __getstate__(self):
        return (self.table_key, self.columns, self.meta, self.absent)

    def __setstate__(self, state):
        self.table_key, self.columns, self.meta, self.absent = state

    def __dir__(self):
        return sorted(set(super().__dir__()) | set(self.columns))

    def __repr__(self) -> str:
        cols = ", ".join(self.columns)
        return f"<tirevib.Table {self.table_key!r}: {len(self)} rows; columns {cols}>"

    def where(self, **equal: Any) -> "Table":
        """The rows whose columns equal the given values: ``t.where(n=2, direction="forward")``."""
        mask = np.ones(len(self), dtype=bool)
        for k, v in equal.items():
            mask &= self.columns[k] == v
        return self[mask]

    def value_of(self, key: str, column: str = "value") -> Any:
        """The ``column`` of the row whose ``key`` column equals ``key`` (closed-form
        quantities: ``t.belt.closed_form().value_of("bounce_hz")``)."""
        keys = self.columns["key"]
        hits = np.flatnonzero(keys == key)
        if len(hits) == 0:
            raise KeyError(f"no row with key {key!r}; keys: {', '.join(map(str, keys))}")
        return _plain(self.columns[column][hits[0]])

    def to_dicts(self) -> List[Dict[str, Any]]:
        """One dict per row, as the elements of the command line's JSON array (NaN as None)."""
        names = list(self.columns)
        lists = [_plain(self.columns[k]) for k in names]
        rows = [dict(zip(names, row)) for row in zip(*lists)]
        for k, mask in self.absent.items():
            for i in np.flatnonzero(mask):
                del rows[i][k]
        return rows

    def plot(self, **kw: Any):
        """A Campbell diagram of this table (``tirevib.plot.campbell``; needs matplotlib)."""
        from .plot import campbell

        return campbell(self, **kw)

    def to_pandas(self):
        """A ``pandas.DataFrame`` with one column per field (needs pandas)."""
        try:
            import pandas as pd
        except ImportError as e:  # pragma: no cover - depends on the environment
            raise ImportError("Table.to_pandas() needs pandas: pip install pandas") from e
        df = pd.DataFrame(self.columns)
        df.attrs.update(self.meta)
        return df

    def to_json(self) -> Dict[str, Any]:
        """The command line's JSON object: ``{table_key: [rows...], **meta}``."""
        out = {self.table_key: self.to_dicts()}
        out.update(_plain(self.meta))
        return out


class Result:
    """A result object whose fields are the command line's JSON fields, arrays as numpy arrays
    (``b.n``, ``b.f_hz``, ``b.mobility``). ``to_json()`` gives the command line's JSON."""

    __slots__ = ("_fields",)

    def __init__(self, fields: Dict[str, Any]):
        object.__setattr__(self, "_fields", dict(fields))

    def __getattr__(self, name: str) -> Any:
        fields = object.__getattribute__(self, "_fields")
        try:
            return fields[name]
        except KeyError:
            raise AttributeError(f"no field {name!r}; fields: {', '.join(fields)}") from None

    def __setattr__(self, name: str, value: Any) -> None:
        raise AttributeError("a Result is read-only")

    def __getitem__(self, name: str) -> Any:
        return self._fields[name]

    def __contains__(self, name: str) -> bool:
        return name in self._fields

    def __getstate__(self):
        return self._fields

    def __setstate__(self, state):
        object.__setattr__(self, "_fields", state)

    def __dir__(self):
        return sorted(set(super().__dir__()) | set(self._fields))

    def keys(self):
        return self._fields.keys()

    def to_dict(self) -> Dict[str, Any]:
        """The fields as a dict (numpy arrays kept)."""
        return dict(self._fields)

    def plot(self, **kw: Any):
        """The map, Bode plot or impulse response of this result (``tirevib.plot``; needs
        matplotlib)."""
        from .plot import plot

        return plot(self, **kw)

    def to_json(self) -> Dict[str, Any]:
        """The command line's JSON object (lists, complex numbers as [re, im])."""
        return {k: _plain(v) for k, v in self._fields.items()}

    def __repr__(self) -> str:
        parts = []
        for k, v in self._fields.items():
            if isinstance(v, np.ndarray):
                parts.append(f"{k}: {v.dtype}{list(v.shape)}")
            else:
                parts.append(k)
        return f"<tirevib.Result {', '.join(parts)}>"
