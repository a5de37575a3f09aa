#include "sim/viz/function_figure.h"

#include <gtest/gtest.h>

#include "gift/core/error.h"
#include "gift/mesh/colormap.h"
#include "gift/mesh/mesh_generators.h"

namespace sim {
namespace {

TEST(FunctionFigure, PanelsSideBySideWithTheirFunctions) {
  const gift::TriangleMesh sphere = gift::make_icosphere(3, 0.05);
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(sphere.num_vertices());
  const Eigen::VectorXd one = Eigen::VectorXd::Ones(sphere.num_vertices());
  FigureOptions o;
  o.view.width_px = o.view.height_px = 120;
  o.view.ambient = 1.0;  // unshaded: the panel centre shows the function's colour
  o.title = "D9 test figure";
  FigureRow row;
  row.caption = "rif: MAE 1.000";
  row.panels = {{&sphere, zero, "demo"}, {&sphere, one, "transferred"}};
  const Image im = function_figure({row, row}, o);
  EXPECT_EQ(im.width, 2 * 120 + 80);
  EXPECT_EQ(im.height, 36 + 2 * (26 + 120 + 24));
  const int cy = 36 + 26 + 60;
  const Eigen::Vector3i cold = im.pixel(60, cy).cast<int>(), hot = im.pixel(180, cy).cast<int>();
  EXPECT_LE((cold - gift::viridis(0.0).cast<int>()).cwiseAbs().maxCoeff(), 2);
  EXPECT_LE((hot - gift::viridis(1.0).cast<int>()).cwiseAbs().maxCoeff(), 2);
  // The colour bar: hot at its top, cold at its bottom.
  const Eigen::Vector3i bar_top = im.pixel(2 * 120 + 23, 36 + 26 + 14).cast<int>();
  const Eigen::Vector3i bar_bottom = im.pixel(2 * 120 + 23, im.height - 24 - 14).cast<int>();
  EXPECT_LE((bar_top - gift::viridis(1.0).cast<int>()).cwiseAbs().maxCoeff(), 12);
  EXPECT_LE((bar_bottom - gift::viridis(0.0).cast<int>()).cwiseAbs().maxCoeff(), 12);
  // Text was drawn in the caption band (dark pixels on the white background).
  int dark = 0;
  for (int x = 0; x < 200; ++x)
    for (int y = 36; y < 36 + 26; ++y) dark += im.pixel(x, y).cast<int>().sum() < 300;
  EXPECT_GT(dark, 20);
}

TEST(FunctionFigure, RejectsBadPanels) {
  const gift::TriangleMesh sphere = gift::make_icosphere(1, 1.0);
  EXPECT_THROW(function_figure({}), gift::InputError);
  FigureRow row;
  EXPECT_THROW(function_figure({row}), gift::InputError);
  row.panels = {{&sphere, Eigen::VectorXd::Zero(3), "short"}};
  EXPECT_THROW(function_figure({row}), gift::InputError);
  row.panels = {{nullptr, Eigen::VectorXd::Zero(3), "none"}};
  EXPECT_THROW(function_figure({row}), gift::InputError);
  row.panels = {{&sphere, Eigen::VectorXd::Zero(sphere.num_vertices()), "ok"}};
  FigureOptions o;
  o.lo = o.hi = 1.0;
  EXPECT_THROW(function_figure({row}, o), gift::InputError);
}

}  // namespace
}  // namespace sim
