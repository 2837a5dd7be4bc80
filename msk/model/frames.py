"""Anatomical frames used for reporting joint reactions.

Femur body frame (MyoLeg = Rajagopal 2016): origin at the hip joint centre (femoral head centre), at the
neutral pose aligned with the pelvis frame: x anterior, y superior (from the knee centre toward the hip centre:
the knee centre sits at (0, -0.404, -0.001) m, so y is within 0.2 deg of the hip-knee *mechanical* axis), z right
(lateral for the right femur, medial for the left).

Bergmann / OrthoLoad femur frame (as used for the in-vivo hip loads; Bergmann et al. 2016, PLoS ONE 11:e0155612):
origin at the head centre, +z superior along the idealised femoral shaft midline, the line through the shaft
centres P1 (proximal) and P2 (distal), +x lateral (the condylar axis, LFC-MFC = femur body z, made orthogonal to
z), +y anterior. P1 and P2 (:data:`BERGMANN_P1_IN_FEMUR_R`, :data:`BERGMANN_P2_IN_FEMUR_R`, also sites
``bergmann_p1_r/l``, ``bergmann_p2_r/l`` on the femurs) are the centres of MyoLeg's femur cross-sections 100 mm
and 325 mm below the head centre: just distal to the lesser trochanter and just proximal to the condylar flare
(derived from the bone mesh in tests/msk/test_bergmann_frame.py). This shaft midline is 5.7 deg from the
hip-knee mechanical axis in the frontal plane (proximal end lateral) and 5.4 deg in the sagittal plane (MyoLeg's
femur bows anteriorly by about 2 cm at mid-shaft, so its diaphysis leans more than the 2 deg often quoted). The
left femur is mirrored (x -> -x) so both sides read in the right-side convention; a walking peak on the head is
roughly (+, -, -large).

Tibia body frame: x anterior, y superior along the tibia long axis, z right.
"""

from __future__ import annotations

import numpy as np

__all__ = ["bergmann_from_femur", "bergmann_axes", "lateral_sign", "head_contact_point", "cup_axis_in_pelvis",
           "HEAD_RADIUS_DEFAULT", "BERGMANN_P1_IN_FEMUR_R", "BERGMANN_P2_IN_FEMUR_R", "landmark_in_femur"]

#: [m] femoral head radius used for the contact point when not given (28 mm implant head).
HEAD_RADIUS_DEFAULT = 0.014


def lateral_sign(side: str) -> float:
    """+1 for the right side (body z points lateral), -1 for the left (body z points medial)."""
    if side not in ("r", "l"):
        raise ValueError(f"side must be 'r' or 'l', got {side!r}")
    return 1.0 if side == "r" else -1.0


#: [m] Bergmann's shaft-midline landmarks on the right femur, femur body frame (see the module docstring).
BERGMANN_P1_IN_FEMUR_R = (-0.00159, -0.100, 0.03568)
BERGMANN_P2_IN_FEMUR_R = (0.01956, -0.325, 0.01309)


def landmark_in_femur(point_r, side: str) -> np.ndarray:
    """[m] a right-femur landmark (3,) on the ``side`` femur (the left is the mirror image in z)."""
    return np.asarray(point_r, dtype=float) * np.array([1.0, 1.0, lateral_sign(side)])


def bergmann_axes(p1: np.ndarray, p2: np.ndarray, side: str) -> np.ndarray:
    """(3, 3) rows: the Bergmann x (lateral), y (anterior), z (superior, P2 -> P1) axes in the femur frame.

    p1, p2: [m] proximal and distal shaft-midline points in the femur body frame. x is the femur's lateral axis
    (body z on the right, -z on the left) made orthogonal to z; y completes a right-handed frame on the right and
    the mirrored (left-handed) frame on the left, so that it points anterior on both sides.
    """
    s = lateral_sign(side)
    z = np.asarray(p1, dtype=float) - np.asarray(p2, dtype=float)
    z /= np.linalg.norm(z)
    lateral = np.array([0.0, 0.0, s])
    x = lateral - (lateral @ z) * z
    x /= np.linalg.norm(x)
    y = s * np.cross(z, x)
    return np.vstack([x, y, z])


def bergmann_from_femur(side: str) -> np.ndarray:
    """Rotation (right) or reflection (left, mirrored) taking femur-frame vectors to the Bergmann frame, (3, 3)."""
    return bergmann_axes(landmark_in_femur(BERGMANN_P1_IN_FEMUR_R, side),
                         landmark_in_femur(BERGMANN_P2_IN_FEMUR_R, side), side)


def head_contact_point(force_on_head: np.ndarray, radius: float = HEAD_RADIUS_DEFAULT) -> np.ndarray:
    """[m] where the line of action of the force on the head enters the head surface, relative to its centre.

    The joint force of a ball joint passes through the head centre; it pushes on the head at the surface point
    it comes from: ``-radius * F / |F|``. force_on_head: (n, 3), any frame (the result is in the same frame).
    Frames with zero force give NaN.
    """
    f = np.atleast_2d(np.asarray(force_on_head, dtype=float))
    norm = np.linalg.norm(f, axis=1, keepdims=True)
    with np.errstate(invalid="ignore", divide="ignore"):
        return np.where(norm > 0, -radius * f / norm, np.nan)


def cup_axis_in_pelvis(inclination_deg: float, anteversion_deg: float, side: str) -> np.ndarray:
    """Unit acetabular (cup) axis, out of the opening, in the pelvis frame (x anterior, y superior, z right).

    Murray's (1993) radiographic definitions: anteversion RA is the angle between the axis and the coronal plane
    (a_x = sin RA); inclination RI is the angle between the longitudinal (inferior) axis and the axis projected on
    the coronal plane. Right hip: a = (sin RA, -cos RA cos RI, cos RA sin RI); the left hip is mirrored in z.
    The contact package has its own copy (``contact.cup_axis_in_pelvis``, which imports nothing of msk); a test
    checks that the two agree.
    """
    for name, v, lo in (("inclination", inclination_deg, 0.0), ("anteversion", anteversion_deg, -90.0)):
        if not (np.isfinite(v) and lo <= v <= 90.0):
            raise ValueError(f"cup {name} must lie in [{lo:g}, 90] deg, got {v!r}")
    ri, ra = np.radians(inclination_deg), np.radians(anteversion_deg)
    return np.array([np.sin(ra), -np.cos(ra) * np.cos(ri), lateral_sign(side) * np.cos(ra) * np.sin(ri)])
