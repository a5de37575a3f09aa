#include "gift/objects/ground_truth.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <memory>

#include <nanoflann.hpp>

#include "gift/core/error.h"

namespace gift {
namespace {

using Points = Eigen::Matrix<double, Eigen::Dynamic, 3>;
using Tree = nanoflann::KDTreeEigenMatrixAdaptor<Points, 3, nanoflann::metric_L2_Simple>;

void check_pair(const GeneratedObject& src, const GeneratedObject& dst) {
  if (src.category != dst.category)
    throw InputError("objects '" + src.name + "' and '" + dst.name + "'",
                     "belong to different categories (" + category_info(src.category).name + ", " +
                         category_info(dst.category).name + ")",
                     "ground truth exists only within a category");
  for (const GeneratedObject* o : {&src, &dst})
    if (o->canon.rows() != o->mesh.num_vertices())
      throw InputError("object '" + o->name + "'", "has no canonical coordinates for every vertex",
                       "generate it with `gift objects generate` or read its .canon.txt");
}

void check_symmetry(const Eigen::Matrix3d& s) {
  if (!s.allFinite() || !(s.transpose() * s).isApprox(Eigen::Matrix3d::Identity(), 1e-9))
    throw InputError("symmetry", "is not an orthogonal 3x3 matrix", "use category_symmetries()");
}

// Nearest src vertex for each row of queries.
struct CanonicalIndex {
  Points points;
  std::unique_ptr<Tree> tree;
  explicit CanonicalIndex(const GeneratedObject& src) : points(canonical_embedding(src)) {
    tree = std::make_unique<Tree>(3, std::cref(points), 10);
    tree->index->buildIndex();
  }
  Eigen::VectorXi nearest(const Points& queries) const {
    Eigen::VectorXi out(queries.rows());
    for (Eigen::Index i = 0; i < queries.rows(); ++i) {
      const Eigen::Vector3d q = queries.row(i).transpose();
      Eigen::Index idx = 0;
      double d2 = 0.0;
      tree->query(q.data(), 1, &idx, &d2);
      out[i] = int(idx);
    }
    return out;
  }
};

}  // namespace

Eigen::VectorXi ground_truth_map(const GeneratedObject& src, const GeneratedObject& dst,
                                 const Eigen::Matrix3d& symmetry) {
  check_pair(src, dst);
  check_symmetry(symmetry);
  const CanonicalIndex index(src);
  const Points q = canonical_embedding(dst) * symmetry.transpose();  // rows S * e
  return index.nearest(q);
}

Eigen::VectorXd carry_function(const GeneratedObject& src, const GeneratedObject& dst,
                               const Eigen::VectorXd& f, const Eigen::Matrix3d& symmetry) {
  if (f.size() != src.mesh.num_vertices())
    throw InputError("function on '" + src.name + "'",
                     "has " + std::to_string(f.size()) + " values for " +
                         std::to_string(src.mesh.num_vertices()) + " vertices",
                     "give one value per source vertex");
  const Eigen::VectorXi map = ground_truth_map(src, dst, symmetry);
  Eigen::VectorXd g(map.size());
  for (Eigen::Index i = 0; i < map.size(); ++i) g[i] = f[map[i]];
  return g;
}

Eigen::VectorXd carry_function_up_to_symmetry(const GeneratedObject& src, const GeneratedObject& dst,
                                              const Eigen::VectorXd& f, int rotation_samples) {
  Eigen::VectorXd g = carry_function(src, dst, f);  // checks the pair and f
  const CanonicalIndex index(src);                  // one tree for every symmetry
  const Points e = canonical_embedding(dst);
  for (const Eigen::Matrix3d& S : category_symmetries(src.category, rotation_samples)) {
    const Eigen::VectorXi map = index.nearest(e * S.transpose());
    for (Eigen::Index i = 0; i < map.size(); ++i) g[i] = std::max(g[i], f[map[i]]);
  }
  return g;
}

GeneratedObject with_canonical_from(const GeneratedObject& reference, const TriangleMesh& mesh_O) {
  if (mesh_O.num_vertices() == 0 || !mesh_O.V.allFinite())
    throw InputError("mesh '" + mesh_O.name + "'", "is empty or has non-finite vertices");
  if (reference.canon.rows() != reference.mesh.num_vertices())
    throw InputError("object '" + reference.name + "'", "has no canonical coordinates");
  const Points positions = reference.mesh.V;
  Tree tree(3, std::cref(positions), 10);
  tree.index->buildIndex();
  GeneratedObject out;
  out.category = reference.category;
  out.name = reference.name + "_from_" + mesh_O.name;
  out.shape = reference.shape;
  out.demonstration = reference.demonstration;
  out.grasp_width = reference.grasp_width;
  out.mesh = mesh_O;
  out.canon.resize(mesh_O.num_vertices(), reference.canon.cols());
  const bool rev = category_info(reference.category).parametrisation == Parametrisation::kRevolution;
  constexpr double kTwoPi = 6.28318530717958647692;
  for (int i = 0; i < mesh_O.num_vertices(); ++i) {
    const Eigen::Vector3d q = mesh_O.V.row(i).transpose();
    Eigen::Index idx = 0;
    double d2 = 0.0;
    tree.query(q.data(), 1, &idx, &d2);
    out.canon.row(i) = reference.canon.row(idx);
    if (rev && q.head<2>().norm() > 1e-6) {
      double phi = std::atan2(q.y(), q.x());
      if (phi < 0) phi += kTwoPi;
      out.canon(i, 1) = phi < kTwoPi ? phi : 0.0;
    }
  }
  return out;
}

std::vector<Eigen::Matrix3d> category_symmetries(ObjectCategory category, int rotation_samples) {
  std::vector<Eigen::Matrix3d> out;
  const CategoryInfo& info = category_info(category);
  if (info.parametrisation == Parametrisation::kRevolution) {
    if (rotation_samples < 1) throw InputError("rotation_samples", "must be at least 1");
    constexpr double kPi = 3.14159265358979323846;
    const Eigen::Matrix3d mirror = Eigen::Vector3d(1, -1, 1).asDiagonal();
    for (int m = 0; m < 2; ++m)
      for (int k = 0; k < rotation_samples; ++k) {
        const double a = 2 * kPi * k / rotation_samples;
        Eigen::Matrix3d r;
        r << std::cos(a), -std::sin(a), 0, std::sin(a), std::cos(a), 0, 0, 0, 1;
        out.push_back(m == 0 ? r : Eigen::Matrix3d(r * mirror));
      }
    return out;
  }
  const bool flip_w = category == ObjectCategory::kBlocks;
  for (int w : {1, -1}) {
    if (w < 0 && !flip_w) break;
    for (int v : {1, -1})
      for (int u : {1, -1}) out.push_back(Eigen::Vector3d(u, v, w).asDiagonal());
  }
  return out;
}

double mean_absolute_error(const Eigen::VectorXd& a, const Eigen::VectorXd& b) {
  if (a.size() != b.size() || a.size() == 0)
    throw InputError("functions", "differ in length or are empty", "compare functions on one mesh");
  return (a - b).cwiseAbs().mean();
}

double symmetric_mean_absolute_error(const GeneratedObject& src, const GeneratedObject& dst,
                                     const Eigen::VectorXd& f, const Eigen::VectorXd& g,
                                     int* best_symmetry, int rotation_samples) {
  check_pair(src, dst);
  if (f.size() != src.mesh.num_vertices() || g.size() != dst.mesh.num_vertices())
    throw InputError("functions on '" + src.name + "' and '" + dst.name + "'",
                     "do not have one value per vertex");
  const CanonicalIndex index(src);
  const Points e = canonical_embedding(dst);
  double best = std::numeric_limits<double>::infinity();
  const std::vector<Eigen::Matrix3d> syms = category_symmetries(src.category, rotation_samples);
  for (std::size_t k = 0; k < syms.size(); ++k) {
    const Eigen::VectorXi map = index.nearest(e * syms[k].transpose());
    double sum = 0.0;
    for (Eigen::Index i = 0; i < map.size(); ++i) sum += std::abs(g[i] - f[map[i]]);
    const double mae = sum / double(map.size());
    if (mae < best) {
      best = mae;
      if (best_symmetry) *best_symmetry = int(k);
    }
  }
  return best;
}

}  // namespace gift
