// gift grasp CLOUD [--json OUT] [planner options] [--approach "x y z" --theta-deg T]
//            [--table "nx ny nz d"] [--reach]
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <memory>
#include <string>

#include <nlohmann/json.hpp>

#include "gift/core/error.h"
#include "gift/core/pose_text.h"
#include "gift/grasp/grasp_filters.h"
#include "gift/grasp/grasp_planner.h"
#include "gift/grasp/oriented_cloud.h"
#include "gift/grasp/reachability.h"
#include "sim/apps/cli_util.h"
#include "sim/apps/commands/commands.h"

namespace gift_cli {
namespace {

struct GraspArgs {
  std::string cloud, json_path, approach, table;
  double theta_deg = 30.0;
  bool reach = false;
  gift::GraspPlannerOptions planner;
};

Eigen::Vector3d parse_vector(const std::string& text, const std::string& name) {
  const std::vector<double> v = gift::parse_numbers(text, name);
  if (v.size() != 3) throw gift::InputError(name, "needs 3 numbers \"x y z\"");
  return Eigen::Vector3d(v[0], v[1], v[2]);
}

void run_grasp(const GraspArgs& a) {
  using Clock = std::chrono::steady_clock;
  const gift::OrientedCloud cloud = gift::read_oriented_cloud(a.cloud);
  const auto t0 = Clock::now();
  gift::GraspPlan plan;
  try {
    plan = gift::plan_grasps_report(cloud.points, cloud.normals, a.planner);
  } catch (const gift::InputError& e) {
    // Name the file, not the function argument.
    throw gift::InputError("cloud '" + a.cloud + "' (" + e.input() + ")", e.problem(), e.hint());
  }
  std::vector<gift::GraspCandidate> grasps = plan.grasps;
  const size_t planned = grasps.size();
  std::string filter_note;
  if (!a.approach.empty()) {
    if (!(a.theta_deg >= 0.0)) throw gift::InputError("--theta-deg", "must be >= 0");
    grasps = gift::filter_by_approach(grasps, parse_vector(a.approach, "--approach"),
                                      a.theta_deg * M_PI / 180.0);
    filter_note += " approach " + std::to_string(grasps.size()) + ";";
  }
  if (!a.table.empty()) {
    const std::vector<double> v = gift::parse_numbers(a.table, "--table");
    if (v.size() != 4) throw gift::InputError("--table", "needs 4 numbers \"nx ny nz d\"");
    gift::SceneCollisionOptions so;
    so.gripper = a.planner.gripper;
    so.pregrasp_opening_m = a.planner.pregrasp_opening_m;
    so.approach_clearance_m = a.planner.approach_clearance_m;
    grasps = gift::filter_by_plane(grasps, Eigen::Vector4d(v[0], v[1], v[2], v[3]), so);
    filter_note += " table " + std::to_string(grasps.size()) + ";";
  }
  if (a.reach) {
    const gift::UrdfKinematics kin = gift::UrdfKinematics::from_file(
        std::string(GIFT_SOURCE_DIR) + "/models/iiwa14_pg70.urdf", "iiwa_link0", "pg70_tcp");
    gift::ReachabilityOptions ro;
    ro.q_seed = Eigen::VectorXd::Zero(kin.dof());
    if (kin.dof() == 7) ro.q_seed << 0.0, 0.3718, 0.0, -1.3124, 0.0, 1.4574, 0.0;  // home
    grasps = gift::filter_by_reachability(grasps, kin, ro);
    filter_note += " reachable " + std::to_string(grasps.size()) + ";";
  }
  const double time_s = std::chrono::duration<double>(Clock::now() - t0).count();

  const gift::GraspPlanStats& s = plan.stats;
  std::printf("grasp %s: %d points, %d samples, %d antipodal pairs, %d poses, %zu grasps", a.cloud.c_str(),
              s.points, s.samples, s.pairs, s.poses, planned);
  if (!filter_note.empty()) std::printf(" (after filters:%s)", filter_note.c_str());
  std::printf(", %.3f s\n", time_s);
  if (grasps.empty()) {
    std::printf("no grasp: %s\n", !plan.message.empty() ? plan.message.c_str()
                                                        : "every planned grasp was removed by the filters");
  } else {
    std::printf("rank  score   opening_m  pose (x y z qw qx qy qz)\n");
    for (size_t i = 0; i < grasps.size(); ++i)
      std::printf("%4zu  %.4f  %.4f     %s\n", i + 1, grasps[i].score, grasps[i].opening_m,
                  gift::format_pose(grasps[i].X_WG).c_str());
  }
  if (!a.json_path.empty()) {
    nlohmann::json list = nlohmann::json::array();
    for (const gift::GraspCandidate& g : grasps) {
      const Eigen::Vector3d& ca = g.contact_a_W;
      const Eigen::Vector3d& cb = g.contact_b_W;
      list.push_back({{"pose", gift::format_pose(g.X_WG)},
                      {"opening", g.opening_m},
                      {"score", g.score},
                      {"contacts", {{ca.x(), ca.y(), ca.z()}, {cb.x(), cb.y(), cb.z()}}}});
    }
    const nlohmann::json j = {{"time_s", time_s}, {"grasps", list}};
    std::ofstream out(a.json_path);
    if (!out) throw gift::InputError("--json '" + a.json_path + "'", "cannot be written");
    out << j.dump(2) << '\n';
  }
}

}  // namespace

void add_grasp_command(CLI::App& root) {
  auto args = std::make_shared<GraspArgs>();
  gift::GraspPlannerOptions& p = args->planner;
  CLI::App* cmd = root.add_subcommand(
      "grasp",
      "LoCoMo-style grasp planning for the Schunk PG70 (0.07 m opening) on an oriented cloud.\n"
      "Prints grasps best first: score, opening (m), TCP pose \"x y z qw qx qy qz\" (z_G = approach,\n"
      "jaws along +-y_G, G midway between the pads). Normals must point out of the object.");
  cmd->add_option("CLOUD", args->cloud,
                  "oriented cloud: PLY (x y z nx ny nz), PCD (x y z normal_x normal_y normal_z),\n"
                  "or text with \"x y z nx ny nz\" per line")
      ->required();
  cmd->add_option("--json", args->json_path,
                  "write {\"time_s\", \"grasps\": [{\"pose\", \"opening\", \"score\", \"contacts\"}]} here");
  cmd->add_option("--friction", p.friction_coefficient, "friction coefficient mu (cone half-angle atan mu)")
      ->capture_default_str();
  cmd->add_option("--samples", p.num_samples, "contact samples drawn from the cloud (at most)")
      ->capture_default_str();
  cmd->add_option("--spacing", p.sample_spacing_m, "minimum distance between contact samples (m)")
      ->capture_default_str();
  cmd->add_option("--rotations", p.num_rotations, "approach directions tried about each contact axis")
      ->capture_default_str();
  cmd->add_option("--max-pairs", p.max_pairs, "contact pairs expanded into poses (best first)")
      ->capture_default_str();
  cmd->add_option("--max-grasps", p.max_grasps, "grasps printed (at most)")->capture_default_str();
  cmd->add_option("--radius", p.surface_radius_m, "contact-profile sphere radius (m)")->capture_default_str();
  cmd->add_option("--sigma", p.zero_moment_sigma_m, "zero-moment shift sigma (m)")->capture_default_str();
  cmd->add_option("--pregrasp-opening", p.pregrasp_opening_m,
                  "jaw opening on the approach (m); 0 = fully open (0.07)")
      ->capture_default_str();
  cmd->add_option("--approach-clearance", p.approach_clearance_m,
                  "gripper swept back along -z_G for the approach (m)")
      ->capture_default_str();
  cmd->add_option("--seed", p.seed, "sampling seed (same seed, same grasps)")->capture_default_str();
  cmd->add_option("--approach", args->approach,
                  "keep grasps whose approach z_G is within --theta-deg of this direction \"x y z\"");
  cmd->add_option("--theta-deg", args->theta_deg, "cone half-angle for --approach (degrees)")
      ->capture_default_str();
  cmd->add_option("--table", args->table,
                  "drop grasps whose gripper reaches below the plane \"nx ny nz d\" (n.p + d = 0, n up)");
  cmd->add_flag("--reach", args->reach,
                "keep grasps the iiwa 14 can reach (models/iiwa14_pg70.urdf, base = cloud frame,\n"
                "grasp and 0.08 m pre-grasp stand-off)");
  cmd->callback([args] { run_grasp(*args); });
}

}  // namespace gift_cli
