"""The upper body (lumbar joint and arms, Rajagopal 2016): mass bookkeeping, Rajagopal's numbers, gravity oracles,
static optimisation's torque actuators, import of lumbar/arm columns, and the legs-only model unchanged."""

from __future__ import annotations

import math
import pickle
import xml.etree.ElementTree as ET

import mujoco
import numpy as np
import pytest

from msk.dynamics.inverse_dynamics import inverse_dynamics
from msk.dynamics.kinematics import states_from_motion
from msk.dynamics.muscle_problem import build_muscle_problem
from msk.dynamics.so_problem import MuscleProblem, MuscleProblemError
from msk.dynamics.static_opt import SolverStatus, solve_static_optimization
from msk.io.convert import MYOLEG_COORDINATES, WHOLE_BODY_COORDINATES, MotionWarning, motion_from_opensim
from msk.io.opensim import OpenSimTable
from msk.model import build_model, default_model, load_myoleg_spec
from msk.model.compose import quiet_empty_prefix_warning
from msk.model.scaling import SubjectScale
from msk.model.upper_body import (
    ARM_SEGMENTS,
    L5S1_IN_PELVIS,
    UPPER_BODY_COORDINATES,
    UPPER_BODY_RANGES,
    Inertial,
    composite,
    opensim_rotation,
    torso_without_arms,
)
from msk.motion import WORLD_FROM_OPENSIM, GroundReaction, Motion

G = 9.81
ARM_BODIES = tuple(f"{b}_{s}" for s in "rl" for b in ARM_SEGMENTS)


@pytest.fixture(scope="module")
def whole():
    return default_model()


@pytest.fixture(scope="module")
def legs():
    return build_model(upper_body=False)


def _forward(m: mujoco.MjModel, qpos=None) -> mujoco.MjData:
    d = mujoco.MjData(m)
    if qpos is not None:
        d.qpos[:] = qpos
    mujoco.mj_forward(m, d)
    return d


def _in_pelvis(mm, d, point_world):
    p = mm.body_id("pelvis")
    return d.xmat[p].reshape(3, 3).T @ (np.asarray(point_world) - d.xpos[p])


# ------------------------------------------------------------------ mass bookkeeping
def test_total_mass_and_standing_com_unchanged(whole, legs):
    assert whole.mass == pytest.approx(legs.mass, abs=1e-9)
    dw, dl = _forward(whole.model), _forward(legs.model)
    np.testing.assert_allclose(dw.subtree_com[0], dl.subtree_com[0], atol=1e-9)
    # the trunk above L5/S1 (lumbar5 subtree, arms included) keeps its mass and centre of mass at the default pose
    lw, ll = whole.body_id("lumbar5"), legs.body_id("lumbar5")
    assert whole.model.body_subtreemass[lw] == pytest.approx(legs.model.body_subtreemass[ll], abs=1e-9)
    np.testing.assert_allclose(dw.subtree_com[lw], dl.subtree_com[ll], atol=1e-9)
    arms = sum(whole.model.body_mass[whole.body_id(b)] for b in ARM_BODIES)
    assert arms == pytest.approx(2 * sum(v[0] for v in ARM_SEGMENTS.values()), abs=1e-12)
    torso_w, torso_l = whole.model.body_mass[whole.body_id("torso")], legs.model.body_mass[legs.body_id("torso")]
    assert torso_w == pytest.approx(torso_l - arms, abs=1e-12)


def test_torso_without_arms_keeps_a_composite_exactly_when_it_can():
    """Exact split when the torso is heavy enough in inertia; else mass and centre kept, radii of gyration kept."""
    rng = np.random.default_rng(0)
    arms = [Inertial(1.0, rng.normal(size=3) * 0.2, np.diag([0.01, 0.02, 0.015])) for _ in range(3)]
    big = Inertial(20.0, np.array([0.0, 0.3, 0.0]), np.diag([3.0, 2.5, 2.8]))
    rest, exact = torso_without_arms(big, arms)
    assert exact
    back = composite([rest, *arms])
    assert back.mass == pytest.approx(big.mass)
    np.testing.assert_allclose(back.com, big.com, atol=1e-14)
    np.testing.assert_allclose(back.inertia, big.inertia, atol=1e-13)
    small = Inertial(20.0, big.com, np.diag([0.03, 0.02, 0.02]))
    rest, exact = torso_without_arms(small, arms)
    assert not exact
    np.testing.assert_allclose(composite([rest, *arms]).com, small.com, atol=1e-14)
    np.testing.assert_allclose(rest.inertia, small.inertia * rest.mass / small.mass)


# ------------------------------------------------------------------ Rajagopal's numbers
def _osim(reference_dir):
    path = reference_dir / "rajagopal2016" / "Rajagopal2016.osim"
    if not path.is_file():
        pytest.skip(f"{path} not found")
    return ET.parse(path).getroot()


def _vec(text):
    return np.array([float(v) for v in text.split()])


def _joint(root, name):
    for j in root.iter():
        if j.tag in ("CustomJoint", "PinJoint", "UniversalJoint") and j.get("name") == name:
            frames = {f.findtext("socket_parent").rsplit("/", 1)[-1]:
                      (_vec(f.findtext("translation")), _vec(f.findtext("orientation")))
                      for f in j.iter("PhysicalOffsetFrame")}
            coords = {c.get("name"): (float(c.findtext("default_value")), _vec(c.findtext("range")))
                      for c in j.iter("Coordinate")}
            axes = {a.findtext("coordinates"): _vec(a.findtext("axis")) for a in j.iter("TransformAxis")
                    if a.get("name").startswith("rotation")}
            return frames, coords, axes
    raise AssertionError(f"no joint {name} in the .osim")


@pytest.mark.reference
def test_arm_segments_are_rajagopals(reference_dir, whole):
    root = _osim(reference_dir)
    bodies = {b.get("name"): b for b in root.iter("Body")}
    m = whole.model
    for name in ARM_BODIES:
        b, i = bodies[name], whole.body_id(name)
        assert m.body_mass[i] == pytest.approx(float(b.findtext("mass")), abs=1e-12)
        np.testing.assert_allclose(m.body_ipos[i], _vec(b.findtext("mass_center")), atol=1e-12)
        inertia = _vec(b.findtext("inertia"))
        assert np.all(inertia[3:] == 0.0)
        r = np.zeros(9)
        mujoco.mju_quat2Mat(r, m.body_iquat[i])
        r = r.reshape(3, 3)
        np.testing.assert_allclose(r @ np.diag(m.body_inertia[i]) @ r.T, np.diag(inertia[:3]), atol=1e-12)


@pytest.mark.reference
def test_joints_are_rajagopals(reference_dir, whole):
    """Locations (in the pelvis frame at the default pose), axes, ranges and defaults of every new joint."""
    root = _osim(reference_dir)
    m = whole.model
    d = _forward(m)
    pelvis_rot = d.xmat[whole.body_id("pelvis")].reshape(3, 3)
    frames, coords, axes = _joint(root, "back")
    np.testing.assert_allclose(frames["pelvis"][0], L5S1_IN_PELVIS, atol=1e-15)
    assert np.all(frames["pelvis"][1] == 0) and np.all(frames["torso"][0] == 0) and np.all(frames["torso"][1] == 0)
    for name, (default, rng) in coords.items():
        j = whole.joint_id(name)
        np.testing.assert_allclose(_in_pelvis(whole, d, d.xanchor[j]), L5S1_IN_PELVIS, atol=1e-12)
        np.testing.assert_allclose(pelvis_rot.T @ d.xaxis[j], axes[name], atol=1e-12)
        np.testing.assert_allclose(m.jnt_range[j], rng, atol=1e-12)
        assert m.qpos0[m.jnt_qposadr[j]] == default and m.jnt_limited[j]
    back = np.asarray(L5S1_IN_PELVIS)
    for side in "rl":
        frames, coords, axes = _joint(root, f"acromial_{side}")
        shoulder = back + frames["torso"][0]
        for name, (default, rng) in coords.items():
            j = whole.joint_id(name)
            np.testing.assert_allclose(_in_pelvis(whole, d, d.xanchor[j]), shoulder, atol=1e-12)
            np.testing.assert_allclose(pelvis_rot.T @ d.xaxis[j], axes[name], atol=1e-12)
            np.testing.assert_allclose(m.jnt_range[j], rng, atol=1e-12)
            assert m.qpos0[m.jnt_qposadr[j]] == default
        elbow_origin = shoulder
        for joint, coord, parent, child in ((f"elbow_{side}", f"elbow_flex_{side}", f"humerus_{side}", f"ulna_{side}"),
                                            (f"radioulnar_{side}", f"pro_sup_{side}", f"ulna_{side}",
                                             f"radius_{side}")):
            frames, coords, _ = _joint(root, joint)
            (offset, orient), (child_offset, child_orient) = frames[parent], frames[child]
            assert np.all(child_offset == 0) and np.allclose(orient, child_orient)
            elbow_origin = elbow_origin + offset
            j = whole.joint_id(coord)
            np.testing.assert_allclose(_in_pelvis(whole, d, d.xanchor[j]), elbow_origin, atol=1e-12)
            np.testing.assert_allclose(pelvis_rot.T @ d.xaxis[j], opensim_rotation(orient)[:, 2], atol=1e-12)
            np.testing.assert_allclose(m.jnt_range[j], coords[coord][1], atol=1e-12)
        frames, _, _ = _joint(root, f"radius_hand_{side}")
        wrist = elbow_origin + frames[f"radius_{side}"][0]
        np.testing.assert_allclose(_in_pelvis(whole, d, d.xpos[whole.body_id(f"hand_{side}")]), wrist, atol=1e-12)
    for name, rng in UPPER_BODY_RANGES.items():
        np.testing.assert_allclose(m.jnt_range[whole.joint_id(name)], rng)


@pytest.mark.reference
def test_myoleg_body_frames_are_opensims(reference_dir, legs):
    """MyoLeg's femurs sit at Rajagopal's hip locations in the pelvis frame (x anterior, y up, z right), and its
    whole trunk is welded: no joint between the Full Body and the torso."""
    root = _osim(reference_dir)
    for side in "rl":
        frames, _, _ = _joint(root, f"hip_{side}")
        np.testing.assert_allclose(legs.hip_centre_in_pelvis(side), frames["pelvis"][0], atol=1e-9)
    m = legs.model
    b = legs.body_id("torso")
    while b:
        assert m.body_jntnum[b] == 0 or m.body(b).name == "Full Body"
        b = m.body_parentid[b]


# ------------------------------------------------------------------ inverse dynamics oracles
def _static_motion(mm, named: dict[str, float], n=5, grf=()):
    t = np.linspace(0.0, 0.2, n)
    names = tuple(named)
    q = np.tile([named[c] for c in names], (n, 1))
    return Motion(t, names, q, np.tile([0.0, 0.0, 1.0], (n, 1)), np.tile(WORLD_FROM_OPENSIM, (n, 1, 1)), grf)


def _gravity_torque_by_hand(mm, st, joint, subtree_body):
    """Joint torque that holds the subtree still: mass x g x horizontal offset of its centre of mass from the joint
    axis (MuJoCo's subtree centre of mass, anchor and axis; gravity along -z)."""
    d = _forward(mm.model, st.qpos[0])
    j, b = mm.joint_id(joint), mm.body_id(subtree_body)
    offset = d.subtree_com[b] - d.xanchor[j]
    horizontal = offset - offset[2] * np.array([0.0, 0.0, 1.0])
    lever = np.cross([0.0, 0.0, 1.0], d.xaxis[j]) @ horizontal   # along the horizontal normal to the axis
    return mm.model.body_subtreemass[b] * G * lever


@pytest.mark.parametrize("coord, value, body", [("lumbar_extension", -0.5, "lumbar5"),
                                                ("lumbar_bending", 0.3, "lumbar5"),
                                                ("elbow_flex_r", math.radians(90), "ulna_r"),
                                                ("arm_flex_l", 0.8, "humerus_l")])
def test_static_torque_is_the_gravity_moment(whole, coord, value, body):
    st = states_from_motion(whole, _static_motion(whole, {coord: value}))
    loads = inverse_dynamics(whole, st)
    tau = loads.coordinate_forces[:, whole.coordinate_index(coord)]
    expected = _gravity_torque_by_hand(whole, st, coord, body)
    assert abs(expected) > (10.0 if coord.startswith("lumbar") else 1.0)   # a real lever, not a zero
    np.testing.assert_allclose(tau, expected, rtol=1e-9)


def _walking_like(mm, n=9):
    rng = np.random.default_rng(7)
    t = np.linspace(0.0, 0.4, n)
    names = MYOLEG_COORDINATES
    q = 0.3 * np.sin(2 * np.pi * t[:, None] * rng.uniform(0.5, 2, len(names)) + rng.uniform(0, 6, len(names)))
    q[:, names.index("knee_angle_r")] = 0.4 + 0.3 * np.sin(5 * t)
    q[:, names.index("knee_angle_l")] = 0.5 + 0.2 * np.cos(4 * t)
    pos = np.column_stack([1.2 * t, 0.02 * np.sin(6 * t), 0.95 + 0.02 * np.cos(9 * t)])
    rot = np.array([WORLD_FROM_OPENSIM @ opensim_rotation((0.05 * np.sin(5 * s), 0.0, 0.1 * s)) for s in t])
    grf = GroundReaction("calcn_r", np.column_stack([30 * np.sin(3 * t), 20 + 0 * t, 600 + 100 * t]),
                         np.column_stack([0.4 + 0.1 * t, -0.1 + 0 * t, 0 * t]), np.zeros((n, 3)))
    return Motion(t, names, q, pos, rot, (grf,))


def test_legs_inverse_dynamics_independent_of_the_upper_body(whole, legs):
    """With the upper body at its default pose the leg torques and pelvis residual force are the legs-only
    model's (the same bones below the pelvis, the same whole-body mass and centre of mass)."""
    motion = _walking_like(legs)
    lw, ll = (inverse_dynamics(mm, states_from_motion(mm, motion)) for mm in (whole, legs))
    np.testing.assert_allclose(lw.coordinate_forces[:, :14], ll.coordinate_forces, rtol=1e-9, atol=1e-9)
    np.testing.assert_allclose(lw.residual_force, ll.residual_force, rtol=1e-9, atol=1e-8)
    assert lw.coordinate_names[14:] == UPPER_BODY_COORDINATES


# ------------------------------------------------------------------ legs-only model
def test_legs_only_is_myolegs(legs):
    with quiet_empty_prefix_warning():
        myoleg = load_myoleg_spec().compile()
    assert (legs.model.nq, legs.model.nv, legs.model.nu) == (35, 34, 80) == (myoleg.nq, myoleg.nv, myoleg.nu)
    assert legs.coordinate_names == MYOLEG_COORDINATES and legs.torque_coordinates == ()
    assert legs.model.nbody == myoleg.nbody
    np.testing.assert_array_equal(legs.model.body_mass, myoleg.body_mass)
    np.testing.assert_array_equal(legs.model.body_inertia, myoleg.body_inertia)
    back = pickle.loads(pickle.dumps(legs))
    assert not back.upper_body and back.model.nq == 35


def test_whole_body_pickles_with_its_upper_body(whole):
    back = pickle.loads(pickle.dumps(whole))
    assert back.upper_body and back.coordinate_names == whole.coordinate_names
    assert back.torque_coordinates == UPPER_BODY_COORDINATES


def test_scaling_covers_the_arms():
    scale = SubjectScale(mass_kg=90.0, height_m=1.87)
    gen, sc = default_model(), build_model(scale=scale)
    s, r = scale.length_ratio, 90.0 / gen.mass
    assert sc.mass == pytest.approx(90.0, rel=1e-12)
    for name in ARM_BODIES:
        i, k = gen.body_id(name), sc.body_id(name)
        assert sc.model.body_mass[k] == pytest.approx(gen.model.body_mass[i] * r, rel=1e-12)
        np.testing.assert_allclose(sc.model.body_pos[k], gen.model.body_pos[i] * s, rtol=1e-12)
        np.testing.assert_allclose(sc.model.body_inertia[k], gen.model.body_inertia[i] * r * s**2, rtol=1e-9)
    for name in UPPER_BODY_COORDINATES:
        np.testing.assert_allclose(sc.model.jnt_pos[sc.joint_id(name)], gen.model.jnt_pos[gen.joint_id(name)] * s,
                                   rtol=1e-12, atol=1e-15)


# ------------------------------------------------------------------ static optimisation
def test_torque_actuators_take_the_net_moment_and_are_no_reserves():
    """Coordinate q1 has no muscle: its torque is the target whatever the weight, never a reserve, status OPTIMAL."""
    n = 3
    arms = np.zeros((n, 2, 1))
    arms[:, 0, 0] = 0.05
    prob = MuscleProblem(("q0", "q1"), ("m",), arms, np.full((n, 1), 1000.0), np.zeros((n, 1)),
                         np.column_stack([np.full(n, 10.0), [80.0, -250.0, 3.0]]), np.array([1000.0]),
                         torque_coordinates=("q1",))
    for weight in (1e-4, 1.0):
        sol = solve_static_optimization(prob, torque_actuator_weight=weight, reserve_limit=0.0)
        np.testing.assert_allclose(sol.upper_body_torque[:, 0], [80.0, -250.0, 3.0], rtol=1e-8)
        assert sol.upper_body_names == ("q1",) and sol.coordinate_names == ("q0",)
        assert sol.reserves.shape == (n, 1) and np.abs(sol.reserves).max() < 1e-8
        assert np.all(sol.status == SolverStatus.OPTIMAL)
    with pytest.raises(MuscleProblemError, match="torque_coordinates"):
        MuscleProblem(("q0",), ("m",), arms[:, :1], np.ones((n, 1)), np.zeros((n, 1)), np.zeros((n, 1)),
                      np.ones(1), torque_coordinates=("q9",))


def test_model_upper_body_torques_equal_net_moments(whole):
    st = states_from_motion(whole, _static_motion(whole, {"lumbar_extension": -0.4, "elbow_flex_l": 1.2,
                                                          "knee_angle_r": 0.2, "knee_angle_l": 0.2}, n=3))
    loads = inverse_dynamics(whole, st)
    prob = build_muscle_problem(whole, st, loads)
    assert prob.torque_coordinates == UPPER_BODY_COORDINATES
    upper = [whole.coordinate_index(c) for c in UPPER_BODY_COORDINATES]
    assert np.abs(prob.moment_arms[:, upper]).max() == 0.0      # no muscle crosses the new joints
    sol = solve_static_optimization(prob)
    np.testing.assert_allclose(sol.upper_body_torque, loads.coordinate_forces[:, upper], rtol=1e-7, atol=1e-7)
    assert sol.coordinate_names == MYOLEG_COORDINATES and sol.reserves.shape == (3, 14)


# ------------------------------------------------------------------ import of measured trials
def _table(cols, n=11):
    time = np.linspace(0.0, 0.1, n)
    labels = tuple(cols)
    return OpenSimTable(time, labels, np.column_stack([np.full(n, cols[c]) for c in labels]), True)


def test_lumbar_and_arm_columns_kept_with_the_upper_body_wrists_dropped():
    cols = {"pelvis_ty": 0.9, "hip_flexion_r": 10.0, "knee_angle_r": 20.0, "lumbar_extension": -12.0,
            "arm_flex_r": 15.0, "elbow_flex_l": 30.0, "pro_sup_r": 40.0, "wrist_flex_r": 5.0,
            "knee_angle_r_beta": 20.0}
    with pytest.warns(MotionWarning, match=r"wrist_flex_r, knee_angle_r_beta \(the wrists are welded\)"):
        m = motion_from_opensim(_table(cols), model_coordinates=WHOLE_BODY_COORDINATES, filter_kinematics_hz=None)
    assert m.coordinate_names == ("hip_flexion_r", "knee_angle_r", "lumbar_extension", "arm_flex_r", "pro_sup_r",
                                  "elbow_flex_l")   # model order
    np.testing.assert_allclose(m.coordinate("lumbar_extension"), math.radians(-12.0))
    with pytest.warns(MotionWarning, match="lumbar_extension, arm_flex_r, elbow_flex_l, pro_sup_r"):
        legs_only = motion_from_opensim(_table(cols), model_coordinates=MYOLEG_COORDINATES, filter_kinematics_hz=None)
    assert legs_only.coordinate_names == ("hip_flexion_r", "knee_angle_r")
    cols["lumbar_extension"] = -200.0   # beyond Rajagopal's +-90 deg
    with pytest.raises(Exception, match="lumbar_extension"):
        motion_from_opensim(_table(cols), model_coordinates=WHOLE_BODY_COORDINATES, filter_kinematics_hz=None)
