"""Total-hip implant configuration: one frozen value, the femoral geometry it implies, and the MjSpec edit.

Native femur (MyoLeg's ``femur_r`` mesh, frame = OpenSim's: origin at the hip / head centre, x anterior, y up,
z right; the left femur is its mirror in z), measured by :func:`measure_native_femur` and kept as constants
(a test re-measures them):

* **shaft axis**: the least-squares line through the centroids of 13 cross-sections of the diaphysis
  perpendicular to the femur y axis, from 100 mm to 340 mm below the head centre (the anatomical axis; the bone is
  bowed, so it leans 7.6 deg from the hip-knee line). A section's centroid is the length-weighted mean of its
  outline (the mesh has 456 vertices; no polygon library needed).
* **neck axis**: the line from the head centre through the centroid of the neck section 30 mm from the head
  centre (the section plane perpendicular to the axis, iterated to a fixed point).
* **neck-shaft point** N: the point of the neck axis closest to the shaft axis (the two lines are skew by
  10.5 mm, the neck being anteverted).

This gives a native neck-shaft (CCD) angle of 121.1 deg, femoral offset (head centre to shaft axis) of 47.7 mm,
neck length (head centre to N) of 54.3 mm and femoral anteversion (neck against the condylar axis LFC-MFC, seen
along the shaft) of 16.8 deg. The offset is above the population mean (~41-44 mm) and the CCD angle at the low
end of the usual 120-135 deg: that is MyoLeg's (Rajagopal 2016's) bone, not a measurement error.

The implant's head centre: ``N + (L0 + neck_length + head-size shift) u`` with ``L0`` the native neck length
and ``u`` the native neck axis turned by the CCD change (about N, in the plane of neck and shaft); then the stem
anteversion change turns the whole neck about the shaft axis (a stem rotated in the canal). Head size S/M/L moves
the head along the neck axis by -4/0/+4 mm (12/14 taper heads). The cup centre moves by the cup shift in the
pelvis frame (lateral = away from the midline).

Model edit (:func:`apply_implant`, inside :func:`msk.model.build_model`, **after** scaling: the implant's
millimetres are millimetres of the scaled subject, while the native geometry scales with the bone): the femur
body's origin stays the hip (head) centre, so a head moved by ``d`` in the bone is done by moving every femur
child element (sites, geoms, wrap geoms, inertial frame, child bodies) by ``-d``; sites that *are* the hip
centre (``hip_*``, ``HJC_*``) stay at the origin. The cup shift moves the femur body in the pelvis. Muscle
attachments stay on their bones, masses and inertias are unchanged; the femoral mesh keeps its native head
(drawn where the bone is, the implant head is the ``head_centre_*`` site).
"""

from __future__ import annotations

import dataclasses
import numbers
from dataclasses import dataclass

import numpy as np

from ..errors import MskError

__all__ = ["Implant", "ImplantError", "ImplantGeometry", "HEAD_SIZE_SHIFT_MM", "LINER_MATERIALS", "REACH_LIMIT_MM",
           "NATIVE_FEMUR_R", "NativeFemur", "apply_implant", "implant_with_offset_change", "measure_native_femur",
           "native_femur"]


class ImplantError(MskError, ValueError):
    """An implant configuration is outside what the model can represent; names the parameter and the range."""


#: [mm] head-centre shift along the neck axis of the head sizes of a 12/14 taper (S short, M 0, L long).
HEAD_SIZE_SHIFT_MM = {"S": -4.0, "M": 0.0, "L": 4.0}
#: [mm] largest neck-length change, and largest head-centre displacement from the native head, accepted.
REACH_LIMIT_MM = {"neck_length": 10.0, "head_centre": 15.0}
#: liner materials: (Young's modulus [Pa], Poisson's ratio). UHMWPE is the THA liner DEA paper's
#: (contact.laws.UHMWPE_E); "xlpe" (highly cross-linked PE) is a typical lower modulus (~0.7 GPa), an assumption.
LINER_MATERIALS = {"uhmwpe": (940e6, 0.46), "xlpe": (700e6, 0.46)}
_HIP_CENTRE_SITES = ("hip", "HJC")
_LIMITS = {  # name: (low, high), inclusive
    "neck_shaft_angle_change_deg": (-15.0, 15.0),
    "stem_anteversion_change_deg": (-30.0, 30.0),
    "cup_lateral_mm": (-15.0, 15.0),
    "cup_superior_mm": (-15.0, 15.0),
    "cup_anterior_mm": (-15.0, 15.0),
    "cup_inclination_deg": (0.0, 90.0),
    "cup_anteversion_deg": (0.0, 90.0),
    "liner_thickness_mm": (3.0, 20.0),
    "radial_clearance_mm": (0.0, 1.0),
    "cup_outer_diameter_mm": (36.0, 80.0),
    "taper_arm_mm": (0.0, 20.0),
}


@dataclass(frozen=True)
class NativeFemur:
    """Native femoral landmarks [m] in the right femur frame (unscaled MyoLeg); see the module docstring.

    shaft_point: a point of the shaft axis (the section centroids' mean); shaft_axis: unit, proximal;
    neck_axis: unit, from the neck toward the head centre; neck_length: head centre to N (N = -neck_length *
    neck_axis, on the neck axis);
    condylar_axis: unit, medial to lateral condyle (LFC - MFC).
    """

    shaft_point: tuple[float, float, float]
    shaft_axis: tuple[float, float, float]
    neck_axis: tuple[float, float, float]
    neck_length: float
    condylar_axis: tuple[float, float, float]

    def vectors(self, side: str, length_ratio: float = 1.0) -> dict[str, np.ndarray]:
        """The landmarks as arrays for ``side`` (left: mirrored in z), points scaled by ``length_ratio``."""
        m = np.array([1.0, 1.0, 1.0 if _side(side) == "r" else -1.0])
        return {"shaft_point": np.array(self.shaft_point) * m * length_ratio,
                "shaft_axis": np.array(self.shaft_axis) * m,
                "neck_axis": np.array(self.neck_axis) * m,
                "neck_length": self.neck_length * length_ratio,
                "condylar_axis": np.array(self.condylar_axis) * m}


#: Measured by :func:`measure_native_femur` on myo-sim 0.2.4 (tests/msk/test_implant.py re-measures it).
NATIVE_FEMUR_R = NativeFemur(
    shaft_point=(0.014718722156898848, -0.22, 0.024782661117104768),
    shaft_axis=(-0.08185259378215672, 0.9912121741019784, 0.10391621049269456),
    neck_axis=(0.1977889793139393, 0.6167285392740586, -0.7619221932105903),
    neck_length=0.05430430517883568,
    condylar_axis=(0.0, 0.0, 1.0),
)


def native_femur() -> NativeFemur:
    return NATIVE_FEMUR_R


def _side(side: str) -> str:
    if side not in ("r", "l"):
        raise ImplantError(f"Implant.side must be 'r' or 'l', got {side!r}")
    return side


def _rotate(v: np.ndarray, axis: np.ndarray, angle: float) -> np.ndarray:
    """Rodrigues rotation of ``v`` about the unit ``axis`` by ``angle`` [rad]."""
    return v * np.cos(angle) + np.cross(axis, v) * np.sin(angle) + axis * (axis @ v) * (1.0 - np.cos(angle))


def _unit(v: np.ndarray) -> np.ndarray:
    return v / np.linalg.norm(v)


@dataclass(frozen=True)
class ImplantGeometry:
    """What an implant implies, in the operated femur's body frame *before* the edit (the native bone frame) [m].

    head_centre: new head centre (the native one is the origin); neck_axis: unit, toward the head;
    neck_shaft_point: N; taper_point: the taper's contact centre (``head_centre - taper_arm * neck_axis``);
    femoral_offset: perpendicular distance from the shaft axis to the head centre; leg_length_change: distal
    displacement of the knee relative to the pelvis at the neutral pose (femur axes = pelvis axes), positive =
    longer; acetabular_offset: lateral distance of the cup centre from the pelvis midline; global_offset:
    femoral + acetabular offset; the ``*_change`` values are against the native hip (same subject scale);
    neck_shaft_angle_deg / anteversion_deg: the implant's CCD angle and femoral (stem) anteversion.
    """

    head_centre: np.ndarray
    neck_axis: np.ndarray
    neck_shaft_point: np.ndarray
    taper_point: np.ndarray
    taper_arm: float
    femoral_offset: float
    femoral_offset_change: float
    leg_length_change: float
    acetabular_offset: float
    global_offset: float
    global_offset_change: float
    neck_shaft_angle_deg: float
    anteversion_deg: float

    def as_dict_mm(self) -> dict[str, float]:
        """Scalar results in mm / deg, named with their units (for tables and summary.json)."""
        return {"femoral_offset_mm": 1e3 * self.femoral_offset,
                "femoral_offset_change_mm": 1e3 * self.femoral_offset_change,
                "leg_length_change_mm": 1e3 * self.leg_length_change,
                "global_offset_mm": 1e3 * self.global_offset,
                "global_offset_change_mm": 1e3 * self.global_offset_change,
                "neck_shaft_angle_deg": self.neck_shaft_angle_deg, "stem_anteversion_deg": self.anteversion_deg,
                "taper_arm_mm": 1e3 * self.taper_arm}


@dataclass(frozen=True)
class Implant:
    """A total hip: femoral head and stem, cup and liner, on ``side``. Validated on construction.

    head_radius: [m] femoral head radius (28 mm head -> 0.014; :attr:`head_diameter_mm` gives the diameter).
    cup_inclination_deg, cup_anteversion_deg: radiographic cup angles (Murray 1993) in the pelvis frame, [0, 90].
    side: the operated hip ("r"/"l"); the other hip keeps its native geometry (its sites use the same head and
        cup angles, as before this value existed).
    head_size: "S", "M" or "L": the head centre moves along the neck axis by :data:`HEAD_SIZE_SHIFT_MM`.
    neck_length_mm: change of the stem's neck length along the neck axis, within +-10 mm.
    neck_shaft_angle_change_deg: CCD angle change from the native femur (+ = more valgus), within +-15 deg.
    stem_anteversion_change_deg: femoral anteversion change (+ = head more anterior), within +-30 deg.
    cup_lateral_mm, cup_superior_mm, cup_anterior_mm: cup-centre shift in the pelvis frame (lateral = away from
        the midline), each within +-15 mm.
    liner_thickness_mm, radial_clearance_mm, cup_outer_diameter_mm, liner_material (:data:`LINER_MATERIALS`):
        the liner (:func:`msk.contact_stage.implant_liner_geometry`, :func:`msk.contact_stage.implant_liner_law`).
    taper_arm_mm: distance along the neck axis from an M head's centre to the taper's contact centre (12/14
        taper: the engaged zone's middle, about 6 mm below the head centre; a project assumption); S/L heads
        shorten/lengthen it by 4 mm.
    """

    head_radius: float = 0.014
    cup_inclination_deg: float = 40.0
    cup_anteversion_deg: float = 15.0
    side: str = "r"
    head_size: str = "M"
    neck_length_mm: float = 0.0
    neck_shaft_angle_change_deg: float = 0.0
    stem_anteversion_change_deg: float = 0.0
    cup_lateral_mm: float = 0.0
    cup_superior_mm: float = 0.0
    cup_anterior_mm: float = 0.0
    liner_thickness_mm: float = 9.0
    radial_clearance_mm: float = 0.05
    cup_outer_diameter_mm: float = 52.0
    liner_material: str = "uhmwpe"
    taper_arm_mm: float = 6.0

    def __post_init__(self) -> None:
        _side(self.side)
        if isinstance(self.head_radius, numbers.Real) and not isinstance(self.head_radius, bool):
            object.__setattr__(self, "head_radius", float(self.head_radius))
        if not (isinstance(self.head_radius, numbers.Real) and np.isfinite(self.head_radius)
                and 0.005 < self.head_radius < 0.04):
            raise ImplantError(f"Implant.head_radius {self.head_radius!r} m is outside (0.005, 0.04) m "
                               "(head diameter 10-80 mm)")
        if self.head_size not in HEAD_SIZE_SHIFT_MM:
            raise ImplantError(f"Implant.head_size {self.head_size!r} is not a 12/14 head size; valid: "
                               f"{', '.join(HEAD_SIZE_SHIFT_MM)}")
        if self.liner_material not in LINER_MATERIALS:
            raise ImplantError(f"Implant.liner_material {self.liner_material!r} is unknown; valid: "
                               f"{', '.join(LINER_MATERIALS)}")
        for name, (lo, hi) in {"neck_length_mm": (-REACH_LIMIT_MM["neck_length"], REACH_LIMIT_MM["neck_length"]),
                               **_LIMITS}.items():
            v = getattr(self, name)
            if isinstance(v, bool) or not isinstance(v, numbers.Real) or not (np.isfinite(v) and lo <= v <= hi):
                raise ImplantError(f"Implant.{name} = {v!r} is outside [{lo:g}, {hi:g}]"
                                   + (" (beyond the stem's reach)" if name == "neck_length_mm" else ""))
            object.__setattr__(self, name, float(v))  # numpy scalars and ints: one type, one hash
        reach = 1e3 * float(np.linalg.norm(self.head_shift_in_femur()))
        if reach > REACH_LIMIT_MM["head_centre"]:
            raise ImplantError(f"Implant head centre is {reach:.1f} mm from the native head centre, beyond the "
                               f"bone's reach of {REACH_LIMIT_MM['head_centre']:g} mm (neck length "
                               f"{self.neck_length_mm:g} mm, head {self.head_size}, CCD change "
                               f"{self.neck_shaft_angle_change_deg:g} deg, anteversion change "
                               f"{self.stem_anteversion_change_deg:g} deg)")
        # the liner must fit in the cup (the contact package checks the rest when the liner is built:
        # msk.contact_stage.implant_liner_geometry)
        if self.head_diameter_mm + 2.0 * self.liner_thickness_mm > self.cup_outer_diameter_mm + 1e-9:
            raise ImplantError(f"Implant liner: head radius {self.head_diameter_mm / 2:g} mm + liner thickness "
                               f"{self.liner_thickness_mm:g} mm exceeds the cup outer radius "
                               f"{self.cup_outer_diameter_mm / 2:g} mm")

    # ------------------------------------------------------------------ derived values
    @property
    def head_diameter_mm(self) -> float:
        return 2e3 * self.head_radius

    def replace(self, **changes) -> Implant:
        """A copy with ``changes`` (validated)."""
        return dataclasses.replace(self, **changes)

    def _neck(self, length_ratio: float) -> tuple[np.ndarray, np.ndarray, np.ndarray, dict]:
        """(head centre, N, neck axis u' toward the head, native landmarks), native bone frame.

        The CCD change turns the neck about N in the plane of neck and shaft; the anteversion change turns the
        whole neck (stem) about the shaft axis. Written so the native hip gives exactly zero.
        """
        v = NATIVE_FEMUR_R.vectors(self.side, length_ratio)
        u, us, sp, l0 = v["neck_axis"], v["shaft_axis"], v["shaft_point"], v["neck_length"]
        change = 1e-3 * (self.neck_length_mm + HEAD_SIZE_SHIFT_MM[self.head_size])
        # CCD: the angle between the neck (toward the head) and the distal shaft; turning u about us x u by +a
        # opens the angle to the proximal shaft, i.e. lowers the CCD angle
        u_new = _rotate(u, _unit(np.cross(us, u)), -np.radians(self.neck_shaft_angle_change_deg))
        n = -l0 * u
        head = l0 * (u_new - u) + change * u_new  # = N + (L0 + change) u'
        if self.stem_anteversion_change_deg:
            # about the shaft axis, with the sign that moves the head anteriorly (+x)
            axis = us if np.cross(us, head - sp)[0] > 0 else -us
            angle = np.radians(self.stem_anteversion_change_deg)
            head = sp + _rotate(head - sp, axis, angle)
            n = sp + _rotate(n - sp, axis, angle)
            u_new = _rotate(u_new, axis, angle)
        return head, n, u_new, v

    def head_shift_in_femur(self, length_ratio: float = 1.0) -> np.ndarray:
        """[m] new head centre minus the native one, (3,), in the operated femur's (native bone) frame."""
        return self._neck(length_ratio)[0]

    def cup_shift_in_pelvis(self) -> np.ndarray:
        """[m] cup-centre shift, (3,), pelvis frame (x anterior, y superior, z right)."""
        lateral = 1.0 if self.side == "r" else -1.0
        return 1e-3 * np.array([self.cup_anterior_mm, self.cup_superior_mm, lateral * self.cup_lateral_mm])

    def geometry(self, *, length_ratio: float = 1.0, native_hip_in_pelvis: np.ndarray | None = None
                 ) -> ImplantGeometry:
        """The implied geometry (see :class:`ImplantGeometry`) for a subject of ``length_ratio`` (scaling).

        native_hip_in_pelvis: [m] the native hip centre in the pelvis frame (default MyoLeg's, scaled).
        """
        head, n, u, v = self._neck(length_ratio)
        sp, us = v["shaft_point"], v["shaft_axis"]

        def offset(p):
            return float(np.linalg.norm(np.cross(p - sp, us)))

        native = offset(np.zeros(3))
        hip = (np.asarray(native_hip_in_pelvis, dtype=float) if native_hip_in_pelvis is not None
               else np.array(_MYOLEG_HIP_R) * np.array([1, 1, 1 if self.side == "r" else -1]) * length_ratio)
        acet_native = abs(float(hip[2]))
        acet = acet_native + 1e-3 * self.cup_lateral_mm
        arm = 1e-3 * (self.taper_arm_mm + HEAD_SIZE_SHIFT_MM[self.head_size])

        def along_shaft_plane(x):
            x = x - (x @ us) * us
            return _unit(x)

        neck_t, medial = along_shaft_plane(u), along_shaft_plane(-v["condylar_axis"])
        anterior = along_shaft_plane(np.array([1.0, 0.0, 0.0]))
        # anteversion: angle of the neck's projection from the medial condylar direction, + with the head anterior
        ante = float(np.degrees(np.arccos(np.clip(medial @ neck_t, -1.0, 1.0)))) * (1.0 if neck_t @ anterior >= 0
                                                                                     else -1.0)
        ccd = float(np.degrees(np.arccos(np.clip(u @ -us, -1.0, 1.0))))
        return ImplantGeometry(
            head_centre=head, neck_axis=u, neck_shaft_point=n, taper_point=head - arm * u, taper_arm=arm,
            femoral_offset=offset(head), femoral_offset_change=offset(head) - native,
            leg_length_change=float(head[1] - self.cup_shift_in_pelvis()[1]),
            acetabular_offset=acet, global_offset=acet + offset(head),
            global_offset_change=acet - acet_native + offset(head) - native,
            neck_shaft_angle_deg=ccd, anteversion_deg=ante)

#: [m] MyoLeg's right hip centre (femur_r body pos) in the pelvis frame, for the acetabular offset.
_MYOLEG_HIP_R = (-0.056276, -0.07849, 0.07726)


def implant_with_offset_change(offset_change_mm: float, *, base: Implant | None = None) -> Implant:
    """``base`` with the CCD-angle and neck-length changes that change the femoral offset by ``offset_change_mm``
    and keep the leg length (a high- / low-offset stem); 2-D Newton on the closed-form geometry."""
    base = Implant() if base is None else base
    g0 = base.geometry()
    target = np.array([g0.femoral_offset + 1e-3 * offset_change_mm, g0.leg_length_change])
    x = np.array([base.neck_shaft_angle_change_deg, base.neck_length_mm])

    def f(x):
        g = dataclasses.replace(base, neck_shaft_angle_change_deg=float(x[0]), neck_length_mm=float(x[1])).geometry()
        return np.array([g.femoral_offset, g.leg_length_change]) - target

    for _ in range(20):
        r = f(x)
        if np.abs(r).max() < 1e-12:
            break
        jac = np.column_stack([(f(x + h) - r) / 1e-4 for h in np.eye(2) * 1e-4])
        x = x - np.linalg.solve(jac, r)
    return dataclasses.replace(base, neck_shaft_angle_change_deg=float(x[0]), neck_length_mm=float(x[1]))


# ---------------------------------------------------------------------------------------------------- the MjSpec edit
def apply_implant(spec, implant: Implant, *, length_ratio: float = 1.0) -> None:
    """Move the operated femur's head centre and the cup centre in ``spec`` as ``implant`` says (in place).

    length_ratio: the subject scale already applied to ``spec`` (the native landmarks scale, the implant's mm
    do not). See the module docstring for what moves.
    """
    d = implant.head_shift_in_femur(length_ratio)
    c = implant.cup_shift_in_pelvis()
    side = implant.side
    femur = spec.body(f"femur_{side}")
    if femur is None:
        raise ImplantError(f"the model has no body femur_{side} to put the implant in")
    if len(femur.frames):
        raise ImplantError(f"femur_{side} holds frames ({[f.name for f in femur.frames]}); the implant edit "
                           "moves elements, not frames")
    if not np.any(d) and not np.any(c):
        return
    keep = {f"{n}_{side}" for n in _HIP_CENTRE_SITES}
    for s in femur.sites:
        if s.name not in keep:
            s.pos = np.array(s.pos) - d
    for g in femur.geoms:
        fromto = np.array(g.fromto, dtype=float)
        if fromto.size and not np.isnan(fromto).any() and np.any(fromto):  # a capsule given by its end points
            g.fromto = fromto - np.tile(d, 2)
        else:
            g.pos = np.array(g.pos) - d
    for b in femur.bodies:
        b.pos = np.array(b.pos) - d
    femur.ipos = np.array(femur.ipos) - d
    for j in femur.joints:  # the hip joints: at the (new) head centre, the body origin
        if np.any(np.array(j.pos)):
            raise ImplantError(f"joint {j.name} of femur_{side} is not at the hip centre: {list(j.pos)}")
    femur.pos = np.array(femur.pos) + c


# ---------------------------------------------------------------------------------------------------- measurement
def _section_centroid(mesh, origin: np.ndarray, normal: np.ndarray) -> np.ndarray:
    import trimesh

    segs = trimesh.intersections.mesh_plane(mesh, normal, origin)
    mid = segs.mean(axis=1)
    w = np.linalg.norm(segs[:, 1] - segs[:, 0], axis=1)
    return (mid * w[:, None]).sum(axis=0) / w.sum()


def measure_native_femur(model=None) -> NativeFemur:
    """Measure :data:`NATIVE_FEMUR_R` on the compiled MyoLeg (``model``: an ``mujoco.MjModel`` with the
    ``femur_r`` mesh geom and LFC_r/MFC_r sites; default the unedited, unscaled MyoLeg)."""
    import mujoco
    import trimesh

    if model is None:
        from .myoleg import load_myoleg_spec, quiet_empty_prefix_warning

        spec = load_myoleg_spec()
        with quiet_empty_prefix_warning():
            model = spec.compile()
    g = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_GEOM, "femur_r")
    if g < 0:
        raise ImplantError("the model has no femur_r mesh geom to measure")
    mid = model.geom_dataid[g]
    vert = model.mesh_vert[model.mesh_vertadr[mid]:model.mesh_vertadr[mid] + model.mesh_vertnum[mid]]
    face = model.mesh_face[model.mesh_faceadr[mid]:model.mesh_faceadr[mid] + model.mesh_facenum[mid]]
    rot = np.zeros(9)
    mujoco.mju_quat2Mat(rot, model.geom_quat[g])
    mesh = trimesh.Trimesh(vert @ rot.reshape(3, 3).T + model.geom_pos[g], face, process=False)
    cents = np.array([_section_centroid(mesh, np.array([0.0, -y, 0.0]), np.array([0.0, 1.0, 0.0]))
                      for y in np.linspace(0.10, 0.34, 13)])
    sp = cents.mean(axis=0)
    us = np.linalg.svd(cents - sp)[2][0]
    us = us * np.sign(us[1])
    u = _unit(np.array([0.0, 0.6, -0.8]))
    for _ in range(30):
        u = -_unit(_section_centroid(mesh, -0.03 * u, u))
    # closest point of the neck line (through the origin along u) to the shaft line (through sp along us)
    w0 = -sp
    a, b, c, d, e = u @ u, u @ us, us @ us, u @ w0, us @ w0
    s = (b * e - c * d) / (a * c - b * b)
    sites = [mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_SITE, n) for n in ("LFC_r", "MFC_r")]
    if min(sites) < 0:
        raise ImplantError("the model has no LFC_r / MFC_r condyle sites")
    cond = _unit(model.site_pos[sites[0]] - model.site_pos[sites[1]])
    return NativeFemur(tuple(map(float, sp)), tuple(map(float, us)), tuple(map(float, u)), float(-s),
                       tuple(map(float, cond)))
