#include "sim/pipeline/demo_record.h"

#include <chrono>
#include <filesystem>
#include <memory>
#include <stdexcept>

#include "gift/core/error.h"
#include "gift/skill/skill_file.h"
#include "sim/pipeline/pipeline_scan.h"
#include "sim/scenario/scenario_spec.h"
#include "sim/scenario/scene_builder.h"
#include "sim/scenario/skill_judge.h"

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

DemoRecordResult record_demo(const DemoRecordRequest& req) {
  namespace fs = std::filesystem;
  DemoRecordResult res;
  const ScenarioSpec spec = load_scenario(req.scenario);
  const BuiltScene scene = build_demo_scene(spec, req.objects_dir);
  const fs::path out(req.out);
  const fs::path dir = out.has_parent_path() ? out.parent_path() : fs::path(".");
  if (!dir.empty()) fs::create_directories(dir);
  const std::string stem = out.stem().string();
  res.scene_file = (dir / (stem + ".scene.xml")).string();
  res.demo_file = (dir / (stem + ".demo.txt")).string();
  write_built_scene(scene, res.scene_file);

  // Scan the demo scene first, robot at home, objects at rest (the teacher
  // starts from the same keyframe).
  auto t0 = Clock::now();
  gift::SceneObjects scan;
  {
    MujocoRobot robot(scene.model, req.teach.robot);
    const gift::Status s = robot.start();
    if (!s.ok()) throw std::runtime_error("demo scene: robot start failed: " + s.message());
    scan = scan_for_pipeline(robot, scene, req.perception, req.objects_dir);
  }
  res.stage_s.push_back({"scan", since(t0)});
  res.scan_warnings = scan.warnings;

  // The skill's judge watches the demonstration too: did the demo itself succeed?
  t0 = Clock::now();
  std::unique_ptr<SkillJudge> judge = make_judge(spec, scene, spec.demo_object, req.objects_dir);
  TeachOptions teach_options = req.teach;
  teach_options.observer = [&judge](const mjModel* m, mjData* d) { judge->observe(m, d); };
  const TeachResult taught = teach(res.scene_file, spec.hand_path, teach_options);
  res.demo_verdict = judge->verdict();
  if (!taught.status.ok()) throw std::runtime_error("teaching stopped: " + taught.status.message());
  write_demonstration(res.demo_file, taught.demo);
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
