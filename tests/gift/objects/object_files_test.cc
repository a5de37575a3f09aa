#include "gift/objects/object_files.h"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include "gift/core/error.h"
#include "gift/mesh/mesh_geometry.h"
#include "gift/mesh/mesh_io.h"
#include "gift/objects/demo_regions.h"
#include "gift/objects/ground_truth.h"
#include "gift/objects/object_catalog.h"
#include "sim/world/mjcf_model.h"

namespace gift {
namespace {
namespace fs = std::filesystem;

struct Written {
  std::string dir;
  std::vector<GeneratedObject> objects;
  std::vector<ObjectFiles> files;
};

const Written& written() {
  static const Written w = [] {
    Written x;
    x.dir = ::testing::TempDir() + "/gift_objects_" + std::to_string(::getpid());
    fs::remove_all(x.dir);
    x.objects = generate_all_objects();
    x.files = write_generated_objects(x.objects, x.dir);
    return x;
  }();
  return w;
}

TEST(ObjectFiles, ReadBackGivesTheSameObject) {
  const Written& w = written();
  for (const GeneratedObject& o : w.objects) {
    const GeneratedObject r = read_generated_object(w.dir, category_info(o.category).name, o.name);
    EXPECT_EQ(r.category, o.category);
    EXPECT_EQ(r.shape, o.shape);
    EXPECT_EQ(r.demonstration, o.demonstration);
    EXPECT_TRUE(r.mesh.F == o.mesh.F) << o.name;
    EXPECT_TRUE(r.mesh.V == o.mesh.V) << o.name;  // 17 digits round-trip doubles
    EXPECT_TRUE(r.canon == o.canon) << o.name;
    if (std::isnan(o.grasp_width)) EXPECT_TRUE(std::isnan(r.grasp_width));
    else EXPECT_EQ(r.grasp_width, o.grasp_width);
    // Ground truth computed from files equals ground truth in memory.
    EXPECT_TRUE(ground_truth_map(o, r) == Eigen::VectorXi::LinSpaced(o.mesh.num_vertices(), 0,
                                                                      o.mesh.num_vertices() - 1));
  }
}

TEST(ObjectFiles, StlHasTheSameSurface) {
  const Written& w = written();
  for (std::size_t i = 0; i < w.objects.size(); i += 5) {
    const TriangleMesh stl = read_mesh(w.files[i].stl);
    EXPECT_EQ(stl.num_faces(), w.objects[i].mesh.num_faces());
    EXPECT_EQ(stl.num_vertices(), w.objects[i].mesh.num_vertices());
    EXPECT_NEAR(signed_volume(stl), signed_volume(w.objects[i].mesh), 1e-6 * signed_volume(w.objects[i].mesh));
  }
}

TEST(ObjectFiles, ReadCategoryPutsTheDemoFirst) {
  const Written& w = written();
  const auto list = read_generated_category(w.dir, "bottles");
  ASSERT_EQ(list.size(), 7u);
  EXPECT_EQ(list[0].name, "bottles_demo");
  EXPECT_TRUE(list[0].demonstration);
  EXPECT_EQ(list[1].name, "bottles_01");
  EXPECT_THROW(read_generated_category(w.dir, "teapots"), InputError);
  EXPECT_THROW(read_generated_object(w.dir, "bottles", "missing"), InputError);
}

TEST(ObjectFiles, CorruptCanonicalFileIsAnInputError) {
  const Written& w = written();
  const std::string dir = w.dir + "_corrupt";
  fs::remove_all(dir);
  write_generated_object(w.objects[0], dir);
  const std::string path = dir + "/blocks/blocks_demo.canon.txt";
  std::ofstream(path, std::ios::app) << "0.1 0.2\n";  // an extra, short row
  EXPECT_THROW(read_generated_object(dir, "blocks", "blocks_demo"), InputError);
}

TEST(ObjectMjcf, EveryObjectLoadsInMujocoWithMassFromDensity) {
  const Written& w = written();
  for (std::size_t i = 0; i < w.objects.size(); ++i) {
    const GeneratedObject& o = w.objects[i];
    sim::ModelPtr m;
    ASSERT_NO_THROW(m = sim::load_mjcf_file(w.files[i].mjcf)) << w.files[i].mjcf;
    ASSERT_EQ(m->nbody, 2) << o.name;
    EXPECT_EQ(m->njnt, 1);
    EXPECT_EQ(m->jnt_type[0], mjJNT_FREE);
    const double volume = signed_volume(o.mesh);
    const double mass = volume * category_info(o.category).density_kg_m3;
    EXPECT_NEAR(m->body_mass[1], mass, 1e-6 * mass) << o.name;
    // MuJoCo's own mesh volume agrees with ours (watertight, outward).
    const double inertia_trace = m->body_inertia[3] + m->body_inertia[4] + m->body_inertia[5];
    EXPECT_GT(inertia_trace, 0.0) << o.name;
    // Centre of mass inside the bounding box, above the table.
    const BoundingBox b = bounding_box(o.mesh);
    for (int k = 0; k < 3; ++k) {
      EXPECT_GT(m->body_ipos[3 + k], b.min[k]) << o.name;
      EXPECT_LT(m->body_ipos[3 + k], b.max[k]) << o.name;
    }
  }
}

// Every object put on a floor (resting, z = 0) stays upright where it was
// put for 0.5 s: stable on a table. (MuJoCo 2.2.2's plane-mesh collision can
// let a flat-bottomed mesh sink after a drop of ~0.5-10 mm for some
// triangulations, so the objects are placed resting, as scenes should.)
TEST(ObjectMjcf, ObjectsStandStablyOnATable) {
  const Written& w = written();
  for (std::size_t i = 0; i < w.objects.size(); ++i) {
    const GeneratedObject& o = w.objects[i];
    const Eigen::Vector3d start(0.1, -0.2, 0.0);
    const ObjectMjcf j = object_mjcf(o, fs::absolute(w.files[i].stl).string(), start);
    const std::string xml = "<mujoco><option timestep=\"0.002\"/><asset>" + j.asset +
                            "</asset><worldbody><geom type=\"plane\" size=\"0 0 1\" "
                            "friction=\"0.8 0.005 0.0001\"/>" + j.body + "</worldbody></mujoco>";
    const sim::ModelPtr m = sim::load_mjcf_string(xml, o.name + "_on_table.xml");
    mjData* d = mj_makeData(m.get());
    for (int step = 0; step < 250; ++step) mj_step(m.get(), d);
    const Eigen::Vector3d p(d->qpos[0], d->qpos[1], d->qpos[2]);
    const Eigen::Vector4d q(d->qpos[3], d->qpos[4], d->qpos[5], d->qpos[6]);
    // Tilt of the body z axis from the world z axis.
    const double tilt = 2 * std::asin(std::min(1.0, std::hypot(q[1], q[2]) / q.norm()));
    EXPECT_LT(tilt, 0.02) << o.name;
    EXPECT_LT((p - start).head<2>().norm(), 0.002) << o.name;
    EXPECT_NEAR(p.z(), 0.0, 0.001) << o.name;
    mj_deleteData(d);
  }
}

// A scene composed of a whole category (unique asset, body, joint and geom
// names) loads.
TEST(ObjectMjcf, CategoryScenesCompose) {
  const Written& w = written();
  for (const CategoryInfo& c : all_categories()) {
    std::string assets, bodies;
    double x = 0.0;
    int n = 0;
    for (std::size_t i = 0; i < w.objects.size(); ++i) {
      if (w.objects[i].category != c.id) continue;
      const ObjectMjcf j = object_mjcf(w.objects[i], fs::absolute(w.files[i].stl).string(),
                                       Eigen::Vector3d(x, 0, 0));
      assets += j.asset;
      bodies += j.body;
      x += 0.2;
      ++n;
    }
    const std::string xml = "<mujoco><asset>" + assets + "</asset><worldbody>" + bodies +
                            "</worldbody></mujoco>";
    sim::ModelPtr m;
    ASSERT_NO_THROW(m = sim::load_mjcf_string(xml, c.name + "_scene.xml")) << c.name;
    EXPECT_EQ(m->nbody, n + 1);
    EXPECT_EQ(m->nmesh, n);
  }
}

}  // namespace
}  // namespace gift
