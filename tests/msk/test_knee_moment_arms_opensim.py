"""Every muscle crossing the right knee: knee-flexion moment arm of the model as the project builds it (MyoLeg with
its knee hinges moved to Rajagopal's knee centre, msk.model.OPENSIM_KNEE_CENTRE_IN_TIBIA_R) against OpenSim 4.6 on
Rajagopal 2016.

Oracle: two implementations of the same geometry must agree. Tolerance 2 mm: MyoLeg's knee translations and
patella motion are polynomial fits of OpenSim's splines; the quadriceps, which run over the patella, differ by up
to 1.8 mm (20 deg), everything else by < 1 mm (lengths within 0.3 mm, scripts/hip_moment_arms_deep_flexion.py
--knee). With the hinges at the tibia origin, where MyoLeg has them, the hamstrings' arms were 5-9 mm too large
at 10-60 deg and their lengths 9-13 mm short at 90-110 deg.
Left out, and stated here: full extension (knee 0, the end of both models' range, where the fits part: quadriceps
up to 5 mm, gasmed 7 mm), and the gastrocnemii below 20 deg, where their paths leave the femoral condyle wrap at
a different angle (gasmed 14.7 vs 18.6 mm at 10 deg).
Poses: knee flexion 10..110 deg by 10, hip flexion 0 and 105 deg (walking, the seat-off of rising from a chair).
"""

from __future__ import annotations

import math

import mujoco
import numpy as np
import pytest
from opensim_child import opensim_or_child

from msk.model import default_model

POSES = [{"hip_flexion_r": h, "knee_angle_r": k} for h in (0.0, 105.0) for k in np.arange(10.0, 111.0, 10.0)]
TOL_M = 2e-3


def _mujoco_arms(model, muscles) -> np.ndarray:
    """[m] (n_pose, n_muscle) -dL/d(knee_angle_r) (OpenSim's sign), knee coupling included (finite differences)."""
    m = model.model
    d = mujoco.MjData(m)
    ids = [model.muscle_id(n) for n in muscles]
    root_q = model.coupling.root_q
    i = model.coordinate_index("knee_angle_r")

    def lengths(coords):
        d.qpos[:] = model.full_qpos(m.qpos0[None, root_q:root_q + 7], coords[None])[0]
        mujoco.mj_kinematics(m, d)
        mujoco.mj_comPos(m, d)
        mujoco.mj_tendon(m, d)
        mujoco.mj_transmission(m, d)
        return d.actuator_length[ids] / m.actuator_gear[ids, 0]

    out = np.zeros((len(POSES), len(ids)))
    h = 1e-6
    for k, pose in enumerate(POSES):
        coords = np.zeros(len(model.coordinate_names))
        for name, deg in pose.items():
            coords[model.coordinate_index(name)] = math.radians(deg)
        up, down = coords.copy(), coords.copy()
        up[i] += h
        down[i] -= h
        out[k] = -(lengths(up) - lengths(down)) / (2 * h)
    return out


@pytest.mark.reference
def test_knee_moment_arms_of_every_knee_muscle_match_opensim(reference_dir, request):
    osim = opensim_or_child(request)
    if osim is None:
        return
    model = default_model()
    muscles = list(model.muscles_crossing("knee_r"))
    osim.Logger.setLevelString("error")
    om = osim.Model(str(reference_dir / "rajagopal2016" / "Rajagopal2016.osim"))
    state = om.initSystem()
    coords = om.getCoordinateSet()
    paths = [om.getMuscles().get(n) for n in muscles]
    theirs = np.zeros((len(POSES), len(muscles)))
    for k, pose in enumerate(POSES):
        for name, deg in pose.items():
            coords.get(name).setValue(state, math.radians(deg), False)
        om.assemble(state)
        om.realizePosition(state)
        theirs[k] = [p.computeMomentArm(state, coords.get("knee_angle_r")) for p in paths]
    ours = _mujoco_arms(model, muscles)
    err = np.abs(ours - theirs)
    knee = np.array([p["knee_angle_r"] for p in POSES])
    for j, name in enumerate(muscles):
        if name.startswith("gas"):
            err[knee < 20.0, j] = 0.0
    worst = np.unravel_index(np.argmax(err), err.shape)
    assert err.max() < TOL_M, (f"{muscles[worst[1]]} at {POSES[worst[0]]}: ours {ours[worst] * 1e3:.2f} mm, "
                               f"OpenSim {theirs[worst] * 1e3:.2f} mm")
    assert len(muscles) >= 12  # hamstrings, gracilis, sartorius, TFL, quadriceps, gastrocnemii
