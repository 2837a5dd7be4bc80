"""Head-neck taper: the assembly state in closed form and the per-frame force and bending moment at the taper.

**Loads per frame.** The hip contact force F on the femoral head passes through the head centre H (a frictionless
ball). The head hands it to the trunnion at the taper's contact centre T = H - a u (u: neck axis toward the head,
a: the taper arm, :attr:`msk.model.implant.Implant.taper_arm_mm` shifted by the head size, S/M/L = -4/0/+4 mm). At T
the trunnion carries the force F and the moment M = (H - T) x F = a u x F, which is perpendicular to the neck
axis: a pure bending moment of magnitude a |F_perp| (no torsion). axial_force = -F.u is the component that pushes
the head onto the cone (positive = seating).

**Assembly** (a head pressed onto the cone with the axial force F_a), :class:`TaperAssembly`:

* contact area of the engaged frustum (mean diameter d, axial engagement length L, half angle alpha):
  ``A = pi d L / cos(alpha)``;
* axial equilibrium at the end of seating, friction mu opposing the head's motion over the whole contact:
  ``F_a = p A (sin(alpha) + mu cos(alpha))``, hence the mean contact pressure ``p``;
* the interference that pressure holds, thick-walled cylinders (Lame), a hub of outer diameter D (the head) on
  a solid shaft of diameter d (Shigley's Mechanical Engineering Design, 10th ed., eq. 3-56 with a solid inner
  member): diametral interference ``delta = p d [ ((D^2 + d^2) / (D^2 - d^2) + nu_h) / E_h + (1 - nu_t) / E_t ]``;
* a cone advanced axially by z closes a radial interference z tan(alpha), so the axial seating displacement is
  ``z = delta / (2 tan(alpha))``.

Defaults: a 12/14 taper (included angle 5 deg 42' 30" = 5.7083 deg), mean engaged diameter 13 mm over 12 mm,
4 kN assembly force, friction 0.21, a ceramic head (E 358 GPa, nu 0.22, zirconia-toughened alumina) on a
Ti-6Al-4V trunnion (E 110 GPa, nu 0.34). The cylinder model ignores the head's closed end and the cone's
taper along the contact; it is the textbook estimate, not a finite-element result.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from .errors import MskError

__all__ = ["TaperAssembly", "TaperError", "TaperLoads", "taper_loads", "peak_taper_bending_moment", "taper_summary",
           "TAPER_12_14_INCLUDED_ANGLE_DEG"]

#: [deg] included angle of a 12/14 taper: 5 deg 42 min 30 s.
TAPER_12_14_INCLUDED_ANGLE_DEG = 5.0 + 42.0 / 60.0 + 30.0 / 3600.0


class TaperError(MskError, ValueError):
    """A taper parameter or load history is invalid; names it and the allowed range."""


@dataclass(frozen=True)
class TaperAssembly:
    """Taper assembly in closed form (module docstring). Lengths in mm, forces in N, moduli in Pa."""

    included_angle_deg: float = TAPER_12_14_INCLUDED_ANGLE_DEG
    mean_diameter_mm: float = 13.0
    engagement_length_mm: float = 12.0
    head_diameter_mm: float = 28.0
    assembly_force_n: float = 4000.0
    friction: float = 0.21
    head_modulus_pa: float = 358e9
    head_poisson: float = 0.22
    trunnion_modulus_pa: float = 110e9
    trunnion_poisson: float = 0.34

    def __post_init__(self) -> None:
        checks = {"included_angle_deg": (0.0, 30.0), "mean_diameter_mm": (1.0, 30.0),
                  "engagement_length_mm": (1.0, 40.0), "assembly_force_n": (0.0, 50e3), "friction": (0.0, 1.0),
                  "head_modulus_pa": (1e9, 1e12), "trunnion_modulus_pa": (1e9, 1e12),
                  "head_poisson": (0.0, 0.5), "trunnion_poisson": (0.0, 0.5)}
        for name, (lo, hi) in checks.items():
            v = getattr(self, name)
            if not (np.isfinite(v) and lo < v <= hi) and not (name in ("assembly_force_n", "friction") and v == 0):
                raise TaperError(f"TaperAssembly.{name} = {v!r} is outside ({lo:g}, {hi:g}]")
        if not self.head_diameter_mm > self.mean_diameter_mm:
            raise TaperError(f"TaperAssembly.head_diameter_mm {self.head_diameter_mm} must exceed the taper's mean "
                             f"diameter {self.mean_diameter_mm} mm")

    @property
    def half_angle(self) -> float:
        """[rad]"""
        return np.radians(self.included_angle_deg) / 2.0

    @property
    def contact_area(self) -> float:
        """[m^2] lateral area of the engaged frustum."""
        return np.pi * self.mean_diameter_mm * 1e-3 * self.engagement_length_mm * 1e-3 / np.cos(self.half_angle)

    @property
    def contact_pressure(self) -> float:
        """[Pa] mean contact pressure after assembly."""
        a = self.half_angle
        return self.assembly_force_n / (self.contact_area * (np.sin(a) + self.friction * np.cos(a)))

    @property
    def diametral_interference(self) -> float:
        """[m] interference held by :attr:`contact_pressure` (Lame, solid trunnion)."""
        d, big = self.mean_diameter_mm * 1e-3, self.head_diameter_mm * 1e-3
        hub = ((big**2 + d**2) / (big**2 - d**2) + self.head_poisson) / self.head_modulus_pa
        shaft = (1.0 - self.trunnion_poisson) / self.trunnion_modulus_pa
        return self.contact_pressure * d * (hub + shaft)

    @property
    def seating_displacement(self) -> float:
        """[m] axial travel of the head on the cone from first contact to the assembled state."""
        return self.diametral_interference / (2.0 * np.tan(self.half_angle))


@dataclass(frozen=True)
class TaperLoads:
    """Per-frame taper loads, femur body frame. force (n, 3) [N]: on the head (= on the trunnion);
    axial_force (n,) [N] (+ = seating); shear_force (n,) [N]; bending_moment (n, 3) [N m] about the taper's
    contact centre; arm [m]; neck_axis (3,) unit toward the head."""

    force: np.ndarray
    axial_force: np.ndarray
    shear_force: np.ndarray
    bending_moment: np.ndarray
    arm: float
    neck_axis: np.ndarray

    @property
    def bending_moment_magnitude(self) -> np.ndarray:
        return np.linalg.norm(self.bending_moment, axis=1)

    def table(self) -> tuple[list[str], np.ndarray]:
        """(column names, values (n, 6)) for a per-frame table (SI: N, N m)."""
        names = ["taper_axial_force", "taper_shear_force", "taper_bending_moment_x", "taper_bending_moment_y",
                 "taper_bending_moment_z", "taper_bending_moment"]
        return names, np.column_stack([self.axial_force, self.shear_force, self.bending_moment,
                                       self.bending_moment_magnitude])


def taper_loads(force_on_head_in_femur, implant) -> TaperLoads:
    """Taper loads for ``implant`` (:class:`msk.model.implant.Implant`; its neck axis and taper arm).

    force_on_head_in_femur: [N] (n, 3), the hip contact force on the head in the femur body frame
    (``HipReaction.force_femur``; the edited femur keeps the native bone's axes).
    """
    f = np.atleast_2d(np.asarray(force_on_head_in_femur, dtype=float))
    if f.ndim != 2 or f.shape[1] != 3:
        raise TaperError(f"force_on_head_in_femur must have shape (n, 3), got {f.shape}")
    geom = implant.geometry()
    u, arm = geom.neck_axis, geom.taper_arm
    axial = -(f @ u)
    shear = np.linalg.norm(f - np.outer(f @ u, u), axis=1)
    moment = arm * np.cross(u, f)
    return TaperLoads(f, axial, shear, moment, float(arm), u)


def peak_taper_bending_moment(loads: TaperLoads) -> tuple[float, int]:
    """([N m] the largest bending moment over the finite frames, its frame index); NaN frames are skipped."""
    m = loads.bending_moment_magnitude
    ok = np.isfinite(m)
    if not ok.any():
        return float("nan"), -1
    k = int(np.argmax(np.where(ok, m, -np.inf)))
    return float(m[k]), k


def taper_summary(loads: TaperLoads, time: np.ndarray, assembly: TaperAssembly | None = None) -> dict:
    """The taper keys of summary.json (N m, N, s, MPa, um)."""
    assembly = TaperAssembly() if assembly is None else assembly
    peak, k = peak_taper_bending_moment(loads)
    return {"taper_peak_bending_moment_nm": peak, "taper_peak_time_s": float(time[k]) if k >= 0 else None,
            "taper_arm_mm": 1e3 * loads.arm,
            "taper_peak_axial_force_n": float(np.nanmax(loads.axial_force)) if k >= 0 else None,
            "taper_assembly_force_n": assembly.assembly_force_n,
            "taper_assembly_pressure_mpa": assembly.contact_pressure * 1e-6,
            "taper_seating_displacement_um": assembly.seating_displacement * 1e6}
