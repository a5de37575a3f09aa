// The PCL steps of the pipeline (scene_scan.h, steps 2-4) behind plain
// Eigen types; the only PCL users are cloud_steps.cc and poisson_mesher.cc.
#pragma once

#include <vector>

#include <Eigen/Core>

namespace gift {

// Statistical outlier removal (pcl::StatisticalOutlierRemoval): indices of
// the points whose mean distance to their k nearest neighbours is at most
// mean + std_ratio * std over the cloud. Fewer than k + 1 points: all kept.
std::vector<int> statistical_inliers(const Eigen::Matrix3Xd& points_W, int k, double std_ratio);

struct PlaneFit {
  bool found = false;
  Eigen::Vector4d plane_W = Eigen::Vector4d::Zero();  // n . p + d = 0, |n| = 1, n . hint > 0
  int inliers = 0;
};

// RANSAC plane (pcl::SACSegmentation, SACMODEL_PERPENDICULAR_PLANE: normal
// within max_tilt_deg of normal_hint), least-squares refined on its
// inliers. Not found when fewer than 3 points or no plane has >= 3 inliers.
PlaneFit fit_plane_ransac(const Eigen::Matrix3Xd& points_W, const Eigen::Vector3d& normal_hint_W,
                          double max_tilt_deg, double distance_m, int max_iterations);

// PCA normals over the k nearest neighbours (pcl::NormalEstimationOMP),
// each flipped to face its viewpoint (3 x n, e.g. the mean camera centre of
// the point's voxel). Points whose normal is undefined (too few neighbours)
// get the direction to their viewpoint. 3 x n, unit.
Eigen::Matrix3Xd estimate_normals(const Eigen::Matrix3Xd& points_W,
                                  const Eigen::Matrix3Xd& viewpoints_W, int k, int threads);

}  // namespace gift
