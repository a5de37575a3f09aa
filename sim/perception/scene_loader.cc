#include "sim/perception/scene_loader.h"

#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>

#include "gift/core/error.h"

namespace sim {

std::string default_objects_dir() {
#ifdef GIFT_OBJECTS_DIR
  return GIFT_OBJECTS_DIR;
#else
  return "";
#endif
}

std::string substitute_objects_dir(const std::string& xml, const std::string& objects_dir,
                                   const std::string& name) {
  if (objects_dir.empty()) return xml;
  static const std::regex compiler_meshdir(R"((<compiler\b[^>]*\bmeshdir\s*=\s*")([^"]*)("))");
  std::smatch m;
  if (!std::regex_search(xml, m, compiler_meshdir)) {
    throw gift::InputError("scene '" + name + "'", "has no <compiler meshdir=\"...\"> for the objects directory",
                           "name the objects' meshes relative to one meshdir (scenes/README.md)");
  }
  std::string out = xml;
  out.replace(size_t(m.position(2)), size_t(m.length(2)), objects_dir);
  return out;
}

ModelPtr load_scene(const std::string& path, const std::string& objects_dir) {
  std::ifstream in(path);
  if (!in) throw gift::InputError("scene '" + path + "'", "cannot be opened", "check the path");
  std::stringstream text;
  text << in.rdbuf();
  const std::string xml = text.str();
  // Scenes without generated objects load as they are.
  static const std::regex has_meshdir(R"(<compiler\b[^>]*\bmeshdir\s*=)");
  const bool substitute = !objects_dir.empty() && std::regex_search(xml, has_meshdir);
  try {
    return load_mjcf_string(substitute ? substitute_objects_dir(xml, objects_dir, path) : xml, path);
  } catch (const gift::InputError& e) {
    if (substitute) {
      throw gift::InputError(e.input(), e.problem() + " (objects directory '" + objects_dir + "')",
                             "generate the objects: `gift objects generate --out " + objects_dir +
                                 "` (the build does it into <build>/objects), or pass --objects DIR");
    }
    throw;
  }
}

std::shared_ptr<const gift::UrdfKinematics> bench_arm_kinematics(const std::string& scene_path) {
  const std::filesystem::path urdf =
      std::filesystem::path(scene_path).parent_path() / ".." / "models" / "iiwa14_pg70.urdf";
  std::error_code ec;
  if (!std::filesystem::is_regular_file(urdf, ec)) return nullptr;
  return std::make_shared<const gift::UrdfKinematics>(
      gift::UrdfKinematics::from_file(urdf.string(), "iiwa_link0", "pg70_tcp"));
}

}  // namespace sim
