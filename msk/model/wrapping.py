"""Hip wrap surfaces restored on MyoLeg: gluteus maximus 1-2, psoas and iliacus wrap around the pelvis as in OpenSim.

MyoLeg (myo-sim 0.2.4) keeps the Rajagopal 2016 wrap geoms ``Gmax1_at_pelvis_wrap_*``, ``Gmax2_at_pelvis_wrap_*``
and ``PS_at_brim_wrap_*`` but leaves them out of the tendon paths (commented out in its ``myolegs_tendon.xml``; its
README: "removed ... to prevent wrapping path jumping"), and it turned ``PS_at_brim`` and iliacus' ``IL_at_brim``
into spheres. Without them the straight glmax1 path cuts through the buttock in deep flexion (moment arm about
-9 mm at 90 deg hip flexion, OpenSim -31 mm). :func:`add_hip_wrap_surfaces` adds the project's own cylinders (data
below, copied from the Rajagopal 2016 ``WrapObjectSet`` of the pelvis; RajagopalLaiUhlrich2023 has the same values
for these four), a side site where needed, and inserts them into the tendons between the last pelvis and the first
femur site, replacing MyoLeg's iliacus sphere (OpenSim's wrap ranges: all segments for glmax, points 2-3 for
psoas and iliacus; only the pelvis-to-femur segment moves relative to the pelvis).

MuJoCo's cylinder is the OpenSim WrapCylinder itself (same local z axis, same radius), except that MuJoCo treats it
as infinitely long; OpenSim's quadrant ``-x`` is a side site outside the cylinder in that local half plane: both
then wrap on that side only and force the wrap when the straight line passes on the wrong side (OpenSim's
``mandatoryWrap``). Quadrant ``all`` has no side site: both wrap only when the straight line crosses the cylinder,
on the shorter side. No ellipsoid or torus is involved for these muscles (all five Rajagopal hip-flexor/extensor
wraps are WrapCylinders). Like OpenSim's, these paths lose their wrap when an end point enters the cylinder, which
makes length steps in some rotated postures (OpenSim has the same steps); in the sagittal plane they are smooth.

Tendon paths in an MjSpec cannot be edited in place (``MjsWrap.target`` is read-only and wraps cannot be deleted),
so an edited tendon is deleted and re-added with the same name, default class and every attribute copied; actuators
refer to tendons by name and are untouched. Muscle length ranges (``actuator_lengthrange``, which define MyoLeg's
optimal fibre and tendon lengths) are read from the unmodified spec and written back explicitly, with the
compiler's length-range computation switched off (``mjLRMODE_NONE``).
"""

from __future__ import annotations

import json
import subprocess
import sys
import warnings
from dataclasses import dataclass
from pathlib import Path

import mujoco
import numpy as np

__all__ = ["WrapCylinder", "HIP_WRAPS", "add_hip_wrap_surfaces", "wrap_geom_name", "side_site_name",
           "muscle_lengths", "muscle_lengths_and_moment_arms", "opensim_moment_arms", "opensim_lengths"]

PELVIS_BODY = "pelvis"
_TENDON_ATTRS = ("actfrclimited", "actfrcrange", "armature", "damping", "frictionloss", "group", "info", "limited",
                 "margin", "material", "range", "rgba", "solimp_friction", "solimp_limit", "solref_friction",
                 "solref_limit", "springlength", "stiffness", "userdata", "width")


@dataclass(frozen=True)
class WrapCylinder:
    """An OpenSim WrapCylinder on the pelvis, right side (the left one is its mirror in the pelvis z = 0 plane).

    translation: [m] centre in the pelvis frame. xyz_body_rotation: [rad] OpenSim body-fixed X-Y-Z angles of the
    cylinder frame (its local z is the axis). length: [m] full length. quadrant: ``"all"`` or a signed local axis
    (``"-x"``, ``"+y"``, ...). muscles: MyoLeg muscle base names; after_site: MyoLeg site base name (``"-P2"``
    style) after which the wrap is inserted in each muscle's tendon (``{muscle}-P2_{side}``).
    side_angle_deg: [deg] direction of the side site in the cylinder's cross-section (angle from local +x towards
    local +y), or None for no side site (shorter side, wrap only when the straight line crosses the cylinder, as
    OpenSim's quadrant ``"all"``). It lies in the quadrant's half plane. MuJoCo picks, of the two candidate wraps,
    the one whose chord midpoint points most towards the side site; when one end point is just outside the circle
    the long candidate's chord passes near the centre and its direction is arbitrary, so the angle is chosen
    where that never happens in the checked postures (see :data:`HIP_WRAPS`).
    replaces: base name of a MyoLeg wrap geom (``"IL_at_brim_wrap"`` -> ``IL_at_brim_wrap_r``) taken out of the
    muscles' paths when present, or None.
    """

    name: str
    translation: tuple[float, float, float]
    xyz_body_rotation: tuple[float, float, float]
    radius: float
    length: float
    quadrant: str
    muscles: tuple[str, ...]
    after_site: str
    side_angle_deg: float | None
    replaces: str | None = None

    def quat(self, side: str) -> np.ndarray:
        """Unit quaternion (w, x, y, z) of the cylinder frame in the pelvis frame for ``side`` ("r" or "l")."""
        q = np.array([1.0, 0.0, 0.0, 0.0])
        for k, angle in enumerate(self.xyz_body_rotation):  # body-fixed: q = qx * qy * qz
            axis = np.zeros(3)
            axis[k] = 1.0
            qk = np.zeros(4)
            mujoco.mju_axisAngle2Quat(qk, axis, angle)
            mujoco.mju_mulQuat(q, q.copy(), qk)
        return q if side == "r" else q * np.array([1.0, -1.0, -1.0, 1.0])  # mirror: M R M, M = diag(1, 1, -1)

    def centre(self, side: str) -> np.ndarray:
        """[m] centre in the pelvis frame for ``side``."""
        c = np.array(self.translation, dtype=float)
        return c if side == "r" else c * np.array([1.0, 1.0, -1.0])

    def side_site_pos(self, side: str) -> np.ndarray | None:
        """[m] side-site position in the pelvis frame (two radii out on the quadrant axis), None for ``"all"``."""
        if self.side_angle_deg is None:
            return None
        a = np.radians(self.side_angle_deg)
        local = 2.0 * self.radius * np.array([np.cos(a), np.sin(a), 0.0])
        rot = np.zeros(9)
        mujoco.mju_quat2Mat(rot, self.quat(side))
        return self.centre(side) + rot.reshape(3, 3) @ local


#: From ../shared/reference/rajagopal2016/Rajagopal2016.osim, BodySet/pelvis/WrapObjectSet (``*_r`` entries) and the
#: PathWrapSet of each muscle (glmax1/2: range -1 -1; psoas: range 2 3, i.e. between P2 and P3).
#: side_angle_deg is the project's choice, checked against OpenSim 4.6 path lengths on a grid of hip postures (flexion
#: -30..120 deg by 1 deg x adduction -20..20 x rotation -30..30 by 10 deg; scripts/moment_arms_vs_opensim.py --grid):
#: glmax1 at 225 deg (in the -x half plane, between -x and -y) matches OpenSim within 0.5 mm everywhere for any angle
#: in 200..250 deg; straight on -x (180 deg) MuJoCo takes the long way round (+90..140 mm) in 55 postures where the
#: insertion has just left the cylinder, and with no side site it misses OpenSim's forced wraps (up to 37 mm). psoas
#: has no side site: OpenSim's -y constraint never changes its path on that grid (0.013 mm), while a side site on -y
#: selects the long way round in standing. iliacus: MyoLeg replaced OpenSim's cylinder by a sphere (up to 5 mm from
#: OpenSim's length on the grid); the cylinder without a side site matches OpenSim within 0.02 mm and is as smooth.
HIP_WRAPS = (
    WrapCylinder("Gmax1_at_pelvis", (-0.077, -0.099, 0.061), (-0.6, 0.45, 0.0), 0.04, 0.15, "-x",
                 ("glmax1",), "-P2", 225.0),
    WrapCylinder("Gmax2_at_pelvis", (-0.080, -0.083, 0.068), (-0.75, 0.39, 0.0), 0.04, 0.10, "all",
                 ("glmax2",), "-P2", None),
    WrapCylinder("PS_at_brim", (-0.074, -0.060, 0.0656), (-0.25, -0.27, 0.1), 0.05, 0.10, "-y",
                 ("psoas",), "-P2", None),
    WrapCylinder("IL_at_brim", (-0.071, -0.065, 0.0756), (-0.32, -0.24, 0.9), 0.0549, 0.10, "-y",
                 ("iliacus",), "-P2", None, replaces="IL_at_brim_wrap"),
)


def wrap_geom_name(wrap: WrapCylinder, side: str) -> str:
    return f"{wrap.name}_hipwrap_{side}"


def side_site_name(wrap: WrapCylinder, side: str) -> str:
    return f"{wrap.name}_hipwrap_side_{side}"


def _compile(spec: mujoco.MjSpec) -> mujoco.MjModel:
    with warnings.catch_warnings():
        warnings.filterwarnings("ignore", message="Attaching a spec with an empty prefix")
        return spec.compile()


def _path_entries(tendon) -> list[tuple]:
    out = []
    for w in tendon.path:
        side = w.sidesite.name if w.sidesite is not None else ""
        coef, divisor = (0.0 if v is None else float(v) for v in (w.coef, w.divisor))
        out.append((w.type, w.target.name if w.target is not None else "", side, coef, divisor))
    return out


def _replace_tendon(spec: mujoco.MjSpec, name: str, entries: list[tuple]) -> None:
    """Delete tendon ``name`` and add it again (same default class and attributes) with the wrap path ``entries``."""
    old = spec.tendon(name)
    attrs = {a: getattr(old, a) for a in _TENDON_ATTRS}
    attrs = {a: (v.copy() if isinstance(v, np.ndarray) else v) for a, v in attrs.items()}
    default = old.default()
    spec.delete(old)
    new = spec.add_tendon(default=default, name=name)
    for a, v in attrs.items():
        setattr(new, a, v)
    for wtype, target, side, coef, divisor in entries:
        if wtype == mujoco.mjtWrap.mjWRAP_SITE:
            new.wrap_site(target)
        elif wtype in (mujoco.mjtWrap.mjWRAP_SPHERE, mujoco.mjtWrap.mjWRAP_CYLINDER):
            new.wrap_geom(target, side)
        elif wtype == mujoco.mjtWrap.mjWRAP_PULLEY:
            new.wrap_pulley(divisor)
        elif wtype == mujoco.mjtWrap.mjWRAP_JOINT:
            new.wrap_joint(target, coef)
        else:
            raise ValueError(f"tendon {name!r}: cannot copy wrap type {wtype}")


def add_hip_wrap_surfaces(spec: mujoco.MjSpec, *, sides: tuple[str, ...] = ("r", "l"),
                          muscles: tuple[str, ...] = ("glmax1", "glmax2", "psoas", "iliacus")) -> None:
    """Add the :data:`HIP_WRAPS` cylinders of ``muscles`` to the MyoLeg ``spec`` (in place) and route the muscles
    over them (iliacus: OpenSim's cylinder instead of MyoLeg's sphere).

    Keeps every muscle's original length range: the unmodified spec is compiled first, its ``actuator_lengthrange``
    is written into each actuator's ``lengthrange`` and the compiler's length-range computation is switched off
    (``spec.compiler.LRopt.mode = mjLRMODE_NONE``), so later compiles of this spec never recompute it.
    Call it before :func:`msk.model.scaling.scale_spec` (which then scales the new geoms, sites and kept length ranges).
    Raises ValueError for an unknown side or muscle or a second call on the same spec, KeyError naming a missing
    MyoLeg body, site or tendon.
    """
    for side in sides:
        if side not in ("r", "l"):
            raise ValueError(f"side must be 'r' or 'l', got {side!r}")
    known = [m for w in HIP_WRAPS for m in w.muscles]
    for muscle in muscles:
        if muscle not in known:
            raise ValueError(f"no hip wrap for muscle {muscle!r}; known: {known}")
    wraps = [w for w in HIP_WRAPS if set(w.muscles) & set(muscles)]
    for side, wrap in ((s, w) for s in sides for w in wraps):
        if spec.geom(wrap_geom_name(wrap, side)) is not None:
            raise ValueError(f"spec already has {wrap_geom_name(wrap, side)!r}: hip wraps added twice")
    original = _compile(spec)
    lengthrange = {original.actuator(i).name: np.array(original.actuator_lengthrange[i], dtype=float)
                   for i in range(original.nu)}
    pelvis = spec.body(PELVIS_BODY)
    if pelvis is None:
        raise KeyError(f"MyoLeg spec has no body {PELVIS_BODY!r}")
    for side in sides:
        for wrap in wraps:
            pelvis.add_geom(name=wrap_geom_name(wrap, side), type=mujoco.mjtGeom.mjGEOM_CYLINDER,
                            size=[wrap.radius, wrap.length / 2.0, 0.0], pos=wrap.centre(side), quat=wrap.quat(side),
                            contype=0, conaffinity=0, group=3, mass=0.0, density=0.0, rgba=[0.3, 0.5, 0.9, 0.3])
            side_pos = wrap.side_site_pos(side)
            side_name = ""
            if side_pos is not None:
                side_name = side_site_name(wrap, side)
                pelvis.add_site(name=side_name, pos=side_pos, size=[0.002, 0, 0], group=3)
            for muscle in (m for m in wrap.muscles if m in muscles):
                tendon, after = f"{muscle}_{side}_tendon", f"{muscle}{wrap.after_site}_{side}"
                if spec.tendon(tendon) is None:
                    raise KeyError(f"MyoLeg spec has no tendon {tendon!r}")
                entries = _path_entries(spec.tendon(tendon))
                if wrap.replaces is not None:
                    entries = [e for e in entries if e[1] != f"{wrap.replaces}_{side}"]
                k = [e[1] for e in entries].index(after) if after in [e[1] for e in entries] else -1
                if k < 0 or entries[k][0] != mujoco.mjtWrap.mjWRAP_SITE or k + 1 >= len(entries):
                    raise KeyError(f"tendon {tendon!r} has no inner site {after!r} to insert {wrap.name} after")
                entries.insert(k + 1, (mujoco.mjtWrap.mjWRAP_CYLINDER, wrap_geom_name(wrap, side), side_name,
                                       0.0, 0.0))
                _replace_tendon(spec, tendon, entries)
    spec.compiler.LRopt.mode = mujoco.mjtLRMode.mjLRMODE_NONE
    for act in spec.actuators:
        if act.name in lengthrange:
            act.lengthrange = lengthrange[act.name]


def muscle_lengths_and_moment_arms(model: mujoco.MjModel, actuators: list[str], joint: str, angles: np.ndarray,
                                   *, step: float = 1e-6) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Actuator lengths [m] and moment arms [m] about ``joint`` at each angle [rad] (other dofs at qpos0).

    Returns (length, moment_arm_fd, moment_arm_mujoco), each shape (n_angles, n_actuators): the finite-difference
    moment arm ``-dL/dq`` (central, ``step`` rad) and MuJoCo's ``-actuator_moment`` (expanded from sparse). The sign
    is OpenSim's (positive moment arm = the muscle rotates the joint towards positive angles).
    """
    data = mujoco.MjData(model)
    j = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_JOINT, joint)
    if j < 0:
        raise KeyError(f"model has no joint {joint!r}")
    ids = [mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_ACTUATOR, a) for a in actuators]
    if min(ids, default=0) < 0:
        raise KeyError(f"unknown actuator(s): {[a for a, i in zip(actuators, ids) if i < 0]}")
    qadr, dadr = model.jnt_qposadr[j], model.jnt_dofadr[j]
    angles = np.atleast_1d(np.asarray(angles, dtype=float))
    length = np.zeros((angles.size, len(ids)))
    ma_fd, ma_mj = np.zeros_like(length), np.zeros_like(length)
    dense = np.zeros((model.nu, model.nv))

    def lengths_at(q: float) -> np.ndarray:
        data.qpos[:] = model.qpos0
        data.qpos[qadr] = q
        mujoco.mj_forward(model, data)
        return np.array(data.actuator_length[ids], dtype=float)

    for k, q in enumerate(angles):
        ma_fd[k] = -(lengths_at(q + step) - lengths_at(q - step)) / (2.0 * step)
        length[k] = lengths_at(q)
        mujoco.mju_sparse2dense(dense, data.actuator_moment, data.moment_rownnz, data.moment_rowadr,
                                data.moment_colind)
        ma_mj[k] = -dense[ids, dadr]
    return length, ma_fd, ma_mj


def muscle_lengths(model: mujoco.MjModel, actuators: list[str], joint_values: dict[str, np.ndarray]) -> np.ndarray:
    """Actuator lengths [m], shape (n_poses, n_actuators), with the named 1-dof joints at ``joint_values`` [rad or
    m] (equal-length arrays, one entry per pose) and every other dof at qpos0 (position stage only)."""
    data = mujoco.MjData(model)
    ids = [mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_ACTUATOR, a) for a in actuators]
    if min(ids, default=0) < 0:
        raise KeyError(f"unknown actuator(s): {[a for a, i in zip(actuators, ids) if i < 0]}")
    adr = {}
    for name in joint_values:
        j = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_JOINT, name)
        if j < 0:
            raise KeyError(f"model has no joint {name!r}")
        adr[name] = model.jnt_qposadr[j]
    values = {k: np.atleast_1d(np.asarray(v, dtype=float)) for k, v in joint_values.items()}
    n = {v.size for v in values.values()}
    if len(n) != 1:
        raise ValueError(f"joint_values arrays differ in length: { {k: v.size for k, v in values.items()} }")
    out = np.zeros((n.pop(), len(ids)))
    for k in range(out.shape[0]):
        data.qpos[:] = model.qpos0
        for name, v in values.items():
            data.qpos[adr[name]] = v[k]
        mujoco.mj_kinematics(model, data)
        mujoco.mj_comPos(model, data)
        mujoco.mj_tendon(model, data)
        mujoco.mj_transmission(model, data)
        out[k] = data.actuator_length[ids]
    return out


def _run_child(cmd: list[str], stdin: str | None, timeout: float) -> dict:
    """Run an OpenSim child script; its result is the JSON on its line starting ``JSON:``."""
    done = subprocess.run(cmd, input=stdin, capture_output=True, text=True, timeout=timeout)
    if done.returncode != 0:
        last = done.stderr.strip().splitlines()[-1:] or [""]
        if last[0].startswith(("ModuleNotFoundError", "ImportError")):
            raise ImportError(f"opensim is not importable in {sys.executable}: {last[0]}")
        raise RuntimeError(f"OpenSim child failed ({done.returncode}): {done.stderr.strip()[-500:]}")
    line = next((s for s in done.stdout.splitlines() if s.startswith("JSON:")), None)
    if line is None:
        raise RuntimeError(f"OpenSim child printed no result: {done.stdout[-300:]}")
    return json.loads(line[5:])


_OPENSIM_CHILD = r"""
import json, math, sys
import opensim as osim
path, coord, muscles, angles = sys.argv[1], sys.argv[2], sys.argv[3].split(","), sys.argv[4].split(",")
fixed = json.loads(sys.argv[5])
osim.Logger.setLevelString("error")
model = osim.Model(path)
state = model.initSystem()
for name, value_deg in fixed.items():
    model.getCoordinateSet().get(name).setValue(state, math.radians(value_deg), False)
c = model.getCoordinateSet().get(coord)
out = {"version": osim.GetVersionAndDate(), "moment_arm": {}, "length": {}}
for name in muscles:
    m = model.getMuscles().get(name)
    ma, ln = [], []
    for a in angles:
        c.setValue(state, math.radians(float(a)))
        model.realizePosition(state)
        ma.append(m.computeMomentArm(state, c))
        ln.append(m.getLength(state))
    out["moment_arm"][name], out["length"][name] = ma, ln
print("JSON:" + json.dumps(out))
"""


def opensim_moment_arms(osim_path: Path, muscles: list[str], coordinate: str, angles_deg: np.ndarray,
                        *, fixed_deg: dict[str, float] | None = None, timeout: float = 300.0) -> dict:
    """OpenSim's ``Muscle.computeMomentArm`` and ``getLength`` [m] at each angle [deg] of ``coordinate``, the
    coordinates in ``fixed_deg`` [deg] held there and all others at their defaults, run in a child process
    (opensim's bundled casadi clashes with the casadi wheel in one process).

    Returns {"version": str, "command": list, "moment_arm": {muscle: (n,)}, "length": {muscle: (n,)}}.
    Raises ImportError when the child cannot import opensim, RuntimeError for any other child failure.
    """
    cmd = [sys.executable, "-c", _OPENSIM_CHILD, str(osim_path), coordinate, ",".join(muscles),
           ",".join(f"{a:.12g}" for a in np.atleast_1d(angles_deg)), json.dumps(dict(fixed_deg or {}))]
    out = _run_child(cmd, None, timeout)
    return {"version": out["version"], "command": ["python", "-c", "<msk.model.wrapping._OPENSIM_CHILD>", *cmd[3:]],
            "moment_arm": {k: np.array(v) for k, v in out["moment_arm"].items()},
            "length": {k: np.array(v) for k, v in out["length"].items()}}


_OPENSIM_LENGTHS_CHILD = r"""
import json, math, sys
import opensim as osim
request = json.load(sys.stdin)
osim.Logger.setLevelString("error")
model = osim.Model(request["path"])
state = model.initSystem()
coords, muscles = model.getCoordinateSet(), [model.getMuscles().get(n) for n in request["muscles"]]
rows = []
for pose in request["poses"]:
    for name, value_deg in pose.items():
        coords.get(name).setValue(state, math.radians(value_deg), False)
    model.realizePosition(state)
    rows.append([m.getLength(state) for m in muscles])
print("JSON:" + json.dumps({"version": osim.GetVersionAndDate(), "length": rows}))
"""


def opensim_lengths(osim_path: Path, muscles: list[str], poses_deg: list[dict[str, float]], *,
                    timeout: float = 600.0) -> tuple[np.ndarray, str]:
    """OpenSim musculotendon lengths [m], shape (n_poses, n_muscles), at poses given as {coordinate: deg} (unnamed
    coordinates keep the previous pose's value, then their defaults), in a child process; returns (lengths, version).
    """
    request = json.dumps({"path": str(osim_path), "muscles": list(muscles), "poses": list(poses_deg)})
    out = _run_child([sys.executable, "-c", _OPENSIM_LENGTHS_CHILD], request, timeout)
    return np.array(out["length"], dtype=float).reshape(len(poses_deg), len(muscles)), out["version"]
