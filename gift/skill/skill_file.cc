#include "gift/skill/skill_file.h"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <set>

#include <nlohmann/json.hpp>

#include "gift/core/error.h"
#include "gift/mesh/mesh_io.h"
#include "gift/spectral/basis_io.h"

namespace gift {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

constexpr const char* kFormat = "gift skill";

json pose_json(const DualQuaternion& X) {
  const Eigen::Vector3d p = X.translation();
  const Eigen::Quaterniond& q = X.rotation();
  return json::array({p.x(), p.y(), p.z(), q.w(), q.x(), q.y(), q.z()});
}

json vec_json(const Eigen::VectorXd& v) {
  json a = json::array();
  for (Eigen::Index i = 0; i < v.size(); ++i) a.push_back(v[i]);
  return a;
}

const char* kind_name(FunctionKind k) { return k == FunctionKind::kRif ? "rif" : "eif"; }

// Strict reading: every access names the file and the field path.
class Reader {
 public:
  explicit Reader(std::string file) : file_(std::move(file)) {}

  [[noreturn]] void fail(const std::string& field, const std::string& problem,
                         const std::string& hint = "") const {
    throw InputError("skill '" + file_ + "' field '" + field + "'", problem, hint);
  }

  // The object at `field` with exactly the keys `required` (+ `optional`).
  void keys(const json& j, const std::string& field, const std::set<std::string>& required,
            const std::set<std::string>& optional = {}) const {
    if (!j.is_object()) fail(field, "must be an object");
    for (auto it = j.begin(); it != j.end(); ++it)
      if (!required.count(it.key()) && !optional.count(it.key()))
        fail(join(field, it.key()), "is not a known key", "remove it or check its spelling");
    for (const std::string& k : required)
      if (!j.contains(k)) fail(join(field, k), "is missing");
  }

  static std::string join(const std::string& a, const std::string& b) {
    return a.empty() ? b : a + "." + b;
  }

  std::string string(const json& j, const std::string& field) const {
    if (!j.is_string()) fail(field, "must be a string");
    return j.get<std::string>();
  }
  double number(const json& j, const std::string& field) const {
    if (!j.is_number()) fail(field, "must be a number");
    const double v = j.get<double>();
    if (!std::isfinite(v)) fail(field, "must be finite");
    return v;
  }
  int integer(const json& j, const std::string& field) const {
    if (!j.is_number_integer()) fail(field, "must be an integer");
    return j.get<int>();
  }
  const json& array(const json& j, const std::string& field, int size = -1) const {
    if (!j.is_array()) fail(field, "must be an array");
    if (size >= 0 && int(j.size()) != size)
      fail(field, "must have " + std::to_string(size) + " entries, has " + std::to_string(j.size()));
    return j;
  }
  Eigen::VectorXd numbers(const json& j, const std::string& field, int size = -1) const {
    array(j, field, size);
    Eigen::VectorXd v(Eigen::Index(j.size()));
    for (size_t i = 0; i < j.size(); ++i) v[Eigen::Index(i)] = number(j[i], field + "[" + std::to_string(i) + "]");
    return v;
  }
  Eigen::Vector3d vec3(const json& j, const std::string& field) const { return numbers(j, field, 3); }
  DualQuaternion pose(const json& j, const std::string& field, int offset = 0) const {
    const Eigen::VectorXd v = numbers(j, field, 7 + offset);
    const Eigen::Quaterniond q(v[offset + 3], v[offset + 4], v[offset + 5], v[offset + 6]);
    if (std::abs(q.norm() - 1.0) > 1e-6) fail(field, "quaternion is not unit (norm off by more than 1e-6)");
    return DualQuaternion::from_position_quaternion(v.segment<3>(offset), q.normalized());
  }

 private:
  std::string file_;
};

SkillGripperEvent parse_event(const Reader& r, const json& j, const std::string& field) {
  const std::string s = r.string(j, field);
  if (s == "none") return SkillGripperEvent::kNone;
  if (s == "close") return SkillGripperEvent::kClose;
  if (s == "open") return SkillGripperEvent::kOpen;
  r.fail(field, "is '" + s + "', expected none, close or open");
}

}  // namespace

void save_skill(Skill s, const std::string& path) {
  const fs::path p(path);
  const std::string stem = p.stem().string();
  if (s.mesh_file.empty()) s.mesh_file = stem + ".mesh.obj";
  if (s.basis_file.empty()) s.basis_file = stem + ".basis";
  check_skill(s, "skill '" + path + "'");
  const fs::path dir = p.has_parent_path() ? p.parent_path() : fs::path(".");

  json j;
  j["format"] = kFormat;
  j["version"] = s.version;
  j["name"] = s.name;
  j["shape"] = to_string(s.shape);
  j["scenario"] = s.scenario;
  j["perception"] = s.perception;
  j["demo_object"] = s.demo_object;
  j["X_WO"] = pose_json(s.X_WO);
  j["mesh_file"] = s.mesh_file;
  j["basis_file"] = s.basis_file;
  const SkillParameters& q = s.parameters;
  j["parameters"] = {{"lambda_D", q.lambda_D},       {"lambda_p", q.lambda_p},
                     {"delta", q.delta},             {"theta_rad", q.theta_rad},
                     {"grasp_force_n", q.grasp_force_n}, {"open_width_m", q.open_width_m}};
  j["contact"] = {{"segment", s.contact_segment},
                  {"index", s.contact_index},
                  {"X_WG", pose_json(s.X_WG_contact)},
                  {"width_m", s.contact_width_m},
                  {"fingers_W", json::array({vec_json(s.finger_contacts_W[0]), vec_json(s.finger_contacts_W[1])})},
                  {"approach_W", vec_json(s.approach_W)}};
  j["table_plane_W"] = vec_json(s.table_plane_W);
  json segs = json::array();
  for (const SkillSegment& g : s.segments) {
    json poses = json::array();
    for (const TimedPose& tp : g.poses) {
      json row = pose_json(tp.X_WG);
      row.insert(row.begin(), tp.t_s);
      poses.push_back(row);
    }
    json seg = {{"name", g.name},
                {"start_event", to_string(g.start_event)},
                {"poses", poses},
                {"gripper_width_m", g.gripper_width_m}};
    if (!g.contact_force_W.empty()) {  // optional: the demonstrated contact force per pose
      json forces = json::array();
      for (const Eigen::Vector3d& f : g.contact_force_W) forces.push_back({f.x(), f.y(), f.z()});
      seg["contact_force_W"] = forces;
    }
    segs.push_back(seg);
  }
  j["segments"] = segs;
  json funcs = json::array();
  for (const SkillFunction& f : s.functions) {
    funcs.push_back({{"name", f.name},
                     {"kind", kind_name(f.kind)},
                     {"point_W", vec_json(f.point_W)},
                     {"normal_W", vec_json(f.normal_W)},
                     {"segment", f.segment},
                     {"pose_index", f.pose_index},
                     {"values", vec_json(f.values)}});
  }
  j["functions"] = funcs;

  write_mesh(s.mesh_W, (dir / s.mesh_file).string());
  save_laplace_basis(s.basis, (dir / s.basis_file).string());
  std::ofstream out(path);
  if (!out) throw InputError("skill '" + path + "'", "cannot be written", "check the directory exists");
  out << j.dump(1) << "\n";
  if (!out) throw InputError("skill '" + path + "'", "write failed");
}

Skill load_skill(const std::string& path) {
  const Reader r(path);
  std::ifstream in(path);
  if (!in) throw InputError("skill '" + path + "'", "cannot be opened", "check the path");
  json j;
  try {
    j = json::parse(in);
  } catch (const json::parse_error& e) {
    throw InputError("skill '" + path + "'", std::string("is not valid JSON: ") + e.what());
  }
  r.keys(j, "",
         {"format", "version", "name", "shape", "scenario", "perception", "demo_object", "X_WO", "mesh_file",
          "basis_file", "parameters", "contact", "table_plane_W", "segments", "functions"});
  if (r.string(j["format"], "format") != kFormat)
    r.fail("format", "is not \"gift skill\"", "is this a skill file?");
  Skill s;
  s.version = r.integer(j["version"], "version");
  if (s.version != Skill::kVersion)
    r.fail("version", "is " + std::to_string(s.version) + ", this program reads version 1",
           "record the skill again with this version of gift");
  s.name = r.string(j["name"], "name");
  const std::string shape = r.string(j["shape"], "shape");
  if (shape == "touch") s.shape = SkillShape::kTouch;
  else if (shape == "grasp") s.shape = SkillShape::kGrasp;
  else r.fail("shape", "is '" + shape + "', expected touch or grasp");
  s.scenario = r.string(j["scenario"], "scenario");
  s.perception = r.string(j["perception"], "perception");
  s.demo_object = r.string(j["demo_object"], "demo_object");
  s.X_WO = r.pose(j["X_WO"], "X_WO");
  s.mesh_file = r.string(j["mesh_file"], "mesh_file");
  s.basis_file = r.string(j["basis_file"], "basis_file");

  const json& P = j["parameters"];
  r.keys(P, "parameters", {"lambda_D", "lambda_p", "delta", "theta_rad", "grasp_force_n", "open_width_m"});
  s.parameters.lambda_D = r.number(P["lambda_D"], "parameters.lambda_D");
  s.parameters.lambda_p = r.number(P["lambda_p"], "parameters.lambda_p");
  s.parameters.delta = r.number(P["delta"], "parameters.delta");
  s.parameters.theta_rad = r.number(P["theta_rad"], "parameters.theta_rad");
  s.parameters.grasp_force_n = r.number(P["grasp_force_n"], "parameters.grasp_force_n");
  s.parameters.open_width_m = r.number(P["open_width_m"], "parameters.open_width_m");

  const json& C = j["contact"];
  r.keys(C, "contact", {"segment", "index", "X_WG", "width_m", "fingers_W", "approach_W"});
  s.contact_segment = r.integer(C["segment"], "contact.segment");
  s.contact_index = r.integer(C["index"], "contact.index");
  s.X_WG_contact = r.pose(C["X_WG"], "contact.X_WG");
  s.contact_width_m = r.number(C["width_m"], "contact.width_m");
  r.array(C["fingers_W"], "contact.fingers_W", 2);
  for (int k = 0; k < 2; ++k)
    s.finger_contacts_W[size_t(k)] = r.vec3(C["fingers_W"][size_t(k)], "contact.fingers_W[" + std::to_string(k) + "]");
  s.approach_W = r.vec3(C["approach_W"], "contact.approach_W");
  s.table_plane_W = r.numbers(j["table_plane_W"], "table_plane_W", 4);

  r.array(j["segments"], "segments");
  for (size_t i = 0; i < j["segments"].size(); ++i) {
    const std::string f = "segments[" + std::to_string(i) + "]";
    const json& g = j["segments"][i];
    r.keys(g, f, {"name", "start_event", "poses", "gripper_width_m"}, {"contact_force_W"});
    SkillSegment seg;
    seg.name = r.string(g["name"], f + ".name");
    seg.start_event = parse_event(r, g["start_event"], f + ".start_event");
    r.array(g["poses"], f + ".poses");
    for (size_t k = 0; k < g["poses"].size(); ++k) {
      const std::string fk = f + ".poses[" + std::to_string(k) + "]";
      const json& row = g["poses"][k];
      r.array(row, fk, 8);
      seg.poses.push_back({r.number(row[0], fk + "[0]"), r.pose(row, fk, 1)});
    }
    const Eigen::VectorXd w = r.numbers(g["gripper_width_m"], f + ".gripper_width_m");
    seg.gripper_width_m.assign(w.data(), w.data() + w.size());
    if (g.contains("contact_force_W")) {
      r.array(g["contact_force_W"], f + ".contact_force_W");
      for (size_t k = 0; k < g["contact_force_W"].size(); ++k)
        seg.contact_force_W.push_back(r.vec3(g["contact_force_W"][k], f + ".contact_force_W[" + std::to_string(k) + "]"));
    }
    s.segments.push_back(std::move(seg));
  }
  r.array(j["functions"], "functions");
  for (size_t i = 0; i < j["functions"].size(); ++i) {
    const std::string f = "functions[" + std::to_string(i) + "]";
    const json& g = j["functions"][i];
    r.keys(g, f, {"name", "kind", "point_W", "normal_W", "segment", "pose_index", "values"});
    SkillFunction fn;
    fn.name = r.string(g["name"], f + ".name");
    const std::string kind = r.string(g["kind"], f + ".kind");
    if (kind == "rif") fn.kind = FunctionKind::kRif;
    else if (kind == "eif") fn.kind = FunctionKind::kEif;
    else r.fail(f + ".kind", "is '" + kind + "', expected rif or eif");
    fn.point_W = r.vec3(g["point_W"], f + ".point_W");
    fn.normal_W = r.vec3(g["normal_W"], f + ".normal_W");
    fn.segment = r.integer(g["segment"], f + ".segment");
    fn.pose_index = r.integer(g["pose_index"], f + ".pose_index");
    fn.values = r.numbers(g["values"], f + ".values");
    s.functions.push_back(std::move(fn));
  }

  const fs::path dir = fs::path(path).has_parent_path() ? fs::path(path).parent_path() : fs::path(".");
  const std::string mesh_path = (dir / s.mesh_file).string();
  if (!fs::exists(mesh_path)) r.fail("mesh_file", "'" + mesh_path + "' does not exist", "keep the files beside the skill");
  s.mesh_W = read_mesh(mesh_path);
  const std::string basis_path = (dir / s.basis_file).string();
  if (!fs::exists(basis_path)) r.fail("basis_file", "'" + basis_path + "' does not exist", "keep the files beside the skill");
  s.basis = load_laplace_basis(basis_path, s.mesh_W.num_vertices());
  check_skill(s, "skill '" + path + "'");
  return s;
}

}  // namespace gift
