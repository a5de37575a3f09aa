// gift imitate SKILL SCENARIO --object NAME [--seed S] [--json OUT] [--objects DIR] [--perception P]
//              [--artifacts DIR]
#include <cstdio>
#include <fstream>
#include <memory>
#include <optional>

#include <nlohmann/json.hpp>

#include "gift/core/error.h"
#include "gift/skill/skill_file.h"
#include "sim/apps/cli_util.h"
#include "sim/apps/commands/commands.h"
#include "sim/pipeline/imitation_run.h"
#include "sim/remote/backend_cli.h"
#include "sim/scenario/trial_artifacts.h"

namespace gift_cli {
namespace {

struct ImitateArgs {
  std::string skill, scenario, object, json_out;
  unsigned seed = 0;
  std::string objects_dir = "objects";
  std::string perception = "camera";
  std::string map_init = "aligned";
  std::string select = "aligned_score";
  std::string task_rebuild = "object";
  std::string grasp = "planner";
  std::string artifacts;  // "" = none
  sim::BackendArgs backend;
};

void run_imitate(const ImitateArgs& a) {
  gift::load_skill(a.skill);  // bad skill files are bad input (exit 2), not trial failures
  sim::ImitationRequest req;
  req.skill_path = a.skill;
  req.scenario = sim::load_scenario(a.scenario);
  req.object_name = a.object;
  req.seed = a.seed;
  req.objects_dir = a.objects_dir;
  req.perception = a.perception;
  req.map_init = a.map_init;
  req.select = a.select;
  req.task_rebuild = a.task_rebuild;
  req.grasp = a.grasp;
  req.backend = a.backend.backend;
  req.keys_dir = a.backend.keys_dir;
  if (req.backend != "sim" && !sim::is_remote_backend(req.backend))
    throw gift::InputError("--backend '" + req.backend + "'", "is neither sim nor a ZeroMQ endpoint",
                           "give sim or tcp://HOST:PORT of a `gift sim serve --scenarios DIR --objects DIR`");
  note("imitate: " + a.object + " seed " + std::to_string(a.seed) + " (" + a.perception + ", backend " +
       req.backend + ")");
  std::optional<sim::TrialArtifacts> artifacts;
  if (!a.artifacts.empty()) {
    artifacts.emplace(sim::trial_artifacts_dir(a.artifacts, a.scenario, a.object, a.seed));
    req.observer = &*artifacts;
  }
  sim::ImitationResult r = sim::run_imitation(req);
  nlohmann::json artifact_files;
  if (artifacts) {
    artifact_files = artifacts->finish();
    r.stage_s["artifacts"] = artifacts->render_s();  // already inside scan / execute: their cost
  }
  nlohmann::json j;
  j["success"] = r.verdict.success;
  j["selected_object"] = r.selected_object;
  j["failure_reason"] = r.verdict.success ? nlohmann::json(nullptr) : nlohmann::json(r.verdict.failure_reason);
  j["stage_s"] = r.stage_s;
  j["figures"] = r.verdict.figures;
  j["imitation_time_sim_s"] = r.imitation_time_sim_s;
  j["details"] = r.details;
  j["skill"] = a.skill;
  j["scenario"] = a.scenario;
  j["object"] = a.object;
  j["seed"] = a.seed;
  if (artifacts) j["artifacts"] = artifact_files;
  if (!a.json_out.empty()) {
    std::ofstream out(a.json_out);
    if (!out) throw gift::InputError("--json '" + a.json_out + "'", "cannot be written");
    out << j.dump(1) << "\n";
  }
  std::printf("imitate %s on %s (seed %u): %s\n", a.skill.c_str(), a.object.c_str(), a.seed,
              r.verdict.success ? "success" : "FAILED");
  if (!r.verdict.success) std::printf("  reason          %s\n", r.verdict.failure_reason.c_str());
  std::printf("  selected        %s\n", r.selected_object.c_str());
  std::printf("  figures         %s\n", r.verdict.figures.dump().c_str());
  std::printf("  stage wall s    %s (loaded machine)\n", r.stage_s.dump().c_str());
  std::printf("  robot time      %.2f s\n", r.imitation_time_sim_s);
  if (artifacts) {
    const nlohmann::json& parts = artifact_files["render_parts_s"];
    std::printf("  artifacts       %s (%.1f s wall: video frames %.1f, encoding %.1f, depth PNGs %.1f, functions %.1f)\n",
                artifacts->dir().c_str(), artifacts->render_s(), parts.value("frames", 0.0), parts.value("encode", 0.0),
                parts.value("depth", 0.0), parts.value("functions", 0.0));
    if (artifact_files["video"].is_string())
      std::printf("  video           %s, %s, %d frames\n", artifact_files["video"].get<std::string>().c_str(),
                  artifact_files["video_codec"].get<std::string>().c_str(), artifact_files["video_frames"].get<int>());
    for (const auto& n : artifact_files["notes"]) std::printf("  artifact note   %s\n", n.get<std::string>().c_str());
  }
  if (!r.verdict.success) set_exit_code(kExitFailure);
}

}  // namespace

void add_imitate_command(CLI::App& root) {
  auto a = std::make_shared<ImitateArgs>();
  CLI::App* cmd = root.add_subcommand(
      "imitate",
      "Run one imitation of SKILL on a test scene of SCENARIO (the seed places the object and\n"
      "the distractors): scan, maps, selection, transfer, goal, rebuilt and blended paths,\n"
      "executed on the simulated robot and judged from the physics. Exit 1 when the trial fails.\n"
      "--backend tcp://HOST:PORT: the same trial on a `gift sim serve --scenarios DIR --objects DIR`\n"
      "(the server builds the scene from the names and the seed and judges it; same numbers).");
  cmd->add_option("SKILL", a->skill, "skill JSON (gift demo record)")->required();
  cmd->add_option("SCENARIO", a->scenario, "scenario YAML")->required();
  cmd->add_option("--object", a->object, "test object name (e.g. button_boxes_01)")->required();
  cmd->add_option("--seed", a->seed, "placement seed")->capture_default_str();
  cmd->add_option("--json", a->json_out, "write the result as JSON");
  cmd->add_option("--objects", a->objects_dir, "generated objects directory (<build>/objects)")->capture_default_str();
  cmd->add_option("--perception", a->perception, "camera | oracle (true geometry: an ablation)")->capture_default_str();
  cmd->add_option("--map-init", a->map_init,
                  "aligned (principal axes + ZoomOut) | descriptors (the paper's WKS fit + ZoomOut)")
      ->capture_default_str();
  cmd->add_option("--select", a->select,
                  "aligned_score (R(C) of the transfer map) | score (R(C) of the paper's fit) | chamfer")
      ->capture_default_str();
  cmd->add_option("--grasp", a->grasp,
                  "grasp skills: planner (gift/grasp on the transferred RIF, filtered) | fingers (the two per-finger RIF regions)")
      ->capture_default_str();
  cmd->add_option("--task-rebuild", a->task_rebuild,
                  "grasp skills: object (the held object follows the demo object's motion in the world) | world (the "
                  "paper's rigid move of the demo path, x'_i = x_eff^n x_e* x_i)")
      ->check(CLI::IsMember({"object", "world"}))
      ->capture_default_str();
  cmd->add_option("--artifacts", a->artifacts,
                  "write DIR/<scenario>/<object>_s<seed>/: the camera scan's depth images (depth_NN.png 16-bit mm,\n"
                  "depth_NN_colour.png; none with --perception oracle), functions.png (demo and transferred RIF/EIF on the selected object),\n"
                  "execution.mp4 (the whole trial from a fixed scene camera, 320x240, 15 frames per simulated s;\n"
                  "MJPG execution.avi if MP4 cannot be written; none with --backend tcp://); JSON: \"artifacts\"");
  sim::add_backend_options(cmd, a->backend);
  cmd->callback([a] { run_imitate(*a); });
}

}  // namespace gift_cli
