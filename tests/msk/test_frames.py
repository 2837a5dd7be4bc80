"""Reporting frames: Bergmann/OrthoLoad axes by their anatomical meaning, left-side mirroring, the contact point on
the head, and the cup axis (Murray's radiographic definitions; msk.model's MJCF site and contact's liner placement)
agreeing with each other and with the compiled model."""

from __future__ import annotations

import mujoco
import numpy as np
import pytest

from contact import cup_axis_in_pelvis as contact_cup_axis
from contact import pelvis_from_liner
from msk.model import ImplantConfig, build_model
from msk.model import cup_axis_in_pelvis as model_cup_axis
from msk.model.frames import bergmann_from_femur, head_contact_point, lateral_sign

# femur body frame (MyoLeg = OpenSim): x anterior, y superior, z right
ANTERIOR, SUPERIOR, RIGHT = np.eye(3)


@pytest.mark.parametrize("side", ["r", "l"])
def test_bergmann_axes_mean_lateral_anterior_superior(side):
    """Bergmann +x lateral, +y anterior, +z superior, whatever the side (lateral is +z for the right femur, -z for
    the left): each axis within 10 deg of the femur's anatomical direction (the shaft midline leans ~6 deg from the
    femur body axes), orthonormal, so magnitudes are unchanged."""
    b = bergmann_from_femur(side)
    lateral = RIGHT if side == "r" else -RIGHT
    np.testing.assert_allclose(b @ b.T, np.eye(3), atol=1e-15)
    for row, direction in zip(b, (lateral, ANTERIOR, SUPERIOR)):
        assert row @ direction > np.cos(np.radians(10.0))


def test_left_mirror_image_reads_like_the_right():
    """A left-hip force that is the mirror image (z -> -z) of a right-hip force has identical Bergmann components,
    and a typical walking peak on the head (inferior, lateral, posterior) reads (+, -, -large) on both sides."""
    rng = np.random.default_rng(1)
    f_r = rng.normal(size=(5, 3)) * 300.0
    f_l = f_r * [1.0, 1.0, -1.0]
    np.testing.assert_array_equal(f_r @ bergmann_from_femur("r").T, f_l @ bergmann_from_femur("l").T)
    peak_r = -2000.0 * SUPERIOR + 400.0 * RIGHT - 150.0 * ANTERIOR  # on the right head: down, lateral, back
    for side, f in (("r", peak_r), ("l", peak_r * [1.0, 1.0, -1.0])):
        x, y, z = bergmann_from_femur(side) @ f
        assert x > 0 and y < 0 and z < -1000.0 and lateral_sign(side) * f[2] > 0


def test_head_contact_point_is_where_the_push_comes_from():
    """|p| = radius, p antiparallel to the force on the head (scale invariant); zero force gives NaN."""
    f = np.array([[0.0, -5.0, 0.0], [3.0, -4.0, 0.0], [0.0, 0.0, 0.0]])
    p = head_contact_point(f, 0.016)
    np.testing.assert_allclose(p[0], [0.0, 0.016, 0.0], atol=1e-18)
    np.testing.assert_allclose(p[1], -0.016 * np.array([0.6, -0.8, 0.0]), rtol=1e-15)
    assert np.isnan(p[2]).all()
    np.testing.assert_allclose(head_contact_point(1e3 * f[:2], 0.016), p[:2], rtol=1e-15)
    with pytest.raises(ValueError, match="side"):
        lateral_sign("right")


ANGLES = [(40.0, 15.0), (55.0, 0.0), (30.0, 25.0), (0.0, 10.0), (90.0, 0.0)]


@pytest.mark.parametrize("side", ["r", "l"])
def test_cup_axis_satisfies_murrays_radiographic_definitions(side):
    """Murray 1993, radiographic: anteversion = angle between the cup axis and the coronal plane (x = 0);
    inclination = angle between the axis' projection on the coronal plane and the longitudinal (y) axis; the
    axis points out of the opening: inferior, lateral (+z right, -z left), anterior. The liner frame's +z (toward
    the dome) is its negative, and msk.model uses the same definition."""
    lateral = 1.0 if side == "r" else -1.0
    for inc, av in ANGLES:
        a = contact_cup_axis(inc, av, side)
        assert np.linalg.norm(a) == pytest.approx(1.0, abs=1e-15)
        assert np.degrees(np.arcsin(a[0])) == pytest.approx(av, abs=1e-9)
        coronal = np.array([0.0, a[1], a[2]])
        if np.linalg.norm(coronal) > 1e-12:
            assert np.degrees(np.arctan2(lateral * a[2], -a[1])) == pytest.approx(inc, abs=1e-9)
        np.testing.assert_allclose(pelvis_from_liner(inc, av, side)[:, 2], -a, atol=1e-15)
        np.testing.assert_array_equal(model_cup_axis(inc, av, side), a)


def test_compiled_cup_site_points_along_the_cup_axis():
    """The compiled model's cup_{r,l} sites carry the axis as their z axis, in the pelvis frame, at the hip centre;
    a 45/20 cup shows that the implant angles reach the model (not only the defaults)."""
    mm = build_model(implant=ImplantConfig(cup_inclination_deg=45.0, cup_anteversion_deg=20.0))
    m = mm.model
    pelvis = mm.body_id("pelvis")
    for side in "rl":
        sid = mm.site_id(f"cup_{side}")
        assert m.site_bodyid[sid] == pelvis
        mat = np.zeros(9)
        mujoco.mju_quat2Mat(mat, m.site_quat[sid])
        np.testing.assert_allclose(mat.reshape(3, 3)[:, 2], contact_cup_axis(45.0, 20.0, side), atol=1e-12)
        np.testing.assert_allclose(m.site_pos[sid], mm.hip_centre_in_pelvis(side), atol=1e-12)
