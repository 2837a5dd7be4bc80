"""Model composition: MyoLeg (myo-sim) plus the project's own MJCF pieces, edited with mujoco.MjSpec.

(Minimal loader; the model-composition work extends this module without changing ``load_myoleg_spec``.)
"""

from __future__ import annotations

import warnings

import mujoco

__all__ = ["load_myoleg_spec"]

MYOLEG_NAME = "myolegs"


def load_myoleg_spec() -> mujoco.MjSpec:
    """MyoLeg's editable spec from the myo-sim package (80 muscles, both legs, rigid torso; ~75 kg)."""
    import myo_sim

    with warnings.catch_warnings():
        # myo-sim attaches its torso scaffold with an empty prefix and warns that the spec may not save;
        # we never save the spec to XML, so the warning carries no information here.
        warnings.filterwarnings("ignore", message="Attaching a spec with an empty prefix")
        return myo_sim.load_spec(MYOLEG_NAME)
