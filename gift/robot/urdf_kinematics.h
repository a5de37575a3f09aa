// Forward kinematics of a serial chain read from URDF (urdfdom), for gift's
// own planning: no MuJoCo, runs unchanged against a real robot.
//
// The chain runs from a base link B to a tip link T (e.g. iiwa_link0 ->
// iiwa_flange or pg70_tcp); its actuated joints (revolute, continuous,
// prismatic) are the configuration q in chain order, fixed joints fold into
// the link transforms. Units: metres, radians.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include <Eigen/Geometry>

namespace gift {

struct UrdfJointInfo {
  std::string name;
  enum class Type { kRevolute, kContinuous, kPrismatic } type = Type::kRevolute;
  double lower = 0.0;     // rad or m (continuous: -inf)
  double upper = 0.0;     // rad or m (continuous: +inf)
  double velocity = 0.0;  // rad/s or m/s (0 = not given)
  double effort = 0.0;    // N m or N (0 = not given)
};

class UrdfKinematics {
 public:
  // Parses `path` and extracts the chain base_link -> tip_link. Throws
  // gift::InputError naming the file (parse errors, unknown links, tip not
  // below base, floating/planar joints on the chain).
  static UrdfKinematics from_file(const std::string& path, const std::string& base_link,
                                  const std::string& tip_link);
  // The same from URDF text; `name` stands for the file in errors.
  static UrdfKinematics from_string(const std::string& urdf, const std::string& base_link,
                                    const std::string& tip_link,
                                    const std::string& name = "inline.urdf");

  int dof() const { return int(joints_.size()); }
  const std::vector<UrdfJointInfo>& joints() const { return joints_; }
  const std::string& base_link() const { return base_link_; }
  const std::string& tip_link() const { return tip_link_; }
  Eigen::VectorXd lower_limits() const;  // dof
  Eigen::VectorXd upper_limits() const;  // dof

  // X_BT(q): the tip frame in the base frame. Throws InputError if
  // q.size() != dof().
  Eigen::Isometry3d forward(const Eigen::VectorXd& q) const;

  // Frames of every actuated joint, X_BJ(q) (the joint's child-side frame, whose axis is
  // axis_J), plus the tip, in chain order: dof + 1 transforms.
  std::vector<Eigen::Isometry3d> joint_frames(const Eigen::VectorXd& q) const;

  // Geometric Jacobian of the tip origin in the base frame: rows (v_B; w_B),
  // 6 x dof, so that (v, w) = J(q) qdot.
  Eigen::Matrix<double, 6, Eigen::Dynamic> jacobian(const Eigen::VectorXd& q) const;

 private:
  // One step of the chain: a fixed transform (joint origin, with any fixed
  // joints before it folded in) then a motion about/along axis (unit, in the
  // joint frame).
  struct Step {
    Eigen::Isometry3d X_PJ = Eigen::Isometry3d::Identity();
    Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();
    bool prismatic = false;
  };

  void check_q(const Eigen::VectorXd& q) const;

  std::string base_link_, tip_link_;
  std::vector<Step> steps_;               // dof
  Eigen::Isometry3d X_LT_ = Eigen::Isometry3d::Identity();  // last joint frame -> tip
  std::vector<UrdfJointInfo> joints_;     // dof
};

}  // namespace gift
