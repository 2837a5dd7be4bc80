"""Smooth curves for the built-in motions: periodic Fourier fits through key points, and smooth steps.

A :class:`Periodic` is a truncated Fourier series in the cycle phase ``u`` (0..1, one period), fitted by least
squares to a handful of key points (phase, value) written from normative data. The fit is smooth and exactly
periodic by construction; its derivatives are analytic. A small ridge term on the higher harmonics keeps the
curve from ringing between sparse key points.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

__all__ = ["Periodic", "fit_periodic", "smoothstep", "rise_profile"]


@dataclass(frozen=True)
class Periodic:
    """``f(u) = a0 + sum_k a_k cos(2 pi k u) + b_k sin(2 pi k u)``, u the phase in cycles (period 1).

    coef: shape (2 * order + 1,): a0, a1, b1, a2, b2, ...
    """

    coef: np.ndarray

    @property
    def order(self) -> int:
        return (self.coef.size - 1) // 2

    def __call__(self, u, derivative: int = 0) -> np.ndarray:
        """Value (derivative=0) or d^n f / du^n of the series at phases ``u`` (any shape)."""
        u = np.asarray(u, dtype=np.float64)
        out = np.full(u.shape, self.coef[0] if derivative == 0 else 0.0)
        for k in range(1, self.order + 1):
            w = 2.0 * np.pi * k
            a, b = self.coef[2 * k - 1], self.coef[2 * k]
            # d^n/du^n of a cos(wu) + b sin(wu) = w^n [a cos(wu + n pi/2) + b sin(wu + n pi/2)]
            ph = w * u + derivative * np.pi / 2.0
            out = out + w**derivative * (a * np.cos(ph) + b * np.sin(ph))
        return out


def fit_periodic(points, order: int = 6, ridge: float = 1e-4) -> Periodic:
    """Least-squares Fourier series of ``order`` through key points ``[(phase, value), ...]`` (phase in cycles).

    A point at phase 1.0 is the same as phase 0.0 (both may be given). ``ridge`` penalises harmonic k with
    weight ``ridge * k**4`` (curvature-like), which keeps sparse key points from ringing.
    """
    p = np.asarray(points, dtype=np.float64)
    if p.ndim != 2 or p.shape[1] != 2 or p.shape[0] < 2 * order + 1:
        raise ValueError(f"need at least {2 * order + 1} (phase, value) points for order {order}, got {p.shape}")
    u, y = p[:, 0], p[:, 1]
    cols = [np.ones_like(u)]
    pen = [0.0]
    for k in range(1, order + 1):
        cols += [np.cos(2 * np.pi * k * u), np.sin(2 * np.pi * k * u)]
        pen += [ridge * k**4] * 2
    a = np.stack(cols, axis=1)
    lhs = a.T @ a + np.diag(pen) * len(u)
    return Periodic(np.linalg.solve(lhs, a.T @ y))


def smoothstep(x) -> np.ndarray:
    """C2 step from 0 (x <= 0) to 1 (x >= 1): 6x^5 - 15x^4 + 10x^3 (quintic, zero 1st and 2nd derivatives)."""
    x = np.clip(np.asarray(x, dtype=np.float64), 0.0, 1.0)
    return x**3 * (10.0 + x * (-15.0 + 6.0 * x))


def rise_profile(x, a: float = 2.5, b: float = 4.0) -> np.ndarray:
    """Monotone 0 -> 1 over x in [0, 1]: the regularised incomplete beta function I_x(a, b).

    a = b = 3 is the minimum-jerk quintic (:func:`smoothstep`); a < b moves the peak speed earlier (to
    (a - 1) / (a + b - 2)), as in rising from a chair, where the body is accelerated hardest just after seat-off.
    Velocity and acceleration are zero at both ends for a, b > 2.
    """
    from scipy.special import betainc

    return betainc(a, b, np.clip(np.asarray(x, dtype=np.float64), 0.0, 1.0))
