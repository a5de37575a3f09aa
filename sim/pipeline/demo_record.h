// `gift demo record`: scenario -> demonstration -> skill, in process or
// through a remote robot (docs/remote-protocol.md "Teach mode").
//
// The scenario's demo scene (skillsim's build_demo_scene) is written beside
// the skill (<stem>.scene.xml) so the kinesthetic teacher (sim/demo) can
// record in it: the simulated hand drags the compliant arm along the
// scenario's hand path, the robot records the TCP from forward kinematics
// (<stem>.demo.txt, sim/demo/demonstration.h). The demo scene is scanned
// (before the hand moves, robot at home) with the camera or, as an
// ablation, the oracle, and gift::build_skill turns recording + scan into
// the skill file. The skill never comes from the hand path directly: only
// what the robot recorded goes in.
//
// Remote (request.backend = an endpoint): the robot is put in teach mode
// (hand guiding) and samples its own state at rate_hz on its clock; the
// client records the streamed samples into the same Demonstration. On a
// `gift sim serve` the person is the simulated hand of the scenario
// (sim.teach names the scenario); the scan goes through the backend as an
// imitation's does. Same scenario, same server build: the same skill file.
#pragma once

#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "gift/remote/remote_robot.h"
#include "gift/skill/skill.h"
#include "gift/skill/skill_builder.h"
#include "sim/demo/kinesthetic_teacher.h"
#include "sim/pipeline/trial_world.h"
#include "sim/scenario/scenario_spec.h"
#include "sim/scenario/skill_judge.h"

namespace sim {

struct DemoRecordRequest {
  std::string scenario;            // scenarios/*.yaml
  std::string objects_dir;         // <build>/objects
  std::string out;                 // skill JSON path
  std::string perception = "camera";  // "camera" | "oracle"
  TeachOptions teach;
  gift::SkillBuildOptions build;
  std::string backend = "sim";     // "sim" (MuJoCo here) or tcp://HOST:PORT (teach mode of a remote robot)
  gift::remote::ClientOptions remote;  // remote only: keys
};

struct DemoRecordResult {
  gift::Skill skill;
  gift::SkillBuildReport report;
  std::string demo_file, scene_file;
  int poses = 0;
  double demo_duration_s = 0.0;
  double max_hand_offset_m = 0.0;
  std::vector<std::pair<std::string, double>> stage_s;  // wall seconds: teach, scan, build, save
  std::vector<std::string> scan_warnings;
  Verdict demo_verdict;            // the skill's judge on the demonstration itself
  std::string backend = "sim";
};

// A scenario's demo scene in process, owning everything: build_demo_scene,
// a MujocoRobot on it (the scan; not started) and, per teach(), the
// teaching model (the scene plus the simulated hand, load_teaching_model_xml
// of scene.xml) with a fresh judge of the demo object watching it. The
// served world of sim.teach on a `gift sim serve` is one of these.
struct MujocoDemo {
  // Throws gift::InputError like build_demo_scene / make_judge.
  MujocoDemo(const ScenarioSpec& spec, const std::string& objects_dir, const MujocoRobotOptions& robot_options = {});
  ScenarioSpec spec;
  std::string objects_dir;
  BuiltScene scene;
  std::unique_ptr<MujocoRobot> robot;        // on scene.model: the scan
  std::unique_ptr<SkillJudge> judge;         // of the last teach()
  std::unique_ptr<MujocoTrialWorld> world;   // robot + scene + judge: hold_objects, placed, verdict
  // The hand drags the compliant arm along spec.hand_path from the demo
  // scene's initial state (home keyframe: every teach() starts there);
  // options.observer runs after the judge's observer.
  TeachResult teach(const TeachOptions& options, const std::string& scene_label);
};

// Where record_demo records: in process, or a remote robot's teach mode.
class DemoSession {
 public:
  virtual ~DemoSession() = default;
  // The demo scene as the scan sees it: robot(), hold_objects, placed.
  virtual TrialWorld& world() = 0;
  // The hand-guided recording (rate_hz, person options, progress). Throws
  // std::runtime_error when the link is lost.
  virtual TeachResult teach(const TeachOptions& options, const std::string& scene_label) = 0;
  // The skill's judge on the last recording.
  virtual Verdict demo_verdict() = 0;
  // Why the robot's demo scene is not `scene` (our copy), "" when it is.
  virtual std::string differs_from(const BuiltScene& scene) { (void)scene; return ""; }
};

// Throws gift::InputError for bad input (scenario, objects, a demonstration
// the builder rejects) and std::runtime_error if the teaching fails.
DemoRecordResult record_demo(const DemoRecordRequest& request);

// backend "sim": a MujocoDemo; an endpoint: sim/remote/remote_demo.h.
std::unique_ptr<DemoSession> make_demo_session(const DemoRecordRequest& request, const ScenarioSpec& spec);

// sim::Demonstration -> the builder's robot-agnostic recording.
gift::DemoRecording to_recording(const Demonstration& demo);

}  // namespace sim
