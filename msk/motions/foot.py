"""The foot's sole as a smooth convex rocker, and rolling without slip on the floor.

Sole
----
The sole is a convex curve in the sagittal (x-y) plane of the ``calcn`` body frame (x toward the toes, y up at
the neutral pose), at the foot's mid-line. It is defined by its radius of curvature as a function of the foot
pitch ``psi`` (rotation of the foot about its lateral axis, positive = toes up): a heel pad (radius
``HEEL_RADIUS``), a nearly flat mid-foot (a large radius concentrated around psi = 0, so the whole length from
the heel bottom to the toe pads touches within ~2 mm when the foot is flat) and the toe pads (``TOE_RADIUS``).
The point of the sole in contact at pitch psi is where its tangent is horizontal:
``c(psi) = c(0) - int_0^psi rho(u) (cos u, -sin u) du``. Because rho > 0 and smooth, c(psi) is smooth, so a foot
that rolls heel -> flat -> toe moves smoothly (no pivot jumps, no velocity kinks).

The heel and toe ends are read from the model's foot meshes (lowest mesh points near each end), so the sole
follows a scaled foot.

Rolling without slip
--------------------
The sole's contact point is a material point with zero velocity: for foot pose (R, p) ``p' = -omega x (R c)``.
Equivalently the world contact point moves by ``R dc`` (the geometric roll), which :func:`roll` integrates with
the trapezoid rule; the floor height of the contact point stays zero because ``R dc`` is horizontal.
"""

from __future__ import annotations

from dataclasses import dataclass

import mujoco
import numpy as np
from scipy.interpolate import CubicSpline

__all__ = ["Sole", "sole_of", "roll", "HEEL_RADIUS", "TOE_RADIUS"]

HEEL_RADIUS = 0.025  # [m] heel-pad radius of curvature (order of the calcaneal tuberosity + pad)
TOE_RADIUS = 0.012  # [m] toe-pad radius
_FLAT_SIGMA = 0.04  # [rad] width (1 sd) of the pitch band over which the flat mid-foot is in contact (~2.3 deg)


@dataclass(frozen=True)
class Sole:
    """Rocker sole of one foot, in the ``calcn`` frame.

    heel, toe: [m] (x, y) in the calcn frame of the sole's heel and toe ends of the flat part.
    z: [m] lateral (calcn z) offset of the sole plane.
    """

    heel: np.ndarray
    toe: np.ndarray
    z: float
    _spline: CubicSpline

    def point(self, psi) -> np.ndarray:
        """[m] contact point in the calcn frame for foot pitch ``psi`` [rad], shape psi.shape + (3,)."""
        psi = np.clip(np.asarray(psi, dtype=np.float64), -np.pi / 2, np.pi / 2)
        xy = self._spline(psi)
        return np.concatenate([xy, np.full(psi.shape + (1,), self.z)], axis=-1)

    def curve(self, n: int = 101) -> np.ndarray:
        """[m] points along the whole sole (heel end to toe end), calcn frame, shape (n, 3)."""
        return self.point(np.linspace(np.pi / 2, -np.pi / 2, n))

    def contact(self, world_from_calcn: np.ndarray) -> np.ndarray:
        """[m] lowest point of the sole (calcn frame), shape (n, 3), for orientations of shape (n, 3, 3)."""
        down = -world_from_calcn[:, 2, :]  # world -z in the calcn frame (rows of R^T ... = R[2, :])
        psi = np.arctan2(-down[:, 0], -down[:, 1])
        return self.point(psi)


def _rho(psi: np.ndarray, flat_radius: float) -> np.ndarray:
    ends = TOE_RADIUS + (HEEL_RADIUS - TOE_RADIUS) * 0.5 * (1.0 + np.tanh(psi / 0.02))
    return ends + flat_radius * np.exp(-0.5 * (psi / _FLAT_SIGMA) ** 2)


def _integrate(psi: np.ndarray, flat_radius: float) -> np.ndarray:
    """(x, y) of c(psi) - c(0) by the trapezoid rule on the grid ``psi`` (which contains 0)."""
    f = _rho(psi, flat_radius)[:, None] * np.stack([-np.cos(psi), np.sin(psi)], axis=1)
    cum = np.concatenate([[[0.0, 0.0]], np.cumsum(0.5 * (f[1:] + f[:-1]) * np.diff(psi)[:, None], axis=0)])
    i0 = int(np.argmin(np.abs(psi)))
    return cum - cum[i0]


def make_sole(heel: np.ndarray, toe: np.ndarray, z: float) -> Sole:
    """Sole whose flat part runs from ``heel`` to ``toe`` ((x, y), calcn frame; the lower y is the sole line)."""
    heel, toe = np.asarray(heel, dtype=float), np.asarray(toe, dtype=float)
    psi = np.linspace(-np.pi / 2, np.pi / 2, 4001)
    edge = 3.0 * _FLAT_SIGMA
    i_h, i_t = int(np.argmin(np.abs(psi - edge))), int(np.argmin(np.abs(psi + edge)))
    # span of the flat part is linear in the flat radius: choose it so the flat part spans heel -> toe.
    s0 = _integrate(psi, 0.0)
    s1 = _integrate(psi, 1.0) - s0
    length = toe[0] - heel[0]
    flat = (length - (s0[i_t, 0] - s0[i_h, 0])) / (s1[i_t, 0] - s1[i_h, 0])
    xy = _integrate(psi, flat)
    x_shift = 0.5 * (heel[0] + toe[0]) - 0.5 * (xy[i_h, 0] + xy[i_t, 0])
    xy = xy + np.array([x_shift, min(heel[1], toe[1])])
    return Sole(heel, toe, float(z), CubicSpline(psi, xy, axis=0))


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


def roll(sole: Sole, world_from_calcn: np.ndarray, start_xy: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Roll the foot without slip through orientations ``world_from_calcn`` (n, 3, 3) from contact ``start_xy``.

    Returns (contact point in calcn frame (n, 3), calcn origin in the world (n, 3)); the contact point is on the
    floor (z = 0) at every frame. Second-order accurate in the orientation step (use a fine grid).
    """
    c = sole.contact(world_from_calcn)
    rc = np.einsum("nij,nj->ni", world_from_calcn, c)
    step = np.einsum("nij,nj->ni", 0.5 * (world_from_calcn[1:] + world_from_calcn[:-1]), np.diff(c, axis=0))
    step[:, 2] = 0.0  # horizontal by construction; drop the O(h^2) vertical part of the trapezoid
    cw = np.concatenate([[np.array([start_xy[0], start_xy[1], 0.0])], step]).cumsum(axis=0)
    return c, cw - rc
