"""Benchmark the 3-D liner DEA: median ms/frame over a synthetic 201-frame walking-like history.

Goal: <= 5 ms/frame on the default 22 752-face liner (2 cores). Prints the scaling with face count too.
    python scripts/bench_liner.py [--faces 5000 10000 22752 40000] [--repeats 3]
"""

from __future__ import annotations

import argparse
import sys
import time

import numpy as np

from contact import LinearLaw, LinerGeometry, build_liner, solve_history


def walking_like_history(n_frames: int = 201, body_weight_n: float = 750.0) -> np.ndarray:
    """Double-hump magnitude peaking near 2.8 and 2.5 BW, direction rotating ~15 deg, in the liner frame [N]."""
    t = np.linspace(0.0, 1.0, n_frames)
    bw = 0.3 + 2.5 * np.exp(-(((t - 0.15) / 0.07) ** 2)) + 2.2 * np.exp(-(((t - 0.48) / 0.08) ** 2))
    tilt = np.radians(25.0 + 10.0 * np.sin(2 * np.pi * t))
    spin = np.radians(10.0 * np.cos(2 * np.pi * t))
    mag = bw * body_weight_n
    return mag[:, None] * np.column_stack([np.sin(tilt) * np.cos(spin), np.sin(tilt) * np.sin(spin), np.cos(tilt)])


def bench(n_faces: int, forces: np.ndarray, repeats: int) -> tuple[float, float, int]:
    """(median ms/frame over repeats, max residual, total iterations) for one mesh size."""
    liner = build_liner(LinerGeometry(n_faces=n_faces))
    law, gap = LinearLaw(), liner.gap()
    times = []
    for _ in range(repeats):
        per_frame = []
        t_prev = time.perf_counter()

        def tick(i, n, _per=per_frame):
            nonlocal t_prev
            now = time.perf_counter()
            _per.append(now - t_prev)
            t_prev = now

        t_prev = time.perf_counter()
        series = solve_history(liner.bed, gap, law, forces, progress=tick)
        times.append(np.median(per_frame))
    return 1e3 * float(np.median(times)), float(series.residual.max()), int(series.iterations.sum())


def main(argv=None, out=sys.stdout) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--faces", type=int, nargs="+", default=[5000, 10000, 22752, 40000])
    ap.add_argument("--frames", type=int, default=201)
    ap.add_argument("--repeats", type=int, default=3)
    args = ap.parse_args(argv)
    forces = walking_like_history(args.frames)
    print(f"{args.frames} frames, |F| {np.linalg.norm(forces, axis=1).min():.0f}-"
          f"{np.linalg.norm(forces, axis=1).max():.0f} N, linear UHMWPE, 0.05 mm clearance", file=out)  # fmt: skip
    print(f"{'faces':>8} {'ms/frame (median)':>18} {'max |r|/|F|':>12} {'iter/frame':>10}", file=out)
    for n in args.faces:
        ms, res, its = bench(n, forces, args.repeats)
        print(f"{n:>8} {ms:>18.2f} {res:>12.1e} {its / args.frames:>10.2f}", file=out)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
