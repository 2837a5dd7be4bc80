"""Exported MJCF: it compiles on its own and its inverse dynamics equal the in-memory model's."""

from __future__ import annotations

import re

import mujoco
import numpy as np

from msk.model import build_model
from msk.model.export import DEFAULT_MODEL_PATH, export_model, export_xml, load_exported
from msk.model.implant import Implant


def _random_inverse(model, rng, n=4):
    d = mujoco.MjData(model)
    out = []
    for _ in range(n):
        d.qpos[:] = model.qpos0
        d.qpos[7:] += rng.uniform(-0.3, 0.3, model.nq - 7)
        d.qvel[:] = rng.normal(0, 1, model.nv)
        d.qacc[:] = rng.normal(0, 5, model.nv)
        d.act[:] = rng.uniform(0, 1, model.na)
        mujoco.mj_inverse(model, d)
        out.append((d.qfrc_inverse.copy(), d.actuator_length.copy()))
    return out


def test_exported_model_compiles_and_matches_in_memory(tmp_path):
    implant = Implant(neck_length_mm=4.0, cup_lateral_mm=2.0, head_size="S")
    path = export_model(tmp_path / "m.xml", implant=implant)
    exported = mujoco.MjModel.from_xml_path(str(path))
    memory = build_model(implant=implant).model
    assert (exported.nq, exported.nv, exported.nu, exported.nsite) == (memory.nq, memory.nv, memory.nu, memory.nsite)
    np.testing.assert_allclose(exported.body_mass, memory.body_mass, rtol=1e-12)
    for (fa, la), (fb, lb) in zip(_random_inverse(exported, np.random.default_rng(3)),
                                  _random_inverse(memory, np.random.default_rng(3))):
        np.testing.assert_allclose(fa, fb, rtol=1e-10, atol=1e-8)
        np.testing.assert_allclose(la, lb, rtol=1e-12, atol=1e-12)
    load_exported(path)  # the mesh folder re-pointed at the local myo-sim install


def _without_asset_dirs(xml: str) -> str:
    return re.sub(r'(meshdir|texturedir)="[^"]*"', "", xml)


def test_shipped_default_model_is_current():
    """models/hipcontact_myoleg.xml is export_xml() of the default model (regenerate: scripts/export_model.py)."""
    assert _without_asset_dirs(DEFAULT_MODEL_PATH.read_text()) == _without_asset_dirs(export_xml())
