"""Benchmark: size and time of a full gait replay at the real sizes (targets: <= 20 MB, <= 1 s added run time).

201 frames; MyoLeg's bone meshes and its 80 muscle paths (from the compiled model, hip and knee swinging);
a 22 752-face hemispherical liner with a moving cosine-cap pressure field; the standard scalar series.
Prints the time of scene extraction (MuJoCo), of ``record_replay`` and the .rrd size, for both colourings.

``--memory``: peak memory (``ru_maxrss``) of one face-coloured replay of ``--frames`` frames (e.g. 2000), each in a
fresh child process, for the record code of ``--before`` (a checkout, default /work/main) and of this checkout,
side by side: the resident peak before ``record_replay`` (inputs built) and after it.

    python scripts/bench_replay.py [--frames 201] [--repeat 3] [--out /tmp/bench_replay]
    python scripts/bench_replay.py --memory --frames 2000 [--before /work/main]
"""

from __future__ import annotations

import argparse
import json
import os
import resource
import subprocess
import sys
import tempfile
import time
import warnings
from pathlib import Path

import mujoco
import numpy as np

from msk.model import load_myoleg_spec
from msk.record.mujoco_scene import extract_scene
from msk.record.rerun_log import record_replay


def hemisphere(radius_m: float = 0.016, n_lat: int = 79, n_lon: int = 144) -> tuple[np.ndarray, np.ndarray]:
    """Lat-long hemisphere (pole down, -z), 2 * n_lat * n_lon faces (22 752 by default); pole vertices repeated."""
    theta = np.linspace(0.0, np.pi / 2, n_lat + 1)
    phi = np.linspace(0.0, 2 * np.pi, n_lon, endpoint=False)
    t, p = np.meshgrid(theta, phi, indexing="ij")
    v = radius_m * np.stack([np.sin(t) * np.cos(p), np.sin(t) * np.sin(p), -np.cos(t)], axis=-1).reshape(-1, 3)
    idx = np.arange((n_lat + 1) * n_lon).reshape(n_lat + 1, n_lon)
    a, b = idx[:-1], np.roll(idx, -1, axis=1)[:-1]
    c, d = idx[1:], np.roll(idx, -1, axis=1)[1:]
    f = np.concatenate([np.stack([a, c, b], -1).reshape(-1, 3), np.stack([b, c, d], -1).reshape(-1, 3)])
    return v, f


def gait_like_qpos(model: mujoco.MjModel, n: int) -> np.ndarray:
    qpos = np.tile(model.qpos0, (n, 1))
    s = np.linspace(0.0, 2 * np.pi, n)
    for name, amp, off in (("hip_flexion_r", 0.45, 0.1), ("hip_flexion_l", -0.45, 0.1), ("knee_angle_r", 0.5, 0.6),
                           ("knee_angle_l", -0.5, 0.6), ("hip_adduction_r", 0.08, 0.0)):
        j = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_JOINT, name)
        if j < 0:
            continue
        lo, hi = model.jnt_range[j] if model.jnt_limited[j] else (-np.inf, np.inf)
        qpos[:, model.jnt_qposadr[j]] = np.clip(off + amp * np.sin(s), lo, hi)
    return qpos


def synthetic_pressure_pa(vertices, faces, n: int, peak_pa: float = 12e6) -> np.ndarray:
    """(n, f) cosine-cap pressure moving with the load; built in blocks of frames (no (f, n) temporaries)."""
    centre = vertices[faces].mean(axis=1)
    u = centre / np.linalg.norm(centre, axis=1, keepdims=True)
    s = np.linspace(0.0, 1.0, n)
    load = np.stack([0.35 * np.sin(2 * np.pi * s), 0.25 * np.cos(2 * np.pi * s), -np.ones(n)], axis=-1)
    load /= np.linalg.norm(load, axis=1, keepdims=True)
    amp = 0.3 + 0.7 * np.abs(np.sin(2 * np.pi * s))
    out = np.empty((n, len(faces)))
    for lo in range(0, n, 64):
        cos_g = load[lo:lo + 64] @ u.T  # (k, f)
        out[lo:lo + 64] = np.clip(cos_g - 0.35, 0.0, None) / 0.65 * peak_pa * amp[lo:lo + 64, None]
    return out


def _max_rss_mb() -> float:
    return resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024.0  # Linux: kilobytes


def _rss_now_mb() -> float:
    """Current resident size (Linux /proc; NaN elsewhere)."""
    try:
        for line in Path("/proc/self/status").read_text().splitlines():
            if line.startswith("VmRSS:"):
                return float(line.split()[1]) / 1024.0
    except OSError:
        pass
    return float("nan")


def _memory_child(n: int, out: Path) -> int:
    """One replay in this process; prints JSON with the resident size before and the peak after ``record_replay``."""
    kwargs = _inputs(n)
    before = _max_rss_mb()
    held = _rss_now_mb()
    t0 = time.perf_counter()
    record_replay(out, pressure_coloring="face", **kwargs)
    seconds = time.perf_counter() - t0
    print(json.dumps({"before_mb": before, "held_mb": held, "after_mb": _max_rss_mb(), "seconds": seconds,
                      "size_mb": out.stat().st_size / 1e6}))
    return 0


def _memory(args) -> int:
    out_dir = args.out or Path(tempfile.mkdtemp(prefix="bench_replay_"))
    here = Path(__file__).resolve().parents[1]
    rows = {}
    for label, root in (("before", args.before), ("after", here)):
        env = dict(os.environ, PYTHONPATH=f"{root}{os.pathsep}{here}")  # the record code of ``root``
        cmd = [sys.executable, str(Path(__file__).resolve()), "--memory-child", "--frames", str(args.frames),
               "--out", str(out_dir / f"memory_{label}.rrd")]
        done = subprocess.run(cmd, capture_output=True, text=True, env=env, cwd=out_dir)
        if done.returncode != 0:
            print(f"{label} ({root}) failed:\n{done.stderr[-2000:]}", file=sys.stderr)
            return 1
        rows[label] = json.loads(done.stdout.strip().splitlines()[-1]) | {"root": str(root)}
    print(f"{args.frames} frames, liner 22 752 faces, face colouring; memory in MB: ru_maxrss (peak) before and "
          "after record_replay, and the resident size held when it starts (the inputs)")
    print(f"{'':8} {'peak before':>12} {'held at call':>13} {'peak after':>11} {'replay peak - held':>19} "
          f"{'seconds':>8} {'.rrd MB':>8}  code")
    for label, r in rows.items():
        print(f"{label:8} {r['before_mb']:12.0f} {r['held_mb']:13.0f} {r['after_mb']:11.0f} "
              f"{r['after_mb'] - r['held_mb']:19.0f} {r['seconds']:8.1f} {r['size_mb']:8.1f}  {r['root']}")
    return 0


def _inputs(n: int) -> dict:
    """The benchmark's record_replay arguments for n frames (MuJoCo scene, liner, scalars)."""
    with warnings.catch_warnings():
        warnings.filterwarnings("ignore", message="Attaching a spec with an empty prefix")
        model = load_myoleg_spec().compile()
    bodies, muscles = extract_scene(model, gait_like_qpos(model, n), np.random.default_rng(0).random((n, model.nu)))
    vertices, faces = hemisphere()
    pressure = synthetic_pressure_pa(vertices, faces, n)
    cycle = np.linspace(0.0, 100.0, n)
    wave = np.sin(2 * np.pi * cycle / 100)
    hip_bw = np.stack([40 * np.sin(np.pi * cycle / 100), np.full(n, -30.0), -250 - 100 * wave], axis=1)
    head = bodies.world_position[:, bodies.names.index("femur_r")]
    scalars = {"pressure_mpa/peak": pressure.max(axis=1) / 1e6, "pressure_mpa/mean": pressure.mean(axis=1) / 1e6,
               "contact_area_pct": (pressure > 0).mean(axis=1) * 100, "residual/force_rel": np.full(n, 1e-9)}
    scalars.update({f"reserves/coord{i}": np.zeros(n) for i in range(20)})
    return dict(time=np.linspace(0.0, 1.1, n), cycle_percent=cycle, bodies=bodies, muscles=muscles,
                hip_force_bw=hip_bw, hip_force_origin=head, contact_mesh=(vertices, faces), face_pressure_pa=pressure,
                scalars=scalars, summary_markdown="# Benchmark replay")


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--frames", type=int, default=201)
    parser.add_argument("--repeat", type=int, default=3, help="timed calls after the first one")
    parser.add_argument("--out", type=Path, default=None, help="folder for the .rrd files (default: a temp dir)")
    parser.add_argument("--memory", action="store_true", help="peak memory, before/after, in child processes")
    parser.add_argument("--before", type=Path, default=Path("/work/main"), help="checkout whose record code is "
                        "'before' in --memory (default /work/main)")
    parser.add_argument("--memory-child", action="store_true", help=argparse.SUPPRESS)
    args = parser.parse_args(argv)
    if args.memory_child:
        return _memory_child(args.frames, args.out)
    if args.memory:
        return _memory(args)
    n = args.frames
    with warnings.catch_warnings():
        warnings.filterwarnings("ignore", message="Attaching a spec with an empty prefix")
        model = load_myoleg_spec().compile()
    t0 = time.perf_counter()
    bodies, muscles = extract_scene(model, gait_like_qpos(model, n), np.random.default_rng(0).random((n, model.nu)))
    t_extract = time.perf_counter() - t0
    n_vert = sum(len(m.vertices) for m in bodies.meshes)
    n_face = sum(len(m.faces) for m in bodies.meshes)
    print(f"scene: {len(bodies.meshes)} bone meshes ({n_vert} vertices, {n_face} faces) on {len(bodies.names)} bodies,"
          f" {len(muscles.names)} muscle paths (max {muscles.points.shape[2]} points); extraction {t_extract:.3f} s")

    vertices, faces = hemisphere()
    pressure = synthetic_pressure_pa(vertices, faces, n)
    time_s = np.linspace(0.0, 1.1, n)
    cycle = np.linspace(0.0, 100.0, n)
    wave = np.sin(2 * np.pi * cycle / 100)
    hip_bw = np.stack([40 * np.sin(np.pi * cycle / 100), np.full(n, -30.0), -250 - 100 * wave], axis=1)
    head = bodies.world_position[:, bodies.names.index("femur_r")]
    area = (pressure > 0).mean(axis=1) * 100
    scalars = {"pressure_mpa/peak": pressure.max(axis=1) / 1e6, "pressure_mpa/mean": pressure.mean(axis=1) / 1e6,
               "contact_area_pct": area, "residual/force_rel": np.full(n, 1e-9)}
    scalars.update({f"reserves/coord{i}": np.zeros(n) for i in range(20)})
    out_dir = args.out or Path(tempfile.mkdtemp(prefix="bench_replay_"))
    kwargs = dict(time=time_s, cycle_percent=cycle, bodies=bodies, muscles=muscles, hip_force_bw=hip_bw,
                  hip_force_origin=head, contact_mesh=(vertices, faces), face_pressure_pa=pressure, scalars=scalars,
                  summary_markdown="# Benchmark replay")
    for coloring in ("face", "vertex"):
        path = out_dir / f"replay_{coloring}.rrd"
        times = []
        for _ in range(1 + args.repeat):  # the first call also pays the lazy imports (rerun.blueprint, matplotlib)
            t0 = time.perf_counter()
            record_replay(path, pressure_coloring=coloring, **kwargs)
            times.append(time.perf_counter() - t0)
        print(f"record_replay[{coloring}]: first call {times[0]:.3f} s, then median {np.median(times[1:]):.3f} s "
              f"(min {min(times[1:]):.3f} s over {args.repeat}); {path.stat().st_size / 1e6:.2f} MB "
              f"({n} frames, liner {len(faces)} faces) -> {path}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
