"""Motions on a flat, planted foot: the pelvis pose follows exactly from the foot pose and the leg's kinematics.

With the foot flat on the floor and still (``world_from_calcn`` fixed), the pelvis pose is
``world_from_pelvis = world_from_calcn @ inv(pelvis_from_calcn(q))`` (MuJoCo forward kinematics of the leg), so the
foot can neither slide nor penetrate, whatever the joint angles. The whole-body centre of mass follows with the
model's mass properties (:func:`com_world`).
"""

from __future__ import annotations

import mujoco
import numpy as np

from ..dynamics.kinematics import pelvis_offset
from ..motion import WORLD_FROM_OPENSIM
from .fk import poses_in_pelvis

__all__ = ["pelvis_on_planted_foot", "com_world", "NEUTRAL_FOOT", "WorldFK"]

#: world_from_calcn of a flat foot pointing forward (-y world): the calcn frame at the neutral pose.
NEUTRAL_FOOT = WORLD_FROM_OPENSIM


def pelvis_on_planted_foot(model, coords: np.ndarray, side: str, calcn_pos: np.ndarray,
                           world_from_calcn: np.ndarray = NEUTRAL_FOOT) -> tuple[np.ndarray, np.ndarray]:
    """Pelvis positions [m] (n, 3) and ``world_from_pelvis`` (n, 3, 3) that keep the ``side`` foot planted.

    coords: (n, 14) model coordinates; calcn_pos: [m] (3,) world position of the calcn origin.
    """
    rot, pos = poses_in_pelvis(model, coords, (f"calcn_{side}",))
    pelvis_from_calcn, calcn_in_pelvis = rot[:, 0], pos[:, 0]
    world_from_pelvis = world_from_calcn @ np.swapaxes(pelvis_from_calcn, 1, 2)
    position = calcn_pos - np.einsum("nij,nj->ni", world_from_pelvis, calcn_in_pelvis)
    return position, world_from_pelvis


def com_world(model, coords: np.ndarray, position: np.ndarray, world_from_pelvis: np.ndarray) -> np.ndarray:
    """[m] (n, 3) whole-body centre of mass in the world for the given pelvis poses and coordinates."""
    m = model.model
    d = mujoco.MjData(m)
    fb_from_pelvis, pelvis_in_fb = pelvis_offset(model)
    out = np.empty((coords.shape[0], 3))
    quat = np.zeros(4)
    for k in range(coords.shape[0]):
        world_from_fb = world_from_pelvis[k] @ fb_from_pelvis.T
        mujoco.mju_mat2Quat(quat, world_from_fb.ravel())
        root = np.concatenate([position[k] - world_from_fb @ pelvis_in_fb, quat])
        d.qpos[:] = model.full_qpos(root[None], coords[k:k + 1])[0]
        mujoco.mj_kinematics(m, d)
        mujoco.mj_comPos(m, d)
        out[k] = d.subtree_com[0]
    return out


class WorldFK:
    """One-frame forward kinematics in the world: body poses and the whole-body centre of mass."""

    def __init__(self, model, bodies: tuple[str, ...]) -> None:
        self.model = model
        self.data = mujoco.MjData(model.model)
        self.fb_from_pelvis, self.pelvis_in_fb = pelvis_offset(model)
        self.ids = [model.body_id(b) for b in bodies]
        self._quat = np.zeros(4)

    def __call__(self, coords: np.ndarray, position: np.ndarray, world_from_pelvis: np.ndarray):
        """(rotations (k, 3, 3), origins (k, 3), centre of mass (3,)) for coords (14,) and the pelvis pose."""
        m, d = self.model.model, self.data
        world_from_fb = world_from_pelvis @ self.fb_from_pelvis.T
        mujoco.mju_mat2Quat(self._quat, world_from_fb.ravel())
        root = np.concatenate([position - world_from_fb @ self.pelvis_in_fb, self._quat])
        d.qpos[:] = self.model.full_qpos(root[None], coords[None])[0]
        mujoco.mj_kinematics(m, d)
        mujoco.mj_comPos(m, d)
        return d.xmat[self.ids].reshape(-1, 3, 3).copy(), d.xpos[self.ids].copy(), d.subtree_com[0].copy()
