// Was the space behind an object seen? (gift/perception/far_side_check.h)
// on exact ray-cast depth images of a box on a table, seen from one side.
#include <vector>

#include <gtest/gtest.h>

#include "gift/core/error.h"
#include "gift/perception/far_side_check.h"
#include "synthetic_views.h"

namespace {

// The box's pixels of every view (points above the table) and the camera that saw each.
void seen_points(const std::vector<gift::DepthImage>& views, Eigen::Matrix3Xd* points_W, Eigen::Matrix3Xd* viewpoints_W) {
  test_views::SeenPoints s = test_views::seen_above_table(views, 0.004);
  *points_W = std::move(s.points_W);
  *viewpoints_W = std::move(s.viewpoints_W);
}

std::vector<gift::DepthImage> views_from(const test_views::World& w, std::vector<double> azimuths_deg,
                                         const Eigen::Vector3d& look_at_W = {0.55, 0.0, 0.04}) {
  gift::ViewPlanOptions plan;
  plan.azimuths_deg = std::move(azimuths_deg);
  plan.look_at_W = look_at_W;
  return test_views::render_views(w, plan, test_views::intrinsics(240, 180));
}

// A 30 mm low block (too low for the mirror) at x_W 0.52..0.58.
test_views::World with_table(double far_edge_x_W) {
  test_views::World w;
  w.X_WT = Eigen::Isometry3d(Eigen::Translation3d(0.5 * (far_edge_x_W - 0.6), 0.0, 0.0));
  w.table_half_m = Eigen::Vector2d(0.5 * (far_edge_x_W + 0.6), 0.6);  // x_W from -0.6 to the far edge
  w.boxes.push_back(test_views::box_on_table(w, 0.55 - w.X_WT.translation().x(), 0.0, 0.0, {0.03, 0.05, 0.015}));
  return w;
}

TEST(FarSideCheck, OpenWhenNothingBehindTheObjectWasSeenElseSeen) {
  Eigen::Matrix3Xd p, c;
  // The table ends at the box's far face: no return behind it.
  const test_views::World edge = with_table(0.58);
  const std::vector<gift::DepthImage> front = views_from(edge, {150.0, 180.0, 210.0});
  seen_points(front, &p, &c);
  ASSERT_GT(p.cols(), 200);
  const gift::FarSideCheck open = gift::check_far_side(p, c, Eigen::Vector3d::UnitZ(), front);
  EXPECT_TRUE(open.open) << open.note;
  EXPECT_GT(open.d_W.x(), 0.9) << "away from the cameras";
  EXPECT_NEAR(open.d_W.z(), 0.0, 1e-12);
  EXPECT_LT(open.seen_fraction, 0.1);
  // A view from beyond the box, added: its far face and the space behind the
  // front points' probes are seen.
  gift::ViewPlanOptions beyond;
  beyond.azimuths_deg = {0.0};
  beyond.radius_m = 0.3;
  beyond.look_at_W = Eigen::Vector3d(0.55, 0.0, 0.015);
  std::vector<gift::DepthImage> all = front;
  for (const gift::DepthImage& im : test_views::render_views(edge, beyond, test_views::intrinsics(240, 180)))
    all.push_back(im);
  seen_points(all, &p, &c);
  EXPECT_FALSE(gift::check_far_side(p, c, Eigen::Vector3d::UnitZ(), all).open);
  // The table goes on behind the box: the views see it there.
  const test_views::World table = with_table(1.0);
  const std::vector<gift::DepthImage> seen = views_from(table, {150.0, 180.0, 210.0});
  seen_points(seen, &p, &c);
  const gift::FarSideCheck behind = gift::check_far_side(p, c, Eigen::Vector3d::UnitZ(), seen);
  EXPECT_FALSE(behind.open) << behind.note;
  EXPECT_GE(behind.seen_fraction, 0.1);
  // Seen from all around: not checked, never open.
  const std::vector<gift::DepthImage> around = views_from(edge, {0.0, 90.0, 180.0, 270.0});
  seen_points(around, &p, &c);
  const gift::FarSideCheck surrounded = gift::check_far_side(p, c, Eigen::Vector3d::UnitZ(), around);
  EXPECT_FALSE(surrounded.open) << surrounded.note;
  EXPECT_EQ(surrounded.d_W.norm(), 0.0);
}

TEST(FarSideCheck, BadInputIsAnInputError) {
  const Eigen::Matrix3Xd p = Eigen::Matrix3Xd::Random(3, 50), c = Eigen::Matrix3Xd::Random(3, 49);
  EXPECT_THROW(gift::check_far_side(p, c, Eigen::Vector3d::UnitZ(), {}), gift::InputError);
  EXPECT_THROW(gift::check_far_side(p, p, Eigen::Vector3d::Zero(), {}), gift::InputError);
  gift::FarSideCheckOptions no_probe;
  no_probe.probe_behind_m.clear();
  EXPECT_THROW(gift::check_far_side(p, p, Eigen::Vector3d::UnitZ(), {}, no_probe), gift::InputError);
  // No views: nothing is said.
  EXPECT_FALSE(gift::check_far_side(p, p, Eigen::Vector3d::UnitZ(), {}).open);
}

}  // namespace
