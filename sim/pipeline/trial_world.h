// What an imitation trial needs from the bench besides the robot: the
// "trial world". The pipeline (sim/pipeline/imitation_run.h) talks to the
// robot only through gift::RobotInterface; scoring and the oracle need the
// simulator's truth, which this interface carries:
//  - hold_objects: pin the free bodies while the wrist camera scans (as
//    `gift perceive` does, sim/perception/hold_free_bodies.h), release after;
//  - placed: the true poses of the placed objects now (the oracle scan,
//    naming which placed object the pipeline selected);
//  - verdict: the skill judge's physics verdict (skill_judge.h).
// Two implementations: in process (MujocoTrialWorld: a MujocoRobot, its
// BuiltScene and judge, the numbers of the bench since session 1) and remote
// (sim/remote/remote_trial_world.h: the sim-extension messages of
// docs/remote-protocol.md to a `gift sim serve`, whose server side is a
// MujocoTrialWorld too).
#pragma once

#include <memory>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "gift/core/dual_quaternion.h"
#include "gift/robot/robot_interface.h"
#include "sim/backend/mujoco_robot.h"
#include "sim/scenario/scene_builder.h"
#include "sim/scenario/skill_judge.h"

namespace sim {

// A placed object's true pose, raw from MuJoCo (xpos, xquat of its body):
// kept raw so the in-process and the remote path build identical poses.
struct PlacedPose {
  std::string name, category;  // "button_boxes_01", "button_boxes"
  Eigen::Vector3d p_WO = Eigen::Vector3d::Zero();  // m, origin of O (bottom centre) in W
  Eigen::Quaterniond q_WO = Eigen::Quaterniond::Identity();  // as MuJoCo stores it (|q| = 1 to rounding)
  DualQuaternion X_WO() const;  // from_position_quaternion(p_WO, q_WO.normalized())
};

class TrialWorld {
 public:
  virtual ~TrialWorld() = default;
  virtual gift::RobotInterface& robot() = 0;
  // on: pin every free body at its current pose (zero velocity) before each
  // physics step; off: let go. Status, never throws.
  virtual gift::Status hold_objects(bool on) = 0;
  // The placed objects (target first, then distractors) at their poses now.
  // Throws std::runtime_error when the world cannot tell (a lost link).
  virtual std::vector<PlacedPose> placed() = 0;
  // The judge's verdict from what it observed so far. Throws like placed().
  virtual Verdict verdict() = 0;
  // Robot clock (s).
  virtual double time_s() = 0;  // reads the clock only (no kinematics: MujocoRobot::read_state has some)
};

// The placed objects of `scene` at their poses in `d`.
std::vector<PlacedPose> placed_poses(const BuiltScene& scene, const mjData* d);

// In process: a view of a MujocoRobot on a BuiltScene with an optional
// (already attached) judge. Non-owning.
class MujocoTrialWorld : public TrialWorld {
 public:
  MujocoTrialWorld(MujocoRobot& robot, const BuiltScene& scene, const SkillJudge* judge = nullptr)
      : robot_(robot), scene_(scene), judge_(judge) {}
  gift::RobotInterface& robot() override { return robot_; }
  gift::Status hold_objects(bool on) override;
  std::vector<PlacedPose> placed() override { return placed_poses(scene_, robot_.data()); }
  Verdict verdict() override;  // throws std::logic_error without a judge
  double time_s() override { return robot_.time_s(); }

 private:
  MujocoRobot& robot_;
  const BuiltScene& scene_;
  const SkillJudge* judge_;
};

// A scenario trial in process, owning everything: build_test_scene(spec,
// object, seed, objects_dir), a MujocoRobot on it (default options), the
// skill's judge attached (make_judge). Not started. Throws gift::InputError
// like build_test_scene / make_judge.
struct MujocoTrial {
  MujocoTrial(const ScenarioSpec& spec, const std::string& object_name, unsigned seed,
              const std::string& objects_dir);
  BuiltScene scene;
  std::unique_ptr<MujocoRobot> robot;
  std::unique_ptr<SkillJudge> judge;
  MujocoTrialWorld world;
};

}  // namespace sim
