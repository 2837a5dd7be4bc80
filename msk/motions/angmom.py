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

from ..dynamics.kinematics import states_from_motion
from ..motion import Motion

__all__ = ["angular_momentum_cop_shift", "StrideMomentum", "small_rotation"]


def _periodic(u: np.ndarray, values: np.ndarray) -> CubicSpline:
    return CubicSpline(np.append(u, 1.0), np.concatenate([values, values[:1]]), axis=0, bc_type="periodic")


def angular_momentum_cop_shift(model, u: np.ndarray, coords: np.ndarray, pelvis_position: np.ndarray,
                               world_from_pelvis: np.ndarray, stride: np.ndarray, period: float) -> np.ndarray:
    """[m] (n, 2) world-horizontal CoP shift ``delta`` of a periodic stride sampled on phases ``u`` (uniform,
    [0, 1)); pelvis_position advances by ``stride`` per ``period`` [s]. Evaluated on three cycles (the spline
    derivatives of :func:`msk.dynamics.kinematics.states_from_motion` are not periodic at the ends), the middle
    one kept."""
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


def _ddt(x: np.ndarray, dt: float) -> np.ndarray:
    """Periodic central difference along axis 0."""
    return (np.roll(x, -1, axis=0) - np.roll(x, 1, axis=0)) / (2.0 * dt)


def small_rotation(m: np.ndarray) -> np.ndarray:
    """(..., 3) axial vector of the skew part of (..., 3, 3) matrices: the rotation vector of a rotation close to
    the identity, or the angular velocity of ``dR/dt R^T``."""
    return 0.5 * np.stack([m[..., 2, 1] - m[..., 1, 2], m[..., 0, 2] - m[..., 2, 0], m[..., 1, 0] - m[..., 0, 1]], -1)


class StrideMomentum:
    """Whole-body angular momentum about the centre of mass of a periodic stride on a uniform phase grid.

    ``H = sum_b m_b r_b x v_b + W_b I_b W_b^T w_b`` with ``r_b`` the body's centre of mass relative to the
    whole-body one (world axes), from the pelvis-frame inertial poses of
    :func:`msk.motions.fk.inertial_poses_in_pelvis` and the pelvis rotation: the pelvis translation drops out.
    Time derivatives are periodic central differences (spacing dt). :meth:`linear` gives the first-order change of
    ``dH/dt`` for pelvis-frame body displacements and small rotations (the Gauss-Newton Jacobian of the solver).
    """

    def __init__(self, model, world_from_pelvis: np.ndarray) -> None:
        m = model.model
        self.mass = np.array(m.body_mass)
        self.inertia = np.array(m.body_inertia)
        self.rp = world_from_pelvis

    def evaluate(self, rot: np.ndarray, pos: np.ndarray, dt: float) -> dict:
        mass = self.mass
        pc = np.einsum("b,nbi->ni", mass, pos) / mass.sum()
        r = np.einsum("nij,nbj->nbi", self.rp, pos - pc[:, None])
        v = _ddt(r, dt)
        w = self.rp[:, None] @ rot
        omega = small_rotation(_ddt(w, dt) @ np.swapaxes(w, -1, -2))
        iw = np.einsum("nbij,bj,nbkj,nbk->nbi", w, self.inertia, w, omega)  # W I W^T omega
        h = np.einsum("b,nbi->ni", mass, np.cross(r, v)) + iw.sum(axis=1)
        return dict(h=h, hdot=_ddt(h, dt), r=r, v=v, w=w, omega=omega, iw=iw, dt=dt)

    def linear(self, state: dict, dpos: np.ndarray, dtheta: np.ndarray, bodies: np.ndarray) -> np.ndarray:
        """d(dH/dt) (n, 3, p) for pelvis-frame displacements ``dpos`` (n, k, 3, p) of the centres of mass of
        ``bodies`` (k indices) and small rotations ``dtheta`` (n, k, 3, p) (pelvis axes) of their frames; every
        other body is held fixed relative to the pelvis.

        The whole-body CoM moves too, but that drops out: ``sum m_b r_b = sum m_b v_b = 0`` about the CoM, so
        only the moving bodies' own displacements count."""
        dt = state["dt"]
        mk = self.mass[bodies]
        dr = np.einsum("nij,nkjp->nkip", self.rp, dpos)
        r, v = state["r"][:, bodies, :, None], state["v"][:, bodies, :, None]
        dh = np.einsum("k,nkip->nip", mk, np.cross(dr, v, axis=2) + np.cross(r, _ddt(dr, dt), axis=2))
        a = np.einsum("nij,nkjp->nkip", self.rp, dtheta)  # small world rotations
        w = state["w"][:, bodies]
        iw_full = np.einsum("nkij,kj,nklj->nkil", w, self.inertia[bodies], w)
        dh += np.einsum("nkip->nip", np.cross(a, state["iw"][:, bodies, :, None], axis=2)
                        + np.einsum("nkij,nkjp->nkip", iw_full, _ddt(a, dt)))
        return _ddt(dh, dt)
