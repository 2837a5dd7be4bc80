"""Inverse dynamics oracles: the one-hinge pendulum, whole-body balance with a matching ground reaction."""

from __future__ import annotations

import mujoco
import numpy as np
import pytest

from msk.dynamics.inverse_dynamics import inverse_dynamics
from msk.dynamics.kinematics import States
from msk.model import default_model, model_from_xml
from msk.motion import GroundReaction

PENDULUM = """
<mujoco>
  <option gravity="0 0 -9.81"/>
  <worldbody>
    <body name="Full Body" pos="0 0 1">
      <freejoint name="root"/>
      <body name="pelvis">
        <inertial pos="0 0 0.1" mass="2" diaginertia="0.01 0.01 0.01"/>
        <body name="femur_r">
          <joint name="hip_flexion_r" type="hinge" axis="1 0 0" damping="0.5" armature="0.01"/>
          <inertial pos="0 0 -0.2" mass="3" diaginertia="0.04 0.03 0.02"/>
        </body>
      </body>
    </body>
  </worldbody>
</mujoco>
"""
M_FEMUR, L_COM, I_XX, G = 3.0, 0.2, 0.04, 9.81


def _pendulum_states(mm, q, qd, qdd):
    n = q.size
    m = mm.model
    qpos = np.tile(m.qpos0, (n, 1))
    qpos[:, 7] = q
    qvel, qacc = np.zeros((n, m.nv)), np.zeros((n, m.nv))
    qvel[:, 6], qacc[:, 6] = qd, qdd
    z = np.zeros((n, 6))
    return States(np.arange(n) * 0.01, qpos, qvel, qacc, q[:, None], qd[:, None], qdd[:, None], z, z,
                  mm.coordinate_names)


def test_one_hinge_pendulum_closed_form():
    mm = model_from_xml(PENDULUM)
    rng = np.random.default_rng(0)
    q, qd, qdd = rng.uniform(-2, 2, 7), rng.uniform(-3, 3, 7), rng.uniform(-20, 20, 7)
    loads = inverse_dynamics(mm, _pendulum_states(mm, q, qd, qdd))
    tau = (I_XX + M_FEMUR * L_COM**2) * qdd + M_FEMUR * G * L_COM * np.sin(q)  # armature excluded by design
    np.testing.assert_allclose(loads.coordinate_forces[:, 0], tau, rtol=1e-12, atol=1e-12)
    np.testing.assert_allclose(loads.passive_forces[:, 0], -0.5 * qd, rtol=1e-14)
    # residual on the fixed root = total force needed to move the femur COM and hold both bodies up
    a_com = np.c_[np.zeros(7), L_COM * (np.cos(q) * qdd - np.sin(q) * qd**2),
                  L_COM * (np.sin(q) * qdd + np.cos(q) * qd**2)]
    expected = M_FEMUR * a_com + np.array([0, 0, (M_FEMUR + 2.0) * G])
    np.testing.assert_allclose(loads.residual_force, expected, rtol=1e-12, atol=1e-10)


@pytest.fixture(scope="module")
def mm():
    return default_model()


def _myoleg_states(mm, rng, lin_acc):
    m = mm.model
    coords = rng.uniform(-0.2, 0.2, (1, len(mm.coordinate_names)))
    coords[0, mm.coordinate_index("knee_angle_r")] = 0.4
    root = np.r_[0.1, -0.2, 0.95, 1.0, 0.05, -0.03, 0.02]
    root[3:] /= np.linalg.norm(root[3:])
    qpos = mm.full_qpos(root[None], coords)
    z6, zc = np.zeros((1, 6)), np.zeros((1, len(mm.coordinate_names)))
    root_acc = np.r_[lin_acc, 0.0, 0.0, 0.0][None]
    qvel, qacc = mm.full_qvel_qacc(coords, z6, zc, root_acc, zc)
    assert qpos.shape == (1, m.nq)
    return States(np.zeros(1), qpos, qvel, qacc, coords, zc, zc, z6, root_acc, mm.coordinate_names)


@pytest.mark.parametrize("lin_acc", [np.zeros(3), np.array([1.5, -0.7, 2.0])])
def test_matching_ground_reaction_leaves_no_residual(mm, lin_acc):
    """Pure translation with acceleration a: whole-body dynamics = M (a - g) at the COM; a GRF equal to it at the
    COM (applied on the right foot) balances the pelvis exactly."""
    rng = np.random.default_rng(1)
    st = _myoleg_states(mm, rng, lin_acc)
    d = mujoco.MjData(mm.model)
    d.qpos[:] = st.qpos[0]
    mujoco.mj_forward(mm.model, d)
    com = d.subtree_com[0].copy()
    force = mm.mass * (lin_acc - mm.model.opt.gravity)
    grf = GroundReaction("calcn_r", force[None], com[None], np.zeros((1, 3)))
    loads = inverse_dynamics(mm, st, (grf,))
    assert np.abs(loads.residual_force).max() < 1e-9 * mm.weight
    assert np.abs(loads.residual_moment).max() < 1e-9 * mm.weight
    # without the ground reaction the residual is the whole weight (and inertia) of the body
    bare = inverse_dynamics(mm, st)
    np.testing.assert_allclose(bare.residual_force[0], force, rtol=1e-12)


def test_reduced_forces_do_virtual_work_of_full_forces(mm):
    """tau_indep . v_indep == tau_full . v_full for any independent velocity (G^T reduction)."""
    rng = np.random.default_rng(2)
    st = _myoleg_states(mm, rng, np.zeros(3))
    loads = inverse_dynamics(mm, st)
    v = rng.normal(size=len(mm.dof_names))
    g = mm.coupling_matrix(st.coordinates)[0]
    d = mujoco.MjData(mm.analysis_model)
    from msk.dynamics.inverse_dynamics import set_analysis_state

    set_analysis_state(mm, d, st, 0)
    mujoco.mj_inverse(mm.analysis_model, d)
    full = d.qfrc_inverse[mm.analysis.dof]
    assert loads.generalized_force[0] @ v == pytest.approx(full @ (g @ v), rel=1e-12)


def test_residual_moment_is_world_frame_about_the_root_origin(mm):
    """A ground force F at p with free torque T lowers the residual by F and by (p - o) x F + T (world, o = origin)."""
    rng = np.random.default_rng(5)
    st = _myoleg_states(mm, rng, np.array([0.3, 0.1, -0.2]))
    d = mujoco.MjData(mm.model)
    d.qpos[:] = st.qpos[0]
    mujoco.mj_kinematics(mm.model, d)
    origin = d.xpos[mm.body_id("Full Body")].copy()
    assert np.abs(d.xmat[mm.body_id("Full Body")].reshape(3, 3) - np.eye(3)).max() > 0.05  # root is rotated
    f, p, t = np.array([30.0, -50.0, 700.0]), origin + [0.1, -0.05, -0.9], np.array([2.0, -3.0, 5.0])
    bare = inverse_dynamics(mm, st)
    loaded = inverse_dynamics(mm, st, (GroundReaction("toes_l", f[None], p[None], t[None]),))
    np.testing.assert_allclose(bare.residual_force - loaded.residual_force, f[None], rtol=1e-12)
    np.testing.assert_allclose(bare.residual_moment - loaded.residual_moment, (np.cross(p - origin, f) + t)[None],
                               rtol=1e-10, atol=1e-9)
