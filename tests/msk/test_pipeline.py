"""The pipeline on a balanced synthetic motion: no residual, no reserves, consistent stages, deterministic."""

from __future__ import annotations

import pickle

import mujoco
import numpy as np
import pytest

from msk.dynamics.inverse_dynamics import inverse_dynamics
from msk.dynamics.kinematics import states_from_motion
from msk.errors import InfeasibleFrameError
from msk.model import default_model
from msk.motion import WORLD_FROM_OPENSIM, GroundReaction, Motion
from msk.pipeline import simulate


@pytest.fixture(scope="module")
def mm():
    return default_model()


def balanced_sway(mm, n=21) -> Motion:
    """Standing with the right leg swaying a little; ground reactions on both heels that balance it exactly."""
    t = np.linspace(0.0, 1.0, n)
    s = np.sin(2 * np.pi * t)
    names = ("hip_flexion_r", "knee_angle_r", "ankle_angle_r", "hip_flexion_l", "knee_angle_l", "ankle_angle_l")
    coords = np.c_[0.15 + 0.1 * s, 0.25 + 0.1 * s, 0.1 + 0.05 * s, np.full(n, 0.15), np.full(n, 0.25),
                   np.full(n, 0.1)]
    rot = np.broadcast_to(WORLD_FROM_OPENSIM, (n, 3, 3))
    pos = np.c_[np.zeros(n), 0.01 * s, np.full(n, 0.92)]
    bare = Motion(t, names, coords, pos, rot)
    st = states_from_motion(mm, bare)
    loads = inverse_dynamics(mm, st)
    d = mujoco.MjData(mm.model)
    heels = np.zeros((n, 2, 3))
    origin = np.zeros((n, 3))
    for k in range(n):
        d.qpos[:] = st.qpos[k]
        mujoco.mj_kinematics(mm.model, d)
        heels[k] = d.xpos[[mm.body_id("calcn_r"), mm.body_id("calcn_l")]]
        origin[k] = d.xpos[mm.body_id("Full Body")]
    f, m = loads.residual_force, loads.residual_moment  # what the ground must supply (world, about the origin)
    half = 0.5 * f
    free = 0.5 * (m - np.cross(heels[:, 0] - origin, half) - np.cross(heels[:, 1] - origin, half))
    grfs = tuple(GroundReaction(body, half, heels[:, i], free) for i, body in enumerate(("calcn_r", "calcn_l")))
    return Motion(t, names, coords, pos, rot, grfs, name="balanced sway")


@pytest.fixture(scope="module")
def run(mm):
    motion = balanced_sway(mm)
    return motion, simulate(motion, model=mm)


def test_balanced_motion_has_no_residual_and_no_reserves(mm, run):
    motion, res = run
    assert np.abs(res.residual_force).max() < 1e-9 * mm.weight
    assert np.abs(res.residual_moment).max() < 1e-9 * mm.weight
    assert res.failed_frames == () and res.muscle_solution.reserve_frames == ()
    assert np.abs(res.reserves).max() < 1.0  # [N m]: the muscles suffice
    # stages agree: muscles + reserves produce the inverse-dynamics target, reactions come from the maps
    p, sol = res.muscle_problem, res.muscle_solution
    actuators = np.zeros_like(p.target)   # reserves on the legs, ideal torque actuators on the upper body
    actuators[:, ~p.torque_mask], actuators[:, p.torque_mask] = sol.reserves, sol.upper_body_torque
    produced = np.einsum("nij,nj->ni", p.moment_arms, sol.forces) + actuators
    np.testing.assert_allclose(produced, p.target, atol=1e-6 * np.abs(p.target).max())
    np.testing.assert_allclose(res.hip.force_femur, res.reaction_maps.hip_r.force(sol.forces))
    assert res.body_weight == mm.weight and res.hip.body_weight == mm.weight
    # standing on two legs, each hip carries more than the half body weight it supports (muscles add to it)
    assert np.all(-res.reactions.hip_r.force_world[:, 2] > 0.3 * mm.weight)
    # on the head, pushed distally along the shaft: Bergmann -z on both sides (the left is mirrored, not rotated)
    for hip in (res.reactions.hip_r, res.reactions.hip_l):
        assert np.all(hip.force_bergmann[:, 2] < -0.3 * mm.weight)
        assert np.all(hip.force_pelvis[:, 1] < -0.3 * mm.weight)  # pelvis frame: inferior
    assert np.all(res.reactions.knee_l.compressive > 0.3 * mm.weight)


def test_bit_identical_rerun_and_pickle(mm, run):
    motion, res = run
    again = simulate(motion, model=mm)
    np.testing.assert_array_equal(again.muscle_solution.activations, res.muscle_solution.activations)
    np.testing.assert_array_equal(again.hip.force_bergmann, res.hip.force_bergmann)
    np.testing.assert_array_equal(again.reactions.knee_r.force_tibia, res.reactions.knee_r.force_tibia)
    back = pickle.loads(pickle.dumps(res))
    np.testing.assert_array_equal(back.hip.force_pelvis, res.hip.force_pelvis)
    np.testing.assert_array_equal(back.states.qacc, res.states.qacc)


def test_min_hip_force_beats_activation_criterion_on_its_objective(mm, run):
    """The activation-criterion solution is feasible for min_hip_force, so it cannot score better there."""
    motion, _ = run
    sub = motion.select(slice(0, 21, 5))
    low = simulate(sub, model=mm, criterion="min_hip_force")
    ref = simulate(sub, model=mm)
    assert low.failed_frames == ()

    def objective(r):  # msk.dynamics.so_problem defaults: hip_force_scale 1000 N, activation weight 1e-2, reserves u^2,
        a = r.muscle_solution.activations  # upper-body torque actuators 1e-2 (tau / 100 N m)^2
        return ((r.hip.magnitude / 1000.0) ** 2 + 1e-2 * (a**2).sum(axis=1)
                + (r.muscle_solution.reserves**2).sum(axis=1)
                + 1e-2 * ((r.muscle_solution.upper_body_torque / 100.0) ** 2).sum(axis=1))

    np.testing.assert_allclose(objective(low), low.muscle_solution.objective, rtol=1e-6)
    assert np.all(objective(low) <= objective(ref) * (1 + 1e-6))
    assert low.hip.magnitude.mean() < 0.95 * ref.hip.magnitude.mean()


def test_infeasible_frames_are_reported_not_zeroed(mm, run):
    motion, _ = run
    sub = motion.select(slice(0, 3))
    # 40 kN upward on the right toes: no muscle can hold that, and reserves are capped at 1 N m
    shove = GroundReaction("toes_r", np.tile([0.0, 0.0, 4.0e4], (3, 1)), sub.ground_reactions[0].point,
                           np.zeros((3, 3)))
    bad = Motion(sub.time, sub.coordinate_names, sub.coordinates, sub.pelvis_position, sub.pelvis_rotation,
                 (*sub.ground_reactions, shove), name="impossible")
    res = simulate(bad, model=mm, reserve_limit=1.0)
    assert len(res.failed_frames) == 3
    assert np.isnan(res.hip.force_femur[list(res.failed_frames)]).all()
    with pytest.raises(InfeasibleFrameError):
        simulate(bad, model=mm, reserve_limit=1.0, raise_on_failure=True)
