#include "sim/perception/scan_evaluation.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <tuple>

#include "gift/perception/surface_sampling.h"

namespace sim {
namespace {

double percentile(std::vector<double> v, double q) {
  if (v.empty()) return std::numeric_limits<double>::quiet_NaN();
  std::sort(v.begin(), v.end());
  const double pos = q * double(v.size() - 1);
  const size_t i = size_t(std::floor(pos));
  const double f = pos - double(i);
  return i + 1 < v.size() ? v[i] * (1 - f) + v[i + 1] * f : v[i];
}

}  // namespace

ScanEvaluation evaluate_scan(const gift::SceneScan& detected, const gift::SceneScan& truth,
                             const ScanEvaluationOptions& options) {
  ScanEvaluation ev;
  ev.objects_present = int(truth.objects.size());
  ev.objects_detected = int(detected.objects.size());
  std::vector<std::tuple<double, int, int>> pairs;  // distance, detected, truth
  for (size_t i = 0; i < detected.objects.size(); ++i)
    for (size_t j = 0; j < truth.objects.size(); ++j) {
      const double d =
          (detected.objects[i].X_WO.translation() - truth.objects[j].X_WO.translation()).norm();
      if (d <= options.max_match_distance_m) pairs.emplace_back(d, int(i), int(j));
    }
  std::sort(pairs.begin(), pairs.end());
  std::vector<char> used_d(detected.objects.size(), 0), used_t(truth.objects.size(), 0);
  std::vector<double> pooled;
  for (const auto& [d, i, j] : pairs) {
    if (used_d[size_t(i)] || used_t[size_t(j)]) continue;
    used_d[size_t(i)] = used_t[size_t(j)] = 1;
    const gift::PerceivedObject& a = detected.objects[size_t(i)];
    const gift::PerceivedObject& b = truth.objects[size_t(j)];
    const Eigen::VectorXd dist =
        gift::symmetric_surface_distances(a.mesh_W, b.mesh_W, options.samples_per_mesh, options.seed);
    std::vector<double> v(dist.data(), dist.data() + dist.size());
    MatchedObject m;
    m.detected = i;
    m.truth = j;
    m.truth_label = b.label;
    m.centroid_error_m = d;
    m.chamfer_mean_m = dist.mean();
    m.chamfer_p95_m = percentile(v, 0.95);
    m.size_detected_m = a.size_m;
    m.size_true_m = b.size_m;
    ev.matches.push_back(m);
    pooled.insert(pooled.end(), v.begin(), v.end());
  }
  std::sort(ev.matches.begin(), ev.matches.end(),
            [](const MatchedObject& x, const MatchedObject& y) { return x.detected < y.detected; });
  ev.objects_matched = int(ev.matches.size());
  ev.spurious = ev.objects_detected - ev.objects_matched;
  ev.missed = ev.objects_present - ev.objects_matched;
  for (size_t j = 0; j < truth.objects.size(); ++j)
    if (!used_t[j]) ev.missed_labels.push_back(truth.objects[j].label);
  if (pooled.empty()) {
    ev.chamfer_mean_m = ev.chamfer_p95_m = std::numeric_limits<double>::quiet_NaN();
  } else {
    double sum = 0;
    for (double x : pooled) sum += x;
    ev.chamfer_mean_m = sum / double(pooled.size());
    ev.chamfer_p95_m = percentile(pooled, 0.95);
  }
  return ev;
}

}  // namespace sim
