"""Force histories at an implausible scale for a hip in newtons are flagged with the likely unit; zero is refused."""

from __future__ import annotations

import numpy as np
import pytest

from msk.errors import MotionFormatError
from msk.plausibility import REFERENCE_WEIGHT_N, ForceUnitWarning, check_force_history

WEIGHT = 700.0  # [N]


def _history(peak_bw, weight=WEIGHT, n=50):
    t = np.linspace(0.0, 1.0, n)
    mag = weight * peak_bw * (0.5 + 0.5 * np.sin(np.pi * t) ** 2)
    return np.column_stack([0.2 * mag, -0.95 * mag, 0.1 * mag])


def test_a_walking_history_in_newtons_passes_silently():
    assert check_force_history(_history(3.0), source="f.csv", body_weight_n=WEIGHT) == []
    assert check_force_history(_history(3.0, REFERENCE_WEIGHT_N), source="f.csv") == []


@pytest.mark.parametrize(("factor", "unit"), [(1e-3, "kN"), (100.0 / REFERENCE_WEIGHT_N, "%BW"),
                                             (1.0 / REFERENCE_WEIGHT_N, "kN")])
def test_a_history_in_another_unit_names_it(factor, unit):
    """A walking history of the reference person written in kN or %BW, read as newtons (no body weight given); in
    multiples of BW (~1-3) it is read like kN, the first unit that makes it plausible."""
    history = _history(3.0, REFERENCE_WEIGHT_N) * factor
    with pytest.warns(ForceUnitWarning, match=unit) as record:
        notes = check_force_history(history, source="f.csv")
    assert len(notes) == 1 and len(record) == 1 and "f.csv" in notes[0]


def test_with_a_known_body_weight_the_range_is_in_body_weights():
    with pytest.warns(ForceUnitWarning, match="0.0.* body weights"):
        check_force_history(_history(3.0) * 1e-2, source="f.csv", body_weight_n=WEIGHT)
    with pytest.warns(ForceUnitWarning, match="[0-9]+ body weights"):
        check_force_history(_history(3.0) * 20.0, source="f.csv", body_weight_n=WEIGHT)


def test_an_impossible_load_is_flagged_without_a_body_weight():
    with pytest.warns(ForceUnitWarning, match="outside the plausible"):
        check_force_history(np.full((10, 3), 1e5), source="big.sto")


def test_all_zero_history_is_refused():
    with pytest.raises(MotionFormatError, match="zero.*no contact"):
        check_force_history(np.zeros((20, 3)), source="zero.csv")
