"""What an OpenSim import converted, approximated and left out (:class:`ConversionReport`), optionally with the
muscle paths compared against OpenSim's own (:class:`PathComparison`, filled by
:func:`msk.opensim_import.compare.compare_paths`), as markdown."""

from __future__ import annotations

from dataclasses import dataclass, replace

import numpy as np

__all__ = ["ConversionReport", "PathComparison", "MuscleCoordinateError"]


@dataclass(frozen=True)
class MuscleCoordinateError:
    """Worst differences MJCF - OpenSim for one muscle and one coordinate it crosses, over the pose grid.

    moment_arm_m: [m] max |r_mjcf - r_osim|; length_m: [m] max |L_mjcf - L_osim| (path length over all poses).
    """

    muscle: str
    coordinate: str
    moment_arm_m: float
    length_m: float
    max_moment_arm_m: float


@dataclass(frozen=True)
class PathComparison:
    """Muscle paths of the MJCF against OpenSim (``Muscle.computeMomentArm`` / ``getLength``) on a pose grid:
    ``values_per_coordinate`` values over each crossed coordinate's range, the others at 0 (clipped)."""

    values_per_coordinate: int
    errors: tuple[MuscleCoordinateError, ...]
    marker_error_m: float = float("nan")

    def worst(self, n: int = 15, coordinates: tuple[str, ...] | None = None) -> tuple[MuscleCoordinateError, ...]:
        rows = [e for e in self.errors if coordinates is None or e.coordinate in coordinates]
        return tuple(sorted(rows, key=lambda e: -e.moment_arm_m)[:n])

    def max_moment_arm_error(self, prefix: str = "", exclude: tuple[str, ...] = ()) -> float:
        v = [e.moment_arm_m for e in self.errors if e.coordinate.startswith(prefix) and e.muscle not in exclude]
        return float(max(v)) if v else float("nan")


@dataclass(frozen=True)
class ConversionReport:
    """One import. mass: [kg] of the MJCF; dependents: the coupled joints with their quartic fit errors;
    approximations: each element not converted exactly, and how; skipped_forces: non-muscle forces left out;
    coordinates_without_muscles: coordinates no muscle crosses (driven by reserves / torque actuators)."""

    model_name: str
    source: str
    mass: float
    n_bodies: int
    coordinates: tuple[str, ...]
    dependents: tuple
    muscles: tuple[str, ...]
    n_markers: int
    approximations: tuple[str, ...]
    skipped_forces: tuple[str, ...]
    coordinates_without_muscles: tuple[str, ...]
    skipped_meshes: int = 0
    conditional_muscles: tuple[str, ...] = ()
    paths: PathComparison | None = None
    import_seconds: float = float("nan")

    def with_paths(self, paths: PathComparison) -> ConversionReport:
        return replace(self, paths=paths)

    @property
    def max_fit_error(self) -> float:
        return max((d.max_fit_error for d in self.dependents), default=0.0)

    def to_markdown(self) -> str:
        out = [f"# OpenSim import: {self.model_name}", "", f"Source: `{self.source}`", "",
               f"- bodies: {self.n_bodies}, mass {self.mass:.3f} kg",
               f"- coordinates ({len(self.coordinates)}): {', '.join(self.coordinates)}",
               f"- muscles: {len(self.muscles)}; markers: {self.n_markers}"]
        if np.isfinite(self.import_seconds):
            out.append(f"- import time: {self.import_seconds:.2f} s")
        if self.coordinates_without_muscles:
            out.append(f"- coordinates no muscle crosses (reserves / torque actuators): "
                       f"{', '.join(self.coordinates_without_muscles)}")
        if self.skipped_forces:
            out.append(f"- forces left out (not muscles): {', '.join(self.skipped_forces)}")
        if self.skipped_meshes:
            out.append(f"- visual meshes left out: {self.skipped_meshes}")
        out += ["", "## Dependent joints (quartic fits over the independent coordinate's range)", "",
                "| joint | of coordinate | max fit error | from |", "|---|---|---|---|"]
        for d in self.dependents:
            err = f"{d.max_fit_error * 1e3:.4f} mm" if d.unit == "m" else f"{np.degrees(d.max_fit_error):.4f} deg"
            out.append(f"| {d.joint} | {d.independent} | {err} | `{d.source}` |")
        out += ["", "## Approximations", ""] + [f"- {a}" for a in self.approximations]
        if self.paths is not None:
            p = self.paths
            out += ["", f"## Muscle paths against OpenSim ({p.values_per_coordinate} values per crossed coordinate)",
                    ""]
            if np.isfinite(p.marker_error_m):
                out.append(f"Marker positions on the same poses: max error {p.marker_error_m * 1e3:.3f} mm.")
                out.append("")
            for prefix in ("hip", "knee", "ankle"):
                line = (f"- max moment-arm error on {prefix} coordinates: "
                        f"{p.max_moment_arm_error(prefix) * 1e3:.2f} mm")
                if self.conditional_muscles:
                    line += (f"; {p.max_moment_arm_error(prefix, self.conditional_muscles) * 1e3:.2f} mm without "
                             "the muscles with conditional path points (marked *)")
                out.append(line)
            out += ["", "| muscle | coordinate | max moment-arm error [mm] | max path-length error [mm] | "
                    "max moment arm [mm] |", "|---|---|---|---|---|"]
            for e in p.worst(25):
                star = "*" if e.muscle in self.conditional_muscles else ""
                out.append(f"| {e.muscle}{star} | {e.coordinate} | {e.moment_arm_m * 1e3:.2f} | "
                           f"{e.length_m * 1e3:.2f} | {e.max_moment_arm_m * 1e3:.1f} |")
        return "\n".join(out) + "\n"
