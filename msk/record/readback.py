"""Read a replay (.rrd) or blueprint (.rbl) back with rerun's own reader, as plain Python values per entity.

For checks and tests: ``read_replay(path)["/plots/hip_force_bw/world"].frames["Scalars:scalars"]`` is the list of
per-frame values, in frame order. Duration/timestamp timelines come back as integer nanoseconds.
"""

from __future__ import annotations

import os
from dataclasses import dataclass, field

import numpy as np
import pyarrow as pa
import rerun as rr

__all__ = ["EntityData", "read_replay"]


@dataclass
class EntityData:
    """static: component -> value (the last static write); frames: column -> per-row values, sorted by ``frame``
    when that timeline exists (timeline columns included)."""

    static: dict = field(default_factory=dict)
    frames: dict = field(default_factory=dict)


def read_replay(path: str | os.PathLike[str], *, blueprint: bool = False) -> dict[str, EntityData]:
    """Entity path (with leading '/') -> EntityData, from the first recording (or blueprint) store in ``path``."""
    reader = rr.chunk.RrdReader(path)
    stores = reader.blueprints() if blueprint else reader.recordings()
    if not stores:
        raise ValueError(f"{path}: no {'blueprint' if blueprint else 'recording'} store")
    out: dict[str, EntityData] = {}
    for chunk in reader.stream(store=stores[0]):
        entry = out.setdefault(chunk.entity_path, EntityData())
        batch = chunk.to_record_batch()
        rows = {}
        for name, column in zip(batch.schema.names, batch.columns):
            if name == "rerun.controls.RowId":
                continue
            if pa.types.is_duration(column.type) or pa.types.is_timestamp(column.type):
                column = column.cast(pa.int64())  # nanoseconds (to_pylist would round to microseconds)
            rows[name] = column.to_pylist()
        if chunk.is_static:
            entry.static.update({k: v[-1] for k, v in rows.items()})
        else:
            for k, v in rows.items():
                entry.frames.setdefault(k, []).extend(v)
    for entry in out.values():
        if "frame" in entry.frames:
            order = np.argsort(entry.frames["frame"], kind="stable")
            entry.frames = {k: [v[i] for i in order] for k, v in entry.frames.items()}
    return out
