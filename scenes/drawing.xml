<!-- Drawing skill: a drawing board (A4 landscape, 297 x 210 mm, 5 mm thick, static) on the
     table, its top surface the plane z = 0.005 with centre site "drawing_surface" (z up),
     and a marker pen lying on the table. -->
<mujoco model="drawing">
  <include file="../models/iiwa14_pg70.xml"/>
  <include file="table_world.xml"/>
  <worldbody>
    <body name="drawing_board" pos="0.55 0 0.0025">
      <geom name="drawing_surface" type="box" size="0.1485 0.105 0.0025" rgba="0.97 0.97 0.95 1"
            friction="0.6 0.005 0.0001"/>
      <site name="drawing_surface" pos="0 0 0.0025" size="0.005" rgba="1 0 0 0.3"/>
    </body>
    <!-- Marker: capsule r = 1 cm, 12 cm long, 20 g, lying along y beside the board. -->
    <body name="marker" pos="0.45 0.17 0.01" quat="0.7071068 0.7071068 0 0">
      <freejoint name="marker_free"/>
      <geom name="marker" type="capsule" size="0.01 0.05" mass="0.02" rgba="0.1 0.1 0.1 1"/>
    </body>
  </worldbody>
  <keyframe>
    <key name="home" qpos="0 0.3718 0 -1.3124 0 1.4574 0 0.035 0.035  0.45 0.17 0.01 0.7071068 0.7071068 0 0" ctrl="0 0 0 0 0 0 0 0.035 0.035"/>
  </keyframe>
</mujoco>
