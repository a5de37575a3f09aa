// One way for every command to get its robot: in process (MuJoCo) or
// remote (a `gift sim serve` or a real-robot bridge speaking
// docs/remote-protocol.md).
//
//   sim::BackendOptions b;
//   b.scene = scene_path;                       // used by "sim" only
//   std::unique_ptr<gift::RobotInterface> robot = sim::make_robot(backend, b);
//   robot->start();
//
// backend: "sim" (default of the commands) or a ZeroMQ endpoint
// "tcp://HOST:PORT" / "ipc://PATH". A remote robot lives in the server's
// scene: the client's scene is not sent (the server was started with it).
//
// Remote-capable: everything through gift::RobotInterface (start, stop,
// state, pose and joint trajectories, wait, gripper, grasp, depth frames):
// replay; and with the server's sim extension (scored trials: the scene,
// the judge, the scan hold and the true poses server-side;
// remote_trial_world.h) imitation, scenario runs, perception; with teach
// mode and sim.teach (remote_demo.h) scenario demonstrations (`gift demo
// record`). Not remote-capable: `gift sim teach` (a waypoint file in a
// scene file); require_sim_backend() below gives such commands a clear error.
#pragma once

#include <memory>
#include <string>

#include "gift/remote/remote_robot.h"
#include "gift/robot/robot_interface.h"
#include "sim/backend/mujoco_robot.h"

namespace sim {

struct BackendOptions {
  std::string scene;                    // "sim": MJCF scene to load (required)
  MujocoRobotOptions mujoco;            // "sim" only
  gift::remote::ClientOptions remote;   // remote only: keys_dir, heartbeat, timeouts
};

// True for tcp://, ipc:// endpoints; false for "sim".
bool is_remote_backend(const std::string& backend);

// "sim": a MujocoRobot on the loaded scene; an endpoint: a connected
// gift::remote::RemoteRobot. Not started. Throws gift::InputError naming
// --backend for anything else, or naming the scene / the endpoint when
// those fail (see RemoteRobot's constructor).
std::unique_ptr<gift::RobotInterface> make_robot(const std::string& backend, const BackendOptions& options);

// For commands that cannot run remotely: throws gift::InputError naming
// --backend unless backend is "sim".
void require_sim_backend(const std::string& backend, const std::string& command);

// The scene name a remote server reports in its hello ("" if none or not remote).
std::string remote_scene(const gift::RobotInterface& robot);

}  // namespace sim
