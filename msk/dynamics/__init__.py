"""Dynamics stages: kinematics (states from a motion), inverse dynamics, static optimisation (the muscle
problem and its QP) and joint reactions.

Modules: :mod:`.kinematics`, :mod:`.inverse_dynamics`, :mod:`.muscle_problem` (moment arms and muscle force
bounds per frame from the model), :mod:`.so_problem` (the casadi QP, built apart from solving),
:mod:`.static_opt` (solving it), :mod:`.joint_reaction` (bone-on-bone forces by Newton-Euler). Casadi is imported
only by the static-optimisation modules, which this package does not load up front.
"""

from .inverse_dynamics import JointLoads, inverse_dynamics
from .joint_reaction import HipReaction, JointReactions, KneeReaction, joint_reactions, reaction_maps
from .kinematics import States, states_from_motion

__all__ = ["States", "states_from_motion", "JointLoads", "inverse_dynamics", "HipReaction", "KneeReaction",
           "JointReactions", "joint_reactions", "reaction_maps"]
