"""Benchmark of the implant sweep engine (msk.sweep.compare) on built-in gait with the liner contact.

Prints the model rebuild time per configuration, the wall time of the seven-configuration head-size x neck-length
study (reference, neck -4/+4 mm, head S and L, and head S on a +4 mm neck / head L on a -4 mm neck, which keep the
head centre and so the offset), serially and on a loopback LocalCluster, the speed-up and the cost per
configuration; ``--grid100`` adds a 100-configuration grid (neck length x cup inclination x cup anteversion).
"""

from __future__ import annotations

import argparse
import os
import sys
import tempfile
import time
from pathlib import Path

SEVEN = [{"label": "reference"}, {"neck_length_mm": -4.0}, {"neck_length_mm": 4.0}, {"head_size": "S"},
         {"head_size": "L"}, {"head_size": "S", "neck_length_mm": 4.0}, {"head_size": "L", "neck_length_mm": -4.0}]


def _rebuild_seconds(stream) -> float:
    from msk.model import build_model
    from msk.model.implant import Implant

    build_model()  # imports and first compile
    times = []
    for imp in (Implant(neck_length_mm=4.0), Implant(head_size="L"), Implant(cup_lateral_mm=3.0)):
        t0 = time.perf_counter()
        build_model(implant=imp)
        times.append(time.perf_counter() - t0)
    stream.write(f"model rebuild per configuration: {', '.join(f'{t:.2f}' for t in times)} s "
                 f"(mean {sum(times) / len(times):.2f} s; two compiles: base and analysis model)\n")
    return sum(times) / len(times)


def _run(configs, mode, out, frames, workers, stream):
    from msk.sweep import compare

    t0 = time.perf_counter()
    c = compare(["gait"], configs, out, scheduler=mode, n_frames=frames, n_workers=workers, progress=False,
                stream=None, overwrite=True)
    wall = time.perf_counter() - t0
    per_task = sum(r.seconds for r in c.results) / len(c.results)
    stream.write(f"  {c.mode:>12}: {len(configs)} configurations in {wall:6.1f} s wall "
                 f"({wall / len(configs):.2f} s per configuration; {per_task:.2f} s per task inside the worker)"
                 + (f"; FAILED: {[r.label for r in c.failed]}" if c.failed else "") + "\n")
    return wall, c


def main(argv=None, *, stream=sys.stdout) -> int:
    p = argparse.ArgumentParser(description=__doc__)
    p.add_argument("--frames", type=int, default=101, help="gait frames (default 101)")
    p.add_argument("--workers", type=int, default=os.cpu_count(), help="LocalCluster workers (default: cores)")
    p.add_argument("--grid100", action="store_true", help="also run a 100-configuration grid on the cluster")
    p.add_argument("--out", default=None, help="keep the outputs here (default: a temporary folder)")
    args = p.parse_args(argv)
    root = Path(args.out or tempfile.mkdtemp(prefix="bench-compare-"))
    stream.write(f"{os.cpu_count()} cores; gait, {args.frames} frames, liner on; outputs in {root}\n")
    _rebuild_seconds(stream)
    stream.write("seven configurations (head size x neck length):\n")
    serial, cs = _run(SEVEN, "serial", root / "seven-serial", args.frames, None, stream)
    cluster, cc = _run(SEVEN, None, root / "seven-cluster", args.frames, args.workers, stream)
    same = (cs.out_dir / "compare.md").read_text() == (cc.out_dir / "compare.md").read_text()
    stream.write(f"  speed-up {serial / cluster:.2f} x on {args.workers} workers; tables identical: {same}\n")
    if args.grid100:
        from msk.sweep import grid

        rows = grid(neck_length_mm=[-4.0, -2.0, 0.0, 2.0, 4.0], cup_inclination_deg=[35.0, 40.0, 45.0, 50.0, 55.0],
                    cup_anteversion_deg=[5.0, 10.0, 15.0, 20.0])
        stream.write("100-configuration grid:\n")
        _run(rows, None, root / "grid100", args.frames, args.workers, stream)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
