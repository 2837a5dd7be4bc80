"""Overlap model of the cartilage bearing: acetabular springs against a radial femoral surface, no ray casting.

The femoral articular surface is a radial function r = rho(u) about the head centre in the head frame
(``SphereSurface`` or a ``RadialHeightMap``). With the head centre at x and orientation Q (hip_from_head),
q_i = Q^T (P_i - x) and

    d_i(x) = (rho(q_i/|q_i|) - |q_i|) / s_i,    dd_i/dx = Q (u_i - grad rho(q_i)) / s_i,

where s_i = -(u_i - grad rho) . Q^T n_i (evaluated once per frame at x = 0) turns the radial gap into the gap along
the spring normal (s_i = 1 for concentric spheres). The femoral thickness h_f,i is read at the same point once per
frame, so the spring bed handed to the shared solver (contact.kernel.solver.solve_frame) is fixed within a frame.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from ..errors import MeshError
from ..kernel.heightmap import RadialHeightMap, SphereSurface

__all__ = ["CartilageGap"]


@dataclass(frozen=True, eq=False)
class CartilageGap:
    """OverlapModel of acetabular springs (points (n,3) [m] relative to the reference head centre, unit normals
    (n,3) toward the head; hip frame) against a femoral surface (head frame). See the module docstring."""

    points: np.ndarray
    normals: np.ndarray
    surface: SphereSurface | RadialHeightMap
    _cache: dict = field(default_factory=dict, repr=False)

    def __post_init__(self):
        object.__setattr__(self, "_pt", np.ascontiguousarray(np.asarray(self.points, dtype=float).T))
        object.__setattr__(self, "_nt", np.ascontiguousarray(np.asarray(self.normals, dtype=float).T))

    @property
    def n_springs(self) -> int:
        return int(self.points.shape[0])

    @property
    def rotation_invariant(self) -> bool:
        return isinstance(self.surface, SphereSurface)

    def _query(self, x, rotation, channels=False):
        """(3,n) layout: Q or None, rho (n,), grad rho (3,n) head frame, channels, |q| (n,), u (3,n) head frame."""
        w = self._pt - np.asarray(x, dtype=float).reshape(3, 1)
        Q = None if (rotation is None or self.rotation_invariant) else np.asarray(rotation, dtype=float)
        q = w if Q is None else Q.T @ w
        rho, g, ch = self.surface.lookup_t(q, channels=channels)
        r = np.sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2])
        u = q / r
        if np.isnan(rho).any():
            bad = np.isnan(rho)
            i = int(np.argmax(bad))
            raise MeshError(f"the femoral surface has no data where {int(bad.sum())} springs look (first: spring {i}, "
                            f"head-frame direction {np.round(u[:, i], 4).tolist()}): a hole, or the surface does not "
                            "cover the acetabulum in this head orientation")
        return Q, rho, g, ch, r, u

    def frame_factors(self, rotation=None) -> tuple[np.ndarray, np.ndarray]:
        """Obliquity s_i (n,) and femoral-surface channels (n, k) at the concentric position for this rotation."""
        key = None if (rotation is None or self.rotation_invariant) else np.asarray(rotation, float).tobytes()
        hit = self._cache.get(key)
        if hit is None:
            Q, rho, g, ch, r, u = self._query(np.zeros(3), rotation, channels=True)
            ch = ch.T
            if np.any(np.isnan(ch)):
                i = int(np.argmax(np.isnan(ch).any(axis=1)))
                raise MeshError(f"no femoral cartilage thickness under spring {i} (head-frame direction "
                                f"{np.round(u[:, i], 4).tolist()}): the femoral bone surface does not cover it")
            m = self._nt if Q is None else Q.T @ self._nt
            s = -((u - g) * m).sum(axis=0)
            if np.any(s <= 0.2):
                i = int(np.argmin(s))
                raise MeshError(f"spring {i} meets the femoral surface at {np.degrees(np.arccos(min(s[i], 1))):.0f} "
                                "deg from its normal (> 78 deg): the surfaces do not face each other there")
            if len(self._cache) > 8:
                self._cache.clear()
            hit = self._cache[key] = (s, ch, 1.0 / s)
        return hit[0], hit[1]

    def overlap_active_t(self, x, rotation=None):
        """Solver fast path: d (n,), indices of springs with d > 0, their dd/dx transposed (3, m)."""
        self.frame_factors(rotation)
        key = None if (rotation is None or self.rotation_invariant) else np.asarray(rotation, float).tobytes()
        inv_s = self._cache[key][2]
        Q, rho, g, _, r, u = self._query(x, rotation)
        d = (rho - r) * inv_s
        idx = np.flatnonzero(d > 0.0)
        jt = (np.take(u, idx, axis=1) - np.take(g, idx, axis=1)) * inv_s[idx]
        return d, idx, (jt if Q is None else Q @ jt)

    def overlap(self, x, rotation=None):
        s, _ = self.frame_factors(rotation)
        Q, rho, g, _, r, u = self._query(x, rotation)
        jt = (u - g) / s
        return (rho - r) / s, (jt if Q is None else Q @ jt).T
