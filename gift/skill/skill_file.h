// The skill file: versioned JSON plus the demo mesh and its basis beside it.
//
//   SKILL.json            {"format": "gift skill", "version": 1, "name", "shape",
//                          "scenario", "perception", "demo_object", "X_WO",
//                          "mesh_file", "basis_file", "parameters": {...},
//                          "contact": {"segment", "index", "X_WG", "width_m",
//                                      "fingers_W": [[x,y,z],[x,y,z]], "approach_W"},
//                          "table_plane_W": [a,b,c,d],
//                          "segments": [{"name", "start_event", "poses": [[t,x,y,z,qw,qx,qy,qz],...],
//                                        "gripper_width_m": [...]}, ...],
//                          "functions": [{"name", "kind": "rif"|"eif", "point_W", "normal_W",
//                                         "segment", "pose_index", "values": [...]}, ...]}
//   <mesh_file>  (OBJ, 17 digits, W frame)   <basis_file>  (gift/spectral/basis_io.h)
// Poses are "x y z qw qx qy qz" as numbers (m, unit quaternion, Hamilton).
//
// Loading is strict: an unknown key, a missing or mistyped field, a wrong
// format or version, a length that does not match the mesh, a missing mesh
// or basis file all throw gift::InputError naming the file and the field
// ("skill 'd4.json' field 'segments[0].poses[12]'").
#pragma once

#include <string>

#include "gift/skill/skill.h"

namespace gift {

// Writes SKILL (JSON) and the mesh and basis files named by skill.mesh_file
// and skill.basis_file (relative to SKILL's directory; set to
// "<stem>.mesh.obj" / "<stem>.basis" when empty). Checks the skill first
// (check_skill). Throws InputError if a file cannot be written.
void save_skill(Skill skill, const std::string& path);

// Reads and validates a skill file and the files beside it.
Skill load_skill(const std::string& path);

}  // namespace gift
