// gift demo record SCENARIO --out SKILL [--objects DIR] [--perception camera|oracle] [--backend sim|ENDPOINT]
#include <cstdio>
#include <memory>

#include "gift/core/error.h"
#include "sim/apps/cli_util.h"
#include "sim/apps/commands/commands.h"
#include "sim/pipeline/demo_record.h"
#include "sim/remote/backend_cli.h"

namespace gift_cli {
namespace {

struct DemoRecordArgs {
  sim::DemoRecordRequest request;
  sim::BackendArgs backend;
};

void run_demo_record(const DemoRecordArgs& a) {
  sim::DemoRecordRequest req = a.request;
  // --backend ENDPOINT: the robot's teach mode (hand guiding; on `gift sim
  // serve` the scenario's simulated hand guides), samples streamed to us.
  req.backend = a.backend.backend;
  req.remote.keys_dir = a.backend.keys_dir;
  if (req.backend != "sim" && !sim::is_remote_backend(req.backend))
    throw gift::InputError("--backend '" + req.backend + "'", "is neither sim nor a ZeroMQ endpoint",
                           "give sim or tcp://HOST:PORT of a `gift sim serve --scenarios DIR --objects DIR`");
  req.teach.progress = [](double t, double total) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "demo record: teaching %.0f / %.1f s", t, total);
    note(buf);
  };
  const sim::DemoRecordResult r = sim::record_demo(req);
  const gift::Skill& s = r.skill;
  std::printf("skill: %s (%s, %s)\n", req.out.c_str(), s.name.c_str(), gift::to_string(s.shape));
  std::printf("  backend         %s\n", r.backend.c_str());
  std::printf("  demonstration   %s: %d poses, %.2f s, max hand offset %.1f mm\n", r.demo_file.c_str(), r.poses,
              r.demo_duration_s, 1e3 * r.max_hand_offset_m);
  std::printf("  scene           %s\n", r.scene_file.c_str());
  std::printf("  object          %s (%.1f mm from the end-effector), %d vertices\n", s.demo_object.c_str(),
              1e3 * r.report.object_distance_m, s.mesh_W.num_vertices());
  std::printf("  segments        %zu, functions %zu\n", s.segments.size(), s.functions.size());
  std::printf("  demo verdict    %s%s  %s\n", r.demo_verdict.success ? "success" : "FAILED ",
              r.demo_verdict.failure_reason.empty() ? "" : (" (" + r.demo_verdict.failure_reason + ")").c_str(),
              r.demo_verdict.figures.dump().c_str());
  for (const std::string& n : r.report.notes) std::printf("  note            %s\n", n.c_str());
  for (const std::string& w : r.scan_warnings) std::printf("  scan warning    %s\n", w.c_str());
  std::printf("  wall s         ");
  for (const auto& [k, v] : r.stage_s) std::printf(" %s %.2f", k.c_str(), v);
  std::printf(" (loaded machine)\n");
}

}  // namespace

void add_demo_command(CLI::App& root) {
  CLI::App* demo = root.add_subcommand("demo", "Demonstrations: record a skill from a scenario");
  demo->require_subcommand(1);
  auto args = std::make_shared<DemoRecordArgs>();
  args->request.objects_dir = "objects";
  CLI::App* rec = demo->add_subcommand(
      "record",
      "Record the scenario's demonstration (the kinesthetic teacher drags the arm along the\n"
      "scenario's hand path), scan the demo scene and build the skill file SKILL (+ mesh, basis,\n"
      "the recording and the scene beside it). --backend tcp://HOST:PORT: the robot of a\n"
      "`gift sim serve --scenarios DIR --objects DIR` records in its teach mode (the scenario's\n"
      "simulated hand guides it; samples in robot time, streamed here); same skill as in process.");
  rec->add_option("SCENARIO", args->request.scenario, "scenario YAML (scenarios/*.yaml)")->required();
  rec->add_option("--out", args->request.out, "skill JSON to write")->required();
  rec->add_option("--objects", args->request.objects_dir, "generated objects directory (<build>/objects)")
      ->capture_default_str();
  rec->add_option("--perception", args->request.perception, "camera | oracle (true geometry: an ablation)")
      ->capture_default_str();
  sim::add_backend_options(rec, args->backend);
  rec->callback([args] { run_demo_record(*args); });
}

}  // namespace gift_cli
