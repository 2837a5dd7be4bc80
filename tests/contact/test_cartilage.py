"""Cartilage DEA oracles: the analytic hip-stress model, 1-D quadrature for the log law, balance, convergence."""

import numpy as np
import pytest
from scipy.integrate import quad
from scipy.optimize import brentq

from contact.bearings.cartilage import cartilage_contact_history, solve_cartilage
from contact.bearings.cartilage_model import build_natural_cartilage
from contact.bearings.hipstress import hip_stress
from contact.bearings.natural_hip import NaturalHip
from contact.kernel.laws import LinearLaw, LogLaw
from contact.kernel.series import SolveStatus

R = 0.025
H = 1.75e-3  # each layer


def _hemisphere(ce_deg, clearance=0.0):
    return NaturalHip(ce_angle_deg=ce_deg, clearance_m=clearance, anteversion_deg=0.0, fossa_deg=0.0,
                      notch_width_deg=0.0, superior_coverage_deg=90.0, anterior_coverage_deg=90.0,
                      posterior_coverage_deg=90.0, acetabular_thickness_m=H, femoral_thickness_m=H)


@pytest.fixture(scope="module")
def beds():
    return {ce: build_natural_cartilage(_hemisphere(ce), n_faces=20000) for ce in (10.0, 25.0, 40.0)}


@pytest.mark.parametrize("ce", [10.0, 25.0, 40.0])
def test_dea_reproduces_analytic_hip_stress(beds, ce):
    """Concentric spheres, linear springs, the lune of a CE angle: pole, peak and weight-bearing area within 2 %.

    The analytic cosine law is the small-displacement limit, so the springs are stiff (head travel ~ 10 um << R).
    """
    model = beds[ce]
    tr = np.radians([5.0, 15.0, 25.0])
    F = 1875.0
    push = F * np.column_stack([np.zeros(3), np.cos(tr), -np.sin(tr)])  # superior, tilted medially by theta_R
    s = solve_cartilage(model, push, law=LinearLaw(E=1e9, nu=0.43)).contact
    a = hip_stress(np.full(3, F), tr, R, np.radians(ce))
    assert np.all(s.converged) and np.all(s.residual < 1e-10)
    pole = np.arctan2(s.displacement[:, 2], s.displacement[:, 1])  # linear springs: p ~ x.u peaks along x
    assert np.all(np.abs(pole - a.pole) <= 0.02 * np.maximum(np.abs(a.pole), np.radians(10.0)))
    assert np.allclose(s.peak_pressure, a.peak, rtol=0.02)
    assert np.allclose(s.contact_area, a.area, rtol=0.02)
    assert np.allclose(s.mean_pressure, a.mean, rtol=0.02)


def _exact_sphere_force(T, law, c, h):
    """Axial force of the full hemisphere bed for head travel T along its axis (axisymmetric quadrature).

    Springs on the cup sphere (radius R + c) at angle g from the axis have overlap d = R - |P - x| (radial about
    the displaced centre, which is the model's overlap for concentric spheres) and push along (P - x)/|P - x|.
    """
    Rc = R + c

    def integrand(g):
        rho = np.sqrt(Rc**2 - 2 * Rc * T * np.cos(g) + T * T)
        d = R - rho
        if d <= 0:
            return 0.0
        p = float(law.pressure(np.array([d]), np.array([h]))[0][0])
        return p * (Rc * np.cos(g) - T) / rho * Rc**2 * np.sin(g) * 2 * np.pi

    return quad(integrand, 0.0, np.pi / 2, limit=200, epsabs=1e-9)[0]


@pytest.mark.parametrize("clearance", [0.0, 50e-6])
def test_log_law_quadrature_oracle(clearance):
    law = LogLaw(E=10e6, nu=0.43)
    hip = _hemisphere(0.0, clearance)
    model = build_natural_cartilage(hip, n_faces=20000)
    F = 1875.0
    axis = hip.socket_pole
    s = solve_cartilage(model, (F * axis)[None, :], law=law).contact
    h = 2 * H
    T = brentq(lambda t: _exact_sphere_force(t, law, clearance, h) - F, clearance + 1e-9, 0.9 * h + clearance,
               xtol=1e-14)
    peak = float(law.pressure(np.array([R - (R + clearance - T)]), np.array([h]))[0][0])
    assert s.status[0] == SolveStatus.CONVERGED
    assert np.linalg.norm(s.displacement[0]) == pytest.approx(T, rel=2e-3)
    assert s.peak_pressure[0] == pytest.approx(peak, rel=5e-3)
    # the linearised oracle of CONTACT_PHYSICS.md (d = T cos g - c) agrees to O(T/R)
    lin = quad(lambda u: float(law.pressure(np.array([T * u - clearance]), np.array([h]))[0][0]) * u,
               clearance / T, 1.0)[0] * 2 * np.pi * R**2
    assert lin == pytest.approx(F, rel=3 * T / R)


def test_force_balance_on_the_natural_hip():
    hip = NaturalHip()
    model = build_natural_cartilage(hip, n_faces=8000)
    rng = np.random.default_rng(0)
    push = rng.normal(size=(4, 3)) * 150.0 + np.array([0.0, 1800.0, -300.0])
    s = solve_cartilage(model, push).contact
    assert np.all(s.converged)
    pts, nrm = model.bed.points, model.bed.normals
    u0 = pts / np.linalg.norm(pts, axis=1)[:, None]
    obliquity = -np.einsum("ij,ij->i", u0, nrm)  # radial gap -> gap along the face normal
    for i in range(4):
        w = pts - s.displacement[i]
        grad = w / np.linalg.norm(w, axis=1)[:, None] / obliquity[:, None]  # dd/dx on a sphere, recomputed here
        total = (s.pressure[i] * model.bed.areas) @ grad
        assert np.allclose(total, push[i], rtol=0, atol=1e-8 * np.linalg.norm(push[i]))


def test_mesh_independence():
    hip = NaturalHip()
    push = np.array([[0.0, 1800.0, -350.0]])
    peaks, areas, means = [], [], []
    for n in (5000, 10000, 20000):
        s = solve_cartilage(build_natural_cartilage(hip, n_faces=n), push).contact
        peaks.append(s.peak_pressure[0])
        areas.append(s.contact_area[0])
        means.append(s.mean_pressure[0])
    for q in (peaks, areas, means):
        assert abs(q[2] / q[1] - 1) < 0.01 and abs(q[2] / q[1] - 1) <= abs(q[1] / q[0] - 1) + 1e-3


def test_history_convention_mirror_and_regions():
    model = build_natural_cartilage(NaturalHip(), n_faces=6000)
    on_head = np.array([[0.0, -1500.0, 250.0], [80.0, -1900.0, 300.0], [-60.0, -900.0, 150.0]])
    right = cartilage_contact_history(on_head, model=model)
    left = cartilage_contact_history(on_head * np.array([1.0, 1.0, -1.0]), side="l", model=model)
    assert np.allclose(right.contact.peak_pressure, left.contact.peak_pressure, rtol=1e-10)
    c = right.contact
    assert np.allclose(c.force, -on_head)  # solved for the push of the head into the socket
    assert np.allclose(right.region_force.sum(axis=1), c.pressure @ model.bed.areas, rtol=1e-12)
    assert np.allclose(right.region_area.sum(axis=1), c.contact_area, rtol=1e-12)
    assert np.all(right.region_peak.max(axis=1) == c.peak_pressure)
    assert np.all(right.region_force > 0)  # superior-medial loads of gait reach all three thirds
    r = np.linalg.norm(right.cop_on_surface, axis=1)
    assert np.allclose(r, R, rtol=1e-9)  # on the acetabular surface (zero clearance)
    names, table = right.table()
    assert table.shape == (3, len(names)) and len(set(names)) == len(names)
    again = cartilage_contact_history(on_head, model=model)
    assert np.array_equal(again.table()[1], table)  # deterministic, bit for bit
    import pickle

    back = pickle.loads(pickle.dumps(right))
    assert np.array_equal(back.contact.pressure, c.pressure) and np.array_equal(back.region_mean, right.region_mean)
