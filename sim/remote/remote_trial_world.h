// The trial world (sim/pipeline/trial_world.h) of a remote robot: the
// sim-extension messages of docs/remote-protocol.md ("Sim extension") to a
// `gift sim serve`, whose server side is a sim::MujocoTrial (the same
// build_test_scene + make_judge as in process, the judge attached to the
// served robot, the free-body hold composed with the server's own hooks).
//
//   gift::remote::RemoteRobot robot(endpoint, options);
//   sim::RemoteTrialWorld world(robot, spec, "button_boxes_01", 7);  // sim.trial
//   robot.start(); ... world.hold_objects(true) ... world.verdict();
//
// Names cross the wire, never paths: the scenario is named by its file's
// stem ("d4_button"), resolved by the server under the directory it was
// started with (--scenarios), and checked against the client's file by a
// content digest (FNV-1a 64 of the YAML bytes), so both sides judge the
// same scenario.
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "gift/remote/remote_robot.h"
#include "sim/pipeline/trial_world.h"
#include "sim/scenario/scenario_spec.h"

namespace sim {

// FNV-1a 64 of a file's bytes as 16 lowercase hex digits. Throws
// gift::InputError naming the file if it cannot be read.
std::string file_digest(const std::string& path);

// A name the sim extension accepts for a scenario or an object: 1-64 of
// [A-Za-z0-9_-] (no path separator, no dot, nothing to execute).
bool is_trial_name(const std::string& name);

// PlacedPose <-> {"name", "category", "p_WO": [3], "q_WO": [4]} (raw
// doubles: JSON numbers round-trip exactly). from_json throws
// gift::remote::ProtocolError(kBadField) for a missing or non-finite value.
nlohmann::json placed_to_json(const std::vector<PlacedPose>& placed);
std::vector<PlacedPose> placed_from_json(const nlohmann::json& value);

class RemoteTrialWorld : public TrialWorld {
 public:
  // Sends sim.trial {scenario: stem of spec.file, scenario_fnv1a64, object,
  // seed}: the server rebuilds its world. Throws gift::InputError naming
  // --backend when the server has no sim extension (a real robot, a plain
  // `gift sim serve SCENE` without --scenarios) or refuses the trial.
  RemoteTrialWorld(gift::remote::RemoteRobot& robot, const ScenarioSpec& spec, const std::string& object_name,
                   unsigned seed);
  // The world the server serves now (a demo scene after sim.teach, a trial
  // it was started with): no sim.trial. Throws gift::InputError naming
  // --backend when the server has no sim extension.
  explicit RemoteTrialWorld(gift::remote::RemoteRobot& robot);

  gift::RobotInterface& robot() override { return robot_; }
  gift::Status hold_objects(bool on) override;
  std::vector<PlacedPose> placed() override;
  Verdict verdict() override;
  double time_s() override;
  // The placed objects at rest as the server built them: [{name, X_WO}].
  const nlohmann::json& resting_poses() const { return resting_; }

 private:
  // One sim-extension round trip; the reply header, or throws std::runtime_error.
  nlohmann::json ask(gift::remote::MessageType type, nlohmann::json header);
  gift::remote::RemoteRobot& robot_;
  nlohmann::json resting_;
};

}  // namespace sim
