#include "gift/grasp/oriented_cloud.h"

#include "gift/perception/surface_sampling.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <random>
#include <sstream>
#include <vector>

#include <Eigen/Geometry>

#include "gift/core/error.h"

namespace gift {
namespace {

std::string lower_ext(const std::string& path) {
  const size_t dot = path.find_last_of('.');
  if (dot == std::string::npos) return "";
  std::string e = path.substr(dot + 1);
  std::transform(e.begin(), e.end(), e.begin(), [](unsigned char c) { return char(std::tolower(c)); });
  return e;
}

std::string file_name(const std::string& path) { return "cloud '" + path + "'"; }

OrientedCloud from_rows(const std::vector<double>& v, const std::string& path) {
  const int n = int(v.size() / 6);
  OrientedCloud c;
  c.points.resize(3, n);
  c.normals.resize(3, n);
  for (int i = 0; i < n; ++i) {
    c.points.col(i) << v[6 * i], v[6 * i + 1], v[6 * i + 2];
    c.normals.col(i) << v[6 * i + 3], v[6 * i + 4], v[6 * i + 5];
    const double len = c.normals.col(i).norm();
    if (std::isfinite(len) && len > 0.0) c.normals.col(i) /= len;
  }
  return c;
}

OrientedCloud read_text(std::istream& in, const std::string& path) {
  std::vector<double> v;
  std::string line;
  int line_no = 0;
  while (std::getline(in, line)) {
    ++line_no;
    const size_t hash = line.find('#');
    if (hash != std::string::npos) line.resize(hash);
    std::istringstream s(line);
    std::vector<double> row;
    std::string tok;
    while (s >> tok) {
      char* end = nullptr;
      const double x = std::strtod(tok.c_str(), &end);
      if (end == tok.c_str() || *end != '\0')
        throw InputError(file_name(path) + " line " + std::to_string(line_no),
                         "'" + tok + "' is not a number", "one point per line: x y z nx ny nz");
      row.push_back(x);
    }
    if (row.empty()) continue;
    if (row.size() == 3)
      throw InputError(file_name(path) + " line " + std::to_string(line_no),
                       "has x y z but no normal: normals missing",
                       "one point per line: x y z nx ny nz (outward normals)");
    if (row.size() != 6)
      throw InputError(file_name(path) + " line " + std::to_string(line_no),
                       "has " + std::to_string(row.size()) + " numbers, expected 6",
                       "one point per line: x y z nx ny nz");
    v.insert(v.end(), row.begin(), row.end());
  }
  return from_rows(v, path);
}

// Size in bytes of a PLY/PCD scalar type name; 0 when unknown.
int ply_type_size(const std::string& t) {
  if (t == "char" || t == "uchar" || t == "int8" || t == "uint8") return 1;
  if (t == "short" || t == "ushort" || t == "int16" || t == "uint16") return 2;
  if (t == "int" || t == "uint" || t == "int32" || t == "uint32" || t == "float" || t == "float32") return 4;
  if (t == "double" || t == "float64") return 8;
  return 0;
}

double read_scalar(const unsigned char* p, const std::string& t, bool swap) {
  unsigned char b[8];
  const int n = ply_type_size(t);
  std::memcpy(b, p, n);
  if (swap) std::reverse(b, b + n);
  if (t == "char" || t == "int8") return double(*reinterpret_cast<int8_t*>(b));
  if (t == "uchar" || t == "uint8") return double(*reinterpret_cast<uint8_t*>(b));
  if (t == "short" || t == "int16") { int16_t v; std::memcpy(&v, b, 2); return v; }
  if (t == "ushort" || t == "uint16") { uint16_t v; std::memcpy(&v, b, 2); return v; }
  if (t == "int" || t == "int32") { int32_t v; std::memcpy(&v, b, 4); return v; }
  if (t == "uint" || t == "uint32") { uint32_t v; std::memcpy(&v, b, 4); return v; }
  if (t == "float" || t == "float32") { float v; std::memcpy(&v, b, 4); return v; }
  double v;
  std::memcpy(&v, b, 8);
  return v;
}

bool host_little_endian() {
  const uint16_t one = 1;
  unsigned char c;
  std::memcpy(&c, &one, 1);
  return c == 1;
}

OrientedCloud read_ply(std::istream& in, const std::string& path) {
  std::string line, format;
  long n_vertex = -1;
  bool in_vertex = false, vertex_seen = false, vertex_first = true;
  std::vector<std::pair<std::string, std::string>> props;  // (name, type) of the vertex element
  std::getline(in, line);
  if (line.rfind("ply", 0) != 0) throw InputError(file_name(path), "is not a PLY file (no 'ply' magic)");
  while (std::getline(in, line)) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    std::istringstream s(line);
    std::string kw;
    s >> kw;
    if (kw == "format") s >> format;
    else if (kw == "element") {
      std::string name;
      long count = 0;
      s >> name >> count;
      in_vertex = name == "vertex";
      if (in_vertex) {
        n_vertex = count;
        vertex_seen = true;
      } else if (!vertex_seen) {
        vertex_first = false;
      }
    } else if (kw == "property" && in_vertex) {
      std::string type, name;
      s >> type;
      if (type == "list") throw InputError(file_name(path), "vertex element has a list property");
      s >> name;
      if (ply_type_size(type) == 0)
        throw InputError(file_name(path), "unknown PLY property type '" + type + "'");
      props.emplace_back(name, type);
    } else if (kw == "end_header") break;
  }
  if (n_vertex < 0) throw InputError(file_name(path), "has no vertex element");
  if (!vertex_first) throw InputError(file_name(path), "vertex element is not the first element",
                                      "write the vertices first");
  const char* want[6] = {"x", "y", "z", "nx", "ny", "nz"};
  int col[6];
  for (int k = 0; k < 6; ++k) {
    col[k] = -1;
    for (size_t p = 0; p < props.size(); ++p)
      if (props[p].first == want[k]) col[k] = int(p);
    if (col[k] < 0) {
      if (k >= 3)
        throw InputError(file_name(path), "normals missing (no vertex property 'nx', 'ny', 'nz')",
                         "export the cloud with normals");
      throw InputError(file_name(path), std::string("has no vertex property '") + want[k] + "'");
    }
  }
  std::vector<double> v;
  v.reserve(6 * n_vertex);
  if (format == "ascii") {
    std::vector<double> row(props.size());
    for (long i = 0; i < n_vertex; ++i) {
      for (double& x : row)
        if (!(in >> x)) throw InputError(file_name(path), "ends before vertex " + std::to_string(i));
      for (int k = 0; k < 6; ++k) v.push_back(row[col[k]]);
    }
  } else if (format == "binary_little_endian" || format == "binary_big_endian") {
    const bool swap = (format == "binary_little_endian") != host_little_endian();
    std::vector<int> offset(props.size());
    int stride = 0;
    for (size_t p = 0; p < props.size(); ++p) {
      offset[p] = stride;
      stride += ply_type_size(props[p].second);
    }
    std::vector<unsigned char> buf(size_t(stride) * n_vertex);
    if (!in.read(reinterpret_cast<char*>(buf.data()), std::streamsize(buf.size())))
      throw InputError(file_name(path), "ends before its " + std::to_string(n_vertex) + " vertices");
    for (long i = 0; i < n_vertex; ++i)
      for (int k = 0; k < 6; ++k)
        v.push_back(read_scalar(buf.data() + size_t(i) * stride + offset[col[k]], props[col[k]].second, swap));
  } else {
    throw InputError(file_name(path), "unknown PLY format '" + format + "'");
  }
  return from_rows(v, path);
}

OrientedCloud read_pcd(std::istream& in, const std::string& path) {
  std::vector<std::string> fields, types;
  std::vector<int> sizes, counts;
  long points = -1;
  std::string data, line;
  while (std::getline(in, line)) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty() || line[0] == '#') continue;
    std::istringstream s(line);
    std::string kw, tok;
    s >> kw;
    if (kw == "FIELDS") while (s >> tok) fields.push_back(tok);
    else if (kw == "SIZE") while (s >> tok) sizes.push_back(std::stoi(tok));
    else if (kw == "TYPE") while (s >> tok) types.push_back(tok);
    else if (kw == "COUNT") while (s >> tok) counts.push_back(std::stoi(tok));
    else if (kw == "POINTS") s >> points;
    else if (kw == "DATA") {
      s >> data;
      break;
    }
  }
  if (fields.empty() || points < 0 || data.empty())
    throw InputError(file_name(path), "is not a PCD file (FIELDS, POINTS or DATA missing)");
  if (counts.empty()) counts.assign(fields.size(), 1);
  if (sizes.size() != fields.size() || types.size() != fields.size() || counts.size() != fields.size())
    throw InputError(file_name(path), "FIELDS, SIZE, TYPE and COUNT disagree in length");
  const char* want[6] = {"x", "y", "z", "normal_x", "normal_y", "normal_z"};
  // Element offsets (in values and in bytes) of every field.
  std::vector<int> first_value(fields.size()), first_byte(fields.size());
  int values = 0, stride = 0;
  for (size_t f = 0; f < fields.size(); ++f) {
    first_value[f] = values;
    first_byte[f] = stride;
    values += counts[f];
    stride += counts[f] * sizes[f];
  }
  int col[6];
  for (int k = 0; k < 6; ++k) {
    col[k] = -1;
    for (size_t f = 0; f < fields.size(); ++f)
      if (fields[f] == want[k]) col[k] = int(f);
    if (col[k] < 0) {
      if (k >= 3)
        throw InputError(file_name(path), "normals missing (no fields normal_x normal_y normal_z)",
                         "save a PointNormal cloud");
      throw InputError(file_name(path), std::string("has no field '") + want[k] + "'");
    }
  }
  std::vector<double> v;
  v.reserve(6 * points);
  if (data == "ascii") {
    std::vector<double> row(values);
    for (long i = 0; i < points; ++i) {
      for (double& x : row) {
        std::string tok;
        if (!(in >> tok)) throw InputError(file_name(path), "ends before point " + std::to_string(i));
        x = std::strtod(tok.c_str(), nullptr);
        if (tok == "nan" || tok == "NaN") x = std::nan("");
      }
      for (int k = 0; k < 6; ++k) v.push_back(row[first_value[col[k]]]);
    }
  } else if (data == "binary") {
    std::vector<unsigned char> buf(size_t(stride) * points);
    if (!in.read(reinterpret_cast<char*>(buf.data()), std::streamsize(buf.size())))
      throw InputError(file_name(path), "ends before its " + std::to_string(points) + " points");
    for (long i = 0; i < points; ++i)
      for (int k = 0; k < 6; ++k) {
        const int f = col[k];
        std::string t;
        if (types[f] == "F") t = sizes[f] == 4 ? "float" : "double";
        else if (types[f] == "I") t = sizes[f] == 1 ? "int8" : sizes[f] == 2 ? "int16" : "int32";
        else t = sizes[f] == 1 ? "uint8" : sizes[f] == 2 ? "uint16" : "uint32";
        if ((types[f] == "F" && sizes[f] != 4 && sizes[f] != 8) || (sizes[f] == 8 && types[f] != "F"))
          throw InputError(file_name(path), "field '" + fields[f] + "' has an unsupported size");
        v.push_back(read_scalar(buf.data() + size_t(i) * stride + first_byte[f], t, !host_little_endian()));
      }
  } else {
    throw InputError(file_name(path), "PCD DATA '" + data + "' is not supported",
                     "save it as ascii or binary (not binary_compressed)");
  }
  return from_rows(v, path);
}

}  // namespace

OrientedCloud read_oriented_cloud(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(file_name(path), "cannot be read", "check the path");
  const std::string ext = lower_ext(path);
  if (ext == "ply") return read_ply(in, path);
  if (ext == "pcd") return read_pcd(in, path);
  return read_text(in, path);
}

void write_oriented_cloud(const OrientedCloud& c, const std::string& path) {
  std::FILE* f = std::fopen(path.c_str(), "w");
  if (!f) throw InputError(file_name(path), "cannot be written");
  const int n = int(c.points.cols());
  if (lower_ext(path) == "ply")
    std::fprintf(f,
                 "ply\nformat ascii 1.0\nelement vertex %d\nproperty double x\nproperty double y\n"
                 "property double z\nproperty double nx\nproperty double ny\nproperty double nz\n"
                 "end_header\n",
                 n);
  for (int i = 0; i < n; ++i)
    std::fprintf(f, "%.9g %.9g %.9g %.9g %.9g %.9g\n", c.points(0, i), c.points(1, i), c.points(2, i),
                 c.normals(0, i), c.normals(1, i), c.normals(2, i));
  std::fclose(f);
}

OrientedCloud sample_oriented_cloud(const TriangleMesh& mesh, int n, std::uint64_t seed) {
  SurfaceSamples samples = sample_surface(mesh, n, seed);
  return OrientedCloud{std::move(samples.points), std::move(samples.normals)};
}

}  // namespace gift
