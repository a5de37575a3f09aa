#include "sim/viz/mesh_raster.h"

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "gift/core/convex_hull_2d.h"
#include "gift/core/error.h"
#include "gift/mesh/colormap.h"
#include "gift/mesh/mesh_generators.h"
#include "sim/viz/image.h"

namespace sim {
namespace {

// Unit cube centred at the origin, f = z + 1/2 in [0, 1] (bottom 0, top 1).
struct Cube {
  gift::TriangleMesh mesh = gift::make_box(1.0, 1.0, 1.0);
  Eigen::VectorXd f = (mesh.V.col(2).array() + 0.5).matrix();
  gift::VertexColors colors() const {
    gift::ColormapOptions cm;
    cm.lo = 0.0;
    cm.hi = 1.0;
    return gift::colormap(f, cm);
  }
};

ViewOptions unshaded() {  // shade 1 everywhere: pixels are the interpolated vertex colours
  ViewOptions v;
  v.ambient = 1.0;
  return v;
}

Eigen::Vector3d lerp_viridis(double t) {  // colour of f = t on a cube face (corners at 0 and 1)
  return (1 - t) * gift::viridis(0.0).cast<double>() + t * gift::viridis(1.0).cast<double>();
}

bool is_background(const Image& im, int x, int y, const Rgb& bg) { return im.pixel(x, y) == bg; }

TEST(MeshRaster, FramesTheBoundingBoxInsideTheMargin) {
  const Cube cube;
  const ViewOptions v;
  const MeshCamera cam = frame_mesh(cube.mesh, v);
  double min_x = 1e9, max_x = -1e9, min_y = 1e9, max_y = -1e9;
  for (int i = 0; i < cube.mesh.num_vertices(); ++i) {
    const Eigen::Vector2d p = cam.pixel(cube.mesh.V.row(i).transpose());
    min_x = std::min(min_x, p.x());
    max_x = std::max(max_x, p.x());
    min_y = std::min(min_y, p.y());
    max_y = std::max(max_y, p.y());
  }
  const double mx = v.margin * v.width_px, my = v.margin * v.height_px;
  EXPECT_GE(min_x, mx - 1e-9);
  EXPECT_LE(max_x, v.width_px - mx + 1e-9);
  EXPECT_GE(min_y, my - 1e-9);
  EXPECT_LE(max_y, v.height_px - my + 1e-9);
  // Tight along one axis at least (the box fills the panel).
  EXPECT_TRUE(std::abs(min_x - mx) < 1e-6 || std::abs(min_y - my) < 1e-6);
  // Up is up: the top face projects above (smaller row) the bottom face.
  EXPECT_LT(cam.pixel({0, 0, 0.5}).y(), cam.pixel({0, 0, -0.5}).y());
}

TEST(MeshRaster, ColouredWhereTheMeshProjectsBackgroundElsewhere) {
  const Cube cube;
  const ViewOptions v = unshaded();
  const Image im = render_mesh(cube.mesh, cube.colors(), v);
  ASSERT_EQ(im.width, v.width_px);
  ASSERT_EQ(im.height, v.height_px);
  // Silhouette = convex hull of the projected corners (convex mesh).
  const MeshCamera cam = frame_mesh(cube.mesh, v);
  std::vector<Eigen::Vector2d> corners;
  for (int i = 0; i < cube.mesh.num_vertices(); ++i) corners.push_back(cam.pixel(cube.mesh.V.row(i).transpose()));
  const std::vector<Eigen::Vector2d> hull = gift::convex_hull_2d(corners);
  auto inside = [&](const Eigen::Vector2d& q, double margin_px) {
    for (size_t k = 0; k < hull.size(); ++k) {
      const Eigen::Vector2d& a = hull[k];
      const Eigen::Vector2d& b = hull[(k + 1) % hull.size()];
      // Signed distance to the edge (hull counter-clockwise in (x, y) coordinates).
      const double d = gift::cross_2d(a, b, q) / (b - a).norm();
      if (d < margin_px) return false;
    }
    return true;
  };
  int checked_in = 0, checked_out = 0;
  for (int y = 0; y < im.height; ++y)
    for (int x = 0; x < im.width; ++x) {
      const Eigen::Vector2d q(x + 0.5, y + 0.5);
      if (inside(q, 1.5)) {
        EXPECT_FALSE(is_background(im, x, y, v.background)) << x << "," << y;
        ++checked_in;
      } else if (!inside(q, -1.5)) {
        EXPECT_TRUE(is_background(im, x, y, v.background)) << x << "," << y;
        ++checked_out;
      }
    }
  EXPECT_GT(checked_in, im.width * im.height / 4);
  EXPECT_GT(checked_out, im.width * im.height / 10);
}

TEST(MeshRaster, HotWhereTheFunctionIsHighAndTheZBufferHidesTheBack) {
  const Cube cube;
  const ViewOptions v = unshaded();
  const Image im = render_mesh(cube.mesh, cube.colors(), v);
  const MeshCamera cam = frame_mesh(cube.mesh, v);
  auto colour_at = [&](const Eigen::Vector3d& p) {
    const Eigen::Vector2d q = cam.pixel(p);
    return im.pixel(int(q.x()), int(q.y())).cast<double>().eval();
  };
  // Top face centre: f = 1, viridis' yellow.
  EXPECT_LT((colour_at({0, 0, 0.5}) - lerp_viridis(1.0)).cwiseAbs().maxCoeff(), 3.0);
  // Bottom face centre is hidden: its pixel shows the front face where the
  // ray towards the camera leaves the cube (y = -1/2 at t = 2/3 along e for
  // the default view: z = -1/2 + 1/3, f = 1/3), not the bottom (f = 0).
  const double az = v.azimuth_deg * M_PI / 180, el = v.elevation_deg * M_PI / 180;
  const Eigen::Vector3d e(std::cos(el) * std::cos(az), std::cos(el) * std::sin(az), std::sin(el));
  const double t = 0.5 / -e.y();
  const double f_front = e.z() * t;  // f = z + 1/2 at (0, 0, -1/2) + t e
  EXPECT_NEAR(f_front, 1.0 / 3.0, 1e-9);
  EXPECT_LT((colour_at({0, 0, -0.5}) - lerp_viridis(f_front)).cwiseAbs().maxCoeff(), 3.0);
  EXPECT_GT((colour_at({0, 0, -0.5}) - lerp_viridis(0.0)).cwiseAbs().maxCoeff(), 20.0);
  // Hot is yellow (R, G >> B), cold purple (B > G).
  const Eigen::Vector3d hot = colour_at({0, 0, 0.5});
  EXPECT_GT(hot[0], 2 * hot[2]);
  EXPECT_GT(hot[1], 2 * hot[2]);
  const Eigen::Vector3d cold = colour_at({0.5, 0.0, -0.45});  // +x face near the bottom (visible)
  EXPECT_GT(cold[2], cold[1]);
}

TEST(MeshRaster, ImageDoesNotDependOnFaceOrderScaleOrPosition) {
  const Cube cube;
  const ViewOptions v;
  const Image a = render_mesh(cube.mesh, cube.colors(), v);
  gift::TriangleMesh reversed = cube.mesh;
  reversed.F = cube.mesh.F.colwise().reverse();  // faces in reverse order
  EXPECT_EQ(a.rgb, render_mesh(reversed, cube.colors(), v).rgb);
  gift::TriangleMesh flipped = cube.mesh;  // the other winding: shading is two-sided
  flipped.F.col(1).swap(flipped.F.col(2));
  EXPECT_EQ(a.rgb, render_mesh(flipped, cube.colors(), v).rgb);
  gift::TriangleMesh moved = cube.mesh;  // framing by the bounding box: scale and offset vanish
  moved.V = ((cube.mesh.V * 8.0).rowwise() + Eigen::RowVector3d(3.0, -2.0, 5.0)).eval();
  const Image b = render_mesh(moved, cube.colors(), v);
  int differ = 0;
  for (size_t i = 0; i < a.rgb.size(); ++i) differ += std::abs(int(a.rgb[i]) - int(b.rgb[i])) > 2;
  EXPECT_LT(differ, int(a.rgb.size() / 500)) << "rounding at edges only";
}

TEST(MeshRaster, FlatShadingGivesOneColourPerFace) {
  const Cube cube;
  ViewOptions v;
  v.shading = Shading::kFlat;
  v.ambient = 0.2;
  const gift::VertexColors grey = gift::VertexColors::Constant(cube.mesh.num_vertices(), 3, 200);
  const Image im = render_mesh(cube.mesh, grey, v);
  const MeshCamera cam = frame_mesh(cube.mesh, v);
  auto at = [&](const Eigen::Vector3d& p) {
    const Eigen::Vector2d q = cam.pixel(p);
    return im.pixel(int(q.x()), int(q.y()));
  };
  EXPECT_EQ(at({0.1, 0.1, 0.5}), at({-0.3, 0.25, 0.5}));    // two points of the top face
  EXPECT_EQ(at({0.5, 0.2, 0.2}), at({0.5, -0.3, -0.3}));    // two of the +x face
  EXPECT_NE(at({0.1, 0.1, 0.5}), at({0.5, 0.2, 0.2}));      // lit differently
  EXPECT_LE(at({0.0, 0.0, 0.5})[0], 200);                   // never brighter than the colour
}

TEST(MeshRaster, RejectsBadInput) {
  const Cube cube;
  EXPECT_THROW(render_mesh(cube.mesh, gift::VertexColors::Zero(3, 3)), gift::InputError);
  EXPECT_THROW(render_mesh(gift::TriangleMesh{}, gift::VertexColors{}), gift::InputError);
  ViewOptions v;
  v.width_px = 0;
  EXPECT_THROW(render_mesh(cube.mesh, cube.colors(), v), gift::InputError);
  v = ViewOptions{};
  v.elevation_deg = 90.0;
  EXPECT_THROW(frame_mesh(cube.mesh, v), gift::InputError);
}

TEST(Image, PngRoundTripAndUnwritableDirectory) {
  const Cube cube;
  const Image im = render_mesh(cube.mesh, cube.colors());
  const std::string path = ::testing::TempDir() + "/mesh_raster_cube.png";
  write_png(im, path);
  const Image back = read_png(path);
  EXPECT_EQ(back.width, im.width);
  EXPECT_EQ(back.height, im.height);
  EXPECT_EQ(back.rgb, im.rgb);  // PNG is lossless
  std::remove(path.c_str());
  try {
    write_png(im, "/nonexistent_dir_for_gift_test/cube.png");
    FAIL() << "no error";
  } catch (const gift::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent_dir_for_gift_test/cube.png"), std::string::npos) << e.what();
  }
  EXPECT_THROW(write_png(Image{}, ::testing::TempDir() + "/empty.png"), gift::InputError);
}

}  // namespace
}  // namespace sim
