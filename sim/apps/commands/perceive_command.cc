// gift perceive SCENE [--views N] [--noise on|off] [--out DIR] [--json STATS]
//                [--objects DIR] [--perception camera|oracle] [--seed N] ...
// Renders wrist-camera views in the MuJoCo world, runs the perception
// pipeline (gift/perception/scene_scan.h), writes one mesh per detected
// object and scores them against the model's true geometry.
#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "gift/core/error.h"
#include "gift/mesh/mesh_io.h"
#include "gift/perception/scene_scan.h"
#include "sim/apps/cli_util.h"
#include "sim/apps/commands/commands.h"
#include "sim/backend/mujoco_robot.h"
#include "sim/perception/hold_free_bodies.h"
#include "sim/perception/oracle_scan.h"
#include "sim/perception/scan_evaluation.h"
#include "sim/perception/scene_loader.h"
#include "sim/remote/backend_cli.h"
#include "sim/remote/remote_scene_truth.h"

namespace gift_cli {
namespace {

struct PerceiveArgs {
  std::string scene;
  int views = 4;
  std::string noise = "on";
  std::string out_dir, json_path;
  std::string objects_dir = sim::default_objects_dir();
  std::string perception = "camera";
  std::uint64_t seed = 1;
  double radius_m = 0.40;
  double elevation_deg = 45.0;
  double azimuth_deg = 180.0;
  double arc_deg = 180.0;
  std::string look_at = "0.55 0 0.04";
  bool no_start_view = false;
  std::vector<double> azimuths_deg, elevations_deg;
  int vertices = 2200;
  double voxel_m = 0.002;
  int poisson_depth = gift::PerceptionOptions{}.poisson_depth;
  int poisson_min_depth = gift::PerceptionOptions{}.poisson_min_depth;
  int poisson_max_depth = gift::PerceptionOptions{}.poisson_max_depth;
  double poisson_voxel_m = gift::PerceptionOptions{}.poisson_voxel_m;
  double footprint_band_m = gift::PerceptionOptions{}.footprint_band_m;
  int threads = 2;
  double settle_s = 0.0;
  bool hold_objects = true;
  std::string view_ik = "on";
  int repeat = 1;
  int rescan_cut = gift::ScanOptions{}.rescan_cut_objects;
  int rescan_far = gift::ScanOptions{}.rescan_far_sides;
  bool remesh_all = false;
  bool views_given = false;
  bool noise_given = false, seed_given = false;
  sim::BackendArgs backend;
};

Eigen::Vector3d parse_point(const std::string& text, const std::string& what) {
  std::istringstream in(text);
  Eigen::Vector3d p;
  std::string extra;
  if (!(in >> p.x() >> p.y() >> p.z()) || (in >> extra) || !p.allFinite()) {
    throw gift::InputError(what + " '" + text + "'", "must be three numbers \"x y z\" (m)");
  }
  return p;
}

// The object's fused cloud with its normals: ASCII PLY, x y z nx ny nz.
void write_oriented_ply(const std::string& path, const gift::PerceivedObject& o) {
  std::ofstream out(path);
  if (!out) throw gift::InputError("--out '" + path + "'", "cannot be written");
  out << "ply\nformat ascii 1.0\nelement vertex " << o.points_W.cols()
      << "\nproperty float x\nproperty float y\nproperty float z\nproperty float nx\nproperty float ny\n"
         "property float nz\nend_header\n";
  for (Eigen::Index i = 0; i < o.points_W.cols(); ++i)
    out << o.points_W(0, i) << ' ' << o.points_W(1, i) << ' ' << o.points_W(2, i) << ' ' << o.normals_W(0, i)
        << ' ' << o.normals_W(1, i) << ' ' << o.normals_W(2, i) << '\n';
}

// The machine's 1-minute load average (timings are inflated on a loaded machine).
double load_average() {
  double l[1] = {0.0};
  return getloadavg(l, 1) == 1 ? l[0] : -1.0;
}

void run_perceive(const PerceiveArgs& args) {
  if (args.noise != "on" && args.noise != "off")
    throw gift::InputError("--noise '" + args.noise + "'", "must be on or off");
  if (args.perception != "camera" && args.perception != "oracle")
    throw gift::InputError("--perception '" + args.perception + "'", "must be camera or oracle");
  gift::ScanOptions scan_options;
  scan_options.views.views = args.views;
  scan_options.views.radius_m = args.radius_m;
  scan_options.views.elevation_deg = args.elevation_deg;
  scan_options.views.azimuth_centre_deg = args.azimuth_deg;
  scan_options.views.arc_deg = args.arc_deg;
  scan_options.views.look_at_W = parse_point(args.look_at, "--look-at");
  scan_options.views.include_start_view = !args.no_start_view;
  // --views N: N views spread over the arc; else the explicit or default azimuths.
  if (!args.azimuths_deg.empty()) {
    scan_options.views.azimuths_deg = args.azimuths_deg;
  } else if (args.views_given) {
    scan_options.views.azimuths_deg.clear();
  }
  scan_options.views.elevations_deg = args.elevations_deg;
  scan_options.perception.target_vertices = args.vertices;
  scan_options.perception.voxel_m = args.voxel_m;
  scan_options.perception.poisson_depth = args.poisson_depth;
  scan_options.perception.poisson_min_depth = args.poisson_min_depth;
  scan_options.perception.poisson_max_depth = args.poisson_max_depth;
  scan_options.perception.poisson_voxel_m = args.poisson_voxel_m;
  scan_options.perception.footprint_band_m = args.footprint_band_m;
  scan_options.perception.threads = args.threads;
  gift::plan_views(scan_options.views);  // checks the view options before any work
  if (args.rescan_cut < 0) throw gift::InputError("--rescan-cut " + std::to_string(args.rescan_cut), "must be >= 0");
  scan_options.rescan_cut_objects = args.rescan_cut;
  if (args.rescan_far < 0) throw gift::InputError("--rescan-far " + std::to_string(args.rescan_far), "must be >= 0");
  scan_options.rescan_far_sides = args.rescan_far;
  scan_options.remesh_looked_at_only = !args.remesh_all;
  if (args.view_ik != "on" && args.view_ik != "off")
    throw gift::InputError("--view-ik '" + args.view_ik + "'", "must be on or off");
  if (args.view_ik == "on") {
    scan_options.kinematics = sim::bench_arm_kinematics(args.scene);
    if (!scan_options.kinematics)
      note("perceive: no models/iiwa14_pg70.urdf beside the scene: view rolls without IK (--view-ik off)");
  }

  const auto t_total = std::chrono::steady_clock::now();
  note("perceive: loading " + args.scene);
  const sim::ModelPtr model = sim::load_scene(args.scene, args.objects_dir);
  sim::MujocoRobotOptions robot_options;
  robot_options.depth_noise.enabled = args.noise == "on";
  robot_options.depth_noise.seed = args.seed;
  // The robot: MuJoCo here, or a `gift sim serve SCENE --objects DIR` (then
  // `model` is our copy of the same scene, for the truth geometry only; the
  // free bodies' state comes from the server, sim.placed).
  std::unique_ptr<gift::RobotInterface> robot_owner;
  sim::MujocoRobot* local = nullptr;
  gift::remote::RemoteRobot* remote = nullptr;
  std::unique_ptr<mjData, void (*)(mjData*)> truth_data(nullptr, mj_deleteData);
  if (args.backend.backend == "sim") {
    auto r = std::make_unique<sim::MujocoRobot>(model, robot_options);
    local = r.get();
    robot_owner = std::move(r);
  } else if (sim::is_remote_backend(args.backend.backend)) {
    gift::remote::ClientOptions co;
    co.keys_dir = args.backend.keys_dir;
    auto r = std::make_unique<gift::remote::RemoteRobot>(args.backend.backend, co);
    remote = r.get();
    robot_owner = std::move(r);
    truth_data.reset(mj_makeData(model.get()));
    // Our --noise/--seed go to the server's camera (sim.depth_noise: its
    // robot is rebuilt with them, as ours would be here), so the frames are
    // the in-process ones. A real camera has its own noise: there they are refused.
    if (remote->welcome().value("sim_extension", 0) >= 1) {
      gift::remote::Message req, reply;
      req.type = uint16_t(gift::remote::MessageType::kSimDepthNoise);
      req.header = {{"enabled", args.noise == "on"}, {"seed", args.seed}};
      gift::Status s = remote->call(req, reply, remote->options().link_timeout_s);
      if (s.ok()) s = gift::remote::get_status(reply.header);
      if (!s.ok())
        throw gift::InputError("--backend '" + args.backend.backend + "'",
                               "cannot take our depth noise (--noise " + args.noise + " --seed " +
                                   std::to_string(args.seed) + "): " + s.message(),
                               "serve a plain scene: gift sim serve SCENE --objects DIR");
      note("perceive: robot " + args.backend.backend + ", its depth noise set to ours (--noise " + args.noise +
           " --seed " + std::to_string(args.seed) + ")");
    } else if (args.noise_given || args.seed_given) {
      throw gift::InputError("--noise / --seed", "apply to the simulated camera only; " + args.backend.backend +
                                                     " is not a simulator (no sim extension)",
                             "leave them out with a real camera");
    } else {
      note("perceive: robot " + args.backend.backend + " (its camera's own noise)");
    }
  } else {
    throw gift::InputError("--backend '" + args.backend.backend + "'", "is neither sim nor a ZeroMQ endpoint",
                           "give sim or tcp://HOST:PORT of a `gift sim serve SCENE --objects DIR`");
  }
  gift::RobotInterface& robot = *robot_owner;
  // The true state for the oracle: the robot's own data, or ours synced from the server.
  const auto truth_state = [&]() -> const mjData* {
    if (local) {
      mj_forward(model.get(), local->data());
      return local->data();
    }
    sim::sync_free_bodies(*remote, model.get(), truth_data.get());
    return truth_data.get();
  };
  const gift::Status started = robot.start();
  if (!started.ok()) throw std::runtime_error("robot start: " + started.message());
  // Let the objects settle from the keyframe before looking (robot time).
  if (args.settle_s > 0) {
    const gift::Status settled = robot.wait(args.settle_s);
    if (!settled.ok()) throw std::runtime_error("robot wait: " + settled.message());
  }
  const mjData* before_state = truth_state();
  if (args.hold_objects && local) sim::hold_free_bodies(*local);  // a static scene for the scan
  if (remote) {
    const gift::Status held = sim::remote_hold_objects(*remote, args.hold_objects);
    if (!held.ok()) throw std::runtime_error("sim.hold_objects: " + held.message());
  }
  const gift::SceneScan truth_before = sim::oracle_scan(model.get(), before_state);

  gift::SceneScan scan;
  if (args.perception == "oracle") {
    scan = truth_before;
  } else {
    note("perceive: scanning with " + std::to_string(args.views) + " views" +
         (args.no_start_view ? "" : " + the start view") + ", noise " + args.noise);
    if (args.repeat < 1) throw gift::InputError("--repeat " + std::to_string(args.repeat), "must be >= 1");
    scan_options.keep_views = args.repeat > 1;
    scan = gift::scan_scene(robot, scan_options);
  }
  const double total_s = seconds_since(t_total);
  // --repeat N: process_views N - 1 more times on the same frames; medians
  // of the pipeline's own time per step (a benchmark, printed, never judged).
  if (args.repeat > 1 && !scan.views.empty()) {
    std::vector<gift::SceneScan> runs;
    for (int r = 1; r < args.repeat; ++r) runs.push_back(gift::process_views(scan.views, scan_options.perception));
    auto median = [](std::vector<double> v) {
      std::sort(v.begin(), v.end());
      return v.empty() ? 0.0 : (v.size() % 2 ? v[v.size() / 2] : 0.5 * (v[v.size() / 2 - 1] + v[v.size() / 2]));
    };
    std::vector<double> wall{scan.process_s}, cpu{scan.process_cpu_s};
    for (const auto& r : runs) wall.push_back(r.process_s), cpu.push_back(r.process_cpu_s);
    std::string steps;
    char buf[96];
    for (const auto& [name, unused] : runs.front().step_s) {
      std::vector<double> v;
      for (const auto& r : runs)
        for (const auto& [n, sec] : r.step_s)
          if (n == name) v.push_back(sec);
      std::snprintf(buf, sizeof buf, " %s %.3f", name.c_str(), median(v));
      steps += buf;
    }
    std::snprintf(buf, sizeof buf, "perceive: --repeat %d: process_s median %.3f, process_cpu_s median %.3f;",
                  args.repeat, median(wall), median(cpu));
    note(buf + std::string(" steps (median of the repeats, s):") + steps);
    scan.views.clear();
  }
  for (const std::string& w : scan.warnings) note("perceive: warning: " + w);
  {
    std::string steps = "perceive: process steps (s):";
    char buf[64];
    for (const auto& [name, s] : scan.step_s) {
      std::snprintf(buf, sizeof buf, " %s %.3f", name.c_str(), s);
      steps += buf;
    }
    note(steps);
  }
  for (const gift::PerceivedObject& o : scan.objects) {
    std::string line = "perceive: " + o.label + ":";
    for (const std::string& n : o.notes) line += " " + n + ";";
    note(line);
  }
  note("perceive: " + std::to_string(scan.objects.size()) + " objects from " +
       std::to_string(scan.views_used) + " views");

  // Truth after the scan (the objects must not have moved).
  const gift::SceneScan truth = sim::oracle_scan(model.get(), truth_state());
  double moved_m = 0.0;
  for (size_t i = 0; i < truth.objects.size() && i < truth_before.objects.size(); ++i) {
    const double d = (truth.objects[i].X_WO.translation() - truth_before.objects[i].X_WO.translation()).norm();
    moved_m = std::max(moved_m, d);
    if (d > 0.001) {
      char buf[160];
      std::snprintf(buf, sizeof buf, "perceive: warning: %s moved %.1f mm during the scan",
                    truth.objects[i].label.c_str(), 1000 * d);
      note(buf);
    }
  }
  const sim::ScanEvaluation ev = sim::evaluate_scan(scan, truth);

  if (!args.out_dir.empty()) {
    std::filesystem::create_directories(args.out_dir);
    for (size_t i = 0; i < scan.objects.size(); ++i)
    {
      gift::write_mesh(scan.objects[i].mesh_W, args.out_dir + "/object_" + std::to_string(i) + ".ply");
      write_oriented_ply(args.out_dir + "/object_" + std::to_string(i) + "_cloud.ply", scan.objects[i]);
    }
    // The true surfaces at the end of the scan, for comparison.
    for (const gift::PerceivedObject& o : truth.objects) gift::write_mesh(o.mesh_W, args.out_dir + "/truth_" + o.label + ".ply");
  }

  std::printf("objects_present %d\nobjects_detected %d\nobjects_matched %d\nspurious %d\nmissed %d\n",
              ev.objects_present, ev.objects_detected, ev.objects_matched, ev.spurious, ev.missed);
  std::printf("chamfer_mean_mm %.3f\nchamfer_p95_mm %.3f\n", 1000 * ev.chamfer_mean_m, 1000 * ev.chamfer_p95_m);
  std::printf("render_s %.3f\nprocess_s %.3f\ntotal_s %.3f\nprocess_cpu_s %.3f  (load average %.1f)\n",
              scan.render_s, scan.process_s, total_s, scan.process_cpu_s, load_average());
  for (const sim::MatchedObject& m : ev.matches) {
    const gift::PerceivedObject& o = scan.objects[size_t(m.detected)];
    std::printf("object_%d = %s  vertices %d  centroid_error_mm %.2f  chamfer_mean_mm %.2f  p95_mm %.2f  "
                "size_mm %.1f %.1f %.1f (true %.1f %.1f %.1f)\n",
                m.detected, m.truth_label.c_str(), o.mesh_W.num_vertices(), 1000 * m.centroid_error_m,
                1000 * m.chamfer_mean_m, 1000 * m.chamfer_p95_m, 1000 * m.size_detected_m.x(),
                1000 * m.size_detected_m.y(), 1000 * m.size_detected_m.z(), 1000 * m.size_true_m.x(),
                1000 * m.size_true_m.y(), 1000 * m.size_true_m.z());
  }

  if (!args.json_path.empty()) {
    auto num = [](double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr); };
    nlohmann::json objects = nlohmann::json::array();
    for (size_t i = 0; i < scan.objects.size(); ++i) {
      const gift::PerceivedObject& o = scan.objects[i];
      const Eigen::Vector3d p = o.X_WO.translation();
      const Eigen::Quaterniond q = o.X_WO.rotation();
      nlohmann::json j = {{"label", o.label},
                          {"file", args.out_dir.empty() ? "" : "object_" + std::to_string(i) + ".ply"},
                          {"vertices", o.mesh_W.num_vertices()},
                          {"points", o.points_W.cols()},
                          {"measured_points", o.measured_points},
                          {"X_WO", {p.x(), p.y(), p.z(), q.w(), q.x(), q.y(), q.z()}},
                          {"size_m", {o.size_m.x(), o.size_m.y(), o.size_m.z()}},
                          {"cut_by_border", o.cut_by_border},
                          {"views_seeing", o.views_seeing},
                          {"views_cut", o.views_cut},
                          {"warnings", o.warnings}};
      for (const sim::MatchedObject& m : ev.matches) {
        if (m.detected != int(i)) continue;
        j["truth"] = m.truth_label;
        j["centroid_error_mm"] = 1000 * m.centroid_error_m;
        j["chamfer_mean_mm"] = 1000 * m.chamfer_mean_m;
        j["chamfer_p95_mm"] = 1000 * m.chamfer_p95_m;
        j["size_true_m"] = {m.size_true_m.x(), m.size_true_m.y(), m.size_true_m.z()};
      }
      objects.push_back(j);
    }
    const Eigen::Vector4d& pl = scan.table_plane_W;
    nlohmann::json j = {{"scene", args.scene},
                        {"backend", args.backend.backend},
                        {"perception", args.perception},
                        {"noise", args.noise == "on"},
                        {"seed", args.seed},
                        {"views_planned", args.views},
                        {"views_used", scan.views_used},
                        {"objects_present", ev.objects_present},
                        {"objects_detected", ev.objects_detected},
                        {"objects_matched", ev.objects_matched},
                        {"spurious", ev.spurious},
                        {"missed", ev.missed},
                        {"missed_labels", ev.missed_labels},
                        {"chamfer_mean_mm", num(1000 * ev.chamfer_mean_m)},
                        {"chamfer_p95_mm", num(1000 * ev.chamfer_p95_m)},
                        {"render_s", scan.render_s},
                        {"process_s", scan.process_s},
                        {"process_cpu_s", scan.process_cpu_s},
                        {"load_average_1min", load_average()},
                        {"total_s", total_s},
                        {"step_s", [&] {
                           nlohmann::json steps = nlohmann::json::object();
                           for (const auto& [name, s] : scan.step_s) steps[name] = s;
                           return steps;
                         }()},
                        {"objects_moved_mm", 1000 * moved_m},
                        {"table_plane_W", {pl[0], pl[1], pl[2], pl[3]}},
                        {"warnings", scan.warnings},
                        {"objects", objects}};
    std::ofstream out(args.json_path);
    if (!out) throw gift::InputError("--json '" + args.json_path + "'", "cannot be written");
    out << j.dump(2) << '\n';
  }
}

}  // namespace

void add_perceive_command(CLI::App& root) {
  auto args = std::make_shared<PerceiveArgs>();
  CLI::App* cmd = root.add_subcommand(
      "perceive",
      "Scan a scene with the wrist depth camera (views planned around the look-at point,\n"
      "reached by the simulated robot), fuse, remove the table, cluster, mesh each object\n"
      "(screened Poisson + repair + remeshing) and score the meshes against the true\n"
      "geometry: objects_present/detected, chamfer_mean_mm/p95_mm, render_s/process_s/total_s.\n"
      "Progress and warnings go to stderr. --backend tcp://HOST:PORT: the robot and camera of a\n"
      "`gift sim serve SCENE --objects DIR` (same scene; our --noise/--seed set its camera's noise); the truth for the figures\n"
      "from its free bodies' poses (sim extension) on our copy of the scene.");
  cmd->add_option("scene", args->scene, "MJCF scene (e.g. scenes/clutter.xml)")->required();
  cmd->add_option("--views", args->views,
                  "N views spread over the azimuth arc (default: 4 views at azimuths 90,135,225,270)")
      ->capture_default_str();
  cmd->add_option("--noise", args->noise, "depth noise model on|off")->capture_default_str();
  cmd->add_option("--out", args->out_dir, "write object_<i>.ply (world frame, m) here");
  cmd->add_option("--json", args->json_path, "write the figures as JSON here");
  cmd->add_option("--objects", args->objects_dir,
                  "generated objects directory for the scene's meshes (default: this build's)")
      ->capture_default_str();
  cmd->add_option("--perception", args->perception,
                  "camera (the pipeline) or oracle (true geometry: an ablation)")
      ->capture_default_str();
  cmd->add_option("--seed", args->seed, "depth noise seed")->capture_default_str();
  cmd->add_option("--radius", args->radius_m, "camera distance from the look-at point (m)")->capture_default_str();
  cmd->add_option("--elevation", args->elevation_deg, "view elevation above horizontal (deg)")->capture_default_str();
  cmd->add_option("--azimuth", args->azimuth_deg, "centre of the views' azimuth arc (deg; 180 = robot side)")
      ->capture_default_str();
  cmd->add_option("--arc", args->arc_deg, "azimuth arc the views spread over (deg; 360 = full circle)")
      ->capture_default_str();
  cmd->add_option("--azimuths", args->azimuths_deg, "explicit view azimuths (deg, comma separated; replaces --views)")
      ->delimiter(',');
  cmd->add_option("--elevations", args->elevations_deg, "per-view elevations (deg, comma separated)")
      ->delimiter(',');
  cmd->add_option("--look-at", args->look_at, "look-at point \"x y z\" (m, world)")->capture_default_str();
  cmd->add_flag("--no-start-view", args->no_start_view, "do not use the view at the start (home) pose");
  cmd->add_option("--vertices", args->vertices, "target vertices per object mesh (0 = Poisson's own)")
      ->capture_default_str();
  cmd->add_option("--voxel", args->voxel_m, "fusion voxel edge (m)")->capture_default_str();
  cmd->add_option("--poisson-depth", args->poisson_depth, "Poisson octree depth")->capture_default_str();
  cmd->add_option("--poisson-min-depth", args->poisson_min_depth, "depth the Poisson octree is complete to")
      ->capture_default_str();
  cmd->add_option("--poisson-max-depth", args->poisson_max_depth,
                  "a Poisson surface mostly far from the data is redone one depth finer, up to this (then: convex hull)")
      ->capture_default_str();
  cmd->add_option("--poisson-voxel", args->poisson_voxel_m, "Poisson input thinned to one point per voxel (m; 0 = all)")
      ->capture_default_str();
  cmd->add_option("--footprint-band", args->footprint_band_m,
                  "points this high above the table clearance (m) give the footprint the bottom is closed under")
      ->capture_default_str();
  cmd->add_option("--settle", args->settle_s, "robot time (s) the scene settles before the scan")
      ->capture_default_str();
  cmd->add_option("--hold-objects", args->hold_objects,
                  "hold the free objects still during the scan (true|false)")
      ->capture_default_str();
  cmd->add_option("--view-ik", args->view_ik,
                  "choose each view's camera roll by the arm's IK (models/iiwa14_pg70.urdf beside the scene) "
                  "and move there in joint space (on|off; off: the roll nearest the start, TCP motion)")
      ->capture_default_str();
  cmd->add_option("--rescan-cut", args->rescan_cut,
                  "objects cut by the image border in most views looked at again from farther away (at most N; 0 = off)")
      ->capture_default_str();
  cmd->add_option("--rescan-far", args->rescan_far,
                  "objects whose far side and the table behind it no view saw looked at from beyond it (at most N; 0 = off)")
      ->capture_default_str();
  cmd->add_flag("--remesh-all", args->remesh_all,
               "after far-side looks mesh every object again from all views (default: only the objects a far-side "
               "view was aimed at; the others keep their first-look mesh; after a border-cut look all are meshed "
               "again either way)");
  cmd->add_option("--repeat", args->repeat,
                  "benchmark: run the processing N times on the captured frames, print medians (stderr)")
      ->capture_default_str();
  cmd->add_option("--threads", args->threads, "objects meshed in parallel")->capture_default_str();
  sim::add_backend_options(cmd, args->backend);
  cmd->callback([args, cmd] {
    args->views_given = cmd->count("--views") > 0;
    args->noise_given = cmd->count("--noise") > 0;
    args->seed_given = cmd->count("--seed") > 0;
    run_perceive(*args);
  });
}

}  // namespace gift_cli
