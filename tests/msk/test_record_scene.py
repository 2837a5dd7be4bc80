"""Scene extraction from MuJoCo (inline MJCF oracle + MyoLeg consistency) and the scene value checks."""

from __future__ import annotations

import warnings

import mujoco
import numpy as np
import pytest

from msk.record.mujoco_scene import body_meshes, extract_scene
from msk.record.scene import BodyPoses, MusclePaths

# A hinge link carrying an off-centre tetrahedron mesh; a tendon from a world site over a wrapping sphere to a
# site on the link, driven by a motor (tendon transmission).
VERTS = np.array([[0.10, 0.00, 0.00], [0.20, 0.00, 0.00], [0.10, 0.10, 0.00], [0.10, 0.00, 0.10]])
MJCF = f"""
<mujoco>
  <asset><mesh name="tet" vertex="{' '.join(map(str, VERTS.ravel()))}"/></asset>
  <worldbody>
    <site name="origin" pos="-0.3 0 0.5"/>
    <body name="link" pos="0 0 0.5">
      <joint name="hinge" type="hinge" axis="0 1 0"/>
      <geom name="bone" type="mesh" mesh="tet" group="0"/>
      <geom name="wrap" type="sphere" size="0.05" group="3" contype="0" conaffinity="0"/>
      <site name="insertion" pos="0.3 0 0"/>
    </body>
  </worldbody>
  <tendon>
    <spatial name="path"><site site="origin"/><geom geom="wrap"/><site site="insertion"/></spatial>
  </tendon>
  <actuator><motor name="m1" tendon="path"/></actuator>
</mujoco>
"""


@pytest.fixture(scope="module")
def model():
    return mujoco.MjModel.from_xml_string(MJCF)


def test_mesh_in_body_frame_is_the_authored_mesh(model):
    (mesh,) = body_meshes(model)
    assert (mesh.body, mesh.name) == ("link", "bone")
    # MuJoCo re-centres mesh vertices; body_from_mesh must undo it exactly (up to float32 storage)
    in_body = mesh.vertices @ mesh.body_from_mesh[:3, :3].T + mesh.body_from_mesh[:3, 3]
    np.testing.assert_allclose(np.sort(in_body, axis=0), np.sort(VERTS, axis=0), atol=1e-6)


def test_poses_and_paths_closed_form(model):
    angles = np.array([0.0, 0.3, -0.6, 1.2])
    bodies, muscles = extract_scene(model, angles[:, None], np.array([[0.0], [0.5], [1.0], [0.25]]))
    assert bodies.names == ("link",) and muscles.names == ("m1",)
    np.testing.assert_allclose(bodies.world_position[:, 0], np.tile([0, 0, 0.5], (4, 1)), atol=1e-12)
    # hinge about +y by angle a: q = (cos a/2, 0, sin a/2, 0)
    expected_q = np.stack([np.cos(angles / 2), 0 * angles, np.sin(angles / 2), 0 * angles], axis=1)
    np.testing.assert_allclose(bodies.world_quat_wxyz[:, 0], expected_q, atol=1e-12)
    counts = muscles.counts()[:, 0]
    for i, a in enumerate(angles):
        pts = muscles.points[i, 0, : counts[i]]
        # ends: the origin site, and the insertion rotated about y through the hinge at (0, 0, 0.5)
        np.testing.assert_allclose(pts[0], [-0.3, 0, 0.5], atol=1e-12)
        np.testing.assert_allclose(pts[-1], [0.3 * np.cos(a), 0, 0.5 - 0.3 * np.sin(a)], atol=1e-12)
        if counts[i] == 4:  # wrapped: the two tangent points lie on the sphere
            np.testing.assert_allclose(np.linalg.norm(pts[1:3] - [0, 0, 0.5], axis=1), 0.05, atol=1e-9)
        else:
            assert counts[i] == 2
        assert np.all(np.isnan(muscles.points[i, 0, counts[i] :]))
    assert set(counts) == {2, 4}  # the straight line passes through the sphere only when the link folds
    np.testing.assert_array_equal(muscles.activation[:, 0], [0.0, 0.5, 1.0, 0.25])


def test_activation_shape_is_checked(model):
    with pytest.raises(ValueError, match="activation"):
        extract_scene(model, np.zeros((2, 1)), np.zeros((2, 3)))
    with pytest.raises(ValueError, match="qpos"):
        extract_scene(model, np.zeros((2, 2)))


def test_myoleg_paths_start_and_end_at_their_sites():
    from msk.model import load_myoleg_spec

    with warnings.catch_warnings():
        warnings.filterwarnings("ignore", message="Attaching a spec with an empty prefix")
        m = load_myoleg_spec().compile()
    qpos = np.tile(m.qpos0, (2, 1))
    j = mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_JOINT, "hip_flexion_r")
    assert j >= 0
    qpos[1, m.jnt_qposadr[j]] = 1.2
    bodies, muscles = extract_scene(m, qpos)
    assert len(muscles.names) == 80
    assert "femur_r" in bodies.names and "pelvis" in bodies.names
    assert all(mesh.body != "world" for mesh in bodies.meshes)
    d = mujoco.MjData(m)
    d.qpos[:] = qpos[1]
    mujoco.mj_kinematics(m, d)
    counts = muscles.counts()[1]
    for k, name in enumerate(muscles.names):
        t = m.actuator_trnid[mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_ACTUATOR, name), 0]
        first, last = m.wrap_objid[m.tendon_adr[t]], m.wrap_objid[m.tendon_adr[t] + m.tendon_num[t] - 1]
        np.testing.assert_allclose(muscles.points[1, k, 0], d.site_xpos[first], atol=1e-12)
        np.testing.assert_allclose(muscles.points[1, k, counts[k] - 1], d.site_xpos[last], atol=1e-12)


def test_scene_values_refuse_bad_shapes():
    with pytest.raises(ValueError, match="world_quat_wxyz: not unit"):
        BodyPoses(("a",), np.zeros((2, 1, 3)), np.ones((2, 1, 4)))
    with pytest.raises(ValueError, match="unknown body"):
        from msk.record.scene import SceneMesh

        BodyPoses(("a",), np.zeros((1, 1, 3)), np.tile([1.0, 0, 0, 0], (1, 1, 1)),
                  (SceneMesh("b", "m", VERTS, [[0, 1, 2]]),))
    pts = np.zeros((1, 1, 3, 3))
    pts[0, 0, 1] = np.nan
    with pytest.raises(ValueError, match="NaN before a valid point"):
        MusclePaths(("m",), pts, [[0.5]])
    with pytest.raises(ValueError, match=r"activation must lie in \[0, 1\]"):
        MusclePaths(("m",), np.zeros((1, 1, 2, 3)), [[1.5]])
