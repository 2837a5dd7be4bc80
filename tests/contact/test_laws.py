"""Spring laws: tangents and energies against finite differences, closed forms, the degenerate literal law."""

import numpy as np
import pytest

from contact.errors import DegenerateLawError, GeometryError
from contact.kernel.laws import (
    UHMWPE_E,
    UHMWPE_NU,
    LinearLaw,
    LiteralCartilageLaw,
    LogLaw,
    PowerLaw,
    SecantStiffeningLaw,
    SpringLaw,
    TangentStiffeningLaw,
    confined_modulus,
    literal_cartilage_law,
)

H = 9e-3
LAWS = [
    LinearLaw(),
    LogLaw(),
    SecantStiffeningLaw(),
    TangentStiffeningLaw(),
    TangentStiffeningLaw(alpha=0.6),
    PowerLaw(K=2e9, n=1.0),
    PowerLaw(K=2e9, n=2.5),
]
# strains spanning onset, the stiff range and (for the singular laws) the linear extension beyond eps_lin
STRAINS = np.array([1e-4, 0.01, 0.1, 0.3, 0.5, 0.7, 0.75, 0.85, 0.95, 1.2])


def test_confined_modulus_uhmwpe():
    """E' = E(1-nu)/((1+nu)(1-2nu)): 940 MPa, 0.46 -> 940*0.54/(1.46*0.08) = 4345.9 MPa (hand arithmetic)."""
    assert confined_modulus(UHMWPE_E, UHMWPE_NU) == pytest.approx(940e6 * 0.54 / (1.46 * 0.08), rel=1e-14)
    with pytest.raises(GeometryError):
        confined_modulus(1e6, 0.5)
    with pytest.raises(GeometryError):
        confined_modulus(-1.0, 0.3)


@pytest.mark.parametrize("law", LAWS, ids=repr)
def test_tangent_and_energy_by_finite_differences(law):
    """dp/dd matches a central difference of p, and p matches a central difference of W (rel 1e-6: the
    step 1e-6 eps gives O(step^2) truncation ~1e-10 and float noise ~1e-9 relative)."""
    assert isinstance(law, SpringLaw)
    h = np.full(STRAINS.size, H)
    d = STRAINS * H
    step = 1e-6 * d
    p, k = law.pressure(d, h)
    pp, _ = law.pressure(d + step, h)
    pm, _ = law.pressure(d - step, h)
    np.testing.assert_allclose(k, (pp - pm) / (2 * step), rtol=1e-6)
    w = law.energy_density(d, h)
    dw = (law.energy_density(d + step, h) - law.energy_density(d - step, h)) / (2 * step)
    np.testing.assert_allclose(p, dw, rtol=1e-6)
    assert np.all(k > 0) and np.all(np.diff(p) > 0) and np.all(w > 0)


@pytest.mark.parametrize("law", LAWS, ids=repr)
def test_no_tension(law):
    """Springs carry no tension: p, dp/dd and W vanish for d <= 0."""
    d = np.array([-1e-3, -1e-9, 0.0])
    p, k = law.pressure(d, np.full(3, H))
    assert np.all(p == 0) and np.all(k == 0) and np.all(law.energy_density(d, np.full(3, H)) == 0)


def test_closed_forms():
    """Each law's formula at eps = 0.3 (hand-evaluated expressions, no code path shared with the laws)."""
    e, Ep = 0.3, confined_modulus(10e6, 0.43)
    d, h = np.array([e * H]), np.array([H])
    assert LinearLaw(10e6, 0.43).pressure(d, h)[0][0] == pytest.approx(Ep * e, rel=1e-14)
    assert LogLaw(10e6, 0.43).pressure(d, h)[0][0] == pytest.approx(-Ep * np.log(1 - e), rel=1e-14)
    assert SecantStiffeningLaw().pressure(d, h)[0][0] == pytest.approx(Ep * e / (1 - 1.25 * e), rel=1e-14)
    assert TangentStiffeningLaw().pressure(d, h)[0][0] == pytest.approx(-Ep / 1.25 * np.log(1 - 1.25 * e), rel=1e-14)
    assert PowerLaw(3.0, 2.0).pressure(d, h)[0][0] == pytest.approx(3.0 * e**2, rel=1e-14)
    # alpha = 1 tangent-stiffening is the log law
    np.testing.assert_allclose(
        TangentStiffeningLaw(alpha=1.0).pressure(d, h)[0], LogLaw(10e6, 0.43).pressure(d, h)[0], rtol=1e-14
    )


def test_literal_cartilage_law_is_refused():
    """K_i = E'(S/h)/c_i, c_i = alpha d/h gives p = E'/alpha for every spring: refused, with the reason."""
    with pytest.raises(DegenerateLawError, match="constant pressure"):
        LiteralCartilageLaw()
    with pytest.raises(DegenerateLawError, match=r"2\.278e\+07 Pa"):  # E'/alpha, E = 10 MPa, nu = 0.43
        literal_cartilage_law(10e6, 0.43, 1.25)


def test_bad_parameters():
    with pytest.raises(GeometryError):
        LogLaw(eps_lin=1.0)
    with pytest.raises(GeometryError):
        PowerLaw(K=1.0, n=0.5)
    with pytest.raises(GeometryError):
        SecantStiffeningLaw(alpha=0.0)
