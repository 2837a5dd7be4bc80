"""Inputs OpenSim accepts are accepted (and what was decided is said); inputs OpenSim refuses are refused with the
file, the ExternalForce and the columns. Measured trials load as OpenSim's own examples ship them."""

from __future__ import annotations

import numpy as np
import pytest
from opensim_child import opensim_or_child

from msk.errors import MotionFormatError
from msk.io.convert import MYOLEG_COORDINATES, MotionWarning, load_opensim_motion, motion_from_opensim
from msk.io.opensim import OpenSimTable, read_opensim_table, write_opensim_table
from msk.motion import WORLD_FROM_OPENSIM

NOFILTER = dict(filter_kinematics_hz=None, filter_grf_hz=None)
PELVIS = ("pelvis_tilt", "pelvis_list", "pelvis_rotation", "pelvis_tx", "pelvis_ty", "pelvis_tz")


def _kinematics(tmp_path):
    t = np.arange(101) / 100.0
    names = [*PELVIS, *MYOLEG_COORDINATES]
    data = np.zeros((t.size, len(names)))
    data[:, names.index("pelvis_ty")] = 0.95
    data[:, names.index("knee_angle_r")] = 10.0 + 20.0 * t
    p = tmp_path / "kin.mot"
    write_opensim_table(p, t, names, data, in_degrees=True)
    return p


def _grand_challenge(tmp_path, extra=(), drop=(), ground=True):
    """A Grand-Challenge-style GRF file: plates 1 and 2 on the feet, plate 3 under nobody, identifiers are
    prefixes (``1_ground_torque`` for ``1_ground_torque_x``); every column a distinct linear ramp."""
    t = np.arange(201) / 200.0
    labels = []
    for plate in "123":
        labels += [f"{plate}_ground_force_v{a}" for a in "xyz"] + [f"{plate}_ground_force_p{a}" for a in "xyz"]
        labels += [f"{plate}_ground_torque_{a}" for a in "xyz"]
    labels = [s for s in labels if s not in drop] + list(extra)
    data = np.column_stack([1.0 + j + (j - 10.0) * t for j in range(len(labels))])
    grf = tmp_path / "gc_grf.mot"
    write_opensim_table(grf, t, labels, data)
    plates = [("right", "calcn_r", "1"), ("left", "calcn_l", "2")] + ([("plate3", "ground", "3")] if ground else [])
    blocks = "".join(
        f"""<ExternalForce name="{name}"><applied_to_body>{body}</applied_to_body>
        <force_expressed_in_body>ground</force_expressed_in_body><point_expressed_in_body>ground</point_expressed_in_body>
        <force_identifier>{n}_ground_force_v</force_identifier><point_identifier>{n}_ground_force_p</point_identifier>
        <torque_identifier>{n}_ground_torque</torque_identifier></ExternalForce>""" for name, body, n in plates)
    xml = tmp_path / "gc_grf.xml"
    xml.write_text(f'<?xml version="1.0"?><OpenSimDocument Version="30000"><ExternalLoads name="gc"><objects>{blocks}'
                   f"</objects><datafile>gc_grf.mot</datafile></ExternalLoads></OpenSimDocument>")
    return grf, xml, t, dict(zip(labels, data.T))


def test_grand_challenge_prefix_identifiers_load_and_the_ground_plate_is_skipped(tmp_path):
    kin = _kinematics(tmp_path)
    grf, xml, t, cols = _grand_challenge(tmp_path)
    with pytest.warns(MotionWarning) as rec:
        m = load_opensim_motion(kin, grf, xml, **NOFILTER)
    ground = [str(r.message) for r in rec if "'ground'" in str(r.message)]
    assert len(ground) == 1 and "'plate3'" in ground[0] and "skipped" in ground[0] and str(xml) in ground[0]
    assert [g.body for g in m.ground_reactions] == ["calcn_r", "calcn_l"]
    for body, n in (("calcn_r", "1"), ("calcn_l", "2")):
        g = m.ground_reaction(body)
        for got, ident in ((g.force, f"{n}_ground_force_v"), (g.point, f"{n}_ground_force_p"),
                           (g.torque, f"{n}_ground_torque_")):
            raw = np.column_stack([np.interp(m.time, t, cols[ident + a]) for a in "xyz"])  # ramps: exact
            np.testing.assert_allclose(got, raw @ WORLD_FROM_OPENSIM.T, rtol=1e-12)


@pytest.mark.reference
def test_grand_challenge_loads_agree_with_opensims_external_forces(reference_dir, tmp_path, request):
    osim = opensim_or_child(request)  # a fresh interpreter when casadi is already loaded
    if osim is None:
        return
    osim.Logger.setLevelString("error")
    kin = _kinematics(tmp_path)
    grf, xml, t, _ = _grand_challenge(tmp_path)
    with pytest.warns(MotionWarning, match="'plate3'"):
        m = load_opensim_motion(kin, grf, xml, **NOFILTER)
    model = osim.Model(str(reference_dir / "rajagopal2016" / "Rajagopal2016.osim"))
    loads = osim.ExternalLoads(str(xml), True)  # the very files, prefix identifiers and the ground plate included
    storage = osim.Storage(str(grf))
    forces = []
    for i in range(loads.getSize()):
        f = loads.get(i).clone()
        f.setDataSource(storage)
        model.addForce(f)
        forces.append(f)
    model.initSystem()  # connects every ExternalForce: OpenSim finds exactly three columns per identifier
    assert [f.getAppliedToBodyName() for f in forces] == ["calcn_r", "calcn_l", "ground"]
    for f in forces[:2]:
        g = m.ground_reaction(f.getAppliedToBodyName())
        for k in (0, 37, 100):
            for get, ours in ((f.getForceAtTime, g.force), (f.getPointAtTime, g.point), (f.getTorqueAtTime, g.torque)):
                v = get(float(m.time[k]))
                np.testing.assert_allclose(WORLD_FROM_OPENSIM @ [v[0], v[1], v[2]], ours[k], rtol=1e-9, atol=1e-9)


@pytest.mark.parametrize(
    ("extra", "drop", "ident", "matches"),
    [
        ((), ("1_ground_torque_z",), "1_ground_torque", ["1_ground_torque_x", "1_ground_torque_y"]),
        (("1_ground_torque_total",), (), "1_ground_torque",
         ["1_ground_torque_x", "1_ground_torque_y", "1_ground_torque_z", "1_ground_torque_total"]),
        (("1_ground_force_v_norm",), (), "1_ground_force_v",
         ["1_ground_force_vx", "1_ground_force_vy", "1_ground_force_vz", "1_ground_force_v_norm"]),
    ],
)
def test_an_identifier_matching_other_than_three_columns_is_refused(tmp_path, extra, drop, ident, matches):
    kin = _kinematics(tmp_path)
    grf, xml, *_ = _grand_challenge(tmp_path, extra=extra, drop=drop, ground=False)
    with pytest.raises(MotionFormatError) as err:
        load_opensim_motion(kin, grf, xml, **NOFILTER)
    msg = str(err.value)
    assert msg.startswith(str(xml)) and str(grf) in msg and "ExternalForce 'right'" in msg
    assert f"identifier {ident!r}" in msg and f"{matches}" in msg and "exactly three" in msg


@pytest.mark.reference
def test_opensim_refuses_the_identifier_we_refuse(reference_dir, tmp_path, request):
    osim = opensim_or_child(request)  # a fresh interpreter when casadi is already loaded
    if osim is None:
        return
    osim.Logger.setLevelString("off")
    grf, xml, *_ = _grand_challenge(tmp_path, extra=("1_ground_torque_total",), ground=False)
    with pytest.raises(MotionFormatError, match="'1_ground_torque' must match exactly three"):
        load_opensim_motion(_kinematics(tmp_path), grf, xml, **NOFILTER)
    model = osim.Model(str(reference_dir / "rajagopal2016" / "Rajagopal2016.osim"))
    loads = osim.ExternalLoads(str(xml), True)
    storage = osim.Storage(str(grf))
    for i in range(loads.getSize()):
        f = loads.get(i).clone()
        f.setDataSource(storage)
        model.addForce(f)
    with pytest.raises(Exception, match="3 unique torque components could not be identified"):
        model.initSystem()


def test_a_ground_force_is_still_checked_like_opensim_does(tmp_path):
    kin = _kinematics(tmp_path)
    grf, xml, *_ = _grand_challenge(tmp_path, drop=("3_ground_force_pz",))
    with pytest.raises(MotionFormatError, match=r"ExternalForce 'plate3': point_identifier '3_ground_force_p'"):
        load_opensim_motion(kin, grf, xml, **NOFILTER)


def test_components_are_taken_in_file_order_and_an_odd_order_is_said(tmp_path):
    kin = _kinematics(tmp_path)
    t = np.arange(201) / 200.0
    labels = ["f_vz", "f_vy", "f_vx", "p_x", "p_y", "p_z"]  # OpenSim takes x, y, z in file order, whatever the names
    data = np.column_stack([np.full(t.size, v) for v in (1.0, 2.0, 3.0, 0.1, 0.0, 0.2)])
    write_opensim_table(tmp_path / "g.mot", t, labels, data)
    xml = tmp_path / "g.xml"
    xml.write_text("<ExternalLoads><objects><ExternalForce name='r'><applied_to_body>calcn_r</applied_to_body>"
                   "<force_identifier>f_v</force_identifier><point_identifier>p_</point_identifier>"
                   "</ExternalForce></objects></ExternalLoads>")
    with pytest.warns(MotionWarning, match=r"\['f_vz', 'f_vy', 'f_vx'\].*taken as x, y, z in that \(file\) order"):
        m = load_opensim_motion(kin, tmp_path / "g.mot", xml, **NOFILTER)
    np.testing.assert_allclose(m.ground_reaction("calcn_r").force, np.tile([1.0, 2.0, 3.0] @ WORLD_FROM_OPENSIM.T,
                                                                            (m.n_frames, 1)))


def test_state_paths_other_than_coordinates_are_ignored_with_a_note():
    time = np.linspace(0, 0.1, 11)
    labels = ("/jointset/hip_r/hip_flexion_r/value", "/jointset/hip_r/hip_flexion_r/speed",
              "/jointset/hip_l/hip_flexion_l/speed", "/forceset/soleus_r/activation",
              "/forceset/soleus_r/normalized_tendon_force", "/jointset/ground_pelvis/pelvis_ty/value")
    data = np.column_stack([np.full(11, v) for v in (0.3, 9.0, 9.0, 0.2, 0.1, 0.93)])
    with pytest.warns(MotionWarning) as rec:
        m = motion_from_opensim(OpenSimTable(time, labels, data, False, path="states.sto"), **NOFILTER)
    note = str(rec[0].message)
    assert note.startswith("states.sto") and "ignored 2 coordinate speed column(s)" in note
    assert "ignored 2 state column(s) that are not coordinate values: /forceset/soleus_r/activation" in note
    assert sum("speed column" in str(r.message) for r in rec) == 1
    assert m.coordinate_names == ("hip_flexion_r",)
    np.testing.assert_allclose(m.coordinate("hip_flexion_r"), 0.3)
    np.testing.assert_allclose(m.pelvis_position[:, 2], 0.93)


@pytest.mark.reference
def test_moco_walk_loads_as_opensim_ships_it(reference_dir):
    d = reference_dir / "moco_walk"
    with pytest.warns(MotionWarning) as rec:
        m = load_opensim_motion(d / "coordinates.sto", None, d / "grf_walk.xml", **NOFILTER)
    notes = " | ".join(str(r.message) for r in rec)
    assert "nColumns=40 but the file has 32 columns" in notes
    dropped, _, absent = notes.partition("the file lacks")
    assert "knee_angle_r_beta" in dropped and "mtp_angle_r" in absent  # beta (degrees in this file) is not used
    with pytest.warns(MotionWarning):
        table = read_opensim_table(d / "coordinates.sto")
    np.testing.assert_array_equal(m.time, table.time)  # the GRF (0-2.389 s) covers the kinematics
    for c, label in (("hip_flexion_r", "/jointset/hip_r/hip_flexion_r/value"),  # radians, as the file says
                     ("hip_adduction_l", "/jointset/hip_l/hip_adduction_l/value"),
                     ("knee_angle_r", "/jointset/walker_knee_r/knee_angle_r/value"),
                     ("ankle_angle_l", "/jointset/ankle_l/ankle_angle_l/value")):
        np.testing.assert_array_equal(m.coordinate(c), table.column(label))
    np.testing.assert_allclose(m.pelvis_position @ WORLD_FROM_OPENSIM,
                               np.column_stack([table.column(f"/jointset/ground_pelvis/pelvis_t{a}/value")
                                                for a in "xyz"]), atol=1e-15)
    grf = read_opensim_table(d / "grf_walk.mot")
    for body, s in (("calcn_r", "r"), ("calcn_l", "l")):
        g = m.ground_reaction(body)
        for got, ident in ((g.force, f"ground_force_{s}_v"), (g.torque, f"ground_torque_{s}_")):
            raw = np.column_stack([np.interp(m.time, grf.time, grf.column(ident + a)) for a in "xyz"])
            np.testing.assert_allclose(got, raw @ WORLD_FROM_OPENSIM.T, rtol=1e-12, atol=1e-9)
    # OpenSim y is up: world z carries the weight; one full left stance lies inside the trial
    assert m.ground_reaction("calcn_l").force[:, 2].max() > 700.0


@pytest.mark.reference
@pytest.mark.parametrize(("grf", "xml"), [(None, "subject01_walk1_grf.xml"),
                                          ("subject01_walk1_grf_jr_tutorial.mot", "foot_floor_loads_jr_tutorial.xml")])
def test_subject01_loads_with_each_of_its_external_loads_files(reference_dir, grf, xml):
    d = reference_dir / "subject01_walk"
    with pytest.warns(MotionWarning, match="knee_angle_r_beta"):
        m = load_opensim_motion(d / "subject01_walk1_rajagopal_generic_ik.mot", None if grf is None else d / grf,
                                d / xml, **NOFILTER)
    assert [g.body for g in m.ground_reactions] == ["calcn_r", "calcn_l"]
    weight = 72.6 * 9.81  # subject01 (reference README)
    total = sum(g.force[:, 2] for g in m.ground_reactions)
    assert 0.9 * weight < total.mean() < 1.1 * weight  # walking: the plates carry the body weight on average


def _one_force(tmp_path, inner):
    kin = _kinematics(tmp_path)
    grf, _, t, cols = _grand_challenge(tmp_path, ground=False)
    xml = tmp_path / "one.xml"
    xml.write_text(f"<ExternalLoads><objects><ExternalForce name='r'><applied_to_body>calcn_r</applied_to_body>{inner}"
                   "</ExternalForce></objects></ExternalLoads>")
    return kin, grf, xml, t, cols


def test_a_pure_torque_is_read_as_opensim_reads_it(tmp_path):
    kin, grf, xml, t, cols = _one_force(tmp_path, "<torque_identifier>1_ground_torque_</torque_identifier>")
    m = load_opensim_motion(kin, grf, xml, **NOFILTER)
    g = m.ground_reaction("calcn_r")
    raw = np.column_stack([np.interp(m.time, t, cols[f"1_ground_torque_{a}"]) for a in "xyz"])
    np.testing.assert_allclose(g.torque, raw @ WORLD_FROM_OPENSIM.T, rtol=1e-12)
    assert not g.force.any()


def test_a_force_without_a_point_is_refused_rather_than_put_at_the_ground_origin(tmp_path):
    kin, grf, xml, *_ = _one_force(tmp_path, "<force_identifier>1_ground_force_v</force_identifier>")
    with pytest.raises(MotionFormatError, match=r"one\.xml: ExternalForce 'r' has a force but no <point_identifier>"):
        load_opensim_motion(kin, grf, xml, **NOFILTER)
