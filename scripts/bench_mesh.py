"""Our mesh helpers against trimesh's, side by side in one run: ray-cast liner thickness and sphere fit.

Ray casting: ``contact.kernel.mesh.thickness_by_ray`` (Moller-Trumbore on the 24 back triangles nearest each
ray's direction, brute force for the rest) vs ``trimesh.ray.ray_triangle.RayMeshIntersector`` (trimesh's pure-numpy
engine; embree is not a dependency) with first hits only. Sphere fit: ``contact.kernel.mesh.fit_sphere`` (algebraic
linear least squares) vs ``trimesh.nsphere.fit_nsphere`` (iterative scipy leastsq on the radii, xtol 1e-8, radius =
mean distance). Prints the timings and the largest difference of each pair.
    python scripts/bench_mesh.py [--faces 22752] [--repeats 3] [--jitter-um 2]
"""

from __future__ import annotations

import argparse
import sys
import time
from typing import TextIO

import numpy as np
import trimesh
from trimesh.nsphere import fit_nsphere
from trimesh.ray.ray_triangle import RayMeshIntersector

from contact import LinerGeometry, build_liner
from contact.kernel.mesh import fit_sphere, thickness_by_ray


def _best(fn, repeats: int):
    out, best = None, np.inf
    for _ in range(repeats):
        t0 = time.perf_counter()
        out = fn()
        best = min(best, time.perf_counter() - t0)
    return out, best


def trimesh_thickness(origins, directions, back_vertices, back_faces) -> np.ndarray:
    """First-hit distance [m] (m,) along each ray with trimesh's triangle intersector (NaN where a ray misses)."""
    mesh = trimesh.Trimesh(back_vertices, back_faces, process=False)
    loc, ray, _ = RayMeshIntersector(mesh).intersects_location(origins, directions, multiple_hits=False)
    dist = np.full(len(origins), np.nan)
    dist[ray] = np.einsum("ij,ij->i", loc - origins[ray], directions[ray])
    return dist


def run(*, n_faces: int = 22752, repeats: int = 3, jitter_um: float = 2.0, stream: TextIO = sys.stdout) -> dict:
    """Bench both pairs on the default liner (bearing points, a faceted back surface 9 mm behind, jittered)."""
    rng = np.random.default_rng(0)
    liner = build_liner(LinerGeometry(n_faces=n_faces))
    bed = liner.bed
    r = np.linalg.norm(liner.vertices, axis=1, keepdims=True)
    back_v = liner.vertices * (r + 9e-3 + jitter_um * 1e-6 * rng.standard_normal(r.shape)) / r
    back_f = liner.faces[:, ::-1]
    ours, t_ours = _best(lambda: thickness_by_ray(bed.points, -bed.normals, back_v, back_f, bed.centre), repeats)
    try:
        import rtree  # noqa: F401  (trimesh's triangle intersector builds an r-tree; not a project dependency)
    except ImportError:
        stream.write("trimesh's RayMeshIntersector needs rtree (pip install rtree): ray comparison skipped\n")
        theirs, t_theirs = np.full(len(ours), np.nan), float("nan")
    else:
        theirs, t_theirs = _best(lambda: trimesh_thickness(bed.points, -bed.normals, back_v, back_f), repeats)
    ray_diff = float(np.nanmax(np.abs(ours - theirs), initial=np.nan)) if np.isfinite(theirs).any() else float("nan")
    misses = int(np.isnan(theirs).sum())
    pts = liner.vertices * (1.0 + jitter_um * 1e-6 / float(r.mean()) * rng.standard_normal(r.shape))
    fits = {}
    for label, p in (("exact sphere", liner.vertices), (f"jitter {jitter_um:g} um", pts)):
        (c1, r1, _), t1 = _best(lambda p=p: fit_sphere(p), repeats)
        (c2, r2, _), t2 = _best(lambda p=p: fit_nsphere(p), repeats)
        fits[label] = (t1, t2, float(np.abs(c1 - c2).max()), abs(r1 - r2))
    w = stream.write
    w(f"liner: {len(bed.points)} rays onto {len(back_f)} back triangles; {len(liner.vertices)} vertices to fit\n")
    w(f"{'':24s}{'ours':>12s}{'trimesh':>12s}{'max |diff|':>14s}\n")
    w(f"{'ray-cast thickness':24s}{t_ours * 1e3:10.1f}ms{t_theirs * 1e3:10.1f}ms{ray_diff:12.3g} m"
      f"   ({misses} trimesh misses)\n")
    for label, (t1, t2, dc, dr) in fits.items():
        w(f"{'sphere fit, ' + label:24s}{t1 * 1e3:10.2f}ms{t2 * 1e3:10.2f}ms{max(dc, dr):12.3g} m"
          f"   (centre {dc:.3g} m, radius {dr:.3g} m)\n")
    return {"ray": (t_ours, t_theirs, ray_diff, misses), "fit": fits}


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--faces", type=int, default=22752)
    ap.add_argument("--repeats", type=int, default=3)
    ap.add_argument("--jitter-um", type=float, default=2.0)
    a = ap.parse_args(argv)
    run(n_faces=a.faces, repeats=a.repeats, jitter_um=a.jitter_um)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
