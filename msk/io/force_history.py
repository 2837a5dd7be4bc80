"""A force history (time, three force components) from a user's file: OpenSim .sto / .mot or .csv.

This is what ``msk liner --forces`` reads. The three columns are chosen explicitly (``columns``), by joint for an
OpenSim JointReaction output (``joint``, with ``on`` / ``frame`` when the joint has several), or, for any other
file, the first three columns after time. A JointReaction output is never read by position: its first columns
are usually ``ground_pelvis`` (about 0 N), which is how a wrong joint was once silently taken.

OpenSim's JointReaction analysis (opensim-core ``OpenSim/Analyses/JointReaction.cpp``) labels its columns
``<joint>_on_<body>_in_<frame>_<q><axis>``, q in f (force [N]), m (moment [N m]), p (point [m]), axis x, y, z,
e.g. ``hip_r_on_femur_r_in_femur_r_fx``. Sign: the load the joint applies **on** ``<body>``. On the child
(``hip_r_on_femur_r``) it is the force the parent applies on the child, i.e. the pelvis on the femur (the force on
the femoral head); on the parent (``hip_r_on_pelvis``) it is the equal and opposite force, the femur on the pelvis.
Components are in ``<frame>`` (``ground``, the parent's or the child's body frame).

CSV: comma-separated (``;`` when the header has no comma), one header line whose first cell is the time,
spelled ``time``, ``Time``, ``t``, optionally with a unit in seconds: ``Time [s]``, ``time (s)``, ``t [sec]``.
"""

from __future__ import annotations

import csv
import math
import os
import re
from pathlib import Path
from typing import NamedTuple

import numpy as np

from ..errors import MotionFormatError
from .opensim import read_opensim_table

__all__ = ["ForceHistory", "read_force_history", "joint_reaction_loads"]

_TIME_HEADER = re.compile(r"^(?:time|t)\s*(?:[\[(]\s*(?P<unit>[^\])]*?)\s*[\])])?$", re.IGNORECASE)
_SECONDS = {"s", "sec", "secs", "second", "seconds"}
_REACTION = re.compile(r"^(?P<joint>.+?)_on_(?P<body>.+)_in_(?P<frame>.+)_f(?P<axis>[xyz])$")


class ForceHistory(NamedTuple):
    """time: [s] shape (n,); force: shape (n, 3) in the file's units and frame (N for OpenSim outputs);
    columns: the three labels used, in x, y, z order."""

    time: np.ndarray
    force: np.ndarray
    columns: tuple[str, str, str]


def _read_csv(path: Path) -> tuple[np.ndarray, tuple[str, ...], np.ndarray, list[int]]:
    """time, labels (after time), data (n, m), and each row's 1-based line number."""
    p = str(path)
    try:
        text = path.read_text(encoding="utf-8-sig")
    except (OSError, UnicodeDecodeError) as exc:
        raise MotionFormatError(f"cannot read the file: {getattr(exc, 'strerror', None) or exc}", path=p) from None
    lines = text.splitlines()
    first = next((i for i, s in enumerate(lines) if s.strip()), None)
    if first is None:
        raise MotionFormatError("the CSV file is empty", path=p)
    delim = "," if ("," in lines[first] or ";" not in lines[first]) else ";"
    head = [c.strip() for c in next(csv.reader([lines[first]], delimiter=delim))]
    m = _TIME_HEADER.match(head[0])
    if m is None:
        raise MotionFormatError(f"the first column must be the time (spelled 'time', 'Time' or 't', optionally with "
                                f"a unit in seconds such as 'Time [s]'), found {head[0]!r}", path=p, line=first + 1,
                                column=head[0])
    unit = m.group("unit")
    if unit is not None and unit.lower() not in _SECONDS:
        raise MotionFormatError(f"time unit {unit!r} is not seconds; write the time in s (e.g. 'time [s]')",
                                path=p, line=first + 1, column=head[0])
    labels = head[1:]
    bad = [s for s in labels if not s]
    if bad or len(set(labels)) != len(labels):
        dup = sorted({s for s in labels if labels.count(s) > 1})
        raise MotionFormatError(f"column labels must be non-empty and unique (duplicated: {dup})" if dup else
                                "a column label is empty", path=p, line=first + 1)
    rows, row_lines = [], []
    for i in range(first + 1, len(lines)):
        if not lines[i].strip():
            continue
        cells = next(csv.reader([lines[i]], delimiter=delim))
        if len(cells) != len(head):
            short = len(cells) < len(head)
            raise MotionFormatError(f"{len(cells)} values on this line but {len(head)} column labels",
                                    path=p, line=i + 1, column=head[len(cells)] if short else len(head) + 1)
        vals = []
        for j, c in enumerate(cells):
            try:
                vals.append(float(c.strip()))
            except ValueError:
                raise MotionFormatError(f"{c.strip()!r} is not a number", path=p, line=i + 1,
                                        column=head[j]) from None
        rows.append(vals)
        row_lines.append(i + 1)
    if not rows:
        raise MotionFormatError("the CSV file has no data rows", path=p, line=first + 1)
    arr = np.array(rows, dtype=np.float64)
    t = arr[:, 0]
    for k in range(t.size):
        if not math.isfinite(t[k]):
            raise MotionFormatError("time is not finite", path=p, line=row_lines[k], column=head[0])
        if k and t[k] <= t[k - 1]:
            what = "duplicated" if t[k] == t[k - 1] else "decreasing"
            raise MotionFormatError(f"time is {what}: {t[k - 1]!r} then {t[k]!r} (times must strictly increase)",
                                    path=p, line=row_lines[k], column=head[0])
    return t, tuple(labels), arr[:, 1:], row_lines


def joint_reaction_loads(labels) -> dict[str, tuple[tuple[str, str], ...]]:
    """JointReaction force columns in ``labels``: ``joint -> ((on_body, in_frame), ...)`` in file order, for each
    (body, frame) with all three of ``_fx``, ``_fy``, ``_fz``. Empty when the labels are not a JointReaction output.

    A label is split at its first ``_on_`` and last ``_in_``; :func:`read_force_history` with ``joint=`` instead
    matches the named joint as a prefix, so a joint whose name contains ``_on_`` is still found there.
    """
    seen: dict[tuple[str, str, str], set[str]] = {}
    for s in labels:
        m = _REACTION.match(s)
        if m:
            seen.setdefault((m["joint"], m["body"], m["frame"]), set()).add(m["axis"])
    out: dict[str, list[tuple[str, str]]] = {}
    for (joint, body, frame), axes in seen.items():
        if axes == {"x", "y", "z"}:
            out.setdefault(joint, []).append((body, frame))
    return {j: tuple(v) for j, v in out.items()}


def _joint_columns(labels: tuple[str, ...], joint: str, on: str | None, frame: str | None,
                   path: str) -> tuple[str, str, str]:
    prefix = f"{joint}_on_"
    combos: dict[tuple[str, str], set[str]] = {}
    for s in labels:
        if s.startswith(prefix) and re.search(r"_f[xyz]$", s):
            body, sep, fr = s[len(prefix):-3].rpartition("_in_")
            if sep:
                combos.setdefault((body, fr), set()).add(s[-1])
    combos = {k: v for k, v in combos.items() if v == {"x", "y", "z"}}
    if not combos:
        joints = joint_reaction_loads(labels)
        listed = ", ".join(joints) or "none (not a JointReaction output: no '<joint>_on_<body>_in_<frame>_fx' column)"
        raise MotionFormatError(f"no JointReaction force columns for joint {joint!r} ('{prefix}<body>_in_<frame>"
                                f"_fx/fy/fz'); joints in the file: {listed}", path=path)
    pick = [(b, f) for b, f in combos if (on is None or b == on) and (frame is None or f == frame)]
    if len(pick) != 1:
        avail = "; ".join(f"on={b!r}, frame={f!r}" for b, f in combos)
        if not pick:
            raise MotionFormatError(f"joint {joint!r} has no force on={on!r}, frame={frame!r}; available: {avail}",
                                    path=path)
        raise MotionFormatError(f"joint {joint!r} has forces on several bodies / in several frames; choose one with "
                                f"on= (the body the force acts on: the child gets the force of the parent) and "
                                f"frame= (the frame of its components): {avail}", path=path)
    body, fr = pick[0]
    return tuple(f"{prefix}{body}_in_{fr}_f{a}" for a in "xyz")  # type: ignore[return-value]


def read_force_history(path: str | os.PathLike[str], columns: tuple[str, str, str] | None = None, *,
                       joint: str | None = None, on: str | None = None,
                       frame: str | None = None) -> ForceHistory:
    """Time [s] (n,) and force (n, 3) from a .sto / .mot (OpenSim) or .csv file, and the three columns used.

    columns: three labels, in x, y, z order. joint: the JointReaction joint whose force to take (``"hip_r"``): the
        columns ``<joint>_on_<body>_in_<frame>_fx/fy/fz``; when the joint has several (body, frame) pairs (OpenSim
        writes one per ``apply_on_bodies`` x ``express_in_frame``), name them with ``on`` (the body the force acts
        on; on the child, e.g. ``"femur_r"``, it is the force the parent applies on the child through the joint;
        on the parent the opposite) and/or ``frame`` (the frame the components are in: ``"ground"``, a body name).
        Give ``columns`` or ``joint``, not both. With neither, a JointReaction output is refused (listing its
        joints); any other file gives its first three columns after time.

    Raises :class:`MotionFormatError` naming the file (and line / column / frame when known): unreadable or
    malformed file, unknown column or joint, an ambiguous joint, a force that is not finite.
    """
    if columns is not None and joint is not None:
        raise ValueError("give columns or joint, not both")
    if joint is None and (on is not None or frame is not None):
        raise ValueError("on= and frame= choose among a joint's JointReaction forces; they need joint=")
    path = Path(path)
    p = str(path)
    if not path.is_file():
        raise MotionFormatError("force file not found", path=p)
    suffix = path.suffix.lower()
    if suffix in (".sto", ".mot"):
        table = read_opensim_table(path)
        time, labels, data = table.time, table.labels, table.data
        first = table.first_data_line
        row_lines = None if first is None else [first + k for k in range(table.n_rows)]
    elif suffix == ".csv":
        time, labels, data, row_lines = _read_csv(path)
    else:
        raise MotionFormatError(f"unsupported force file type {suffix!r}; expected .sto, .mot or .csv", path=p)
    if joint is not None:
        columns = _joint_columns(labels, joint, on, frame, p)
    elif columns is None:
        joints = joint_reaction_loads(labels)
        if joints:
            listed = "; ".join(f"{j} (on {', '.join(sorted({b for b, _ in v}))})" for j, v in joints.items())
            raise MotionFormatError(f"this is an OpenSim JointReaction output: name the joint whose force to use "
                                    f"(joint=..., CLI --joint) or the three columns; joints: {listed}", path=p)
        if len(labels) < 3:
            raise MotionFormatError(f"need three force columns after time, found {list(labels)}", path=p)
        columns = labels[:3]
    columns = tuple(columns)
    if len(columns) != 3:
        raise MotionFormatError(f"need exactly three force columns (x, y, z), got {list(columns)}", path=p)
    idx = []
    for c in columns:
        if c not in labels:
            raise MotionFormatError(f"no such column; available: {list(labels)}", path=p, column=c)
        idx.append(labels.index(c))
    force = np.array(data, dtype=np.float64)[:, idx]
    bad = ~np.isfinite(force)
    if bad.any():
        k, j = (int(v) for v in np.argwhere(bad)[0])
        raise MotionFormatError("force is not finite (NaN or inf)", path=p,
                                line=None if row_lines is None else row_lines[k], column=columns[j], frame=k)
    t = np.array(time, dtype=np.float64)
    t.setflags(write=False)
    force.setflags(write=False)
    return ForceHistory(t, force, columns)  # type: ignore[arg-type]
