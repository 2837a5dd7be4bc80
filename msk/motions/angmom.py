"""Centre-of-pressure shift caused by the whole-body angular momentum of a periodic motion.

The floor point about which the ground moment is vertical is ``p = c - z_c F_h / F_z + (Hd_x, -Hd_y) ...``: with
``H`` the angular momentum about the whole-body centre of mass ``c`` (MuJoCo's ``subtree_angmom`` of the world
body), the inverted-pendulum centre of pressure ``c_h - z_c a_h / (g + a_z)`` is shifted by
``delta = (-dH_y/dt, dH_x/dt) / F_z`` (world x, y). In walking that is mostly the swing leg (MyoLeg has no arms
to cancel it), so a pendulum-consistent centre-of-mass path reaches the intended centre of pressure only once
``delta`` is subtracted from the target (:func:`msk.motions.gait_solver.solve_stride`).
"""

from __future__ import annotations

import mujoco
import numpy as np
from scipy.interpolate import CubicSpline

from ..kinematics import states_from_motion
from ..motion import Motion

__all__ = ["angular_momentum_cop_shift"]


def _periodic(u: np.ndarray, values: np.ndarray) -> CubicSpline:
    return CubicSpline(np.append(u, 1.0), np.concatenate([values, values[:1]]), axis=0, bc_type="periodic")


def angular_momentum_cop_shift(model, u: np.ndarray, coords: np.ndarray, pelvis_position: np.ndarray,
                               world_from_pelvis: np.ndarray, stride: np.ndarray, period: float) -> np.ndarray:
    """[m] (n, 2) world-horizontal CoP shift ``delta`` of a periodic stride sampled on phases ``u`` (uniform,
    [0, 1)); pelvis_position advances by ``stride`` per ``period`` [s]. Evaluated on three cycles (the spline
    derivatives of :func:`msk.kinematics.states_from_motion` are not periodic at the ends), the middle one kept."""
    n = u.size
    phase = np.concatenate([u - 1.0, u, u + 1.0])
    drift = _periodic(u, pelvis_position - np.outer(u, stride))(np.mod(phase, 1.0)) + np.outer(phase, stride)
    q = _periodic(u, coords)(np.mod(phase, 1.0))
    rot = np.concatenate([world_from_pelvis] * 3)
    motion = Motion(time=phase * period, coordinate_names=model.coordinate_names, coordinates=q,
                    pelvis_position=drift, pelvis_rotation=rot, name="stride", source="angular momentum probe",
                    cycle_percent=100.0 * phase)
    states = states_from_motion(model, motion)
    m = model.model
    d = mujoco.MjData(m)
    h = np.empty((3 * n, 3))
    com = np.empty((3 * n, 3))
    for k in range(3 * n):
        d.qpos[:], d.qvel[:] = states.qpos[k], states.qvel[k]
        mujoco.mj_kinematics(m, d)
        mujoco.mj_comPos(m, d)
        mujoco.mj_comVel(m, d)
        mujoco.mj_subtreeVel(m, d)
        h[k], com[k] = d.subtree_angmom[0], d.subtree_com[0]
    dt = period / n
    hd = (h[2:] - h[:-2]) / (2.0 * dt)
    az = (com[2:, 2] - 2.0 * com[1:-1, 2] + com[:-2, 2]) / dt**2
    fz = float(np.sum(m.body_mass)) * (-m.opt.gravity[2] + az)
    delta = np.stack([-hd[:, 1], hd[:, 0]], axis=1) / fz[:, None]
    return delta[n - 1:2 * n - 1]
