"""contact: bearing-surface contact mechanics (DEA liner and cartilage, analytic hip stress); no MuJoCo.

Two layers: :mod:`contact.kernel` (laws, spring bed, solver, frame loop, results, meshes, height maps) and
:mod:`contact.bearings` (liner, cup placement, literal methods, natural hip, cartilage, hip stress), which imports
the kernel and never the other way round; :mod:`contact.errors` is shared. ``import contact`` loads the errors and
the kernel; the bearing names below are loaded on first use (so ``import contact.kernel`` stays bearing-free).
"""

import importlib

from .errors import ContactError, DegenerateLawError, GeometryError, LoadError, MeshError
from .kernel import (
    UHMWPE_E,
    UHMWPE_NU,
    ContactSeries,
    FrameSolution,
    LinearLaw,
    LiteralCartilageLaw,
    LogLaw,
    OverlapModel,
    PowerLaw,
    RadialHeightMap,
    SecantStiffeningLaw,
    SeriesLaw,
    SolveStatus,
    SphereGap,
    SphereSurface,
    SpringBed,
    SpringLaw,
    TangentStiffeningLaw,
    confined_modulus,
    layered_law,
    literal_cartilage_law,
    series_pressure,
    solve_frame,
)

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


def __getattr__(name: str):
    """The bearing names of __all__, imported from :mod:`contact.bearings` on first use (then cached)."""
    if name in __all__:
        value = getattr(importlib.import_module(".bearings", __name__), name)
        globals()[name] = value
        return value
    raise AttributeError(f"module 'contact' has no attribute {name!r}")


def __dir__() -> list[str]:
    return sorted(set(globals()) | set(__all__))
