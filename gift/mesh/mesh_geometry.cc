#include "gift/mesh/mesh_geometry.h"

#include <Eigen/Geometry>

namespace gift {
namespace {

Eigen::Vector3d cross_of_face(const TriangleMesh& m, int f) {
  const Eigen::Vector3d a = m.V.row(m.F(f, 0)).transpose();
  const Eigen::Vector3d b = m.V.row(m.F(f, 1)).transpose();
  const Eigen::Vector3d c = m.V.row(m.F(f, 2)).transpose();
  return (b - a).cross(c - a);
}

}  // namespace

Eigen::VectorXd face_areas(const TriangleMesh& mesh) {
  Eigen::VectorXd A(mesh.num_faces());
  for (int f = 0; f < mesh.num_faces(); ++f) A[f] = 0.5 * cross_of_face(mesh, f).norm();
  return A;
}

Eigen::MatrixX3d face_normals(const TriangleMesh& mesh) {
  Eigen::MatrixX3d N(mesh.num_faces(), 3);
  for (int f = 0; f < mesh.num_faces(); ++f) {
    const Eigen::Vector3d n = cross_of_face(mesh, f);
    const double len = n.norm();
    N.row(f) = len > 0 ? Eigen::RowVector3d((n / len).transpose()) : Eigen::RowVector3d::Zero();
  }
  return N;
}

Eigen::MatrixX3d vertex_normals(const TriangleMesh& mesh) {
  Eigen::MatrixX3d N = Eigen::MatrixX3d::Zero(mesh.num_vertices(), 3);
  for (int f = 0; f < mesh.num_faces(); ++f) {
    const Eigen::RowVector3d n = cross_of_face(mesh, f).transpose();  // 2 * area * unit normal
    for (int k = 0; k < 3; ++k) N.row(mesh.F(f, k)) += n;
  }
  for (int v = 0; v < mesh.num_vertices(); ++v) {
    const double len = N.row(v).norm();
    if (len > 0) N.row(v) /= len;
    else N.row(v).setZero();
  }
  return N;
}

Eigen::VectorXd lumped_vertex_areas(const TriangleMesh& mesh) {
  Eigen::VectorXd A = Eigen::VectorXd::Zero(mesh.num_vertices());
  const Eigen::VectorXd fa = face_areas(mesh);
  for (int f = 0; f < mesh.num_faces(); ++f)
    for (int k = 0; k < 3; ++k) A[mesh.F(f, k)] += fa[f] / 3.0;
  return A;
}

double total_area(const TriangleMesh& mesh) { return face_areas(mesh).sum(); }

Eigen::Vector3d surface_centroid(const TriangleMesh& mesh) {
  Eigen::Vector3d c = Eigen::Vector3d::Zero();
  double area = 0;
  for (int f = 0; f < mesh.num_faces(); ++f) {
    const double a = 0.5 * cross_of_face(mesh, f).norm();
    const Eigen::Vector3d mid =
        (mesh.V.row(mesh.F(f, 0)) + mesh.V.row(mesh.F(f, 1)) + mesh.V.row(mesh.F(f, 2))).transpose() / 3.0;
    c += a * mid;
    area += a;
  }
  if (area > 0) return c / area;
  if (mesh.num_vertices() > 0) return mesh.V.colwise().mean().transpose();
  return c;
}

double signed_volume(const TriangleMesh& mesh) {
  double vol = 0;
  for (int f = 0; f < mesh.num_faces(); ++f) {
    const Eigen::Vector3d a = mesh.V.row(mesh.F(f, 0)).transpose();
    const Eigen::Vector3d b = mesh.V.row(mesh.F(f, 1)).transpose();
    const Eigen::Vector3d c = mesh.V.row(mesh.F(f, 2)).transpose();
    vol += a.dot(b.cross(c));
  }
  return vol / 6.0;
}

BoundingBox bounding_box(const TriangleMesh& mesh) {
  BoundingBox box;
  if (mesh.num_vertices() == 0) return box;
  box.min = mesh.V.colwise().minCoeff().transpose();
  box.max = mesh.V.colwise().maxCoeff().transpose();
  return box;
}

}  // namespace gift
