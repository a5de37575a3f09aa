#include "gift/objects/demo_regions.h"

#include <cmath>

#include "gift/core/error.h"
#include "gift/objects/ground_truth.h"

namespace gift {
namespace {

constexpr double kPi = 3.14159265358979323846;

Eigen::VectorXd pads(const GeneratedObject& o, const std::vector<Eigen::VectorXd>& canon_pads,
                     double lambda_D) {
  Eigen::VectorXd f = Eigen::VectorXd::Zero(o.mesh.num_vertices());
  for (const Eigen::VectorXd& c : canon_pads) {
    const Eigen::Vector3d q = o.mesh.V.row(vertex_at_canonical(o, c)).transpose();
    for (int i = 0; i < o.mesh.num_vertices(); ++i) {
      const double d = (o.mesh.V.row(i).transpose() - q).norm();
      f[i] = std::max(f[i], std::max(1.0 - d / lambda_D, 0.0));
    }
  }
  return f;
}

Eigen::VectorXd below(const GeneratedObject& o, double z) {
  return (o.mesh.V.col(2).array() <= z).cast<double>().matrix();
}

Eigen::VectorXd above(const GeneratedObject& o, double z) {
  return (o.mesh.V.col(2).array() >= z).cast<double>().matrix();
}

double part_middle(ObjectCategory c, const std::string& part) {
  const ProfilePart& p = profile_part(c, part);
  return 0.5 * (p.s_begin + p.s_end);
}

std::vector<Eigen::VectorXd> two_pads(double s) {
  return {Eigen::Vector2d(s, 0.5 * kPi), Eigen::Vector2d(s, 1.5 * kPi)};
}

}  // namespace

int vertex_at_canonical(const GeneratedObject& o, const Eigen::VectorXd& canon) {
  const Parametrisation par = category_info(o.category).parametrisation;
  const Eigen::MatrixXd row = canon.transpose();
  const Eigen::RowVector3d target = canonical_embedding(par, row).row(0);
  const Eigen::MatrixX3d e = canonical_embedding(o);
  Eigen::Index best = 0;
  (e.rowwise() - target).rowwise().squaredNorm().minCoeff(&best);
  return int(best);
}

std::vector<DemoFunction> demo_functions(const GeneratedObject& o, const RegionOptions& opt) {
  if (!(opt.lambda_D > 0) || !(opt.lambda_p > 0))
    throw InputError("region options", "lambda_D and lambda_p must be > 0 (metres)");
  const double lp = opt.lambda_p;
  const double z_max = o.mesh.V.col(2).maxCoeff();
  std::vector<DemoFunction> out;
  const auto table = [&](bool primary) {
    out.push_back({"eif_table", FunctionKind::kEif, primary, below(o, lp),
                   "faces on the table: z <= lambda_p"});
  };
  switch (o.category) {
    case ObjectCategory::kBlocks:
      out.push_back({"rif_grasp", FunctionKind::kRif, true,
                     pads(o, {Eigen::Vector3d(0, -1, 0), Eigen::Vector3d(0, 1, 0)}, opt.lambda_D),
                     "two finger pads on the long sides, mid-length, mid-height"});
      table(true);
      break;
    case ObjectCategory::kMarkers:
      out.push_back({"rif_grasp", FunctionKind::kRif, true,
                     pads(o, two_pads(part_middle(o.category, "body")), opt.lambda_D),
                     "two finger pads across the middle of the body"});
      out.push_back({"eif_tip", FunctionKind::kEif, true, above(o, z_max - lp),
                     "the tip touching the drawing surface: z >= z_max - lambda_p"});
      break;
    case ObjectCategory::kBottles:
      out.push_back({"rif_body", FunctionKind::kRif, true,
                     pads(o, two_pads(part_middle(o.category, "body")), opt.lambda_D),
                     "two finger pads across the middle of the body"});
      out.push_back({"rif_neck", FunctionKind::kRif, false,
                     pads(o, two_pads(part_middle(o.category, "neck")), opt.lambda_D),
                     "two finger pads across the middle of the neck"});
      table(true);
      break;
    case ObjectCategory::kButtonBoxes:
      out.push_back({"rif_button", FunctionKind::kRif, true,
                     pads(o, {Eigen::Vector3d(0, 0, 1)}, opt.lambda_D),
                     "the closed gripper on the button top centre"});
      break;
    case ObjectCategory::kCups:
    case ObjectCategory::kCans:
    case ObjectCategory::kBoxes:
      table(false);
      break;
  }
  return out;
}

std::vector<DemoFunction> ground_truth_functions(const GeneratedObject& demo,
                                                 const GeneratedObject& test,
                                                 const RegionOptions& options) {
  std::vector<DemoFunction> out = demo_functions(demo, options);
  for (DemoFunction& f : out) f.values = carry_function(demo, test, f.values);
  return out;
}

DemoFunction primary_function(const GeneratedObject& o, FunctionKind kind, const RegionOptions& opt) {
  for (DemoFunction& f : demo_functions(o, opt))
    if (f.primary && f.kind == kind) return f;
  throw InputError("object '" + o.name + "'",
                   std::string("has no primary ") + (kind == FunctionKind::kRif ? "RIF" : "EIF"),
                   "D4 (button boxes) has no EIF; distractors have none");
}

}  // namespace gift
