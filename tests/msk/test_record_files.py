"""Tables (.csv / .sto round trips), summary.json, PNG plots and colour scales; atomic writes on failure."""

from __future__ import annotations

import json
import math

import numpy as np
import pytest

from msk.record.colormap import PressureScale, activation_colors, nice_ceiling, pack_rgba
from msk.record.plots import plot_contact, plot_hip_force
from msk.record.tables import read_csv, read_sto, to_json_value, write_csv, write_sto, write_summary_json


@pytest.fixture
def table():
    rng = np.random.default_rng(7)
    time = np.linspace(0.0, 1.1, 23)
    values = rng.normal(size=(23, 4)) * np.array([1e-9, 1.0, 3e5, 1e12])  # awkward magnitudes on purpose
    values[5, 1] = np.nan
    return time, ("hip_x_bw", "peak_pressure_mpa", "force_N", "tiny"), values


def test_sto_round_trip_bit_exact_and_header(tmp_path, table):
    time, names, values = table
    path = write_sto(tmp_path / "t.sto", time, names, values, name="hip_loads")
    lines = path.read_text().splitlines()
    assert lines[:6] == ["hip_loads", "version=1", "nRows=23", "nColumns=5", "inDegrees=no", "endheader"]
    assert lines[6].split("\t") == ["time", *names]
    back = read_sto(path)
    np.testing.assert_array_equal(back.time, time)
    np.testing.assert_array_equal(back.values, values)  # NaN positions equal too
    assert back.names == names and back.header["inDegrees"] == "no"


def test_sto_opens_with_the_project_opensim_reader(tmp_path, table):
    """Two readers must agree: the msk.io OpenSim table reader parses what tables.write_sto writes."""
    from msk.io import opensim  # the project's own reader: always present, never a reason to skip
    time, names, values = table
    values = np.nan_to_num(values)  # that reader refuses NaN (motion input must be complete)
    t = opensim.read_opensim_table(write_sto(tmp_path / "t.sto", time, names, values))
    np.testing.assert_array_equal(t.time, time)
    assert tuple(t.labels) == names
    np.testing.assert_array_equal(t.data, values)
    assert t.in_degrees is False


def test_csv_round_trip(tmp_path, table):
    time, names, values = table
    path = write_csv(tmp_path / "t.csv", time, names, values)
    assert path.read_text().splitlines()[0] == "time," + ",".join(names)
    back = read_csv(path)
    np.testing.assert_array_equal(back.time, time)
    np.testing.assert_array_equal(back.values, values)
    assert back.names == names


def test_tables_refuse_bad_input(tmp_path):
    with pytest.raises(ValueError, match="expected shape"):
        write_csv(tmp_path / "a.csv", [0.0, 1.0], ["a", "b"], np.zeros((2, 3)))
    with pytest.raises(ValueError, match="column name"):
        write_sto(tmp_path / "a.sto", [0.0], ["bad\tname"], [[1.0]])
    with pytest.raises(ValueError, match="'time'"):
        write_sto(tmp_path / "a.sto", [0.0], ["time"], [[1.0]])
    assert list(tmp_path.iterdir()) == []


def test_summary_json_sorted_plain_numbers_and_nan_refused(tmp_path):
    summary = {"peak": np.float64(3.25), "n": np.int64(201), "series": np.array([1.0, 2.5]), "a_flag": np.bool_(True),
               "nested": {"z": 1, "b": None}, "name": "gait"}
    path = write_summary_json(tmp_path / "summary.json", summary)
    text = path.read_text()
    assert json.loads(text) == {"a_flag": True, "n": 201, "name": "gait", "nested": {"b": None, "z": 1},
                                "peak": 3.25, "series": [1.0, 2.5]}
    assert list(json.loads(text)) == sorted(summary)  # keys written sorted
    with pytest.raises(ValueError, match=r"summary \$\.nested\.x: nan"):
        write_summary_json(tmp_path / "bad.json", {"nested": {"x": float("nan")}})
    with pytest.raises(ValueError, match="inf"):
        to_json_value([1.0, math.inf])
    assert not (tmp_path / "bad.json").exists()


def test_plots_are_pngs(tmp_path):
    import matplotlib.image

    c = np.linspace(0.0, 100.0, 51)
    force = np.stack([30 * np.sin(c / 16), -20 + 0 * c, -250 - 80 * np.sin(c / 16)], axis=1)
    hip = plot_hip_force(tmp_path / "hip.png", c, force, frame_label="femur")
    contact = plot_contact(tmp_path / "contact.png", c, 10 + np.sin(c / 10), 4 + np.sin(c / 10), 30 + 0 * c)
    for path in (hip, contact):
        assert path.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
        img = matplotlib.image.imread(path)
        assert img.shape[0] > 200 and img.shape[1] > 400
    with pytest.raises(ValueError, match="hip_force_bw"):
        plot_hip_force(tmp_path / "x.png", c, force[:, :2])


def test_plot_failure_mid_write_leaves_no_file(tmp_path, monkeypatch):
    from matplotlib.figure import Figure

    def broken_savefig(self, fname, **kwargs):
        with open(fname, "wb") as fh:
            fh.write(b"\x89PNG half")
        raise OSError("disk full")

    monkeypatch.setattr(Figure, "savefig", broken_savefig)
    with pytest.raises(OSError, match="disk full"):
        plot_contact(tmp_path / "contact.png", [0.0, 1.0], [1.0, 2.0], [0.5, 1.0], [10.0, 20.0])
    assert list(tmp_path.iterdir()) == []


def test_nice_ceiling():
    assert [nice_ceiling(x) for x in (0.7, 1.0, 1.2, 2.2, 3.0, 7.5, 10.0, 23.0, 0.031)] == \
        [1.0, 1.0, 2.0, 2.5, 5.0, 10.0, 10.0, 25.0, 0.05]
    assert nice_ceiling(0.0) == 1.0 and nice_ceiling(float("nan")) == 1.0


def test_pressure_scale_levels_and_colours():
    scale = PressureScale(10.0)
    # 255 levels over 10 MPa: level = floor(p / 10 MPa * 255 + 0.5), clipped (127.5 rounds up)
    np.testing.assert_array_equal(scale.level(np.array([0.0, 5e6, 10e6, 30e6, -1.0])), [0, 128, 255, 255, 0])
    c = scale.colors(np.array([[0.0, 1e6], [10e6, 30e6]]))
    assert c.shape == (2, 2) and c.dtype == np.uint32
    assert c[1, 0] == c[1, 1]  # saturation above the top
    assert PressureScale.covering(np.array([0.0, 13e6])).max_mpa == 20.0
    with pytest.raises(ValueError, match="max_mpa"):
        PressureScale(0.0)


def test_pack_rgba_and_activation_colours():
    assert pack_rgba([0x12, 0x34, 0x56, 0x78]) == 0x12345678
    c = activation_colors(np.array([0.0, 0.5, 1.0]))
    red, blue = (c >> 24) & 0xFF, (c >> 8) & 0xFF
    assert np.all(np.diff(red.astype(int)) > 0) and np.all(np.diff(blue.astype(int)) < 0)


def test_peak_index_leaves_out_excluded_and_nan_frames():
    from msk.record.plots import peak_index

    y = np.array([108.0, 50.0, np.nan, 90.1, 70.0])
    assert peak_index(y) == 0
    assert peak_index(y, np.array([True, False, False, False, False])) == 3  # sit-to-stand: frame 0 not solved
    assert peak_index(y, np.array([True, False, False, True, False])) == 4
    assert peak_index(y, np.ones(5, dtype=bool)) == -1
    assert peak_index(np.full(3, np.nan)) == -1
    with pytest.raises(ValueError, match="bool array of shape"):
        peak_index(y, np.zeros(4, dtype=bool))


def _capture_figures(monkeypatch):
    from msk.record import plots

    figures = []

    def save(fig, path, dpi):  # draw instead of writing, and keep the figure
        from matplotlib.backends.backend_agg import FigureCanvasAgg

        FigureCanvasAgg(fig).draw()
        figures.append(fig)
        return path

    monkeypatch.setattr(plots, "_save", save)
    return figures


def _inside(inner, outer, tol=1.0) -> bool:
    return (inner.x0 >= outer.x0 - tol and inner.y0 >= outer.y0 - tol and inner.x1 <= outer.x1 + tol
            and inner.y1 <= outer.y1 + tol)


def test_plots_mark_the_summary_peak_shade_excluded_frames_and_fit(tmp_path, monkeypatch):
    figures = _capture_figures(monkeypatch)
    c = np.linspace(0.0, 100.0, 51)
    peak = 10 + 5 * np.sin(np.pi * c / 100)
    peak[0] = 108.0  # a frame without equilibrium: not the peak
    peak[31] = np.nan
    excluded = np.zeros(51, dtype=bool)
    excluded[[0, 30, 31, 32]] = True
    plot_contact(tmp_path / "liner.png", c, peak, peak / 2, 20 + 0 * c, excluded=excluded)
    force = np.stack([40 + 0 * c, -30 + 0 * c, -250 - 150 * np.sin(np.pi * c / 100)], axis=1)
    force[0] = [0.0, 0.0, -900.0]
    long_title = "Hip contact force, sit-to-stand from a measured trial with a rather long file name, r"
    plot_hip_force(tmp_path / "hip.png", c, force, frame_label="Bergmann/OrthoLoad", title=long_title,
                   excluded=excluded)
    liner, hip = figures
    texts = [t.get_text() for t in liner.axes[0].texts]
    assert texts == [f"peak {15.0:.3g} MPa at 50.0 %"]
    assert [t.get_text() for t in hip.axes[0].texts] == [f"peak {np.linalg.norm([40, 30, 400]):.3g} %BW at 50.0 %"]
    spans = sorted((p.get_x(), p.get_x() + p.get_width()) for p in liner.axes[0].patches)
    assert spans[0][0] <= 0.0 < spans[0][1] <= 1.0 + 1e-9  # frame 0 only
    assert spans[1] == pytest.approx((59.0, 65.0))  # frames 30..32 (2 % apart), half-way to the neighbours
    for fig in figures:
        assert fig.axes[0].get_legend() is None and len(fig.legends) == 1  # below the axes, not over the curves
        renderer = fig.canvas.get_renderer()
        legend_box = fig.legends[0].get_window_extent(renderer)
        assert not legend_box.overlaps(fig.axes[0].get_window_extent(renderer))
        for artist in (fig.legends[0], fig.axes[0].title):
            assert _inside(artist.get_window_extent(renderer), fig.bbox), artist
        assert "excluded frames (no equilibrium)" in [t.get_text() for t in fig.legends[0].get_texts()]
    labels = [t.get_text() for t in hip.legends[0].get_texts()]
    assert labels[:3] == ["Fx lateral", "Fy anterior", "Fz superior"]
