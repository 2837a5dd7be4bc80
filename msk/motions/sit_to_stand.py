"""Sit-to-stand (seat-off -> upright) and stand-to-sit (upright -> seat contact) from a 50 cm chair.

Both feet stay flat and still, side by side as in quiet standing; the pelvis pose follows from the planted foot
(:mod:`msk.motions.planted`). MyoLeg's torso is rigid to the pelvis, so the forward trunk lean is the pelvis'
anterior tilt; with flat feet it is ``hip - knee + ankle`` (sagittal sum), i.e. it follows from the joint
angles. Joint angles move from the seat-off posture to standing along minimum-jerk (quintic) profiles
(Flash & Hogan 1985) for knee and ankle, the ankle leading (it is back to neutral at 80 % of the movement):

* knee 90 deg -> 0, ankle dorsiflexion 15 deg -> 0 (Schenkman et al. 1990; Riley et al. 1991 report knee
  ~90-100 deg and ankle ~15-20 deg at seat-off);
* hip flexion is **solved** at every frame so the whole-body centre of mass stays above the middle of the feet
  (the quasi-static balance condition, and the condition for lifting off a seat that carries nothing); it comes
  out ~100 deg at seat-off for MyoLeg (trunk lean ~25 deg) and reaches 0 when upright.

The hip joint centre then starts ~0.55-0.6 m above the floor: a 0.50 m seat plus the ischial tuberosities
below the hip centres. The rise takes 1.2 s (typical for healthy adults: 1.0-1.5 s from seat-off).
"""

from __future__ import annotations

import numpy as np

from ..motion import Motion
from .curves import smoothstep
from .fk import full_coordinates
from .planted import NEUTRAL_FOOT, com_world, pelvis_on_planted_foot

__all__ = ["sit_to_stand_kinematics", "feet_in_stance", "RISE_DURATION", "SEAT_OFF_KNEE_DEG", "SEAT_OFF_ANKLE_DEG"]

RISE_DURATION = 1.2  # [s]
SEAT_OFF_KNEE_DEG = 90.0
SEAT_OFF_ANKLE_DEG = 25.0
BALANCE_POINT = 0.35  # CoM target: this fraction of the sole length from the heel (the ankle region)


def feet_in_stance(model) -> dict[str, np.ndarray]:
    """World position of each calcn origin for flat feet under a pelvis at the origin in quiet standing.

    Heights put the lowest sole point on the floor (z = 0).
    """
    from .fk import poses_in_pelvis
    from .foot import sole_of

    coords = full_coordinates(model, {}, 1)
    out = {}
    for s in ("r", "l"):
        _rot, pos = poses_in_pelvis(model, coords, (f"calcn_{s}",))
        p = NEUTRAL_FOOT @ pos[0, 0]
        sole = sole_of(model, s)
        p[2] = -min(sole.heel[1], sole.toe[1])
        out[s] = p
    return out


def _coords(model, u: np.ndarray, hip_deg: np.ndarray) -> np.ndarray:
    s = smoothstep(u)
    named = {}
    for side in ("r", "l"):
        named[f"knee_angle_{side}"] = np.radians(SEAT_OFF_KNEE_DEG) * (1.0 - s)
        named[f"ankle_angle_{side}"] = np.radians(SEAT_OFF_ANKLE_DEG) * (1.0 - smoothstep(u / 0.8))
        named[f"hip_flexion_{side}"] = np.radians(hip_deg)
    return full_coordinates(model, named, u.size)


def _mid_foot(model, feet) -> np.ndarray:
    from .foot import sole_of

    mids = []
    for s, p in feet.items():
        sole = sole_of(model, s)
        x = sole.heel[0] + BALANCE_POINT * (sole.toe[0] - sole.heel[0])
        mids.append(p + NEUTRAL_FOOT @ np.array([x, 0.0, 0.0]))
    return np.mean(mids, axis=0)


def _balanced_hip(model, feet, u: np.ndarray) -> np.ndarray:
    """Hip flexion [deg] per frame that puts the whole-body CoM above the middle of the feet (bisection)."""
    target = _mid_foot(model, feet)
    lo, hi = np.full(u.size, -10.0), np.full(u.size, 119.0)
    for _ in range(45):  # more hip flexion (trunk lean) moves the CoM forward (-y)
        mid = 0.5 * (lo + hi)
        c = _coords(model, u, mid)
        pos, rot = pelvis_on_planted_foot(model, c, "r", feet["r"])
        ahead = -(com_world(model, c, pos, rot)[:, 1] - target[1])
        lo, hi = np.where(ahead > 0, lo, mid), np.where(ahead > 0, mid, hi)
    return 0.5 * (lo + hi)


def _symmetric_pelvis(model, coords, feet):
    """Pelvis pose keeping both feet's calcn origins in place (sagittal), pelvis in the mid-plane, tilt only.

    MyoLeg's knee couples tibial rotation to flexion, so a flat foot held by one leg would yaw the pelvis; the
    pelvis is kept symmetric instead and each foot pivots about its calcn origin (the toe-out changes by the
    coupled tibial rotation, ~10 deg over the movement).
    """
    from ..motion import WORLD_FROM_OPENSIM
    from .fk import euler_pelvis, poses_in_pelvis

    _pos, rot = pelvis_on_planted_foot(model, coords, "r", feet["r"])
    fwd = rot[:, :, 0]  # pelvis x (anterior) in the world
    tilt = np.arctan2(fwd[:, 2], -fwd[:, 1])
    world_from_pelvis = WORLD_FROM_OPENSIM @ euler_pelvis(tilt, np.zeros_like(tilt), np.zeros_like(tilt))
    _r, pos = poses_in_pelvis(model, coords, ("calcn_r",))
    position = feet["r"] - np.einsum("nij,nj->ni", world_from_pelvis, pos[:, 0])
    position[:, 0] = 0.0
    return position, world_from_pelvis


def sit_to_stand_kinematics(model, n_frames: int, *, reverse: bool = False) -> Motion:
    """Seat-off -> upright (or, with ``reverse``, upright -> seat contact), ``n_frames`` frames, no loads yet."""
    feet = feet_in_stance(model)
    u = np.linspace(0.0, 1.0, n_frames)
    phase = u[::-1] if reverse else u
    hip = _balanced_hip(model, feet, phase)
    hip0 = float(hip.max())
    coords = _coords(model, phase, hip)
    pos, rot = _symmetric_pelvis(model, coords, feet)
    name = "stand-to-sit" if reverse else "sit-to-stand"
    return Motion(u * RISE_DURATION, model.coordinate_names, coords, pos, rot, (), name,
                  f"built-in {name} (msk.motions.sit_to_stand, seat-off hip flexion {hip0:.1f} deg)", 100.0 * u)
