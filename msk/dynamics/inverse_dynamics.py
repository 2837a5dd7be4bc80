"""Inverse dynamics: net generalised forces on the independent dofs, with ground reactions, per frame.

What is computed (per frame, on :attr:`MskModel.analysis_model`):

* ``qfrc_inverse = M(q) qacc + c(q, qvel)`` by ``mj_inverse`` with constraints (knee equalities, joint limits,
  contacts), springs and dampers switched off through ``opt.disableflags`` (set once at build time) and dof
  armature removed: the rigid-body dynamics of the bones only.
* Ground reactions as generalised forces ``J_p^T F + J_r^T T`` at the centre of pressure on the foot body
  (``mj_applyFT``: force plus free torque).
* Reduction to the 20 independent dofs with the coupling matrix: ``tau = G^T (qfrc_inverse - qfrc_grf)``.
  ``tau`` is what muscles and reserve actuators must supply; its first six entries (root dofs) cannot be
  supplied by muscles (internal forces) and are the *residuals*.
* The model's passive joint terms (MyoLeg's dof damping ``-b qvel``; no joint or tendon springs in MyoLeg) are
  NOT in ``tau``; they are reported separately in :attr:`JointLoads.passive_forces` (a numerical damper, not
  anatomy, so by default the muscles are not asked to overcome it).
"""

from __future__ import annotations

from dataclasses import dataclass

import mujoco
import numpy as np

from ..model import ROOT_BODY, MskModel
from ..motion import GroundReaction
from .kinematics import States

__all__ = ["JointLoads", "inverse_dynamics", "set_analysis_state", "ground_reaction_qfrc"]


@dataclass(frozen=True)
class JointLoads:
    """Net generalised forces per frame.

    dof_names: the independent dofs (20 for MyoLeg) (root dofs then coordinates).
    generalized_force: (n, n_dof) [N or N m] required from muscles + reserves (root part = residuals).
    coordinate_names, coordinate_forces: (n, n_coord) [N m] the joint part of ``generalized_force``.
    residual_force: (n, 3) [N] world frame, on the Full Body (pelvis) origin.
    residual_moment: (n, 3) [N m] world frame, about the Full Body origin.
    passive_forces: (n, n_coord) [N m] model passive joint torques (damping), reported, not included above.
    """

    time: np.ndarray
    dof_names: tuple[str, ...]
    generalized_force: np.ndarray
    coordinate_names: tuple[str, ...]
    coordinate_forces: np.ndarray
    residual_force: np.ndarray
    residual_moment: np.ndarray
    passive_forces: np.ndarray

    def __post_init__(self) -> None:
        for name in ("time", "generalized_force", "coordinate_forces", "residual_force", "residual_moment",
                     "passive_forces"):
            a = np.array(getattr(self, name), dtype=np.float64)
            a.setflags(write=False)
            object.__setattr__(self, name, a)


def set_analysis_state(model: MskModel, data: mujoco.MjData, states: States, k: int) -> None:
    """Write frame ``k`` of ``states`` into ``data`` of the analysis model (slides at zero)."""
    idx = model.analysis
    data.qpos[:] = model.analysis_model.qpos0
    data.qvel[:] = 0.0
    data.qacc[:] = 0.0
    data.qpos[idx.qpos] = states.qpos[k]
    data.qvel[idx.dof] = states.qvel[k]
    data.qacc[idx.dof] = states.qacc[k]


def ground_reaction_qfrc(model: MskModel, data: mujoco.MjData, grfs: tuple[GroundReaction, ...], k: int) -> np.ndarray:
    """Generalised force (nv of the analysis model) of the ground reactions at frame ``k`` (kinematics current)."""
    out = np.zeros(model.analysis_model.nv)
    for g in grfs:
        body = model.body_id(g.body, analysis=True)
        mujoco.mj_applyFT(model.analysis_model, data, g.force[k], g.torque[k], g.point[k], body, out)
    return out


def inverse_dynamics(model: MskModel, states: States, ground_reactions: tuple[GroundReaction, ...] = ()
                     ) -> JointLoads:
    """Net generalised forces of ``states`` under ``ground_reactions`` (see module docstring)."""
    for g in ground_reactions:
        model.body_id(g.body)
        if g.n_frames != states.n_frames:
            raise ValueError(f"ground reaction on {g.body} has {g.n_frames} frames, states have {states.n_frames}")
    m = model.analysis_model
    d = mujoco.MjData(m)
    idx = model.analysis
    n = states.n_frames
    g_mat = model.coupling_matrix(states.coordinates)
    tau = np.zeros((n, len(model.dof_names)))
    res_f, res_m = np.zeros((n, 3)), np.zeros((n, 3))
    fb = model.body_id(ROOT_BODY, analysis=True)
    for k in range(n):
        set_analysis_state(model, d, states, k)
        mujoco.mj_inverse(m, d)
        need = d.qfrc_inverse - ground_reaction_qfrc(model, d, ground_reactions, k)
        tau[k] = g_mat[k].T @ need[idx.dof]
        world_from_fb = d.xmat[fb].reshape(3, 3)
        res_f[k] = tau[k, :3]
        res_m[k] = world_from_fb @ tau[k, 3:6]
    base = model.model
    passive_full = -base.dof_damping * states.qvel
    passive = np.einsum("nvi,nv->ni", g_mat, passive_full)[:, 6:]
    return JointLoads(states.time, model.dof_names, tau, model.coordinate_names, tau[:, 6:], res_f, res_m, passive)
