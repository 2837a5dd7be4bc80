"""Two cartilage layers in series: lumped limit, linear closed form, log Newton vs brentq, tangent, energy."""

import numpy as np
import pytest
from scipy.optimize import brentq

from contact.bearings.cartilage import solve_cartilage
from contact.bearings.cartilage_model import build_natural_cartilage
from contact.bearings.natural_hip import NaturalHip
from contact.errors import ContactError, DegenerateLawError
from contact.kernel.laws import LinearLaw, LogLaw, TangentStiffeningLaw, confined_modulus, literal_cartilage_law
from contact.kernel.series_law import SeriesLaw, layered_law, series_energy, series_pressure, series_split

rng = np.random.default_rng(7)
N = 200
H_A = rng.uniform(1.0e-3, 2.5e-3, N)
H_F = rng.uniform(1.0e-3, 2.5e-3, N)
D = rng.uniform(-0.2, 0.85, N) * (H_A + H_F)


@pytest.mark.parametrize("law", [LinearLaw(10e6, 0.43), LogLaw(10e6, 0.43), TangentStiffeningLaw(10e6, 0.43)])
def test_equal_laws_are_the_lumped_law(law):
    exact = series_pressure(D, H_A, H_F, law, law)
    lumped = law.pressure(D, H_A + H_F)
    assert np.array_equal(exact[0], lumped[0]) and np.array_equal(exact[1], lumped[1])
    newton = series_pressure(D, H_A, H_F, law, law, method="newton")  # the general path finds equal strains
    assert np.allclose(newton[0], lumped[0], rtol=1e-11, atol=1e-6)
    assert np.allclose(newton[1], lumped[1], rtol=1e-9, atol=1e-3)


def test_linear_closed_form_and_split():
    la, lf = LinearLaw(8e6, 0.43), LinearLaw(14e6, 0.40)
    p, k = series_pressure(D, H_A, H_F, la, lf)
    c = H_A / confined_modulus(8e6, 0.43) + H_F / confined_modulus(14e6, 0.40)
    assert np.allclose(p, np.maximum(D, 0) / c, rtol=1e-14)
    pn, kn = series_pressure(D, H_A, H_F, la, lf, method="newton")
    assert np.allclose(pn, p, rtol=1e-12, atol=1e-6) and np.allclose(kn[D > 0], 1 / c[D > 0], rtol=1e-12)
    da = series_split(D, H_A, H_F, la, lf, method="newton")
    assert np.allclose(la.pressure(da, H_A)[0], lf.pressure(np.maximum(D, 0) - da, H_F)[0], rtol=1e-12, atol=1e-6)


def test_log_newton_matches_brentq():
    la, lf = LogLaw(6e6, 0.43), LogLaw(15e6, 0.45)
    da = series_split(D, H_A, H_F, la, lf)
    for i in np.flatnonzero(D > 0):
        def phi(x, i=i):
            return (la.pressure(np.array([x]), H_A[i:i + 1])[0][0]
                    - lf.pressure(np.array([D[i] - x]), H_F[i:i + 1])[0][0])
        ref = brentq(phi, 0.0, D[i], xtol=1e-18, rtol=4 * np.finfo(float).eps)
        assert da[i] == pytest.approx(ref, rel=1e-10, abs=1e-16)


def test_tangent_and_energy_by_finite_differences():
    la, lf = LogLaw(6e6, 0.43), TangentStiffeningLaw(15e6, 0.45, alpha=1.25)
    d = np.abs(D) * 0.6 + 1e-5
    p, k = series_pressure(d, H_A, H_F, la, lf)
    e = 1e-9
    pp = series_pressure(d + e, H_A, H_F, la, lf)[0]
    pm = series_pressure(d - e, H_A, H_F, la, lf)[0]
    assert np.allclose(k, (pp - pm) / (2 * e), rtol=1e-5)
    wp = series_energy(d + e, H_A, H_F, la, lf)
    wm = series_energy(d - e, H_A, H_F, la, lf)
    assert np.allclose(p, (wp - wm) / (2 * e), rtol=1e-5)


def test_series_dea_equals_effective_linear_layer():
    """Two linear layers in series (uniform thicknesses) are one linear layer of modulus h / (h_a/E'_a + h_f/E'_f)."""
    ha, hf = 1.5e-3, 2.0e-3
    hip = NaturalHip(acetabular_thickness_m=ha, femoral_thickness_m=hf)
    model = build_natural_cartilage(hip, n_faces=6000)
    la, lf = LinearLaw(8e6, 0.43), LinearLaw(14e6, 0.43)
    push = np.array([[0.0, 1800.0, -350.0], [100.0, 900.0, -100.0]])
    s = solve_cartilage(model, push, law=la, femoral_law=lf).contact
    target = (ha + hf) / (ha / la.modulus + hf / lf.modulus)
    nu = 0.43
    E_eff = target * (1 + nu) * (1 - 2 * nu) / (1 - nu)
    ref = solve_cartilage(model, push, law=LinearLaw(E_eff, nu)).contact
    assert np.allclose(s.pressure, ref.pressure, rtol=1e-8, atol=1e-3)
    assert isinstance(layered_law(la, lf, np.full(3, ha), np.full(3, hf)), SeriesLaw)


def test_refusals():
    with pytest.raises(ContactError, match="thickness ratio"):
        layered_law(LogLaw(6e6, 0.43), LogLaw(9e6, 0.43), np.array([1e-3, 2e-3]), np.array([1e-3, 1e-3]))
    with pytest.raises(DegenerateLawError, match="constant pressure"):
        literal_cartilage_law(10e6, 0.43, 1.25)


def test_named_cartilage_laws():
    from contact.bearings.cartilage import CARTILAGE_LAW_NAMES, cartilage_law

    d, h = np.array([0.0, 0.3e-3, 1.0e-3]), np.full(3, 3.5e-3)
    Ep = confined_modulus(10e6, 0.43)
    for name in CARTILAGE_LAW_NAMES[:-1]:
        p, k = cartilage_law(name).pressure(d, h)
        assert p[0] == 0.0 and np.all(np.diff(p) > 0)
        # all share the small-strain modulus: k -> E'/h as eps -> 0 (first-order error ~ eps = 1e-7)
        _, k0 = cartilage_law(name).pressure(np.array([1e-7 * h[0]]), h[:1])
        assert k0[0] == pytest.approx(Ep / h[0], rel=1e-6)
        # and stiffen with compression (linear excepted): k at 8.6 % strain exceeds E'/h
        assert k[1] >= Ep / h[1] * (1 - 1e-12) and (name == "linear" or k[1] > 1.05 * Ep / h[1])
    assert cartilage_law("log") == LogLaw(10e6, 0.43)
    with pytest.raises(DegenerateLawError, match="no elastic equilibrium"):
        cartilage_law("literal")
    with pytest.raises(ContactError, match="valid: log"):
        cartilage_law("hooke")
