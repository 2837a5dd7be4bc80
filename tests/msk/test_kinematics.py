"""Kinematics: analytic sinusoids recover analytic qvel/qacc; pelvis pose maps to the free joint."""

from __future__ import annotations

import mujoco
import numpy as np
import pytest
from scipy.spatial.transform import Rotation

from msk.dynamics.kinematics import is_periodic, states_from_motion
from msk.errors import UnknownCoordinateError
from msk.model import default_model
from msk.motion import Motion


@pytest.fixture(scope="module")
def mm():
    return default_model()


def _rot(axis, angle):
    axis = np.asarray(axis, float) / np.linalg.norm(axis)
    k = np.array([[0, -axis[2], axis[1]], [axis[2], 0, -axis[0]], [-axis[1], axis[0], 0]])
    return np.eye(3) + np.sin(angle) * k + (1 - np.cos(angle)) * k @ k


def _sine_motion(mm, t):
    w = 2 * np.pi * 1.0
    names = ("hip_flexion_r", "knee_angle_r", "hip_adduction_l")
    amp = np.array([0.5, 0.6, 0.1])
    off = np.array([0.2, 0.7, 0.0])
    coords = off + amp * np.sin(w * t)[:, None]
    axis = np.array([0.3, -0.5, 0.8]) / np.linalg.norm([0.3, -0.5, 0.8])
    base = _rot([0, 0, 1], 0.4)
    angle = 0.3 * np.sin(w * t)
    world_from_pelvis = np.array([_rot(axis, a) for a in angle]) @ base
    pos = np.c_[0.1 * np.sin(w * t), 0.05 * np.cos(w * t), 0.9 + 0.02 * np.sin(2 * w * t)]
    motion = Motion(t, names, coords, pos, world_from_pelvis)
    truth = dict(w=w, amp=amp, off=off, axis=axis, names=names, angle_amp=0.3)
    return motion, truth


def test_sinusoids_recover_analytic_derivatives(mm):
    t = np.linspace(0.0, 1.0, 401)
    motion, tr = _sine_motion(mm, t)
    st = states_from_motion(mm, motion)
    w, inner = tr["w"], slice(20, -20)
    for k, name in enumerate(tr["names"]):
        i = mm.coordinate_index(name)
        np.testing.assert_allclose(st.coordinate_vel[inner, i], tr["amp"][k] * w * np.cos(w * t[inner]), atol=1e-4)
        np.testing.assert_allclose(st.coordinate_acc[inner, i], -tr["amp"][k] * w**2 * np.sin(w * t[inner]),
                                   atol=2e-2 * tr["amp"][k] * w**2)
    # rotation about a fixed world axis: world angular velocity = axis * dangle/dt, body rate = R^T of that
    world_from_fb = Rotation.from_quat(st.qpos[:, 3:7], scalar_first=True).as_matrix()
    ang_rate = tr["angle_amp"] * w * np.cos(w * t)
    ang_acc = -tr["angle_amp"] * w**2 * np.sin(w * t)
    om_body = np.einsum("nji,j->ni", world_from_fb, tr["axis"]) * ang_rate[:, None]
    al_body = np.einsum("nji,j->ni", world_from_fb, tr["axis"]) * ang_acc[:, None]
    np.testing.assert_allclose(st.qvel[inner, 3:6], om_body[inner], atol=1e-4)
    np.testing.assert_allclose(st.qacc[inner, 3:6], al_body[inner], atol=2e-2 * tr["angle_amp"] * w**2)
    # dependent knee dofs: velocity is the chain rule through the polynomial; check against finite differences
    dv = np.zeros(mm.model.nv)
    k = 200
    mujoco.mj_differentiatePos(mm.model, dv, t[k + 1] - t[k - 1], st.qpos[k - 1], st.qpos[k + 1])
    np.testing.assert_allclose(dv, st.qvel[k], atol=2e-3 * np.abs(st.qvel[k]).max())


def test_one_cycle_of_a_periodic_motion_gets_cycle_derivatives_at_its_ends(mm):
    """One period of the sinusoids, the pelvis walking 1.2 m per cycle: the first and last frames get the analytic
    velocities and accelerations too (the neighbouring cycles pad the splines); half a period is not periodic."""
    t = np.linspace(0.0, 1.0, 201)
    motion, tr = _sine_motion(mm, t)
    walking = Motion(t, motion.coordinate_names, motion.coordinates,
                     motion.pelvis_position + np.outer(t, [0.0, -1.2, 0.0]), motion.pelvis_rotation)
    assert is_periodic(walking)
    assert not is_periodic(Motion(t[:101], motion.coordinate_names, motion.coordinates[:101],
                                  motion.pelvis_position[:101], motion.pelvis_rotation[:101]))
    st = states_from_motion(mm, walking)
    w = tr["w"]
    ends = [0, 1, -2, -1]
    for k, name in enumerate(tr["names"]):
        i = mm.coordinate_index(name)
        np.testing.assert_allclose(st.coordinate_vel[ends, i], tr["amp"][k] * w * np.cos(w * t[ends]), atol=1e-4)
        np.testing.assert_allclose(st.coordinate_acc[ends, i], -tr["amp"][k] * w**2 * np.sin(w * t[ends]),
                                   atol=1e-3 * tr["amp"][k] * w**2)
    np.testing.assert_allclose(st.qacc[0], st.qacc[-1], atol=1e-6 * np.abs(st.qacc).max())
    np.testing.assert_allclose(st.qvel[0], st.qvel[-1], atol=1e-9 * np.abs(st.qvel).max())


def test_pelvis_pose_is_reproduced(mm):
    t = np.linspace(0.0, 1.0, 11)
    motion, _ = _sine_motion(mm, t)
    st = states_from_motion(mm, motion)
    d = mujoco.MjData(mm.model)
    for k in (0, 5, 10):
        d.qpos[:] = st.qpos[k]
        mujoco.mj_kinematics(mm.model, d)
        p = mm.body_id("pelvis")
        np.testing.assert_allclose(d.xmat[p].reshape(3, 3), motion.pelvis_rotation[k], atol=1e-12)
        np.testing.assert_allclose(d.xpos[p], motion.pelvis_position[k], atol=1e-12)
        np.testing.assert_allclose(st.qpos[k, mm.model.jnt_qposadr[mm.joint_id("knee_angle_r")]],
                                   motion.coordinate("knee_angle_r")[k])


def test_missing_and_unknown_coordinates(mm):
    t = np.linspace(0.0, 0.1, 5)
    motion, _ = _sine_motion(mm, t)
    st = states_from_motion(mm, motion)
    assert "ankle_angle_r" in st.missing_coordinates and "hip_flexion_r" not in st.missing_coordinates
    assert np.all(st.coordinates[:, mm.coordinate_index("ankle_angle_r")] == 0.0)
    bad = Motion(t, ("hip_flexion_r", "wrist_flex_r"), np.zeros((5, 2)), motion.pelvis_position,
                 motion.pelvis_rotation)
    with pytest.raises(UnknownCoordinateError, match="wrist_flex_r"):
        states_from_motion(mm, bad)


def test_filter_passes_slow_signal(mm):
    t = np.linspace(0.0, 2.0, 201)
    motion, tr = _sine_motion(mm, t)
    st = states_from_motion(mm, motion, filter_hz=6.0)
    i = mm.coordinate_index("hip_flexion_r")
    np.testing.assert_allclose(st.coordinates[20:-20, i], motion.coordinate("hip_flexion_r")[20:-20], atol=1e-3)
    with pytest.raises(ValueError, match="Nyquist"):
        states_from_motion(mm, motion, filter_hz=80.0)
