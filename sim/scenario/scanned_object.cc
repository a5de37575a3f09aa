#include "sim/scenario/scanned_object.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <limits>
#include <memory>

#include <mujoco/mujoco.h>
#include <nanoflann.hpp>

#include "gift/core/error.h"
#include "gift/objects/object_catalog.h"
#include "gift/objects/object_category.h"
#include "sim/perception/hold_free_bodies.h"
#include "sim/perception/object_reconstruction.h"
#include "sim/world/mjcf_model.h"

namespace sim {
namespace {

using Points = Eigen::Matrix<double, Eigen::Dynamic, 3>;
using Tree = nanoflann::KDTreeEigenMatrixAdaptor<Points, 3, nanoflann::metric_L2_Simple>;

// Closest point of triangle (a, b, c) to p (Ericson, Real-Time Collision
// Detection 5.1.5), with its barycentric weights (wa, wb, wc).
Eigen::Vector3d closest_on_triangle(const Eigen::Vector3d& p, const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                                    const Eigen::Vector3d& c, Eigen::Vector3d* w) {
  const Eigen::Vector3d ab = b - a, ac = c - a, ap = p - a;
  const double d1 = ab.dot(ap), d2 = ac.dot(ap);
  if (d1 <= 0 && d2 <= 0) return *w = {1, 0, 0}, a;
  const Eigen::Vector3d bp = p - b;
  const double d3 = ab.dot(bp), d4 = ac.dot(bp);
  if (d3 >= 0 && d4 <= d3) return *w = {0, 1, 0}, b;
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0) {
    const double v = d1 / (d1 - d3);
    return *w = {1 - v, v, 0}, a + v * ab;
  }
  const Eigen::Vector3d cp = p - c;
  const double d5 = ab.dot(cp), d6 = ac.dot(cp);
  if (d6 >= 0 && d5 <= d6) return *w = {0, 0, 1}, c;
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0) {
    const double t = d2 / (d2 - d6);
    return *w = {1 - t, 0, t}, a + t * ac;
  }
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0) {
    const double t = (d4 - d3) / ((d4 - d3) + (d5 - d6));
    return *w = {0, 1 - t, t}, b + t * (c - b);
  }
  const double denom = 1.0 / (va + vb + vc);
  const double v = vb * denom, u = vc * denom;
  return *w = {1 - v - u, v, u}, a + ab * v + ac * u;
}

// Nearest surface points of a mesh: k-d tree on its vertices, then the exact
// point-triangle distance over the triangles incident to the k nearest.
class SurfaceQuery {
 public:
  SurfaceQuery(const gift::TriangleMesh& mesh, int candidates)
      : mesh_(mesh), V_(mesh.V), k_(std::max(1, std::min<int>(candidates, int(mesh.num_vertices())))) {
    tree_ = std::make_unique<Tree>(3, std::cref(V_), 10);
    tree_->index->buildIndex();
    faces_of_.resize(mesh.num_vertices());
    for (int f = 0; f < mesh.num_faces(); ++f)
      for (int j = 0; j < 3; ++j) faces_of_[mesh.F(f, j)].push_back(f);
  }
  struct Hit {
    int face = -1;
    Eigen::Vector3d weights = Eigen::Vector3d::Zero();  // barycentric of F(face, 0..2)
    Eigen::Vector3d point = Eigen::Vector3d::Zero();
    double distance = std::numeric_limits<double>::infinity();
  };
  Hit nearest(const Eigen::Vector3d& p) const {
    std::vector<Eigen::Index> idx(k_);
    std::vector<double> d2(k_);
    const size_t found = tree_->index->knnSearch(p.data(), k_, idx.data(), d2.data());
    Hit best;
    for (size_t i = 0; i < found; ++i) {
      for (int f : faces_of_[idx[i]]) {
        Eigen::Vector3d w;
        const Eigen::Vector3d q = closest_on_triangle(p, mesh_.V.row(mesh_.F(f, 0)).transpose(),
                                                      mesh_.V.row(mesh_.F(f, 1)).transpose(),
                                                      mesh_.V.row(mesh_.F(f, 2)).transpose(), &w);
        const double d = (q - p).norm();
        if (d < best.distance) best = {f, w, q, d};
      }
    }
    return best;
  }

 private:
  const gift::TriangleMesh& mesh_;
  Points V_;
  int k_;
  std::unique_ptr<Tree> tree_;
  std::vector<std::vector<int>> faces_of_;
};

double quantile(Eigen::VectorXd v, double q) {
  if (v.size() == 0) return 0.0;
  std::sort(v.data(), v.data() + v.size());
  return v[std::min<Eigen::Index>(v.size() - 1, Eigen::Index(q * (v.size() - 1) + 0.5))];
}

}  // namespace

Eigen::VectorXd distances_to_surface(const gift::TriangleMesh& mesh, const Eigen::MatrixX3d& points, int candidates) {
  if (mesh.num_faces() == 0) throw gift::InputError("mesh '" + mesh.name + "'", "has no faces");
  const SurfaceQuery query(mesh, candidates);
  Eigen::VectorXd d(points.rows());
  for (Eigen::Index i = 0; i < points.rows(); ++i) d[i] = query.nearest(points.row(i).transpose()).distance;
  return d;
}

Eigen::MatrixXd canonical_from_surface(const gift::GeneratedObject& reference, const Eigen::MatrixX3d& V_O,
                                       int candidates, Eigen::VectorXd* distance_m) {
  if (V_O.rows() == 0 || !V_O.allFinite())
    throw gift::InputError("mesh for '" + reference.name + "'", "is empty or has non-finite vertices");
  if (reference.canon.rows() != reference.mesh.num_vertices() || reference.mesh.num_faces() == 0)
    throw gift::InputError("object '" + reference.name + "'", "has no canonical coordinates or no faces");
  const bool rev =
      gift::category_info(reference.category).parametrisation == gift::Parametrisation::kRevolution;
  constexpr double kTwoPi = 6.28318530717958647692;
  const SurfaceQuery query(reference.mesh, candidates);
  Eigen::MatrixXd canon(V_O.rows(), reference.canon.cols());
  if (distance_m) distance_m->resize(V_O.rows());
  for (Eigen::Index i = 0; i < V_O.rows(); ++i) {
    const SurfaceQuery::Hit hit = query.nearest(V_O.row(i).transpose());
    const Eigen::Vector3i tri = reference.mesh.F.row(hit.face).transpose();
    Eigen::RowVectorXd c = Eigen::RowVectorXd::Zero(reference.canon.cols());
    for (int j = 0; j < 3; ++j) c += hit.weights[j] * reference.canon.row(tri[j]);
    if (rev) {
      // phi wraps at 2 pi: never interpolate it.
      int corner = 0;
      hit.weights.maxCoeff(&corner);
      c[1] = reference.canon(tri[corner], 1);
      if (hit.point.head<2>().norm() > 1e-6) {
        double phi = std::atan2(hit.point.y(), hit.point.x());
        if (phi < 0) phi += kTwoPi;
        c[1] = phi < kTwoPi ? phi : 0.0;
      }
    }
    canon.row(i) = c;
    if (distance_m) (*distance_m)[i] = hit.distance;
  }
  return canon;
}

ScannedObject scan_generated_object(const gift::GeneratedObject& object, const ScannedObjectOptions& options) {
  using Clock = std::chrono::steady_clock;
  const auto t0 = Clock::now();
  if (object.canon.rows() != object.mesh.num_vertices())
    throw gift::InputError("object '" + object.name + "'", "has no canonical coordinates",
                           "give a generated category object");
  const ModelPtr model = single_object_scene(object, options.position_W, options.yaw_rad, options.source_dir,
                                             "table1_scan_" + object.name);
  const Eigen::Vector3d p_placed(options.position_W.x(), options.position_W.y(), 0.0);

  ScannedObject out;
  out.object.category = object.category;
  out.object.name = object.name;
  out.object.shape = object.shape + " (scanned)";
  out.object.demonstration = object.demonstration;
  out.object.grasp_width = object.grasp_width;
  MujocoRobot robot(model, options.robot);
  const gift::Status started = robot.start();
  if (!started.ok()) {
    out.warnings.push_back("robot start: " + started.message());
    return out;
  }
  hold_free_bodies(robot);  // a static scene for the scan, as `gift perceive`
  gift::ScanOptions scan_options = options.scan;
  scan_options.views.look_at_W = p_placed + Eigen::Vector3d(0, 0, 0.04);
  const gift::SceneScan scan = gift::scan_scene(robot, scan_options);
  robot.set_pre_step(nullptr);
  out.views_used = scan.views_used;
  out.warnings = scan.warnings;

  // The true pose: the body's frame (= O, object_mjcf) from MuJoCo now.
  const int body = mj_name2id(robot.model(), mjOBJ_BODY, object.name.c_str());
  if (body < 0) {
    out.warnings.push_back("body '" + object.name + "' not in the composed model");
    return out;
  }
  mj_forward(robot.model(), robot.data());
  const mjData* d = robot.data();
  const Eigen::Vector3d p_WO(d->xpos[3 * body], d->xpos[3 * body + 1], d->xpos[3 * body + 2]);
  const Eigen::Quaterniond q_WO(d->xquat[4 * body], d->xquat[4 * body + 1], d->xquat[4 * body + 2],
                                d->xquat[4 * body + 3]);
  out.X_WO = Eigen::Translation3d(p_WO) * q_WO.normalized();
  out.moved_m = (p_WO - p_placed).norm();

  // The detection nearest to where the object stands.
  const gift::PerceivedObject* best = nullptr;
  double best_d = 0.05;  // m, horizontal distance of the detected pose origin from the true one
  for (const gift::PerceivedObject& o : scan.objects) {
    const double dist = (o.X_WO.translation() - p_WO).head<2>().norm();
    if (dist < best_d) best_d = dist, best = &o;
  }
  if (!best) {
    out.warnings.push_back("object '" + object.name + "' not detected within 50 mm of its pose (" +
                           std::to_string(scan.objects.size()) + " detections)");
    out.scan_s = std::chrono::duration<double>(Clock::now() - t0).count();
    return out;
  }
  for (const std::string& w : best->warnings) out.warnings.push_back(w);
  // Each once: drop repeats and texts another warning already carries ("object_0: " + w).
  std::vector<std::string> unique;
  for (size_t i = 0; i < out.warnings.size(); ++i) {
    bool carried = false;
    for (size_t j = 0; j < out.warnings.size() && !carried; ++j) {
      const std::string& a = out.warnings[i];
      const std::string& b = out.warnings[j];
      carried = j != i && (b.size() > a.size() ? b.find(a) != std::string::npos : (b == a && j < i));
    }
    if (!carried) unique.push_back(out.warnings[i]);
  }
  out.warnings = std::move(unique);
  out.object.mesh = best->mesh_W;
  out.object.mesh.name = object.name + "_scanned";
  // Ground truth from the true surface, in O.
  const Eigen::Isometry3d X_OW = out.X_WO.inverse();
  Eigen::MatrixX3d V_O = (out.object.mesh.V * X_OW.linear().transpose()).rowwise() + X_OW.translation().transpose();
  Eigen::VectorXd recon_to_true;
  out.object.canon = canonical_from_surface(object, V_O, options.surface_candidates, &recon_to_true);
  gift::TriangleMesh mesh_O = out.object.mesh;
  mesh_O.V = V_O;
  const Eigen::VectorXd true_to_recon = distances_to_surface(mesh_O, object.mesh.V, options.surface_candidates);
  out.recon_to_true_mean_m = recon_to_true.mean();
  out.recon_to_true_p95_m = quantile(recon_to_true, 0.95);
  out.true_to_recon_mean_m = true_to_recon.mean();
  out.true_to_recon_p95_m = quantile(true_to_recon, 0.95);
  out.true_to_recon_max_m = true_to_recon.maxCoeff();
  out.ok = true;
  out.scan_s = std::chrono::duration<double>(Clock::now() - t0).count();
  return out;
}

}  // namespace sim
