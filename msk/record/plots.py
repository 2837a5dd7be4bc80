"""PNG plots of a run (matplotlib, Agg canvas: no display, no pyplot global state), written atomically.

* :func:`plot_hip_force`: hip contact force components and magnitude [%BW] over the cycle, peak marked.
* :func:`plot_contact`: peak and mean pressure [MPa] and contact area [%] over the cycle, pressure peak marked.

Both take ``excluded``, the frames the summary leaves out (no equilibrium): shaded grey and never the marked peak,
so a plot's peak is the summary's peak. Legends sit below the axes, where they cover no curve.
"""

from __future__ import annotations

import os
import textwrap
from collections.abc import Sequence
from pathlib import Path

import numpy as np
from matplotlib.backends.backend_agg import FigureCanvasAgg
from matplotlib.figure import Figure

from ..io.atomic import atomic_path

__all__ = ["plot_hip_force", "plot_contact", "peak_index", "BERGMANN_COMPONENTS"]


#: component names of the Bergmann/OrthoLoad femur frame (+x lateral, +y anterior, +z superior)
BERGMANN_COMPONENTS = ("Fx lateral", "Fy anterior", "Fz superior")
_EXCLUDED_STYLE = dict(color="0.85", alpha=0.6, lw=0, zorder=0)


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


def _excluded(excluded, n: int) -> np.ndarray:
    """The (n,) bool mask of frames left out of peaks (False everywhere when None)."""
    if excluded is None:
        return np.zeros(n, dtype=bool)
    mask = np.asarray(excluded)
    if mask.shape != (n,) or mask.dtype != bool:
        raise ValueError(f"excluded: expected a bool array of shape ({n},), got {mask.dtype} {mask.shape}")
    return mask


def _shade_excluded(ax, x: np.ndarray, excluded: np.ndarray) -> bool:
    """Grey bands over runs of excluded frames (each frame spans half-way to its neighbours); True if any."""
    if not excluded.any():
        return False
    mid = np.concatenate([[x[0]], 0.5 * (x[1:] + x[:-1]), [x[-1]]])
    edges = np.flatnonzero(np.diff(np.concatenate([[0], excluded.astype(np.int8), [0]])))
    for k, (lo, hi) in enumerate(zip(edges[::2], edges[1::2])):
        left, right = mid[lo], mid[hi]
        if right <= left:  # a single frame at either end of the cycle: give it a visible width
            half = 0.5 * (x.max() - x.min()) / max(len(x) - 1, 1)
            left, right = x[lo] - half, x[lo] + half
        ax.axvspan(left, right, label="excluded frames (no equilibrium)" if k == 0 else None, **_EXCLUDED_STYLE)
    return True


def _plot(ax, x: np.ndarray, y: np.ndarray, excluded: np.ndarray, **style):
    """A curve over the included frames; its values at excluded frames faint and dotted (joined to neighbours),
    never in the legend. Returns the solid line."""
    line = ax.plot(x, np.where(excluded, np.nan, y), **style)[0]
    if excluded.any():
        near = excluded | np.convolve(excluded, [1, 1, 1], mode="same").astype(bool)
        faint = dict(style, lw=0.8, ls=":", alpha=0.5, label=None)
        ax.plot(x, np.where(near, y, np.nan), **faint)
    return line


def _limit_to_included(ax, curves: list[np.ndarray], excluded: np.ndarray, bottom: float | None = None) -> None:
    """y limits from the included frames only (an excluded outlier is clipped, not allowed to squash the rest)."""
    values = np.concatenate([c[~excluded] for c in curves])
    values = values[np.isfinite(values)]
    if not excluded.any() or values.size == 0:
        return
    lo = float(values.min()) if bottom is None else bottom
    hi = float(values.max())
    pad = 0.08 * (hi - lo) if hi > lo else 1.0
    ax.set_ylim(lo - (pad if bottom is None else 0.0), hi + pad)


def peak_index(values, excluded=None) -> int:
    """Index of the largest finite value among the frames not ``excluded`` ((n,) bool); -1 if there is none.

    The same rule as the run summary's peaks (frames without equilibrium are left out)."""
    y = np.asarray(values, dtype=np.float64)
    usable = np.isfinite(y) & ~_excluded(excluded, len(y))
    if not usable.any():
        return -1
    return int(np.flatnonzero(usable)[np.argmax(y[usable])])


def _mark_peak(ax, x: np.ndarray, y: np.ndarray, unit: str, color: str, excluded: np.ndarray) -> int:
    """Mark the peak (see :func:`peak_index`); returns its index (-1 if there is none)."""
    k = peak_index(y, excluded)
    if k < 0:
        return -1
    ax.plot([x[k]], [y[k]], marker="v", color=color, markersize=8, zorder=5)
    ax.axvline(x[k], color=color, lw=0.6, ls=":")
    right_side = x[k] > x.min() + 0.7 * (x.max() - x.min())
    ax.annotate(f"peak {y[k]:.3g} {unit} at {x[k]:.1f} %", (x[k], y[k]), textcoords="offset points",
                xytext=(-8 if right_side else 8, 6), ha="right" if right_side else "left", fontsize=8, color=color)
    lo, hi = ax.get_ylim()
    ax.set_ylim(lo, max(hi, y[k] + 0.15 * (y[k] - lo)))  # head room for the label
    return k


def _title(ax, text: str, width: int = 64) -> None:
    ax.set_title(textwrap.fill(text, width), fontsize=10)


def _legend(fig: Figure, handles: list, ncol: int) -> None:
    """One legend below the axes (outside the data), so it never covers a curve."""
    fig.legend(handles, [h.get_label() for h in handles], loc="outside lower center", ncol=ncol, fontsize=8,
               frameon=False)


def _save(fig: Figure, path: str | os.PathLike[str], dpi: int) -> Path:
    FigureCanvasAgg(fig)
    with atomic_path(path) as tmp:
        fig.savefig(tmp, format="png", dpi=dpi)
    return Path(path)


def plot_hip_force(
    path: str | os.PathLike[str],
    cycle_percent,
    hip_force_bw,
    *,
    component_names: Sequence[str] | None = None,
    frame_label: str = "",
    title: str = "Hip contact force",
    excluded=None,
    dpi: int = 120,
) -> Path:
    """Plot the hip force on the femoral head. cycle_percent: [%] (n,); hip_force_bw: [%BW] (n, 3) in the frame
    named by ``frame_label`` (e.g. "Bergmann/OrthoLoad"); the magnitude's peak is marked.

    component_names: default ``BERGMANN_COMPONENTS`` ("Fx lateral", ...) when ``frame_label`` names the Bergmann
    frame, else ("Fx", "Fy", "Fz"). excluded: (n,) bool, frames left out of the summary (e.g. no equilibrium):
    shaded, and never the marked peak. NaN values are drawn as gaps and never the peak."""
    x = _cycle(cycle_percent)
    f = np.asarray(hip_force_bw, dtype=np.float64)
    if f.shape != (len(x), 3):
        raise ValueError(f"hip_force_bw: expected shape ({len(x)}, 3), got {f.shape}")
    if component_names is None:
        component_names = BERGMANN_COMPONENTS if "bergmann" in frame_label.lower() else ("Fx", "Fy", "Fz")
    if len(component_names) != 3:
        raise ValueError(f"component_names: need 3 names, got {component_names}")
    mask = _excluded(excluded, len(x))
    mag = np.linalg.norm(f, axis=1)
    fig = Figure(figsize=(7.0, 4.4), layout="constrained")
    ax = fig.add_subplot()
    handles = [_plot(ax, x, f[:, j], mask, color=color, lw=1.2, label=name)
               for j, (name, color) in enumerate(zip(component_names, ("tab:red", "tab:green", "tab:blue")))]
    handles.append(_plot(ax, x, mag, mask, color="black", lw=2.0, label="|F|"))
    _limit_to_included(ax, [f[:, 0], f[:, 1], f[:, 2], mag], mask)
    if _shade_excluded(ax, x, mask):
        handles.append(ax.patches[0])
    _mark_peak(ax, x, mag, "%BW", "black", mask)
    ax.axhline(0.0, color="0.6", lw=0.6)
    ax.set_xlabel("cycle [%]")
    ax.set_ylabel("force on the femoral head [%BW]")
    _title(ax, title + (f" ({frame_label} frame)" if frame_label else ""))
    ax.set_xlim(x.min(), x.max() if x.max() > x.min() else x.min() + 1)
    ax.grid(True, alpha=0.3)
    _legend(fig, handles, ncol=len(handles))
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
    excluded=None,
    dpi: int = 120,
) -> Path:
    """Plot peak / mean pressure [MPa] (left axis) and contact area [%] (right axis) over the cycle [%].

    excluded: (n,) bool, frames left out of the summary (no equilibrium, status FAILED): shaded, and never the
    marked pressure peak. NaN values are drawn as gaps and never the peak."""
    x = _cycle(cycle_percent)
    n = len(x)
    peak = _series("peak_pressure_mpa", peak_pressure_mpa, n)
    mean = _series("mean_pressure_mpa", mean_pressure_mpa, n)
    area = _series("contact_area_pct", contact_area_pct, n)
    mask = _excluded(excluded, n)
    fig = Figure(figsize=(7.0, 4.4), layout="constrained")
    ax = fig.add_subplot()
    handles = [_plot(ax, x, peak, mask, color="tab:red", lw=2.0, label="peak pressure"),
               _plot(ax, x, mean, mask, color="tab:orange", lw=1.2, label="mean pressure (area-weighted)")]
    ax.set_ylim(bottom=0.0)
    _limit_to_included(ax, [peak, mean], mask, bottom=0.0)
    if _shade_excluded(ax, x, mask):
        handles.append(ax.patches[0])
    _mark_peak(ax, x, peak, "MPa", "tab:red", mask)
    ax.set_xlabel("cycle [%]")
    ax.set_ylabel("pressure [MPa]")
    ax2 = ax.twinx()
    handles.insert(2, _plot(ax2, x, area, mask, color="tab:blue", lw=1.2, ls="--", label="contact area"))
    ax2.set_ylabel(area_label)
    finite_area = area[np.isfinite(area) & ~mask]
    ax2.set_ylim(0.0, max(1.0, 1.3 * float(finite_area.max())) if finite_area.size else 1.0)
    _title(ax, title)
    ax.set_xlim(x.min(), x.max() if x.max() > x.min() else x.min() + 1)
    ax.grid(True, alpha=0.3)
    _legend(fig, handles, ncol=2 if len(handles) > 3 else 3)
    return _save(fig, path, dpi)
