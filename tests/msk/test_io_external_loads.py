"""ExternalLoads .xml: parse both OpenSim 3 and 4 spellings, write what OpenSim opens, refuse malformed files."""

from __future__ import annotations

import pytest
from opensim_child import opensim_or_child

from msk.errors import MotionFormatError
from msk.io.external_loads import ExternalForceSpec, identifier_columns, read_external_loads, write_external_loads
from msk.io.opensim import write_opensim_table

V3 = """<?xml version="1.0" encoding="UTF-8"?>
<OpenSimDocument Version="20302">
  <ExternalLoads name="Ex2">
    <objects>
      <ExternalForce name="right">
        <isDisabled> false </isDisabled>
        <applied_to_body> calcn_r </applied_to_body>
        <force_expressed_in_body> ground </force_expressed_in_body>
        <point_expressed_in_body> ground </point_expressed_in_body>
        <force_identifier> ground_force_v </force_identifier>
        <point_identifier> ground_force_p </point_identifier>
        <torque_identifier> ground_torque_ </torque_identifier>
      </ExternalForce>
      <ExternalForce name="off">
        <isDisabled> true </isDisabled>
        <applied_to_body> calcn_l </applied_to_body>
        <force_identifier> 1_ground_force_v </force_identifier>
      </ExternalForce>
    </objects>
    <datafile> walk_grf.mot </datafile>
  </ExternalLoads>
</OpenSimDocument>
"""


def test_reads_opensim3_file(tmp_path):
    p = tmp_path / "loads.xml"
    p.write_text(V3)
    spec = read_external_loads(p)
    assert spec.name == "Ex2" and spec.datafile == tmp_path / "walk_grf.mot"
    right, off = spec.forces
    assert right.applied_to_body == "calcn_r" and right.enabled and not off.enabled
    assert right.force_columns == ("ground_force_vx", "ground_force_vy", "ground_force_vz")
    assert right.point_columns == ("ground_force_px", "ground_force_py", "ground_force_pz")
    assert right.torque_columns == ("ground_torque_x", "ground_torque_y", "ground_torque_z")
    assert off.point_columns is None and off.force_expressed_in_body == "ground"
    assert spec.enabled_forces == (right,)


def test_write_read_round_trip(tmp_path):
    forces = (ExternalForceSpec("r", "calcn_r", "ground", "ground", "r_force_v", "r_force_p", "r_torque_"),
              ExternalForceSpec('l "left"', "calcn_l", "ground", "ground", "l_force_v", "", "", enabled=False))
    p = tmp_path / "sub" / "el.xml"
    write_external_loads(p, forces, "grf.mot", name="mine")
    spec = read_external_loads(p)
    assert spec.forces == forces and spec.datafile == p.parent / "grf.mot" and spec.name == "mine"


@pytest.mark.parametrize(
    ("text", "what"),
    [
        ("<OpenSimDocument><ExternalLoads><objects>", "not well-formed"),
        ("<OpenSimDocument><Model/></OpenSimDocument>", "no <ExternalLoads>"),
        ("<OpenSimDocument><ExternalLoads><objects/></ExternalLoads></OpenSimDocument>", "no <ExternalForce>"),
        ("<ExternalLoads><objects><ExternalForce name='a'><force_identifier>f</force_identifier>"
         "</ExternalForce></objects></ExternalLoads>", "'a' has no <applied_to_body>"),
        ("<ExternalLoads><objects><ExternalForce name='a'><applied_to_body>calcn_r</applied_to_body>"
         "</ExternalForce></objects></ExternalLoads>", "'a' has neither a <force_identifier> nor"),
        ("<ExternalLoads><objects><ExternalForce name='a'><applied_to_body>calcn_r</applied_to_body>"
         "<point_identifier>p</point_identifier><torque_identifier>t</torque_identifier>"
         "</ExternalForce></objects></ExternalLoads>", "'a' has a <point_identifier> but no <force_identifier>"),
        ("<ExternalLoads><objects>" + 2 * "<ExternalForce name='a'><applied_to_body>calcn_r</applied_to_body>"
         "<force_identifier>f</force_identifier></ExternalForce>" + "</objects></ExternalLoads>", "duplicated"),
    ],
)
def test_bad_files(tmp_path, text, what):
    p = tmp_path / "bad.xml"
    p.write_text(text)
    with pytest.raises(MotionFormatError) as err:
        read_external_loads(p)
    assert str(p) in str(err.value) and what in str(err.value)


@pytest.mark.reference
@pytest.mark.parametrize(("xml", "ident_r"), [("subject01_walk1_grf.xml", "ground_force_v"),
                                               ("foot_floor_loads_jr_tutorial.xml", "right_foot_force_v")])
def test_reference_files(reference_dir, xml, ident_r):
    spec = read_external_loads(reference_dir / "subject01_walk" / xml)
    bodies = [f.applied_to_body for f in spec.enabled_forces]
    assert bodies == ["calcn_r", "calcn_l"]
    assert spec.forces[0].force_identifier == ident_r
    assert spec.datafile is not None and spec.datafile.is_file()


def test_opensim_opens_our_file(tmp_path, request):
    osim = opensim_or_child(request)  # a fresh interpreter when casadi is already loaded
    if osim is None:
        return
    p = tmp_path / "el.xml"
    write_external_loads(p, [ExternalForceSpec("r", "calcn_r", "ground", "ground", "r_force_v", "r_force_p",
                                               "r_torque_")], "grf.mot")
    loads = osim.ExternalLoads(str(p), True)
    assert loads.getSize() == 1 and loads.getDataFileName() == "grf.mot"
    f = loads.get(0)
    assert (f.getAppliedToBodyName(), f.getForceIdentifier(), f.getPointIdentifier(), f.getTorqueIdentifier()) == (
        "calcn_r", "r_force_v", "r_force_p", "r_torque_")
    assert f.getForceExpressedInBodyName() == "ground" and f.getPointExpressedInBodyName() == "ground"


LABELS = ("time", "ground_force_vx", "ground_force_vy", "ground_force_vz", "ground_force_v_total", "1_ground_force_vx",
          "1_ground_torque_x", "1_ground_torque_y", "1_ground_torque_z", "Ground_force_vq")
IDENTIFIERS = {"ground_force_v": LABELS[1:5], "1_ground_torque": LABELS[6:9], "ground_force": LABELS[1:5],
               "1_ground_force_v": LABELS[5:6], "t": ("time",), "": (), "ground_force_vx": LABELS[1:2]}


@pytest.mark.parametrize(("ident", "expect"), IDENTIFIERS.items())
def test_identifiers_are_case_sensitive_prefixes_in_file_order(ident, expect):
    assert identifier_columns(LABELS, ident) == expect


def test_identifier_rule_is_opensims(tmp_path, request):
    osim = opensim_or_child(request)  # a fresh interpreter when casadi is already loaded
    if osim is None:
        return
    p = tmp_path / "ids.mot"
    write_opensim_table(p, [0.0, 0.01, 0.02], LABELS[1:], [[float(j) for j in range(len(LABELS) - 1)]] * 3)
    storage = osim.Storage(str(p))
    assert list(storage.getColumnLabels().get(i) for i in range(len(LABELS))) == list(LABELS)
    for ident in IDENTIFIERS:
        found = storage.getColumnIndicesForIdentifier(ident)
        assert tuple(LABELS[found.get(i)] for i in range(found.getSize())) == identifier_columns(LABELS, ident)
