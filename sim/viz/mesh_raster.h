// A small software rasteriser for figures (gift table1 --images): a triangle
// mesh with per-vertex colours seen by an orthographic camera from a fixed
// direction, z-buffered, shaded, antialiased by supersampling. No GL, no
// context: deterministic and headless.
//
// Camera (frame of the mesh, z up): it looks at the mesh from the direction
//   e = (cos el cos az, cos el sin az, sin el)   (unit, mesh -> camera),
// image right r = normalise(-e x z), image up u = r x (-e); a point p goes to
// the pixel x = c_x + s (p . r), y = c_y - s (p . u) (rows from the top),
// depth p . e (larger is nearer). s and c frame the projected corners of the
// mesh's axis-aligned bounding box in the image with the given margin, so
// every mesh fills its panel whatever its size.
// Shading (Lambert, two-sided, plus ambient): shade = a + (1 - a) |n . l|,
// l the light direction; Gouraud: shade and colour per vertex (area-weighted
// vertex normals), interpolated over the face; flat: the face normal and the
// mean of its vertex colours.
#pragma once

#include <Eigen/Core>

#include "gift/mesh/colormap.h"
#include "gift/mesh/triangle_mesh.h"
#include "sim/viz/image.h"

namespace sim {

enum class Shading { kGouraud, kFlat };

struct ViewOptions {
  double azimuth_deg = -60.0;   // camera direction about z, from +x (3/4 view from the front left)
  double elevation_deg = 30.0;  // camera direction above the horizontal plane (from above)
  int width_px = 320, height_px = 320;
  double margin = 0.06;         // fraction of the width / height left free on each side
  Rgb background{255, 255, 255};
  Shading shading = Shading::kGouraud;
  double ambient = 0.35;        // a: shade of a surface seen edge-on to the light
  // Light direction (towards the light) in camera terms: right, up, towards
  // the camera; normalised. Default: from the upper left, behind the camera.
  Eigen::Vector3d light_camera{-0.35, 0.5, 1.0};
  int supersample = 2;          // render at this factor, average down (1 = off)
};

// The orthographic camera render_mesh uses for a mesh (see above).
struct MeshCamera {
  Eigen::Vector3d right, up, towards;  // r, u, e (mesh frame, unit)
  double scale_px_per_m = 1.0;         // s, at the output resolution
  Eigen::Vector2d centre_px{0, 0};     // c
  Eigen::Vector2d pixel(const Eigen::Vector3d& p) const;  // (x, y), continuous pixel coordinates
  double depth(const Eigen::Vector3d& p) const { return p.dot(towards); }
};

// Throws gift::InputError for an empty or non-finite mesh or bad options.
MeshCamera frame_mesh(const gift::TriangleMesh& mesh, const ViewOptions& view = {});

// colors: nV x 3 RGB (gift::colormap). Throws gift::InputError for a row
// count that differs from the mesh's vertices, and as frame_mesh.
Image render_mesh(const gift::TriangleMesh& mesh, const gift::VertexColors& colors,
                  const ViewOptions& view = {});

}  // namespace sim
