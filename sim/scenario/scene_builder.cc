#include "sim/scenario/scene_builder.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <random>
#include <regex>
#include <sstream>

#include "gift/core/convex_hull_2d.h"
#include "gift/core/error.h"
#include "gift/mesh/mesh_geometry.h"
#include "gift/objects/box_mesher.h"
#include "gift/objects/object_category.h"
#include "gift/objects/object_files.h"
#include "sim/scenario/block_foot.h"
#include "sim/scenario/object_rest.h"
#include "sim/world/mjcf_compose.h"

namespace sim {
namespace fs = std::filesystem;
namespace {

constexpr double kPi = 3.14159265358979323846;

std::string num(double x) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.10g", x);
  return buf;
}
std::string nums(std::initializer_list<double> v) {
  std::string s;
  for (double x : v) s += (s.empty() ? "" : " ") + num(x);
  return s;
}

std::string read_text(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw gift::InputError("MJCF '" + path + "'", "cannot be opened", "check the scenario's demo.scene");
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// Every <include file="..."> replaced by the included file's children
// (MuJoCo 2.2.2 prefixes include paths with the main file's directory, even
// absolute ones: the built XML must load from anywhere, so it includes
// nothing).
std::string inline_includes(const std::string& xml, const fs::path& dir, int depth = 0) {
  if (depth > 8) throw gift::InputError("MJCF includes under '" + dir.string() + "'", "nest too deep");
  static const std::regex include(R"re(<include\s+file="([^"]+)"\s*/>)re");
  static const std::regex open_root(R"re(<mujoco[^>]*>)re");
  std::string out;
  std::size_t last = 0;
  for (auto it = std::sregex_iterator(xml.begin(), xml.end(), include); it != std::sregex_iterator(); ++it) {
    const std::smatch& m = *it;
    out += xml.substr(last, std::size_t(m.position(0)) - last);
    fs::path p(m[1].str());
    if (p.is_relative()) p = dir / p;
    std::string inner = read_text(p.string());
    std::smatch root;
    if (!std::regex_search(inner, root, open_root))
      throw gift::InputError("MJCF '" + p.string() + "'", "has no <mujoco> root");
    inner = inner.substr(std::size_t(root.position(0) + root.length(0)));
    const auto close = inner.rfind("</mujoco>");
    if (close == std::string::npos) throw gift::InputError("MJCF '" + p.string() + "'", "has no closing </mujoco>");
    inner.resize(close);
    out += "<!-- from " + p.filename().string() + " -->" + inline_includes(inner, dir, depth + 1);
    last = std::size_t(m.position(0) + m.length(0));
  }
  out += xml.substr(last);
  return out;
}

// The base scene's home keyframe: robot qpos (first 9) and ctrl, then the
// <keyframe> section removed (the builder writes one for the whole scene).
struct BaseHome {
  std::string robot_qpos = "0 0.3718 0 -1.3124 0 1.4574 0 0.035 0.035";
  std::string ctrl = "0 0 0 0 0 0 0 0.035 0.035";
};
std::string strip_keyframe(const std::string& xml, BaseHome& home) {
  static const std::regex section(R"(<keyframe>[\s\S]*?</keyframe>)");
  static const std::regex qpos(R"re(qpos="([^"]*)")re"), ctrl(R"re(ctrl="([^"]*)")re");
  std::smatch m;
  if (std::regex_search(xml, m, section)) {
    const std::string key = m[0].str();
    std::smatch a;
    if (std::regex_search(key, a, qpos)) {
      std::istringstream in(a[1].str());
      std::string w, first9;
      for (int i = 0; i < 9 && in >> w; ++i) first9 += (i ? " " : "") + w;
      home.robot_qpos = first9;
    }
    if (std::regex_search(key, a, ctrl)) home.ctrl = a[1].str();
  }
  return std::regex_replace(xml, section, "");
}

// ---- 2-D geometry: footprints as convex polygons (counter-clockwise) -----
using Polygon = std::vector<Eigen::Vector2d>;

// True if the polygons are separated by more than `gap` along one of their
// edge normals (then their distance is > gap).
bool separated(const Polygon& a, const Polygon& b, double gap) {
  for (const Polygon* P : {&a, &b}) {
    for (std::size_t i = 0; i < P->size(); ++i) {
      const Eigen::Vector2d e = (*P)[(i + 1) % P->size()] - (*P)[i];
      if (e.norm() < 1e-12) continue;
      const Eigen::Vector2d n = Eigen::Vector2d(e.y(), -e.x()).normalized();
      double a0 = 1e300, a1 = -1e300, b0 = 1e300, b1 = -1e300;
      for (const auto& p : a) a0 = std::min(a0, n.dot(p)), a1 = std::max(a1, n.dot(p));
      for (const auto& p : b) b0 = std::min(b0, n.dot(p)), b1 = std::max(b1, n.dot(p));
      if (b0 - a1 > gap || a0 - b1 > gap) return true;
    }
  }
  return false;
}

Polygon rect(const TableRect& r) {
  return {r.min_m, {r.max_m.x(), r.min_m.y()}, r.max_m, {r.min_m.x(), r.max_m.y()}};
}

// One object to place: its mesh in the rest orientation (before yaw).
struct Candidate {
  gift::GeneratedObject object;
  Eigen::Quaterniond q_rest;  // rest orientation (before yaw)
  double z_rest = 0.0;        // origin height at rest
  Polygon footprint_O;        // xy hull of the rested mesh around the origin (before yaw)
  bool lying = false;         // RestPose::kLying: collides as capsules (object_xml)
};

Candidate make_candidate(const gift::GeneratedObject& o, RestPose rest) {
  Candidate c;
  c.object = o;
  const ObjectRest r = rest_pose_of(o, rest);
  c.q_rest = r.q_rest;
  c.z_rest = r.z_rest_m;
  c.lying = rest == RestPose::kLying;
  std::vector<Eigen::Vector2d> xy;
  xy.reserve(std::size_t(o.mesh.num_vertices()));
  const Eigen::Matrix3d R = c.q_rest.toRotationMatrix();
  for (int i = 0; i < o.mesh.num_vertices(); ++i)
    xy.push_back((R * o.mesh.V.row(i).transpose()).head<2>());
  c.footprint_O = gift::convex_hull_2d(xy);
  return c;
}

Polygon footprint_W(const Candidate& c, const Eigen::Vector2d& p, double yaw) {
  const Eigen::Rotation2Dd R(yaw);
  Polygon out;
  for (const auto& v : c.footprint_O) out.push_back(p + R * v);
  return out;
}

DualQuaternion pose_of(const Candidate& c, const Eigen::Vector2d& p, double yaw) {
  const Eigen::Quaterniond q =
      (Eigen::Quaterniond(Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ())) * c.q_rest).normalized();
  return DualQuaternion::from_position_quaternion(Eigen::Vector3d(p.x(), p.y(), c.z_rest), q);
}

// Reachable and on the table: every footprint point on the table top
// (x in [-0.25, 1.0], y in [-0.6, 0.6], 2 cm margin) and the origin at 0.35
// to 0.75 m from the robot base.
bool reachable(const Polygon& f, const Eigen::Vector2d& p) {
  const double r = p.norm();
  if (r < 0.35 || r > 0.75) return false;
  for (const auto& v : f)
    if (v.x() < -0.23 || v.x() > 0.98 || std::abs(v.y()) > 0.58) return false;
  return true;
}

// The MJCF body of a placed object (and the asset lines it needs).
struct ObjectXml {
  std::string assets, body;
  double button_top_z_O = 0, button_radius_m = 0;
};

ObjectXml object_xml(const gift::GeneratedObject& o, const std::string& stl, const DualQuaternion& X_WO,
                     const JudgeParams& judge, bool lying) {
  ObjectXml x;
  const gift::ObjectMjcf m = gift::object_mjcf(o, stl, X_WO.translation());
  const Eigen::Quaterniond q = X_WO.rotation();
  std::string body = m.body;
  // object_mjcf writes pos only: add the orientation.
  const auto pos_end = body.find('"', body.find("pos=\"") + 5);
  body.insert(pos_end + 1, " quat=\"" + nums({q.w(), q.x(), q.y(), q.z()}) + "\"");
  // Stiffer contacts than MuJoCo's defaults (timeconst 0.02 s lets a resting
  // object sink ~7 mm into the table): priority 1 makes these win against the
  // table; against the pads (also priority 1, solref 0.004) they mix.
  const std::string contact = " priority=\"1\" solref=\"0.005 1\" solimp=\"0.95 0.99 0.001\"";
  const std::string geom_tag = "<geom name=\"" + o.name + "_geom\"";
  body.insert(body.find(geom_tag) + geom_tag.size(), contact);
  if (!lying) body.insert(body.rfind("</body>"), block_foot_geom(o, contact));  // block_foot.h: a block's flat bottom
  x.assets = m.asset;
  if (lying) {
    // A lying body of revolution collides as capsules inscribed in its hull
    // (revolution_capsules: the mesh's one MPR contact rocked it on the table
    // and squeezed it out of the jaws); the mesh stays visual and carries the
    // mass.
    body.insert(body.find(geom_tag) + geom_tag.size(), " contype=\"0\" conaffinity=\"0\" group=\"0\"");
    const gift::CategoryInfo& info = gift::category_info(o.category);
    const std::string friction = nums({info.friction_slide, info.friction_torsion, info.friction_roll});
    std::string caps;
    int k = 0;
    for (const CapsuleProxy& c : revolution_capsules(o)) {
      const bool sphere = c.from_O == c.to_O;
      caps += "  <geom name=\"" + o.name + "_capsule_" + std::to_string(k++) + "\" type=\"" +
              (sphere ? "sphere\" pos=\"" + nums({c.from_O.x(), c.from_O.y(), c.from_O.z()})
                      : "capsule\" fromto=\"" + nums({c.from_O.x(), c.from_O.y(), c.from_O.z(), c.to_O.x(), c.to_O.y(), c.to_O.z()})) +
              "\" size=\"" + num(c.radius_m) + "\" density=\"0\"" + contact + " friction=\"" + friction +
              "\" rgba=\"0 0 0 0\" group=\"3\"/>\n";
    }
    body.insert(body.rfind("</body>"), caps);
  }
  if (o.category != gift::ObjectCategory::kButtonBoxes) {
    x.body = body;
    return x;
  }
  // Button box: the mesh geom becomes visual only (it still carries the
  // mass); collision from the hull of the mesh without the button, plus
  // the articulated cap.
  const ButtonGeometry b = button_geometry(o);
  x.button_top_z_O = b.top_z_O;
  x.button_radius_m = b.radius_m;
  body.insert(body.find(geom_tag) + geom_tag.size(), " contype=\"0\" conaffinity=\"0\" group=\"0\"");
  std::string hull_vertices;
  for (const Eigen::Vector3d& v : b.hull_vertices_O) hull_vertices += nums({v.x(), v.y(), v.z()}) + " ";
  x.assets += "\n<mesh name=\"" + o.name + "_hull\" vertex=\"" + hull_vertices + "\"/>";
  const gift::CategoryInfo& info = gift::category_info(o.category);
  const double cap_half = 0.5 * (b.top_z_O - b.top_face_z_O) + 0.5 * judge.switch_travel_m;
  const std::string friction = nums({info.friction_slide, info.friction_torsion, info.friction_roll});
  std::string extra =
      "  <geom name=\"" + o.name + "_hull\" type=\"mesh\" mesh=\"" + o.name +
      "_hull\" density=\"0\"" + contact + " friction=\"" + friction + "\" rgba=\"0 0 0 0\" group=\"3\"/>\n"
      "  <body name=\"" + o.name + "_button\" pos=\"0 0 " + num(b.top_z_O) + "\">\n"
      "    <joint name=\"" + o.name + "_button_joint\" type=\"slide\" axis=\"0 0 1\" limited=\"true\" "
      "range=\"" + nums({-std::max(0.012, judge.switch_travel_m + 0.004), 0.0}) +
      "\" stiffness=\"300\" springref=\"0.003\" damping=\"2\" armature=\"0.001\"/>\n"
      "    <geom name=\"" + o.name + "_button_cap\" type=\"cylinder\" size=\"" +
      nums({b.radius_m, cap_half}) + "\" pos=\"0 0 " + num(-cap_half) + "\" mass=\"0.02\"" + contact + " friction=\"" +
      friction + "\" rgba=\"0.9 0.15 0.1 1\"/>\n"
      "    <site name=\"" + o.name + "_button_top\" pos=\"0 0 0\" size=\"0.003\" rgba=\"1 1 0 0.3\"/>\n"
      "  </body>\n";
  body.insert(body.rfind("</body>"), extra);
  x.body = body;
  return x;
}

// Visual marks of the skill (no contact): D1 the wiping area, D2 the square.
std::string skill_marks(const ScenarioSpec& spec) {
  const JudgeParams& j = spec.judge;
  if (spec.skill == "D1") {
    return "<geom name=\"wiping_area\" type=\"box\" pos=\"" +
           nums({j.area_centre_m.x(), j.area_centre_m.y(), 0.0005}) + "\" size=\"" +
           nums({0.5 * j.area_size_m.x(), 0.5 * j.area_size_m.y(), 0.0005}) +
           "\" contype=\"0\" conaffinity=\"0\" rgba=\"0.1 0.7 0.2 1\"/>\n";
  }
  if (spec.skill == "D2") {
    std::string s;
    const double h = 0.5 * j.square_side_m;
    const Eigen::Rotation2Dd R(j.square_yaw_rad);
    for (int k = 0; k < 4; ++k) {
      const double a = k * kPi / 2;
      const Eigen::Vector2d mid = j.square_centre_m + R * Eigen::Vector2d(h * std::cos(a), h * std::sin(a));
      const double yaw = j.square_yaw_rad + a;
      s += "<geom name=\"square_side_" + std::to_string(k) + "\" type=\"box\" pos=\"" +
           nums({mid.x(), mid.y(), j.surface_z_m + 0.0003}) + "\" size=\"" + nums({0.001, h, 0.0003}) +
           "\" euler=\"0 0 " + num(yaw) + "\" contype=\"0\" conaffinity=\"0\" rgba=\"0.1 0.2 0.9 1\"/>\n";
    }
    return s;
  }
  return "";
}

std::string stl_path(const std::string& objects_dir, const gift::GeneratedObject& o) {
  return fs::weakly_canonical(fs::path(objects_dir) / gift::category_info(o.category).name / (o.name + ".stl"))
      .string();
}

struct Placement {
  Candidate candidate;
  DualQuaternion X_WO;
  bool target = false;
};

BuiltScene compose_once(const ScenarioSpec& spec, const std::vector<Placement>& placed,
                        const std::string& objects_dir, unsigned seed) {
  BaseHome home;
  std::string xml = strip_keyframe(inline_includes(read_text(spec.demo_scene),
                                                     fs::path(spec.demo_scene).parent_path()),
                                   home);
  std::string assets, bodies, qpos_objects;
  std::vector<ObjectXml> pieces;
  for (const Placement& p : placed) {
    const gift::GeneratedObject& o = p.candidate.object;
    ObjectXml x = object_xml(o, stl_path(objects_dir, o), p.X_WO, spec.judge, p.candidate.lying);
    assets += x.assets + "\n";
    bodies += x.body + "\n";
    const Eigen::Vector3d t = p.X_WO.translation();
    const Eigen::Quaterniond q = p.X_WO.rotation();
    qpos_objects += "  " + nums({t.x(), t.y(), t.z(), q.w(), q.x(), q.y(), q.z()});
    if (o.category == gift::ObjectCategory::kButtonBoxes) qpos_objects += " 0";
    pieces.push_back(x);
  }
  const std::string elements = "<asset>\n" + assets + "</asset>\n<worldbody>\n" + skill_marks(spec) + bodies +
                               "</worldbody>\n<keyframe>\n  <key name=\"home\" qpos=\"" + home.robot_qpos +
                               qpos_objects + "\" ctrl=\"" + home.ctrl + "\"/>\n</keyframe>\n";
  BuiltScene scene;
  scene.xml = insert_into_mjcf(xml, elements, spec.demo_scene);
  scene.model = load_mjcf_string(scene.xml, (fs::path(spec.demo_scene).parent_path() / "gift_built_scene.xml").string());
  scene.seed = seed;
  for (std::size_t i = 0; i < placed.size(); ++i) {
    const gift::GeneratedObject& o = placed[i].candidate.object;
    PlacedObject po;
    po.name = o.name;
    po.category = gift::category_info(o.category).name;
    po.body_id = mj_name2id(scene.model.get(), mjOBJ_BODY, o.name.c_str());
    po.X_WO = placed[i].X_WO;
    po.is_target = placed[i].target;
    if (o.category == gift::ObjectCategory::kButtonBoxes) {
      po.button_joint = o.name + "_button_joint";
      po.button_joint_id = mj_name2id(scene.model.get(), mjOBJ_JOINT, po.button_joint.c_str());
      po.button_top_z_O = pieces[i].button_top_z_O;
      po.button_radius_m = pieces[i].button_radius_m;
    }
    scene.objects.push_back(po);
  }
  return scene;
}

// Lying objects settle onto their collision proxies (capsules inscribed in
// the hull, object_xml) a fraction of a mm from the mesh's resting pose, and
// tilt onto other rings when an end ring is not carried by the proxies
// (markers_04: the grasp 5 mm off the scanned pose, the nib 4.4 mm short of
// the board): the scene is stepped (the arm held by gravity compensation)
// for settle_s and the objects' settled poses become the keyframe, so the
// scan at t = 0 sees them at rest.
BuiltScene compose(const ScenarioSpec& spec, std::vector<Placement> placed, const std::string& objects_dir,
                   unsigned seed) {
  BuiltScene scene = compose_once(spec, placed, objects_dir, seed);
  bool any_lying = false;
  for (const Placement& p : placed) any_lying = any_lying || p.candidate.lying;
  if (!any_lying) return scene;
  constexpr double settle_s = 1.0;
  const mjModel* m = scene.model.get();
  mjData* d = mj_makeData(m);
  mj_resetDataKeyframe(m, d, mj_name2id(m, mjOBJ_KEY, "home"));
  mj_forward(m, d);
  for (int i = 0; i < int(settle_s / m->opt.timestep); ++i) {
    for (int j = 0; j < 9 && j < m->nv; ++j) d->qfrc_applied[j] = d->qfrc_bias[j];
    mj_step(m, d);
  }
  for (std::size_t i = 0; i < placed.size(); ++i) {
    if (!placed[i].candidate.lying) continue;
    const int b = scene.objects[i].body_id;
    const int j = m->body_jntadr[b];
    const mjtNum* q = d->qpos + m->jnt_qposadr[j];
    placed[i].X_WO = DualQuaternion::from_position_quaternion(
        Eigen::Vector3d(q[0], q[1], q[2]), Eigen::Quaterniond(q[3], q[4], q[5], q[6]).normalized());
  }
  mj_deleteData(d);
  return compose_once(spec, placed, objects_dir, seed);
}

gift::GeneratedObject load_object(const std::string& objects_dir, const std::string& name) {
  return gift::read_generated_object(objects_dir, category_of_object(name), name);
}

}  // namespace

std::string category_of_object(const std::string& object_name) {
  const auto us = object_name.rfind('_');
  if (us == std::string::npos || us == 0)
    throw gift::InputError("object '" + object_name + "'", "is not a generated object name",
                           "names look like blocks_demo, cups_03 (see <build>/objects/objects.txt)");
  const std::string category = object_name.substr(0, us);
  gift::category_by_name(category, "object '" + object_name + "'");  // throws if unknown
  return category;
}

BuiltScene build_demo_scene(const ScenarioSpec& spec, const std::string& objects_dir) {
  Placement p;
  p.candidate = make_candidate(load_object(objects_dir, spec.demo_object), spec.rest);
  p.X_WO = pose_of(p.candidate, spec.demo_xy_m, spec.demo_yaw_rad);
  p.target = true;
  return compose(spec, {p}, objects_dir, 0);
}

BuiltScene build_test_scene(const ScenarioSpec& spec, const std::string& object_name, unsigned seed,
                            const std::string& objects_dir) {
  std::vector<std::string> names = {object_name};
  for (const std::string& d : spec.distractors)
    if (d != object_name) names.push_back(d);
  std::mt19937_64 rng(0x9E3779B97F4A7C15ull ^ (std::uint64_t(seed) * 0xBF58476D1CE4E5B9ull));
  std::uniform_real_distribution<double> ux(spec.placement.xy_min_m.x(), spec.placement.xy_max_m.x());
  std::uniform_real_distribution<double> uy(spec.placement.xy_min_m.y(), spec.placement.xy_max_m.y());
  std::uniform_real_distribution<double> uyaw(spec.placement.yaw_min_rad, spec.placement.yaw_max_rad);
  constexpr double kClearance = 0.02;  // m between footprints
  std::vector<Placement> placed;
  std::vector<Polygon> occupied;
  for (std::size_t i = 0; i < names.size(); ++i) {
    Placement p;
    // The test object rests like the demo object; distractors stand upright.
    p.candidate = make_candidate(load_object(objects_dir, names[i]), i == 0 ? spec.rest : RestPose::kUpright);
    p.target = i == 0;
    bool ok = false;
    for (int attempt = 0; attempt < 2000 && !ok; ++attempt) {
      const Eigen::Vector2d xy(ux(rng), uy(rng));
      const double yaw = uyaw(rng);
      const Polygon f = footprint_W(p.candidate, xy, yaw);
      if (!reachable(f, xy)) continue;
      ok = true;
      for (const Polygon& o : occupied) ok = ok && separated(f, o, kClearance);
      for (const TableRect& k : spec.keep_out) ok = ok && separated(f, rect(k), 0.005);
      if (ok) {
        p.X_WO = pose_of(p.candidate, xy, yaw);
        occupied.push_back(f);
      }
    }
    if (!ok)
      throw gift::InputError(spec.file + " 'placement'",
                             "no free, reachable place for '" + names[i] + "' (seed " + std::to_string(seed) + ")",
                             "widen the placement range, shrink keep_out or use fewer distractors");
    placed.push_back(std::move(p));
  }
  return compose(spec, placed, objects_dir, seed);
}

void write_built_scene(const BuiltScene& scene, const std::string& path) {
  std::ofstream out(path);
  if (!out) throw gift::InputError("file '" + path + "'", "cannot be written", "check the directory");
  out << scene.xml;
  if (!out) throw gift::InputError("file '" + path + "'", "write failed");
}

}  // namespace sim
