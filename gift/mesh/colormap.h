// Scalar function -> per-vertex RGB colours, for writing functions on meshes.
//
// The colormap is viridis (dark purple -> blue -> green -> yellow, perceptually
// uniform, readable in greyscale), as a piecewise-linear interpolation of 9
// stops of matplotlib's table: #440154 #472d7b #3b528b #2c728e #21918c
// #28ae80 #5ec962 #addc30 #fde725 at t = 0, 1/8, ..., 1.
// t = (f - lo) / (hi - lo), clamped to [0, 1]. Non-finite values are grey.
#pragma once

#include <cstdint>
#include <limits>

#include <Eigen/Core>

namespace gift {

using VertexColors = Eigen::Matrix<std::uint8_t, Eigen::Dynamic, 3, Eigen::RowMajor>;  // nV x 3 RGB

struct ColormapOptions {
  // Value range mapped to the ends of the colormap. NaN = take the min/max
  // of the finite values of the function.
  double lo = std::numeric_limits<double>::quiet_NaN();
  double hi = std::numeric_limits<double>::quiet_NaN();
};

// RGB of viridis at t in [0, 1] (clamped); NaN -> (128, 128, 128).
Eigen::Matrix<std::uint8_t, 3, 1> viridis(double t);

// One colour per entry of f (nV). A constant function maps to t = 0.5.
VertexColors colormap(const Eigen::VectorXd& f, const ColormapOptions& options = {});

}  // namespace gift
