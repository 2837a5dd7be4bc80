"""Radial height map: lookup vs exact sphere distance, gradient vs finite differences, mesh pathologies."""

import numpy as np
import pytest

from contact.errors import MeshError
from contact.kernel.heightmap import RadialHeightMap, SphereSurface
from contact.kernel.mesh import fibonacci_sphere_mesh

R = 0.025
C = np.array([0.6e-3, -0.4e-3, 0.9e-3])  # sphere centre offset from the map origin [m]
AXIS = np.array([0.2, 1.0, -0.3])


def _rho_exact(u):
    """Radius of the offset sphere |p - C| = R along unit directions u from the origin."""
    b = u @ C
    return b + np.sqrt(R**2 - C @ C + b * b)


def _directions(n, max_angle_deg, seed=1):
    rng = np.random.default_rng(seed)
    a = AXIS / np.linalg.norm(AXIS)
    v = rng.normal(size=(4 * n, 3))
    v /= np.linalg.norm(v, axis=1)[:, None]
    return v[v @ a > np.cos(np.radians(max_angle_deg))][:n]


@pytest.fixture(scope="module")
def offset_map():
    return RadialHeightMap.from_function(lambda u: _rho_exact(u)[:, None], AXIS, n=401)


def test_lookup_matches_exact_sphere_distance(offset_map):
    u = _directions(3000, 140.0)
    rho, _, _ = offset_map.lookup(u * 0.02)  # any radius: the map depends on direction only
    # bilinear error <= h^2/8 * |second derivative of rho in map coordinates|; rho'' ~ |C| on the sphere, and the
    # equidistant map stretches it by up to (psi/sin psi)^2 = 14.4 at psi = 140 deg
    bound = offset_map.spacing**2 / 8 * np.linalg.norm(C) * 14.4
    assert np.max(np.abs(rho - _rho_exact(u))) < bound


def test_gradient_matches_finite_differences(offset_map):
    q = _directions(300, 140.0, seed=2) * 0.026
    _, g, _ = offset_map.lookup(q)
    eps = 1e-8  # central differences: rounding ~ 1e-16 * R / eps ~ 3e-10; the interpolant is smooth within a cell
    for k in range(3):
        dq = np.zeros(3)
        dq[k] = eps
        fd = (offset_map.lookup(q + dq)[0] - offset_map.lookup(q - dq)[0]) / (2 * eps)
        assert np.allclose(g[:, k], fd, rtol=0.0, atol=5e-9)
    # and the smooth surface's own gradient (tangential, homogeneous of degree 0 in q)
    u = q / np.linalg.norm(q, axis=1)[:, None]
    assert np.allclose(np.einsum("ij,ij->i", g, q), 0.0, atol=1e-12)
    h = 1e-6
    for k in range(3):
        dq = np.zeros(3)
        dq[k] = h
        exact = (_rho_exact((q + dq) / np.linalg.norm(q + dq, axis=1)[:, None])
                 - _rho_exact((q - dq) / np.linalg.norm(q - dq, axis=1)[:, None])) / (2 * h)
        # piecewise-bilinear gradient: error O(h |rho''| (psi/sin psi)^2 / |q|)
        assert np.max(np.abs(g[:, k] - exact)) < offset_map.spacing * np.linalg.norm(C) * 14.4 / 0.026
    assert u.shape == q.shape


def test_mesh_map_of_a_sphere_is_exact():
    v, f = fibonacci_sphere_mesh(3000)
    hm = RadialHeightMap.from_mesh(v * R, f, AXIS, channels=np.full((len(v), 1), 1.5e-3), n=301)
    q = _directions(2000, 145.0) * 0.02
    rho, g, ch = hm.lookup(q)
    assert np.allclose(rho, R, rtol=1e-13)
    assert np.max(np.abs(g)) < 1e-12 and np.allclose(ch[:, 0], 1.5e-3, rtol=1e-13)
    s = SphereSurface(R, (1.5e-3,))
    r2, g2, c2 = s.lookup(q)
    assert np.allclose(r2, rho, rtol=1e-13) and np.allclose(c2, ch)


def test_offset_sphere_mesh_map_vs_exact():
    v, f = fibonacci_sphere_mesh(20000)
    hm = RadialHeightMap.from_mesh(v * R + C, f, AXIS, n=401)
    u = _directions(2000, 140.0)
    rho, _, _ = hm.lookup(u)
    # linear interpolation of vertex radii: error <= edge^2/8 * |rho''| * (psi/sin psi)^2 with angular edges of
    # about sqrt(8 pi / (sqrt(3) n)) rad for n near-uniform vertices, plus the grid's own bilinear error
    edge = np.sqrt(8 * np.pi / (np.sqrt(3) * 20000))
    bound = (edge**2 + hm.spacing**2) / 8 * np.linalg.norm(C) * 14.4
    assert np.max(np.abs(rho - _rho_exact(u))) < bound


def test_inverted_folded_and_holes():
    v, f = fibonacci_sphere_mesh(2000)
    with pytest.raises(MeshError, match="inverted"):
        RadialHeightMap.from_mesh(v * R, f[:, ::-1], AXIS, n=101)
    bad = f.copy()
    bad[:5] = bad[:5, ::-1]
    with pytest.raises(MeshError, match="folds back|inconsistent"):
        RadialHeightMap.from_mesh(v * R, bad, AXIS, n=101)
    a = AXIS / np.linalg.norm(AXIS)
    cent = v[f].mean(axis=1)
    keep = cent @ a < 0.9  # cut a cap-shaped hole around the axis
    hm = RadialHeightMap.from_mesh(v * R, f[keep], AXIS, n=201)
    side = np.cross(a, [1.0, 0.0, 0.0])
    rho, _, _ = hm.lookup(np.array([a, side / np.linalg.norm(side)]))
    assert np.isnan(rho[0]) and np.isfinite(rho[1])
