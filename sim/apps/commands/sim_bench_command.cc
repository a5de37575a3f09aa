// gift sim bench [--scene SCENE] [--object BODY] [--repeats N] [--json OUT]
// Workloads: sim/backend/backend_bench.h.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <memory>
#include <vector>

#include <nlohmann/json.hpp>

#include "gift/core/error.h"
#include "sim/apps/cli_util.h"
#include "sim/apps/commands/commands.h"
#include "sim/backend/backend_bench.h"
#include "sim/camera/depth_camera.h"
#include "sim/world/mjcf_model.h"

namespace gift_cli {
namespace {

struct SimBenchArgs {
  std::string scene = std::string(GIFT_SOURCE_DIR) + "/scenes/table.xml";
  std::string object = "object";
  int repeats = 3;
  std::string json_path;
};

void require_ok(const gift::Status& s, const char* workload) {
  if (!s.ok()) throw std::runtime_error(std::string("workload '") + workload + "' failed: " + s.message());
}

bool same_state(const mjModel* m, const mjData* a, const mjData* b) {
  return a->time == b->time && std::memcmp(a->qpos, b->qpos, sizeof(mjtNum) * m->nq) == 0 &&
         std::memcmp(a->qvel, b->qvel, sizeof(mjtNum) * m->nv) == 0 &&
         std::memcmp(a->act, b->act, sizeof(mjtNum) * m->na) == 0 &&
         std::memcmp(a->ctrl, b->ctrl, sizeof(mjtNum) * m->nu) == 0 &&
         std::memcmp(a->qacc_warmstart, b->qacc_warmstart, sizeof(mjtNum) * m->nv) == 0;
}

void run_sim_bench(const SimBenchArgs& args) {
  if (args.repeats < 1) throw gift::InputError("--repeats", "must be at least 1");
  const sim::ModelPtr model = sim::load_mjcf_file(args.scene);
  sim::BackendBenchResult r;
  r.timestep_s = model->opt.timestep;

  std::vector<double> rtf_free, rtf_contact, rtf_free_cpu, rtf_contact_cpu, slip;
  for (int k = 0; k < args.repeats; ++k) {
    note("sim bench: free motion " + std::to_string(k + 1) + "/" + std::to_string(args.repeats));
    sim::Rtf rtf;
    require_ok(sim::run_free_workload(model, &rtf), "free");
    rtf_free.push_back(rtf.wall);
    rtf_free_cpu.push_back(rtf.cpu);
    note("sim bench: holding and shaking the block " + std::to_string(k + 1) + "/" +
         std::to_string(args.repeats));
    double s_mm = 0.0;
    require_ok(sim::run_contact_workload(model, args.object, &rtf, &s_mm), "contact");
    rtf_contact.push_back(rtf.wall);
    rtf_contact_cpu.push_back(rtf.cpu);
    slip.push_back(s_mm);
  }
  r.rtf_free = {median(rtf_free), median(rtf_free_cpu)};
  r.rtf_contact = {median(rtf_contact), median(rtf_contact_cpu)};
  r.slip_mm = median(slip);

  note("sim bench: steady-state tracking");
  require_ok(sim::run_tracking_workload(model, &r.track_err_mm, &r.track_err_deg), "tracking");

  note("sim bench: determinism (two identical contact runs)");
  {
    sim::MujocoRobot a(model), b(model);
    sim::Rtf rtf;
    double s_mm = 0.0;
    require_ok(sim::run_contact_workload(model, args.object, &rtf, &s_mm, &a), "determinism");
    require_ok(sim::run_contact_workload(model, args.object, &rtf, &s_mm, &b), "determinism");
    r.deterministic = same_state(model.get(), a.data(), b.data());
  }

  note("sim bench: depth render 640x480");
  try {
    sim::DepthCamera camera(model, "wrist_camera");
    std::unique_ptr<mjData, void (*)(mjData*)> d(mj_makeData(model.get()), mj_deleteData);
    const int key = mj_name2id(model.get(), mjOBJ_KEY, "home");
    if (key >= 0) mj_resetDataKeyframe(model.get(), d.get(), key);
    mj_forward(model.get(), d.get());
    r.render_depth_ms = sim::median_depth_render_ms(camera, *d, 20);
  } catch (const std::exception& e) {
    r.render_error = e.what();
  }

  auto mark = [](bool ok) { return ok ? "ok" : "MISSED"; };
  std::printf("sim benchmark: scene %s, timestep %.4f s, MuJoCo %s (medians of %d runs)\n",
              args.scene.c_str(), r.timestep_s, sim::mujoco_version().c_str(), args.repeats);
  std::printf("  rtf_free          %9.1f   x real time (wall clock), arm moving, no contact\n",
              r.rtf_free.wall);
  std::printf("  rtf_contact       %9.1f   x real time (wall clock), shaking the held block  target >= 20  %s\n",
              r.rtf_contact.wall, mark(r.rtf_contact.wall >= 20.0));
  std::printf("  rtf_free_cpu      %9.1f   x real time per CPU second of the simulating thread\n",
              r.rtf_free.cpu);
  std::printf("  rtf_contact_cpu   %9.1f   x real time per CPU second (load on the machine aside)\n",
              r.rtf_contact.cpu);
  std::printf("  slip_mm           %9.2f   block displacement in the gripper     target <= 5   %s\n",
              r.slip_mm, mark(r.slip_mm <= 5.0));
  std::printf("  track_err_mm      %9.3f   steady-state TCP position error      target <= 2   %s\n",
              r.track_err_mm, mark(r.track_err_mm <= 2.0));
  std::printf("  track_err_deg     %9.4f   steady-state TCP rotation error      target <= 0.5 %s\n",
              r.track_err_deg, mark(r.track_err_deg <= 0.5));
  if (r.render_depth_ms) {
    std::printf("  render_depth_ms   %9.1f   640x480 depth render (median of 20)  target <= 80  %s\n",
                *r.render_depth_ms, mark(*r.render_depth_ms <= 80.0));
  } else {
    std::printf("  render_depth_ms        null   (%s)\n", r.render_error.c_str());
  }
  std::printf("  deterministic     %9s   two identical runs, bitwise equal states\n",
              r.deterministic ? "true" : "false");

  if (!args.json_path.empty()) {
    nlohmann::json j = {{"scene", args.scene},
                        {"timestep_s", r.timestep_s},
                        {"mujoco", sim::mujoco_version()},
                        {"repeats", args.repeats},
                        {"rtf_free", r.rtf_free.wall},
                        {"rtf_contact", r.rtf_contact.wall},
                        {"rtf_free_cpu", r.rtf_free.cpu},
                        {"rtf_contact_cpu", r.rtf_contact.cpu},
                        {"slip_mm", r.slip_mm},
                        {"track_err_mm", r.track_err_mm},
                        {"track_err_deg", r.track_err_deg},
                        {"render_depth_ms", nullptr},
                        {"deterministic", r.deterministic}};
    if (r.render_depth_ms) j["render_depth_ms"] = *r.render_depth_ms;
    std::ofstream out(args.json_path);
    if (!out) throw gift::InputError("--json '" + args.json_path + "'", "cannot be written");
    out << j.dump(2) << '\n';
  }
  if (!r.deterministic) set_exit_code(kExitFailure);
}

}  // namespace

void add_sim_bench_command(CLI::App& sim) {
  auto args = std::make_shared<SimBenchArgs>();
  CLI::App* cmd = sim.add_subcommand(
      "bench",
      "Backend benchmark: rtf_free, rtf_contact, slip_mm, track_err_mm/deg, render_depth_ms,\n"
      "deterministic (fixed workloads, see sim/backend/backend_bench.h). Exit 1 if not deterministic.");
  cmd->add_option("--scene", args->scene, "bench scene (robot + a free block)")->capture_default_str();
  cmd->add_option("--object", args->object, "the free block's body name")->capture_default_str();
  cmd->add_option("--repeats", args->repeats, "runs of the timed workloads (medians)")
      ->capture_default_str();
  cmd->add_option("--json", args->json_path, "also write the figures as JSON here");
  cmd->callback([args] { run_sim_bench(*args); });
}

}  // namespace gift_cli
