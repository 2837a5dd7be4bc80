"""Radial height map of a star-shaped surface about a centre: rho(u) for directions u, with a fast gradient.

The femoral surface (cartilage or bone) is star-shaped about the head centre, so it is the graph r = rho(u) of a
function of direction. The map samples rho (and optional extra channels, e.g. the femoral cartilage thickness) once
on a regular grid in azimuthal-equidistant coordinates about an ``axis``,

    (X, Y) = psi (cos(lambda), sin(lambda)),   psi = angle from the axis, lambda = azimuth about it,

which is smooth everywhere except at the antipode of the axis (psi = pi); point the axis into the contact region
and the antipode down the femoral neck. A query is a bilinear lookup plus the analytic chain rule, so one
evaluation over 20 k springs costs well under a millisecond: no ray casting per Newton step.

From a mesh, rho is the linear interpolation (in map coordinates) of the VERTEX radii, not a ray cast of the flat
facets: vertices lie on the real surface, so there is no inward faceting bias (for a sphere the map is exactly the
radius). Grid nodes farther than ``hole_factor`` median edge lengths from every vertex are holes (NaN).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..errors import GeometryError, MeshError

__all__ = ["RadialHeightMap", "SphereSurface", "orthonormal_basis"]


def orthonormal_basis(axis) -> np.ndarray:
    """(3,3) matrix whose rows are e1, e2, axis (right-handed, axis unit)."""
    a = np.asarray(axis, dtype=float).reshape(3)
    n = np.linalg.norm(a)
    if not (np.isfinite(n) and n > 0):
        raise GeometryError(f"map axis must be a non-zero finite vector, got {a.tolist()}")
    a = a / n
    helper = np.array([1.0, 0.0, 0.0]) if abs(a[0]) < 0.9 else np.array([0.0, 1.0, 0.0])
    e1 = np.cross(helper, a)
    e1 /= np.linalg.norm(e1)
    return np.array([e1, np.cross(a, e1), a])


@dataclass(frozen=True, eq=False)
class SphereSurface:
    """Analytic sphere of radius [m] about the head centre, with optional constant extra channels (same API)."""

    radius: float
    channels: tuple[float, ...] = ()

    def __post_init__(self):
        if not (np.isfinite(self.radius) and self.radius > 0):
            raise GeometryError(f"sphere radius must be finite and > 0 m, got {self.radius!r}")

    def lookup(self, q: np.ndarray):
        """q (n,3) [m] points relative to the centre (head frame) -> rho (n,), d rho/d q (n,3), channels (n,k)."""
        rho, g, ch = self.lookup_t(np.ascontiguousarray(np.asarray(q, dtype=float).T), channels=True)
        return rho, g.T, ch.T

    def lookup_t(self, q_t: np.ndarray, *, channels: bool = False):
        """Transposed layout: q_t (3,n) -> rho (n,), gradient (3,n), channels (k,n) or None."""
        n = q_t.shape[1]
        ch = np.tile(np.asarray(self.channels, float)[:, None], (1, n)) if channels else None
        return np.full(n, self.radius), np.zeros((3, n)), ch


def _nudge(q1, q2, c):
    """Points on the axis have any azimuth: nudge them off it so the 0/0 limits below stay finite."""
    s2 = q1 * q1 + q2 * q2
    if s2.size and s2.min() < 1e-24 * float((c * c).max()):
        q1 = np.where(s2 < 1e-24 * (s2 + c * c), 1e-12 * np.abs(c), q1)
        s2 = q1 * q1 + q2 * q2
    return q1, s2


def _map_coords(q1, q2, c):
    """Map-basis coordinates (rows) -> X, Y, psi (n,) and the factors of the Jacobian used by _map_gradient."""
    q1, s2 = _nudge(q1, q2, c)
    s = np.sqrt(s2)
    psi = np.arctan2(s, c)
    f = psi / s
    return f * q1, f * q2, psi, (q1, q2, c, s2, f)


def _map_gradient(dX, dY, parts):
    """Chain rule: (d rho/dX, d rho/dY) (n,) -> d rho / d qb (3, n) in the map basis."""
    q1, q2, c, s2, f = parts
    r2 = s2 + c * c
    cs = c / (s2 * r2)
    fs = f / s2
    a = dX * q1 + dY * q2  # radial-in-plane part
    b = dX * q2 - dY * q1  # azimuthal part
    # dX/dqb = cs q1 (q1, q2) + fs q2 (q2, -q1) and likewise for Y; the axial row is -(q1, q2)/r2
    return np.array([cs * a * q1 + fs * b * q2, cs * a * q2 - fs * b * q1, -a / r2])


@dataclass(frozen=True, eq=False)
class RadialHeightMap:
    """Sampled radial function about the origin of the head frame.

    basis (3,3): rows e1, e2, axis (head frame); half_width [rad]: the grid spans X, Y in [-half_width, half_width];
    values (n, n, 1 + k): channel 0 is rho [m], the others are extra channels (e.g. thickness [m]), indexed
    values[i, j] at X = -half_width + i h, Y = -half_width + j h; psi_max [rad]: queries beyond it are NaN.
    """

    basis: np.ndarray
    half_width: float
    values: np.ndarray
    psi_max: float

    def __post_init__(self):
        v = np.ascontiguousarray(self.values, dtype=float)
        if v.ndim != 3 or v.shape[0] != v.shape[1] or v.shape[0] < 2:
            raise GeometryError(f"height-map values must have shape (n, n, channels), got {v.shape}")
        object.__setattr__(self, "values", v)
        object.__setattr__(self, "_h", 2.0 * self.half_width / (v.shape[0] - 1))
        object.__setattr__(self, "_flat", v.reshape(-1, v.shape[2]))
        object.__setattr__(self, "_rho", np.ascontiguousarray(v[:, :, 0].ravel()))

    @property
    def spacing(self) -> float:
        """Grid spacing [rad]."""
        return float(self._h)

    @staticmethod
    def node_directions(axis, n: int, half_width: float) -> tuple[np.ndarray, np.ndarray]:
        """Unit directions (n*n, 3) of the grid nodes (head frame) and their psi (n*n,)."""
        B = orthonormal_basis(axis)
        g = np.linspace(-half_width, half_width, n)
        X, Y = np.meshgrid(g, g, indexing="ij")
        psi = np.hypot(X, Y).ravel()
        lam = np.arctan2(Y, X).ravel()
        u_b = np.stack([np.sin(psi) * np.cos(lam), np.sin(psi) * np.sin(lam), np.cos(psi)], axis=1)
        return u_b @ B, psi

    @classmethod
    def from_function(cls, fn, axis, *, n: int = 601, psi_max_deg: float = 150.0) -> RadialHeightMap:
        """fn(u (m,3) unit directions) -> (m, 1 + k) array [rho, channels...] sampled at the nodes."""
        half, psi_max = cls._extent(n, psi_max_deg)
        u, psi = cls.node_directions(axis, n, half)
        inside = psi <= np.pi - 1e-9
        out = np.asarray(fn(u[inside]), dtype=float)
        out = out.reshape(out.shape[0], -1)
        vals = np.full((u.shape[0], out.shape[1]), np.nan)
        vals[inside] = out
        return cls(orthonormal_basis(axis), half, vals.reshape(n, n, -1), psi_max)

    @classmethod
    def from_mesh(
        cls,
        vertices,
        faces,
        axis,
        *,
        channels=None,
        n: int = 601,
        psi_max_deg: float = 150.0,
        hole_factor: float = 3.0,
        inward: bool = False,
        name: str = "femoral surface",
    ) -> RadialHeightMap:
        """Map of a triangulated surface given in the head frame (vertices (m,3) [m] relative to the head centre).

        channels: optional (m, k) per-vertex values interpolated like the radius; inward: the normals point toward
        the centre (a socket) instead of away (a head). Raises MeshError for an inverted surface or one that folds
        back on itself as seen from the centre (not star-shaped).
        """
        from scipy.interpolate import LinearNDInterpolator
        from scipy.spatial import cKDTree

        v = np.asarray(vertices, dtype=float)
        f = np.asarray(faces, dtype=np.int64)
        used, inv = np.unique(f.ravel(), return_inverse=True)  # only vertices that belong to a face
        v, f = v[used], inv.reshape(f.shape)
        if channels is not None:
            channels = np.asarray(channels, dtype=float)
            channels = channels.reshape(channels.shape[0], -1)[used]
        B = orthonormal_basis(axis)
        r = np.linalg.norm(v, axis=1)
        if np.any(r <= 0):
            raise MeshError(f"{name}: a vertex sits at the head centre; the surface must surround the centre")
        vb = v @ B.T
        X, Y, psi, _ = _map_coords(vb[:, 0], vb[:, 1], vb[:, 2])
        xy = np.column_stack([X, Y])
        # star-shapedness: every face must be seen from the centre from the same side
        tri = v[f]
        facing = np.einsum("ij,ij->i", np.cross(tri[:, 1] - tri[:, 0], tri[:, 2] - tri[:, 0]), tri.mean(axis=1))
        away = facing >= 0 if inward else facing <= 0
        if np.mean(away) > 0.5:
            want = "toward" if inward else "away from"
            raise MeshError(
                f"{name}: {100 * np.mean(away):.0f}% of face normals point the wrong way; the surface is inverted "
                f"(its normals must point {want} the head centre)"
            )
        if np.any(away):
            raise MeshError(
                f"{name}: {int(away.sum())} faces (first {int(np.argmax(away))}) are seen from behind from "
                "the head centre: the surface folds back (not star-shaped) or has inconsistent winding"
            )
        vals = r[:, None] if channels is None else np.column_stack([r, np.asarray(channels, dtype=float)])
        half, psi_max = cls._extent(n, psi_max_deg)
        u_nodes, psi_nodes = cls.node_directions(axis, n, half)
        g = np.linspace(-half, half, n)
        GX, GY = np.meshgrid(g, g, indexing="ij")
        nodes = np.column_stack([GX.ravel(), GY.ravel()])
        interp = LinearNDInterpolator(xy, vals)
        out = interp(nodes)
        out = np.asarray(out, dtype=float).reshape(n * n, -1)
        dirs = v / r[:, None]  # holes: node directions far (on the unit sphere) from every vertex direction
        edges = np.linalg.norm(np.diff(dirs[np.concatenate([f, f[:, :1]], axis=1)], axis=1), axis=2)
        dist, near = cKDTree(dirs).query(u_nodes)
        # next to an open boundary (outside the interpolant's hull) continue with the nearest vertex's values, so
        # springs at the rim keep a full bilinear stencil; far from every vertex is a hole
        edge_fill = np.isnan(out).any(axis=1) & (dist <= hole_factor * float(np.median(edges)))
        out[edge_fill] = vals[near[edge_fill]]
        out[dist > hole_factor * float(np.median(edges))] = np.nan
        out[psi_nodes > np.pi - 1e-9] = np.nan
        return cls(B, half, out.reshape(n, n, -1), psi_max)

    @staticmethod
    def _extent(n: int, psi_max_deg: float) -> tuple[float, float]:
        if not (2 <= n <= 4001):
            raise GeometryError(f"height-map grid size must lie in [2, 4001], got {n}")
        if not (0.0 < psi_max_deg <= 170.0):
            raise GeometryError(f"psi_max_deg must lie in (0, 170] deg, got {psi_max_deg}")
        psi_max = np.radians(psi_max_deg)
        h = psi_max / ((n - 1) / 2 - 2)  # two spare cells beyond psi_max so the bilinear stencil stays inside
        return h * (n - 1) / 2, psi_max

    def lookup(self, q: np.ndarray):
        """q (m,3) [m] points relative to the centre (head frame) -> rho (m,), d rho/d q (m,3), channels (m,k).

        NaN where the direction is beyond psi_max or falls in a hole of the map.
        """
        rho, g, ch = self.lookup_t(np.ascontiguousarray(np.asarray(q, dtype=float).T), channels=True)
        return rho, g.T, ch.T

    def lookup_t(self, q_t: np.ndarray, *, channels: bool = False):
        """Transposed layout (fast): q_t (3,m) -> rho (m,), gradient (3,m), channels (k,m) or None."""
        B = self.basis
        qb = B @ q_t
        X, Y, psi, parts = _map_coords(qb[0], qb[1], qb[2])
        n = self.values.shape[0]
        h = self._h
        fi = (X + self.half_width) / h
        fj = (Y + self.half_width) / h
        i0 = np.clip(np.floor(fi).astype(np.int64), 0, n - 2)
        j0 = np.clip(np.floor(fj).astype(np.int64), 0, n - 2)
        t = fi - i0
        s = fj - j0
        k = i0 * n + j0
        V = self._rho
        v00, v10, v01, v11 = V[k], V[k + n], V[k + 1], V[k + n + 1]
        a0, a1 = v00 + s * (v01 - v00), v10 + s * (v11 - v10)
        rho = a0 + t * (a1 - a0)
        dX = (a1 - a0) / h
        dY = ((v01 - v00) + t * ((v11 - v10) - (v01 - v00))) / h
        grad = B.T @ _map_gradient(dX, dY, parts)
        far = psi > self.psi_max
        if np.any(far):
            rho = np.where(far, np.nan, rho)
        ch = None
        if channels:
            W = self._flat[:, 1:]
            tt, ss = t[:, None], s[:, None]
            ch = ((1 - tt) * ((1 - ss) * W[k] + ss * W[k + 1]) + tt * ((1 - ss) * W[k + n] + ss * W[k + n + 1])).T
            if np.any(far):
                ch = np.where(far, np.nan, ch)
        return rho, grad, ch
