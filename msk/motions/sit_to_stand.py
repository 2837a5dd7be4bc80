"""Sit-to-stand (sitting -> seat-off -> upright) and stand-to-sit (its time reverse), from a seat of given height.

Phases (Schenkman et al. 1990, Phys Ther 70:638): flexion momentum (the trunk leans forward while the thighs rest
on the seat), momentum transfer at seat-off, extension (knees and hips extend) and stabilisation (upright, at
rest). The whole rise takes :data:`DURATION` (1.5-2.5 s for healthy adults at a natural pace: Schenkman 1990,
Riley et al. 1991 J Biomech 24:1), with seat-off at :data:`SEAT_OFF` of it (~35-45 % in those studies). It
starts and ends at rest.

Posture
-------
* Feet flat and still, where they are in quiet standing; the motion is symmetric and stays in the mid-sagittal
  plane (no pelvis list or rotation).
* Sitting: the hip centres :data:`HIP_ABOVE_SEAT` above the seat (ischial tuberosities and compressed soft
  tissue below them), the ankles dorsiflexed :data:`SEATED_ANKLE_DEG` (feet drawn back under the knees, as people
  prepare to rise), the trunk upright (pelvis at its standing tilt). The seated knee angle follows from the seat
  height (~94 deg for the generic model on the default 0.45 m seat; ~90-100 deg reported: Schenkman 1990, Riley
  1991); a seat the legs cannot reach (:func:`seat_height_range`) is refused with
  :class:`~msk.errors.MotionParameterError`.
* Flexion-momentum phase (until seat-off): knees and ankles keep their seated angles, so the hips stay on the
  seat, while the trunk leans forward along a C2 bump (zero speed and acceleration at the start, peak lean at
  :data:`LEAN_PEAK` of the movement, upright again at :data:`LEAN_END`). The peak lean is *solved* (secant) so
  that at seat-off the capture point of the centre of mass (``y + v / w``, ``w = sqrt(g / z)``) lies
  :data:`CAPTURE_MARGIN` in front of the heels: the forward momentum gained on the seat then carries the body over
  its feet (for the armless model ~52 deg, for a model with a lumbar joint ~65 deg split between pelvis and
  lumbar; trunk flexion 40-50 deg from vertical is reported at seat-off for healthy adults at a natural pace,
  more for slow risers).
* Extension phase (after seat-off): the knees extend to 0 (:data:`KNEE_PROFILE`, C2 at seat-off), the trunk lean
  follows its bump, and the ankle is solved so that the centre of mass follows a path the feet can carry: a
  linear inverted pendulum (:func:`_balanced_path`) from the seat-off state, its centre of pressure steering the
  capture point to the standing place and kept on the sole, one correction for the trunk's angular momentum
  from the full dynamics, a final smooth blend to rest.
* Trunk lean: with a lumbar joint (``lumbar_extension`` in ``model.coordinate_names``) the lean is shared equally
  by the pelvis' anterior tilt and lumbar flexion (``lumbar_extension`` = pelvis tilt relative to standing:
  :data:`LUMBAR_SHARE`; measured rises lean through both together); without one (MyoLeg's torso is welded to its
  pelvis) the pelvis tilts alone, and the hips flex further for the same lean (seat-off hip flexion ~113 deg
  armless, ~98 deg with the lumbar joint; 95-110 deg reported).
* Arms (when the model has them): folded across the chest and held still: shoulder flexion 20 deg, internal
  rotation 60 deg, elbow flexion 95 deg (:data:`FOLDED_ARMS_DEG`).

Solved at every frame (Newton, finite differences, warm-started): pelvis height, fore-aft position and tilt
(after seat-off: the ankle instead of the tilt), and hip flexion / adduction / rotation and subtalar angle of each
leg, so that the right foot keeps its standing pose exactly (6 constraints; the left foot follows by symmetry)
and the tilt (after seat-off: the centre of mass fore-aft position) is on its path.

Loads (:func:`seat_and_feet_share`)
-----------------------------------
The ground reactions come from the whole-body dynamics (:func:`msk.motions.grf.with_seat_and_feet`), shared
between the feet and a seat reaction on the pelvis, under the ischial tuberosities (the thighs' part of the seat
contact is lumped there). Sitting, the feet carry :data:`SEATED_FEET_SHARE` of the load (the shanks and feet,
~11 % BW, plus about half the thighs, ~7 % BW, for de Leva 1996, J Biomech 29:1223); the share rises smoothly
(C2) to 1 at seat-off as the trunk leans over the feet, and stays 1 after it.
Reported joint moments for comparison: hip extensor peak ~0.8-1.2 N m/kg and knee extensor ~0.8-1.1 N m/kg near
seat-off (Yoshioka et al. 2007, BioMed Eng OnLine 6:26; Roebroeck et al. 1994, Clin Biomech 9:235).
"""

from __future__ import annotations

import numpy as np
from scipy.spatial.transform import Rotation

from ..errors import MotionParameterError
from ..motion import WORLD_FROM_OPENSIM, Motion
from .curves import rise_profile, smoothstep
from .fk import euler_pelvis, full_coordinates, poses_in_pelvis
from .foot import sole_of
from .planted import NEUTRAL_FOOT, WorldFK

__all__ = ["sit_to_stand_kinematics", "feet_in_stance", "seat_height_range", "seat_and_feet_share",
           "seat_points", "DURATION", "SEAT_OFF", "DEFAULT_SEAT_HEIGHT_M", "HIP_ABOVE_SEAT", "SEATED_ANKLE_DEG",
           "SEATED_KNEE_RANGE_DEG", "SEATED_FEET_SHARE", "LUMBAR_SHARE", "FOLDED_ARMS_DEG", "arm_posture"]

DURATION = 2.0  # [s] sitting at rest -> upright at rest
SEAT_OFF = 0.4  # seat-off, fraction of the movement
LEAN_PEAK = 0.55  # peak lean, fraction of the movement (after seat-off)
LEAN_END = 1.0  # trunk upright again
COM_SETTLE = 0.6  # first guess of the path after seat-off: at the standing place this long after it (fraction)
KNEE_PROFILE = (3.0, 4.0)  # knee extension after seat-off: I_v(a, b), peak speed at 40 % of the extension
DEFAULT_SEAT_HEIGHT_M = 0.45  # [m] a standard chair for the generic (~1.70-1.75 m) subject
HIP_ABOVE_SEAT = 0.09  # [m] hip centre above the seat surface when sitting
SEATED_ANKLE_DEG = 22.0
ANKLE_BUMP_DEG = 5.0  # ankle guess after seat-off (the warm start of the march; the ankle is then solved)
SEATED_KNEE_RANGE_DEG = (60.0, 125.0)  # seated knee flexion the model may sit with
SEATED_FEET_SHARE = 0.25
LOADING_START = 0.6  # the feet start taking the seat's load at this fraction of the time to seat-off
LUMBAR_SHARE = 0.5  # fraction of the trunk lean taken by the lumbar joint when the model has one
FOLDED_ARMS_DEG = {"arm_flex": 20.0, "arm_add": 0.0, "arm_rot": 60.0, "elbow_flex": 95.0, "pro_sup": 0.0}
CAPTURE_GAIN = 1.0
CAPTURE_MARGIN = 0.03  # [m] capture point at seat-off this far in front of the heel
BALANCE_ITERATIONS = 2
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


def arm_posture(model) -> dict[str, float]:
    """[rad] the folded-arm coordinates present in ``model`` (empty for an armless model)."""
    out = {}
    for s in ("r", "l"):
        for c, deg in FOLDED_ARMS_DEG.items():
            if f"{c}_{s}" in model.coordinate_names:
                out[f"{c}_{s}"] = np.radians(deg)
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
        names = model.coordinate_names
        self.lumbar = names.index("lumbar_extension") if "lumbar_extension" in names else None
        self.base = full_coordinates(model, arm_posture(model), 1)[0]

    def coords(self, z, knee, ankle):
        c = self.base.copy()
        for s in ("r", "l"):
            c[self.idx[s]] = z[3:]
            c[self.knee[s]], c[self.ankle[s]] = knee, ankle
        if self.lumbar is not None:  # equal shares: lumbar flexion = the pelvis' anterior tilt
            c[self.lumbar] = LUMBAR_SHARE / (1.0 - LUMBAR_SHARE) * z[2]
        return c

    def pelvis(self, z):
        return np.array([0.0, z[0], z[1]]), _pelvis_rotation(z[2])[0]

    def residual(self, z, knee, ankle, target, com=False):
        """Foot pose error (6) and the pelvis tilt's (or, with ``com``, the centre of mass fore-aft) error."""
        pos, rot = self.pelvis(z)
        r_calcn, p_calcn, c = self.fk(self.coords(z, knee, ankle), pos, rot)
        ang = Rotation.from_matrix(NEUTRAL_FOOT.T @ r_calcn[0]).as_rotvec()
        return np.concatenate([p_calcn[0] - self.feet["r"], ang, [(c[1] if com else z[2]) - target]])

    def solve_ankle(self, z, knee, tilt, com_y):
        """After seat-off: the same unknowns but the ankle in place of the (prescribed) tilt, the centre of mass
        fore-aft position as the 7th equation. z[2] holds the ankle angle in and out."""
        def res(x):
            y = x.copy()
            y[2] = tilt
            return self.residual(y, knee, x[2], com_y, com=True)

        for _ in range(30):
            f = res(z)
            if np.abs(f).max() < 1e-11:
                break
            jac = np.empty((7, 7))
            for j in range(7):
                dz = np.zeros(7)
                dz[j] = 1e-7
                jac[:, j] = (res(z + dz) - f) / 1e-7
            step = np.linalg.solve(jac, f)
            for _try in range(20):
                if np.abs(res(z - step)).max() < np.abs(f).max():
                    break
                step = 0.5 * step
            z = z - step
        else:
            raise RuntimeError(f"sit-to-stand posture did not converge (residual {np.abs(f).max():.2e})")
        return z

    def com(self, z, knee, ankle):
        pos, rot = self.pelvis(z)
        return self.fk(self.coords(z, knee, ankle), pos, rot)[2]

    def solve(self, z, knee, ankle, target, com=False):
        for _ in range(30):
            f = self.residual(z, knee, ankle, target, com)
            if np.abs(f).max() < 1e-11:
                break
            jac = np.empty((7, 7))
            for j in range(7):
                dz = np.zeros(7)
                dz[j] = 1e-7
                jac[:, j] = (self.residual(z + dz, knee, ankle, target, com) - f) / 1e-7
            step = np.linalg.solve(jac, f)
            for _try in range(20):  # backtracking: accept a step only if it lowers the residual
                if np.abs(self.residual(z - step, knee, ankle, target, com)).max() < np.abs(f).max():
                    break
                step = 0.5 * step
            z = z - step
        else:
            raise RuntimeError(f"sit-to-stand posture did not converge (residual {np.abs(f).max():.2e})")
        return z


def _hip_height(model, feet, knee: float, ankle: float) -> float:
    """[m] height of the right hip centre above the floor for a flat right foot at ``feet['r']``."""
    c = full_coordinates(model, {"knee_angle_r": np.array([knee]), "ankle_angle_r": np.array([ankle])}, 1)
    rot, pos = poses_in_pelvis(model, c, ("calcn_r", "femur_r"))
    hip_in_calcn = rot[0, 0].T @ (pos[0, 1] - pos[0, 0])
    return float(feet["r"][2] + (NEUTRAL_FOOT @ hip_in_calcn)[2])


def seat_height_range(model) -> tuple[float, float]:
    """[m] lowest and highest seat the model can sit on (seated knee :data:`SEATED_KNEE_RANGE_DEG`)."""
    feet = feet_in_stance(model)
    a = np.radians(SEATED_ANKLE_DEG)
    lo, hi = (_hip_height(model, feet, np.radians(k), a) - HIP_ABOVE_SEAT for k in SEATED_KNEE_RANGE_DEG[::-1])
    return lo, hi


def _seated_knee(model, feet, seat_height_m: float) -> float:
    """[rad] knee flexion that puts the hip centre :data:`HIP_ABOVE_SEAT` above a seat of ``seat_height_m``."""
    lo, hi = seat_height_range(model)
    if not (np.isfinite(seat_height_m) and lo <= seat_height_m <= hi):
        raise MotionParameterError(
            f"seat height must be within [{lo:.3f}, {hi:.3f}] m for this model (seated knee flexion "
            f"{SEATED_KNEE_RANGE_DEG[0]:g}-{SEATED_KNEE_RANGE_DEG[1]:g} deg with the feet flat), got {seat_height_m!r}")
    a = np.radians(SEATED_ANKLE_DEG)
    k0, k1 = np.radians(SEATED_KNEE_RANGE_DEG)
    target = seat_height_m + HIP_ABOVE_SEAT
    for _ in range(60):  # bisection: the hip height falls monotonically as the knee flexes
        mid = 0.5 * (k0 + k1)
        if _hip_height(model, feet, mid, a) > target:
            k0 = mid
        else:
            k1 = mid
    return 0.5 * (k0 + k1)


def _bump(v, peak):
    """C2 bump on v in [0, 1] (0 outside): v^3 (1 - v)^q with q = 3 (1 - peak) / peak, scaled to 1 at ``peak``."""
    v = np.clip(v, 0.0, 1.0)
    q = 3.0 * (1.0 - peak) / peak
    return v**3 * (1.0 - v) ** q / (peak**3 * (1.0 - peak) ** q)


def _seat_off_capture(pose, z_stand, knee0, ankle0, lean_deg):
    """[m] fore-aft capture point ``y + v / w`` of the centre of mass at seat-off for a peak lean ``lean_deg``."""
    def tilt_at(x):
        lean = np.radians(lean_deg) * _bump(x / LEAN_END, LEAN_PEAK / LEAN_END)
        return -lean * (1.0 - LUMBAR_SHARE) if pose.lumbar is not None else -lean

    z = z_stand
    for t in np.linspace(0.0, 1.0, 8)[1:]:  # continuation from standing to the seat-off posture
        z = pose.solve(z, t * knee0, t * ankle0, t * tilt_at(SEAT_OFF))
    h = 1e-3
    c = [pose.com(pose.solve(z, knee0, ankle0, tilt_at(SEAT_OFF - j * h)), knee0, ankle0) for j in range(3)]
    v = (3 * c[0][1] - 4 * c[1][1] + c[2][1]) / (2 * h) / DURATION
    return c[0][1] + v / np.sqrt(9.81 / c[0][2])


def _lean_for_capture(pose, z_stand, knee0, ankle0, target_y) -> float:
    """[deg] peak trunk lean that puts the seat-off capture point at ``target_y`` (secant method)."""
    x0, x1 = 45.0, 55.0
    f0 = _seat_off_capture(pose, z_stand, knee0, ankle0, x0) - target_y
    for _ in range(12):
        f1 = _seat_off_capture(pose, z_stand, knee0, ankle0, x1) - target_y
        if abs(f1) < 1e-3:
            break
        x0, x1, f0 = x1, float(np.clip(x1 - f1 * (x1 - x0) / (f1 - f0), 20.0, 80.0)), f1
    else:
        raise RuntimeError(f"no trunk lean in 20-80 deg brings the body over its feet at seat-off ({f1:+.3f} m)")
    return x1


def _balanced_path(u, com_z, y_off, v_off, a_off, stand_y, foot, correction):
    """Centre of mass fore-aft path [m] after seat-off that the feet can carry, and its centre of pressure.

    Linear inverted pendulum with the centre of mass height ``com_z`` (n,) of the previous iterate:
    ``y'' = w^2 (y - p)``, ``w^2 = (g + z'') / z``, the centre of pressure ``p`` steering the capture point
    ``xi = y + y' / w`` to the standing place (``p = xi + CAPTURE_GAIN (xi - stand_y)``), kept on the sole
    (``foot`` = (toe, heel) fore-aft, 1 cm inside), blended in from the seated phase's value at seat-off over the
    first 0.1 s (no jump of the ground reaction), minus ``correction`` (n,) (the trunk's angular momentum, which
    the pendulum lacks). Integrated with 1 ms steps from the seat-off state; a final smooth blend puts the centre
    of mass at rest at its standing place.
    """
    t_frames = (u - SEAT_OFF) * DURATION
    span = (1.0 - SEAT_OFF) * DURATION
    dt = 1e-3
    t = np.arange(0.0, span + dt / 2, dt)
    tu = u * DURATION
    zc = np.interp(SEAT_OFF * DURATION + t, tu, com_z)
    zdd = np.interp(SEAT_OFF * DURATION + t, tu, np.gradient(np.gradient(com_z, tu), tu))
    w2 = (9.81 + zdd) / zc
    corr = np.interp(SEAT_OFF * DURATION + t, tu, correction)
    y, v = y_off, v_off / DURATION
    p_off = y_off - a_off / DURATION**2 / w2[0]
    lo, hi = min(foot) + 0.01, max(foot) - 0.01
    ys, ps = np.empty(t.size), np.empty(t.size)
    for i in range(t.size):
        w = np.sqrt(w2[i])
        xi = y + v / w
        blend = smoothstep(t[i] / 0.1)
        p = np.clip(xi + CAPTURE_GAIN * (xi - stand_y), lo, hi) * blend + p_off * (1.0 - blend) - corr[i]
        ys[i], ps[i] = y, p
        acc = w2[i] * (y - p)
        v += acc * dt
        y += v * dt
    ys = ys + (stand_y - ys[-1]) * smoothstep((t - 0.6 * span) / (0.4 * span))
    after = t_frames > 0
    out = np.full(u.shape, np.nan)
    out[after] = np.interp(t_frames[after], t, ys)
    return out, np.interp(np.clip(t_frames, 0.0, span), t, ps)


def _cop_error(model, pose, zs, knee, ankle, u, com_y, cop):
    """[m] (n,) fore-aft centre of pressure of the whole-body dynamics minus the pendulum's, after seat-off."""
    from .grf import dynamic_cop, required_wrench

    coords = np.stack([pose.coords(zs[k], knee[k], ankle[k]) for k in range(u.size)])
    position = np.stack([np.array([0.0, zs[k, 0], zs[k, 1]]) for k in range(u.size)])
    motion = Motion(u * DURATION, pose.model.coordinate_names, coords, position, _pelvis_rotation(zs[:, 2]))
    p, _free = dynamic_cop(*required_wrench(model, motion))
    # after seat-off, faded out where the final blend (not the pendulum) brings the body to rest
    fade = 1.0 - smoothstep((u - SEAT_OFF - 0.6 * (1.0 - SEAT_OFF)) / (0.4 * (1.0 - SEAT_OFF)))
    return np.where(u > SEAT_OFF, p[:, 1] - cop, 0.0) * fade


def _hermite5(start, end: float, v, span: float):
    """Quintic in v in [0, 1] from ``start`` = (value, d/du, d2/du2) (u = v * span + const) to ``end`` at rest."""
    y0, d1, d2 = start[0], start[1] * span, start[2] * span**2
    dy = end - y0
    h0 = 1 - 10 * v**3 + 15 * v**4 - 6 * v**5
    h1 = v - 6 * v**3 + 8 * v**4 - 3 * v**5
    h2 = 0.5 * v**2 - 1.5 * v**3 + 1.5 * v**4 - 0.5 * v**5
    return y0 + dy * (1.0 - h0) + d1 * h1 + d2 * h2


def _profiles(u, knee0):
    """Knee and ankle angles [rad] over the movement fraction ``u`` (seated until :data:`SEAT_OFF`)."""
    v = np.clip((u - SEAT_OFF) / (1.0 - SEAT_OFF), 0.0, 1.0)
    knee = knee0 * (1.0 - rise_profile(v, *KNEE_PROFILE))
    a0 = np.radians(SEATED_ANKLE_DEG)
    ankle = a0 * (1.0 - rise_profile(v / 0.8)) + np.radians(ANKLE_BUMP_DEG) * _bump(v, 0.2)
    return knee, ankle


def seat_and_feet_share(u) -> np.ndarray:
    """Fraction of the load on the feet over the movement fraction ``u``: :data:`SEATED_FEET_SHARE` -> 1 (C2) by
    seat-off, 1 after it."""
    x = (np.asarray(u, float) - LOADING_START * SEAT_OFF) / ((1.0 - LOADING_START) * SEAT_OFF)
    return SEATED_FEET_SHARE + (1.0 - SEATED_FEET_SHARE) * smoothstep(x)


def seat_points(model, motion: Motion, seat_height_m: float) -> np.ndarray:
    """[m] (n, 3) seat reference point: below the midpoint of the hip centres, on the seat surface."""
    import mujoco

    from ..dynamics.kinematics import states_from_motion

    m = model.model
    d = mujoco.MjData(m)
    qpos = states_from_motion(model, motion).qpos
    ids = [model.body_id("femur_r"), model.body_id("femur_l")]
    out = np.empty((motion.n_frames, 3))
    for k in range(motion.n_frames):
        d.qpos[:] = qpos[k]
        mujoco.mj_kinematics(m, d)
        out[k] = d.xpos[ids].mean(axis=0)
    out[:, 2] = seat_height_m
    return out


def sit_to_stand_kinematics(model, n_frames: int, *, reverse: bool = False,
                            seat_height_m: float = DEFAULT_SEAT_HEIGHT_M) -> Motion:
    """Sitting -> upright (or, with ``reverse``, upright -> sitting), ``n_frames`` frames, no loads yet."""
    feet = feet_in_stance(model)
    knee0 = _seated_knee(model, feet, float(seat_height_m))
    u = np.linspace(0.0, 1.0, n_frames)
    knee, ankle = _profiles(u, knee0)
    pose = _Pose(model, feet)
    stand_pos = feet["r"] - NEUTRAL_FOOT @ poses_in_pelvis(model, pose.base[None], ("calcn_r",))[1][0, 0]
    z = np.zeros(7)
    z[:2] = stand_pos[1:]
    sole = sole_of(model, "r")
    heel, toe = ((feet["r"] + NEUTRAL_FOOT @ np.array([x, 0.0, 0.0]))[1] for x in (sole.heel[0], sole.toe[0]))
    lean_deg = _lean_for_capture(pose, z, knee0, ankle[0], heel - CAPTURE_MARGIN * np.sign(heel - toe))

    def tilt_at(x):
        lean = np.radians(lean_deg) * _bump(x / LEAN_END, LEAN_PEAK / LEAN_END)
        return -lean * (1.0 - LUMBAR_SHARE) if pose.lumbar is not None else -lean

    seated = u <= SEAT_OFF + 1e-12
    zs = np.empty((n_frames, 7))
    for k in range(n_frames - 1, -1, -1):  # from standing back to sitting, warm-started; the seated frames' tilt
        z = pose.solve(z, knee[k], ankle[k], tilt_at(u[k]))  # is the prescribed lean
        zs[k] = z
    # seat-off: centre of mass fore-aft position and velocity of the seated phase (per unit u)
    h = 1e-3
    z_off = pose.solve(zs[seated][-1], knee0, ankle[0], tilt_at(SEAT_OFF))
    cs = [pose.com(pose.solve(z_off, knee0, ankle[0], tilt_at(SEAT_OFF - j * h)), knee0, ankle[0]) for j in range(3)]
    y_off, v_off = cs[0][1], (3 * cs[0][1] - 4 * cs[1][1] + cs[2][1]) / (2 * h)
    a_off = (cs[0][1] - 2 * cs[1][1] + cs[2][1]) / h**2
    after = np.flatnonzero(~seated)
    stand_y = pose.com(zs[-1], 0.0, 0.0)[1]
    com_y = _hermite5((y_off, v_off, a_off), stand_y, np.clip((u - SEAT_OFF) / COM_SETTLE, 0.0, 1.0), COM_SETTLE)
    correction, cop = np.zeros(n_frames), None
    tilts = np.array([tilt_at(x) for x in u])
    for it in range(BALANCE_ITERATIONS + 1):
        z = z_off.copy()
        z[2] = ankle[0]
        for k in after:  # after seat-off the centre of mass follows its path (the ankle solved), from seat-off
            z = pose.solve_ankle(z, knee[k], tilts[k], com_y[k])
            zs[k] = z
            ankle[k] = z[2]
            zs[k, 2] = tilts[k]
            z = z.copy()
        if it == BALANCE_ITERATIONS:
            break
        com = np.stack([pose.com(zs[k], knee[k], ankle[k]) for k in range(n_frames)])
        if it > 0:
            correction = correction + _cop_error(model, pose, zs, knee, ankle, u, com_y, cop)
        com_y, cop = _balanced_path(u, com[:, 2], y_off, v_off, a_off, stand_y, (toe, heel), correction)
    coords = np.stack([pose.coords(zs[k], knee[k], ankle[k]) for k in range(n_frames)])
    position = np.stack([np.array([0.0, zs[k, 0], zs[k, 1]]) for k in range(n_frames)])
    rot = _pelvis_rotation(zs[:, 2])
    if reverse:
        coords, position, rot = coords[::-1], position[::-1], rot[::-1]
    name = "stand-to-sit" if reverse else "sit-to-stand"
    k_off = int(np.argmin(np.abs(u - SEAT_OFF)))
    return Motion(u * DURATION, model.coordinate_names, coords, position, rot, (), name,
                  f"built-in {name} (msk.motions.sit_to_stand; seat {seat_height_m:.3f} m, seated knee "
                  f"{np.degrees(knee0):.1f} deg, peak trunk lean {lean_deg:.1f} deg, seat-off hip flexion "
                  f"{np.degrees(zs[k_off, 3]):.1f} deg)", 100.0 * u)

