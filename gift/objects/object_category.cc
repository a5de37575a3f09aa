#include "gift/objects/object_category.h"

#include <stdexcept>

#include "gift/core/error.h"

namespace gift {

const std::vector<CategoryInfo>& all_categories() {
  // Densities: a damp kitchen sponge 150; a marker/pen/screwdriver is hollow
  // plastic with metal parts, 900 effective; a bottle half full of liquid in
  // glass 600; a button box is a weighted housing that must not slide when
  // pressed, 900; a ceramic cup wall 2300 (the cavity lies outside the
  // closed surface, so the volume is the wall's); a full can 1000; a packed
  // cardboard box 300. Friction: rubbery sponge 1.0, plastic 0.6, glass 0.5.
  static const std::vector<CategoryInfo> table = {
      {ObjectCategory::kBlocks, "blocks", "D1", Parametrisation::kBox, {}, 150.0, 1.0, 0.005,
       0.0001, "wiping blocks and sponges: rounded boxes of different proportions"},
      {ObjectCategory::kMarkers,
       "markers",
       "D2",
       Parametrisation::kRevolution,
       {{"bottom", 0.0, 0.05}, {"body", 0.05, 0.70}, {"front", 0.70, 0.94}, {"tip", 0.94, 1.0}},
       900.0, 0.6, 0.005, 0.0001,
       "drawing tools: markers, pens, pencils, screwdrivers (long thin bodies of revolution)"},
      {ObjectCategory::kBottles,
       "bottles",
       "D3",
       Parametrisation::kRevolution,
       {{"bottom", 0.0, 0.10},
        {"body", 0.10, 0.55},
        {"shoulder", 0.55, 0.70},
        {"neck", 0.70, 0.92},
        {"top", 0.92, 1.0}},
       600.0, 0.5, 0.005, 0.0001, "bottles: wine, soda, flask, jug, beer, water, sauce"},
      {ObjectCategory::kButtonBoxes, "button_boxes", "D4", Parametrisation::kBox, {}, 900.0, 0.8,
       0.005, 0.0001, "boxes with a raised button blended into the top face"},
      {ObjectCategory::kCups,
       "cups",
       "",
       Parametrisation::kRevolution,
       {{"bottom", 0.0, 0.12},
        {"outer", 0.12, 0.50},
        {"rim", 0.50, 0.56},
        {"inner", 0.56, 0.88},
        {"floor", 0.88, 1.0}},
       2300.0, 0.6, 0.005, 0.0001, "distractor: cups and mugs without handle (open, hollow)"},
      {ObjectCategory::kCans,
       "cans",
       "",
       Parametrisation::kRevolution,
       {{"bottom", 0.0, 0.15}, {"side", 0.15, 0.85}, {"top", 0.85, 1.0}},
       1000.0, 0.5, 0.005, 0.0001, "distractor: food and drink cans"},
      {ObjectCategory::kBoxes, "boxes", "", Parametrisation::kBox, {}, 300.0, 0.7, 0.005, 0.0001,
       "distractor: packaging boxes with small edge rounding"},
  };
  return table;
}

const CategoryInfo& category_info(ObjectCategory category) {
  for (const CategoryInfo& c : all_categories())
    if (c.id == category) return c;
  throw std::logic_error("category_info: unknown category");
}

const CategoryInfo& category_by_name(const std::string& name, const std::string& what) {
  std::string names;
  for (const CategoryInfo& c : all_categories()) {
    if (c.name == name) return c;
    names += (names.empty() ? "" : ", ") + c.name;
  }
  throw InputError(what + " '" + name + "'", "is not a known object category",
                   "use one of: " + names);
}

const CategoryInfo& category_by_skill(const std::string& skill) {
  for (const CategoryInfo& c : all_categories())
    if (!c.skill.empty() && c.skill == skill) return c;
  throw InputError("skill '" + skill + "'", "is not a known skill", "use D1, D2, D3 or D4");
}

const ProfilePart& profile_part(ObjectCategory category, const std::string& part) {
  for (const ProfilePart& p : category_info(category).parts)
    if (p.name == part) return p;
  throw std::logic_error("profile_part: category " + category_info(category).name +
                         " has no part " + part);
}

}  // namespace gift
