"""Uniform scaling invariants: total mass, inertia r s^2, moment arms x s, F0 x r^(2/3), gravity torques x r s."""

from __future__ import annotations

import mujoco
import numpy as np
import pytest

from msk.dynamics.inverse_dynamics import inverse_dynamics
from msk.dynamics.kinematics import States
from msk.dynamics.muscle_problem import build_muscle_problem
from msk.model import build_model, default_model
from msk.model.scaling import SubjectScale

SCALE = SubjectScale(mass_kg=90.0, height_m=1.87)  # s = 1.1


@pytest.fixture(scope="module")
def pair():
    return default_model(), build_model(scale=SCALE)


def _static_states(mm, coords):
    n = coords.shape[0]
    root = np.tile(mm.model.qpos0[:7], (n, 1))
    qpos = mm.full_qpos(root, coords)
    z, zc = np.zeros((n, mm.model.nv)), np.zeros_like(coords)
    z6 = np.zeros((n, 6))
    return States(np.arange(n) * 0.01, qpos, z, z, coords, zc, zc, z6, z6, mm.coordinate_names)


def test_mass_and_inertia(pair):
    gen, sc = pair
    s, r = SCALE.length_ratio, SCALE.mass_kg / gen.mass
    assert sc.mass == pytest.approx(90.0, rel=1e-12)
    np.testing.assert_allclose(sc.model.body_mass, gen.model.body_mass * r, rtol=1e-12)
    np.testing.assert_allclose(sc.model.body_inertia, gen.model.body_inertia * r * s**2, rtol=1e-9, atol=1e-15)
    np.testing.assert_allclose(sc.hip_centre_in_pelvis("r"), gen.hip_centre_in_pelvis("r") * s, rtol=1e-12)


def test_moment_arms_forces_and_torques_scale(pair):
    gen, sc = pair
    s, r = SCALE.length_ratio, SCALE.mass_kg / gen.mass
    rng = np.random.default_rng(0)
    coords = rng.uniform(-0.3, 0.3, (3, len(gen.coordinate_names)))
    for side in "rl":
        coords[:, gen.coordinate_index(f"knee_angle_{side}")] = rng.uniform(0.1, 1.5, 3)
    st_g, st_s = _static_states(gen, coords), _static_states(sc, coords)
    lg, ls = inverse_dynamics(gen, st_g), inverse_dynamics(sc, st_s)
    pg, ps = build_muscle_problem(gen, st_g, lg), build_muscle_problem(sc, st_s, ls)
    np.testing.assert_allclose(ps.moment_arms, pg.moment_arms * s, rtol=1e-7, atol=1e-12)
    np.testing.assert_allclose(ps.max_force, pg.max_force * r ** (2 / 3), rtol=1e-12)
    # same pose, same normalised fibre length: active and passive force scale like F0
    np.testing.assert_allclose(ps.force_gain, pg.force_gain * r ** (2 / 3), rtol=1e-7, atol=1e-9)
    np.testing.assert_allclose(ps.force_passive, pg.force_passive * r ** (2 / 3), rtol=1e-6, atol=1e-6)
    # static pose: joint torques are gravity torques, mass x length
    np.testing.assert_allclose(ls.coordinate_forces, lg.coordinate_forces * r * s, rtol=1e-9, atol=1e-9)


def test_coupled_knee_translations_scale(pair):
    gen, sc = pair
    coords = np.zeros((1, len(gen.coordinate_names)))
    coords[0, gen.coordinate_index("knee_angle_r")] = 1.0
    dg, ds = gen.dependent(coords), sc.dependent(coords)
    slide = np.array([gen.model.jnt_type[gen.joint_id(n)] == mujoco.mjtJoint.mjJNT_SLIDE for n in gen.dependent_names])
    np.testing.assert_allclose(ds[:, slide], dg[:, slide] * SCALE.length_ratio, rtol=1e-12)
    np.testing.assert_allclose(ds[:, ~slide], dg[:, ~slide], rtol=1e-12)


def test_invalid_scale():
    with pytest.raises(ValueError, match="mass_kg"):
        SubjectScale(mass_kg=-1.0, height_m=1.7)
    with pytest.raises(ValueError, match="height_m"):
        SubjectScale(mass_kg=70.0, height_m=17.0)
