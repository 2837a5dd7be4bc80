"""Entity paths and timelines of a replay (documented in :mod:`msk.record.rerun_log`)."""

from __future__ import annotations

__all__ = [
    "ENTITY_WORLD",
    "ENTITY_BODIES",
    "ENTITY_MUSCLES",
    "ENTITY_HIP_FORCE",
    "ENTITY_CONTACT",
    "ENTITY_CONTACT_SURFACE",
    "ENTITY_COLORBAR",
    "ENTITY_PLOTS",
    "ENTITY_HIP_FORCE_PLOT",
    "ENTITY_SUMMARY",
    "TIMELINES",
]

ENTITY_WORLD = "world"
ENTITY_BODIES = "world/bodies"
ENTITY_MUSCLES = "world/muscles"
ENTITY_HIP_FORCE = "world/hip_force"
ENTITY_CONTACT = "world/contact"
ENTITY_CONTACT_SURFACE = "world/contact/surface"
ENTITY_COLORBAR = "world/contact/colorbar"
ENTITY_PLOTS = "plots"
ENTITY_HIP_FORCE_PLOT = "plots/hip_force_bw/world"
ENTITY_SUMMARY = "summary"
TIMELINES = ("frame", "time", "cycle_pct")
