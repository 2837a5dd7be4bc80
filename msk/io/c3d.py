"""C3D marker trajectories through the optional ``ezc3d`` package (``pip install hipcontact[c3d]``).

C3D labs are usually z-up but not always facing the same way, so the lab-to-world rotation is an argument
(default identity: the lab's axes are taken as the world's). Force-plate channels are not converted yet: export
the ground reactions to a .mot (with an ExternalLoads .xml) for the pipeline.
"""

from __future__ import annotations

import os

import numpy as np

from ..errors import MotionFormatError
from .trc import LENGTH_UNITS, MarkerData

__all__ = ["read_c3d_markers"]


def _ezc3d():
    try:
        import ezc3d
    except ImportError:
        raise ImportError("reading .c3d files needs the optional package ezc3d: pip install hipcontact[c3d] "
                          "(or pip install ezc3d)") from None
    return ezc3d


def read_c3d_markers(path: str | os.PathLike[str], *, world_from_lab=None) -> MarkerData:
    """Marker trajectories of a .c3d file as :class:`MarkerData` [m, world frame]; unseen markers are NaN.

    world_from_lab: 3x3 rotation from the file's lab frame to the world frame (default identity).
    """
    ezc3d = _ezc3d()
    p = str(path)
    if not os.path.isfile(p):
        raise MotionFormatError("file not found", path=p)
    try:
        c = ezc3d.c3d(p)
    except Exception as exc:  # ezc3d raises plain RuntimeError / IOError for malformed files
        raise MotionFormatError(f"ezc3d cannot read the file: {exc}", path=p) from None
    params = c["parameters"]["POINT"]
    labels = [str(s).strip() for s in params["LABELS"]["value"]]
    k = 2
    while f"LABELS{k}" in params:
        labels += [str(s).strip() for s in params[f"LABELS{k}"]["value"]]
        k += 1
    rate = float(np.ravel(params["RATE"]["value"])[0])
    units = "mm"
    if "UNITS" in params and len(params["UNITS"]["value"]):
        units = str(params["UNITS"]["value"][0]).strip() or "mm"
    if units not in LENGTH_UNITS:
        raise MotionFormatError(f"unknown POINT:UNITS {units!r}; allowed: {', '.join(LENGTH_UNITS)}", path=p)
    pts = np.asarray(c["data"]["points"], dtype=np.float64)  # (4, n_markers, n_frames)
    n_frames = pts.shape[2]
    if n_frames == 0:
        raise MotionFormatError("the file has no point frames", path=p)
    labels = labels[: pts.shape[1]]
    xyz = np.transpose(pts[:3], (2, 1, 0)) * LENGTH_UNITS[units]
    first = int(c["header"]["points"]["first_frame"])
    time = (first + np.arange(n_frames)) / rate
    rot = np.eye(3) if world_from_lab is None else np.asarray(world_from_lab, dtype=np.float64)
    return MarkerData(time, tuple(labels), xyz @ rot.T, rate, p)
