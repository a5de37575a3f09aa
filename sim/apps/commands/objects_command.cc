// gift objects generate --out DIR [--category C] [--seed S]
//   [--min-vertices N] [--max-vertices N] [--regions]
#include <chrono>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <memory>

#include "gift/core/error.h"
#include "gift/mesh/colormap.h"
#include "gift/mesh/mesh_geometry.h"
#include "gift/mesh/mesh_io.h"
#include "gift/objects/demo_regions.h"
#include "gift/objects/object_catalog.h"
#include "gift/objects/object_files.h"
#include "sim/apps/cli_util.h"
#include "sim/apps/commands/commands.h"

namespace gift_cli {
namespace {

struct ObjectsGenerateArgs {
  std::string out;
  std::string category;  // empty = all
  std::uint64_t seed = 1;
  int min_vertices = 1800;
  int max_vertices = 3400;
  bool regions = false;
};

// DIR/<category>/<name>.<function>.ply: the demo functions on the demo
// object, their ground truth (carried from the demo) on the test objects,
// as viridis vertex colours on [0, 1].
int write_regions(const std::vector<gift::GeneratedObject>& objects, const std::string& dir) {
  int written = 0;
  const gift::GeneratedObject* demo = nullptr;
  for (const gift::GeneratedObject& o : objects) {
    if (o.demonstration) demo = &o;
    if (!demo || demo->category != o.category) continue;
    gift::ColormapOptions range;
    range.lo = 0.0;
    range.hi = 1.0;
    for (const gift::DemoFunction& f : gift::ground_truth_functions(*demo, o)) {
      const gift::VertexColors colors = gift::colormap(f.values, range);
      gift::MeshWriteOptions w;
      w.colors = &colors;
      gift::write_mesh(o.mesh, dir + "/" + gift::category_info(o.category).name + "/" + o.name + "." +
                                   f.name + ".ply", w);
      ++written;
    }
  }
  return written;
}

void run_objects_generate(const ObjectsGenerateArgs& args) {
  gift::GenerateOptions options;
  options.seed = args.seed;
  options.min_vertices = args.min_vertices;
  options.max_vertices = args.max_vertices;
  if (options.min_vertices < 200 || options.max_vertices < options.min_vertices)
    throw gift::InputError("--min-vertices/--max-vertices", "need 200 <= min <= max");
  const auto t0 = std::chrono::steady_clock::now();
  std::vector<gift::GeneratedObject> objects;
  if (args.category.empty()) {
    objects = gift::generate_all_objects(options);
  } else {
    objects = gift::generate_category(gift::category_by_name(args.category, "--category").id, options);
  }
  const auto t1 = std::chrono::steady_clock::now();
  gift::write_generated_objects(objects, args.out);
  const auto t2 = std::chrono::steady_clock::now();
  if (args.regions) note(std::to_string(write_regions(objects, args.out)) + " region files (.ply)");

  std::printf("%-22s %-4s %5s %5s %7s %7s %7s %7s  %s\n", "name", "demo", "nV", "nF", "x_mm",
              "y_mm", "z_mm", "grip_mm", "shape");
  for (const gift::GeneratedObject& o : objects) {
    const Eigen::Vector3d e = gift::bounding_box(o.mesh).extent() * 1e3;
    std::printf("%-22s %-4s %5d %5d %7.1f %7.1f %7.1f %7s  %s\n", o.name.c_str(),
                o.demonstration ? "yes" : "", o.mesh.num_vertices(), o.mesh.num_faces(), e.x(),
                e.y(), e.z(),
                std::isnan(o.grasp_width) ? "-" : std::to_string(int(std::lround(o.grasp_width * 1e3))).c_str(),
                o.shape.c_str());
  }
  const double gen_s = std::chrono::duration<double>(t1 - t0).count();
  const double write_s = std::chrono::duration<double>(t2 - t1).count();
  note(std::to_string(objects.size()) + " objects in " + args.out + " (generate " +
       std::to_string(gen_s) + " s, write " + std::to_string(write_s) + " s)");
}

}  // namespace

void add_objects_command(CLI::App& root) {
  CLI::App* objects = root.add_subcommand("objects", "Generated category objects with ground truth");
  objects->require_subcommand(1);
  auto args = std::make_shared<ObjectsGenerateArgs>();
  CLI::App* cmd = objects->add_subcommand(
      "generate",
      "Writes the deterministic object catalogue to DIR/<category>/<name>.{obj,stl,canon.txt,xml}\n"
      "and DIR/objects.txt; prints one line per object (sizes in mm, grip = grasp width).\n"
      "The seed changes only the triangulation, never the shapes.");
  cmd->add_option("--out", args->out, "output directory")->required();
  cmd->add_option("--category", args->category,
                  "only this category (blocks, markers, bottles, button_boxes, cups, cans, boxes)");
  cmd->add_option("--seed", args->seed, "triangulation seed")->capture_default_str();
  cmd->add_option("--min-vertices", args->min_vertices, "smallest vertex budget per object")
      ->capture_default_str();
  cmd->add_option("--max-vertices", args->max_vertices, "largest vertex budget per object")
      ->capture_default_str();
  cmd->add_flag("--regions", args->regions,
                "also write <name>.<function>.ply: the demo's RIF/EIF (Table I regions) on the demo\n"
                "object and their ground truth carried to each test object, viridis on [0, 1]");
  cmd->callback([args] { run_objects_generate(*args); });
}

}  // namespace gift_cli
