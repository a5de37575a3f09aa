// Figures of per-vertex functions on meshes, the way the paper's Fig. 4 shows
// transfers: rows of panels, each a mesh rendered with its function as a
// heat map (viridis over [lo, hi], gift/mesh/colormap.h), a caption above
// every row, a label under every panel, a title and a colour bar.
#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>

#include "gift/mesh/triangle_mesh.h"
#include "sim/viz/image.h"
#include "sim/viz/mesh_raster.h"

namespace sim {

struct FigurePanel {
  const gift::TriangleMesh* mesh = nullptr;  // not owned; must outlive the call
  Eigen::VectorXd values;                    // nV of the mesh
  std::string label;                         // under the panel ("demo: blocks_demo")
};

struct FigureRow {
  std::string caption;  // above the row ("eif_table: MAE 0.031")
  std::vector<FigurePanel> panels;
};

struct FigureOptions {
  ViewOptions view;           // one panel (its size, direction, shading)
  std::string title;          // top line; empty: none
  double lo = 0.0, hi = 1.0;  // colormap range (interaction functions live in [0, 1])
  bool colour_bar = true;     // at the right, lo at the bottom, hi at the top
};

// Layout (pixels): title band 36 (if any); per row a caption band 26, the
// panels side by side, a label band 24; colour bar band 80 at the right.
// Throws gift::InputError for no rows, a row without panels, a panel without
// mesh or with a value count that is not the mesh's vertex count, lo >= hi.
Image function_figure(const std::vector<FigureRow>& rows, const FigureOptions& options = {});

}  // namespace sim
