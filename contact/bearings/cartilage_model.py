"""The cartilage spring bed: acetabular springs from a parametric hip or from meshes, thickness of both layers.

Springs. One spring per acetabular articular face, from a reference point ON the surface (the face centroid moved
radially, about the head centre, to the mean radius of its vertices: exact for a sphere, no faceting bias) along
the face normal toward the head. Its overlap is the thickness sum minus the bone-to-bone distance along the spring,
h_a + h_f - g_bone, which equals how far the femoral articular surface has passed the acetabular one (the distance
query is :class:`contact.bearings.cartilage_gap.CartilageGap`). Frame: the hip frame of
:mod:`contact.bearings.hip_frame`; regions: anterior / superior / posterior thirds of the sagittal angle
atan2(x, y) of the spring directions.
"""

from __future__ import annotations

from dataclasses import dataclass, replace

import numpy as np

from ..errors import GeometryError, MeshError
from ..kernel.bed import SpringBed
from ..kernel.heightmap import RadialHeightMap, SphereSurface
from ..kernel.mesh import check_surface, fit_sphere, read_surface
from .cartilage_gap import CartilageGap
from .natural_hip import NaturalHip

__all__ = ["REGION_NAMES", "CartilageModel", "build_natural_cartilage", "build_cartilage_from_meshes",
           "load_cartilage"]

REGION_NAMES = ("anterior", "superior", "posterior")


@dataclass(frozen=True, eq=False)
class CartilageModel:
    """Cartilage spring bed ready to solve (hip frame, head centre at the origin).

    bed: SpringBed of the acetabular faces (thickness = h_a + h_f at the neutral head orientation); gap: the
    CartilageGap; acetabular_thickness (n,) [m]; region (n,) int index into REGION_NAMES; source: description;
    vertices (m,3) [m], faces (n,3): the acetabular articular mesh, face i carrying spring i (for drawing).
    """

    bed: SpringBed
    gap: CartilageGap
    acetabular_thickness: np.ndarray
    region: np.ndarray
    source: str
    vertices: np.ndarray
    faces: np.ndarray

    @property
    def n_springs(self) -> int:
        return self.bed.n_springs

    def femoral_thickness(self, rotation=None) -> np.ndarray:
        """Femoral cartilage thickness [m] (n,) under each spring at the concentric position."""
        return self.gap.frame_factors(rotation)[1][:, 0]

    def bed_for(self, rotation=None) -> SpringBed:
        """The spring bed for a head orientation (thickness h_a + h_f read under each spring)."""
        if self.gap.rotation_invariant or rotation is None:
            return self.bed
        return replace(self.bed, thickness=self.acetabular_thickness + self.femoral_thickness(rotation))


def _regions(directions: np.ndarray) -> np.ndarray:
    ang = np.arctan2(directions[:, 0], directions[:, 1])
    lo, hi = float(ang.min()), float(ang.max())
    third = (hi - lo) / 3.0
    out = np.full(ang.shape, 1, dtype=np.int64)
    out[ang >= hi - third] = 0
    out[ang <= lo + third] = 2
    return out


def _springs(v, f, name):
    v, f, boundary = check_surface(v, f, name=name)
    tri = v[f]
    cr = np.cross(tri[:, 1] - tri[:, 0], tri[:, 2] - tri[:, 0])
    area = 0.5 * np.linalg.norm(cr, axis=1)
    normal = cr / (2.0 * area[:, None])
    cent = tri.mean(axis=1)
    rc = np.linalg.norm(cent, axis=1)
    if np.any(rc <= 0):
        raise MeshError(f"{name}: a face centroid sits at the head centre")
    u = cent / rc[:, None]
    facing = -np.einsum("ij,ij->i", normal, u)
    if np.mean(facing < 0) > 0.5:
        raise MeshError(f"{name}: {100 * np.mean(facing < 0):.0f}% of face normals point away from the head centre; "
                        "the surface is inverted (acetabular normals must point toward the head)")
    keep = facing > 0.5  # mask rim/chamfer faces whose normals do not face the centre (trap 6)
    if keep.sum() < 0.9 * keep.size:
        raise MeshError(f"{name}: {int((~keep).sum())} of {keep.size} faces do not face the head centre (> 60 deg "
                        "off); is the head centre right, and is this the articular surface?")
    rv = np.linalg.norm(tri, axis=2).mean(axis=1)
    pts = u * rv[:, None]
    return pts[keep], normal[keep], area[keep], boundary[keep], u[keep], keep


def _assemble(pts, nrm, area, rim, u, h_a, surface, source, mesh) -> CartilageModel:
    pole = (area[:, None] * u).sum(axis=0)
    pole /= np.linalg.norm(pole)
    gap = CartilageGap(pts, nrm, surface)
    s, ch = gap.frame_factors(None)
    d0 = gap.overlap(np.zeros(3))[0]
    R = float(np.median(np.linalg.norm(pts, axis=1)))
    if np.median(np.abs(d0)) > 0.2 * R:
        raise MeshError(f"the acetabular and femoral surfaces do not face each other: median gap "
                        f"{np.median(np.abs(d0)) * 1e3:.3g} mm at the concentric position (radius {R * 1e3:.3g} mm)")
    # edge loading means contact at the OUTER rim: free-edge faces far from the pole (not the fossa's edge)
    ang = np.arccos(np.clip(u @ pole, -1.0, 1.0))
    outer = rim & (ang >= 0.8 * ang.max())
    bed = SpringBed(pts, nrm, area, h_a + ch[:, 0], outer, centre=np.zeros(3), pole=pole)
    v, f = mesh
    return CartilageModel(bed, gap, h_a, _regions(u), source, np.asarray(v, dtype=float), np.asarray(f, np.int64))


def build_natural_cartilage(hip: NaturalHip | None = None, *, n_faces: int = 20000) -> CartilageModel:
    """Springs of a parametric NaturalHip (about n_faces acetabular faces); analytic femoral sphere."""
    hip = NaturalHip() if hip is None else hip
    v, f = hip.acetabular_mesh(n_faces)
    pts, nrm, area, rim, u, keep = _springs(v, f, "parametric acetabulum")
    h_a = hip.acetabular_thickness(u)
    R = hip.head_radius_m
    if hip.uniform_femoral_thickness:
        surface = SphereSurface(R, (float(hip.femoral_thickness_m),))
    else:
        surface = RadialHeightMap.from_function(lambda d: np.column_stack([np.full(d.shape[0], R),
                                                                           hip.femoral_thickness(d)]),
                                                hip.socket_pole)
    return _assemble(pts, nrm, area, rim, u, h_a, surface, f"parametric {hip!r}", (v, f[keep]))


def _thick_at(t, u, name):
    h = np.full(u.shape[0], float(t)) if np.isscalar(t) else (
        np.asarray(t(u), dtype=float) if callable(t) else np.asarray(t, dtype=float))
    if h.shape != (u.shape[0],) or not np.all(np.isfinite(h)) or np.any(h <= 0):
        raise GeometryError(f"{name} must be > 0 m and finite at every point (shape ({u.shape[0]},)), got "
                            f"shape {h.shape}, min {np.nanmin(h) if h.size else 'n/a'}")
    return h


def build_cartilage_from_meshes(acetabular, femoral, *, acetabular_thickness_m=None, femoral_thickness_m=None,
                                acetabular_bone=None, femoral_bone=None, map_n: int = 601,
                                map_psi_max_deg: float = 150.0) -> CartilageModel:
    """Springs from triangulated surfaces given as (vertices [m], faces) in the hip frame, head centre at the origin.

    acetabular: acetabular articular surface (normals toward the head); femoral: femoral articular surface (normals
    away from the centre; head frame = hip frame at the neutral pose). Thickness: a float [m], a callable of unit
    directions, an array (acetabular: one per face; femoral: one per vertex), or measured radially to the bone
    surfaces acetabular_bone / femoral_bone ((vertices, faces)). The femoral height map (map_n x map_n nodes) is
    centred on the acetabular pole and reaches map_psi_max_deg from it: head rotations that make springs look
    further (deep flexion with a closed head mesh) raise MeshError; raise it up to 170 deg if needed.
    """
    pts, nrm, area, rim, u, keep = _springs(*acetabular, "acetabular surface")
    pole = (area[:, None] * u).sum(axis=0)
    fv, ff, _ = check_surface(*femoral, name="femoral surface")
    fu = fv / np.linalg.norm(fv, axis=1)[:, None]
    if acetabular_bone is not None:
        bv, bf, _ = check_surface(*acetabular_bone, name="acetabular bone surface")
        bmap = RadialHeightMap.from_mesh(bv, bf, pole, n=map_n, inward=True, name="acetabular bone surface")
        h_a = _thick_at(bmap.lookup(pts)[0] - np.linalg.norm(pts, axis=1), u, "acetabular thickness from the bone")
    elif acetabular_thickness_m is not None:
        t = acetabular_thickness_m
        if not (np.isscalar(t) or callable(t)) and np.shape(t) == keep.shape:
            t = np.asarray(t, dtype=float)[keep]  # per input face: drop the masked (non-facing) faces
        h_a = _thick_at(t, u, "acetabular_thickness_m")
    else:
        raise GeometryError("give acetabular_thickness_m or acetabular_bone (thickness is measured to the bone)")
    if femoral_bone is not None:
        bv, bf, _ = check_surface(*femoral_bone, name="femoral bone surface")
        bmap = RadialHeightMap.from_mesh(bv, bf, pole, n=map_n, name="femoral bone surface")
        h_f = np.linalg.norm(fv, axis=1) - bmap.lookup(fv)[0]  # NaN beyond the bone map (e.g. down the neck)
        known = np.isfinite(h_f)
        _thick_at(h_f[known], fu[known], "femoral thickness from the bone")
    elif femoral_thickness_m is not None:
        h_f = _thick_at(femoral_thickness_m, fu, "femoral_thickness_m")
    else:
        raise GeometryError("give femoral_thickness_m or femoral_bone (thickness is measured to the bone)")
    fmap = RadialHeightMap.from_mesh(fv, ff, pole, channels=h_f[:, None], n=map_n, psi_max_deg=map_psi_max_deg,
                                     name="femoral surface")
    h_a = np.asarray(h_a, dtype=float)
    av, af, _ = check_surface(*acetabular, name="acetabular surface")
    return _assemble(pts, nrm, area, rim, u, h_a, fmap, "meshes", (av, af[keep]))


def _read_mesh(path, scale, hip_from_file, centre, name):
    mesh, _ = read_surface(path, name)
    v = np.asarray(mesh.vertices, dtype=float) * scale
    if hip_from_file is not None:
        T = np.asarray(hip_from_file, dtype=float)
        v = v @ T[:3, :3].T + T[:3, 3] * scale
    return v - centre, np.asarray(mesh.faces, dtype=np.int64)


def load_cartilage(acetabular_path, femoral_path, *, units: str, head_centre=None, hip_from_file=None,
                   acetabular_thickness_m=None, femoral_thickness_m=None, acetabular_bone_path=None,
                   femoral_bone_path=None, map_n: int = 601, map_psi_max_deg: float = 150.0) -> CartilageModel:
    """Subject-specific cartilage from STL/PLY/OBJ files (anything trimesh reads).

    units: "m" or "mm" (file coordinates); hip_from_file: optional (4,4) transform into the hip frame (translation
    in file units); head_centre: (3,) in the hip frame [m], default: least-squares sphere fit of the femoral
    surface. Thickness as in build_cartilage_from_meshes (bone files instead of values measure it).
    """
    scales = {"m": 1.0, "mm": 1e-3}
    if units not in scales:
        raise GeometryError(f"units must be one of {sorted(scales)}, got {units!r}")
    sc = scales[units]
    zero = np.zeros(3)
    fem = _read_mesh(femoral_path, sc, hip_from_file, zero, "femoral surface")
    if head_centre is None:
        c, _, _ = fit_sphere(fem[0])
    else:
        c = np.asarray(head_centre, dtype=float).reshape(3)
    fem = (fem[0] - c, fem[1])
    ace = _read_mesh(acetabular_path, sc, hip_from_file, c, "acetabular surface")
    ab = None if acetabular_bone_path is None else _read_mesh(acetabular_bone_path, sc, hip_from_file, c,
                                                              "acetabular bone surface")
    fb = None if femoral_bone_path is None else _read_mesh(femoral_bone_path, sc, hip_from_file, c,
                                                           "femoral bone surface")
    model = build_cartilage_from_meshes(ace, fem, acetabular_thickness_m=acetabular_thickness_m,
                                        femoral_thickness_m=femoral_thickness_m, acetabular_bone=ab,
                                        femoral_bone=fb, map_n=map_n, map_psi_max_deg=map_psi_max_deg)
    return replace(model, source=f"files {acetabular_path}, {femoral_path}")
