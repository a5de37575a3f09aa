// The grasp's jaw axis turned onto two parallel faces' normal
// (jaw_alignment.h): properties, not examples.
#include "gift/pipeline/jaw_alignment.h"

#include <cmath>
#include <functional>
#include <random>

#include <gtest/gtest.h>

#include "tests/support/errors.h"
#include "tests/support/poses.h"

namespace gift {
namespace {

constexpr double kDeg = M_PI / 180.0;

Eigen::Vector3d axis_of(const DualQuaternion& X, int k) {
  return X.transform_vector(Eigen::Vector3d::Unit(k)).normalized();
}

Eigen::Vector3d random_unit(std::mt19937_64& rng) {
  std::normal_distribution<double> n;
  return Eigen::Vector3d(n(rng), n(rng), n(rng)).normalized();
}

// v turned by angle_deg about a random axis orthogonal to v.
Eigen::Vector3d tilted(std::mt19937_64& rng, const Eigen::Vector3d& v, double angle_deg) {
  const Eigen::Vector3d a = v.cross(random_unit(rng)).normalized();
  return Eigen::AngleAxisd(angle_deg * kDeg, a) * v;
}

TEST(AlignJawWithFaces, PutsTheJawAxisOnTheFacesNormalAboutTheTcpWithTheSmallestTurn) {
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> off(0.0, 7.0), par(0.0, 4.0);
  for (int trial = 0; trial < 200; ++trial) {
    const DualQuaternion X = testing::random_pose(rng, 0.5);
    // Faces whose common normal is up to ~9 deg from y_G (7 + half the faces' angle), and up to 4 deg from parallel.
    const Eigen::Vector3d n = tilted(rng, axis_of(X, 1), off(rng));
    const Eigen::Vector3d n_left = tilted(rng, n, 0.5 * par(rng)) * 2.0;  // any length
    Eigen::Vector3d n_right = -n_left.normalized();
    n_right = tilted(rng, n_right, par(rng)) * 0.3;
    const JawAlignment j = align_jaw_with_faces(X, n_left, n_right);
    ASSERT_TRUE(j.applied) << j.note;
    const Eigen::Vector3d want = (n_left.normalized() - n_right.normalized()).normalized();
    EXPECT_NEAR((axis_of(j.X_WG, 1) - want).norm(), 0.0, 1e-9);
    // The TCP stays; the rotation is the smallest taking y_G to n: its angle
    // is the reported turn and its axis is orthogonal to both.
    EXPECT_NEAR((j.X_WG.translation() - X.translation()).norm(), 0.0, 1e-12);
    const Eigen::AngleAxisd d(j.X_WG.rotation().normalized() * X.rotation().normalized().inverse());
    EXPECT_NEAR(d.angle() / kDeg, j.turn_deg, 1e-6);
    EXPECT_NEAR(std::acos(std::clamp(axis_of(X, 1).dot(want), -1.0, 1.0)) / kDeg, j.turn_deg, 1e-6);
    if (d.angle() > 1e-6) {
      EXPECT_NEAR(d.axis().dot(axis_of(X, 1)), 0.0, 1e-6);
    }
    // Idempotent: aligned again it turns by nothing.
    const JawAlignment again = align_jaw_with_faces(j.X_WG, n_left, n_right);
    EXPECT_NEAR(again.turn_deg, 0.0, 1e-5);
    EXPECT_TRUE(same_pose(again.X_WG, j.X_WG, 1e-9));
  }
}

TEST(AlignJawWithFaces, TheLeftRightOrderAndARigidMotionDoNotMatter) {
  std::mt19937_64 rng(11);
  for (int trial = 0; trial < 50; ++trial) {
    const DualQuaternion X = testing::random_pose(rng, 0.5), h = testing::random_pose(rng, 0.5);
    const Eigen::Vector3d n = tilted(rng, axis_of(X, 1), 6.0);
    const JawAlignment a = align_jaw_with_faces(X, n, -n);
    const JawAlignment swapped = align_jaw_with_faces(X, -n, n);
    EXPECT_TRUE(same_pose(a.X_WG, swapped.X_WG, 1e-12));
    const Eigen::Matrix3d R = h.rotation().normalized().toRotationMatrix();
    const JawAlignment moved = align_jaw_with_faces(h * X, R * n, -(R * n));
    EXPECT_TRUE(same_pose(h * a.X_WG, moved.X_WG, 1e-9));
    EXPECT_NEAR(a.turn_deg, 6.0, 1e-6);
  }
}

TEST(AlignJawWithFaces, KeepsTheGraspOnAWedgeOrAFarTurnAndRejectsBadInput) {
  std::mt19937_64 rng(5);
  const DualQuaternion X = testing::random_pose(rng, 0.5);
  const Eigen::Vector3d y = axis_of(X, 1);
  // Faces 12 deg from parallel (a wedge): kept, said why.
  const Eigen::Vector3d a = tilted(rng, y, 6.0);
  const Eigen::Vector3d b = Eigen::AngleAxisd(12.0 * kDeg, a.cross(random_unit(rng)).normalized()) * (-a);
  const JawAlignment w = align_jaw_with_faces(X, a, b);
  EXPECT_FALSE(w.applied);
  EXPECT_NE(w.note.find("from parallel"), std::string::npos) << w.note;
  EXPECT_TRUE(same_pose(w.X_WG, X, 0.0));
  // Parallel faces 20 deg off the jaw axis (another grasp, not the planner's slack): kept.
  const Eigen::Vector3d far = tilted(rng, y, 20.0);
  const JawAlignment f = align_jaw_with_faces(X, far, -far);
  EXPECT_FALSE(f.applied);
  EXPECT_NEAR(f.turn_deg, 20.0, 1e-6);
  EXPECT_NE(f.note.find("off the faces' normal"), std::string::npos) << f.note;
  // ... unless the bound allows it.
  EXPECT_TRUE(align_jaw_with_faces(X, far, -far, 0.0, JawAlignOptions{5.0, 25.0}).applied);
  // Curved faces (a cylinder's sides): kept, whatever the turn.
  const Eigen::Vector3d near_n = tilted(rng, y, 3.0);
  const JawAlignOptions opt;
  EXPECT_TRUE(align_jaw_with_faces(X, near_n, -near_n, opt.flat_max_deg).applied);
  const JawAlignment curved = align_jaw_with_faces(X, near_n, -near_n, opt.flat_max_deg + 0.1);
  EXPECT_FALSE(curved.applied);
  EXPECT_NE(curved.note.find("curved"), std::string::npos) << curved.note;
  // Bad input names what is wrong.
  EXPECT_NE(testing::input_error_message([&] { align_jaw_with_faces(X, Eigen::Vector3d::Zero(), -y); }).find("left face normal"),
            std::string::npos);
  EXPECT_NE(testing::input_error_message([&] {
              align_jaw_with_faces(X, y, Eigen::Vector3d(std::nan(""), 0, 0));
            }).find("right face normal"),
            std::string::npos);
  EXPECT_NE(testing::input_error_message([&] { align_jaw_with_faces(X, y, -y, 0.0, JawAlignOptions{-1.0, 10.0}); }).find("options"),
            std::string::npos);
  EXPECT_NE(testing::input_error_message([&] { align_jaw_with_faces(X, y, -y, std::nan("")); }).find("spread"),
            std::string::npos);
}

// A grid on a plane and on a cylinder of radius r (axis along x), f = 1 on
// |y| <= w (plane) or |arc| <= w (cylinder), 0 elsewhere.
TriangleMesh grid(int nx, int ny, const std::function<Eigen::Vector3d(double, double)>& at) {
  TriangleMesh m;
  m.V.resize(nx * ny, 3);
  for (int i = 0; i < nx; ++i)
    for (int j = 0; j < ny; ++j) m.V.row(i * ny + j) = at(double(i) / (nx - 1), double(j) / (ny - 1)).transpose();
  m.F.resize(2 * (nx - 1) * (ny - 1), 3);
  int f = 0;
  for (int i = 0; i + 1 < nx; ++i)
    for (int j = 0; j + 1 < ny; ++j) {
      const int a = i * ny + j, b = a + ny;
      m.F.row(f++) << a, b, a + 1;
      m.F.row(f++) << a + 1, b, b + 1;
    }
  return m;
}

TEST(NormalSpread, ZeroOnAPlaneAndTheArcOverRootThreeOnACylinder) {
  const double w = 0.01;
  // Plane z = 0, 4 x 4 cm, any rigid motion: 0.
  const TriangleMesh plane = grid(21, 21, [](double u, double v) { return Eigen::Vector3d(0.04 * u - 0.02, 0.04 * v - 0.02, 0.0); });
  Eigen::VectorXd f(plane.num_vertices());
  for (int i = 0; i < plane.num_vertices(); ++i) f[i] = std::abs(plane.V(i, 1)) <= w ? 1.0 : 0.0;
  EXPECT_NEAR(normal_spread_deg(plane, f, 0.5), 0.0, 1e-6);
  // Cylinder of radius r: a region of half-arc w spreads its normals over
  // +-w/r rad uniformly, RMS w/(r sqrt 3).
  for (const double r : {0.006, 0.03}) {
    const TriangleMesh cyl = grid(11, 181, [r](double u, double v) {
      const double phi = (v - 0.5) * M_PI;  // half a cylinder, facing +z
      return Eigen::Vector3d(0.04 * u, r * std::sin(phi), r * std::cos(phi));
    });
    Eigen::VectorXd g(cyl.num_vertices());
    for (int i = 0; i < cyl.num_vertices(); ++i) g[i] = std::abs(r * std::asin(cyl.V(i, 1) / r)) <= std::min(w, 0.45 * M_PI * r) ? 1.0 : 0.0;
    const double half_arc = std::min(w, 0.45 * M_PI * r) / r;
    EXPECT_NEAR(normal_spread_deg(cyl, g, 0.5), half_arc / std::sqrt(3.0) * 180 / M_PI, 1.5) << "r " << r;
  }
  EXPECT_EQ(normal_spread_deg(plane, Eigen::VectorXd::Zero(plane.num_vertices()), 0.5), 0.0);
  EXPECT_NE(testing::input_error_message([&] { normal_spread_deg(plane, Eigen::VectorXd::Zero(3), 0.5); }).find("region function"),
            std::string::npos);
}

}  // namespace
}  // namespace gift
