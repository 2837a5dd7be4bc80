"""Anatomical frames used for reporting joint reactions.

Femur body frame (MyoLeg = Rajagopal 2016): origin at the hip joint centre (femoral head centre), at the
neutral pose aligned with the pelvis frame: x anterior, y superior (from the knee centre toward the hip centre:
the knee centre sits at (0, -0.404, -0.001) m, so y is within 0.2 deg of the hip-knee *mechanical* axis), z right
(lateral for the right femur, medial for the left).

Bergmann / OrthoLoad femur frame (as used for the in-vivo hip loads): origin at the head centre, +x lateral,
+y anterior, +z superior. Here +z is the femur body frame's +y axis, i.e. the **mechanical axis** as an
approximation of the femoral shaft axis (the anatomical shaft axis of OrthoLoad differs by about 5-7 deg in the
frontal plane; components are affected, the magnitude is not). The left femur is mirrored (x -> -x) so both
sides read in the right-side convention; a walking peak on the head is roughly (+, -, -large).

Tibia body frame: x anterior, y superior along the tibia long axis, z right.
"""

from __future__ import annotations

import numpy as np

__all__ = ["bergmann_from_femur", "lateral_sign", "head_contact_point", "cup_axis_in_pelvis", "HEAD_RADIUS_DEFAULT"]

#: [m] femoral head radius used for the contact point when not given (28 mm implant head).
HEAD_RADIUS_DEFAULT = 0.014


def lateral_sign(side: str) -> float:
    """+1 for the right side (body z points lateral), -1 for the left (body z points medial)."""
    if side not in ("r", "l"):
        raise ValueError(f"side must be 'r' or 'l', got {side!r}")
    return 1.0 if side == "r" else -1.0


def bergmann_from_femur(side: str) -> np.ndarray:
    """Rotation (right) or reflection (left, mirrored) taking femur-frame vectors to the Bergmann frame, (3, 3)."""
    s = lateral_sign(side)
    return np.array([[0.0, 0.0, s], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0]])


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
