"""Two cartilage layers in series (acetabular + femoral): one pressure, overlaps that add.

Spring i carries the acetabular layer (thickness h_a, law P_a) on top of the femoral one (h_f, P_f). The layers
share the pressure and their compressions add, d = d_a + d_f, so p solves P_a(d_a, h_a) = P_f(d - d_a, h_f):

- same law in both layers (e.g. equal moduli): equal strains d_a/h_a = d_f/h_f = d/(h_a + h_f) solve it, so the
  pair IS the lumped law on the total thickness h_a + h_f (returned exactly, no iteration);
- two linear laws: p = d / (h_a/E'_a + h_f/E'_f) (compliances add);
- otherwise: a per-face scalar Newton on d_a in [0, d] (phi(d_a) = P_a - P_f rises strictly, phi(0) <= 0 <=
  phi(d)), safeguarded by bisection.

The tangent is k = k_a k_f / (k_a + k_f) and the stored energy W_a(d_a) + W_f(d_f) (its d-derivative is the common
pressure), so the pair is again a convex SpringLaw. ``SeriesLaw`` exposes it on the TOTAL thickness h = h_a + h_f
with a fixed acetabular fraction h_a/h (the shared solver passes one thickness per spring).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..errors import ContactError, GeometryError
from .laws import LinearLaw, SpringLaw

__all__ = ["series_split", "series_pressure", "series_energy", "SeriesLaw", "layered_law"]


def series_split(
    d, h_a, h_f, law_a: SpringLaw, law_f: SpringLaw, *, method: str = "auto", tol: float = 1e-14, max_iter: int = 60
) -> np.ndarray:
    """Acetabular share d_a [m] (n,) of the total overlap d [m] (n,) (zero where d <= 0)."""
    d, h_a, h_f = np.broadcast_arrays(*(np.asarray(a, dtype=float) for a in (d, h_a, h_f)))
    dpos = np.maximum(d, 0.0)
    if method not in ("auto", "newton"):
        raise ContactError(f"series method must be 'auto' or 'newton', got {method!r}")
    if method == "auto" and law_a == law_f:
        return dpos * h_a / (h_a + h_f)
    if method == "auto" and isinstance(law_a, LinearLaw) and isinstance(law_f, LinearLaw):
        ca, cf = h_a / law_a.modulus, h_f / law_f.modulus
        return dpos * ca / (ca + cf)
    lo = np.zeros_like(dpos)
    hi = dpos.copy()
    # start from the small-strain (linear) split
    probe_a, probe_f = 1e-9 * h_a, 1e-9 * h_f
    ka0 = law_a.pressure(probe_a, h_a)[1]
    kf0 = law_f.pressure(probe_f, h_f)[1]
    x = dpos * kf0 / (ka0 + kf0)
    scale = tol * (h_a + h_f)
    for _ in range(max_iter):
        pa, ka = law_a.pressure(x, h_a)
        pf, kf = law_f.pressure(dpos - x, h_f)
        phi = pa - pf
        lo = np.where(phi <= 0.0, x, lo)
        hi = np.where(phi >= 0.0, x, hi)
        slope = ka + kf
        step = np.divide(phi, slope, out=np.zeros_like(phi), where=slope > 0)
        xn = x - step
        bad = ~((xn > lo) & (xn < hi)) | ~(slope > 0)
        xn = np.where(bad, 0.5 * (lo + hi), xn)
        done = np.abs(xn - x) <= scale
        x = xn
        if np.all(done):
            break
    return x


def series_pressure(d, h_a, h_f, law_a: SpringLaw, law_f: SpringLaw, *, method: str = "auto"):
    """Pressure p [Pa] (n,) and tangent dp/dd [Pa/m] (n,) of two layers in series at total overlap d [m] (n,)."""
    d, h_a, h_f = np.broadcast_arrays(*(np.asarray(a, dtype=float) for a in (d, h_a, h_f)))
    if method == "auto" and law_a == law_f:
        return law_a.pressure(d, h_a + h_f)
    dpos = np.maximum(d, 0.0)
    if method == "auto" and isinstance(law_a, LinearLaw) and isinstance(law_f, LinearLaw):
        c = h_a / law_a.modulus + h_f / law_f.modulus
        p, k = dpos / c, 1.0 / c
    else:
        da = series_split(d, h_a, h_f, law_a, law_f, method=method)
        pa, ka = law_a.pressure(da, h_a)
        pf, kf = law_f.pressure(dpos - da, h_f)
        p = 0.5 * (pa + pf)
        ks = ka + kf
        k = np.divide(ka * kf, ks, out=np.zeros_like(ks), where=ks > 0)
    active = d > 0.0
    return np.where(active, p, 0.0), np.where(active, k, 0.0)


def series_energy(d, h_a, h_f, law_a: SpringLaw, law_f: SpringLaw, *, method: str = "auto") -> np.ndarray:
    """Stored energy per area [Pa m] (n,): W_a(d_a) + W_f(d - d_a) at the equilibrium split."""
    d, h_a, h_f = np.broadcast_arrays(*(np.asarray(a, dtype=float) for a in (d, h_a, h_f)))
    if method == "auto" and law_a == law_f:
        return law_a.energy_density(d, h_a + h_f)
    da = series_split(d, h_a, h_f, law_a, law_f, method=method)
    dpos = np.maximum(d, 0.0)
    return law_a.energy_density(da, h_a) + law_f.energy_density(dpos - da, h_f)


@dataclass(frozen=True)
class SeriesLaw:
    """Two layers in series as a SpringLaw on the total thickness h: h_a = acetabular_fraction h, h_f = rest."""

    acetabular: SpringLaw
    femoral: SpringLaw
    acetabular_fraction: float = 0.5

    def __post_init__(self):
        if not (0.0 < self.acetabular_fraction < 1.0):
            raise GeometryError(f"acetabular_fraction must lie in (0, 1), got {self.acetabular_fraction!r}")

    def _h(self, h):
        h = np.asarray(h, dtype=float)
        return self.acetabular_fraction * h, (1.0 - self.acetabular_fraction) * h

    def pressure(self, d, h):
        ha, hf = self._h(h)
        return series_pressure(d, ha, hf, self.acetabular, self.femoral)

    def energy_density(self, d, h):
        ha, hf = self._h(h)
        return series_energy(d, ha, hf, self.acetabular, self.femoral)


def layered_law(law_a: SpringLaw, law_f: SpringLaw, h_a, h_f, *, rtol: float = 1e-9) -> SpringLaw:
    """The SpringLaw for the shared solver (which passes h = h_a + h_f per spring).

    Same law in both layers: that law (exact lumped form, any thickness maps). Different laws: a SeriesLaw, which
    needs one acetabular fraction h_a/(h_a + h_f) for every spring; raises ContactError otherwise.
    """
    if law_a == law_f:
        return law_a
    frac = np.asarray(h_a, dtype=float) / (np.asarray(h_a, dtype=float) + np.asarray(h_f, dtype=float))
    f0 = float(np.median(frac))
    if np.max(np.abs(frac - f0)) > rtol * max(f0, 1e-300):
        raise ContactError(
            "two different cartilage laws with a non-uniform thickness ratio h_a/(h_a + h_f) "
            f"(from {frac.min():.4g} to {frac.max():.4g}) need the per-spring layer thicknesses in the solver, which "
            "passes one thickness per spring; use the same law in both layers, uniform thicknesses, or "
            "proportional thickness maps"
        )
    return SeriesLaw(law_a, law_f, f0)
