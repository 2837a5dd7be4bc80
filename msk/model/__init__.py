"""The musculoskeletal model: MyoLeg (myo-sim) composed with MjSpec, the restored hip wraps, subject scaling,
anatomical frames and muscle-path geometry.

Modules: :mod:`.compose` (MyoLeg + project pieces, :class:`MskModel`, the knee coupling and the analysis model),
:mod:`.wrapping` (Rajagopal hip wrap cylinders), :mod:`.scaling` (``--mass/--height``), :mod:`.frames` (pelvis,
femur, Bergmann frames and the cup axis), :mod:`.muscle_paths` (lengths and their Jacobian).
"""

from .compose import (
    LAI2017_GLMAX_SLACK_SHIFT,
    PELVIS_BODY,
    ROOT_BODY,
    ROOT_DOF_NAMES,
    SIDES,
    AnalysisIndex,
    ImplantConfig,
    KneeCoupling,
    MskModel,
    analysis_index,
    build_model,
    default_model,
    knee_coupling,
    load_myoleg_spec,
    model_from_xml,
    subtree_mask,
)
from .frames import cup_axis_in_pelvis
from .scaling import SubjectScale

__all__ = ["load_myoleg_spec", "build_model", "model_from_xml", "default_model", "MskModel", "ImplantConfig",
           "KneeCoupling", "AnalysisIndex", "knee_coupling", "analysis_index", "subtree_mask", "cup_axis_in_pelvis",
           "SubjectScale", "ROOT_DOF_NAMES", "SIDES", "ROOT_BODY", "PELVIS_BODY", "LAI2017_GLMAX_SLACK_SHIFT"]
