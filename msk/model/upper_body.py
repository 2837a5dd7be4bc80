"""The upper body MyoLeg lacks: a 3-dof lumbar joint and two arms, from Rajagopal et al. (2016), edited in with MjSpec.

What MyoLeg has (myo-sim 0.2.4, ``myo_sim.load_spec("myolegs")``): the free joint ``root`` on the ``Full Body``
body, whose two children are the legs' scaffold ``myolegs_root`` -> ``pelvis`` and the trunk's scaffold ``sacrum``
-> ``lumbar5`` -> ... -> ``lumbar1`` -> ``torso`` (with the head and an empty ``Arm_attachment``), none with a
joint, so the whole trunk is rigidly welded to the pelvis. The pelvis and the sacrum both sit at the ``Full Body``
origin, turned by Euler angles (1.57, -1.57, 0) and (pi/2, -pi/2, 0): the trunk's frames are turned 0.8 mrad from
the pelvis's (the lumbar bodies and the torso at the identity in the sacrum). MyoLeg's body frames are OpenSim's:
the pelvis frame is x anterior, y superior, z right (the femur bodies sit at Rajagopal's ``hip_r``/``hip_l``
locations in the pelvis, tested), so Rajagopal's joint locations, given in the pelvis and torso frames, apply
directly.

What is added (:func:`add_upper_body`):

* **Lumbar joint** (Rajagopal's ``back`` CustomJoint, L5/S1): three hinges ``lumbar_extension`` (z),
  ``lumbar_bending`` (x), ``lumbar_rotation`` (y), body-fixed in that order (as MuJoCo composes a body's joints,
  and as MyoLeg already converts Rajagopal's hips), at :data:`L5S1_IN_PELVIS` in the pelvis frame, placed on
  ``lumbar5`` so that ``lumbar5`` and everything above it turns about L5/S1. The ``sacrum`` stays welded to the
  pelvis (it is part of Rajagopal's pelvis body). No MyoLeg muscle has a path point or wrap surface above the
  pelvis (its psoas starts on the pelvis, as Rajagopal's does), so no muscle crosses the new joints.
* **Arms** (Rajagopal's ``acromial``, ``elbow`` and ``radioulnar`` joints; the ``radius_hand`` wrist welded at its
  default, as in the Moco example model): bodies ``humerus_*``, ``ulna_*``, ``radius_*``, ``hand_*`` with
  Rajagopal's masses, centres of mass and inertias, coordinates ``arm_flex_*``, ``arm_add_*``, ``arm_rot_*``,
  ``elbow_flex_*``, ``pro_sup_*`` with Rajagopal's axes, ranges and defaults (0). The shoulder is at Rajagopal's
  acromial location in his torso frame (origin at L5/S1, axes the pelvis's at lumbar 0), converted into MyoLeg's
  ``torso`` frame through the scaffold's pose. Capsules show the bones (no meshes).
* **Mass bookkeeping**: the arms' mass (7.41 kg) is taken from MyoLeg's ``torso`` body (18.62 -> 11.21 kg) and its
  centre of mass moved so that, at the default pose (every new coordinate 0: arms hanging, elbows straight), the
  torso and arms together have the old torso's mass and centre of mass: whole-body mass and centre of mass are
  unchanged at the default pose, the neutral posture the built-in motions hold. The old torso's inertia is too
  small to give up the arms' (:func:`torso_without_arms`): the torso keeps its radii of gyration and the upper
  body's inertia about its centre grows (by the arms' spread, as in Rajagopal's model).

The new coordinates have no MuJoCo actuator (every actuator of the model is a muscle): static optimisation drives
them with ideal torque actuators (:attr:`msk.dynamics.so_problem.MuscleProblem.torque_coordinates`), as OpenSim drives
Rajagopal's upper body with CoordinateActuators.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from types import MappingProxyType

import mujoco
import numpy as np

__all__ = ["UPPER_BODY_COORDINATES", "LUMBAR_COORDINATES", "ARM_COORDINATES", "UPPER_BODY_RANGES",
           "L5S1_IN_PELVIS", "ARM_SEGMENTS", "WELDED_WRIST_COORDINATES", "add_upper_body", "torso_without_arms",
           "composite", "arm_segments", "shoulder_in_pelvis", "Inertial"]

_SIDES = ("r", "l")
LUMBAR_COORDINATES = ("lumbar_extension", "lumbar_bending", "lumbar_rotation")
_ARM_PER_SIDE = ("arm_flex", "arm_add", "arm_rot", "elbow_flex", "pro_sup")
ARM_COORDINATES = tuple(f"{c}_{s}" for s in _SIDES for c in _ARM_PER_SIDE)
#: The 13 coordinates :func:`add_upper_body` adds, in model order (after the legs' 14).
UPPER_BODY_COORDINATES = LUMBAR_COORDINATES + ARM_COORDINATES
#: Rajagopal's wrist coordinates (``radius_hand_*`` UniversalJoint, locked there): welded here, dropped on import.
WELDED_WRIST_COORDINATES = tuple(f"{c}_{s}" for s in _SIDES for c in ("wrist_flex", "wrist_dev"))

# ---- Rajagopal2016.osim (opensim-models 20a888b, Models/Rajagopal/), right side; tests/msk/test_upper_body.py
# ---- reads the file and checks every number below.
#: [m] ``back`` joint: ``pelvis_offset`` translation (orientation 0 0 0; the torso_offset is the torso origin).
L5S1_IN_PELVIS = (-0.1007, 0.0815, 0.0)
#: ``back`` rotation1..3: (coordinate, axis in the pelvis/torso frame).
_LUMBAR_AXES = (("lumbar_extension", (0.0, 0.0, 1.0)), ("lumbar_bending", (1.0, 0.0, 0.0)),
                ("lumbar_rotation", (0.0, 1.0, 0.0)))
_HALF_PI = 1.5707963300000001
#: [rad] coordinate ranges (every one ``clamped``; defaults all 0).
_RANGES_R = {"lumbar_extension": (-_HALF_PI, _HALF_PI), "lumbar_bending": (-_HALF_PI, _HALF_PI),
             "lumbar_rotation": (-_HALF_PI, _HALF_PI), "arm_flex": (-_HALF_PI, _HALF_PI),
             "arm_add": (-2.0943950999999998, _HALF_PI), "arm_rot": (-_HALF_PI, _HALF_PI),
             "elbow_flex": (0.0, 2.6179999999999999), "pro_sup": (0.0, _HALF_PI)}
#: [m] ``acromial_r`` parent frame (``torso_offset``) translation in the torso frame; orientation 0 0 0.
_SHOULDER_IN_TORSO_R = (0.0031549999999999998, 0.3715, 0.17000000000000001)
_SHOULDER_AXES_R = (("arm_flex", (0.0, 0.0, 1.0)), ("arm_add", (1.0, 0.0, 0.0)), ("arm_rot", (0.0, 1.0, 0.0)))
#: ``elbow_r`` PinJoint: parent translation in the humerus [m] and the (shared) parent/child frame orientation
#: [rad, body-fixed x-y-z]; the child frame is the ulna origin. Same layout for ``radioulnar_r`` (ulna -> radius).
_ELBOW_R = ((0.013143999999999999, -0.286273, -0.0095949999999999994),
            (-0.0228627, 0.228018, 0.0051688999999999997))
_RADIOULNAR_R = ((-0.0067270000000000003, -0.013006999999999999, 0.026082999999999999),
                 (-1.56884, 0.056427999999999999, 1.5361400000000001))
#: [m] ``radius_hand_r`` parent translation in the radius (parent and child frames share one orientation, so the
#: hand, welded at wrist_flex = wrist_dev = 0, has the radius's orientation).
_WRIST_IN_RADIUS_R = (-0.0087969999999999993, -0.235841, 0.013610000000000001)
#: segment: (mass [kg], centre of mass [m] in the body, principal inertia Ixx Iyy Izz [kg m^2]; products 0).
ARM_SEGMENTS = MappingProxyType({
    "humerus": (2.0325000000000002, (0.0, -0.16450200000000001, 0.0),
                (0.011946, 0.0041209999999999997, 0.013409000000000001)),
    "ulna": (0.60750000000000004, (0.0, -0.12052499999999999, 0.0),
             (0.0029619999999999998, 0.00061799999999999995, 0.0032130000000000001)),
    "radius": (0.60750000000000004, (0.0, -0.12052499999999999, 0.0),
               (0.0029619999999999998, 0.00061799999999999995, 0.0032130000000000001)),
    "hand": (0.45750000000000002, (0.0, -0.068095000000000003, 0.0), (0.000892, 0.00054699999999999996, 0.00134)),
})
#: [rad] every new coordinate's range (Rajagopal's), by name.
UPPER_BODY_RANGES = MappingProxyType({
    **{c: _RANGES_R[c] for c in LUMBAR_COORDINATES},
    **{f"{c}_{s}": _RANGES_R[c] for s in _SIDES for c in _ARM_PER_SIDE}})

_PELVIS, _TRUNK_BASE, _TORSO = "pelvis", "lumbar5", "torso"
_CAPSULE_RADIUS = {"humerus": 0.022, "ulna": 0.014, "radius": 0.014, "hand": 0.025}
_RGBA = (0.89, 0.85, 0.79, 1.0)


@dataclass(frozen=True)
class Inertial:
    """A rigid body's mass [kg], centre of mass [m] (3,) and inertia about it [kg m^2] (3, 3), in one frame."""

    mass: float
    com: np.ndarray
    inertia: np.ndarray


def _mirror_point(p, side: str) -> np.ndarray:
    """A right-side point for ``side`` (the left mirrored in the pelvis's sagittal plane, z -> -z)."""
    return np.array(p, dtype=float) * (np.array([1.0, 1.0, -1.0]) if side == "l" else 1.0)


def _mirror_axis(a, side: str) -> np.ndarray:
    """A right-side rotation axis for ``side``: an axial vector mirrors to (-x, -y, z) (Rajagopal's left axes)."""
    return np.array(a, dtype=float) * (np.array([-1.0, -1.0, 1.0]) if side == "l" else 1.0)


def opensim_rotation(xyz) -> np.ndarray:
    """OpenSim's frame orientation (body-fixed x-y-z angles [rad]) as a rotation matrix."""
    a, b, c = xyz
    rx = np.array([[1, 0, 0], [0, math.cos(a), -math.sin(a)], [0, math.sin(a), math.cos(a)]])
    ry = np.array([[math.cos(b), 0, math.sin(b)], [0, 1, 0], [-math.sin(b), 0, math.cos(b)]])
    rz = np.array([[math.cos(c), -math.sin(c), 0], [math.sin(c), math.cos(c), 0], [0, 0, 1]])
    return rx @ ry @ rz


def _pin_axis(orientation_r, side: str) -> np.ndarray:
    """Axis (child frame) of a PinJoint whose parent and child frames share ``orientation``: their z axis."""
    return _mirror_axis(opensim_rotation(orientation_r) @ np.array([0.0, 0.0, 1.0]), side)


def _skew_inertia(d: np.ndarray) -> np.ndarray:
    """Parallel-axis term per kg: |d|^2 I - d d'."""
    return float(d @ d) * np.eye(3) - np.outer(d, d)


def _pose_in_pelvis(generic: mujoco.MjModel, name: str) -> tuple[np.ndarray, np.ndarray]:
    """(pelvis_from_body rotation (3, 3), origin [m] (3,)) of a body at the default pose of the compiled model
    (compiled, because MyoLeg orients its pelvis and sacrum by Euler angles, which the spec's ``quat`` omits)."""
    d = mujoco.MjData(generic)
    mujoco.mj_kinematics(generic, d)
    p, b = (mujoco.mj_name2id(generic, mujoco.mjtObj.mjOBJ_BODY, n) for n in (_PELVIS, name))
    world_from_pelvis = d.xmat[p].reshape(3, 3)
    return world_from_pelvis.T @ d.xmat[b].reshape(3, 3), world_from_pelvis.T @ (d.xpos[b] - d.xpos[p])


def _check_welded(generic: mujoco.MjModel, name: str) -> None:
    """The trunk from ``name`` down to the Full Body has no joint (MyoLeg welds it to the pelvis)."""
    b = mujoco.mj_name2id(generic, mujoco.mjtObj.mjOBJ_BODY, name)
    while b > 0 and generic.body(b).name != "Full Body":
        if generic.body_jntnum[b]:
            raise ValueError(f"MyoLeg's {generic.body(b).name} has a joint; the upper body expects a welded trunk")
        b = generic.body_parentid[b]


def _body_inertial(body) -> Inertial:
    """A spec body's explicit inertial (diagonal ``inertia`` with ``iquat``, or ``fullinertia``) in its frame."""
    full = np.array(body.fullinertia, dtype=float)
    if not np.isnan(full).any():
        xx, yy, zz, xy, xz, yz = full
        inertia = np.array([[xx, xy, xz], [xy, yy, yz], [xz, yz, zz]])
    else:
        r = np.zeros(9)
        mujoco.mju_quat2Mat(r, np.array(body.iquat, dtype=float) / np.linalg.norm(body.iquat))
        r = r.reshape(3, 3)
        inertia = r @ np.diag(np.array(body.inertia, dtype=float)) @ r.T
    return Inertial(float(body.mass), np.array(body.ipos, dtype=float), inertia)


def shoulder_in_pelvis(side: str) -> np.ndarray:
    """[m] Rajagopal's shoulder (acromial joint centre) in the pelvis frame at lumbar 0, (3,)."""
    return _mirror_point(np.array(L5S1_IN_PELVIS) + np.array(_SHOULDER_IN_TORSO_R), side)


def arm_segments() -> list[tuple[str, str, Inertial]]:
    """(side, segment, inertial in the pelvis frame) of the eight arm bodies at the default pose: every arm body
    then has the pelvis's orientation (Rajagopal's elbow, radioulnar and wrist frames share orientations between
    parent and child)."""
    out = []
    for side in _SIDES:
        origin = shoulder_in_pelvis(side)
        steps = {"humerus": np.zeros(3), "ulna": _mirror_point(_ELBOW_R[0], side),
                 "radius": _mirror_point(_RADIOULNAR_R[0], side), "hand": _mirror_point(_WRIST_IN_RADIUS_R, side)}
        for seg, (mass, com, inertia) in ARM_SEGMENTS.items():
            origin = origin + steps[seg]
            out.append((side, seg, Inertial(mass, origin + _mirror_point(com, side), np.diag(inertia))))
    return out


def torso_without_arms(torso: Inertial, arms: list[Inertial]) -> tuple[Inertial, bool]:
    """The torso inertial that, with ``arms`` (all in one frame), keeps ``torso``'s mass and centre of mass, and
    whether it also keeps its inertia about that centre.

    The inertia is kept exactly when the remainder ``I_torso - sum(arm inertias about the old centre)`` is a
    physical inertia (positive, triangle inequality). MyoLeg's torso is not such a case: its inertia (0.165, 0.150,
    0.125 kg m^2 for 18.6 kg; Rajagopal's torso has 1.47, 0.76, 1.43 for 26.8 kg) is smaller than the hanging
    arms' own about the torso's centre (about 0.9 kg m^2 about x), so the exact remainder is negative. Then the
    torso keeps its radii of gyration (its inertia about its new centre is the old one times the mass ratio)
    and the upper body's composite inertia grows by the arms' spread; mass and centre of mass stay exact.
    """
    mass = torso.mass - sum(a.mass for a in arms)
    if mass <= 0:
        raise ValueError(f"the arms ({torso.mass - mass:.3f} kg) outweigh the torso ({torso.mass:.3f} kg)")
    com = (torso.mass * torso.com - sum(a.mass * a.com for a in arms)) / mass
    inertia = torso.inertia - sum(a.inertia + a.mass * _skew_inertia(a.com - torso.com) for a in arms)
    inertia = inertia - mass * _skew_inertia(com - torso.com)
    inertia = 0.5 * (inertia + inertia.T)
    principal = np.linalg.eigvalsh(inertia)
    if principal[0] > 0 and 2.0 * principal.max() <= principal.sum():
        return Inertial(mass, com, inertia), True
    return Inertial(mass, com, torso.inertia * (mass / torso.mass)), False


def composite(parts: list[Inertial]) -> Inertial:
    """Mass, centre of mass and inertia about it of rigidly joined ``parts`` (all in one frame)."""
    mass = sum(p.mass for p in parts)
    com = sum(p.mass * p.com for p in parts) / mass
    return Inertial(mass, com, sum(p.inertia + p.mass * _skew_inertia(p.com - com) for p in parts))


def _set_inertial(body, inertial: Inertial) -> None:
    body.explicitinertial = True
    body.mass = inertial.mass
    body.ipos = inertial.com
    principal, axes = np.linalg.eigh(inertial.inertia)
    if np.linalg.det(axes) < 0:
        axes[:, 0] = -axes[:, 0]
    quat = np.zeros(4)
    mujoco.mju_mat2Quat(quat, axes.ravel())
    body.fullinertia = np.full(6, np.nan)
    body.inertia, body.iquat = principal, quat


def _hinge(body, name: str, axis, pos=(0.0, 0.0, 0.0)) -> None:
    lo, hi = UPPER_BODY_RANGES[name]
    body.add_joint(name=name, type=mujoco.mjtJoint.mjJNT_HINGE, axis=np.asarray(axis, dtype=float),
                   pos=np.asarray(pos, dtype=float), range=[lo, hi], limited=mujoco.mjtLimited.mjLIMITED_TRUE,
                   ref=0.0, damping=0.0, armature=0.0, stiffness=0.0)


def _capsule(body, name: str, start: np.ndarray, end: np.ndarray, radius: float) -> None:
    body.add_geom(name=name, type=mujoco.mjtGeom.mjGEOM_CAPSULE, fromto=np.concatenate([start, end]),
                  size=[radius, 0, 0], contype=0, conaffinity=0, group=1, rgba=_RGBA, mass=0.0)


def add_upper_body(spec: mujoco.MjSpec) -> None:
    """Add the lumbar joint and both arms to MyoLeg's ``spec`` in place (see module docstring).

    Call before scaling (:func:`msk.model.scaling.scale_spec` then scales the new bodies like the others)."""
    for name in (_PELVIS, _TRUNK_BASE, _TORSO):
        if spec.body(name) is None:
            raise ValueError(f"MyoLeg has no body {name!r}: the upper body cannot be attached")
    import warnings

    with warnings.catch_warnings():
        warnings.filterwarnings("ignore", message="Attaching a spec with an empty prefix")
        generic = spec.compile()
    _check_welded(generic, _TORSO)
    pelvis_from_l5, l5_in_pelvis = _pose_in_pelvis(generic, _TRUNK_BASE)
    pelvis_from_torso, torso_in_pelvis = _pose_in_pelvis(generic, _TORSO)
    # lumbar: hinges on lumbar5 at L5/S1 (given in the pelvis frame)
    l5 = spec.body(_TRUNK_BASE)
    joint_pos = pelvis_from_l5.T @ (np.array(L5S1_IN_PELVIS) - l5_in_pelvis)
    for name, axis in _LUMBAR_AXES:
        _hinge(l5, name, pelvis_from_l5.T @ np.array(axis), joint_pos)
    # arms on the torso. Rajagopal's torso frame is the pelvis frame moved to L5/S1 (lumbar at 0); MyoLeg's torso
    # frame is turned 0.8 mrad from its pelvis frame (Euler angles 1.57 rad there, pi/2 on the sacrum), so the
    # humeri get the rotation torso_from_pelvis and the arm frames are Rajagopal's exactly in the pelvis.
    torso_from_pelvis = pelvis_from_torso.T
    torso = spec.body(_TORSO)
    in_torso = [Inertial(i.mass, torso_from_pelvis @ (i.com - torso_in_pelvis),
                         torso_from_pelvis @ i.inertia @ torso_from_pelvis.T) for _, _, i in arm_segments()]
    _set_inertial(torso, torso_without_arms(_body_inertial(torso), in_torso)[0])
    quat = np.zeros(4)
    mujoco.mju_mat2Quat(quat, torso_from_pelvis.ravel())
    for side in _SIDES:
        parent, pos = torso, torso_from_pelvis @ (shoulder_in_pelvis(side) - torso_in_pelvis)
        steps = {"humerus": pos, "ulna": _mirror_point(_ELBOW_R[0], side),
                 "radius": _mirror_point(_RADIOULNAR_R[0], side), "hand": _mirror_point(_WRIST_IN_RADIUS_R, side)}
        nexts = {"humerus": steps["ulna"], "ulna": steps["radius"] + steps["hand"], "radius": steps["hand"],
                 "hand": 2.0 * _mirror_point(ARM_SEGMENTS["hand"][1], side)}
        for seg, (mass, com, inertia) in ARM_SEGMENTS.items():
            body = parent.add_body(name=f"{seg}_{side}", pos=steps[seg],
                                   quat=quat if seg == "humerus" else [1.0, 0.0, 0.0, 0.0])
            body.explicitinertial = True
            body.mass, body.ipos, body.inertia = mass, _mirror_point(com, side), np.array(inertia)
            if seg == "humerus":
                for coord, axis in _SHOULDER_AXES_R:
                    _hinge(body, f"{coord}_{side}", _mirror_axis(axis, side))
            elif seg == "ulna":
                _hinge(body, f"elbow_flex_{side}", _pin_axis(_ELBOW_R[1], side))
            elif seg == "radius":
                _hinge(body, f"pro_sup_{side}", _pin_axis(_RADIOULNAR_R[1], side))
            if seg != "radius":  # the radius and ulna share one forearm capsule (on the ulna)
                _capsule(body, f"{seg}_{side}_bone", np.zeros(3), nexts[seg], _CAPSULE_RADIUS[seg])
            parent = body
