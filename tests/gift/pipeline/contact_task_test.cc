#include "gift/pipeline/contact_task.h"

#include <gtest/gtest.h>

#include "gift/core/error.h"

namespace gift {
namespace {

// A D2-like demo at 100 Hz: descend 1 s, stroke 3 s on the surface (z = 0),
// lift 1 s. forces: the surface's push (+z) while in contact.
struct Demo {
  PoseTrajectory path;
  std::vector<Eigen::Vector3d> force_W;
};

Demo demo(double press_n, double zero_force_tail_s = 0.0) {
  Demo d;
  for (int i = 0; i <= 500; ++i) {
    const double t = 0.01 * i;
    double z = t < 1.0 ? 0.04 * (1.0 - t) : (t < 4.0 ? 0.0 : 0.04 * (t - 4.0));
    const double x = t < 1.0 ? 0.0 : (t < 4.0 ? 0.02 * (t - 1.0) : 0.06);
    d.path.push_back({t, DualQuaternion::from_position_quaternion(Eigen::Vector3d(x, 0, z), Eigen::Quaterniond::Identity())});
    const bool pressing = t >= 1.0 && t < 4.0 - zero_force_tail_s;
    // Friction along -x tilts the measured force; the press direction must still be -z.
    d.force_W.push_back(pressing ? Eigen::Vector3d(-0.6 * press_n, 0, press_n) : Eigen::Vector3d::Zero());
  }
  return d;
}

void expect_covers(const ContactTaskPlan& plan, const PoseTrajectory& path) {
  ASSERT_FALSE(plan.parts.empty());
  EXPECT_DOUBLE_EQ(plan.parts.front().poses.front().t_s, path.front().t_s);
  EXPECT_DOUBLE_EQ(plan.parts.back().poses.back().t_s, path.back().t_s);
  for (size_t k = 1; k < plan.parts.size(); ++k)  // consecutive parts share their boundary pose
    EXPECT_DOUBLE_EQ(plan.parts[k].poses.front().t_s, plan.parts[k - 1].poses.back().t_s);
  for (const ContactPart& p : plan.parts) EXPECT_GE(p.poses.size(), 2u);
}

TEST(ContactTask, NoForcesNoSplit) {
  const Demo d = demo(5.0);
  const ContactTaskPlan plan = plan_contact_task(d.path, d.path, {}, Eigen::Vector3d::UnitZ());
  ASSERT_EQ(plan.parts.size(), 1u);
  EXPECT_FALSE(plan.parts[0].spec.has_value());
  std::vector<Eigen::Vector3d> zero(d.path.size(), Eigen::Vector3d::Zero());
  EXPECT_EQ(plan_contact_task(d.path, d.path, zero, Eigen::Vector3d::UnitZ()).parts.size(), 1u);
}

TEST(ContactTask, PressFoundAndReplayedAsAForceAlongTheNormal) {
  const Demo d = demo(2.5);
  ContactTaskOptions o;
  o.force_min_n = 1.0;
  o.force_max_n = 10.0;
  const ContactTaskPlan plan = plan_contact_task(d.path, d.path, d.force_W, Eigen::Vector3d::UnitZ(), o);
  ASSERT_EQ(plan.parts.size(), 3u) << plan.note;
  expect_covers(plan, d.path);
  ASSERT_TRUE(plan.parts[1].spec.has_value());
  const ContactForceSpec& press = *plan.parts[1].spec;
  EXPECT_NEAR(press.force_n, 2.5, 1e-9);  // the normal component, not |f|
  EXPECT_NEAR((press.direction_W - Eigen::Vector3d(0, 0, -1)).norm(), 0.0, 1e-12);
  EXPECT_DOUBLE_EQ(press.max_advance_m, o.max_advance_m);
  // Before and after: a limit only.
  ASSERT_TRUE(plan.parts[0].spec && plan.parts[2].spec);
  EXPECT_EQ(plan.parts[0].spec->max_advance_m, 0.0);
  EXPECT_EQ(plan.parts[2].spec->max_advance_m, 0.0);
  // The press starts lead_s before the first pose in contact (t = 1.0 s).
  EXPECT_NEAR(plan.parts[1].poses.front().t_s, 1.0 - o.lead_s, 0.011);
}

TEST(ContactTask, ForceClampedAndPressHeldToTheLift) {
  // A demo that stops pushing 1 s before the lift but stays at its contact height.
  const Demo d = demo(60.0, 1.0);
  const ContactTaskPlan plan = plan_contact_task(d.path, d.path, d.force_W, Eigen::Vector3d::UnitZ());
  ASSERT_EQ(plan.parts.size(), 3u);
  EXPECT_DOUBLE_EQ(plan.parts[1].spec->force_n, ContactTaskOptions{}.force_max_n);
  // Until the path leaves the surface height (by hold_height_m = 1 mm: 25 ms at 4 cm/s).
  EXPECT_NEAR(plan.parts[1].poses.back().t_s, 4.0, 0.03);
}

TEST(ContactTask, InvariantToTheRebuiltPathsPlacement) {
  // The split depends on the demo's forces and heights only: a rebuilt path
  // moved anywhere is cut at the same times.
  const Demo d = demo(4.0);
  PoseTrajectory moved = d.path;
  const DualQuaternion g = DualQuaternion::from_position_quaternion(
      Eigen::Vector3d(0.3, -0.2, 0.05), Eigen::Quaterniond(Eigen::AngleAxisd(0.7, Eigen::Vector3d::UnitZ())));
  for (TimedPose& p : moved) p.X_WG = (g * p.X_WG).normalized();
  const ContactTaskPlan a = plan_contact_task(d.path, d.path, d.force_W, Eigen::Vector3d::UnitZ());
  const ContactTaskPlan b = plan_contact_task(moved, d.path, d.force_W, Eigen::Vector3d::UnitZ());
  ASSERT_EQ(a.parts.size(), b.parts.size());
  for (size_t k = 0; k < a.parts.size(); ++k) {
    EXPECT_EQ(a.parts[k].poses.size(), b.parts[k].poses.size());
    EXPECT_DOUBLE_EQ(a.parts[k].poses.front().t_s, b.parts[k].poses.front().t_s);
  }
}

TEST(ContactTask, MismatchedSizesThrow) {
  const Demo d = demo(4.0);
  std::vector<Eigen::Vector3d> f = d.force_W;
  f.pop_back();
  EXPECT_THROW(plan_contact_task(d.path, d.path, f, Eigen::Vector3d::UnitZ()), InputError);
  ContactTaskOptions off;
  off.enabled = false;
  EXPECT_EQ(plan_contact_task(d.path, d.path, d.force_W, Eigen::Vector3d::UnitZ(), off).parts.size(), 1u);
}

}  // namespace
}  // namespace gift
