<!-- Wiping skill: a marked wiping area on the table (visual-only rectangle, 1 mm tall, no
     contact: contype = conaffinity = 0) and a sponge to wipe it with.
     Area: centre (0.55, -0.05, 0), 0.20 x 0.15 m; site "wiping_area" at its centre,
     geom "wiping_area" (its half sizes are the area's half extents). -->
<mujoco model="wiping">
  <include file="../models/iiwa14_pg70.xml"/>
  <include file="table_world.xml"/>
  <worldbody>
    <geom name="wiping_area" type="box" pos="0.55 -0.05 0.0005" size="0.1 0.075 0.0005"
          contype="0" conaffinity="0" rgba="0.1 0.7 0.2 1"/>
    <site name="wiping_area" pos="0.55 -0.05 0" size="0.1 0.075 0.0005" type="box" rgba="0 1 0 0"/>
    <!-- Sponge 8 x 5 x 3 cm, 50 g. -->
    <body name="sponge" pos="0.45 0.12 0.015">
      <freejoint name="sponge_free"/>
      <geom name="sponge" type="box" size="0.04 0.025 0.015" mass="0.05" friction="1.0 0.01 0.0001"
            rgba="0.95 0.85 0.2 1"/>
    </body>
  </worldbody>
  <keyframe>
    <key name="home" qpos="0 0.3718 0 -1.3124 0 1.4574 0 0.035 0.035  0.45 0.12 0.015 1 0 0 0" ctrl="0 0 0 0 0 0 0 0.035 0.035"/>
  </keyframe>
</mujoco>
