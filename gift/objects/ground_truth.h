// Ground-truth correspondence between generated objects of one category,
// from their canonical coordinates (generated_object.h), and the category's
// symmetries for a symmetry-aware error.
//
// All maps work on the canonical embedding E (nV x 3, canonical_embedding):
// revolution categories on the unit sphere (s -> polar angle pi s), box
// categories on the unit cube surface. Nearest neighbours use a k-d tree
// (nanoflann), O(nV log nV).
#pragma once

#include <vector>

#include <Eigen/Core>

#include "gift/objects/generated_object.h"

namespace gift {

// For each dst vertex, the src vertex whose canonical embedding is nearest
// to S * E_dst(v) (S = identity: plain ground truth; S = a category
// symmetry: the ground truth composed with that symmetry). nV_dst entries.
// Throws gift::InputError if the categories differ or S is not 3x3
// orthogonal.
Eigen::VectorXi ground_truth_map(const GeneratedObject& src, const GeneratedObject& dst,
                                 const Eigen::Matrix3d& symmetry = Eigen::Matrix3d::Identity());

// The ground-truth transfer of a per-vertex function f (nV_src) to dst
// (nV_dst): g(v) = f(ground_truth_map(src, dst, S)(v)), i.e. nearest
// canonical neighbour (piecewise constant, exact at coinciding canonical
// points; the vertex spacing, ~2-4 mm, bounds the positional error). This is
// the ground truth of Table I: the demo's RIF/EIF carried to a test object.
Eigen::VectorXd carry_function(const GeneratedObject& src, const GeneratedObject& dst,
                               const Eigen::VectorXd& f,
                               const Eigen::Matrix3d& symmetry = Eigen::Matrix3d::Identity());

// The transfer up to the category's symmetries: g(v) = max over S in
// category_symmetries(src.category, rotation_samples) of
// carry_function(src, dst, f, S)(v). A function that is a region (values in
// [0, 1]) becomes the union of its symmetric copies: a bottle's two pads at
// phi = pi/2, 3 pi/2 become the band at their height (every turn of the pads
// about the axis is as true to the geometry, and the imitation turns a
// transferred RIF about the axis: gift/pipeline/axial_symmetry.h), a
// block's pads on its long sides stay where they are. The skill judge's
// ground-truth region (sim/scenario/skill_judge.h). Throws as carry_function.
Eigen::VectorXd carry_function_up_to_symmetry(const GeneratedObject& src, const GeneratedObject& dst,
                                              const Eigen::VectorXd& f, int rotation_samples = 72);

// Canonical coordinates for another mesh of the same physical object given
// in the object frame O (a remeshed copy, a mesh reconstructed from depth
// images and moved into O with the known pose): each vertex takes the canon
// row of the nearest vertex of `reference` in 3-D (m). For a revolution
// category phi is then replaced by the vertex's own angle atan2(y, x) (exact
// for the category's bodies of revolution), except on the axis. Returns a
// GeneratedObject with mesh = mesh_O and the reference's category and name
// (+ "_from_" + mesh_O.name). Nearest in 3-D: on walls thinner than the
// vertex spacing (a 2 mm cup rim) a point may take the other side's canon.
// Throws gift::InputError for an empty mesh.
GeneratedObject with_canonical_from(const GeneratedObject& reference, const TriangleMesh& mesh_O);

// The category's symmetries as linear maps of the canonical embedding
// (identity first). Revolution: rotations about z by 2 pi k / n (k < n)
// and the same composed with the mirror y -> -y (phi -> -phi); 2n maps; the
// continuous rotation group is sampled (n = rotation_samples, default 72 =
// 5 deg, divisible by the 6 and 8 flutes of the screwdrivers). Blocks: the
// 8 maps (u, v, w) -> (+-u, +-v, +-w) (a sponge may be flipped upside
// down). Button boxes and distractor boxes: the 4 maps (+-u, +-v, w) (the
// button, resp. the table, fixes w).
std::vector<Eigen::Matrix3d> category_symmetries(ObjectCategory category, int rotation_samples = 72);

// Mean absolute difference of two functions on one mesh (Table I's MAE:
// the plain mean over vertices, as in the paper).
double mean_absolute_error(const Eigen::VectorXd& a, const Eigen::VectorXd& b);

// Symmetry-aware MAE of a transferred function g on dst against the demo
// function f on src: min over the category's symmetries S of
// MAE(g, carry_function(src, dst, f, S)). Also returns the best index.
double symmetric_mean_absolute_error(const GeneratedObject& src, const GeneratedObject& dst,
                                     const Eigen::VectorXd& f, const Eigen::VectorXd& g,
                                     int* best_symmetry = nullptr, int rotation_samples = 72);

}  // namespace gift
