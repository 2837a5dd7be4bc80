"""Marker trajectories: .trc files (OpenSim / Motion Analysis "PathFileType 4" text format).

Layout::

    PathFileType  4  (X/Y/Z)  name.trc
    DataRate  CameraRate  NumFrames  NumMarkers  Units  OrigDataRate  OrigDataStartFrame  OrigNumFrames
    60.00     60.00       151        41          mm     60.00         1                   151
    Frame#  Time  R.ASIS          L.ASIS ...
                  X1   Y1   Z1    X2   Y2   Z2 ...
    1       0.0   617.2 1055.3 170.8 ...

Fields are tab-separated; an empty field (or NaN) is a marker that was not seen in that frame and reads as NaN.
Positions are converted to metres and to the MuJoCo world (``world_from_file``, by default ``WORLD_FROM_OPENSIM``
because OpenSim's .trc files are y-up) once, here.
"""

from __future__ import annotations

import math
import os
import warnings
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from ..errors import MotionFormatError
from ..motion import WORLD_FROM_OPENSIM
from .atomic import atomic_open
from .opensim import MotionWarning

__all__ = ["MarkerData", "read_trc", "write_trc", "LENGTH_UNITS"]

#: metres per unit
LENGTH_UNITS = {"mm": 1e-3, "cm": 1e-2, "dm": 1e-1, "m": 1.0}


@dataclass(frozen=True)
class MarkerData:
    """Marker trajectories in the world frame.

    time: [s], shape (n,), strictly increasing. marker_names: m names.
    positions: [m], shape (n, m, 3), world frame; NaN where a marker was not seen.
    rate_hz: the file's DataRate [Hz]; path: source file.
    """

    time: np.ndarray
    marker_names: tuple[str, ...]
    positions: np.ndarray
    rate_hz: float
    path: str | None = None

    def __post_init__(self) -> None:
        t = np.array(self.time, dtype=np.float64)
        x = np.array(self.positions, dtype=np.float64)
        names = tuple(str(s) for s in self.marker_names)
        if t.ndim != 1 or x.shape != (t.size, len(names), 3):
            raise MotionFormatError(f"marker positions have shape {x.shape}, expected ({t.size}, {len(names)}, 3)",
                                    path=self.path)
        t.setflags(write=False)
        x.setflags(write=False)
        object.__setattr__(self, "time", t)
        object.__setattr__(self, "positions", x)
        object.__setattr__(self, "marker_names", names)

    def marker(self, name: str) -> np.ndarray:
        """Trajectory of one marker [m], shape (n, 3)."""
        try:
            return self.positions[:, self.marker_names.index(name)]
        except ValueError:
            raise MotionFormatError(f"no marker {name!r}; markers: {', '.join(self.marker_names)}",
                                    path=self.path) from None


def _fields(line: str) -> list[str]:
    return line.rstrip("\r\n").split("\t") if "\t" in line else line.split()


def read_trc(path: str | os.PathLike[str], *, world_from_file=WORLD_FROM_OPENSIM) -> MarkerData:
    """Read a .trc file. ``world_from_file``: 3x3 rotation from the file's lab frame to the world (``np.eye(3)``
    keeps the file's axes). Raises :class:`MotionFormatError` with file / line / column for malformed input."""
    p = str(path)
    try:
        lines = Path(path).read_text(encoding="utf-8", errors="replace").splitlines()
    except OSError as exc:
        raise MotionFormatError(f"cannot read the file: {exc.strerror or exc}", path=p) from None
    if len(lines) < 5 or not lines[0].startswith("PathFileType"):
        raise MotionFormatError("not a .trc file: expected 'PathFileType' on line 1 and a 5-line header", path=p,
                                line=1)
    keys, vals = _fields(lines[1]), _fields(lines[2])
    if len(vals) < len(keys):
        raise MotionFormatError(f"{len(keys)} header keys on line 2 but {len(vals)} values on line 3", path=p, line=3)
    meta = dict(zip(keys, vals))
    try:
        rate = float(meta.get("DataRate", "nan"))
        n_markers = int(meta["NumMarkers"])
        n_frames = int(meta["NumFrames"])
    except (KeyError, ValueError):
        raise MotionFormatError("line 3 must give DataRate, NumFrames and NumMarkers as numbers", path=p,
                                line=3) from None
    units = meta.get("Units", "mm").strip()
    if units not in LENGTH_UNITS:
        raise MotionFormatError(f"unknown Units {units!r}; allowed: {', '.join(LENGTH_UNITS)}", path=p, line=3,
                                column="Units")
    names_row = _fields(lines[3])
    if len(names_row) < 2 or names_row[0] != "Frame#" or names_row[1] != "Time":
        raise MotionFormatError("line 4 must start with 'Frame#' and 'Time'", path=p, line=4)
    names = [s.strip() for s in names_row[2:] if s.strip()]
    if len(names) != n_markers:
        raise MotionFormatError(f"NumMarkers={n_markers} but line 4 names {len(names)} markers", path=p, line=4)
    width = 2 + 3 * n_markers
    time, rows = [], []
    for i in range(5, len(lines)):
        if not lines[i].strip():
            continue
        parts = _fields(lines[i])
        while len(parts) > width and not parts[-1].strip():
            parts.pop()
        if len(parts) != width:
            raise MotionFormatError(f"{len(parts)} fields on this line but {width} expected "
                                    f"(Frame#, Time and 3 x {n_markers} coordinates)", path=p, line=i + 1)
        vals_i = []
        for j, s in enumerate(parts[1:], start=1):
            s = s.strip()
            try:
                v = float(s) if s else math.nan
            except ValueError:
                col = "Time" if j == 1 else f"{names[(j - 2) // 3]}.{'XYZ'[(j - 2) % 3]}"
                raise MotionFormatError(f"{s!r} is not a number", path=p, line=i + 1, column=col) from None
            vals_i.append(v)
        if not math.isfinite(vals_i[0]):
            raise MotionFormatError("time is missing or not finite", path=p, line=i + 1, column="Time")
        if time and vals_i[0] <= time[-1]:
            raise MotionFormatError(f"time {vals_i[0]!r} does not increase (previous {time[-1]!r})", path=p,
                                    line=i + 1, column="Time")
        time.append(vals_i[0])
        rows.append(vals_i[1:])
    if not rows:
        raise MotionFormatError("the file has no data rows", path=p)
    if len(rows) != n_frames:  # OpenSim 4.6's TRCFileAdapter reads every row whatever NumFrames says (checked)
        warnings.warn(f"{p}: header says NumFrames={n_frames} but the file has {len(rows)} rows; read the {len(rows)} "
                      "rows (as OpenSim does)", MotionWarning, stacklevel=2)
    xyz = np.array(rows, dtype=np.float64).reshape(len(rows), n_markers, 3) * LENGTH_UNITS[units]
    rot = np.asarray(world_from_file, dtype=np.float64)
    return MarkerData(np.array(time), tuple(names), xyz @ rot.T, rate, p)


def write_trc(path: str | os.PathLike[str], markers: MarkerData, *, units: str = "mm",
              file_from_world=WORLD_FROM_OPENSIM.T, precision: int = 10) -> None:
    """Write ``markers`` as a .trc file (atomically); NaN positions become empty fields."""
    if units not in LENGTH_UNITS:
        raise ValueError(f"unknown units {units!r}; allowed: {', '.join(LENGTH_UNITS)}")
    n, m = markers.time.size, len(markers.marker_names)
    xyz = (markers.positions @ np.asarray(file_from_world, dtype=np.float64).T) / LENGTH_UNITS[units]
    fmt = f"%.{int(precision)}g"
    rate = markers.rate_hz
    with atomic_open(path, "w") as fh:
        fh.write(f"PathFileType\t4\t(X/Y/Z)\t{Path(path).name}\n")
        fh.write("DataRate\tCameraRate\tNumFrames\tNumMarkers\tUnits\tOrigDataRate\tOrigDataStartFrame\tOrigNumFrames\n")
        fh.write(f"{rate:g}\t{rate:g}\t{n}\t{m}\t{units}\t{rate:g}\t1\t{n}\n")
        fh.write("Frame#\tTime\t" + "\t".join(f"{s}\t\t" for s in markers.marker_names).rstrip("\t") + "\n")
        fh.write("\t\t" + "\t".join(f"X{k}\tY{k}\tZ{k}" for k in range(1, m + 1)) + "\n")
        fh.write("\n")
        for i in range(n):
            cells = ["" if not math.isfinite(v) else fmt % v for v in xyz[i].ravel()]
            fh.write(f"{i + 1}\t{fmt % markers.time[i]}\t" + "\t".join(cells) + "\n")
