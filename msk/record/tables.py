"""Per-frame tables (.csv and OpenSim Storage .sto) for generic named columns, and the run's summary.json.

Numbers are written with Python's shortest round-trip repr, so reading a table back gives the same float64
bits; NaN is written ``NaN`` (OpenSim reads it), infinities ``inf`` / ``-inf``.

.sto layout (OpenSim Storage, version 1; OpenSim's ``Storage`` and ``TimeSeriesTable`` open it)::

    <name>
    version=1
    nRows=<n>
    nColumns=<1 + k>        (time included)
    inDegrees=no
    endheader
    time<TAB>col1<TAB>...
    <t0><TAB><v>...

summary.json: keys sorted, two-space indent, numbers as plain JSON numbers (numpy scalars and arrays converted).
NaN and infinities are REFUSED (``ValueError`` naming the key path): a summary number that is not finite is
a bug upstream, and JSON has no spelling for it. Write ``None`` (JSON ``null``) for "not available".
"""

from __future__ import annotations

import json
import math
import os
from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from ..io.atomic import atomic_open

__all__ = ["Table", "write_csv", "read_csv", "write_sto", "read_sto", "write_summary_json", "to_json_value"]

_FORBIDDEN = set("\t\n\r,\"")


@dataclass(frozen=True)
class Table:
    """A per-frame table: time [s] shape (n,), column names (k,), values shape (n, k) float64."""

    time: np.ndarray
    names: tuple[str, ...]
    values: np.ndarray
    header: Mapping[str, str] | None = None


def _validate(time, names: Sequence[str], values) -> tuple[np.ndarray, tuple[str, ...], np.ndarray]:
    t = np.asarray(time, dtype=np.float64)
    v = np.asarray(values, dtype=np.float64)
    names = tuple(str(n) for n in names)
    if t.ndim != 1:
        raise ValueError(f"time: expected shape (n,), got {t.shape}")
    if v.ndim == 1 and len(names) == 1:
        v = v[:, None]
    if v.shape != (len(t), len(names)):
        raise ValueError(f"values: expected shape ({len(t)}, {len(names)}) for {len(names)} names, got {v.shape}")
    if not np.all(np.isfinite(t)):
        raise ValueError("time: non-finite value")
    for name in names:
        if not name or set(name) & _FORBIDDEN or name != name.strip():
            raise ValueError(f"column name {name!r}: must be non-empty, without tabs, commas, quotes, newlines or "
                             f"surrounding spaces")
    if len(set(names)) != len(names) or "time" in names:
        raise ValueError(f"column names must be unique and must not repeat 'time': {names}")
    return t, names, v


def _fmt(x: float) -> str:
    if math.isnan(x):
        return "NaN"
    return repr(float(x))


def _rows(t: np.ndarray, v: np.ndarray, sep: str) -> str:
    return "".join(sep.join(map(_fmt, [ti, *row])) + "\n" for ti, row in zip(t.tolist(), v.tolist()))


def write_csv(path: str | os.PathLike[str], time, names: Sequence[str], values) -> Path:
    """CSV with a ``time`` column first; one row per frame. time: [s] (n,); values: (n, k) in the names' units."""
    t, names, v = _validate(time, names, values)
    with atomic_open(path, "w") as fh:
        fh.write(",".join(("time", *names)) + "\n")
        fh.write(_rows(t, v, ","))
    return Path(path)


def write_sto(
    path: str | os.PathLike[str], time, names: Sequence[str], values, *, name: str = "hipcontact"
) -> Path:
    """OpenSim Storage (.sto) version 1, ``inDegrees=no`` (angles, if any, must be in radians); values read back
    exactly; NaN where a frame has none. Written by :func:`msk.io.opensim.write_opensim_table`, the one writer."""
    from ..io.opensim import write_opensim_table

    t, names, v = _validate(time, names, values)
    if not name or "\n" in name or "=" in name:
        raise ValueError(f"table name {name!r}: must be one non-empty line without '='")
    write_opensim_table(path, t, names, v, name=name, in_degrees=False, precision=None, allow_nan=True)
    return Path(path)


def _parse_rows(lines: list[str], sep: str, ncol: int, path: str, first_line: int) -> np.ndarray:
    out = np.empty((len(lines), ncol))
    for i, line in enumerate(lines):
        cells = line.rstrip("\n").split(sep)
        if len(cells) != ncol:
            raise ValueError(f"{path}, line {first_line + i}: {len(cells)} cells, expected {ncol}")
        try:
            out[i] = [float(c) for c in cells]
        except ValueError as exc:
            raise ValueError(f"{path}, line {first_line + i}: {exc}") from None
    return out


def read_csv(path: str | os.PathLike[str]) -> Table:
    """Read a table written by :func:`write_csv`."""
    lines = Path(path).read_text(encoding="utf-8").splitlines()
    if not lines or lines[0].split(",")[0] != "time":
        raise ValueError(f"{path}, line 1: expected a header starting with 'time'")
    head = lines[0].split(",")
    data = _parse_rows(lines[1:], ",", len(head), str(path), 2)
    return Table(data[:, 0], tuple(head[1:]), data[:, 1:])


def read_sto(path: str | os.PathLike[str]) -> Table:
    """Read a Storage version-1 .sto (as written by :func:`write_sto`); checks nRows / nColumns."""
    lines = Path(path).read_text(encoding="utf-8").splitlines()
    try:
        end = lines.index("endheader")
    except ValueError:
        raise ValueError(f"{path}: no 'endheader' line") from None
    header = {"name": lines[0]} if lines and "=" not in lines[0] else {}
    header.update(dict(line.split("=", 1) for line in lines[:end] if "=" in line))
    head = lines[end + 1].split("\t")
    if head[0] != "time":
        raise ValueError(f"{path}, line {end + 2}: first column must be 'time', got {head[0]!r}")
    data = _parse_rows(lines[end + 2 :], "\t", len(head), str(path), end + 3)
    if int(header.get("nRows", len(data))) != len(data) or int(header.get("nColumns", len(head))) != len(head):
        raise ValueError(f"{path}: header says nRows={header.get('nRows')}, nColumns={header.get('nColumns')}, "
                         f"file has {len(data)} rows of {len(head)} columns")
    return Table(data[:, 0], tuple(head[1:]), data[:, 1:], header)


def to_json_value(value, key: str = "$"):
    """Plain JSON value of ``value`` (numpy scalars/arrays, tuples, Paths converted); non-finite floats refused."""
    if value is None or isinstance(value, bool | str):
        return value
    if isinstance(value, np.bool_):
        return bool(value)
    if isinstance(value, int | np.integer):
        return int(value)
    if isinstance(value, float | np.floating):
        if not math.isfinite(value):
            raise ValueError(f"summary {key}: {value} is not a finite number (use None for 'not available')")
        return float(value)
    if isinstance(value, os.PathLike):
        return os.fspath(value)
    if isinstance(value, np.ndarray):
        return [to_json_value(v, f"{key}[{i}]") for i, v in enumerate(value.tolist())]
    if isinstance(value, Mapping):
        out = {}
        for k, v in value.items():
            if not isinstance(k, str):
                raise ValueError(f"summary {key}: keys must be strings, got {k!r}")
            out[k] = to_json_value(v, f"{key}.{k}")
        return out
    if isinstance(value, Sequence):
        return [to_json_value(v, f"{key}[{i}]") for i, v in enumerate(value)]
    raise ValueError(f"summary {key}: cannot write a {type(value).__name__} as JSON")


def write_summary_json(path: str | os.PathLike[str], summary: Mapping) -> Path:
    """Write ``summary`` as JSON (sorted keys; NaN/inf refused, see module doc); returns the path."""
    text = json.dumps(to_json_value(summary), sort_keys=True, indent=2, allow_nan=False) + "\n"
    with atomic_open(path, "w") as fh:
        fh.write(text)
    return Path(path)
