#include "sim/world/mjcf_model.h"

#include <cstring>
#include <fstream>

#include "gift/core/error.h"

namespace sim {
namespace {

constexpr int kErrorSize = 1000;

ModelPtr wrap(mjModel* m) {
  return ModelPtr(m, [](const mjModel* p) { mj_deleteModel(const_cast<mjModel*>(p)); });
}

}  // namespace

ModelPtr load_mjcf_file(const std::string& path) {
  if (!std::ifstream(path)) {
    throw gift::InputError("MJCF '" + path + "'", "cannot be opened", "check the path");
  }
  char error[kErrorSize] = "";
  mjModel* m = mj_loadXML(path.c_str(), nullptr, error, kErrorSize);
  if (!m) {
    throw gift::InputError("MJCF '" + path + "'", std::string("MuJoCo: ") + error);
  }
  return wrap(m);
}

ModelPtr load_mjcf_string(const std::string& xml, const std::string& name) {
  // mjVFS is about 2 MB: keep it on the heap.
  auto vfs = std::make_unique<mjVFS>();
  mj_defaultVFS(vfs.get());
  if (mj_makeEmptyFileVFS(vfs.get(), name.c_str(), int(xml.size())) != 0) {
    throw gift::InputError("MJCF '" + name + "'", "does not fit MuJoCo's virtual file system");
  }
  const int index = mj_findFileVFS(vfs.get(), name.c_str());
  std::memcpy(vfs->filedata[index], xml.data(), xml.size());
  char error[kErrorSize] = "";
  mjModel* m = mj_loadXML(name.c_str(), vfs.get(), error, kErrorSize);
  mj_deleteVFS(vfs.get());
  if (!m) {
    throw gift::InputError("MJCF '" + name + "'", std::string("MuJoCo: ") + error);
  }
  return wrap(m);
}

std::string mujoco_version() {
  const int v = mj_version();  // e.g. 222 for 2.2.2
  return std::to_string(v / 100) + "." + std::to_string((v / 10) % 10) + "." +
         std::to_string(v % 10);
}

}  // namespace sim
