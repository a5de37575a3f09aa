// `gift demo record`: scenario -> demonstration -> skill.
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
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "gift/skill/skill.h"
#include "gift/skill/skill_builder.h"
#include "sim/demo/kinesthetic_teacher.h"
#include "sim/scenario/skill_judge.h"

namespace sim {

struct DemoRecordRequest {
  std::string scenario;            // scenarios/*.yaml
  std::string objects_dir;         // <build>/objects
  std::string out;                 // skill JSON path
  std::string perception = "camera";  // "camera" | "oracle"
  TeachOptions teach;
  gift::SkillBuildOptions build;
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
};

// Throws gift::InputError for bad input (scenario, objects, a demonstration
// the builder rejects) and std::runtime_error if the teaching fails.
DemoRecordResult record_demo(const DemoRecordRequest& request);

// sim::Demonstration -> the builder's robot-agnostic recording.
gift::DemoRecording to_recording(const Demonstration& demo);

}  // namespace sim
