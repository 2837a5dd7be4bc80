"""msk: musculoskeletal side of the hip-contact pipeline (motion -> model -> ID -> SO -> joint reactions)."""

from .errors import (
    InfeasibleFrameError,
    MotionFormatError,
    MskError,
    OutputExistsError,
    UnknownCoordinateError,
    UnknownNameError,
)
from .io.convert import MYOLEG_COORDINATES, MotionWarning, load_opensim_motion, write_opensim_motion
from .motion import WORLD_FROM_OPENSIM, GroundReaction, Motion

__all__ = [
    "MskError",
    "MotionFormatError",
    "UnknownNameError",
    "UnknownCoordinateError",
    "InfeasibleFrameError",
    "OutputExistsError",
    "Motion",
    "GroundReaction",
    "WORLD_FROM_OPENSIM",
    "MotionWarning",
    "MYOLEG_COORDINATES",
    "load_opensim_motion",
    "write_opensim_motion",
]
