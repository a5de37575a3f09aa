// Ground truth on a reconstructed mesh from the nearest true surface point
// (sim/scenario/scanned_object.h), without rendering.
#include "sim/scenario/scanned_object.h"

#include <cmath>

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include "gift/core/error.h"
#include "gift/mesh/mesh_geometry.h"
#include "gift/objects/ground_truth.h"
#include "gift/objects/object_catalog.h"
#include "gift/objects/object_category.h"

namespace sim {
namespace {

constexpr double kTwoPi = 6.28318530717958647692;

double phi_difference(double a, double b) {
  const double d = std::fmod(std::abs(a - b), kTwoPi);
  return std::min(d, kTwoPi - d);
}

void expect_canon_close(const gift::GeneratedObject& o, const Eigen::MatrixXd& canon, double tol) {
  const bool rev = gift::category_info(o.category).parametrisation == gift::Parametrisation::kRevolution;
  ASSERT_EQ(canon.rows(), o.canon.rows());
  ASSERT_EQ(canon.cols(), o.canon.cols());
  double worst = 0.0;
  for (Eigen::Index i = 0; i < canon.rows(); ++i) {
    for (Eigen::Index c = 0; c < canon.cols(); ++c) {
      // phi is meaningless on the axis (s = 0 or 1).
      if (rev && c == 1 && o.mesh.V.row(i).head<2>().norm() < 1e-6) continue;
      const double d = rev && c == 1 ? phi_difference(canon(i, c), o.canon(i, c)) : std::abs(canon(i, c) - o.canon(i, c));
      worst = std::max(worst, d);
    }
  }
  EXPECT_LT(worst, tol) << o.name;
}

TEST(CanonicalFromSurface, OnTheTrueVerticesItReturnsTheirCanon) {
  for (gift::ObjectCategory c : {gift::ObjectCategory::kBottles, gift::ObjectCategory::kBlocks,
                                 gift::ObjectCategory::kButtonBoxes}) {
    const gift::GeneratedObject o = gift::generate_demo_object(c);
    Eigen::VectorXd d;
    const Eigen::MatrixXd canon = canonical_from_surface(o, o.mesh.V, 8, &d);
    EXPECT_LT(d.maxCoeff(), 1e-9) << o.name;
    expect_canon_close(o, canon, 1e-6);
  }
}

TEST(CanonicalFromSurface, PointsOffTheSurfaceAlongTheNormalFindTheirFoot) {
  // Moved 1 mm out along the vertex normals: distance ~1 mm, canon nearly unchanged
  // (smooth parts of a bottle; the foot is the vertex itself up to curvature).
  const gift::GeneratedObject o = gift::generate_demo_object(gift::ObjectCategory::kBottles);
  const Eigen::MatrixX3d N = gift::vertex_normals(o.mesh);
  const Eigen::MatrixX3d V = o.mesh.V + 0.001 * N;
  Eigen::VectorXd d;
  const Eigen::MatrixXd canon = canonical_from_surface(o, V, 8, &d);
  Eigen::VectorXd sorted = d;
  std::sort(sorted.data(), sorted.data() + sorted.size());
  EXPECT_NEAR(sorted[sorted.size() / 2], 0.001, 1e-4);  // median
  EXPECT_LE(d.maxCoeff(), 0.001 + 1e-9);                // never farther than the vertex it came from
  // The carried ground truth of the demo's functions barely changes.
  Eigen::MatrixXd s_err = (canon.col(0) - o.canon.col(0)).cwiseAbs();
  EXPECT_LT(s_err.mean(), 0.01);
}

TEST(CanonicalFromSurface, IsInvariantToAPoseAppliedToBothSides) {
  // Distances do not depend on the frame: moving points and mesh together changes nothing.
  const gift::GeneratedObject o = gift::generate_demo_object(gift::ObjectCategory::kBlocks);
  const Eigen::MatrixX3d V = o.mesh.V.array() * 1.02;  // a 2 % larger copy: off the surface
  const Eigen::VectorXd d0 = distances_to_surface(o.mesh, V);
  const Eigen::Isometry3d X = Eigen::Translation3d(0.3, -0.2, 0.1) * Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 3).normalized());
  gift::TriangleMesh moved = o.mesh;
  moved.V = (o.mesh.V * X.linear().transpose()).rowwise() + X.translation().transpose();
  const Eigen::MatrixX3d V_moved = (V * X.linear().transpose()).rowwise() + X.translation().transpose();
  const Eigen::VectorXd d1 = distances_to_surface(moved, V_moved);
  EXPECT_LT((d0 - d1).cwiseAbs().maxCoeff(), 1e-9);
  EXPECT_GT(d0.maxCoeff(), 1e-4);
}

TEST(CanonicalFromSurface, RejectsBadInput) {
  const gift::GeneratedObject o = gift::generate_demo_object(gift::ObjectCategory::kBottles);
  EXPECT_THROW(canonical_from_surface(o, Eigen::MatrixX3d(0, 3)), gift::InputError);
  gift::GeneratedObject no_canon = o;
  no_canon.canon.resize(0, 2);
  EXPECT_THROW(canonical_from_surface(no_canon, o.mesh.V), gift::InputError);
  EXPECT_THROW(distances_to_surface(gift::TriangleMesh{}, o.mesh.V), gift::InputError);
  EXPECT_THROW(scan_generated_object(no_canon), gift::InputError);
}

}  // namespace
}  // namespace sim
