#include "sim/scenario/scenario_spec.h"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include <yaml-cpp/yaml.h>

#include "gift/core/error.h"
#include "gift/core/pose_text.h"
#include "gift/objects/object_category.h"

namespace sim {
namespace fs = std::filesystem;
namespace {

constexpr double kDegToRad = 3.14159265358979323846 / 180.0;

// Reads one YAML document with positions for errors: "file:line" (1-based).
class Reader {
 public:
  explicit Reader(std::string file) : file_(std::move(file)) {}

  std::string where(const YAML::Node& n) const {
    const YAML::Mark m = n.Mark();
    if (m.line < 0) return file_;
    return file_ + ":" + std::to_string(m.line + 1);
  }
  [[noreturn]] void fail(const YAML::Node& n, const std::string& key, const std::string& problem,
                         const std::string& hint = "") const {
    throw gift::InputError(where(n) + (key.empty() ? "" : " '" + key + "'"), problem, hint);
  }

  // A mapping whose keys all lie in `allowed`.
  void check_map(const YAML::Node& n, const std::string& key, const std::set<std::string>& allowed) const {
    if (!n.IsMap()) fail(n, key, "must be a mapping");
    for (const auto& kv : n) {
      const std::string k = kv.first.as<std::string>();
      if (!allowed.count(k)) {
        std::string list;
        for (const std::string& a : allowed) list += (list.empty() ? "" : ", ") + a;
        fail(kv.first, key.empty() ? k : key + "." + k, "unknown key", "known keys: " + list);
      }
    }
  }

  double number(const YAML::Node& n, const std::string& key) const {
    if (!n.IsScalar()) fail(n, key, "must be a number");
    try {
      const double x = n.as<double>();
      if (!std::isfinite(x)) fail(n, key, "must be finite");
      return x;
    } catch (const YAML::BadConversion&) {
      fail(n, key, "must be a number, got '" + n.Scalar() + "'");
    }
  }
  int integer(const YAML::Node& n, const std::string& key) const {
    if (!n.IsScalar()) fail(n, key, "must be an integer");
    try {
      return n.as<int>();
    } catch (const YAML::BadConversion&) {
      fail(n, key, "must be an integer, got '" + n.Scalar() + "'");
    }
  }
  bool boolean(const YAML::Node& n, const std::string& key) const {
    if (!n.IsScalar()) fail(n, key, "must be true or false");
    try {
      return n.as<bool>();
    } catch (const YAML::BadConversion&) {
      fail(n, key, "must be true or false, got '" + n.Scalar() + "'");
    }
  }
  std::string text(const YAML::Node& n, const std::string& key) const {
    if (!n.IsScalar()) fail(n, key, "must be a string");
    return n.Scalar();
  }
  std::vector<std::string> names(const YAML::Node& n, const std::string& key) const {
    if (!n.IsSequence()) fail(n, key, "must be a list of names");
    std::vector<std::string> out;
    for (const YAML::Node& e : n) out.push_back(text(e, key));
    return out;
  }
  // A list of exactly `count` numbers.
  std::vector<double> numbers(const YAML::Node& n, const std::string& key, std::size_t count) const {
    if (!n.IsSequence() || n.size() != count)
      fail(n, key, "must be a list of " + std::to_string(count) + " numbers");
    std::vector<double> out;
    for (const YAML::Node& e : n) out.push_back(number(e, key));
    return out;
  }
  Eigen::Vector2d vec2(const YAML::Node& n, const std::string& key) const {
    const std::vector<double> v = numbers(n, key, 2);
    return {v[0], v[1]};
  }
  // [lo, hi] with lo <= hi.
  Eigen::Vector2d range(const YAML::Node& n, const std::string& key) const {
    const Eigen::Vector2d r = vec2(n, key);
    if (r[0] > r[1]) fail(n, key, "range [lo, hi] needs lo <= hi");
    return r;
  }
  double positive(const YAML::Node& n, const std::string& key) const {
    const double x = number(n, key);
    if (!(x > 0)) fail(n, key, "must be > 0");
    return x;
  }
  double fraction(const YAML::Node& n, const std::string& key) const {
    const double x = number(n, key);
    if (!(x > 0 && x <= 1)) fail(n, key, "must be in (0, 1]");
    return x;
  }
  // A file path relative to the YAML file's directory; must exist.
  std::string existing_file(const YAML::Node& n, const std::string& key) const {
    const std::string rel = text(n, key);
    fs::path p(rel);
    if (p.is_relative()) p = fs::path(file_).parent_path() / p;
    std::error_code ec;
    if (!fs::is_regular_file(p, ec)) fail(n, key, "file '" + p.string() + "' does not exist",
                                          "paths are relative to the scenario file");
    return fs::weakly_canonical(p, ec).string();
  }

  const std::string& file() const { return file_; }

 private:
  std::string file_;
};

// hand_path: a list of {t, pose, gripper}.
std::vector<Waypoint> read_hand_path(const Reader& r, const YAML::Node& n) {
  if (!n.IsSequence() || n.size() == 0) r.fail(n, "hand_path", "must be a non-empty list of waypoints",
                                               "- {t: 2.0, pose: \"x y z qw qx qy qz\", gripper: close}");
  std::vector<Waypoint> out;
  for (const YAML::Node& e : n) {
    r.check_map(e, "hand_path", {"t", "pose", "gripper"});
    if (!e["t"]) r.fail(e, "hand_path", "waypoint needs 't' (s)");
    if (!e["pose"]) r.fail(e, "hand_path", "waypoint needs 'pose' (\"x y z qw qx qy qz\")");
    Waypoint w;
    w.t_s = r.number(e["t"], "hand_path.t");
    if (!(w.t_s > 0)) r.fail(e["t"], "hand_path.t", "must be > 0 s (the hand starts at home at t = 0)");
    if (!out.empty() && !(w.t_s > out.back().t_s)) r.fail(e["t"], "hand_path.t", "times must increase");
    w.X_WG = gift::parse_pose(r.text(e["pose"], "hand_path.pose"), r.where(e["pose"]) + " 'hand_path.pose'");
    if (e["gripper"]) {
      const std::string g = r.text(e["gripper"], "hand_path.gripper");
      if (g == "open") w.gripper = GripperAction::kOpen;
      else if (g == "close") w.gripper = GripperAction::kClose;
      else r.fail(e["gripper"], "hand_path.gripper", "must be open or close, got '" + g + "'");
    }
    out.push_back(w);
  }
  return out;
}

void read_judge(const Reader& r, const YAML::Node& n, JudgeParams& j) {
  r.check_map(n, "judge",
              {"area_centre", "area_size", "area_cell", "coverage_min", "square_centre", "square_side",
               "square_yaw_deg", "surface_z", "trace_tolerance", "stray_max", "trace_coverage_min",
               "contact_height", "turns", "turns_fraction_min", "drift_max", "upright_tilt_max_deg",
               "stir_tilt_min_deg", "switch_travel", "region_min", "require_region", "region_symmetric"});
  if (n["area_centre"]) j.area_centre_m = r.vec2(n["area_centre"], "judge.area_centre");
  if (n["area_size"]) {
    j.area_size_m = r.vec2(n["area_size"], "judge.area_size");
    if (!(j.area_size_m.minCoeff() > 0)) r.fail(n["area_size"], "judge.area_size", "must be > 0");
  }
  if (n["area_cell"]) j.area_cell_m = r.positive(n["area_cell"], "judge.area_cell");
  if (n["coverage_min"]) j.coverage_min = r.fraction(n["coverage_min"], "judge.coverage_min");
  if (n["square_centre"]) j.square_centre_m = r.vec2(n["square_centre"], "judge.square_centre");
  if (n["square_side"]) j.square_side_m = r.positive(n["square_side"], "judge.square_side");
  if (n["square_yaw_deg"]) j.square_yaw_rad = r.number(n["square_yaw_deg"], "judge.square_yaw_deg") * kDegToRad;
  if (n["surface_z"]) j.surface_z_m = r.number(n["surface_z"], "judge.surface_z");
  if (n["trace_tolerance"]) j.trace_tolerance_m = r.positive(n["trace_tolerance"], "judge.trace_tolerance");
  if (n["stray_max"]) j.stray_max_m = r.positive(n["stray_max"], "judge.stray_max");
  if (n["trace_coverage_min"])
    j.trace_coverage_min = r.fraction(n["trace_coverage_min"], "judge.trace_coverage_min");
  if (n["contact_height"]) j.contact_height_m = r.positive(n["contact_height"], "judge.contact_height");
  if (n["turns"]) j.turns = r.positive(n["turns"], "judge.turns");
  if (n["turns_fraction_min"])
    j.turns_fraction_min = r.fraction(n["turns_fraction_min"], "judge.turns_fraction_min");
  if (n["drift_max"]) j.drift_max_m = r.positive(n["drift_max"], "judge.drift_max");
  if (n["upright_tilt_max_deg"])
    j.upright_tilt_max_rad = r.positive(n["upright_tilt_max_deg"], "judge.upright_tilt_max_deg") * kDegToRad;
  if (n["stir_tilt_min_deg"])
    j.stir_tilt_min_rad = r.positive(n["stir_tilt_min_deg"], "judge.stir_tilt_min_deg") * kDegToRad;
  if (n["switch_travel"]) j.switch_travel_m = r.positive(n["switch_travel"], "judge.switch_travel");
  if (n["region_min"]) j.region_min = r.fraction(n["region_min"], "judge.region_min");
  if (n["require_region"]) j.require_region = r.boolean(n["require_region"], "judge.require_region");
  if (n["region_symmetric"]) j.region_up_to_symmetry = r.boolean(n["region_symmetric"], "judge.region_symmetric");
}

}  // namespace

ScenarioSpec parse_scenario(const std::string& yaml_text, const std::string& file) {
  YAML::Node root;
  try {
    root = YAML::Load(yaml_text);
  } catch (const YAML::ParserException& e) {
    throw gift::InputError(file + ":" + std::to_string(e.mark.line + 1), "YAML syntax: " + e.msg);
  }
  const Reader r(file);
  if (!root.IsMap()) throw gift::InputError(file, "must be a YAML mapping", "see scenarios/d1_wipe.yaml");
  r.check_map(root, "",
              {"skill", "demo", "rest", "hand_path", "test_objects", "distractors", "placement", "keep_out",
               "sensor_noise", "trials", "seed", "budgets_s", "judge", "description"});
  ScenarioSpec s;
  s.file = file;
  for (const char* key : {"skill", "demo", "hand_path"})
    if (!root[key]) throw gift::InputError(file, std::string("missing required key '") + key + "'");

  s.skill = r.text(root["skill"], "skill");
  try {
    s.category = gift::category_by_skill(s.skill).name;
  } catch (const gift::InputError&) {
    r.fail(root["skill"], "skill", "unknown skill '" + s.skill + "'", "one of D1, D2, D3, D4");
  }

  const YAML::Node demo = root["demo"];
  r.check_map(demo, "demo", {"scene", "object", "xy", "yaw_deg"});
  if (!demo["scene"] || !demo["object"]) r.fail(demo, "demo", "needs 'scene' and 'object'");
  s.demo_scene = r.existing_file(demo["scene"], "demo.scene");
  s.demo_object = r.text(demo["object"], "demo.object");
  if (demo["xy"]) s.demo_xy_m = r.vec2(demo["xy"], "demo.xy");
  if (demo["yaw_deg"]) s.demo_yaw_rad = r.number(demo["yaw_deg"], "demo.yaw_deg") * kDegToRad;
  s.X_WO_demo = DualQuaternion::from_position_quaternion(
      Eigen::Vector3d(s.demo_xy_m.x(), s.demo_xy_m.y(), 0.0),
      Eigen::Quaterniond(Eigen::AngleAxisd(s.demo_yaw_rad, Eigen::Vector3d::UnitZ())));

  if (root["rest"]) {
    const std::string rest = r.text(root["rest"], "rest");
    if (rest == "upright") s.rest = RestPose::kUpright;
    else if (rest == "lying") s.rest = RestPose::kLying;
    else r.fail(root["rest"], "rest", "must be upright or lying, got '" + rest + "'");
  }
  s.hand_path = read_hand_path(r, root["hand_path"]);
  if (root["test_objects"]) s.test_objects = r.names(root["test_objects"], "test_objects");
  if (root["distractors"]) s.distractors = r.names(root["distractors"], "distractors");

  if (const YAML::Node p = root["placement"]) {
    r.check_map(p, "placement", {"x", "y", "yaw_deg"});
    if (p["x"]) {
      const Eigen::Vector2d x = r.range(p["x"], "placement.x");
      s.placement.xy_min_m.x() = x[0];
      s.placement.xy_max_m.x() = x[1];
    }
    if (p["y"]) {
      const Eigen::Vector2d y = r.range(p["y"], "placement.y");
      s.placement.xy_min_m.y() = y[0];
      s.placement.xy_max_m.y() = y[1];
    }
    if (p["yaw_deg"]) {
      const Eigen::Vector2d yaw = r.range(p["yaw_deg"], "placement.yaw_deg") * kDegToRad;
      s.placement.yaw_min_rad = yaw[0];
      s.placement.yaw_max_rad = yaw[1];
    }
  }
  if (const YAML::Node k = root["keep_out"]) {
    if (!k.IsSequence()) r.fail(k, "keep_out", "must be a list of [x_min, y_min, x_max, y_max]");
    for (const YAML::Node& e : k) {
      const std::vector<double> v = r.numbers(e, "keep_out", 4);
      if (v[0] > v[2] || v[1] > v[3]) r.fail(e, "keep_out", "needs x_min <= x_max and y_min <= y_max");
      s.keep_out.push_back({{v[0], v[1]}, {v[2], v[3]}});
    }
  }
  if (root["sensor_noise"]) s.sensor_noise = r.boolean(root["sensor_noise"], "sensor_noise");
  if (root["trials"]) {
    s.trials = r.integer(root["trials"], "trials");
    if (s.trials < 1) r.fail(root["trials"], "trials", "must be >= 1");
  }
  if (root["seed"]) {
    const int seed = r.integer(root["seed"], "seed");
    if (seed < 0) r.fail(root["seed"], "seed", "must be >= 0");
    s.seed = unsigned(seed);
  }
  if (const YAML::Node b = root["budgets_s"]) {
    r.check_map(b, "budgets_s", {"scan", "map", "grasp", "plan", "execute", "total"});
    if (b["scan"]) s.budgets.scan_s = r.positive(b["scan"], "budgets_s.scan");
    if (b["map"]) s.budgets.map_s = r.positive(b["map"], "budgets_s.map");
    if (b["grasp"]) s.budgets.grasp_s = r.positive(b["grasp"], "budgets_s.grasp");
    if (b["plan"]) s.budgets.plan_s = r.positive(b["plan"], "budgets_s.plan");
    if (b["execute"]) s.budgets.execute_s = r.positive(b["execute"], "budgets_s.execute");
    if (b["total"]) s.budgets.total_s = r.positive(b["total"], "budgets_s.total");
  }
  if (root["judge"]) read_judge(r, root["judge"], s.judge);
  if (root["description"]) r.text(root["description"], "description");
  return s;
}

ScenarioSpec load_scenario(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw gift::InputError("scenario '" + path + "'", "cannot be opened", "check the path");
  std::stringstream text;
  text << in.rdbuf();
  return parse_scenario(text.str(), path);
}

}  // namespace sim
