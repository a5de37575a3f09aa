// `gift demo record --backend ENDPOINT`: the demonstration recorded by a
// remote robot in teach mode (docs/remote-protocol.md "Teach mode").
//
// On a `gift sim serve --scenarios DIR --objects DIR` the person guiding
// the arm is the simulated hand of the scenario: sim.teach {scenario} makes
// the server serve the scenario's demo scene (the scan goes through it, as
// an imitation's does: capture_depth with sim.hold_objects, or sim.placed
// for the oracle) and `teach` runs the kinesthetic teacher there, the
// samples recorded at rate_hz in simulated time (the robot's clock) and
// streamed to us (teach_samples) while it runs. The recording and the skill
// are built here, from exactly what the robot sampled.
#pragma once

#include <memory>
#include <string>

#include "gift/remote/remote_robot.h"
#include "sim/pipeline/demo_record.h"

namespace sim {

// Connects, checks teach mode and the sim extension, sends sim.teach with
// the person's options (weld, gripper force and width, tail). Throws
// gift::InputError naming --backend when the server cannot (no teach mode,
// no sim extension, no --scenarios, another scenario file).
std::unique_ptr<DemoSession> make_remote_demo_session(const std::string& endpoint,
                                                      const gift::remote::ClientOptions& client,
                                                      const ScenarioSpec& spec, const TeachOptions& person);

// The teach recording -> a Demonstration (rate, source, poses, gripper
// widths, held flags, events) as the in-process teacher fills it.
Demonstration to_demonstration(const gift::remote::TeachRecording& recording, double rate_hz,
                               const std::string& scene_label);

}  // namespace sim
