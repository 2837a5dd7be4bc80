"""The musculoskeletal pipeline: motion -> states -> inverse dynamics -> muscle problem -> static optimisation ->
joint reactions, each stage a plain value, timed.

A frame where static optimisation fails keeps NaN rows (muscle forces and every reaction derived from them) and
is listed in :attr:`SimulationResult.failed_frames`; ``raise_on_failure=True`` raises
:class:`~msk.errors.InfeasibleFrameError` instead. Nothing is silently zeroed.
"""

from __future__ import annotations

import time as _time
from collections.abc import Callable
from dataclasses import dataclass

import numpy as np

from .dynamics.inverse_dynamics import JointLoads, inverse_dynamics
from .dynamics.joint_reaction import (
    HipReaction,
    JointReactions,
    KneeReaction,
    ReactionMaps,
    joint_reactions,
    reaction_maps,
)
from .dynamics.kinematics import States, states_from_motion
from .dynamics.muscle_problem import MuscleProblem, build_muscle_problem
from .dynamics.static_opt import MuscleSolution, solve_static_optimization
from .errors import InfeasibleFrameError
from .model import MskModel, default_model
from .motion import Motion

__all__ = ["StageTimings", "SimulationResult", "simulate"]


@dataclass(frozen=True)
class StageTimings:
    """[s] wall time of each stage."""

    kinematics: float
    inverse_dynamics: float
    muscle_problem: float
    reaction_maps: float
    static_optimization: float
    joint_reactions: float

    @property
    def total(self) -> float:
        return (self.kinematics + self.inverse_dynamics + self.muscle_problem + self.reaction_maps
                + self.static_optimization + self.joint_reactions)


@dataclass(frozen=True)
class SimulationResult:
    """Everything the musculoskeletal side produced for one motion (plain values; picklable).

    side: the hip the run is about (criterion ``min_hip_force`` minimises it; reports use it by default).
    body_weight: [N]. residual_force [N] / residual_moment [N m]: (n, 3) world, on the pelvis (from ``loads``).
    reserves: [N m] (n, n_coord) reserve torques used (``muscle_solution.reserves``).
    failed_frames: frame indices where static optimisation failed (their rows are NaN).
    """

    motion_name: str
    time: np.ndarray
    side: str
    criterion: str
    body_weight: float
    states: States
    loads: JointLoads
    muscle_problem: MuscleProblem
    muscle_solution: MuscleSolution
    reaction_maps: ReactionMaps
    reactions: JointReactions
    timings: StageTimings
    cycle_percent: np.ndarray | None = None

    @property
    def residual_force(self) -> np.ndarray:
        return self.loads.residual_force

    @property
    def residual_moment(self) -> np.ndarray:
        return self.loads.residual_moment

    @property
    def reserves(self) -> np.ndarray:
        return self.muscle_solution.reserves

    @property
    def failed_frames(self) -> tuple[int, ...]:
        return self.muscle_solution.failed_frames

    @property
    def hip(self) -> HipReaction:
        """The hip of :attr:`side`."""
        return getattr(self.reactions, f"hip_{self.side}")

    @property
    def knee(self) -> KneeReaction:
        return getattr(self.reactions, f"knee_{self.side}")


def simulate(motion: Motion, *, model: MskModel | None = None, side: str = "r", criterion: str = "activation",
             filter_hz: float | None = None, reserve_torque: float = 1.0, reserve_limit: float | None = None,
             include_joint_damping: bool = False,
             head_radius: float | None = None, solver: str | None = None, raise_on_failure: bool = False,
             progress: Callable[[int, int], None] | None = None) -> SimulationResult:
    """Run the musculoskeletal pipeline on ``motion``.

    model: default the generic MyoLeg (:func:`msk.model.default_model`). side: "r" or "l".
    criterion: "activation" (sum of squared activations) or "min_hip_force" (minimise the ``side`` hip force).
    filter_hz: [Hz] low-pass of the kinematics before differentiation (None: no filter).
    reserve_torque: [N m] reserve actuator strength per coordinate; reserve_limit: [N m] bound on each reserve
        (None: unbounded, so no frame is infeasible) (see :mod:`msk.dynamics.so_problem`).
    head_radius: [m] for the contact point on the head (default: the model's implant head).
    progress: ``progress(done, total)`` per static-optimisation frame.
    """
    if side not in ("r", "l"):
        raise ValueError(f"side must be 'r' or 'l', got {side!r}")
    model = default_model() if model is None else model
    clock = _time.perf_counter
    t0 = clock()
    states = states_from_motion(model, motion, filter_hz=filter_hz)
    t1 = clock()
    loads = inverse_dynamics(model, states, motion.ground_reactions)
    t2 = clock()
    problem = build_muscle_problem(model, states, loads, include_joint_damping=include_joint_damping)
    t3 = clock()
    maps = reaction_maps(model, states, motion.ground_reactions)
    t4 = clock()
    hip_map = None
    if criterion == "min_hip_force":
        rm = maps.get(f"hip_{side}")
        hip_map = (rm.A, rm.b)
    solution = solve_static_optimization(problem, criterion=criterion, reserve_torque=reserve_torque,
                                         reserve_limit=reserve_limit, hip_force_map=hip_map, solver=solver,
                                         progress=progress)
    t5 = clock()
    if raise_on_failure and solution.failed_frames:
        raise InfeasibleFrameError(list(solution.failed_frames), f"motion {motion.name!r}")
    reactions = joint_reactions(model, maps, solution.forces, head_radius=head_radius)
    t6 = clock()
    timings = StageTimings(t1 - t0, t2 - t1, t3 - t2, t4 - t3, t5 - t4, t6 - t5)
    return SimulationResult(motion.name, motion.time, side, criterion, model.weight, states, loads, problem,
                            solution, maps, reactions, timings, motion.cycle_percent)
