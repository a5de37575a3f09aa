#include "gift/skill/skill.h"

#include <cmath>

#include "gift/core/error.h"

namespace gift {

const char* to_string(SkillShape shape) { return shape == SkillShape::kTouch ? "touch" : "grasp"; }

const char* to_string(SkillGripperEvent event) {
  switch (event) {
    case SkillGripperEvent::kClose: return "close";
    case SkillGripperEvent::kOpen: return "open";
    default: return "none";
  }
}

std::vector<const SkillFunction*> functions_of_kind(const Skill& skill, FunctionKind kind) {
  std::vector<const SkillFunction*> out;
  for (const SkillFunction& f : skill.functions)
    if (f.kind == kind) out.push_back(&f);
  return out;
}

void check_skill(const Skill& s, const std::string& name) {
  const auto fail = [&](const std::string& field, const std::string& problem) {
    throw InputError(name + " field '" + field + "'", problem);
  };
  if (s.version != Skill::kVersion) fail("version", "is " + std::to_string(s.version) + ", expected 1");
  if (s.name.empty()) fail("name", "is empty");
  const int nV = s.mesh_W.num_vertices();
  if (nV < 4 || s.mesh_W.num_faces() < 4) fail("mesh_file", "mesh has too few vertices or faces");
  if (!s.mesh_W.V.allFinite()) fail("mesh_file", "mesh has non-finite vertices");
  if (s.basis.num_vertices() != nV)
    fail("basis_file", "basis has " + std::to_string(s.basis.num_vertices()) + " vertices, the mesh " +
                           std::to_string(nV));
  if (s.basis.size() < 2) fail("basis_file", "basis has fewer than 2 eigenfunctions");
  if (!s.X_WO.is_unit(1e-6)) fail("X_WO", "is not a unit pose");
  if (s.segments.empty()) fail("segments", "is empty");
  for (size_t i = 0; i < s.segments.size(); ++i) {
    const SkillSegment& g = s.segments[i];
    const std::string f = "segments[" + std::to_string(i) + "]";
    try {
      check_pose_trajectory(g.poses, f + ".poses");
    } catch (const InputError& e) {
      fail(f + ".poses", e.problem());
    }
    if (g.gripper_width_m.size() != g.poses.size())
      fail(f + ".gripper_width_m", "has " + std::to_string(g.gripper_width_m.size()) + " values for " +
                                       std::to_string(g.poses.size()) + " poses");
    if (!g.contact_force_W.empty() && g.contact_force_W.size() != g.poses.size())
      fail(f + ".contact_force_W", "has " + std::to_string(g.contact_force_W.size()) + " forces for " +
                                       std::to_string(g.poses.size()) + " poses (one per pose or none)");
    for (const Eigen::Vector3d& fc : g.contact_force_W)
      if (!fc.allFinite()) fail(f + ".contact_force_W", "has a value that is not finite");
    if (i > 0 && !(g.poses.front().t_s > s.segments[i - 1].poses.back().t_s))
      fail(f + ".poses", "starts before the previous segment ends");
  }
  const auto check_index = [&](int seg, int idx, const std::string& f) {
    if (seg < 0 || seg >= int(s.segments.size())) fail(f + ".segment", "is out of range");
    if (idx < 0 || idx >= int(s.segments[size_t(seg)].poses.size())) fail(f + ".index", "is out of range");
  };
  check_index(s.contact_segment, s.contact_index, "contact");
  if (!s.X_WG_contact.is_unit(1e-6)) fail("contact.X_WG", "is not a unit pose");
  if (!(std::abs(s.approach_W.norm() - 1.0) < 1e-6)) fail("contact.approach_W", "is not a unit vector");
  if (!(s.contact_width_m >= 0.0)) fail("contact.width_m", "must be >= 0");
  if (!(std::abs(s.table_plane_W.head<3>().norm() - 1.0) < 1e-6))
    fail("table_plane_W", "normal is not a unit vector");
  bool has_rif = false, has_eif = false;
  for (size_t i = 0; i < s.functions.size(); ++i) {
    const SkillFunction& f = s.functions[i];
    const std::string n = "functions[" + std::to_string(i) + "]";
    if (f.name.empty()) fail(n + ".name", "is empty");
    if (f.values.size() != nV)
      fail(n + ".values", "has " + std::to_string(f.values.size()) + " values, the mesh " +
                              std::to_string(nV) + " vertices");
    if (!f.values.allFinite() || f.values.minCoeff() < 0.0 || f.values.maxCoeff() > 1.0)
      fail(n + ".values", "must lie in [0, 1]");
    if (f.kind == FunctionKind::kEif && !(std::abs(f.normal_W.norm() - 1.0) < 1e-6))
      fail(n + ".normal_W", "an EIF needs the contacted plane's unit normal");
    check_index(f.segment, f.pose_index, n);
    (f.kind == FunctionKind::kRif ? has_rif : has_eif) = true;
  }
  if (!has_rif) fail("functions", "has no RIF");
  if (s.shape == SkillShape::kGrasp && !has_eif) fail("functions", "a grasp skill needs an EIF");
  const SkillParameters& p = s.parameters;
  if (!(p.lambda_D > 0)) fail("parameters.lambda_D", "must be > 0 (m)");
  if (!(p.lambda_p > 0)) fail("parameters.lambda_p", "must be > 0 (m)");
  if (!(p.delta > 0 && p.delta <= 1)) fail("parameters.delta", "must be in (0, 1]");
  if (!(p.theta_rad > 0 && p.theta_rad <= M_PI)) fail("parameters.theta_rad", "must be in (0, pi]");
  if (!(p.grasp_force_n > 0)) fail("parameters.grasp_force_n", "must be > 0 (N)");
  if (!(p.open_width_m > 0)) fail("parameters.open_width_m", "must be > 0 (m)");
}

}  // namespace gift
