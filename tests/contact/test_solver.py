"""3-D DEA solver on concentric spheres against the closed-form oracles of CONTACT_PHYSICS.md.

Meshes: 10 000 faces unless stated (the oracles converge to well under 1 % there, see the mesh-independence test).
Tolerances: 1 % for mesh-sensitive quantities (peak, mean, displacement: the face-centroid sampling of the pole
and of the cap edge), 1e-10 for force balance (Newton's stopping test). Contact area is a sum of whole faces and
the parametric mesh is built of rings (~1.9 deg apart at 10 k faces), so an axial cap's area moves in ring-sized
steps: it is compared at 1 % with the oracle's own face-by-face prediction (faces whose oracle overlap is > 0)
and at 3 % with the continuous cap area.
"""

import numpy as np
import pytest
from scipy.optimize import brentq

from contact import solve_history
from contact.bearings.liner import LinerGeometry, build_liner
from contact.errors import GeometryError, LoadError
from contact.kernel.bed import SphereGap, SpringBed
from contact.kernel.laws import LinearLaw, LogLaw, PowerLaw, TangentStiffeningLaw, confined_modulus
from contact.kernel.series import SolveStatus
from contact.kernel.solver import solve_frame

F = 2000.0
LAW = LinearLaw()


@pytest.fixture(scope="module")
def zero10k():
    return build_liner(LinerGeometry(radial_clearance_mm=0.0, n_faces=10000))


@pytest.fixture(scope="module")
def clear10k():
    return build_liner(LinerGeometry(radial_clearance_mm=0.05, n_faces=10000))


def polar(bed):
    return np.arccos(np.clip(-bed.normals @ np.array([0.0, 0.0, 1.0]), -1, 1))


def exact_oracle(law, force, R, Rc, h):
    """Concentric spheres, load on the axis, by 1-D quadrature (no mesh, no Newton): the exact ray-sphere
    overlap along the normal d(u) = T u - Rc + sqrt(R^2 - T^2 (1 - u^2)), u = cos(gamma), over the hemisphere.
    Returns (T, peak, contact-cap cos(gamma) limit, area on the cup sphere, overlap function d(T, cos gamma))."""

    def d(T, u):  # = T u - Rc + sqrt(R^2 - T^2 (1 - u^2)), written without cancellation
        s2 = T * T * (1.0 - u * u)
        return T * u - (Rc - R) - s2 / (R + np.sqrt(R * R - s2))

    def onset(T):
        return 0.0 if d(T, 0.0) >= 0 else brentq(lambda u: d(T, u), 0.0, 1.0, xtol=1e-15)

    gx, gw = np.polynomial.legendre.leggauss(200)  # integrand is smooth on [u0, 1]: Gauss-Legendre is exact-ish

    def total(T):
        u0 = onset(T)
        u = u0 + (1.0 - u0) * (gx + 1.0) / 2.0
        p = law.pressure(np.maximum(d(T, u), 0.0), np.full(u.size, h))[0]
        return 2 * np.pi * Rc**2 * (1.0 - u0) / 2.0 * float(gw @ (p * u)) - force

    T = brentq(total, Rc - R + 1e-12, Rc - R + 0.5 * h, xtol=1e-18, rtol=1e-14)
    u0 = onset(T)
    return T, law.pressure(np.array([d(T, 1.0)]), np.array([h]))[0][0], u0, 2 * np.pi * Rc**2 * (1 - u0), d


def oracle_face_area(bed, T, d):
    """Area of the faces whose oracle overlap at their polar angle is positive (the mesh-quantised cap)."""
    return float(bed.areas[d(T, np.cos(polar(bed))) > 0].sum())


def test_cosine_law_zero_clearance(zero10k):
    """Zero clearance (Brinckmann/Iglic): p = p0 cos(gamma), p0 = 3F/(2 pi R^2), mean p0/2 (area-weighted),
    T = 3 F h/(2 pi R^2 E'), contact everywhere. 1 % on peak/mean/T; face by face |p - p0 cos| <= 1 % of p0."""
    bed, R = zero10k.bed, zero10k.head_radius
    s = solve_frame(bed, zero10k.gap(), LAW, [0.0, 0.0, F])
    p0 = 3 * F / (2 * np.pi * R**2)
    assert s.status == SolveStatus.CONVERGED and s.residual <= 1e-10
    assert s.peak_pressure == pytest.approx(p0, rel=0.01)
    assert s.mean_pressure == pytest.approx(p0 / 2, rel=0.01)
    assert s.displacement[2] == pytest.approx(3 * F * 9e-3 / (2 * np.pi * R**2 * LAW.modulus), rel=0.01)
    assert np.abs(s.displacement[:2]).max() < 1e-3 * s.displacement[2]
    assert s.contact_fraction == 1.0 and s.edge_loading  # contact everywhere, rim ring included
    np.testing.assert_allclose(s.pressure, p0 * np.cos(polar(bed)), atol=0.01 * p0)
    assert s.cop_angle < 1e-3 and np.linalg.norm(s.centre_of_pressure) == pytest.approx(bed.design_radius)


def test_cosine_law_on_an_uneven_mesh_and_the_area_weighted_mean():
    """Trap 4 on a deliberately uneven mesh: faces within 45 deg of the pole subdivided twice (face areas vary
    21x, the small ones where the pressure is high). Zero clearance, axial load: the cosine law still holds face
    by face (1 % of p0), the area-weighted mean is p0/2 (1 %), while the plain mean over faces reads > 40 % high
    (58 % here), so the test tells the two means apart."""
    import trimesh

    from contact.bearings.liner import spherical_areas
    from contact.kernel.mesh import hemisphere_mesh, project_to_sphere

    R = 0.014
    v, f = hemisphere_mesh(4000)
    for _ in range(2):
        c = v[f].mean(axis=1)
        near_pole = np.flatnonzero(c[:, 2] / np.linalg.norm(c, axis=1) > np.cos(np.radians(45.0)))
        v, f = trimesh.remesh.subdivide(v, f, face_index=near_pole)
    v = R * v / np.linalg.norm(v, axis=1)[:, None]
    points, normals = project_to_sphere(v[f].mean(axis=1), np.zeros(3), R)
    areas = spherical_areas(v, f, np.zeros(3), R)
    assert areas.max() / areas.min() > 10 and areas.sum() == pytest.approx(2 * np.pi * R**2, rel=1e-12)
    rim = (np.abs(v[f][:, :, 2]) < 1e-12).any(axis=1)
    bed = SpringBed(points, normals, areas, np.full(len(f), 9e-3), rim, radius=R)
    s = solve_frame(bed, SphereGap.for_bed(bed, R), LAW, [0.0, 0.0, F])
    p0 = 3 * F / (2 * np.pi * R**2)
    assert s.status == SolveStatus.CONVERGED and s.residual <= 1e-10 and s.contact_fraction == 1.0
    np.testing.assert_allclose(s.pressure, p0 * np.cos(polar(bed)), atol=0.01 * p0)
    assert s.peak_pressure == pytest.approx(p0, rel=0.01)
    assert s.mean_pressure == pytest.approx(p0 / 2, rel=0.01)
    assert s.pressure.mean() > 1.4 * p0 / 2  # what an unweighted mean would report


def test_clearance_cap(clear10k):
    """Radial clearance c: cap cos(gamma) >= m = c/T, F = (pi Rc^2 k T/3)(1-m)^2(2+m), peak k(T-c),
    area 2 pi Rc^2 (1-m), mean = peak/2 (small-displacement closed form; areas on the cup sphere Rc -- the
    doc's R Rc differs by c/R = 0.4 %). 1 % vs the closed form, 0.5 % vs the exact quadrature; the cap edge
    is located to within one ring of faces (~1.5 deg)."""
    g = clear10k.geometry
    R, Rc, h, c = g.head_radius, g.cup_radius, g.thickness_mm * 1e-3, g.radial_clearance_mm * 1e-3
    k = LAW.modulus / h
    T = brentq(lambda T: np.pi * Rc**2 * k * T / 3 * (1 - c / T) ** 2 * (2 + c / T) - F, c * (1 + 1e-12), c + h)
    m = c / T
    s = solve_frame(clear10k.bed, clear10k.gap(), LAW, [0.0, 0.0, F])
    assert s.residual <= 1e-10
    assert s.peak_pressure == pytest.approx(k * (T - c), rel=0.01)
    assert s.contact_area == pytest.approx(2 * np.pi * Rc**2 * (1 - m), rel=0.03)
    assert s.mean_pressure == pytest.approx(s.peak_pressure / 2, rel=0.01)
    assert s.displacement[2] == pytest.approx(T, rel=0.01)
    assert s.max_overlap == pytest.approx(T - c, rel=0.01)  # at the pole: peak / k
    assert s.contact_fraction == pytest.approx(s.contact_area / (2 * np.pi * Rc**2), rel=1e-12)  # the hemisphere
    edge = polar(clear10k.bed)[s.pressure > 0].max()
    assert edge == pytest.approx(np.arccos(m), abs=np.radians(1.5))
    Tx, peak_x, _, area_x, d = exact_oracle(LAW, F, R, Rc, h)
    assert s.peak_pressure == pytest.approx(peak_x, rel=0.005)
    assert s.contact_area == pytest.approx(oracle_face_area(clear10k.bed, Tx, d), rel=0.01)
    assert s.contact_area == pytest.approx(area_x, rel=0.03)
    assert not s.edge_loading


@pytest.mark.parametrize(
    "law",
    [LogLaw(10e6, 0.43), TangentStiffeningLaw(10e6, 0.43, alpha=1.25), PowerLaw(K=30e6, n=2.0)],
    ids=["log", "tangent-stiffening", "power2"],
)
def test_nonlinear_laws_vs_quadrature(law):
    """Soft thin layer (E = 10 MPa, h = 0.3 mm, 0.1 mm clearance) strained to ~25 %, where the laws differ from
    linear by > 10 %: DEA peak, area and displacement vs the 1-D quadrature oracle, 1 %."""
    geo = LinerGeometry(radial_clearance_mm=0.1, thickness_mm=0.3, n_faces=10000)
    liner = build_liner(geo)
    force = 1500.0
    s = solve_frame(liner.bed, liner.gap(), law, [0.0, 0.0, force])
    T, peak, _, area, d = exact_oracle(law, force, geo.head_radius, geo.cup_radius, 3e-4)
    assert s.status == SolveStatus.CONVERGED and s.residual <= 1e-10
    assert 0.1 < s.max_overlap / 3e-4 < 0.6
    assert s.peak_pressure == pytest.approx(peak, rel=0.01)
    assert s.contact_area == pytest.approx(oracle_face_area(liner.bed, T, d), rel=0.01)
    assert s.contact_area == pytest.approx(area, rel=0.03)
    assert s.displacement[2] == pytest.approx(T, rel=0.01)


def test_power_law_peak_zero_clearance(zero10k):
    """P = K eps^n at zero clearance: peak = (n + 2) F / (2 pi R^2), 1 %."""
    R = zero10k.head_radius
    for n in (1.5, 3.0):
        peak = (n + 2) * F / (2 * np.pi * R**2)
        law = PowerLaw(K=peak / 0.002**n, n=n)  # peak strain 0.2 %: small displacement (T/R ~ 1e-3)
        s = solve_frame(zero10k.bed, zero10k.gap(), law, [0.0, 0.0, F])
        assert s.peak_pressure == pytest.approx(peak, rel=0.01)


def test_rotational_invariance_inside_the_liner(clear10k):
    """Tilting the load 30 deg (cap half-angle ~48 deg, so the cap stays inside) and spinning it about the axis
    changes neither peak nor area (1 %); the head moves along the load (to 1e-4 rad)."""
    bed, gap = clear10k.bed, clear10k.gap()
    ref = solve_frame(bed, gap, LAW, [0.0, 0.0, F])
    for tilt, spin in ((30, 0), (30, 100), (20, 250)):
        t, p = np.radians(tilt), np.radians(spin)
        load = F * np.array([np.sin(t) * np.cos(p), np.sin(t) * np.sin(p), np.cos(t)])
        s = solve_frame(bed, gap, LAW, load)
        assert s.residual <= 1e-10 and not s.edge_loading
        assert s.peak_pressure == pytest.approx(ref.peak_pressure, rel=0.01)
        assert s.contact_area == pytest.approx(ref.contact_area, rel=0.01)
        u = s.displacement / np.linalg.norm(s.displacement)
        assert np.arccos(np.clip(u @ load / F, -1, 1)) < 1e-4
        assert s.cop_angle == pytest.approx(np.radians(tilt), abs=1e-3)


def test_edge_loading(clear10k):
    """Load 70 deg from the pole: the cap (half-angle ~48 deg) is cut by the rim. The peak rises and the area
    falls vs the axial load; the rim springs carry load (edge_loading); the 3-D solver still balances the force
    (1e-10) while the literal 1-D methods leave > 5 % of |F| unbalanced sideways and under-predict the peak."""
    bed, gap = clear10k.bed, clear10k.gap()
    ref = solve_frame(bed, gap, LAW, [0.0, 0.0, F])
    t = np.radians(70)
    load = F * np.array([np.sin(t), 0.0, np.cos(t)])
    s = solve_frame(bed, gap, LAW, load)
    assert s.status == SolveStatus.CONVERGED and s.residual <= 1e-10
    assert s.edge_loading and s.peak_pressure > 1.1 * ref.peak_pressure and s.contact_area < 0.9 * ref.contact_area
    for method in ("literal_1d", "normal_1d"):
        lit = solve_history(bed, gap, LAW, load[None], method=method)
        assert lit.residual[0] > 0.05
        assert lit.peak_pressure[0] < 0.95 * s.peak_pressure
        with pytest.raises(LoadError, match="frame 0: the load .* points out of the bearing"):
            solve_history(bed, gap, LAW, np.array([[0.0, 0.0, -F]]), method=method)  # straight out of the cup


def test_literal_bias():
    """Overlap along the load (trap 1): uniform pressure at zero clearance, peak = F/(pi R^2) = 2/3 of the
    cosine-law peak (1 %); at 0.05 mm clearance 4-9 % low (the doc's measured 5-7 % on 22 k faces)."""
    for c, lo, hi in ((0.0, 0.325, 0.342), (0.05, 0.04, 0.09)):
        liner = build_liner(LinerGeometry(radial_clearance_mm=c, n_faces=10000))
        good = solve_frame(liner.bed, liner.gap(), LAW, [0.0, 0.0, F])
        lit = solve_history(liner.bed, liner.gap(), LAW, np.array([[0.0, 0.0, F]]), method="literal_1d")
        assert lo < 1 - lit.peak_pressure[0] / good.peak_pressure < hi
        if c == 0.0:
            p = lit.pressure[0][lit.pressure[0] > 0]
            assert p.max() == pytest.approx(p.min(), rel=1e-9)
            assert p.max() == pytest.approx(F / (np.pi * liner.head_radius**2), rel=0.01)


def test_mesh_independence():
    """Peak and area change < 1 % between 10 k and 40 k faces (clearance 0.05 mm, tilted 25 deg load)."""
    load = F * np.array([np.sin(0.45), 0.0, np.cos(0.45)])
    out = []
    for n in (10000, 40000):
        liner = build_liner(LinerGeometry(n_faces=n))
        out.append(solve_frame(liner.bed, liner.gap(), LAW, load))
    assert out[0].peak_pressure == pytest.approx(out[1].peak_pressure, rel=0.01)
    assert out[0].contact_area == pytest.approx(out[1].contact_area, rel=0.01)


def test_history_balance_warm_start_determinism_pickle(clear10k):
    """A walking-like history: every frame balanced to 1e-10, zero-load frames flagged, warm starts converge
    in a few iterations, two runs bit-identical, pickle round-trip exact."""
    import pickle

    t = np.linspace(0, 1, 41)
    mag = 1800 * (np.exp(-(((t - 0.2) / 0.08) ** 2)) + 0.9 * np.exp(-(((t - 0.5) / 0.08) ** 2))) + 200
    ang = np.radians(10 + 15 * t)
    forces = np.column_stack([mag * np.sin(ang), 0.2 * mag * np.sin(6 * t), mag * np.cos(ang)])
    forces[20] = 0.0
    a = solve_history(clear10k.bed, clear10k.gap(), LAW, forces)
    b = solve_history(clear10k.bed, clear10k.gap(), LAW, forces)
    st = a.statuses()
    assert st[20] == SolveStatus.ZERO_LOAD and np.all(a.pressure[20] == 0) and a.contact_area[20] == 0
    ok = [i for i in range(41) if i != 20]
    assert all(st[i] == SolveStatus.CONVERGED for i in ok)
    assert a.residual[ok].max() <= 1e-10 and a.iterations[ok[1:]].max() <= 8
    for name in ("pressure", "displacement", "peak_pressure", "centre_of_pressure", "iterations"):
        assert np.array_equal(getattr(a, name), getattr(b, name), equal_nan=True)
    c = pickle.loads(pickle.dumps(a))
    assert np.array_equal(c.pressure, a.pressure) and c.frame(3).peak_pressure == a.peak_pressure[3]
    names, table = a.table()
    assert table.shape == (41, len(names)) and names[0] == "frame"
    assert np.allclose(table[:, names.index("peak_pressure_mpa")], a.peak_pressure * 1e-6)


def test_sphere_gap_jacobian_by_finite_differences(clear10k):
    """dd/dx of the exact ray-sphere overlap vs central differences (step 1e-9 m, abs 1e-6), and the fast
    transposed path equals the general one."""
    gap = clear10k.gap()
    rng = np.random.default_rng(0)
    for _ in range(3):
        x = rng.normal(scale=4e-5, size=3)
        d, jac = gap.overlap(x)
        for j in range(3):
            e = np.zeros(3)
            e[j] = 1e-9
            fd = (gap.overlap(x + e)[0] - gap.overlap(x - e)[0]) / 2e-9
            np.testing.assert_allclose(jac[:, j], fd, atol=1e-6)
        d2, idx, jt = gap.overlap_active_t(x)
        np.testing.assert_allclose(d2, d, atol=1e-15)
        np.testing.assert_array_equal(idx, np.flatnonzero(d > 0))
        np.testing.assert_allclose(jt.T, jac[idx], atol=1e-12)
    # non-radial path (points off the -R n line) agrees with the radial one
    bed = clear10k.bed
    general = SphereGap(bed.points + 1e-12, bed.normals, clear10k.head_radius)
    x = np.array([1e-5, -2e-5, 6e-5])
    np.testing.assert_allclose(general.overlap_active_t(x)[0], gap.overlap_active_t(x)[0], atol=1e-11)


def test_bad_inputs(clear10k):
    """NaN frames and through-the-layer loads raise LoadError naming the frame; bad beds raise GeometryError."""
    bed, gap = clear10k.bed, clear10k.gap()
    forces = np.tile([0.0, 0.0, F], (5, 1))
    forces[3, 1] = np.nan
    with pytest.raises(LoadError, match="frame 3"):
        solve_history(bed, gap, LAW, forces)
    with pytest.raises(LoadError, match="shape"):
        solve_history(bed, gap, LAW, np.zeros((4, 2)))
    soft = LinearLaw(E=1e3, nu=0.3)
    with pytest.raises(LoadError, match="frame 1.*through the layer"):
        solve_history(bed, gap, soft, np.array([[0, 0, 1e-3], [0, 0, 5e3]]))
    with pytest.raises(ValueError, match="method"):
        solve_history(bed, gap, LAW, forces[:1], method="2d")
    n = 4
    good = dict(points=np.ones((n, 3)), normals=np.tile([0, 0, -1.0], (n, 1)), areas=np.ones(n),
                thickness=np.ones(n), rim=np.zeros(n, bool))  # fmt: skip
    SpringBed(**good)
    bads = [("areas", -np.ones(n)), ("thickness", np.zeros(n)), ("normals", np.ones((n, 3)))]
    bads += [("points", np.ones((n, 2))), ("areas", np.ones(n + 1)), ("thickness", np.full(n, np.nan))]
    for key, bad in bads:
        with pytest.raises(GeometryError):
            SpringBed(**{**good, key: bad})
    assert confined_modulus(940e6, 0.46) == LAW.modulus


class _PlainGap:
    """An OverlapModel with only the protocol's overlap() (no fast path), recording the rotations it gets."""

    def __init__(self, gap):
        self.gap, self.n_springs, self.seen = gap, gap.n_springs, []

    def overlap(self, x, rotation=None):
        self.seen.append(rotation)
        return self.gap.overlap(x)


def test_generic_overlap_model_path(clear10k):
    """Any OverlapModel works: the protocol-only path gives the fast path's answer (1e-9) and receives the
    per-frame rotations unchanged."""
    from contact.kernel.bed import OverlapModel

    plain = _PlainGap(clear10k.gap())
    assert isinstance(plain, OverlapModel)
    forces = np.array([[0.0, 0.0, F], [400.0, 100.0, 1500.0]])
    rots = np.stack([np.eye(3), np.array([[0.0, -1, 0], [1, 0, 0], [0, 0, 1]])])
    a = solve_history(clear10k.bed, plain, LAW, forces, rotations=rots)
    b = solve_history(clear10k.bed, clear10k.gap(), LAW, forces)
    np.testing.assert_allclose(a.pressure, b.pressure, rtol=1e-9, atol=1e-9 * b.peak_pressure.max())
    assert a.residual.max() <= 1e-10
    assert any(r is not None and np.array_equal(r, rots[1]) for r in plain.seen)


def test_load_grazing_the_rim_is_a_failed_frame_not_a_through_the_layer_error(clear10k):
    """84-88 deg from the pole (still into the cup) the frictionless head slides out over the rim (> 0.1 mm out of
    the cup, 0.05 mm clearance) and no equilibrium is found. That is a FAILED frame reporting its best iterate
    (finite, residual > 1e-3, pressures within the linear law's range), not a LoadError claiming the load
    pushes the head through the 9 mm layer (overlaps there stay < 0.3 mm); 80 deg still converges."""
    bed, gap = clear10k.bed, clear10k.gap()
    t = np.radians(np.array([80.0, 84.0, 86.0, 88.0]))
    forces = F * np.column_stack([np.sin(t), np.zeros(4), np.cos(t)])
    s = solve_history(bed, gap, LAW, forces)
    assert s.statuses() == [SolveStatus.CONVERGED] + 3 * [SolveStatus.FAILED]
    assert s.residual[0] <= 1e-10 and np.all(s.residual[1:] > 1e-3)
    assert np.all(np.isfinite(s.pressure)) and np.all(s.max_overlap < 3e-4)
    assert np.all(s.displacement[1:, 2] < -1e-4)  # the head centre has left the cup (by more than c)
    summary = s.summary()  # history maxima come from the converged frames only
    assert summary["peak_pressure"] == s.peak_pressure[0] and summary["peak_frame"] == 0.0
    assert summary["converged_frames"] == 1.0 and summary["failed_frames"] == 3.0


def test_load_out_of_the_cup_fails_honestly(clear10k):
    """A load pointing 30 deg out of the opening cannot be carried by a frictionless hemisphere (the head
    dislocates): the frame is reported FAILED with residual ~1 rather than a fake equilibrium, and the next
    frame, warm-started from the last converged one, converges again."""
    t = np.radians(120)
    forces = np.array([[0.0, 0.0, F], [F * np.sin(t), 0.0, F * np.cos(t)], [0.0, 0.0, F]])
    s = solve_history(clear10k.bed, clear10k.gap(), LAW, forces)
    assert s.statuses() == [SolveStatus.CONVERGED, SolveStatus.FAILED, SolveStatus.CONVERGED]
    assert s.residual[1] > 0.5 and s.residual[[0, 2]].max() <= 1e-10
    assert s.peak_pressure[2] == pytest.approx(s.peak_pressure[0], rel=1e-9)
