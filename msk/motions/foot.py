"""The foot's sole as a convex rocker (heel arc, flat mid-foot, toe arc), and rolling without slip on the floor.

Sole
----
The sole is a convex curve in the sagittal (x-y) plane of the ``calcn`` body frame (x toward the toes, y up at
the neutral pose), at the foot's mid-line: a flat segment from the heel pad to the toe pads, closed by a heel
arc of radius :data:`HEEL_RADIUS` (centred near the ankle joint, Perry's *heel rocker*: rolling on it carries the
ankle forward without lifting or dropping it) and a toe arc of radius :data:`TOE_RADIUS` (the *forefoot rocker*
about the metatarsal heads). At foot pitch ``psi`` (rotation about the foot's lateral axis, toes up positive) the
point of the sole in contact is where its tangent is horizontal: on the heel arc for psi > 0, on the toe arc for
psi < 0; a flat foot (psi = 0) touches along the whole segment, and its motion does not depend on which of its
points is taken. The gait generator holds psi exactly at zero in mid-stance and leaves zero with zero rate and
acceleration, so the switch from heel to toe pivot is smooth to second order (a large-radius rocker instead would
need the foot to turn slowly while its contact runs along the sole, or the body accelerates by ~rho psi'^2).

The heel and toe ends are read from the model's foot meshes (lowest mesh points near each end), so the sole
follows a scaled foot.

Rolling without slip
--------------------
The contact point is a material point with zero velocity: for foot pose (R, p) ``p' = -omega x (R c)``.
Equivalently the world contact point moves by ``R dc`` (the geometric roll, including the jump between the
ends of a flat foot), which :func:`roll` integrates with the trapezoid rule; the contact point stays on the floor.
"""

from __future__ import annotations

from dataclasses import dataclass

import mujoco
import numpy as np

__all__ = ["Sole", "sole_of", "make_sole", "roll", "HEEL_RADIUS", "TOE_RADIUS"]

HEEL_RADIUS = 0.06  # [m] heel rocker radius: heel pad to ankle joint distance in MyoLeg (~0.062 m)
TOE_RADIUS = 0.012  # [m] toe-pad radius under the metatarsal heads / toes


@dataclass(frozen=True)
class Sole:
    """Rocker sole of one foot, in the ``calcn`` frame.

    heel, toe: [m] (x, y) in the calcn frame of the ends of the flat part (y: the sole line, shared).
    z: [m] lateral (calcn z) offset of the sole plane.
    """

    heel: np.ndarray
    toe: np.ndarray
    z: float

    def point(self, psi, toe_when_flat=False) -> np.ndarray:
        """[m] contact point in the calcn frame for foot pitch ``psi`` [rad], shape psi.shape + (3,).

        toe_when_flat: (broadcastable to psi) which end to report for a flat foot (|psi| < 1e-9 rad), where
        every point of the flat part touches; default the heel.
        """
        psi = np.clip(np.asarray(psi, dtype=np.float64), -np.pi / 2, np.pi / 2)
        flat = np.abs(psi) < 1e-9
        up = np.where(flat, ~np.broadcast_to(np.asarray(toe_when_flat, dtype=bool), psi.shape), psi >= 0.0)
        radius = np.where(up, HEEL_RADIUS, TOE_RADIUS)
        end_x = np.where(up, self.heel[0], self.toe[0])
        x = end_x - radius * np.sin(psi)
        y = self.heel[1] + radius * (1.0 - np.cos(psi))
        return np.stack([x, y, np.full(psi.shape, self.z)], axis=-1)

    def curve(self, n: int = 101) -> np.ndarray:
        """[m] points along the whole sole (heel end to toe end), calcn frame, shape (n, 3)."""
        return self.point(np.linspace(np.pi / 2, -np.pi / 2, n))

    def contact(self, world_from_calcn: np.ndarray, toe_when_flat=False) -> np.ndarray:
        """[m] lowest point of the sole (calcn frame), shape (n, 3), for orientations of shape (n, 3, 3)."""
        down = -world_from_calcn[:, 2, :]  # world -z in the calcn frame
        return self.point(np.arctan2(-down[:, 0], -down[:, 1]), toe_when_flat)


def make_sole(heel: np.ndarray, toe: np.ndarray, z: float) -> Sole:
    """Sole whose flat part runs from ``heel`` to ``toe`` ((x, y), calcn frame; the lower y is the sole line)."""
    line = min(float(heel[1]), float(toe[1]))
    return Sole(np.array([heel[0], line]), np.array([toe[0], line]), float(z))


def sole_of(model, side: str) -> Sole:
    """Sole of the ``side`` foot of an :class:`~msk.model.MskModel`, from the calcn and toes meshes at qpos0."""
    m = model.model
    d = mujoco.MjData(m)
    mujoco.mj_kinematics(m, d)
    calcn, toes = model.body_id(f"calcn_{side}"), model.body_id(f"toes_{side}")
    world_from_calcn, calcn_pos = d.xmat[calcn].reshape(3, 3), d.xpos[calcn]
    pts = []
    for g in range(m.ngeom):
        if m.geom_type[g] == mujoco.mjtGeom.mjGEOM_MESH and m.geom_bodyid[g] in (calcn, toes):
            mid = m.geom_dataid[g]
            v = m.mesh_vert[m.mesh_vertadr[mid]:m.mesh_vertadr[mid] + m.mesh_vertnum[mid]]
            world = v @ d.geom_xmat[g].reshape(3, 3).T + d.geom_xpos[g]
            pts.append((world - calcn_pos) @ world_from_calcn)
    if not pts:
        raise ValueError(f"no foot meshes on calcn_{side}/toes_{side} to place the sole")
    p = np.vstack(pts)
    x0, x1 = p[:, 0].min(), p[:, 0].max()
    span = x1 - x0
    heel_band = p[p[:, 0] < x0 + 0.15 * span]
    toe_band = p[p[:, 0] > x1 - 0.15 * span]
    heel = heel_band[np.argmin(heel_band[:, 1]), :2]
    toe = toe_band[np.argmin(toe_band[:, 1]), :2]
    z = float(np.median(p[p[:, 1] < min(heel[1], toe[1]) + 0.01, 2]))
    return make_sole(heel, toe, z)


def roll(sole: Sole, world_from_calcn: np.ndarray, start_xy: np.ndarray,
         toe_when_flat=False) -> tuple[np.ndarray, np.ndarray]:
    """Roll the foot without slip through orientations ``world_from_calcn`` (n, 3, 3) from contact ``start_xy``.

    Returns (contact point in calcn frame (n, 3), calcn origin in the world (n, 3)); the contact point is on the
    floor (z = 0) at every frame. Second-order accurate in the orientation step (use a fine grid).
    """
    c = sole.contact(world_from_calcn, toe_when_flat)
    rc = np.einsum("nij,nj->ni", world_from_calcn, c)
    step = np.einsum("nij,nj->ni", 0.5 * (world_from_calcn[1:] + world_from_calcn[:-1]), np.diff(c, axis=0))
    step[:, 2] = 0.0  # horizontal by construction; drop the O(h^2) vertical part of the trapezoid
    cw = np.concatenate([[np.array([start_xy[0], start_xy[1], 0.0])], step]).cumsum(axis=0)
    return c, cw - rc
