"""Joint reactions: closed form on an inline pendulum with one (wrapping) muscle; slides == Newton-Euler on MyoLeg."""

from __future__ import annotations

import mujoco
import numpy as np
import pytest

from msk.dynamics.joint_reaction import joint_reactions, reaction_maps
from msk.dynamics.kinematics import States
from msk.model import default_model, model_from_xml, subtree_mask
from msk.model.frames import bergmann_from_femur, head_contact_point
from msk.motion import GroundReaction

PENDULUM_MUSCLE = """
<mujoco>
  <option gravity="0 0 -9.81"/>
  <worldbody>
    <body name="Full Body" pos="0 0 1">
      <freejoint name="root"/>
      <body name="pelvis">
        <inertial pos="0 0 0.1" mass="2" diaginertia="0.01 0.01 0.01"/>
        <site name="origin" pos="0 0.12 0.1"/>
        <geom name="wrap" type="cylinder" size="0.04 0.05" pos="0 0.1 0.0" euler="0 90 0" contype="0"
              conaffinity="0" mass="0"/>
        <site name="side" pos="0 0.2 -0.05"/>
        <body name="femur_r">
          <joint name="hip_flexion_r" type="hinge" axis="1 0 0"/>
          <inertial pos="0 0 -0.2" mass="3" diaginertia="0.04 0.03 0.02"/>
          <site name="insertion" pos="0 0.03 -0.3"/>
        </body>
      </body>
    </body>
  </worldbody>
  <tendon>
    <spatial name="m_tendon">
      <site site="origin"/>
      <geom geom="wrap" sidesite="side"/>
      <site site="insertion"/>
    </spatial>
  </tendon>
  <actuator>
    <muscle name="m" tendon="m_tendon" lengthrange="0.2 0.5" force="1000"/>
  </actuator>
</mujoco>
"""


def _states_one(mm, qpos, qvel=None, qacc=None):
    nv = mm.model.nv
    qvel = np.zeros(nv) if qvel is None else qvel
    qacc = np.zeros(nv) if qacc is None else qacc
    coords = qpos[mm.coupling.coord_q][None]
    return States(np.zeros(1), qpos[None], qvel[None], qacc[None], coords, np.zeros_like(coords),
                  np.zeros_like(coords), qvel[None, :6], qacc[None, :6], mm.coordinate_names)


def test_static_pendulum_with_wrapping_muscle_closed_form():
    mm = model_from_xml(PENDULUM_MUSCLE)
    qpos = mm.model.qpos0.copy()
    qpos[7] = 0.3
    st = _states_one(mm, qpos)
    d = mujoco.MjData(mm.model)
    d.qpos[:] = qpos
    mujoco.mj_forward(mm.model, d)
    tendon = mm.model.tendon("m_tendon").id
    assert d.ten_wrapnum[tendon] == 4, "the muscle must wrap over the cylinder in this pose"
    # closed form: R = m_femur (0 - g) - T u, u = unit vector from the insertion to the last tangent point
    pts = d.wrap_xpos.reshape(-1, 3)[d.ten_wrapadr[tendon]:d.ten_wrapadr[tendon] + 4]
    u = (pts[2] - pts[3]) / np.linalg.norm(pts[2] - pts[3])
    tension = 400.0
    expected_world = 3.0 * np.array([0, 0, 9.81]) - tension * u
    femur_from_world = d.xmat[mm.body_id("femur_r")].reshape(3, 3).T
    for method in ("slides", "newton_euler"):
        maps = reaction_maps(mm, st, method=method)
        jr = joint_reactions(mm, maps, np.array([[tension]]))
        np.testing.assert_allclose(jr.hip_r.force_world[0], expected_world, rtol=1e-12, atol=1e-10)
        np.testing.assert_allclose(jr.hip_r.force_femur[0], femur_from_world @ expected_world, atol=1e-10)
    assert jr.knee_r is None and jr.hip_l is None


@pytest.fixture(scope="module")
def mm():
    return default_model()


@pytest.fixture(scope="module")
def gait_like(mm):
    rng = np.random.default_rng(4)
    n = 3
    coords = rng.uniform(-0.3, 0.3, (n, len(mm.coordinate_names)))
    for s in "rl":
        coords[:, mm.coordinate_index(f"knee_angle_{s}")] = rng.uniform(0.1, 1.2, n)
    coords[0, mm.coordinate_index("hip_flexion_r")] = np.radians(95.0)
    root = np.tile([0.0, 0.0, 0.95, 0.99, 0.05, -0.03, 0.1], (n, 1))
    root[:, 3:] /= np.linalg.norm(root[:, 3:], axis=1, keepdims=True)
    root_vel, root_acc = rng.normal(size=(n, 6)), rng.normal(size=(n, 6)) * 3
    nc = len(mm.coordinate_names)
    cvel, cacc = rng.normal(size=(n, nc)) * 2, rng.normal(size=(n, nc)) * 20
    qpos = mm.full_qpos(root, coords)
    qvel, qacc = mm.full_qvel_qacc(coords, root_vel, cvel, root_acc, cacc)
    st = States(np.arange(n) * 0.01, qpos, qvel, qacc, coords, cvel, cacc, root_vel, root_acc, mm.coordinate_names)
    grf = GroundReaction("calcn_r", rng.normal(size=(n, 3)) * 200 + [0, 0, 700], rng.normal(size=(n, 3)) * 0.1,
                         rng.normal(size=(n, 3)) * 5)
    tensions = rng.uniform(0, 800, (n, mm.model.nu))
    return st, (grf,), tensions


@pytest.mark.parametrize("joint", ["hip", "knee"])
def test_slides_equal_newton_euler(mm, gait_like, joint):
    st, grfs, tensions = gait_like
    a = reaction_maps(mm, st, grfs, method="slides")
    b = reaction_maps(mm, st, grfs, method="newton_euler")
    for side in "rl":
        ra, rb = a.get(f"{joint}_{side}"), b.get(f"{joint}_{side}")
        fa, fb = ra.force(tensions), rb.force(tensions)
        assert np.abs(fa - fb).max() < 1e-9 * np.abs(fa).max()
        np.testing.assert_allclose(ra.A, rb.A, atol=1e-12)
    # muscles that do not cross the joint do not load it
    crossing = set(mm.muscles_crossing(f"{joint}_r"))
    others = [i for i, n in enumerate(mm.muscle_names) if n not in crossing]
    assert np.abs(a.get(f"{joint}_r").A[:, :, others]).max() < 1e-12


def test_newton_euler_inertial_sum_matches_mujoco_cfrc_int(mm, gait_like):
    """sum m (a - g) over the tibia subtree == MuJoCo's RNE interaction force on the tibia (no external loads)."""
    from msk.dynamics.inverse_dynamics import set_analysis_state
    from msk.dynamics.joint_reaction import _subtree_inertial_force

    st, _, _ = gait_like
    m = mm.analysis_model
    d = mujoco.MjData(m)
    for k in range(st.n_frames):
        set_analysis_state(mm, d, st, k)
        mujoco.mj_inverse(m, d)
        mujoco.mj_rnePostConstraint(m, d)
        for body in ("tibia_r", "femur_l"):
            b = m.body(body).id
            mine = _subtree_inertial_force(m, d, subtree_mask(m, b))
            np.testing.assert_allclose(mine, d.cfrc_int[b, 3:], rtol=1e-10, atol=1e-9)


def test_knee_components_are_tibia_frame_projections(mm, gait_like):
    """Compressive and shear components are projections on the tibia axes; the world force has the same norm."""
    st, grfs, tensions = gait_like
    jr = joint_reactions(mm, reaction_maps(mm, st, grfs), tensions)
    kr = jr.knee_r
    np.testing.assert_allclose(kr.compressive, -kr.force_tibia[:, 1])
    np.testing.assert_allclose(np.linalg.norm(kr.force_world, axis=1), np.linalg.norm(kr.force_tibia, axis=1))
    # left/right mirror conventions
    assert jr.knee_l.shear_lateral == pytest.approx(-jr.knee_l.force_tibia[:, 2])


def test_report_frames(mm, gait_like):
    st, grfs, tensions = gait_like
    hr = joint_reactions(mm, reaction_maps(mm, st, grfs), tensions, head_radius=0.016).hip_r
    np.testing.assert_allclose(np.linalg.norm(hr.force_pelvis, axis=1), hr.magnitude)
    np.testing.assert_allclose(hr.force_bergmann, hr.force_femur @ bergmann_from_femur("r").T)
    np.testing.assert_allclose(np.linalg.norm(hr.contact_point_femur, axis=1), 0.016)
    assert hr.magnitude_pct_bw == pytest.approx(100 * hr.magnitude / mm.weight)
    assert np.linalg.det(bergmann_from_femur("r")) == pytest.approx(1.0)
    assert np.linalg.det(bergmann_from_femur("l")) == pytest.approx(-1.0)
    # a force pushing the head straight down (femur -y) enters at the top of the head
    np.testing.assert_allclose(head_contact_point(np.array([[0.0, -5.0, 0.0]]), 0.014), [[0.0, 0.014, 0.0]])


def test_report_frames_match_mujoco_body_orientations(mm, gait_like):
    """Frame changes by a second path (the main model's own body rotations, not the maps' stored ones): a
    transposed or swapped rotation keeps every norm, so only this catches it."""
    st, grfs, tensions = gait_like
    jr = joint_reactions(mm, reaction_maps(mm, st, grfs), tensions)
    d = mujoco.MjData(mm.model)
    for side in "rl":
        hr = getattr(jr, f"hip_{side}")
        for k in range(st.n_frames):
            d.qpos[:] = st.qpos[k]
            mujoco.mj_kinematics(mm.model, d)
            world_from_femur = d.xmat[mm.body_id(f"femur_{side}")].reshape(3, 3)
            world_from_pelvis = d.xmat[mm.body_id("pelvis")].reshape(3, 3)
            np.testing.assert_allclose(hr.force_world[k], world_from_femur @ hr.force_femur[k], atol=1e-9)
            np.testing.assert_allclose(hr.force_pelvis[k], world_from_pelvis.T @ hr.force_world[k], atol=1e-9)
            pelvis_from_femur = world_from_pelvis.T @ world_from_femur
            assert not np.allclose(pelvis_from_femur, np.eye(3), atol=0.05)  # the pose really rotates the femur
