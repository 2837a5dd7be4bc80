"""Cup placement: radiographic inclination/anteversion (Murray 1993) -> pelvis_from_liner rotation.

Pelvis frame (MyoLeg / OpenSim pelvis body): x anterior, y superior, z right. Right hip as given; a left hip
is the mirror image in z (its lateral direction is -z).

Liner frame (used by every liner function in :mod:`contact`): origin at the centre of the bearing sphere;
+z is the cup axis pointing from the centre toward the dome (pole), i.e. INTO the pelvis, opposite to the
direction the opening faces; the opening (rim plane) is z = 0 for a hemispherical liner; +x is the pelvis
anterior direction made orthogonal to +z (for anteversion 0 exactly pelvis +x); +y = z cross x.

Murray's radiographic definitions, with a the acetabular axis (out of the opening, lateral-inferior-anterior):
  anteversion RA = angle between a and the coronal plane (y-z): a_x = sin RA;
  inclination RI = angle between the longitudinal (inferior) axis and a projected on the coronal plane.
So for a right hip a = (sin RA, -cos RA cos RI, cos RA sin RI), and liner +z = -a.
"""

from __future__ import annotations

import numpy as np

from ..errors import GeometryError
from ..kernel.frames import check_forces

__all__ = ["cup_axis_in_pelvis", "pelvis_from_liner", "forces_pelvis_to_liner"]


def _side_sign(side: str) -> float:
    s = side.lower()
    if s in ("r", "right"):
        return 1.0
    if s in ("l", "left"):
        return -1.0
    raise GeometryError(f"side must be 'r' or 'l' (right/left), got {side!r}")


def cup_axis_in_pelvis(inclination_deg: float, anteversion_deg: float, side: str = "r") -> np.ndarray:
    """Unit acetabular axis a (3,) in the pelvis frame: out of the cup opening (lateral, inferior, anterior)."""
    for name, v, lo, hi in (("inclination", inclination_deg, 0.0, 90.0), ("anteversion", anteversion_deg, -90, 90)):
        if not (np.isfinite(v) and lo <= v <= hi):
            raise GeometryError(f"cup {name} must lie in [{lo}, {hi}] deg, got {v!r}")
    ri, ra = np.radians(inclination_deg), np.radians(anteversion_deg)
    return np.array([np.sin(ra), -np.cos(ra) * np.cos(ri), _side_sign(side) * np.cos(ra) * np.sin(ri)])


def pelvis_from_liner(inclination_deg: float = 40.0, anteversion_deg: float = 15.0, side: str = "r") -> np.ndarray:
    """Rotation (3,3) taking liner-frame vectors to the pelvis frame (columns: liner x, y, z in the pelvis)."""
    z = -cup_axis_in_pelvis(inclination_deg, anteversion_deg, side)
    ant = np.array([1.0, 0.0, 0.0])
    x = ant - (ant @ z) * z
    if np.linalg.norm(x) < 1e-9:  # cup axis along anterior (anteversion 90): fall back to superior
        sup = np.array([0.0, 1.0, 0.0])
        x = sup - (sup @ z) * z
    x /= np.linalg.norm(x)
    return np.column_stack([x, np.cross(z, x), z])


def forces_pelvis_to_liner(forces_in_pelvis: np.ndarray, pelvis_from_liner_rot: np.ndarray) -> np.ndarray:
    """Rotate force vectors [N] (n_frames, 3) from the pelvis frame into the liner frame."""
    f = check_forces(forces_in_pelvis, "forces_in_pelvis")
    return f @ np.asarray(pelvis_from_liner_rot, dtype=float)  # row-wise liner_from_pelvis @ f
