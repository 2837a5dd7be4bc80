"""Analytic hip-stress model: closed forms checked against direct numerical integration over the lune."""

import numpy as np
import pytest

from contact.bearings.hipstress import hip_stress, hip_stress_case, hipstress_history, solve_pole
from contact.errors import GeometryError, LoadError

R_HEAD = 0.025


def _lune_grid(pole, ce, n=800):
    """Midpoint grid on the weight-bearing lune: directions (m,3), areas (m,), cos(gamma) (m,)."""
    psi = (np.arange(n) + 0.5) * np.pi / n
    phi_lo = pole - np.pi / 2
    phi = phi_lo + (np.arange(n) + 0.5) * (ce - phi_lo) / n
    P, F = np.meshgrid(psi, phi, indexing="ij")
    u = np.stack([np.cos(P), np.sin(P) * np.cos(F), np.sin(P) * np.sin(F)], axis=-1).reshape(-1, 3)
    dA = (R_HEAD**2 * np.sin(P) * (np.pi / n) * ((ce - phi_lo) / n)).ravel()
    cosg = u @ np.array([0.0, np.cos(pole), np.sin(pole)])
    return u, dA, cosg


CASES = [(np.radians(tr), np.radians(ce)) for tr in (2.0, 10.0, 20.0, 35.0) for ce in (-1.0, 10.0, 25.0, 40.0)]


@pytest.mark.parametrize(("tr", "ce"), CASES)
def test_closed_forms_balance_R_by_quadrature(tr, ce):
    R = 1000.0
    s = hip_stress(np.array([R]), tr, R_HEAD, ce)
    pole, p0 = float(s.pole[0]), float(s.p0[0])
    u, dA, cosg = _lune_grid(pole, ce)
    p = p0 * cosg
    force = (p * dA) @ u  # stress pushes the acetabulum outward along u
    expected = R * np.array([0.0, np.cos(tr), -np.sin(tr)])  # frontal plane, medial (-z) positive
    assert np.allclose(force, expected, atol=2e-5 * R)
    assert dA.sum() == pytest.approx(float(s.area[0]), rel=1e-5)
    assert (p * dA).sum() / dA.sum() == pytest.approx(float(s.mean[0]), rel=1e-5)
    assert p.max() == pytest.approx(float(s.peak[0]), rel=2e-3)  # midpoint grid misses the rim by half a cell
    assert s.functional_angle[0] == pytest.approx(np.pi / 2 + ce - pole)


def test_printed_cosine_argument_does_not_balance():
    tr, ce, R = np.radians(16.0), np.radians(30.0), 1000.0
    s = hip_stress(np.array([R]), tr, R_HEAD, ce)
    pole = float(s.pole[0])
    A = np.pi / 2 + ce - pole + np.sin(ce - pole) * np.cos(ce - pole)
    printed = 3 * R * np.cos(ce + pole) / (2 * R_HEAD**2 * A)
    u, dA, cosg = _lune_grid(pole, ce)
    magnitude = np.linalg.norm((printed * cosg * dA) @ u)
    assert abs(magnitude / R - 1.0) > 0.05  # the printed argument misses R by far more than quadrature error


def test_pole_equation_residual_and_uniqueness():
    tr = np.radians(np.linspace(1.0, 40.0, 30))
    for ce_deg in (-20.0, 0.0, 15.0, 30.0, 45.0):
        ce = np.radians(ce_deg)
        th = solve_pole(tr, ce)
        ok = (tr + ce > 0) & (tr + ce < np.pi / 2)
        assert np.all(np.isnan(th[~ok]))
        a = ce - th[ok]
        rhs = np.cos(a) ** 2 / (np.pi / 2 + a + np.sin(a) * np.cos(a))
        assert np.allclose(np.tan(tr[ok] + th[ok]), rhs, rtol=1e-12, atol=1e-14)


def test_case_report_and_peak_per_weight():
    c = hip_stress_case(force_n=2000.0, inclination_deg=16.0, ce_angle_deg=30.0, head_radius_mm=25.0,
                        body_weight_n=700.0)
    assert c.peak_per_weight == pytest.approx(c.peak / 700.0)
    assert c.pole_inside == (c.pole <= c.ce_angle)
    text = c.format_report()
    assert f"{c.peak * 1e-6:10.3f} MPa" in text and f"{np.degrees(c.pole):10.2f} deg" in text


def test_history_frontal_projection_and_mirror():
    tr = np.radians(np.array([5.0, 15.0, 25.0]))
    mag = np.array([800.0, 1800.0, 1200.0])
    on_head_r = np.column_stack([np.zeros(3), -mag * np.cos(tr), mag * np.sin(tr)])  # pelvis pushes head down, out
    right = hipstress_history(on_head_r, ce_angle_deg=30.0, side="r")
    direct = hip_stress(mag, tr, R_HEAD, np.radians(30.0))
    assert np.allclose(right.peak, direct.peak) and np.allclose(right.pole, direct.pole)
    on_head_l = on_head_r * np.array([1.0, 1.0, -1.0])
    left = hipstress_history(on_head_l, ce_angle_deg=30.0, side="l")
    assert np.allclose(left.peak, right.peak)
    names, table = right.table()
    assert table.shape == (3, len(names))


def test_bad_inputs():
    with pytest.raises(GeometryError, match="centre-edge"):
        hip_stress(np.array([1000.0]), 0.2, R_HEAD, np.radians(80.0))
    with pytest.raises(GeometryError, match="centre-edge"):
        hip_stress_case(force_n=1000.0, inclination_deg=10.0, ce_angle_deg=-40.0)
    with pytest.raises(LoadError, match="contained"):
        hip_stress_case(force_n=1000.0, inclination_deg=-30.0, ce_angle_deg=10.0)
    with pytest.raises(GeometryError, match="head radius"):
        hip_stress(np.array([1000.0]), 0.2, -1.0, 0.3)
