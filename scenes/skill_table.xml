<!-- Skill base scene: the table and the robot, nothing else. The scenario layer
     (sim/scenario/scene_builder.h) adds the generated category objects, the skill's
     marks (D1 wiping area) and a keyframe "home" replacing this one. -->
<mujoco model="skill_table">
  <include file="../models/iiwa14_pg70.xml"/>
  <include file="table_world.xml"/>
  <keyframe>
    <key name="home" qpos="0 0.3718 0 -1.3124 0 1.4574 0 0.035 0.035" ctrl="0 0 0 0 0 0 0 0.035 0.035"/>
  </keyframe>
</mujoco>
