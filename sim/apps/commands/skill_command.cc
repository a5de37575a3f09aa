// gift skill show SKILL [--json]
#include <cmath>
#include <cstdio>
#include <memory>

#include <nlohmann/json.hpp>

#include "gift/skill/skill_file.h"
#include "sim/apps/cli_util.h"
#include "sim/apps/commands/commands.h"

namespace gift_cli {
namespace {

struct SkillShowArgs {
  std::string skill;
  bool json = false;
};

std::string pose_text(const gift::DualQuaternion& X) {
  const Eigen::Vector3d p = X.translation();
  const Eigen::Quaterniond& q = X.rotation();
  char buf[160];
  std::snprintf(buf, sizeof buf, "%.4f %.4f %.4f  %.4f %.4f %.4f %.4f", p.x(), p.y(), p.z(), q.w(), q.x(), q.y(),
                q.z());
  return buf;
}

void run_skill_show(const SkillShowArgs& a) {
  const gift::Skill s = gift::load_skill(a.skill);
  if (a.json) {
    nlohmann::json j = {{"name", s.name},
                        {"shape", gift::to_string(s.shape)},
                        {"version", s.version},
                        {"demo_object", s.demo_object},
                        {"mesh_vertices", s.mesh_W.num_vertices()},
                        {"basis_size", s.basis.size()},
                        {"perception", s.perception}};
    nlohmann::json segs = nlohmann::json::array();
    for (const gift::SkillSegment& g : s.segments)
      segs.push_back({{"name", g.name}, {"start_event", gift::to_string(g.start_event)}, {"poses", g.poses.size()},
                      {"t0_s", g.poses.front().t_s}, {"t1_s", g.poses.back().t_s}});
    j["segments"] = segs;
    nlohmann::json fs = nlohmann::json::array();
    for (const gift::SkillFunction& f : s.functions)
      fs.push_back({{"name", f.name}, {"kind", f.kind == gift::FunctionKind::kRif ? "rif" : "eif"},
                    {"support", (f.values.array() > 0).count()}, {"sum", f.values.sum()}});
    j["functions"] = fs;
    std::printf("%s\n", j.dump(1).c_str());
    return;
  }
  std::printf("skill %s (%s, version %d) from %s, perception %s\n", s.name.c_str(), gift::to_string(s.shape),
              s.version, s.scenario.c_str(), s.perception.c_str());
  std::printf("  demo object     %s: %d vertices, %d faces, basis %d eigenpairs (%s)\n", s.demo_object.c_str(),
              s.mesh_W.num_vertices(), s.mesh_W.num_faces(), s.basis.size(), s.basis_file.c_str());
  std::printf("  X_WO            %s\n", pose_text(s.X_WO).c_str());
  std::printf("  segments        %zu\n", s.segments.size());
  for (const gift::SkillSegment& g : s.segments)
    std::printf("    %-10s start %-5s %5zu poses  t %.2f .. %.2f s\n", g.name.c_str(), gift::to_string(g.start_event),
                g.poses.size(), g.poses.front().t_s, g.poses.back().t_s);
  std::printf("  contact         segment %d pose %d, width %.1f mm\n", s.contact_segment, s.contact_index,
              1e3 * s.contact_width_m);
  std::printf("    X_WG          %s\n", pose_text(s.X_WG_contact).c_str());
  std::printf("    approach      %.3f %.3f %.3f\n", s.approach_W.x(), s.approach_W.y(), s.approach_W.z());
  for (int k = 0; k < 2; ++k)
    std::printf("    finger %s   %.4f %.4f %.4f\n", k == 0 ? "left " : "right", s.finger_contacts_W[size_t(k)].x(),
                s.finger_contacts_W[size_t(k)].y(), s.finger_contacts_W[size_t(k)].z());
  std::printf("  functions       %zu\n", s.functions.size());
  for (const gift::SkillFunction& f : s.functions)
    std::printf("    %-10s %s  support %4ld vertices  at segment %d pose %d\n", f.name.c_str(),
                f.kind == gift::FunctionKind::kRif ? "RIF" : "EIF", long((f.values.array() > 0).count()), f.segment,
                f.pose_index);
  const gift::SkillParameters& p = s.parameters;
  std::printf("  parameters      lambda_D %.3f m, lambda_p %.3f m, delta %.2f, theta %.1f deg, grasp %.0f N, open %.3f m\n",
              p.lambda_D, p.lambda_p, p.delta, p.theta_rad * 180.0 / M_PI, p.grasp_force_n, p.open_width_m);
}

}  // namespace

void add_skill_command(CLI::App& root) {
  CLI::App* skill = root.add_subcommand("skill", "Skill files (gift/skill/skill_file.h)");
  skill->require_subcommand(1);
  auto args = std::make_shared<SkillShowArgs>();
  CLI::App* show = skill->add_subcommand("show", "Summarise a skill file (validated on load)");
  show->add_option("SKILL", args->skill, "skill JSON")->required();
  show->add_flag("--json", args->json, "print the summary as JSON");
  show->callback([args] { run_skill_show(*args); });
}

}  // namespace gift_cli
