"""Equilibrium of a rigid head pressed into a spring bed (discrete element analysis), solved in 3-D.

Unknown: the head-centre translation x [m] (3,) in the bearing frame. Spring i has overlap d_i(x) (positive =
compression) along its surface normal and pressure p_i = P(d_i, h_i). Equilibrium:

    r(x) = F + sum_i p_i A_i (-dd_i/dx) = 0        (for a sphere -dd_i/dx = n_i at the concentric position)

where F [N] is the joint force pushing the head into the socket. r is minus the gradient of the convex energy
Pi(x) = sum_i A_i W(d_i(x)) - F.x, so Newton with the (Gauss-Newton) tangent H = sum_active k_i A_i g_i g_i^T,
k_i = dP/dd, g_i = dd_i/dx, is a descent method; steps are accepted by backtracking on Pi. Frames are warm
started from the previous one.

The literal seed-paper variants (1-D translation along the load, overlap along the load) are in
:mod:`contact.literal`.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass, field
from typing import Protocol, runtime_checkable

import numpy as np

from .errors import GeometryError, LoadError
from .laws import SpringLaw
from .series import ContactSeries, FrameSolution, SolveStatus, stack_frames, summarise_frame

__all__ = ["OverlapModel", "SpringBed", "SphereGap", "solve_frame", "solve_history", "check_forces"]


@runtime_checkable
class OverlapModel(Protocol):
    """Geometry of the opposing surface: overlap of each spring given the head-centre translation."""

    n_springs: int

    def overlap(self, x: np.ndarray, rotation: np.ndarray | None = None) -> tuple[np.ndarray, np.ndarray]:
        """x [m] (3,): head-centre translation in the bearing frame; rotation: bearing_from_head (3,3) or None.
        Returns d [m] (n,) overlap along each spring's normal (positive = compression) and dd/dx (n, 3)."""
        ...


def _as(a, shape_tail, name, dtype=float):
    a = np.ascontiguousarray(a, dtype=dtype)
    if a.ndim != 1 + len(shape_tail) or a.shape[1:] != shape_tail:
        raise GeometryError(f"SpringBed.{name} must have shape (n, {', '.join(map(str, shape_tail))}), got {a.shape}")
    return a


@dataclass(frozen=True, eq=False)
class SpringBed:
    """The bearing surface discretised into springs, in the bearing frame.

    points (n,3) [m]: spring reference points ON the design surface (not faceted centroids);
    normals (n,3): unit, from the surface toward the head centre; areas (n,) [m^2]; thickness (n,) [m] local layer
    thickness; rim (n,) bool: outermost ring / rim faces (edge-loading detection);
    centre (3,) [m]: centre of the bearing's design sphere; pole (3,): unit pole axis (cop_angle is measured from
    it); radius [m]: design-sphere radius (default: area-weighted mean distance of the points from centre).
    """

    points: np.ndarray
    normals: np.ndarray
    areas: np.ndarray
    thickness: np.ndarray
    rim: np.ndarray
    centre: np.ndarray = field(default_factory=lambda: np.zeros(3))
    pole: np.ndarray = field(default_factory=lambda: np.array([0.0, 0.0, 1.0]))
    radius: float | None = None

    def __post_init__(self):
        pts = _as(self.points, (3,), "points")
        n = pts.shape[0]
        nrm = _as(self.normals, (3,), "normals")
        areas = np.ascontiguousarray(self.areas, dtype=float)
        th = np.ascontiguousarray(self.thickness, dtype=float)
        rim = np.ascontiguousarray(self.rim, dtype=bool)
        for name, a in (("normals", nrm), ("areas", areas), ("thickness", th), ("rim", rim)):
            if a.shape[0] != n or (a.ndim != (2 if name == "normals" else 1)):
                raise GeometryError(f"SpringBed.{name} must have {n} rows like points, got shape {a.shape}")
        for name, a in (("points", pts), ("normals", nrm), ("areas", areas), ("thickness", th)):
            if not np.all(np.isfinite(a)):
                raise GeometryError(
                    f"SpringBed.{name} contains NaN or inf (first at row {np.argwhere(~np.isfinite(a))[0][0]})"
                )
        if n == 0:
            raise GeometryError("SpringBed has no springs")
        if np.any(areas <= 0):
            raise GeometryError(f"SpringBed.areas must be > 0 m^2 (row {int(np.argmin(areas))}: {areas.min()!r})")
        if np.any(th <= 0):
            raise GeometryError(f"SpringBed.thickness must be > 0 m (row {int(np.argmin(th))}: {th.min()!r})")
        bad = np.abs(np.linalg.norm(nrm, axis=1) - 1.0) > 1e-9
        if np.any(bad):
            raise GeometryError(f"SpringBed.normals must be unit vectors (row {int(np.argmax(bad))} is not)")
        centre = np.asarray(self.centre, dtype=float).reshape(3)
        pole = np.asarray(self.pole, dtype=float).reshape(3)
        if not np.isclose(np.linalg.norm(pole), 1.0, atol=1e-9):
            raise GeometryError("SpringBed.pole must be a unit vector")
        radius = self.radius
        if radius is None:
            radius = float(np.linalg.norm(pts - centre, axis=1) @ areas / areas.sum())
        if not (np.isfinite(radius) and radius > 0):
            raise GeometryError(f"SpringBed.radius must be > 0 m, got {radius!r}")
        for k, v in (
            ("points", pts),
            ("normals", nrm),
            ("areas", areas),
            ("thickness", th),
            ("rim", rim),
            ("centre", centre),
            ("pole", pole),
            ("radius", float(radius)),
        ):
            if isinstance(v, np.ndarray):
                v.setflags(write=False)
            object.__setattr__(self, k, v)

    @property
    def n_springs(self) -> int:
        return int(self.points.shape[0])

    @property
    def design_radius(self) -> float:
        return float(self.radius)

    @property
    def total_area(self) -> float:
        """Contact-fraction denominator [m^2]: total area of the spring bed."""
        return float(self.areas.sum())


@dataclass(frozen=True, eq=False)
class SphereGap:
    """Rigid head sphere of radius R [m] whose centre sits at x (bearing frame; x = 0 is the bed's design centre).

    Spring i runs from points[i] along normals[i]; its overlap is minus the ray parameter of the first
    intersection with the head sphere (exact ray-sphere intersection): d = a + sqrt(a^2 - |w|^2 + R^2) with
    w = p - x, a = w.n; concentric with radial clearance c this is d = -c. Rays that miss the sphere get
    d = R - |w| < 0 (no contact). A sphere is rotation invariant, so ``rotation`` is ignored.
    """

    points: np.ndarray
    normals: np.ndarray
    radius: float

    def __post_init__(self):
        if not (np.isfinite(self.radius) and self.radius > 0):
            raise GeometryError(f"head radius must be > 0 m, got {self.radius!r}")
        pts = np.ascontiguousarray(self.points, dtype=float)
        nrm = np.ascontiguousarray(self.normals, dtype=float)
        object.__setattr__(self, "points", pts)
        object.__setattr__(self, "normals", nrm)
        object.__setattr__(self, "_pn", np.einsum("ij,ij->i", pts, nrm))
        object.__setattr__(self, "_pp", np.einsum("ij,ij->i", pts, pts))
        object.__setattr__(self, "_pt", np.ascontiguousarray(pts.T))
        object.__setattr__(self, "_nt", np.ascontiguousarray(nrm.T))
        rc = float(np.mean(np.linalg.norm(pts, axis=1)))
        radial = np.allclose(pts, -rc * nrm, rtol=0.0, atol=1e-12 * rc)
        object.__setattr__(self, "_radial", rc if radial else 0.0)
        object.__setattr__(self, "_ut", -self._nt if radial else None)

    @classmethod
    def for_bed(cls, bed: SpringBed, head_radius: float) -> SphereGap:
        """Sphere gap on a bed's springs, head centre measured from the bed's design centre."""
        return cls(bed.points - bed.centre, bed.normals, float(head_radius))

    @property
    def n_springs(self) -> int:
        return int(self.points.shape[0])

    def overlap(self, x, rotation=None):
        x = np.asarray(x, dtype=float)
        a = self._pn - self.normals @ x
        w2 = self._pp - 2.0 * (self.points @ x) + x @ x
        disc = a * a - w2 + self.radius**2
        hit = disc > 0.0
        s = np.sqrt(np.where(hit, disc, 1.0))
        d = np.where(hit, a + s, self.radius - np.sqrt(np.maximum(w2, 0.0)))
        w = self.points - x
        jac = -self.normals + (w - a[:, None] * self.normals) / s[:, None]
        jac[~hit] = 0.0
        return d, jac

    def overlap_active_t(self, x, rotation=None):
        """Solver fast path: (d (n,), indices of the springs with d > 0, their dd/dx TRANSPOSED (3, m)).

        Works on contiguous (3, n) copies of points and normals (numpy is slow on (n, 3) inner axes).
        """
        x = np.asarray(x, dtype=float)
        if self._radial > 0.0:  # points = Rc u, normals = -u: one matvec (u.x) gives everything
            ux = x @ self._ut
            disc = ux * ux + (self.radius**2 - x @ x)
            s = np.sqrt(np.maximum(disc, 1e-300))
            d = np.where(disc > 0.0, ux + s - self._radial, -self.radius)
            on = d > 0.0
            idx = np.flatnonzero(on)
            ua, sa = np.compress(on, self._ut, axis=1), s[idx]
            return d, idx, ua * (1.0 + ux[idx] / sa) - x[:, None] / sa
        a = self._pn - x @ self._nt
        w2 = self._pp - 2.0 * (x @ self._pt) + x @ x
        disc = a * a - w2 + self.radius**2
        hit = disc > 0.0
        s = np.sqrt(np.where(hit, disc, 1.0))
        d = np.where(hit, a + s, self.radius - np.sqrt(np.maximum(w2, 0.0)))
        on = d > 0.0
        idx = np.flatnonzero(on)
        pa = np.compress(on, self._pt, axis=1)
        na = np.compress(on, self._nt, axis=1)
        sa = s[idx]
        jac_t = (pa - x[:, None] - (d[idx] * na)) / sa
        return d, idx, jac_t

    def overlap_along(self, x, direction):
        """Overlap of each spring measured along ``direction`` (unit, the load) instead of its normal [m] (n,).

        The literal liner-paper measure delta_i = N_Si + T - N_Ci: how far the head surface, on the line through
        the spring point parallel to the load, lies beyond the spring point (concentric, zero clearance, head
        moved by T along the load: delta_i = T on every face the load looks at). Lines missing the head: -R.
        """
        x = np.asarray(x, dtype=float)
        e = np.asarray(direction, dtype=float)
        w = self.points - x
        b = w @ e
        disc = b * b - (self._pp - 2.0 * (self.points @ x) + x @ x) + self.radius**2
        hit = disc > 0.0
        # measured along +e on faces looking along the load (n.e < 0), along -e on the others; the head-surface
        # intersection nearest the spring point is the one that counts
        sigma = np.where(self.normals @ e <= 0.0, 1.0, -1.0)
        return np.where(hit, -sigma * b + np.sqrt(np.where(hit, disc, 0.0)), -self.radius)


def check_forces(forces, n_frames_name="forces") -> np.ndarray:
    """Validate a force history (n_frames, 3) [N]: shape and finiteness, naming the first bad frame."""
    f = np.asarray(forces, dtype=float)
    if f.ndim != 2 or f.shape[1] != 3:
        raise LoadError(f"{n_frames_name} must have shape (n_frames, 3) [N], got {f.shape}")
    bad = ~np.all(np.isfinite(f), axis=1)
    if np.any(bad):
        i = int(np.argmax(bad))
        raise LoadError(f"{n_frames_name}: frame {i} is not finite ({f[i].tolist()}); every frame must be finite")
    return f


class _State:
    __slots__ = ("x", "d", "idx", "jt", "pa", "k", "energy", "r", "rn", "strain")


def _evaluate(bed, gap, law, force, x, rotation) -> _State:
    st = _State()
    fast = getattr(gap, "overlap_active_t", None)
    if fast is not None:
        d, idx, jt = fast(x, rotation)
    else:
        d, jac = gap.overlap(x, rotation)
        idx = np.flatnonzero(d > 0.0)
        jt = np.ascontiguousarray(jac[idx].T)
    da, ha, aa = d[idx], bed.thickness[idx], bed.areas[idx]
    p, k = law.pressure(da, ha)
    st.x, st.d, st.idx, st.jt = x, d, idx, jt
    st.pa, st.k = p * aa, k * aa
    st.strain = float((da / ha).max(initial=0.0))
    st.energy = float(aa @ law.energy_density(da, ha)) - float(force @ x)
    st.r = force - st.jt @ st.pa
    st.rn = float(np.linalg.norm(st.r))
    return st


def _gap_closing(bed, gap, law, force, st: _State, rotation):
    """No spring in contact: move along the load until (linearised) first contact plus a stiffness estimate."""
    e = force / np.linalg.norm(force)
    d, jac = gap.overlap(st.x, rotation)
    rate = jac @ e
    facing = rate > 1e-12
    if not np.any(facing):
        return None
    t_touch = float(np.min(-d[facing] / rate[facing]))
    probe = 1e-3 * bed.thickness[facing]
    _, k0 = law.pressure(probe, bed.thickness[facing])
    stiff = float(np.sum(k0 * bed.areas[facing] * rate[facing] ** 2))
    advance = min(float(np.linalg.norm(force)) / stiff, 0.5 * float(bed.thickness.min()))
    return st.x + (max(t_touch, 0.0) + advance) * e


def solve_frame(
    bed: SpringBed,
    gap: OverlapModel,
    law: SpringLaw,
    force,
    *,
    x0=None,
    rotation=None,
    tol: float = 1e-10,
    max_iter: int = 50,
    frame: int | None = None,
) -> FrameSolution:
    """Solve one frame for the 3-D head translation. force [N] (3,) on the head, pushing it into the socket.

    Returns status ZERO_LOAD (zero pressures) for |F| == 0, FAILED when max_iter or the line search run out
    (e.g. a load too far off the cup axis, with which the frictionless head slides out over the rim); a FAILED
    frame reports the iterate with the smallest residual it visited. Raises LoadError (naming ``frame``) for a
    non-finite force or when the overlap reaches the layer thickness (the head would pass through the layer):
    at the solution, or where the solver stalls against the full thickness with the head still in the socket
    (within two layer thicknesses of the concentric position).
    """
    where = f"frame {frame}" if frame is not None else "frame"
    force = np.asarray(force, dtype=float).reshape(3)
    if not np.all(np.isfinite(force)):
        raise LoadError(f"{where}: force {force.tolist()} is not finite")
    x = np.zeros(3) if x0 is None else np.array(x0, dtype=float).reshape(3)
    n = bed.n_springs
    if not np.any(force):
        d, _ = gap.overlap(x, rotation)
        return summarise_frame(bed, np.zeros(n), x, d, force, iterations=0, status=SolveStatus.ZERO_LOAD)
    fmag = float(np.linalg.norm(force))
    st = _evaluate(bed, gap, law, force, x, rotation)
    best = st
    hmax = float(bed.thickness.max())
    status, it = SolveStatus.FAILED, 0
    for it in range(1, max_iter + 1):
        if st.rn <= tol * fmag:
            status = SolveStatus.CONVERGED
            it -= 1
            break
        if st.idx.size == 0:
            xn = _gap_closing(bed, gap, law, force, st, rotation)
            if xn is None:
                break
            st = _evaluate(bed, gap, law, force, xn, rotation)
            continue
        H = (st.jt * st.k) @ st.jt.T
        H += np.eye(3) * (1e-12 * np.trace(H) + 1e-300)
        dx = np.linalg.solve(H, st.r)
        step = float(np.linalg.norm(dx))
        if step > hmax:  # trust region: the head cannot travel further than a layer thickness in one step
            dx *= hmax / step
        slope = float(st.r @ dx)  # = -dPi/dalpha at alpha = 0, > 0
        alpha, accepted = 1.0, False
        for _ in range(40):
            tr = _evaluate(bed, gap, law, force, st.x + alpha * dx, rotation)
            noise = 1e-13 * (abs(st.energy) + fmag * np.linalg.norm(st.x) + 1e-30)
            if tr.strain >= 1.0:  # the head would pass through the layer: infeasible, shorten the step
                pass
            elif (tr.energy <= st.energy - 1e-4 * alpha * slope
                  or (abs(tr.energy - st.energy) <= noise and tr.rn < st.rn)
                  or tr.rn <= tol * fmag):  # already balanced: energy differences are rounding here
                accepted = True
                break
            alpha *= 0.5
        if not accepted:
            break
        st = tr
        if st.rn < best.rn:
            best = st
    else:
        if st.rn <= tol * fmag:
            status = SolveStatus.CONVERGED
    if status == SolveStatus.FAILED:
        through = st.strain > 0.9 and float(np.linalg.norm(st.x)) <= 2.0 * hmax  # else: the head left the socket
    else:
        through = bool(np.any(st.d >= bed.thickness))
    if through:
        i = int(np.argmax(st.d / bed.thickness))
        raise LoadError(
            f"{where}: |F| = {fmag:.6g} N pushes the head through the layer (overlap {st.d[i]:.4g} m >= "
            f"thickness {bed.thickness[i]:.4g} m at spring {i}); reduce the load or use a thicker/stiffer layer"
        )
    if status == SolveStatus.FAILED:
        st = best
    p = np.zeros(n)
    p[st.idx] = st.pa / bed.areas[st.idx]
    return summarise_frame(bed, p, st.x, st.d, force, gradient_sum=-(st.jt @ st.pa), iterations=it, status=status)


def solve_history(
    bed: SpringBed,
    gap: OverlapModel,
    law: SpringLaw,
    forces,
    *,
    rotations=None,
    tol: float = 1e-10,
    max_iter: int = 50,
    x0=None,
    method: str = "newton_3d",
    progress: Callable[[int, int], None] | None = None,
) -> ContactSeries:
    """Solve every frame of forces [N] (n_frames, 3) (bearing frame, pushing the head in), warm-starting each.

    rotations: (n_frames, 3, 3) bearing_from_head or None. progress(i, n_frames) is called after each frame.
    method: "newton_3d" (default, this module), or the liner paper's literal variants from contact.literal:
    "literal_1d" (overlap along the load, 1-D translation) and "normal_1d" (overlap along normals, 1-D).
    """
    if method in ("literal_1d", "normal_1d"):
        from .literal import solve_history_1d

        overlap = "load" if method == "literal_1d" else "normal"
        return solve_history_1d(bed, gap, law, forces, overlap=overlap, progress=progress)
    if method != "newton_3d":
        raise ValueError(f"method must be 'newton_3d', 'literal_1d' or 'normal_1d', got {method!r}")
    f = check_forces(forces)
    if rotations is not None:
        rotations = np.asarray(rotations, dtype=float)
        if rotations.shape != (f.shape[0], 3, 3):
            raise LoadError(f"rotations must have shape ({f.shape[0]}, 3, 3), got {rotations.shape}")
    frames = []
    x = None if x0 is None else np.asarray(x0, dtype=float)
    for i in range(f.shape[0]):
        rot = None if rotations is None else rotations[i]
        sol = solve_frame(bed, gap, law, f[i], x0=x, rotation=rot, tol=tol, max_iter=max_iter, frame=i)
        frames.append(sol)
        if sol.status == SolveStatus.CONVERGED:
            x = sol.displacement
        if progress is not None:
            progress(i, f.shape[0])
    return stack_frames(frames, f, bed.total_area)
