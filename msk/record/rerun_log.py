"""Stream a simulated gait/motion to rerun: a `.rrd` replay file, a spawned viewer, or a running viewer.

Consumes plain arrays (documented per argument); never imported by a pipeline stage.

Entity paths (all static geometry logged once; per frame only transforms, colours, strips, arrows)::

    /world                          ViewCoordinates RIGHT_HAND_Z_UP (MuJoCo world, metres)          static
    /world/bodies/<body>            Transform3D world_from_body (translation + quaternion)          per frame
    /world/bodies/<body>/<mesh>     Transform3D body_from_mesh + Mesh3D (bone surface)              static
    /world/muscles                  LineStrips3D, one strip per muscle, coloured by activation      per frame
                                    (labels = muscle names, static, hidden by default)
    /world/hip_force                Arrows3D, force on the femoral head, tip at the head centre,    per frame
                                    length ``arrow_m_per_bw`` metres per body weight, label "<|F|> %BW"
    /world/contact                  Transform3D world_from_contact (identity when not given)        static/frame
    /world/contact/surface          Mesh3D of the liner/cartilage; vertex_colors per frame on a     static geometry,
                                    FIXED MPa scale (see colormap.PressureScale)                    colours per frame
    /world/contact/colorbar         Boxes3D legend beside the surface, labelled in MPa              static
    /plots/hip_force_bw/world       Scalars [Fx, Fy, Fz, |F|] in %BW (world frame)                   per frame
    /plots/<key>                    Scalars, one entity per ``scalars`` key (e.g. "pressure_mpa/peak")
    /summary                        TextDocument (markdown)                                         static

Timelines: ``frame`` (sequence 0..n-1), ``time`` (duration, seconds) and ``cycle_pct`` (duration timeline whose
*seconds* value is the percent of the cycle: rerun timelines are integers or times, and a duration keeps
fractional percents such as 50.5 exactly; the viewer shows it as "50.5s" meaning 50.5 %).
Scalars are sent in bulk with ``send_columns``; nothing is logged frame by frame in Python.

Standard ``scalars`` keys the shipped blueprint (assets/replay_blueprint.rbl) arranges: ``hip_force_bw/<frame>``
(e.g. ``hip_force_bw/bergmann``, shown with the world components), ``pressure_mpa/peak``, ``pressure_mpa/mean``,
``contact_area_pct``, ``reserves/<coordinate>``, ``residual/<name>``; any other key appears in "All series".
"""

from __future__ import annotations

import os
import uuid
from collections.abc import Mapping, Sequence
from pathlib import Path

import numpy as np
import pyarrow as pa
import rerun as rr

from ..errors import MskError
from ..io.atomic import atomic_path
from .colormap import PressureScale, activation_colors
from .scene import BodyPoses, MusclePaths

__all__ = [
    "record_replay",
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

_HIP_FORCE_RGBA = (255, 140, 0, 255)
_MUSCLE_RADIUS_M = 0.002


class _ArrowBatch:
    """A ready-made arrow array for ``rr.ComponentColumn`` (skips rerun's per-call numpy conversions)."""

    def __init__(self, array: pa.Array) -> None:
        self._array = array

    def as_arrow_array(self) -> pa.Array:
        return self._array


def _column(descriptor, array: pa.Array, counts: np.ndarray) -> rr.ComponentColumn:
    offsets = np.concatenate([[0], np.cumsum(counts)]).astype(np.int32)
    return rr.ComponentColumn(descriptor, _ArrowBatch(array), offsets=offsets)


def _vec3_array(points: np.ndarray) -> pa.Array:
    """(k, 3) -> arrow fixed_size_list<float32, 3> (rerun's Vec3D layout)."""
    flat = pa.array(np.ascontiguousarray(points, dtype=np.float32).ravel(), pa.float32())
    return pa.FixedSizeListArray.from_arrays(flat, 3)


def _check_frames(name: str, arr, n: int, tail: tuple) -> np.ndarray:
    a = np.asarray(arr, dtype=np.float64)
    if a.shape != (n, *tail):
        raise ValueError(f"{name}: expected shape {(n, *tail)}, got {a.shape}")
    return a


def _escape(name: str) -> str:
    return rr.escape_entity_path_part(name)


def _log_bodies(rec: rr.RecordingStream, idx: list[rr.TimeColumn], bodies: BodyPoses) -> None:
    n = bodies.n_frames
    for b, name in enumerate(bodies.names):
        quat_xyzw = bodies.world_quat_wxyz[:, b][:, [1, 2, 3, 0]]
        rec.send_columns(
            f"{ENTITY_BODIES}/{_escape(name)}",
            indexes=idx,
            columns=[
                _column(rr.Transform3D.descriptor_translation(), _vec3_array(bodies.world_position[:, b]), np.ones(n)),
                _column(
                    rr.Transform3D.descriptor_quaternion(),
                    pa.FixedSizeListArray.from_arrays(pa.array(quat_xyzw.astype(np.float32).ravel(), pa.float32()), 4),
                    np.ones(n),
                ),
            ],
            strict=True,
        )
    for mesh in bodies.meshes:
        path = f"{ENTITY_BODIES}/{_escape(mesh.body)}/{_escape(mesh.name)}"
        t = mesh.body_from_mesh
        rec.log(path, rr.Transform3D(translation=t[:3, 3], mat3x3=t[:3, :3]), static=True, strict=True)
        rec.log(
            path,
            rr.Mesh3D(
                vertex_positions=mesh.vertices.astype(np.float32),
                triangle_indices=mesh.faces.astype(np.uint32),
                vertex_normals=_vertex_normals(mesh.vertices, mesh.faces).astype(np.float32),
                albedo_factor=np.asarray(mesh.rgba, dtype=np.uint8),
            ),
            static=True,
            strict=True,
        )


def _vertex_normals(vertices: np.ndarray, faces: np.ndarray) -> np.ndarray:
    """Area-weighted vertex normals (unit; zero where a vertex touches no face)."""
    tri = vertices[faces]
    fn = np.cross(tri[:, 1] - tri[:, 0], tri[:, 2] - tri[:, 0])  # |fn| = 2 * area
    vn = np.zeros_like(vertices)
    for k in range(3):
        np.add.at(vn, faces[:, k], fn)
    norm = np.linalg.norm(vn, axis=1, keepdims=True)
    return np.divide(vn, norm, out=np.zeros_like(vn), where=norm > 0)


def _log_muscles(rec: rr.RecordingStream, idx: list[rr.TimeColumn], muscles: MusclePaths) -> None:
    n, m = muscles.n_frames, len(muscles.names)
    counts = muscles.counts()  # (n, m) points per strip
    valid = ~np.isnan(muscles.points).any(axis=-1)  # (n, m, k): a prefix of each path
    points = muscles.points[valid]  # (sum counts, 3) in frame, muscle, point order
    strip_offsets = np.concatenate([[0], np.cumsum(counts.ravel())]).astype(np.int32)
    strips = pa.ListArray.from_arrays(pa.array(strip_offsets, pa.int32()), _vec3_array(points))
    colors = pa.array(activation_colors(muscles.activation).ravel(), pa.uint32())
    per_frame = np.full(n, m)
    rec.send_columns(
        ENTITY_MUSCLES,
        indexes=idx,
        columns=[
            _column(rr.LineStrips3D.descriptor_strips(), strips, per_frame),
            _column(rr.LineStrips3D.descriptor_colors(), colors, per_frame),
        ],
        strict=True,
    )
    rec.log(
        ENTITY_MUSCLES,
        rr.LineStrips3D.from_fields(labels=list(muscles.names), radii=[_MUSCLE_RADIUS_M], show_labels=False),
        static=True,
        strict=True,
    )


def _log_hip_force(rec, idx, hip_force_bw: np.ndarray, origin: np.ndarray, arrow_m_per_bw: float) -> None:
    n = len(hip_force_bw)
    vectors = hip_force_bw * (arrow_m_per_bw / 100.0)
    magnitude = np.linalg.norm(hip_force_bw, axis=1)
    labels = pa.array([f"{f:.0f} %BW" for f in magnitude], pa.utf8())
    ones = np.ones(n)
    rec.send_columns(
        ENTITY_HIP_FORCE,
        indexes=idx,
        columns=[
            _column(rr.Arrows3D.descriptor_vectors(), _vec3_array(vectors), ones),
            _column(rr.Arrows3D.descriptor_origins(), _vec3_array(origin - vectors), ones),
            _column(rr.Arrows3D.descriptor_labels(), labels, ones),
        ],
        strict=True,
    )
    rec.log(ENTITY_HIP_FORCE, rr.Arrows3D.from_fields(colors=[_HIP_FORCE_RGBA], radii=[0.004]), static=True)
    rec.send_columns(
        ENTITY_HIP_FORCE_PLOT,
        indexes=idx,
        columns=rr.Scalars.columns(scalars=np.column_stack([hip_force_bw, magnitude])),
        strict=True,
    )
    names = ["Fx world", "Fy world", "Fz world", "|F|"]
    rec.log(ENTITY_HIP_FORCE_PLOT, rr.SeriesLines(names=names), static=True, strict=True)


def _face_to_vertex(faces: np.ndarray, n_vertices: int, face_values: np.ndarray, areas: np.ndarray) -> np.ndarray:
    """Area-weighted average of the faces around each vertex: (n, f) -> (n, v)."""
    import scipy.sparse as sp

    rows = faces.ravel()
    cols = np.repeat(np.arange(len(faces)), 3)
    w = sp.csr_matrix((np.repeat(areas, 3), (rows, cols)), shape=(n_vertices, len(faces)))
    total = np.asarray(w.sum(axis=1)).ravel()
    w = sp.diags(np.divide(1.0, total, out=np.zeros_like(total), where=total > 0)) @ w
    return np.asarray((w @ face_values.T).T)


def _log_contact(rec, idx, vertices, faces, face_pressure_pa, world_from_contact, scale, coloring) -> None:
    n = len(face_pressure_pa)
    tri = vertices[faces]
    if coloring == "face":  # unshared vertices: each face shows exactly its own pressure
        verts = tri.reshape(-1, 3)
        tris = np.arange(len(verts), dtype=np.uint32).reshape(-1, 3)
        colors = np.repeat(scale.colors(face_pressure_pa), 3, axis=1)  # (n, 3f)
    elif coloring == "vertex":  # shared vertices, smooth: area-weighted average of adjacent faces
        areas = 0.5 * np.linalg.norm(np.cross(tri[:, 1] - tri[:, 0], tri[:, 2] - tri[:, 0]), axis=1)
        verts, tris = vertices, faces.astype(np.uint32)
        colors = scale.colors(_face_to_vertex(faces, len(vertices), face_pressure_pa, areas))
    else:
        raise ValueError(f"pressure_coloring must be 'face' or 'vertex', got {coloring!r}")
    if world_from_contact.ndim == 2:
        rec.log(ENTITY_CONTACT, _transform(world_from_contact), static=True, strict=True)
    else:
        rec.send_columns(
            ENTITY_CONTACT,
            indexes=idx,
            columns=rr.Transform3D.columns(
                translation=world_from_contact[:, :3, 3], mat3x3=world_from_contact[:, :3, :3]
            ),
            strict=True,
        )
    rec.log(
        ENTITY_CONTACT_SURFACE,
        rr.Mesh3D(
            vertex_positions=verts.astype(np.float32),
            triangle_indices=tris,
            vertex_normals=_vertex_normals(verts, tris.astype(np.int64)).astype(np.float32),
        ),
        static=True,
        strict=True,
    )
    rec.send_columns(
        ENTITY_CONTACT_SURFACE,
        indexes=idx,
        columns=[
            _column(
                rr.Mesh3D.descriptor_vertex_colors(), pa.array(colors.ravel(), pa.uint32()), np.full(n, colors.shape[1])
            )
        ],
        strict=True,
    )
    _log_colorbar(rec, vertices, scale)


def _log_colorbar(rec, vertices: np.ndarray, scale: PressureScale, n_boxes: int = 16) -> None:
    """A vertical stack of coloured boxes beside the surface's bounding box, ticks labelled in MPa."""
    lo, hi = vertices.min(axis=0), vertices.max(axis=0)
    size = float(np.max(hi - lo)) or 0.05
    h = size / n_boxes
    x = hi[0] + 0.4 * size
    z = lo[2] + h * (np.arange(n_boxes) + 0.5)
    values_mpa = (np.arange(n_boxes) + 0.5) * scale.max_mpa / n_boxes
    labels = [""] * n_boxes
    for t in scale.ticks(5):  # label the box nearest each tick
        labels[int(np.clip(round(t / scale.max_mpa * n_boxes - 0.5), 0, n_boxes - 1))] = f"{t:g} MPa"
    colors = scale.colors(values_mpa * 1e6)
    rgba = np.stack([(colors >> s) & 0xFF for s in (24, 16, 8, 0)], axis=1).astype(np.uint8)
    rec.log(
        ENTITY_COLORBAR,
        rr.Boxes3D(
            centers=np.column_stack([np.full(n_boxes, x), np.full(n_boxes, 0.5 * (lo[1] + hi[1])), z]),
            half_sizes=np.tile([0.1 * size, 0.1 * size, 0.5 * h], (n_boxes, 1)),
            colors=rgba,
            labels=labels,
            fill_mode="solid",
        ),
        static=True,
        strict=True,
    )


def _transform(t: np.ndarray) -> rr.Transform3D:
    return rr.Transform3D(translation=t[:3, 3], mat3x3=t[:3, :3])


def _check_scalars(n: int, scalars: Mapping[str, np.ndarray], names: Mapping[str, Sequence[str]]) -> list:
    """[(entity path, (n, k) values, series names)] after checking shapes and names."""
    out = []
    for key, values in scalars.items():
        v = np.asarray(values, dtype=np.float64)
        if v.ndim == 1:
            v = v[:, None]
        if v.ndim != 2 or v.shape[0] != n:
            raise ValueError(f"scalars[{key!r}]: expected shape ({n},) or ({n}, k), got {np.shape(values)}")
        parts = [p for p in key.strip("/").split("/") if p]
        if not parts:
            raise ValueError(f"scalars: empty key {key!r}")
        path = f"{ENTITY_PLOTS}/" + "/".join(_escape(p) for p in parts)
        series = list(names.get(key, [parts[-1]] if v.shape[1] == 1 else []))
        if series and len(series) != v.shape[1]:
            raise ValueError(f"scalar_names[{key!r}]: {len(series)} names for {v.shape[1]} columns")
        out.append((path, v, series))
    return out


def _log_scalars(rec, idx, series: list) -> None:
    for path, v, names in series:
        rec.send_columns(path, indexes=idx, columns=rr.Scalars.columns(scalars=v), strict=True)
        if names:
            rec.log(path, rr.SeriesLines(names=names), static=True, strict=True)


def _grpc_url(address: str) -> str:
    """``host:port`` -> ``rerun+http://host:port/proxy``; full rerun URLs pass unchanged."""
    if "://" in address:
        return address
    if ":" not in address:
        raise ValueError(f"connect: expected HOST:PORT or a rerun+http:// URL, got {address!r}")
    return f"rerun+http://{address}/proxy"


def record_replay(
    path: str | os.PathLike[str] | None,
    *,
    time: np.ndarray,
    cycle_percent: np.ndarray | None = None,
    bodies: BodyPoses | None = None,
    muscles: MusclePaths | None = None,
    hip_force_bw: np.ndarray | None = None,
    hip_force_origin: np.ndarray | None = None,
    contact_mesh: tuple[np.ndarray, np.ndarray] | None = None,
    face_pressure_pa: np.ndarray | None = None,
    world_from_contact: np.ndarray | None = None,
    pressure_scale: PressureScale | None = None,
    pressure_coloring: str = "face",
    scalars: Mapping[str, np.ndarray] | None = None,
    scalar_names: Mapping[str, Sequence[str]] | None = None,
    summary_markdown: str = "",
    arrow_m_per_bw: float = 0.05,
    blueprint=None,
    spawn: bool = False,
    connect: str | None = None,
    application_id: str = "hipcontact",
    recording_id: str | None = None,
) -> Path | None:
    """Record one replay; returns the written ``.rrd`` path (``None`` when only streaming to a viewer).

    path: target ``.rrd`` (written atomically: it appears only once complete), or None.
    time: [s], shape (n,), the frame times. cycle_percent: [%], shape (n,) (default: 0..100 linearly over time).
    bodies, muscles: see :mod:`msk.record.scene`; their frame counts must equal n.
    hip_force_bw: [%BW], shape (n, 3), force ON the femoral head in the WORLD frame;
        hip_force_origin: [m], shape (n, 3), world position of the head centre (the arrow's tip).
    contact_mesh: (vertices [m] (v, 3), faces (f, 3)) in the contact frame; face_pressure_pa: [Pa], shape (n, f).
    world_from_contact: (4, 4) static or (n, 4, 4) per frame (default identity): places the contact frame.
    pressure_scale: fixed colour scale (default: ``PressureScale.covering(face_pressure_pa)``).
    pressure_coloring: "face" (exact per-face colours, unshared vertices) or "vertex" (area-weighted, smaller).
    scalars: ``key -> (n,) or (n, k)`` series, logged under ``/plots/<key>``; scalar_names: series names for
        multi-column keys. summary_markdown: shown in the summary panel (the pressure legend is appended).
    blueprint: a ``rerun.blueprint.Blueprint`` to send (default :func:`msk.record.blueprint.replay_blueprint`).
    spawn: also start a viewer and stream to it; connect: also stream to a running viewer at ``HOST:PORT`` or a
        rerun URL (``rerun+http://127.0.0.1:9876/proxy``).
    """
    time = np.asarray(time, dtype=np.float64)
    if time.ndim != 1 or len(time) == 0 or not np.all(np.isfinite(time)):
        raise ValueError(f"time: expected a finite 1-D array with at least one frame, got shape {time.shape}")
    n = len(time)
    if cycle_percent is None:
        span = time[-1] - time[0]
        cycle_percent = 100.0 * (time - time[0]) / span if span > 0 else np.zeros(n)
    cycle_percent = _check_frames("cycle_percent", cycle_percent, n, ())
    for name, value in (("bodies", bodies), ("muscles", muscles)):
        if value is not None and value.n_frames != n:
            raise ValueError(f"{name}: {value.n_frames} frames, but time has {n}")
    if (hip_force_bw is None) != (hip_force_origin is None):
        raise ValueError("hip_force_bw and hip_force_origin go together (give both or neither)")
    if (contact_mesh is None) != (face_pressure_pa is None):
        raise ValueError("contact_mesh and face_pressure_pa go together (give both or neither)")
    if path is None and not spawn and connect is None:
        raise ValueError("nothing to record to: give a path, spawn=True or connect=URL")
    f = o = None
    if hip_force_bw is not None:
        f = _check_frames("hip_force_bw", hip_force_bw, n, (3,))
        o = _check_frames("hip_force_origin", hip_force_origin, n, (3,))
    contact = None
    if contact_mesh is not None:
        vertices = np.asarray(contact_mesh[0], dtype=np.float64)
        faces = np.asarray(contact_mesh[1], dtype=np.int64)
        if vertices.ndim != 2 or vertices.shape[1] != 3 or faces.ndim != 2 or faces.shape[1] != 3:
            raise ValueError(f"contact_mesh: expected (v, 3) vertices and (f, 3) faces, got "
                             f"{vertices.shape} and {faces.shape}")
        if faces.size and (faces.min() < 0 or faces.max() >= len(vertices)):
            raise ValueError(f"contact_mesh: face indices must lie in [0, {len(vertices)})")
        p = _check_frames("face_pressure_pa", face_pressure_pa, n, (len(faces),))
        if not np.all(np.isfinite(p)):
            raise ValueError(f"face_pressure_pa: non-finite value at {tuple(np.argwhere(~np.isfinite(p))[0])}")
        wfc = np.eye(4) if world_from_contact is None else np.asarray(world_from_contact, dtype=np.float64)
        if wfc.shape not in ((4, 4), (n, 4, 4)):
            raise ValueError(f"world_from_contact: expected (4, 4) or ({n}, 4, 4), got {wfc.shape}")
        if pressure_coloring not in ("face", "vertex"):
            raise ValueError(f"pressure_coloring must be 'face' or 'vertex', got {pressure_coloring!r}")
        contact = (vertices, faces, p, wfc, pressure_scale or PressureScale.covering(p))
    series = _check_scalars(n, scalars or {}, scalar_names or {})
    if blueprint is None:
        from .blueprint import replay_blueprint

        blueprint = replay_blueprint()

    def log_all(rec: rr.RecordingStream) -> None:
        rec.send_blueprint(blueprint, make_active=True, make_default=True)
        idx = [
            rr.TimeColumn("frame", sequence=np.arange(n)),
            rr.TimeColumn("time", duration=time),
            rr.TimeColumn("cycle_pct", duration=cycle_percent),
        ]
        rec.log(ENTITY_WORLD, rr.ViewCoordinates.RIGHT_HAND_Z_UP, static=True, strict=True)
        if bodies is not None:
            _log_bodies(rec, idx, bodies)
        if muscles is not None:
            _log_muscles(rec, idx, muscles)
        if f is not None:
            _log_hip_force(rec, idx, f, o, arrow_m_per_bw)
        text = summary_markdown
        if contact is not None:
            vertices, faces, p, wfc, scale = contact
            _log_contact(rec, idx, vertices, faces, p, wfc, scale, pressure_coloring)
            text = (text + "\n\n" if text else "") + scale.legend_markdown()
        _log_scalars(rec, idx, series)
        rec.log(ENTITY_SUMMARY, rr.TextDocument(text, media_type=rr.MediaType.MARKDOWN), static=True, strict=True)

    rid = recording_id or uuid.uuid4().hex

    def stream(sinks: list) -> None:
        rec = rr.RecordingStream(application_id, recording_id=rid)
        rec.set_sinks(*sinks)
        try:
            log_all(rec)
        finally:  # close the sinks even on error, so nothing writes to a (deleted) temporary file later
            rec.flush()
            rec.disconnect()

    if path is not None:
        with atomic_path(path) as tmp:
            stream([rr.FileSink(tmp)])
    viewers = []
    if spawn:
        rr.spawn(connect=False)
        viewers.append(rr.GrpcSink())
    if connect is not None:
        viewers.append(rr.GrpcSink(_grpc_url(connect)))
    if viewers:  # a second pass, so a viewer that cannot be reached never costs the saved file
        try:
            stream(viewers)
        except RuntimeError as exc:
            saved = f"the replay was saved to {path}" if path is not None else "nothing was saved"
            raise MskError(f"streaming to the rerun viewer failed ({exc}); {saved}") from exc
    return None if path is None else Path(path)
