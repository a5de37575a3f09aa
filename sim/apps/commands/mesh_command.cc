// gift mesh check FILE [--json OUT]
// gift mesh repair FILE --out FILE [--vertices N] [--fill-holes E] ...
// gift bench mesh [--repeats N] [--json OUT]
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <unistd.h>
#include <fstream>
#include <iostream>
#include <memory>
#include <string>

#include <nlohmann/json.hpp>

#include "gift/core/error.h"
#include "gift/mesh/mesh_geometry.h"
#include "gift/mesh/mesh_generators.h"
#include "gift/mesh/mesh_io.h"
#include "gift/mesh/mesh_normalization.h"
#include "gift/mesh/mesh_repair.h"
#include "gift/mesh/mesh_validation.h"
#include "sim/apps/cli_util.h"
#include "sim/apps/commands/commands.h"

namespace gift_cli {
namespace {

nlohmann::json report_json(const gift::MeshReport& r) {
  return {{"file", r.name},
          {"vertices", r.vertices},
          {"faces", r.faces},
          {"edges", r.edges},
          {"area", r.area},
          {"bbox_diagonal", r.bbox_diagonal},
          {"euler_characteristic", r.euler_characteristic},
          {"components", r.components},
          {"boundary_loops", r.boundary_loops},
          {"boundary_edges", r.boundary_edges},
          {"non_manifold_edges", r.non_manifold_edges},
          {"non_manifold_vertices", r.non_manifold_vertices},
          {"degenerate_faces", r.degenerate_faces},
          {"duplicate_vertices", r.duplicate_vertices},
          {"unreferenced_vertices", r.unreferenced_vertices},
          {"non_finite_vertices", r.non_finite_vertices},
          {"invalid_faces", r.invalid_faces},
          {"inconsistent_orientation_edges", r.inconsistent_orientation_edges},
          {"closed", r.is_closed()},
          {"manifold", r.is_manifold()},
          {"valid_for_spectral", r.is_valid_for_spectral()},
          {"problems", r.problems()},
          {"notes", r.notes()}};
}

void write_json(const nlohmann::json& j, const std::string& path) {
  std::ofstream out(path);
  if (!out) throw gift::InputError("--json '" + path + "'", "cannot be opened for writing");
  out << j.dump(2) << '\n';
  if (!out) throw gift::InputError("--json '" + path + "'", "write failed");
}

// Reads keeping NaN/Inf coordinates: check counts them, repair drops them.
gift::TriangleMesh read_for_check(const std::string& path) {
  gift::MeshReadOptions o;
  o.allow_non_finite = true;
  return gift::read_mesh(path, o);
}

struct CheckArgs {
  std::string file;
  std::string json;
  double dup_tol = gift::ValidationOptions{}.duplicate_tolerance_rel;
};

void run_check(const CheckArgs& a) {
  gift::ValidationOptions vo;
  vo.duplicate_tolerance_rel = a.dup_tol;
  const gift::MeshReport r = gift::validate_mesh(read_for_check(a.file), vo);
  std::cout << gift::format_report(r);
  if (!a.json.empty()) write_json(report_json(r), a.json);
  if (!r.is_valid_for_spectral()) {
    std::cout << "hint: run `gift mesh repair " << a.file << " --out repaired.ply`\n";
    set_exit_code(kExitBadInput);
  }
}

struct RepairArgs {
  std::string file;
  std::string out;
  std::string json;
  int vertices = 0;
  int fill_holes = 0;
  bool keep_all = false;
  bool normalize = false;
  bool binary = false;
  double merge_tol = gift::RepairOptions{}.merge_tolerance_rel;
};

void run_repair(const RepairArgs& a) {
  using Clock = std::chrono::steady_clock;
  if (a.vertices != 0 && a.vertices < 12) throw gift::InputError("--vertices", "must be at least 12");
  if (a.fill_holes < 0) throw gift::InputError("--fill-holes", "must be >= 0");
  const std::string ext = gift::mesh_file_extension(a.out);
  if (ext != ".obj" && ext != ".ply" && ext != ".off" && ext != ".stl")
    throw gift::InputError("--out '" + a.out + "'", "unknown mesh format '" + ext + "'", "use .obj, .ply, .off or .stl");
  const gift::TriangleMesh in = read_for_check(a.file);
  const gift::MeshReport before = gift::validate_mesh(in);
  std::cout << "input: " << before.vertices << " vertices, " << before.faces << " faces"
            << (before.is_valid_for_spectral() ? " (valid)" : "") << "\n";

  gift::RepairOptions ro;
  ro.keep_largest_component = !a.keep_all;
  ro.fill_holes_max_edges = a.fill_holes;
  ro.merge_tolerance_rel = a.merge_tol;
  const auto t0 = Clock::now();
  gift::RepairResult rep = gift::repair_mesh(in, ro);
  const double repair_s = std::chrono::duration<double>(Clock::now() - t0).count();
  for (const std::string& n : rep.notes) std::cout << "repair: " << n << "\n";
  gift::TriangleMesh mesh = std::move(rep.mesh);

  double remesh_s = 0;
  if (a.vertices > 0) {
    gift::RemeshOptions mo;
    mo.target_vertices = a.vertices;
    const auto t1 = Clock::now();
    gift::RemeshResult rm = gift::remesh_to_vertex_count(mesh, mo);
    remesh_s = std::chrono::duration<double>(Clock::now() - t1).count();
    for (const std::string& n : rm.notes) std::cout << "remesh: " << n << "\n";
    mesh = std::move(rm.mesh);
  }
  if (a.normalize) {
    const gift::AreaNormalization n = gift::normalize_area(mesh);
    std::cout << "normalise: scaled by " << n.scale << " about (" << n.centroid.transpose()
              << ") to area 1\n";
  }
  mesh.name = a.out;
  gift::MeshWriteOptions wo;
  wo.binary_ply = a.binary;
  gift::write_mesh(mesh, a.out, wo);
  std::cout << "wrote " << a.out << " (" << mesh.num_vertices() << " vertices, " << mesh.num_faces()
            << " faces); repair " << repair_s << " s";
  if (a.vertices > 0) std::cout << ", remesh " << remesh_s << " s";
  std::cout << "\n";
  const gift::MeshReport after = gift::validate_mesh(mesh);
  std::cout << gift::format_report(after);
  if (!a.json.empty()) {
    nlohmann::json j = {{"input", report_json(before)}, {"output", report_json(after)},
                        {"notes", rep.notes}, {"repair_s", repair_s}, {"remesh_s", remesh_s}};
    write_json(j, a.json);
  }
  if (!after.is_valid_for_spectral()) set_exit_code(kExitBadInput);
}

// ---- gift bench mesh ----------------------------------------------------

struct BenchMeshArgs {
  int repeats = 3;
  std::string json;
};

// A UV sphere as naive exporters write it: (s+1)^2 vertices with the seam
// column and the pole rows duplicated, so it has duplicate vertices, a
// boundary along the seam and 2s zero-area pole triangles to repair.
gift::TriangleMesh naive_uv_sphere(int s) {
  gift::TriangleMesh m;
  m.V.resize((s + 1) * (s + 1), 3);
  for (int i = 0; i <= s; ++i)
    for (int j = 0; j <= s; ++j) {
      const double th = M_PI * i / s, ph = 2 * M_PI * j / s;
      m.V.row(i * (s + 1) + j) << std::sin(th) * std::cos(ph), std::sin(th) * std::sin(ph), std::cos(th);
    }
  m.F.resize(2 * s * s, 3);
  int f = 0;
  for (int i = 0; i < s; ++i)
    for (int j = 0; j < s; ++j) {
      const int a = i * (s + 1) + j, b = (i + 1) * (s + 1) + j, c = b + 1, d = a + 1;
      m.F.row(f++) << a, b, c;
      m.F.row(f++) << a, c, d;
    }
  m.name = "naive_uv_sphere(" + std::to_string(s) + ")";
  return m;
}

void run_bench_mesh(const BenchMeshArgs& a) {
  using Clock = std::chrono::steady_clock;
  if (a.repeats < 1) throw gift::InputError("--repeats", "must be at least 1");
  auto seconds = [](Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); };
  const std::string tmp = "/tmp/gift_bench_mesh_" + std::to_string(::getpid()) + ".ply";
  nlohmann::json rows = nlohmann::json::array();
  std::printf("median of %d runs, seconds; input: naive UV sphere (duplicate seam/pole vertices, degenerate pole faces)\n",
              a.repeats);
  std::printf("%8s %10s %10s %10s %10s %14s %14s\n", "input_nV", "ply_io", "validate", "repair", "repaired_nV",
              "remesh_same", "remesh_half");
  for (int s : {31, 54, 100, 173}) {  // ~1k, 3k, 10k, 30k vertices
    const gift::TriangleMesh in = naive_uv_sphere(s);
    std::vector<double> io, val, rep, same, half;
    int repaired_nv = 0, same_nv = 0, half_nv = 0;
    for (int r = 0; r < a.repeats; ++r) {
      auto t = Clock::now();
      gift::MeshWriteOptions wo;
      wo.binary_ply = true;
      gift::write_mesh(in, tmp, wo);
      (void)gift::read_mesh(tmp);
      io.push_back(seconds(t));
      t = Clock::now();
      (void)gift::validate_mesh(in);
      val.push_back(seconds(t));
      t = Clock::now();
      const gift::RepairResult fixed = gift::repair_mesh(in);
      rep.push_back(seconds(t));
      repaired_nv = fixed.mesh.num_vertices();
      gift::RemeshOptions mo;
      mo.target_vertices = repaired_nv;
      t = Clock::now();
      same_nv = gift::remesh_to_vertex_count(fixed.mesh, mo).mesh.num_vertices();
      same.push_back(seconds(t));
      mo.target_vertices = repaired_nv / 2;
      t = Clock::now();
      half_nv = gift::remesh_to_vertex_count(fixed.mesh, mo).mesh.num_vertices();
      half.push_back(seconds(t));
    }
    std::printf("%8d %10.4f %10.4f %10.4f %10d %8.3f (%5d) %8.3f (%5d)\n", in.num_vertices(), median(io),
                median(val), median(rep), repaired_nv, median(same), same_nv, median(half), half_nv);
    rows.push_back({{"input_vertices", in.num_vertices()}, {"ply_io_s", median(io)}, {"validate_s", median(val)},
                    {"repair_s", median(rep)}, {"repaired_vertices", repaired_nv},
                    {"remesh_same_s", median(same)}, {"remesh_same_vertices", same_nv},
                    {"remesh_half_s", median(half)}, {"remesh_half_vertices", half_nv}});
  }
  std::remove(tmp.c_str());
  if (!a.json.empty()) write_json({{"repeats", a.repeats}, {"rows", rows}}, a.json);
}

}  // namespace

void add_bench_mesh_command(CLI::App& bench) {
  auto a = std::make_shared<BenchMeshArgs>();
  CLI::App* cmd = bench.add_subcommand(
      "mesh",
      "Median times of binary-PLY write+read, validation, repair and remeshing (to the\n"
      "repaired vertex count and to half of it) for naive UV spheres of ~1k, 3k, 10k\n"
      "and 30k vertices.");
  cmd->add_option("--repeats", a->repeats, "runs per size (median)")->capture_default_str();
  cmd->add_option("--json", a->json, "also write the figures as JSON");
  cmd->callback([a] { run_bench_mesh(*a); });
}


void add_mesh_command(CLI::App& root) {
  CLI::App* mesh = root.add_subcommand("mesh", "Check and repair triangle meshes (.obj .ply .off .stl)");
  mesh->require_subcommand(1);

  auto c = std::make_shared<CheckArgs>();
  CLI::App* check = mesh->add_subcommand(
      "check",
      "Report what is wrong with a mesh, by name and count: non-manifold edges and\n"
      "vertices, degenerate faces, duplicate/unreferenced/NaN vertices, components,\n"
      "boundary loops, orientation. Valid for spectral use = one component, manifold,\n"
      "no degenerate faces, finite, every vertex in a face (boundaries are allowed).\n"
      "Exit 0 when valid, 2 when not (or when the file cannot be read).");
  check->add_option("file", c->file, "mesh file")->required();
  check->add_option("--json", c->json, "also write the report as JSON to this file");
  check->add_option("--dup-tol", c->dup_tol,
                    "duplicate-vertex distance as a fraction of the bounding-box diagonal")
      ->capture_default_str();
  check->callback([c] { run_check(*c); });

  auto r = std::make_shared<RepairArgs>();
  CLI::App* repair = mesh->add_subcommand(
      "repair",
      "Repair a mesh (CGAL): drop NaN/Inf and bad faces, merge duplicate vertices,\n"
      "remove degenerate and duplicate faces, split non-manifold edges/vertices, stitch\n"
      "borders, keep the largest component (by area, with a warning), orient (closed:\n"
      "outward); optionally fill small holes, remesh to N vertices (isotropic, within\n"
      "~10%), normalise the area to 1. Prints each step and the check of the result.\n"
      "The output has its own vertex numbering. Exit 0 when the result is valid for\n"
      "spectral use, 2 when not.");
  repair->add_option("file", r->file, "input mesh file")->required();
  repair->add_option("--out", r->out, "output mesh file (.obj .ply .off .stl)")->required();
  repair->add_option("--vertices", r->vertices, "remesh to about this many vertices (0 = no remeshing)")
      ->capture_default_str();
  repair->add_option("--fill-holes", r->fill_holes,
                     "fill holes whose boundary has at most this many edges (0 = none)")
      ->capture_default_str();
  repair->add_flag("--keep-all-components", r->keep_all,
                   "keep every component (the result is then not valid for spectral use)");
  repair->add_flag("--normalize-area", r->normalize, "scale the result to area 1 about its centroid");
  repair->add_flag("--binary", r->binary, "write PLY as binary little endian");
  repair->add_option("--merge-tol", r->merge_tol,
                     "merge vertices closer than this fraction of the bounding-box diagonal")
      ->capture_default_str();
  repair->add_option("--json", r->json, "write input/output reports and timings as JSON");
  repair->callback([r] { run_repair(*r); });
}

}  // namespace gift_cli
