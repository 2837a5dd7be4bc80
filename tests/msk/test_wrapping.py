"""Oracles for the restored hip wrap surfaces (msk.model.wrapping): OpenSim's geometry and path lengths, finite
differences against MuJoCo's moment arms, mirror symmetry, continuity, and the untouched muscle length ranges."""

from __future__ import annotations

import xml.etree.ElementTree as ET

import mujoco
import numpy as np
import pytest

from msk.model import load_myoleg_spec
from msk.model.wrapping import (
    HIP_WRAPS,
    _compile,
    _path_entries,
    add_hip_wrap_surfaces,
    muscle_lengths,
    muscle_lengths_and_moment_arms,
    opensim_lengths,
    opensim_moment_arms,
    side_site_name,
    wrap_geom_name,
)

CHECKED = ("glmax1", "glmax2", "glmax3", "psoas", "iliacus")


@pytest.fixture(scope="module")
def models():
    original_spec = load_myoleg_spec()
    original = _compile(original_spec)
    spec = load_myoleg_spec()
    add_hip_wrap_surfaces(spec)
    return original_spec, original, spec, _compile(spec)


def _rot(axis: int, a: float) -> np.ndarray:
    c, s = np.cos(a), np.sin(a)
    i, j = (axis + 1) % 3, (axis + 2) % 3  # right-handed: rotation in the (i, j) plane
    r = np.eye(3)
    r[i, i], r[i, j], r[j, i], r[j, j] = c, -s, s, c
    return r


def test_quat_is_opensim_body_fixed_xyz_and_left_is_the_mirror():
    m = np.diag([1.0, 1.0, -1.0])
    for w in HIP_WRAPS:
        expected = _rot(0, w.xyz_body_rotation[0]) @ _rot(1, w.xyz_body_rotation[1]) @ _rot(2, w.xyz_body_rotation[2])
        for side, want in (("r", expected), ("l", m @ expected @ m)):
            got = np.zeros(9)
            mujoco.mju_quat2Mat(got, w.quat(side))
            np.testing.assert_allclose(got.reshape(3, 3), want, atol=1e-15)
        np.testing.assert_array_equal(w.centre("l"), m @ w.centre("r"))


@pytest.mark.reference
def test_wrap_table_is_rajagopal_2016(reference_dir):
    for fname in ("Rajagopal2016.osim", "RajagopalLaiUhlrich2023.osim"):
        root = ET.parse(reference_dir / "rajagopal2016" / fname).getroot()
        pelvis = next(b for b in root.iter("Body") if b.get("name") == "pelvis")
        objects = {o.get("name"): o for o in pelvis.find("WrapObjectSet").find("objects")}
        wraps_of = {mu.get("name"): [pw.findtext("wrap_object") for pw in mu.iter("PathWrap")]
                    for mu in root.iter() if mu.tag.endswith("Muscle")}
        for w in HIP_WRAPS:
            for side, sign in (("r", 1.0), ("l", -1.0)):
                o = objects[f"{w.name}_{side}"]
                assert o.tag == "WrapCylinder"
                t = np.array(o.findtext("translation").split(), dtype=float)
                rot = np.array(o.findtext("xyz_body_rotation").split(), dtype=float)
                np.testing.assert_allclose(t, w.centre(side), atol=1e-12)
                np.testing.assert_allclose(rot, np.array(w.xyz_body_rotation) * [sign, sign, 1.0], atol=1e-12)
                assert float(o.findtext("radius")) == pytest.approx(w.radius, abs=1e-12)
                assert float(o.findtext("length")) == pytest.approx(w.length, abs=1e-12)
                assert o.findtext("quadrant").strip() == w.quadrant
                for muscle in w.muscles:
                    assert wraps_of[f"{muscle}_{side}"] == [f"{w.name}_{side}"]
            if w.side_angle_deg is not None:  # the side site lies in the quadrant's half plane
                axis = np.zeros(2)
                axis["xy".index(w.quadrant[1])] = -1.0 if w.quadrant[0] == "-" else 1.0
                a = np.radians(w.side_angle_deg)
                assert axis @ [np.cos(a), np.sin(a)] > 0.5


def test_geoms_sites_and_paths(models):
    original_spec, original, spec, model = models
    for w in HIP_WRAPS:
        for side in ("r", "l"):
            g = model.geom(wrap_geom_name(w, side))
            assert model.geom_type[g.id] == mujoco.mjtGeom.mjGEOM_CYLINDER
            assert model.body(model.geom_bodyid[g.id]).name == "pelvis"
            assert model.geom_contype[g.id] == 0 and model.geom_conaffinity[g.id] == 0
            np.testing.assert_allclose(model.geom_size[g.id, :2], [w.radius, w.length / 2], atol=1e-15)
            np.testing.assert_allclose(model.geom_pos[g.id], w.centre(side), atol=1e-15)
            np.testing.assert_allclose(model.geom_quat[g.id], w.quat(side), atol=1e-12)
            for muscle in w.muscles:
                before = _path_entries(original_spec.tendon(f"{muscle}_{side}_tendon"))
                after = _path_entries(spec.tendon(f"{muscle}_{side}_tendon"))
                if w.replaces is not None:  # MyoLeg's own surface for this muscle is taken out
                    assert f"{w.replaces}_{side}" in [e[1] for e in before]
                    before = [e for e in before if e[1] != f"{w.replaces}_{side}"]
                k = [e[1] for e in before].index(f"{muscle}{w.after_site}_{side}") + 1
                side_name = side_site_name(w, side) if w.side_angle_deg is not None else ""
                inserted = (mujoco.mjtWrap.mjWRAP_CYLINDER, g.name, side_name, 0.0, 0.0)
                assert after == before[:k] + [inserted] + before[k:]
                if side_name:
                    np.testing.assert_allclose(model.site_pos[model.site(side_name).id], w.side_site_pos(side),
                                               atol=1e-15)
    # massless geoms: the bodies' inertia is unchanged
    np.testing.assert_array_equal(model.body_mass, original.body_mass)
    np.testing.assert_array_equal(model.body_inertia, original.body_inertia)
    np.testing.assert_array_equal(model.body_ipos, original.body_ipos)


def test_length_ranges_and_tendon_properties_are_the_original(models):
    _, original, spec, model = models
    assert spec.compiler.LRopt.mode == mujoco.mjtLRMode.mjLRMODE_NONE
    assert model.nu == original.nu and model.ntendon == original.ntendon
    for i in range(original.nu):
        name = original.actuator(i).name
        j = model.actuator(name).id
        np.testing.assert_array_equal(model.actuator_lengthrange[j], original.actuator_lengthrange[i])
        np.testing.assert_array_equal(model.actuator_gainprm[j], original.actuator_gainprm[i])
        t0, t1 = original.actuator_trnid[i, 0], model.actuator_trnid[j, 0]
        assert model.tendon(t1).name == original.tendon(t0).name
        for field in ("tendon_lengthspring", "tendon_stiffness", "tendon_damping", "tendon_width", "tendon_rgba",
                      "tendon_range", "tendon_limited", "tendon_frictionloss", "tendon_armature"):
            np.testing.assert_array_equal(getattr(model, field)[t1], getattr(original, field)[t0], err_msg=field)
    np.testing.assert_array_equal(_compile(spec).actuator_lengthrange, model.actuator_lengthrange)  # recompiles too


def test_moment_arms_finite_differences_equal_mujoco(models):
    # central differences with h = 1e-6 rad: truncation ~h^2 L''' < 1e-12 m, rounding ~eps L / h ~ 1e-10 m
    for m in models[1::2]:
        for side in ("r", "l"):
            _, fd, mj = muscle_lengths_and_moment_arms(m, [f"{n}_{side}" for n in CHECKED], f"hip_flexion_{side}",
                                                       np.radians([0.0, 30.0, 60.0, 90.0]))
            np.testing.assert_allclose(fd, mj, rtol=0, atol=1e-8)


def test_paths_continuous_and_symmetric_in_flexion(models):
    model = models[3]
    q = np.radians(np.arange(0.0, 111.0, 1.0))
    out = {}
    for side in ("r", "l"):
        names = [f"{n}_{side}" for n in CHECKED]
        length, _, ma = muscle_lengths_and_moment_arms(model, names, f"hip_flexion_{side}", q)
        # a length step between 1-deg samples is the integral of the moment arm (trapezoid error ~1e-6 m); a jump of
        # the path (wrap switching side or on/off) would show up as a much larger residual
        residual = np.diff(length, axis=0) + 0.5 * (ma[1:] + ma[:-1]) * np.diff(q)[:, None]
        assert np.abs(residual).max() < 1e-5
        # moment arms continuous: second differences stay below 0.5 mm (largest 0.25 mm, the kink where glmax1's wrap
        # engages; MyoLeg's own glmax3 wrap 0.23 mm); a wrap switching side moves the moment arm by centimetres
        assert np.abs(np.diff(ma, 2, axis=0)).max() < 5e-4
        out[side] = length, ma
    np.testing.assert_allclose(out["l"][0], out["r"][0], rtol=0, atol=1e-9)
    np.testing.assert_allclose(out["l"][1], out["r"][1], rtol=0, atol=1e-9)


def test_glmax_wraps_inactive_upright(models):
    _, original, _, model = models
    names = [f"{n}_{s}" for n in ("glmax1", "glmax2") for s in ("r", "l")]
    for joint in ("hip_flexion_r", "hip_adduction_r", "hip_rotation_r", "hip_flexion_l"):
        a = muscle_lengths_and_moment_arms(original, names, joint, [0.0])
        b = muscle_lengths_and_moment_arms(model, names, joint, [0.0])
        for x, y in zip(a, b):
            np.testing.assert_allclose(y, x, rtol=0, atol=1e-12)


def test_bad_arguments_are_refused():
    with pytest.raises(ValueError, match="side"):
        add_hip_wrap_surfaces(mujoco.MjSpec(), sides=("x",))
    with pytest.raises(ValueError, match="glmax3"):
        add_hip_wrap_surfaces(mujoco.MjSpec(), muscles=("glmax3",))


def test_adding_twice_is_refused(models):
    with pytest.raises(ValueError, match="twice"):
        add_hip_wrap_surfaces(models[2])


def test_muscle_selection_changes_only_those_paths(models):
    _, original, _, _ = models
    spec = load_myoleg_spec()
    add_hip_wrap_surfaces(spec, sides=("r",), muscles=("glmax1",))
    model = _compile(spec)
    names = [original.actuator(i).name for i in range(original.nu)]
    q = {"hip_flexion_r": np.radians([0.0, 90.0]), "hip_flexion_l": np.radians([0.0, 90.0])}
    a, b = muscle_lengths(original, names, q), muscle_lengths(model, names, q)
    changed = [n for k, n in enumerate(names) if np.abs(a[:, k] - b[:, k]).max() > 0]
    assert changed == ["glmax1_r"]
    np.testing.assert_array_equal(model.actuator_lengthrange, original.actuator_lengthrange)


@pytest.mark.reference
def test_paths_match_opensim(models, reference_dir):
    """Same geometry, two implementations: path lengths agree, and our moment arm equals -dL/dq of OpenSim's lengths.

    (OpenSim's own computeMomentArm differs from its -dL/dq by up to 1 mm at 110 deg for glmax1, so the moment
    arm oracle is OpenSim's length derivative, central difference over +-0.1 deg.)
    """
    _, original, _, model = models
    deg = np.arange(0.0, 111.0, 10.0)
    h = 0.1
    samples = np.concatenate([deg - h, deg, deg + h])
    names = [f"{n}_r" for n in CHECKED]
    try:
        os_ = opensim_moment_arms(reference_dir / "rajagopal2016" / "Rajagopal2016.osim", names, "hip_flexion_r",
                                  samples)
    except ImportError as e:
        pytest.skip(str(e))
    n = deg.size
    length, _, ma = muscle_lengths_and_moment_arms(model, names, "hip_flexion_r", np.radians(deg))
    for i, name in enumerate(names):
        lo = os_["length"][name]
        np.testing.assert_allclose(length[:, i], lo[n:2 * n], rtol=0, atol=5e-5, err_msg=name)
        ma_os = -(lo[2 * n:] - lo[:n]) / np.radians(2 * h)
        np.testing.assert_allclose(ma[:, i], ma_os, rtol=0, atol=2e-4, err_msg=name)
    # the brief's headline number: glmax1 at 90 deg flexion (unwrapped MyoLeg about -9 mm)
    k90 = int(np.argmin(np.abs(deg - 90.0)))
    assert abs(ma[k90, 0] - os_["moment_arm"]["glmax1_r"][n + k90]) < 0.05 * abs(os_["moment_arm"]["glmax1_r"][n + k90])
    _, _, ma0 = muscle_lengths_and_moment_arms(original, ["glmax1_r"], "hip_flexion_r", np.radians([90.0]))
    assert abs(ma0[0, 0]) < 0.5 * abs(ma[k90, 0])


@pytest.mark.reference
def test_path_lengths_match_opensim_off_the_sagittal_plane(models, reference_dir):
    """Flexion -30..120 by 1 deg x adduction -20..20 x rotation -30..30 by 10 deg (5285 postures): the wrapped
    paths stay within 1 mm of OpenSim's everywhere (largest 0.43 mm, glmax1). The failure modes this guards
    against are far larger: MuJoCo going the long way round (+90..140 mm, a side site on -x for glmax1 or on -y for
    psoas), missed forced wraps (up to 37 mm, glmax1 without a side site), MyoLeg's iliacus sphere (5 mm)."""
    _, _, _, model = models
    names = [f"{n}_r" for n in CHECKED]
    poses = [{"hip_flexion_r": f, "hip_adduction_r": a, "hip_rotation_r": r}
             for a in np.arange(-20.0, 21.0, 10.0) for r in np.arange(-30.0, 31.0, 10.0)
             for f in np.arange(-30.0, 121.0, 1.0)]
    try:
        lo, _ = opensim_lengths(reference_dir / "rajagopal2016" / "Rajagopal2016.osim", names, poses)
    except ImportError as e:
        pytest.skip(str(e))
    lengths = muscle_lengths(model, names, {k: np.radians([p[k] for p in poses]) for k in poses[0]})
    err = np.abs(lengths - lo).max(axis=0)
    assert err.max() < 1e-3, dict(zip(names, err))
