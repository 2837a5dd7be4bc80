"""Marker files: .trc round trip with missing markers, units and frames, malformed files; .c3d via ezc3d."""

from __future__ import annotations

import sys

import numpy as np
import pytest

from msk.errors import MotionFormatError
from msk.io.c3d import read_c3d_markers
from msk.io.opensim import MotionWarning
from msk.io.trc import MarkerData, read_trc, write_trc
from msk.motion import WORLD_FROM_OPENSIM

HEADER = ("PathFileType\t4\t(X/Y/Z)\tt.trc\n"
          "DataRate\tCameraRate\tNumFrames\tNumMarkers\tUnits\tOrigDataRate\tOrigDataStartFrame\tOrigNumFrames\n"
          "100\t100\t{n}\t2\t{units}\t100\t1\t{n}\n"
          "Frame#\tTime\tA\t\t\tB\t\t\n\t\tX1\tY1\tZ1\tX2\tY2\tZ2\n\n")


def _markers(n=20):
    rng = np.random.default_rng(2)
    pos = rng.normal(size=(n, 2, 3))
    pos[5, 1] = np.nan  # marker B unseen in frame 5
    return MarkerData(np.arange(n) / 100.0, ("A", "B"), pos, 100.0)


def test_trc_round_trip_keeps_gaps_units_and_frame(tmp_path):
    m = _markers()
    for units in ("mm", "m"):
        p = tmp_path / f"rt_{units}.trc"
        write_trc(p, m, units=units)
        back = read_trc(p)
        assert back.marker_names == ("A", "B") and back.rate_hz == 100.0
        np.testing.assert_allclose(back.time, m.time, rtol=1e-12)
        np.testing.assert_allclose(back.positions, m.positions, rtol=1e-9, atol=1e-12)  # NaN == NaN here
        assert np.isnan(back.marker("B")[5]).all() and not np.isnan(back.marker("A")).any()


def test_trc_converts_mm_y_up_to_world_metres(tmp_path):
    p = tmp_path / "t.trc"
    p.write_text(HEADER.format(n=1, units="mm") + "1\t0.0\t1000\t900\t-50\t\t\t\n")
    m = read_trc(p)
    np.testing.assert_allclose(m.marker("A")[0], WORLD_FROM_OPENSIM @ [1.0, 0.9, -0.05])  # up -> +z
    assert m.marker("A")[0, 2] == pytest.approx(0.9)
    assert np.isnan(m.marker("B")).all()
    raw = read_trc(p, world_from_file=np.eye(3))
    np.testing.assert_allclose(raw.marker("A")[0], [1.0, 0.9, -0.05])


@pytest.mark.parametrize(
    ("body", "what"),
    [
        ("1\t0.0\t1\t2\t3\t4\t5\n", "line 7: 7 fields on this line but 8"),
        ("1\t0.0\t1\t2\tx\t4\t5\t6\n", "line 7, column 'A.Z': 'x' is not a number"),
        ("1\t0.1\t1\t2\t3\t4\t5\t6\n2\t0.1\t1\t2\t3\t4\t5\t6\n", "line 8, column 'Time'"),
        ("", "no data rows"),
    ],
)
def test_trc_bad_rows(tmp_path, body, what):
    p = tmp_path / "bad.trc"
    n = max(1, body.count("\n"))
    p.write_text(HEADER.format(n=n, units="mm") + body)
    with pytest.raises(MotionFormatError) as err:
        read_trc(p)
    assert str(p) in str(err.value) and what in str(err.value)


def test_trc_bad_header(tmp_path):
    p = tmp_path / "bad.trc"
    p.write_text(HEADER.format(n=1, units="inch") + "1\t0\t1\t2\t3\t4\t5\t6\n")
    with pytest.raises(MotionFormatError, match="unknown Units 'inch'"):
        read_trc(p)
    p.write_text("hello\n")
    with pytest.raises(MotionFormatError, match="not a .trc file"):
        read_trc(p)
    p.write_text(HEADER.format(n=3, units="mm").replace("\t2\tmm", "\t3\tmm") + "1\t0\t1\t2\t3\t4\t5\t6\n")
    with pytest.raises(MotionFormatError, match="NumMarkers=3 but line 4 names 2 markers"):
        read_trc(p)  # OpenSim 4.6 refuses this too


def test_trc_frame_count_that_disagrees_with_the_rows_is_a_warning(tmp_path):
    p = tmp_path / "n.trc"
    p.write_text(HEADER.format(n=3, units="mm") + "1\t0\t1\t2\t3\t4\t5\t6\n2\t0.01\t7\t8\t9\t10\t11\t12\n")
    with pytest.warns(MotionWarning, match="NumFrames=3 but the file has 2 rows") as rec:
        m = read_trc(p, world_from_file=np.eye(3))
    assert len(rec) == 1
    np.testing.assert_allclose(m.positions, np.arange(1.0, 13.0).reshape(2, 2, 3) / 1000.0)  # mm -> m


@pytest.mark.reference
def test_reads_the_shared_trc(reference_dir):
    m = read_trc(reference_dir / "subject01_walk" / "subject01_walk1.trc")
    assert m.positions.shape == (151, 41, 3) and m.rate_hz == 60.0
    heel = m.marker("R.Heel")[:, 2]
    asis = m.marker("R.ASIS")[:, 2]
    assert 0.0 < heel.min() < 0.15 and 0.9 < asis.mean() < 1.2  # metres, z up
    # right markers are toward -x (MyoLeg's right side) of their left partners
    assert (m.marker("R.ASIS")[:, 0] < m.marker("L.ASIS")[:, 0]).all()


def test_c3d_without_ezc3d_says_how_to_install(monkeypatch, tmp_path):
    monkeypatch.setitem(sys.modules, "ezc3d", None)
    with pytest.raises(ImportError, match=r"pip install hipcontact\[c3d\]"):
        read_c3d_markers(tmp_path / "x.c3d")


def test_c3d_markers(tmp_path):
    ezc3d = pytest.importorskip("ezc3d")
    c = ezc3d.c3d()
    c["parameters"]["POINT"]["RATE"]["value"] = [200]
    c["parameters"]["POINT"]["LABELS"]["value"] = ("A", "B")
    pts = np.ones((4, 2, 6))
    pts[:3] = np.arange(36).reshape(3, 2, 6) * 10.0  # mm
    pts[:3, 1, 2] = np.nan
    c["data"]["points"] = pts
    p = str(tmp_path / "t.c3d")
    c.write(p)
    rot = WORLD_FROM_OPENSIM
    m = read_c3d_markers(p, world_from_lab=rot)
    assert m.marker_names == ("A", "B") and m.rate_hz == 200.0
    np.testing.assert_allclose(m.time, np.arange(6) / 200.0)
    np.testing.assert_allclose(m.marker("A"), (pts[:3, 0].T / 1000.0) @ rot.T, rtol=1e-6)
    assert np.isnan(m.marker("B")[2]).all()
    with pytest.raises(MotionFormatError, match="file not found"):
        read_c3d_markers(tmp_path / "missing.c3d")
