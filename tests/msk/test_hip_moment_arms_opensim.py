"""Every muscle crossing the right hip: flexion, adduction and rotation moment arms of the model as the project builds
it (MyoLeg + the restored hip wraps) against OpenSim 4.6 on Rajagopal 2016, the model MyoLeg was converted from.

Oracle: two implementations of the same geometry (same origins, via points, wrap cylinders, knee kinematics) must
give the same moment arms. Tolerance 2 mm, from the known, documented differences between them: OpenSim's own
``computeMomentArm`` differs from its ``-dL/dq`` by up to 1 mm where glmax1 wraps (msk/wrapping.py); MyoLeg's
knee is a polynomial fit of OpenSim's knee splines (biarticular hip muscles differ by up to 0.7 mm at knee 90 deg);
the largest difference measured on this grid is 1.3 mm (glmax1 rotation at 110 deg). The defects this guards
against are an order larger: glmax1 without its wrap is 22 mm off at 90 deg flexion, and the suspected cause of the
sit-to-stand hip-rotation reserve, extensors with wrong-signed or oversized rotation/adduction arms in deep flexion,
would show as >= 10 mm (glmax1's rotation arm is 25.7 mm at 110 deg in OpenSim; a sign error doubles that).
Poses: hip flexion 0..110 deg by 10 with adduction and rotation 0, knee 0 and 90 deg.
(scripts/hip_moment_arms_deep_flexion.py prints the full table with passive forces.)
"""

from __future__ import annotations

import math

import mujoco
import numpy as np
import pytest
from opensim_child import opensim_or_child

from msk.model import default_model

AXES = ("hip_flexion_r", "hip_adduction_r", "hip_rotation_r")
POSES = [{"hip_flexion_r": f, "hip_adduction_r": 0.0, "hip_rotation_r": 0.0, "knee_angle_r": k}
         for k in (0.0, 90.0) for f in np.arange(0.0, 111.0, 10.0)]
TOL_M = 2e-3


def _mujoco_arms(model, muscles) -> np.ndarray:
    """[m] (n_pose, 3, n_muscle), -dL/dq (OpenSim's sign), knee coupling applied, root at qpos0."""
    m = model.model
    d = mujoco.MjData(m)
    ids = [model.muscle_id(n) for n in muscles]
    dofs = [m.jnt_dofadr[model.joint_id(a)] for a in AXES]
    root_q = model.coupling.root_q
    dense = np.zeros((m.nu, m.nv))
    out = np.zeros((len(POSES), 3, len(ids)))
    for k, pose in enumerate(POSES):
        coords = np.zeros(len(model.coordinate_names))
        for name, deg in pose.items():
            coords[model.coordinate_index(name)] = math.radians(deg)
        d.qpos[:] = model.full_qpos(m.qpos0[None, root_q:root_q + 7], coords[None])[0]
        mujoco.mj_kinematics(m, d)
        mujoco.mj_comPos(m, d)
        mujoco.mj_tendon(m, d)
        mujoco.mj_transmission(m, d)
        mujoco.mju_sparse2dense(dense, d.actuator_moment, d.moment_rownnz, d.moment_rowadr, d.moment_colind)
        out[k] = -(dense[ids][:, dofs] / m.actuator_gear[ids, 0:1]).T
    return out


@pytest.mark.reference
def test_hip_moment_arms_of_every_hip_muscle_match_opensim(reference_dir, request):
    osim = opensim_or_child(request)  # a fresh interpreter when casadi is already loaded
    if osim is None:
        return
    model = default_model()
    muscles = list(model.muscles_crossing("hip_r"))
    assert len(muscles) == 25  # Rajagopal 2016: 25 of its 40 muscles per leg cross the hip
    osim.Logger.setLevelString("error")
    om = osim.Model(str(reference_dir / "rajagopal2016" / "Rajagopal2016.osim"))
    state = om.initSystem()
    coords = om.getCoordinateSet()
    paths = [om.getMuscles().get(n) for n in muscles]
    theirs = np.zeros((len(POSES), 3, len(muscles)))
    for k, pose in enumerate(POSES):
        for name, deg in pose.items():
            coords.get(name).setValue(state, math.radians(deg), False)
        om.assemble(state)
        for name, deg in pose.items():
            assert abs(math.degrees(coords.get(name).getValue(state)) - deg) < 1e-3  # assembly accuracy
        om.realizePosition(state)
        theirs[k] = [[p.computeMomentArm(state, coords.get(a)) for p in paths] for a in AXES]
    ours = _mujoco_arms(model, muscles)
    err = np.abs(ours - theirs)
    worst = np.unravel_index(np.argmax(err), err.shape)
    assert err.max() < TOL_M, (f"{muscles[worst[2]]} {AXES[worst[1]]} at {POSES[worst[0]]}: "
                               f"ours {ours[worst] * 1e3:.2f} mm, OpenSim {theirs[worst] * 1e3:.2f} mm")
    # the deep-flexion sign flip of the upper gluteals is anatomy, and OpenSim's too: glmax1 rotates internally
    k110 = POSES.index({"hip_flexion_r": 110.0, "hip_adduction_r": 0.0, "hip_rotation_r": 0.0, "knee_angle_r": 90.0})
    j = muscles.index("glmax1_r")
    assert ours[k110, 2, j] > 0.02 and theirs[k110, 2, j] > 0.02
