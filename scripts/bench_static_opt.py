"""Benchmark static optimisation: ms per frame for each casadi QP plugin (warm vs cold) and ipopt.

Synthetic but gait-like problem: 201 frames x 80 muscles x 18 coordinates, each muscle crossing 1-3
neighbouring coordinates with 1-6 cm moment arms varying over the cycle, F0 200-3000 N, targets produced by a
smooth feasible activation pattern (so reserves stay small, as in a well-posed gait trial).

    python scripts/bench_static_opt.py [--frames 201 --muscles 80 --coords 18 --repeat 2]
"""

from __future__ import annotations

import argparse
import sys
import time

import numpy as np

from msk.dynamics.static_opt import QP_SOLVERS, MuscleProblem, build_static_optimization, solve_static_optimization


def synthetic_problem(n_frames: int = 201, n_muscle: int = 80, n_coord: int = 18, seed: int = 0):
    """(MuscleProblem, hip_force_map) with gait-like smooth variation over one cycle."""
    rng = np.random.default_rng(seed)
    crosses = np.zeros((n_coord, n_muscle), bool)
    for j in range(n_muscle):
        k = rng.integers(1, 4)
        start = rng.integers(0, n_coord - k + 1)
        crosses[start:start + k, j] = True
    phase = np.linspace(0.0, 2 * np.pi, n_frames)[:, None]
    base = rng.uniform(-0.06, 0.06, (n_coord, n_muscle)) * crosses
    arms = base[None] * (1 + 0.3 * np.sin(phase[:, :, None] + rng.uniform(0, 2 * np.pi, (n_coord, n_muscle))))
    f0 = rng.uniform(200, 3000, n_muscle)
    gain = f0 * (0.7 + 0.3 * np.cos(phase + rng.uniform(0, 2 * np.pi, n_muscle)))
    passive = f0 * 0.02 * (1 + np.sin(phase + rng.uniform(0, 2 * np.pi, n_muscle)))
    a_true = 0.25 * (1 + np.sin(phase + rng.uniform(0, 2 * np.pi, n_muscle)))
    target = np.einsum("fcm,fm->fc", arms, gain * a_true + passive)
    problem = MuscleProblem(tuple(f"q{i}" for i in range(n_coord)), tuple(f"m{j}" for j in range(n_muscle)),
                            arms, gain, passive, target, f0)
    directions = rng.normal(size=(3, n_muscle))
    directions /= np.linalg.norm(directions, axis=0)
    A = np.broadcast_to(directions, (n_frames, 3, n_muscle)) * (0.5 + 0.5 * rng.random(n_muscle))
    b = np.tile([0.0, 0.0, -700.0], (n_frames, 1))
    return problem, (A, b)


def run(n_frames: int, n_muscle: int, n_coord: int, repeat: int, out=sys.stdout) -> dict[str, float]:
    problem, hip = synthetic_problem(n_frames, n_muscle, n_coord)
    t0 = time.perf_counter()
    build_static_optimization(problem)
    print(f"problem: {n_frames} frames x {n_muscle} muscles x {n_coord} coordinates; build "
          f"{(time.perf_counter() - t0) * 1e3:.1f} ms", file=out)
    print(f"{'criterion':14s} {'solver':8s} {'start':5s} {'ms/frame':>9s} {'solver ms':>9s} {'max|a-ref|':>10s} "
          f"{'max|r| Nm':>9s} failed", file=out)
    results = {}
    cases = [("activation", s, w) for s in QP_SOLVERS for w in (True, False)]
    cases += [("activation", "ipopt", True), ("min_hip_force", "ipopt", True), ("min_hip_force", "ipopt", False),
              ("min_hip_force", "daqp", True)]
    refs = {}
    for criterion, solver, warm in cases:
        kw = {"hip_force_map": hip} if criterion == "min_hip_force" else {}
        best, sol = np.inf, None
        for _ in range(repeat):
            t0 = time.perf_counter()
            sol = solve_static_optimization(problem, criterion=criterion, solver=solver, warm_start=warm, **kw)
            best = min(best, time.perf_counter() - t0)
        ref = refs.setdefault(criterion, sol)
        ms = best / n_frames * 1e3
        results[f"{criterion}/{solver}/{'warm' if warm else 'cold'}"] = ms
        print(f"{criterion:14s} {solver:8s} {'warm' if warm else 'cold':5s} {ms:9.3f} "
              f"{np.median(sol.solve_seconds) * 1e3:9.3f} {np.nanmax(np.abs(sol.activations - ref.activations)):10.2e} "
              f"{np.nanmax(np.abs(sol.reserves)):9.3g} {len(sol.failed_frames)}", file=out)
    return results


def main(argv: list[str] | None = None) -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--frames", type=int, default=201)
    parser.add_argument("--muscles", type=int, default=80)
    parser.add_argument("--coords", type=int, default=18)
    parser.add_argument("--repeat", type=int, default=2, help="best of N runs per case")
    args = parser.parse_args(argv)
    run(args.frames, args.muscles, args.coords, args.repeat)


if __name__ == "__main__":
    main()
