"""Signal processing oracles: Butterworth closed-form response, exact derivatives of polynomials, analytic
rotation rates, gait events on piecewise-linear forces and on the shared trial, cycle normalisation."""

from __future__ import annotations

import numpy as np
import pytest
from scipy.spatial.transform import Rotation

from msk.io.opensim import read_opensim_table
from msk.signal import (
    angular_rates,
    detect_gait_events,
    differentiate,
    lowpass,
    lowpass_gain,
    normalize_cycle,
    resample_rotations,
    sample_rate_hz,
)

FS = 1000.0


def _amp_phase(t, y, f):
    """Least-squares amplitude and phase of the f-Hz component of y."""
    a = np.column_stack([np.sin(2 * np.pi * f * t), np.cos(2 * np.pi * f * t)])
    s, c = np.linalg.lstsq(a, y, rcond=None)[0]
    return np.hypot(s, c), np.arctan2(c, s)


def _digital_gain(f, fc, fs, order=4):
    """|H|^2 of the bilinear-transform Butterworth (prewarped): the exact response of forward-backward filtering."""
    r = np.tan(np.pi * f / fs) / np.tan(np.pi * fc / fs)
    return 1.0 / (1.0 + r ** (2 * order))


def test_sine_below_cutoff_passes_with_zero_phase():
    t = np.arange(0, 5, 1 / FS)
    x = np.sin(2 * np.pi * 2.0 * t + 0.3)
    y = lowpass(x, FS, 6.0)
    inner = slice(1000, 4000)
    amp, ph = _amp_phase(t[inner], y[inner], 2.0)
    assert abs(amp - 1) < 0.01 and amp == pytest.approx(_digital_gain(2.0, 6.0, FS), rel=1e-4)
    assert ph == pytest.approx(0.3, abs=1e-4)  # no lag


@pytest.mark.parametrize("f", [6.0, 9.0, 15.0])
def test_attenuation_follows_the_squared_4th_order_response(f):
    t = np.arange(0, 5, 1 / FS)
    y = lowpass(np.sin(2 * np.pi * f * t), FS, 6.0)
    amp, ph = _amp_phase(t[1000:4000], y[1000:4000], f)
    assert amp == pytest.approx(_digital_gain(f, 6.0, FS), rel=1e-3)
    assert amp == pytest.approx(lowpass_gain(f, 6.0), rel=0.01)  # analogue closed form, far below Nyquist
    assert abs(ph) < 1e-3 or amp < 1e-3


def test_linear_signals_and_constants_pass_unchanged():
    t = np.arange(0, 1, 1 / 600)
    x = np.column_stack([np.full_like(t, 3.0), 2.0 - 5.0 * t])
    np.testing.assert_allclose(lowpass(x, 600.0, 15.0), x, atol=1e-12)
    np.testing.assert_allclose(lowpass(x.T, 600.0, 15.0, axis=1), x.T, atol=1e-12)


def test_lowpass_refuses_bad_cutoffs():
    with pytest.raises(ValueError, match="half the"):
        lowpass(np.zeros(100), 100.0, 60.0)
    with pytest.raises(ValueError, match="at least 4"):
        lowpass(np.zeros(3), 100.0, 6.0)


def test_sample_rate_accepts_rounded_times_and_refuses_jitter():
    t = np.round(np.arange(1501) / 600.0, 4)  # as written in subject01_walk1_grf.mot
    assert sample_rate_hz(t) == pytest.approx(600.0, rel=1e-6)
    t2 = np.arange(100) * 0.01
    t2[50] += 0.004
    with pytest.raises(ValueError, match="not uniformly sampled"):
        sample_rate_hz(t2)


def test_derivatives_are_exact_on_polynomials():
    t = np.sort(np.random.default_rng(1).uniform(0, 2, 60))  # non-uniform on purpose
    p = np.polynomial.Polynomial([0.5, -1, 2, 0.3, -0.7, 0.2])  # degree 5
    d1, d2 = differentiate(t, np.column_stack([p(t), 2 * p(t)]), method="spline")
    np.testing.assert_allclose(d1[:, 0], p.deriv(1)(t), rtol=1e-7, atol=1e-7)
    np.testing.assert_allclose(d2[:, 1], 2 * p.deriv(2)(t), rtol=1e-6, atol=1e-6)
    q = np.polynomial.Polynomial([1, -2, 3])  # central differences are exact up to degree 2
    d1, d2 = differentiate(t, q(t), method="central")
    np.testing.assert_allclose(d1, q.deriv(1)(t), atol=1e-9)
    np.testing.assert_allclose(d2, q.deriv(2)(t), atol=1e-6)


def test_derivative_methods_agree_on_a_sine():
    t = np.arange(0, 2, 0.005)
    w = 2 * np.pi
    for method, tol1, tol2 in (("spline", 1e-6, 1e-4), ("central", 2e-3, 2e-2), ("smoothing", 1e-3, 5e-2)):
        d1, d2 = differentiate(t, np.sin(w * t), method=method)
        inner = slice(20, -20)
        assert np.abs(d1[inner] - w * np.cos(w * t[inner])).max() < tol1 * w, method
        assert np.abs(d2[inner] + w**2 * np.sin(w * t[inner])).max() < tol2 * w**2, method
    with pytest.raises(ValueError, match="unknown method"):
        differentiate(t, t, method="magic")


def test_angular_rates_of_a_two_axis_rotation():
    a, b = 0.8, -1.3  # R(t) = Rz(a t) Rx(b t): omega = a ez + b Rz(a t) ex, alpha = a b ez x Rz(a t) ex
    t = np.linspace(0, 2, 401)
    r = np.einsum("nij,njk->nik", Rotation.from_euler("z", (a * t)[:, None]).as_matrix(),
                  Rotation.from_euler("x", (b * t)[:, None]).as_matrix())
    omega, alpha = angular_rates(t, r)
    ex = np.column_stack([np.cos(a * t), np.sin(a * t), np.zeros_like(t)])
    np.testing.assert_allclose(omega, [0, 0, a] + b * ex, atol=1e-6)
    np.testing.assert_allclose(alpha, a * b * np.cross([0, 0, 1], ex), atol=1e-4)


def _trapezoids(t, windows, peak=700.0, ramp=0.04):
    f = np.zeros_like(t)
    for on, off in windows:
        f = np.maximum(f, np.clip(np.minimum(t - on, off - t) / ramp, 0, 1) * peak)
    return f


def test_gait_events_on_piecewise_linear_force():
    t = np.arange(0, 3, 0.001)
    f = _trapezoids(t, [(0.3, 1.0), (1.5, 2.2)])
    ev = detect_gait_events(t, f, threshold_n=20.0)
    ramp = 0.04 * 20.0 / 700.0  # time from force onset to reaching 20 N
    np.testing.assert_allclose(ev.strikes, [0.3 + ramp, 1.5 + ramp], atol=1e-9)
    np.testing.assert_allclose(ev.offs, [1.0 - ramp, 2.2 - ramp], atol=1e-9)
    assert (t[ev.strike_frames] >= ev.strikes).all() and (t[ev.strike_frames - 1] < ev.strikes).all()


def test_gait_events_ignore_chatter_and_edges():
    t = np.arange(0, 2, 0.001)
    f = _trapezoids(t, [(-1.0, 0.5), (1.2, 3.0)])  # in contact at both ends: one off, one strike
    f[800:805] = 25.0  # 5 ms noise blip above threshold in swing
    f[1500:1503] = 10.0  # 3 ms dropout in stance
    ev = detect_gait_events(t, f, threshold_n=20.0, min_duration_s=0.02)
    assert ev.strikes.size == 1 and ev.offs.size == 1
    assert ev.offs[0] == pytest.approx(0.5 - 0.04 * 20 / 700, abs=1e-9)


@pytest.mark.reference
def test_gait_events_of_the_shared_trial(reference_dir):
    grf = read_opensim_table(reference_dir / "subject01_walk" / "subject01_walk1_grf.mot")
    ev = detect_gait_events(grf.time, grf.column("ground_force_vy"), threshold_n=20.0)
    frame = 1 / 600.0
    np.testing.assert_allclose(ev.strikes, [0.618, 1.852], atol=2 * frame)  # reference README
    assert np.abs(ev.offs - 1.409).min() < 2 * frame


def test_normalize_cycle_properties():
    t = np.linspace(0.2, 1.7, 91)
    cubic = 1 + t - 2 * t**2 + 0.5 * t**3
    pct, y = normalize_cycle(t, np.column_stack([cubic, t]), 0.35, 1.45)
    assert y.shape == (201, 2) and pct[0] == 0 and pct[-1] == 100 and np.allclose(np.diff(pct), 0.5)
    tn = 0.35 + pct / 100 * 1.1
    np.testing.assert_allclose(y[:, 0], 1 + tn - 2 * tn**2 + 0.5 * tn**3, rtol=1e-12)  # cubics exact
    np.testing.assert_allclose(y[:, 1], tn, rtol=1e-13)
    _, yl = normalize_cycle(t, t, 0.2, 1.7, n_frames=11, kind="linear")
    np.testing.assert_allclose(yl, np.linspace(0.2, 1.7, 11), rtol=1e-13)
    with pytest.raises(ValueError, match="leave the data's span"):
        normalize_cycle(t, t, 0.1, 1.0)
    with pytest.raises(ValueError, match="must be after"):
        normalize_cycle(t, t, 1.0, 0.5)


@pytest.mark.parametrize("kind", ["linear", "cubic"])
def test_resample_rotations_at_constant_rate(kind):
    t = np.linspace(0, 1, 11)
    r = Rotation.from_rotvec(np.outer(1.2 * t, [0.6, 0.0, 0.8])).as_matrix()  # constant axis, constant rate
    tn = np.array([0.05, 0.55, 0.97])
    expect = Rotation.from_rotvec(np.outer(1.2 * tn, [0.6, 0.0, 0.8])).as_matrix()
    np.testing.assert_allclose(resample_rotations(t, r, tn, kind=kind), expect, atol=1e-10)


def test_normalize_motion_keeps_physical_time_and_frames():
    from msk.motion import GroundReaction, Motion
    from msk.signal import normalize_motion

    t = np.linspace(0.0, 2.0, 81)
    rot = Rotation.from_rotvec(np.outer(0.5 * t, [0.0, 0.0, 1.0])).as_matrix()
    f = np.column_stack([t, 2 * t, 700 + 0 * t])
    m = Motion(t, ("knee_angle_r",), (0.1 + t**2)[:, None], np.column_stack([t, -t, 0.9 + 0 * t]), rot,
               (GroundReaction("calcn_r", f, 0 * f, 0 * f),))
    c = normalize_motion(m, 0.5, 1.5)
    assert c.n_frames == 201 and c.cycle_percent[0] == 0 and c.cycle_percent[-1] == 100
    np.testing.assert_allclose(c.time, np.linspace(0.5, 1.5, 201))
    np.testing.assert_allclose(c.coordinates[:, 0], 0.1 + c.time**2, rtol=1e-12)
    np.testing.assert_allclose(c.pelvis_position[:, 1], -c.time, rtol=1e-12)
    np.testing.assert_allclose(c.ground_reactions[0].force[:, 1], 2 * c.time, rtol=1e-12)
    np.testing.assert_allclose(c.pelvis_rotation, Rotation.from_rotvec(np.outer(0.5 * c.time, [0, 0, 1])).as_matrix(),
                               atol=1e-9)
