"""The upper body's forward kinematics against OpenSim 4.6 on Rajagopal2016 (in its own module: casadi, which the
other upper-body tests load, clashes with OpenSim's in one process; see opensim_child.py)."""

from __future__ import annotations

import mujoco
import numpy as np
import pytest
from opensim_child import opensim_or_child

from msk.model import default_model
from msk.model.upper_body import ARM_SEGMENTS, UPPER_BODY_COORDINATES, UPPER_BODY_RANGES

ARM_BODIES = tuple(f"{b}_{s}" for s in "rl" for b in ARM_SEGMENTS)


def _in_pelvis(mm, d, point_world):
    p = mm.body_id("pelvis")
    return d.xmat[p].reshape(3, 3).T @ (np.asarray(point_world) - d.xpos[p])


@pytest.mark.reference
def test_arm_poses_match_opensim_at_any_lumbar_and_arm_angles(reference_dir, request):
    """Forward kinematics against OpenSim 4.6 on Rajagopal2016: origin and three axis points of every arm body in
    the pelvis frame, for random values of all 13 coordinates (rotation order, axes, signs, mirroring)."""
    osim = opensim_or_child(request)
    if osim is None:
        return
    osim.Logger.setLevelString("error")
    om = osim.Model(str(reference_dir / "rajagopal2016" / "Rajagopal2016.osim"))
    state = om.initSystem()
    coords, bodies = om.getCoordinateSet(), om.getBodySet()
    pelvis = bodies.get("pelvis")
    rng = np.random.default_rng(11)
    points = np.array([[0.0, 0.0, 0.0], [0.1, 0.0, 0.0], [0.0, 0.1, 0.0], [0.0, 0.0, 0.1]])
    whole = default_model()
    m = whole.model
    d = mujoco.MjData(m)
    for _ in range(4):
        q = np.zeros(len(whole.coordinate_names))
        for name in UPPER_BODY_COORDINATES:
            lo, hi = UPPER_BODY_RANGES[name]
            q[whole.coordinate_index(name)] = rng.uniform(max(lo, -1.0), min(hi, 1.0))
            coords.get(name).setValue(state, float(q[whole.coordinate_index(name)]), False)
        om.realizePosition(state)
        d.qpos[:] = whole.full_qpos(m.qpos0[None, :7], q[None])[0]
        mujoco.mj_kinematics(m, d)
        for name in ARM_BODIES:
            b = bodies.get(name)
            theirs = np.array([[p.get(i) for i in range(3)] for p in
                               (b.findStationLocationInAnotherFrame(state, osim.Vec3(*pt), pelvis) for pt in points)])
            i = whole.body_id(name)
            ours = [_in_pelvis(whole, d, d.xpos[i] + d.xmat[i].reshape(3, 3) @ pt) for pt in points]
            np.testing.assert_allclose(ours, theirs, atol=1e-9, err_msg=name)
