<!-- Table world with the iiwa 14 + PG70 + wrist camera and one free object.
     Keyframe "home": arm at HOME_Q (models/README.md), jaws open, object at rest. -->
<mujoco model="table">
  <include file="../models/iiwa14_pg70.xml"/>
  <include file="table_world.xml"/>
  <worldbody>
    <!-- A 4 x 6 x 10 cm block, 0.2 kg, standing on the table in the wrist camera's view. -->
    <body name="object" pos="0.5 0.08 0.05">
      <freejoint name="object_free"/>
      <geom name="object" type="box" size="0.02 0.03 0.05" mass="0.2" rgba="0.2 0.5 0.8 1"/>
    </body>
  </worldbody>
  <keyframe>
    <key name="home" qpos="0 0.3718 0 -1.3124 0 1.4574 0 0.035 0.035  0.5 0.08 0.05 1 0 0 0" ctrl="0 0 0 0 0 0 0 0.035 0.035"/>
  </keyframe>
</mujoco>
