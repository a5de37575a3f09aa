// Kinesthetic teaching in simulation: a hand drags the compliant arm.
//
// The scene is loaded with a mocap body, the hand, welded softly to the
// body that carries the TCP site (equality weld, solref = (timeconst,
// dampratio); the weld's relpose puts the hand exactly at the TCP). The arm
// is in gravity-compensated compliant mode (arm torques 0, qfrc_applied =
// qfrc_bias), so the weld's constraint force is all that moves it, as a
// person's hand would. The hand follows the waypoints (ScLERP between
// them, smooth step 10u^3 - 15u^4 + 6u^5 in time: at rest at each one);
// gripper events switch the fingers to closing with a force or opening to
// a width, without stopping the hand. Recorded at rate_hz from
// forward kinematics of the TCP site (not the hand's pose): the
// demonstration is what the robot did.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "gift/robot/status.h"
#include "sim/backend/mujoco_robot.h"
#include "sim/demo/demonstration.h"
#include "sim/demo/waypoints.h"

namespace sim {

struct TeachOptions {
  double rate_hz = 100.0;             // recording rate (Hz); a whole number of physics steps
  double weld_timeconst_s = 0.02;     // soft weld: solref timeconst (s)
  double weld_dampratio = 1.0;        // solref damping ratio
  double grasp_force_n = 40.0;        // per finger, on "gripper close"
  double open_width_m = 0.07;         // pad distance on "gripper open"
  double tail_s = 0.5;                // keep recording this long after the last waypoint
  MujocoRobotOptions robot;
  // Called about every simulated second with (t_s, total_s), e.g. to print progress.
  std::function<void(double, double)> progress;
  // Called after the recorder on every step (after mj_step1), e.g. a skill judge scoring the demo.
  MujocoRobot::StepHook observer;
  // Called first before every physics step, before the hand moves (a robot
  // server's abort check and pacing; it may throw to end the recording).
  MujocoRobot::StepHook before_step;
  // Called after every recorded sample (demo.poses.back() is the new one,
  // demo.events the gripper events so far): a server streams them.
  std::function<void(const Demonstration&)> on_sample;
  double max_duration_s = 0.0;        // > 0: stop recording after this long (s); 0: the path + tail_s
};

struct TeachResult {
  gift::Status status;           // kDiverged etc. end the recording early
  Demonstration demo;
  double max_hand_offset_m = 0.0;  // largest hand-to-TCP distance while dragging
};

// The scene plus the hand (mocap body "gift_teach_hand") and its weld
// ("gift_teach_weld"). Throws gift::InputError for a bad scene (MuJoCo's
// text and the file name) or a missing TCP site.
ModelPtr load_teaching_model(const std::string& scene_path, const TeachOptions& options = {});
// The same from MJCF text (e.g. BuiltScene::xml: absolute asset paths),
// loaded under `name`; the model equals load_teaching_model of a file with
// that text.
ModelPtr load_teaching_model_xml(const std::string& xml, const std::string& name, const TeachOptions& options = {});

// Records a demonstration along `waypoints` in the scene at scene_path.
// Throws gift::InputError for bad input (scene, empty waypoints, rate);
// simulation failures come back in TeachResult::status.
TeachResult teach(const std::string& scene_path, const std::vector<Waypoint>& waypoints,
                  const TeachOptions& options = {});
// The same in a model from load_teaching_model[_xml]; scene_label goes into
// Demonstration::scene.
TeachResult teach(const ModelPtr& teaching_model, const std::string& scene_label,
                  const std::vector<Waypoint>& waypoints, const TeachOptions& options = {});

}  // namespace sim
