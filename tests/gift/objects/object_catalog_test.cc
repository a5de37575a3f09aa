#include "gift/objects/object_catalog.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <set>

#include <gtest/gtest.h>

#include "gift/mesh/mesh_geometry.h"
#include "gift/mesh/mesh_topology.h"
#include "gift/mesh/mesh_validation.h"

namespace gift {
namespace {

const std::vector<GeneratedObject>& objects() {
  static const std::vector<GeneratedObject> all = generate_all_objects();
  return all;
}

std::map<ObjectCategory, std::vector<const GeneratedObject*>> by_category() {
  std::map<ObjectCategory, std::vector<const GeneratedObject*>> m;
  for (const GeneratedObject& o : objects()) m[o.category].push_back(&o);
  return m;
}

TEST(ObjectCatalog, SameSeedGivesIdenticalObjects) {
  {
    const auto& a = objects();
    const auto b = generate_all_objects();
    ASSERT_EQ(a.size(), b.size());
    for (std::size_t i = 0; i < a.size(); ++i) {
      EXPECT_EQ(a[i].name, b[i].name);
      EXPECT_TRUE(a[i].mesh.V == b[i].mesh.V) << a[i].name;
      EXPECT_TRUE(a[i].mesh.F == b[i].mesh.F) << a[i].name;
      EXPECT_TRUE(a[i].canon == b[i].canon) << a[i].name;
    }
  }
}

TEST(ObjectCatalog, OtherSeedChangesTriangulationNotShape) {
  GenerateOptions other;
  other.seed = 7;
  const auto a = generate_category(ObjectCategory::kBottles);
  const auto b = generate_category(ObjectCategory::kBottles, other);
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_FALSE(a[i].mesh.V.rows() == b[i].mesh.V.rows() && a[i].mesh.V == b[i].mesh.V);
    const Eigen::Vector3d ea = bounding_box(a[i].mesh).extent(), eb = bounding_box(b[i].mesh).extent();
    EXPECT_NEAR(ea.z(), eb.z(), 1e-9) << a[i].name;          // same profile height
    EXPECT_NEAR(ea.x(), eb.x(), 0.03 * ea.x()) << a[i].name;  // same width up to ring sampling
    EXPECT_NEAR(signed_volume(a[i].mesh), signed_volume(b[i].mesh), 0.03 * signed_volume(a[i].mesh));
  }
}

TEST(ObjectCatalog, EverySkillCategoryHasDemoAndSixDifferentTests) {
  const auto m = by_category();
  for (const CategoryInfo& c : all_categories()) {
    const auto& list = m.at(c.id);
    if (c.skill.empty()) {
      EXPECT_GE(list.size(), 6u) << c.name;
      for (const auto* o : list) EXPECT_FALSE(o->demonstration);
      continue;
    }
    ASSERT_GE(list.size(), 7u) << c.name;
    EXPECT_TRUE(list[0]->demonstration);
    EXPECT_EQ(list[0]->name, c.name + "_demo");
    for (std::size_t i = 1; i < list.size(); ++i) EXPECT_FALSE(list[i]->demonstration);
    std::set<std::string> shapes;
    for (const auto* o : list) shapes.insert(o->shape);
    EXPECT_EQ(shapes.size(), list.size()) << c.name;
  }
}

TEST(ObjectCatalog, MeshesAreWatertightManifoldSingleComponentGenusZero) {
  for (const GeneratedObject& o : objects()) {
    const MeshReport r = validate_mesh(o.mesh);
    EXPECT_TRUE(r.is_valid_for_spectral()) << o.name << "\n" << format_report(r);
    EXPECT_TRUE(r.is_closed()) << o.name;
    EXPECT_TRUE(r.is_manifold()) << o.name;
    EXPECT_EQ(r.inconsistent_orientation_edges, 0) << o.name;
    EXPECT_EQ(r.components, 1) << o.name;
    EXPECT_EQ(r.euler_characteristic, 2) << o.name;
    EXPECT_EQ(r.duplicate_vertices, 0) << o.name;
    EXPECT_GT(signed_volume(o.mesh), 0.0) << o.name;
    // No needle triangles: smallest angle above 5 degrees on 99 % of faces.
    int bad = 0;
    for (int f = 0; f < o.mesh.num_faces(); ++f) {
      double min_angle = M_PI;
      for (int k = 0; k < 3; ++k) {
        const Eigen::Vector3d a = o.mesh.V.row(o.mesh.F(f, k)), b = o.mesh.V.row(o.mesh.F(f, (k + 1) % 3)),
                              c = o.mesh.V.row(o.mesh.F(f, (k + 2) % 3));
        min_angle = std::min(min_angle, std::acos(std::clamp((b - a).normalized().dot((c - a).normalized()), -1.0, 1.0)));
      }
      if (min_angle < 5 * M_PI / 180) ++bad;
    }
    EXPECT_LT(bad, 0.01 * o.mesh.num_faces()) << o.name;
  }
}

TEST(ObjectCatalog, VertexCountsInBudget) {
  for (const GeneratedObject& o : objects()) {
    EXPECT_GE(o.mesh.num_vertices(), 1500) << o.name;
    EXPECT_LE(o.mesh.num_vertices(), 4000) << o.name;
  }
}

TEST(ObjectCatalog, InstancesDoNotShareConnectivity) {
  for (const auto& [cat, list] : by_category()) {
    std::set<int> counts;
    for (std::size_t i = 0; i < list.size(); ++i) {
      counts.insert(list[i]->mesh.num_vertices());
      for (std::size_t j = i + 1; j < list.size(); ++j) {
        const bool same = list[i]->mesh.F.rows() == list[j]->mesh.F.rows() &&
                          list[i]->mesh.F == list[j]->mesh.F;
        EXPECT_FALSE(same) << list[i]->name << " " << list[j]->name;
      }
    }
    EXPECT_GE(counts.size(), list.size() - 1) << category_info(cat).name;
  }
}

TEST(ObjectCatalog, ObjectFrameAtBottomCentreAndFlatBottom) {
  for (const GeneratedObject& o : objects()) {
    EXPECT_NEAR(o.mesh.V.col(2).minCoeff(), 0.0, 1e-12) << o.name;
    // Vertices on the table plane: their centroid is on the z axis and they
    // span a support polygon (at least a 10 mm disc) -> stands stably.
    std::vector<int> bottom;
    for (int i = 0; i < o.mesh.num_vertices(); ++i)
      if (o.mesh.V(i, 2) < 1e-9) bottom.push_back(i);
    ASSERT_GE(bottom.size(), 6u) << o.name;
    Eigen::Vector2d c = Eigen::Vector2d::Zero();
    double reach = 0.0;
    for (int i : bottom) c += o.mesh.V.row(i).head<2>().transpose() / double(bottom.size());
    for (int i : bottom) reach = std::max(reach, o.mesh.V.row(i).head<2>().norm());
    EXPECT_LT(c.norm(), 1e-3) << o.name;
    EXPECT_GT(reach, 0.0035) << o.name;
    // Centre of mass (uniform solid) above the support: tipping needs a tilt.
    const Eigen::Vector3d ext = bounding_box(o.mesh).extent();
    EXPECT_LT(ext.z() / (2 * reach), 25.0) << o.name;
  }
}

TEST(ObjectCatalog, SizesDifferByAtLeastOneAndAHalf) {
  for (const auto& [cat, list] : by_category()) {
    double lo = 1e9, hi = 0.0, vlo = 1e9, vhi = 0.0;
    for (const auto* o : list) {
      const double longest = bounding_box(o->mesh).extent().maxCoeff();
      lo = std::min(lo, longest);
      hi = std::max(hi, longest);
      vlo = std::min(vlo, signed_volume(o->mesh));
      vhi = std::max(vhi, signed_volume(o->mesh));
    }
    EXPECT_GE(hi / lo, 1.5) << category_info(cat).name;
    EXPECT_GE(vhi / vlo, 2.0) << category_info(cat).name;
  }
}

TEST(ObjectCatalog, GraspableByPg70AndPlausibleSizes) {
  for (const GeneratedObject& o : objects()) {
    const Eigen::Vector3d e = bounding_box(o.mesh).extent();
    EXPECT_LT(e.maxCoeff(), 0.35) << o.name;
    EXPECT_GT(e.minCoeff(), 0.005) << o.name;
    const bool grasped = o.category == ObjectCategory::kBlocks ||
                         o.category == ObjectCategory::kMarkers ||
                         o.category == ObjectCategory::kBottles;
    if (!grasped) continue;
    ASSERT_FALSE(std::isnan(o.grasp_width)) << o.name;
    EXPECT_LT(o.grasp_width, 0.068) << o.name;
    EXPECT_GT(o.grasp_width, 0.005) << o.name;
  }
  // Blocks are grasped across y: the y extent is their grasp width.
  for (const GeneratedObject& o : objects()) {
    if (o.category == ObjectCategory::kBlocks) {
      EXPECT_NEAR(o.grasp_width, bounding_box(o.mesh).extent().y(), 1e-12);
    }
  }
}

TEST(ObjectCatalog, CanonicalCoordinatesInDomain) {
  for (const GeneratedObject& o : objects()) {
    EXPECT_NO_THROW(check_generated_object(o)) << o.name;
    if (category_info(o.category).parametrisation == Parametrisation::kRevolution) {
      // s = 0 only at the bottom centre, s = 1 at the top pole.
      int poles = 0;
      for (int i = 0; i < o.mesh.num_vertices(); ++i)
        if (o.canon(i, 0) == 0.0 || o.canon(i, 0) == 1.0) ++poles;
      EXPECT_EQ(poles, 2) << o.name;
    }
  }
}

TEST(ObjectCatalog, BrokenObjectFailsValidationLoudly) {
  GeneratedObject o = generate_category(ObjectCategory::kCans)[0];
  o.mesh.F.conservativeResize(o.mesh.F.rows() - 1, 3);  // a hole
  EXPECT_THROW(check_generated_object(o), std::logic_error);
  GeneratedObject p = generate_category(ObjectCategory::kBlocks)[0];
  p.canon(0, 0) = 0.3;
  p.canon(0, 1) = 0.2;
  p.canon(0, 2) = 0.1;  // off the cube surface
  EXPECT_THROW(check_generated_object(p), std::logic_error);
}

}  // namespace
}  // namespace gift
