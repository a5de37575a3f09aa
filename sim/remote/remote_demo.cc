#include "sim/remote/remote_demo.h"

#include <cmath>
#include <filesystem>
#include <stdexcept>

#include "gift/core/error.h"
#include "gift/remote/protocol.h"
#include "sim/remote/remote_trial_world.h"

namespace sim {
namespace {

using gift::remote::Message;
using gift::remote::MessageType;
using nlohmann::json;

class RemoteDemo : public DemoSession {
 public:
  RemoteDemo(const std::string& endpoint, const gift::remote::ClientOptions& client, const ScenarioSpec& spec,
             const TeachOptions& person)
      : robot_(endpoint, client), spec_(spec), person_(person) {
    const std::string backend = "--backend '" + endpoint + "'";
    if (robot_.welcome().value("teach", 0) < gift::remote::kTeachVersion)
      throw gift::InputError(backend, "has no teach mode (its hello has no \"teach\": an older server or bridge)",
                             "record with --backend sim, or update the server");
    world_ = std::make_unique<RemoteTrialWorld>(robot_);  // checks the sim extension
    const std::string name = std::filesystem::path(spec.file).stem().string();
    if (!is_trial_name(name))
      throw gift::InputError("scenario '" + name + "'", "cannot be named to a server (letters, digits, _ and - only)");
    Message req, reply;
    req.type = uint16_t(MessageType::kSimTeach);
    req.header = {{"scenario", name},
                  {"scenario_fnv1a64", file_digest(spec.file)},
                  {"grasp_force_n", person.grasp_force_n},
                  {"open_width_m", person.open_width_m},
                  {"tail_s", person.tail_s},
                  {"weld_timeconst_s", person.weld_timeconst_s},
                  {"weld_dampratio", person.weld_dampratio}};
    // Building the demo scene takes a while; the server answers heartbeats meanwhile.
    gift::Status s = robot_.call(req, reply, robot_.options().link_timeout_s);
    if (s.ok()) s = gift::remote::get_status(reply.header);
    if (!s.ok())
      throw gift::InputError(backend, "refused the demo scene: " + s.message(),
                             "start the server with --scenarios (the directory of " + spec.file + ") and --objects");
    placed_ = reply.header.value("placed", json::array());
  }

  TrialWorld& world() override { return *world_; }

  std::string differs_from(const BuiltScene& scene) override {
    if (placed_.size() != scene.objects.size())
      return "the server placed " + std::to_string(placed_.size()) + " objects, we " +
             std::to_string(scene.objects.size());
    for (size_t i = 0; i < placed_.size(); ++i) {
      const PlacedObject& o = scene.objects[i];
      if (placed_[i].value("name", std::string()) != o.name) return "object " + std::to_string(i) + " differs by name";
      const gift::DualQuaternion X = gift::remote::pose_from_json(placed_[i].value("X_WO", json()), "X_WO");
      if (gift::translation_distance(X, o.X_WO) > 1e-9 || gift::rotation_angle_between(X, o.X_WO) > 1e-9)
        return o.name + " is placed elsewhere";
    }
    return "";
  }

  TeachResult teach(const TeachOptions& options, const std::string& scene_label) override {
    gift::remote::TeachRequest request;
    request.rate_hz = options.rate_hz;
    request.max_duration_s = options.max_duration_s;
    const double total_s = spec_.hand_path.empty() ? 0.0 : spec_.hand_path.back().t_s + options.tail_s;
    double next_progress = 1.0;
    gift::remote::TeachRecording recording;
    TeachResult result;
    result.status = robot_.teach(request, recording, [&](const gift::remote::TeachRecording& r) {
      while (options.progress && r.samples.back().t_s >= next_progress) {
        options.progress(next_progress, total_s);
        next_progress += 1.0;
      }
    });
    result.demo = to_demonstration(recording, options.rate_hz, scene_label);
    const json& h = recording.reply;
    if (h.contains("source") && h["source"].is_string()) result.demo.source = h["source"].get<std::string>();
    if (h.contains("max_guide_offset_m") && h["max_guide_offset_m"].is_number())
      result.max_hand_offset_m = h["max_guide_offset_m"].get<double>();
    return result;
  }

  Verdict demo_verdict() override { return world_->verdict(); }

 private:
  gift::remote::RemoteRobot robot_;
  ScenarioSpec spec_;
  TeachOptions person_;
  std::unique_ptr<RemoteTrialWorld> world_;
  json placed_;
};

}  // namespace

Demonstration to_demonstration(const gift::remote::TeachRecording& recording, double rate_hz,
                               const std::string& scene_label) {
  Demonstration demo;
  demo.scene = scene_label;
  demo.rate_hz = rate_hz;
  demo.source = "teach mode samples of the robot";
  // The contact force only when the robot measured it at every sample (the
  // demonstration keeps one per pose or none).
  bool force = !recording.samples.empty();
  for (const gift::remote::TeachSample& x : recording.samples) force = force && x.force_measured;
  for (const gift::remote::TeachSample& x : recording.samples) {
    gift::TimedPose p;
    p.t_s = x.t_s;
    p.X_WG = x.X_WG;
    demo.poses.push_back(p);
    demo.gripper_width_m.push_back(x.gripper_width_m);
    demo.object_held.push_back(char(x.object_held));
    if (force) demo.contact_force_W.push_back(x.contact_force_W);
  }
  for (const gift::remote::TeachEvent& e : recording.events)
    demo.events.push_back({e.t_s, e.close ? GripperAction::kClose : GripperAction::kOpen});
  return demo;
}

std::unique_ptr<DemoSession> make_remote_demo_session(const std::string& endpoint,
                                                      const gift::remote::ClientOptions& client,
                                                      const ScenarioSpec& spec, const TeachOptions& person) {
  return std::make_unique<RemoteDemo>(endpoint, client, spec, person);
}

}  // namespace sim
