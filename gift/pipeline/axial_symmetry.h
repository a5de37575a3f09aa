// Rotational symmetry about an object's axis, and functions turned about it.
//
// A functional map between two bottles cannot fix the azimuth about their
// axis (every azimuth is an isometry of the shape), so a transferred RIF
// lands at an arbitrary side of the new bottle, often not one the
// demonstrated approach can reach. For such objects the imitation turns
// the transferred RIF about the axis (imitation.cc): every turned copy is
// as true to the geometry as the first.
#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>

#include "gift/core/dual_quaternion.h"

namespace gift {

// Mean distance (m) from the points turned by angle_rad about the axis
// (through axis_point_W along axis_W, any length > 0) to their nearest
// original point: ~ the point spacing for a body of revolution, larger
// otherwise. points_W: 3 x n, n >= 1.
double axial_asymmetry_m(const Eigen::Matrix3Xd& points_W, const Eigen::Vector3d& axis_point_W,
                         const Eigen::Vector3d& axis_W, double angle_rad);

// The function turned by angle_rad about the axis: value at point p =
// values at the original point nearest to R(-angle) p. values: n, one per
// column of points_W.
Eigen::VectorXd turned_about_axis(const Eigen::Matrix3Xd& points_W, const Eigen::VectorXd& values,
                                  const Eigen::Vector3d& axis_point_W, const Eigen::Vector3d& axis_W,
                                  double angle_rad);

// The axis of a (nearly) body of revolution: of the three principal axes
// of the points (through their centroid), the one whose turns by
// test_angles_rad move the points least (the largest mean of
// axial_asymmetry_m over the turns is the figure). points_W: 3 x n, n >= 4;
// for a closed surface (mesh vertices), whose centroid lies on the axis.
struct SymmetryAxis {
  Eigen::Vector3d point_W = Eigen::Vector3d::Zero();  // on the axis: the centroid (m)
  Eigen::Vector3d axis_W = Eigen::Vector3d::UnitZ();  // unit
  double asymmetry_m = 0.0;   // the largest axial_asymmetry_m over the test turns (m)
};
SymmetryAxis find_symmetry_axis(const Eigen::Matrix3Xd& points_W,
                                const std::vector<double>& test_angles_rad = {0.7853981633974483, 1.5707963267948966,
                                                                              2.356194490366197, 3.141592653589793});

// The end pose of a body of revolution whose EIF region (the environment
// contact: the nib of a marker on the board, the bottom of a bottle on the
// table) lies at one end of its axis. Neither the functional map nor ICP of
// two small contact patches fixes its tilt well (a nib has no face) nor its
// azimuth about the axis (every azimuth is a symmetry), so:
//  - the new axis, pointed at the new EIF centroid, is turned onto the demo
//    axis at its end pose (pointed at the demo EIF centroid, moved by M_e);
//  - the EIF centroid's foot on the new axis goes to the demo's (moved);
//  - of the azimuths about the axis, the one that turns the end-effector
//    goal T X_WG_grasp nearest to the demo's task pose x_e (closed form:
//    maximise tr(R_e^T R_alpha M)), so that the rebuilt task path
//    x'_i = g x_i is moved, not turned (g = x_eff^n x_e* without rotation
//    when the grasp sits on the new object as on the demo's).
// T maps the object at its scan pose to its end pose (W). used = false (and a
// reason in note) when an EIF centroid is not near an end of its axis
// (farther from the axis than end_cone_ratio x its distance along it from
// the centroid): the caller keeps its general alignment.
struct AxialEndPose {
  bool used = false;
  DualQuaternion T;
  double tilt_rad = 0.0;       // the turn that aligned the axes
  double azimuth_rad = 0.0;    // the chosen turn about the aligned axis
  double residual_rad = 0.0;   // angle between T X_WG_grasp and x_e after it
  std::string note;
};
AxialEndPose axial_end_pose(const SymmetryAxis& demo_axis, const Eigen::Vector3d& demo_eif_centroid_W,
                            const DualQuaternion& M_e, const SymmetryAxis& new_axis,
                            const Eigen::Vector3d& new_eif_centroid_W, const DualQuaternion& X_WG_grasp,
                            const DualQuaternion& x_e, double end_cone_ratio = 0.5);

// axial_end_pose when both point sets (the demo mesh's vertices at its scan
// pose, the new object's; 3 x n each) are bodies of revolution:
// find_symmetry_axis within tolerance_m. Else used = false, the figures in note.
AxialEndPose symmetric_end_pose(const Eigen::Matrix3Xd& demo_points_W, const Eigen::Vector3d& demo_eif_centroid_W,
                                const DualQuaternion& M_e, const Eigen::Matrix3Xd& new_points_W,
                                const Eigen::Vector3d& new_eif_centroid_W, const DualQuaternion& X_WG_grasp,
                                const DualQuaternion& x_e, double tolerance_m);

}  // namespace gift
