"""msk: musculoskeletal side of the hip-contact pipeline (motion -> model -> ID -> SO -> joint reactions)."""

from .errors import (
    InfeasibleFrameError,
    MotionFormatError,
    MotionParameterError,
    MskError,
    NoContactError,
    OutputExistsError,
    UnknownCoordinateError,
    UnknownNameError,
)

__all__ = [
    "MskError",
    "MotionFormatError",
    "UnknownNameError",
    "UnknownCoordinateError",
    "InfeasibleFrameError",
    "NoContactError",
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

#: Where each public name lives. Nothing is imported up front, so that ``import msk`` (and ``msk --help``) is
#: instant and loads neither mujoco, scipy nor casadi; a name's module is imported on first use.
_LAZY = {
    **{n: ".dynamics.inverse_dynamics" for n in ("JointLoads", "inverse_dynamics")},
    **{n: ".io.convert" for n in ("MYOLEG_COORDINATES", "MotionWarning", "load_opensim_motion",
                                  "write_opensim_motion")},
    **{n: ".dynamics.joint_reaction" for n in ("HipReaction", "JointReactions", "KneeReaction", "joint_reactions",
                                               "reaction_maps")},
    **{n: ".dynamics.kinematics" for n in ("States", "states_from_motion")},
    **{n: ".model" for n in ("ImplantConfig", "MskModel", "build_model", "default_model", "SubjectScale")},
    **{n: ".motion" for n in ("WORLD_FROM_OPENSIM", "GroundReaction", "Motion")},
    **{n: ".motions" for n in ("BUILTIN_MOTIONS", "builtin_motion")},
    "simulate": ".pipeline",
    "SimulationResult": ".pipeline",
    "build_muscle_problem": ".dynamics.muscle_problem",
}


def __getattr__(name: str):
    if name in _LAZY:
        import importlib

        value = getattr(importlib.import_module(_LAZY[name], __name__), name)
        globals()[name] = value
        return value
    raise AttributeError(f"module 'msk' has no attribute {name!r}")


def __dir__():
    return sorted(set(globals()) | set(__all__))
