// Scenes with additions: an MJCF file plus extra top-level elements
// (a mocap hand and its weld for teaching, a block for the benchmarks),
// without touching the file on disk.
#pragma once

#include <string>

#include "sim/world/mjcf_model.h"

namespace sim {

// Inserts `elements` (e.g. "<worldbody>...</worldbody><equality>...</equality>")
// just before the closing </mujoco> of `xml`. MJCF merges repeated sections.
// Throws gift::InputError naming `name` if there is no </mujoco>.
std::string insert_into_mjcf(const std::string& xml, const std::string& elements,
                             const std::string& name);

// Loads the MJCF file at `path` with `elements` added. The text is loaded
// under the file's own path, so its includes and assets resolve as usual;
// errors carry MuJoCo's text and the file name.
ModelPtr load_mjcf_file_with(const std::string& path, const std::string& elements);

}  // namespace sim
