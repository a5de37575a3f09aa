<!-- Button skill: a static box (12 x 12 x 8 cm) with a spring-loaded push button on top.
     The button is a slide joint "button_joint" along world z: range [-0.012, 0] m (0 = up,
     against the top stop; -0.012 = bottomed out), stiffness 300 N/m with springref
     +0.003 m (a 0.9 N preload holds it against the top stop), damping 2 N s/m.
     Switching point: the button counts as PRESSED when button_joint <= -0.006 m
     (6 mm travel, about 2.7 N of spring force). Site "button_top" marks the cap centre. -->
<mujoco model="button_box">
  <include file="../models/iiwa14_pg70.xml"/>
  <include file="table_world.xml"/>
  <worldbody>
    <body name="button_box" pos="0.55 0.05 0.04">
      <geom name="button_box" type="box" size="0.06 0.06 0.04" rgba="0.3 0.3 0.3 1"/>
      <body name="button" pos="0 0 0.04">
        <joint name="button_joint" type="slide" axis="0 0 1" limited="true" range="-0.012 0"
               stiffness="300" springref="0.003" damping="2" armature="0.001"/>
        <geom name="button_cap" type="cylinder" size="0.02 0.0075" pos="0 0 0.0075" mass="0.02"
              rgba="0.85 0.1 0.1 1"/>
        <site name="button_top" pos="0 0 0.015" size="0.004" rgba="1 1 0 0.3"/>
      </body>
    </body>
    <!-- A free block beside the box (something to knock over if the approach is wrong). -->
    <body name="object" pos="0.45 -0.12 0.03">
      <freejoint name="object_free"/>
      <geom name="object" type="box" size="0.03 0.03 0.03" mass="0.15" rgba="0.2 0.5 0.8 1"/>
    </body>
  </worldbody>
  <contact>
    <!-- The cap travels into the box; the box is welded to the world, so the parent-child
         filter does not apply. -->
    <exclude body1="button_box" body2="button"/>
  </contact>
  <sensor>
    <jointpos name="button_position" joint="button_joint"/>
  </sensor>
  <keyframe>
    <key name="home" qpos="0 0.3718 0 -1.3124 0 1.4574 0 0.035 0.035  0  0.45 -0.12 0.03 1 0 0 0" ctrl="0 0 0 0 0 0 0 0.035 0.035"/>
  </keyframe>
</mujoco>
