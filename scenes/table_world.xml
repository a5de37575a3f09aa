<!-- The bench's common world: physics options, visuals, floor, lights and the table.
     Included by every scene (MuJoCo 2.2.2 resolves <include> relative to the MAIN file,
     so this file includes nothing itself).
     World frame W = the robot base frame (iiwa_link0): the iiwa is bolted to the table top,
     which is the plane z = 0; +x points from the robot over the table, z up. The floor is at
     z = -0.75. The table top spans x in [-0.25, 1.0], y in [-0.6, 0.6]. -->
<mujoco>
  <!-- DESIGN.md: implicit integrator (stiff joint servos), elliptic cones + impratio 10
       (grasps that do not slip). -->
  <option timestep="0.002" integrator="implicit" cone="elliptic" impratio="10" gravity="0 0 -9.81"/>
  <visual>
    <!-- Off-screen buffer large enough for 1280 x 1024 renders; depth range of the
         renderer: znear = 0.01 extent, zfar = 50 extent (see sim/camera). -->
    <global offwidth="1280" offheight="1024"/>
    <map znear="0.01" zfar="50"/>
    <quality shadowsize="2048"/>
  </visual>
  <asset>
    <texture name="floor_checker" type="2d" builtin="checker" rgb1="0.55 0.55 0.55" rgb2="0.45 0.45 0.45"
             width="256" height="256"/>
    <material name="floor" texture="floor_checker" texrepeat="8 8"/>
    <material name="table_wood" rgba="0.72 0.58 0.42 1"/>
  </asset>
  <worldbody>
    <light name="sun" directional="true" pos="0 0 3" dir="-0.3 0.2 -1" diffuse="0.7 0.7 0.7"/>
    <light name="fill" pos="1.5 -1.0 1.5" dir="-1 0.7 -1" diffuse="0.3 0.3 0.3" castshadow="false"/>
    <!-- A fixed view of the bench from the front-left (videos, debugging). -->
    <camera name="overview" pos="1.9 -1.3 1.1" xyaxes="0.6 0.8 0 -0.3 0.225 0.927" fovy="45"/>
    <geom name="floor" type="plane" pos="0 0 -0.75" size="3 3 0.1" material="floor"/>
    <body name="table">
      <geom name="table_top" type="box" pos="0.375 0 -0.02" size="0.625 0.6 0.02" material="table_wood"/>
      <geom name="table_leg_1" type="box" pos="-0.2 -0.55 -0.385" size="0.03 0.03 0.345" material="table_wood"/>
      <geom name="table_leg_2" type="box" pos="-0.2 0.55 -0.385" size="0.03 0.03 0.345" material="table_wood"/>
      <geom name="table_leg_3" type="box" pos="0.95 -0.55 -0.385" size="0.03 0.03 0.345" material="table_wood"/>
      <geom name="table_leg_4" type="box" pos="0.95 0.55 -0.385" size="0.03 0.03 0.345" material="table_wood"/>
      <site name="table_top_centre" pos="0.55 0 0" size="0.005" rgba="1 1 0 0.3"/>
    </body>
  </worldbody>
</mujoco>
