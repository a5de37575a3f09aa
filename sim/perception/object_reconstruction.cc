#include "sim/perception/object_reconstruction.h"

#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <sstream>

#include <Eigen/Geometry>

#include "gift/core/error.h"
#include "gift/objects/object_files.h"
#include "sim/world/mjcf_model.h"

namespace sim {

ModelPtr single_object_scene(const gift::GeneratedObject& object, const Eigen::Vector2d& position_W, double yaw_rad,
                             const std::string& source_dir_option, const std::string& model_name) {
  std::string source_dir = source_dir_option;
#ifdef GIFT_SOURCE_DIR
  if (source_dir.empty()) source_dir = GIFT_SOURCE_DIR;
#endif
  if (source_dir.empty() || !std::filesystem::exists(source_dir + "/scenes/table_world.xml")) {
    throw gift::InputError("source directory '" + source_dir + "'", "has no scenes/table_world.xml",
                           "set the options' source_dir to the project's source tree");
  }
  // The object's STL in a private directory (MuJoCo reads meshes from files).
  const std::filesystem::path tmp = std::filesystem::temp_directory_path() /
                                    ("gift_" + model_name + "_" + std::to_string(::getpid()));
  const gift::ObjectFiles files = gift::write_generated_object(object, tmp.string());
  const Eigen::Quaterniond q(Eigen::AngleAxisd(yaw_rad, Eigen::Vector3d::UnitZ()));
  const Eigen::Vector3d p(position_W.x(), position_W.y(), 0.0);
  const gift::ObjectMjcf piece = gift::object_mjcf(object, std::filesystem::absolute(files.stl).string(), p);
  std::ostringstream xml;
  xml.precision(17);
  xml << "<mujoco model=\"" << model_name << "\">\n"
      << "  <include file=\"../models/iiwa14_pg70.xml\"/>\n  <include file=\"table_world.xml\"/>\n"
      << "  <asset>" << piece.asset << "</asset>\n  <worldbody>" << piece.body << "</worldbody>\n"
      // Home configuration of models/README.md, jaws open, the object at rest.
      << "  <keyframe><key name=\"home\" ctrl=\"0 0 0 0 0 0 0 0.035 0.035\" qpos=\"0 0.3718 0 -1.3124 0 1.4574 0 "
         "0.035 0.035 "
      << p.x() << ' ' << p.y() << ' ' << p.z() << ' ' << q.w() << ' ' << q.x() << ' ' << q.y() << ' ' << q.z()
      << "\"/></keyframe>\n</mujoco>\n";
  ModelPtr model;
  try {
    model = load_mjcf_string(xml.str(), source_dir + "/scenes/" + model_name + ".xml");
  } catch (...) {
    std::filesystem::remove_all(tmp);
    throw;
  }
  std::filesystem::remove_all(tmp);
  return model;
}

ObjectReconstruction reconstruct_from_renders(const gift::GeneratedObject& object,
                                              const ObjectReconstructionOptions& options) {
  const ModelPtr model = single_object_scene(object, options.position_W, options.yaw_rad, options.source_dir,
                                             "reconstruct_" + object.name);
  const Eigen::Quaterniond q(Eigen::AngleAxisd(options.yaw_rad, Eigen::Vector3d::UnitZ()));
  const Eigen::Vector3d p(options.position_W.x(), options.position_W.y(), 0.0);

  ObjectReconstruction out;
  MujocoRobot robot(model, options.robot);
  const gift::Status started = robot.start();
  if (!started.ok()) {
    out.scan.warnings.push_back("robot start: " + started.message());
    return out;
  }
  gift::ScanOptions scan_options = options.scan;
  scan_options.views.look_at_W = p + Eigen::Vector3d(0, 0, 0.04);
  out.scan = gift::scan_scene(robot, scan_options);
  // The detection nearest to where the object stands.
  const gift::PerceivedObject* best = nullptr;
  double best_d = 0.05;  // m, horizontal distance of the pose origin from the placement
  for (const gift::PerceivedObject& o : out.scan.objects) {
    const double d = (o.X_WO.translation() - p).head<2>().norm();
    if (d < best_d) {
      best_d = d;
      best = &o;
    }
  }
  if (!best) {
    out.scan.warnings.push_back("object '" + object.name + "' not detected near its placement");
    return out;
  }
  // O = the placement frame: p_O = X_WO_placed^-1 p_W.
  const Eigen::Isometry3d X_OW = (Eigen::Translation3d(p) * q).inverse();
  out.mesh_O = best->mesh_W;
  for (int i = 0; i < out.mesh_O.num_vertices(); ++i)
    out.mesh_O.V.row(i) = (X_OW * Eigen::Vector3d(out.mesh_O.V.row(i).transpose())).transpose();
  out.mesh_O.name = object.name + " (reconstructed)";
  return out;
}

}  // namespace sim
