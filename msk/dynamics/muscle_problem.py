"""Muscle arrays of static optimisation (:class:`msk.dynamics.so_problem.MuscleProblem`) from the model and the states.

Per frame, on the analysis model (same muscle paths as the base model):

* moment arms: ``-dL/dq`` from ``data.actuator_moment`` (sparse, expanded with ``mju_sparse2dense``; MyoLeg's
  muscle gear is 1, so actuator length = tendon length), reduced to the independent coordinates with the knee
  coupling ``G^T`` (so the patella and the dependent knee dofs contribute to ``knee_angle``).
* force: MuJoCo's muscle force is linear in activation, ``F = gain(L, V) a + bias(L, V)`` with MuJoCo's sign
  (negative = tension); tension ``T = force_gain a + force_passive`` with ``force_gain = -gain >= 0`` and
  ``force_passive = -bias``, from ``mju_muscleGain`` / ``mju_muscleBias`` at the frame's length and velocity.
* max_force: the maximum isometric force F0 (``gainprm[2]``, or ``gainprm[3] / acc0`` when it is negative,
  MuJoCo's rule); the length ranges are MyoLeg's own (never recomputed).
"""

from __future__ import annotations

import mujoco
import numpy as np

from ..model import MskModel
from ..model.muscle_paths import muscle_lengths_jacobian
from .inverse_dynamics import JointLoads, set_analysis_state
from .kinematics import States
from .so_problem import MuscleProblem

__all__ = ["MuscleProblem", "build_muscle_problem", "max_isometric_force", "muscle_frame"]


def max_isometric_force(m: mujoco.MjModel) -> np.ndarray:
    """[N] F0 of every actuator, shape (nu,)."""
    f0 = np.array(m.actuator_gainprm[:, 2], dtype=float)
    auto = f0 < 0
    f0[auto] = m.actuator_gainprm[auto, 3] / m.actuator_acc0[auto]
    return f0


def muscle_frame(m: mujoco.MjModel, d: mujoco.MjData) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """(dL/dq dense (nu, nv), force_gain (nu,), force_passive (nu,)) for the current ``d`` (after mj_forward)."""
    dldq = muscle_lengths_jacobian(m, d)
    gear = m.actuator_gear[:, 0:1]
    gain = np.empty(m.nu)
    bias = np.empty(m.nu)
    for i in range(m.nu):
        length, vel = d.actuator_length[i], d.actuator_velocity[i]
        gain[i] = mujoco.mju_muscleGain(length, vel, m.actuator_lengthrange[i], m.actuator_acc0[i],
                                        m.actuator_gainprm[i, :9])
        bias[i] = mujoco.mju_muscleBias(length, m.actuator_lengthrange[i], m.actuator_acc0[i],
                                        m.actuator_biasprm[i, :9])
    # actuator force = gear * (gain * act + bias) acts along the tendon; tension is its negative
    return dldq, -gain * gear[:, 0], -bias * gear[:, 0]


def build_muscle_problem(model: MskModel, states: States, loads: JointLoads, *,
                         include_joint_damping: bool = False) -> MuscleProblem:
    """Static-optimisation arrays for every frame of ``states``.

    target = ``loads.coordinate_forces`` [N m]; with ``include_joint_damping`` the muscles must also overcome the
    model's passive dof damping (``target - loads.passive_forces``). The model's upper-body coordinates
    (:attr:`MskModel.torque_coordinates`) get ideal torque actuators instead of reserves.
    """
    m = model.analysis_model
    d = mujoco.MjData(m)
    idx = model.analysis
    n, nc, nm = states.n_frames, len(model.coordinate_names), m.nu
    g_mat = model.coupling_matrix(states.coordinates)
    arms = np.zeros((n, nc, nm))
    gain, passive = np.zeros((n, nm)), np.zeros((n, nm))
    for k in range(n):
        set_analysis_state(model, d, states, k)
        mujoco.mj_forward(m, d)
        dldq, gain[k], passive[k] = muscle_frame(m, d)
        arms[k] = -(g_mat[k].T @ dldq[:, idx.dof].T)[6:]
    target = loads.coordinate_forces - (loads.passive_forces if include_joint_damping else 0.0)
    return MuscleProblem(model.coordinate_names, model.muscle_names, arms, gain, passive, target,
                         max_isometric_force(m), model.torque_coordinates)
