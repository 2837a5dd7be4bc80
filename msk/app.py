"""The main job behind the CLI: motion -> musculoskeletal pipeline -> contact -> files and replay.

Functions here are what ``msk simulate`` / ``msk liner`` / ``msk hipstress`` run; notebooks and the sweep engine
call the stage APIs (``msk.simulate``, ``contact``) directly. Output files are written atomically.
"""

from __future__ import annotations

import sys
import time as time_module
from pathlib import Path
from typing import TextIO

import numpy as np

from .errors import MotionFormatError, OutputExistsError

GRAVITY = 9.81  # [m/s^2], as in MyoLeg (opt.gravity)

__all__ = ["prepare_output_dir", "TqdmProgress", "read_force_history", "liner_summary", "write_contact_outputs",
           "run_simulate", "run_liner", "run_hipstress"]


def prepare_output_dir(path: Path, *, overwrite: bool) -> Path:
    """Create ``path``; refuse a non-empty existing folder unless ``overwrite`` (then files are replaced)."""
    path = Path(path)
    if path.exists() and not path.is_dir():
        raise OutputExistsError(f"output path {path} exists and is not a folder")
    if path.is_dir() and any(p for p in path.iterdir() if not p.name.startswith(".")) and not overwrite:
        raise OutputExistsError(f"output folder {path} is not empty; pass --overwrite to replace its results "
                                "or choose another --out")
    path.mkdir(parents=True, exist_ok=True)
    return path


class TqdmProgress:
    """A ``progress(done, total)`` callable drawing a tqdm bar on stderr (silent when disabled)."""

    def __init__(self, label: str, *, enabled: bool = True) -> None:
        self.label, self.enabled, self._bar = label, enabled, None

    def __call__(self, done: int, total: int) -> None:
        if not self.enabled:
            return
        if self._bar is None:
            from tqdm import tqdm

            # disable=None: no bar when stderr is not a terminal (CI logs, pipes)
            self._bar = tqdm(total=total, desc=self.label, unit="frame", file=sys.stderr, leave=False, disable=None)
        self._bar.update(done - self._bar.n)
        if done >= total:
            self.close()

    def close(self) -> None:
        if self._bar is not None:
            self._bar.close()
            self._bar = None


def _liner_geometry(args):
    from contact.liner import LinerGeometry

    kw = dict(head_diameter_mm=args.head_diameter_mm, thickness_mm=args.liner_thickness_mm,
              cup_outer_diameter_mm=args.cup_diameter_mm)
    if args.clearance_mm is not None:
        kw["radial_clearance_mm"] = args.clearance_mm
    if args.liner_faces is not None:
        kw["n_faces"] = args.liner_faces
    return LinerGeometry(**kw)


def read_force_history(path: Path, columns=None) -> tuple[np.ndarray, np.ndarray, tuple[str, str, str]]:
    """Time [s] (n,) and force (n, 3) from a .sto/.mot (OpenSim) or .csv file (``time`` first column).

    columns: three column names; default the first three columns after time. Raises MotionFormatError naming
    the file and column.
    """
    from .io.opensim import read_opensim_table
    from .record.tables import read_csv

    path = Path(path)
    if not path.is_file():
        raise MotionFormatError("force file not found", path=str(path))
    suffix = path.suffix.lower()
    if suffix in (".sto", ".mot"):
        table = read_opensim_table(path)
        time, labels, data = table.time, table.labels, table.data
    elif suffix == ".csv":
        table = read_csv(path)
        time, labels, data = table.time, table.names, table.values
    else:
        raise MotionFormatError(f"unsupported force file type {suffix!r}; expected .sto, .mot or .csv", path=str(path))
    labels = tuple(labels)
    if columns is None:
        if len(labels) < 3:
            raise MotionFormatError(f"need three force columns after time, found {list(labels)}", path=str(path))
        columns = labels[:3]
    idx = []
    for c in columns:
        if c not in labels:
            raise MotionFormatError(f"no such column; available: {list(labels)}", path=str(path), column=c)
        idx.append(labels.index(c))
    force = np.asarray(data, dtype=float)[:, idx]
    bad = ~np.isfinite(force).all(axis=1)
    if bad.any():
        raise MotionFormatError("force is not finite (NaN or inf)", path=str(path), frame=int(np.flatnonzero(bad)[0]))
    return np.asarray(time, dtype=float), force, tuple(columns)


def _cycle_percent(time: np.ndarray) -> np.ndarray:
    span = time[-1] - time[0]
    return 100.0 * (time - time[0]) / span if span > 0 else np.zeros_like(time)


def liner_summary(series, time: np.ndarray, seconds: float) -> dict:
    """The liner_* keys of summary.json from a ContactSeries (MPa, %, s)."""
    k = int(np.argmax(series.peak_pressure))
    return {
        "liner_peak_pressure_mpa": float(series.peak_pressure[k] * 1e-6),
        "liner_peak_time_s": float(time[k]),
        "liner_mean_pressure_mpa_at_peak": float(series.mean_pressure[k] * 1e-6),
        "liner_contact_area_mm2_at_peak": float(series.contact_area[k] * 1e6),
        "liner_contact_area_pct_at_peak": float(series.contact_fraction[k] * 100.0),
        "liner_peak_interior_pressure_mpa": float(series.peak_interior.max(initial=0.0) * 1e-6),
        "liner_edge_loading_frames": int(np.count_nonzero(series.edge_loading)),
        "liner_max_residual": float(series.residual.max(initial=0.0)),
        "liner_failed_frames": [int(i) for i in np.flatnonzero(series.status == 2)],
        "liner_seconds_per_frame": float(seconds / max(series.n_frames, 1)),
    }


def write_contact_outputs(out: Path, stem: str, time: np.ndarray, series, *, title: str) -> list[Path]:
    """Per-frame contact table as CSV and .sto plus a PNG of pressure and area over the cycle."""
    from .record.plots import plot_contact
    from .record.tables import write_csv, write_sto

    names, values = series.table()
    paths = [write_csv(out / f"{stem}.csv", time, names, values),
             write_sto(out / f"{stem}.sto", time, names, values, name=stem)]
    paths.append(plot_contact(out / f"{stem}.png", _cycle_percent(time), series.peak_pressure * 1e-6,
                              series.mean_pressure * 1e-6, series.contact_fraction * 100.0, title=title))
    return paths


def _print_rows(stream: TextIO, title: str, rows: list[tuple[str, str]]) -> None:
    width = max(len(k) for k, _ in rows)
    stream.write(f"\n{title}\n" + "-" * len(title) + "\n")
    for k, v in rows:
        stream.write(f"  {k:<{width}}  {v}\n")
    stream.flush()


def run_liner(args, *, stream: TextIO = sys.stdout) -> dict:
    """``msk liner``: liner contact from a force history file; writes liner_contact.{csv,sto,png}, summary.json."""
    from contact.liner import build_liner, liner_contact_history

    from .record.tables import write_summary_json

    time, force, cols = read_force_history(args.forces, args.columns)
    if args.body_weight is not None:
        force = force * (args.body_weight / 100.0)
    out = prepare_output_dir(args.out, overwrite=args.overwrite)
    geometry = _liner_geometry(args)
    liner = build_liner(geometry)
    progress = TqdmProgress("liner contact", enabled=not getattr(args, "quiet", False))
    t0 = time_module.perf_counter()
    if args.frame == "pelvis":
        series = liner_contact_history(force, liner=liner, cup_inclination_deg=args.cup_inclination_deg,
                                       cup_anteversion_deg=args.cup_anteversion_deg, side=args.side,
                                       progress=progress)
    else:
        from contact.laws import LinearLaw
        from contact.solver import solve_history

        series = solve_history(liner.bed, liner.gap(), LinearLaw(), -force, progress=progress)
    seconds = time_module.perf_counter() - t0
    progress.close()
    summary = {"source": str(args.forces), "force_columns": list(cols), "force_frame": args.frame,
               "n_frames": int(time.size), "liner": _liner_dict(geometry, args), **liner_summary(series, time, seconds)}
    write_contact_outputs(out, "liner_contact", time, series, title="Liner contact")
    write_summary_json(out / "summary.json", summary)
    _print_liner(stream, summary)
    stream.write(f"\nwrote {out}/liner_contact.csv, .sto, .png and summary.json\n")
    return summary


def _liner_dict(geometry, args) -> dict:
    return {"head_diameter_mm": geometry.head_diameter_mm, "radial_clearance_mm": geometry.radial_clearance_mm,
            "thickness_mm": geometry.thickness_mm, "cup_outer_diameter_mm": geometry.cup_outer_diameter_mm,
            "n_faces": int(geometry.n_faces), "cup_inclination_deg": args.cup_inclination_deg,
            "cup_anteversion_deg": args.cup_anteversion_deg}


def _print_liner(stream: TextIO, s: dict) -> None:
    _print_rows(stream, "Liner contact (linear UHMWPE springs, 3-D Newton)", [
        ("peak pressure", f"{s['liner_peak_pressure_mpa']:.2f} MPa at t = {s['liner_peak_time_s']:.3f} s"),
        ("mean pressure at peak", f"{s['liner_mean_pressure_mpa_at_peak']:.2f} MPa"),
        ("contact area at peak", f"{s['liner_contact_area_mm2_at_peak']:.0f} mm^2 "
                                 f"({s['liner_contact_area_pct_at_peak']:.1f} % of the bearing surface)"),
        ("edge-loaded frames", f"{s['liner_edge_loading_frames']}"),
        ("max residual |r|/|F|", f"{s['liner_max_residual']:.1e}"),
        ("time per frame", f"{s['liner_seconds_per_frame'] * 1e3:.2f} ms"),
    ])


def run_hipstress(args, *, stream: TextIO = sys.stdout) -> dict:
    """``msk hipstress``: the analytic (Iglic) hip-stress model for one radiographic case; prints its report."""
    from contact.hipstress import hip_stress_case

    weight = None if args.mass is None else args.mass * GRAVITY
    case = hip_stress_case(force_n=args.force, inclination_deg=args.inclination_deg, ce_angle_deg=args.ce_deg,
                           head_radius_mm=args.head_radius_mm, body_weight_n=weight)
    stream.write(case.format_report())
    return {"hipstress_peak_pressure_mpa": case.peak * 1e-6, "hipstress_pole_deg": float(np.degrees(case.pole))}


def run_simulate(args, *, stream: TextIO = sys.stdout) -> dict:
    raise NotImplementedError("msk simulate is being wired to the pipeline")
