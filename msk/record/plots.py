"""PNG plots of a run (matplotlib, Agg canvas: no display, no pyplot global state), written atomically.

* :func:`plot_hip_force`: hip contact force components and magnitude [%BW] over the cycle, peak marked.
* :func:`plot_contact`: peak and mean pressure [MPa] and contact area [%] over the cycle, pressure peak marked.
"""

from __future__ import annotations

import os
from collections.abc import Sequence
from pathlib import Path

import numpy as np
from matplotlib.backends.backend_agg import FigureCanvasAgg
from matplotlib.figure import Figure

from ..io.atomic import atomic_path

__all__ = ["plot_hip_force", "plot_contact"]


def _series(name: str, values, n: int) -> np.ndarray:
    v = np.asarray(values, dtype=np.float64)
    if v.shape != (n,):
        raise ValueError(f"{name}: expected shape ({n},), got {v.shape}")
    return v


def _cycle(cycle_percent) -> np.ndarray:
    x = np.asarray(cycle_percent, dtype=np.float64)
    if x.ndim != 1 or len(x) == 0 or not np.all(np.isfinite(x)):
        raise ValueError(f"cycle_percent: expected a finite 1-D array, got shape {x.shape}")
    return x


def _mark_peak(ax, x: np.ndarray, y: np.ndarray, unit: str, color: str) -> int:
    if not np.any(np.isfinite(y)):
        return -1
    k = int(np.nanargmax(y))
    ax.plot([x[k]], [y[k]], marker="v", color=color, markersize=8, zorder=5)
    ax.axvline(x[k], color=color, lw=0.6, ls=":")
    right_side = x[k] > x.min() + 0.7 * (x.max() - x.min())
    ax.annotate(f"peak {y[k]:.3g} {unit} at {x[k]:.1f} %", (x[k], y[k]), textcoords="offset points",
                xytext=(-8 if right_side else 8, 6), ha="right" if right_side else "left", fontsize=8, color=color)
    lo, hi = ax.get_ylim()
    ax.set_ylim(lo, max(hi, y[k] + 0.15 * (y[k] - lo)))  # head room for the label
    return k


def _save(fig: Figure, path: str | os.PathLike[str], dpi: int) -> Path:
    FigureCanvasAgg(fig)
    fig.tight_layout()
    with atomic_path(path) as tmp:
        fig.savefig(tmp, format="png", dpi=dpi)
    return Path(path)


def plot_hip_force(
    path: str | os.PathLike[str],
    cycle_percent,
    hip_force_bw,
    *,
    component_names: Sequence[str] = ("Fx", "Fy", "Fz"),
    frame_label: str = "",
    title: str = "Hip contact force",
    dpi: int = 120,
) -> Path:
    """Plot the hip force on the femoral head. cycle_percent: [%] (n,); hip_force_bw: [%BW] (n, 3) in the frame
    named by ``frame_label`` (e.g. "femur, Bergmann"); the magnitude's peak is marked."""
    x = _cycle(cycle_percent)
    f = np.asarray(hip_force_bw, dtype=np.float64)
    if f.shape != (len(x), 3):
        raise ValueError(f"hip_force_bw: expected shape ({len(x)}, 3), got {f.shape}")
    if len(component_names) != 3:
        raise ValueError(f"component_names: need 3 names, got {component_names}")
    mag = np.linalg.norm(f, axis=1)
    fig = Figure(figsize=(7.0, 4.0))
    ax = fig.add_subplot()
    for j, (name, color) in enumerate(zip(component_names, ("tab:red", "tab:green", "tab:blue"))):
        ax.plot(x, f[:, j], color=color, lw=1.2, label=name)
    ax.plot(x, mag, color="black", lw=2.0, label="|F|")
    _mark_peak(ax, x, mag, "%BW", "black")
    ax.axhline(0.0, color="0.6", lw=0.6)
    ax.set_xlabel("cycle [%]")
    ax.set_ylabel("force on the femoral head [%BW]")
    ax.set_title(title + (f" ({frame_label} frame)" if frame_label else ""))
    ax.set_xlim(x.min(), x.max() if x.max() > x.min() else x.min() + 1)
    ax.grid(True, alpha=0.3)
    ax.legend(loc="best", fontsize=8)
    return _save(fig, path, dpi)


def plot_contact(
    path: str | os.PathLike[str],
    cycle_percent,
    peak_pressure_mpa,
    mean_pressure_mpa,
    contact_area_pct,
    *,
    title: str = "Liner contact",
    area_label: str = "contact area [% of liner surface]",
    dpi: int = 120,
) -> Path:
    """Plot peak / mean pressure [MPa] (left axis) and contact area [%] (right axis) over the cycle [%]."""
    x = _cycle(cycle_percent)
    n = len(x)
    peak = _series("peak_pressure_mpa", peak_pressure_mpa, n)
    mean = _series("mean_pressure_mpa", mean_pressure_mpa, n)
    area = _series("contact_area_pct", contact_area_pct, n)
    fig = Figure(figsize=(7.0, 4.0))
    ax = fig.add_subplot()
    ax.plot(x, peak, color="tab:red", lw=2.0, label="peak pressure")
    ax.plot(x, mean, color="tab:orange", lw=1.2, label="mean pressure (area-weighted)")
    ax.set_ylim(bottom=0.0)
    _mark_peak(ax, x, peak, "MPa", "tab:red")
    ax.set_xlabel("cycle [%]")
    ax.set_ylabel("pressure [MPa]")
    ax2 = ax.twinx()
    ax2.plot(x, area, color="tab:blue", lw=1.2, ls="--", label="contact area")
    ax2.set_ylabel(area_label)
    ax2.set_ylim(0.0, max(1.0, 1.3 * float(np.nanmax(area))) if np.any(np.isfinite(area)) else 1.0)
    ax.set_title(title)
    ax.set_xlim(x.min(), x.max() if x.max() > x.min() else x.min() + 1)
    ax.grid(True, alpha=0.3)
    lines = ax.get_lines()[:2] + ax2.get_lines()[:1]
    ax.legend(lines, [ln.get_label() for ln in lines], loc="lower right", fontsize=8)
    return _save(fig, path, dpi)
