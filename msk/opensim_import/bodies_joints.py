"""OpenSim bodies, frames and joints as a MuJoCo body tree (frames kept: every MuJoCo body frame is its OpenSim
body frame, so OpenSim kinematics files and path points apply unchanged).

A joint between parent frame F (on body P, ``P_from_F``) and child frame M (on body B, ``B_from_M``) is OpenSim's
``P_from_B(q) = P_from_F @ F_from_M(q) @ M_from_B`` with, for a CustomJoint's SpatialTransform,
``F_from_M = Trans(sum_i t_i(q) u_i) @ R(a1, r1(q)) @ R(a2, r2(q)) @ R(a3, r3(q))``: translations along axes fixed
in F, then body-fixed rotations (PinJoint: rotation about z; UniversalJoint: x then y; GimbalJoint: x, y, z;
SliderJoint: translation along x). In MuJoCo the body rests at ``P_from_F @ Trans(constant translations) @
M'_from_B`` and carries slide joints (axes ``B_from_M' u_i``) then hinge joints (axes ``B_from_M' C_k a_k``,
anchored at M's origin), where constant rotations C are moved behind the coordinate-driven ones
(``R(a, q) C = C R(C^T a, q)``, applied the other way round) and folded into ``M'_from_B = C @ M_from_B``.

A transform axis driven by a coordinate through the identity (LinearFunction 1, 0) is that coordinate's joint.
Any other function (SimmSpline, PolynomialFunction, non-unit LinearFunction, MultiplierFunction), or a coordinate
that a CoordinateCouplerConstraint makes a function of another, gives a *dependent* joint tied to its independent
coordinate by a MuJoCo joint equality: a quartic polynomial fitted by least squares over the coordinate's range
(:class:`DependentJoint` keeps the maximum fit error). The 6-dof ground joint becomes the free joint ``root`` of a
massless body ``Full Body`` (the pipeline's root body; frame = the pelvis frame) holding the pelvis welded at
identity; the pelvis coordinates are not model coordinates (the pipeline carries the pelvis pose).
"""

from __future__ import annotations

import xml.etree.ElementTree as ET
from dataclasses import dataclass, field, replace

import numpy as np
from scipy.spatial.transform import Rotation

from .osim_xml import OsimDocument, OsimFunction, bool_of, float_of, read_function, text_of, vec

__all__ = ["Transform", "BodySpec", "JointSpec", "DependentJoint", "CoordinateInfo", "Skeleton", "read_skeleton",
           "SUPPORTED_JOINTS", "FIT_POINTS", "fit_quartic"]

SUPPORTED_JOINTS = ("CustomJoint", "PinJoint", "WeldJoint", "UniversalJoint", "GimbalJoint", "SliderJoint")
#: samples over a coordinate's range for the quartic fits and their reported error
FIT_POINTS = 401
#: [kg] mass given to a massless moving body (MuJoCo needs mass on every body with a joint); reported
TINY_MASS = 1e-6
ROOT_NAME, ROOT_BODY = "root", "Full Body"


@dataclass(frozen=True)
class Transform:
    """Rigid transform ``a_from_b``: rotation (3, 3), translation (3,) [m]."""

    rot: np.ndarray
    pos: np.ndarray

    @staticmethod
    def identity() -> Transform:
        return Transform(np.eye(3), np.zeros(3))

    @staticmethod
    def from_osim(translation, orientation) -> Transform:
        """OpenSim offset: translation [m] and frame-fixed (body) x-y-z rotation angles [rad]."""
        return Transform(Rotation.from_euler("XYZ", orientation).as_matrix(), np.asarray(translation, float))

    def __matmul__(self, other: Transform) -> Transform:
        return Transform(self.rot @ other.rot, self.rot @ other.pos + self.pos)

    def inv(self) -> Transform:
        return Transform(self.rot.T, -self.rot.T @ self.pos)

    def apply(self, p) -> np.ndarray:
        return self.rot @ np.asarray(p, float) + self.pos


@dataclass(frozen=True)
class CoordinateInfo:
    """An OpenSim coordinate. independent: None, or (independent coordinate, function) from a coupler constraint."""

    name: str
    joint: str
    default: float
    range: tuple[float, float]
    clamped: bool
    locked: bool
    rotational: bool = True
    coupled_to: str | None = None
    coupler: OsimFunction | None = None


@dataclass
class JointSpec:
    """One MuJoCo hinge/slide. coordinate: the OpenSim coordinate it is (independent joints) or follows."""

    name: str
    kind: str                     # "hinge" | "slide"
    axis: np.ndarray              # in the body frame
    pos: np.ndarray               # anchor in the body frame [m]
    coordinate: str
    range: tuple[float, float] | None = None
    limited: bool = False


@dataclass(frozen=True)
class DependentJoint:
    """A dependent joint's coupling: value = sum_k coef[k] * x**k of independent coordinate ``independent``.

    max_fit_error: largest |quartic - OpenSim function| over the independent coordinate's range [rad or m].
    source: the OpenSim element it came from.
    """

    joint: str
    independent: str
    coef: tuple[float, ...]
    max_fit_error: float
    unit: str
    source: str


@dataclass
class BodySpec:
    name: str
    parent: str | None
    pose: Transform                # parent_from_body at rest (world_from_body for the root)
    mass: float
    com: np.ndarray
    inertia: np.ndarray            # OpenSim order xx yy zz xy xz yz, about the COM, body frame
    joints: list = field(default_factory=list)
    free: bool = False
    sites: list = field(default_factory=list)   # (name, pos, size, group)
    geoms: list = field(default_factory=list)   # dicts of MJCF attributes
    children: list = field(default_factory=list)


@dataclass
class Skeleton:
    bodies: dict                      # name -> BodySpec (insertion order = tree order from the root)
    coordinates: dict                 # name -> CoordinateInfo
    dependents: list                  # DependentJoint
    frames: dict                      # osim frame path -> (body, body_from_frame)
    notes: list                       # human-readable approximations / notes
    ground_joint: str
    pelvis: str
    ground_coordinates: tuple = ()


def fit_quartic(fn, lo: float, hi: float) -> tuple[np.ndarray, float]:
    """Least-squares quartic (coefficients of x^0..x^4) of ``fn`` on [lo, hi] and its max error on the samples."""
    x = np.linspace(lo, hi, FIT_POINTS)
    y = np.asarray(fn(x), dtype=float)
    if np.ptp(y) == 0.0:
        return np.array([y[0], 0, 0, 0, 0], dtype=float), 0.0
    c = np.polynomial.polynomial.polyfit(x, y, 4)
    err = float(np.max(np.abs(np.polynomial.polynomial.polyval(x, c) - y)))
    return np.asarray(c, dtype=float), err


def _rot(axis, angle) -> np.ndarray:
    a = np.asarray(axis, float)
    return Rotation.from_rotvec(a / np.linalg.norm(a) * angle).as_matrix()


def _frame_body(path: str) -> str | None:
    parts = [p for p in path.split("/") if p and p not in ("..", ".")]
    if parts and parts[-1] == "ground":
        return "ground"
    if "bodyset" in parts:
        i = parts.index("bodyset")
        if i + 1 < len(parts) and i + 2 == len(parts):
            return parts[i + 1]
    return None


class _Frames:
    """Resolves OpenSim frame paths to (body, body_from_frame)."""

    def __init__(self, doc: OsimDocument, body_names):
        self.doc, self.bodies = doc, set(body_names)
        self.offsets = {}   # absolute path -> element
        for joint in _joint_elements(doc):
            frames = joint.find("frames")
            for f in (frames if frames is not None else []):
                self.offsets[f"/jointset/{joint.get('name')}/{f.get('name')}"] = f
        for body in doc.model.iter("Body"):
            comps = body.find("components")
            for f in (comps if comps is not None else []):
                if f.tag == "PhysicalOffsetFrame":
                    self.offsets[f"/bodyset/{body.get('name')}/{f.get('name')}"] = f

    def resolve(self, path: str, context: str, el: ET.Element, depth: int = 0) -> tuple[str, Transform]:
        if depth > 20:
            raise self.doc.error(f"frame {path!r}: offset frames nest more than 20 deep (a cycle?)", el)
        body = _frame_body(path)
        if body is not None:
            if body != "ground" and body not in self.bodies:
                raise self.doc.error(f"frame {path!r} names body {body!r}, which the model does not have "
                                     f"(bodies: {', '.join(sorted(self.bodies))})", el)
            return body, Transform.identity()
        key = path if path.startswith("/") else f"{context}/{path}"
        parts = []
        for p in key.split("/"):
            if p == "..":
                parts = parts[:-1]
            elif p and p != ".":
                parts.append(p)
        key = "/" + "/".join(parts)
        f = self.offsets.get(key)
        if f is None:
            raise self.doc.error(f"frame {path!r} is neither a body, the ground nor an offset frame of the model",
                                 el)
        parent = text_of(f, "socket_parent") or text_of(f, "socket_parent_frame")
        if not parent:
            raise self.doc.error("offset frame without <socket_parent>", f)
        owner = key.rsplit("/", 1)[0]
        body, b_from_parent = self.resolve(parent, owner, f, depth + 1)
        off = Transform.from_osim(vec(self.doc, f, "translation", default=(0, 0, 0)),
                                  vec(self.doc, f, "orientation", default=(0, 0, 0)))
        return body, b_from_parent @ off


def _joint_elements(doc: OsimDocument) -> list[ET.Element]:
    objects = doc.model.find("JointSet").find("objects")
    return [] if objects is None else [j for j in objects if isinstance(j.tag, str)]


def _coordinates(doc: OsimDocument, joint: ET.Element) -> list[ET.Element]:
    holder = joint.find("coordinates")
    return [] if holder is None else [c for c in holder if c.tag == "Coordinate"]


def _transform_axes(doc: OsimDocument, joint: ET.Element, coords: list[str]):
    """[(kind 'rotation'|'translation', axis, coordinate or None, OsimFunction, element)] in OpenSim order."""
    t = joint.tag
    if t == "WeldJoint":
        return []
    need = {"PinJoint": 1, "SliderJoint": 1, "UniversalJoint": 2, "GimbalJoint": 3}.get(t)
    ident = OsimFunction("identity", lambda q: q)
    if need is not None:
        if len(coords) != need:
            raise doc.error(f"a {t} needs {need} coordinate(s), got {len(coords)}", joint)
        if t == "SliderJoint":
            return [("translation", np.array([1.0, 0, 0]), coords[0], ident, joint)]
        axes = {"PinJoint": [(0, 0, 1)], "UniversalJoint": [(1, 0, 0), (0, 1, 0)],
                "GimbalJoint": [(1, 0, 0), (0, 1, 0), (0, 0, 1)]}[t]
        return [("rotation", np.array(a, float), c, ident, joint) for a, c in zip(axes, coords, strict=True)]
    st = joint.find("SpatialTransform")
    if st is None:
        raise doc.error("a CustomJoint needs a <SpatialTransform>", joint)
    out = []
    for ta in st.findall("TransformAxis"):
        name = ta.get("name", "")
        kind = "rotation" if name.startswith("rotation") else "translation"
        cnames = (text_of(ta, "coordinates") or "").split()
        if len(cnames) > 1:
            raise doc.error(f"transform axis driven by {len(cnames)} coordinates {cnames}: only functions of one "
                            "coordinate are supported", ta)
        fel = [c for c in ta if c.tag not in ("coordinates", "axis")]
        if not fel:
            if cnames:
                raise doc.error("transform axis with a coordinate but no function", ta)
            continue
        fn = read_function(doc, fel[0])
        axis = vec(doc, ta, "axis")
        if np.linalg.norm(axis) == 0.0:
            raise doc.error("transform axis of zero length", ta)
        c = cnames[0] if cnames else None
        if c is not None and c not in coords:
            raise doc.error(f"transform axis names coordinate {c!r}, not one of its joint's {coords}", ta)
        if c is None and fn.kind != "constant":
            raise doc.error("transform axis without a coordinate must have a constant function", ta)
        out.append((kind, axis / np.linalg.norm(axis), c, fn, ta))
    return out


def _dep_name(coord: str, axis_name: str, taken: set) -> str:
    if coord.endswith(("_r", "_l")):
        name = f"{coord[:-2]}_{axis_name}_{coord[-1]}"
    else:
        name = f"{coord}_{axis_name}"
    base, k = name, 2
    while name in taken:
        name, k = f"{base}_{k}", k + 1
    return name


def _couplers(doc: OsimDocument) -> dict:
    out = {}
    cs = doc.model.find("ConstraintSet")
    for el in (cs.iter("CoordinateCouplerConstraint") if cs is not None else []):
        if not bool_of(el, "isEnforced", True) and text_of(el, "isEnforced") is not None:
            continue
        ind = (text_of(el, "independent_coordinate_names") or "").split()
        dep = (text_of(el, "dependent_coordinate_name") or "").strip()
        fel = el.find("coupled_coordinates_function")
        if len(ind) != 1 or not dep or fel is None or not len(fel):
            raise doc.error("only CoordinateCouplerConstraints with one independent coordinate and a function are "
                            "supported", el)
        scale = float_of(doc, el, "scale_factor", 1.0)
        f = read_function(doc, fel[0])
        out[dep] = (ind[0], OsimFunction(f.kind if scale == 1 else "linear", lambda q, f=f, s=scale: s * f(q)), el)
    return out


def read_skeleton(doc: OsimDocument) -> Skeleton:
    """Bodies, frames, coordinates and joints of ``doc`` as a MuJoCo body tree (see the module docstring)."""
    model = doc.model
    bodyset = model.find("BodySet")
    body_els = {b.get("name"): b for b in (bodyset.iter("Body") if bodyset is not None else [])}
    if not body_els:
        raise doc.error("the model has no bodies", model)
    frames = _Frames(doc, body_els)
    notes: list[str] = []
    couplers = _couplers(doc)
    cset = model.find("ConstraintSet")
    cobjs = cset.find("objects") if cset is not None else None
    for c in (cobjs if cobjs is not None else []):
        if isinstance(c.tag, str) and c.tag != "CoordinateCouplerConstraint":
            notes.append(f"constraint {doc.where(c)} (<{c.tag}>) not converted: only CoordinateCouplerConstraints "
                         "are")
    joints = _joint_elements(doc)
    coords: dict[str, CoordinateInfo] = {}
    parent_of: dict[str, tuple] = {}
    for j in joints:
        jname = j.get("name", "")
        if j.tag not in SUPPORTED_JOINTS:
            raise doc.error(f"unsupported joint type <{j.tag}>; supported: {', '.join(SUPPORTED_JOINTS)}", j)
        pf, cf = text_of(j, "socket_parent_frame"), text_of(j, "socket_child_frame")
        if not pf or not cf:
            raise doc.error("joint without <socket_parent_frame> / <socket_child_frame>", j)
        pbody, p_from_f = frames.resolve(pf, f"/jointset/{jname}", j)
        cbody, b_from_m = frames.resolve(cf, f"/jointset/{jname}", j)
        if cbody == "ground":
            raise doc.error("the ground is the child of this joint; reverse it", j)
        if cbody in parent_of:
            raise doc.error(f"body {cbody!r} is the child of two joints ({parent_of[cbody][0].get('name')!r} and "
                            f"{jname!r}): closed kinematic loops are not supported", j)
        for c in _coordinates(doc, j):
            cname = c.get("name")
            rng = vec(doc, c, "range", 2, default=(-np.pi, np.pi))
            coords[cname] = CoordinateInfo(cname, jname, float_of(doc, c, "default_value", 0.0),
                                           (float(rng[0]), float(rng[1])), bool_of(c, "clamped"),
                                           bool_of(c, "locked"))
        parent_of[cbody] = (j, pbody, p_from_f, b_from_m)
    for dep, (ind, fn, el) in couplers.items():
        if dep not in coords or ind not in coords:
            raise doc.error(f"coupler names coordinate(s) the model lacks: {dep!r} / {ind!r}", el)
        c = coords[dep]
        coords[dep] = replace(c, coupled_to=ind, coupler=fn)
    ground_children = [b for b, v in parent_of.items() if v[1] == "ground"]
    orphans = [b for b in body_els if b not in parent_of]
    if orphans:
        raise doc.error(f"bodies without a joint: {orphans}", bodyset)
    if len(ground_children) != 1:
        raise doc.error(f"exactly one body must hang from the ground (found {ground_children})", model)
    pelvis = ground_children[0]
    gj = parent_of[pelvis][0]
    gcoords = [c.get("name") for c in _coordinates(doc, gj)]
    if gj.tag not in ("CustomJoint",) or len(gcoords) != 6:
        raise doc.error(f"the ground joint must be a 6-coordinate CustomJoint (it becomes the free joint "
                        f"'{ROOT_NAME}'), got <{gj.tag}> with {len(gcoords)} coordinate(s)", gj)
    pg, pb = parent_of[pelvis][2], parent_of[pelvis][3]
    if not (np.allclose(pg.rot, np.eye(3)) and np.allclose(pg.pos, 0) and np.allclose(pb.rot, np.eye(3))
            and np.allclose(pb.pos, 0)):
        notes.append(f"ground joint {gj.get('name')!r} has offset frames; motion files are read assuming none")

    def inertial(name):
        el = body_els[name]
        mass = float_of(doc, el, "mass", 0.0)
        com = vec(doc, el, "mass_center", default=(0, 0, 0))
        inertia = vec(doc, el, "inertia", 6, default=(0, 0, 0, 0, 0, 0))
        return mass, com, inertia

    bodies: dict[str, BodySpec] = {}
    dependents: list[DependentJoint] = []
    taken: set[str] = set(coords) | {ROOT_NAME}
    from ..motion import WORLD_FROM_OPENSIM

    defaults = {c: coords[c].default for c in gcoords}
    tx = [defaults.get(n, 0.0) for n in gcoords if n.endswith(("_tx", "_ty", "_tz"))]
    root_pos = WORLD_FROM_OPENSIM @ (np.array(tx) if len(tx) == 3 else np.zeros(3))
    bodies[ROOT_BODY] = BodySpec(ROOT_BODY, None, Transform(np.array(WORLD_FROM_OPENSIM, float), root_pos), 0.0,
                                 np.zeros(3), np.zeros(6), free=True)
    m, com, inertia = inertial(pelvis)
    bodies[pelvis] = BodySpec(pelvis, ROOT_BODY, Transform.identity(), m, com, inertia)
    for c in gcoords:
        del coords[c]
    taken -= set(gcoords)

    children: dict[str, list[str]] = {}
    for b, v in parent_of.items():
        children.setdefault(v[1], []).append(b)
    order, stack = [], list(reversed(children.get(pelvis, [])))
    while stack:
        b = stack.pop()
        order.append(b)
        stack.extend(reversed(children.get(b, [])))
    for b in order:
        j, pbody, p_from_f, b_from_m = parent_of[b]
        jname = j.get("name")
        cnames = [c.get("name") for c in _coordinates(doc, j)]
        axes = _transform_axes(doc, j, cnames)
        const_t = np.zeros(3)
        c_acc = np.eye(3)
        claimed = set()
        moving = []  # (kind, axis in F (slides) / in M' before C (hinges), coord, fn, element)
        for kind, axis, cname, fn, el in axes:
            if fn.kind == "constant":
                if fn.constant == 0.0:
                    continue
                if kind == "translation":
                    const_t += axis * fn.constant
                else:
                    c_acc = c_acc @ _rot(axis, fn.constant)
                continue
            info = coords[cname]
            if (fn.linear is not None and abs(fn.linear[0]) == 1.0 and info.coupled_to is None
                    and cname not in claimed):
                # +-q + b: the coordinate's own joint (axis flipped for -1), the constant b as a fixed offset
                slope, offset = fn.linear
                if offset != 0.0:
                    if kind == "translation":
                        const_t += axis * offset
                    else:
                        c_acc = c_acc @ _rot(axis, offset)
                claimed.add(cname)
                fn = OsimFunction("identity", lambda q: q)
                axis = slope * axis
            moving.append((kind, axis if kind == "translation" else c_acc @ axis, cname, fn, el))
        m_prime_from_b = Transform(c_acc, np.zeros(3)) @ b_from_m.inv()
        b_from_mp = m_prime_from_b.inv()
        pose = p_from_f @ Transform(np.eye(3), const_t) @ m_prime_from_b
        m, com, inertia = inertial(b)
        spec = BodySpec(b, pbody, pose, m, com, inertia)
        slides = [x for x in moving if x[0] == "translation"]
        hinges = [x for x in moving if x[0] == "rotation"]
        used = set()
        for kind, axis, cname, fn, el in slides + hinges:
            info = coords[cname]
            if kind == "translation":
                coords[cname] = replace(info, rotational=False)
                info = coords[cname]
            jkind = "slide" if kind == "translation" else "hinge"
            ax_b = b_from_mp.rot @ axis
            anchor = b_from_mp.pos if jkind == "hinge" else np.zeros(3)
            if fn.kind == "identity" and info.coupled_to is None and cname not in used:
                used.add(cname)
                spec.joints.append(JointSpec(cname, jkind, ax_b, anchor, cname, info.range, info.clamped))
                continue
            # dependent joint: fn of the coordinate, itself perhaps a function of an independent one
            if info.coupled_to is not None:
                ind = info.coupled_to
                def composed(q, f=fn, g=info.coupler):
                    return f(g(q))
            else:
                ind, composed = cname, fn
            lo, hi = coords[ind].range
            coef, err = fit_quartic(composed, lo, hi)
            dname = _dep_name(cname, el.get("name", kind), taken)
            taken.add(dname)
            spec.joints.append(JointSpec(dname, jkind, ax_b, anchor, ind))
            dependents.append(DependentJoint(dname, ind, tuple(float(v) for v in coef), err,
                                             "m" if jkind == "slide" else "rad", doc.where(el)))
        n_slides = sum(j.kind == "slide" for j in spec.joints)
        if len(spec.joints) >= 6 and n_slides:
            # MuJoCo allows 6 dofs a body and the analysis model adds a reaction slide: the translations go on a
            # tiny-mass body between parent and child (same rest frame), the rotations stay on the child
            mid = BodySpec(f"{b}_translation", pbody, pose, TINY_MASS, np.zeros(3), np.array([1e-9] * 3 + [0] * 3))
            mid.joints, spec.joints = spec.joints[:n_slides], spec.joints[n_slides:]
            mid.children.append(b)
            spec.parent, spec.pose = mid.name, Transform.identity()
            bodies[mid.name] = mid
            bodies[pbody].children.append(mid.name)
            notes.append(f"joint {jname!r} has {len(mid.joints) + len(spec.joints)} dofs: its translations are on "
                         f"the tiny-mass body {mid.name!r} ({TINY_MASS:g} kg) so the analysis model's reaction "
                         "slide fits on the child (MuJoCo allows 6 dofs a body)")
        if spec.joints and spec.mass <= 0.0:
            spec.mass = TINY_MASS
            notes.append(f"body {b!r} is massless but moves: given {TINY_MASS:g} kg (MuJoCo needs mass there)")
        bodies[b] = spec
        if spec.parent == pbody:
            bodies[pbody].children.append(b)
    bodies[ROOT_BODY].children.append(pelvis)
    for name, info in coords.items():
        if info.locked:
            notes.append(f"coordinate {name!r} is locked in OpenSim; it is a free joint coordinate here "
                         "(the motion file sets it)")
    flat_frames = {}
    for key in frames.offsets:
        try:
            flat_frames[key] = frames.resolve(key, "", doc.model)
        except Exception:  # noqa: BLE001 - unused offset frames that do not resolve are simply not offered
            pass
    return Skeleton(bodies, coords, dependents, flat_frames, notes, gj.get("name"), pelvis, tuple(gcoords))
