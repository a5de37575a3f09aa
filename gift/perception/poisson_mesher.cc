#include "gift/perception/poisson_mesher.h"

#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <iostream>
#include <mutex>

#include <pcl/point_cloud.h>
#include <pcl/point_types.h>
#include <pcl/surface/convex_hull.h>
#include <pcl/surface/poisson.h>

#include "gift/core/error.h"

namespace gift {
namespace {

// PCL's Poisson (poisson4/multi_grid_octree_data.hpp) printf()s "Vertex pair
// not in list" to stdout, where our commands print their results (Markdown,
// JSON): stdout goes to /dev/null while it runs. Process-wide (fd 1), so
// only around the reconstruction, which the commands never overlap with
// printing their results.
class QuietStdout {
 public:
  QuietStdout() {
    std::cout.flush();
    std::fflush(stdout);
    saved_ = ::dup(1);
    const int null = ::open("/dev/null", O_WRONLY);
    if (saved_ >= 0 && null >= 0) ::dup2(null, 1);
    if (null >= 0) ::close(null);
  }
  ~QuietStdout() {
    std::fflush(stdout);
    if (saved_ >= 0) {
      ::dup2(saved_, 1);
      ::close(saved_);
    }
  }
  QuietStdout(const QuietStdout&) = delete;
  QuietStdout& operator=(const QuietStdout&) = delete;

 private:
  int saved_ = -1;
};

}  // namespace

TriangleMesh poisson_surface(const Eigen::Matrix3Xd& points, const Eigen::Matrix3Xd& normals,
                             const PoissonOptions& options, double* lock_wait_s) {
  if (points.cols() < 10 || normals.cols() != points.cols()) {
    throw InputError("Poisson input", "needs >= 10 oriented points (got " +
                                          std::to_string(points.cols()) + " points, " +
                                          std::to_string(normals.cols()) + " normals)");
  }
  auto cloud = pcl::make_shared<pcl::PointCloud<pcl::PointNormal>>();
  cloud->resize(size_t(points.cols()));
  for (Eigen::Index i = 0; i < points.cols(); ++i) {
    pcl::PointNormal& p = (*cloud)[size_t(i)];
    p.x = float(points(0, i));
    p.y = float(points(1, i));
    p.z = float(points(2, i));
    p.normal_x = float(normals(0, i));
    p.normal_y = float(normals(1, i));
    p.normal_z = float(normals(2, i));
  }
  // PCL's Poisson (Kazhdan's v2 code) keeps static allocator state: one
  // reconstruction at a time per process (threads mesh the other steps).
  static std::mutex poisson_mutex;
  const auto t_wait = std::chrono::steady_clock::now();
  const std::lock_guard<std::mutex> lock(poisson_mutex);
  if (lock_wait_s) *lock_wait_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t_wait).count();
  pcl::Poisson<pcl::PointNormal> poisson;
  poisson.setDepth(options.depth);
  poisson.setMinDepth(std::min(options.min_depth, options.depth));
  poisson.setPointWeight(float(options.point_weight));
  poisson.setSamplesPerNode(float(options.samples_per_node));
  poisson.setScale(float(options.scale));
  poisson.setManifold(true);
  poisson.setOutputPolygons(false);
  poisson.setThreads(1);  // deterministic: see the header
  poisson.setInputCloud(cloud);
  pcl::PointCloud<pcl::PointNormal> vertices;
  std::vector<pcl::Vertices> polygons;
  {
    const QuietStdout quiet;
    poisson.reconstruct(vertices, polygons);
  }

  TriangleMesh mesh;
  mesh.V.resize(Eigen::Index(vertices.size()), 3);
  for (size_t i = 0; i < vertices.size(); ++i)
    mesh.V.row(Eigen::Index(i)) << vertices[i].x, vertices[i].y, vertices[i].z;
  std::vector<Eigen::Vector3i> faces;
  faces.reserve(polygons.size());
  for (const pcl::Vertices& poly : polygons) {
    // Fan-split anything larger than a triangle.
    for (size_t k = 2; k < poly.vertices.size(); ++k)
      faces.emplace_back(int(poly.vertices[0]), int(poly.vertices[k - 1]), int(poly.vertices[k]));
  }
  mesh.F.resize(Eigen::Index(faces.size()), 3);
  for (size_t f = 0; f < faces.size(); ++f) mesh.F.row(Eigen::Index(f)) = faces[f].transpose();
  mesh.name = "Poisson surface";
  return mesh;
}



TriangleMesh convex_hull_surface(const Eigen::Matrix3Xd& points) {
  if (points.cols() < 4) throw InputError("convex hull input", "needs >= 4 points");
  auto cloud = pcl::make_shared<pcl::PointCloud<pcl::PointXYZ>>();
  cloud->resize(size_t(points.cols()));
  for (Eigen::Index i = 0; i < points.cols(); ++i)
    (*cloud)[size_t(i)] = pcl::PointXYZ(float(points(0, i)), float(points(1, i)), float(points(2, i)));
  pcl::ConvexHull<pcl::PointXYZ> hull;
  hull.setDimension(3);
  hull.setInputCloud(cloud);
  pcl::PointCloud<pcl::PointXYZ> vertices;
  std::vector<pcl::Vertices> polygons;
  hull.reconstruct(vertices, polygons);
  TriangleMesh mesh;
  mesh.V.resize(Eigen::Index(vertices.size()), 3);
  for (size_t i = 0; i < vertices.size(); ++i) mesh.V.row(Eigen::Index(i)) << vertices[i].x, vertices[i].y, vertices[i].z;
  std::vector<Eigen::Vector3i> faces;
  for (const pcl::Vertices& poly : polygons)
    for (size_t k = 2; k < poly.vertices.size(); ++k)
      faces.emplace_back(int(poly.vertices[0]), int(poly.vertices[k - 1]), int(poly.vertices[k]));
  mesh.F.resize(Eigen::Index(faces.size()), 3);
  for (size_t f = 0; f < faces.size(); ++f) mesh.F.row(Eigen::Index(f)) = faces[f].transpose();
  mesh.name = "convex hull";
  return mesh;
}

}  // namespace gift
