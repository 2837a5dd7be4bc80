"""The motion value every stage consumes: kinematics of the model plus ground reactions, SI, MuJoCo world frame.

Frames
------
* ``world``: MuJoCo's world, z up. MyoLeg stands facing **-y**, with its right side toward **-x**.
  OpenSim's ground (x forward, y up, z right) maps onto it by ``WORLD_FROM_OPENSIM`` (readers convert once,
  at import; nothing downstream sees y-up data).
* ``pelvis``: the pelvis body frame of the model, which for MyoLeg coincides with OpenSim's pelvis frame
  (x anterior, y superior, z right). ``pelvis_rotation[k] @ v_in_pelvis == v_in_world``.

A :class:`Motion` holds positions only; velocities and accelerations are derived by the inverse-dynamics
stage (``msk.signal``), so every source (built-in, files) is treated alike.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from .errors import MotionFormatError

__all__ = ["WORLD_FROM_OPENSIM", "GroundReaction", "Motion"]

#: Rotation taking a vector in OpenSim's ground frame (x fwd, y up, z right) to MuJoCo world for MyoLeg
#: (forward = -y, up = +z, right = -x). ``v_world = WORLD_FROM_OPENSIM @ v_opensim``.
WORLD_FROM_OPENSIM = np.array([[0.0, 0.0, -1.0], [-1.0, 0.0, 0.0], [0.0, 1.0, 0.0]])


def _as_array(name: str, value, shape_tail: tuple[int, ...], n: int | None, source: str | None) -> np.ndarray:
    arr = np.array(value, dtype=np.float64, copy=True)
    if arr.ndim != 1 + len(shape_tail) or arr.shape[1:] != shape_tail or (n is not None and arr.shape[0] != n):
        want = ("n_frames" if n is None else str(n),) + tuple(str(s) for s in shape_tail)
        raise MotionFormatError(f"{name} has shape {arr.shape}, expected ({', '.join(want)})", path=source)
    bad = ~np.isfinite(arr.reshape(arr.shape[0], -1)).all(axis=1)
    if bad.any():
        raise MotionFormatError(f"{name} is not finite (NaN or inf)", path=source, frame=int(np.flatnonzero(bad)[0]))
    arr.setflags(write=False)
    return arr


@dataclass(frozen=True)
class GroundReaction:
    """Ground reaction on one foot, everything in the world frame.

    force: [N], shape (n_frames, 3), force of the ground on the foot.
    point: [m], shape (n_frames, 3), centre of pressure (point of application).
    torque: [N m], shape (n_frames, 3), free torque about ``point`` (usually vertical only).
    body: model body the load is applied to (e.g. ``"calcn_r"``).
    """

    body: str
    force: np.ndarray
    point: np.ndarray
    torque: np.ndarray

    def __post_init__(self) -> None:
        f = _as_array(f"ground reaction force on {self.body}", self.force, (3,), None, None)
        n = f.shape[0]
        object.__setattr__(self, "force", f)
        object.__setattr__(self, "point", _as_array(f"centre of pressure on {self.body}", self.point, (3,), n, None))
        object.__setattr__(self, "torque", _as_array(f"free torque on {self.body}", self.torque, (3,), n, None))

    @property
    def n_frames(self) -> int:
        return int(self.force.shape[0])

    def select(self, index) -> GroundReaction:
        return GroundReaction(self.body, self.force[index], self.point[index], self.torque[index])


@dataclass(frozen=True)
class Motion:
    """A prescribed motion of the model.

    time: [s], shape (n,), strictly increasing.
    coordinate_names: names of the model's independent joint coordinates (MyoLeg / Rajagopal names,
        e.g. ``"hip_flexion_r"``, ``"knee_angle_l"``); the pelvis is given separately.
    coordinates: [rad or m], shape (n, len(coordinate_names)).
    pelvis_position: [m], shape (n, 3), origin of the pelvis body in the world frame.
    pelvis_rotation: shape (n, 3, 3), ``world_from_pelvis`` rotation matrices.
    ground_reactions: one :class:`GroundReaction` per loaded foot (may be empty).
    name: label used in reports; ``source``: file(s) or built-in generator it came from.
    cycle_percent: optional, shape (n,), % of the gait / movement cycle for each frame.
    """

    time: np.ndarray
    coordinate_names: tuple[str, ...]
    coordinates: np.ndarray
    pelvis_position: np.ndarray
    pelvis_rotation: np.ndarray
    ground_reactions: tuple[GroundReaction, ...] = ()
    name: str = "motion"
    source: str = ""
    cycle_percent: np.ndarray | None = field(default=None)

    def __post_init__(self) -> None:
        src = self.source or None
        t = np.array(self.time, dtype=np.float64, copy=True)
        if t.ndim != 1 or t.size < 1:
            raise MotionFormatError(f"time must be a 1-D array with at least one frame, got shape {t.shape}", path=src)
        if not np.isfinite(t).all():
            raise MotionFormatError("time is not finite", path=src, frame=int(np.flatnonzero(~np.isfinite(t))[0]))
        dt = np.diff(t)
        if (dt <= 0).any():
            k = int(np.flatnonzero(dt <= 0)[0]) + 1
            raise MotionFormatError(f"time is not strictly increasing ({t[k - 1]!r} then {t[k]!r})", path=src, frame=k)
        t.setflags(write=False)
        n = t.size
        names = tuple(str(s) for s in self.coordinate_names)
        if len(set(names)) != len(names):
            dup = sorted({s for s in names if names.count(s) > 1})
            raise MotionFormatError(f"duplicated coordinate names {dup}", path=src)
        object.__setattr__(self, "time", t)
        object.__setattr__(self, "coordinate_names", names)
        object.__setattr__(self, "coordinates", _as_array("coordinates", self.coordinates, (len(names),), n, src))
        object.__setattr__(self, "pelvis_position", _as_array("pelvis_position", self.pelvis_position, (3,), n, src))
        rot = _as_array("pelvis_rotation", self.pelvis_rotation, (3, 3), n, src)
        err = np.abs(np.einsum("nij,nkj->nik", rot, rot) - np.eye(3)).max(axis=(1, 2))
        det = np.linalg.det(rot)
        if (err > 1e-6).any() or (det < 0).any():
            k = int(np.flatnonzero((err > 1e-6) | (det < 0))[0])
            raise MotionFormatError("pelvis_rotation is not a proper rotation matrix", path=src, frame=k)
        object.__setattr__(self, "pelvis_rotation", rot)
        grfs = tuple(self.ground_reactions)
        for g in grfs:
            if not isinstance(g, GroundReaction):
                raise TypeError(f"ground_reactions must hold GroundReaction values, got {type(g).__name__}")
            if g.n_frames != n:
                raise MotionFormatError(f"ground reaction on {g.body} has {g.n_frames} frames, motion has {n}",
                                        path=src)
        object.__setattr__(self, "ground_reactions", grfs)
        if self.cycle_percent is not None:
            pct = _as_array("cycle_percent", np.asarray(self.cycle_percent)[:, None], (1,), n, src)[:, 0]
            object.__setattr__(self, "cycle_percent", pct)

    @property
    def n_frames(self) -> int:
        return int(self.time.size)

    def coordinate(self, name: str) -> np.ndarray:
        """Values of one coordinate, shape (n,); raises :class:`UnknownCoordinateError` for a missing name."""
        from .errors import UnknownCoordinateError

        try:
            return self.coordinates[:, self.coordinate_names.index(name)]
        except ValueError:
            raise UnknownCoordinateError(name, self.coordinate_names) from None

    def ground_reaction(self, body: str) -> GroundReaction | None:
        for g in self.ground_reactions:
            if g.body == body:
                return g
        return None

    def select(self, index) -> Motion:
        """Frames ``index`` (slice or integer array) of this motion."""
        idx = np.arange(self.n_frames)[index]
        return Motion(self.time[idx], self.coordinate_names, self.coordinates[idx], self.pelvis_position[idx],
                      self.pelvis_rotation[idx], tuple(g.select(idx) for g in self.ground_reactions), self.name,
                      self.source, None if self.cycle_percent is None else self.cycle_percent[idx])
