#include "gift/robot/urdf_kinematics.h"

#include <fstream>
#include <limits>
#include <sstream>

#include <urdf_parser/urdf_parser.h>

#include "gift/core/error.h"

namespace gift {
namespace {

Eigen::Isometry3d to_isometry(const urdf::Pose& p) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = Eigen::Quaterniond(p.rotation.w, p.rotation.x, p.rotation.y, p.rotation.z)
                   .normalized()
                   .toRotationMatrix();
  X.translation() = Eigen::Vector3d(p.position.x, p.position.y, p.position.z);
  return X;
}

}  // namespace

UrdfKinematics UrdfKinematics::from_file(const std::string& path, const std::string& base_link,
                                         const std::string& tip_link) {
  std::ifstream in(path);
  if (!in) throw InputError("URDF '" + path + "'", "cannot be opened", "check the path");
  std::stringstream s;
  s << in.rdbuf();
  return from_string(s.str(), base_link, tip_link, path);
}

UrdfKinematics UrdfKinematics::from_string(const std::string& urdf_text,
                                           const std::string& base_link,
                                           const std::string& tip_link, const std::string& name) {
  const std::string input = "URDF '" + name + "'";
  // urdfdom reports details through console_bridge (stderr) and returns null.
  const urdf::ModelInterfaceSharedPtr model = urdf::parseURDF(urdf_text);
  if (!model) {
    throw InputError(input, "urdfdom could not parse it (details on stderr above)",
                     "check the XML and that every joint names existing links");
  }
  if (!model->getLink(base_link)) {
    throw InputError(input, "has no link '" + base_link + "' (base link)");
  }
  const urdf::LinkConstSharedPtr tip = model->getLink(tip_link);
  if (!tip) throw InputError(input, "has no link '" + tip_link + "' (tip link)");

  // Walk up from the tip to the base, collecting joints.
  std::vector<urdf::JointConstSharedPtr> chain;
  urdf::LinkConstSharedPtr link = tip;
  while (link->name != base_link) {
    const urdf::JointConstSharedPtr j = link->parent_joint;
    if (!j) {
      throw InputError(input, "link '" + tip_link + "' is not below link '" + base_link + "'",
                       "choose a base link on the path from the root to the tip");
    }
    chain.push_back(j);
    link = model->getLink(j->parent_link_name);
  }

  UrdfKinematics k;
  k.base_link_ = base_link;
  k.tip_link_ = tip_link;
  Eigen::Isometry3d pending = Eigen::Isometry3d::Identity();  // fixed transforms so far
  for (auto it = chain.rbegin(); it != chain.rend(); ++it) {
    const urdf::Joint& j = **it;
    const Eigen::Isometry3d X_PJ = to_isometry(j.parent_to_joint_origin_transform);
    if (j.type == urdf::Joint::FIXED) {
      pending = pending * X_PJ;
      continue;
    }
    UrdfJointInfo info;
    info.name = j.name;
    switch (j.type) {
      case urdf::Joint::REVOLUTE: info.type = UrdfJointInfo::Type::kRevolute; break;
      case urdf::Joint::CONTINUOUS: info.type = UrdfJointInfo::Type::kContinuous; break;
      case urdf::Joint::PRISMATIC: info.type = UrdfJointInfo::Type::kPrismatic; break;
      default:
        throw InputError(input, "joint '" + j.name + "' is floating or planar",
                         "only revolute, continuous, prismatic and fixed joints form a chain");
    }
    if (info.type == UrdfJointInfo::Type::kContinuous) {
      info.lower = -std::numeric_limits<double>::infinity();
      info.upper = std::numeric_limits<double>::infinity();
    } else if (j.limits) {
      info.lower = j.limits->lower;
      info.upper = j.limits->upper;
    }
    if (j.limits) {
      info.velocity = j.limits->velocity;
      info.effort = j.limits->effort;
    }
    Step step;
    step.X_PJ = pending * X_PJ;
    step.axis = Eigen::Vector3d(j.axis.x, j.axis.y, j.axis.z);
    if (step.axis.norm() < 1e-12) throw InputError(input, "joint '" + j.name + "' has a zero axis");
    step.axis.normalize();
    step.prismatic = info.type == UrdfJointInfo::Type::kPrismatic;
    k.steps_.push_back(step);
    k.joints_.push_back(info);
    pending = Eigen::Isometry3d::Identity();
  }
  k.X_LT_ = pending;
  return k;
}

Eigen::VectorXd UrdfKinematics::lower_limits() const {
  Eigen::VectorXd v(dof());
  for (int i = 0; i < dof(); ++i) v[i] = joints_[i].lower;
  return v;
}

Eigen::VectorXd UrdfKinematics::upper_limits() const {
  Eigen::VectorXd v(dof());
  for (int i = 0; i < dof(); ++i) v[i] = joints_[i].upper;
  return v;
}

void UrdfKinematics::check_q(const Eigen::VectorXd& q) const {
  if (q.size() != dof()) {
    throw InputError("configuration q", "has " + std::to_string(q.size()) + " entries, chain " +
                                            base_link_ + " -> " + tip_link_ + " has " +
                                            std::to_string(dof()) + " joints");
  }
}

std::vector<Eigen::Isometry3d> UrdfKinematics::joint_frames(const Eigen::VectorXd& q) const {
  check_q(q);
  std::vector<Eigen::Isometry3d> frames;
  frames.reserve(steps_.size() + 1);
  Eigen::Isometry3d X_BL = Eigen::Isometry3d::Identity();
  for (size_t i = 0; i < steps_.size(); ++i) {
    const Step& s = steps_[i];
    X_BL = X_BL * s.X_PJ;
    if (s.prismatic) {
      X_BL.translate(s.axis * q[int(i)]);
    } else {
      X_BL.rotate(Eigen::AngleAxisd(q[int(i)], s.axis));
    }
    frames.push_back(X_BL);
  }
  frames.push_back(X_BL * X_LT_);
  return frames;
}

Eigen::Isometry3d UrdfKinematics::forward(const Eigen::VectorXd& q) const {
  return joint_frames(q).back();
}

Eigen::Matrix<double, 6, Eigen::Dynamic> UrdfKinematics::jacobian(const Eigen::VectorXd& q) const {
  const std::vector<Eigen::Isometry3d> frames = joint_frames(q);
  const Eigen::Vector3d p_BT = frames.back().translation();
  Eigen::Matrix<double, 6, Eigen::Dynamic> J(6, dof());
  for (int i = 0; i < dof(); ++i) {
    // The axis is fixed in the joint frame, so after the motion it is a_B = R_BJ axis.
    const Eigen::Vector3d a_B = frames[size_t(i)].linear() * steps_[size_t(i)].axis;
    if (steps_[size_t(i)].prismatic) {
      J.col(i) << a_B, Eigen::Vector3d::Zero();
    } else {
      J.col(i) << a_B.cross(p_BT - frames[size_t(i)].translation()), a_B;
    }
  }
  return J;
}

}  // namespace gift
