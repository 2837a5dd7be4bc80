"""OpenSim tables (.mot / .sto): read and write, with the header validated at the boundary.

Three header dialects are read, each ending with a line ``endheader``:

* Storage, version 1 (OpenSim 3 and the 4.x IK / ID / analysis tools)::

      Coordinates
      version=1
      nRows=211
      nColumns=24
      inDegrees=yes
      <free text>
      endheader

* TimeSeriesTable, OpenSim 4 (``STOFileAdapter``): ``version=1``, ``OpenSimVersion=4.x``, ``DataType=double``,
  ``inDegrees=...`` and any other ``key=value`` lines.
* SIMM / OpenSim 1-2 motion files: ``name X``, ``datacolumns N``, ``datarows N``, ``range t0 t1``.

After ``endheader`` comes one line of column labels (tab-separated; the first is ``time``) and one line per row.
A table is returned as the numbers in the file, in the file's units: converting degrees and frames is the job of
:mod:`msk.io.convert`. The writer emits the Storage version 1 dialect, which OpenSim's ``Storage`` and
``TimeSeriesTable`` both open.
"""

from __future__ import annotations

import math
import os
import warnings
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from ..errors import MotionFormatError
from .atomic import atomic_open

__all__ = ["MotionWarning", "OpenSimTable", "read_opensim_table", "write_opensim_table"]

_MAX_HEADER_LINES = 10_000
_TRUE = {"yes", "true", "1"}
_FALSE = {"no", "false", "0"}


class MotionWarning(UserWarning):
    """A motion file was read with something the reader had to decide: a header count that disagrees with the rows,
    columns ignored or dropped, model coordinates missing (the message says what and where)."""


@dataclass(frozen=True)
class OpenSimTable:
    """The content of one .mot / .sto file, numbers as written (degrees stay degrees).

    time: [s], shape (n,), strictly increasing.
    labels: column labels after ``time``, length m.
    data: shape (n, m), float64.
    in_degrees: the header's ``inDegrees`` (``None`` when the header has none).
    header: ``key -> value`` pairs of the header (``version``, ``nRows``, ``OpenSimVersion`` ...).
    name: the header's first line (Storage name) or ``name`` entry; ``comments``: free header lines.
    path: source file (``None`` when built in memory); ``first_data_line``: 1-based line number of row 0,
    so row ``k`` is line ``first_data_line + k`` (for error messages downstream).
    """

    time: np.ndarray
    labels: tuple[str, ...]
    data: np.ndarray
    in_degrees: bool | None = None
    header: dict[str, str] = field(default_factory=dict)
    name: str = ""
    comments: tuple[str, ...] = ()
    path: str | None = None
    first_data_line: int | None = None

    def __post_init__(self) -> None:
        t = np.array(self.time, dtype=np.float64)
        d = np.array(self.data, dtype=np.float64)
        labels = tuple(str(s) for s in self.labels)
        if t.ndim != 1 or d.ndim != 2 or d.shape != (t.size, len(labels)):
            raise MotionFormatError(f"table shape mismatch: time {t.shape}, data {d.shape}, {len(labels)} labels",
                                    path=self.path)
        dup = sorted({s for s in labels if labels.count(s) > 1})
        if dup:
            raise MotionFormatError(f"duplicated column labels {dup}", path=self.path, line=self._label_line())
        t.setflags(write=False)
        d.setflags(write=False)
        object.__setattr__(self, "time", t)
        object.__setattr__(self, "data", d)
        object.__setattr__(self, "labels", labels)
        object.__setattr__(self, "header", dict(self.header))
        object.__setattr__(self, "comments", tuple(self.comments))

    def _label_line(self) -> int | None:
        return None if self.first_data_line is None else self.first_data_line - 1

    @property
    def n_rows(self) -> int:
        return int(self.time.size)

    def line_of_row(self, row: int) -> int | None:
        """1-based line number in the source file of data row ``row`` (``None`` for in-memory tables)."""
        return None if self.first_data_line is None else self.first_data_line + int(row)

    def has(self, label: str) -> bool:
        return label in self.labels

    def column(self, label: str) -> np.ndarray:
        """Values of one column, shape (n,); a missing label raises :class:`MotionFormatError` listing the labels."""
        try:
            return self.data[:, self.labels.index(label)]
        except ValueError:
            raise MotionFormatError(f"no column {label!r}; columns are: {', '.join(self.labels)}",
                                    path=self.path) from None


def _parse_bool(value: str, path: str, line: int) -> bool:
    v = value.strip().lower()
    if v in _TRUE:
        return True
    if v in _FALSE:
        return False
    raise MotionFormatError(f"inDegrees={value!r} is neither yes nor no", path=path, line=line)


def _split_labels(text: str) -> list[str]:
    parts = text.split("\t") if "\t" in text else text.split()
    return [p.strip() for p in parts if p.strip()]


def read_opensim_table(path: str | os.PathLike[str]) -> OpenSimTable:
    """Read an OpenSim .mot / .sto file (any of the three header dialects, see the module doc).

    Header counts (``nColumns``/``nRows``/``datacolumns``/``datarows``) that disagree with the rows are reported
    with one :class:`MotionWarning` and the rows are read as they are (as OpenSim 4's ``TimeSeriesTable`` does).
    Raises :class:`MotionFormatError` (with file, line and column) for: no ``endheader``, a header count that is
    not an integer, a row whose number of values differs from the number of column labels, a value that is not a
    number or is NaN / inf, a first column that is not ``time``, times that are
    duplicated or decreasing, and a file without data rows.
    """
    p = str(path)
    try:
        text = Path(path).read_text(encoding="utf-8", errors="replace")
    except OSError as exc:
        raise MotionFormatError(f"cannot read the file: {exc.strerror or exc}", path=p) from None
    lines = text.splitlines()
    header: dict[str, str] = {}
    comments: list[str] = []
    name = ""
    in_degrees: bool | None = None
    end = None
    for i, raw in enumerate(lines[:_MAX_HEADER_LINES]):
        s = raw.strip()
        lineno = i + 1
        if s.lower() == "endheader":
            end = i
            break
        if not s:
            continue
        if "=" in s:
            key, _, value = s.partition("=")
            key, value = key.strip(), value.strip()
            header[key] = value
            if key.lower() == "indegrees":
                in_degrees = _parse_bool(value, p, lineno)
            continue
        first, _, rest = s.partition(" ") if "\t" not in s else s.partition("\t")
        if first.lower() in ("name", "datacolumns", "datarows", "range") and rest.strip():
            header[first.lower()] = rest.strip()
            if first.lower() == "name":
                name = rest.strip()
        elif i == 0:
            name = s
        else:
            comments.append(s)
    if end is None:
        raise MotionFormatError(f"truncated header: no 'endheader' line (read {min(len(lines), _MAX_HEADER_LINES)} "
                                "lines); an OpenSim table has key=value lines, then 'endheader', then the column "
                                "labels", path=p)
    label_idx = end + 1
    while label_idx < len(lines) and not lines[label_idx].strip():
        label_idx += 1
    if label_idx >= len(lines):
        raise MotionFormatError("no column labels after 'endheader'", path=p, line=end + 1)
    labels = _split_labels(lines[label_idx])
    if not labels or labels[0].lower() != "time":
        raise MotionFormatError(f"the first column must be 'time', found {labels[0] if labels else ''!r}",
                                path=p, line=label_idx + 1, column=labels[0] if labels else None)
    rows: list[list[float]] = []
    row_lines: list[int] = []
    ncol = len(labels)
    for i in range(label_idx + 1, len(lines)):
        s = lines[i].strip()
        if not s:
            continue
        parts = s.split()
        if len(parts) != ncol:
            # rows must agree with the labels and so with each other (OpenSim's TimeSeriesTable refuses them too)
            short = len(parts) < ncol
            detail = "no value for this column" if short else f"extra value {parts[ncol]!r} beyond the last label"
            raise MotionFormatError(f"{len(parts)} values on this line but {ncol} column labels ({detail}; every "
                                    "row needs one value per label)", path=p, line=i + 1,
                                    column=labels[len(parts)] if short else ncol + 1)
        try:
            vals = [float(v) for v in parts]
        except ValueError:
            j = next(j for j, v in enumerate(parts) if not _is_float(v))
            raise MotionFormatError(f"{parts[j]!r} is not a number", path=p, line=i + 1, column=labels[j]) from None
        bad = [j for j, v in enumerate(vals) if not math.isfinite(v)]
        if bad:
            raise MotionFormatError(f"value {parts[bad[0]]!r} is not finite (NaN or inf are not allowed; "
                                    "fill or crop gaps before import)", path=p, line=i + 1, column=labels[bad[0]])
        rows.append(vals)
        row_lines.append(i + 1)
    if not rows:
        raise MotionFormatError("the table has no data rows", path=p, line=label_idx + 1)
    _check_counts(header, ncol, len(rows), p)
    arr = np.array(rows, dtype=np.float64)
    t = arr[:, 0]
    dt = np.diff(t)
    if (dt <= 0).any():
        k = int(np.flatnonzero(dt <= 0)[0]) + 1
        what = "duplicated" if dt[k - 1] == 0 else "decreasing"
        raise MotionFormatError(f"time is {what}: {t[k - 1]!r} then {t[k]!r} (times must strictly increase)",
                                path=p, line=row_lines[k], column="time")
    first = row_lines[0]
    if row_lines[-1] - first + 1 != len(rows):  # blank lines inside the data: keep exact line numbers impossible
        first = None
    return OpenSimTable(t, tuple(labels[1:]), arr[:, 1:], in_degrees, header, name, tuple(comments), p, first)


def _is_float(v: str) -> bool:
    try:
        float(v)
    except ValueError:
        return False
    return True


def _check_counts(header: dict[str, str], ncol: int, nrow: int, path: str) -> None:
    """Header counts are advisory: the rows, consistent among themselves, decide. OpenSim 4's ``TimeSeriesTable``
    ignores ``nColumns``/``nRows`` the same way (checked with OpenSim 4.6: moco_walk's ``coordinates.sto`` says
    nColumns=40 over rows of 32 fields and opens); its legacy ``Storage`` reader, used for version=1 files, trusts
    them instead and would misread such a file, so the disagreement is reported once as a :class:`MotionWarning`."""
    notes = []
    for key, actual, what in (("nColumns", ncol, "columns"), ("datacolumns", ncol, "columns"),
                              ("nRows", nrow, "data rows"), ("datarows", nrow, "data rows")):
        if key not in header:
            continue
        try:
            expected = int(header[key])
        except ValueError:
            raise MotionFormatError(f"header {key}={header[key]!r} is not an integer", path=path) from None
        if expected != actual:
            hint = " (file truncated?)" if what == "data rows" and actual < expected else ""
            notes.append(f"header says {key}={expected} but the file has {actual} {what}{hint}")
    if notes:
        warnings.warn(f"{path}: {'; '.join(notes)}; read the {nrow} rows of {ncol} columns as they are (every row "
                      "agrees with the column labels; OpenSim 4's TimeSeriesTable reads them the same way, its "
                      "version-1 Storage reader would not)", MotionWarning, stacklevel=3)


def write_opensim_table(path: str | os.PathLike[str], time, labels, data, *, name: str | None = None,
                        in_degrees: bool = False, comments: tuple[str, ...] | list[str] = (),
                        precision: int | None = 12, allow_nan: bool = False) -> None:
    """Write a Storage version 1 table (OpenSim 3 and 4 open it), atomically. The project's one .sto writer.

    time: [s], shape (n,), strictly increasing. labels: m column labels (without ``time``). data: shape (n, m),
    finite (``allow_nan``: NaN marks a frame without a value, e.g. a failed static-optimisation frame; OpenSim
    reads it as NaN). ``in_degrees`` is written as the header's ``inDegrees`` (the caller converts the numbers).
    Values are written with ``precision`` significant digits (``%.{precision}g``), or, with ``None``, as the
    shortest text that reads back to the same double (``repr``).
    """
    p = str(path)
    t = np.asarray(time, dtype=np.float64)
    d = np.asarray(data, dtype=np.float64)
    labels = [str(s) for s in labels]
    if t.ndim != 1 or t.size == 0 or d.shape != (t.size, len(labels)):
        raise MotionFormatError(f"cannot write: time {t.shape}, data {d.shape}, {len(labels)} labels", path=p)
    if not (np.isfinite(t).all() and (np.isfinite(d) | (allow_nan & np.isnan(d))).all()):
        raise MotionFormatError("cannot write NaN or inf values", path=p)
    if (np.diff(t) <= 0).any():
        raise MotionFormatError("cannot write: time is not strictly increasing", path=p)
    for s in labels:
        if not s or any(c.isspace() for c in s):
            raise MotionFormatError(f"column label {s!r} is empty or contains white space", path=p)
    def fmt(v: float) -> str:
        if v != v:
            return "NaN"
        return repr(float(v)) if precision is None else f"%.{int(precision)}g" % v

    title = name if name is not None else Path(p).name
    with atomic_open(p, "w") as fh:
        fh.write(f"{title}\nversion=1\nnRows={t.size}\nnColumns={len(labels) + 1}\n")
        fh.write(f"inDegrees={'yes' if in_degrees else 'no'}\n")
        for c in comments:
            c = str(c).strip()
            if c.lower() == "endheader" or "\n" in c:
                raise MotionFormatError(f"invalid header comment {c!r}", path=p)
            if c:
                fh.write(c + "\n")
        fh.write("endheader\n")
        fh.write("\t".join(["time", *labels]) + "\n")
        block = np.column_stack([t, d])
        for row in block:
            fh.write("\t".join(fmt(v) for v in row.tolist()) + "\n")
