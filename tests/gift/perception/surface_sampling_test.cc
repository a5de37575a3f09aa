// Surface samples, exact point-to-surface distances, object frames.
#include <cmath>
#include <random>

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include "gift/core/error.h"
#include "gift/mesh/mesh_generators.h"
#include "gift/perception/object_frame.h"
#include "gift/perception/surface_sampling.h"

namespace {

gift::TriangleMesh moved(gift::TriangleMesh m, const Eigen::Isometry3d& X) {
  for (int i = 0; i < m.num_vertices(); ++i) m.V.row(i) = (X * Eigen::Vector3d(m.V.row(i).transpose())).transpose();
  return m;
}

// Distance from p to the surface of the axis-aligned box [-h, h].
double box_distance(const Eigen::Vector3d& p, const Eigen::Vector3d& h) {
  const Eigen::Vector3d q = p.cwiseAbs() - h;
  const double outside = q.cwiseMax(0.0).norm();
  const double inside = std::min(q.maxCoeff(), 0.0);
  return outside > 0 ? outside : -inside;
}

TEST(SurfaceDistance, IsExactForABoxEvenWithCoarseTriangles) {
  const Eigen::Vector3d h(0.03, 0.02, 0.05);
  const gift::SurfaceDistance dist(gift::make_box(2 * h.x(), 2 * h.y(), 2 * h.z(), 1));
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-0.08, 0.08);
  for (int i = 0; i < 500; ++i) {
    const Eigen::Vector3d p(u(rng), u(rng), u(rng));
    EXPECT_NEAR(dist.distance(p), box_distance(p, h), 1e-12) << p.transpose();
  }
}

TEST(SurfaceSamples, LieOnTheSurfaceAndAreDeterministic) {
  const gift::TriangleMesh sphere = gift::make_icosphere(3, 0.05);
  const gift::SurfaceSamples s = gift::sample_surface(sphere, 2000, 3);
  const gift::SurfaceDistance dist(sphere);
  EXPECT_LT(dist.distances(s.points).maxCoeff(), 1e-12);
  EXPECT_EQ((gift::sample_surface(sphere, 2000, 3).points - s.points).norm(), 0.0);
  // Normals outward: along the position for a sphere about the origin.
  for (int i = 0; i < 2000; i += 50) EXPECT_GT(s.normals.col(i).dot(s.points.col(i).normalized()), 0.95);
  // Area-uniform: the mean of the samples is near the centre.
  EXPECT_LT(s.points.rowwise().mean().norm(), 0.003);
  EXPECT_THROW(gift::sample_surface(sphere, 0), gift::InputError);
  EXPECT_THROW(gift::sample_surface(gift::TriangleMesh{}, 10), gift::InputError);
}

TEST(SurfaceSamples, SmoothNormalsFollowTheCurvedSurfaceBetterThanFacetNormals) {
  // A coarse sphere (80 facets, ~20 deg between neighbours): the true normal
  // at a point is its direction from the centre. Same points either way.
  const gift::TriangleMesh sphere = gift::make_icosphere(1, 0.05);
  const gift::SurfaceSamples f = gift::sample_surface(sphere, 3000, 5, gift::SampleNormals::kFace);
  const gift::SurfaceSamples s = gift::sample_surface(sphere, 3000, 5, gift::SampleNormals::kSmooth);
  EXPECT_EQ((f.points - s.points).norm(), 0.0);
  double face_err = 0.0, smooth_err = 0.0;
  for (int i = 0; i < 3000; ++i) {
    const Eigen::Vector3d r = s.points.col(i).normalized();
    EXPECT_NEAR(s.normals.col(i).norm(), 1.0, 1e-9);
    face_err += std::acos(std::min(1.0, f.normals.col(i).dot(r)));
    smooth_err += std::acos(std::min(1.0, s.normals.col(i).dot(r)));
  }
  EXPECT_LT(smooth_err, 0.5 * face_err) << "mean angle error face " << face_err / 3000 << " rad, smooth "
                                       << smooth_err / 3000 << " rad";
  // Rigid motions move the samples and turn their normals with them.
  const Eigen::Isometry3d X = Eigen::Translation3d(0.3, -0.1, 0.2) * Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 3).normalized());
  const gift::SurfaceSamples m = gift::sample_surface(moved(sphere, X), 3000, 5, gift::SampleNormals::kSmooth);
  EXPECT_LT(((X.linear() * s.normals) - m.normals).cwiseAbs().maxCoeff(), 1e-9);
  EXPECT_LT((((X.linear() * s.points).colwise() + X.translation()) - m.points).cwiseAbs().maxCoeff(), 1e-9);
}

TEST(SymmetricSurfaceDistance, ZeroForTheSameSurfaceAndTheOffsetForAShiftedPlane) {
  const gift::TriangleMesh a = gift::make_box(0.06, 0.04, 0.1, 4);
  EXPECT_LT(gift::symmetric_surface_distances(a, gift::make_box(0.06, 0.04, 0.1, 9), 2000).maxCoeff(), 1e-12);
  // A larger box: every point of one is between 0 and 2 mm from the other.
  const Eigen::VectorXd d = gift::symmetric_surface_distances(a, gift::make_box(0.064, 0.044, 0.104, 5), 2000);
  EXPECT_NEAR(d.mean(), 0.002, 2e-4);
  EXPECT_LE(d.maxCoeff(), 0.002 * std::sqrt(3.0) + 1e-9);
}

TEST(ObjectFrame, BoxCentreAxesAndSizeAndRigidMotionEquivariance) {
  const gift::TriangleMesh box = gift::make_box(0.08, 0.04, 0.12, 3);  // x, y, z extents
  const gift::ObjectFrame f = gift::object_frame(box);
  EXPECT_LT(f.X_WO.translation().norm(), 1e-12);
  EXPECT_NEAR(f.size_m.x(), 0.08, 1e-12);
  EXPECT_NEAR(f.size_m.y(), 0.04, 1e-12);
  EXPECT_NEAR(f.size_m.z(), 0.12, 1e-12);
  const Eigen::Matrix3d R = f.X_WO.rotation().toRotationMatrix();
  EXPECT_NEAR(R.col(2).z(), 1.0, 1e-9);
  EXPECT_NEAR(std::abs(R.col(0).x()), 1.0, 1e-9);
  // Move it: the frame moves with it (x up to sign), the size stays.
  const Eigen::Isometry3d X = Eigen::Translation3d(0.4, -0.1, 0.2) * Eigen::AngleAxisd(0.7, Eigen::Vector3d::UnitZ());
  const gift::ObjectFrame g = gift::object_frame(moved(box, X));
  EXPECT_LT((g.X_WO.translation() - X.translation()).norm(), 1e-9);
  const Eigen::Matrix3d Rg = g.X_WO.rotation().toRotationMatrix();
  EXPECT_GT(std::abs((X.linear() * R.col(0)).dot(Rg.col(0))), 1 - 1e-9);
  EXPECT_GT((X.linear() * R.col(2)).dot(Rg.col(2)), 1 - 1e-9);
  EXPECT_LT((g.size_m - f.size_m).norm(), 1e-9);
  EXPECT_NEAR(Rg.determinant(), 1.0, 1e-9);
}

TEST(ObjectFrame, VolumeCentroidOfACylinderAndErrors) {
  gift::TriangleMesh c = gift::make_cylinder(0.03, 0.1, 48, 4, 2);
  c = moved(c, Eigen::Isometry3d(Eigen::Translation3d(0, 0, 0.05)));
  const gift::ObjectFrame f = gift::object_frame(c);
  EXPECT_NEAR(f.X_WO.translation().z(), 0.05, 1e-9);
  EXPECT_NEAR(f.size_m.z(), 0.1, 1e-9);
  EXPECT_THROW(gift::object_frame(gift::TriangleMesh{}), gift::InputError);
}

}  // namespace
