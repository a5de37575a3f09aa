// Scoring a scan against the truth (oracle_scan): which detected object is
// which true object, and how far their surfaces are apart.
#pragma once

#include <string>
#include <vector>

#include "gift/perception/scene_scan.h"

namespace sim {

struct ScanEvaluationOptions {
  // A detected object matches a true one when their pose origins (volume
  // centroids) are within this distance (m); pairs are taken greedily,
  // closest first, each object at most once.
  double max_match_distance_m = 0.04;
  int samples_per_mesh = 5000;  // surface samples per mesh and direction
  std::uint64_t seed = 1;
};

struct MatchedObject {
  int detected = -1;               // index into the detected scan's objects
  int truth = -1;                  // index into the truth scan's objects
  std::string truth_label;
  double centroid_error_m = 0.0;
  double chamfer_mean_m = 0.0;     // symmetric, this pair's samples
  double chamfer_p95_m = 0.0;
  Eigen::Vector3d size_detected_m = Eigen::Vector3d::Zero();
  Eigen::Vector3d size_true_m = Eigen::Vector3d::Zero();
};

struct ScanEvaluation {
  int objects_present = 0;         // truth objects
  int objects_detected = 0;        // detected objects (matched or not)
  int objects_matched = 0;
  int spurious = 0;                // detected, matching no true object
  int missed = 0;                  // true, matched by no detection
  std::vector<std::string> missed_labels;
  std::vector<MatchedObject> matches;
  // Pooled over every matched pair's samples (both directions), metres;
  // NaN when nothing matched.
  double chamfer_mean_m = 0.0;
  double chamfer_p95_m = 0.0;
};

ScanEvaluation evaluate_scan(const gift::SceneScan& detected, const gift::SceneScan& truth,
                             const ScanEvaluationOptions& options = {});

}  // namespace sim
