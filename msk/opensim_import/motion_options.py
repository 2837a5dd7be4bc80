"""Reading OpenSim motion files for an imported model: :func:`msk.io.convert.load_opensim_motion` defaults to MyoLeg's
coordinates, bodies and ranges; :func:`opensim_motion_options` gives those of any :class:`~msk.model.MskModel`."""

from __future__ import annotations

import mujoco

__all__ = ["opensim_motion_options"]


def opensim_motion_options(model) -> dict:
    """``load_opensim_motion`` keyword arguments for ``model`` (an :class:`~msk.model.MskModel`): its coordinates,
    every body an ExternalForce may name, and each coordinate's joint range [rad or m] (the MJCF keeps OpenSim's
    ranges, limited or not) for the reader's range check."""
    m = model.model
    bodies = tuple(n for n in (mujoco.mj_id2name(m, mujoco.mjtObj.mjOBJ_BODY, b) for b in range(1, m.nbody)) if n)
    ranges = {c: (float(m.jnt_range[model.joint_id(c)][0]), float(m.jnt_range[model.joint_id(c)][1]))
              for c in model.coordinate_names}
    return {"model_coordinates": model.coordinate_names, "model_bodies": bodies, "coordinate_ranges": ranges}
