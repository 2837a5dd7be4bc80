"""The liner's solution methods by name: the 3-D Newton of the kernel and the liner paper's literal variants.

One thin switch above both (so the kernel solver never imports the literal method, nor the other way round).
"""

from __future__ import annotations

from ..kernel.bed import OverlapModel, SpringBed
from ..kernel.frames import Progress
from ..kernel.laws import SpringLaw
from ..kernel.series import ContactSeries
from ..kernel.solver import solve_history_3d
from .literal import solve_history_1d

__all__ = ["METHODS", "solve_history"]

METHODS = ("newton_3d", "literal_1d", "normal_1d")
"""newton_3d: 3-D head translation, overlaps along the normals (default); literal_1d: the paper read literally
(overlap along the load, 1-D translation); normal_1d: overlaps along the normals, 1-D translation."""


def solve_history(
    bed: SpringBed,
    gap: OverlapModel,
    law: SpringLaw,
    forces,
    *,
    rotations=None,
    tol: float = 1e-10,
    max_iter: int = 50,
    x0=None,
    method: str = "newton_3d",
    progress: Progress | None = None,
) -> ContactSeries:
    """Solve every frame of forces [N] (n_frames, 3) (bearing frame, pushing the head in), warm-starting each.

    rotations: (n_frames, 3, 3) bearing_from_head or None. progress(i, n_frames) is called after each frame.
    method: "newton_3d" (default, :func:`contact.kernel.solver.solve_history_3d`), or the liner paper's literal
    variants from :mod:`contact.bearings.literal`: "literal_1d" (overlap along the load, 1-D translation) and
    "normal_1d" (overlap along normals, 1-D); these ignore rotations, tol, max_iter and x0.
    """
    if method in ("literal_1d", "normal_1d"):
        overlap = "load" if method == "literal_1d" else "normal"
        return solve_history_1d(bed, gap, law, forces, overlap=overlap, progress=progress)
    if method != "newton_3d":
        raise ValueError(f"method must be one of {', '.join(METHODS)}, got {method!r}")
    return solve_history_3d(bed, gap, law, forces, rotations=rotations, tol=tol, max_iter=max_iter, x0=x0,
                            progress=progress)
