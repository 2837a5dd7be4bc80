"""Model composition: names, coupling polynomials vs MuJoCo's equality constraints, pickling, analysis model."""

from __future__ import annotations

import pickle

import mujoco
import numpy as np
import pytest

from msk.errors import UnknownCoordinateError, UnknownNameError
from msk.model import ImplantConfig, cup_axis_in_pelvis, default_model


@pytest.fixture(scope="module")
def mm():
    return default_model()


def _random_coords(mm, rng, n):
    lo = mm.model.jnt_range[[mm.joint_id(c) for c in mm.coordinate_names], 0]
    hi = mm.model.jnt_range[[mm.joint_id(c) for c in mm.coordinate_names], 1]
    return lo + (hi - lo) * rng.uniform(0.1, 0.9, (n, lo.size))


def test_sizes_and_names(mm):
    assert (mm.model.nq, mm.model.nv, mm.model.nu) == (35 + 13, 34 + 13, 80)   # MyoLeg + the upper body
    assert len(mm.dof_names) == 20 + 13 and len(mm.coordinate_names) == 14 + 13
    assert mm.mass == pytest.approx(mm.model.body_mass.sum(), rel=1e-12)
    assert mm.weight == pytest.approx(mm.mass * 9.81, rel=1e-12)
    np.testing.assert_allclose(mm.hip_centre_in_pelvis("r") * [1, 1, -1], mm.hip_centre_in_pelvis("l"))


def test_unknown_names_list_valid_ones(mm):
    with pytest.raises(UnknownNameError, match="valid body names: .*femur_r"):
        mm.body_id("femur_x")
    with pytest.raises(UnknownNameError, match="glmax1_r"):
        mm.muscle_id("glmax9_r")
    with pytest.raises(UnknownCoordinateError, match="hip_flexion_r"):
        mm.coordinate_index("hip_flex_r")
    with pytest.raises(UnknownNameError):
        mm.site_id("nope")


def test_coupling_satisfies_mujoco_equalities(mm):
    """qpos from full_qpos makes every joint-equality residual (MuJoCo's own evaluation) vanish."""
    rng = np.random.default_rng(0)
    coords = _random_coords(mm, rng, 5)
    qpos = mm.full_qpos(np.tile(mm.model.qpos0[:7], (5, 1)), coords)
    d = mujoco.MjData(mm.model)
    for q in qpos:
        d.qpos[:] = q
        mujoco.mj_forward(mm.model, d)
        eq_rows = d.efc_type == mujoco.mjtConstraint.mjCNSTR_EQUALITY
        assert eq_rows.sum() == mm.model.neq
        assert np.abs(d.efc_pos[eq_rows]).max() < 1e-12


def test_coupling_matrix_is_derivative_of_qpos(mm):
    rng = np.random.default_rng(1)
    coords = _random_coords(mm, rng, 3)
    g = mm.coupling_matrix(coords)
    h = 1e-6
    for k in range(3):
        for i in range(len(mm.coordinate_names)):
            dc = np.zeros(len(mm.coordinate_names))
            dc[i] = h
            qp = mm.full_qpos(mm.model.qpos0[:7][None], coords[k] + dc)[0]
            qm = mm.full_qpos(mm.model.qpos0[:7][None], coords[k] - dc)[0]
            dv = np.zeros(mm.model.nv)
            mujoco.mj_differentiatePos(mm.model, dv, 2 * h, qm, qp)
            np.testing.assert_allclose(dv, g[k, :, 6 + i], atol=1e-8)
    np.testing.assert_array_equal(g[:, :6, :6], np.broadcast_to(np.eye(6), (3, 6, 6)))


def test_pickle_round_trip(mm):
    m2 = pickle.loads(pickle.dumps(mm))
    assert m2.coordinate_names == mm.coordinate_names and m2.muscle_names == mm.muscle_names
    assert m2.implant == mm.implant
    d1, d2 = mujoco.MjData(mm.model), mujoco.MjData(m2.model)
    rng = np.random.default_rng(2)
    q = mm.full_qpos(mm.model.qpos0[:7][None], _random_coords(mm, rng, 1))[0]
    d1.qpos[:], d2.qpos[:] = q, q
    mujoco.mj_forward(mm.model, d1)
    mujoco.mj_forward(m2.model, d2)
    np.testing.assert_array_equal(d1.actuator_length, d2.actuator_length)
    np.testing.assert_array_equal(d1.qfrc_bias, d2.qfrc_bias)


def test_analysis_model_matches_base(mm):
    """Slides at zero and armature removed change neither geometry, mass nor muscle paths."""
    a, idx = mm.analysis_model, mm.analysis
    assert a.nv == mm.model.nv + 8 and a.nu == mm.model.nu
    assert a.body_subtreemass[0] == pytest.approx(mm.mass, rel=1e-12)
    rng = np.random.default_rng(3)
    q = mm.full_qpos(mm.model.qpos0[:7][None], _random_coords(mm, rng, 1))[0]
    d, da = mujoco.MjData(mm.model), mujoco.MjData(a)
    d.qpos[:] = q
    da.qpos[idx.qpos] = q
    mujoco.mj_forward(mm.model, d)
    mujoco.mj_forward(a, da)
    np.testing.assert_allclose(da.actuator_length, d.actuator_length, atol=1e-14)
    np.testing.assert_allclose(da.xpos[a.body("calcn_l").id], d.xpos[mm.body_id("calcn_l")], atol=1e-14)
    assert np.all(a.dof_armature == 0.0)


def test_muscles_crossing(mm):
    hip, knee = set(mm.muscles_crossing("hip_r")), set(mm.muscles_crossing("knee_r"))
    assert {"glmax1_r", "psoas_r", "recfem_r", "bflh_r", "glmed1_r"} <= hip
    assert not {"vaslat_r", "soleus_r", "glmax1_l"} & hip
    assert {"vaslat_r", "recfem_r", "bflh_r", "gasmed_r"} <= knee and "soleus_r" not in knee
    with pytest.raises(UnknownNameError):
        mm.muscles_crossing("elbow_r")


def test_implant_sites(mm):
    d = mujoco.MjData(mm.model)
    mujoco.mj_forward(mm.model, d)
    for side in "rl":
        head, cup = mm.site_id(f"head_centre_{side}"), mm.site_id(f"cup_{side}")
        np.testing.assert_allclose(d.site_xpos[head], d.xpos[mm.body_id(f"femur_{side}")], atol=1e-12)
        np.testing.assert_allclose(d.site_xpos[cup], d.site_xpos[head], atol=1e-12)
    a = cup_axis_in_pelvis(40.0, 15.0, "r")
    # radiographic inclination: angle of the coronal projection from the superior-inferior axis
    assert np.degrees(np.arctan2(a[2], -a[1])) == pytest.approx(40.0)
    assert np.degrees(np.arcsin(a[0])) == pytest.approx(15.0)
    with pytest.raises(ValueError, match="head_radius"):
        ImplantConfig(head_radius=0.5)
