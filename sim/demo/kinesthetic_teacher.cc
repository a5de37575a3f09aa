#include "sim/demo/kinesthetic_teacher.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "gift/core/error.h"
#include "gift/core/screw.h"
#include "sim/world/mjcf_compose.h"
#include "sim/world/mjcf_model.h"

namespace sim {
namespace {

constexpr const char* kHandBody = "gift_teach_hand";

std::string numbers(std::initializer_list<double> v) {
  std::string s;
  char buf[32];
  for (double x : v) {
    std::snprintf(buf, sizeof buf, "%s%.12g", s.empty() ? "" : " ", x);
    s += buf;
  }
  return s;
}

gift::DualQuaternion mocap_pose_at(const std::vector<double>& t, const std::vector<gift::DualQuaternion>& X,
                                   double time) {
  if (time <= t.front()) return X.front();
  if (time >= t.back()) return X.back();
  size_t i = 0;
  while (t[i + 1] < time) ++i;
  // Smooth step: the hand starts and stops at rest at every waypoint, as a
  // person's hand does (no velocity jumps for the arm to follow).
  const double u = (time - t[i]) / (t[i + 1] - t[i]);
  const double s = u * u * u * (10.0 + u * (-15.0 + 6.0 * u));
  return gift::sclerp(X[i], X[i + 1], s).normalized();
}

// The hand and its weld for a plain model `plain` (site lookup by name).
std::string teaching_elements(const mjModel* plain, const std::string& scene_name, const TeachOptions& options) {
  const int site = mj_name2id(plain, mjOBJ_SITE, options.robot.tcp_site.c_str());
  if (site < 0) {
    throw gift::InputError("scene '" + scene_name + "'", "has no TCP site '" + options.robot.tcp_site + "'");
  }
  const int body = plain->site_bodyid[site];
  const char* body_name = mj_id2name(plain, mjOBJ_BODY, body);
  if (!body_name) throw gift::InputError("scene '" + scene_name + "'", "the TCP site's body has no name");
  // relpose = pose of the TCP body in the hand frame = (site pose in its body)^-1.
  const mjtNum* p = plain->site_pos + 3 * site;
  const mjtNum* q = plain->site_quat + 4 * site;
  const Eigen::Quaterniond q_BS(q[0], q[1], q[2], q[3]);
  const gift::DualQuaternion X_BS =
      gift::DualQuaternion::from_position_quaternion(Eigen::Vector3d(p[0], p[1], p[2]), q_BS.normalized());
  const gift::DualQuaternion X_SB = X_BS.conjugate();
  const Eigen::Vector3d t = X_SB.translation();
  const Eigen::Quaterniond r = X_SB.rotation();
  return std::string("<worldbody><body name=\"") + kHandBody +
         "\" mocap=\"true\"><geom type=\"sphere\" size=\"0.015\" contype=\"0\" conaffinity=\"0\" "
         "group=\"2\" rgba=\"1 0.8 0.6 0.4\"/></body></worldbody>\n"
         "<equality><weld name=\"gift_teach_weld\" body1=\"" + kHandBody + "\" body2=\"" + body_name +
         "\" relpose=\"" + numbers({t.x(), t.y(), t.z(), r.w(), r.x(), r.y(), r.z()}) + "\" solref=\"" +
         numbers({options.weld_timeconst_s, options.weld_dampratio}) + "\"/></equality>";
}

}  // namespace

ModelPtr load_teaching_model(const std::string& scene_path, const TeachOptions& options) {
  const ModelPtr plain = load_mjcf_file(scene_path);
  return load_mjcf_file_with(scene_path, teaching_elements(plain.get(), scene_path, options));
}

ModelPtr load_teaching_model_xml(const std::string& xml, const std::string& name, const TeachOptions& options) {
  const ModelPtr plain = load_mjcf_string(xml, name);
  return load_mjcf_string(insert_into_mjcf(xml, teaching_elements(plain.get(), name, options), name), name);
}

TeachResult teach(const std::string& scene_path, const std::vector<Waypoint>& waypoints,
                  const TeachOptions& options) {
  if (waypoints.empty()) throw gift::InputError("waypoints", "are empty");
  if (!(options.rate_hz > 0.0)) throw gift::InputError("teach rate_hz", "must be > 0");
  return teach(load_teaching_model(scene_path, options), scene_path, waypoints, options);
}

TeachResult teach(const ModelPtr& model, const std::string& scene_path, const std::vector<Waypoint>& waypoints,
                  const TeachOptions& options) {
  if (waypoints.empty()) throw gift::InputError("waypoints", "are empty");
  if (!(options.rate_hz > 0.0)) throw gift::InputError("teach rate_hz", "must be > 0");
  if (!(options.max_duration_s >= 0.0)) throw gift::InputError("teach max_duration_s", "must be >= 0");
  const mjModel* m = model.get();
  const double dt = m->opt.timestep;
  const int stride = int(std::lround(1.0 / (options.rate_hz * dt)));
  if (stride < 1 || std::abs(stride * dt * options.rate_hz - 1.0) > 1e-9) {
    throw gift::InputError("teach rate_hz", "1 / rate_hz must be a whole number of physics steps (" +
                                                std::to_string(dt) + " s)");
  }
  MujocoRobot robot(model, options.robot);
  TeachResult result;
  result.status = robot.start();
  if (!result.status.ok()) return result;
  const int mocap = m->body_mocapid[mj_name2id(m, mjOBJ_BODY, kHandBody)];

  std::vector<double> times = {0.0};
  std::vector<gift::DualQuaternion> poses = {robot.tcp_pose()};
  for (const Waypoint& w : waypoints) {
    times.push_back(w.t_s);
    poses.push_back(w.X_WG);
  }
  const double path_s = times.back() + options.tail_s;
  const double total_s = options.max_duration_s > 0.0 ? std::min(path_s, options.max_duration_s) : path_s;
  size_t next_event = 0;
  auto set_hand = [&](mjData* d, const gift::DualQuaternion& X) {
    const Eigen::Vector3d p = X.translation();
    const Eigen::Quaterniond q = X.rotation();
    for (int k = 0; k < 3; ++k) d->mocap_pos[3 * mocap + k] = p[k];
    d->mocap_quat[4 * mocap] = q.w(), d->mocap_quat[4 * mocap + 1] = q.x();
    d->mocap_quat[4 * mocap + 2] = q.y(), d->mocap_quat[4 * mocap + 3] = q.z();
  };
  set_hand(robot.data(), poses.front());
  robot.set_compliant(true);

  Demonstration& demo = result.demo;
  demo.scene = scene_path;
  demo.rate_hz = options.rate_hz;
  demo.source = "forward kinematics of site '" + options.robot.tcp_site + "'";
  double next_progress = 1.0;
  Eigen::Vector3d f_env_W = Eigen::Vector3d::Zero();  // the last step's contact force on the tool (N, W)
  robot.set_pre_step([&](const mjModel* pm, mjData* d) {
    // Before mj_step1 the contacts and their forces are those of the last step's solution.
    f_env_W = robot.environment_force_W();
    if (options.before_step) options.before_step(pm, d);
    // Gripper events at their waypoint's time (the step that reaches it).
    while (next_event < waypoints.size() && waypoints[next_event].t_s <= d->time + 0.5 * dt) {
      const Waypoint& w = waypoints[next_event++];
      if (w.gripper == GripperAction::kClose) robot.command_gripper_force(options.grasp_force_n);
      if (w.gripper == GripperAction::kOpen) robot.command_gripper_width(options.open_width_m);
      if (w.gripper != GripperAction::kNone) demo.events.push_back({d->time, w.gripper});
    }
    set_hand(d, mocap_pose_at(times, poses, d->time));
    if (options.progress && d->time >= next_progress) {
      options.progress(d->time, total_s);
      next_progress += 1.0;
    }
  });
  long step = 0;
  const int site = robot.tcp_site_id();
  robot.set_observer([&](const mjModel* m, mjData* d) {
    // After mj_step1: site poses and contacts are those of the state at d->time.
    const Eigen::Vector3d p_tcp(d->site_xpos[3 * site], d->site_xpos[3 * site + 1], d->site_xpos[3 * site + 2]);
    const Eigen::Vector3d p_hand(d->mocap_pos[3 * mocap], d->mocap_pos[3 * mocap + 1], d->mocap_pos[3 * mocap + 2]);
    result.max_hand_offset_m = std::max(result.max_hand_offset_m, (p_tcp - p_hand).norm());
    if (options.observer) options.observer(m, d);
    if (step++ % stride != 0) return;
    const mjtNum* R = d->site_xmat + 9 * site;
    Eigen::Matrix3d Rm;
    Rm << R[0], R[1], R[2], R[3], R[4], R[5], R[6], R[7], R[8];
    gift::TimedPose tp;
    tp.t_s = double(demo.poses.size()) / options.rate_hz;  // exact sample times
    tp.X_WG = gift::DualQuaternion::from_position_quaternion(p_tcp, Eigen::Quaterniond(Rm).normalized());
    demo.poses.push_back(tp);
    demo.gripper_width_m.push_back(robot.gripper_width_m());
    demo.object_held.push_back(char(robot.object_held()));
    demo.contact_force_W.push_back(f_env_W);
    if (options.on_sample) options.on_sample(demo);
  });
  result.status = robot.step_for(total_s);
  robot.set_pre_step({});
  robot.set_observer({});
  return result;
}

}  // namespace sim
