"""Muscle paths and markers of an imported MJCF against OpenSim's own, on a grid of poses.

Grid: for each independent coordinate c, ``n_values`` values evenly over its range (2.5 % inside its ends) with
every other coordinate at 0 (clipped into its range), coupled OpenSim coordinates (e.g. ``knee_angle_r_beta``) on
their coupler functions, the pelvis at the origin. On each pose: the path length of every muscle and, for every
muscle crossing c (path sites both inside and outside the subtree of c's joint body), its moment arm about c:
MuJoCo's ``-G^T dL/dq`` (through the couplings), OpenSim's ``Muscle.computeMomentArm`` (run in a child interpreter:
:mod:`._opensim_child`), and every marker's position.
"""

from __future__ import annotations

import importlib.util
import json
import os
import subprocess
import sys
from pathlib import Path

import mujoco
import numpy as np

from .bodies_joints import read_skeleton
from .convert import GRID_INSET
from .osim_xml import parse_osim
from .report import MuscleCoordinateError, PathComparison

__all__ = ["opensim_available", "pose_grid", "compare_paths"]


def opensim_available() -> bool:
    return importlib.util.find_spec("opensim") is not None


def pose_grid(osim_path, coordinates: tuple[str, ...], n_values: int = 5):
    """[(varied coordinate, {OpenSim coordinate: value})]: the grid of the module docstring."""
    sk = read_skeleton(parse_osim(osim_path))
    base = {n: float(np.clip(0.0, *c.range)) for n, c in sk.coordinates.items() if c.coupled_to is None}
    base.update({n: 0.0 for n in sk.ground_coordinates})
    poses = []
    for c in coordinates:
        lo, hi = sk.coordinates[c].range
        for v in np.linspace(lo + GRID_INSET * (hi - lo), hi - GRID_INSET * (hi - lo), n_values):
            pose = dict(base)
            pose[c] = float(v)
            for n, info in sk.coordinates.items():
                if info.coupled_to is not None:
                    pose[n] = float(info.coupler(pose[info.coupled_to]))
            poses.append((c, pose))
    return poses


def _crossing(model: mujoco.MjModel, mm) -> dict:
    parent = model.body_parentid

    def under(b, root):
        while b > 0 and b != root:
            b = parent[b]
        return b == root

    out = {}
    for c in mm.coordinate_names:
        jb = int(model.jnt_bodyid[mm.joint_id(c)])
        names = []
        for i, name in enumerate(mm.muscle_names):
            t = model.actuator_trnid[i, 0]
            inside = {under(int(model.site_bodyid[model.wrap_objid[w]]), jb)
                      for w in range(model.tendon_adr[t], model.tendon_adr[t] + model.tendon_num[t])
                      if model.wrap_type[w] == mujoco.mjtWrap.mjWRAP_SITE}
            if inside == {True, False}:
                names.append(name)
        if names:
            out[c] = names
    return out


def _run_child(job: dict) -> dict:
    child = Path(__file__).with_name("_opensim_child.py")
    env = {k: v for k, v in os.environ.items() if k != "PYTHONPATH"}
    done = subprocess.run([sys.executable, str(child)], input=json.dumps(job), capture_output=True, text=True,
                          timeout=1200, env=env)
    if done.returncode != 0:
        raise RuntimeError(f"OpenSim child failed:\n{done.stderr[-3000:]}")
    return json.loads(done.stdout)


def compare_paths(osim_path, xml: str, *, n_values: int = 5) -> PathComparison:
    """:class:`PathComparison` of MJCF ``xml`` (imported from ``osim_path``) against OpenSim on the pose grid."""
    from ..model import model_from_xml
    from ..model.muscle_paths import muscle_lengths_jacobian
    from ..motion import WORLD_FROM_OPENSIM

    mm = model_from_xml(xml)
    m = mm.model
    crossing = _crossing(m, mm)
    grid = pose_grid(osim_path, tuple(crossing), n_values)
    job = {"osim": str(Path(osim_path).resolve()), "muscles": list(mm.muscle_names),
           "poses": [p for _, p in grid], "crossing": [{c: crossing[c]} for c, _ in grid]}
    ref = _run_child(job)
    d = mujoco.MjData(m)
    from scipy.spatial.transform import Rotation

    x, y, z, w = Rotation.from_matrix(WORLD_FROM_OPENSIM).as_quat()
    root = np.array([0, 0, 0, w, x, y, z], dtype=float)
    arm_err, len_err, arm_max = {}, {}, {}
    marker_err = 0.0
    msites = [mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_SITE, n) for n in ref.get("marker_names", [])]
    for k, (c, pose) in enumerate(grid):
        coords = np.array([pose.get(n, 0.0) for n in mm.coordinate_names])
        d.qpos[:] = mm.full_qpos(root[None], coords[None])[0]
        d.qvel[:] = 0
        for stage in (mujoco.mj_kinematics, mujoco.mj_comPos, mujoco.mj_tendon, mujoco.mj_transmission):
            stage(m, d)
        g = mm.coupling_matrix(coords[None])[0]
        arms = -(g.T @ muscle_lengths_jacobian(m, d).T)[6:]          # (n_coord, n_muscle)
        lengths = np.array(d.actuator_length)
        ref_len = np.array(ref["lengths"][k])
        ci = mm.coordinate_index(c)
        for name, r_os in zip(crossing[c], ref["arms"][k][c], strict=True):
            i = mm.muscle_id(name)
            key = (name, c)
            arm_err[key] = max(arm_err.get(key, 0.0), abs(arms[ci, i] - r_os))
            len_err[key] = max(len_err.get(key, 0.0), abs(lengths[i] - ref_len[i]))
            arm_max[key] = max(arm_max.get(key, 0.0), abs(r_os))
        for s, p in zip(msites, ref["markers"][k], strict=True):
            if s >= 0:
                marker_err = max(marker_err, float(np.linalg.norm(d.site_xpos[s] - WORLD_FROM_OPENSIM @ p)))
    errors = tuple(MuscleCoordinateError(mu, c, arm_err[(mu, c)], len_err[(mu, c)], arm_max[(mu, c)])
                   for (mu, c) in arm_err)
    return PathComparison(n_values, errors, marker_err)
