"""MyoLeg's editable spec from the myo-sim package, and the one MuJoCo warning its loading raises (silenced)."""

from __future__ import annotations

import contextlib
import warnings

import mujoco

__all__ = ["MYOLEG_NAME", "load_myoleg_spec", "quiet_empty_prefix_warning"]

MYOLEG_NAME = "myolegs"
_EMPTY_PREFIX = "Attaching a spec with an empty prefix"


@contextlib.contextmanager
def quiet_empty_prefix_warning():
    """Silence MyoLeg's one known, harmless warning, in both of the forms MuJoCo emits it.

    myo-sim attaches its torso scaffold with an empty prefix and MuJoCo warns that the spec may not save; we never
    save the spec to XML. MuJoCo raises it as a Python ``UserWarning`` and also through its C warning handler,
    which by default prints to stderr and appends to ``MUJOCO_LOG.TXT`` in the user's working folder. Any other
    C-level warning is passed on as a Python ``RuntimeWarning``.
    """
    previous = mujoco.get_mju_user_warning()

    def handler(message: str) -> None:
        if _EMPTY_PREFIX not in message:
            warnings.warn(f"MuJoCo: {message}", RuntimeWarning, stacklevel=2)

    mujoco.set_mju_user_warning(handler)
    try:
        with warnings.catch_warnings():
            warnings.filterwarnings("ignore", message=_EMPTY_PREFIX)
            yield
    finally:
        mujoco.set_mju_user_warning(previous)


def load_myoleg_spec() -> mujoco.MjSpec:
    """MyoLeg's editable spec from the myo-sim package (80 muscles, both legs, rigid torso; ~75 kg)."""
    import myo_sim

    with quiet_empty_prefix_warning():
        return myo_sim.load_spec(MYOLEG_NAME)


