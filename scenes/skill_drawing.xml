<!-- Skill base scene for D2 drawing: table, robot and a static drawing board (A4
     landscape, 297 x 210 mm, 5 mm thick) centred (0.55, -0.10), its top surface the
     plane z = 0.005 (site "drawing_surface", z up). No marker: the scenario layer
     (sim/scenario/scene_builder.h) adds the generated objects, draws the square to trace
     (visual only) and writes a keyframe "home" replacing this one. -->
<mujoco model="skill_drawing">
  <include file="../models/iiwa14_pg70.xml"/>
  <include file="table_world.xml"/>
  <worldbody>
    <body name="drawing_board" pos="0.55 -0.10 0.0025">
      <geom name="drawing_surface" type="box" size="0.1485 0.105 0.0025" rgba="0.97 0.97 0.95 1"
            friction="0.6 0.005 0.0001"/>
      <site name="drawing_surface" pos="0 0 0.0025" size="0.005" rgba="1 0 0 0.3"/>
    </body>
  </worldbody>
  <keyframe>
    <key name="home" qpos="0 0.3718 0 -1.3124 0 1.4574 0 0.035 0.035" ctrl="0 0 0 0 0 0 0 0.035 0.035"/>
  </keyframe>
</mujoco>
