"""Level walking, one stride from heel strike of the studied leg to its next heel strike.

The stride is solved once, right leg leading, by :mod:`msk.motions.gait_solver` (textbook curves of
:mod:`msk.motions.gait_curves` with small smooth corrections; feet rolling without slip; closed double support;
pendulum-consistent CoM about a heel-to-toe centre of pressure; textbook vertical force). The gait is symmetric
(both legs follow the same curves half a cycle apart), so the stride that starts at the *left* heel strike is
the same motion started half a cycle later: studying the left leg re-phases the solution instead of solving a
mirrored problem. The stride length comes out of the kinematics; the period is stride / speed. Frames are
resampled from the solver grid with periodic cubic splines, so the stride is exactly periodic (coordinates and
pelvis rotation repeat; the pelvis position advances by the stride).
"""

from __future__ import annotations

import weakref
from dataclasses import dataclass

import numpy as np
from scipy.interpolate import CubicSpline

from ..motion import Motion
from .gait_curves import GaitPattern
from .gait_solver import StrideSolution, cop_fraction, pelvis_rotation, solve_stride

__all__ = ["GaitLoading", "gait_motion_kinematics", "stride_solution"]


@dataclass(frozen=True)
class GaitLoading:
    """How the feet share the load, per frame: sides (studied, other); weights (n, 2), rows sum to 1;
    progress (n, 2): design centre-of-pressure position along each sole, heel (0) at heel strike to toe (1) at
    toe-off."""

    sides: tuple[str, str]
    weights: np.ndarray
    progress: np.ndarray


#: solved strides per model (weakly keyed: dropped with the model) and pattern name; the solver is deterministic
_SOLVED: weakref.WeakKeyDictionary = weakref.WeakKeyDictionary()


def stride_solution(model, pattern: GaitPattern) -> StrideSolution:
    """The right-leading stride of ``pattern`` on ``model``, solved once per model and pattern (and kept on disk)."""
    per_model = _SOLVED.setdefault(model, {})
    if pattern.name not in per_model:  # then the shipped / user-cached solution (msk.motions.stride_cache)
        from .stride_cache import cached_stride

        per_model[pattern.name] = cached_stride(model, pattern, lambda: solve_stride(model, pattern, "r"))
    return per_model[pattern.name]


def _periodic(u: np.ndarray, values: np.ndarray) -> CubicSpline:
    """Periodic cubic spline through ``values`` (n, k) on phases ``u`` (uniform on [0, 1), 1 excluded)."""
    return CubicSpline(np.append(u, 1.0), np.vstack([values, values[:1]]), axis=0, bc_type="periodic")


def gait_motion_kinematics(model, pattern: GaitPattern, side: str,
                           n_frames: int) -> tuple[Motion, GaitLoading, StrideSolution]:
    """The stride as a :class:`Motion` without ground reactions, ``n_frames`` from heel strike to heel strike of
    the ``side`` leg, how the feet share the load, and the solver's (right-leading) solution."""
    sol = stride_solution(model, pattern)
    shift = 0.0 if side == "r" else 0.5
    u = np.linspace(0.0, 1.0, n_frames)
    phase = u + shift  # phase of the right-leading solution
    drift = _periodic(sol.u, sol.pelvis_position - np.outer(sol.u, sol.stride))
    pelvis = drift(np.mod(phase, 1.0)) + np.outer(phase, sol.stride)
    coords = _periodic(sol.u, sol.coordinates)(np.mod(phase, 1.0))
    w_right = np.interp(np.mod(phase, 1.0), np.append(sol.u, 1.0), np.append(sol.weight, sol.weight[0]))
    w_side = w_right if side == "r" else 1.0 - w_right
    other = "l" if side == "r" else "r"
    progress = cop_fraction(np.stack([u / pattern.stance, np.mod(u - 0.5, 1.0) / pattern.stance], axis=1))
    motion = Motion(time=u * sol.period, coordinate_names=model.coordinate_names, coordinates=coords,
                    pelvis_position=pelvis, pelvis_rotation=pelvis_rotation(pattern, np.mod(phase, 1.0), "r"),
                    name=pattern.name, source=f"built-in {pattern.name} (msk.motions.gait; {side} heel strike to "
                    f"heel strike; stride {np.linalg.norm(sol.stride):.3f} m, period {sol.period:.3f} s)",
                    cycle_percent=100.0 * u)
    return motion, GaitLoading((side, other), np.stack([w_side, 1.0 - w_side], axis=1), progress), sol
