"""Level walking, one stride from heel strike of the studied leg to its next heel strike.

Construction
------------
1. Joint curves from :mod:`msk.motions.gait_curves` (studied leg at phase u, the other leg at u - 0.5), pelvis
   orientation from the pattern's pelvis angles (mirrored when the studied leg is the left one).
2. **Planted feet.** Each foot in stance rolls without slip on its rocker sole (:mod:`msk.motions.foot`); with
   the pelvis orientation and the leg's forward kinematics (MuJoCo) this fixes the pelvis position relative to
   that foot's floor contact, ``P_foot(u)``.
3. **Loop closure in double support.** Both feet are on the floor, so the two foot-based pelvis positions must
   differ only by the constant vector between the two footprints. Textbook curves do not close exactly, so small
   smooth corrections (Fourier series, order 6) are added to hip flexion, hip adduction, knee and ankle (the same
   correction on both legs, half a cycle apart, keeping the gait symmetric) by regularised Gauss-Newton on the
   double-support mismatch. The pelvis is the smooth-weighted mean of the foot-based positions in double support.
4. The stride length comes out of the kinematics; the cycle period is stride / speed.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from scipy.interpolate import CubicSpline

from ..motion import WORLD_FROM_OPENSIM, Motion
from .curves import smoothstep
from .fk import euler_pelvis, full_coordinates, poses_in_pelvis
from .foot import roll, sole_of
from .gait_curves import LEG_CURVES, GaitPattern

__all__ = ["GaitKinematics", "gait_kinematics", "gait_motion_kinematics", "CORRECTED"]

CORRECTED = ("hip_flexion", "hip_adduction", "knee_angle", "ankle_angle")
_ORDER = 6
_REG = 0.01  # [m/rad] regularisation: 1 rad of correction costs like 1 cm RMS of foot mismatch
_ACC = 2e-3  # [s^2] weight of the RMS forward pelvis acceleration (1 m/s^2 RMS ~ 2 mm of mismatch)
_FD = 1e-6  # [rad] finite-difference step for the contact-point Jacobian


@dataclass(frozen=True)
class GaitKinematics:
    """A solved stride on the fine grid ``u`` (phase, cycles).

    coordinates: [rad] (n, 14) model coordinates (textbook curves + closure corrections + flat-foot ankle fix).
    pelvis_position: [m] (n, 3) world; world_from_pelvis (n, 3, 3); stride: [m] (3,) world displacement per cycle.
    period: [s]; side/other: studied and contralateral side; stance: stance fraction.
    feet_contact_world: side -> (n, 3) world position of the foot's rolling contact point (nan in swing).
    weight: (n,) share of the load on the studied foot (smooth in double support).
    mismatch: [m] largest double-support disagreement of the two foot-based pelvis positions after closure.
    """

    u: np.ndarray
    coordinates: np.ndarray
    pelvis_position: np.ndarray
    world_from_pelvis: np.ndarray
    stride: np.ndarray
    period: float
    side: str
    other: str
    stance: float
    mismatch: float
    weight: np.ndarray


def _basis(u: np.ndarray) -> np.ndarray:
    cols = [np.ones_like(u)]
    for k in range(1, _ORDER + 1):
        cols += [np.cos(2 * np.pi * k * u), np.sin(2 * np.pi * k * u)]
    return np.stack(cols, axis=1)


def foot_pitch(world_from_calcn: np.ndarray) -> np.ndarray:
    """[rad] (n,) foot pitch (toes up positive) in the calcn sagittal plane, as the sole sees it."""
    down = -world_from_calcn[:, 2, :]
    return np.arctan2(-down[:, 0], -down[:, 1])


def flat_window(u: np.ndarray, pattern: GaitPattern) -> np.ndarray:
    """1 while the foot is flat (after the heel rocker, before heel-off), 0 elsewhere; C2 edges."""
    u = np.mod(u, 1.0)
    rise = smoothstep((u - 0.02) / 0.08)
    heel_off = pattern.stance - 0.37  # heel rise begins in terminal stance (~25 % slow, ~22 % fast)
    fall = smoothstep((u - heel_off) / 0.2)
    return rise * (1.0 - fall)


def _offset_free(e: np.ndarray) -> np.ndarray:
    """Double-support mismatch less the (free) horizontal offset between the footprints; both are on the floor."""
    out = e.copy()
    out[:, :2] -= e[:, :2].mean(axis=0)
    return out


def _pelvis_rotation(pattern: GaitPattern, u: np.ndarray, side: str) -> np.ndarray:
    sign = 1.0 if side == "r" else -1.0
    return WORLD_FROM_OPENSIM @ euler_pelvis(np.radians(pattern.tilt(u)), np.radians(sign * pattern.list_(u)),
                                             np.radians(sign * pattern.rotation(u)))


class _Stride:
    """Evaluates foot-based pelvis positions for a correction vector (private helper of the solver)."""

    def __init__(self, model, pattern: GaitPattern, side: str, n: int) -> None:
        self.model, self.pattern, self.side = model, pattern, side
        self.other = "l" if side == "r" else "r"
        self.n = n
        self.u = np.arange(n) / n
        self.rp = _pelvis_rotation(pattern, self.u, side)
        self.soles = {s: sole_of(model, s) for s in (side, self.other)}
        self.b = {side: _basis(self.u), self.other: _basis(self.u - 0.5)}
        self.half = n // 2
        self.n_st = int(round(pattern.stance * n))
        self.ds = np.arange(0, self.n_st - self.half + 1)  # first double support, frames of u
        self.bodies = (f"calcn_{side}", f"calcn_{self.other}")
        ds_len = pattern.stance - 0.5
        self.weight = np.where(self.u < 0.5, smoothstep(self.u / ds_len), 1.0 - smoothstep((self.u - 0.5) / ds_len))
        self.flat = {side: flat_window(self.u, pattern), self.other: flat_window(self.u - 0.5, pattern)}

    def coords(self, x: np.ndarray) -> np.ndarray:
        named = {}
        for s, shift in ((self.side, 0.0), (self.other, 0.5)):
            for name in LEG_CURVES:
                named[f"{name}_{s}"] = np.radians(self.pattern.leg[name](self.u - shift))
            for j, name in enumerate(CORRECTED):
                named[f"{name}_{s}"] = named[f"{name}_{s}"] + self.b[s] @ x[j]
        coords = full_coordinates(self.model, named, self.n)
        return coords + self.flat_foot_fix(coords)

    def flat_foot_fix(self, coords: np.ndarray) -> np.ndarray:
        """Ankle change that holds each foot's pitch at zero in mid-stance (foot flat), smoothly windowed."""
        fix = np.zeros_like(coords)
        for _ in range(3):
            rot, _pos = poses_in_pelvis(self.model, coords + fix, self.bodies)
            for k, s in enumerate(self.bodies):
                sd = s[-1]
                psi = foot_pitch(self.rp @ rot[:, k])
                col = self.model.coordinate_index(f"ankle_angle_{sd}")
                fix[:, col] -= psi * self.flat[sd]
        return fix

    def stance_frames(self, s: str) -> np.ndarray:
        start = 0 if s == self.side else self.half
        return (start + np.arange(self.n_st + 1)) % self.n

    def evaluate(self, x: np.ndarray):
        """Foot-based pelvis positions (relative to each footprint), contact points and FK for corrections x."""
        coords = self.coords(x)
        rot, pos = poses_in_pelvis(self.model, coords, self.bodies)
        out = {}
        for k, s in enumerate(self.bodies):
            sd = s[-1]
            idx = self.stance_frames(sd)
            world_from_calcn = self.rp[idx] @ rot[idx, k]
            c, calcn_pos = roll(self.soles[sd], world_from_calcn, np.zeros(2))
            pel = calcn_pos - np.einsum("nij,nj->ni", self.rp[idx], pos[idx, k])
            out[sd] = (idx, pel, c)
        return coords, out

    def mismatch(self, out) -> tuple[np.ndarray, np.ndarray]:
        """Double-support disagreements e1 (studied leg leading) and e2 (other leading), each (n_ds, 3)."""
        ps, po = out[self.side][1], out[self.other][1]
        e1 = ps[self.ds] - po[self.ds + self.half]
        e2 = po[self.ds] - ps[self.ds + self.half]
        return e1, e2

    def jacobian(self, coords: np.ndarray, out) -> tuple[np.ndarray, np.ndarray]:
        """Jacobians (Gauss-Newton, contact point held fixed on the sole) of the double-support mismatch
        (offset-free, shape (2 m 3, nx)) and of the blended pelvis position (n, 3, nx) with respect to x."""
        g0, grads, c_of = {}, {}, {}
        for s in (self.side, self.other):
            idx, _, c = out[s]
            lookup = np.zeros(self.n, int)
            lookup[idx] = np.arange(idx.size)
            c_of[s] = c[lookup]
            grads[s] = np.zeros((self.n, 3, len(CORRECTED)))
        rot, pos = poses_in_pelvis(self.model, coords, self.bodies)
        for k, s in enumerate(self.bodies):
            g0[s[-1]] = pos[:, k] + np.einsum("nij,nj->ni", rot[:, k], c_of[s[-1]])
        for j, name in enumerate(CORRECTED):
            pert = coords.copy()
            for s in (self.side, self.other):
                pert[:, self.model.coordinate_index(f"{name}_{s}")] += _FD
            rot, pos = poses_in_pelvis(self.model, pert, self.bodies)
            for k, s in enumerate(self.bodies):
                g = pos[:, k] + np.einsum("nij,nj->ni", rot[:, k], c_of[s[-1]])
                grads[s[-1]][:, :, j] = (g - g0[s[-1]]) / _FD
        # P_foot = contact - R_p g  ->  dP/dq = -R_p dg/dq, and dq/dx = basis
        dp = {s: (-np.einsum("nij,njk->nik", self.rp, grads[s]))[:, :, :, None] * self.b[s][:, None, None, :]
              for s in grads}
        dp = {s: v.reshape(self.n, 3, -1) for s, v in dp.items()}
        e1 = dp[self.side][self.ds] - dp[self.other][self.ds]
        e2 = dp[self.other][self.ds + self.half] - dp[self.side][self.ds + self.half]
        jac = np.stack([e1, e2])
        horiz = np.array([1.0, 1.0, 0.0])[:, None]
        mean1, mean2 = e1.mean(axis=0) * horiz, e2.mean(axis=0) * horiz
        jac[:, :, :2] -= jac[:, :, :2].mean(axis=1, keepdims=True)  # free horizontal footprint offset
        # footprints: x_other_prev = mean(e1), x_other = -mean(e2), stride = x_other - x_other_prev
        offs = np.where((self.u < 0.5)[:, None, None], mean1[None], -mean2[None])
        w = self.weight[:, None, None]
        dpel = w * dp[self.side] + (1.0 - w) * (dp[self.other] + offs)
        ddrift = dpel - self.u[:, None, None] * (-mean2 - mean1)[None]
        return jac.reshape(-1, jac.shape[-1]), ddrift

    def assemble(self, out, e1: np.ndarray, e2: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """World pelvis position (n, 3) blended from the foot-based positions, and the stride vector (3,)."""
        x_side = np.zeros(3)  # studied footprint at the origin at u = 0
        x_other_prev = x_side + e1.mean(0) * [1.0, 1.0, 0.0]  # e1 = x_other_prev - x_side
        x_other = x_side - e2.mean(0) * [1.0, 1.0, 0.0]  # e2 = x_side - x_other
        pel_s = np.zeros((self.n, 3))
        idx, ps, _ = out[self.side]
        pel_s[idx] = x_side + ps
        pel_o = np.zeros((self.n, 3))
        idx, po, _ = out[self.other]
        first = idx < self.half  # the other foot's stance that wraps into the start of this cycle
        pel_o[idx[~first]] = x_other + po[~first]
        pel_o[idx[first]] = x_other_prev + po[first]
        w = self.weight[:, None]
        return w * pel_s + (1.0 - w) * pel_o, x_other - x_other_prev


def _second_difference(n: int) -> np.ndarray:
    d = -2.0 * np.eye(n) + np.eye(n, k=1) + np.eye(n, k=-1)
    d[0, -1] = d[-1, 0] = 1.0
    return d


def gait_kinematics(model, pattern: GaitPattern, side: str = "r", *, n: int = 600,
                    iterations: int = 10) -> GaitKinematics:
    """Solve one stride of ``pattern`` on ``model`` (an :class:`~msk.model.MskModel`); see the module docstring."""
    st = _Stride(model, pattern, side, n)
    nb = 2 * _ORDER + 1
    x = np.zeros((len(CORRECTED), nb))
    weight = 1.0 / np.sqrt(2 * st.ds.size)
    reg = _REG * np.sqrt(np.concatenate([[1.0], np.repeat(np.arange(1, _ORDER + 1) ** 2, 2)]))
    reg = np.tile(reg, len(CORRECTED))
    d2 = _second_difference(n)

    def residual(x):
        coords, out = st.evaluate(x)
        e1, e2 = st.mismatch(out)
        pelvis, stride = st.assemble(out, e1, e2)
        period = float(np.linalg.norm(stride[:2]) / pattern.speed)
        acc_scale = _ACC * (n / period) ** 2 / np.sqrt(n)  # RMS pelvis acceleration [m/s^2] times _ACC [s^2]
        drift = pelvis - np.outer(st.u, stride)
        r = np.concatenate([np.concatenate([_offset_free(e1).ravel(), _offset_free(e2).ravel()]) * weight,
                            (d2 @ drift[:, 1]) * acc_scale, reg * x.ravel()])
        return r, coords, out, acc_scale

    r, coords, out, acc_scale = residual(x)
    damping = 1e-3
    for _ in range(iterations):
        jm, jp = st.jacobian(coords, out)
        jac = np.vstack([jm * weight, (d2 @ jp[:, 1, :]) * acc_scale,
                         np.diag(reg)])
        for _try in range(6):  # Levenberg-Marquardt: accept only steps that lower the cost
            lhs = jac.T @ jac + damping * np.diag(np.diag(jac.T @ jac))
            step = -np.linalg.solve(lhs, jac.T @ r)
            r_new, c_new, o_new, a_new = residual(x + step.reshape(x.shape))
            if r_new @ r_new < r @ r:
                x, r, coords, out, acc_scale = x + step.reshape(x.shape), r_new, c_new, o_new, a_new
                damping = max(damping / 3.0, 1e-6)
                break
            damping *= 10.0
        else:
            break
        if np.abs(step).max() < 1e-6:
            break
    coords, out = st.evaluate(x)
    e1, e2 = st.mismatch(out)
    mismatch = float(max(np.abs(_offset_free(e1)).max(), np.abs(_offset_free(e2)).max()))
    pelvis, stride = st.assemble(out, e1, e2)
    period = float(np.linalg.norm(stride[:2]) / pattern.speed)
    return GaitKinematics(st.u, coords, pelvis, st.rp, stride, period, side, st.other, pattern.stance, mismatch,
                          st.weight)


def _periodic(u: np.ndarray, values: np.ndarray) -> CubicSpline:
    """Periodic cubic spline through ``values`` (n, k) on phases ``u`` (uniform on [0, 1), 1 excluded)."""
    return CubicSpline(np.append(u, 1.0), np.vstack([values, values[:1]]), axis=0, bc_type="periodic")


def gait_motion_kinematics(model, pattern: GaitPattern, side: str, n_frames: int) -> tuple[Motion, GaitKinematics]:
    """The stride as a :class:`Motion` without ground reactions, ``n_frames`` from heel strike to heel strike."""
    gk = gait_kinematics(model, pattern, side)
    u = np.linspace(0.0, 1.0, n_frames)
    pelvis = _periodic(gk.u, gk.pelvis_position - np.outer(gk.u, gk.stride))(u) + np.outer(u, gk.stride)
    coords = _periodic(gk.u, gk.coordinates)(u)
    motion = Motion(time=u * gk.period, coordinate_names=model.coordinate_names, coordinates=coords,
                    pelvis_position=pelvis, pelvis_rotation=_pelvis_rotation(pattern, u, side),
                    name=pattern.name, source=f"built-in {pattern.name} (msk.motions.gait)",
                    cycle_percent=100.0 * u)
    return motion, gk
