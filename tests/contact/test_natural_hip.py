"""Natural-hip geometry, subject-specific import (STL/PLY round trip) and bad input."""

import numpy as np
import pytest

from contact.bearings.cartilage import solve_cartilage
from contact.bearings.cartilage_model import build_cartilage_from_meshes, build_natural_cartilage, load_cartilage
from contact.bearings.natural_hip import NaturalHip
from contact.errors import GeometryError, MeshError
from contact.kernel.laws import LogLaw

R = 0.025
PUSH = np.array([[0.0, 1700.0, -400.0], [150.0, 1900.0, -250.0]])


@pytest.mark.parametrize("ce", [-10.0, 12.0, 30.0, 45.0])
@pytest.mark.parametrize("anteversion", [0.0, 20.0])
def test_ce_angle_is_the_measured_rim_angle(ce, anteversion):
    hip = NaturalHip(ce_angle_deg=ce, anteversion_deg=anteversion)
    assert hip.measured_ce_deg() == pytest.approx(ce, abs=0.011)  # the measurement's step is 0.01 deg
    # independently: the frontal-plane direction at CE lies on the rim, a bit further laterally is outside
    for delta, inside in ((-0.5, True), (0.5, False)):
        phi = np.radians(ce + delta)
        assert bool(hip.in_lunate(np.array([[0.0, np.cos(phi), np.sin(phi)]]))[0]) is inside


def test_lunate_leaves_out_fossa_and_notch():
    hip = NaturalHip()
    s = hip.socket_pole
    assert not hip.in_lunate(s[None])[0]  # the fossa sits at the socket pole
    v, f = hip.acetabular_mesh(8000)
    assert np.allclose(np.linalg.norm(v, axis=1), R)
    c = v[f].mean(axis=1)
    c /= np.linalg.norm(c, axis=1)[:, None]
    assert np.all(hip.in_lunate(c))
    full = NaturalHip(anteversion_deg=0.0, fossa_deg=0.0, notch_width_deg=0.0, anterior_coverage_deg=90.0,
                      posterior_coverage_deg=90.0)
    fv, ff = full.acetabular_mesh(8000)
    tri = fv[ff]
    area = 0.5 * np.linalg.norm(np.cross(tri[:, 1] - tri[:, 0], tri[:, 2] - tri[:, 0]), axis=1).sum()
    assert area == pytest.approx(2 * np.pi * R**2, rel=3e-3)  # a hemisphere (flat facets, jagged rim)


def test_hip_frame_and_normals():
    model = build_natural_cartilage(NaturalHip(), n_faces=4000)
    u = model.bed.points / np.linalg.norm(model.bed.points, axis=1)[:, None]
    assert np.all(np.einsum("ij,ij->i", model.bed.normals, u) < -0.99)  # normals point at the head centre
    assert np.allclose(np.linalg.norm(model.bed.points, axis=1), R, rtol=1e-12)  # points ON the surface
    assert model.bed.total_area == pytest.approx(model.bed.areas.sum())


@pytest.mark.parametrize("fmt", ["stl", "ply", "obj"])
def test_export_reimport_gives_identical_results(tmp_path, fmt):
    import trimesh

    hip = NaturalHip(clearance_m=20e-6)
    param = build_natural_cartilage(hip, n_faces=6000)
    av, af = hip.acetabular_mesh(6000)
    fv, ff = hip.femoral_mesh(8000)
    # files in millimetres, offset by a head-centre position, as a segmentation would give them
    centre_mm = np.array([12.0, -80.0, 95.0])
    trimesh.Trimesh(av * 1e3 + centre_mm, af, process=False).export(tmp_path / f"acetabulum.{fmt}")
    trimesh.Trimesh(fv * 1e3 + centre_mm, ff, process=False).export(tmp_path / f"femur.{fmt}")
    imported = load_cartilage(tmp_path / f"acetabulum.{fmt}", tmp_path / f"femur.{fmt}", units="mm",
                              acetabular_thickness_m=hip.acetabular_thickness_m,
                              femoral_thickness_m=hip.femoral_thickness_m, map_n=301)
    a = solve_cartilage(param, PUSH).contact
    b = solve_cartilage(imported, PUSH).contact
    assert imported.n_springs == param.n_springs
    # trimesh writes STL/PLY vertices as float32 (OBJ with 8 decimals): coordinates of ~0.12 m carry rounding
    # delta = eps32 * 0.12 m ~ 7 nm, so overlaps agree to a few delta and pressures to a few k delta
    delta = np.finfo(np.float32).eps * 0.125
    x = a.displacement[1]
    assert np.max(np.abs(imported.gap.overlap(x)[0] - param.gap.overlap(x)[0])) < 4 * delta
    law = LogLaw(10e6, 0.43)
    h = param.bed.thickness
    k_max = float(law.pressure(np.array([a.max_overlap.max()]), h[:1])[1][0])
    assert np.allclose(b.pressure, a.pressure, rtol=0.0, atol=8 * k_max * delta)
    assert np.allclose(b.peak_pressure, a.peak_pressure, rtol=0.0, atol=8 * k_max * delta)
    assert np.allclose(b.contact_area, a.contact_area, rtol=1e-3)  # a face may flip in or out of contact


def test_thickness_measured_to_bone_surfaces():
    hip = NaturalHip()
    av, af = hip.acetabular_mesh(5000)
    fv, ff = hip.femoral_mesh(8000)
    ha, hf = 1.5e-3, 2.2e-3
    model = build_cartilage_from_meshes((av, af), (fv, ff), acetabular_bone=(av * (R + ha) / R, af),
                                        femoral_bone=(fv * (R - hf) / R, ff), map_n=301)
    assert np.allclose(model.acetabular_thickness, ha, rtol=1e-9)
    assert np.allclose(model.femoral_thickness(), hf, rtol=1e-9)
    ref = build_natural_cartilage(NaturalHip(acetabular_thickness_m=ha, femoral_thickness_m=hf), n_faces=5000)
    a, b = solve_cartilage(model, PUSH).contact, solve_cartilage(ref, PUSH).contact
    assert np.allclose(a.peak_pressure, b.peak_pressure, rtol=1e-8)


def test_femoral_thickness_map_follows_the_head_rotation():
    def thick(u):  # smooth: thicker cartilage toward the head-frame superior-anterior direction
        return 1.7e-3 + 0.3e-3 * (u @ np.array([0.6, 0.8, 0.0]))

    hip = NaturalHip(femoral_thickness_m=thick)
    model = build_natural_cartilage(hip, n_faces=4000)
    ang = np.radians(30.0)
    Rz = np.array([[np.cos(ang), -np.sin(ang), 0], [np.sin(ang), np.cos(ang), 0], [0, 0, 1]])  # flexion about z
    u = model.bed.points / np.linalg.norm(model.bed.points, axis=1)[:, None]
    # read in the head frame; bilinear map error <= h^2/8 * |h''| * (psi/sin psi)^2 (psi <= 120 deg here)
    bound = model.gap.surface.spacing**2 / 8 * 0.3e-3 * (np.radians(120) / np.sin(np.radians(120))) ** 2
    assert np.allclose(model.femoral_thickness(Rz), thick(u @ Rz), rtol=0, atol=bound)
    s = solve_cartilage(model, PUSH, rotations=np.stack([np.eye(3), Rz])).contact
    assert np.all(s.converged) and np.all(s.residual < 1e-9)


def test_bad_input(tmp_path):
    with pytest.raises(GeometryError, match="ce_angle"):
        NaturalHip(ce_angle_deg=75.0)
    with pytest.raises(GeometryError, match="ce_angle"):
        NaturalHip(ce_angle_deg=-35.0)
    with pytest.raises(GeometryError, match="thickness"):
        NaturalHip(acetabular_thickness_m=0.0)
    with pytest.raises(GeometryError, match="thickness"):
        build_natural_cartilage(NaturalHip(femoral_thickness_m=lambda u: np.zeros(len(u))), n_faces=500)
    hip = NaturalHip()
    av, af = hip.acetabular_mesh(3000)
    fv, ff = hip.femoral_mesh(6000)
    kw = dict(acetabular_thickness_m=1.75e-3, femoral_thickness_m=1.75e-3, map_n=151)
    with pytest.raises(MeshError, match="inverted"):
        build_cartilage_from_meshes((av, af[:, ::-1]), (fv, ff), **kw)
    with pytest.raises(MeshError, match="inverted"):
        build_cartilage_from_meshes((av, af), (fv, ff[:, ::-1]), **kw)
    bad = af.copy()
    bad[:3] = bad[:3, ::-1]
    with pytest.raises(MeshError, match="winding"):
        build_cartilage_from_meshes((av, bad), (fv, ff), **kw)
    with pytest.raises(MeshError, match="do not face each other"):
        build_cartilage_from_meshes((av, af), (fv * 0.5, ff), **kw)  # head far inside the socket
    with pytest.raises(GeometryError, match="thickness"):
        build_cartilage_from_meshes((av, af), (fv, ff), acetabular_thickness_m=-1e-3, femoral_thickness_m=1e-3,
                                    map_n=151)
    # a femoral surface with a hole where the acetabulum looks: not watertight there
    c = fv[ff].mean(axis=1)
    keep = c @ hip.socket_pole < 0.95 * R * np.cos(np.radians(45.0))
    with pytest.raises(MeshError, match="no data|hole"):
        build_cartilage_from_meshes((av, af), (fv, ff[keep]), **kw)
    with pytest.raises(MeshError, match="no such file"):
        load_cartilage(tmp_path / "missing.stl", tmp_path / "missing2.stl", units="mm", **kw)
    (tmp_path / "junk.stl").write_text("not a mesh")
    with pytest.raises(MeshError):
        load_cartilage(tmp_path / "junk.stl", tmp_path / "junk.stl", units="mm", **kw)


def test_rim_flags_mark_the_outer_rim_only():
    hip = NaturalHip()
    model = build_natural_cartilage(hip, n_faces=6000)
    u = model.bed.points / np.linalg.norm(model.bed.points, axis=1)[:, None]
    psi = np.degrees(np.arccos(u @ hip.socket_pole))
    assert model.bed.rim.sum() > 50
    assert psi[model.bed.rim].min() > hip.fossa_deg + hip.fossa_offset_deg + 10.0  # the fossa edge is not a rim
    tilt = np.radians(-10.0)  # a near-vertical load (10 deg medial) on a dysplastic hip loads its lateral rim
    dysplastic = build_natural_cartilage(NaturalHip(ce_angle_deg=10.0), n_faces=6000)
    s = solve_cartilage(dysplastic, np.array([[0.0, 600 * np.cos(tilt), 600 * np.sin(tilt)]])).contact
    assert s.edge_loading[0] and s.peak_interior[0] <= s.peak_pressure[0]


def _ellipsoid_head(n, axes_m):
    from contact.kernel.mesh import fibonacci_sphere_mesh

    v, f = fibonacci_sphere_mesh(n)
    return v * np.asarray(axes_m), f


def _rot(axis, deg):
    a = np.asarray(axis, float) / np.linalg.norm(axis)
    K = np.array([[0, -a[2], a[1]], [a[2], 0, -a[0]], [-a[1], a[0], 0]])
    t = np.radians(deg)
    return np.eye(3) + np.sin(t) * K + (1 - np.cos(t)) * K @ K


def test_aspherical_head_rotation_invariance_and_jacobian():
    """A femoral surface stored rotated by Q0 in the head frame, solved with head orientation Q0^T, is the same
    physical geometry as the unrotated surface at the neutral pose; and dd/dx matches finite differences."""
    hip = NaturalHip()
    av, af = hip.acetabular_mesh(4000)
    axes = np.array([R - 0.15e-3, R + 0.1e-3, R])  # 0.25 mm out of round
    ev, ef = _ellipsoid_head(6000, axes)
    Q0 = _rot([0.3, 0.2, 1.0], 25.0)
    kw = dict(acetabular_thickness_m=1.75e-3, femoral_thickness_m=1.75e-3, map_n=401)
    plain = build_cartilage_from_meshes((av, af), (ev, ef), **kw)
    turned = build_cartilage_from_meshes((av, af), (ev @ Q0.T, ef), **kw)
    a = solve_cartilage(plain, PUSH).contact
    b = solve_cartilage(turned, PUSH, rotations=np.stack([Q0.T, Q0.T])).contact
    assert np.all(a.converged) and np.all(b.converged)
    # the two maps sample the same surface on differently placed grids: agreement to the map's resolution
    assert np.allclose(b.peak_pressure, a.peak_pressure, rtol=5e-3)
    assert np.allclose(b.contact_area, a.contact_area, rtol=5e-3)
    assert np.allclose(b.displacement, a.displacement, rtol=0, atol=2e-3 * np.abs(a.displacement).max())
    x = a.displacement[0]
    d, jac = turned.gap.overlap(x, Q0.T)
    on = d > 0
    e = 1e-9
    for k in range(3):
        dx = np.zeros(3)
        dx[k] = e
        fd = (turned.gap.overlap(x + dx, Q0.T)[0] - turned.gap.overlap(x - dx, Q0.T)[0]) / (2 * e)
        # the map is piecewise bilinear: a step that crosses a cell edge (chance ~ 1e-5 per spring) sees a kink
        ok = np.abs(jac[on, k] - fd[on]) < 1e-6
        assert ok.mean() > 0.999


def test_model_mesh_faces_carry_the_springs():
    model = build_natural_cartilage(NaturalHip(), n_faces=3000)
    tri = model.vertices[model.faces]
    c = tri.mean(axis=1)
    u = model.bed.points / np.linalg.norm(model.bed.points, axis=1)[:, None]
    assert model.faces.shape[0] == model.n_springs
    assert np.allclose(c / np.linalg.norm(c, axis=1)[:, None], u, atol=1e-12)


def test_left_hip_with_mirrored_force_and_rotations_equals_the_right():
    """cartilage_contact_history mirrors a left hip into the hip frame: force z -> -z and pelvis_from_femur
    conjugated by the mirror (M R M). With a femoral thickness map that is not rotation invariant the head
    rotation changes the answer, and the mirrored left input reproduces the right one exactly (1e-12)."""
    from contact.bearings.cartilage import cartilage_contact_history

    def thick(u):
        return 1.7e-3 + 0.3e-3 * (u @ np.array([0.6, 0.8, 0.0]))

    model = build_natural_cartilage(NaturalHip(femoral_thickness_m=thick), n_faces=3000)
    ang = np.radians([25.0, -15.0])
    rz = np.stack([[[np.cos(a), -np.sin(a), 0], [np.sin(a), np.cos(a), 0], [0, 0, 1]] for a in ang])
    rx = np.array([[1, 0, 0], [0, np.cos(0.3), -np.sin(0.3)], [0, np.sin(0.3), np.cos(0.3)]])
    pelvis_from_femur = rz @ rx  # flexion plus adduction: not symmetric under the z mirror
    on_head = np.array([[60.0, -1700.0, 280.0], [-40.0, -1200.0, 200.0]])
    right = cartilage_contact_history(on_head, model=model, rotations=pelvis_from_femur).contact
    neutral = cartilage_contact_history(on_head, model=model).contact
    assert np.abs(right.peak_pressure / neutral.peak_pressure - 1).max() > 1e-3  # the rotation matters
    M = np.diag([1.0, 1.0, -1.0])
    left = cartilage_contact_history(on_head @ M, model=model, rotations=M @ pelvis_from_femur @ M, side="l").contact
    assert np.all(right.converged) and np.all(left.converged)
    np.testing.assert_allclose(left.pressure, right.pressure, rtol=1e-12, atol=1e-12 * right.peak_pressure.max())
    np.testing.assert_allclose(left.displacement, right.displacement, rtol=0, atol=1e-15)
