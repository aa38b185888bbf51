"""Shared helpers: the tirevib command line (for comparisons) and JSON comparison."""

import json
import math
import os
import pathlib
import subprocess

import pytest

ROOT = pathlib.Path(__file__).resolve().parents[3]


def cli_path() -> pathlib.Path:
    """The CLI binary: $TIREVIB_CLI (set by .ci/python) or target/release/tirevib."""
    p = pathlib.Path(os.environ.get("TIREVIB_CLI", ROOT / "target" / "release" / "tirevib"))
    if not p.exists():
        pytest.fail(f"the tirevib CLI binary {p} is missing: run `cargo build --release -p tirevib-cli` first")
    return p


def cli_json(*args: str):
    """Run `tirevib ARGS --format json` and parse its output."""
    out = subprocess.run([str(cli_path()), *args, "--format", "json"], capture_output=True, text=True, timeout=300)
    assert out.returncode == 0, f"tirevib {' '.join(args)} failed: {out.stderr}"
    return json.loads(out.stdout)


def cli_json_warned(*args: str, expected=()):
    """`cli_json`, whose top-level `warnings` must be exactly the `expected` (kind, n, f_hz)
    triples (default none), so that comparing them with the Python result's
    `meta["warnings"]` (the same library diagnostics) is not a comparison of two empty lists
    by accident."""
    out = cli_json(*args)
    got = [(w["kind"], w.get("n"), w.get("f_hz")) for w in out["warnings"]]
    assert len(got) == len(expected), f"tirevib {' '.join(args)}: warnings {got}"
    for (kind, n, f), (ekind, en, ef) in zip(got, expected):
        assert (kind, n) == (ekind, en) and abs(f - ef) <= 1e-9 * ef, f"tirevib {' '.join(args)}: warnings {got}"
    return out


def assert_same(py, cli, path="$", rel=1e-12):
    """Equal structures: the same keys and lengths, strings/bools/None equal, numbers to `rel`
    relative (absolute `rel` near zero)."""
    if isinstance(cli, dict):
        assert isinstance(py, dict), f"{path}: Python has {type(py).__name__}, CLI an object"
        assert sorted(py) == sorted(cli), f"{path}: keys differ: Python {sorted(py)} CLI {sorted(cli)}"
        for k in cli:
            assert_same(py[k], cli[k], f"{path}.{k}", rel)
    elif isinstance(cli, list):
        assert isinstance(py, list), f"{path}: Python has {type(py).__name__}, CLI a list"
        assert len(py) == len(cli), f"{path}: lengths differ: Python {len(py)} CLI {len(cli)}"
        for i, (a, b) in enumerate(zip(py, cli)):
            assert_same(a, b, f"{path}[{i}]", rel)
    elif isinstance(cli, bool) or cli is None or isinstance(cli, str):
        assert py == cli, f"{path}: Python {py!r} CLI {cli!r}"
    elif isinstance(cli, (int, float)):
        assert isinstance(py, (int, float)) and not isinstance(py, bool), f"{path}: Python {py!r} CLI {cli!r}"
        scale = max(abs(cli), abs(py))
        assert abs(py - cli) <= rel * scale or abs(py - cli) <= 1e-300, (
            f"{path}: Python {py!r} CLI {cli!r} (relative difference {abs(py - cli) / scale:.3g})"
        )
    else:  # pragma: no cover
        raise AssertionError(f"{path}: unexpected CLI value {cli!r}")
