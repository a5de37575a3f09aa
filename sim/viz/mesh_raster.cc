#include "sim/viz/mesh_raster.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "gift/core/error.h"
#include "gift/mesh/mesh_geometry.h"

namespace sim {
namespace {

constexpr double kPi = 3.14159265358979323846;

void check_view(const ViewOptions& v) {
  if (v.width_px < 1 || v.height_px < 1 || v.width_px > 8192 || v.height_px > 8192)
    throw gift::InputError("image size", "must be 1 .. 8192 pixels per side");
  if (!(v.margin >= 0.0 && v.margin < 0.5)) throw gift::InputError("view margin", "must be in [0, 0.5)");
  if (v.supersample < 1 || v.supersample > 8) throw gift::InputError("view supersample", "must be 1 .. 8");
  if (!(v.ambient >= 0.0 && v.ambient <= 1.0)) throw gift::InputError("view ambient", "must be in [0, 1]");
  if (!v.light_camera.allFinite() || v.light_camera.norm() == 0.0)
    throw gift::InputError("view light direction", "must be finite and non-zero");
  if (!std::isfinite(v.azimuth_deg) || !(std::abs(v.elevation_deg) < 90.0))
    throw gift::InputError("view direction", "needs a finite azimuth and |elevation| < 90 deg");
}

MeshCamera frame_at(const gift::TriangleMesh& mesh, const ViewOptions& v, int width, int height) {
  const double az = v.azimuth_deg * kPi / 180.0, el = v.elevation_deg * kPi / 180.0;
  MeshCamera cam;
  cam.towards = Eigen::Vector3d(std::cos(el) * std::cos(az), std::cos(el) * std::sin(az), std::sin(el));
  cam.right = (-cam.towards).cross(Eigen::Vector3d::UnitZ()).normalized();
  cam.up = cam.right.cross(-cam.towards);
  // Extent of the projected bounding-box corners (m).
  const Eigen::Vector3d lo = mesh.V.colwise().minCoeff(), hi = mesh.V.colwise().maxCoeff();
  Eigen::Vector2d mn = Eigen::Vector2d::Constant(std::numeric_limits<double>::infinity()), mx = -mn;
  for (int c = 0; c < 8; ++c) {
    const Eigen::Vector3d p((c & 1) ? hi.x() : lo.x(), (c & 2) ? hi.y() : lo.y(), (c & 4) ? hi.z() : lo.z());
    const Eigen::Vector2d q(p.dot(cam.right), p.dot(cam.up));
    mn = mn.cwiseMin(q);
    mx = mx.cwiseMax(q);
  }
  const Eigen::Vector2d extent = (mx - mn).cwiseMax(1e-9);
  cam.scale_px_per_m = std::min(width * (1.0 - 2.0 * v.margin) / extent.x(), height * (1.0 - 2.0 * v.margin) / extent.y());
  const Eigen::Vector2d mid = 0.5 * (mn + mx);
  // x = c_x + s r, y = c_y - s u: the box centre lands on the image centre.
  cam.centre_px = Eigen::Vector2d(0.5 * width - cam.scale_px_per_m * mid.x(), 0.5 * height + cam.scale_px_per_m * mid.y());
  return cam;
}

void check_mesh(const gift::TriangleMesh& mesh) {
  const std::string input = "mesh '" + mesh.name + "'";
  if (mesh.num_vertices() == 0 || mesh.num_faces() == 0) throw gift::InputError(input, "is empty", "nothing to render");
  if (!mesh.V.allFinite()) throw gift::InputError(input, "has non-finite vertices");
  if (mesh.F.minCoeff() < 0 || mesh.F.maxCoeff() >= mesh.num_vertices())
    throw gift::InputError(input, "has face indices outside its vertices");
}

}  // namespace

Eigen::Vector2d MeshCamera::pixel(const Eigen::Vector3d& p) const {
  return Eigen::Vector2d(centre_px.x() + scale_px_per_m * p.dot(right), centre_px.y() - scale_px_per_m * p.dot(up));
}

MeshCamera frame_mesh(const gift::TriangleMesh& mesh, const ViewOptions& view) {
  check_view(view);
  check_mesh(mesh);
  return frame_at(mesh, view, view.width_px, view.height_px);
}

Image render_mesh(const gift::TriangleMesh& mesh, const gift::VertexColors& colors, const ViewOptions& view) {
  check_view(view);
  check_mesh(mesh);
  if (colors.rows() != mesh.num_vertices())
    throw gift::InputError("vertex colours of mesh '" + mesh.name + "'",
                           "have " + std::to_string(colors.rows()) + " rows for " +
                               std::to_string(mesh.num_vertices()) + " vertices",
                           "one colour per vertex (gift::colormap)");
  const int S = view.supersample, W = view.width_px * S, H = view.height_px * S;
  const MeshCamera cam = frame_at(mesh, view, W, H);
  const Eigen::Vector3d l =
      (view.light_camera.x() * cam.right + view.light_camera.y() * cam.up + view.light_camera.z() * cam.towards).normalized();
  const double a = view.ambient;
  const int nV = mesh.num_vertices();

  // Screen positions and depths at the supersampled resolution.
  Eigen::MatrixX2d xy(nV, 2);
  Eigen::VectorXd z(nV);
  for (int i = 0; i < nV; ++i) {
    const Eigen::Vector3d p = mesh.V.row(i).transpose();
    xy.row(i) = cam.pixel(p).transpose();
    z[i] = cam.depth(p);
  }
  // Shaded colour per vertex (Gouraud) as floats.
  Eigen::MatrixX3d lit(nV, 3);
  const Eigen::MatrixX3d normals = view.shading == Shading::kGouraud ? gift::vertex_normals(mesh) : gift::face_normals(mesh);
  for (int i = 0; i < nV; ++i) {
    const double shade = view.shading == Shading::kGouraud ? a + (1.0 - a) * std::abs(normals.row(i).dot(l)) : 1.0;
    for (int c = 0; c < 3; ++c) lit(i, c) = shade * colors(i, c);
  }

  std::vector<double> zbuf(size_t(W) * size_t(H), -std::numeric_limits<double>::infinity());
  std::vector<float> col(size_t(W) * size_t(H) * 3, 0.0f);
  for (int f = 0; f < mesh.num_faces(); ++f) {
    const int i0 = mesh.F(f, 0), i1 = mesh.F(f, 1), i2 = mesh.F(f, 2);
    const Eigen::Vector2d p0 = xy.row(i0), p1 = xy.row(i1), p2 = xy.row(i2);
    const double area = (p1 - p0).x() * (p2 - p0).y() - (p1 - p0).y() * (p2 - p0).x();
    if (std::abs(area) < 1e-12) continue;  // seen edge-on
    Eigen::Vector3d flat = Eigen::Vector3d::Zero();
    if (view.shading == Shading::kFlat) {
      const double shade = a + (1.0 - a) * std::abs(normals.row(f).dot(l));
      flat = shade * (lit.row(i0) + lit.row(i1) + lit.row(i2)).transpose() / 3.0;
    }
    const int x_lo = std::max(0, int(std::floor(std::min({p0.x(), p1.x(), p2.x()}))));
    const int x_hi = std::min(W - 1, int(std::ceil(std::max({p0.x(), p1.x(), p2.x()}))));
    const int y_lo = std::max(0, int(std::floor(std::min({p0.y(), p1.y(), p2.y()}))));
    const int y_hi = std::min(H - 1, int(std::ceil(std::max({p0.y(), p1.y(), p2.y()}))));
    for (int y = y_lo; y <= y_hi; ++y)
      for (int x = x_lo; x <= x_hi; ++x) {
        const Eigen::Vector2d q(x + 0.5, y + 0.5);  // pixel centre
        // Barycentric weights from the edge functions (either winding: two-sided).
        const double w0 = ((p1 - q).x() * (p2 - q).y() - (p1 - q).y() * (p2 - q).x()) / area;
        const double w1 = ((p2 - q).x() * (p0 - q).y() - (p2 - q).y() * (p0 - q).x()) / area;
        const double w2 = 1.0 - w0 - w1;
        if (w0 < 0.0 || w1 < 0.0 || w2 < 0.0) continue;
        const double d = w0 * z[i0] + w1 * z[i1] + w2 * z[i2];  // orthographic: linear in screen space
        const size_t k = size_t(y) * size_t(W) + size_t(x);
        if (d <= zbuf[k]) continue;
        zbuf[k] = d;
        const Eigen::Vector3d c = view.shading == Shading::kFlat
                                      ? flat
                                      : Eigen::Vector3d((w0 * lit.row(i0) + w1 * lit.row(i1) + w2 * lit.row(i2)).transpose());
        for (int ch = 0; ch < 3; ++ch) col[3 * k + size_t(ch)] = float(c[ch]);
      }
  }

  // Box filter S x S -> 1 (background where nothing was drawn).
  Image out(view.width_px, view.height_px, view.background);
  for (int y = 0; y < view.height_px; ++y)
    for (int x = 0; x < view.width_px; ++x) {
      double sum[3] = {0, 0, 0};
      int drawn = 0;
      for (int dy = 0; dy < S; ++dy)
        for (int dx = 0; dx < S; ++dx) {
          const size_t k = size_t(y * S + dy) * size_t(W) + size_t(x * S + dx);
          const bool hit = zbuf[k] > -std::numeric_limits<double>::infinity();
          drawn += hit;
          for (int ch = 0; ch < 3; ++ch) sum[ch] += hit ? col[3 * k + size_t(ch)] : view.background[ch];
        }
      if (!drawn) continue;
      Rgb c;
      for (int ch = 0; ch < 3; ++ch) c[ch] = std::uint8_t(std::clamp(std::lround(sum[ch] / (S * S)), 0L, 255L));
      out.set(x, y, c);
    }
  return out;
}

}  // namespace sim
