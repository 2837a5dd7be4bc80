"""Recording: rerun replays (.rrd + blueprint), PNG plots, per-frame tables (.csv/.sto) and summary.json.

Consumes results; never imported by a pipeline stage. Importing this package does not import MuJoCo
(``msk.record.mujoco_scene`` does, on demand).
"""

from .blueprint import replay_blueprint, write_blueprint
from .colormap import PressureScale, nice_ceiling
from .rerun_log import record_replay
from .scene import BodyPoses, MusclePaths, SceneMesh

__all__ = [
    "record_replay",
    "replay_blueprint",
    "write_blueprint",
    "PressureScale",
    "nice_ceiling",
    "BodyPoses",
    "MusclePaths",
    "SceneMesh",
]
