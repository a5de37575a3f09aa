#include "gift/fmap/map_evaluation.h"

#include <algorithm>
#include <limits>
#include <queue>
#include <string>

#include "gift/core/error.h"

namespace gift {

Eigen::VectorXd edge_geodesic_errors(const TriangleMesh& mesh, const std::vector<int>& predicted,
                                     const std::vector<int>& truth) {
  const int n = mesh.num_vertices();
  if (predicted.size() != truth.size())
    throw InputError("map evaluation", "predicted and true maps differ in size");
  // Adjacency (CSR) with edge lengths.
  std::vector<std::vector<std::pair<int, double>>> adj(n);
  for (int f = 0; f < mesh.num_faces(); ++f)
    for (int c = 0; c < 3; ++c) {
      const int a = mesh.F(f, c), b = mesh.F(f, (c + 1) % 3);
      const double len = (mesh.V.row(a) - mesh.V.row(b)).norm();
      adj[a].emplace_back(b, len);
      adj[b].emplace_back(a, len);
    }
  const double inf = std::numeric_limits<double>::infinity();
  std::vector<double> dist(n, inf);
  std::vector<int> touched;
  Eigen::VectorXd out(predicted.size());
  using Item = std::pair<double, int>;
  for (size_t i = 0; i < predicted.size(); ++i) {
    const int s = truth[i], t = predicted[i];
    if (s < 0 || s >= n || t < 0 || t >= n)
      throw InputError("map evaluation", "vertex index out of range for mesh '" + mesh.name + "'");
    if (s == t) {
      out[i] = 0.0;
      continue;
    }
    std::priority_queue<Item, std::vector<Item>, std::greater<Item>> heap;
    dist[s] = 0.0;
    touched.push_back(s);
    heap.emplace(0.0, s);
    double found = inf;
    while (!heap.empty()) {
      const auto [d, u] = heap.top();
      heap.pop();
      if (d > dist[u]) continue;
      if (u == t) {
        found = d;
        break;
      }
      for (const auto& [v, len] : adj[u])
        if (d + len < dist[v]) {
          if (dist[v] == inf) touched.push_back(v);
          dist[v] = d + len;
          heap.emplace(dist[v], v);
        }
    }
    out[i] = found;
    for (int v : touched) dist[v] = inf;
    touched.clear();
  }
  return out;
}

ErrorSummary summarise_errors(const Eigen::VectorXd& e) {
  ErrorSummary s;
  if (e.size() == 0) return s;
  std::vector<double> v(e.data(), e.data() + e.size());
  std::sort(v.begin(), v.end());
  const size_t n = v.size();
  s.median = n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
  s.mean = e.mean();
  s.max = v.back();
  s.exact_fraction = double(std::count(v.begin(), v.end(), 0.0)) / double(n);
  return s;
}

}  // namespace gift
