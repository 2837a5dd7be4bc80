"""Uniform subject scaling of MyoLeg: lengths by the height ratio, masses by the mass ratio.

With ``s = height / reference_height`` and ``r = mass / model_mass``:

* lengths x s: body, joint, site, frame and geom positions, geom sizes and ``fromto``, mesh scales (bone
  meshes and wrap surfaces alike), slide-joint ranges and references, the dependent *translations* of the knee
  coupling polynomials (rotations are unchanged), tendon spring lengths, muscle length ranges (so optimal fibre
  and tendon slack lengths scale too; MyoLeg's ``range``, ``lmin``, ``lmax``, ``vmax`` are normalised by the
  optimal length and stay);
* masses x r, inertias x r s^2 (every body's inertia is first made explicit from the compiled generic model,
  so geometry-derived masses scale by r too, not by s^3);
* maximum isometric force x r^(2/3) (``gainprm[2]`` and its copy ``biasprm[2]``).

A uniform similarity: moment arms scale by exactly s, normalised fibre lengths are unchanged, gravity torques
scale by r s (tested). Default is unscaled (``build_model(scale=None)``).
"""

from __future__ import annotations

from dataclasses import dataclass

import mujoco
import numpy as np

__all__ = ["SubjectScale", "scale_spec", "REFERENCE_HEIGHT_M"]

#: [m] height the generic MyoLeg / Rajagopal 2016 model represents (assumed 1.70 m; pass ``reference_height_m``
#: to override when a better figure for the generic model is known).
REFERENCE_HEIGHT_M = 1.70


@dataclass(frozen=True)
class SubjectScale:
    """Subject anthropometry. mass_kg: [kg] total mass; height_m: [m] standing height, or None when only the mass
    is known (OpenSim users often know only that): then masses scale and lengths do not (length ratio 1)."""

    mass_kg: float
    height_m: float | None = None
    reference_height_m: float = REFERENCE_HEIGHT_M

    def __post_init__(self) -> None:
        if not (np.isfinite(self.mass_kg) and 10.0 <= self.mass_kg <= 300.0):
            raise ValueError(f"mass_kg {self.mass_kg!r} is outside [10, 300] kg")
        if self.height_m is not None and not (np.isfinite(self.height_m) and 0.8 <= self.height_m <= 2.5):
            raise ValueError(f"height_m {self.height_m!r} is outside [0.8, 2.5] m")
        if not (np.isfinite(self.reference_height_m) and self.reference_height_m > 0):
            raise ValueError(f"reference_height_m must be > 0, got {self.reference_height_m!r}")

    @property
    def length_ratio(self) -> float:
        return 1.0 if self.height_m is None else self.height_m / self.reference_height_m


def _is_set(v) -> bool:
    a = np.asarray(v, dtype=float)
    return a.size > 0 and not np.isnan(a).any()


def _triangle(inertia: np.ndarray) -> np.ndarray:
    """Undo rounding that breaks A + B >= C for bodies on the limit (else the compiler's balanceinertia
    replaces them by an isotropic inertia): clip each moment to the sum of the other two."""
    out = inertia.copy()
    for k in range(3):
        out[k] = min(out[k], out[(k + 1) % 3] + out[(k + 2) % 3])
    return out


def scale_spec(spec: mujoco.MjSpec, scale: SubjectScale) -> None:
    """Scale ``spec`` in place (see module docstring)."""
    import warnings

    with warnings.catch_warnings():
        warnings.filterwarnings("ignore", message="Attaching a spec with an empty prefix")
        generic = spec.compile()
    s = scale.length_ratio
    r = scale.mass_kg / float(generic.body_subtreemass[0])
    for b in spec.bodies:
        if b.name == "world":
            continue
        i = mujoco.mj_name2id(generic, mujoco.mjtObj.mjOBJ_BODY, b.name)
        b.pos = np.array(b.pos) * s
        b.explicitinertial = True
        b.fullinertia = np.full(6, np.nan)
        b.mass = float(generic.body_mass[i]) * r
        b.inertia = _triangle(np.array(generic.body_inertia[i]) * r * s**2)
        b.ipos = np.array(generic.body_ipos[i]) * s
        b.iquat = np.array(generic.body_iquat[i])
    for j in spec.joints:
        j.pos = np.array(j.pos) * s
        if j.type == mujoco.mjtJoint.mjJNT_SLIDE:
            j.range = np.array(j.range) * s
            j.ref, j.springref = j.ref * s, j.springref * s
    for x in spec.sites:
        x.pos, x.size = np.array(x.pos) * s, np.array(x.size) * s
    for f in spec.frames:
        f.pos = np.array(f.pos) * s
    for g in spec.geoms:
        g.pos = np.array(g.pos) * s
        if g.type != mujoco.mjtGeom.mjGEOM_MESH:
            g.size = np.array(g.size) * s
        if _is_set(g.fromto):
            g.fromto = np.array(g.fromto) * s
    for mesh in spec.meshes:
        mesh.scale = np.array(mesh.scale) * s
    slides = {j.name for j in spec.joints if j.type == mujoco.mjtJoint.mjJNT_SLIDE}
    for e in spec.equalities:
        if e.type == mujoco.mjtEq.mjEQ_JOINT and e.name1 in slides:
            data = np.array(e.data)
            data[:5] *= s
            e.data = data
    for t in spec.tendons:
        t.springlength = np.array(t.springlength) * s
    f_ratio = r ** (2.0 / 3.0)
    for a in spec.actuators:
        a.lengthrange = np.array(a.lengthrange) * s
        if a.dyntype == mujoco.mjtDyn.mjDYN_MUSCLE:
            gp, bp = np.array(a.gainprm), np.array(a.biasprm)
            if gp[2] > 0:
                gp[2] *= f_ratio
            if bp[2] > 0:
                bp[2] *= f_ratio
            a.gainprm, a.biasprm = gp, bp
