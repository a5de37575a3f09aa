// A triangle mesh as a plain value: vertex positions and faces.
#pragma once

#include <string>

#include <Eigen/Core>

namespace gift {

struct TriangleMesh {
  Eigen::MatrixX3d V;  // nV x 3, vertex positions, metres (object or world frame as named)
  Eigen::MatrixX3i F;  // nF x 3, 0-based vertex indices, counter-clockwise seen from outside
  std::string name;    // where it came from (file name), used in error messages

  int num_vertices() const { return int(V.rows()); }
  int num_faces() const { return int(F.rows()); }
};

}  // namespace gift
