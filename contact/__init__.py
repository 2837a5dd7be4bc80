"""contact: bearing-surface contact mechanics (DEA liner and cartilage, analytic hip stress); no MuJoCo."""

from .errors import ContactError, DegenerateLawError, GeometryError, LoadError, MeshError

__all__ = ["ContactError", "DegenerateLawError", "MeshError", "LoadError", "GeometryError"]
