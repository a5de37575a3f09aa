// The paper's demonstration regions (Table I) as per-vertex functions on a
// generated object, located through canonical coordinates so they exist on
// every instance of the category.
//
// RIF (robot interaction function, paper Sec. on demonstration):
//   f(p) = max over finger pads k of max(1 - |p - Q_k| / lambda_D, 0),
//   |.| Euclidean in the object frame (m), Q_k the pad centre: the surface
//   point (nearest vertex) at the pad's canonical coordinates.
// EIF (environment interaction function): f(p) = 1 where p lies within
//   lambda_p of the contacted plane, else 0: the table plane z = 0 for faces
//   standing on the table, the plane z = z_max touching the drawing surface
//   for a marker held tip down.
//
// Per category (pads at canonical coordinates):
//   D1 blocks      rif_grasp : pads on the two long sides, canon (0, -1, 0)
//                              and (0, +1, 0) (mid-length, mid-height)
//                  eif_table : bottom face, z <= lambda_p (wiping contact)
//   D2 markers     rif_grasp : pads at the middle of the body part,
//                              phi = pi/2 and 3 pi/2 (across y)
//                  eif_tip   : z >= z_max - lambda_p (the tip on the paper)
//   D3 bottles     rif_body  : pads at the middle of the body, phi = pi/2, 3 pi/2
//                  rif_neck  : pads at the middle of the neck, phi = pi/2, 3 pi/2
//                  eif_table : bottom, z <= lambda_p
//   D4 button box  rif_button: one pad at the button top centre, canon (0, 0, 1)
//                              (the closed gripper presses the button); no EIF
//   distractors    eif_table only (not part of Table I)
// primary marks the functions Table I scores (D3: rif_body and eif_table).
//
// Ground truth on a test object = carry_function(demo, test, f_demo)
// (ground_truth.h), NOT these functions re-evaluated on the test object
// (both are close; the first is what the issue asks for).
#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>

#include "gift/objects/generated_object.h"

namespace gift {

struct RegionOptions {
  double lambda_D = 0.02;   // m, RIF radius of each finger pad (PG70 pad ~20 mm)
  double lambda_p = 0.004;  // m, EIF distance to the contacted plane
};

enum class FunctionKind { kRif, kEif };

struct DemoFunction {
  std::string name;           // "rif_grasp", "eif_table", ...
  FunctionKind kind = FunctionKind::kRif;
  bool primary = false;       // scored in Table I
  Eigen::VectorXd values;     // nV, in [0, 1]
  std::string description;
};

std::vector<DemoFunction> demo_functions(const GeneratedObject& object,
                                         const RegionOptions& options = {});

// Table I's ground truth on a test object: every demo function of `demo`
// carried to `test` by carry_function (nearest canonical neighbour), with
// the same names, kinds and primary flags.
std::vector<DemoFunction> ground_truth_functions(const GeneratedObject& demo,
                                                 const GeneratedObject& test,
                                                 const RegionOptions& options = {});

// The primary RIF / EIF of a skill category object (throws gift::InputError
// if it has none: D4 has no EIF, distractors no RIF).
DemoFunction primary_function(const GeneratedObject& object, FunctionKind kind,
                              const RegionOptions& options = {});

// The vertex whose canonical embedding is nearest to that of canon
// (2 values for revolution, 3 for box categories).
int vertex_at_canonical(const GeneratedObject& object, const Eigen::VectorXd& canon);

}  // namespace gift
