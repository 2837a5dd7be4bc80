"""Level walking, one stride from heel strike of the studied leg to its next heel strike.

The stride is solved by :mod:`msk.motions.gait_solver` (textbook curves of :mod:`msk.motions.gait_curves` with
small smooth corrections; feet rolling without slip; closed double support; inverted-pendulum dynamics about a
heel-to-toe centre of pressure). The stride length comes out of the kinematics; the period is stride / speed.
Frames are resampled from the solver grid with periodic cubic splines, so the stride is exactly periodic
(coordinates and pelvis rotation repeat; the pelvis position advances by the stride).
"""

from __future__ import annotations

import numpy as np
from scipy.interpolate import CubicSpline

from ..motion import Motion
from .gait_curves import GaitPattern
from .gait_solver import StrideSolution, pelvis_rotation, solve_stride

__all__ = ["gait_motion_kinematics"]


def _periodic(u: np.ndarray, values: np.ndarray) -> CubicSpline:
    """Periodic cubic spline through ``values`` (n, k) on phases ``u`` (uniform on [0, 1), 1 excluded)."""
    return CubicSpline(np.append(u, 1.0), np.vstack([values, values[:1]]), axis=0, bc_type="periodic")


def gait_motion_kinematics(model, pattern: GaitPattern, side: str, n_frames: int) -> tuple[Motion, StrideSolution]:
    """The stride as a :class:`Motion` without ground reactions, ``n_frames`` from heel strike to heel strike,
    and the solver's solution (load shares, stride, diagnostics)."""
    sol = solve_stride(model, pattern, side)
    u = np.linspace(0.0, 1.0, n_frames)
    pelvis = _periodic(sol.u, sol.pelvis_position - np.outer(sol.u, sol.stride))(u) + np.outer(u, sol.stride)
    coords = _periodic(sol.u, sol.coordinates)(u)
    motion = Motion(time=u * sol.period, coordinate_names=model.coordinate_names, coordinates=coords,
                    pelvis_position=pelvis, pelvis_rotation=pelvis_rotation(pattern, u, side), name=pattern.name,
                    source=f"built-in {pattern.name} (msk.motions.gait; stride {np.linalg.norm(sol.stride):.3f} m, "
                    f"period {sol.period:.3f} s)", cycle_percent=100.0 * u)
    return motion, sol
