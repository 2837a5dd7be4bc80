"""Hip-flexion moment arms of glmax1-3, psoas and iliacus: MyoLeg as shipped, MyoLeg with the restored wrap cylinders
(msk.model.wrapping), and OpenSim 4.6 on the Rajagopal model (``pip install opensim``; run in a child process).

    python scripts/moment_arms_vs_opensim.py                  # table, right side, 0..110 deg by 10
    python scripts/moment_arms_vs_opensim.py --step 5 --side l
    python scripts/moment_arms_vs_opensim.py --grid           # + path lengths vs OpenSim over a grid of hip postures
    python scripts/moment_arms_vs_opensim.py --osim ../shared/reference/rajagopal2016/RajagopalLaiUhlrich2023.osim

Moment arms in mm, OpenSim's sign (negative = extensor). "OpenSim" is ``Muscle.computeMomentArm``; "OS -dL/dq" is the
central difference of OpenSim's own path length over +-0.1 deg (the two differ by up to 1 mm where glmax1 wraps).
"""

from __future__ import annotations

import argparse
import itertools
import sys
from pathlib import Path

import numpy as np

from msk.model import load_myoleg_spec
from msk.model.wrapping import (
    _compile,
    add_hip_wrap_surfaces,
    muscle_lengths,
    muscle_lengths_and_moment_arms,
    opensim_lengths,
    opensim_moment_arms,
)

MUSCLES = ("glmax1", "glmax2", "glmax3", "psoas", "iliacus")
DEFAULT_OSIM = Path(__file__).resolve().parents[1].parent / "shared/reference/rajagopal2016/Rajagopal2016.osim"


def _table(models, osim: Path | None, side: str, deg: np.ndarray) -> None:
    names = [f"{m}_{side}" for m in MUSCLES]
    joint = f"hip_flexion_{side}"
    ours = {k: muscle_lengths_and_moment_arms(m, names, joint, np.radians(deg)) for k, m in models.items()}
    os_ = None
    if osim is not None:
        h, n = 0.1, deg.size
        try:
            os_ = opensim_moment_arms(osim, names, joint, np.concatenate([deg - h, deg, deg + h]))
        except ImportError as e:
            print(f"(no OpenSim columns: {e})")
        else:
            print(f"OpenSim {os_['version']}, model {osim.name}; command: {' '.join(os_['command'])}")
    for i, name in enumerate(names):
        print(f"\n{name}  moment arm about {joint} [mm]; length difference wrapped - OpenSim [mm]")
        print(f"{'deg':>5} {'MyoLeg':>8} {'wrapped':>8} {'OpenSim':>8} {'OS -dL/dq':>10} {'dL':>7}")
        for k, a in enumerate(deg):
            row = f"{a:5.0f} {ours['original'][2][k, i] * 1e3:8.1f} {ours['wrapped'][2][k, i] * 1e3:8.1f}"
            if os_ is not None:
                lo = os_["length"][name]
                fd = -(lo[2 * n + k] - lo[k]) / np.radians(2 * h)
                row += (f" {os_['moment_arm'][name][n + k] * 1e3:8.1f} {fd * 1e3:10.1f}"
                        f" {(ours['wrapped'][0][k, i] - lo[n + k]) * 1e3:7.2f}")
            print(row)


def posture_grid(side: str, add_step_deg: float = 5.0, rot_step_deg: float = 5.0) -> list[dict[str, float]]:
    """Hip postures [deg]: flexion -30..120 by 1 x adduction -20..20 x rotation -30..30."""
    flex = np.arange(-30.0, 121.0, 1.0)
    add = np.arange(-20.0, 20.0 + 1e-9, add_step_deg)
    rot = np.arange(-30.0, 30.0 + 1e-9, rot_step_deg)
    return [{f"hip_flexion_{side}": f, f"hip_adduction_{side}": a, f"hip_rotation_{side}": r}
            for a, r, f in itertools.product(add, rot, flex)]


def _grid(models, osim: Path, side: str) -> None:
    names = [f"{m}_{side}" for m in MUSCLES]
    poses = posture_grid(side)
    try:
        lo, version = opensim_lengths(osim, names, poses)
    except ImportError as e:
        print(f"(no grid: {e})")
        return
    n_flex = 151
    print(f"\nPath lengths over {len(poses)} hip postures (flexion -30..120 by 1, adduction -20..20 and rotation "
          f"-30..30 by 5 deg), OpenSim {version}; [mm]:")
    print(f"{'model':>9} " + " ".join(f"{n:>22}" for n in names))
    print(f"{'':>9} " + " ".join(f"{'max|L-L_os|  max dL/deg':>22}" for _ in names))
    joint_values = {k: np.radians([p[k] for p in poses]) for k in poses[0]}
    for key, model in models.items():
        lengths = muscle_lengths(model, names, joint_values)
        err = np.abs(lengths - lo).max(axis=0) * 1e3
        step = np.abs(np.diff(lengths.reshape(-1, n_flex, len(names)), axis=1)).max(axis=(0, 1)) * 1e3
        print(f"{key:>9} " + " ".join(f"{e:10.2f} {s:11.2f}" for e, s in zip(err, step)))
    step = np.abs(np.diff(lo.reshape(-1, n_flex, len(names)), axis=1)).max(axis=(0, 1)) * 1e3
    print(f"{'OpenSim':>9} " + " ".join(f"{'':>10} {s:11.2f}" for s in step))


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("--osim", type=Path, default=DEFAULT_OSIM, help="OpenSim model (default: shared Rajagopal2016)")
    p.add_argument("--side", choices=("r", "l"), default="r")
    p.add_argument("--step", type=float, default=10.0, help="flexion step [deg] from 0 to 110")
    p.add_argument("--grid", action="store_true", help="also compare path lengths over a grid of hip postures")
    args = p.parse_args(argv)
    spec = load_myoleg_spec()
    original = _compile(spec)
    add_hip_wrap_surfaces(spec)
    models = {"original": original, "wrapped": _compile(spec)}
    osim = args.osim if args.osim.is_file() else None
    if osim is None:
        print(f"(OpenSim model {args.osim} not found: MuJoCo columns only)")
    _table(models, osim, args.side, np.arange(0.0, 110.0 + 1e-9, args.step))
    if args.grid and osim is not None:
        _grid(models, osim, args.side)
    return 0


if __name__ == "__main__":
    sys.exit(main())
