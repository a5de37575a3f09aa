#include "sim/camera/depth_noise.h"

#include <cmath>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "gift/core/error.h"

namespace sim {
namespace {

// splitmix64: seeds the state and mixes (seed, stream) into independent streams.
std::uint64_t splitmix64(std::uint64_t& x) {
  std::uint64_t z = (x += 0x9E3779B97F4A7C15ULL);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
  return z ^ (z >> 31);
}

// Standard normal samples: xoshiro256** uniform bits, Box-Muller pairs.
class NormalStream {
 public:
  NormalStream(std::uint64_t seed, std::uint64_t stream) {
    std::uint64_t x = seed;
    const std::uint64_t mixed = splitmix64(x) ^ (stream * 0xD1B54A32D192ED03ULL);
    x = mixed;
    for (auto& w : s_) w = splitmix64(x);
  }
  double next() {
    if (has_spare_) {
      has_spare_ = false;
      return spare_;
    }
    // u1 in (0, 1], u2 in [0, 1): 53-bit uniforms.
    const double u1 = ((bits() >> 11) + 1) * 0x1.0p-53;
    const double u2 = (bits() >> 11) * 0x1.0p-53;
    const double rho = std::sqrt(-2.0 * std::log(u1));
    spare_ = rho * std::sin(2.0 * M_PI * u2);
    has_spare_ = true;
    return rho * std::cos(2.0 * M_PI * u2);
  }

 private:
  static std::uint64_t rotl(std::uint64_t x, int k) { return (x << k) | (x >> (64 - k)); }
  std::uint64_t bits() {
    const std::uint64_t result = rotl(s_[1] * 5, 7) * 9;
    const std::uint64_t t = s_[1] << 17;
    s_[2] ^= s_[0];
    s_[3] ^= s_[1];
    s_[1] ^= s_[2];
    s_[0] ^= s_[3];
    s_[2] ^= t;
    s_[3] = rotl(s_[3], 45);
    return result;
  }
  std::uint64_t s_[4];
  double spare_ = 0.0;
  bool has_spare_ = false;
};

void check_options(const DepthNoiseOptions& o) {
  auto bad = [](const std::string& what, const std::string& why) {
    throw gift::InputError("depth noise option '" + what + "'", why);
  };
  if (!(o.sigma_a_m >= 0)) bad("sigma_a_m", "must be >= 0");
  if (!(o.sigma_b_per_m >= 0)) bad("sigma_b_per_m", "must be >= 0");
  if (!(o.quantum_m >= 0)) bad("quantum_m", "must be >= 0");
  if (!(o.grazing_max_deg > 0 && o.grazing_max_deg <= 90)) bad("grazing_max_deg", "must be in (0, 90]");
  if (!(o.edge_jump_m > 0)) bad("edge_jump_m", "must be > 0");
  if (o.edge_radius_px < 0) bad("edge_radius_px", "must be >= 0");
  if (!(o.min_range_m >= 0 && o.max_range_m > o.min_range_m)) {
    bad("min_range_m/max_range_m", "need 0 <= min_range_m < max_range_m");
  }
}

}  // namespace

double depth_sigma_m(const DepthNoiseOptions& o, double z_m) {
  return o.sigma_a_m + o.sigma_b_per_m * z_m * z_m;
}

void apply_depth_noise(gift::DepthImage& image, const DepthNoiseOptions& o, std::uint64_t stream) {
  if (!o.enabled) return;
  check_options(o);
  const gift::CameraIntrinsics& K = image.intrinsics;
  const int W = K.width, H = K.height;
  if (W <= 0 || H <= 0 || image.depth_m.size() != size_t(W) * size_t(H) || !(K.fx > 0) ||
      !(K.fy > 0)) {
    throw gift::InputError("depth image", "size or intrinsics inconsistent (" +
                                              std::to_string(W) + " x " + std::to_string(H) +
                                              ", " + std::to_string(image.depth_m.size()) +
                                              " values)");
  }
  const std::vector<float>& z = image.depth_m;  // exact input (copied below before writing)
  auto at = [&](int u, int v) { return z[size_t(v) * W + u]; };
  // Back-projection factors: p_C(u, v) = z (xr[u], yr[v], 1).
  std::vector<double> xr(static_cast<size_t>(W)), yr(static_cast<size_t>(H));
  for (int u = 0; u < W; ++u) xr[size_t(u)] = (u - K.cx) / K.fx;
  for (int v = 0; v < H; ++v) yr[size_t(v)] = (v - K.cy) / K.fy;
  auto point = [&](int u, int v) {
    const double d = at(u, v);
    return Eigen::Vector3d(xr[size_t(u)] * d, yr[size_t(v)] * d, d);
  };

  std::vector<char> drop(z.size(), 0);
  const double cos_max = std::cos(o.grazing_max_deg * M_PI / 180.0);
  const int r = o.edge_radius_px;
  for (int v = 0; v < H; ++v) {
    for (int u = 0; u < W; ++u) {
      const float d = at(u, v);
      if (d <= 0) continue;
      // Discontinuities: a jump to a 4-neighbour (or to an invalid pixel) marks an edge;
      // the band of radius r around it drops out.
      bool edge = false;
      const int du[4] = {1, -1, 0, 0}, dv[4] = {0, 0, 1, -1};
      for (int k = 0; k < 4 && !edge; ++k) {
        const int uu = u + du[k], vv = v + dv[k];
        if (uu < 0 || vv < 0 || uu >= W || vv >= H) continue;
        const float dn = at(uu, vv);
        edge = dn <= 0 || std::fabs(dn - d) > o.edge_jump_m;
      }
      if (edge) {
        for (int vv = std::max(0, v - r); vv <= std::min(H - 1, v + r); ++vv)
          for (int uu = std::max(0, u - r); uu <= std::min(W - 1, u + r); ++uu)
            if (at(uu, vv) > 0) drop[size_t(vv) * W + uu] = 1;
        continue;
      }
      // Grazing: normal from central (or one-sided at the border) differences.
      const int u0 = u > 0 ? u - 1 : u, u1 = u < W - 1 ? u + 1 : u;
      const int v0 = v > 0 ? v - 1 : v, v1 = v < H - 1 ? v + 1 : v;
      const Eigen::Vector3d n = (point(u1, v) - point(u0, v)).cross(point(u, v1) - point(u, v0));
      const Eigen::Vector3d ray(xr[size_t(u)], yr[size_t(v)], 1.0);
      const double nn2 = n.squaredNorm();
      if (nn2 <= 0) continue;
      // |cos| < cos_max  <=>  (n . ray)^2 < cos_max^2 |n|^2 |ray|^2
      const double c = n.dot(ray);
      if (c * c < cos_max * cos_max * nn2 * ray.squaredNorm()) drop[size_t(v) * W + u] = 1;
    }
  }

  // One random stream per (seed, stream). Our own generator and Box-Muller
  // transform, so images are identical across standard libraries.
  NormalStream normal(o.seed, stream);
  std::vector<float> out(z.size(), 0.0f);
  for (size_t i = 0; i < z.size(); ++i) {
    const double d = z[i];
    if (d <= 0 || drop[i] || d < o.min_range_m || d > o.max_range_m) continue;
    double noisy = d + depth_sigma_m(o, d) * normal.next();
    if (o.quantum_m > 0) noisy = std::round(noisy / o.quantum_m) * o.quantum_m;
    if (noisy < o.min_range_m || noisy > o.max_range_m) continue;
    out[i] = float(noisy);
  }
  image.depth_m.swap(out);
}

}  // namespace sim
