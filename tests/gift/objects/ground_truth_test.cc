#include "gift/objects/ground_truth.h"

#include <cmath>

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include "gift/core/error.h"
#include "gift/mesh/mesh_geometry.h"
#include "gift/mesh/mesh_topology.h"
#include "gift/objects/demo_regions.h"
#include "gift/objects/object_catalog.h"

namespace gift {
namespace {

const std::vector<GeneratedObject>& category(ObjectCategory c) {
  static std::map<ObjectCategory, std::vector<GeneratedObject>> cache;
  auto it = cache.find(c);
  if (it == cache.end()) it = cache.emplace(c, generate_category(c)).first;
  return it->second;
}

const std::vector<ObjectCategory> kAll = {ObjectCategory::kBlocks, ObjectCategory::kMarkers,
                                          ObjectCategory::kBottles, ObjectCategory::kButtonBoxes,
                                          ObjectCategory::kCups, ObjectCategory::kCans,
                                          ObjectCategory::kBoxes};

TEST(GroundTruth, SelfMapIsIdentity) {
  for (ObjectCategory c : kAll)
    for (const GeneratedObject& o : category(c)) {
      const Eigen::VectorXi map = ground_truth_map(o, o);
      int wrong = 0;
      for (int i = 0; i < map.size(); ++i) wrong += map[i] != i;
      // Only the pole vertices of a revolution (phi arbitrary) may tie.
      EXPECT_EQ(wrong, 0) << o.name;
    }
}

TEST(GroundTruth, RoundTripStaysWithinAFewMillimetres) {
  for (ObjectCategory c : kAll) {
    const auto& list = category(c);
    const GeneratedObject& a = list[0];
    for (std::size_t k = 1; k < list.size(); ++k) {
      const GeneratedObject& b = list[k];
      const Eigen::VectorXi ab = ground_truth_map(a, b);  // b vertex -> a vertex
      const Eigen::VectorXi ba = ground_truth_map(b, a);  // a vertex -> b vertex
      // a -> b -> a lands near the start, measured on a (m).
      double sum = 0.0;
      for (int i = 0; i < a.mesh.num_vertices(); ++i)
        sum += (a.mesh.V.row(ab[ba[i]]) - a.mesh.V.row(i)).norm();
      const double mean = sum / a.mesh.num_vertices();
      EXPECT_LT(mean, 0.006) << a.name << " <-> " << b.name;
    }
  }
}

// Corresponding landmarks land on the same anatomical place on every
// instance: bottom centre, top centre, the middle of named parts.
TEST(GroundTruth, LandmarksCorrespondAcrossInstances) {
  for (ObjectCategory c : {ObjectCategory::kMarkers, ObjectCategory::kBottles, ObjectCategory::kCans}) {
    for (const GeneratedObject& o : category(c)) {
      const int bottom = vertex_at_canonical(o, Eigen::Vector2d(0.0, 0.0));
      const int top = vertex_at_canonical(o, Eigen::Vector2d(1.0, 0.0));
      EXPECT_LT(o.mesh.V.row(bottom).head<2>().norm(), 1e-9) << o.name;
      EXPECT_LT(o.mesh.V.row(top).head<2>().norm(), 1e-9) << o.name;
      EXPECT_NEAR(o.mesh.V(top, 2), o.mesh.V.col(2).maxCoeff(), 0.003) << o.name;
    }
  }
  // Bottles: the body-middle landmark is below the neck-middle landmark and
  // the neck is narrower than the body, on every instance.
  for (const GeneratedObject& o : category(ObjectCategory::kBottles)) {
    const int body = vertex_at_canonical(o, Eigen::Vector2d(0.325, 1.0));
    const int neck = vertex_at_canonical(o, Eigen::Vector2d(0.81, 1.0));
    EXPECT_LT(o.mesh.V(body, 2), o.mesh.V(neck, 2)) << o.name;
    EXPECT_GT(o.mesh.V.row(body).head<2>().norm(), 1.4 * o.mesh.V.row(neck).head<2>().norm()) << o.name;
  }
  // Boxes: canonical face centres are the physical face centres.
  for (ObjectCategory c : {ObjectCategory::kBlocks, ObjectCategory::kButtonBoxes, ObjectCategory::kBoxes})
    for (const GeneratedObject& o : category(c)) {
      const int bottom = vertex_at_canonical(o, Eigen::Vector3d(0, 0, -1));
      const int top = vertex_at_canonical(o, Eigen::Vector3d(0, 0, 1));
      const int side = vertex_at_canonical(o, Eigen::Vector3d(1, 0, 0));
      const double grid = 0.01;  // the nearest vertex is within a cell
      EXPECT_LT(o.mesh.V.row(bottom).norm(), grid) << o.name;
      EXPECT_LT(o.mesh.V.row(top).head<2>().norm(), grid) << o.name;
      EXPECT_NEAR(o.mesh.V(top, 2), o.mesh.V.col(2).maxCoeff(), 0.002) << o.name;
      // The +x face centre (tapered blocks lean in: within 10 % of the extent).
      EXPECT_GT(o.mesh.V(side, 0), 0.9 * o.mesh.V.col(0).maxCoeff()) << o.name;
      EXPECT_LT(std::abs(o.mesh.V(side, 1)), grid) << o.name;
      EXPECT_NEAR(o.mesh.V(side, 2), 0.5 * (o.mesh.V(top, 2) + o.mesh.V(bottom, 2)), 0.2 * o.mesh.V(top, 2)) << o.name;
    }
}

TEST(GroundTruth, CarriedIndicatorKeepsItsAreaFraction) {
  for (ObjectCategory c : kAll) {
    const auto& list = category(c);
    const GeneratedObject& demo = list[0];
    // Indicator of a canonical half-space: s < 0.5 (revolution) or u > 0.
    Eigen::VectorXd f(demo.mesh.num_vertices());
    const bool rev = category_info(c).parametrisation == Parametrisation::kRevolution;
    for (int i = 0; i < f.size(); ++i) f[i] = rev ? (demo.canon(i, 1) < M_PI ? 1.0 : 0.0) : (demo.canon(i, 0) > 0 ? 1.0 : 0.0);
    const Eigen::VectorXd a_demo = lumped_vertex_areas(demo.mesh);
    const double frac_demo = a_demo.dot(f) / a_demo.sum();
    EXPECT_NEAR(frac_demo, 0.5, 0.02) << demo.name;
    for (std::size_t k = 1; k < list.size(); ++k) {
      const Eigen::VectorXd g = carry_function(demo, list[k], f);
      const Eigen::VectorXd a = lumped_vertex_areas(list[k].mesh);
      EXPECT_NEAR(a.dot(g) / a.sum(), frac_demo, 0.03) << list[k].name;
    }
  }
}

TEST(GroundTruth, CarriedDemoRegionsKeepTheirPlace) {
  for (ObjectCategory c : {ObjectCategory::kBlocks, ObjectCategory::kMarkers,
                           ObjectCategory::kBottles, ObjectCategory::kButtonBoxes}) {
    const auto& list = category(c);
    const std::vector<DemoFunction> demo_f = demo_functions(list[0]);
    for (std::size_t k = 1; k < list.size(); ++k) {
      const std::vector<DemoFunction> own = demo_functions(list[k]);
      ASSERT_EQ(own.size(), demo_f.size());
      for (std::size_t j = 0; j < own.size(); ++j) {
        const Eigen::VectorXd g = carry_function(list[0], list[k], demo_f[j].values);
        EXPECT_GE(g.minCoeff(), 0.0);
        EXPECT_LE(g.maxCoeff(), 1.0);
        EXPECT_GT(g.maxCoeff(), 0.5) << list[k].name << " " << own[j].name;
        // The carried region overlaps the instance's own region: the
        // weighted centroids are close compared to the object size.
        const auto centroid = [&](const Eigen::VectorXd& w) {
          return Eigen::Vector3d((list[k].mesh.V.transpose() * w) / w.sum());
        };
        const double size = bounding_box(list[k].mesh).diagonal();
        EXPECT_LT((centroid(g) - centroid(own[j].values)).norm(), 0.1 * size)
            << list[k].name << " " << own[j].name;
      }
    }
  }
}

TEST(GroundTruth, CarryConstantAndSymmetryIdentity) {
  const auto& list = category(ObjectCategory::kBottles);
  const Eigen::VectorXd one = Eigen::VectorXd::Ones(list[0].mesh.num_vertices());
  EXPECT_TRUE(carry_function(list[0], list[3], one).isOnes());
  const auto syms = category_symmetries(ObjectCategory::kBottles, 12);
  ASSERT_EQ(syms.size(), 24u);
  EXPECT_TRUE(syms[0].isIdentity());
  // Symmetries map the canonical surface onto itself.
  for (ObjectCategory c : kAll) {
    const GeneratedObject& o = category(c)[0];
    const Eigen::MatrixX3d e = canonical_embedding(o);
    for (const Eigen::Matrix3d& s : category_symmetries(c, 8)) {
      EXPECT_TRUE((s.transpose() * s).isIdentity(1e-12));
      const Eigen::VectorXi m = ground_truth_map(o, o, s);
      double worst = 0.0;
      for (int i = 0; i < m.size(); ++i)
        worst = std::max(worst, (e.row(m[i]) - e.row(i) * s.transpose()).norm());
      EXPECT_LT(worst, 0.15) << o.name;
    }
  }
  EXPECT_EQ(category_symmetries(ObjectCategory::kBlocks).size(), 8u);
  EXPECT_EQ(category_symmetries(ObjectCategory::kButtonBoxes).size(), 4u);
}

// Of one category's objects: the primary RIF of the first (the demo) carried
// to the k-th, plain and up to the category's symmetries.
struct CarriedRif {
  Eigen::VectorXd plain, symmetric;
};
CarriedRif carried_rif(ObjectCategory c, std::size_t k) {
  const auto& list = category(c);
  for (const DemoFunction& f : demo_functions(list[0]))
    if (f.kind == FunctionKind::kRif && f.primary)
      return {carry_function(list[0], list[k], f.values), carry_function_up_to_symmetry(list[0], list[k], f.values)};
  ADD_FAILURE() << "no primary RIF";
  return {};
}

TEST(GroundTruth, UpToSymmetryABottlesPadsBecomeTheBandAtTheirHeight) {
  const auto& list = category(ObjectCategory::kBottles);
  for (std::size_t k = 1; k < list.size(); ++k) {
    const GeneratedObject& o = list[k];
    const CarriedRif r = carried_rif(ObjectCategory::kBottles, k);
    // Contains the plain region, values stay in [0, 1].
    EXPECT_TRUE((r.symmetric.array() >= r.plain.array()).all()) << o.name;
    EXPECT_LE(r.symmetric.maxCoeff(), 1.0);
    // Invariant under turns about the axis (z_O): the vertex nearest a turned
    // region vertex is in the region too; the plain pads are not.
    int inside = 0, kept_sym = 0, kept_plain = 0;
    for (int i = 0; i < o.mesh.num_vertices(); ++i) {
      if (r.plain[i] < 0.5) continue;
      ++inside;
      const Eigen::Vector3d p = Eigen::AngleAxisd(1.0, Eigen::Vector3d::UnitZ()) * o.mesh.V.row(i).transpose();
      Eigen::Index j = 0;
      (o.mesh.V.rowwise() - p.transpose()).rowwise().squaredNorm().minCoeff(&j);
      kept_sym += r.symmetric[j] >= 0.2;
      kept_plain += r.plain[j] >= 0.2;
    }
    ASSERT_GT(inside, 3) << o.name;
    EXPECT_GE(kept_sym, inside * 9 / 10) << o.name;
    EXPECT_LT(kept_plain, inside / 10) << o.name;
    // Still the part: the band spans the plain pads' heights (within the
    // vertex spacing), nothing of the neck or the bottom is in it.
    double zmin = 1e9, zmax = -1e9, bmin = 1e9, bmax = -1e9;
    for (int i = 0; i < o.mesh.num_vertices(); ++i) {
      const double z = o.mesh.V(i, 2);
      if (r.plain[i] >= 0.2) zmin = std::min(zmin, z), zmax = std::max(zmax, z);
      if (r.symmetric[i] >= 0.2) bmin = std::min(bmin, z), bmax = std::max(bmax, z);
    }
    EXPECT_NEAR(bmin, zmin, 0.005) << o.name;
    EXPECT_NEAR(bmax, zmax, 0.005) << o.name;
  }
}

TEST(GroundTruth, UpToSymmetryBlockAndButtonRegionsStayWhereTheyAre) {
  // The block's pads on both long sides and the button's top are their own
  // symmetric copies: the symmetric region is the plain one up to the
  // vertex discretisation (the pad centre is the vertex nearest the
  // canonical point, a few mm off it, and its mirror copy lies that far on
  // the other side).
  for (ObjectCategory c : {ObjectCategory::kBlocks, ObjectCategory::kButtonBoxes})
    for (std::size_t k = 1; k < category(c).size(); ++k) {
      const CarriedRif r = carried_rif(c, k);
      EXPECT_TRUE((r.symmetric.array() >= r.plain.array()).all());
      const double n_plain = (r.plain.array() >= 0.2).count(), n_sym = (r.symmetric.array() >= 0.2).count();
      EXPECT_GT(n_plain, 3) << category(c)[k].name;
      EXPECT_LT(n_sym, 1.4 * n_plain) << category(c)[k].name;
    }
}

TEST(GroundTruth, SymmetricErrorFindsAFlip) {
  // A block RIF flipped by u -> -u, v -> -v (180 deg about z) has zero
  // symmetry-aware error, and the plain error of a one-pad function is large.
  const auto& list = category(ObjectCategory::kBlocks);
  const GeneratedObject& demo = list[0];
  const GeneratedObject& test = list[2];
  Eigen::VectorXd f(demo.mesh.num_vertices());
  for (int i = 0; i < f.size(); ++i) f[i] = demo.canon(i, 1) > 0.5 ? 1.0 : 0.0;  // one side
  const Eigen::Matrix3d flip = Eigen::Vector3d(-1, -1, 1).asDiagonal();
  const Eigen::VectorXd g = carry_function(demo, test, f, flip);
  const Eigen::VectorXd truth = carry_function(demo, test, f);
  EXPECT_GT(mean_absolute_error(g, truth), 0.05);
  int best = -1;
  EXPECT_LT(symmetric_mean_absolute_error(demo, test, f, g, &best), 1e-12);
  // f ignores u, so 180 deg about z and the mirror v -> -v both undo the flip.
  EXPECT_EQ(category_symmetries(ObjectCategory::kBlocks)[std::size_t(best)](1, 1), -1.0);
}

TEST(GroundTruth, CanonicalFromAReferenceMatchesTheGenerator) {
  // The same shapes triangulated with another seed: canon taken from the
  // seed-1 reference by nearest vertex agrees with the generator's own.
  GenerateOptions other;
  other.seed = 11;
  for (ObjectCategory c : kAll) {
    const auto& ref = category(c);
    const auto remeshed = generate_category(c, other);
    for (std::size_t k = 0; k < ref.size(); ++k) {
      const GeneratedObject self = with_canonical_from(ref[k], ref[k].mesh);
      EXPECT_LT((canonical_embedding(self) - canonical_embedding(ref[k])).cwiseAbs().maxCoeff(), 1e-9);
      const GeneratedObject g = with_canonical_from(ref[k], remeshed[k].mesh);
      const Eigen::MatrixX3d d = canonical_embedding(g) - canonical_embedding(remeshed[k]);
      const Eigen::VectorXd err = d.rowwise().norm();
      // Mean error below half the mean canonical edge length (nearest vertex).
      const Eigen::MatrixX2i edges = edge_list(ref[k].mesh);
      const Eigen::MatrixX3d e = canonical_embedding(ref[k]);
      double edge = 0.0;
      for (int i = 0; i < edges.rows(); ++i) edge += (e.row(edges(i, 0)) - e.row(edges(i, 1))).norm();
      edge /= double(edges.rows());
      EXPECT_LT(err.mean(), 0.5 * edge) << ref[k].name;
    }
  }
  EXPECT_THROW(with_canonical_from(category(ObjectCategory::kCans)[0], TriangleMesh{}), InputError);
}

TEST(GroundTruth, GroundTruthFunctionsOfTheDemoAreItsFunctions) {
  for (ObjectCategory c : {ObjectCategory::kBlocks, ObjectCategory::kMarkers,
                           ObjectCategory::kBottles, ObjectCategory::kButtonBoxes}) {
    const GeneratedObject& demo = category(c)[0];
    const auto own = demo_functions(demo);
    const auto gt = ground_truth_functions(demo, demo);
    ASSERT_EQ(own.size(), gt.size());
    for (std::size_t j = 0; j < own.size(); ++j) {
      EXPECT_EQ(own[j].name, gt[j].name);
      EXPECT_TRUE(own[j].values == gt[j].values) << demo.name << " " << own[j].name;
    }
    const auto test_gt = ground_truth_functions(demo, category(c)[1]);
    EXPECT_EQ(test_gt[0].values.size(), category(c)[1].mesh.num_vertices());
  }
}

TEST(GroundTruth, RejectsMismatchedInput) {
  const GeneratedObject& a = category(ObjectCategory::kBlocks)[0];
  const GeneratedObject& b = category(ObjectCategory::kBottles)[0];
  EXPECT_THROW(ground_truth_map(a, b), InputError);
  EXPECT_THROW(carry_function(a, a, Eigen::VectorXd::Zero(3)), InputError);
  EXPECT_THROW(ground_truth_map(a, a, 2.0 * Eigen::Matrix3d::Identity()), InputError);
}

}  // namespace
}  // namespace gift
