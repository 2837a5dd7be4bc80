"""Static optimisation: muscle activations, forces and reserve torques per frame (casadi; one QP per frame).

The problem (:class:`MuscleProblem`, :func:`build_static_optimization`) lives in :mod:`msk.dynamics.so_problem` and is
re-exported here. One casadi solver is built per call with the per-frame data as inputs, then called frame by
frame, warm-started from the previous frame where the plugin uses it. Every frame gets a :class:`SolverStatus`;
a failed or infeasible frame keeps NaN in its rows (never zeros) and its index is reported
(``MuscleSolution.failed_frames``; ``raise_on_failure=True`` raises :class:`~msk.errors.InfeasibleFrameError`).
"""

from __future__ import annotations

import contextlib
import enum
import signal
import threading
import time
from collections.abc import Callable, Iterator
from dataclasses import dataclass

import casadi as ca
import numpy as np

from ..errors import InfeasibleFrameError
from .so_problem import CRITERIA, MuscleProblem, MuscleProblemError, StaticOptimizationQP, build_static_optimization

__all__ = [
    "CRITERIA",
    "QP_SOLVERS",
    "MuscleProblem",
    "MuscleProblemError",
    "StaticOptimizationQP",
    "SolverStatus",
    "MuscleSolution",
    "build_static_optimization",
    "solve_static_optimization",
    "solve_qp_frames",
]

#: QP plugins (casadi ``conic``) with the options used here; "daqp" is the default (fastest exact one measured
#: by scripts/bench_static_opt.py). "ipopt" (casadi ``nlpsol``) solves any criterion through its Function.
QP_SOLVERS: dict[str, dict] = {
    "daqp": {"daqp": {"primal_tol": 1e-10, "dual_tol": 1e-10}},
    "qpoases": {"printLevel": "none"},
    "osqp": {"osqp": {"verbose": False, "eps_abs": 1e-10, "eps_rel": 1e-10, "max_iter": 20000, "polish": True}},
    "highs": {"highs": {"output_flag": False}},
    "proxqp": {"proxqp": {"eps_abs": 1e-10}},
}
_IPOPT_OPTIONS = {"ipopt.print_level": 0, "ipopt.sb": "yes", "print_time": False, "ipopt.tol": 1e-10,
                  "ipopt.jac_c_constant": "yes", "ipopt.bound_relax_factor": 0.0, "ipopt.max_iter": 500}
_DEFAULT_SOLVER = {"activation": "daqp", "min_hip_force": "ipopt"}
_FEASIBILITY_TOL = 1e-6   # relative equality residual accepted from a solver that reports success
_BOUND_TOL = 1e-8         # bound violation accepted (then clipped)


class SolverStatus(enum.IntEnum):
    """Outcome of one frame."""

    OPTIMAL = 0                #: solved; every |reserve| <= reserve_threshold
    OPTIMAL_WITH_RESERVES = 1  #: solved; some |reserve| > reserve_threshold (see ``reserves``)
    INFEASIBLE = 2             #: the solver proved the constraints infeasible (possible only with reserve_limit)
    FAILED = 3                 #: no solution (iteration limit, numerical trouble, result violating constraints)

    @property
    def solved(self) -> bool:
        return self in (SolverStatus.OPTIMAL, SolverStatus.OPTIMAL_WITH_RESERVES)


@dataclass(frozen=True)
class MuscleSolution:
    """Static-optimisation result, one row per frame; rows of failed frames are NaN.

    activations: shape (n_frames, n_muscle), in [0, 1]. forces: [N], (n_frames, n_muscle), tension
    ``gain * a + passive``. reserves: [N m], (n_frames, n_coord), on ``coordinate_names``: the coordinates with
    reserve actuators (the problem's, less its torque coordinates). upper_body_torque: [N m],
    (n_frames, n_torque), the ideal torque actuators on ``upper_body_names`` (the problem's
    ``torque_coordinates``; not reserves: neither counted in ``reserves`` nor in the status). status:
    (n_frames,) int8 of :class:`SolverStatus`. objective: (n_frames,) criterion value J. iterations:
    (n_frames,) int, -1 when the plugin does not report it. solve_seconds: [s], (n_frames,) wall time of each
    solver call.
    """

    coordinate_names: tuple[str, ...]
    muscle_names: tuple[str, ...]
    activations: np.ndarray
    forces: np.ndarray
    reserves: np.ndarray
    status: np.ndarray
    objective: np.ndarray
    iterations: np.ndarray
    solve_seconds: np.ndarray
    criterion: str
    solver: str
    upper_body_names: tuple[str, ...] = ()
    upper_body_torque: np.ndarray | None = None

    def __post_init__(self) -> None:
        if self.upper_body_torque is None:
            empty = np.zeros((self.status.shape[0], 0))
            empty.setflags(write=False)
            object.__setattr__(self, "upper_body_torque", empty)

    @property
    def n_frames(self) -> int:
        return int(self.status.shape[0])

    @property
    def failed_frames(self) -> tuple[int, ...]:
        """Indices of frames that are INFEASIBLE or FAILED."""
        return tuple(int(k) for k in np.flatnonzero(self.status >= SolverStatus.INFEASIBLE))

    @property
    def reserve_frames(self) -> tuple[int, ...]:
        """Indices of solved frames whose reserves exceed the threshold (OPTIMAL_WITH_RESERVES)."""
        return tuple(int(k) for k in np.flatnonzero(self.status == SolverStatus.OPTIMAL_WITH_RESERVES))

    def frame_status(self, frame: int) -> SolverStatus:
        return SolverStatus(int(self.status[frame]))


def _is_infeasible(solver: str, stats: dict) -> bool:
    status = stats.get("return_status")
    if solver == "daqp" and status == -1:  # DAQP_EXIT_INFEASIBLE
        return True
    return "infeasib" in str(status).lower()


def _qp_caller(qp: StaticOptimizationQP, solver: str):
    """casadi conic for the union sparsity of all frames; returns call(k, warm) -> (x, lam_x, lam_a, stats)."""
    if solver not in QP_SOLVERS:
        raise MuscleProblemError(f"unknown QP solver {solver!r}; valid: {', '.join([*QP_SOLVERS, 'ipopt'])}")
    if not ca.has_conic(solver):
        raise MuscleProblemError(f"casadi has no {solver!r} plugin in this installation")
    H_pat = np.any(qp.hessian != 0, axis=0) | np.eye(qp.n_var, dtype=bool)
    B_pat = np.any(qp.constraint_matrix != 0, axis=0)
    hc, hr = np.nonzero(H_pat.T)   # column-major (CCS) order of the nonzeros
    bc, br = np.nonzero(B_pat.T)
    h_sp = ca.Sparsity.triplet(qp.n_var, qp.n_var, hr.tolist(), hc.tolist())
    b_sp = ca.Sparsity.triplet(B_pat.shape[0], qp.n_var, br.tolist(), bc.tolist())
    S = ca.conic("static_opt", solver, {"h": h_sp, "a": b_sp}, {**QP_SOLVERS[solver], "error_on_fail": False})
    H_const = ca.DM(h_sp, qp.hessian[0][hr, hc]) if qp.hessian_is_constant else None
    lbx, ubx = ca.DM(qp.lower), ca.DM(qp.upper)

    def call(k: int, warm: tuple | None):
        H = H_const if H_const is not None else ca.DM(h_sp, qp.hessian[k][hr, hc])
        A = ca.DM(b_sp, qp.constraint_matrix[k][br, bc])
        c = qp.constraint_rhs[k]
        args = {"h": H, "g": qp.gradient[k], "a": A, "lba": c, "uba": c, "lbx": lbx, "ubx": ubx}
        if warm is not None:
            args.update(x0=warm[0], lam_x0=warm[1], lam_a0=warm[2])
        r = S(**args)
        return r["x"], r["lam_x"], r["lam_a"], S.stats()

    return call


def _nlp_caller(qp: StaticOptimizationQP, options: dict | None):
    """casadi nlpsol (ipopt) with p = [vec(B_k) column-major, theta_k]; returns call(k, warm)."""
    nc, nv = qp.problem.n_coord, qp.n_var
    n_theta = qp.objective_parameters.shape[1]
    x = ca.SX.sym("x", nv)
    p = ca.SX.sym("p", nc * nv + n_theta)
    g = ca.reshape(p[:nc * nv], nc, nv) @ x
    f = qp.objective(x, p[nc * nv:])
    S = ca.nlpsol("static_opt", "ipopt", {"x": x, "p": p, "f": f, "g": g},
                  {**_IPOPT_OPTIONS, **(options or {}), "error_on_fail": False})
    lbx, ubx = ca.DM(qp.lower), ca.DM(qp.upper)

    def call(k: int, warm: tuple | None):
        c = qp.constraint_rhs[k]
        par = np.concatenate([qp.constraint_matrix[k].ravel(order="F"), qp.objective_parameters[k]])
        args = {"p": par, "lbg": c, "ubg": c, "lbx": lbx, "ubx": ubx}
        x0 = np.clip(np.zeros(nv), qp.lower, qp.upper) if warm is None else warm[0]
        args["x0"] = x0
        r = S(**args)
        return r["x"], r["lam_x"], r["lam_g"], S.stats()

    return call


@contextlib.contextmanager
def _deferred_interrupt() -> Iterator[list]:
    """Hold Ctrl-C (SIGINT) until the current frame's solve returns; the frame loop then raises KeyboardInterrupt.

    casadi's ipopt interface catches the KeyboardInterrupt that Python's default handler raises inside its
    callbacks, ends that solve with ``NonIpopt_Exception_Thrown`` and returns normally, so an interrupted run
    would go on (checked: a child process solving in a loop and sent SIGINT exits 0). Here the handler only
    records the signal. Outside the main thread (where handlers cannot be set, e.g. a Dask worker thread)
    nothing changes.
    """
    pending: list = []
    if threading.current_thread() is not threading.main_thread():
        yield pending
        return
    previous = signal.signal(signal.SIGINT, lambda signum, frame: pending.append(signum))
    try:
        yield pending
    finally:
        signal.signal(signal.SIGINT, previous)


def solve_qp_frames(qp: StaticOptimizationQP, *, solver: str | None = None, warm_start: bool = True,
                    reserve_threshold: float = 1.0, raise_on_failure: bool = False, nlp_options: dict | None = None,
                    progress: Callable[[int, int], None] | None = None) -> MuscleSolution:
    """Solve a built problem frame by frame (see :func:`solve_static_optimization` for the options)."""
    solver = solver or _DEFAULT_SOLVER[qp.criterion]
    call = _nlp_caller(qp, nlp_options) if solver == "ipopt" else _qp_caller(qp, solver)
    prob = qp.problem
    nf, nm = prob.n_frames, prob.n_muscle
    torque = prob.torque_mask
    X = np.full((nf, qp.n_var), np.nan)
    status = np.zeros(nf, dtype=np.int8)
    objective = np.full(nf, np.nan)
    iterations = np.full(nf, -1, dtype=np.int64)
    seconds = np.zeros(nf)
    warm = None
    with _deferred_interrupt() as interrupted:
        for k in range(nf):
            t0 = time.perf_counter()
            x_dm, lam_x, lam_a, stats = call(k, warm if warm_start else None)
            if interrupted:  # Ctrl-C during that solve (see _deferred_interrupt)
                raise KeyboardInterrupt
            seconds[k] = time.perf_counter() - t0
            iterations[k] = int(stats.get("iter_count", -1))
            x = np.array(x_dm, dtype=np.float64).ravel()
            st = SolverStatus.FAILED
            if stats.get("success", False) and np.isfinite(x).all():
                residual = np.abs(qp.constraint_matrix[k] @ x - qp.constraint_rhs[k]).max()
                scale = 1.0 + np.abs(qp.constraint_rhs[k]).max()
                in_bounds = (x >= qp.lower - _BOUND_TOL).all() and (x <= qp.upper + _BOUND_TOL).all()
                if residual <= _FEASIBILITY_TOL * scale and in_bounds:
                    x = np.clip(x, qp.lower, qp.upper)
                    X[k] = x
                    objective[k] = qp.objective_value(k, x)
                    r_k = (x[nm:] * qp.reserve_torque)[~torque]
                    big = r_k.size > 0 and np.abs(r_k).max() > reserve_threshold
                    st = SolverStatus.OPTIMAL_WITH_RESERVES if big else SolverStatus.OPTIMAL
                    warm = (x_dm, lam_x, lam_a)
            elif _is_infeasible(solver, stats):
                st = SolverStatus.INFEASIBLE
            status[k] = st
            if progress is not None:
                progress(k + 1, nf)
    a, u = X[:, :nm], X[:, nm:]
    forces = prob.force_gain * a + prob.force_passive
    torques = u * qp.reserve_torque
    solution = MuscleSolution(coordinate_names=tuple(c for c, t in zip(prob.coordinate_names, torque, strict=True)
                                                     if not t),
                              muscle_names=prob.muscle_names, activations=a, forces=forces,
                              reserves=torques[:, ~torque], status=status, objective=objective,
                              iterations=iterations, solve_seconds=seconds, criterion=qp.criterion, solver=solver,
                              upper_body_names=prob.torque_coordinates, upper_body_torque=torques[:, torque])
    for arr in (solution.activations, solution.forces, solution.reserves, solution.upper_body_torque, status,
                objective, iterations, seconds):
        arr.setflags(write=False)
    if raise_on_failure and solution.failed_frames:
        kinds = {k: SolverStatus(int(status[k])).name for k in solution.failed_frames}
        raise InfeasibleFrameError(list(solution.failed_frames), f"{solver}: {kinds}")
    return solution


def solve_static_optimization(problem: MuscleProblem, *, criterion: str = "activation", weights=None,
                              reserve_torque=1.0, reserve_weight: float = 1.0, reserve_limit=None,
                              hip_force_map=None, hip_force_scale: float = 1000.0, hip_activation_weight: float = 1e-2,
                              solver: str | None = None, warm_start: bool = True, reserve_threshold: float = 1.0,
                              raise_on_failure: bool = False, nlp_options: dict | None = None,
                              progress: Callable[[int, int], None] | None = None,
                              torque_actuator_torque: float = 100.0,
                              torque_actuator_weight: float = 1e-2) -> MuscleSolution:
    """Static optimisation of every frame of ``problem``.

    criterion, weights, reserve_*, hip_*, torque_actuator_*: see
    :func:`msk.dynamics.so_problem.build_static_optimization`.
    solver: a key of :data:`QP_SOLVERS` or "ipopt"; default "daqp" for "activation", "ipopt" for "min_hip_force".
    warm_start: pass the previous solved frame's primal/dual solution as the initial guess.
    reserve_threshold: [N m], a solved frame with some |reserve| above it is OPTIMAL_WITH_RESERVES.
    raise_on_failure: raise InfeasibleFrameError listing the INFEASIBLE/FAILED frames instead of returning.
    nlp_options: extra casadi/ipopt options for the "ipopt" path. progress: callable(done, total) per frame.
    """
    qp = build_static_optimization(problem, criterion=criterion, weights=weights, reserve_torque=reserve_torque,
                                   reserve_weight=reserve_weight, reserve_limit=reserve_limit,
                                   hip_force_map=hip_force_map, hip_force_scale=hip_force_scale,
                                   hip_activation_weight=hip_activation_weight,
                                   torque_actuator_torque=torque_actuator_torque,
                                   torque_actuator_weight=torque_actuator_weight)
    return solve_qp_frames(qp, solver=solver, warm_start=warm_start, reserve_threshold=reserve_threshold,
                           raise_on_failure=raise_on_failure, nlp_options=nlp_options, progress=progress)
