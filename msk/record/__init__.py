"""Recording: rerun replays (.rrd + blueprint), PNG plots, per-frame tables (.csv/.sto) and summary.json.

Consumes results; never imported by a pipeline stage. Importing this package imports neither MuJoCo
(``msk.record.mujoco_scene`` does) nor matplotlib (``msk.record.plots`` does).
"""

from .adapters import contact_inputs, hip_force_inputs, reserve_scalars, world_from_contact_on_pelvis
from .blueprint import replay_blueprint, write_blueprint
from .colormap import PressureScale, nice_ceiling
from .rerun_log import record_replay
from .scene import BodyPoses, MusclePaths, SceneMesh
from .sinks import ReplayError, ReplayWriteError, ViewerError, check_spawn, check_viewer
from .tables import read_csv, read_sto, write_csv, write_sto, write_summary_json

__all__ = [
    "record_replay",
    "check_viewer",
    "check_spawn",
    "ReplayError",
    "ReplayWriteError",
    "ViewerError",
    "replay_blueprint",
    "write_blueprint",
    "PressureScale",
    "nice_ceiling",
    "BodyPoses",
    "MusclePaths",
    "SceneMesh",
    "hip_force_inputs",
    "reserve_scalars",
    "contact_inputs",
    "world_from_contact_on_pelvis",
    "write_csv",
    "write_sto",
    "read_csv",
    "read_sto",
    "write_summary_json",
]
