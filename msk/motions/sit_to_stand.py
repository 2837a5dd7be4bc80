"""Sit-to-stand (seat-off -> upright) and stand-to-sit (upright -> seat contact) from a 50 cm chair.

Both feet stay flat and still where they are in quiet standing, and the pelvis stays in the mid-sagittal plane
(no list or rotation), so the motion is symmetric and both feet can be planted at once. MyoLeg's torso is rigid
to the pelvis: the forward trunk lean *is* the pelvis' anterior tilt.

Prescribed (monotone profiles :func:`~msk.motions.curves.rise_profile`, the incomplete beta function
I_u(2.5, 4): zero speed and acceleration at both ends like a minimum-jerk quintic, but peak speed at 1/3 of the
rise, since the body is accelerated hardest just after seat-off):

* knee 90 deg -> 0 over the whole rise; ankle dorsiflexion 25 deg -> 0, leading (done at 80 %); seat-off
  values as reported for healthy adults (knee ~90-100 deg, shank ~15-25 deg forward: Schenkman et al. 1990,
  Riley et al. 1991);
* the whole-body centre of mass moves (fore-aft) along the same profile from above the ankle joint (15 % of the sole
  length from the heel) to where it is in quiet standing: a seat that carries nothing requires the CoM over
  the feet at seat-off, and a rise that starts from rest (zero acceleration) puts the centre of pressure under
  the CoM there.

Solved at every frame (Newton, finite differences, warm-started): pelvis height, fore-aft position and tilt, and
hip flexion / adduction / rotation and subtalar angle of each leg, so that the right foot keeps its standing pose
exactly (6 constraints; the left foot follows by symmetry) and the CoM is on its path (1 constraint). For MyoLeg
hip flexion at seat-off comes out ~109 deg with a trunk (pelvis) lean of ~43 deg (40-50 deg reported) and the
hip centre ~0.59 m above the floor (0.50 m seat plus the ischial tuberosities ~0.08 m below the hip centres).
Resulting loads (generic MyoLeg, 201 frames): vertical ground force peaks ~1.18 BW just after seat-off, knee
extensor moment ~1.1 N m/kg at seat-off, hip extensor moment ~0.9 N m/kg at ~30 % of the rise, centre of
pressure between the ankle and the heel throughout. The rise takes :data:`RISE_DURATION`.
"""

from __future__ import annotations

import numpy as np
from scipy.spatial.transform import Rotation

from ..motion import WORLD_FROM_OPENSIM, Motion
from .curves import rise_profile
from .fk import euler_pelvis, full_coordinates, poses_in_pelvis
from .foot import sole_of
from .planted import NEUTRAL_FOOT, WorldFK

__all__ = ["sit_to_stand_kinematics", "feet_in_stance", "RISE_DURATION", "SEAT_OFF_KNEE_DEG",
           "SEAT_OFF_ANKLE_DEG", "BALANCE_POINT"]

RISE_DURATION = 1.2  # [s] seat-off to upright (healthy adults 1.0-1.5 s)
SEAT_OFF_KNEE_DEG = 90.0
SEAT_OFF_ANKLE_DEG = 25.0
BALANCE_POINT = 0.15  # CoM above this fraction of the sole length from the heel at seat-off (above the ankle)
_SOLVED = ("hip_flexion", "hip_adduction", "hip_rotation", "subtalar_angle")


def feet_in_stance(model) -> dict[str, np.ndarray]:
    """World position [m] of each calcn origin in quiet standing with the pelvis above the origin.

    Heights put the sole line on the floor (z = 0).
    """
    coords = full_coordinates(model, {}, 1)
    out = {}
    for s in ("r", "l"):
        _rot, pos = poses_in_pelvis(model, coords, (f"calcn_{s}",))
        p = NEUTRAL_FOOT @ pos[0, 0]
        sole = sole_of(model, s)
        p[2] = -min(sole.heel[1], sole.toe[1])
        out[s] = p
    return out


def _pelvis_rotation(tilt):
    t = np.atleast_1d(tilt)
    return WORLD_FROM_OPENSIM @ euler_pelvis(t, np.zeros_like(t), np.zeros_like(t))


class _Pose:
    """Unknowns z = (pelvis y, pelvis z, tilt, hip flexion, hip adduction, hip rotation, subtalar) of one frame."""

    def __init__(self, model, feet):
        self.model, self.feet = model, feet
        self.fk = WorldFK(model, ("calcn_r",))
        self.idx = {s: [model.coordinate_index(f"{n}_{s}") for n in _SOLVED] for s in ("r", "l")}
        self.knee = {s: model.coordinate_index(f"knee_angle_{s}") for s in ("r", "l")}
        self.ankle = {s: model.coordinate_index(f"ankle_angle_{s}") for s in ("r", "l")}
        self.base = full_coordinates(model, {}, 1)[0]

    def coords(self, z, knee, ankle):
        c = self.base.copy()
        for s in ("r", "l"):
            c[self.idx[s]] = z[3:]
            c[self.knee[s]], c[self.ankle[s]] = knee, ankle
        return c

    def pelvis(self, z):
        return np.array([0.0, z[0], z[1]]), _pelvis_rotation(z[2])[0]

    def residual(self, z, knee, ankle, com_y):
        pos, rot = self.pelvis(z)
        r_calcn, p_calcn, com = self.fk(self.coords(z, knee, ankle), pos, rot)
        ang = Rotation.from_matrix(NEUTRAL_FOOT.T @ r_calcn[0]).as_rotvec()
        return np.concatenate([p_calcn[0] - self.feet["r"], ang, [com[1] - com_y]])

    def solve(self, z, knee, ankle, com_y):
        for _ in range(30):
            f = self.residual(z, knee, ankle, com_y)
            if np.abs(f).max() < 1e-11:
                break
            jac = np.empty((7, 7))
            for j in range(7):
                dz = np.zeros(7)
                dz[j] = 1e-7
                jac[:, j] = (self.residual(z + dz, knee, ankle, com_y) - f) / 1e-7
            step = np.linalg.solve(jac, f)
            for _try in range(20):  # backtracking: accept a step only if it lowers the residual
                if np.abs(self.residual(z - step, knee, ankle, com_y)).max() < np.abs(f).max():
                    break
                step = 0.5 * step
            z = z - step
        else:
            raise RuntimeError(f"sit-to-stand posture did not converge (residual {np.abs(f).max():.2e})")
        return z


def _standing_com_y(model, feet) -> float:
    pose = _Pose(model, feet)
    pos = feet["r"] - NEUTRAL_FOOT @ poses_in_pelvis(model, full_coordinates(model, {}, 1), ("calcn_r",))[1][0, 0]
    return float(pose.fk(pose.base, pos, NEUTRAL_FOOT)[2][1]), pos


def sit_to_stand_kinematics(model, n_frames: int, *, reverse: bool = False) -> Motion:
    """Seat-off -> upright (or, with ``reverse``, upright -> seat contact), ``n_frames`` frames, no loads yet."""
    feet = feet_in_stance(model)
    sole = sole_of(model, "r")
    balance_y = (feet["r"] + NEUTRAL_FOOT @ np.array([sole.heel[0] + BALANCE_POINT * (sole.toe[0] - sole.heel[0]),
                                                       0.0, 0.0]))[1]
    stand_y, stand_pos = _standing_com_y(model, feet)
    u = np.linspace(0.0, 1.0, n_frames)
    s = rise_profile(u)
    knee = np.radians(SEAT_OFF_KNEE_DEG) * (1.0 - s)
    ankle = np.radians(SEAT_OFF_ANKLE_DEG) * (1.0 - rise_profile(u / 0.8))
    com_y = balance_y + (stand_y - balance_y) * s
    pose = _Pose(model, feet)
    z = np.zeros(7)
    z[:2] = stand_pos[1:]
    zs = np.empty((n_frames, 7))
    for k in range(n_frames - 1, -1, -1):  # from standing (known solution) back to seat-off, warm-started
        z = pose.solve(z, knee[k], ankle[k], com_y[k])
        zs[k] = z
    coords = np.stack([pose.coords(zs[k], knee[k], ankle[k]) for k in range(n_frames)])
    position = np.stack([np.array([0.0, zs[k, 0], zs[k, 1]]) for k in range(n_frames)])
    rot = _pelvis_rotation(zs[:, 2])
    if reverse:
        coords, position, rot = coords[::-1], position[::-1], rot[::-1]
    name = "stand-to-sit" if reverse else "sit-to-stand"
    hip0 = np.degrees(zs[0, 3])
    return Motion(u * RISE_DURATION, model.coordinate_names, coords, position, rot, (), name,
                  f"built-in {name} (msk.motions.sit_to_stand; seat-off hip flexion {hip0:.1f} deg)", 100.0 * u)
