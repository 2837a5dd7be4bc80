"""The main job behind the CLI: motion -> musculoskeletal pipeline -> contact -> files and replay.

Functions here are what ``msk simulate`` / ``msk liner`` / ``msk hipstress`` run; notebooks and the sweep engine
call the stage APIs (``msk.simulate``, ``contact``) directly. Output files are written atomically.
"""

from __future__ import annotations

import sys
import time as time_module
from dataclasses import dataclass
from pathlib import Path
from typing import TextIO

import numpy as np

from .errors import MotionFormatError, MskError, OutputExistsError
from .report import (
    cycle_percent,
    hip_table,
    liner_dict,
    liner_summary,
    msk_summary,
    peak_frame,
    print_cartilage,
    print_liner,
    print_msk,
    write_contact_outputs,
)

GRAVITY = 9.81  # [m/s^2], as in MyoLeg (opt.gravity)

__all__ = ["prepare_output_dir", "TqdmProgress", "read_force_history", "load_motion", "pelvis_from_femur",
           "write_replay", "run_simulate", "run_liner", "run_hipstress"]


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
        try:
            table = read_csv(path)
        except ValueError as exc:  # the generic table reader names the line; re-raise in the package's error type
            raise MotionFormatError(f"not a readable CSV force table ({exc})", path=str(path)) from None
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
               "n_frames": int(time.size), "liner": liner_dict(geometry, args), **liner_summary(series, time, seconds)}
    write_contact_outputs(out, "liner_contact", time, series, title="Liner contact")
    write_summary_json(out / "summary.json", summary)
    print_liner(stream, summary)
    stream.write(f"\nwrote {out}/liner_contact.csv, .sto, .png and summary.json\n")
    return summary


def run_hipstress(args, *, stream: TextIO = sys.stdout) -> dict:
    """``msk hipstress``: the analytic (Iglic) hip-stress model for one radiographic case; prints its report."""
    from contact.hipstress import hip_stress_case

    weight = None if args.mass is None else args.mass * GRAVITY
    case = hip_stress_case(force_n=args.force, inclination_deg=args.inclination_deg, ce_angle_deg=args.ce_deg,
                           head_radius_mm=args.head_radius_mm, body_weight_n=weight)
    stream.write(case.format_report())
    return {"hipstress_peak_pressure_mpa": case.peak * 1e-6, "hipstress_pole_deg": float(np.degrees(case.pole))}


def load_motion(args, model):
    """The motion named on the command line: a built-in one (on ``model``) or the user's OpenSim files."""
    if args.kinematics is not None:
        from .io.convert import load_opensim_motion

        in_degrees = {"auto": None, "yes": True, "no": False}[args.in_degrees]
        return load_opensim_motion(args.kinematics, args.grf, args.external_loads, in_degrees=in_degrees,
                                   time_range=None if args.time_range is None else tuple(args.time_range),
                                   unknown_coordinates="drop" if args.ignore_unknown_coordinates else "error")
    from .motions import builtin_motion

    return builtin_motion(args.motion, side=args.side, n_frames=args.frames, model=model)


def run_simulate(args, *, stream: TextIO = sys.stdout) -> dict:
    """``msk simulate``: the main job. Writes hip_contact.{sto,csv,png}, contact tables, summary.json, replay.rrd."""
    from .model import ImplantConfig, build_model
    from .pipeline import simulate
    from .record.plots import plot_hip_force
    from .record.tables import write_csv, write_sto, write_summary_json

    t_start = time_module.perf_counter()
    viewer_error = None
    out = prepare_output_dir(args.out, overwrite=args.overwrite)
    if args.connect:  # fail before the run, not after it
        from .record.rerun_log import check_viewer

        check_viewer(args.connect)
    scale = None
    if args.mass is not None:
        from .model.scaling import SubjectScale

        scale = SubjectScale(mass_kg=args.mass, height_m=args.height)
    implant = ImplantConfig(head_radius=args.head_diameter_mm * 5e-4, cup_inclination_deg=args.cup_inclination_deg,
                            cup_anteversion_deg=args.cup_anteversion_deg)
    model = build_model(scale=scale, implant=implant, hip_wraps=not getattr(args, "myoleg_paths", False),
                        lai_glmax=not getattr(args, "rajagopal_glmax", False))
    motion = load_motion(args, model)
    quiet = getattr(args, "quiet", False)
    progress = TqdmProgress("static optimisation", enabled=not quiet)
    criterion = args.criterion.replace("-", "_")
    result = simulate(motion, model=model, side=args.side, criterion=criterion, progress=progress)
    progress.close()
    summary = msk_summary(result)
    summary["source"] = motion.source or motion.name
    summary["model"] = {"name": "MyoLeg (myo-sim)", "hip_wraps": model.hip_wraps, "lai2017_glmax_tendons":
                        model.lai_glmax, "knee_centre": "Rajagopal 2016 (tibia_r_offset)",
                        "mass_kg": None if scale is None else scale.mass_kg,
                        "height_m": None if scale is None else scale.height_m}
    time = result.time
    cycle = result.cycle_percent if result.cycle_percent is not None else cycle_percent(time)

    names, values = hip_table(result)
    write_sto(out / "hip_contact.sto", time, names, values, name="hip_contact")
    write_csv(out / "hip_contact.csv", time, names, values)
    hip = result.hip
    plot_hip_force(out / "hip_contact.png", cycle, 100.0 * hip.force_bergmann / result.body_weight,
                   frame_label="Bergmann/OrthoLoad", title=f"Hip contact force, {motion.name}, {args.side}")

    series, contact = None, None
    if args.liner and args.hip == "tha":
        from contact.liner import build_liner, liner_contact_history

        geometry = _liner_geometry(args)
        liner = build_liner(geometry)
        bar = TqdmProgress("liner contact", enabled=not quiet)
        t0 = time_module.perf_counter()
        series = liner_contact_history(hip.force_pelvis, liner=liner, cup_inclination_deg=args.cup_inclination_deg,
                                       cup_anteversion_deg=args.cup_anteversion_deg, side=args.side, progress=bar)
        bar.close()
        summary.update(liner_summary(series, time, time_module.perf_counter() - t0))
        summary["liner"] = liner_dict(geometry, args)
        write_contact_outputs(out, "liner_contact", time, series, title="Liner contact")
        from contact.placement import pelvis_from_liner

        contact = _ReplaySurface(liner.vertices, liner.faces, liner.bearing,
                                 pelvis_from_liner(args.cup_inclination_deg, args.cup_anteversion_deg, args.side))
    elif args.liner and args.hip == "natural":
        series, contact = _natural_hip(args, model, result, summary, out, time)

    if args.replay or args.spawn or args.connect:
        t0 = time_module.perf_counter()
        rrd = out / "replay.rrd" if args.replay else None
        try:
            write_replay(rrd, model, result, series, contact, summary, spawn=args.spawn, connect=args.connect)
        except MskError as exc:  # the viewer could not be reached: keep the files, report it, fail at the end
            viewer_error = exc
            summary["viewer_error"] = str(exc)
        summary["replay_seconds"] = time_module.perf_counter() - t0
    summary["wall_seconds"] = time_module.perf_counter() - t_start
    write_summary_json(out / "summary.json", summary)
    print_msk(stream, summary)
    if "liner_peak_pressure_mpa" in summary:
        print_liner(stream, summary)
    if "cartilage_peak_pressure_mpa" in summary:
        print_cartilage(stream, summary)
    stream.write(f"\nwrote results to {out}/ in {summary['wall_seconds']:.1f} s\n")
    if viewer_error is not None:
        raise viewer_error
    return summary


def pelvis_from_femur(model, qpos: np.ndarray, side: str) -> np.ndarray:
    """(n, 3, 3) orientation of the femur body in the pelvis body frame for each row of ``qpos``."""
    import mujoco

    m = model.model
    data = mujoco.MjData(m)
    ip, ifem = model.body_id("pelvis"), model.body_id(f"femur_{side}")
    out = np.empty((len(qpos), 3, 3))
    for k, q in enumerate(qpos):
        data.qpos[:] = q
        mujoco.mj_kinematics(m, data)
        out[k] = data.xmat[ip].reshape(3, 3).T @ data.xmat[ifem].reshape(3, 3)
    return out


def _natural_hip(args, model, result, summary, out, time):
    from contact.cartilage import cartilage_contact_history
    from contact.hipstress import hipstress_history
    from contact.natural_hip import NaturalHip

    hip_geometry = NaturalHip(head_radius_m=args.femoral_head_radius_mm * 1e-3, ce_angle_deg=args.ce_deg)
    bar = TqdmProgress("cartilage contact", enabled=not getattr(args, "quiet", False))
    t0 = time_module.perf_counter()
    hip = result.hip
    rotations = pelvis_from_femur(model, result.states.qpos, args.side)
    cartilage = cartilage_contact_history(hip.force_pelvis, hip=hip_geometry, rotations=rotations, side=args.side,
                                          progress=bar)
    bar.close()
    seconds = time_module.perf_counter() - t0
    series = cartilage.contact
    k = peak_frame(series)
    analytic = hipstress_history(hip.force_pelvis, head_radius_m=hip_geometry.head_radius_m,
                                 ce_angle_deg=args.ce_deg, side=args.side, body_weight_n=result.body_weight)
    valid = np.asarray(analytic.valid, dtype=bool)
    summary.update({
        "cartilage_peak_pressure_mpa": float(series.peak_pressure[k] * 1e-6),
        "cartilage_peak_time_s": float(time[k]),
        "cartilage_mean_pressure_mpa_at_peak": float(series.mean_pressure[k] * 1e-6),
        "cartilage_contact_area_ratio_pct_at_peak": float(series.contact_area[k] / cartilage.cartilage_area * 100.0),
        "cartilage_failed_frames": [int(i) for i in np.flatnonzero(series.status == 2)],
        "cartilage_seconds_per_frame": float(seconds / max(series.n_frames, 1)),
        "hipstress_peak_pressure_mpa": float(np.max(analytic.peak[valid]) * 1e-6) if valid.any() else None,
        "hipstress_invalid_frames": int(np.count_nonzero(~valid)),
        "natural_hip": {"head_radius_mm": args.femoral_head_radius_mm, "ce_angle_deg": args.ce_deg},
    })
    names, values = cartilage.table()
    from .record.plots import plot_contact
    from .record.tables import write_csv, write_sto

    write_csv(out / "cartilage_contact.csv", time, names, values)
    write_sto(out / "cartilage_contact.sto", time, names, values, name="cartilage_contact")
    plot_contact(out / "cartilage_contact.png", cycle_percent(time), series.peak_pressure * 1e-6,
                 series.mean_pressure * 1e-6, series.contact_area / cartilage.cartilage_area * 100.0,
                 title="Cartilage contact (natural hip)", area_label="contact area [% of acetabular cartilage]")
    hs_names, hs_values = analytic.table()
    write_csv(out / "hipstress.csv", time, hs_names, hs_values)
    return series, _ReplaySurface.of_cartilage(cartilage, args.side)


@dataclass(frozen=True)
class _ReplaySurface:
    """The bearing mesh shown in the replay: vertices [m] in the bearing frame, faces, the mask of faces carrying
    springs (None: all), and the bearing frame's orientation in the pelvis (``pelvis_from_bearing``)."""

    vertices: np.ndarray
    faces: np.ndarray
    bearing: np.ndarray | None
    pelvis_from_bearing: np.ndarray

    @classmethod
    def of_cartilage(cls, cartilage, side: str):
        """Acetabular cartilage; the hip frame has pelvis axes, a left hip mirrored in z (un-mirrored here)."""
        v = np.asarray(cartilage.vertices, dtype=float)
        f = np.asarray(cartilage.faces)
        if side == "l":  # hip frame z = -pelvis z: mirror back and keep the winding outward-consistent
            v = v * np.array([1.0, 1.0, -1.0])
            f = f[:, ::-1]
        return cls(v, f, None, np.eye(3))


def write_replay(path, model, result, series, contact, summary, *, spawn=False, connect=None):
    """Record the replay (bones, muscles, hip force arrow, coloured bearing surface, plots, summary panel).

    contact: the :class:`_ReplaySurface` the contact series was solved on (or None).
    """
    from .record import contact_inputs, hip_force_inputs, record_replay, reserve_scalars, world_from_contact_on_pelvis
    from .record.mujoco_scene import extract_scene

    bodies, muscles = extract_scene(model.model, result.states.qpos, result.muscle_solution.activations)
    kw = dict(hip_force_inputs(result.hip, bodies))
    scalars = {
        "hip_force_bw/bergmann": 100.0 * result.hip.force_bergmann / result.body_weight,
        "hip_force_bw/magnitude": result.hip.magnitude_bw,
        "knee_force_bw/magnitude": result.knee.magnitude_bw,
        "residual/pelvis_force_n": np.linalg.norm(result.residual_force, axis=1),
        **reserve_scalars(result.muscle_solution),
    }
    names = {"hip_force_bw/bergmann": ("Fx lateral", "Fy anterior", "Fz superior")}
    if series is not None and contact is not None:
        ci = contact_inputs(series, contact.vertices, contact.faces, contact.bearing)
        scalars.update(ci.pop("scalars"))
        kw.update(ci)
        kw["world_from_contact"] = world_from_contact_on_pelvis(bodies, contact.pelvis_from_bearing,
                                                                centre_body=f"femur_{result.side}")
    def show(v):
        return f"{v:.4g}" if isinstance(v, float) else str(v)

    md = ["# hipcontact run", ""] + [f"- **{k}**: {show(v)}" for k, v in sorted(summary.items())
                                    if isinstance(v, int | float | str)]
    return record_replay(path, time=result.time, cycle_percent=result.cycle_percent, bodies=bodies, muscles=muscles,
                         scalars=scalars, scalar_names=names, summary_markdown="\n".join(md), spawn=spawn,
                         connect=connect, **kw)
