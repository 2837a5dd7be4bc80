"""The natural hip's frame and ranges, shared by the parametric hip, the cartilage DEA and the analytic model.

Hip frame: origin at the femoral-head centre, axes parallel to OpenSim's pelvis frame: x anterior, y superior,
z lateral. For the right hip that is the pelvis frame itself (z right); a left hip is mirrored (z -> -z).
"""

from __future__ import annotations

import numpy as np

from ..errors import GeometryError

__all__ = ["CE_RANGE_DEG", "pelvis_to_hip_matrix"]

CE_RANGE_DEG = (-30.0, 70.0)
"""Centre-edge angles accepted [deg]: beyond these the spherical-lune model has no anatomical meaning."""


def pelvis_to_hip_matrix(side: str) -> np.ndarray:
    """hip_from_pelvis (3,3): identity for the right hip, the z mirror for the left."""
    if side not in ("r", "l"):
        raise GeometryError(f"side must be 'r' or 'l', got {side!r}")
    return np.diag([1.0, 1.0, 1.0 if side == "r" else -1.0])
