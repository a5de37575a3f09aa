// Oriented point clouds (points + outward normals) for the grasp planner:
// file I/O and sampling from meshes.
//
// Files: PLY (ascii, binary little/big endian; vertex properties x y z
// nx ny nz of any scalar type; other elements ignored), PCD (DATA ascii or
// binary; fields x y z normal_x normal_y normal_z), anything else as text
// with "x y z nx ny nz" per line ('#' comments and blank lines skipped).
#pragma once

#include <cstdint>
#include <string>

#include <Eigen/Core>

#include "gift/mesh/triangle_mesh.h"

namespace gift {

struct OrientedCloud {
  Eigen::Matrix3Xd points;   // 3 x n (m)
  Eigen::Matrix3Xd normals;  // 3 x n, unit, outward
};

// Throws InputError naming the file: unreadable, malformed, no normals.
OrientedCloud read_oriented_cloud(const std::string& path);

// Writes "x y z nx ny nz" lines (%.9g) or an ascii PLY, by extension (.ply:
// PLY, else text). Throws InputError when the file cannot be written.
void write_oriented_cloud(const OrientedCloud& cloud, const std::string& path);

// n >= 1 points drawn uniformly by area on the mesh surface (seeded), each
// with its face's normal (outward for counter-clockwise faces): the
// perception's sampler (gift/perception/surface_sampling.h) as a cloud.
OrientedCloud sample_oriented_cloud(const TriangleMesh& mesh, int n, std::uint64_t seed = 1);

}  // namespace gift
