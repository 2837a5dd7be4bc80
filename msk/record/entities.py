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
    "TIMELINE_CYCLE",
    "CYCLE_TIMELINE_SCALE",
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
#: sequence timeline of the cycle in hundredths of a percent (5050 == 50.50 %): rerun timelines are integer
#: sequences or times; a duration would read as "+50.5s" and whole percents would merge frames of long runs.
TIMELINE_CYCLE = "cycle_pct_x100"
CYCLE_TIMELINE_SCALE = 100
TIMELINES = ("frame", "time", TIMELINE_CYCLE)
