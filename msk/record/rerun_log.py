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
import socket
import urllib.parse
import uuid
from collections.abc import Mapping, Sequence
from pathlib import Path

import numpy as np
import rerun as rr

from ..errors import MskError
from ..io.atomic import atomic_path
from .colormap import PressureScale
from .entities import (
    ENTITY_BODIES,
    ENTITY_COLORBAR,
    ENTITY_CONTACT,
    ENTITY_CONTACT_SURFACE,
    ENTITY_HIP_FORCE,
    ENTITY_HIP_FORCE_PLOT,
    ENTITY_MUSCLES,
    ENTITY_PLOTS,
    ENTITY_SUMMARY,
    ENTITY_WORLD,
    TIMELINES,
)
from .rerun_parts import check_frames, check_scalars, log_bodies, log_contact, log_hip_force, log_muscles, log_scalars
from .scene import BodyPoses, MusclePaths

__all__ = [
    "record_replay",
    "check_viewer",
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


#: [s] how long streaming to a viewer may take to drain before the run goes on (the .rrd is already saved).
VIEWER_FLUSH_TIMEOUT_S = 60.0


def _grpc_url(address: str) -> str:
    """``host:port`` -> ``rerun+http://host:port/proxy``; full rerun URLs pass unchanged."""
    if "://" in address:
        return address
    if ":" not in address:
        raise ValueError(f"connect: expected HOST:PORT or a rerun+http:// URL, got {address!r}")
    return f"rerun+http://{address}/proxy"


def check_viewer(address: str, timeout_s: float = 3.0) -> str:
    """Raise MskError unless something accepts TCP connections at the address's host and port.

    rerun's gRPC sink never reports an unreachable viewer: it retries, and a flush waits for it forever.
    address: ``HOST:PORT`` or a rerun URL; returns the rerun URL.
    """
    url = _grpc_url(address)
    parsed = urllib.parse.urlsplit(url)
    host, port = parsed.hostname, parsed.port
    if host is None or port is None:
        raise ValueError(f"connect: cannot read a host and port from {url!r}")
    try:
        socket.create_connection((host, port), timeout=timeout_s).close()
    except OSError as exc:
        raise MskError(f"no rerun viewer is listening at {host}:{port} ({exc}); start one with `rerun` "
                       "or drop --connect") from None
    return url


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
    cycle_percent = check_frames("cycle_percent", cycle_percent, n, ())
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
        f = check_frames("hip_force_bw", hip_force_bw, n, (3,))
        o = check_frames("hip_force_origin", hip_force_origin, n, (3,))
    contact = None
    if contact_mesh is not None:
        vertices = np.asarray(contact_mesh[0], dtype=np.float64)
        faces = np.asarray(contact_mesh[1], dtype=np.int64)
        if vertices.ndim != 2 or vertices.shape[1] != 3 or faces.ndim != 2 or faces.shape[1] != 3:
            raise ValueError(f"contact_mesh: expected (v, 3) vertices and (f, 3) faces, got "
                             f"{vertices.shape} and {faces.shape}")
        if faces.size and (faces.min() < 0 or faces.max() >= len(vertices)):
            raise ValueError(f"contact_mesh: face indices must lie in [0, {len(vertices)})")
        p = check_frames("face_pressure_pa", face_pressure_pa, n, (len(faces),))
        if not np.all(np.isfinite(p)):
            raise ValueError(f"face_pressure_pa: non-finite value at {tuple(np.argwhere(~np.isfinite(p))[0])}")
        wfc = np.eye(4) if world_from_contact is None else np.asarray(world_from_contact, dtype=np.float64)
        if wfc.shape not in ((4, 4), (n, 4, 4)):
            raise ValueError(f"world_from_contact: expected (4, 4) or ({n}, 4, 4), got {wfc.shape}")
        if pressure_coloring not in ("face", "vertex"):
            raise ValueError(f"pressure_coloring must be 'face' or 'vertex', got {pressure_coloring!r}")
        contact = (vertices, faces, p, wfc, pressure_scale or PressureScale.covering(p))
    series = check_scalars(n, scalars or {}, scalar_names or {})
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
            log_bodies(rec, idx, bodies)
        if muscles is not None:
            log_muscles(rec, idx, muscles)
        if f is not None:
            log_hip_force(rec, idx, f, o, arrow_m_per_bw)
        text = summary_markdown
        if contact is not None:
            vertices, faces, p, wfc, scale = contact
            log_contact(rec, idx, vertices, faces, p, wfc, scale, pressure_coloring)
            text = (text + "\n\n" if text else "") + scale.legend_markdown()
        log_scalars(rec, idx, series)
        rec.log(ENTITY_SUMMARY, rr.TextDocument(text, media_type=rr.MediaType.MARKDOWN), static=True, strict=True)

    rid = recording_id or uuid.uuid4().hex

    def stream(sinks: list, flush_timeout_s: float = 1e38) -> None:
        rec = rr.RecordingStream(application_id, recording_id=rid)
        rec.set_sinks(*sinks)
        try:
            log_all(rec)
        finally:  # close the sinks even on error, so nothing writes to a (deleted) temporary file later
            rec.flush(timeout_sec=flush_timeout_s)
            rec.disconnect()

    if path is not None:
        with atomic_path(path) as tmp:
            stream([rr.FileSink(tmp)])
    viewers = []
    if spawn:
        rr.spawn(connect=False)
        viewers.append(rr.GrpcSink())
    if connect is not None:
        url = check_viewer(connect)
        viewers.append(rr.GrpcSink(url))
    if viewers:  # a second pass, so a viewer that cannot be reached never costs the saved file
        try:
            stream(viewers, flush_timeout_s=VIEWER_FLUSH_TIMEOUT_S)
        except RuntimeError as exc:
            saved = f"the replay was saved to {path}" if path is not None else "nothing was saved"
            raise MskError(f"streaming to the rerun viewer failed ({exc}); {saved}") from exc
    return None if path is None else Path(path)
