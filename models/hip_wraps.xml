<!--
  Hip wrapping that the myo-sim MyoLeg conversion of Rajagopal et al. (2016) dropped: MyoLeg keeps the pelvis
  wrap cylinders Gmax1/Gmax2_at_pelvis (same translation, xyz_body_rotation and radius as the pelvis
  WrapCylinder objects of Rajagopal2016.osim) but routes only glmax3 and iliacus over their surfaces, so glmax1
  and glmax2 run straight through bone in flexion (glmax1 hip-flexion moment arm at 90 deg: -9 mm; -31 mm once
  routed, the OpenSim value). Quadrant = side of the surface, in its own frame, the path may wrap on ("all":
  either side), from the .osim. Read by msk.wraps.add_wrap_surfaces: each route puts the surface in the muscle
  path between its last pelvis point and its first femur point.

  psoas (PS_at_brim, quadrant -y) is deliberately NOT routed: its P2 point lies on the cylinder surface (radial
  distance 0.0515 m, radius 0.05 m) and MuJoCo's side site forces the wrap onto the -y side whenever the segment
  meets the cylinder, whereas OpenSim's quadrant only allows it there; the forced wrap turns psoas into a hip
  extensor (-42 mm at 0 deg), so it is worse than the straight MyoLeg path (+19 mm). A <cylinder name=...
  translation=... xyz_body_rotation=... radius=... length=.../> element adds a new cylinder if one is needed.
-->
<wraps body="pelvis">
  <route muscle="glmax1_r" geom="Gmax1_at_pelvis_wrap_r" quadrant="-x"/>
  <route muscle="glmax2_r" geom="Gmax2_at_pelvis_wrap_r" quadrant="all"/>
  <route muscle="glmax1_l" geom="Gmax1_at_pelvis_wrap_l" quadrant="-x"/>
  <route muscle="glmax2_l" geom="Gmax2_at_pelvis_wrap_l" quadrant="all"/>
</wraps>
