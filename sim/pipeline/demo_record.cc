#include "sim/pipeline/demo_record.h"

#include <chrono>
#include <filesystem>
#include <memory>
#include <stdexcept>

#include "gift/core/error.h"
#include "gift/skill/skill_file.h"
#include "gift/perception/scene_scan.h"
#include "sim/perception/scene_loader.h"
#include "sim/pipeline/pipeline_scan.h"
#include "sim/scenario/scenario_spec.h"
#include "sim/scenario/scene_builder.h"
#include "sim/scenario/skill_judge.h"
#include "sim/remote/remote_demo.h"

namespace sim {
namespace {

using Clock = std::chrono::steady_clock;
double since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

}  // namespace

gift::DemoRecording to_recording(const Demonstration& demo) {
  gift::DemoRecording r;
  r.poses = demo.poses;
  r.gripper_width_m = demo.gripper_width_m;
  r.object_held = demo.object_held;
  r.contact_force_W = demo.contact_force_W;
  for (const GripperEvent& e : demo.events) {
    gift::DemoRecording::Event ev;
    ev.t_s = e.t_s;
    ev.action = e.action == GripperAction::kClose  ? gift::SkillGripperEvent::kClose
                : e.action == GripperAction::kOpen ? gift::SkillGripperEvent::kOpen
                                                   : gift::SkillGripperEvent::kNone;
    r.events.push_back(ev);
  }
  return r;
}

MujocoDemo::MujocoDemo(const ScenarioSpec& spec_in, const std::string& objects, const MujocoRobotOptions& robot_options)
    : spec(spec_in),
      objects_dir(objects),
      scene(build_demo_scene(spec, objects_dir)),
      robot(std::make_unique<MujocoRobot>(scene.model, robot_options)),
      judge(make_judge(spec, scene, spec.demo_object, objects_dir)),
      world(std::make_unique<MujocoTrialWorld>(*robot, scene, judge.get())) {}

TeachResult MujocoDemo::teach(const TeachOptions& options, const std::string& scene_label) {
  // A fresh judge per recording: the verdict is the last demonstration's.
  judge = make_judge(spec, scene, spec.demo_object, objects_dir);
  world = std::make_unique<MujocoTrialWorld>(*robot, scene, judge.get());
  TeachOptions o = options;
  SkillJudge* j = judge.get();
  o.observer = [j, extra = options.observer](const mjModel* m, mjData* d) {
    j->observe(m, d);
    if (extra) extra(m, d);
  };
  return sim::teach(load_teaching_model_xml(scene.xml, scene_label, o), scene_label, spec.hand_path, o);
}

namespace {

class InProcessDemo : public DemoSession {
 public:
  InProcessDemo(const ScenarioSpec& spec, const std::string& objects_dir, const MujocoRobotOptions& robot_options)
      : demo_(spec, objects_dir, robot_options) {}
  TrialWorld& world() override { return *demo_.world; }
  TeachResult teach(const TeachOptions& options, const std::string& scene_label) override {
    return demo_.teach(options, scene_label);
  }
  Verdict demo_verdict() override { return demo_.judge->verdict(); }

 private:
  MujocoDemo demo_;
};

}  // namespace

std::unique_ptr<DemoSession> make_demo_session(const DemoRecordRequest& req, const ScenarioSpec& spec) {
  if (req.backend == "sim") return std::make_unique<InProcessDemo>(spec, req.objects_dir, req.teach.robot);
  return make_remote_demo_session(req.backend, req.remote, spec, req.teach);
}

DemoRecordResult record_demo(const DemoRecordRequest& req) {
  namespace fs = std::filesystem;
  if (req.perception != "camera" && req.perception != "oracle")
    throw gift::InputError("--perception '" + req.perception + "'", "must be camera or oracle");
  DemoRecordResult res;
  res.backend = req.backend;
  const ScenarioSpec spec = load_scenario(req.scenario);
  // In process: the demo scene here. Remote: the robot's (sim.teach on a
  // `gift sim serve`); ours is the client's copy (the file beside the skill,
  // the oracle's meshes), checked against the server's placement.
  std::unique_ptr<DemoSession> session = make_demo_session(req, spec);
  const BuiltScene scene = build_demo_scene(spec, req.objects_dir);
  const fs::path out(req.out);
  const fs::path dir = out.has_parent_path() ? out.parent_path() : fs::path(".");
  if (!dir.empty()) fs::create_directories(dir);
  const std::string stem = out.stem().string();
  res.scene_file = (dir / (stem + ".scene.xml")).string();
  res.demo_file = (dir / (stem + ".demo.txt")).string();
  write_built_scene(scene, res.scene_file);
  if (const std::string why = session->differs_from(scene); !why.empty())
    throw gift::InputError("--backend '" + req.backend + "'", "serves another demo scene than ours: " + why,
                           "give the server the same --objects (the same generated objects) and scenario");

  // Scan the demo scene first, robot at home, objects at rest (the teacher
  // starts from the same keyframe).
  auto t0 = Clock::now();
  gift::SceneObjects scan;
  {
    const gift::Status s = session->world().robot().start();
    if (!s.ok()) throw std::runtime_error("demo scene: robot start failed: " + s.message());
    // The views look at the demonstration spot (the scenario's demo.xy, at the
    // default look-at height): a demo set up away from the workspace centre
    // (d3_stir.yaml) is otherwise outside every view.
    PipelineScanOptions camera;
    camera.look_at_W = gift::ViewPlanOptions{}.look_at_W;
    camera.look_at_W->head<2>() = spec.demo_xy_m;
    camera.kinematics = bench_arm_kinematics(spec.demo_scene);
    scan = scan_for_pipeline(session->world(), req.perception, req.objects_dir, camera);
  }
  res.stage_s.push_back({"scan", since(t0)});
  res.scan_warnings = scan.warnings;

  // The skill's judge watches the demonstration too: did the demo itself succeed?
  t0 = Clock::now();
  const TeachResult taught = session->teach(req.teach, res.scene_file);
  res.demo_verdict = session->demo_verdict();
  Demonstration demo = taught.demo;
  demo.scene = res.scene_file;  // the scene beside the skill, on either backend
  // Written also when teaching stopped: what was recorded is kept.
  write_demonstration(res.demo_file, demo);
  if (!taught.status.ok())
    throw std::runtime_error("teaching stopped: " + taught.status.message() + " (the " +
                             std::to_string(demo.poses.size()) + " samples recorded so far are in " + res.demo_file +
                             "; no skill written)");
  res.stage_s.push_back({"teach", since(t0)});
  res.poses = int(taught.demo.poses.size());
  res.demo_duration_s = taught.demo.poses.empty() ? 0.0 : taught.demo.poses.back().t_s;
  res.max_hand_offset_m = taught.max_hand_offset_m;

  // The skill comes from the recording as read back from its file.
  t0 = Clock::now();
  const Demonstration recorded = read_demonstration(res.demo_file);
  gift::SkillBuildOptions build = req.build;
  build.parameters.grasp_force_n = req.teach.grasp_force_n;
  build.parameters.open_width_m = req.teach.open_width_m;
  res.skill = gift::build_skill(to_recording(recorded), scan, spec.skill, build, &res.report);
  res.skill.scenario = spec.file;
  res.skill.perception = req.perception;
  res.stage_s.push_back({"build", since(t0)});
  t0 = Clock::now();
  gift::save_skill(res.skill, req.out);
  res.stage_s.push_back({"save", since(t0)});
  return res;
}

}  // namespace sim
