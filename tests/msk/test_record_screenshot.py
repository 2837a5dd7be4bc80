"""The screenshot script's --strict emptiness test on synthetic view images (no viewer needed)."""

from __future__ import annotations

import importlib.util
import io
import sys
from pathlib import Path

import numpy as np
import pytest

SCRIPT = Path(__file__).resolve().parents[2] / "scripts" / "render_replay_screenshot.py"


@pytest.fixture(scope="module")
def shot():
    spec = importlib.util.spec_from_file_location("render_replay_screenshot", SCRIPT)
    module = importlib.util.module_from_spec(spec)
    sys.modules[spec.name] = module  # its dataclasses look their module up
    try:
        spec.loader.exec_module(module)
        yield module
    finally:
        sys.modules.pop(spec.name, None)


def _png(rgb: np.ndarray) -> bytes:
    from PIL import Image

    buf = io.BytesIO()
    Image.fromarray(rgb.astype(np.uint8)).save(buf, "PNG")
    return buf.getvalue()


def test_content_fraction_ignores_a_vertical_gradient_and_counts_drawn_pixels(shot):
    h, w = 200, 100
    gradient = np.repeat(np.linspace(10, 60, h)[:, None, None], w, axis=1).repeat(3, axis=2)
    assert shot.content_fraction(_png(gradient)) == 0.0
    drawn = gradient.copy()
    drawn[100:140, 20:50] = [200, 180, 40]  # 40 x 30 px of "liner" below the title band (< half of each row)
    expected = 40 * 30 / ((h - int(0.12 * h)) * w)
    assert shot.content_fraction(_png(drawn)) == pytest.approx(expected)
    assert expected > shot.MIN_CONTENT_FRACTION
    title_only = gradient.copy()
    title_only[2:20, 5:90] = 230  # text in the title bar is not content
    assert shot.content_fraction(_png(title_only)) == 0.0
