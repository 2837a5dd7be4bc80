"""Head-neck taper: the assembly hand calculation, moment statics, and head size against hip force and moment."""

from __future__ import annotations

import numpy as np
import pytest

from msk.model.implant import HEAD_SIZE_SHIFT_MM, Implant
from msk.taper import TaperAssembly, TaperError, peak_taper_bending_moment, taper_loads, taper_summary


def test_default_12_14_assembly_hand_calculation():
    """4 kN onto a 12/14 cone (5 deg 42' 30"), 13 mm mean diameter over 12 mm, mu 0.21, ceramic 28 mm head on Ti.

    half angle 2.854167 deg: sin 0.049794, cos 0.998760, tan 0.049856
    area      A = pi 13 mm x 12 mm / 0.998760          = 490.70 mm^2
    pressure  p = 4000 N / (490.70 mm^2 x (0.049794 + 0.21 x 0.998760)) = 4000 / (490.70 x 0.259534) = 31.409 MPa
    Lame      (28^2 + 13^2) / (28^2 - 13^2) = 953 / 615 = 1.549593; + 0.22 = 1.769593
              compliance = 1.769593 / 358 000 MPa + (1 - 0.34) / 110 000 MPa = 4.94300e-6 + 6.0e-6 = 1.094300e-5 /MPa
              delta = 31.409 MPa x 13 mm x 1.094300e-5 /MPa = 4.4682e-3 mm (diametral)
    seating   z = 4.4682e-3 mm / (2 x 0.049856) = 0.044811 mm = 44.81 um
    """
    t = TaperAssembly()
    assert np.degrees(t.half_angle) == pytest.approx(2.854167, abs=1e-6)
    assert t.contact_area * 1e6 == pytest.approx(490.70, rel=1e-4)
    assert t.contact_pressure * 1e-6 == pytest.approx(4000 / (490.70 * 0.259534), rel=1e-4)
    assert t.diametral_interference * 1e3 == pytest.approx(31.409 * 13 * 1.094300e-5, rel=1e-4)
    assert t.seating_displacement * 1e6 == pytest.approx(44.81, rel=1e-3)


def test_assembly_scales_as_the_closed_forms_say():
    """Pressure and seating are linear in the assembly force; no friction -> p = F / (A sin alpha)."""
    t1, t2 = TaperAssembly(), TaperAssembly(assembly_force_n=8000.0)
    assert t2.contact_pressure == pytest.approx(2 * t1.contact_pressure, rel=1e-14)
    assert t2.seating_displacement == pytest.approx(2 * t1.seating_displacement, rel=1e-14)
    t0 = TaperAssembly(friction=0.0)
    assert t0.contact_pressure == pytest.approx(4000.0 / (t0.contact_area * np.sin(t0.half_angle)), rel=1e-14)
    with pytest.raises(TaperError, match="friction"):
        TaperAssembly(friction=-0.1)


def test_bending_moment_statics():
    """M = arm u x F: perpendicular to the neck axis, zero for a force along it, arm |F| for one across it."""
    imp = Implant()
    u, arm = imp.geometry().neck_axis, imp.geometry().taper_arm
    across = np.cross(u, [1.0, 0.0, 0.0])
    across /= np.linalg.norm(across)
    f = np.array([-2000.0 * u, 1500.0 * across, -1800.0 * u + 700.0 * across])
    loads = taper_loads(f, imp)
    np.testing.assert_allclose(loads.bending_moment @ u, 0.0, atol=1e-12)
    np.testing.assert_allclose(loads.bending_moment_magnitude, [0.0, 1500.0 * arm, 700.0 * arm], atol=1e-12)
    np.testing.assert_allclose(loads.axial_force, [2000.0, 0.0, 1800.0], atol=1e-9)
    np.testing.assert_allclose(loads.shear_force, [0.0, 1500.0, 700.0], atol=1e-9)
    assert peak_taper_bending_moment(loads) == (pytest.approx(1500.0 * arm), 1)
    s = taper_summary(loads, np.array([0.0, 0.1, 0.2]))
    assert s["taper_peak_time_s"] == 0.1 and s["taper_peak_bending_moment_nm"] == pytest.approx(1500.0 * arm)


@pytest.fixture(scope="module")
def stance_runs():
    """One-leg stance with the reference implant, a head L on a 4 mm shorter neck (same head centre), and a 36 mm
    head: three models, few frames."""
    import msk
    from msk.model import build_model

    out = {}
    for key, imp in (("ref", Implant()), ("L-4", Implant(head_size="L", neck_length_mm=-4.0)),
                     ("36mm", Implant(head_radius=0.018, liner_thickness_mm=7.0))):
        model = build_model(implant=imp)
        motion = msk.builtin_motion("one-leg-stance", n_frames=8, model=model)
        out[key] = (imp, msk.simulate(motion, model=model))
    return out


def test_head_size_leaves_hip_force_and_changes_taper_moment_by_force_times_arm(stance_runs):
    (ref, r0), (big, r1) = stance_runs["ref"], stance_runs["L-4"]
    np.testing.assert_array_equal(r1.hip.force_femur, r0.hip.force_femur)  # the same head centre: the same model
    m0, m1 = taper_loads(r0.hip.force_femur, ref), taper_loads(r1.hip.force_femur, big)
    d_arm = 1e-3 * (HEAD_SIZE_SHIFT_MM["L"] - HEAD_SIZE_SHIFT_MM["M"])
    np.testing.assert_allclose(m1.bending_moment_magnitude - m0.bending_moment_magnitude, m0.shear_force * d_arm,
                               rtol=1e-12)


def test_head_diameter_leaves_hip_force(stance_runs):
    np.testing.assert_array_equal(stance_runs["36mm"][1].hip.force_femur, stance_runs["ref"][1].hip.force_femur)
