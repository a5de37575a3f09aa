// Files of a generated object, under DIR/<category>/:
//   <name>.obj        mesh (object frame, metres), vertex order = canon rows
//   <name>.stl        the same mesh, binary, for MuJoCo
//   <name>.canon.txt  '#'-header (category, name, shape, demonstration,
//                     grasp_width, columns) then one line per vertex:
//                     "s phi" (revolution) or "u v w" (box), 17 digits
//   <name>.xml        MJCF model: mesh asset (<name>.stl, relative to the
//                     file) + body <name> with a freejoint and one mesh geom
//                     (mass = volume x category density; MuJoCo computes the
//                     inertia from the mesh for that mass; category friction)
// plus DIR/objects.txt, one line per object (see write_generated_objects).
#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>

#include "gift/objects/generated_object.h"

namespace gift {

struct ObjectMjcf {
  std::string asset;   // <mesh .../> element, for a scene's <asset>
  std::string body;    // <body ...> with freejoint and geom, for <worldbody>
  double volume_m3 = 0.0;
  double mass_kg = 0.0;
};

// MJCF pieces of an object for composing scenes. mesh_file is written as
// given (absolute, or relative to the scene's meshdir); p_W is the body
// position (m) of the object frame (bottom centre) in the world. Asset and
// body are named after the object, the joint "<name>_free", the geom
// "<name>_geom".
ObjectMjcf object_mjcf(const GeneratedObject& object, const std::string& mesh_file,
                       const Eigen::Vector3d& p_W = Eigen::Vector3d::Zero());

// A complete MJCF model holding just this object (mesh_file relative to it).
std::string standalone_object_mjcf(const GeneratedObject& object, const std::string& mesh_file);

// Paths written for one object.
struct ObjectFiles {
  std::string obj, stl, canon, mjcf;
};

// Writes the four files of the object under dir/<category>/ (creates the
// directories). Throws gift::InputError naming the path if it cannot write.
ObjectFiles write_generated_object(const GeneratedObject& object, const std::string& dir);

// Writes every object and dir/objects.txt: a header line then per object
// "category name demo nV nF volume_m3 mass_kg size_x size_y size_z
// grasp_width_m obj_path" (grasp width nan if none).
std::vector<ObjectFiles> write_generated_objects(const std::vector<GeneratedObject>& objects,
                                                 const std::string& dir);

void write_canonical_file(const GeneratedObject& object, const std::string& path);

// Reads <dir>/<category>/<name>.obj and .canon.txt back into an object
// (checks row counts; category from the file must match). Throws
// gift::InputError naming the file.
GeneratedObject read_generated_object(const std::string& dir, const std::string& category,
                                      const std::string& name);

// All objects of a category found in dir/<category>/ (*.canon.txt), the
// demonstration object first, then by name.
std::vector<GeneratedObject> read_generated_category(const std::string& dir,
                                                     const std::string& category);

}  // namespace gift
