"""Equilibrium of a rigid head pressed into a spring bed (discrete element analysis), solved in 3-D.

Unknown: the head-centre translation x [m] (3,) in the bearing frame. Spring i has overlap d_i(x) (positive =
compression) along its surface normal and pressure p_i = P(d_i, h_i). Equilibrium:

    r(x) = F + sum_i p_i A_i (-dd_i/dx) = 0        (for a sphere -dd_i/dx = n_i at the concentric position)

where F [N] is the joint force pushing the head into the socket. r is minus the gradient of the convex energy
Pi(x) = sum_i A_i W(d_i(x)) - F.x, so Newton with the (Gauss-Newton) tangent H = sum_active k_i A_i g_i g_i^T,
k_i = dP/dd, g_i = dd_i/dx, is a descent method; steps are accepted by backtracking on Pi. Frames are warm
started from the previous one.

The literal seed-paper variants (1-D translation along the load, overlap along the load) are in
:mod:`contact.bearings.literal`; the spring bed and the sphere gap in :mod:`contact.kernel.bed`.
"""

from __future__ import annotations

import numpy as np

from ..errors import LoadError
from .bed import OverlapModel, SpringBed
from .frames import Progress, check_forces, solve_frames
from .laws import SpringLaw
from .series import ContactSeries, FrameSolution, SolveStatus, summarise_frame

__all__ = ["solve_frame", "solve_history_3d"]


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
    force = check_forces(force, "force", single=True, frame=frame)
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


def solve_history_3d(
    bed: SpringBed,
    gap: OverlapModel,
    law: SpringLaw,
    forces,
    *,
    rotations=None,
    tol: float = 1e-10,
    max_iter: int = 50,
    x0=None,
    progress: Progress | None = None,
) -> ContactSeries:
    """Solve every frame of forces [N] (n_frames, 3) (bearing frame, pushing the head in), warm-starting each.

    rotations: (n_frames, 3, 3) bearing_from_head or None. progress(i, n_frames) is called after each frame.
    ``contact.solve_history`` (:mod:`contact.bearings.methods`) adds the literal 1-D variants by name.
    """
    f = check_forces(forces)
    if rotations is not None:
        rotations = np.asarray(rotations, dtype=float)
        if rotations.shape != (f.shape[0], 3, 3):
            raise LoadError(f"rotations must have shape ({f.shape[0]}, 3, 3), got {rotations.shape}")

    def one(i, force, x):
        rot = None if rotations is None else rotations[i]
        return solve_frame(bed, gap, law, force, x0=x, rotation=rot, tol=tol, max_iter=max_iter, frame=i)

    return solve_frames(one, f, bed.total_area, x0=x0, progress=progress)
