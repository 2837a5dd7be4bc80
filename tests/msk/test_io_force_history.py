"""Force histories for ``msk liner``: JointReaction columns chosen by joint (never by position), CSV time headers
with units, every refusal naming the file and place."""

from __future__ import annotations

import numpy as np
import pytest

from msk.errors import MotionFormatError
from msk.io.force_history import joint_reaction_loads, read_force_history
from msk.io.opensim import read_opensim_table, write_opensim_table

T = np.linspace(0.0, 1.0, 11)


def _reaction_file(tmp_path):
    """A JointReaction-style output: ground_pelvis first (as OpenSim writes it), then hip_r on the femur in two
    frames and on the pelvis; the on-pelvis force is minus the on-femur one (action and reaction)."""
    f_ground = np.column_stack([1500.0 + 100 * T, -300.0 * T, 200.0 + 0 * T])  # hip_r on femur_r, in ground
    f_femur = np.column_stack([-100.0 - 10 * T, -1800.0 + 50 * T, 300.0 * T])  # the same force, femur frame
    cols = {"ground_pelvis_on_pelvis_in_ground_f" + a: 1e-12 * T for a in "xyz"}
    cols |= {"ground_pelvis_on_pelvis_in_ground_m" + a: 0 * T for a in "xyz"}
    cols |= {f"hip_r_on_femur_r_in_ground_f{a}": f_ground[:, j] for j, a in enumerate("xyz")}
    cols |= {f"hip_r_on_femur_r_in_femur_r_f{a}": f_femur[:, j] for j, a in enumerate("xyz")}
    cols |= {f"hip_r_on_femur_r_in_femur_r_p{a}": 0 * T for a in "xyz"}
    cols |= {f"hip_r_on_pelvis_in_femur_r_f{a}": -f_femur[:, j] for j, a in enumerate("xyz")}
    p = tmp_path / "jr_ReactionLoads.sto"
    write_opensim_table(p, T, list(cols), np.column_stack(list(cols.values())))
    return p, f_ground, f_femur


def test_joint_reaction_loads_lists_joints_bodies_and_frames(tmp_path):
    p, *_ = _reaction_file(tmp_path)
    assert joint_reaction_loads(read_opensim_table(p).labels) == {
        "ground_pelvis": (("pelvis", "ground"),),
        "hip_r": (("femur_r", "ground"), ("femur_r", "femur_r"), ("pelvis", "femur_r"))}
    assert joint_reaction_loads(("fx", "fy", "fz")) == {}


def test_a_joint_reaction_file_is_never_read_by_position(tmp_path):
    p, *_ = _reaction_file(tmp_path)
    with pytest.raises(MotionFormatError) as err:
        read_force_history(p)
    msg = str(err.value)
    assert msg.startswith(str(p)) and "JointReaction" in msg and "ground_pelvis (on pelvis)" in msg
    assert "hip_r (on femur_r, pelvis)" in msg


def test_joint_with_several_forces_needs_on_and_frame(tmp_path):
    p, f_ground, f_femur = _reaction_file(tmp_path)
    with pytest.raises(MotionFormatError) as err:
        read_force_history(p, joint="hip_r")
    msg = str(err.value)
    assert str(p) in msg and "on='femur_r', frame='ground'; on='femur_r', frame='femur_r'; on='pelvis'" in msg
    with pytest.raises(MotionFormatError, match="several"):
        read_force_history(p, joint="hip_r", on="femur_r")  # still two frames
    got = read_force_history(p, joint="hip_r", frame="ground")  # only the femur has a ground-frame force
    assert got.columns == tuple(f"hip_r_on_femur_r_in_ground_f{a}" for a in "xyz")
    np.testing.assert_allclose(got.force, f_ground, rtol=1e-11)  # the writer keeps 12 digits
    np.testing.assert_allclose(got.time, T, rtol=1e-11)
    on_femur = read_force_history(p, joint="hip_r", on="femur_r", frame="femur_r")
    on_pelvis = read_force_history(p, joint="hip_r", on="pelvis")
    np.testing.assert_allclose(on_femur.force, f_femur, rtol=1e-11)
    np.testing.assert_array_equal(on_pelvis.force, -on_femur.force)
    assert on_pelvis.columns == tuple(f"hip_r_on_pelvis_in_femur_r_f{a}" for a in "xyz")


def test_unknown_joint_body_or_frame_lists_what_exists(tmp_path):
    p, *_ = _reaction_file(tmp_path)
    with pytest.raises(MotionFormatError, match=r"joint 'hip_l'.*joints in the file: ground_pelvis, hip_r"):
        read_force_history(p, joint="hip_l")
    with pytest.raises(MotionFormatError, match=r"no force on='tibia_r', frame=None; available: on='femur_r'"):
        read_force_history(p, joint="hip_r", on="tibia_r")
    q = tmp_path / "plain.sto"
    write_opensim_table(q, T, ["fx", "fy", "fz"], np.ones((T.size, 3)))
    with pytest.raises(MotionFormatError, match="not a JointReaction output"):
        read_force_history(q, joint="hip_r")


def test_argument_combinations_are_explicit(tmp_path):
    p, *_ = _reaction_file(tmp_path)
    with pytest.raises(ValueError, match="not both"):
        read_force_history(p, ("a", "b", "c"), joint="hip_r")
    with pytest.raises(ValueError, match="need joint="):
        read_force_history(p, frame="ground")
    cols = tuple(f"hip_r_on_femur_r_in_ground_f{a}" for a in "xyz")
    assert read_force_history(p, cols).columns == cols  # named columns are always allowed


@pytest.mark.reference
def test_opensim_joint_reaction_output_by_joint(reference_dir):
    p = reference_dir / "subject01_walk" / "opensim_gait2392_JointReaction_ReactionLoads.sto"
    with pytest.raises(MotionFormatError, match="ground_pelvis.*hip_r"):
        read_force_history(p)  # its first three columns are ground_pelvis, about 0 N
    femur = read_force_history(p, joint="hip_r", on="femur_r")
    pelvis = read_force_history(p, joint="hip_r", on="pelvis")
    assert femur.columns == ("hip_r_on_femur_r_in_femur_r_fx", "hip_r_on_femur_r_in_femur_r_fy",
                             "hip_r_on_femur_r_in_femur_r_fz")
    np.testing.assert_allclose(pelvis.force, -femur.force, rtol=1e-12, atol=1e-9)  # action and reaction
    weight = 72.6 * 9.81  # subject01 (reference README)
    assert 2.0 < np.linalg.norm(femur.force, axis=1).max() / weight < 8.0  # a walking hip, not ~0 N
    # on the femoral head, in the femur frame (y along the shaft, up): the pelvis pushes the head down
    assert femur.force[np.argmax(np.linalg.norm(femur.force, axis=1)), 1] < 0


@pytest.mark.parametrize("time_header", ["time", "Time", "TIME", "t", "Time [s]", "time (s)", "t [s]", "t(sec)",
                                         "Time [seconds]"])
def test_csv_time_headers_with_units_in_seconds(tmp_path, time_header):
    p = tmp_path / "f.csv"
    rows = "".join(f"{float(t)!r}, 1.5, {-float(t)!r}, 3\r\n" for t in T)  # quoted header, spaces, CRLF
    p.write_text(f'"{time_header}",fx,fy,fz\r\n' + rows + "\r\n")
    got = read_force_history(p)
    assert got.columns == ("fx", "fy", "fz")
    np.testing.assert_array_equal(got.time, T)
    np.testing.assert_array_equal(got.force, np.column_stack([np.full(T.size, 1.5), -T, np.full(T.size, 3.0)]))


def test_csv_with_semicolons_and_a_byte_order_mark(tmp_path):
    p = tmp_path / "f.csv"
    p.write_bytes(("\ufefftime [s];a;b;c\n0;1;2;3\n0.1;4;5;6\n").encode("utf-8"))
    got = read_force_history(p, ("c", "b", "a"))
    np.testing.assert_array_equal(got.force, [[3, 2, 1], [6, 5, 4]])


@pytest.mark.parametrize(
    ("text", "where", "what"),
    [
        ("frame,fx,fy,fz\n0,1,2,3\n", ["line 1", "column 'frame'"], "first column must be the time"),
        ("Time [ms],fx,fy,fz\n0,1,2,3\n", ["line 1", "column 'Time [ms]'"], "time unit 'ms' is not seconds"),
        ("time,fx,fy,fz\n0,1,2,3\n0.1,1,2\n", ["line 3", "column 'fz'"], "3 values on this line but 4"),
        ("time,fx,fy,fz\n0,1,2,3\n0.1,1,2,3,4\n", ["line 3", "column 5"], "5 values on this line but 4"),
        ("time,fx,fy,fz\n0,1,2,3\n0.1,1,2,3x\n", ["line 3", "column 'fz'"], "'3x' is not a number"),
        ("time,fx,fy,fz\n0,1,2,3\n0,1,2,3\n", ["line 3", "column 'time'"], "time is duplicated"),
        ("time,fx,fy,fz\n0,1,2,3\n\n0.1,1,nan,3\n", ["line 4", "column 'fy'", "frame 1"], "not finite"),
        ("time,fx,fx,fz\n0,1,2,3\n", ["line 1"], "duplicated: ['fx']"),
        ("time,fx,fy,fz\n", ["line 1"], "no data rows"),
        ("", [], "empty"),
    ],
)
def test_bad_csv_is_refused_with_its_place(tmp_path, text, where, what):
    p = tmp_path / "bad.csv"
    p.write_text(text)
    with pytest.raises(MotionFormatError) as err:
        read_force_history(p)
    msg = str(err.value)
    assert msg.startswith(str(p)) and what in msg
    for w in where:
        assert w in msg


def test_non_finite_force_in_an_opensim_file_names_line_column_and_frame(tmp_path):
    p = tmp_path / "f.sto"
    # the OpenSim reader refuses NaN anywhere, at read time, with the line and column
    p.write_text("f\nversion=1\nendheader\ntime\tfx\tfy\tfz\n0\t1\t2\t3\n0.1\t1\tnan\t3\n")
    with pytest.raises(MotionFormatError, match=r"line 6, column 'fy'"):
        read_force_history(p)


def test_plain_files_keep_their_first_three_columns_and_the_returned_arrays_are_read_only(tmp_path):
    p = tmp_path / "f.mot"
    data = np.column_stack([T, 2 * T, 3 * T, 4 * T])
    write_opensim_table(p, T, ["a", "b", "c", "d"], data)
    got = read_force_history(p)
    assert got.columns == ("a", "b", "c")
    np.testing.assert_allclose(got.force, data[:, :3], rtol=1e-11)
    with pytest.raises(ValueError):
        got.force[0, 0] = 1.0
    with pytest.raises(MotionFormatError, match=r"column 'e'.*available"):
        read_force_history(p, ("a", "b", "e"))
    with pytest.raises(MotionFormatError, match="exactly three"):
        read_force_history(p, ("a", "b"))
    with pytest.raises(MotionFormatError, match="expected .sto, .mot or .csv"):
        (tmp_path / "f.txt").write_text("x")
        read_force_history(tmp_path / "f.txt")
    with pytest.raises(MotionFormatError, match="not found"):
        read_force_history(tmp_path / "none.csv")
