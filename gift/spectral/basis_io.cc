#include "gift/spectral/basis_io.h"

#include <cstdint>
#include <cstring>
#include <fstream>
#include <iterator>
#include <vector>

#include "gift/core/error.h"

namespace gift {
namespace {

constexpr char kMagic[8] = {'G', 'I', 'F', 'T', 'L', 'B', 'B', '\0'};
constexpr uint32_t kVersion = 1;

uint64_t fnv1a(const char* data, size_t n) {
  uint64_t h = 1469598103934665603ull;
  for (size_t i = 0; i < n; ++i) {
    h ^= uint8_t(data[i]);
    h *= 1099511628211ull;
  }
  return h;
}

class Writer {
 public:
  template <typename T>
  void put(const T& v) { append(&v, sizeof(T)); }
  void append(const void* p, size_t n) {
    const char* c = static_cast<const char*>(p);
    buf.insert(buf.end(), c, c + n);
  }
  std::vector<char> buf;
};

class Reader {
 public:
  Reader(const std::vector<char>& b, const std::string& label) : buf(b), label(label) {}
  void take(void* p, size_t n) {
    if (n > buf.size() - pos) throw InputError(label, "is truncated", "recompute the basis");
    std::memcpy(p, buf.data() + pos, n);
    pos += n;
  }
  template <typename T>
  T get() {
    T v;
    take(&v, sizeof(T));
    return v;
  }
  const std::vector<char>& buf;
  std::string label;
  size_t pos = 0;
};

}  // namespace

void save_laplace_basis(const LaplaceBasis& b, const std::string& path) {
  const int64_t n = b.num_vertices(), k = b.size();
  if (b.eigenvalues.size() != k || b.mass.size() != n)
    throw InputError("basis of mesh '" + b.name + "'", "is inconsistent (sizes differ)");
  Writer w;
  w.append(kMagic, sizeof(kMagic));
  w.put(kVersion);
  w.put(n);
  w.put(k);
  w.put(b.area);
  w.put(uint64_t(b.name.size()));
  w.append(b.name.data(), b.name.size());
  w.append(b.eigenvalues.data(), sizeof(double) * k);
  w.append(b.mass.data(), sizeof(double) * n);
  w.append(b.eigenvectors.data(), sizeof(double) * n * k);
  w.put(fnv1a(w.buf.data(), w.buf.size()));
  std::ofstream out(path, std::ios::binary);
  out.write(w.buf.data(), std::streamsize(w.buf.size()));
  if (!out) throw InputError("basis file '" + path + "'", "cannot be written");
}

LaplaceBasis load_laplace_basis(const std::string& path, int expected_vertices) {
  const std::string label = "basis file '" + path + "'";
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(label, "cannot be opened", "check the path");
  const std::vector<char> buf((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  Reader r(buf, label);
  char magic[8];
  r.take(magic, 8);
  if (std::memcmp(magic, kMagic, 8) != 0)
    throw InputError(label, "is not a GIFT basis file", "give a file written by the basis cache");
  const auto version = r.get<uint32_t>();
  if (version != kVersion)
    throw InputError(label, "has version " + std::to_string(version) + ", expected 1",
                     "recompute the basis");
  const auto n = r.get<int64_t>();
  const auto k = r.get<int64_t>();
  const auto area = r.get<double>();
  const auto name_len = r.get<uint64_t>();
  if (n < 1 || k < 1 || k > n || n > (int64_t(1) << 31) || name_len > 4096 || !(area > 0.0))
    throw InputError(label, "has an invalid header", "recompute the basis");
  const size_t payload = size_t(name_len) + sizeof(double) * size_t(k + n + n * k) + 8;
  if (buf.size() - r.pos != payload) throw InputError(label, "is truncated or too long",
                                                      "recompute the basis");
  const uint64_t stored_hash = [&] {
    uint64_t h;
    std::memcpy(&h, buf.data() + buf.size() - 8, 8);
    return h;
  }();
  if (fnv1a(buf.data(), buf.size() - 8) != stored_hash)
    throw InputError(label, "is corrupt (hash mismatch)", "recompute the basis");
  LaplaceBasis b;
  b.area = area;
  b.name.resize(name_len);
  r.take(b.name.data(), name_len);
  b.eigenvalues.resize(k);
  b.mass.resize(n);
  b.eigenvectors.resize(n, k);
  r.take(b.eigenvalues.data(), sizeof(double) * k);
  r.take(b.mass.data(), sizeof(double) * n);
  r.take(b.eigenvectors.data(), sizeof(double) * n * k);
  if (expected_vertices >= 0 && n != expected_vertices)
    throw InputError(label,
                     "is for a mesh of " + std::to_string(n) + " vertices, this mesh has " +
                         std::to_string(expected_vertices),
                     "recompute the basis for this mesh");
  return b;
}

}  // namespace gift
