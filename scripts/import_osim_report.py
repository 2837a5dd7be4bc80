"""Convert OpenSim models and write each conversion report (markdown), with the muscle paths and markers compared
against OpenSim's own when OpenSim is installed (run in a child interpreter).

    python scripts/import_osim_report.py MODEL.osim [MODEL.osim ...] -o OUT_DIR [--values 5] [--no-opensim]

Writes OUT_DIR/<stem>.xml (the MJCF) and OUT_DIR/<stem>.md (the report).
"""

from __future__ import annotations

import argparse
import sys
import time
import warnings
from dataclasses import replace
from pathlib import Path


def report(paths, out_dir: Path, *, values: int = 5, use_opensim: bool = True, out=sys.stdout) -> list:
    from msk.io.atomic import write_text_atomic
    from msk.opensim_import import OsimImportWarning, convert_osim
    from msk.opensim_import.compare import compare_paths, opensim_available

    reports = []
    for path in paths:
        path = Path(path)
        tic = time.perf_counter()
        with warnings.catch_warnings():
            warnings.simplefilter("ignore", OsimImportWarning)
            xml, rep = convert_osim(path)
        rep = replace(rep, import_seconds=time.perf_counter() - tic)
        if use_opensim and opensim_available():
            rep = rep.with_paths(compare_paths(path, xml, n_values=values))
        write_text_atomic(out_dir / f"{path.stem}.xml", xml)
        write_text_atomic(out_dir / f"{path.stem}.md", rep.to_markdown())
        print(f"{path.name}: {len(rep.muscles)} muscles, import {rep.import_seconds:.2f} s -> "
              f"{out_dir / (path.stem + '.md')}", file=out)
        reports.append(rep)
    return reports


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("models", nargs="+", type=Path)
    ap.add_argument("-o", "--out", type=Path, required=True)
    ap.add_argument("--values", type=int, default=5, help="poses per crossed coordinate")
    ap.add_argument("--no-opensim", action="store_true", help="skip the comparison with OpenSim")
    args = ap.parse_args()
    report(args.models, args.out, values=args.values, use_opensim=not args.no_opensim)


if __name__ == "__main__":
    main()
