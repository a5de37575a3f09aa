#include "sim/pipeline/trial_world.h"

#include "sim/perception/hold_free_bodies.h"

#include <algorithm>
#include <stdexcept>
#include <utility>

namespace sim {

DualQuaternion PlacedPose::X_WO() const { return DualQuaternion::from_position_quaternion(p_WO, q_WO.normalized()); }

std::vector<PlacedPose> placed_poses(const BuiltScene& scene, const mjData* d) {
  std::vector<PlacedPose> out;
  for (const PlacedObject& p : scene.objects) {
    PlacedPose o;
    o.name = p.name;
    o.category = p.category;
    const mjtNum* x = d->xpos + 3 * p.body_id;
    const mjtNum* q = d->xquat + 4 * p.body_id;
    o.p_WO = Eigen::Vector3d(x[0], x[1], x[2]);
    o.q_WO = Eigen::Quaterniond(q[0], q[1], q[2], q[3]);
    out.push_back(std::move(o));
  }
  return out;
}

gift::Status MujocoTrialWorld::hold_objects(bool on) {
  robot_.set_pre_step(on ? free_body_hold(robot_) : MujocoRobot::StepHook());
  return gift::Status::Ok();
}

Verdict MujocoTrialWorld::verdict() {
  if (!judge_) throw std::logic_error("MujocoTrialWorld::verdict: no judge attached");
  return judge_->verdict(robot_);
}

MujocoTrial::MujocoTrial(const ScenarioSpec& spec, const std::string& object_name, unsigned seed,
                         const std::string& objects_dir)
    : scene(build_test_scene(spec, object_name, seed, objects_dir)),
      robot(std::make_unique<MujocoRobot>(scene.model)),
      judge(make_judge(spec, scene, object_name, objects_dir)),
      world(*robot, scene, judge.get()) {
  judge->attach(*robot);
}

}  // namespace sim
