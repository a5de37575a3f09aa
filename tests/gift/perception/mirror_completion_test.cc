// Mirror completion of the unseen far side (gift/perception/mirror_completion.h)
// on exact ray-cast depth images of boxes on a table, seen from one side.
#include <cmath>
#include <vector>

#include <gtest/gtest.h>

#include "gift/core/error.h"
#include "gift/perception/mirror_completion.h"
#include "gift/perception/point_tree.h"
#include "gift/perception/surface_sampling.h"
#include "synthetic_views.h"

namespace {

struct Seen {
  Eigen::Matrix3Xd points_W, normals_W, viewpoints_W;  // 3 x n each
};

// The box's pixels of every view back-projected (points above the table),
// normals towards the camera (rough, as a PCA normal flipped to the view).
Seen seen_points(const std::vector<gift::DepthImage>& views, double min_height_m = 0.002) {
  test_views::SeenPoints seen = test_views::seen_above_table(views, min_height_m);
  Seen s;
  s.points_W = std::move(seen.points_W);
  s.viewpoints_W = std::move(seen.viewpoints_W);
  s.normals_W = (s.viewpoints_W - s.points_W).colwise().normalized();
  return s;
}

// A table large enough that every view sees it around the object.
test_views::World bench() {
  test_views::World w;
  w.table_half_m = Eigen::Vector2d(1.5, 1.5);
  return w;
}

std::vector<gift::DepthImage> views_from(const test_views::World& w, std::vector<double> azimuths_deg) {
  gift::ViewPlanOptions plan;
  plan.azimuths_deg = std::move(azimuths_deg);
  plan.look_at_W = Eigen::Vector3d(0.55, 0.0, 0.04);
  return test_views::render_views(w, plan, test_views::intrinsics(240, 180));
}

TEST(MirrorCompletion, RestoresTheFarSideOfABoxSeenFromOneSide) {
  test_views::World w = bench();
  // Faces square to the cameras' mean direction: a plane with normal d is a
  // symmetry plane (as every vertical plane through a bottle's axis is).
  const test_views::Box box = test_views::box_on_table(w, 0.55, 0.0, 0.0, {0.03, 0.03, 0.05});
  w.boxes.push_back(box);
  // Three views from the robot's side (azimuths 150-210, 180 = -x of the
  // box, 45 deg up). Their points on the top face are left out: a box's top shows its
  // whole depth, which a bottle's narrow neck does not (the case this is
  // for); the image still shows the top, and refutes planes with it.
  const std::vector<gift::DepthImage> views = views_from(w, {150.0, 180.0, 210.0});
  Seen s = seen_points(views);
  {
    std::vector<Eigen::Index> keep;
    for (Eigen::Index i = 0; i < s.points_W.cols(); ++i)
      if (s.points_W(2, i) < 2 * box.half_m.z() - 0.003) keep.push_back(i);
    Seen t;
    t.points_W.resize(3, Eigen::Index(keep.size()));
    t.normals_W.resize(3, Eigen::Index(keep.size()));
    t.viewpoints_W.resize(3, Eigen::Index(keep.size()));
    for (size_t k = 0; k < keep.size(); ++k) {
      t.points_W.col(Eigen::Index(k)) = s.points_W.col(keep[k]);
      t.normals_W.col(Eigen::Index(k)) = s.normals_W.col(keep[k]);
      t.viewpoints_W.col(Eigen::Index(k)) = s.viewpoints_W.col(keep[k]);
    }
    s = t;
  }
  ASSERT_GT(s.points_W.cols(), 200);
  const gift::MirrorCompletion mc =
      gift::mirror_completion(s.points_W, s.normals_W, s.viewpoints_W, Eigen::Vector3d::UnitZ(), views);
  ASSERT_TRUE(mc.applied) << mc.note;
  EXPECT_GT(mc.d_W.x(), 0.9) << "the plane's normal points away from the cameras";
  EXPECT_NEAR(mc.d_W.z(), 0.0, 1e-12);
  // The far side is there now: samples of the true box's far faces (normal
  // within 60 deg of d) with a point within 5 mm, before and after. (The
  // farthest plane the views do not refute lies up to half the free-space
  // margin too far: 2 mm here, the far face 4 mm back.)
  const gift::TriangleMesh truth = test_views::box_mesh(box);
  const gift::SurfaceSamples far = gift::sample_surface(truth, 4000, 3);
  Eigen::Matrix3Xd both(3, s.points_W.cols() + mc.points_W.cols());
  both << s.points_W, mc.points_W;
  const gift::PointTree seen_tree(s.points_W), both_tree(both);
  int far_n = 0, far_seen = 0, far_both = 0;
  std::vector<int> idx;
  std::vector<double> d2;
  for (Eigen::Index i = 0; i < far.points.cols(); ++i) {
    if (far.normals.col(i).dot(mc.d_W) < 0.5) continue;
    ++far_n;
    seen_tree.nearest(far.points.col(i), 1, idx, d2);
    far_seen += d2[0] < 0.005 * 0.005 ? 1 : 0;
    both_tree.nearest(far.points.col(i), 1, idx, d2);
    far_both += d2[0] < 0.005 * 0.005 ? 1 : 0;
  }
  ASSERT_GT(far_n, 200);
  EXPECT_LT(far_seen, 0.2 * far_n) << "the views should not see the far side";
  EXPECT_GT(far_both, 0.8 * far_n) << mc.note;
  // The added points lie near the true surface (a box is symmetric about a
  // vertical plane through its centre): 90 % within 5 mm.
  const Eigen::VectorXd dist = gift::SurfaceDistance(truth).distances(mc.points_W);
  int near = 0;
  for (Eigen::Index i = 0; i < dist.size(); ++i) near += dist[i] < 0.005 ? 1 : 0;
  EXPECT_GT(near, 0.9 * double(dist.size())) << mc.note;
  // Normals mirrored: unit length.
  for (Eigen::Index i = 0; i < mc.normals_W.cols(); i += 37) EXPECT_NEAR(mc.normals_W.col(i).norm(), 1.0, 1e-9);
  // No added point lies where a view saw empty space.
  for (Eigen::Index i = 0; i < mc.points_W.cols(); i += 11)
    EXPECT_FALSE(gift::seen_empty(mc.points_W.col(i), views, gift::MirrorCompletionOptions{}.free_space_margin_m));
}

TEST(MirrorCompletion, AYawedBoxIsLeftAloneOrCompletedOnItsSurface) {
  // Turned 0.3 rad, the box has no symmetry plane normal to d: the views
  // must refute the planes, or what is added must still lie on the box.
  test_views::World w = bench();
  const test_views::Box box = test_views::box_on_table(w, 0.55, 0.0, 0.3, {0.03, 0.03, 0.05});
  w.boxes.push_back(box);
  const std::vector<gift::DepthImage> views = views_from(w, {150.0, 180.0, 210.0});
  const Seen s = seen_points(views);
  const gift::MirrorCompletion mc =
      gift::mirror_completion(s.points_W, s.normals_W, s.viewpoints_W, Eigen::Vector3d::UnitZ(), views);
  if (!mc.applied) return;
  const Eigen::VectorXd dist = gift::SurfaceDistance(test_views::box_mesh(box)).distances(mc.points_W);
  int near = 0;
  for (Eigen::Index i = 0; i < dist.size(); ++i) near += dist[i] < 0.004 ? 1 : 0;
  EXPECT_GT(near, 0.8 * double(dist.size())) << mc.note;
}

TEST(MirrorCompletion, LeavesAlonePointsSeenFromAllAroundAndFlatObjects) {
  test_views::World w = bench();
  w.boxes.push_back(test_views::box_on_table(w, 0.55, 0.0, 0.0, {0.03, 0.03, 0.05}));
  const std::vector<gift::DepthImage> around = views_from(w, {0.0, 90.0, 180.0, 270.0});
  const Seen s = seen_points(around);
  const gift::MirrorCompletion mc =
      gift::mirror_completion(s.points_W, s.normals_W, s.viewpoints_W, Eigen::Vector3d::UnitZ(), around);
  EXPECT_FALSE(mc.applied) << mc.note;
  EXPECT_EQ(mc.points_W.cols(), 0);

  test_views::World flat = bench();
  flat.boxes.push_back(test_views::box_on_table(flat, 0.55, 0.0, 0.0, {0.06, 0.006, 0.006}));  // a lying 12 mm bar
  const std::vector<gift::DepthImage> one_side = views_from(flat, {150.0, 180.0, 210.0});
  const Seen f = seen_points(one_side, 0.001);
  ASSERT_GT(f.points_W.cols(), 30);
  const gift::MirrorCompletion mf =
      gift::mirror_completion(f.points_W, f.normals_W, f.viewpoints_W, Eigen::Vector3d::UnitZ(), one_side);
  EXPECT_FALSE(mf.applied) << mf.note;

  EXPECT_THROW(gift::mirror_completion(s.points_W, s.normals_W.leftCols(3), s.viewpoints_W, Eigen::Vector3d::UnitZ(),
                                       around),
               gift::InputError);
  EXPECT_THROW(gift::mirror_completion(s.points_W, s.normals_W, s.viewpoints_W, Eigen::Vector3d::Zero(), around),
               gift::InputError);
}

// Nothing behind the box is ever seen (the table ends at its far face, no
// return beyond): no plane is refuted, the far side is "open" (a far-side
// look is worth it), with d away from the cameras; a view from beyond the
// box, added, sees the far face and closes it.
TEST(MirrorCompletion, SaysTheFarSideIsOpenWhenNothingBehindWasSeen) {
  test_views::World w;
  w.X_WT = Eigen::Isometry3d(Eigen::Translation3d(0.30, 0.0, 0.0));
  w.table_half_m = Eigen::Vector2d(0.28, 0.5);  // x_W in [0.02, 0.58]
  const test_views::Box box = test_views::box_on_table(w, 0.25, 0.0, 0.0, {0.03, 0.03, 0.05});  // x_W 0.52..0.58
  w.boxes.push_back(box);
  const std::vector<gift::DepthImage> front = views_from(w, {150.0, 180.0, 210.0});
  const Seen s = seen_points(front);
  ASSERT_GT(s.points_W.cols(), 200);
  const gift::MirrorCompletion open =
      gift::mirror_completion(s.points_W, s.normals_W, s.viewpoints_W, Eigen::Vector3d::UnitZ(), front);
  EXPECT_FALSE(open.applied) << open.note;
  EXPECT_TRUE(open.far_side_open) << open.note;
  EXPECT_GT(open.d_W.x(), 0.9) << "open away from the cameras";

  gift::ViewPlanOptions beyond;
  beyond.azimuths_deg = {0.0};  // +x of the box, looking back at it
  beyond.radius_m = 0.3;
  beyond.look_at_W = Eigen::Vector3d(0.55, 0.0, 0.05);
  std::vector<gift::DepthImage> all = front;
  for (const gift::DepthImage& im : test_views::render_views(w, beyond, test_views::intrinsics(240, 180)))
    all.push_back(im);
  const Seen t = seen_points(all);
  const gift::MirrorCompletion closed =
      gift::mirror_completion(t.points_W, t.normals_W, t.viewpoints_W, Eigen::Vector3d::UnitZ(), all);
  EXPECT_FALSE(closed.far_side_open) << closed.note;
  // A surrounded object or one whose far side was refuted is never "open".
  test_views::World big = bench();
  big.boxes.push_back(box);
  const std::vector<gift::DepthImage> seen_behind = views_from(big, {150.0, 180.0, 210.0});
  const Seen b = seen_points(seen_behind);
  const gift::MirrorCompletion refuted =
      gift::mirror_completion(b.points_W, b.normals_W, b.viewpoints_W, Eigen::Vector3d::UnitZ(), seen_behind);
  EXPECT_FALSE(refuted.far_side_open) << refuted.note;
}

TEST(SeenEmpty, InFrontOfASeenSurfaceButNotBehindIt) {
  test_views::World w = bench();
  w.boxes.push_back(test_views::box_on_table(w, 0.55, 0.0, 0.0, {0.03, 0.03, 0.05}));
  const std::vector<gift::DepthImage> views = views_from(w, {180.0});
  // Between the camera (at -x) and the box's near face: seen empty.
  EXPECT_TRUE(gift::seen_empty(Eigen::Vector3d(0.50, 0.0, 0.05), views, 0.004));
  // Inside the box and behind it (hidden by it): not.
  EXPECT_FALSE(gift::seen_empty(Eigen::Vector3d(0.55, 0.0, 0.05), views, 0.004));
  EXPECT_FALSE(gift::seen_empty(Eigen::Vector3d(0.59, 0.0, 0.02), views, 0.004));
}

}  // namespace
