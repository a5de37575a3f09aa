// Loading MuJoCo models from MJCF, with errors that name the file.
//
// Model vs data (MuJoCo): the mjModel is immutable once loaded; per-trial
// state lives in mjData, reset between trials, never reloaded.
#pragma once

#include <memory>
#include <string>

#include <mujoco/mujoco.h>

namespace sim {

using ModelPtr = std::shared_ptr<const mjModel>;

// Loads an MJCF file. Throws gift::InputError with MuJoCo's own error text
// and the file name when the file is missing or the model is invalid.
ModelPtr load_mjcf_file(const std::string& path);

// Loads MJCF text held in memory (tests, generated scenes). `name` is the
// virtual file name used in errors and for relative includes.
ModelPtr load_mjcf_string(const std::string& xml, const std::string& name = "inline.xml");

// MuJoCo's library version as "major.minor.patch".
std::string mujoco_version();

}  // namespace sim
