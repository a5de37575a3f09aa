// One imitation trial on the bench: the single entry point of `gift
// imitate` and of the scenario runner (contract (6) in skill-contract.md).
//
// skill file + scenario + test object + seed -> build_test_scene (the seed
// places the object and the distractors) -> MujocoRobot (started at home,
// sensor noise from the scenario) -> the skill's judge attached -> scan
// (camera, or the oracle ablation) -> gift::imitate (maps, selection,
// transfer, goal, rebuilt + blended paths, executed through the
// RobotInterface) -> the judge's verdict from the physics state.
#pragma once

#include <string>

#include <nlohmann/json.hpp>

#include "sim/scenario/scenario_spec.h"
#include "sim/scenario/skill_judge.h"

namespace gift {
struct Skill;
struct SceneObjects;
struct ImitationOutcome;
}  // namespace gift

namespace sim {

class TrialWorld;
struct MujocoTrial;

// Optional: sees a trial as it runs (the runner's artifacts: depth images,
// transferred functions, execution video; sim/scenario/trial_artifacts.h).
// Must not throw and must not change the physics (same seed, same verdict).
class TrialObserver {
 public:
  virtual ~TrialObserver() = default;
  // Before the robot starts: the world the pipeline runs on, `world` itself or
  // a decorator of it (living as long as the observer). `trial`: the
  // in-process scene, robot and judge; nullptr on a remote backend.
  virtual TrialWorld& observe(TrialWorld& world, MujocoTrial* trial) = 0;
  // After gift::imitate, before the verdict: the scan and the outcome
  // (the functions transferred to the selected object).
  virtual void imitated(const gift::Skill& skill, const gift::SceneObjects& scan,
                        const gift::ImitationOutcome& outcome) = 0;
};

struct ImitationRequest {
  std::string skill_path;
  ScenarioSpec scenario;
  std::string object_name;
  unsigned seed = 0;
  std::string objects_dir;
  std::string perception = "camera";
  std::string map_init = "aligned";  // "aligned" | "descriptors" (gift/pipeline/imitation.h MatchOptions)
  std::string select = "aligned_score";  // "aligned_score" | "score" | "chamfer" (ImitationOptions)
  // Grasp skills: "planner" (gift/grasp on the cloud where the transferred
  // RIF >= delta, with the collision, table, cone and reachability filters) or
  // "fingers" (the two transferred per-finger RIF regions, goal_pose.h).
  std::string grasp = "planner";
  // Grasp skills: the task rebuilt at x_eff^n as "object" (x'_i = x_i x_e* x_eff^n:
  // the held object follows the demo object's motion in W) or "world" (the
  // paper's rigid move x'_i = x_eff^n x_e* x_i, NOTES.md); ImitationOptions::task_rebuild.
  std::string task_rebuild = "object";
  std::string backend = "sim";  // "sim" | tcp://HOST:PORT (sim/remote/robot_factory.h)
  std::string keys_dir;         // remote only: client.key + server.pub ("": $GIFT_KEYS_DIR, ~/.config/gift/keys)
  TrialObserver* observer = nullptr;  // not owned; nullptr = none
};

struct ImitationResult {
  Verdict verdict;                  // success, failure_reason ("" on success), figures
  std::string selected_object;      // the placed object the pipeline chose ("" if none)
  nlohmann::json stage_s;           // {"scene": s, "scan": s, "map": s, "plan": s, "execute": s, "judge": s} wall
  double imitation_time_sim_s = 0.0;  // robot clock from the start to the end of the execution
  nlohmann::json details;           // scores per object, goals, grasp, ICP, notes
};

// Never throws for trial failures (a bad skill file, no placement, a failed
// motion, a planning failure): they are verdicts with a reason. Throws only
// for programming errors.
ImitationResult run_imitation(const ImitationRequest& request);

// The pipeline part on a started trial world (in process or remote):
// scan, maps, selection, transfer, execution, verdict. `placed_at_rest`:
// [{name, X_WO}] of the built scene (details.placed).
ImitationResult run_imitation_in(TrialWorld& world, const ImitationRequest& request,
                                 const nlohmann::json& placed_at_rest);

}  // namespace sim
