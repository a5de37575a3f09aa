#include "gift/mesh/mesh_io.h"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <sstream>
#include <string_view>
#include <vector>

#include <Eigen/Geometry>

#include "gift/core/error.h"

namespace gift {
namespace {

namespace fs = std::filesystem;

std::string quoted(const std::string& path) { return "mesh file '" + path + "'"; }

void check_readable(const std::string& path) {
  std::error_code ec;
  if (!fs::exists(path, ec))
    throw InputError(quoted(path), "does not exist", "check the path");
  if (!fs::is_regular_file(path, ec))
    throw InputError(quoted(path), "is not a regular file", "give a mesh file (.obj .ply .off .stl)");
}

std::string slurp(const std::string& path) {
  check_readable(path);
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(quoted(path), "cannot be opened for reading", "check its permissions");
  std::ostringstream ss;
  ss << in.rdbuf();
  if (in.bad()) throw InputError(quoted(path), "cannot be read", "check the file");
  return ss.str();
}

// Collects vertices and polygons, triangulates, and checks the result.
struct Builder {
  const std::string& path;
  const MeshReadOptions& options;
  std::vector<double> xyz;  // 3 per vertex
  std::vector<int> tri;     // 3 per face
  std::vector<int> poly;    // scratch: one polygon's corners

  void add_vertex(double x, double y, double z) {
    xyz.push_back(x);
    xyz.push_back(y);
    xyz.push_back(z);
  }
  int num_vertices() const { return int(xyz.size() / 3); }

  // `where` locates the polygon for messages ("line 12", "face 3").
  void add_polygon(const std::string& where) {
    if (poly.size() < 3)
      throw InputError(quoted(path) + " " + where,
                       "face has " + std::to_string(poly.size()) + " corners, need at least 3");
    if (poly.size() > 3 && !options.triangulate)
      throw InputError(quoted(path) + " " + where,
                       "face has " + std::to_string(poly.size()) + " corners (not a triangle)",
                       "triangulate the mesh or read it with triangulation on");
    for (size_t k = 1; k + 1 < poly.size(); ++k) {
      tri.push_back(poly[0]);
      tri.push_back(poly[k]);
      tri.push_back(poly[k + 1]);
    }
  }

  TriangleMesh finish() {
    const int nV = num_vertices();
    const int nF = int(tri.size() / 3);
    if (nF == 0)
      throw InputError(quoted(path), "has no faces (" + std::to_string(nV) + " vertices)",
                       "a point cloud is not a mesh: reconstruct a surface first");
    for (size_t i = 0; i < tri.size(); ++i) {
      if (tri[i] < 0 || tri[i] >= nV)
        throw InputError(quoted(path) + " face " + std::to_string(i / 3),
                         "vertex index " + std::to_string(tri[i]) + " out of range [0, " +
                             std::to_string(nV) + ")");
    }
    TriangleMesh m;
    m.V.resize(nV, 3);
    for (int v = 0; v < nV; ++v) {
      for (int c = 0; c < 3; ++c) m.V(v, c) = xyz[size_t(3 * v + c)];
      if (!options.allow_non_finite && !m.V.row(v).allFinite())
        throw InputError(quoted(path) + " vertex " + std::to_string(v),
                         "has a NaN or infinite coordinate", "repair or re-export the mesh");
    }
    m.F.resize(nF, 3);
    for (int f = 0; f < nF; ++f)
      for (int c = 0; c < 3; ++c) m.F(f, c) = tri[size_t(3 * f + c)];
    m.name = path;
    return m;
  }
};

// ---- text tokenising -------------------------------------------------------

bool is_space(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\n' || c == '\f' || c == '\v'; }

// Splits a line into whitespace-separated tokens (views into the line).
void split(std::string_view line, std::vector<std::string_view>* out) {
  out->clear();
  size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && is_space(line[i])) ++i;
    size_t j = i;
    while (j < line.size() && !is_space(line[j])) ++j;
    if (j > i) out->push_back(line.substr(i, j - i));
    i = j;
  }
}

bool parse_double(std::string_view s, double* out) {
  // from_chars rejects a leading '+', which some writers emit.
  if (!s.empty() && s[0] == '+') s.remove_prefix(1);
  const auto r = std::from_chars(s.data(), s.data() + s.size(), *out);
  if (r.ec == std::errc() && r.ptr == s.data() + s.size()) return true;
  // nan / inf spellings (from_chars accepts "nan", "inf"); anything else fails.
  return false;
}

bool parse_long(std::string_view s, long* out) {
  if (!s.empty() && s[0] == '+') s.remove_prefix(1);
  const auto r = std::from_chars(s.data(), s.data() + s.size(), *out);
  return r.ec == std::errc() && r.ptr == s.data() + s.size();
}

// Iterates over lines with 1-based numbers.
struct LineReader {
  std::string_view text;
  size_t pos = 0;
  int number = 0;
  bool next(std::string_view* line) {
    if (pos >= text.size()) return false;
    const size_t end = text.find('\n', pos);
    const size_t stop = end == std::string_view::npos ? text.size() : end;
    *line = text.substr(pos, stop - pos);
    pos = stop + 1;
    ++number;
    return true;
  }
};

std::string at_line(int n) { return "line " + std::to_string(n); }

// ---- OBJ -------------------------------------------------------------------

TriangleMesh read_obj(const std::string& path, const MeshReadOptions& options) {
  const std::string text = slurp(path);
  Builder b{path, options, {}, {}, {}};
  LineReader lines{text};
  std::string_view line;
  std::vector<std::string_view> tok;
  while (lines.next(&line)) {
    split(line, &tok);
    if (tok.empty() || tok[0][0] == '#') continue;
    if (tok[0] == "v") {
      double x, y, z;
      if (tok.size() < 4 || !parse_double(tok[1], &x) || !parse_double(tok[2], &y) ||
          !parse_double(tok[3], &z))
        throw InputError(quoted(path) + " " + at_line(lines.number),
                         "vertex needs 3 numbers: '" + std::string(line) + "'");
      b.add_vertex(x, y, z);
    } else if (tok[0] == "f") {
      b.poly.clear();
      for (size_t k = 1; k < tok.size(); ++k) {
        const std::string_view t = tok[k].substr(0, tok[k].find('/'));  // "i/t/n" -> "i"
        long i;
        if (!parse_long(t, &i) || i == 0)
          throw InputError(quoted(path) + " " + at_line(lines.number),
                           "bad face index '" + std::string(tok[k]) + "'");
        // 1-based; negative = relative to the vertices read so far.
        b.poly.push_back(i > 0 ? int(i - 1) : int(b.num_vertices() + i));
      }
      b.add_polygon(at_line(lines.number));
    }
    // vt, vn, g, o, s, usemtl, mtllib, l, p: not needed for a surface.
  }
  return b.finish();
}

// ---- OFF -------------------------------------------------------------------

TriangleMesh read_off(const std::string& path, const MeshReadOptions& options) {
  const std::string text = slurp(path);
  Builder b{path, options, {}, {}, {}};
  LineReader lines{text};
  std::string_view line;
  std::vector<std::string_view> tok;
  // Next line with content, comments stripped.
  auto next_tokens = [&]() {
    while (lines.next(&line)) {
      const size_t hash = line.find('#');
      split(hash == std::string_view::npos ? line : line.substr(0, hash), &tok);
      if (!tok.empty()) return true;
    }
    return false;
  };
  if (!next_tokens())
    throw InputError(quoted(path), "is empty", "");
  const std::string_view head = tok[0];
  const bool off_header = head.size() >= 3 && head.substr(head.size() - 3) == "OFF";
  if (!off_header || head.find('n') != std::string_view::npos || head.find('4') != std::string_view::npos)
    throw InputError(quoted(path) + " " + at_line(lines.number),
                     "not a 3-D OFF file (header '" + std::string(head) + "')",
                     "the header must be OFF, COFF, NOFF or STOFF");
  if (tok.size() > 1 && tok[1] == "BINARY")
    throw InputError(quoted(path), "binary OFF is not supported", "convert it to ASCII OFF, OBJ or PLY");
  std::vector<std::string_view> counts(tok.begin() + 1, tok.end());
  if (counts.empty()) {
    if (!next_tokens()) throw InputError(quoted(path), "has no vertex/face counts");
    counts = tok;
  }
  long nv = -1, nf = -1;
  if (counts.size() < 2 || !parse_long(counts[0], &nv) || !parse_long(counts[1], &nf) || nv < 0 || nf < 0)
    throw InputError(quoted(path) + " " + at_line(lines.number), "bad counts line, expected 'nV nF nE'");
  for (long v = 0; v < nv; ++v) {
    double x, y, z;
    if (!next_tokens())
      throw InputError(quoted(path), "ends after " + std::to_string(v) + " of " + std::to_string(nv) + " vertices");
    if (tok.size() < 3 || !parse_double(tok[0], &x) || !parse_double(tok[1], &y) || !parse_double(tok[2], &z))
      throw InputError(quoted(path) + " " + at_line(lines.number), "vertex needs 3 numbers");
    b.add_vertex(x, y, z);
  }
  for (long f = 0; f < nf; ++f) {
    if (!next_tokens())
      throw InputError(quoted(path), "ends after " + std::to_string(f) + " of " + std::to_string(nf) + " faces");
    long n;
    if (!parse_long(tok[0], &n) || n < 0 || size_t(n) + 1 > tok.size())
      throw InputError(quoted(path) + " " + at_line(lines.number), "bad face line");
    b.poly.clear();
    for (long k = 0; k < n; ++k) {
      long i;
      if (!parse_long(tok[size_t(k + 1)], &i))
        throw InputError(quoted(path) + " " + at_line(lines.number), "bad face index");
      b.poly.push_back(int(i));
    }
    b.add_polygon(at_line(lines.number));  // trailing colour values ignored
  }
  return b.finish();
}

// ---- PLY -------------------------------------------------------------------

enum class PlyType { kInt8, kUint8, kInt16, kUint16, kInt32, kUint32, kFloat32, kFloat64 };

bool ply_type(std::string_view s, PlyType* t) {
  static const std::pair<const char*, PlyType> kNames[] = {
      {"char", PlyType::kInt8},     {"int8", PlyType::kInt8},       {"uchar", PlyType::kUint8},
      {"uint8", PlyType::kUint8},   {"short", PlyType::kInt16},     {"int16", PlyType::kInt16},
      {"ushort", PlyType::kUint16}, {"uint16", PlyType::kUint16},   {"int", PlyType::kInt32},
      {"int32", PlyType::kInt32},   {"uint", PlyType::kUint32},     {"uint32", PlyType::kUint32},
      {"float", PlyType::kFloat32}, {"float32", PlyType::kFloat32}, {"double", PlyType::kFloat64},
      {"float64", PlyType::kFloat64}};
  for (const auto& [name, type] : kNames)
    if (s == name) {
      *t = type;
      return true;
    }
  return false;
}

size_t ply_size(PlyType t) {
  switch (t) {
    case PlyType::kInt8: case PlyType::kUint8: return 1;
    case PlyType::kInt16: case PlyType::kUint16: return 2;
    case PlyType::kInt32: case PlyType::kUint32: case PlyType::kFloat32: return 4;
    case PlyType::kFloat64: return 8;
  }
  return 0;
}

struct PlyProperty {
  std::string name;
  bool is_list = false;
  PlyType count_type = PlyType::kUint8;
  PlyType type = PlyType::kFloat32;
};

struct PlyElement {
  std::string name;
  long count = 0;
  std::vector<PlyProperty> props;
};

// Reads values from the body: ascii tokens or binary of either byte order.
struct PlyBody {
  const std::string& path;
  std::string_view data;
  size_t pos = 0;
  enum Format { kAscii, kLittle, kBig } format = kAscii;
  std::vector<std::string_view> tokens;  // ascii only
  size_t next_token = 0;

  [[noreturn]] void truncated() const {
    throw InputError(quoted(path), "PLY data ends early or is malformed", "re-export the file");
  }

  double read(PlyType t) {
    if (format == kAscii) {
      if (next_token >= tokens.size()) truncated();
      double v;
      if (!parse_double(tokens[next_token++], &v)) truncated();
      return v;
    }
    const size_t n = ply_size(t);
    if (pos + n > data.size()) truncated();
    unsigned char buf[8];
    std::memcpy(buf, data.data() + pos, n);
    pos += n;
    const bool host_little = [] { const std::uint16_t one = 1; unsigned char c; std::memcpy(&c, &one, 1); return c == 1; }();
    if ((format == kLittle) != host_little) std::reverse(buf, buf + n);
    switch (t) {
      case PlyType::kInt8: { std::int8_t v; std::memcpy(&v, buf, 1); return v; }
      case PlyType::kUint8: { std::uint8_t v; std::memcpy(&v, buf, 1); return v; }
      case PlyType::kInt16: { std::int16_t v; std::memcpy(&v, buf, 2); return v; }
      case PlyType::kUint16: { std::uint16_t v; std::memcpy(&v, buf, 2); return v; }
      case PlyType::kInt32: { std::int32_t v; std::memcpy(&v, buf, 4); return v; }
      case PlyType::kUint32: { std::uint32_t v; std::memcpy(&v, buf, 4); return v; }
      case PlyType::kFloat32: { float v; std::memcpy(&v, buf, 4); return v; }
      case PlyType::kFloat64: { double v; std::memcpy(&v, buf, 8); return v; }
    }
    return 0;
  }
};

TriangleMesh read_ply(const std::string& path, const MeshReadOptions& options) {
  const std::string text = slurp(path);
  LineReader lines{text};
  std::string_view line;
  std::vector<std::string_view> tok;
  if (!lines.next(&line) || (split(line, &tok), tok.empty() || tok[0] != "ply"))
    throw InputError(quoted(path), "is not a PLY file (first line is not 'ply')");
  PlyBody body{path, {}, 0, PlyBody::kAscii, {}, 0};
  bool have_format = false, have_end = false;
  std::vector<PlyElement> elements;
  while (lines.next(&line)) {
    split(line, &tok);
    if (tok.empty()) continue;
    const std::string where = quoted(path) + " header " + at_line(lines.number);
    if (tok[0] == "format") {
      if (tok.size() < 2) throw InputError(where, "bad format line");
      if (tok[1] == "ascii") body.format = PlyBody::kAscii;
      else if (tok[1] == "binary_little_endian") body.format = PlyBody::kLittle;
      else if (tok[1] == "binary_big_endian") body.format = PlyBody::kBig;
      else throw InputError(where, "unknown format '" + std::string(tok[1]) + "'");
      have_format = true;
    } else if (tok[0] == "element") {
      long n;
      if (tok.size() < 3 || !parse_long(tok[2], &n) || n < 0) throw InputError(where, "bad element line");
      elements.push_back({std::string(tok[1]), n, {}});
    } else if (tok[0] == "property") {
      if (elements.empty()) throw InputError(where, "property before any element");
      PlyProperty p;
      if (tok.size() >= 5 && tok[1] == "list") {
        p.is_list = true;
        if (!ply_type(tok[2], &p.count_type) || !ply_type(tok[3], &p.type))
          throw InputError(where, "unknown property type");
        p.name = std::string(tok[4]);
      } else if (tok.size() >= 3 && tok[1] != "list") {
        if (!ply_type(tok[1], &p.type)) throw InputError(where, "unknown property type '" + std::string(tok[1]) + "'");
        p.name = std::string(tok[2]);
      } else {
        throw InputError(where, "bad property line");
      }
      elements.back().props.push_back(p);
    } else if (tok[0] == "end_header") {
      have_end = true;
      break;
    }
    // comment, obj_info: ignored.
  }
  if (!have_format || !have_end) throw InputError(quoted(path), "PLY header lacks 'format' or 'end_header'");
  body.data = std::string_view(text).substr(std::min(lines.pos, text.size()));
  if (body.format == PlyBody::kAscii) split(body.data, &body.tokens);

  Builder b{path, options, {}, {}, {}};
  bool seen_vertex = false, seen_face = false;
  for (const PlyElement& el : elements) {
    const bool is_vertex = el.name == "vertex";
    const bool is_face = el.name == "face";
    int ix = -1, iy = -1, iz = -1, iface = -1;
    for (size_t k = 0; k < el.props.size(); ++k) {
      const std::string& n = el.props[k].name;
      if (n == "x" && !el.props[k].is_list) ix = int(k);
      if (n == "y" && !el.props[k].is_list) iy = int(k);
      if (n == "z" && !el.props[k].is_list) iz = int(k);
      if ((n == "vertex_indices" || n == "vertex_index") && el.props[k].is_list) iface = int(k);
    }
    if (is_vertex && (ix < 0 || iy < 0 || iz < 0))
      throw InputError(quoted(path), "PLY vertex element lacks x, y or z");
    if (is_face && iface < 0)
      throw InputError(quoted(path), "PLY face element lacks a vertex_indices list");
    if (is_vertex) seen_vertex = true;
    if (is_face) seen_face = true;
    double xyz[3] = {0, 0, 0};
    for (long i = 0; i < el.count; ++i) {
      for (size_t k = 0; k < el.props.size(); ++k) {
        const PlyProperty& p = el.props[k];
        if (!p.is_list) {
          const double v = body.read(p.type);
          if (int(k) == ix) xyz[0] = v;
          if (int(k) == iy) xyz[1] = v;
          if (int(k) == iz) xyz[2] = v;
          continue;
        }
        const double n = body.read(p.count_type);
        if (!(n >= 0) || n > 1e6) body.truncated();
        if (is_face && int(k) == iface) b.poly.clear();
        for (long j = 0; j < long(n); ++j) {
          const double v = body.read(p.type);
          if (is_face && int(k) == iface) b.poly.push_back(int(v));
        }
        if (is_face && int(k) == iface) b.add_polygon("face " + std::to_string(i));
      }
      if (is_vertex) b.add_vertex(xyz[0], xyz[1], xyz[2]);
    }
  }
  if (!seen_vertex) throw InputError(quoted(path), "PLY file has no vertex element");
  if (!seen_face) throw InputError(quoted(path), "has no faces (PLY file has no face element)",
                                   "a point cloud is not a mesh: reconstruct a surface first");
  return b.finish();
}

// ---- writers ---------------------------------------------------------------

std::ofstream open_out(const std::string& path, bool binary) {
  std::ofstream out(path, binary ? std::ios::binary : std::ios::out);
  if (!out) throw InputError("output file '" + path + "'", "cannot be opened for writing",
                             "check that the directory exists and is writable");
  return out;
}

void finish_out(std::ofstream& out, const std::string& path) {
  out.flush();
  if (!out) throw InputError("output file '" + path + "'", "write failed", "check free disk space");
}

template <typename T>
void put(std::ostream& out, T v) {  // little-endian binary
  unsigned char buf[sizeof(T)];
  std::memcpy(buf, &v, sizeof(T));
  const std::uint16_t one = 1;
  unsigned char c;
  std::memcpy(&c, &one, 1);
  if (c != 1) std::reverse(buf, buf + sizeof(T));
  out.write(reinterpret_cast<const char*>(buf), sizeof(T));
}

void write_obj(const TriangleMesh& m, const std::string& path, const MeshWriteOptions& o) {
  std::ofstream out = open_out(path, false);
  out << std::setprecision(o.precision);
  out << "# " << m.num_vertices() << " vertices, " << m.num_faces() << " faces\n";
  for (int v = 0; v < m.num_vertices(); ++v) {
    out << "v " << m.V(v, 0) << ' ' << m.V(v, 1) << ' ' << m.V(v, 2);
    if (o.colors) {
      out << std::setprecision(6);
      for (int c = 0; c < 3; ++c) out << ' ' << (*o.colors)(v, c) / 255.0;
      out << std::setprecision(o.precision);
    }
    out << '\n';
  }
  for (int f = 0; f < m.num_faces(); ++f)
    out << "f " << m.F(f, 0) + 1 << ' ' << m.F(f, 1) + 1 << ' ' << m.F(f, 2) + 1 << '\n';
  finish_out(out, path);
}

void write_ply(const TriangleMesh& m, const std::string& path, const MeshWriteOptions& o) {
  std::ofstream out = open_out(path, o.binary_ply);
  out << "ply\nformat " << (o.binary_ply ? "binary_little_endian" : "ascii") << " 1.0\n"
      << "comment written by gift\n"
      << "element vertex " << m.num_vertices() << "\n"
      << "property double x\nproperty double y\nproperty double z\n";
  if (o.colors) out << "property uchar red\nproperty uchar green\nproperty uchar blue\n";
  out << "element face " << m.num_faces() << "\nproperty list uchar int vertex_indices\nend_header\n";
  if (o.binary_ply) {
    for (int v = 0; v < m.num_vertices(); ++v) {
      for (int c = 0; c < 3; ++c) put<double>(out, m.V(v, c));
      if (o.colors)
        for (int c = 0; c < 3; ++c) put<std::uint8_t>(out, (*o.colors)(v, c));
    }
    for (int f = 0; f < m.num_faces(); ++f) {
      put<std::uint8_t>(out, 3);
      for (int c = 0; c < 3; ++c) put<std::int32_t>(out, m.F(f, c));
    }
  } else {
    out << std::setprecision(o.precision);
    for (int v = 0; v < m.num_vertices(); ++v) {
      out << m.V(v, 0) << ' ' << m.V(v, 1) << ' ' << m.V(v, 2);
      if (o.colors)
        for (int c = 0; c < 3; ++c) out << ' ' << int((*o.colors)(v, c));
      out << '\n';
    }
    for (int f = 0; f < m.num_faces(); ++f)
      out << "3 " << m.F(f, 0) << ' ' << m.F(f, 1) << ' ' << m.F(f, 2) << '\n';
  }
  finish_out(out, path);
}

void write_off(const TriangleMesh& m, const std::string& path, const MeshWriteOptions& o) {
  std::ofstream out = open_out(path, false);
  out << std::setprecision(o.precision) << "OFF\n" << m.num_vertices() << ' ' << m.num_faces() << " 0\n";
  for (int v = 0; v < m.num_vertices(); ++v) out << m.V(v, 0) << ' ' << m.V(v, 1) << ' ' << m.V(v, 2) << '\n';
  for (int f = 0; f < m.num_faces(); ++f) out << "3 " << m.F(f, 0) << ' ' << m.F(f, 1) << ' ' << m.F(f, 2) << '\n';
  finish_out(out, path);
}

// Binary STL: 80-byte header, uint32 count, per facet normal + 3 corners
// (float32) + uint16 attribute. Coordinates are rounded to float.
void write_stl(const TriangleMesh& m, const std::string& path) {
  std::ofstream out = open_out(path, true);
  char header[80] = {};
  std::snprintf(header, sizeof header, "gift binary STL");  // must not start with "solid"
  out.write(header, 80);
  put<std::uint32_t>(out, std::uint32_t(m.num_faces()));
  for (int f = 0; f < m.num_faces(); ++f) {
    const Eigen::RowVector3d a = m.V.row(m.F(f, 0)), b = m.V.row(m.F(f, 1)), c = m.V.row(m.F(f, 2));
    Eigen::RowVector3d n = (b - a).cross(c - a);
    if (n.norm() > 0) n.normalize();
    for (int k = 0; k < 3; ++k) put<float>(out, float(n[k]));
    for (const auto* p : {&a, &b, &c})
      for (int k = 0; k < 3; ++k) put<float>(out, float((*p)[k]));
    put<std::uint16_t>(out, 0);
  }
  finish_out(out, path);
}

}  // namespace

std::string mesh_file_extension(const std::string& path) {
  std::string ext = fs::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return char(std::tolower(c)); });
  return ext;
}

TriangleMesh read_mesh(const std::string& path, const MeshReadOptions& options) {
  const std::string ext = mesh_file_extension(path);
  if (ext == ".obj") return read_obj(path, options);
  if (ext == ".off") return read_off(path, options);
  if (ext == ".ply") return read_ply(path, options);
  check_readable(path);
  return detail::read_mesh_assimp(path, options);
}

void write_mesh(const TriangleMesh& mesh, const std::string& path, const MeshWriteOptions& options) {
  const std::string ext = mesh_file_extension(path);
  if (options.colors && options.colors->rows() != mesh.num_vertices())
    throw InputError("vertex colours for '" + path + "'",
                     "have " + std::to_string(options.colors->rows()) + " rows for " +
                         std::to_string(mesh.num_vertices()) + " vertices");
  if (options.colors && ext != ".obj" && ext != ".ply")
    throw InputError("output file '" + path + "'", "vertex colours need .obj or .ply");
  if (ext == ".obj") return write_obj(mesh, path, options);
  if (ext == ".ply") return write_ply(mesh, path, options);
  if (ext == ".off") return write_off(mesh, path, options);
  if (ext == ".stl") return write_stl(mesh, path);
  throw InputError("output file '" + path + "'", "unknown mesh format '" + ext + "'",
                   "use .obj, .ply, .off or .stl");
}

void write_mesh_function(const TriangleMesh& mesh, const Eigen::VectorXd& f, const std::string& path,
                         const ColormapOptions& colors, bool binary_ply) {
  if (f.size() != mesh.num_vertices())
    throw InputError("function written to '" + path + "'",
                     "has " + std::to_string(f.size()) + " values for " + std::to_string(mesh.num_vertices()) +
                         " vertices of mesh '" + mesh.name + "'");
  const VertexColors c = colormap(f, colors);
  MeshWriteOptions o;
  o.colors = &c;
  o.binary_ply = binary_ply;
  write_mesh(mesh, path, o);
}

}  // namespace gift
