"""Plausibility checks with loud notes instead of silently wrong results: the scale of a hip force history given
to ``msk liner``, and the pelvis residuals of a simulation.

Force histories:

A hip contact force in daily activities lies between about 0.2 and 10 body weights (Bergmann et al. 2016,
PLoS ONE 11:e0155612: 2-4 BW walking and rising, up to ~8-9 BW stumbling); a person weighs roughly 300-1500 N.
So the median magnitude of a history in newtons tells its likely unit:

* with a known body weight W: a median under 0.2 W or over 10 W is implausible; the note names the unit that
  would make it plausible (kN if x1000 fits, %BW if x W/100 fits, BW if x W fits);
* without one: a median under 250 N or over 15 kN is implausible (over a walking or rising cycle the median hip
  force is about 1 BW or more: 250 N is half the weight of a 50 kg person, 15 kN ten times that of 150 kg), with
  the same unit guesses for a 75 kg reference person. A %BW file read as newtons (median ~100-250) and a kN file
  (median ~1-3) both fall below it.

An all-zero history is refused (it has no contact to solve), non-finite values are refused by the readers.
"""

from __future__ import annotations

import warnings

import numpy as np

from .errors import MotionFormatError

__all__ = ["ForceUnitWarning", "check_force_history", "REFERENCE_WEIGHT_N", "BW_RANGE", "ResidualWarning",
           "check_residuals", "RESIDUAL_FORCE_SHARE", "RESIDUAL_MOMENT_SHARE"]

#: [N] a 75 kg reference person, for guesses when no body weight is given
REFERENCE_WEIGHT_N = 75.0 * 9.81
#: plausible median hip force, multiples of body weight
BW_RANGE = (0.2, 10.0)
_LIMITS_N = (250.0, 15000.0)


class ForceUnitWarning(UserWarning):
    """A force history whose scale is implausible for a hip in newtons; names the likely unit."""


def _guess(median_n: float, weight_n: float) -> str | None:
    lo, hi = BW_RANGE
    for label, factor in (("kN", 1000.0), ("%BW", weight_n / 100.0), ("multiples of BW", weight_n)):
        if lo * weight_n <= median_n * factor <= hi * weight_n:
            return label
    return None


def check_force_history(force_n: np.ndarray, *, source: str, body_weight_n: float | None = None) -> list[str]:
    """Notes on a force history [N] (n, 3) (also issued as :class:`ForceUnitWarning`); refuses an all-zero one."""
    magnitude = np.linalg.norm(np.asarray(force_n, dtype=float), axis=1)
    if not np.any(magnitude > 0.0):
        raise MotionFormatError("every force in the history is zero: there is no contact to solve", path=source)
    median = float(np.median(magnitude))
    weight = REFERENCE_WEIGHT_N if body_weight_n is None else float(body_weight_n)
    if body_weight_n is not None:
        lo, hi = BW_RANGE[0] * weight, BW_RANGE[1] * weight
        scale = f"{median / weight:.3g} body weights of {weight:.0f} N"
    else:
        lo, hi = _LIMITS_N
        scale = f"{median:.4g} N"
    notes = []
    if not lo <= median <= hi:
        guess = _guess(median, weight)
        unit = f"; is it in {guess}?" if guess else ""
        notes.append(f"{source}: the median hip force is {scale}, outside the plausible {lo:.0f}-{hi:.0f} N for a "
                     f"person{unit} (columns are read as newtons; give --body-weight for a %BW file)")
    for note in notes:
        warnings.warn(note, ForceUnitWarning, stacklevel=2)
    return notes


#: Residual guidance (Hicks et al. 2015, J Biomech Eng 137:020905, "Is my model good enough?", as in OpenSim's RRA
#: documentation): peak residual force under 5 % of the peak external force, residual moment under 1 % of the peak
#: external force times the centre-of-mass height. Here the body weight stands for the peak external force of
#: walking and rising (which is 1-1.3 BW), so the thresholds are a little stricter than the published ones.
RESIDUAL_FORCE_SHARE = 0.05
RESIDUAL_MOMENT_SHARE = 0.01


class ResidualWarning(UserWarning):
    """Pelvis residuals beyond the guidance: the kinematics and ground reactions do not agree with the model."""


def check_residuals(result, model, *, source: str) -> list[str]:
    """Notes (also :class:`ResidualWarning`) when a simulation's pelvis residuals exceed the guidance above.

    result: :class:`msk.pipeline.SimulationResult`; model: its :class:`msk.model.MskModel` (for the centre-of-mass
    height, read at the first frame).
    """
    import mujoco

    weight = float(result.body_weight)
    data = mujoco.MjData(model.model)
    data.qpos[:] = result.states.qpos[0]
    mujoco.mj_kinematics(model.model, data)
    mujoco.mj_comPos(model.model, data)
    com_height = float(data.subtree_com[0][2])
    force = np.linalg.norm(result.residual_force, axis=1)
    moment = np.linalg.norm(result.residual_moment, axis=1)
    notes = []
    f_lim, m_lim = RESIDUAL_FORCE_SHARE * weight, RESIDUAL_MOMENT_SHARE * weight * com_height
    if force.max(initial=0.0) > f_lim:
        k = int(np.argmax(force))
        notes.append(f"{source}: pelvis residual force reaches {force[k]:.0f} N ({100 * force[k] / weight:.1f} % of "
                     f"body weight) at t = {result.time[k]:.3f} s, beyond the {100 * RESIDUAL_FORCE_SHARE:.0f} % "
                     f"guidance ({f_lim:.0f} N): kinematics, ground reactions and the model's mass do not agree "
                     "(scale the model with --mass, or check the files)")
    if moment.max(initial=0.0) > m_lim:
        k = int(np.argmax(moment))
        notes.append(f"{source}: pelvis residual moment reaches {moment[k]:.0f} N m at t = {result.time[k]:.3f} s, "
                     f"beyond the guidance of {100 * RESIDUAL_MOMENT_SHARE:.0f} % of body weight x centre-of-mass "
                     f"height ({m_lim:.1f} N m)")
    for note in notes:
        warnings.warn(note, ResidualWarning, stacklevel=2)
    return notes
