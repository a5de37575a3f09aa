// A small inline MJCF for backend tests: a 7-DoF arm with the KUKA iiwa 14
// R820 kinematics (offsets 0.1575, 0.2025, 0.2045, 0.2155, 0.1845, 0.2155,
// 0.081 m, flange 0.045 m; limits, speeds and torques from NOTES.md), two
// slide-joint fingers (0..35 mm each, position servos like models/pg70), a TCP site between the pads,
// a table and an optional 40 mm block. Names follow MujocoRobotOptions'
// defaults. Not the bench model (models/), which the tests do not need.
#pragma once

#include <string>

namespace sim::testing {

inline std::string test_arm_mjcf(bool with_block = true) {
  std::string xml = R"(
<mujoco model="test_arm">
  <compiler angle="radian"/>
  <option timestep="0.002" integrator="implicit" cone="elliptic" impratio="10"/>
  <default>
    <joint armature="0.1" damping="0.5" limited="true"/>
    <geom contype="1" conaffinity="1" friction="1 0.005 0.0001"/>
    <default class="pad">
      <geom condim="4" solref="0.004 1" solimp="0.99 0.999 0.001" friction="1.2 0.01 0.001"/>
    </default>
  </default>
  <worldbody>
    <geom name="floor" type="plane" size="2 2 0.1"/>
    <geom name="table" type="box" pos="0.6 0 0.05" size="0.3 0.4 0.05"/>
    <body name="link0">
      <geom type="cylinder" size="0.1 0.05" pos="0 0 0.05" mass="4"/>
      <body name="link1" pos="0 0 0.1575">
        <joint name="iiwa_joint1" axis="0 0 1" range="-2.967 2.967"/>
        <geom type="capsule" fromto="0 0 0.03 0 0 0.17" size="0.06" mass="5.8"/>
        <body name="link2" pos="0 0 0.2025">
          <joint name="iiwa_joint2" axis="0 1 0" range="-2.094 2.094"/>
          <geom type="capsule" fromto="0 0 0.03 0 0 0.17" size="0.06" mass="6.4"/>
          <body name="link3" pos="0 0 0.2045">
            <joint name="iiwa_joint3" axis="0 0 1" range="-2.967 2.967"/>
            <geom type="capsule" fromto="0 0 0.03 0 0 0.17" size="0.055" mass="3.5"/>
            <body name="link4" pos="0 0 0.2155">
              <joint name="iiwa_joint4" axis="0 1 0" range="-2.094 2.094"/>
              <geom type="capsule" fromto="0 0 0.03 0 0 0.15" size="0.055" mass="3.5"/>
              <body name="link5" pos="0 0 0.1845">
                <joint name="iiwa_joint5" axis="0 0 1" range="-2.967 2.967"/>
                <geom type="capsule" fromto="0 0 0.03 0 0 0.17" size="0.05" mass="3.5"/>
                <body name="link6" pos="0 0 0.2155">
                  <joint name="iiwa_joint6" axis="0 1 0" range="-2.094 2.094"/>
                  <geom type="capsule" fromto="0 0 0.0 0 0 0.04" size="0.05" mass="1.8"/>
                  <body name="link7" pos="0 0 0.081">
                    <joint name="iiwa_joint7" axis="0 0 1" range="-3.054 3.054"/>
                    <geom type="cylinder" size="0.04 0.02" pos="0 0 0.025" mass="0.3"/>
                    <body name="palm" pos="0 0 0.045">
                      <geom type="box" size="0.04 0.05 0.045" pos="0 0 0.045" mass="0.9"/>
                      <camera name="wrist_camera" pos="0.06 0 0.04" xyaxes="0 1 0 1 0 0" fovy="45"/>
                      <site name="tcp" pos="0 0 0.14"/>
                      <body name="finger_left" pos="0 0 0.09">
                        <joint name="pg70_finger_left" type="slide" axis="0 1 0" range="0 0.035" damping="5" armature="0.01"/>
                        <geom class="pad" name="pad_left" type="box" size="0.012 0.005 0.03" pos="0 0.005 0.05" mass="0.05"/>
                      </body>
                      <body name="finger_right" pos="0 0 0.09">
                        <joint name="pg70_finger_right" type="slide" axis="0 -1 0" range="0 0.035" damping="5" armature="0.01"/>
                        <geom class="pad" name="pad_right" type="box" size="0.012 0.005 0.03" pos="0 -0.005 0.05" mass="0.05"/>
                      </body>
                    </body>
                  </body>
                </body>
              </body>
            </body>
          </body>
        </body>
      </body>
    </body>
)";
  if (with_block) {
    xml += R"(
    <body name="block" pos="0.6 0.3 0.12">
      <freejoint name="block_free"/>
      <geom name="block" type="box" size="0.02 0.02 0.02" mass="0.1" condim="4"/>
    </body>
)";
  }
  xml += R"(
  </worldbody>
  <contact>
    <exclude body1="palm" body2="finger_left"/>
    <exclude body1="palm" body2="finger_right"/>
    <exclude body1="finger_left" body2="finger_right"/>
  </contact>
  <actuator>
    <motor name="iiwa_torque1" joint="iiwa_joint1" ctrllimited="true" ctrlrange="-320 320"/>
    <motor name="iiwa_torque2" joint="iiwa_joint2" ctrllimited="true" ctrlrange="-320 320"/>
    <motor name="iiwa_torque3" joint="iiwa_joint3" ctrllimited="true" ctrlrange="-176 176"/>
    <motor name="iiwa_torque4" joint="iiwa_joint4" ctrllimited="true" ctrlrange="-176 176"/>
    <motor name="iiwa_torque5" joint="iiwa_joint5" ctrllimited="true" ctrlrange="-110 110"/>
    <motor name="iiwa_torque6" joint="iiwa_joint6" ctrllimited="true" ctrlrange="-40 40"/>
    <motor name="iiwa_torque7" joint="iiwa_joint7" ctrllimited="true" ctrlrange="-40 40"/>
    <general name="pg70_left" joint="pg70_finger_left" ctrllimited="true" ctrlrange="0 0.035" forcelimited="true" forcerange="-100 100" gainprm="3000" biastype="affine" biasprm="0 -3000 -40"/>
    <general name="pg70_right" joint="pg70_finger_right" ctrllimited="true" ctrlrange="0 0.035" forcelimited="true" forcerange="-100 100" gainprm="3000" biastype="affine" biasprm="0 -3000 -40"/>
  </actuator>
  <keyframe>
    <key name="home" qpos="0 0.5 0 1.7 0 0.94 0  0.03 0.03)" + std::string(with_block ? " 0.6 0.3 0.12 1 0 0 0" : "") + R"("/>
  </keyframe>
</mujoco>
)";
  return xml;
}

}  // namespace sim::testing
