"""Muscle-tendon path derivatives shared by the muscle problem and the joint reactions (no solver imports)."""

from __future__ import annotations

import mujoco
import numpy as np

__all__ = ["muscle_lengths_jacobian"]


def muscle_lengths_jacobian(m: mujoco.MjModel, d: mujoco.MjData) -> np.ndarray:
    """dL/dq of every muscle-tendon path, dense (nu, nv), for the current ``d`` (after its position stage)."""
    dense = np.zeros((m.nu, m.nv))
    mujoco.mju_sparse2dense(dense, d.actuator_moment, d.moment_rownnz, d.moment_rowadr, d.moment_colind)
    return dense / m.actuator_gear[:, 0:1]  # actuator_moment = gear * dL/dq for a tendon transmission
