"""Restore hip wrapping MyoLeg lost in conversion (glmax1 and glmax2 of Rajagopal 2016; psoas: see the file).

Definitions are read from ``models/hip_wraps.xml`` (values transcribed from Rajagopal2016.osim, see the file):
``<cylinder>`` adds a cylinder geom to the pelvis (no contact, no mass: the pelvis inertia is explicit);
``<route>`` inserts a wrap geom (new or MyoLeg's own) in the muscle's spatial tendon between the last pelvis
site and the first femur site. OpenSim's quadrant becomes a side site two radii out along that axis of the
geom frame ("all": no side site).
MuJoCo wraps a cylinder only when the straight segment would cross it and treats it as infinitely long; the
muscle length ranges are left as MyoLeg defines them (they set the optimal fibre and tendon slack lengths).

MjSpec cannot insert into an existing tendon path, so the tendon is rebuilt: its element sequence is read from a
compiled copy, the old tendon deleted and a new one with the same name and properties added.
"""

from __future__ import annotations

import warnings
import xml.etree.ElementTree as ET
from pathlib import Path

import mujoco
import numpy as np
from scipy.spatial.transform import Rotation

from .errors import MskError

__all__ = ["WRAPS_FILE", "add_wrap_surfaces"]

#: The project's wrap-surface definitions (repository ``models/`` folder).
WRAPS_FILE = Path(__file__).resolve().parents[1] / "models" / "hip_wraps.xml"
_TENDON_ATTRS = ("range", "limited", "springlength", "stiffness", "damping", "width", "rgba", "group", "margin",
                 "frictionloss", "armature", "solref_limit", "solimp_limit", "actfrclimited", "actfrcrange")


def _floats(el: ET.Element, key: str, n: int, path: Path) -> np.ndarray:
    try:
        v = np.array([float(x) for x in el.get(key, "").split()])
    except ValueError:
        v = np.zeros(0)
    if v.size != n or not np.isfinite(v).all():
        raise MskError(f"{path}: cylinder {el.get('name')!r}: attribute {key!r} needs {n} finite numbers")
    return v


def _compile(spec: mujoco.MjSpec) -> mujoco.MjModel:
    with warnings.catch_warnings():
        warnings.filterwarnings("ignore", message="Attaching a spec with an empty prefix")
        return spec.compile()


def _tendon_elements(m: mujoco.MjModel, t: int) -> list[tuple[str, str, str, int]]:
    """(kind, name, sidesite, body id) for each element of tendon ``t`` in the compiled model."""
    out = []
    for w in range(m.tendon_adr[t], m.tendon_adr[t] + m.tendon_num[t]):
        kind, obj = int(m.wrap_type[w]), int(m.wrap_objid[w])
        if kind == mujoco.mjtWrap.mjWRAP_SITE:
            out.append(("site", m.site(obj).name, "", int(m.site_bodyid[obj])))
        elif kind in (mujoco.mjtWrap.mjWRAP_SPHERE, mujoco.mjtWrap.mjWRAP_CYLINDER):
            side = int(m.wrap_prm[w])
            out.append(("geom", m.geom(obj).name, m.site(side).name if side >= 0 else "", int(m.geom_bodyid[obj])))
        else:
            raise MskError(f"tendon {m.tendon(t).name!r}: wrap type {kind} is not supported when rebuilding")
    return out


def add_wrap_surfaces(spec: mujoco.MjSpec, path: str | Path = WRAPS_FILE) -> tuple[str, ...]:
    """Add the cylinders of ``path`` to ``spec`` and route their muscles over them; returns the muscle names."""
    path = Path(path)
    root = ET.parse(path).getroot()
    body_name = root.get("body", "pelvis")
    body = spec.body(body_name)
    if body is None:
        raise MskError(f"{path}: body {body_name!r} is not in the model")
    generic = _compile(spec)
    pelvis_id = mujoco.mj_name2id(generic, mujoco.mjtObj.mjOBJ_BODY, body_name)
    for cyl in root.findall("cylinder"):
        name = cyl.get("name")
        rot = Rotation.from_euler("XYZ", _floats(cyl, "xyz_body_rotation", 3, path))
        radius, length = _floats(cyl, "radius", 1, path)[0], _floats(cyl, "length", 1, path)[0]
        body.add_geom(name=name, type=mujoco.mjtGeom.mjGEOM_CYLINDER, size=[radius, length / 2, 0],
                      pos=_floats(cyl, "translation", 3, path), quat=rot.as_quat(scalar_first=True), contype=0,
                      conaffinity=0, group=5, mass=0.0, rgba=[0.0, 1.0, 1.0, 0.3])
    routed: dict[str, list[tuple[str, str]]] = {}
    for route in root.findall("route"):
        muscle, gname, quadrant = route.get("muscle"), route.get("geom"), route.get("quadrant", "all")
        geom = spec.geom(gname)
        if geom is None:
            raise MskError(f"{path}: route of {muscle!r}: geom {gname!r} is neither in the model nor in the file")
        side = ""
        if quadrant != "all":
            if len(quadrant) != 2 or quadrant[0] not in "+-" or quadrant[1] not in "xyz":
                raise MskError(f"{path}: route of {muscle!r}: quadrant {quadrant!r} is not all, +x, -x, +y, -y, ...")
            local = np.zeros(3)
            local["xyz".index(quadrant[1])] = (1.0 if quadrant[0] == "+" else -1.0) * 2.0 * float(geom.size[0])
            side = f"{gname}_side_{muscle}"
            q = np.array(geom.quat, dtype=float)
            pos = np.array(geom.pos, dtype=float) + Rotation.from_quat(q / np.linalg.norm(q), scalar_first=True
                                                                       ).apply(local)
            body.add_site(name=side, pos=pos, size=[0.002, 0, 0], group=5)
        routed.setdefault(muscle, []).append((gname, side))
    for muscle, cylinders in routed.items():
        a = mujoco.mj_name2id(generic, mujoco.mjtObj.mjOBJ_ACTUATOR, muscle)
        if a < 0 or generic.actuator_trntype[a] != mujoco.mjtTrn.mjTRN_TENDON:
            raise MskError(f"{path}: muscle {muscle!r} is not a tendon actuator of the model")
        t = int(generic.actuator_trnid[a, 0])
        elements = _tendon_elements(generic, t)
        cross = [k for k in range(len(elements) - 1) if elements[k][0] == "site" and elements[k][3] == pelvis_id
                 and elements[k + 1][0] == "site" and elements[k + 1][3] != pelvis_id]
        if len(cross) != 1:
            raise MskError(f"muscle {muscle!r}: expected one site-to-site segment leaving the {body_name}, "
                           f"found {len(cross)}")
        k = cross[0] + 1
        elements[k:k] = [("geom", g, s, pelvis_id) for g, s in cylinders]
        old = spec.tendon(generic.tendon(t).name)
        attrs = {key: getattr(old, key) for key in _TENDON_ATTRS}
        tname = old.name
        spec.delete(old)
        new = spec.add_tendon(name=tname)
        for key, value in attrs.items():
            setattr(new, key, value)
        for kind, name, side, _ in elements:
            if kind == "site":
                new.wrap_site(name)
            else:
                new.wrap_geom(name, side)
    return tuple(routed)
