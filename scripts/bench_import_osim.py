"""Time ``msk import-osim`` on the reference OpenSim models (../shared/reference): parse + convert (+ compile).

    python scripts/bench_import_osim.py [--reference ../shared/reference] [--repeat 3]
"""

from __future__ import annotations

import argparse
import sys
import time
import warnings
from pathlib import Path

MODELS = ("subject01_walk/gait2392_subject01.osim", "moco_walk/subject_walk_scaled.osim",
          "rajagopal2016/Rajagopal2016.osim")


def bench(reference: Path, *, repeat: int = 3, out=sys.stdout) -> dict[str, float]:
    from msk.model import model_from_xml
    from msk.opensim_import import OsimImportWarning, convert_osim

    best = {}
    for rel in MODELS:
        path = reference / rel
        if not path.is_file():
            print(f"{rel}: absent, skipped", file=out)
            continue
        times, compile_times = [], []
        for _ in range(repeat):
            tic = time.perf_counter()
            with warnings.catch_warnings():
                warnings.simplefilter("ignore", OsimImportWarning)
                xml, report = convert_osim(path)
            times.append(time.perf_counter() - tic)
            tic = time.perf_counter()
            model_from_xml(xml)
            compile_times.append(time.perf_counter() - tic)
        best[rel] = min(times)
        print(f"{rel}: import {min(times):.2f} s (best of {repeat}), model_from_xml {min(compile_times):.2f} s; "
              f"{len(report.muscles)} muscles, {len(report.coordinates)} coordinates, "
              f"{len(report.dependents)} dependent joints", file=out)
    return best


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--reference", type=Path,
                    default=Path(__file__).resolve().parents[1].parent / "shared" / "reference")
    ap.add_argument("--repeat", type=int, default=3)
    args = ap.parse_args()
    bench(args.reference, repeat=args.repeat)


if __name__ == "__main__":
    main()
