"""Pelvis residuals of a measured trial on the whole-body model (lumbar joint and arms driven by the trial's own
columns) against the legs-only model (torso welded to the pelvis, arm and lumbar columns dropped), side by side.

    python scripts/compare_upper_body_residuals.py [--mass 85.27] [--trial moco_walk|subject01]

Default: OpenSim's Moco walking trial shipped in assets/moco_walk with the model scaled to its 85.27 kg subject.
"""

from __future__ import annotations

import argparse
import warnings
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]


def _files(trial: str) -> tuple[Path, Path, Path]:
    if trial == "moco_walk":
        d = ROOT / "assets" / "moco_walk"
        return d / "coordinates.sto", d / "grf_walk.mot", d / "grf_walk.xml"
    d = ROOT.parent / "shared" / "reference" / "subject01_walk"
    return d / "subject01_walk1_rajagopal_generic_ik.mot", d / "subject01_walk1_grf.mot", d / "subject01_walk1_grf.xml"


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--trial", choices=("moco_walk", "subject01"), default="moco_walk")
    ap.add_argument("--mass", type=float, default=85.27, help="subject mass [kg] (mass scaling only)")
    args = ap.parse_args(argv)
    import msk
    from msk.model import SubjectScale, build_model

    kin, grf, xml = _files(args.trial)
    print(f"trial {args.trial}, model scaled to {args.mass:g} kg (mass only)")
    print(f"{'model':<12} {'max |F_res| N':>14} {'RMS |F_res| N':>14} {'max |M_res| N m':>16} {'RMS |M_res| N m':>16}")
    for label, upper in (("legs only", False), ("whole body", True)):
        model = build_model(scale=SubjectScale(args.mass), upper_body=upper)
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")  # dropped columns, header counts: reported by msk simulate itself
            motion = msk.load_opensim_motion(kin, grf, xml, model_coordinates=model.coordinate_names)
        r = msk.simulate(motion, model=model)
        f = np.linalg.norm(r.residual_force, axis=1)
        m = np.linalg.norm(r.residual_moment, axis=1)
        rms_f, rms_m = np.sqrt(np.mean(f**2)), np.sqrt(np.mean(m**2))
        print(f"{label:<12} {f.max():14.1f} {rms_f:14.1f} {m.max():16.1f} {rms_m:16.1f}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
