"""Benchmark the main job from a cold start: ``msk simulate gait`` in a fresh process (model build included),
with and without the replay, and the replay's size.

    python scripts/bench_main_job.py [--motion gait] [--repeat 3]

Goals (issue 6): whole run < 15 s on 2 cores; replay adds <= 1 s and <= 20 MB for 201 frames, 22 752 faces.
"""

from __future__ import annotations

import argparse
import json
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path


def run(cmd: list[str]) -> float:
    t0 = time.perf_counter()
    proc = subprocess.run(cmd, capture_output=True, text=True)
    if proc.returncode != 0:
        raise SystemExit(f"{' '.join(cmd)} failed:\n{proc.stderr[-3000:]}")
    return time.perf_counter() - t0


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--motion", default="gait")
    ap.add_argument("--repeat", type=int, default=3)
    args = ap.parse_args(argv)
    exe = [sys.executable, "-m", "msk.cli", "simulate", args.motion, "--quiet", "--overwrite"]
    with tempfile.TemporaryDirectory() as tmp:
        with_replay, without = [], []
        for k in range(args.repeat):
            out = Path(tmp) / f"r{k}"
            with_replay.append(run([*exe, "--out", str(out)]))
            without.append(run([*exe, "--out", str(Path(tmp) / f"n{k}"), "--no-replay"]))
        summary = json.loads((Path(tmp) / "r0" / "summary.json").read_text())
        size_mb = (Path(tmp) / "r0" / "replay.rrd").stat().st_size / 1e6
    med_w, med_n = statistics.median(with_replay), statistics.median(without)
    replay_s = summary.get("replay_seconds", 0.0)
    runs = ", ".join(f"{t:.2f}" for t in with_replay)
    print(f"motion {args.motion}: {summary['n_frames']} frames, liner faces {summary.get('liner', {}).get('n_faces')}")
    print(f"cold-start wall time with replay    : median {med_w:6.2f} s  (runs {runs})")
    print(f"cold-start wall time without replay : median {med_n:6.2f} s")
    print(f"replay adds                         : {med_w - med_n:6.2f} s (in-process: {replay_s:.2f} s)")
    print(f"replay size                         : {size_mb:6.2f} MB")
    liner_ms = summary.get("liner_seconds_per_frame", 0.0) * 1e3
    print(f"in-process stages: msk {summary['msk_seconds']:.2f} s, liner {liner_ms:.2f} ms/frame, "
          f"SO {summary['so_seconds_per_frame'] * 1e3:.2f} ms/frame")
    verdict = {True: "met", False: "NOT met"}
    print(f"goal < 15 s: {verdict[med_w < 15]}; replay <= 1 s: {verdict[replay_s <= 1]}; "
          f"<= 20 MB: {verdict[size_mb <= 20]}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
