#include "gift/objects/object_catalog.h"

#include <cmath>
#include <functional>
#include <stdexcept>

#include "gift/mesh/mesh_geometry.h"
#include "gift/mesh/mesh_validation.h"
#include "gift/objects/box_mesher.h"
#include "gift/objects/object_random.h"
#include "gift/objects/revolution_mesher.h"

namespace gift {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double mm = 1e-3;

// Profile builder in millimetres: add(r, z, part) appends a knot reached by
// an edge of `part`.
struct Prof {
  RevolutionProfile p;
  explicit Prof(double z0 = 0.0) { p.knots.push_back({0.0, z0 * mm, true}); }
  // The knot ending the bottom disc is always sharp, so the bottom stays a
  // flat face (a ring lands exactly on its rim) and the object stands.
  Prof& add(double r, double z, int part, bool sharp = false) {
    p.knots.push_back({r * mm, z * mm, sharp || p.knots.size() == 1});
    p.edge_part.push_back(part);
    return *this;
  }
};

struct RevolutionSpec {
  std::string shape;
  RevolutionProfile profile;
  ProfileFlutes flutes;
};

struct BoxSpec {
  std::string shape;
  RoundedBoxSpec box;
};

RoundedBoxSpec box_mm(double x, double y, double z, double rh, double rv) {
  RoundedBoxSpec b;
  b.size = Eigen::Vector3d(x, y, z) * mm;
  b.rounding = Eigen::Vector3d(rh, rh, rv) * mm;
  return b;
}

// ---- D2 markers: parts bottom 0, body 1, front 2, tip 3 -------------------
std::vector<RevolutionSpec> marker_specs() {
  std::vector<RevolutionSpec> v;
  // Whiteboard marker standing on its posted cap (the step at z = 42 is the
  // cap's rim); conical front, cylindrical felt nib.
  v.push_back({"whiteboard marker, cap posted",
               Prof().add(9.2, 0, 0).add(9.2, 42, 1, true).add(8.4, 42, 1, true).add(8.4, 100, 1)
                   .add(6.0, 112, 2).add(3.2, 118, 2).add(2.2, 119, 3, true).add(2.2, 127, 3)
                   .add(1.2, 130, 3).add(0, 130, 3).p, {}});
  v.push_back({"thin fineliner marker, cap posted",
               Prof().add(6.0, 0, 0).add(6.0, 45, 1, true).add(5.2, 45, 1, true).add(5.2, 110, 1)
                   .add(2.6, 128, 2).add(1.0, 131, 3, true).add(1.0, 140, 3).add(0.6, 142, 3)
                   .add(0, 142, 3).p, {}});
  RevolutionSpec driver{"fat screwdriver, fluted handle and steel shaft",
                        Prof().add(15, 0, 0).add(16, 10, 1).add(16.5, 70, 1).add(14, 88, 1)
                            .add(5, 96, 2).add(3.5, 100, 2, true).add(3.5, 185, 2)
                            .add(3.0, 190, 3).add(1.2, 196, 3).add(0, 196, 3).p, {}};
  driver.flutes = {6, 0.10, 1, 0.0};
  v.push_back(driver);
  v.push_back({"pen with a clip-less taper and ball tip",
               Prof().add(4.8, 0, 0).add(5.0, 4, 1).add(5.0, 95, 1).add(4.6, 110, 2)
                   .add(2.8, 128, 2).add(1.2, 136, 2).add(0.7, 137, 3).add(0.5, 139, 3)
                   .add(0, 139.5, 3).p, {}});
  v.push_back({"fat highlighter with a short front",
               Prof().add(10.5, 0, 0).add(11, 3, 1).add(11, 85, 1).add(9, 95, 2).add(4.5, 105, 2)
                   .add(3.5, 106, 3, true).add(3.0, 113, 3).add(0, 113, 3).p, {}});
  RevolutionSpec precision{"precision screwdriver, 8 flutes, thin shaft",
                           Prof().add(6.5, 0, 0).add(7.5, 5, 1).add(7.5, 75, 1).add(6, 82, 1)
                               .add(2.5, 88, 2).add(1.8, 90, 2, true).add(1.8, 150, 2)
                               .add(1.2, 155, 3).add(0.5, 158, 3).add(0, 158, 3).p, {}};
  precision.flutes = {8, 0.07, 1, 0.3};
  v.push_back(precision);
  RevolutionSpec pencil{"rounded-hexagon pencil, sharpened",
                        Prof().add(3.8, 0, 0).add(4.0, 1, 1).add(4.0, 150, 1).add(3.0, 158, 2)
                            .add(1.2, 166, 2).add(0.8, 167, 3).add(0.3, 169, 3).add(0, 169.3, 3).p,
                        {}};
  pencil.flutes = {6, 0.035, 1, 0.0};
  v.push_back(pencil);
  return v;
}

// ---- D3 bottles: parts bottom 0, body 1, shoulder 2, neck 3, top 4 --------
std::vector<RevolutionSpec> bottle_specs() {
  std::vector<RevolutionSpec> v;
  v.push_back({"wine bottle: tall body, rounded shoulder, long neck, lip",
               Prof().add(30, 0, 0).add(32.5, 4, 1).add(32.5, 185, 1).add(31, 200, 2)
                   .add(22, 225, 2).add(15, 240, 2).add(14, 250, 3).add(14, 283, 3)
                   .add(15.5, 284, 3, true).add(15.5, 298, 3, true).add(14.8, 300, 4)
                   .add(0, 300, 4).p, {}});
  v.push_back({"soda bottle (PET): waisted body, conical shoulder, collar",
               Prof().add(28, 0, 0).add(31, 6, 1).add(31, 60, 1).add(28.5, 80, 1)
                   .add(28.5, 100, 1).add(31, 120, 1).add(31, 140, 1).add(26, 160, 2)
                   .add(16, 180, 2).add(12.5, 190, 3).add(12.5, 196, 3, true)
                   .add(15.5, 197, 3, true).add(15.5, 198.5, 3, true).add(13.5, 199, 3, true)
                   .add(13.5, 210, 3).add(13, 212, 4).add(0, 212, 4).p, {}});
  v.push_back({"flask: conical body, narrow neck",
               Prof().add(31, 0, 0).add(33, 3, 1).add(33, 12, 1).add(20, 95, 1)
                   .add(16, 110, 2).add(12.5, 120, 2).add(12.5, 170, 3).add(14, 172, 3)
                   .add(14, 176, 3).add(13, 178, 4).add(0, 178, 4).p, {}});
  v.push_back({"jug: bellied body, short wide neck with a lip",
               Prof().add(27, 0, 0).add(30, 6, 1).add(33, 50, 1).add(32, 100, 1)
                   .add(29, 125, 1).add(24, 140, 2).add(20, 150, 2).add(19.5, 155, 3)
                   .add(19.5, 172, 3).add(21.5, 174, 3, true).add(21.5, 180, 3)
                   .add(20.5, 182, 4).add(0, 182, 4).p, {}});
  v.push_back({"beer bottle: steep shoulder, long thin neck, crown",
               Prof().add(27, 0, 0).add(30, 4, 1).add(30, 125, 1).add(28, 140, 2)
                   .add(18, 158, 2).add(12, 170, 2).add(11.5, 180, 3).add(11.5, 218, 3)
                   .add(13.5, 220, 3, true).add(13.5, 226, 3).add(12.5, 228, 4)
                   .add(0, 228, 4).p, {}});
  v.push_back({"small water bottle: round shoulder, short neck",
               Prof().add(25, 0, 0).add(27, 5, 1).add(27, 105, 1).add(24, 122, 2)
                   .add(16, 133, 2).add(13, 137, 3).add(13, 152, 3).add(12, 154, 4)
                   .add(0, 154, 4).p, {}});
  v.push_back({"sauce bottle: body narrowing upwards, thin neck",
               Prof().add(29, 0, 0).add(31, 6, 1).add(29, 90, 1).add(26, 125, 1)
                   .add(20, 145, 2).add(12, 158, 2).add(10, 162, 3).add(10, 178, 3)
                   .add(11.5, 180, 3, true).add(11.5, 186, 3).add(10.5, 188, 4)
                   .add(0, 188, 4).p, {}});
  return v;
}

// ---- cups: parts bottom 0, outer 1, rim 2, inner 3, floor 4 ---------------
RevolutionSpec cup(const std::string& shape, double rb, double rt, double h, double t, double f) {
  Prof p;
  p.add(rb - 1.5, 0, 0).add(rb, 2, 1).add(rt, h - 1, 1).add(rt - 0.3 * t, h, 2)
      .add(rt - 0.7 * t, h, 2).add(rt - t, h - 1, 3).add(rb - t, f + 3, 3)
      .add(rb - t - 3, f, 4).add(0, f, 4);
  return {shape, p.p, {}};
}
std::vector<RevolutionSpec> cup_specs() {
  return {cup("straight mug without handle", 41, 41, 95, 5, 8),
          cup("tapered tumbler", 30, 40, 110, 3, 10),
          cup("espresso cup", 28, 32, 60, 4, 6),
          cup("wide bowl", 35, 62, 55, 4, 6),
          cup("paper cup", 27, 40, 90, 2, 5),
          cup("lab beaker", 35, 35, 80, 2.5, 4)};
}

// ---- cans: parts bottom 0, side 1, top 2 ----------------------------------
RevolutionSpec can(const std::string& shape, double r, double h, double neck) {
  Prof p(4.0);  // concave bottom: the centre is 4 mm above the standing ring
  p.add(r - 6, 1, 0).add(r - 4, 0, 0, true).add(r, 4, 1).add(r, h - 4 - neck, 1)
      .add(r - neck, h - 3, 1).add(r - neck - 0.5, h, 2, true).add(r - neck - 2, h, 2, true)
      .add(r - neck - 2.5, h - 2.5, 2).add(0, h - 2.5, 2);
  return {shape, p.p, {}};
}
std::vector<RevolutionSpec> can_specs() {
  return {can("soda can", 33, 122, 6), can("tuna can", 43, 38, 1.5),
          can("tall energy-drink can", 26.5, 168, 4), can("food can", 37.5, 110, 1.5),
          can("paint tin", 50, 95, 2), can("small paste can", 27, 52, 1.5)};
}

// ---- D1 blocks ---------------------------------------------------------------
std::vector<BoxSpec> block_specs() {
  std::vector<BoxSpec> v;
  v.push_back({"kitchen sponge", box_mm(100, 60, 35, 6, 4)});
  BoxSpec tall{"tall tapered sponge", box_mm(120, 55, 45, 4, 3)};
  tall.box.top_scale = 0.85;
  v.push_back(tall);
  BoxSpec soap{"bar of soap: large rounding, pillowed top", box_mm(85, 50, 28, 18, 9)};
  soap.box.rounding.y() = 15 * mm;
  soap.box.top_bulge = 3 * mm;
  v.push_back(soap);
  BoxSpec layered{"two-layer scouring sponge (groove between layers)", box_mm(140, 62, 30, 3, 2.5)};
  layered.box.groove_depth = 0.04;
  layered.box.groove_height = 0.3;
  layered.box.groove_sigma = 1.5 * mm;
  v.push_back(layered);
  BoxSpec pillow{"pillowed foam block", box_mm(70, 45, 40, 8, 6)};
  pillow.box.top_bulge = 5 * mm;
  v.push_back(pillow);
  BoxSpec eraser{"flat tapered eraser", box_mm(95, 40, 20, 3, 2)};
  eraser.box.top_scale = 0.92;
  v.push_back(eraser);
  v.push_back({"chunky rounded block", box_mm(110, 58, 50, 12, 8)});
  return v;
}

// ---- D4 button boxes ---------------------------------------------------------
BoxSpec button_box(const std::string& shape, double x, double y, double z, double rh, double rv,
                   double radius, double height, double blend, double dome) {
  BoxSpec b{shape, box_mm(x, y, z, rh, rv)};
  b.box.button_radius = radius * mm;
  b.box.button_height = height * mm;
  b.box.button_blend = blend * mm;
  b.box.button_dome = dome * mm;
  return b;
}
std::vector<BoxSpec> button_box_specs() {
  return {button_box("control box with a cylindrical button", 120, 90, 50, 5, 4, 18, 10, 4, 0),
          button_box("square box, small button", 90, 90, 60, 6, 5, 14, 8, 3, 0),
          button_box("long flat box, large button", 150, 100, 45, 4, 4, 22, 12, 5, 0),
          button_box("tall narrow box, small low button", 100, 70, 70, 8, 6, 12, 7, 3, 0),
          button_box("wide low box, domed button", 130, 110, 40, 3, 3, 25, 9, 5, 3),
          button_box("small box, tall button", 80, 65, 55, 10, 8, 13, 14, 4, 0),
          button_box("long rounded box, flat domed button", 160, 90, 60, 15, 10, 20, 6, 4, 2)};
}

// ---- distractor boxes ----------------------------------------------------------
std::vector<BoxSpec> box_specs() {
  return {{"tea box", box_mm(90, 60, 120, 2, 2)},     {"cereal box", box_mm(140, 55, 190, 2.5, 2.5)},
          {"matchbox", box_mm(55, 36, 16, 1.5, 1.5)}, {"cube box", box_mm(60, 60, 60, 3, 3)},
          {"flat box", box_mm(150, 100, 30, 2, 2)},   {"tall narrow box", box_mm(50, 50, 150, 2.5, 2.5)}};
}

std::string instance_name(const CategoryInfo& c, std::size_t i, bool has_demo) {
  if (has_demo && i == 0) return c.name + "_demo";
  const std::size_t k = has_demo ? i : i + 1;
  return c.name + (k < 10 ? "_0" : "_") + std::to_string(k);
}

int target_vertices(const GenerateOptions& o, ObjectCategory c, std::size_t i) {
  ObjectRandom rng(o.seed, 100 + std::uint64_t(c), i);
  return rng.integer(o.min_vertices, o.max_vertices);
}

// Largest diameter (m) over vertices whose s lies in the named parts.
double max_diameter(const GeneratedObject& o, const std::vector<std::string>& parts) {
  double d = 0.0;
  for (const std::string& name : parts) {
    const ProfilePart& p = profile_part(o.category, name);
    for (int i = 0; i < o.mesh.num_vertices(); ++i)
      if (o.canon(i, 0) >= p.s_begin && o.canon(i, 0) <= p.s_end)
        d = std::max(d, 2.0 * o.mesh.V.row(i).head<2>().norm());
  }
  return d;
}

}  // namespace

void check_generated_object(const GeneratedObject& o) {
  const MeshReport r = validate_mesh(o.mesh);
  std::vector<std::string> problems = r.problems();
  if (!r.is_closed()) problems.push_back(std::to_string(r.boundary_edges) + " boundary edges");
  if (r.inconsistent_orientation_edges > 0)
    problems.push_back(std::to_string(r.inconsistent_orientation_edges) + " inconsistently oriented edges");
  if (r.duplicate_vertices > 0) problems.push_back(std::to_string(r.duplicate_vertices) + " duplicate vertices");
  if (r.euler_characteristic != 2)
    problems.push_back("Euler characteristic " + std::to_string(r.euler_characteristic) + " (not genus 0)");
  if (!(signed_volume(o.mesh) > 0)) problems.push_back("non-positive volume (inward faces)");
  const int cols = category_info(o.category).parametrisation == Parametrisation::kRevolution ? 2 : 3;
  if (o.canon.rows() != o.mesh.num_vertices() || o.canon.cols() != cols || !o.canon.allFinite())
    problems.push_back("canonical coordinates missing or not finite");
  else if (cols == 2 && (o.canon.col(0).minCoeff() < 0 || o.canon.col(0).maxCoeff() > 1 ||
                         o.canon.col(1).minCoeff() < 0 || o.canon.col(1).maxCoeff() >= 2 * kPi))
    problems.push_back("(s, phi) outside [0, 1] x [0, 2 pi)");
  else if (cols == 3 && ((o.canon.rowwise().lpNorm<Eigen::Infinity>().array() - 1.0).abs() > 1e-12).any())
    problems.push_back("(u, v, w) not on the unit cube surface");
  if (o.mesh.V.col(2).minCoeff() < -1e-12) problems.push_back("vertices below the table (z < 0)");
  if (!problems.empty()) {
    std::string text;
    for (const std::string& p : problems) text += (text.empty() ? "" : ", ") + p;
    throw std::logic_error("generated object '" + o.name + "' fails validation: " + text);
  }
}

std::vector<GeneratedObject> generate_category(ObjectCategory category, const GenerateOptions& options) {
  if (options.min_vertices < 200 || options.max_vertices < options.min_vertices)
    throw std::invalid_argument("generate_category: need 200 <= min_vertices <= max_vertices");
  const CategoryInfo& info = category_info(category);
  const bool has_demo = !info.skill.empty();
  std::vector<GeneratedObject> out;
  const auto finish = [&](GeneratedObject o) {
    o.category = category;
    o.mesh.name = o.name;
    if (category == ObjectCategory::kBlocks)
      o.grasp_width = o.mesh.V.col(1).maxCoeff() - o.mesh.V.col(1).minCoeff();
    else if (category == ObjectCategory::kMarkers)
      o.grasp_width = max_diameter(o, {"body"});
    else if (category == ObjectCategory::kBottles)
      o.grasp_width = max_diameter(o, {"body", "neck"});
    check_generated_object(o);
    out.push_back(std::move(o));
  };

  if (info.parametrisation == Parametrisation::kRevolution) {
    std::vector<RevolutionSpec> specs;
    if (category == ObjectCategory::kMarkers) specs = marker_specs();
    else if (category == ObjectCategory::kBottles) specs = bottle_specs();
    else if (category == ObjectCategory::kCups) specs = cup_specs();
    else specs = can_specs();
    for (std::size_t i = 0; i < specs.size(); ++i) {
      RevolutionMeshOptions mo;
      mo.target_vertices = target_vertices(options, category, i);
      mo.seed = ObjectRandom(options.seed, 200 + std::uint64_t(category), i).next();
      const int want = mo.target_vertices;
      RevolutionMesh m = mesh_revolution(specs[i].profile, info.parts, specs[i].flutes, mo);
      // The area-based edge length misses thin parts; correct the budget once.
      if (std::abs(m.mesh.num_vertices() - want) > 0.05 * want) {
        mo.target_vertices = int(std::lround(double(want) * want / m.mesh.num_vertices()));
        m = mesh_revolution(specs[i].profile, info.parts, specs[i].flutes, mo);
      }
      GeneratedObject o;
      o.name = instance_name(info, i, has_demo);
      o.shape = specs[i].shape;
      o.demonstration = has_demo && i == 0;
      o.mesh = std::move(m.mesh);
      o.canon = std::move(m.canon);
      finish(std::move(o));
    }
  } else {
    std::vector<BoxSpec> specs;
    if (category == ObjectCategory::kBlocks) specs = block_specs();
    else if (category == ObjectCategory::kButtonBoxes) specs = button_box_specs();
    else specs = box_specs();
    for (std::size_t i = 0; i < specs.size(); ++i) {
      BoxMeshOptions mo;
      mo.target_vertices = target_vertices(options, category, i);
      mo.seed = ObjectRandom(options.seed, 200 + std::uint64_t(category), i).next();
      const int want = mo.target_vertices;
      BoxMesh m = mesh_rounded_box(specs[i].box, mo);
      // The box-area estimate ignores rounding; correct the budget once.
      if (std::abs(m.mesh.num_vertices() - want) > 0.05 * want) {
        mo.target_vertices = int(std::lround(double(want) * want / m.mesh.num_vertices()));
        m = mesh_rounded_box(specs[i].box, mo);
      }
      GeneratedObject o;
      o.name = instance_name(info, i, has_demo);
      o.shape = specs[i].shape;
      o.demonstration = has_demo && i == 0;
      o.mesh = std::move(m.mesh);
      o.canon = std::move(m.canon);
      finish(std::move(o));
    }
  }
  return out;
}

std::vector<GeneratedObject> generate_all_objects(const GenerateOptions& options) {
  std::vector<GeneratedObject> all;
  for (const CategoryInfo& c : all_categories())
    for (GeneratedObject& o : generate_category(c.id, options)) all.push_back(std::move(o));
  return all;
}

GeneratedObject generate_demo_object(ObjectCategory category, const GenerateOptions& options) {
  if (category_info(category).skill.empty())
    throw std::invalid_argument("generate_demo_object: distractor categories have no demonstration");
  return generate_category(category, options).front();
}

}  // namespace gift
