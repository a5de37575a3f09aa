// The deterministic catalogue of generated objects: per skill category one
// demonstration object and six test objects, per distractor category six
// objects, each a different shape (profiles and proportions, not scaled
// copies), each with its own triangulation.
//
// Shapes are fixed by the catalogue; the seed changes only the
// triangulation (target vertex count in [min_vertices, max_vertices], ring
// offsets, grid jitter, cell diagonals). Same seed -> bit-identical meshes.
// Every mesh is checked with gift::validate_mesh before it is returned
// (closed, manifold, consistently oriented, one component, genus 0, no
// degenerate or duplicate vertices); a failure is a generator bug and
// throws std::logic_error.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "gift/objects/generated_object.h"

namespace gift {

struct GenerateOptions {
  std::uint64_t seed = 1;
  // Vertex budget per object: the spectral cost grows with size (200
  // eigenpairs of 2.5k vertices ~0.7 s, 10k ~2.7 s), so objects stay small;
  // 1.8k-3.4k keeps every part (a 4 mm nib, a 2 mm cup rim) a few edges wide.
  int min_vertices = 1800;
  int max_vertices = 3400;
};

// Objects of one category, the demonstration object first (skill categories).
std::vector<GeneratedObject> generate_category(ObjectCategory category,
                                               const GenerateOptions& options = {});
// All categories in all_categories() order.
std::vector<GeneratedObject> generate_all_objects(const GenerateOptions& options = {});

// The demonstration object of a skill category (generate_category(...)[0]).
GeneratedObject generate_demo_object(ObjectCategory category, const GenerateOptions& options = {});

// Throws std::logic_error naming the object unless its mesh is closed,
// manifold, consistently and outward oriented, one component, genus 0, and
// canon has one finite row per vertex inside the canonical domain.
void check_generated_object(const GeneratedObject& object);

}  // namespace gift
