#include "gift/pipeline/imitation.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <limits>

#include "gift/core/error.h"
#include "gift/fmap/point_map.h"
#include "gift/fmap/selection_score.h"
#include "gift/fmap/transfer.h"
#include "gift/mesh/mesh_geometry.h"
#include "gift/motion/blend.h"
#include "gift/motion/path_rebuild.h"
#include "gift/perception/poisson_mesher.h"
#include "gift/pipeline/axial_symmetry.h"
#include "gift/pipeline/grasp_depth.h"
#include "gift/pipeline/grown_transfer.h"
#include "gift/pipeline/jaw_alignment.h"
#include "gift/pipeline/path_feasibility.h"
#include "gift/spectral/eigenbasis.h"

namespace gift {
namespace {

using Clock = std::chrono::steady_clock;
double since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }
double process_cpu_s() { return double(std::clock()) / CLOCKS_PER_SEC; }  // all threads

// A per-pose field of segments [first, last) of the skill (poses, contact
// forces), from `from_index` of the first; empty when a segment's field does
// not have one entry per pose (a skill recorded without forces).
template <typename T>
std::vector<T> concat_field(const Skill& s, int first, int last, int from_index,
                            std::vector<T> SkillSegment::*field) {
  std::vector<T> out;
  for (int k = first; k < last; ++k) {
    const SkillSegment& g = s.segments[size_t(k)];
    const std::vector<T>& v = g.*field;
    if (v.size() != g.poses.size()) return {};
    for (size_t i = (k == first ? size_t(from_index) : 0); i < v.size(); ++i) out.push_back(v[i]);
  }
  return out;
}

PoseTrajectory concat(const Skill& s, int first, int last, int from_index = 0) {
  return concat_field(s, first, last, from_index, &SkillSegment::poses);
}

std::vector<Eigen::Vector3d> concat_forces(const Skill& s, int first, int last, int from_index = 0) {
  return concat_field(s, first, last, from_index, &SkillSegment::contact_force_W);
}

// x'_i = g x_i with g = goal x_ref*.
PoseTrajectory moved(const PoseTrajectory& path, const DualQuaternion& goal, const DualQuaternion& ref) {
  const DualQuaternion g = (goal * ref.conjugate()).normalized();
  PoseTrajectory out = path;
  for (TimedPose& p : out) p.X_WG = (g * p.X_WG).normalized();
  return out;
}

// x'_i = x_i h with h = ref* goal: the demo's motion applied in the moved
// frame, so the object follows the demo object's own trajectory (below).
PoseTrajectory moved_in_tool(const PoseTrajectory& path, const DualQuaternion& goal, const DualQuaternion& ref) {
  const DualQuaternion h = (ref.conjugate() * goal).normalized();
  PoseTrajectory out = path;
  for (TimedPose& p : out) p.X_WG = (p.X_WG * h).normalized();
  return out;
}

// A joint-space move to the path's start when it starts farther than
// joint_move_min_m / joint_move_min_deg from the TCP: the same targets as the
// whole-path check's (path_feasibility.h joint_move_target); no move without
// an IK solution at the start (the caller blends in from where the arm is).
Status joint_move_to_start(RobotInterface& robot, const PoseTrajectory& path, const ImitationOptions& o,
                           double* robot_s, std::vector<std::string>* notes) {
  RobotState st;
  Status s = robot.read_state(st);
  if (!s.ok()) return s;
  if (!o.kinematics || st.joints.q.size() != o.kinematics->dof()) return s;
  const JointMoveTarget jm = joint_move_target(*o.kinematics, o.X_WB, st.joints.q, st.X_WG, path, o.joint_move_min_m,
                                               o.joint_move_min_deg, o.ik);
  const IkResult& hard = jm.lowest;
  const IkResult& start = jm.start;
  char buf[200];
  std::snprintf(buf, sizeof buf, "joint move to the part's start: IK at its lowest pose %s (%.1f mm), at the start %s (%.1f mm)",
                hard.success ? "solved" : "failed", 1e3 * hard.position_error_m, start.success ? "solved" : "failed",
                1e3 * start.position_error_m);
  if (jm.needed) notes->push_back(buf);
  if (jm.needed && start.success) {
    const double dq = (start.q - st.joints.q).cwiseAbs().maxCoeff();
    const double T = std::max(1.0, dq / o.joint_speed_rad_s);
    s = robot.follow_joint_trajectory({{0.0, st.joints.q}, {T, start.q}});
    *robot_s += T;
  }
  return s;
}

// Blended in from the robot's actual pose, within the speed limits, then followed.
// joint_move: the part may start with a joint-space move (ImitationOptions::
// kinematics); never while holding the object on the table (it would be
// dragged along).
Status follow_from_here(RobotInterface& robot, PoseTrajectory path, const ImitationOptions& o,
                        double* robot_s, std::vector<std::string>* notes, bool joint_move,
                        bool in_contact_ok = false, const ContactForceSpec* contact = nullptr) {
  Status s;
  if (joint_move) {
    s = joint_move_to_start(robot, path, o, robot_s, notes);
    if (!s.ok()) return s;
  }
  RobotState st;
  s = robot.read_state(st);
  if (!s.ok()) return s;
  if (path.size() < 2) {
    const double t0 = path.empty() ? 0.0 : path.front().t_s;
    const DualQuaternion goal = path.empty() ? st.X_WG : path.front().X_WG;
    path = screw_segment(st.X_WG, goal, t0, o.limits);
  } else {
    const double dur = path.back().t_s - path.front().t_s;
    BlendOptions b;
    b.duration_s = std::min(o.blend_s, 0.9 * dur);
    path = blend_from_start(path, st.X_WG, b);
  }
  path = respect_speed_limits(path, o.limits, TimeScaling::kPerSegment);
  TrackingReport rep;
  ContactForceReport crep;
  s = contact ? robot.follow_pose_trajectory_in_contact(path, *contact, &rep, &crep) : robot.follow_pose_trajectory(path, &rep);
  if (contact && s.code == StatusCode::kNotReady) {
    notes->push_back("robot cannot track a contact force (" + s.reason + "): plain tracking");
    s = robot.follow_pose_trajectory(path, &rep);
  } else if (contact) {
    char buf[220];
    std::snprintf(buf, sizeof buf, "contact part (%.1f N, search %.0f mm): force max %.1f N, mean %.1f N in contact %.0f %% of the time, offset %.1f .. %.1f mm",
                  contact->force_n, 1e3 * contact->max_advance_m, crep.max_force_n, crep.mean_force_n, 100 * crep.contact_fraction,
                  1e3 * crep.min_offset_m, 1e3 * crep.max_offset_m);
    notes->push_back(buf);
  }
  *robot_s += rep.duration_s;
  if (s.code == StatusCode::kTimeout && in_contact_ok && rep.final_position_error_m <= o.contact_residual_max_m &&
      rep.final_rotation_error_rad <= o.contact_residual_max_deg * M_PI / 180.0) {
    char buf[200];
    std::snprintf(buf, sizeof buf, "part ended %.1f mm / %.2f deg short of its goal, pushing on a contact (accepted)",
                  1e3 * rep.final_position_error_m, rep.final_rotation_error_rad * 180.0 / M_PI);
    notes->push_back(buf);
    return Status::Ok();
  }
  return s;
}

Eigen::VectorXd max_of(const std::vector<const Eigen::VectorXd*>& fs) {
  Eigen::VectorXd m = *fs.front();
  for (const Eigen::VectorXd* f : fs) m = m.cwiseMax(*f);
  return m;
}

std::string region_note(const std::string& what, const WeightedRegion& r, const DualQuaternion& X_WO) {
  const Eigen::Vector3d c = X_WO.conjugate().transform_point(r.centroid_W);
  const Eigen::Vector3d n = X_WO.conjugate().transform_vector(r.normal_W);
  char buf[200];
  std::snprintf(buf, sizeof buf, "%s: %d vertices, centroid_O (%.4f %.4f %.4f) m, normal_O (%.2f %.2f %.2f)",
                what.c_str(), r.vertices, c.x(), c.y(), c.z(), n.x(), n.y(), n.z());
  return buf;
}

}  // namespace

std::vector<ObjectMatch> match_objects(const Skill& skill, const SceneObjects& scan,
                                       const MatchOptions& match_options) {
  if (match_options.init != "aligned" && match_options.init != "descriptors")
    throw InputError("map init '" + match_options.init + "'", "is not aligned or descriptors");
  const MapPipelineOptions& options = match_options.map;
  std::vector<ObjectMatch> out;
  const int k = std::max(options.k0, options.k_final);
  if (skill.basis.size() < k)
    throw InputError("skill '" + skill.name + "' basis", "has " + std::to_string(skill.basis.size()) +
                                                          " eigenpairs, the map needs " + std::to_string(k));
  for (size_t i = 0; i < scan.objects.size(); ++i) {
    ObjectMatch m;
    m.object = int(i);
    const TriangleMesh& mesh = scan.objects[i].mesh_W;
    try {
      const auto t0 = Clock::now();
      const double c0 = process_cpu_s();
      LaplaceBasis dst = compute_laplace_basis(mesh, k, options.eigen);
      const double basis_s = since(t0), basis_cpu_s = process_cpu_s() - c0;
      const bool aligned = match_options.init == "aligned";
      // The aligned init replaces the descriptor map's point map: only the fit
      // at k0 (the paper's score R(C_fit)) is needed from the descriptor
      // pipeline, not its ZoomOut to k_final (~1/3 of the map stage's CPU;
      // R(C_fit) is taken before ZoomOut, so it is the same number).
      MapPipelineOptions fit_options = options;
      if (aligned) fit_options.k_final = options.k0;
      MapPipelineResult r =
          estimate_map_from_bases(skill.basis.truncated(k), std::move(dst), fit_options, &skill.mesh_W, &mesh);
      m.score = r.score;
      m.dst_to_src = std::move(r.dst_to_src);
      m.timings = r.timings;
      m.timings.basis_s = basis_s;
      m.timings.basis_cpu_s = basis_cpu_s;
      m.timings.total_s += basis_s;
      m.timings.total_cpu_s += basis_cpu_s;
      if (aligned) {
        AlignedMapOptions ao = match_options.aligned;
        ao.zoomout.k_final = options.k_final;
        const auto ta = Clock::now();
        const double ca = process_cpu_s();
        AlignedMapResult a = aligned_point_map(skill.mesh_W, r.src_basis, mesh, r.dst_basis, ao);
        m.dst_to_src = std::move(a.dst_to_src);
        m.chamfer_m = a.chamfer_m[size_t(a.chosen)];
        m.warped = a.warped[size_t(a.chosen)];
        // R(C) of the aligned map's own functional map at k0.
        m.aligned_score = selection_score(
            functional_map_from_point_map(m.dst_to_src, r.src_basis, r.dst_basis, options.k0, options.k0), options.score);
        m.aligned_s = since(ta);
        m.aligned_cpu_s = process_cpu_s() - ca;
        m.timings.total_s += m.aligned_s;
        m.timings.total_cpu_s += m.aligned_cpu_s;
      }
    } catch (const InputError& e) {
      m.error = e.what();
      m.score = -std::numeric_limits<double>::infinity();
    }
    out.push_back(std::move(m));
  }
  return out;
}

double selection_key(const ObjectMatch& m, const std::string& rule) {
  if (rule == "aligned_score") return m.aligned_score;
  if (rule == "chamfer") return -m.chamfer_m;
  if (rule == "score") return m.score;
  throw InputError("selection '" + rule + "'", "is not score, aligned_score or chamfer");
}

int select_match(const std::vector<ObjectMatch>& matches, const std::string& rule) {
  selection_key(ObjectMatch{}, rule);  // an unknown rule throws even with no match
  int best = -1;
  double best_key = 0.0;
  for (size_t i = 0; i < matches.size(); ++i) {
    const ObjectMatch& m = matches[i];
    if (!m.error.empty()) continue;
    const double k = selection_key(m, rule);
    if (std::isnan(k)) continue;
    // Ties: the lower scan index (the scan's order is deterministic: by x, then y).
    if (best < 0 || k > best_key || (k == best_key && m.object < matches[size_t(best)].object)) best = int(i), best_key = k;
  }
  return best;
}

ImitationOutcome imitate(RobotInterface& robot, const Skill& skill, const SceneObjects& scan,
                         const ImitationOptions& o) {
  check_skill(skill, "skill '" + skill.name + "'");
  ImitationOutcome out;
  const auto fail = [&](const std::string& stage, const Status& s) {
    out.failure_stage = stage;
    out.status = s;
    return out;
  };
  const auto plan_fail = [&](const std::string& why) {
    return fail("plan", Status::Error(StatusCode::kInvalidArgument, why));
  };
  if (scan.objects.empty()) return fail("map", Status::Error(StatusCode::kInvalidArgument, "the scan found no object"));

  // 1. Maps and selection.
  auto t0 = Clock::now();
  out.matches = match_objects(skill, scan, o.match);
  out.stage_s.push_back({"map", since(t0)});
  t0 = Clock::now();
  selection_key(ObjectMatch{}, o.select);  // an unknown rule is named first
  if (o.select != "score" && o.match.init != "aligned")
    throw InputError("selection '" + o.select + "'", "needs the aligned map init");
  const int chosen = select_match(out.matches, o.select);
  out.selected = chosen < 0 ? -1 : out.matches[size_t(chosen)].object;
  if (out.selected < 0) return fail("map", Status::Error(StatusCode::kInvalidArgument, "no scanned object could be mapped"));
  for (ObjectMatch& m : out.matches)
    if (m.object != out.selected) m.dst_to_src.clear();
  const ObjectMatch& match = out.matches[size_t(out.selected)];
  const SceneObject& obj = scan.objects[size_t(out.selected)];
  for (const SkillFunction& f : skill.functions)
    out.transferred.push_back(transfer_by_point_map(match.dst_to_src, f.values).col(0));
  const auto transferred_of = [&](const SkillFunction* f) -> const Eigen::VectorXd& {
    return out.transferred[size_t(f - skill.functions.data())];
  };
  const double delta = skill.parameters.delta;
  const std::vector<const SkillFunction*> rifs = functions_of_kind(skill, FunctionKind::kRif);

  if (skill.shape == SkillShape::kTouch) {
    // 2. Goal of the closed gripper relative to the transferred RIF region.
    std::vector<const Eigen::VectorXd*> demo_f, new_f;
    for (const SkillFunction* f : rifs) demo_f.push_back(&f->values), new_f.push_back(&transferred_of(f));
    const WeightedRegion demo_region = weighted_region(skill.mesh_W, max_of(demo_f), delta);
    const WeightedRegion new_region = weighted_region(obj.mesh_W, max_of(new_f), delta);
    out.region_vertices = new_region.vertices;
    if (new_region.vertices == 0) return plan_fail("the transferred RIF has no vertex >= delta");
    out.notes.push_back(region_note("demo RIF region", demo_region, skill.X_WO));
    out.notes.push_back(region_note("transferred RIF region", new_region, obj.X_WO));
    out.X_WG_goal = touch_goal(demo_region, new_region, skill.X_WG_contact);
    const PoseTrajectory path = moved(concat(skill, 0, int(skill.segments.size())), out.X_WG_goal, skill.X_WG_contact);
    out.stage_s.push_back({"plan", since(t0)});
    t0 = Clock::now();
    RobotState st;
    Status s = robot.read_state(st);
    if (s.ok() && std::abs(st.gripper_width_m - skill.contact_width_m) > 0.002) s = robot.move_gripper(skill.contact_width_m);
    if (s.ok()) s = follow_from_here(robot, path, o, &out.execute_robot_s, &out.notes, true);
    out.stage_s.push_back({"execute", since(t0)});
    if (!s.ok()) return fail("execute", s);
    out.status = Status::Ok();
    return out;
  }

  // 3. Grasp skills.
  const SkillFunction* left = nullptr;
  const SkillFunction* right = nullptr;
  for (const SkillFunction* f : rifs) (f->name == "rif_right" ? right : left) = f;
  if (!left || !right) return plan_fail("a grasp skill needs rif_left and rif_right");
  // The grasp lies in the segment that starts with the grasping close; the
  // release is the first open after it.
  const int close_segment = skill.contact_segment;
  int open_segment = int(skill.segments.size());
  for (int k = close_segment + 1; k < int(skill.segments.size()); ++k)
    if (skill.segments[size_t(k)].start_event == SkillGripperEvent::kOpen) {
      open_segment = k;
      break;
    }
  if (skill.segments[size_t(close_segment)].start_event != SkillGripperEvent::kClose)
    return plan_fail("the grasp skill's contact is not in a segment starting with a close event");

  // Grasp on the transferred RIF.
  const WeightedRegion rl = weighted_region(obj.mesh_W, transferred_of(left), delta);
  const WeightedRegion rr = weighted_region(obj.mesh_W, transferred_of(right), delta);
  out.region_vertices = rl.vertices + rr.vertices;
  out.notes.push_back(region_note("demo RIF left", weighted_region(skill.mesh_W, left->values, delta), skill.X_WO));
  out.notes.push_back(region_note("transferred RIF left", rl, obj.X_WO));
  out.notes.push_back(region_note("transferred RIF right", rr, obj.X_WO));
  // Every other scanned point: the grasp's collision scene, the arm's obstacles.
  Eigen::Index total = 0;
  for (size_t i = 0; i < scan.objects.size(); ++i)
    if (int(i) != out.selected) total += scan.objects[i].points_W.cols();
  Eigen::Matrix3Xd others_W(3, total);
  Eigen::Index at = 0;
  for (size_t i = 0; i < scan.objects.size(); ++i)
    if (int(i) != out.selected) others_W.middleCols(at, scan.objects[i].points_W.cols()) = scan.objects[i].points_W, at += scan.objects[i].points_W.cols();
  // The grasps to try, best first (each planned and, with the arm's
  // kinematics, checked along its whole path below; the first that passes is
  // executed).
  std::vector<GraspCandidateOption> candidates;
  std::function<bool()> more_candidates = [] { return false; };  // appends the next turn's; false when none is left
  const bool check_paths = o.check_path_feasibility && o.kinematics != nullptr;
  if (o.grasp_proposer) {
    // The RIF at each cloud point: that of its nearest mesh vertex.
    const Eigen::VectorXd rif_V = transferred_of(left).cwiseMax(transferred_of(right));
    const Eigen::MatrixXd verts = obj.mesh_W.V;
    const std::vector<int> nn = nearest_rows(verts, obj.points_W.transpose(), 1);
    Eigen::VectorXd rif(Eigen::Index(nn.size()));
    for (size_t i = 0; i < nn.size(); ++i) rif[Eigen::Index(i)] = rif_V[nn[i]];
    const auto tg = Clock::now();
    const auto propose = [&](const Eigen::VectorXd& f, double theta_rad) {
      return o.grasp_proposer(obj.points_W, obj.normals_W, f, delta, others_W, skill.approach_W, theta_rad);
    };
    const double theta = skill.parameters.theta_rad;
    GraspProposals proposals = propose(rif, theta);
    out.notes.push_back("grasp filters: " + proposals.filter_counts);
    out.stage_s.push_back({"grasp", since(tg)});
    // A parallel gripper grasps the same way turned by π about its approach:
    // take the turn nearer the demonstrated grasp, or the rebuilt task path
    // (x'_i = g x_i) would be turned by π about the contact as well.
    const DualQuaternion turn = DualQuaternion::from_rotation(Eigen::Quaterniond(0, 0, 0, 1));
    const auto nearer_turn = [turn](const DualQuaternion& X, const DualQuaternion& ref) {
      const DualQuaternion b = (X * turn).normalized();
      return rotation_angle_between(X, ref) <= rotation_angle_between(b, ref) ? X : b;
    };
    // One turn's grasps, nearest first to the grasp the two per-finger RIF
    // regions imply (the demonstrated pads' place and height on the object;
    // 5 cm per rad) when those regions exist; else in the planner's order.
    const Eigen::Vector3d axis_W = obj.X_WO.rotation() * Eigen::Vector3d::UnitZ();
    const Eigen::Vector3d centre_W = obj.X_WO.translation();
    const double finger_spread_deg = std::max(normal_spread_deg(obj.mesh_W, transferred_of(left), delta),
                                              normal_spread_deg(obj.mesh_W, transferred_of(right), delta));
    const auto add_candidates = [&, axis_W, centre_W, nearer_turn](const GraspProposals& p, double turn_rad) {
      std::vector<GraspCandidateOption> c;
      bool regions = rl.vertices > 0 && rr.vertices > 0;
      DualQuaternion G_f;
      Eigen::Vector3d n_left = rl.normal_W, n_right = rr.normal_W;  // the finger faces' normals (jaw_alignment.h)
      if (regions) {
        try {
          // The finger regions turned with the RIF (identity when not turned).
          const Eigen::Matrix3d R_turn = Eigen::AngleAxisd(turn_rad, axis_W.normalized()).toRotationMatrix();
          const Eigen::Vector3d cl = R_turn * (rl.centroid_W - centre_W) + centre_W;
          const Eigen::Vector3d cr = R_turn * (rr.centroid_W - centre_W) + centre_W;
          n_left = R_turn * rl.normal_W, n_right = R_turn * rr.normal_W;
          G_f = grasp_from_finger_regions(cl, cr, skill.X_WG_contact, skill.finger_contacts_W[0],
                                          skill.finger_contacts_W[1], skill.approach_W);
        } catch (const InputError&) {
          regions = false;
        }
      }
      for (size_t k = 0; k < p.grasps.size(); ++k) {
        GraspCandidateOption g;
        g.X_WG = nearer_turn(p.grasps[k].X_WG, skill.X_WG_contact);
        if (regions) {
          const JawAlignment j = align_jaw_with_faces(g.X_WG, n_left, n_right, finger_spread_deg);
          g.X_WG = j.X_WG;
          if (k == 0) {
            char buf[200];
            std::snprintf(buf, sizeof buf, "jaw axis (turn %.0f deg): planner grasp 0 %.1f deg off the finger faces' normal (faces' normals spread %.1f deg), %s",
                          turn_rad * 180 / M_PI, j.turn_deg, finger_spread_deg, j.applied ? "turned onto it" : ("kept: " + j.note).c_str());
            out.notes.push_back(buf);
          }
        }
        if (regions && o.demo_depth_max_shift_m > 0.0) {
          const GraspDepthShift d = demo_depth_grasp(g.X_WG, G_f, o.demo_depth_max_shift_m);
          g.X_WG = d.X_WG;
          if (k == 0) {
            char buf[160];
            std::snprintf(buf, sizeof buf, "grasp depth (turn %.0f deg): planner grasp 0 moved %.1f mm along its approach (demo depth %.1f mm)",
                          turn_rad * 180 / M_PI, 1e3 * d.shift_m, 1e3 * d.wanted_m);
            out.notes.push_back(buf);
          }
        }
        g.opening_m = p.grasps[k].opening_m;
        g.turn_rad = turn_rad;
        g.planner_rank = int(k);
        g.planner_count = int(p.grasps.size());
        if (regions) {
          const DualQuaternion X = nearer_turn(p.grasps[k].X_WG, G_f);
          g.cost = translation_distance(X, G_f) + 0.05 * rotation_angle_between(X, G_f);
        } else {
          g.cost = double(k);
        }
        c.push_back(g);
      }
      std::stable_sort(c.begin(), c.end(), [](const auto& a, const auto& b) { return a.cost < b.cost; });
      candidates.insert(candidates.end(), c.begin(), c.end());
    };
    add_candidates(proposals, 0.0);
    // A body of revolution: the map left the RIF's azimuth to chance; turn it
    // (axial_symmetry.h) by the symmetries of the cloud, nearest turns first:
    // without the path check until a turn has grasps; with it, one more turn
    // each time every candidate so far has failed the check.
    const double step = o.symmetric_turn_step_deg * M_PI / 180.0;
    std::vector<double> turns;
    for (int k = 1; step > 0 && k * step <= M_PI + 1e-9; ++k)
      for (const double a : {k * step, -k * step})
        if (a >= -M_PI + 1e-9) turns.push_back(a);  // +pi only once
    // Then the same with the approach cone widened (ImitationOptions::
    // approach_cone_fallback_rad): the unturned RIF and its turns again.
    struct Attempt {
      double turn_rad, theta_rad;
    };
    std::vector<Attempt> attempts;
    for (const double a : turns) attempts.push_back({a, theta});
    if (o.approach_cone_fallback_rad > theta) {
      attempts.push_back({0.0, o.approach_cone_fallback_rad});
      for (const double a : turns) attempts.push_back({a, o.approach_cone_fallback_rad});
    }
    auto next_attempt = std::make_shared<size_t>(0);
    more_candidates = [&, attempts, next_attempt, propose, theta, rif, axis_W, centre_W, add_candidates]() {
      while (*next_attempt < attempts.size()) {
        const Attempt at = attempts[(*next_attempt)++];
        const double a = at.turn_rad;
        const double asym = a == 0.0 ? 0.0 : axial_asymmetry_m(obj.points_W, centre_W, axis_W, a);
        if (asym > o.symmetry_tolerance_m) continue;
        const GraspProposals turned =
            propose(a == 0.0 ? rif : turned_about_axis(obj.points_W, rif, centre_W, axis_W, a), at.theta_rad);
        char buf[200];
        if (at.theta_rad != theta)
          std::snprintf(buf, sizeof buf, "approach cone widened from %.0f to %.0f deg, RIF turned %.0f deg about z_O: ",
                        theta * 180 / M_PI, at.theta_rad * 180 / M_PI, a * 180 / M_PI);
        else
          std::snprintf(buf, sizeof buf, "RIF turned %.0f deg about z_O (turned cloud %.2f mm off): ", a * 180 / M_PI,
                        1e3 * asym);
        out.notes.push_back(buf + turned.filter_counts);
        if (turned.grasps.empty()) continue;
        add_candidates(turned, a);
        return true;
      }
      return false;
    };
    if (candidates.empty()) more_candidates();
    if (candidates.empty())
      return fail("grasp", Status::Error(StatusCode::kGraspFailed, "no grasp on the transferred RIF passes the filters (" +
                                                                        proposals.filter_counts + ")"));
    if (!check_paths) more_candidates = [] { return false; };
  } else {
    if (rl.vertices == 0 || rr.vertices == 0) return plan_fail("a transferred finger RIF has no vertex >= delta");
    GraspCandidateOption g;
    try {
      g.X_WG = grasp_from_finger_regions(rl.centroid_W, rr.centroid_W, skill.X_WG_contact,
                                         skill.finger_contacts_W[0], skill.finger_contacts_W[1], skill.approach_W);
    } catch (const InputError& e) {
      return plan_fail(e.what());
    }
    g.opening_m = (rl.centroid_W - rr.centroid_W).norm();
    candidates.push_back(g);
  }

  // The end pose and the rebuilt paths for the grasp out.X_WG_goal; "" or
  // why it cannot be planned.
  PoseTrajectory approach, departure, task, retreat;
  // The departure was cut short of the demo's lift: the task starts with a
  // joint move, not a blend (below).
  bool task_joint_move = false;
  std::vector<Eigen::Vector3d> task_forces;  // the demo's contact force at each task pose, or empty
  PoseTrajectory task_demo;                  // the demo's poses of the task
  const int task_from = close_segment == skill.contact_segment ? skill.contact_index : 0;
  const bool in_tool = o.task_rebuild == "object";
  if (!in_tool && o.task_rebuild != "world")
    throw InputError("task_rebuild '" + o.task_rebuild + "'", "is not world or object");
  // The first candidate whose whole path the arm can run (path_feasibility.h).
  PathCheckSetup path_check;
  if (check_paths) {
    RobotState st0;
    const Status s0 = robot.read_state(st0);
    if (!s0.ok()) return fail("plan", s0);
    path_check.kinematics = o.kinematics.get();
    path_check.X_WB = o.X_WB;
    path_check.q_start = st0.joints.q;
    path_check.table_plane_W = scan.table_plane_W;
    path_check.obstacles_W = others_W;
    path_check.target_W = obj.points_W;
    path_check.options = o.path_check;
    path_check.options.blend_s = o.blend_s;
    path_check.options.joint_move_min_m = o.joint_move_min_m;
    path_check.options.joint_move_min_deg = o.joint_move_min_deg;
    path_check.options.joint_move_ik = o.ik;
    if (path_check.options.q_posture.size() == 0) path_check.options.q_posture = st0.joints.q;
    path_check.max_checked = o.path_check_max_candidates;
    path_check.preferred_margin_rad = o.path_check_preferred_margin_rad;
    if (path_check.q_start.size() != o.kinematics->dof()) path_check.kinematics = nullptr;
  }
  const auto plan_paths = [&]() -> std::string {
    task_joint_move = false;
    // End pose from the EIF alignment (first EIF: the table).
    const SkillFunction* eif = functions_of_kind(skill, FunctionKind::kEif).front();
    const DualQuaternion x_e = skill.segments[size_t(eif->segment)].poses[size_t(eif->pose_index)].X_WG;
    const DualQuaternion M_e = (x_e * skill.X_WG_contact.conjugate()).normalized();  // demo object: init -> end
    // The EIF pulled back by the point map, its demo region grown until the
    // pull-back has eif_min_vertices (grown_transfer.h: a nib's 18 demo
    // vertices were hit by no vertex of markers_04).
    const GrownTransfer grown = grown_point_map_transfer(skill.mesh_W.V.transpose(), eif->values, match.dst_to_src, 0.5,
                                                         o.eif_min_vertices, o.eif_grow_radii_m);
    const Eigen::VectorXd& g_eif = grown.values;
    const WeightedRegion demo_region = weighted_region(skill.mesh_W, grown.demo_values, 0.5);
    out.notes.push_back(region_note("demo EIF region", demo_region, skill.X_WO));
    const WeightedRegion eif_region = weighted_region(obj.mesh_W, g_eif, 0.5);  // on the object, at its scan pose
    {
      char buf[160];
      std::snprintf(buf, sizeof buf, " (demo region grown by %.0f mm: %d demo vertices)", 1e3 * grown.radius_m,
                    grown.demo_vertices);
      out.notes.push_back(region_note("transferred EIF region", eif_region, obj.X_WO) + buf);
    }
    // The pairs: every transferred EIF vertex i with its point-map partner
    // dst_to_src[i], in the (grown) demo EIF by construction.
    std::vector<int> src_idx, pair_dst;
    for (int i = 0; i < obj.mesh_W.num_vertices(); ++i)
      if (g_eif[i] >= 0.5) src_idx.push_back(i), pair_dst.push_back(match.dst_to_src[size_t(i)]);
    std::vector<int> dst_idx;
    for (int j = 0; j < skill.mesh_W.num_vertices(); ++j)
      if (grown.demo_values[j] >= 0.5) dst_idx.push_back(j);
    if (src_idx.empty())
      return std::string("the transferred EIF has no vertex >= 0.5 (demo region grown up to ") +
             std::to_string(int(std::lround(1e3 * grown.radius_m))) + " mm)";
    const auto pts_of = [](const TriangleMesh& m, const std::vector<int>& idx, const DualQuaternion& X) {
      Eigen::Matrix3Xd P(3, idx.size());
      for (size_t k = 0; k < idx.size(); ++k) P.col(Eigen::Index(k)) = X.transform_point(m.V.row(idx[k]).transpose());
      return P;
    };
    // A body of revolution with its EIF at an end of its axis (a marker's nib,
    // a bottle's bottom): the end pose from the axes (axial_symmetry.h).
    const AxialEndPose axial = o.symmetry_tolerance_m > 0.0
        ? symmetric_end_pose(skill.mesh_W.V.transpose(), demo_region.centroid_W, M_e, obj.mesh_W.V.transpose(),
                             eif_region.centroid_W, out.X_WG_goal, x_e, o.symmetry_tolerance_m)
        : AxialEndPose{};
    // The pairs needed. ICP (the general alignment) fits a rigid motion to
    // them: 3 (not collinear) at least. The axial end pose takes nothing from
    // ICP, only which end of the axis the transferred EIF's centroid lies at
    // and, in the plane snap below, the region's lowest point: one vertex
    // does; ICP is then not run.
    const bool fit_icp = src_idx.size() >= 3;
    if (!axial.used && !fit_icp)
      return std::string("the transferred EIF and the demo EIF share fewer than 3 point-map pairs (") +
             std::to_string(src_idx.size()) + ", demo region grown by " +
             std::to_string(int(std::lround(1e3 * grown.radius_m))) + " mm)";
    IcpResult icp;
    if (fit_icp)
      icp = align_regions(pts_of(obj.mesh_W, src_idx, DualQuaternion()), pts_of(skill.mesh_W, pair_dst, M_e),
                          pts_of(obj.mesh_W, src_idx, DualQuaternion()), pts_of(skill.mesh_W, dst_idx, M_e), o.icp);
    else
      icp.rms_m = std::numeric_limits<double>::quiet_NaN();  // not fitted: the axial pose needs none
    // The EIF is a contact with a plane: put the aligned region at the demo's
    // height above that plane (its lowest point where the demo's was), which
    // the point-to-point fit of two differently shaped patches leaves loose.
    DualQuaternion T_fit = icp.T;
    out.notes.push_back(axial.note);
    if (axial.used) T_fit = axial.T;
    if (!axial.used) {
      // The contact face lies flat on the plane: turn the aligned region's mean
      // normal onto the plane's inward normal, about the region's centroid (ICP
      // between two differently shaped flat patches tilted a block by ~20 deg,
      // and the arm's wrist into the table).
      // The face's normal: the region's mean normal, then the mean of the
      // normals within 30 deg of it (twice), so that the rim of a side face the
      // region spills onto does not tilt it (blocks_04: 18 deg otherwise).
      const Eigen::MatrixX3d N = vertex_normals(obj.mesh_W);
      const double cos30 = std::cos(30.0 * M_PI / 180.0);
      Eigen::Vector3d n_face = eif_region.normal_W;
      for (int it = 0; it < 2; ++it) {
        Eigen::Vector3d sum = Eigen::Vector3d::Zero();
        for (int i = 0; i < obj.mesh_W.num_vertices(); ++i)
          if (g_eif[i] >= 0.5 && N.row(i).dot(n_face) > cos30) sum += g_eif[i] * N.row(i).transpose();
        if (sum.norm() > 0) n_face = sum.normalized();
      }
      // A contact with a plane touches the object's convex hull: when the hull
      // has a flat face (coplanar facets within 2 deg, >= hull_face_min_area_m2)
      // within 30 deg of that normal, the largest one's normal is the contact
      // face's (a pillowed block's bottom bulges: half of it, all a camera-
      // scanned demo's EIF carried, blocks_04, tilts its normals by ~15 deg).
      if (o.hull_face_min_area_m2 > 0) {
        const Eigen::Matrix3Xd pts = obj.mesh_W.V.transpose();
        try {
          const TriangleMesh hull = convex_hull_surface(pts);
          const Eigen::Vector3d c_hull = hull.V.colwise().mean().transpose();
          const Eigen::VectorXd area = face_areas(hull);
          Eigen::MatrixX3d fn = face_normals(hull);
          for (int f = 0; f < hull.num_faces(); ++f) {
            Eigen::Vector3d fc = Eigen::Vector3d::Zero();
            for (int k = 0; k < 3; ++k) fc += hull.V.row(hull.F(f, k)).transpose() / 3.0;
            if (fn.row(f).dot(fc - c_hull) < 0) fn.row(f) *= -1.0;  // outward
          }
          const double cos2 = std::cos(2.0 * M_PI / 180.0);
          double best_area = 0.0;
          Eigen::Vector3d best_n = n_face;
          for (int f = 0; f < hull.num_faces(); ++f) {
            if (fn.row(f).dot(n_face) <= cos30) continue;
            double a = 0.0;
            Eigen::Vector3d sum = Eigen::Vector3d::Zero();
            for (int g = 0; g < hull.num_faces(); ++g)
              if (fn.row(g).dot(fn.row(f)) > cos2) a += area[g], sum += area[g] * fn.row(g).transpose();
            if (a > best_area) best_area = a, best_n = sum.normalized();
          }
          char buf[160];
          std::snprintf(buf, sizeof buf, "EIF contact face: convex hull face of %.1f cm^2, %.1f deg from the region's normal%s",
                        1e4 * best_area, std::acos(std::clamp(best_n.dot(n_face), -1.0, 1.0)) * 180.0 / M_PI,
                        best_area >= o.hull_face_min_area_m2 ? "" : " (too small: the region's normal kept)");
          out.notes.push_back(buf);
          if (best_area >= o.hull_face_min_area_m2) n_face = best_n;
        } catch (const InputError&) {
        }
      }
      const Eigen::Vector3d n_now = T_fit.rotation() * n_face;
      const Eigen::Vector3d c_now = T_fit.transform_point(eif_region.centroid_W);
      const Eigen::Matrix3d R_fix = minimal_rotation(n_now.normalized(), -eif->normal_W.normalized());
      const DualQuaternion fix = (DualQuaternion::from_translation(c_now) *
                                  DualQuaternion::from_rotation(Eigen::Quaterniond(R_fix)) *
                                  DualQuaternion::from_translation(-c_now)).normalized();
      T_fit = (fix * T_fit).normalized();
      char buf[120];
      std::snprintf(buf, sizeof buf, "EIF face levelled onto the plane: turned %.1f deg",
                    Eigen::AngleAxisd(R_fix).angle() * 180.0 / M_PI);
      out.notes.push_back(buf);
    }
    {
      const Eigen::Vector3d nrm = eif->normal_W;
      const double d0 = -nrm.dot(eif->point_W);
      const Eigen::Matrix3Xd demo_pts = pts_of(skill.mesh_W, dst_idx, M_e);
      const Eigen::Matrix3Xd new_pts = pts_of(obj.mesh_W, src_idx, T_fit);
      const double h_demo = (nrm.transpose() * demo_pts).minCoeff() + d0;
      const double h_new = (nrm.transpose() * new_pts).minCoeff() + d0;
      T_fit = (DualQuaternion::from_translation((h_demo - h_new) * nrm) * T_fit).normalized();
      char buf[120];
      std::snprintf(buf, sizeof buf, "EIF plane snap: %.2f mm along the plane normal", 1e3 * (h_demo - h_new));
      out.notes.push_back(buf);
    }
    out.T_end = T_fit;
    out.icp_rms_m = icp.rms_m;
    const DualQuaternion X_INIT = obj.X_WO;
    const DualQuaternion X_END = (T_fit * X_INIT).normalized();
    out.X_WG_task_goal = end_effector_goal(X_END, X_INIT, out.X_WG_goal);

    approach = moved(concat(skill, 0, close_segment), out.X_WG_goal, skill.X_WG_contact);
    // The task's departure (the lift after the close) is replayed at the grasp,
    // as the approach is: the demo's task poses up to the first one at its
    // greatest height along the EIF plane's normal before the EIF pose (x_e),
    // x'_i = X_grasp x_contact* x_i; the rest is rebuilt at x_eff^n and blended
    // in from the lifted pose, in the air. Rebuilt rigidly at x_eff^n, the lift
    // would rise where the demo object lay, and the blend-in from the grasp ran
    // along the table at grasp height, dragging the object (D1 blocks_04 seed 2:
    // slid 4 mm up the pads and turned, then never touched the table: 48 %).
    const PoseTrajectory task_all = concat(skill, close_segment, open_segment, task_from);
    size_t lift = 0;
    // The EIF pose may be the release itself (D3: the bottle put down; pose 0
    // of the segment the open starts): the whole task comes before it.
    const bool eif_in_task = eif->segment >= close_segment &&
                             (eif->segment < open_segment || (eif->segment == open_segment && eif->pose_index == 0));
    if (o.depart_at_grasp && eif_in_task && !task_all.empty()) {
      long e = long(eif->pose_index) - long(task_from);
      for (int k = close_segment; k < eif->segment; ++k) e += long(skill.segments[size_t(k)].poses.size());
      e = std::clamp(e, 0L, long(task_all.size()) - 1);
      const Eigen::Vector3d up = eif->normal_W.normalized();
      const auto height = [&](size_t i) { return up.dot(task_all[i].X_WG.translation()); };
      double h_max = -std::numeric_limits<double>::infinity();
      for (size_t i = 0; i <= size_t(e); ++i) h_max = std::max(h_max, height(i));
      if (h_max - height(0) >= o.depart_min_lift_m)
        for (size_t i = 1; i <= size_t(e); ++i)
          if (height(i) >= h_max - 0.001) {
            lift = i;
            break;
          }
      // The EIF pose before any lift (D2: the marker's contact with the table
      // is where it lay at the grasp): the departure is the demo's first
      // ascent after it, to where it stops rising (1 mm below its running
      // maximum). Rebuilt at x_eff^n, the lift rose where the demo object lay
      // and the blend-in dragged the object 9 cm along the table at grasp
      // height (markers_05 seed 5: it turned 7 deg in the pads).
      if (lift == 0) {
        double h_run = height(size_t(e));
        size_t top = size_t(e);
        for (size_t i = size_t(e) + 1; i < task_all.size() && height(i) >= h_run - 0.001; ++i)
          if (height(i) > h_run) h_run = height(i), top = i;
        if (h_run - height(0) >= o.depart_min_lift_m)
          for (size_t i = size_t(e); i <= top; ++i)
            if (height(i) >= h_run - 0.001) {
              lift = i;
              break;
            }
      }
    }
    departure =
        lift > 0 ? moved(PoseTrajectory(task_all.begin(), task_all.begin() + long(lift) + 1), out.X_WG_goal, skill.X_WG_contact)
                 : PoseTrajectory{};
    // The departure only as high as the arm reaches. The demo's lift (D2:
    // 14 cm straight up, at x 0.45 m) replayed at a grasp nearer the base
    // bends the elbow (joint 4) past its limit near the top: the wrist comes
    // within the forearm's reach of the shoulder (D2 camera, 4 of 20 trials:
    // IK lost at 2.4-2.7 s of the 2.8 s lift, joint 4 at the 0.035 rad the
    // tracking stops at, or joint 6). When the check loses the departure there (not a collision),
    // it is cut at its last pose the arm reaches with every joint
    // depart_trim_margin_rad inside its limits along the departure
    // (feasible_prefix, from the joints at the grasp), if that still lifts by
    // depart_min_lift_m; the task then starts from there with a joint move (in
    // the air, away from the base), and the whole-path check decides as before.
    if (o.depart_trim_margin_rad > 0 && path_check.kinematics && departure.size() >= 3) {
      const auto check = [&](const std::vector<ArmPathPart>& parts) {
        return check_arm_path(*path_check.kinematics, path_check.X_WB, path_check.q_start, parts, path_check.table_plane_W,
                              path_check.obstacles_W, path_check.target_W, path_check.options);
      };
      const PathFeasibility full = check({{"approach", approach, true, true}, {"departure", departure}});
      if (!full.feasible && full.failed_part == "departure" && !full.collision) {
        const Eigen::VectorXd q_grasp =
            check({{"approach", approach, true, true}, {"departure", PoseTrajectory(departure.begin(), departure.begin() + 1)}})
                .q_end;
        const size_t lo = feasible_prefix(*path_check.kinematics, path_check.X_WB, q_grasp, {"departure", departure},
                                          path_check.table_plane_W, path_check.obstacles_W, path_check.target_W,
                                          path_check.options, o.depart_trim_margin_rad);
        const Eigen::Vector3d up = eif->normal_W.normalized();
        const double lift_m = up.dot(departure[lo - 1].X_WG.translation() - departure.front().X_WG.translation());
        char buf[240];
        std::snprintf(buf, sizeof buf, "departure cut at %zu of %zu poses (lift %.1f mm, margin %.2f rad): %s", lo,
                      departure.size(), 1e3 * lift_m, o.depart_trim_margin_rad,
                      lift_m >= o.depart_min_lift_m ? "the rest would not pass" : "too low, kept whole");
        out.notes.push_back(std::string(buf) + " (" + full.reason + ")");
        // The arm ends the cut departure near a joint limit (the margin), and
        // the task starts at x_eff^n, where the demo's lift ended (up to
        // 20 cm away: markers_03 seed 2003, IK lost joint 4 0.16 s into the
        // 1.5 s blend for every candidate): a joint move there, in the air.
        if (lift_m >= o.depart_min_lift_m) departure.resize(lo), task_joint_move = true;
      }
    }
    // The task at x_eff^n. "world" (NOTES.md, the paper's recursion): x'_i = g x_i,
    // g = x_eff^n x_e*, the whole path moved rigidly in W; a grasp turned or
    // tilted against the demo's turns the path with it (a grasp tilted 2 deg
    // tilted the D1 strokes' plane: the block rose 2 mm off the table over them).
    // "object": x'_i = x_i (x_e* x_eff^n), so the object held at the new grasp
    // follows the demo object's trajectory: X_O'(i) = X_Od(i) (X_Od(e)* X_END),
    // with X_Od(i) = x_i G_d* (the demo grasp G_d rigid); the two agree when
    // the new grasp in O equals the demo's.
    const auto rebuild = [&](const PoseTrajectory& p) {
      return in_tool ? moved_in_tool(p, out.X_WG_task_goal, x_e) : moved(p, out.X_WG_task_goal, x_e);
    };
    task = rebuild(PoseTrajectory(task_all.begin() + long(lift), task_all.end()));
    task_forces = concat_forces(skill, close_segment, open_segment, task_from);
    if (task_forces.size() == task_all.size()) task_forces.erase(task_forces.begin(), task_forces.begin() + long(lift));
    else task_forces.clear();
    task_demo.assign(task_all.begin() + long(lift), task_all.end());
    if (lift > 0) {
      char buf[160];
      std::snprintf(buf, sizeof buf, "task departure: %zu of %zu task poses (%.1f s) replayed at the grasp, the rest at x_eff^n",
                    lift + 1, task_all.size(), task_all[lift].t_s - task_all.front().t_s);
      out.notes.push_back(buf);
    }
    retreat = rebuild(concat(skill, open_segment, int(skill.segments.size())));
    return std::string();
  };
  const std::string not_planned = choose_feasible_grasp(
      candidates, more_candidates,
      [&](const GraspCandidateOption& c) {
        out.X_WG_goal = c.X_WG;
        out.grasp_width_m = c.opening_m;
      },
      plan_paths,
      [&]() {
        std::vector<ArmPathPart> parts = {{"approach", approach, true, true}, {"departure", departure}, {"task", task, task_joint_move}};
        if (open_segment < int(skill.segments.size())) parts.push_back({"retreat", retreat});
        return parts;
      },
      check_paths && path_check.kinematics ? &path_check : nullptr, &out.notes);
  if (!not_planned.empty()) return plan_fail(not_planned);
  out.stage_s.push_back({"plan", since(t0)});

  // Execute: approach, grasp, task, release, retreat.
  t0 = Clock::now();
  RobotState st;
  Status s = robot.read_state(st);
  // Open at least to the planned width + margin (never beyond the demo's open width).
  const double open_w = std::min(skill.parameters.open_width_m, out.grasp_width_m + o.open_margin_m);
  if (s.ok() && st.gripper_width_m < open_w - 1e-3) s = robot.move_gripper(open_w);
  if (s.ok() && !approach.empty()) s = follow_from_here(robot, approach, o, &out.execute_robot_s, &out.notes, true);
  if (!s.ok()) {
    out.stage_s.push_back({"execute", since(t0)});
    return fail("execute", s);
  }
  s = robot.grasp(skill.parameters.grasp_force_n);
  if (s.ok()) s = robot.wait(o.gripper_settle_s);
  if (!s.ok()) {
    out.stage_s.push_back({"execute", since(t0)});
    return fail("grasp", s);
  }
  if (s.ok() && !departure.empty()) s = follow_from_here(robot, departure, o, &out.execute_robot_s, &out.notes, false, true);
  if (s.ok() && !task.empty()) {
    // The press replayed as a force where the demo measured one (contact_task.h).
    const ContactTaskPlan press = plan_contact_task(task, task_demo, task_forces, skill.table_plane_W.head<3>().normalized(), o.contact);
    out.notes.push_back(press.note);
    if (task_joint_move) s = joint_move_to_start(robot, task, o, &out.execute_robot_s, &out.notes);
    for (const ContactPart& part : press.parts) {
      if (!s.ok()) break;
      s = follow_from_here(robot, part.poses, o, &out.execute_robot_s, &out.notes, false, true,
                           part.spec ? &*part.spec : nullptr);
    }
  }
  if (s.ok() && open_segment < int(skill.segments.size())) {
    s = robot.move_gripper(skill.parameters.open_width_m);
    if (s.ok()) s = robot.wait(o.gripper_settle_s);
    if (s.ok() && !retreat.empty()) s = follow_from_here(robot, retreat, o, &out.execute_robot_s, &out.notes, false);
  }
  out.stage_s.push_back({"execute", since(t0)});
  if (!s.ok()) return fail("execute", s);
  out.status = Status::Ok();
  return out;
}

}  // namespace gift
