#include "sim/remote/robot_factory.h"

#include "gift/core/error.h"
#include "sim/world/mjcf_model.h"

namespace sim {

bool is_remote_backend(const std::string& backend) {
  return backend.rfind("tcp://", 0) == 0 || backend.rfind("ipc://", 0) == 0;
}

std::unique_ptr<gift::RobotInterface> make_robot(const std::string& backend, const BackendOptions& options) {
  if (backend == "sim") {
    if (options.scene.empty()) throw gift::InputError("--backend sim", "needs a scene", "give the scene file");
    return std::make_unique<MujocoRobot>(load_mjcf_file(options.scene), options.mujoco);
  }
  if (is_remote_backend(backend)) return std::make_unique<gift::remote::RemoteRobot>(backend, options.remote);
  throw gift::InputError("--backend '" + backend + "'", "is neither sim nor a ZeroMQ endpoint",
                         "give sim (in process) or tcp://HOST:PORT of a `gift sim serve`");
}

void require_sim_backend(const std::string& backend, const std::string& command) {
  if (backend == "sim") return;
  throw gift::InputError("--backend '" + backend + "'", command + " needs the simulator in this process",
                         "it drives MuJoCo directly (not only the robot interface); use --backend sim");
}

std::string remote_scene(const gift::RobotInterface& robot) {
  const auto* r = dynamic_cast<const gift::remote::RemoteRobot*>(&robot);
  if (!r) return "";
  return r->welcome().value("scene", std::string());
}

}  // namespace sim
