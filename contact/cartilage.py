"""Natural-hip cartilage contact (DEA): acetabular springs against the femoral surface, two layers in series.

Springs. One spring per acetabular articular face, from a reference point ON the surface (the face centroid moved
radially, about the head centre, to the mean radius of its vertices: exact for a sphere, no faceting bias) along
the face normal toward the head. Its overlap is the thickness sum minus the bone-to-bone distance along the spring,
h_a + h_f - g_bone, which equals how far the femoral articular surface has passed the acetabular one.

Distance query (per Newton step, no ray casting). The femoral articular surface is a radial function
r = rho(u) about the head centre in the head frame (``SphereSurface`` or a ``RadialHeightMap``). With the head
centre at x and orientation Q (hip_from_head), q_i = Q^T (P_i - x) and

    d_i(x) = (rho(q_i/|q_i|) - |q_i|) / s_i,    dd_i/dx = Q (u_i - grad rho(q_i)) / s_i,

where s_i = -(u_i - grad rho) . Q^T n_i (evaluated once per frame at x = 0) turns the radial gap into the gap along
the spring normal (s_i = 1 for concentric spheres). The femoral thickness h_f,i is read at the same point once per
frame, so the spring bed handed to the shared solver (contact.solver.solve_frame) is fixed within a frame.

Outputs per frame: the shared ContactSeries (pressure per face, peak, area-weighted mean, contact area and its ratio
to the whole acetabular cartilage area, residual, ...) plus the regional split (anterior / superior / posterior
thirds of the sagittal angle atan2(x, y) of the spring directions) and the centre of pressure on the acetabular
surface. Frame: the hip frame of :mod:`contact.natural_hip`.
"""

from __future__ import annotations

from dataclasses import dataclass, field, replace

import numpy as np

from .errors import ContactError, GeometryError, LoadError, MeshError
from .heightmap import RadialHeightMap, SphereSurface
from .laws import (
    LinearLaw,
    LogLaw,
    SecantStiffeningLaw,
    SpringLaw,
    TangentStiffeningLaw,
    literal_cartilage_law,
)
from .mesh import read_surface
from .natural_hip import NaturalHip, pelvis_to_hip_matrix
from .series import ContactSeries, stack_frames
from .series_law import layered_law
from .solver import SpringBed, solve_frame

__all__ = [
    "CARTILAGE_E",
    "CARTILAGE_NU",
    "REGION_NAMES",
    "default_cartilage_law",
    "CARTILAGE_LAW_NAMES",
    "cartilage_law",
    "regional_split",
    "surface_cop",
    "CartilageGap",
    "CartilageModel",
    "CartilageSeries",
    "check_surface",
    "build_natural_cartilage",
    "build_cartilage_from_meshes",
    "load_cartilage",
    "solve_cartilage",
    "cartilage_contact_history",
]

CARTILAGE_E = 10e6
"""Young's modulus of articular cartilage [Pa] (the cartilage DEA paper's value)."""
CARTILAGE_NU = 0.43
"""Poisson's ratio of articular cartilage (same source)."""
REGION_NAMES = ("anterior", "superior", "posterior")


def default_cartilage_law() -> SpringLaw:
    """The default cartilage law: log (Blankevoort 1991), E = 10 MPa, nu = 0.43."""
    return LogLaw(E=CARTILAGE_E, nu=CARTILAGE_NU)


CARTILAGE_LAW_NAMES = ("log", "linear", "secant", "tangent", "literal")


def cartilage_law(name: str = "log", *, E: float = CARTILAGE_E, nu: float = CARTILAGE_NU,
                  alpha: float = 1.25) -> SpringLaw:
    """A cartilage spring law by name: "log" (default), "linear", "secant" (E' eps/(1 - alpha eps)), "tangent"
    (-(E'/alpha) ln(1 - alpha eps)); "literal" (the paper's K = E'(S/h)/c, c = alpha d/h read literally) raises
    DegenerateLawError explaining why it has no elastic equilibrium."""
    if name == "log":
        return LogLaw(E=E, nu=nu)
    if name == "linear":
        return LinearLaw(E=E, nu=nu)
    if name == "secant":
        return SecantStiffeningLaw(E=E, nu=nu, alpha=alpha)
    if name == "tangent":
        return TangentStiffeningLaw(E=E, nu=nu, alpha=alpha)
    if name == "literal":
        return literal_cartilage_law(E, nu, alpha)
    raise ContactError(f"unknown cartilage law {name!r}; valid: {', '.join(CARTILAGE_LAW_NAMES)}")


# --------------------------------------------------------------------------------------------- mesh checks ----
def check_surface(vertices, faces, *, name: str) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Validate a triangulated surface; returns (vertices float64, faces int64, boundary-face mask).

    Raises MeshError for non-finite vertices, bad indices, degenerate faces, edges shared by more than two faces
    or inconsistent winding (a directed edge used twice).
    """
    v = np.asarray(vertices, dtype=float)
    f = np.asarray(faces)
    if v.ndim != 2 or v.shape[1] != 3 or v.shape[0] < 3 or f.ndim != 2 or f.shape[1] != 3 or f.shape[0] < 1:
        raise MeshError(f"{name}: need vertices (n,3) and triangular faces (m,3), got {v.shape} and {f.shape}")
    if not np.all(np.isfinite(v)):
        raise MeshError(f"{name}: vertex {int(np.argwhere(~np.isfinite(v))[0][0])} is not finite")
    f = f.astype(np.int64)
    if f.min() < 0 or f.max() >= v.shape[0]:
        raise MeshError(f"{name}: face indices must lie in [0, {v.shape[0] - 1}]")
    tri = v[f]
    area2 = np.linalg.norm(np.cross(tri[:, 1] - tri[:, 0], tri[:, 2] - tri[:, 0]), axis=1)
    if np.any(area2 <= 1e-14 * float(np.median(area2))):
        raise MeshError(f"{name}: face {int(np.argmin(area2))} is degenerate (zero area)")
    directed = np.concatenate([f[:, [0, 1]], f[:, [1, 2]], f[:, [2, 0]]])
    _, dcount = np.unique(directed, axis=0, return_counts=True)
    if np.any(dcount > 1):
        raise MeshError(f"{name}: inconsistent winding (a directed edge is used by two faces); re-export the surface "
                        "with consistently oriented triangles")
    und = np.sort(directed, axis=1)
    _, inv, ucount = np.unique(und, axis=0, return_inverse=True, return_counts=True)
    if np.any(ucount > 2):
        raise MeshError(f"{name}: non-manifold (an edge is shared by more than two faces)")
    boundary = (ucount[inv.ravel()] == 1).reshape(3, -1).any(axis=0)
    return v, f, boundary


# ------------------------------------------------------------------------------------------- overlap model ----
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
        v = fem[0]
        A = np.column_stack([2 * v, np.ones(len(v))])
        sol = np.linalg.lstsq(A, (v * v).sum(axis=1), rcond=None)[0]
        c = sol[:3]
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


# ------------------------------------------------------------------------------------------------- solving ----
@dataclass(frozen=True)
class CartilageSeries:
    """Cartilage contact history. contact: the shared ContactSeries (bearing frame = hip frame; pressure per
    acetabular face; contact_fraction = contact area / total acetabular cartilage area); region_* (n_frames, 3)
    for REGION_NAMES: force [N] (sum p A), peak [Pa], area-weighted mean over contacting faces [Pa], contact
    area [m^2]; cop_on_surface (n_frames, 3) [m]: the acetabular surface point in the direction of the resultant
    contact force (NaN without contact); cartilage_area [m^2]: the contact-ratio denominator; vertices (m,3) [m]
    and faces (n,3): the acetabular mesh in the hip frame, face i carrying pressure[:, i] (for drawing)."""

    contact: ContactSeries
    region_force: np.ndarray
    region_peak: np.ndarray
    region_mean: np.ndarray
    region_area: np.ndarray
    cop_on_surface: np.ndarray
    cartilage_area: float
    vertices: np.ndarray
    faces: np.ndarray
    region_names: tuple[str, ...] = REGION_NAMES

    def table(self) -> tuple[list[str], np.ndarray]:
        """Per-frame columns for writing: (names with units, (n_frames, n_columns) float array)."""
        names, data = self.contact.table()
        extra = {}
        for j, r in enumerate(self.region_names):
            extra[f"{r}_force_n"] = self.region_force[:, j]
            extra[f"{r}_peak_mpa"] = self.region_peak[:, j] * 1e-6
            extra[f"{r}_mean_mpa"] = self.region_mean[:, j] * 1e-6
            extra[f"{r}_contact_area_mm2"] = self.region_area[:, j] * 1e6
        for k, ax in enumerate("xyz"):
            extra[f"cop_surface_{ax}_mm"] = self.cop_on_surface[:, k] * 1e3
        return names + list(extra), np.column_stack([data, *extra.values()])


def regional_split(contact: ContactSeries, model: CartilageModel) -> tuple[np.ndarray, ...]:
    """(force, peak, mean, area) per frame and region, each (n_frames, 3), from the per-face pressures."""
    p = contact.pressure
    A = model.bed.areas
    nf, nr = p.shape[0], len(REGION_NAMES)
    force, peak, mean, area = (np.zeros((nf, nr)) for _ in range(4))
    for j in range(nr):
        sel = model.region == j
        pj = p[:, sel]
        on = pj > 0
        force[:, j] = pj @ A[sel]
        peak[:, j] = pj.max(axis=1, initial=0.0)
        area[:, j] = on.astype(float) @ A[sel]
        mean[:, j] = np.divide(force[:, j], area[:, j], out=np.zeros(nf), where=area[:, j] > 0)
    return force, peak, mean, area


def surface_cop(contact: ContactSeries, model: CartilageModel) -> np.ndarray:
    """Centre of pressure ON the acetabular surface (n_frames, 3) [m]: along the resultant's direction, at the
    radius of the spring nearest to that direction."""
    c = contact.centre_of_pressure - model.bed.centre
    n = np.linalg.norm(c, axis=1)
    ok = np.isfinite(n) & (n > 0)
    out = np.full(c.shape, np.nan)
    if np.any(ok):
        u = c[ok] / n[ok, None]
        pts = model.bed.points - model.bed.centre
        r = np.linalg.norm(pts, axis=1)
        j = np.argmax(u @ (pts / r[:, None]).T, axis=1)
        out[ok] = model.bed.centre + u * r[j, None]
    return out


def solve_cartilage(model: CartilageModel, push_in_hip_n, *, law: SpringLaw | None = None,
                    femoral_law: SpringLaw | None = None, rotations=None, tol: float = 1e-10,
                    max_iter: int = 100, progress=None) -> CartilageSeries:
    """Solve a history of loads (n_frames, 3) [N] pushing the head INTO the acetabulum (hip frame).

    law: acetabular layer law (default: log, E = 10 MPa, nu = 0.43); femoral_law: femoral layer law (default:
    the same law, i.e. the lumped layer); rotations (n_frames, 3, 3) hip_from_head or None (neutral).
    max_iter: Newton iterations per frame; a load on the rim of the cartilage with the log law's stiffening can
    need ~80 (the shared walking trial's late stance at CE 30 deg), where the liner needs < 20.
    """
    f = np.asarray(push_in_hip_n, dtype=float)
    if f.ndim != 2 or f.shape[1] != 3:
        raise LoadError(f"loads must have shape (n_frames, 3) [N], got {f.shape}")
    bad = ~np.all(np.isfinite(f), axis=1)
    if np.any(bad):
        raise LoadError(f"load frame {int(np.argmax(bad))} is not finite: {f[int(np.argmax(bad))].tolist()}")
    if rotations is not None:
        rotations = np.asarray(rotations, dtype=float)
        if rotations.shape != (f.shape[0], 3, 3) or not np.all(np.isfinite(rotations)):
            raise LoadError(f"rotations must be finite with shape ({f.shape[0]}, 3, 3), got {rotations.shape}")
        err = np.abs(np.einsum("nij,nkj->nik", rotations, rotations) - np.eye(3)).max(axis=(1, 2))
        if np.any(err > 1e-6) or np.any(np.linalg.det(rotations) < 0):
            raise LoadError(f"rotation of frame {int(np.argmax(err))} is not a proper rotation matrix")
    law_a = default_cartilage_law() if law is None else law
    law_f = law_a if femoral_law is None else femoral_law
    frames, x = [], None
    for i in range(f.shape[0]):
        rot = None if rotations is None else rotations[i]
        bed = model.bed_for(rot)
        h_a = model.acetabular_thickness
        lw = layered_law(law_a, law_f, h_a, bed.thickness - h_a)
        sol = solve_frame(bed, model.gap, lw, f[i], x0=x, rotation=rot, tol=tol, max_iter=max_iter, frame=i)
        frames.append(sol)
        if sol.status == 0:
            x = sol.displacement
        if progress is not None:
            progress(i, f.shape[0])
    contact = stack_frames(frames, f, model.bed.total_area)
    force, peak, mean, area = regional_split(contact, model)
    return CartilageSeries(contact, force, peak, mean, area, surface_cop(contact, model), model.bed.total_area,
                           model.vertices, model.faces)


_MODEL_CACHE: dict = {}


def cartilage_contact_history(forces_in_pelvis_n, *, hip: NaturalHip | None = None, law: SpringLaw | None = None,
                              femoral_law: SpringLaw | None = None, rotations=None, side: str = "r",
                              n_faces: int = 20000, model: CartilageModel | None = None,
                              convention: str = "on_head", tol: float = 1e-10, progress=None) -> CartilageSeries:
    """Natural-hip cartilage contact for a motion (``msk simulate --hip natural``).

    forces_in_pelvis_n (n_frames, 3) [N]: the hip contact force ON THE FEMORAL HEAD (applied by the pelvis) in the
    pelvis frame (x anterior, y superior, z right); the head is pushed into the socket by its negative.
    rotations: (n_frames, 3, 3) pelvis_from_femur or None; side "r"/"l" (a left hip is mirrored into the hip
    frame). model: a prebuilt CartilageModel (e.g. from load_cartilage) instead of the parametric ``hip``.
    convention: "on_head" (default, as above) or "into_socket" (the forces already push the head in).
    Results are in the hip frame (for a left hip, z is medial->lateral mirrored: z_pelvis = -z_hip).
    """
    M = pelvis_to_hip_matrix(side)
    if convention not in ("on_head", "into_socket"):
        raise LoadError(f"convention must be 'on_head' or 'into_socket', got {convention!r}")
    f = np.asarray(forces_in_pelvis_n, dtype=float)
    if f.ndim != 2 or f.shape[1] != 3:
        raise LoadError(f"forces_in_pelvis_n must have shape (n_frames, 3) [N], got {f.shape}")
    if model is None:
        hip = NaturalHip() if hip is None else hip
        key = (repr(hip), n_faces)
        if key not in _MODEL_CACHE:
            _MODEL_CACHE.clear()
            _MODEL_CACHE[key] = build_natural_cartilage(hip, n_faces=n_faces)
        model = _MODEL_CACHE[key]
    rot = None if rotations is None else np.einsum("ij,njk,kl->nil", M, np.asarray(rotations, dtype=float), M)
    push = f @ M.T if convention == "into_socket" else -(f @ M.T)
    return solve_cartilage(model, push, law=law, femoral_law=femoral_law, rotations=rot, tol=tol, progress=progress)
