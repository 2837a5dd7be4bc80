"""Built-in motions: balance (residuals), planted feet, periodicity, and agreement with a real walking trial."""

from __future__ import annotations

import mujoco
import numpy as np
import pytest

from msk.errors import UnknownNameError
from msk.motions import BUILTIN_MOTIONS, builtin_motion

_CACHE: dict = {}


@pytest.fixture(scope="session")
def model():
    from msk.model import build_model

    return build_model()


def _motion(model, name, side="r"):
    key = (name, side)
    if key not in _CACHE:
        _CACHE[key] = builtin_motion(name, side=side, model=model)
    return _CACHE[key]


def _states(model, motion):
    from msk.dynamics.kinematics import states_from_motion

    return states_from_motion(model, motion)


def test_unknown_name_lists_valid_ones():
    with pytest.raises(UnknownNameError) as err:
        builtin_motion("moonwalk")
    for name in BUILTIN_MOTIONS:
        assert name in str(err.value)


@pytest.mark.parametrize("name", BUILTIN_MOTIONS)
def test_ground_reactions_balance_the_dynamics(model, name):
    """Residual of inverse dynamics (msk.dynamics.inverse_dynamics, mj_applyFT) is round-off: < 1e-6 body weight."""
    from msk.dynamics.inverse_dynamics import inverse_dynamics

    motion = _motion(model, name)
    assert motion.n_frames == 201
    loads = inverse_dynamics(model, _states(model, motion), motion.ground_reactions)
    assert np.abs(loads.residual_force).max() < 1e-6 * model.weight
    assert np.abs(loads.residual_moment).max() < 1e-6 * model.weight  # N m, lever ~1 m
    for g in motion.ground_reactions:  # only a vertical free torque
        assert np.abs(g.torque[:, :2]).max() < 1e-9


@pytest.mark.parametrize("name", BUILTIN_MOTIONS)
def test_feet_only_push(model, name):
    for g in _motion(model, name).ground_reactions:
        assert g.force[:, 2].min() > -1e-9 * model.weight


@pytest.mark.parametrize("name", ["sit-to-stand", "stand-to-sit", "one-leg-stance"])
def test_centre_of_pressure_stays_under_the_feet(model, name):
    """Planted flat feet: each centre of pressure lies on the sole (between heel and toe, within the foot width)."""
    from msk.motions.foot import sole_of

    motion = _motion(model, name)
    for g in motion.ground_reactions:
        side = g.body[-1]
        pos, rot = _calcn_poses(model, motion, side)
        local = np.einsum("nji,nj->ni", rot, g.point - pos)  # calcn frame
        sole = sole_of(model, side)
        assert local[:, 0].min() > sole.heel[0] - 0.03 and local[:, 0].max() < sole.toe[0] + 0.02
        assert np.abs(local[:, 2] - sole.z).max() < 0.05


def test_stand_to_sit_is_sit_to_stand_reversed(model):
    """Reversing time leaves accelerations unchanged, so the ground reactions are the same, frame-reversed."""
    up, down = _motion(model, "sit-to-stand"), _motion(model, "stand-to-sit")
    np.testing.assert_allclose(down.coordinates, up.coordinates[::-1], atol=1e-12)
    for a, b in zip(up.ground_reactions, down.ground_reactions):
        np.testing.assert_allclose(b.force, a.force[::-1], atol=1e-6 * model.weight)
        np.testing.assert_allclose(b.point, a.point[::-1], atol=1e-6)


def test_sit_to_stand_starts_from_a_50cm_chair(model):
    """Hip centres at seat-off ~0.5 m seat + ischial tuberosities (~0.05-0.12 m below the hip centre)."""
    m = model.model
    d = mujoco.MjData(m)
    d.qpos[:] = _states(model, _motion(model, "sit-to-stand")).qpos[0]
    mujoco.mj_kinematics(m, d)
    z = d.xpos[model.body_id("femur_r")][2]
    assert 0.55 < z < 0.62


def _calcn_poses(model, motion, side):
    m = model.model
    d = mujoco.MjData(m)
    qpos = _states(model, motion).qpos
    b = model.body_id(f"calcn_{side}")
    pos, rot = np.empty((motion.n_frames, 3)), np.empty((motion.n_frames, 3, 3))
    for k in range(motion.n_frames):
        d.qpos[:] = qpos[k]
        mujoco.mj_kinematics(m, d)
        pos[k], rot[k] = d.xpos[b], d.xmat[b].reshape(3, 3)
    return pos, rot


@pytest.mark.parametrize("name", ["one-leg-stance", "sit-to-stand", "stand-to-sit"])
def test_planted_feet_do_not_move(model, name):
    motion = _motion(model, name)
    from msk.motions.grf import sole_contacts

    sides = [g.body[-1] for g in motion.ground_reactions]
    for side in sides:
        pos, _rot = _calcn_poses(model, motion, side)
        assert np.abs(pos - pos[0]).max() < 1e-6  # calcn origin still (sub-micrometre)
    contacts = sole_contacts(model, motion, tuple(sides))
    assert np.abs(contacts[:, :, 2]).max() < 2e-3  # sole on the floor within 2 mm


def test_gait_stance_foot_flat_phase_is_still_and_on_floor(model):
    """Mid-stance (foot flat, single support): the studied foot neither slides nor penetrates (< 1 mm)."""
    from msk.motions.grf import sole_contacts

    motion = _motion(model, "gait-synthetic")
    pct = motion.cycle_percent
    flat = (pct >= 12.0) & (pct <= 24.0)  # foot flat (window 10-25 %), single support
    pos, _rot = _calcn_poses(model, motion, "r")
    assert np.abs(pos[flat] - pos[flat].mean(axis=0)).max() < 1e-3
    stance = pct <= 100 * 0.62
    z = sole_contacts(model, motion, ("r",))[stance, 0, 2]
    assert np.abs(z).max() < 3e-3


@pytest.mark.parametrize("name", ["gait-synthetic", "gait-fast"])
def test_gait_swing_foot_clears_the_floor(model, name):
    """Swing: the lowest sole point stays above the floor (within the 3 mm the feet are allowed in double
    support) and clearly clears it in mid-swing (>= 5 mm; minimum toe clearance in normal gait ~13 mm,
    Winter 1992; the generator asks for 10 mm)."""
    from msk.motions.gait_curves import gait_pattern
    from msk.motions.grf import sole_contacts

    motion = _motion(model, name)
    u = motion.cycle_percent / 100.0
    stance = gait_pattern(name == "gait-fast").stance
    z = sole_contacts(model, motion, ("r",))[:, 0, 2]
    swing = u > stance
    assert z[swing].min() > -3e-3
    mid = np.abs(u - (1.0 + stance) / 2.0) < 0.05
    assert z[mid].min() > 0.005


@pytest.mark.parametrize("name", ["gait-synthetic", "gait-fast"])
def test_gait_swing_ankle_stays_near_neutral(model, name):
    """Swing: the ankle stays within -20..20 deg (normal: a few degrees around neutral after the toe-off
    plantarflexion, Perry ch. 4); the solver caps dorsiflexion softly at 15 deg (it once bought toe clearance with
    26 deg at 1.5 m/s, and the stretched calf then needed a 13 N m reserve)."""
    from msk.motions.gait_curves import gait_pattern

    motion = _motion(model, name)
    swing = motion.cycle_percent / 100.0 > gait_pattern(name == "gait-fast").stance + 0.05
    ankle = np.degrees(motion.coordinate("ankle_angle_r"))[swing]
    assert -20.0 < ankle.min() and ankle.max() < 20.0, (ankle.min(), ankle.max())


@pytest.mark.parametrize("name", ["gait-synthetic", "gait-fast"])
def test_gait_is_periodic(model, name):
    motion = _motion(model, name)
    np.testing.assert_allclose(motion.coordinates[-1], motion.coordinates[0], atol=1e-9)
    np.testing.assert_allclose(motion.pelvis_rotation[-1], motion.pelvis_rotation[0], atol=1e-9)
    stride = motion.pelvis_position[-1] - motion.pelvis_position[0]
    assert abs(stride[2]) < 1e-9 and abs(stride[0]) < 1e-6  # level, straight
    speed = np.linalg.norm(stride[:2]) / motion.time[-1]
    assert speed == pytest.approx(1.0 if name == "gait-synthetic" else 1.5, rel=1e-6)
    assert stride[1] < 0  # MyoLeg walks toward -y


def _read_mot(path):
    from msk.io.opensim import read_opensim_table

    return read_opensim_table(path)


@pytest.mark.reference
@pytest.mark.parametrize("coordinate", ["hip_flexion_r", "knee_angle_r", "ankle_angle_r"])
def test_gait_correlates_with_real_trial(model, reference_dir, coordinate):
    """Time-normalised right-leg angles vs subject01 (Rajagopal IK), heel strikes 0.618 s and 1.852 s: r >= 0.9."""
    tab = _read_mot(reference_dir / "subject01_walk" / "subject01_walk1_rajagopal_generic_ik.mot")
    phase = (tab.time - 0.618) / (1.852 - 0.618)
    sel = (phase >= 0) & (phase <= 1)
    motion = _motion(model, "gait-synthetic")
    ours = np.interp(phase[sel], motion.cycle_percent / 100.0, np.degrees(motion.coordinate(coordinate)))
    r = np.corrcoef(ours, tab.column(coordinate)[sel])[0, 1]
    assert r >= 0.9, f"{coordinate}: r = {r:.3f}"


def _humps(pct, fz):
    """(first hump, mid-stance valley, second hump) of a vertical force over the cycle percent ``pct``:
    maxima over 0-30 % and 30-65 %, minimum over 20-40 %."""
    return (fz[pct <= 30].max(), fz[(pct >= 20) & (pct <= 40)].min(), fz[(pct >= 30) & (pct <= 65)].max())


@pytest.mark.parametrize("name", ["gait-synthetic", "gait-fast"])
def test_gait_double_support_trailing_foot_pushes_leading_foot_brakes(model, name):
    """Force plates in double support: the trailing foot's shear is propulsive, the leading foot's braking (each
    ~0.1-0.2 BW), far more than their small sum, the whole body's (msk.motions.grf, sagittal pivot)."""
    motion = _motion(model, name)
    forward = motion.pelvis_rotation[:, :, 0] * np.array([1.0, 1.0, 0.0])
    forward /= np.linalg.norm(forward, axis=1, keepdims=True)
    g_r, g_l = motion.ground_reaction("calcn_r"), motion.ground_reaction("calcn_l")
    w = g_r.force[:, 2] / (g_r.force[:, 2] + g_l.force[:, 2])
    pct = motion.cycle_percent
    early = (pct < 30) & (w > 0.3) & (w < 0.7)  # right foot leading (just after its heel strike)
    late = (pct > 30) & (w > 0.3) & (w < 0.7)  # right foot trailing
    assert early.sum() >= 2 and late.sum() >= 2
    shear_r = np.einsum("ni,ni->n", g_r.force, forward) / model.weight
    shear_l = np.einsum("ni,ni->n", g_l.force, forward) / model.weight
    assert (shear_r[early] < -0.05).all() and (shear_l[early] > 0.05).all()
    assert (shear_r[late] > 0.05).all() and (shear_l[late] < -0.05).all()
    assert (np.abs(shear_r + shear_l)[early | late] < np.abs(shear_r)[early | late]).all()


@pytest.mark.reference
def test_gait_vertical_grf_humps_match_real_trial(model, reference_dir):
    """Two humps, each within 15 % of subject01's right-plate peaks (body-weight normalised, 72.6 kg)."""
    tab = _read_mot(reference_dir / "subject01_walk" / "subject01_walk1_grf.mot")
    sel = (tab.time >= 0.618) & (tab.time <= 1.852)
    pct_real = 100.0 * (tab.time[sel] - 0.618) / (1.852 - 0.618)
    real = _humps(pct_real, tab.column("ground_force_vy")[sel] / (72.6 * 9.81))
    motion = _motion(model, "gait-synthetic")
    ours = _humps(motion.cycle_percent, motion.ground_reaction("calcn_r").force[:, 2] / model.weight)
    np.testing.assert_allclose([ours[0], ours[2]], [real[0], real[2]], rtol=0.15)
    assert ours[1] < min(ours[0], ours[2]) - 0.1  # a real valley between two humps


def test_sit_to_stand_hip_extensor_moment_peaks_early(model):
    """Leaning forward over the feet, the hip extensors hold the trunk: the net hip moment is extensor (negative
    about hip_flexion) and its magnitude peaks in the first third of the rise (near seat-off)."""
    from msk.dynamics.inverse_dynamics import inverse_dynamics

    motion = _motion(model, "sit-to-stand")
    loads = inverse_dynamics(model, _states(model, motion), motion.ground_reactions)
    hip = loads.coordinate_forces[:, model.coordinate_index("hip_flexion_r")]
    k = int(np.argmax(-hip))
    assert hip[k] < -0.3 * model.mass  # > 0.3 N m/kg extensor
    assert motion.cycle_percent[k] < 35.0


def test_gait_hip_moment_extensor_then_flexor(model):
    """Walking: hip extensor moment in loading response (0-20 %), flexor moment in late stance (40-60 %)."""
    from msk.dynamics.inverse_dynamics import inverse_dynamics

    motion = _motion(model, "gait-synthetic")
    loads = inverse_dynamics(model, _states(model, motion), motion.ground_reactions)
    hip = loads.coordinate_forces[:, model.coordinate_index("hip_flexion_r")]
    pct = motion.cycle_percent
    assert hip[(pct > 2) & (pct < 20)].min() < -0.2 * model.mass
    assert hip[(pct > 40) & (pct < 60)].max() > 0.2 * model.mass


@pytest.mark.parametrize(("name", "tol_rad", "tol_m", "tol_bw"), [("gait-synthetic", 1e-9, 1e-9, 1e-4),
                                                                  ("one-leg-stance", 2e-3, 1e-3, 1e-9)])
def test_left_side_mirrors_right_side(model, name, tol_rad, tol_m, tol_bw):
    """Studying the left leg gives the mirror image (world x -> -x, up to where the motion starts) of studying the
    right one. For walking the left-leading stride is the right-leading solution started half a cycle later, so
    this checks that the solved stride is itself symmetric (to round-off; forces to the spline end effects of the
    derivatives, ~1e-5 BW). The one-legged stance is solved per side, and MyoLeg is mirror-symmetric only to
    ~1e-4 (e.g. its pelvis-frame quaternion 0.50040/0.49960), which moves that solution by ~3e-4 rad."""
    right, left = _motion(model, name, "r"), _motion(model, name, "l")
    swap = {n: n[:-1] + {"r": "l", "l": "r"}[n[-1]] if n[-2:] in ("_r", "_l") else n for n in right.coordinate_names}
    idx = [right.coordinate_names.index(swap[n]) for n in left.coordinate_names]
    np.testing.assert_allclose(left.coordinates, right.coordinates[:, idx], atol=tol_rad)
    mirror = np.diag([-1.0, 1.0, 1.0])
    o_left, o_right = left.pelvis_position[0], right.pelvis_position[0]
    np.testing.assert_allclose(left.pelvis_position - o_left, (right.pelvis_position - o_right) @ mirror, atol=tol_m)
    for g in left.ground_reactions:
        r = right.ground_reaction(g.body[:-1] + {"r": "l", "l": "r"}[g.body[-1]])
        np.testing.assert_allclose(g.force, r.force @ mirror, atol=tol_bw * model.weight)
        loaded = g.force[:, 2] > 0.05 * model.weight  # the point of a vanishing force is immaterial
        np.testing.assert_allclose((g.point - o_left)[loaded], ((r.point - o_right) @ mirror)[loaded], atol=1e-3)


def test_frame_count_only_resamples(model):
    """n_frames changes the sampling, not the motion: 101 frames are every other frame of 201."""
    coarse, fine = builtin_motion("gait-synthetic", n_frames=101, model=model), _motion(model, "gait-synthetic")
    np.testing.assert_array_equal(coarse.coordinates, fine.coordinates[::2])
    np.testing.assert_array_equal(coarse.pelvis_position, fine.pelvis_position[::2])
    np.testing.assert_allclose(coarse.time, fine.time[::2], rtol=0, atol=1e-12)


# ------------------------------------------------------------------ physiology of the built-in slow walk
# Bounds from normative gait data (Winter, *Biomechanics and Motor Control of Human Gait*, 2nd ed., ch. 5;
# Perry & Burnfield ch. 19, 1.0-1.3 m/s): sagittal hip moment within about +-1.0 N m/kg (extensor after heel
# strike, flexor in terminal stance), knee within about +-0.8 N m/kg, ankle plantarflexor peak 1.2-1.6 N m/kg,
# hip abductor peak ~1 N m/kg; in-vivo hip contact force in walking 2.5-4 BW (Bergmann et al. 2016, OrthoLoad).
# The limits below add the spread between subjects and the known excess of static optimisation (~+1 BW).

@pytest.fixture(scope="module")
def slow_walk(model):
    from msk.dynamics.inverse_dynamics import inverse_dynamics
    from msk.pipeline import simulate

    motion = _motion(model, "gait-synthetic")
    loads = inverse_dynamics(model, _states(model, motion), motion.ground_reactions)
    return motion, loads, simulate(motion, model=model)


def test_gait_joint_moments_within_normal_ranges(model, slow_walk):
    """Studied leg: |hip flexion| <= 1.5, |hip adduction| <= 1.5, |knee| <= 1.0 N m/kg; reserves < 10 N m."""
    motion, loads, result = slow_walk
    tau = loads.coordinate_forces / model.mass
    for name, limit in (("hip_flexion_r", 1.5), ("hip_adduction_r", 1.5), ("knee_angle_r", 1.0)):
        peak = np.abs(tau[:, model.coordinate_index(name)]).max()
        assert peak < limit, f"{name}: {peak:.2f} N m/kg"
    assert np.abs(result.reserves).max() < 10.0


def test_gait_centre_of_pressure_on_the_sole(model, slow_walk):
    """Where a foot carries > 0.1 BW its centre of pressure lies on the sole (as for the planted motions)."""
    from msk.motions.foot import sole_of

    motion = slow_walk[0]
    for g in motion.ground_reactions:
        side = g.body[-1]
        pos, rot = _calcn_poses(model, motion, side)
        local = np.einsum("nji,nj->ni", rot, g.point - pos)[g.force[:, 2] > 0.1 * model.weight]
        sole = sole_of(model, side)
        assert local[:, 0].min() > sole.heel[0] - 0.03 and local[:, 0].max() < sole.toe[0] + 0.02
        assert np.abs(local[:, 2] - sole.z).max() < 0.05


def test_gait_hip_contact_force_peak_physiological(model, slow_walk):
    """Hip contact force peak 2.0-5.0 BW (in vivo 2.5-4 BW, static optimisation ~+1 BW)."""
    peak_bw = slow_walk[2].hip.magnitude_pct_bw.max() / 100.0
    assert 2.0 < peak_bw < 5.0, f"hip {peak_bw:.2f} BW"


def test_gait_ankle_moment_peak_physiological(model, slow_walk):
    """Ankle plantarflexor peak below 2 N m/kg (normal 1.2-1.6 N m/kg)."""
    loads = slow_walk[1]
    ankle = np.abs(loads.coordinate_forces[:, model.coordinate_index("ankle_angle_r")]).max() / model.mass
    assert ankle < 2.0, f"ankle {ankle:.2f} N m/kg"
