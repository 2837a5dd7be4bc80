"""The Bergmann/OrthoLoad femur frame from its landmarks: P1/P2 derived from MyoLeg's femur mesh, z along the shaft
midline, x lateral along the condylar axis, and the angle between the shaft midline and the mechanical axis."""

from __future__ import annotations

import mujoco
import numpy as np
import pytest
import trimesh

from msk.model import default_model
from msk.model.frames import (
    BERGMANN_P1_IN_FEMUR_R,
    BERGMANN_P2_IN_FEMUR_R,
    bergmann_axes,
    bergmann_from_femur,
    landmark_in_femur,
)

#: [m] heights below the head centre where P1 (below the lesser trochanter) and P2 (above the condylar flare) lie
P1_LEVEL, P2_LEVEL = -0.100, -0.325


def _femur_mesh(model, side):
    m = model.model
    body = model.body_id(f"femur_{side}")
    (g,) = [g for g in range(m.ngeom) if m.geom_bodyid[g] == body and m.geom_type[g] == mujoco.mjtGeom.mjGEOM_MESH]
    mid = m.geom_dataid[g]
    v = m.mesh_vert[m.mesh_vertadr[mid]:m.mesh_vertadr[mid] + m.mesh_vertnum[mid]]
    f = m.mesh_face[m.mesh_faceadr[mid]:m.mesh_faceadr[mid] + m.mesh_facenum[mid]]
    rot = np.zeros(9)
    mujoco.mju_quat2Mat(rot, m.geom_quat[g])
    return trimesh.Trimesh(v @ rot.reshape(3, 3).T + m.geom_pos[g], f, process=False)


def _shaft_centre(mesh, level):
    """Perimeter-weighted centre of the bone's cross-section with the plane femur-y = level (femur frame)."""
    seg = trimesh.intersections.mesh_plane(mesh, plane_normal=[0.0, 1.0, 0.0], plane_origin=[0.0, level, 0.0])
    length = np.linalg.norm(seg[:, 1] - seg[:, 0], axis=1)
    return (seg.mean(axis=1) * length[:, None]).sum(axis=0) / length.sum()


@pytest.fixture(scope="module")
def model():
    return default_model()


@pytest.mark.parametrize("side", ["r", "l"])
def test_landmarks_are_the_shaft_centres_of_the_bone_mesh(model, side):
    mesh = _femur_mesh(model, side)
    assert mesh.is_watertight
    for level, point in ((P1_LEVEL, BERGMANN_P1_IN_FEMUR_R), (P2_LEVEL, BERGMANN_P2_IN_FEMUR_R)):
        np.testing.assert_allclose(_shaft_centre(mesh, level), landmark_in_femur(point, side), atol=1e-5)
    # the model carries them as sites on the femur
    for name, point in (("p1", BERGMANN_P1_IN_FEMUR_R), ("p2", BERGMANN_P2_IN_FEMUR_R)):
        site = model.site_id(f"bergmann_{name}_{side}")
        assert model.model.site_bodyid[site] == model.body_id(f"femur_{side}")
        np.testing.assert_allclose(model.model.site_pos[site], landmark_in_femur(point, side), atol=1e-12)


@pytest.mark.parametrize("side", ["r", "l"])
def test_frame_follows_from_the_landmark_sites(model, side):
    """z is the unit vector P2 -> P1 (read from the model's sites), x is the condylar (LFC -> MFC reversed,
    lateral) axis made orthogonal to z, y = anterior; the Bergmann map of the joint reactions is this frame."""
    m = model.model
    p1 = m.site_pos[model.site_id(f"bergmann_p1_{side}")]
    p2 = m.site_pos[model.site_id(f"bergmann_p2_{side}")]
    lfc, mfc = m.site_pos[model.site_id(f"LFC_{side}")], m.site_pos[model.site_id(f"MFC_{side}")]
    b = bergmann_from_femur(side)
    np.testing.assert_allclose(b, bergmann_axes(p1, p2, side), atol=1e-12)
    np.testing.assert_allclose(b[2], (p1 - p2) / np.linalg.norm(p1 - p2), atol=1e-12)
    condylar = (lfc - mfc) / np.linalg.norm(lfc - mfc)  # medial -> lateral
    assert b[0] @ condylar > 0.99 and abs(b[0] @ b[2]) < 1e-12
    assert np.cross(b[2], condylar) @ b[0] == pytest.approx(0.0, abs=1e-12)  # x in the plane of z and the condyles
    assert b[1] @ np.array([1.0, 0.0, 0.0]) > 0.99  # anterior
    assert np.linalg.det(b) == pytest.approx(1.0 if side == "r" else -1.0)


def test_shaft_midline_against_the_mechanical_axis(model, capsys):
    """The shaft midline leans from the hip-knee mechanical axis by a few degrees: proximal end lateral in the
    frontal plane (the anatomical-mechanical angle, ~5-7 deg in adults) and a few degrees in the sagittal plane."""
    m = model.model
    knee = 0.5 * (m.site_pos[model.site_id("LFC_r")] + m.site_pos[model.site_id("MFC_r")])
    mech = -knee / np.linalg.norm(knee)  # knee -> hip, femur frame (x anterior, y superior, z lateral)
    z = bergmann_from_femur("r")[2]
    frontal = np.degrees(np.arctan2(z[2], z[1]) - np.arctan2(mech[2], mech[1]))
    sagittal = np.degrees(np.arctan2(z[0], z[1]) - np.arctan2(mech[0], mech[1]))
    with capsys.disabled():
        print(f"\nBergmann z vs mechanical axis: frontal {frontal:+.1f} deg (lateral), sagittal {sagittal:+.1f} deg")
    assert 3.0 < frontal < 8.0
    assert 0.0 < abs(sagittal) < 8.0
