"""Muscle parameters of the composed model: MuJoCo's length range encodes the Hill-type muscle's tendon slack
length ``lr0 - range0 L0`` and optimal fibre length ``L0 = (lr1 - lr0) / (range1 - range0)``; against the OpenSim
models' own values (Rajagopal 2016, and Lai et al. 2017's gluteus maximus in RajagopalLaiUhlrich2023)."""

from __future__ import annotations

import pickle
import xml.etree.ElementTree as ET

import numpy as np
import pytest

from msk.model import LAI2017_GLMAX_SLACK_SHIFT, build_model, default_model

GLMAX = ("glmax1", "glmax2", "glmax3")


def _tendon_and_fibre(mm, name):
    m = mm.model
    i = mm.muscle_id(name)
    lr0, lr1 = m.actuator_lengthrange[i]
    r0, r1 = m.actuator_gainprm[i][:2]
    fibre = (lr1 - lr0) / (r1 - r0)
    return lr0 - r0 * fibre, fibre


def _osim(path, names):
    out = {}
    for el in ET.parse(path).iter():
        if el.get("name") in names and el.find("tendon_slack_length") is not None:
            out[el.get("name")] = (float(el.find("tendon_slack_length").text),
                                   float(el.find("optimal_fiber_length").text))
    return out


@pytest.fixture(scope="module")
def rajagopal_glmax():
    return build_model(lai_glmax=False)


@pytest.mark.reference
@pytest.mark.parametrize("side", ["r", "l"])
def test_glmax_tendons_are_lai_2017_and_rajagopal_2016_without(reference_dir, rajagopal_glmax, side):
    folder = reference_dir / "rajagopal2016"
    names = [f"{g}_r" for g in GLMAX]
    lai = _osim(folder / "RajagopalLaiUhlrich2023.osim", names)
    raj = _osim(folder / "Rajagopal2016.osim", names)
    for g in GLMAX[:2]:  # MyoLeg's glmax3 is not parameterised as Rajagopal's (see msk.model)
        ours_lai = _tendon_and_fibre(default_model(), f"{g}_{side}")
        ours_raj = _tendon_and_fibre(rajagopal_glmax, f"{g}_{side}")
        np.testing.assert_allclose(ours_lai, lai[f"{g}_r"], atol=1e-5)  # MyoLeg stores ~6 digits
        np.testing.assert_allclose(ours_raj, raj[f"{g}_r"], atol=1e-5)


def test_myoleg_glmax3_is_not_parameterised_as_rajagopal(rajagopal_glmax):
    """Provenance of the caveat in msk.model: MyoLeg's glmax3 length range implies L0 ~0.41 m (Rajagopal 0.167 m)
    and a normalised range starting at ~1.37."""
    _tendon, fibre = _tendon_and_fibre(rajagopal_glmax, "glmax3_r")
    assert fibre > 0.4
    assert rajagopal_glmax.model.actuator_gainprm[rajagopal_glmax.muscle_id("glmax3_r")][0] > 1.3


def test_only_the_glmax_length_ranges_move_and_by_the_shift(rajagopal_glmax):
    a, b = default_model().model, rajagopal_glmax.model
    moved = {default_model().muscle_id(f"{g}_{s}"): LAI2017_GLMAX_SLACK_SHIFT[g] for g in GLMAX for s in "rl"}
    for i in range(a.nu):
        np.testing.assert_allclose(a.actuator_lengthrange[i] - b.actuator_lengthrange[i], moved.get(i, 0.0),
                                   rtol=0, atol=1e-12)
    np.testing.assert_array_equal(a.actuator_gainprm, b.actuator_gainprm)


def test_the_shift_scales_with_the_subject_and_survives_pickling():
    from msk.model.scaling import SubjectScale

    s = SubjectScale(mass_kg=90.0, height_m=1.90)
    tall, tall_raj = build_model(scale=s), build_model(scale=s, lai_glmax=False)
    k = tall.muscle_id("glmax1_r")
    shift = tall.model.actuator_lengthrange[k] - tall_raj.model.actuator_lengthrange[k]
    np.testing.assert_allclose(shift, LAI2017_GLMAX_SLACK_SHIFT["glmax1"] * s.length_ratio, rtol=1e-9)
    back = pickle.loads(pickle.dumps(tall))
    assert back.lai_glmax
    np.testing.assert_array_equal(back.model.actuator_lengthrange, tall.model.actuator_lengthrange)
