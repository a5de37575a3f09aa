// The object categories of the bench and their fixed per-category facts:
// parametrisation, profile parts, density, friction, the paper's skill.
//
// Skill categories match the paper's demonstrations: D1 wiping (blocks,
// sponges), D2 drawing (markers, pens, screwdrivers), D3 bottle, D4 button
// box. Distractors (cups, cans, boxes) only populate cluttered scenes and
// score the selection step.
#pragma once

#include <string>
#include <vector>

namespace gift {

enum class ObjectCategory { kBlocks, kMarkers, kBottles, kButtonBoxes, kCups, kCans, kBoxes };

enum class Parametrisation { kRevolution, kBox };

// One named part of a profile of revolution and its canonical s-interval.
struct ProfilePart {
  std::string name;  // "bottom", "body", "neck", ...
  double s_begin = 0.0;
  double s_end = 0.0;
};

struct CategoryInfo {
  ObjectCategory id;
  std::string name;          // "blocks", a directory name
  std::string skill;         // "D1".."D4", "" for distractors
  Parametrisation parametrisation;
  // Revolution only: the parts from the bottom centre (s = 0) to the top
  // centre (s = 1), contiguous, in profile order.
  std::vector<ProfilePart> parts;
  // Density (kg/m^3) of the solid enclosed by the mesh: mass = volume x
  // density. Effective values for the real object (hollow plastic, a
  // partly filled bottle), see object_category.cc.
  double density_kg_m3 = 1000.0;
  // MuJoCo geom friction: sliding, torsional, rolling.
  double friction_slide = 1.0;
  double friction_torsion = 0.005;
  double friction_roll = 0.0001;
  std::string description;
};

// All categories, skill categories first (D1..D4), then distractors.
const std::vector<CategoryInfo>& all_categories();
const CategoryInfo& category_info(ObjectCategory category);
// By name ("bottles"); throws gift::InputError naming `what` if unknown.
const CategoryInfo& category_by_name(const std::string& name, const std::string& what = "category");
// By skill ("D3"); throws gift::InputError if unknown.
const CategoryInfo& category_by_skill(const std::string& skill);

// The s-interval of a named part of a revolution category; throws
// std::logic_error if the category has no such part.
const ProfilePart& profile_part(ObjectCategory category, const std::string& part);

}  // namespace gift
