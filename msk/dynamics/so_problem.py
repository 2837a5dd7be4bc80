"""Static-optimisation problem: the model-free input arrays and the QP built from them (no solver here).

Decision variables per frame ``x = [a, u]``: muscle activations ``a`` (n_muscle, in [0, 1]) and scaled reserve
actuators ``u`` (n_coord), the reserve torque being ``r = reserve_torque * u`` [N m]. On the coordinates listed in
``MuscleProblem.torque_coordinates`` (the upper body's, which no muscle crosses) ``u`` is instead an unbounded
ideal torque actuator, ``r = torque_actuator_torque * u`` with the small penalty ``torque_actuator_weight * u^2``
(OpenSim's CoordinateActuators on Rajagopal's upper body); reserves are the other coordinates' ``u``. The
constraint is the equation of motion reduced to the independent coordinates::

    moment_arms[k] @ (force_gain[k] * a + force_passive[k]) + r = target[k]

i.e. ``B_k x = c_k`` with ``B_k = [moment_arms[k] * force_gain[k], diag(reserve_torque)]`` and
``c_k = target[k] - moment_arms[k] @ force_passive[k]``. Criteria (value ``J``, reported per frame):

* ``"activation"``: ``J = sum_j w_j a_j^2 + reserve_weight * sum_i u_i^2`` (OpenSim's static optimisation with
  reserve actuators of optimal force ``reserve_torque``, activation exponent 2).
* ``"min_hip_force"``: ``J = |A_k F + b_k|^2 / hip_force_scale^2 + hip_activation_weight * sum_j w_j a_j^2
  + reserve_weight * sum_i u_i^2`` with ``F = force_gain[k] * a + force_passive[k]`` and the caller's linear map
  ``(A, b)`` from muscle tensions to the hip reaction force [N].

Both are written as ``J = 0.5 x' H_k x + g_k' x + c_k0`` (for a QP solver) and as a casadi Function
``objective(x, theta_k)`` (for ipopt, or any later nonlinear criterion).
"""

from __future__ import annotations

from dataclasses import dataclass

import casadi as ca
import numpy as np

from ..errors import MskError

__all__ = ["CRITERIA", "MuscleProblemError", "MuscleProblem", "StaticOptimizationQP", "build_static_optimization"]

#: Criteria understood by :func:`build_static_optimization`.
CRITERIA = ("activation", "min_hip_force")


class MuscleProblemError(MskError, ValueError):
    """Static-optimisation input arrays or options are malformed; the message names the array, frame and rule."""


def _frozen(name: str, value, shape: tuple[int, ...], dims: str) -> np.ndarray:
    arr = np.array(value, dtype=np.float64, copy=True)
    if arr.shape != shape:
        raise MuscleProblemError(f"{name} has shape {arr.shape}, expected {dims} = {shape}")
    finite = np.isfinite(arr)
    if not finite.all():
        where = np.argwhere(~finite)[0]
        raise MuscleProblemError(f"{name} is not finite (NaN or inf) at index {tuple(int(i) for i in where)}"
                                 + (f" (frame {int(where[0])})" if dims.startswith("(n_frames") else ""))
    arr.setflags(write=False)
    return arr


@dataclass(frozen=True)
class MuscleProblem:
    """Per-frame data of static optimisation, independent of any model.

    coordinate_names: independent coordinates carrying reserve actuators (pelvis dofs excluded), n_coord.
    muscle_names: n_muscle names.
    moment_arms: shape (n_frames, n_coord, n_muscle), generalised force on coordinate i per newton of tension of
        muscle j (= -dL_j/dq_i) [m, or N/N for a translational coordinate].
    force_gain: [N per unit activation], shape (n_frames, n_muscle), >= 0 (active force F0 * fl * fv).
    force_passive: [N], shape (n_frames, n_muscle), passive tension (tension positive).
    target: [N m], shape (n_frames, n_coord), net generalised force muscles + reserves must produce.
    max_force: [N], shape (n_muscle,), > 0 (maximum isometric force, used for reporting and scaling).
    torque_coordinates: names among ``coordinate_names`` driven by ideal torque actuators instead of reserves.
    """

    coordinate_names: tuple[str, ...]
    muscle_names: tuple[str, ...]
    moment_arms: np.ndarray
    force_gain: np.ndarray
    force_passive: np.ndarray
    target: np.ndarray
    max_force: np.ndarray
    torque_coordinates: tuple[str, ...] = ()

    def __post_init__(self) -> None:
        for label, names in (("coordinate_names", self.coordinate_names), ("muscle_names", self.muscle_names)):
            names = tuple(str(n) for n in names)
            if not names:
                raise MuscleProblemError(f"{label} is empty; at least one is required")
            dup = sorted({n for n in names if names.count(n) > 1})
            if dup:
                raise MuscleProblemError(f"{label} has duplicates: {dup}")
            object.__setattr__(self, label, names)
        nc, nm = len(self.coordinate_names), len(self.muscle_names)
        ma = np.asarray(self.moment_arms)
        if ma.ndim != 3 or ma.shape[0] < 1:
            raise MuscleProblemError(f"moment_arms has shape {ma.shape}, expected (n_frames >= 1, {nc}, {nm})")
        nf = ma.shape[0]
        object.__setattr__(self, "moment_arms",
                           _frozen("moment_arms", ma, (nf, nc, nm), "(n_frames, n_coord, n_muscle)"))
        object.__setattr__(self, "force_gain", _frozen("force_gain", self.force_gain, (nf, nm), "(n_frames, n_muscle)"))
        object.__setattr__(self, "force_passive",
                           _frozen("force_passive", self.force_passive, (nf, nm), "(n_frames, n_muscle)"))
        object.__setattr__(self, "target", _frozen("target", self.target, (nf, nc), "(n_frames, n_coord)"))
        object.__setattr__(self, "max_force", _frozen("max_force", self.max_force, (nm,), "(n_muscle,)"))
        torque = tuple(str(n) for n in self.torque_coordinates)
        stray = [n for n in torque if n not in self.coordinate_names]
        if stray or len(set(torque)) != len(torque):
            raise MuscleProblemError(f"torque_coordinates {list(torque)} must be distinct names among "
                                     f"coordinate_names; not found: {stray}")
        object.__setattr__(self, "torque_coordinates", torque)
        if (self.force_gain < 0).any():
            k, j = np.argwhere(self.force_gain < 0)[0]
            raise MuscleProblemError(f"force_gain of muscle {self.muscle_names[j]!r} is negative at frame {k} "
                                     f"({self.force_gain[k, j]:.6g} N); the active force per activation must be >= 0")
        if (self.max_force <= 0).any():
            j = int(np.flatnonzero(self.max_force <= 0)[0])
            raise MuscleProblemError(f"max_force of muscle {self.muscle_names[j]!r} is {self.max_force[j]:.6g} N; "
                                     "it must be > 0")

    @property
    def n_frames(self) -> int:
        return int(self.moment_arms.shape[0])

    @property
    def n_coord(self) -> int:
        return len(self.coordinate_names)

    @property
    def n_muscle(self) -> int:
        return len(self.muscle_names)

    @property
    def torque_mask(self) -> np.ndarray:
        """(n_coord,) bool: True on the coordinates driven by ideal torque actuators."""
        return np.array([c in self.torque_coordinates for c in self.coordinate_names], dtype=bool)


@dataclass(frozen=True)
class StaticOptimizationQP:
    """The built problem, inspectable without a solver. ``x = [a (n_muscle), u (n_coord)]``, n_var = n_m + n_c.

    hessian: shape (n_frames, n_var, n_var), ``J = 0.5 x'H x + g'x + c0`` (a read-only broadcast view when
        ``hessian_is_constant``).
    gradient: shape (n_frames, n_var); constant: shape (n_frames,).
    constraint_matrix: shape (n_frames, n_coord, n_var) ``B_k``; constraint_rhs: (n_frames, n_coord) ``c_k``.
    lower, upper: shape (n_var,), variable bounds (activations [0, 1]; scaled reserves +-reserve_limit/torque).
    objective: casadi Function ``(x, theta) -> J``; objective_parameters: shape (n_frames, n_theta).
    reserve_torque: [N m], shape (n_coord,), torque per unit scaled reserve (or torque actuator).
    """

    problem: MuscleProblem
    criterion: str
    variable_names: tuple[str, ...]
    hessian: np.ndarray
    hessian_is_constant: bool
    gradient: np.ndarray
    constant: np.ndarray
    constraint_matrix: np.ndarray
    constraint_rhs: np.ndarray
    lower: np.ndarray
    upper: np.ndarray
    objective: ca.Function
    objective_parameters: np.ndarray
    reserve_torque: np.ndarray

    @property
    def n_var(self) -> int:
        return len(self.variable_names)

    def objective_value(self, frame: int, x: np.ndarray) -> float:
        """Criterion value J of frame ``frame`` at ``x`` from the QP matrices."""
        x = np.asarray(x, dtype=np.float64)
        return float(0.5 * x @ self.hessian[frame] @ x + self.gradient[frame] @ x + self.constant[frame])

    def split(self, x: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """(activations, reserve torques [N m]) of a solution vector (or a stack of them, last axis n_var)."""
        x = np.asarray(x)
        nm = self.problem.n_muscle
        return x[..., :nm], x[..., nm:] * self.reserve_torque


def _positive_vector(name: str, value, n: int, allow_zero: bool = False) -> np.ndarray:
    arr = np.broadcast_to(np.asarray(value, dtype=np.float64), (n,)).copy()
    bad = ~np.isfinite(arr) | ((arr < 0) if allow_zero else (arr <= 0))
    if bad.any():
        raise MuscleProblemError(f"{name} must be finite and {'>= 0' if allow_zero else '> 0'}; "
                                 f"got {arr[bad][0]!r} at index {int(np.flatnonzero(bad)[0])}")
    return arr


def build_static_optimization(problem: MuscleProblem, *, criterion: str = "activation", weights=None,
                              reserve_torque=1.0, reserve_weight: float = 1.0, reserve_limit=None,
                              hip_force_map=None, hip_force_scale: float = 1000.0,
                              hip_activation_weight: float = 1e-2, torque_actuator_torque: float = 100.0,
                              torque_actuator_weight: float = 1e-2) -> StaticOptimizationQP:
    """Build the per-frame QP of static optimisation (see module docstring for the formulas).

    weights: shape (n_muscle,), > 0, activation weights ``w`` (default ones).
    reserve_torque: [N m], scalar or (n_coord,), > 0: reserve torque per unit scaled reserve (OpenSim's optimal
        force of a reserve actuator). reserve_weight: > 0, penalty on ``u^2``. With the defaults (1 N m, 1) a
        1 N m reserve costs as much as one fully active muscle.
    reserve_limit: [N m], None (unbounded, every frame feasible), or scalar / (n_coord,) >= 0 hard bound on |r|.
    hip_force_map: for ``"min_hip_force"`` only, ``(A, b)`` with A shape (n_frames, 3, n_muscle) [N/N] and
        b shape (n_frames, 3) [N]: hip reaction force = ``A[k] @ F + b[k]``.
    hip_force_scale: [N], > 0, divides the hip force in the criterion. hip_activation_weight: >= 0.
    torque_actuator_torque: [N m], > 0, and torque_actuator_weight, > 0: strength and penalty of the unbounded
        ideal torque actuators on ``problem.torque_coordinates`` (neither reserve_torque nor reserve_limit applies
        there). With the defaults 100 N m costs 1 % of a fully active muscle; where no muscle crosses the
        coordinate its torque is the net joint moment whatever the weight.
    """
    if criterion not in CRITERIA:
        raise MuscleProblemError(f"unknown criterion {criterion!r}; valid criteria: {', '.join(CRITERIA)}")
    nf, nc, nm = problem.n_frames, problem.n_coord, problem.n_muscle
    nv = nm + nc
    w = _positive_vector("weights", 1.0 if weights is None else weights, nm)
    rt = _positive_vector("reserve_torque", reserve_torque, nc)
    rw = float(_positive_vector("reserve_weight", reserve_weight, 1)[0])
    if reserve_limit is None:
        u_max = np.full(nc, np.inf)
    else:
        u_max = _positive_vector("reserve_limit", reserve_limit, nc, allow_zero=True) / rt
    torque = problem.torque_mask
    rt[torque] = float(_positive_vector("torque_actuator_torque", torque_actuator_torque, 1)[0])
    u_max[torque] = np.inf
    u_weight = np.where(torque, float(_positive_vector("torque_actuator_weight", torque_actuator_weight, 1)[0]), rw)
    lower = np.concatenate([np.zeros(nm), -u_max])
    upper = np.concatenate([np.ones(nm), u_max])

    gain, passive = problem.force_gain, problem.force_passive
    active_arms = problem.moment_arms * gain[:, None, :]                       # (nf, nc, nm)
    B = np.concatenate([active_arms, np.broadcast_to(np.diag(rt), (nf, nc, nc))], axis=2)
    rhs = problem.target - np.einsum("fcm,fm->fc", problem.moment_arms, passive)

    x = ca.SX.sym("x", nv)
    a, u = x[:nm], x[nm:]
    reg = ca.sum1(ca.DM(w) * a**2)
    reserve_cost = ca.sum1(ca.DM(u_weight) * u**2)
    h_diag = np.concatenate([2.0 * w, 2.0 * u_weight])
    if criterion == "activation":
        if hip_force_map is not None:
            raise MuscleProblemError("hip_force_map is only used by criterion 'min_hip_force'")
        H = np.broadcast_to(np.diag(h_diag), (nf, nv, nv))
        g = np.zeros((nf, nv))
        c0 = np.zeros(nf)
        theta = ca.SX.sym("theta", 0)
        J = reg + reserve_cost
        params = np.zeros((nf, 0))
        constant_h = True
    else:
        if hip_force_map is None:
            raise MuscleProblemError("criterion 'min_hip_force' needs hip_force_map=(A, b) with A shape "
                                     f"({nf}, 3, {nm}) and b shape ({nf}, 3)")
        A_hip, b_hip = hip_force_map
        A_hip = _frozen("hip_force_map A", A_hip, (nf, 3, nm), "(n_frames, 3, n_muscle)")
        b_hip = _frozen("hip_force_map b", b_hip, (nf, 3), "(n_frames, 3)")
        s = float(_positive_vector("hip_force_scale", hip_force_scale, 1)[0])
        eps = float(_positive_vector("hip_activation_weight", hip_activation_weight, 1, allow_zero=True)[0])
        h_diag[:nm] *= eps
        AG = A_hip * gain[:, None, :] / s                                       # (nf, 3, nm)
        e0 = (np.einsum("fkm,fm->fk", A_hip, passive) + b_hip) / s              # hip force at a = 0, scaled
        H = np.zeros((nf, nv, nv))
        H[:, :nm, :nm] = 2.0 * np.einsum("fkm,fkn->fmn", AG, AG)
        H += np.diag(h_diag)
        g = np.zeros((nf, nv))
        g[:, :nm] = 2.0 * np.einsum("fkm,fk->fm", AG, e0)
        c0 = np.einsum("fk,fk->f", e0, e0)
        # theta = [vec(A_hip * gain / s) column-major (3*nm), e0 (3)]
        theta = ca.SX.sym("theta", 3 * nm + 3)
        force_scaled = ca.reshape(theta[:3 * nm], 3, nm) @ a + theta[3 * nm:]
        J = ca.sumsqr(force_scaled) + eps * reg + reserve_cost
        params = np.concatenate([AG.transpose(0, 2, 1).reshape(nf, 3 * nm), e0], axis=1)
        constant_h = False
    objective = ca.Function(f"so_{criterion}", [x, theta], [J], ["x", "theta"], ["J"])
    names = problem.muscle_names + tuple(f"{'torque' if t else 'reserve'}:{c}"
                                         for c, t in zip(problem.coordinate_names, torque, strict=True))
    arrays = [B, rhs, g, c0, lower, upper, params, rt]
    for arr in arrays:
        arr.setflags(write=False)
    if not constant_h:
        H.setflags(write=False)
    return StaticOptimizationQP(problem=problem, criterion=criterion, variable_names=names, hessian=H,
                                hessian_is_constant=constant_h, gradient=g, constant=c0, constraint_matrix=B,
                                constraint_rhs=rhs, lower=lower, upper=upper, objective=objective,
                                objective_parameters=params, reserve_torque=rt)
