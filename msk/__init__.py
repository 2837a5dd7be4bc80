"""msk: musculoskeletal side of the hip-contact pipeline (motion -> model -> ID -> SO -> joint reactions)."""

from .dynamics.inverse_dynamics import JointLoads, inverse_dynamics
from .dynamics.joint_reaction import HipReaction, JointReactions, KneeReaction, joint_reactions, reaction_maps
from .dynamics.kinematics import States, states_from_motion
from .errors import (
    InfeasibleFrameError,
    MotionFormatError,
    MotionParameterError,
    MskError,
    OutputExistsError,
    UnknownCoordinateError,
    UnknownNameError,
)
from .io.convert import MYOLEG_COORDINATES, MotionWarning, load_opensim_motion, write_opensim_motion
from .model import ImplantConfig, MskModel, SubjectScale, build_model, default_model
from .motion import WORLD_FROM_OPENSIM, GroundReaction, Motion
from .motions import BUILTIN_MOTIONS, builtin_motion

__all__ = [
    "MskError",
    "MotionFormatError",
    "UnknownNameError",
    "UnknownCoordinateError",
    "InfeasibleFrameError",
    "OutputExistsError",
    "MotionParameterError",
    "Motion",
    "GroundReaction",
    "WORLD_FROM_OPENSIM",
    "BUILTIN_MOTIONS",
    "builtin_motion",
    "MotionWarning",
    "MYOLEG_COORDINATES",
    "load_opensim_motion",
    "write_opensim_motion",
    "MskModel",
    "ImplantConfig",
    "build_model",
    "default_model",
    "SubjectScale",
    "States",
    "states_from_motion",
    "JointLoads",
    "inverse_dynamics",
    "build_muscle_problem",
    "reaction_maps",
    "joint_reactions",
    "HipReaction",
    "KneeReaction",
    "JointReactions",
    "SimulationResult",
    "simulate",
]

#: Names whose modules import the static-optimisation solver (casadi): loaded on first use, so that
#: ``import msk`` stays light and does not depend on casadi's shared libraries.
_LAZY = {"simulate": ".pipeline", "SimulationResult": ".pipeline",
         "build_muscle_problem": ".dynamics.muscle_problem"}


def __getattr__(name: str):
    if name in _LAZY:
        import importlib

        value = getattr(importlib.import_module(_LAZY[name], __name__), name)
        globals()[name] = value
        return value
    raise AttributeError(f"module 'msk' has no attribute {name!r}")
