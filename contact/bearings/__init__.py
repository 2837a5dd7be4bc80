"""Bearings built on :mod:`contact.kernel`: the THA liner (with its cup placement and the liner paper's literal
methods) and the natural hip (parametric hip, cartilage DEA, analytic hip stress)."""

from .cartilage import CartilageSeries, cartilage_contact_history, cartilage_law, solve_cartilage
from .cartilage_model import CartilageModel, build_cartilage_from_meshes, build_natural_cartilage, load_cartilage
from .hip_frame import pelvis_to_hip_matrix
from .hipstress import HipStressCase, HipStressSeries, hip_stress, hip_stress_case, hipstress_history
from .liner import Liner, LinerGeometry, build_liner, import_liner, liner_contact_history
from .literal import solve_frame_1d, solve_history_1d
from .methods import solve_history
from .natural_hip import NaturalHip
from .placement import cup_axis_in_pelvis, forces_pelvis_to_liner, pelvis_from_liner

__all__ = ["LinerGeometry", "Liner", "build_liner", "import_liner", "liner_contact_history", "solve_history"]
__all__ += ["cup_axis_in_pelvis", "pelvis_from_liner", "forces_pelvis_to_liner", "solve_frame_1d", "solve_history_1d"]
__all__ += ["NaturalHip", "pelvis_to_hip_matrix", "CartilageModel", "CartilageSeries", "build_natural_cartilage"]
__all__ += ["build_cartilage_from_meshes", "load_cartilage", "solve_cartilage", "cartilage_contact_history"]
__all__ += ["cartilage_law", "HipStressCase", "HipStressSeries", "hip_stress", "hip_stress_case", "hipstress_history"]
