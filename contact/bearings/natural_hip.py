"""Parametric natural hip: spherical femoral head and a horseshoe (lunate) acetabular cartilage layer.

Hip frame: origin at the femoral-head centre, axes parallel to OpenSim's pelvis frame: x anterior, y superior,
z lateral. For the right hip that is the pelvis frame itself (z right); a left hip is mirrored (z -> -z) by
``pelvis_to_hip_matrix("l")`` so one description serves both sides. The head frame (femoral surfaces) coincides
with the hip frame in the neutral pose; ``rotation`` arguments are hip_from_head.

Centre-edge angle (Wiberg): in the frontal plane (y-z), the angle from the vertical (+y) to the line from the head
centre to the lateral acetabular rim, positive when the rim lies lateral (+z) of the vertical.

Socket description. The socket pole s is the deepest direction of the acetabulum; the lunate cartilage occupies
the directions u whose angle psi from s is below the rim angle psi_rim(lambda), lambda the azimuth about s
(0 toward the lateral rim in the frontal plane, +90 deg anterior). psi_rim blends the superior, anterior and
posterior coverages (cos^2/sin^2 weights in the upper half; the anterior/posterior values continue down the
horns). Left out: the fossa (a cap of half-angle ``fossa_deg`` about s, shifted ``fossa_offset_deg`` toward the
notch) and the acetabular notch (an inferior sector of ``notch_width_deg``). Anteversion turns the opening
forward about the vertical; s is solved so that the measured CE equals ``ce_angle_deg`` exactly. With
anteversion 0, coverage 90 deg and no fossa/notch the layer is the hemisphere of the analytic hip-stress model.

Radii: femoral articular surface R = head_radius_m; acetabular articular surface R + clearance_m (radial joint
space); bones at R - h_f and R + c + h_a. Thicknesses are floats [m] or callables of unit directions (n,3)
(hip frame for the acetabulum, head frame for the femur) returning (n,) [m].
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

import numpy as np

from ..errors import GeometryError
from ..kernel.mesh import fibonacci_sphere_mesh, sphere_mesh_region
from .hip_frame import CE_RANGE_DEG, pelvis_to_hip_matrix

__all__ = ["NaturalHip", "pelvis_to_hip_matrix"]

Thickness = float | Callable[[np.ndarray], np.ndarray]


def _rot_y(v: float) -> np.ndarray:
    c, s = np.cos(v), np.sin(v)
    return np.array([[c, 0.0, s], [0.0, 1.0, 0.0], [-s, 0.0, c]])


def _thickness(t, u, name):
    h = np.full(u.shape[0], float(t)) if not callable(t) else np.asarray(t(u), dtype=float).reshape(u.shape[0])
    if not np.all(np.isfinite(h)) or np.any(h <= 0):
        raise GeometryError(f"{name} must be finite and > 0 m everywhere, got min {np.nanmin(h)!r} m")
    return h


@dataclass(frozen=True)
class NaturalHip:
    """Parametric natural hip (SI; angles in degrees as named). See the module docstring for the geometry."""

    head_radius_m: float = 0.025
    ce_angle_deg: float = 30.0
    clearance_m: float = 0.0
    acetabular_thickness_m: Thickness = 1.75e-3
    femoral_thickness_m: Thickness = 1.75e-3
    superior_coverage_deg: float = 90.0
    anterior_coverage_deg: float = 85.0
    posterior_coverage_deg: float = 95.0
    anteversion_deg: float = 15.0
    fossa_deg: float = 30.0
    fossa_offset_deg: float = 10.0
    notch_width_deg: float = 60.0

    def __post_init__(self):
        if not (np.isfinite(self.head_radius_m) and 0.005 <= self.head_radius_m <= 0.05):
            raise GeometryError(f"head_radius_m must lie in [0.005, 0.05] m, got {self.head_radius_m!r}")
        lo, hi = CE_RANGE_DEG
        if not (np.isfinite(self.ce_angle_deg) and lo <= self.ce_angle_deg <= hi):
            raise GeometryError(f"ce_angle_deg must lie in [{lo:g}, {hi:g}] deg, got {self.ce_angle_deg!r}")
        if not (np.isfinite(self.clearance_m) and 0.0 <= self.clearance_m < 0.2 * self.head_radius_m):
            raise GeometryError(f"clearance_m must lie in [0, 0.2 R) m, got {self.clearance_m!r}")
        for name in ("acetabular_thickness_m", "femoral_thickness_m"):
            t = getattr(self, name)
            if not callable(t) and not (np.isfinite(t) and 0.0 < t < 0.5 * self.head_radius_m):
                raise GeometryError(f"{name} must be > 0 m (and < R/2) or a callable of directions, got {t!r}")
        for name in ("superior_coverage_deg", "anterior_coverage_deg", "posterior_coverage_deg"):
            if not (30.0 <= getattr(self, name) <= 120.0):
                raise GeometryError(f"{name} must lie in [30, 120] deg, got {getattr(self, name)!r}")
        if not (-45.0 <= self.anteversion_deg <= 45.0):
            raise GeometryError(f"anteversion_deg must lie in [-45, 45] deg, got {self.anteversion_deg!r}")
        if not (
            0.0
            <= self.fossa_deg
            < 0.8 * min(self.superior_coverage_deg, self.anterior_coverage_deg, self.posterior_coverage_deg)
        ):
            raise GeometryError(f"fossa_deg must lie in [0, 0.8 x the smallest coverage), got {self.fossa_deg!r}")
        if not (0.0 <= self.notch_width_deg <= 150.0) or not (0.0 <= self.fossa_offset_deg <= 45.0):
            raise GeometryError("notch_width_deg must lie in [0, 150] deg and fossa_offset_deg in [0, 45] deg")
        object.__setattr__(self, "_frame", self._solve_frame())

    # -- socket frame -------------------------------------------------------------------------------------------
    def _frame_for(self, phi_s: float) -> np.ndarray:
        s = np.array([0.0, np.cos(phi_s), np.sin(phi_s)])
        t = np.array([0.0, -np.sin(phi_s), np.cos(phi_s)])
        Ry = _rot_y(np.radians(self.anteversion_deg))
        s, t = Ry @ s, Ry @ t
        return np.array([t, np.cross(s, t), s])  # rows: lambda = 0, lambda = +90 (anterior), pole

    def _rim_angle(self, lam):
        c2, s2 = np.cos(lam) ** 2, np.sin(lam) ** 2
        side = np.where(lam > 0, self.anterior_coverage_deg, self.posterior_coverage_deg)
        upper = self.superior_coverage_deg * c2 + side * s2
        return np.radians(np.where(np.abs(lam) <= np.pi / 2, upper, side))

    def _socket_coords(self, u, frame=None):
        F = self._frame if frame is None else frame
        ub = u @ F.T
        return np.arccos(np.clip(ub[:, 2], -1.0, 1.0)), np.arctan2(ub[:, 1], ub[:, 0])

    def _measured_ce(self, frame) -> float:
        # march laterally in the frontal plane from the projection of the socket pole to the first exit at the rim
        phi0 = np.arctan2(frame[2, 2], frame[2, 1])
        phi = phi0 + np.radians(np.arange(0.0, 180.0, 0.01))
        u = np.column_stack([np.zeros_like(phi), np.cos(phi), np.sin(phi)])
        psi, lam = self._socket_coords(u, frame)
        outside = psi > self._rim_angle(lam)
        if not np.any(outside):
            return np.inf
        k = int(np.argmax(outside))
        return float(np.degrees(phi[max(k - 1, 0)]))

    def _solve_frame(self) -> np.ndarray:
        from scipy.optimize import brentq

        if self.anteversion_deg == 0.0:
            return self._frame_for(np.radians(self.ce_angle_deg - self.superior_coverage_deg))
        guess = self.ce_angle_deg - self.superior_coverage_deg

        def g(phi_deg):
            return self._measured_ce(self._frame_for(np.radians(phi_deg))) - self.ce_angle_deg

        phi = brentq(g, guess - 40.0, guess + 40.0, xtol=1e-6)
        return self._frame_for(np.radians(phi))

    @property
    def socket_pole(self) -> np.ndarray:
        """Unit direction of the deepest point of the socket (hip frame)."""
        return self._frame[2].copy()

    def measured_ce_deg(self) -> float:
        """CE angle of the generated rim, measured in the frontal plane (0.01 deg steps)."""
        return self._measured_ce(self._frame)

    def in_lunate(self, u) -> np.ndarray:
        """Whether unit directions u (n,3) (hip frame) lie on the acetabular cartilage."""
        u = np.atleast_2d(np.asarray(u, dtype=float))
        psi, lam = self._socket_coords(u)
        keep = psi <= self._rim_angle(lam)
        if self.fossa_deg > 0:
            off = np.radians(self.fossa_offset_deg)
            F = self._frame
            centre = np.cos(off) * F[2] - np.sin(off) * F[0]  # toward lambda = 180 deg (the notch side)
            keep &= u @ centre < np.cos(np.radians(self.fossa_deg))
        if self.notch_width_deg > 0:
            keep &= np.abs(np.abs(lam) - np.pi) > np.radians(self.notch_width_deg) / 2
        return keep

    # -- meshes -------------------------------------------------------------------------------------------------
    def acetabular_mesh(self, n_faces: int = 20000) -> tuple[np.ndarray, np.ndarray]:
        """Acetabular articular surface (radius R + c), hip frame: vertices (m,3) [m], faces (n,3) wound so the
        normals point toward the head centre. n_faces is approximate."""
        if n_faces < 50:
            raise GeometryError(f"n_faces must be >= 50, got {n_faces}")
        probe, _ = fibonacci_sphere_mesh(20000)
        frac = max(float(np.mean(self.in_lunate(probe))), 1e-3)
        v, f = fibonacci_sphere_mesh(max(int(round(n_faces / (2.0 * frac))) + 2, 12))
        cent = v[f].mean(axis=1)
        cent /= np.linalg.norm(cent, axis=1)[:, None]
        v, f = sphere_mesh_region(v, f, self.in_lunate(cent))
        return v * (self.head_radius_m + self.clearance_m), f[:, ::-1].copy()

    def femoral_mesh(self, n_faces: int = 20000) -> tuple[np.ndarray, np.ndarray]:
        """Femoral articular surface (whole sphere of radius R), head frame, wound outward."""
        v, f = fibonacci_sphere_mesh(max(n_faces // 2 + 2, 12))
        return v * self.head_radius_m, f

    def acetabular_thickness(self, u) -> np.ndarray:
        """Acetabular cartilage thickness [m] at unit directions u (n,3), hip frame."""
        return _thickness(self.acetabular_thickness_m, np.atleast_2d(u), "acetabular_thickness_m")

    def femoral_thickness(self, u) -> np.ndarray:
        """Femoral cartilage thickness [m] at unit directions u (n,3), head frame."""
        return _thickness(self.femoral_thickness_m, np.atleast_2d(u), "femoral_thickness_m")

    @property
    def uniform_femoral_thickness(self) -> bool:
        return not callable(self.femoral_thickness_m)
