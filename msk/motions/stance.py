"""One-legged stance (static): standing on one flat foot, the other foot lifted.

The lifted leg is flexed (hip 20 deg, knee 60 deg: the foot clears the floor by ~0.15 m). The stance leg's hip
adduction and ankle dorsiflexion are solved (2-D Newton, finite differences) so the whole-body centre of mass
lies above the middle of the stance foot, the condition for static balance on it; the pelvis pose follows from
the planted flat foot (:mod:`msk.motions.planted`), so the pelvis drops on the unsupported side as the hip
adducts, as in a real single-leg stance.
"""

from __future__ import annotations

import numpy as np

from ..motion import Motion
from .fk import full_coordinates
from .foot import sole_of
from .planted import NEUTRAL_FOOT, com_world, pelvis_on_planted_foot
from .sit_to_stand import feet_in_stance

__all__ = ["one_leg_stance_kinematics", "STANCE_DURATION"]

STANCE_DURATION = 1.0  # [s]


def _coords(model, side: str, params: np.ndarray, n: int) -> np.ndarray:
    other = "l" if side == "r" else "r"
    named = {f"hip_flexion_{other}": np.full(n, np.radians(20.0)), f"knee_angle_{other}": np.full(n, np.radians(60.0)),
             f"hip_adduction_{side}": np.full(n, params[0]), f"ankle_angle_{side}": np.full(n, params[1])}
    return full_coordinates(model, named, n)


def one_leg_stance_kinematics(model, side: str, n_frames: int) -> Motion:
    """Static stance on the ``side`` foot, ``n_frames`` frames over :data:`STANCE_DURATION`, no loads yet."""
    foot = feet_in_stance(model)[side]
    sole = sole_of(model, side)
    target = foot + NEUTRAL_FOOT @ np.array([0.5 * (sole.heel[0] + sole.toe[0]), 0.0, sole.z])

    def miss(p):
        c = _coords(model, side, p, 1)
        pos, rot = pelvis_on_planted_foot(model, c, side, foot)
        return (com_world(model, c, pos, rot)[0] - target)[:2]

    p = np.zeros(2)
    for _ in range(8):
        f = miss(p)
        jac = np.stack([(miss(p + h) - f) / 1e-6 for h in np.eye(2) * 1e-6], axis=1)
        p = p - np.linalg.solve(jac, f)
        if np.abs(f).max() < 1e-9:
            break
    coords = _coords(model, side, p, n_frames)
    pos, rot = pelvis_on_planted_foot(model, coords, side, foot)
    u = np.linspace(0.0, 1.0, n_frames)
    return Motion(u * STANCE_DURATION, model.coordinate_names, coords, pos, rot, (), "one-leg-stance",
                  f"built-in one-leg-stance on the {side} foot (msk.motions.stance)", 100.0 * u)
