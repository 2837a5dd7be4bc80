"""OpenSim .mot/.sto tables: header dialects, round trip, every malformation named by file / line / column."""

from __future__ import annotations

import numpy as np
import pytest
from opensim_child import opensim_or_child

from msk.errors import MotionFormatError
from msk.io.opensim import MotionWarning, OpenSimTable, read_opensim_table, write_opensim_table

STORAGE = """Coordinates
version=1
nRows=3
nColumns=3
inDegrees=yes
Units are S.I. units (second, meters, Newtons, ...)
endheader
time\tknee_angle_r\tpelvis_ty
0.00\t10.0\t0.95
0.01\t11.5\t0.96
0.02\t13.0\t0.97
"""


def _write(tmp_path, text, name="t.mot"):
    p = tmp_path / name
    p.write_text(text)
    return p


def test_storage_v1_header_and_values(tmp_path):
    t = read_opensim_table(_write(tmp_path, STORAGE))
    assert t.name == "Coordinates" and t.in_degrees is True
    assert t.header["nRows"] == "3" and t.labels == ("knee_angle_r", "pelvis_ty")
    np.testing.assert_array_equal(t.time, [0.0, 0.01, 0.02])
    np.testing.assert_array_equal(t.column("knee_angle_r"), [10.0, 11.5, 13.0])
    assert t.comments == ("Units are S.I. units (second, meters, Newtons, ...)",)
    assert t.line_of_row(0) == 9 and t.line_of_row(2) == 11


def test_timeseriestable_v4_header(tmp_path):
    text = "version=1\nOpenSimVersion=4.5\nDataType=double\ninDegrees=no\nendheader\ntime\ta\tb\n0\t1\t2\n1\t3\t4\n"
    t = read_opensim_table(_write(tmp_path, text, "t.sto"))
    assert t.in_degrees is False and t.header["OpenSimVersion"] == "4.5"
    np.testing.assert_array_equal(t.data, [[1, 2], [3, 4]])


def test_simm_header_and_padded_columns(tmp_path):
    text = ("name walk.mot\ndatacolumns 3\ndatarows 2\nrange 0.000000 0.010000\nendheader\n"
            "        time\t     fx\t     fy\t\n  0.00000000\t 1.5\t -2.0\t\n  0.01000000\t 1.6\t -2.1\t\n")
    t = read_opensim_table(_write(tmp_path, text))
    assert t.name == "walk.mot" and t.in_degrees is None and t.labels == ("fx", "fy")
    np.testing.assert_array_equal(t.column("fy"), [-2.0, -2.1])


def test_round_trip_is_exact_to_the_written_precision(tmp_path):
    rng = np.random.default_rng(0)
    time = np.cumsum(rng.uniform(0.001, 0.02, 50))
    data = rng.normal(scale=100.0, size=(50, 4))
    p = tmp_path / "rt.sto"
    write_opensim_table(p, time, ["a", "b", "c_x", "d"], data, in_degrees=True, comments=["made by a test"])
    t = read_opensim_table(p)
    assert t.in_degrees is True and t.labels == ("a", "b", "c_x", "d") and t.comments == ("made by a test",)
    np.testing.assert_allclose(t.time, time, rtol=1e-11, atol=0)
    np.testing.assert_allclose(t.data, data, rtol=1e-11, atol=0)
    # writing what was read reproduces the file byte for byte (the text is the fixed point)
    p2 = tmp_path / "rt2.sto"
    write_opensim_table(p2, t.time, t.labels, t.data, name=t.name, in_degrees=True, comments=t.comments)
    assert p2.read_text() == p.read_text()


@pytest.mark.parametrize(
    ("text", "where", "what"),
    [
        ("Coordinates\nversion=1\ninDegrees=yes\ntime\ta\n0\t1\n", [], "endheader"),
        ("x\nendheader\ntime\ta\tb\n0\t1\t2\n0.1\t1\n", ["line 5", "column 'b'"], "2 values on this line but 3"),
        ("x\nendheader\ntime\ta\tb\n0\t1\t2\n0.1\t1\t2\t3\n", ["line 5", "column 4"], "4 values on this line but 3"),
        ("x\nendheader\ntime\ta\n0\t1\n0.1\tnan\n", ["line 5", "column 'a'"], "not finite"),
        ("x\nendheader\ntime\ta\n0\t1\n0.1\t1,5\n", ["line 5", "column 'a'"], "not a number"),
        ("x\nendheader\ntime\ta\n0\t1\n0\t2\n", ["line 5", "column 'time'"], "duplicated"),
        ("x\nendheader\ntime\ta\n0\t1\n0.2\t2\n0.1\t3\n", ["line 6", "column 'time'"], "decreasing"),
        ("x\nendheader\ntime\ta\n", ["line 3"], "no data rows"),
        ("x\nendheader\n", [], "no column labels"),
        ("x\nendheader\nframe\ta\n0\t1\n", ["line 3"], "first column must be 'time'"),
        ("x\nnColumns=many\nendheader\ntime\ta\n0\t1\n", [], "nColumns='many' is not an integer"),
        ("x\ninDegrees=maybe\nendheader\ntime\ta\n0\t1\n", ["line 2"], "neither yes nor no"),
        ("x\nendheader\ntime\ta\ta\n0\t1\t2\n", ["line 3"], "duplicated column labels"),
    ],
)
def test_bad_tables_raise_with_location(tmp_path, text, where, what):
    p = _write(tmp_path, text)
    with pytest.raises(MotionFormatError) as err:
        read_opensim_table(p)
    msg = str(err.value)
    assert str(p) in msg and what in msg
    for w in where:
        assert w in msg


ROWS = "".join(f"{0.01 * k:g}\t{k:g}\t{-2 * k:g}\n" for k in range(5))


@pytest.mark.parametrize(
    ("head", "said"),
    [
        ("Coordinates\nversion=1\nnRows=5\nnColumns=40\n", ["nColumns=40 but the file has 3 columns"]),
        ("version=3\nOpenSimVersion=4.5\nnColumns=40\nnRows=1350\n",
         ["nColumns=40 but the file has 3 columns", "nRows=1350 but the file has 5 data rows (file truncated?)"]),
        ("Coordinates\nversion=1\nnRows=3\nnColumns=3\n", ["nRows=3 but the file has 5 data rows"]),
        ("name x\ndatacolumns 2\ndatarows 9\n", ["datacolumns=2 but the file has 3 columns",
                                                  "datarows=9 but the file has 5 data rows"]),
    ],
)
def test_header_counts_that_disagree_with_the_rows_warn_once_and_the_rows_win(tmp_path, head, said):
    p = _write(tmp_path, head + "endheader\ntime\ta\tb\n" + ROWS)
    with pytest.warns(MotionWarning) as rec:
        t = read_opensim_table(p)
    assert len(rec) == 1
    msg = str(rec[0].message)
    assert str(p) in msg and all(s in msg for s in said)
    np.testing.assert_array_equal(t.time, 0.01 * np.arange(5))
    np.testing.assert_array_equal(t.data, np.column_stack([np.arange(5), -2 * np.arange(5)]))


def test_header_counts_that_agree_do_not_warn(tmp_path):
    read_opensim_table(_write(tmp_path, STORAGE))  # filterwarnings=error: any warning fails


@pytest.mark.reference
def test_moco_walk_coordinates_read_despite_their_header(reference_dir):
    p = reference_dir / "moco_walk" / "coordinates.sto"
    with pytest.warns(MotionWarning, match="nColumns=40 but the file has 32 columns") as rec:
        t = read_opensim_table(p)
    assert len(rec) == 1 and len(t.labels) == 31 and t.n_rows == int(t.header["nRows"])
    assert t.labels[6] == "/jointset/hip_r/hip_flexion_r/value" and t.time[0] == pytest.approx(0.45)


def test_opensim_reads_miscounted_headers_and_refuses_ragged_rows_as_we_do(tmp_path, request):
    osim = opensim_or_child(request)  # a fresh interpreter when casadi is already loaded
    if osim is None:
        return
    miscounted = _write(tmp_path, "version=3\nOpenSimVersion=4.5\nnColumns=40\nendheader\ntime\ta\tb\n" + ROWS,
                        "m.sto")
    with pytest.warns(MotionWarning):
        ours = read_opensim_table(miscounted)
    theirs = osim.TimeSeriesTable(str(miscounted))
    assert list(theirs.getColumnLabels()) == list(ours.labels) and theirs.getNumRows() == ours.n_rows
    got = np.array([[theirs.getRowAtIndex(i)[j] for j in range(2)] for i in range(ours.n_rows)])
    np.testing.assert_array_equal(got, ours.data)
    ragged = _write(tmp_path, "version=3\nOpenSimVersion=4.5\nendheader\ntime\ta\tb\n" +
                    ROWS.replace("\t2\t-4\n", "\t2\n"), "r.sto")
    with pytest.raises(MotionFormatError, match="line 7, column 'b'"):
        read_opensim_table(ragged)
    with pytest.raises(Exception, match="line 7"):
        osim.TimeSeriesTable(str(ragged))


def test_missing_file_and_missing_column(tmp_path):
    with pytest.raises(MotionFormatError, match="cannot read"):
        read_opensim_table(tmp_path / "nope.mot")
    t = read_opensim_table(_write(tmp_path, STORAGE))
    with pytest.raises(MotionFormatError, match="no column 'hip'.*knee_angle_r, pelvis_ty"):
        t.column("hip")


def test_writer_refuses_bad_data(tmp_path):
    with pytest.raises(MotionFormatError, match="NaN"):
        write_opensim_table(tmp_path / "x.mot", [0, 1], ["a"], [[0.0], [np.nan]])
    with pytest.raises(MotionFormatError, match="strictly increasing"):
        write_opensim_table(tmp_path / "x.mot", [0, 0], ["a"], [[0.0], [1.0]])
    with pytest.raises(MotionFormatError, match="white space"):
        write_opensim_table(tmp_path / "x.mot", [0, 1], ["a b"], [[0.0], [1.0]])
    assert not (tmp_path / "x.mot").exists()


def test_table_refuses_mismatched_shapes():
    with pytest.raises(MotionFormatError, match="shape mismatch"):
        OpenSimTable([0.0, 1.0], ("a",), np.zeros((2, 2)))


@pytest.mark.reference
@pytest.mark.parametrize("name", ["subject01_walk1_ik.mot", "subject01_walk1_Kinematics.sto", "subject01_walk1_grf.mot",
                                  "subject01_walk1_grf_jr_tutorial.mot", "subject01_walk1_rajagopal_generic_ik.mot",
                                  "subject01_walk1_rajagopal_scaled_ik.mot",
                                  "opensim_gait2392_JointReaction_ReactionLoads.sto"])
def test_reads_every_reference_table(reference_dir, name):
    t = read_opensim_table(reference_dir / "subject01_walk" / name)
    assert t.n_rows > 100 and (np.diff(t.time) > 0).all() and np.isfinite(t.data).all()
    n_cols = int(t.header.get("nColumns", t.header.get("datacolumns", "0")))
    assert n_cols == len(t.labels) + 1


def test_opensim_reads_our_table(tmp_path, request):
    osim = opensim_or_child(request)  # a fresh interpreter when casadi is already loaded
    if osim is None:
        return
    time = np.linspace(0.0, 1.0, 11)
    data = np.column_stack([np.sin(time), 1e3 * np.cos(time)])
    p = tmp_path / "ours.mot"
    write_opensim_table(p, time, ["knee_angle_r", "pelvis_ty"], data, in_degrees=True)
    table = osim.TimeSeriesTable(str(p))
    assert list(table.getColumnLabels()) == ["knee_angle_r", "pelvis_ty"]
    assert table.getTableMetaDataAsString("inDegrees") == "yes"
    got = np.array([[table.getRowAtIndex(i)[j] for j in range(2)] for i in range(11)])
    np.testing.assert_allclose(got, data, rtol=1e-11)
    np.testing.assert_allclose(np.array(table.getIndependentColumn()), time, rtol=1e-12)
    assert osim.Storage(str(p)).isInDegrees()
