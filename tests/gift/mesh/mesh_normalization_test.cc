#include "gift/mesh/mesh_normalization.h"

#include <gtest/gtest.h>

#include "gift/core/error.h"
#include "gift/mesh/mesh_generators.h"
#include "gift/mesh/mesh_geometry.h"

namespace gift {
namespace {

TEST(MeshNormalization, AreaOneCentroidFixedAndUndoable) {
  for (const TriangleMesh& m0 : {make_icosphere(3, 2.7), make_box(0.1, 0.2, 0.3, 3), make_grid_square(7, 5.0)}) {
    TriangleMesh m = m0;
    m.V.rowwise() += Eigen::RowVector3d(1.5, -2.0, 0.25);
    const Eigen::MatrixX3d original = m.V;
    const Eigen::Vector3d c = surface_centroid(m);
    const AreaNormalization n = normalize_area(m);
    EXPECT_NEAR(total_area(m), 1.0, 1e-12) << m.name;
    EXPECT_TRUE(surface_centroid(m).isApprox(c, 1e-12)) << m.name;
    EXPECT_TRUE(n.centroid.isApprox(c, 1e-12));
    EXPECT_NEAR(n.scale, 1.0 / std::sqrt(total_area(m0)), 1e-12);
    EXPECT_TRUE(n.undo(m.V).isApprox(original, 1e-12)) << m.name;
    EXPECT_TRUE(n.apply(original).isApprox(m.V, 1e-12));
  }
}

TEST(MeshNormalization, ScaledCopiesNormaliseToTheSameMesh) {
  TriangleMesh a = make_icosphere(2, 1.0), b = a;
  b.V *= 13.0;
  normalize_area(a);
  normalize_area(b);
  EXPECT_TRUE(a.V.isApprox(b.V, 1e-12));
}

TEST(MeshNormalization, ZeroAreaIsAnError) {
  TriangleMesh m = make_grid_square(2, 1.0);
  m.V.setZero();
  m.name = "flat.obj";
  try {
    normalize_area(m);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("flat.obj"), std::string::npos);
  }
}

}  // namespace
}  // namespace gift
