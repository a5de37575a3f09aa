<!-- Clutter: five simple free objects in the wrist camera's view, two pairs close together
     (1 cm gaps: box_a / cylinder_b and sphere_c / box_d). -->
<mujoco model="clutter">
  <include file="../models/iiwa14_pg70.xml"/>
  <include file="table_world.xml"/>
  <worldbody>
    <body name="box_a" pos="0.45 -0.10 0.04">
      <freejoint name="box_a_free"/>
      <geom name="box_a" type="box" size="0.03 0.03 0.04" mass="0.2" rgba="0.8 0.2 0.2 1"/>
    </body>
    <body name="cylinder_b" pos="0.45 -0.03 0.05">
      <freejoint name="cylinder_b_free"/>
      <geom name="cylinder_b" type="cylinder" size="0.03 0.05" mass="0.2" rgba="0.2 0.7 0.2 1"/>
    </body>
    <body name="sphere_c" pos="0.57 0.08 0.035">
      <freejoint name="sphere_c_free"/>
      <geom name="sphere_c" type="sphere" size="0.035" mass="0.1" rgba="0.2 0.3 0.9 1"/>
    </body>
    <body name="box_d" pos="0.57 0.165 0.025">
      <freejoint name="box_d_free"/>
      <geom name="box_d" type="box" size="0.04 0.04 0.025" mass="0.15" rgba="0.9 0.7 0.1 1"/>
    </body>
    <body name="capsule_e" pos="0.62 -0.12 0.02" quat="0.7071068 0 0.7071068 0">
      <freejoint name="capsule_e_free"/>
      <geom name="capsule_e" type="capsule" size="0.02 0.04" mass="0.1" rgba="0.7 0.3 0.8 1"/>
    </body>
  </worldbody>
  <keyframe>
    <key name="home" ctrl="0 0 0 0 0 0 0 0.035 0.035" qpos="0 0.3718 0 -1.3124 0 1.4574 0 0.035 0.035
         0.45 -0.10 0.04 1 0 0 0  0.45 -0.03 0.05 1 0 0 0  0.57 0.08 0.035 1 0 0 0
         0.57 0.165 0.025 1 0 0 0  0.62 -0.12 0.02 0.7071068 0 0.7071068 0"/>
  </keyframe>
</mujoco>
