"""Oracles for static optimisation: closed-form one-hinge MJCF cases, KKT / global optimality, reserves, failures."""

from __future__ import annotations

import pickle

import mujoco
import numpy as np
import pytest

from msk.dynamics.static_opt import (
    MuscleProblem,
    MuscleProblemError,
    SolverStatus,
    build_static_optimization,
    solve_static_optimization,
)
from msk.errors import InfeasibleFrameError

# One hinge about y; "front" and "back" tendons run from world sites above / below the hinge to the link, so
# they are antagonists. m1 and m2 share the front tendon (identical moment arm), different F0.
HINGE_XML = """
<mujoco>
  <worldbody>
    <site name="origin_front" pos="0 0 0.1"/>
    <site name="origin_back" pos="0 0 -0.1"/>
    <body name="link">
      <joint name="hinge" type="hinge" axis="0 1 0"/>
      <geom type="capsule" fromto="0 0 0 0.3 0 0" size="0.02" mass="1"/>
      <site name="insertion" pos="0.05 0 0"/>
    </body>
  </worldbody>
  <tendon>
    <spatial name="front"><site site="origin_front"/><site site="insertion"/></spatial>
    <spatial name="back"><site site="origin_back"/><site site="insertion"/></spatial>
  </tendon>
  <actuator>
    <muscle name="m1" tendon="front" force="1000" lengthrange="0.04 0.1"/>
    <muscle name="m2" tendon="front" force="3000" lengthrange="0.04 0.1"/>
    <muscle name="m3" tendon="back" force="2000" lengthrange="0.04 0.1"/>
  </actuator>
</mujoco>
"""
ANGLES = np.array([-0.8, -0.5, 0.0, 0.5, 0.8])  # [rad]; passive force is nonzero on some frames for each tendon


@pytest.fixture(scope="module")
def hinge():
    model = mujoco.MjModel.from_xml_string(HINGE_XML)
    return model, mujoco.MjData(model)


def hinge_arrays(hinge, muscles):
    """(moment_arms (n,1,m), gain (n,m), passive (n,m)) of the chosen actuators, straight from MuJoCo."""
    model, data = hinge
    arms, gains, passives = [], [], []
    for q in ANGLES:
        data.qpos[0], data.qvel[0] = q, 0.0
        data.act[:] = 0.0
        mujoco.mj_forward(model, data)
        f0 = data.actuator_force.copy()
        data.act[:] = 1.0
        mujoco.mj_forward(model, data)
        f1 = data.actuator_force.copy()
        moment = np.zeros((model.nu, model.nv))
        mujoco.mju_sparse2dense(moment, data.actuator_moment, data.moment_rownnz, data.moment_rowadr,
                                data.moment_colind)
        arms.append(-moment[muscles, 0])         # tension pulls: generalised force per N of tension = -dL/dq
        gains.append(-(f1 - f0)[muscles])       # actuator force is minus the tension
        passives.append(-f0[muscles])
    return np.array(arms)[:, None, :], np.array(gains), np.array(passives)


def hinge_problem(hinge, muscles, target):
    model, _ = hinge
    arms, gain, passive = hinge_arrays(hinge, muscles)
    names = tuple(model.actuator(i).name for i in muscles)
    f0 = np.array([model.actuator_gainprm[i, 2] for i in muscles])
    return MuscleProblem(("hinge",), names, arms, gain, passive, np.asarray(target, float).reshape(-1, 1), f0)


def mujoco_torque(hinge, muscles, activations):
    """Generalised force MuJoCo's chosen muscles produce at activations (n_frames, len(muscles)), per frame."""
    model, data = hinge
    out = []
    for q, a in zip(ANGLES, activations):
        data.qpos[0], data.qvel[0] = q, 0.0
        data.act[:] = 0.0
        data.act[muscles] = a
        mujoco.mj_forward(model, data)
        moment = np.zeros((model.nu, model.nv))
        mujoco.mju_sparse2dense(moment, data.actuator_moment, data.moment_rownnz, data.moment_rowadr,
                                data.moment_colind)
        out.append(moment[muscles, 0] @ data.actuator_force[muscles])
    return np.array(out)


def test_one_muscle_closed_form_and_mujoco_balance(hinge):
    # m3 (back) pulls toward +q; ask for tau = +28 N m on every frame (above the passive, below the capacity).
    tau = np.full(len(ANGLES), 28.0)
    prob = hinge_problem(hinge, [2], tau)
    m, g, p = prob.moment_arms[:, 0, 0], prob.force_gain[:, 0], prob.force_passive[:, 0]
    assert (m > 0).all() and (g > 0).all() and (p > 0).any()
    for R, rw in [(1.0, 1.0), (0.5, 3.0)]:
        sol = solve_static_optimization(prob, reserve_torque=R, reserve_weight=rw)
        c = tau - m * p
        # KKT of min a^2 + rw u^2 s.t. m g a + R u = c (interior): a = m g c / ((m g)^2 + R^2/rw)
        a = m * g * c / ((m * g) ** 2 + R**2 / rw)
        np.testing.assert_allclose(sol.activations[:, 0], a, rtol=1e-9, atol=1e-12)
        np.testing.assert_allclose(sol.forces[:, 0], g * a + p, rtol=1e-9)
        np.testing.assert_allclose(sol.reserves[:, 0], R**2 / rw * c / ((m * g) ** 2 + R**2 / rw), rtol=1e-8)
        # the muscle + reserve reproduce the target exactly, and F = (tau - r) / moment arm
        np.testing.assert_allclose(sol.forces[:, 0] * m + sol.reserves[:, 0], tau, rtol=1e-10)
        np.testing.assert_allclose(mujoco_torque(hinge, [2], sol.activations) + sol.reserves[:, 0], tau, rtol=1e-9)
    # with negligible reserves, F = tau / r and a = (F - passive) / gain
    sol = solve_static_optimization(prob, reserve_torque=1e-3)
    np.testing.assert_allclose(sol.forces[:, 0], tau / m, rtol=1e-8)
    np.testing.assert_allclose(sol.activations[:, 0], (tau / m - p) / g, rtol=1e-8)
    assert (sol.status == SolverStatus.OPTIMAL).all()


def test_synergists_same_arm_activation_ratio_and_silent_antagonist(hinge):
    # m1, m2 share a tendon (same arm), m3 is the antagonist; a demand of -60 N m (toward -q), larger than the
    # synergists' passive torque on every frame, so the antagonist is not needed.
    tau = np.full(len(ANGLES), -60.0)
    prob = hinge_problem(hinge, [0, 1, 2], tau)
    w = np.array([1.0, 2.0, 1.0])
    R, rw = 0.2, 1.0
    sol = solve_static_optimization(prob, weights=w, reserve_torque=R, reserve_weight=rw)
    np.testing.assert_allclose(prob.moment_arms[:, 0, 0], prob.moment_arms[:, 0, 1], rtol=0, atol=0)
    m, g, p = prob.moment_arms[:, 0, :2], prob.force_gain[:, :2], prob.force_passive
    np.testing.assert_allclose(sol.activations[:, 2], 0.0, atol=1e-12)   # antagonist at its lower bound
    c = tau - np.einsum("fm,fm->f", prob.moment_arms[:, 0], p)
    # a_j = m g_j lam / (2 w_j), lam = 2c / (m^2 sum g_j^2 / w_j + R^2 / rw)
    lam = 2 * c / (m[:, 0] ** 2 * (g**2 / w[:2]).sum(axis=1) + R**2 / rw)
    np.testing.assert_allclose(sol.activations[:, :2], m * g * lam[:, None] / (2 * w[:2]), rtol=1e-9)
    np.testing.assert_allclose(sol.activations[:, 0] / sol.activations[:, 1], g[:, 0] / g[:, 1] * w[1] / w[0],
                               rtol=1e-9)
    np.testing.assert_allclose(mujoco_torque(hinge, [0, 1, 2], sol.activations) + sol.reserves[:, 0], tau,
                               rtol=1e-9)


def test_too_weak_muscle_saturates_and_reserve_carries_exact_deficit(hinge):
    prob0 = hinge_problem(hinge, [2], np.zeros(len(ANGLES)))
    capacity = prob0.moment_arms[:, 0, 0] * (prob0.force_gain[:, 0] + prob0.force_passive[:, 0])
    tau = capacity + np.array([5.0, 0.0, 40.0, -1.0, 12.0])   # beyond capacity on frames 0, 2, 4
    prob = hinge_problem(hinge, [2], tau)
    sol = solve_static_optimization(prob, reserve_threshold=1.0)
    weak = np.array([0, 2, 4])
    np.testing.assert_allclose(sol.activations[weak, 0], 1.0, rtol=0, atol=1e-12)
    # a = 1 is optimal iff the interior solution exceeds 1; then u = (c - m g) / R exactly
    np.testing.assert_allclose(sol.reserves[weak, 0], (tau - capacity)[weak], rtol=1e-12)
    assert sol.reserve_frames == (0, 2, 4)
    assert set(sol.status[[1, 3]]) == {SolverStatus.OPTIMAL}
    assert (np.abs(sol.reserves[[1, 3], 0]) < 1.0).all()


def random_problem(seed=0, nf=6, nc=4, nm=12, strength=1.0):
    rng = np.random.default_rng(seed)
    arms = rng.uniform(-0.06, 0.06, (nf, nc, nm)) * (rng.random((nc, nm)) < 0.6)
    f0 = rng.uniform(300, 2500, nm)
    gain = f0 * rng.uniform(0.5, 1.0, (nf, nm))
    passive = f0 * rng.uniform(0, 0.05, (nf, nm))
    a_true = rng.uniform(0, 0.6 * strength, (nf, nm))
    target = np.einsum("fcm,fm->fc", arms, gain * a_true + passive)
    return MuscleProblem(tuple(f"q{i}" for i in range(nc)), tuple(f"m{j}" for j in range(nm)), arms, gain,
                         passive, target, f0)


def qp_cost(qp, k, a):
    """Cost of activations a with the (free) reserves that make them feasible."""
    B, c = qp.constraint_matrix[k], qp.constraint_rhs[k]
    nm = a.shape[-1]
    u = (c - a @ B[:, :nm].T) / qp.reserve_torque
    x = np.concatenate([a, u], axis=-1)
    return np.einsum("...i,ij,...j->...", x, qp.hessian[k], x) / 2 + x @ qp.gradient[k] + qp.constant[k]


@pytest.mark.parametrize("criterion", ["activation", "min_hip_force"])
def test_kkt_and_no_feasible_perturbation_lowers_cost(criterion):
    prob = random_problem(seed=3, strength=2.5)   # some activations reach 1
    rng = np.random.default_rng(7)
    hip = (rng.normal(size=(prob.n_frames, 3, prob.n_muscle)), rng.normal(size=(prob.n_frames, 3)) * 100)
    kw = {"hip_force_map": hip} if criterion == "min_hip_force" else {}
    qp = build_static_optimization(prob, criterion=criterion, **kw)
    # the default solvers: daqp (active set, bounds exact) and ipopt (interior point: a weakly active bound is
    # left at O(1e-5), so "at the bound" is judged with that tolerance there)
    for solver, at_bound in (("daqp", 1e-10), ("ipopt", 1e-5)):
        sol = solve_static_optimization(prob, criterion=criterion, solver=solver, **kw)
        assert not sol.failed_frames
        nm = prob.n_muscle
        saw_upper = False
        for k in range(prob.n_frames):
            a = sol.activations[k]
            x = np.concatenate([a, sol.reserves[k] / qp.reserve_torque])
            np.testing.assert_allclose(qp.constraint_matrix[k] @ x, qp.constraint_rhs[k], atol=1e-8)
            grad = qp.hessian[k] @ x + qp.gradient[k]
            lo, hi = a <= at_bound, a >= 1 - at_bound
            saw_upper |= hi.any()
            free = np.concatenate([~(lo | hi), np.ones(prob.n_coord, bool)])
            lam, *_ = np.linalg.lstsq(qp.constraint_matrix[k][:, free].T, -grad[free], rcond=None)
            reduced = grad + qp.constraint_matrix[k].T @ lam
            tol = (1e-9 if solver == "daqp" else 1e-6) * (1 + np.abs(grad).max())
            np.testing.assert_allclose(reduced[free], 0, atol=tol)          # stationarity on free variables
            assert (reduced[:nm][lo] >= -tol).all() and (reduced[:nm][hi] <= tol).all()   # multiplier signs
            # any activation vector in bounds is feasible (reserves are free): none may cost less
            best = qp_cost(qp, k, a)
            np.testing.assert_allclose(best, sol.objective[k], rtol=1e-9, atol=1e-12)
            for scale in (1e-4, 1e-2, 0.3):
                trial = np.clip(a + scale * rng.normal(size=(300, nm)), 0, 1)
                assert (qp_cost(qp, k, trial) >= best - 1e-9 * (1 + abs(best))).all()
        assert saw_upper or criterion == "min_hip_force"


def test_qp_plugins_and_warm_cold_agree():
    prob = random_problem(seed=5)
    ref = solve_static_optimization(prob, solver="daqp", warm_start=False)
    for solver in ("daqp", "qpoases", "osqp"):
        for warm in (True, False):
            sol = solve_static_optimization(prob, solver=solver, warm_start=warm)
            np.testing.assert_allclose(sol.activations, ref.activations, atol=1e-7)
            np.testing.assert_allclose(sol.objective, ref.objective, rtol=1e-8)
    hip = (np.random.default_rng(4).normal(size=(prob.n_frames, 3, prob.n_muscle)), np.zeros((prob.n_frames, 3)))
    for kw in ({}, {"criterion": "min_hip_force", "hip_force_map": hip}):   # interior point vs active set
        qp_sol = solve_static_optimization(prob, solver="daqp", **kw)
        nlp_sol = solve_static_optimization(prob, solver="ipopt", **kw)
        np.testing.assert_allclose(nlp_sol.activations, qp_sol.activations, atol=2e-5)
        np.testing.assert_allclose(nlp_sol.objective, qp_sol.objective, rtol=1e-7)


def test_build_structure_matches_definitions():
    prob = random_problem(seed=1)
    rng = np.random.default_rng(2)
    A, b = rng.normal(size=(prob.n_frames, 3, prob.n_muscle)), rng.normal(size=(prob.n_frames, 3))
    w = rng.uniform(0.5, 2, prob.n_muscle)
    for criterion in ("activation", "min_hip_force"):
        kw = {"hip_force_map": (A, b)} if criterion == "min_hip_force" else {}
        qp = build_static_optimization(prob, criterion=criterion, weights=w, reserve_torque=2.0, reserve_weight=5.0,
                                       hip_force_scale=800.0, hip_activation_weight=0.1, **kw)
        assert qp.variable_names[-1] == "reserve:q3" and qp.n_var == prob.n_muscle + prob.n_coord
        for k in range(prob.n_frames):
            a, u = rng.uniform(0, 1, prob.n_muscle), rng.normal(size=prob.n_coord)
            x = np.concatenate([a, u])
            F = prob.force_gain[k] * a + prob.force_passive[k]
            np.testing.assert_allclose(qp.constraint_matrix[k] @ x - qp.constraint_rhs[k],
                                       prob.moment_arms[k] @ F + 2.0 * u - prob.target[k], atol=1e-9)
            J = (np.sum((A[k] @ F + b[k]) ** 2) / 800.0**2 + 0.1 * w @ a**2 if criterion == "min_hip_force"
                 else w @ a**2) + 5.0 * u @ u
            np.testing.assert_allclose(qp.objective_value(k, x), J, rtol=1e-10)
            f = float(qp.objective(x, qp.objective_parameters[k]))
            np.testing.assert_allclose(f, J, rtol=1e-10)     # casadi Function and QP matrices agree


def test_infeasible_and_failed_frames_reported_by_index(hinge):
    prob0 = hinge_problem(hinge, [2], np.zeros(len(ANGLES)))
    capacity = prob0.moment_arms[:, 0, 0] * (prob0.force_gain[:, 0] + prob0.force_passive[:, 0])
    tau = capacity * np.array([0.5, 1.5, 0.5, 0.5, 2.0])        # frames 1 and 4 beyond the muscle
    prob = hinge_problem(hinge, [2], tau)
    for solver in ("daqp", "qpoases", "ipopt"):
        sol = solve_static_optimization(prob, reserve_limit=0.0, solver=solver)
        assert sol.failed_frames == (1, 4), solver
        assert sol.frame_status(1) is SolverStatus.INFEASIBLE, solver
        assert np.isnan(sol.activations[[1, 4]]).all() and np.isnan(sol.forces[[1, 4]]).all()
        np.testing.assert_allclose(sol.forces[[0, 2, 3], 0] * prob.moment_arms[[0, 2, 3], 0, 0], tau[[0, 2, 3]],
                                   rtol=1e-7)
    with pytest.raises(InfeasibleFrameError) as err:
        solve_static_optimization(prob, reserve_limit=0.0, raise_on_failure=True)
    assert err.value.frames == [1, 4]
    # an iteration limit is a failure, not a solution
    sol = solve_static_optimization(prob, solver="ipopt", nlp_options={"ipopt.max_iter": 1})
    assert set(sol.status) == {SolverStatus.FAILED} and sol.failed_frames == tuple(range(len(ANGLES)))


def test_min_hip_force_picks_muscle_with_smaller_resultant():
    # two muscles, same moment arm and gain; per newton, muscle 0 loads the hip with (1, 0, 0) N and muscle 1
    # with (0, 0.5, 0) N. With negligible reserves F0 + F1 = S = tau / arm, and min |F0 d0 + F1 d1|^2 =
    # F0^2 + 0.25 F1^2 gives F_j proportional to 1/|d_j|^2: F0 = 0.2 S, F1 = 0.8 S. Parallel d1 = (0.5, 0, 0)
    # gives (F0 + 0.5 F1)^2, minimised at F0 = 0, F1 = S. The activation criterion splits S equally.
    nf, arm, gain, tau = 3, 0.05, 1000.0, np.array([10.0, 20.0, 30.0])
    prob = MuscleProblem(("q",), ("near", "far"), np.full((nf, 1, 2), arm), np.full((nf, 2), gain),
                         np.zeros((nf, 2)), tau[:, None], np.full(2, gain))
    S = tau / arm
    for d1, expect in [((0.0, 0.5, 0.0), (0.2, 0.8)), ((0.5, 0.0, 0.0), (0.0, 1.0))]:
        A = np.broadcast_to(np.array([[1.0, 0.0, 0.0], d1]).T, (nf, 3, 2))
        hip = (A, np.zeros((nf, 3)))
        act = solve_static_optimization(prob, reserve_torque=1e-4)
        opt = solve_static_optimization(prob, criterion="min_hip_force", hip_force_map=hip, reserve_torque=1e-4,
                                        hip_activation_weight=0.0)
        np.testing.assert_allclose(act.forces, S[:, None] * [0.5, 0.5], rtol=1e-6)
        np.testing.assert_allclose(opt.forces, S[:, None] * np.array(expect), rtol=1e-5, atol=1e-5 * S.max())
        hip_act = np.linalg.norm(np.einsum("fkm,fm->fk", A, act.forces), axis=1)
        hip_opt = np.linalg.norm(np.einsum("fkm,fm->fk", A, opt.forces), axis=1)
        assert (hip_opt < hip_act).all()


def test_bit_identical_reruns_pickle_and_progress():
    prob = random_problem(seed=11)
    calls = []
    one = solve_static_optimization(prob, progress=lambda done, total: calls.append((done, total)))
    two = solve_static_optimization(prob)
    assert calls == [(k + 1, prob.n_frames) for k in range(prob.n_frames)]
    back = pickle.loads(pickle.dumps(one))
    for field in ("activations", "forces", "reserves", "status", "objective"):
        assert np.array_equal(getattr(one, field), getattr(two, field)), field
        assert np.array_equal(getattr(one, field), getattr(back, field)), field
    hip = (np.ones((prob.n_frames, 3, prob.n_muscle)), np.zeros((prob.n_frames, 3)))
    h1 = solve_static_optimization(prob, criterion="min_hip_force", hip_force_map=hip)
    h2 = solve_static_optimization(prob, criterion="min_hip_force", hip_force_map=hip)
    assert np.array_equal(h1.activations, h2.activations)


@pytest.mark.parametrize("change, message", [
    ({"moment_arms": np.zeros((2, 2, 3))}, "moment_arms has shape"),
    ({"force_gain": np.zeros((3, 3))}, "force_gain has shape"),
    ({"target": np.array([[1.0], [np.nan]])}, "frame 1"),
    ({"force_gain": -np.ones((2, 3))}, "negative at frame 0"),
    ({"max_force": np.array([1.0, 0.0, 1.0])}, "must be > 0"),
    ({"muscle_names": ("a", "a", "b")}, "duplicates"),
])
def test_problem_validation_messages(change, message):
    base = {"coordinate_names": ("q",), "muscle_names": ("a", "b", "c"), "moment_arms": np.zeros((2, 1, 3)),
            "force_gain": np.ones((2, 3)), "force_passive": np.zeros((2, 3)), "target": np.zeros((2, 1)),
            "max_force": np.ones(3)}
    with pytest.raises(MuscleProblemError, match=message):
        MuscleProblem(**{**base, **change})


def test_option_validation():
    prob = random_problem(seed=0, nf=1)
    with pytest.raises(MuscleProblemError, match="valid criteria"):
        build_static_optimization(prob, criterion="min_force")
    with pytest.raises(MuscleProblemError, match="needs hip_force_map"):
        build_static_optimization(prob, criterion="min_hip_force")
    with pytest.raises(MuscleProblemError, match="weights"):
        build_static_optimization(prob, weights=np.zeros(prob.n_muscle))
    with pytest.raises(MuscleProblemError, match="unknown QP solver"):
        solve_static_optimization(prob, solver="cplex")


def test_module_exports_resolve():
    import msk.dynamics.so_problem
    import msk.dynamics.static_opt

    for mod in (msk.dynamics.static_opt, msk.dynamics.so_problem):
        for name in mod.__all__:
            assert getattr(mod, name) is not None, f"{mod.__name__}.{name}"


@pytest.mark.parametrize("solver", ["daqp", "ipopt"])
def test_ctrl_c_during_a_solve_interrupts_the_run(solver, monkeypatch):
    """SIGINT arriving while a frame is being solved stops the run with KeyboardInterrupt once that solve returns
    (casadi's ipopt interface would otherwise swallow it and carry on); the handler is restored afterwards."""
    import os
    import signal

    import msk.dynamics.static_opt as so

    maker = so._nlp_caller if solver == "ipopt" else so._qp_caller
    solved = []

    def interrupting(qp, *args):
        call = maker(qp, *args)

        def one(k, warm):
            if k == 2:
                os.kill(os.getpid(), signal.SIGINT)  # Ctrl-C while frame 2 is solved
            solved.append(k)
            return call(k, warm)

        return one

    monkeypatch.setattr(so, "_nlp_caller" if solver == "ipopt" else "_qp_caller", interrupting)
    before = signal.getsignal(signal.SIGINT)
    with pytest.raises(KeyboardInterrupt):
        solve_static_optimization(random_problem(nf=6), solver=solver)
    assert solved == [0, 1, 2]  # frame 2 finished, frame 3 never started
    assert signal.getsignal(signal.SIGINT) is before
