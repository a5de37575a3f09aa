// Reading and writing triangle meshes.
//
// Formats are chosen by file extension (case-insensitive):
//   .obj .off .ply  read by our own parsers, so vertex i of the result is the
//                   i-th vertex of the file (unreferenced vertices are kept):
//                   indices in every output refer to the input file. OBJ
//                   texture/normal indices (f 1/2/3) are ignored; PLY ascii,
//                   binary_little_endian and binary_big_endian are read.
//   .stl            read with assimp; STL stores 3 corners per facet, so
//                   vertices at bit-identical positions are merged (in order
//                   of first appearance).
//   other           any other format assimp knows (.dae, .glb, .3ds, ...),
//                   all meshes of the scene concatenated, identical vertices
//                   merged; vertex order is assimp's, not the file's.
// Polygons with more than 3 corners are split into a fan (v0, vi, vi+1) when
// `triangulate` is set (the default; exact for convex planar polygons),
// otherwise they are an error.
// Writing: .obj, .ply (ascii or binary little endian), .off, .stl (binary).
// OBJ and PLY can carry per-vertex colours (e.g. from colormap()); OBJ uses
// the common "v x y z r g b" extension (MeshLab, Blender), PLY uchar
// red/green/blue properties.
//
// Errors (gift::InputError naming the file): missing or unreadable file,
// malformed contents (with the line for text formats), no faces, faces with
// fewer than 3 corners, out-of-range indices, NaN/Inf coordinates.
#pragma once

#include <string>

#include "gift/mesh/colormap.h"
#include "gift/mesh/triangle_mesh.h"

namespace gift {

struct MeshReadOptions {
  bool triangulate = true;        // fan-split polygons (else: error on a non-triangle)
  bool allow_non_finite = false;  // keep NaN/Inf coordinates (else: error)
};

// Reads a mesh; name = the path as given.
TriangleMesh read_mesh(const std::string& path, const MeshReadOptions& options = {});

struct MeshWriteOptions {
  const VertexColors* colors = nullptr;  // nV x 3, optional; OBJ and PLY only
  bool binary_ply = false;               // PLY: binary_little_endian instead of ascii
  int precision = 17;                    // significant digits of text coordinates
                                         // (17 round-trips a double exactly)
};

// Writes a mesh; the format comes from the extension of path.
void write_mesh(const TriangleMesh& mesh, const std::string& path,
                const MeshWriteOptions& options = {});

// Writes a mesh coloured by a function on its vertices (f: nV values) through
// colormap() (viridis, range from `colors` or the finite min/max of f).
// Format from the extension: .obj or .ply. Throws InputError if f has the
// wrong length.
void write_mesh_function(const TriangleMesh& mesh, const Eigen::VectorXd& f, const std::string& path,
                         const ColormapOptions& colors = {}, bool binary_ply = false);

// Lower-case extension with the dot (".obj"), "" if none.
std::string mesh_file_extension(const std::string& path);

namespace detail {
// The assimp reader (gift/mesh/mesh_io_assimp.cc): STL and other formats.
TriangleMesh read_mesh_assimp(const std::string& path, const MeshReadOptions& options);
}  // namespace detail

}  // namespace gift
