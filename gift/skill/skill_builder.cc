#include "gift/skill/skill_builder.h"

#include <chrono>
#include <cmath>
#include <limits>

#include "gift/core/error.h"
#include "gift/mesh/mesh_geometry.h"

namespace gift {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// Pad k's centre in G: the inner face at y = ±w/2, the box half a thickness beyond.
Eigen::Vector3d pad_centre_G(double width_m, int pad, const GripperGeometry& g) {
  const double s = pad == 0 ? 1.0 : -1.0;
  return Eigen::Vector3d(0.0, s * (0.5 * width_m + g.pad_half_size_m.y()), 0.0);
}

double min_pad_distance(const TriangleMesh& mesh, const DualQuaternion& X_WG, double w, int pad,
                        const GripperGeometry& g, int* nearest = nullptr) {
  double best = kInf;
  for (int i = 0; i < mesh.num_vertices(); ++i) {
    const double d = distance_to_pad(X_WG, w, pad, mesh.V.row(i).transpose(), g);
    if (d < best) {
      best = d;
      if (nearest) *nearest = i;
    }
  }
  return best;
}

// Signed distance of p to the mesh along the nearest vertex's normal
// (negative inside; exact for flat patches, a good estimate near the surface).
double signed_depth(const TriangleMesh& mesh, const Eigen::MatrixX3d& normals, const Eigen::Vector3d& p,
                    double* unsigned_distance = nullptr) {
  Eigen::Index k = 0;
  const double d2 = (mesh.V.rowwise() - p.transpose()).rowwise().squaredNorm().minCoeff(&k);
  if (unsigned_distance) *unsigned_distance = std::sqrt(d2);
  return (p - mesh.V.row(k).transpose()).dot(normals.row(k).transpose());
}

Eigen::VectorXd rif_values(const TriangleMesh& mesh, const Eigen::Vector3d& Q, double lambda_D) {
  Eigen::VectorXd f(mesh.num_vertices());
  for (int i = 0; i < mesh.num_vertices(); ++i)
    f[i] = std::max(1.0 - (mesh.V.row(i).transpose() - Q).norm() / lambda_D, 0.0);
  return f;
}

}  // namespace

double distance_to_pad(const DualQuaternion& X_WG, double width_m, int pad, const Eigen::Vector3d& p_W,
                       const GripperGeometry& g) {
  const Eigen::Vector3d p_G = X_WG.conjugate().transform_point(p_W) - pad_centre_G(width_m, pad, g);
  const Eigen::Vector3d outside = (p_G.cwiseAbs() - g.pad_half_size_m).cwiseMax(0.0);
  return outside.norm();
}

Skill build_skill(const DemoRecording& rec, const SceneObjects& scan, const std::string& name,
                  const SkillBuildOptions& opt, SkillBuildReport* report) {
  SkillBuildReport local;
  SkillBuildReport& rep = report ? *report : local;
  check_pose_trajectory(rec.poses, "demonstration");
  const int n = int(rec.poses.size());
  if (int(rec.gripper_width_m.size()) != n || int(rec.object_held.size()) != n)
    throw InputError("demonstration", "needs one gripper width and one held flag per pose");
  if (!rec.contact_force_W.empty() && int(rec.contact_force_W.size()) != n)
    throw InputError("demonstration", "has contact forces for some poses only", "one per pose or none");
  if (scan.objects.empty())
    throw InputError("demo scan", "found no object", "check the demo scene and the perception");
  for (size_t i = 1; i < rec.events.size(); ++i)
    if (rec.events[i].t_s < rec.events[i - 1].t_s) throw InputError("demonstration", "events are not in time order");
  const GripperGeometry& g = opt.gripper;

  Skill s;
  s.name = name;
  s.parameters = opt.parameters;
  s.table_plane_W = scan.table_plane_W;
  s.table_plane_W /= s.table_plane_W.head<3>().norm();
  // Grasp: a close event after which the fingers hold something between
  // them; a closed gripper pressing with both fingertips (pads together,
  // both touching the object) is a touch.
  const auto holds = [&](int i) {
    return rec.object_held[size_t(i)] && rec.gripper_width_m[size_t(i)] > opt.min_grasp_width_m;
  };
  bool grasps = false;
  for (const auto& e : rec.events) {
    if (e.action != SkillGripperEvent::kClose) continue;
    for (int i = 0; i < n && !grasps; ++i) grasps = rec.poses[size_t(i)].t_s >= e.t_s && holds(i);
  }
  s.shape = grasps ? SkillShape::kGrasp : SkillShape::kTouch;

  // Segments: split at each event (the first pose at or after its time).
  std::vector<int> start = {0};
  std::vector<SkillGripperEvent> start_event = {SkillGripperEvent::kNone};
  for (const auto& e : rec.events) {
    int i = 0;
    while (i < n && rec.poses[size_t(i)].t_s < e.t_s - 1e-9) ++i;
    if (i >= n) break;
    if (i == start.back()) {
      start_event.back() = e.action;  // two events at once: the later one wins
      continue;
    }
    start.push_back(i);
    start_event.push_back(e.action);
  }
  start.push_back(n);
  int close_segment = -1;
  for (size_t k = 0; k + 1 < start.size(); ++k) {
    SkillSegment seg;
    seg.start_event = start_event[k];
    if (s.shape == SkillShape::kGrasp && seg.start_event == SkillGripperEvent::kClose && close_segment < 0) {
      // The grasping close: the first close followed by holding.
      for (int i = start[k]; i < n && close_segment < 0; ++i)
        if (holds(i)) close_segment = int(k);
    }
    for (int i = start[k]; i < start[k + 1]; ++i) {
      seg.poses.push_back(rec.poses[size_t(i)]);
      seg.gripper_width_m.push_back(rec.gripper_width_m[size_t(i)]);
      if (int(rec.contact_force_W.size()) == n) seg.contact_force_W.push_back(rec.contact_force_W[size_t(i)]);
    }
    s.segments.push_back(std::move(seg));
  }
  const auto locate = [&](int i, int* seg, int* idx) {
    for (size_t k = 0; k + 1 < start.size(); ++k)
      if (i >= start[k] && i < start[k + 1]) {
        *seg = int(k), *idx = i - start[k];
        return;
      }
  };

  // Object of interest and contact pose.
  int obj = -1, contact = -1;
  double obj_dist = kInf;
  if (s.shape == SkillShape::kGrasp) {
    const int last = start[size_t(close_segment)] - 1 >= 0 ? start[size_t(close_segment)] - 1 : 0;
    const Eigen::Vector3d p_tcp = rec.poses[size_t(last)].X_WG.translation();
    for (size_t o = 0; o < scan.objects.size(); ++o) {
      const double d = (scan.objects[o].mesh_W.V.rowwise() - p_tcp.transpose()).rowwise().norm().minCoeff();
      if (d < obj_dist) obj_dist = d, obj = int(o);
    }
    // First pose after the close event held, with the pads steady for settle_s.
    const double rate = (n > 1) ? (n - 1) / (rec.poses.back().t_s - rec.poses.front().t_s) : 100.0;
    const int win = std::max(1, int(std::lround(opt.settle_s * rate)));
    for (int i = start[size_t(close_segment)]; i + win < n; ++i) {
      bool ok = true;
      for (int k = i; k <= i + win && ok; ++k)
        ok = holds(k) &&
             std::abs(rec.gripper_width_m[size_t(k)] - rec.gripper_width_m[size_t(i)]) < 5e-4;
      if (ok) {
        contact = i;
        break;
      }
    }
    if (contact < 0)
      throw InputError("demonstration", "closes the gripper but never holds an object steadily",
                       "check the hand path's grasp (pause while the fingers close)");
    rep.notes.push_back("grasp: object of interest nearest the TCP at the close event (" +
                        std::to_string(1e3 * obj_dist) + " mm)");
  } else {
    // Touch: fingertips' closest approach over the path picks the object, the
    // deepest press on it the contact.
    for (size_t o = 0; o < scan.objects.size(); ++o) {
      const TriangleMesh& m = scan.objects[o].mesh_W;
      for (int i = 0; i < n; i += 2) {
        const Eigen::Vector3d tip = rec.poses[size_t(i)].X_WG.transform_point(Eigen::Vector3d(0, 0, g.tip_offset_m));
        const double d = (m.V.rowwise() - tip.transpose()).rowwise().norm().minCoeff();
        if (d < obj_dist) obj_dist = d, obj = int(o);
      }
    }
    const TriangleMesh& m = scan.objects[size_t(obj)].mesh_W;
    const Eigen::MatrixX3d N = vertex_normals(m);
    double deepest = kInf;
    for (int i = 0; i < n; ++i) {
      const Eigen::Vector3d tip = rec.poses[size_t(i)].X_WG.transform_point(Eigen::Vector3d(0, 0, g.tip_offset_m));
      double ud = 0;
      const double sd = signed_depth(m, N, tip, &ud);
      if (ud < 0.03 && sd < deepest) deepest = sd, contact = i;
    }
    if (contact < 0 || deepest > opt.contact_tolerance_m)
      throw InputError("demonstration", "never touches an object with the fingertips (closest " +
                                            std::to_string(1e3 * obj_dist) + " mm)",
                       "check the hand path");
    rep.notes.push_back("touch: deepest fingertip press " + std::to_string(-1e3 * deepest) + " mm");
  }
  rep.object_index = obj;
  rep.object_distance_m = obj_dist;
  const SceneObject& so = scan.objects[size_t(obj)];
  s.demo_object = so.label;
  s.X_WO = so.X_WO;
  s.mesh_W = so.mesh_W;
  s.mesh_W.name = so.label;
  locate(contact, &s.contact_segment, &s.contact_index);
  const DualQuaternion X_c = rec.poses[size_t(contact)].X_WG;
  const double w_c = std::max(0.0, rec.gripper_width_m[size_t(contact)]);  // closed pads squeeze to slightly < 0
  s.X_WG_contact = X_c;
  s.contact_width_m = w_c;
  s.approach_W = X_c.transform_vector(Eigen::Vector3d::UnitZ()).normalized();

  // RIF per finger.
  const TriangleMesh& mesh = s.mesh_W;
  const char* finger_name[2] = {"rif_left", "rif_right"};
  for (int k = 0; k < 2; ++k) {
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
    int count = 0;
    for (int i = 0; i < mesh.num_vertices(); ++i) {
      const Eigen::Vector3d p = mesh.V.row(i).transpose();
      if (distance_to_pad(X_c, w_c, k, p, g) <= opt.contact_tolerance_m) sum += p, ++count;
    }
    int nearest = 0;
    const double dmin = min_pad_distance(mesh, X_c, w_c, k, g, &nearest);
    const Eigen::Vector3d Q = count > 0 ? Eigen::Vector3d(sum / count) : Eigen::Vector3d(mesh.V.row(nearest).transpose());
    if (count == 0)
      rep.notes.push_back(std::string(finger_name[k]) + ": no vertex within tolerance, nearest at " +
                          std::to_string(1e3 * dmin) + " mm");
    s.finger_contacts_W[size_t(k)] = Q;
    SkillFunction f;
    f.name = finger_name[k];
    f.kind = FunctionKind::kRif;
    f.values = rif_values(mesh, Q, opt.parameters.lambda_D);
    f.point_W = Q;
    f.segment = s.contact_segment;
    f.pose_index = s.contact_index;
    s.functions.push_back(std::move(f));
  }

  // EIF per contacted plane, while the object is held (rigidly with the hand).
  if (s.shape == SkillShape::kGrasp) {
    std::vector<Eigen::Vector4d> planes = {s.table_plane_W};
    for (Eigen::Vector4d p : opt.extra_planes_W) planes.push_back(p / p.head<3>().norm());
    const DualQuaternion X_cinv = X_c.conjugate();
    // The hold from the contact pose on ends at its last held pose. A pad
    // flickering off for a sample (a bottle pressed on the table at its
    // put-down: 10 ms) with the hold back after it and no open command in
    // between does not end it; the EIF search below runs through such gaps
    // (a D3 demo's EIF pose fell on the lift because of one; D2's EIF pose
    // fell at the grasp (session 7) or at the tip's touchdown on the board
    // (session 8) because of one, not at the end of the square).
    if (!std::isfinite(opt.hold_gap_max_s) || opt.hold_gap_max_s < 0.0)
      throw InputError("skill build options", "hold_gap_max_s must be finite and >= 0 (s)", "0 ends the hold at the first lost sample");
    int held_end = contact;
    for (int i = contact; i < n;) {
      if (holds(i)) {
        held_end = i++;
        continue;
      }
      int j = i;
      while (j < n && !holds(j)) ++j;
      if (j == n || rec.poses[size_t(j)].t_s - rec.poses[size_t(i)].t_s > opt.hold_gap_max_s) break;
      bool opened = false;
      for (const auto& e : rec.events)
        opened |= e.action == SkillGripperEvent::kOpen && e.t_s >= rec.poses[size_t(std::max(i - 1, 0))].t_s &&
                  e.t_s <= rec.poses[size_t(j)].t_s;
      if (opened) break;
      i = j;
    }
    for (size_t pl = 0; pl < planes.size(); ++pl) {
      const Eigen::Vector3d nrm = planes[pl].head<3>();
      const double d0 = planes[pl][3];
      // Lowest vertex above the plane at every held pose; the EIF pose is the
      // LAST pose within 1 mm of the deepest approach ("the faces touching the
      // table at the end": a put-down, or the end of a pressed wipe).
      std::vector<double> dmins;
      for (int i = contact; i <= held_end; ++i) {  // after it: released, no longer moved by the hand
        const DualQuaternion M = rec.poses[size_t(i)].X_WG * X_cinv;  // x(t) x_c*
        const Eigen::Matrix3d R = M.rotation().toRotationMatrix();
        const Eigen::Vector3d t = M.translation();
        // min over vertices of n·(R p + t) + d
        dmins.push_back(((mesh.V * R.transpose()) * nrm).minCoeff() + nrm.dot(t) + d0);
      }
      double best = kInf;
      int best_i = -1;
      for (double d : dmins) best = std::min(best, d);
      for (size_t k = 0; k < dmins.size(); ++k)
        if (dmins[k] <= best + 0.001) best_i = contact + int(k);
      if (best_i >= 0) best = dmins[size_t(best_i - contact)];
      if (best_i < 0 || best > opt.parameters.lambda_p) continue;
      const DualQuaternion M = rec.poses[size_t(best_i)].X_WG * X_cinv;
      SkillFunction f;
      f.name = pl == 0 ? "eif_table" : "eif_plane" + std::to_string(pl);
      f.kind = FunctionKind::kEif;
      f.values = Eigen::VectorXd::Zero(mesh.num_vertices());
      Eigen::Vector3d c = Eigen::Vector3d::Zero();
      int cnt = 0;
      for (int v = 0; v < mesh.num_vertices(); ++v) {
        const Eigen::Vector3d p = M.transform_point(mesh.V.row(v).transpose());
        if (nrm.dot(p) + d0 <= best + opt.parameters.lambda_p) f.values[v] = 1.0, c += p, ++cnt;
      }
      c /= std::max(cnt, 1);
      f.point_W = c - (nrm.dot(c) + d0) * nrm;  // o_k: the region's centroid on the plane
      f.normal_W = nrm;
      locate(best_i, &f.segment, &f.pose_index);
      rep.notes.push_back(f.name + ": " + std::to_string(cnt) + " vertices, lowest " +
                          std::to_string(1e3 * best) + " mm from the plane");
      s.functions.push_back(std::move(f));
    }
    if (functions_of_kind(s, FunctionKind::kEif).empty())
      throw InputError("demonstration", "the held object never comes within lambda_p of the table or a known plane",
                       "check the hand path (the task should put the object on a surface)");
  }

  const auto t0 = std::chrono::steady_clock::now();
  s.basis = compute_laplace_basis(s.mesh_W, std::min(opt.basis_size, s.mesh_W.num_vertices() - 1), opt.eigen);
  rep.basis_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  s.segments[0].name = "start";
  for (size_t k = 0; k < s.segments.size(); ++k) {
    SkillSegment& seg = s.segments[k];
    if (s.shape == SkillShape::kTouch) seg.name = k == 0 ? "touch" : "after_" + std::string(to_string(seg.start_event));
    else if (int(k) < close_segment) seg.name = "approach";
    else if (int(k) == close_segment) seg.name = "task";
    else seg.name = seg.start_event == SkillGripperEvent::kOpen ? "retreat" : "task" + std::to_string(k);
  }
  check_skill(s, "skill '" + name + "'");
  return s;
}

}  // namespace gift
