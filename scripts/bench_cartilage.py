"""Benchmark: natural-hip cartilage DEA over a gait-like force history (parametric and imported meshes).

Prints the median solve time per frame (goal: <= 20 ms parametric, <= 60 ms imported mesh at ~20 k acetabular
faces, 201 frames) and the contact-area ratio and mean pressure at the peak-load frame.
Run: python scripts/bench_cartilage.py [--faces 20000] [--frames 201]
"""

from __future__ import annotations

import argparse
import sys
import tempfile
import time
from pathlib import Path
from typing import TextIO

import numpy as np

from contact import NaturalHip, build_natural_cartilage, cartilage_contact_history, hipstress_history, load_cartilage


def gait_forces(n_frames: int = 201, body_weight_n: float = 750.0) -> tuple[np.ndarray, np.ndarray]:
    """Synthetic gait: hip force ON THE HEAD in the pelvis frame (n,3) [N], double hump peaking near 2.5 BW, and
    pelvis_from_femur rotations (n,3,3) with +-25 deg of flexion about z."""
    t = np.linspace(0.0, 1.0, n_frames)

    def hump(c, w):
        return np.exp(-(((t - c) / w) ** 2))

    mag = body_weight_n * (0.3 + 2.2 * hump(0.16, 0.07) + 2.0 * hump(0.46, 0.08))
    ap = 0.18 * np.cos(2 * np.pi * t)  # anterior-posterior part swings through the cycle
    direction = np.column_stack([ap, -np.ones_like(t), 0.38 * np.ones_like(t)])
    direction /= np.linalg.norm(direction, axis=1)[:, None]
    flex = np.radians(25.0) * np.cos(2 * np.pi * t)
    c, s = np.cos(flex), np.sin(flex)
    rot = np.zeros((n_frames, 3, 3))
    rot[:, 0, 0], rot[:, 0, 1], rot[:, 1, 0], rot[:, 1, 1], rot[:, 2, 2] = c, -s, s, c, 1.0
    return mag[:, None] * direction, rot


def _time(label, fn, n_frames, stream):
    times = []

    def progress(i, n):
        times.append(time.perf_counter())

    t0 = time.perf_counter()
    series = fn(progress)
    per = np.diff(np.concatenate([[t0], times]))
    print(f"{label:<34s} median {np.median(per) * 1e3:7.2f} ms/frame   max {per.max() * 1e3:7.2f} ms   "
          f"total {times[-1] - t0:6.2f} s   mean iterations {series.contact.iterations.mean():.1f}", file=stream)
    return series


def _peak_report(label, series, stream):
    c = series.contact
    i = int(np.argmax(np.linalg.norm(c.force, axis=1)))
    print(f"{label:<34s} frame {i}: |F| {np.linalg.norm(c.force[i]):7.1f} N, "
          f"peak {c.peak_pressure[i] * 1e-6:5.2f} MPa, "
          f"mean {c.mean_pressure[i] * 1e-6:5.2f} MPa, contact {c.contact_area[i] * 1e6:6.1f} mm^2 = "
          f"{c.contact_fraction[i] * 100:5.1f} % of the acetabular cartilage, residual {c.residual.max():.1e}",
          file=stream)


def run(*, faces: int = 20000, frames: int = 201, stream: TextIO = sys.stdout) -> None:
    forces, rot = gait_forces(frames)
    hip = NaturalHip()
    t = time.perf_counter()
    model = build_natural_cartilage(hip, n_faces=faces)
    print(f"parametric build: {model.n_springs} acetabular faces in {time.perf_counter() - t:.2f} s", file=stream)
    par = _time("parametric (analytic head sphere)",
                lambda p: cartilage_contact_history(forces, model=model, rotations=rot, progress=p), frames, stream)
    with tempfile.TemporaryDirectory() as tmp:
        import trimesh

        av, af = hip.acetabular_mesh(faces)
        fv, ff = hip.femoral_mesh(2 * faces)
        trimesh.Trimesh(av * 1e3, af, process=False).export(Path(tmp) / "acetabulum.stl")
        trimesh.Trimesh(fv * 1e3, ff, process=False).export(Path(tmp) / "femur.stl")
        t = time.perf_counter()
        imp = load_cartilage(Path(tmp) / "acetabulum.stl", Path(tmp) / "femur.stl", units="mm",
                             acetabular_thickness_m=hip.acetabular_thickness_m,
                             femoral_thickness_m=hip.femoral_thickness_m)
        print(f"imported build (STL, height map): {imp.n_springs} faces in {time.perf_counter() - t:.2f} s",
              file=stream)
    ims = _time("imported STL (radial height map)",
                lambda p: cartilage_contact_history(forces, model=imp, rotations=rot, progress=p), frames, stream)
    _peak_report("parametric at peak load", par, stream)
    _peak_report("imported at peak load", ims, stream)
    dp = np.max(np.abs(ims.contact.peak_pressure - par.contact.peak_pressure) / par.contact.peak_pressure.max())
    print(f"imported vs parametric: max peak-pressure difference {dp * 100:.3f} % of the peak", file=stream)
    hs = hipstress_history(forces, head_radius_m=hip.head_radius_m, ce_angle_deg=hip.ce_angle_deg,
                           body_weight_n=750.0)
    i = int(np.argmax(hs.force))
    print(f"analytic hip stress (Iglic) at frame {i}: peak {hs.peak[i] * 1e-6:5.2f} MPa, mean {hs.mean[i] * 1e-6:5.2f} "
          f"MPa, weight-bearing area {hs.area[i] * 1e6:6.1f} mm^2, pole {np.degrees(hs.pole[i]):5.1f} deg, "
          f"p/W {hs.peak_per_weight[i]:6.0f} m^-2", file=stream)


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--faces", type=int, default=20000, help="acetabular faces (20000)")
    ap.add_argument("--frames", type=int, default=201, help="frames of the gait-like history (201)")
    args = ap.parse_args(argv)
    run(faces=args.faces, frames=args.frames)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
