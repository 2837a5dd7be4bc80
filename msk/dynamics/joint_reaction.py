"""Joint reactions: the bone-on-bone force of the parent on the child subtree (OpenSim JointReaction's meaning).

Newton-Euler on the distal subtree with the muscle forces as explicit vectors::

    R = sum_b m_b (a_b - g) - F_ground(subtree) - sum_j T_j U_j

``a_b``: COM accelerations (``mj_rnePostConstraint`` + ``mj_objectAcceleration``); ``U_j``: net force on the
subtree per newton of tension of muscle ``j``, summed over the path segments (``data.wrap_xpos``) that cross the
subtree boundary (a wrapping arc pushes on its geom's body through its two tangent points). The reaction is
affine in the tensions, ``R = A T + b``: :func:`reaction_maps` builds ``(A, b)`` (build) and
:func:`joint_reactions` evaluates them (solve), so the same ``A, b`` serve the ``min_hip_force`` criterion.

A second, independent method is the default ("slides"): in the analysis model three translational dofs sit
between parent and child at zero displacement (hips: three virtual slides after the hip hinges, femur-frame
axes; knees: MyoLeg's two dependent knee translations plus one virtual slide normal to them). Inverse dynamics
(constraints off) assigns each slide ``s_i = a_i . R`` exactly, with the ground reaction and the muscles
entering through their Jacobians on the slide dofs (``dL/ds``); with the world axes ``a_i`` stacked,
``R = [a]^-1 (s_ID - s_GRF + (dL/ds)^T T)``. The two methods agree to rounding (tested).
"""

from __future__ import annotations

from dataclasses import dataclass

import mujoco
import numpy as np

from ..model import PELVIS_BODY, MskModel, subtree_mask
from ..model.frames import HEAD_RADIUS_DEFAULT, bergmann_from_femur, head_contact_point, lateral_sign
from ..model.muscle_paths import muscle_lengths_jacobian
from ..motion import GroundReaction
from .inverse_dynamics import ground_reaction_qfrc, set_analysis_state
from .kinematics import States

__all__ = ["ReactionMap", "ReactionMaps", "HipReaction", "KneeReaction", "JointReactions", "reaction_maps",
           "joint_reactions", "muscle_subtree_directions"]


def _frozen(obj, names):
    for name in names:
        a = np.array(getattr(obj, name), dtype=np.float64)
        a.setflags(write=False)
        object.__setattr__(obj, name, a)


@dataclass(frozen=True)
class ReactionMap:
    """Reaction force on ``child`` (from its parent) in the child body frame: ``R[k] = A[k] @ T[k] + b[k]``.

    A: (n, 3, n_muscle) [N/N], b: (n, 3) [N]; world_from_child, world_from_pelvis: (n, 3, 3).
    """

    joint: str
    child: str
    A: np.ndarray
    b: np.ndarray
    world_from_child: np.ndarray
    world_from_pelvis: np.ndarray

    def __post_init__(self) -> None:
        _frozen(self, ("A", "b", "world_from_child", "world_from_pelvis"))

    def force(self, tensions: np.ndarray) -> np.ndarray:
        """[N] (n, 3) reaction in the child frame for muscle tensions (n, n_muscle) [N]."""
        return np.einsum("nij,nj->ni", self.A, tensions) + self.b


@dataclass(frozen=True)
class ReactionMaps:
    """One :class:`ReactionMap` per joint (None where the model lacks the child body, e.g. inline fixtures)."""

    hip_r: ReactionMap | None
    hip_l: ReactionMap | None
    knee_r: ReactionMap | None
    knee_l: ReactionMap | None

    def get(self, joint: str) -> ReactionMap:
        if joint not in ("hip_r", "hip_l", "knee_r", "knee_l"):
            raise ValueError(f"joint must be hip_r, hip_l, knee_r or knee_l, got {joint!r}")
        return getattr(self, joint)


def _site_bodies(m: mujoco.MjModel, t: int) -> list[int]:
    return [int(m.site_bodyid[m.wrap_objid[w]]) for w in range(m.tendon_adr[t], m.tendon_adr[t] + m.tendon_num[t])
            if m.wrap_type[w] == mujoco.mjtWrap.mjWRAP_SITE]


def muscle_subtree_directions(m: mujoco.MjModel, d: mujoco.MjData, mask: np.ndarray) -> np.ndarray:
    """Net force (world) on the bodies in ``mask`` per newton of tension of each muscle, shape (nu, 3)."""
    pts_all, obj_all = d.wrap_xpos.reshape(-1, 3), d.wrap_obj.reshape(-1)
    out = np.zeros((m.nu, 3))
    for i in range(m.nu):
        t = m.actuator_trnid[i, 0]
        adr, num = d.ten_wrapadr[t], d.ten_wrapnum[t]
        pts, obj = pts_all[adr:adr + num], obj_all[adr:adr + num]
        sites, si, bodies = _site_bodies(m, t), 0, []
        for o in obj:
            if o == -1:
                bodies.append(sites[si])
                si += 1
            elif o >= 0:
                bodies.append(int(m.geom_bodyid[o]))
            else:
                raise NotImplementedError(f"tendon {m.tendon(t).name!r} has a pulley; not supported")
        for k in range(num - 1):
            if obj[k] >= 0 and obj[k] == obj[k + 1]:
                continue  # the arc over a wrapping geom: its push is carried by the two tangent segments
            inside_a, inside_b = mask[bodies[k]], mask[bodies[k + 1]]
            if inside_a == inside_b:
                continue
            seg = pts[k + 1] - pts[k]
            length = np.linalg.norm(seg)
            if length > 0:
                out[i] += (seg / length) * (1.0 if inside_a else -1.0)
    return out


def _subtree_inertial_force(m: mujoco.MjModel, d: mujoco.MjData, mask: np.ndarray) -> np.ndarray:
    """sum m_b (a_b - g) over the subtree [N], world (needs mj_rnePostConstraint)."""
    acc = np.zeros(6)
    total = np.zeros(3)
    for b in np.flatnonzero(mask):
        mujoco.mj_objectAcceleration(m, d, mujoco.mjtObj.mjOBJ_BODY, int(b), acc, 0)
        total += m.body_mass[b] * acc[3:]
    return total


def _grf_on_subtree(model: MskModel, grfs, mask, k) -> np.ndarray:
    return sum((g.force[k] for g in grfs if mask[model.body_id(g.body, analysis=True)]), np.zeros(3))


def reaction_maps(model: MskModel, states: States, ground_reactions: tuple[GroundReaction, ...] = (), *,
                  method: str = "slides") -> ReactionMaps:
    """Affine maps (A, b) of the hip and knee reactions, per frame. method: "slides" or "newton_euler"."""
    if method not in ("slides", "newton_euler"):
        raise ValueError(f"method must be 'slides' or 'newton_euler', got {method!r}")
    m = model.analysis_model
    d = mujoco.MjData(m)
    idx = model.analysis
    n, nm = states.n_frames, m.nu
    child = dict(idx.reaction_body)
    joints = tuple(j for j in ("hip_r", "hip_l", "knee_r", "knee_l")
                   if mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_BODY, child[j]) >= 0)
    cid = {j: model.body_id(child[j], analysis=True) for j in joints}
    masks = {j: subtree_mask(m, cid[j]) for j in joints}
    pelvis = model.body_id(PELVIS_BODY, analysis=True)
    A = {j: np.zeros((n, 3, nm)) for j in joints}
    b = {j: np.zeros((n, 3)) for j in joints}
    rot = {j: np.zeros((n, 3, 3)) for j in joints}
    rot_pelvis = np.zeros((n, 3, 3))
    for k in range(n):
        set_analysis_state(model, d, states, k)
        mujoco.mj_inverse(m, d)
        mujoco.mj_rnePostConstraint(m, d)
        rot_pelvis[k] = d.xmat[pelvis].reshape(3, 3)
        slides = method == "slides"
        if slides:
            dldq = muscle_lengths_jacobian(m, d)
            qfrc = d.qfrc_inverse - ground_reaction_qfrc(model, d, ground_reactions, k)
        for j in joints:
            world_from_child = d.xmat[cid[j]].reshape(3, 3)
            rot[j][k] = world_from_child
            if slides and j in idx.reaction:
                dofs = idx.reaction[j]
                world_from_slides = np.linalg.inv(d.xaxis[idx.reaction_joints[j]])
                child_from_slides = world_from_child.T @ world_from_slides
                A[j][k] = child_from_slides @ dldq[:, dofs].T
                b[j][k] = child_from_slides @ qfrc[dofs]
            else:
                u = muscle_subtree_directions(m, d, masks[j])
                A[j][k] = -(world_from_child.T @ u.T)
                world_b = _subtree_inertial_force(m, d, masks[j]) - _grf_on_subtree(model, ground_reactions,
                                                                                     masks[j], k)
                b[j][k] = world_from_child.T @ world_b
    return ReactionMaps(*(ReactionMap(j, child[j], A[j], b[j], rot[j], rot_pelvis) if j in joints else None
                          for j in ("hip_r", "hip_l", "knee_r", "knee_l")))


@dataclass(frozen=True)
class HipReaction:
    """Force of the pelvis (cup) ON THE FEMORAL HEAD, per frame. Forces [N], shape (n, 3).

    force_femur: femur body frame; force_pelvis: pelvis frame; force_world: world; force_bergmann: Bergmann /
    OrthoLoad frame (see :mod:`msk.model.frames`; left mirrored). contact_point_*: [m] (n, 3), where the line of action
    meets the head surface (radius ``head_radius``), relative to the head centre. body_weight: [N].
    """

    side: str
    force_femur: np.ndarray
    force_pelvis: np.ndarray
    force_world: np.ndarray
    force_bergmann: np.ndarray
    contact_point_femur: np.ndarray
    contact_point_bergmann: np.ndarray
    head_radius: float
    body_weight: float

    def __post_init__(self) -> None:
        _frozen(self, ("force_femur", "force_pelvis", "force_world", "force_bergmann", "contact_point_femur",
                       "contact_point_bergmann"))

    @property
    def magnitude(self) -> np.ndarray:
        return np.linalg.norm(self.force_femur, axis=1)

    @property
    def magnitude_pct_bw(self) -> np.ndarray:
        """[%BW] resultant (percent of body weight)."""
        return 100.0 * self.magnitude / self.body_weight

    @property
    def force_bergmann_pct_bw(self) -> np.ndarray:
        return 100.0 * self.force_bergmann / self.body_weight

    @property
    def force_pelvis_pct_bw(self) -> np.ndarray:
        return 100.0 * self.force_pelvis / self.body_weight

    @property
    def force_femur_pct_bw(self) -> np.ndarray:
        return 100.0 * self.force_femur / self.body_weight


@dataclass(frozen=True)
class KneeReaction:
    """Force of the femur ON THE TIBIA (tibia subtree), per frame [N].

    force_tibia: (n, 3) tibia frame; force_world: (n, 3). compressive: (n,) along the tibia long axis, positive
    pushing the tibia distally; shear_anterior, shear_lateral: (n,) (left mirrored so lateral is positive).
    """

    side: str
    force_tibia: np.ndarray
    force_world: np.ndarray
    compressive: np.ndarray
    shear_anterior: np.ndarray
    shear_lateral: np.ndarray
    body_weight: float

    def __post_init__(self) -> None:
        _frozen(self, ("force_tibia", "force_world", "compressive", "shear_anterior", "shear_lateral"))

    @property
    def magnitude_pct_bw(self) -> np.ndarray:
        return 100.0 * np.linalg.norm(self.force_tibia, axis=1) / self.body_weight


@dataclass(frozen=True)
class JointReactions:
    """Hip and knee reactions of both sides (None where the model lacks the joint)."""

    hip_r: HipReaction | None
    hip_l: HipReaction | None
    knee_r: KneeReaction | None
    knee_l: KneeReaction | None


def _hip(side: str, rm: ReactionMap, tensions: np.ndarray, radius: float, bw: float) -> HipReaction:
    f = rm.force(tensions)
    world = np.einsum("nij,nj->ni", rm.world_from_child, f)
    pelvis = np.einsum("nji,nj->ni", rm.world_from_pelvis, world)
    berg = f @ bergmann_from_femur(side).T
    cp = head_contact_point(f, radius)
    return HipReaction(side, f, pelvis, world, berg, cp, cp @ bergmann_from_femur(side).T, radius, bw)


def _knee(side: str, rm: ReactionMap, tensions: np.ndarray, bw: float) -> KneeReaction:
    f = rm.force(tensions)
    world = np.einsum("nij,nj->ni", rm.world_from_child, f)
    return KneeReaction(side, f, world, -f[:, 1], f[:, 0], lateral_sign(side) * f[:, 2], bw)


def joint_reactions(model: MskModel, maps: ReactionMaps, tensions: np.ndarray, *,
                    head_radius: float | None = None) -> JointReactions:
    """Hip and knee reactions for muscle tensions (n, n_muscle) [N]. head_radius [m]: implant's, or 14 mm."""
    radius = model.implant.head_radius if head_radius is None else float(head_radius)
    if radius is None:
        radius = HEAD_RADIUS_DEFAULT
    t = np.asarray(tensions, dtype=float)
    n = next(x.b.shape[0] for x in (maps.hip_r, maps.hip_l, maps.knee_r, maps.knee_l) if x is not None)
    if t.shape != (n, model.analysis_model.nu):
        raise ValueError(f"tensions have shape {t.shape}, expected ({n}, {model.analysis_model.nu})")
    bw = model.weight
    return JointReactions(*(None if rm is None else _hip(rm.joint[-1], rm, t, radius, bw)
                            for rm in (maps.hip_r, maps.hip_l)),
                          *(None if rm is None else _knee(rm.joint[-1], rm, t, bw)
                            for rm in (maps.knee_r, maps.knee_l)))
