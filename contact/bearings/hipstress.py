"""Analytic hip-stress model (Iglic, Srakar, Antolic 1993; the HIPSTRESS method).

Frame ("hip frame"): origin at the femoral-head centre, axes parallel to the pelvis frame, x anterior, y superior,
z lateral (the right hip in OpenSim's pelvis frame; a left hip is mirrored z -> -z). The frontal plane is y-z.

Model. The acetabulum presses on the head with the radial stress p = p0 cos(gamma), gamma the angle from the stress
pole. The pole lies in the frontal plane at the angle Theta from the vertical, positive laterally. The
weight-bearing area is the spherical lune between two great circles through the antero-posterior (x) axis: the
lateral acetabular rim, at the centre-edge angle theta_CE from the vertical (lateral positive), and the medial
boundary cos(gamma) = 0, i.e. pi/2 medial of the pole. Its dihedral angle is the functional angle

    theta_F = pi/2 + theta_CE - Theta,          weight-bearing area = 2 r^2 theta_F.

The resultant R (the force the head exerts on the acetabulum) lies in the frontal plane at theta_R from the
vertical, positive medially, so the angle between R and the pole is theta_R + Theta.

Closed forms and their proof. Parametrise the lune by psi in [0, pi] (angle from +x) and phi in
[Theta - pi/2, theta_CE] (rotation about x from +y toward +z): n = (cos psi, sin psi cos phi, sin psi sin phi),
dS = r^2 sin psi dpsi dphi, cos(gamma) = sin psi cos(u) with u = phi - Theta, u in [-pi/2, a], a = theta_CE - Theta.
The force the stress exerts on the acetabulum is F = int p n dS. Its x part vanishes (odd in cos psi); with
int_0^pi sin^3 = 4/3, its components along the pole and perpendicular to it (toward +phi) are

    F_pole = (4/3) p0 r^2 int cos^2 u du    = (2/3) p0 r^2 A,      A = pi/2 + a + sin a cos a,
    F_perp = (4/3) p0 r^2 int cos u sin u du = -(2/3) p0 r^2 B,    B = cos^2 a.

So F points medially of the pole by beta with tan(beta) = B / A. Requiring F parallel to R (beta = theta_R + Theta)
gives the pole equation tan(theta_R + Theta) = cos^2(theta_CE - Theta) / (pi/2 + theta_CE - Theta +
sin(theta_CE - Theta) cos(theta_CE - Theta)) as printed. Requiring |F| = R gives p0 = 3 R / (2 r^2 sqrt(A^2 + B^2)),
and since cos(beta) = A / sqrt(A^2 + B^2) at the solution,

    p0 = 3 R cos(theta_R + Theta) / (2 r^2 (pi/2 + theta_CE - Theta + sin(theta_CE - Theta) cos(theta_CE - Theta))).

The form printed with cos(theta_CE + Theta) does not balance R (it differs unless theta_CE = theta_R) and is not
used; tests/contact/test_hipstress.py integrates p over the lune numerically and recovers R with the form above.
The pole equation has exactly one root for 0 < theta_R + theta_CE < pi/2: g(a) = theta_R + theta_CE - a - beta(a)
falls strictly (beta' lies in [-2/3, 0)) from theta_R + theta_CE at a = -pi/2 to theta_R + theta_CE - pi/2 at
a = pi/2. Outside that range the head is not contained (no equilibrium): such frames give NaN.

Peak stress: p0 when the pole lies inside the area (Theta <= theta_CE), else p0 cos(Theta - theta_CE) at the rim.
Mean stress over the area: p0 pi (1 + sin a) / (4 theta_F). p/W: peak divided by body weight [m^-2].
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..errors import GeometryError, LoadError
from ..kernel.frames import check_forces
from .hip_frame import CE_RANGE_DEG, pelvis_to_hip_matrix

__all__ = [
    "CE_RANGE_DEG",
    "HipStressSeries",
    "HipStressCase",
    "solve_pole",
    "hip_stress",
    "hip_stress_case",
    "frontal_resultant",
    "hipstress_history",
]

def _check_ce(ce_rad) -> np.ndarray:
    ce = np.asarray(ce_rad, dtype=float)
    lo, hi = np.radians(CE_RANGE_DEG)
    if not np.all(np.isfinite(ce)) or np.any((ce < lo) | (ce > hi)):
        raise GeometryError(
            f"centre-edge angle must lie in [{CE_RANGE_DEG[0]:g}, {CE_RANGE_DEG[1]:g}] deg, got "
            f"{np.degrees(ce).ravel()[:5].tolist()} deg (dysplastic hips are about 10 deg, deep ones about 40 deg)"
        )
    return ce


def _lune_ab(a):
    return np.pi / 2 + a + np.sin(a) * np.cos(a), np.cos(a) ** 2


def solve_pole(inclination_rad, ce_angle_rad) -> np.ndarray:
    """Stress-pole angle Theta [rad] (lateral positive) solving the pole equation; vectorised, NaN where no root.

    inclination_rad: theta_R of R in the frontal plane (medial positive); ce_angle_rad: theta_CE (lateral positive).
    """
    tr, ce = np.broadcast_arrays(np.asarray(inclination_rad, dtype=float), np.asarray(ce_angle_rad, dtype=float))
    s = tr + ce
    ok = (s > 0.0) & (s < np.pi / 2)
    lo = np.full(s.shape, -np.pi / 2)
    hi = np.full(s.shape, np.pi / 2)
    for _ in range(64):  # bisection on a = theta_CE - Theta; g(a) falls strictly, g(lo) > 0 > g(hi)
        mid = 0.5 * (lo + hi)
        A, B = _lune_ab(mid)
        g = s - mid - np.arctan2(B, A)
        pos = g > 0.0
        lo = np.where(pos, mid, lo)
        hi = np.where(pos, hi, mid)
    a = 0.5 * (lo + hi)
    return np.where(ok, ce - a, np.nan)


@dataclass(frozen=True)
class HipStressSeries:
    """Analytic hip stress per frame (all arrays (n,)). SI: N, rad, m, Pa, m^2; p/W in m^-2 (NaN without W).

    force: |R| in the frontal plane [N]; inclination: theta_R [rad]; pole: Theta [rad]; functional_angle: theta_F;
    p0: stress at the pole [Pa]; peak: peak stress on the weight-bearing area [Pa]; mean: its area mean [Pa];
    area: weight-bearing area [m^2]; peak_per_weight: peak / W [m^-2]; valid: a contained equilibrium exists;
    out_of_plane: |antero-posterior force| / |force| dropped by the frontal-plane model (0 for planar input).
    """

    force: np.ndarray
    inclination: np.ndarray
    pole: np.ndarray
    functional_angle: np.ndarray
    p0: np.ndarray
    peak: np.ndarray
    mean: np.ndarray
    area: np.ndarray
    peak_per_weight: np.ndarray
    valid: np.ndarray
    out_of_plane: np.ndarray
    head_radius: float
    ce_angle: float

    def table(self) -> tuple[list[str], np.ndarray]:
        """Per-frame columns for writing: (names with units, (n_frames, n_columns) float array)."""
        cols = {
            "frame": np.arange(self.force.size, dtype=float),
            "hipstress_force_n": self.force,
            "hipstress_inclination_deg": np.degrees(self.inclination),
            "hipstress_pole_deg": np.degrees(self.pole),
            "hipstress_functional_angle_deg": np.degrees(self.functional_angle),
            "hipstress_p0_mpa": self.p0 * 1e-6,
            "hipstress_peak_mpa": self.peak * 1e-6,
            "hipstress_mean_mpa": self.mean * 1e-6,
            "hipstress_area_mm2": self.area * 1e6,
            "hipstress_peak_per_weight_m2": self.peak_per_weight,
            "hipstress_valid": self.valid.astype(float),
            "hipstress_out_of_plane": self.out_of_plane,
        }
        return list(cols), np.column_stack(list(cols.values()))


def hip_stress(
    force_n, inclination_rad, head_radius_m, ce_angle_rad, *, body_weight_n: float | None = None, out_of_plane=None
) -> HipStressSeries:
    """Vectorised model: force_n |R| [N] (n,), inclination_rad theta_R (n,) (medial positive), head radius [m],
    ce_angle_rad theta_CE (lateral positive, within CE_RANGE_DEG). Frames without a contained equilibrium get NaN."""
    r = float(head_radius_m)
    if not (np.isfinite(r) and r > 0):
        raise GeometryError(f"head radius must be finite and > 0 m, got {head_radius_m!r}")
    ce = float(_check_ce(ce_angle_rad))
    R = np.atleast_1d(np.asarray(force_n, dtype=float))
    tr = np.broadcast_to(np.asarray(inclination_rad, dtype=float), R.shape).copy()
    if not (np.all(np.isfinite(R)) and np.all(np.isfinite(tr))) or np.any(R < 0):
        raise LoadError("hip_stress: forces must be finite and >= 0 N and inclinations finite")
    if body_weight_n is not None and not (np.isfinite(body_weight_n) and body_weight_n > 0):
        raise LoadError(f"body weight must be finite and > 0 N, got {body_weight_n!r}")
    pole = solve_pole(tr, ce)
    a = ce - pole
    A, _ = _lune_ab(a)
    p0 = 3.0 * R * np.cos(tr + pole) / (2.0 * r**2 * A)
    peak = np.where(a >= 0.0, p0, p0 * np.cos(a))
    theta_f = np.pi / 2 + a
    mean = p0 * np.pi * (1.0 + np.sin(a)) / (4.0 * theta_f)
    ppw = peak / body_weight_n if body_weight_n is not None else np.full(R.shape, np.nan)
    oop = np.zeros(R.shape) if out_of_plane is None else np.asarray(out_of_plane, dtype=float)
    return HipStressSeries(
        force=R,
        inclination=tr,
        pole=pole,
        functional_angle=theta_f,
        p0=p0,
        peak=peak,
        mean=mean,
        area=2.0 * r**2 * theta_f,
        peak_per_weight=ppw,
        valid=np.isfinite(pole),
        out_of_plane=oop,
        head_radius=r,
        ce_angle=ce,
    )


@dataclass(frozen=True)
class HipStressCase:
    """One radiographic case (inputs and results in SI; see the module docstring)."""

    force: float
    inclination: float
    head_radius: float
    ce_angle: float
    body_weight: float | None
    pole: float
    functional_angle: float
    p0: float
    peak: float
    mean: float
    area: float
    peak_per_weight: float | None
    pole_inside: bool

    def format_report(self) -> str:
        """Human-readable report (degrees, mm, MPa, kPa/N)."""
        lines = [
            "Analytic hip stress (Iglic et al. 1993, HIPSTRESS; cosine stress over the weight-bearing lune)",
            f"  resultant hip force R        {self.force:10.1f} N",
            f"  inclination of R (medial +)  {np.degrees(self.inclination):10.2f} deg",
            f"  centre-edge angle            {np.degrees(self.ce_angle):10.2f} deg",
            f"  femoral head radius          {self.head_radius * 1e3:10.2f} mm",
            f"  stress pole Theta (lat. +)   {np.degrees(self.pole):10.2f} deg"
            + ("" if self.pole_inside else "  (lateral of the rim: peak at the rim)"),
            f"  functional angle theta_F     {np.degrees(self.functional_angle):10.2f} deg",
            f"  weight-bearing area          {self.area * 1e6:10.1f} mm^2",
            f"  stress at the pole p0        {self.p0 * 1e-6:10.3f} MPa",
            f"  peak stress p_max            {self.peak * 1e-6:10.3f} MPa",
            f"  mean stress on the area      {self.mean * 1e-6:10.3f} MPa",
        ]
        if self.peak_per_weight is not None:
            lines.append(
                f"  p_max / W                    {self.peak_per_weight:10.1f} m^-2   (W = {self.body_weight:.1f} N)"
            )
        return "\n".join(lines) + "\n"


def hip_stress_case(
    *,
    force_n: float,
    inclination_deg: float,
    ce_angle_deg: float,
    head_radius_mm: float = 25.0,
    body_weight_n: float | None = None,
) -> HipStressCase:
    """One case (the ``msk hipstress`` command). Raises GeometryError/LoadError when no contained equilibrium exists."""
    s = hip_stress(
        np.array([force_n]),
        np.radians(inclination_deg),
        head_radius_mm * 1e-3,
        np.radians(ce_angle_deg),
        body_weight_n=body_weight_n,
    )
    if not s.valid[0]:
        raise LoadError(
            f"no contained equilibrium: inclination + CE = {inclination_deg + ce_angle_deg:g} deg must lie in (0, 90) "
            "deg (the resultant would point outside the acetabular rim)"
        )
    return HipStressCase(
        force=float(force_n),
        inclination=float(np.radians(inclination_deg)),
        head_radius=head_radius_mm * 1e-3,
        ce_angle=float(np.radians(ce_angle_deg)),
        body_weight=body_weight_n,
        pole=float(s.pole[0]),
        functional_angle=float(s.functional_angle[0]),
        p0=float(s.p0[0]),
        peak=float(s.peak[0]),
        mean=float(s.mean[0]),
        area=float(s.area[0]),
        peak_per_weight=None if body_weight_n is None else float(s.peak_per_weight[0]),
        pole_inside=bool(s.pole[0] <= s.ce_angle),
    )


def frontal_resultant(push_in_hip_n) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Frontal-plane magnitude [N], inclination theta_R [rad] (medial +) and out-of-plane fraction of loads (n,3)
    in the hip frame that push the head INTO the acetabulum (x anterior, y superior, z lateral)."""
    f = np.atleast_2d(np.asarray(push_in_hip_n, dtype=float))
    mag = np.hypot(f[:, 1], f[:, 2])
    tot = np.linalg.norm(f, axis=1)
    oop = np.divide(np.abs(f[:, 0]), tot, out=np.zeros_like(tot), where=tot > 0)
    return mag, np.arctan2(-f[:, 2], f[:, 1]), oop


def hipstress_history(
    forces_in_pelvis_n,
    *,
    head_radius_m: float = 0.025,
    ce_angle_deg: float = 30.0,
    side: str = "r",
    body_weight_n: float | None = None,
) -> HipStressSeries:
    """Analytic hip stress per frame of a motion.

    forces_in_pelvis_n (n,3) [N]: the hip contact force ON THE FEMORAL HEAD (applied by the pelvis) in the pelvis
    frame (x anterior, y superior, z right); the head pushes the acetabulum with its negative. The frontal-plane
    part is used (the dropped antero-posterior fraction is in ``out_of_plane``). side: "r" or "l" (left mirrored).
    """
    f = check_forces(forces_in_pelvis_n, "forces_in_pelvis_n")
    push = -(f @ pelvis_to_hip_matrix(side).T)
    mag, incl, oop = frontal_resultant(push)
    return hip_stress(mag, incl, head_radius_m, np.radians(ce_angle_deg), body_weight_n=body_weight_n, out_of_plane=oop)
