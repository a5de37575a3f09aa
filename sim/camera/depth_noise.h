// A structured-light depth sensor's errors, applied to an exact depth image.
//
// Modelled after an Ensenso N35 class stereo sensor (values chosen, not
// measured; every one is an option):
//  - range: depth outside [min_range_m, max_range_m] is invalid (0);
//  - grazing dropouts: a surface whose normal makes more than grazing_max_deg
//    with the viewing ray is not reconstructed (the Ensenso loses surfaces
//    seen under less than ~30 deg, i.e. normal-vs-ray above ~60 deg);
//    normals come from the exact depth (cross product of neighbour points);
//  - discontinuity dropouts: pixels within edge_radius_px of a depth jump
//    larger than edge_jump_m are invalid (stereo matching fails at edges);
//  - noise: z += N(0, sigma(z)^2), sigma(z) = sigma_a_m + sigma_b_per_m z^2
//    (triangulation error grows with z^2);
//  - quantisation: z is rounded to a multiple of quantum_m.
// Deterministic: the same image, options and seed give the same result.
#pragma once

#include <cstdint>

#include "gift/robot/depth_image.h"

namespace sim {

struct DepthNoiseOptions {
  bool enabled = true;            // false: the image is left exact
  double sigma_a_m = 0.0003;      // m, constant part of sigma(z)
  double sigma_b_per_m = 0.0015;  // 1/m, sigma(z) = a + b z^2 (0.68 mm at 0.5 m, 1.8 mm at 1 m)
  double quantum_m = 0.0002;      // m, depth step; 0 = none
  double grazing_max_deg = 60.0;  // deg between surface normal and viewing ray; above = dropout
  double edge_jump_m = 0.02;      // m, depth jump between 4-neighbours that marks an edge
  int edge_radius_px = 1;         // px, band around an edge that drops out
  double min_range_m = 0.2;       // m
  double max_range_m = 2.0;       // m
  std::uint64_t seed = 1;         // random stream
};

// sigma(z) of the options, m.
double depth_sigma_m(const DepthNoiseOptions& o, double z_m);

// Applies the model in place. `stream` selects an independent random stream
// for the same seed (e.g. the frame number). Throws gift::InputError on
// inconsistent options or an image whose size does not match its intrinsics.
void apply_depth_noise(gift::DepthImage& image, const DepthNoiseOptions& options,
                       std::uint64_t stream = 0);

}  // namespace sim
