"""contact: bearing-surface contact mechanics (DEA liner and cartilage, analytic hip stress); no MuJoCo."""

from .cartilage import (
    CartilageModel,
    CartilageSeries,
    build_cartilage_from_meshes,
    build_natural_cartilage,
    cartilage_contact_history,
    cartilage_law,
    load_cartilage,
    solve_cartilage,
)
from .errors import ContactError, DegenerateLawError, GeometryError, LoadError, MeshError
from .heightmap import RadialHeightMap, SphereSurface
from .hipstress import HipStressCase, HipStressSeries, hip_stress, hip_stress_case, hipstress_history
from .laws import (
    UHMWPE_E,
    UHMWPE_NU,
    LinearLaw,
    LiteralCartilageLaw,
    LogLaw,
    PowerLaw,
    SecantStiffeningLaw,
    SpringLaw,
    TangentStiffeningLaw,
    confined_modulus,
    literal_cartilage_law,
)
from .liner import Liner, LinerGeometry, build_liner, import_liner, liner_contact_history
from .literal import solve_frame_1d, solve_history_1d
from .natural_hip import NaturalHip, pelvis_to_hip_matrix
from .placement import cup_axis_in_pelvis, forces_pelvis_to_liner, pelvis_from_liner
from .series import ContactSeries, FrameSolution, SolveStatus
from .series_law import SeriesLaw, layered_law, series_pressure
from .solver import OverlapModel, SphereGap, SpringBed, solve_frame, solve_history

__all__ = ["ContactError", "DegenerateLawError", "MeshError", "LoadError", "GeometryError"]
# laws, solver, results (liner helper)
__all__ += ["UHMWPE_E", "UHMWPE_NU", "SpringLaw", "confined_modulus", "LinearLaw", "LogLaw", "SecantStiffeningLaw"]
__all__ += ["TangentStiffeningLaw", "PowerLaw", "LiteralCartilageLaw", "literal_cartilage_law"]
__all__ += ["OverlapModel", "SpringBed", "SphereGap", "solve_frame", "solve_history"]
__all__ += ["SolveStatus", "FrameSolution", "ContactSeries"]
# THA liner
__all__ += ["LinerGeometry", "Liner", "build_liner", "import_liner", "liner_contact_history"]
__all__ += ["cup_axis_in_pelvis", "pelvis_from_liner", "forces_pelvis_to_liner", "solve_frame_1d", "solve_history_1d"]
# natural hip: cartilage DEA and the analytic hip-stress model (cartilage helper)
__all__ += ["NaturalHip", "pelvis_to_hip_matrix", "CartilageModel", "CartilageSeries", "build_natural_cartilage"]
__all__ += ["build_cartilage_from_meshes", "load_cartilage", "solve_cartilage", "cartilage_contact_history"]
__all__ += ["cartilage_law", "SeriesLaw", "layered_law", "series_pressure", "RadialHeightMap", "SphereSurface"]
__all__ += ["HipStressCase", "HipStressSeries", "hip_stress", "hip_stress_case", "hipstress_history"]
