#include "sim/backend/backend_bench.h"

#include <chrono>
#include <cmath>
#include <ctime>

#include "gift/core/error.h"
#include "gift/robot/move_to.h"

namespace sim {
namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

// CPU time of the calling thread (s): unaffected by other processes on the machine.
double thread_cpu_s() {
  timespec t;
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return double(t.tv_sec) + 1e-9 * double(t.tv_nsec);
}

gift::DualQuaternion offset_pose(const gift::DualQuaternion& X0, const Eigen::Vector3d& dp_W,
                                 double yaw_tool_rad) {
  const Eigen::Quaterniond q =
      X0.rotation() * Eigen::Quaterniond(Eigen::AngleAxisd(yaw_tool_rad, Eigen::Vector3d::UnitZ()));
  return gift::DualQuaternion::from_position_quaternion(X0.translation() + dp_W, q.normalized());
}

Eigen::Isometry3d body_pose(const mjData* d, int b) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.translation() = Eigen::Vector3d(d->xpos[3 * b], d->xpos[3 * b + 1], d->xpos[3 * b + 2]);
  X.linear() = Eigen::Quaterniond(d->xquat[4 * b], d->xquat[4 * b + 1], d->xquat[4 * b + 2],
                                  d->xquat[4 * b + 3]).normalized().toRotationMatrix();
  return X;
}

}  // namespace

gift::Status run_free_workload(const ModelPtr& model, Rtf* rtf) {
  MujocoRobot robot(model);
  gift::Status s = robot.start();
  if (!s.ok()) return s;
  const gift::DualQuaternion X0 = robot.tcp_pose();
  const double T = 10.0;
  gift::PoseTrajectory path;
  for (int i = 0; i <= int(T * 100); ++i) {
    const double t = 0.01 * i;
    const double w = 2.0 * M_PI;
    const Eigen::Vector3d dp(0.12 * std::sin(w * 0.25 * t), 0.15 * std::sin(w * 0.2 * t),
                             0.05 * std::sin(w * 0.3 * t));
    path.push_back({t, offset_pose(X0, dp, 0.4 * std::sin(w * 0.15 * t))});
  }
  const auto t0 = Clock::now();
  const double c0 = thread_cpu_s();
  const double sim0 = robot.time_s();
  s = robot.follow_pose_trajectory(path);
  rtf->wall = (robot.time_s() - sim0) / seconds_since(t0);
  rtf->cpu = (robot.time_s() - sim0) / (thread_cpu_s() - c0);
  return s;
}

gift::Status run_contact_workload(const ModelPtr& model, const std::string& object_body, Rtf* rtf,
                                  double* slip_mm, MujocoRobot* robot_out) {
  const mjModel* m = model.get();
  const int body = mj_name2id(m, mjOBJ_BODY, object_body.c_str());
  if (body < 0 || m->body_jntnum[body] != 1 || m->jnt_type[m->body_jntadr[body]] != mjJNT_FREE) {
    throw gift::InputError("body '" + object_body + "'", "is not a free body of the bench scene");
  }
  const int qa = m->jnt_qposadr[m->body_jntadr[body]];
  const int va = m->jnt_dofadr[m->body_jntadr[body]];
  std::unique_ptr<MujocoRobot> own;
  MujocoRobot* robot = robot_out;
  if (!robot) {
    own = std::make_unique<MujocoRobot>(model);
    robot = own.get();
  }
  gift::Status s = robot->start(7, 0.02);
  if (!s.ok()) return s;
  s = robot->move_gripper(0.07);
  if (!s.ok()) return s;
  // Pin the block at the TCP, its shortest side across the jaws (jaws close
  // along the TCP's y axis): the block's x axis along the TCP's y axis.
  bool pinned = true;
  const int site = robot->tcp_site_id();
  const Eigen::Quaterniond q_GO(Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitZ()));
  // The block's far end 5 mm short of the palm (which is 0.04 m above the
  // TCP in the PG70 model): its centre half its length minus that beyond the TCP.
  double half_length_m = 0.0;
  for (int g = 0; g < m->ngeom; ++g) {
    if (m->geom_bodyid[g] == body) half_length_m = std::max(half_length_m, m->geom_rbound[g]);
  }
  const int geom = m->body_geomadr[body];
  if (geom >= 0 && m->geom_type[geom] == mjGEOM_BOX) half_length_m = m->geom_size[3 * geom + 2];
  const double offset_m = std::max(0.0, half_length_m - 0.035);
  robot->set_pre_step([&](const mjModel*, mjData* d) {
    if (!pinned) return;
    const mjtNum* R = d->site_xmat + 9 * site;
    Eigen::Matrix3d Rm;
    Rm << R[0], R[1], R[2], R[3], R[4], R[5], R[6], R[7], R[8];
    const Eigen::Quaterniond q = (Eigen::Quaterniond(Rm) * q_GO).normalized();
    // Centre on the tool axis, offset_m beyond the TCP: clear of the palm.
    const Eigen::Vector3d p = Eigen::Vector3d(d->site_xpos[3 * site], d->site_xpos[3 * site + 1],
                                              d->site_xpos[3 * site + 2]) +
                              Rm.col(2) * offset_m;
    for (int k = 0; k < 3; ++k) d->qpos[qa + k] = p[k];
    d->qpos[qa + 3] = q.w(), d->qpos[qa + 4] = q.x(), d->qpos[qa + 5] = q.y(), d->qpos[qa + 6] = q.z();
    for (int k = 0; k < 6; ++k) d->qvel[va + k] = 0.0;
  });
  s = robot->wait(0.02);
  if (s.ok()) s = robot->grasp(40.0);
  pinned = false;
  robot->set_pre_step({});
  if (!s.ok()) return s;
  s = robot->wait(0.5);
  if (!s.ok()) return s;
  mjData* d = robot->data();
  auto block_in_tcp = [&]() {
    mj_kinematics(m, d);
    const gift::DualQuaternion X_WG = robot->tcp_pose();
    return Eigen::Vector3d(X_WG.conjugate().transform_point(body_pose(d, body).translation()));
  };
  const Eigen::Vector3d p_GO_before = block_in_tcp();
  const gift::DualQuaternion X0 = robot->tcp_pose();
  gift::PoseTrajectory shake;
  for (int i = 0; i <= 500; ++i) {
    const double t = 0.01 * i;
    const double ramp = std::min(1.0, t / 0.5);
    const double r = ramp * ramp * (3.0 - 2.0 * ramp);
    const double w = 2.0 * M_PI;
    const Eigen::Vector3d dp(0.05 * std::sin(w * 1.5 * t), 0.05 * std::sin(w * 1.1 * t),
                             0.05 * std::sin(w * 1.3 * t));
    shake.push_back({t, offset_pose(X0, r * dp, r * 0.25 * std::sin(w * 1.0 * t))});
  }
  const auto t0 = Clock::now();
  const double c0 = thread_cpu_s();
  const double sim0 = robot->time_s();
  s = robot->follow_pose_trajectory(shake);
  rtf->wall = (robot->time_s() - sim0) / seconds_since(t0);
  rtf->cpu = (robot->time_s() - sim0) / (thread_cpu_s() - c0);
  if (!s.ok()) return s;
  s = robot->wait(0.5);
  if (!s.ok()) return s;
  if (!robot->object_held()) {
    return gift::Status::Error(gift::StatusCode::kGraspFailed, "the block fell out while shaking");
  }
  *slip_mm = 1e3 * (block_in_tcp() - p_GO_before).norm();
  return gift::Status::Ok();
}

gift::Status run_tracking_workload(const ModelPtr& model, double* err_mm, double* err_deg) {
  MujocoRobot robot(model);
  gift::Status s = robot.start();
  if (!s.ok()) return s;
  const gift::DualQuaternion X0 = robot.tcp_pose();
  const struct {
    Eigen::Vector3d dp;
    double yaw;
  } goals[] = {{{0.10, 0.10, 0.05}, 0.3},
               {{-0.10, 0.15, 0.0}, -0.5},
               {{0.10, -0.10, 0.05}, 0.0},
               {{0.05, -0.15, -0.05}, 0.5},
               {{0.0, 0.0, 0.0}, 0.0}};
  *err_mm = 0.0;
  *err_deg = 0.0;
  for (const auto& g : goals) {
    const gift::DualQuaternion goal = offset_pose(X0, g.dp, g.yaw);
    s = gift::move_to_pose(robot, goal, 1.5);
    if (!s.ok()) return s;
    s = robot.wait(0.5);
    if (!s.ok()) return s;
    const gift::DualQuaternion X = robot.tcp_pose();
    *err_mm = std::max(*err_mm, 1e3 * gift::translation_distance(X, goal));
    *err_deg = std::max(*err_deg, gift::rotation_angle_between(X, goal) * 180.0 / M_PI);
  }
  return gift::Status::Ok();
}

}  // namespace sim
