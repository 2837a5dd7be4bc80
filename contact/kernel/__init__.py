"""The contact kernel: spring laws, the spring bed and its overlap models, the 3-D solver and the shared frame loop,
results, meshes and height maps. Knows nothing of liners, cartilage or hips (:mod:`contact.bearings` builds on it).
"""

from .bed import OverlapModel, SphereGap, SpringBed
from .frames import check_forces, solve_frames
from .heightmap import RadialHeightMap, SphereSurface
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
from .series import ContactSeries, FrameSolution, SolveStatus
from .series_law import SeriesLaw, layered_law, series_pressure
from .solver import solve_frame, solve_history_3d

__all__ = ["UHMWPE_E", "UHMWPE_NU", "SpringLaw", "confined_modulus", "LinearLaw", "LogLaw", "SecantStiffeningLaw"]
__all__ += ["TangentStiffeningLaw", "PowerLaw", "LiteralCartilageLaw", "literal_cartilage_law"]
__all__ += ["SeriesLaw", "layered_law", "series_pressure"]
__all__ += ["OverlapModel", "SpringBed", "SphereGap", "solve_frame", "solve_history_3d"]
__all__ += ["check_forces", "solve_frames", "SolveStatus", "FrameSolution", "ContactSeries"]
__all__ += ["RadialHeightMap", "SphereSurface"]
