"""Implant value, implied geometry and the MjSpec edit: oracles from rigid-body geometry and two code paths."""

from __future__ import annotations

import mujoco
import numpy as np
import pytest

from msk.errors import MskError
from msk.model import build_model, default_model
from msk.model.implant import (
    HEAD_SIZE_SHIFT_MM,
    NATIVE_FEMUR_R,
    Implant,
    ImplantError,
    measure_native_femur,
)

#: every change at once (each well inside its range), on the left side to exercise the mirror
BIG = Implant(side="l", head_size="L", neck_length_mm=5.0, neck_shaft_angle_change_deg=-6.0,
              stem_anteversion_change_deg=8.0, cup_lateral_mm=4.0, cup_superior_mm=3.0, cup_anterior_mm=-2.0)


@pytest.fixture(scope="module")
def native():
    return default_model()


@pytest.fixture(scope="module")
def edited():
    return build_model(implant=BIG)


def test_native_landmarks_are_the_measured_ones():
    m = measure_native_femur()
    for name in ("shaft_point", "shaft_axis", "neck_axis", "condylar_axis"):
        np.testing.assert_allclose(getattr(m, name), getattr(NATIVE_FEMUR_R, name), atol=1e-12)
    assert m.neck_length == pytest.approx(NATIVE_FEMUR_R.neck_length, abs=1e-12)


def test_native_geometry_is_anatomical():
    """A human proximal femur: CCD 115-140 deg, offset 30-55 mm, anteversion 0-30 deg; native changes are zero."""
    g = Implant().geometry()
    assert 115 < g.neck_shaft_angle_deg < 140
    assert 0.030 < g.femoral_offset < 0.055
    assert 0 < g.anteversion_deg < 30
    assert g.femoral_offset_change == g.leg_length_change == g.global_offset_change == 0.0
    np.testing.assert_array_equal(g.head_centre, 0.0)


def test_neck_length_moves_head_along_the_neck_axis():
    u = np.array(NATIVE_FEMUR_R.neck_axis)
    for size, dl in (("M", 4.0), ("S", 0.0), ("L", -7.0)):
        d = Implant(head_size=size, neck_length_mm=dl).head_shift_in_femur()
        np.testing.assert_allclose(d, 1e-3 * (dl + HEAD_SIZE_SHIFT_MM[size]) * u, atol=1e-15)
    # head L on a neck 4 mm shorter: the head centre is the native one
    np.testing.assert_allclose(Implant(head_size="L", neck_length_mm=-4.0).head_shift_in_femur(), 0.0, atol=1e-15)


def test_ccd_change_swings_the_head_on_a_circle_about_n():
    l0 = NATIVE_FEMUR_R.neck_length
    for delta in (-10.0, 7.0):
        imp = Implant(neck_shaft_angle_change_deg=delta)
        g = imp.geometry()
        assert np.linalg.norm(imp.head_shift_in_femur()) == pytest.approx(2 * l0 * np.sin(np.radians(abs(delta)) / 2))
        assert g.neck_shaft_angle_deg - Implant().geometry().neck_shaft_angle_deg == pytest.approx(delta, abs=1e-9)
        # more valgus (higher CCD) -> the head rises (longer leg) and comes closer to the shaft (less offset)
        assert np.sign(g.leg_length_change) == np.sign(delta) == -np.sign(g.femoral_offset_change)


def test_anteversion_change_turns_the_head_about_the_shaft_axis():
    us = np.array(NATIVE_FEMUR_R.shaft_axis)
    imp = Implant(stem_anteversion_change_deg=12.0)
    g, g0 = imp.geometry(), Implant().geometry()
    assert g.femoral_offset == pytest.approx(g0.femoral_offset, abs=1e-12)  # distance to the axis kept
    assert imp.head_shift_in_femur() @ us == pytest.approx(0.0, abs=1e-15)  # height along the axis kept
    assert imp.head_shift_in_femur()[0] > 0  # the head goes anterior
    assert g.anteversion_deg - g0.anteversion_deg == pytest.approx(12.0, abs=1e-9)
    assert Implant(side="l", stem_anteversion_change_deg=12.0).head_shift_in_femur()[0] > 0


def test_cup_shift_and_offsets():
    g = Implant(cup_lateral_mm=3.0, cup_superior_mm=2.0).geometry()
    assert g.global_offset_change == pytest.approx(3e-3)
    assert g.leg_length_change == pytest.approx(-2e-3)  # a higher cup shortens the leg
    np.testing.assert_allclose(Implant(side="l", cup_lateral_mm=3.0).cup_shift_in_pelvis(), [0, 0, -3e-3])


def test_edit_moves_bones_rigidly_and_keeps_masses(native, edited):
    a, b = native.model, edited.model
    side, other = BIG.side, "r"
    d, c = BIG.head_shift_in_femur(), BIG.cup_shift_in_pelvis()
    np.testing.assert_array_equal(a.body_mass, b.body_mass)
    np.testing.assert_array_equal(a.body_inertia, b.body_inertia)
    np.testing.assert_array_equal(a.site_bodyid, b.site_bodyid)  # every attachment stays on its bone
    femur = native.body_id(f"femur_{side}")
    np.testing.assert_allclose(b.body_pos[femur], a.body_pos[femur] + c, atol=1e-15)
    np.testing.assert_allclose(b.body_ipos[femur], a.body_ipos[femur] - d, atol=1e-15)
    for i in range(a.nsite):
        name = mujoco.mj_id2name(a, mujoco.mjtObj.mjOBJ_SITE, i)
        j = edited.site_id(name)
        if a.site_bodyid[i] == femur and name not in (f"hip_{side}", f"HJC_{side}", f"head_centre_{side}"):
            np.testing.assert_allclose(b.site_pos[j], a.site_pos[i] - d, atol=1e-15, err_msg=name)
        elif name != f"cup_{side}":  # pelvis, the other leg, and the hip-centre sites: unchanged
            np.testing.assert_array_equal(b.site_pos[j], a.site_pos[i], err_msg=name)
    for child in (f"tibia_{side}", f"patella_{side}"):
        i = native.body_id(child)
        np.testing.assert_allclose(b.body_pos[i], a.body_pos[i] - d, atol=1e-15)
    np.testing.assert_array_equal(b.body_pos[native.body_id(f"femur_{other}")],
                                  a.body_pos[native.body_id(f"femur_{other}")])
    # implant-frame sites: the head at the joint, the cup at the (moved) hip centre in the pelvis
    np.testing.assert_array_equal(b.site_pos[edited.site_id(f"head_centre_{side}")], 0.0)
    np.testing.assert_allclose(b.site_pos[edited.site_id(f"cup_{side}")], edited.hip_centre_in_pelvis(side))


def _knee_in_pelvis(mm, side):
    d = mujoco.MjData(mm.model)
    mujoco.mj_kinematics(mm.model, d)
    p = mm.body_id("pelvis")
    knee = 0.5 * (d.site_xpos[mm.site_id(f"LFC_{side}")] + d.site_xpos[mm.site_id(f"MFC_{side}")])
    return d.xmat[p].reshape(3, 3).T @ (knee - d.xpos[p])


@pytest.mark.parametrize("implant", [BIG, Implant(head_size="S", neck_length_mm=-3.0),
                                     Implant(neck_shaft_angle_change_deg=8.0, cup_superior_mm=-4.0)])
def test_leg_length_change_matches_the_model(native, implant):
    """The knee centre (condyle midpoint) of the compiled model moves down by the stated leg-length change."""
    mm = build_model(implant=implant)
    drop = _knee_in_pelvis(native, implant.side)[1] - _knee_in_pelvis(mm, implant.side)[1]
    assert drop == pytest.approx(implant.geometry().leg_length_change, abs=1e-4 * 1e-3)  # 0.1 um


def test_muscle_paths_valid_and_bounded_over_a_motion(native, edited):
    """Over a gait stride every path length is finite and positive, and no path crossing the hip changes by more
    than the bones moved relative to each other (|cup shift| + |head shift|, triangle inequality; 1 mm for wraps)."""
    import msk

    motion = msk.builtin_motion("gait", side=BIG.side, n_frames=21, model=native)
    states = msk.states_from_motion(native, motion)
    da, db = mujoco.MjData(native.model), mujoco.MjData(edited.model)
    bound = np.linalg.norm(BIG.head_shift_in_femur()) + np.linalg.norm(BIG.cup_shift_in_pelvis()) + 1e-3
    for q in states.qpos:
        da.qpos[:], db.qpos[:] = q, q
        mujoco.mj_fwdPosition(native.model, da)
        mujoco.mj_fwdPosition(edited.model, db)
        assert np.isfinite(db.actuator_length).all() and (db.actuator_length > 0).all()
        assert np.isfinite(db.actuator_moment).all()
        assert np.abs(db.actuator_length - da.actuator_length).max() < bound


@pytest.mark.parametrize("changes, match", [
    (dict(head_size="XL"), "head_size 'XL'.*S, M, L"),
    (dict(neck_length_mm=12.0), "neck_length_mm = 12.0 is outside \\[-10, 10\\].*reach"),
    (dict(neck_length_mm=9.0, head_size="L", neck_shaft_angle_change_deg=10.0), "beyond the bone's reach"),
    (dict(cup_inclination_deg=95.0), "cup_inclination_deg = 95.0 is outside \\[0, 90\\]"),
    (dict(cup_anteversion_deg=-5.0), "cup_anteversion_deg"),
    (dict(liner_material="steel"), "liner_material 'steel'.*uhmwpe"),
    (dict(head_radius=0.018, liner_thickness_mm=9.0), "liner.*cup outer radius"),
    (dict(side="x"), "side"),
    (dict(cup_lateral_mm=float("nan")), "cup_lateral_mm"),
])
def test_bad_implants_are_refused(changes, match):
    with pytest.raises(ImplantError, match=match) as info:
        Implant(**changes)
    assert isinstance(info.value, MskError) and isinstance(info.value, ValueError)
