#include "gift/perception/cloud_steps.h"

#include <cmath>

#include <pcl/features/normal_3d_omp.h>
#include <pcl/filters/statistical_outlier_removal.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>
#include <pcl/sample_consensus/method_types.h>
#include <pcl/sample_consensus/model_types.h>
#include <pcl/search/kdtree.h>
#include <pcl/segmentation/sac_segmentation.h>

namespace gift {
namespace {

pcl::PointCloud<pcl::PointXYZ>::Ptr to_pcl(const Eigen::Matrix3Xd& points) {
  auto cloud = pcl::make_shared<pcl::PointCloud<pcl::PointXYZ>>();
  cloud->resize(size_t(points.cols()));
  for (Eigen::Index i = 0; i < points.cols(); ++i) {
    (*cloud)[size_t(i)] = pcl::PointXYZ(float(points(0, i)), float(points(1, i)), float(points(2, i)));
  }
  return cloud;
}

}  // namespace

std::vector<int> statistical_inliers(const Eigen::Matrix3Xd& points_W, int k, double std_ratio) {
  std::vector<int> keep;
  if (points_W.cols() <= k || k < 1) {
    keep.resize(size_t(points_W.cols()));
    for (size_t i = 0; i < keep.size(); ++i) keep[i] = int(i);
    return keep;
  }
  pcl::StatisticalOutlierRemoval<pcl::PointXYZ> sor;
  sor.setInputCloud(to_pcl(points_W));
  sor.setMeanK(k);
  sor.setStddevMulThresh(std_ratio);
  pcl::Indices indices;
  sor.filter(indices);
  keep.assign(indices.begin(), indices.end());
  return keep;
}

PlaneFit fit_plane_ransac(const Eigen::Matrix3Xd& points_W, const Eigen::Vector3d& normal_hint_W,
                          double max_tilt_deg, double distance_m, int max_iterations) {
  PlaneFit fit;
  if (points_W.cols() < 3) return fit;
  pcl::SACSegmentation<pcl::PointXYZ> seg;
  seg.setOptimizeCoefficients(true);
  seg.setModelType(pcl::SACMODEL_PERPENDICULAR_PLANE);
  seg.setMethodType(pcl::SAC_RANSAC);
  seg.setAxis(normal_hint_W.normalized().cast<float>());
  seg.setEpsAngle(max_tilt_deg * M_PI / 180.0);
  seg.setDistanceThreshold(distance_m);
  seg.setMaxIterations(max_iterations);
  seg.setInputCloud(to_pcl(points_W));
  pcl::PointIndices inliers;
  pcl::ModelCoefficients coefficients;
  seg.segment(inliers, coefficients);
  if (inliers.indices.size() < 3 || coefficients.values.size() != 4) return fit;
  Eigen::Vector4d plane(coefficients.values[0], coefficients.values[1], coefficients.values[2],
                        coefficients.values[3]);
  const double norm = plane.head<3>().norm();
  if (!(norm > 0)) return fit;
  plane /= norm;
  if (plane.head<3>().dot(normal_hint_W) < 0) plane = -plane;
  fit.found = true;
  fit.plane_W = plane;
  fit.inliers = int(inliers.indices.size());
  return fit;
}

Eigen::Matrix3Xd estimate_normals(const Eigen::Matrix3Xd& points_W,
                                  const Eigen::Matrix3Xd& viewpoints_W, int k, int threads) {
  const Eigen::Index n = points_W.cols();
  Eigen::Matrix3Xd normals(3, n);
  if (n == 0) return normals;
  pcl::PointCloud<pcl::Normal> out;
  if (n > 2) {
    pcl::NormalEstimationOMP<pcl::PointXYZ, pcl::Normal> ne(std::max(1, threads));
    ne.setInputCloud(to_pcl(points_W));
    ne.setSearchMethod(pcl::make_shared<pcl::search::KdTree<pcl::PointXYZ>>());
    ne.setKSearch(std::min<int>(k, int(n)));
    ne.compute(out);
  }
  for (Eigen::Index i = 0; i < n; ++i) {
    const Eigen::Vector3d to_view = (viewpoints_W.col(i) - points_W.col(i)).normalized();
    Eigen::Vector3d nn = Eigen::Vector3d::Zero();
    if (size_t(i) < out.size()) {
      const pcl::Normal& p = out[size_t(i)];
      nn = Eigen::Vector3d(p.normal_x, p.normal_y, p.normal_z);
    }
    if (!nn.allFinite() || nn.norm() < 0.5) nn = to_view;
    nn.normalize();
    if (nn.dot(to_view) < 0) nn = -nn;
    normals.col(i) = nn;
  }
  return normals;
}

}  // namespace gift
