"""Benchmark: seconds per stage of the musculoskeletal pipeline (goal: 201 frames in < 2 s on 2 cores).

Motion: the shared walking trial (../shared/reference/subject01_walk, generic-model IK + GRF), its first
``--frames`` frames; the model is built before timing starts (it is built once per process in real runs).

    python scripts/bench_pipeline.py [--frames 201] [--criterion activation|min_hip_force] [--repeat 3]
"""

from __future__ import annotations

import argparse
import sys
import time
import warnings
from pathlib import Path

REFERENCE = Path(__file__).resolve().parents[2] / "shared" / "reference" / "subject01_walk"


def load_trial(frames: int):
    from msk.io.convert import MotionWarning, load_opensim_motion

    with warnings.catch_warnings():
        warnings.simplefilter("ignore", MotionWarning)  # the generic IK file has lumbar/arm columns MyoLeg lacks
        motion = load_opensim_motion(REFERENCE / "subject01_walk1_rajagopal_generic_ik.mot",
                                     REFERENCE / "subject01_walk1_grf.mot", REFERENCE / "subject01_walk1_grf.xml")
    return motion.select(slice(0, min(frames, motion.n_frames)))


def main(argv=None, *, stream=sys.stdout) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--frames", type=int, default=201)
    parser.add_argument("--criterion", default="activation", choices=("activation", "min_hip_force"))
    parser.add_argument("--repeat", type=int, default=3, help="runs; the fastest is reported")
    args = parser.parse_args(argv)
    if not (REFERENCE / "subject01_walk1_grf.mot").is_file():
        print(f"shared reference trial not found under {REFERENCE}", file=stream)
        return 1
    from msk.model import default_model
    from msk.pipeline import simulate

    t0 = time.perf_counter()
    model = default_model()
    print(f"model build: {time.perf_counter() - t0:.3f} s (once per process, not in the totals)", file=stream)
    motion = load_trial(args.frames)
    best = None
    for _ in range(max(1, args.repeat)):
        res = simulate(motion, model=model, criterion=args.criterion)
        if best is None or res.timings.total < best.timings.total:
            best = res
    tm = best.timings
    print(f"{motion.n_frames} frames, criterion {args.criterion}, fastest of {args.repeat}:", file=stream)
    for stage in ("kinematics", "inverse_dynamics", "muscle_problem", "reaction_maps", "static_optimization",
                  "joint_reactions"):
        print(f"  {stage:22s} {getattr(tm, stage):8.4f} s", file=stream)
    print(f"  {'total':22s} {tm.total:8.4f} s  ({1e3 * tm.total / motion.n_frames:.2f} ms/frame)", file=stream)
    print(f"  failed frames: {len(best.failed_frames)}; peak right-hip force {best.hip.magnitude_pct_bw.max():.0f} %BW",
          file=stream)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
