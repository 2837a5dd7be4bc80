"""Restored hip wrapping in the composed model (msk.model.wrapping via build_model): OpenSim's deep-flexion moment arm,
glmax paths unchanged in extension, FD moment arms, pickling."""

from __future__ import annotations

import pickle

import mujoco
import numpy as np
import pytest

from msk.model import build_model, default_model

GLMAX = ("glmax1_r", "glmax2_r", "glmax1_l", "glmax2_l")
# psoas and iliacus wrap over the pelvic brim in OpenSim even when upright, so their paths change everywhere
MUSCLES = GLMAX + ("psoas_r", "psoas_l", "iliacus_r", "iliacus_l")


@pytest.fixture(scope="module")
def pair():
    return build_model(hip_wraps=False), default_model()


def _flexion_arms(mm, flexion_deg, side="r"):
    """-dL/dq [m] of every muscle about hip_flexion_<side> with all other coordinates at zero (finite differences)."""
    d = mujoco.MjData(mm.model)
    i = mm.coordinate_index(f"hip_flexion_{side}")

    def lengths(q):
        c = np.zeros(len(mm.coordinate_names))
        c[i] = q
        d.qpos[:] = mm.full_qpos(mm.model.qpos0[:7][None], c)[0]
        mujoco.mj_fwdPosition(mm.model, d)
        return d.actuator_length.copy()

    q, h = np.radians(flexion_deg), 1e-6
    return -(lengths(q + h) - lengths(q - h)) / (2 * h)


def test_glmax1_deep_flexion_moment_arm_matches_opensim(pair):
    generic, wrapped = pair
    j = generic.muscle_id("glmax1_r")
    # provenance: Rajagopal2016 in OpenSim gives about -31 mm at 90 deg hip flexion, MyoLeg without the wrap -9 mm
    # (docs/ARCHITECTURE.md, "Known weakness")
    assert _flexion_arms(generic, 90.0)[j] == pytest.approx(-0.009, abs=0.001)
    assert _flexion_arms(wrapped, 90.0)[j] == pytest.approx(-0.031, abs=0.0015)
    jl = generic.muscle_id("glmax1_l")
    assert _flexion_arms(wrapped, 90.0, "l")[jl] == pytest.approx(_flexion_arms(wrapped, 90.0)[j], abs=1e-9)


def test_paths_unchanged_where_nothing_wraps(pair):
    generic, wrapped = pair
    unwrapped = [k for k, n in enumerate(generic.muscle_names) if n not in MUSCLES or n in GLMAX]
    for flexion in (-20.0, 0.0):
        np.testing.assert_allclose(_flexion_arms(wrapped, flexion)[unwrapped],
                                   _flexion_arms(generic, flexion)[unwrapped], atol=1e-9)
    others = [k for k, n in enumerate(generic.muscle_names) if n not in MUSCLES]
    np.testing.assert_allclose(_flexion_arms(wrapped, 90.0)[others], _flexion_arms(generic, 90.0)[others], atol=1e-9)
    assert wrapped.muscle_names == generic.muscle_names
    np.testing.assert_array_equal(wrapped.model.actuator_lengthrange, generic.model.actuator_lengthrange)


def test_wrapped_moment_arms_match_actuator_moment(pair):
    """MuJoCo's tendon Jacobian through the wrap equals -dL/dq by finite differences (the problem's moment arms)."""
    _, wrapped = pair
    d = mujoco.MjData(wrapped.model)
    c = np.zeros(len(wrapped.coordinate_names))
    c[wrapped.coordinate_index("hip_flexion_r")] = np.radians(90.0)
    d.qpos[:] = wrapped.full_qpos(wrapped.model.qpos0[:7][None], c)[0]
    mujoco.mj_forward(wrapped.model, d)
    dense = np.zeros((wrapped.model.nu, wrapped.model.nv))
    mujoco.mju_sparse2dense(dense, d.actuator_moment, d.moment_rownnz, d.moment_rowadr, d.moment_colind)
    dof = wrapped.model.jnt_dofadr[wrapped.joint_id("hip_flexion_r")]
    np.testing.assert_allclose(-dense[:, dof], _flexion_arms(wrapped, 90.0), atol=1e-8)


def test_pickle_keeps_wraps(pair):
    _, wrapped = pair
    back = pickle.loads(pickle.dumps(wrapped))
    assert back.hip_wraps and back.model.ngeom == wrapped.model.ngeom
    np.testing.assert_allclose(_flexion_arms(back, 90.0), _flexion_arms(wrapped, 90.0), atol=0)
