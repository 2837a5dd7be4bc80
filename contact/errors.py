"""One error family for the contact side."""

from __future__ import annotations

__all__ = ["ContactError", "DegenerateLawError", "MeshError", "LoadError", "GeometryError"]


class ContactError(Exception):
    """Base class of every error raised by :mod:`contact`."""


class DegenerateLawError(ContactError):
    """A spring law has no elastic equilibrium (e.g. the cartilage paper's literal nonlinear factor)."""


class MeshError(ContactError):
    """An imported or generated surface is unusable (holes, inconsistent or inverted normals, wrong facing)."""


class LoadError(ContactError):
    """A force history is unusable (NaN, wrong shape) or a frame cannot be balanced (head through the layer)."""


class GeometryError(ContactError):
    """Geometric parameters are out of their physical range (clearance larger than the layer, thickness <= 0)."""
