// Skill file round trip, strict validation errors, and the demonstration ->
// skill builder on synthetic recordings.
#include "gift/skill/skill_file.h"

#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "gift/skill/skill_builder.h"
#include "tests/gift/skill/skill_test_fixture.h"
#include "tests/support/errors.h"

namespace gift {
namespace {

namespace fs = std::filesystem;
using testing::input_error_message;

fs::path temp_dir(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("gift_skill_test_" + name + "_" + std::to_string(::getpid()));
  fs::create_directories(d);
  return d;
}

TEST(SkillBuilder, GraspDemoGivesSegmentsFingersAndTableEif) {
  SkillBuildReport rep;
  const Skill s = build_skill(testing::grasp_demo(), testing::box_scene(), "D1", testing::small_basis(), &rep);
  EXPECT_EQ(s.shape, SkillShape::kGrasp);
  EXPECT_EQ(s.demo_object, "box");
  ASSERT_EQ(s.segments.size(), 3u);
  EXPECT_EQ(s.segments[1].start_event, SkillGripperEvent::kClose);
  EXPECT_EQ(s.segments[2].start_event, SkillGripperEvent::kOpen);
  // Pads on the ±y faces of the box (y = ±0.03) at mid-height; left = +y_G.
  // With z_G = -z_W (quaternion (0,1,0,0)), y_G = -y_W: the left pad is at y = -0.03.
  EXPECT_NEAR(std::abs(s.finger_contacts_W[0].y()), 0.03, 1e-6);
  EXPECT_NEAR(s.finger_contacts_W[0].y(), -s.finger_contacts_W[1].y(), 1e-6);
  EXPECT_NEAR(s.finger_contacts_W[0].z(), 0.05, 0.005);
  EXPECT_NEAR(s.approach_W.z(), -1.0, 1e-9);
  ASSERT_EQ(functions_of_kind(s, FunctionKind::kRif).size(), 2u);
  const auto eifs = functions_of_kind(s, FunctionKind::kEif);
  ASSERT_EQ(eifs.size(), 1u);
  // EIF = the bottom face: vertices at z = 0 of the mesh at the scan, none above lambda_p.
  for (int i = 0; i < s.mesh_W.num_vertices(); ++i)
    EXPECT_EQ(eifs[0]->values[i] > 0.5, s.mesh_W.V(i, 2) < 1e-9) << i;
  // RIF peaks at the contact point, zero beyond lambda_D.
  const SkillFunction* left = functions_of_kind(s, FunctionKind::kRif)[0];
  for (int i = 0; i < s.mesh_W.num_vertices(); ++i) {
    const double d = (s.mesh_W.V.row(i).transpose() - left->point_W).norm();
    EXPECT_NEAR(left->values[i], std::max(1.0 - d / s.parameters.lambda_D, 0.0), 1e-12);
  }
  EXPECT_EQ(s.basis.num_vertices(), s.mesh_W.num_vertices());
}

// Time of the EIF pose of a skill built from `r` (its last held pose at the
// deepest approach to the table).
double eif_time_s(const DemoRecording& r) {
  const Skill s = build_skill(r, testing::box_scene(), "D3", testing::small_basis());
  const auto eifs = functions_of_kind(s, FunctionKind::kEif);
  EXPECT_EQ(eifs.size(), 1u);
  if (eifs.empty()) return -1.0;
  return s.segments[size_t(eifs[0]->segment)].poses[size_t(eifs[0]->pose_index)].t_s;
}

TEST(SkillBuilder, AHoldFlickerBeforeThePutDownDoesNotEndTheHold) {
  // grasp_demo: held from 1.5 s, put down at 3.0 s, opened from 3.2 s. The box
  // stands on the table at the grasp too, so the EIF pose (the LAST pose
  // within 1 mm of the deepest approach) is the put-down only when the hold
  // runs to it.
  DemoRecording r = testing::grasp_demo();
  const double t_put_down = eif_time_s(r);
  EXPECT_GE(t_put_down, 3.0);
  EXPECT_LE(t_put_down, 3.3);  // the fixture holds while the jaws open (3.2-3.3 s)
  // One sample (10 ms) not held at 2.9 s: still the put-down.
  r.object_held[290] = 0;
  EXPECT_EQ(eif_time_s(r), t_put_down);
  // 0.1 s not held: the hold ended there, the EIF pose is at the grasp.
  for (int i = 290; i < 300; ++i) r.object_held[size_t(i)] = 0;
  EXPECT_LE(eif_time_s(r), 1.5 + 1e-9);
  // A flicker with an open command in it ends the hold too.
  r = testing::grasp_demo();
  r.object_held[290] = 0;
  r.events.insert(r.events.begin() + 1, {2.895, SkillGripperEvent::kOpen});
  r.events.insert(r.events.begin() + 2, {2.905, SkillGripperEvent::kClose});
  EXPECT_LE(eif_time_s(r), 1.5 + 1e-9);
}

TEST(SkillBuilder, TouchDemoFindsTheDeepestPress) {
  const Skill s = build_skill(testing::touch_demo(), testing::box_scene(), "D4", testing::small_basis());
  EXPECT_EQ(s.shape, SkillShape::kTouch);
  EXPECT_TRUE(functions_of_kind(s, FunctionKind::kEif).empty());
  EXPECT_NEAR(s.X_WG_contact.translation().z(), 0.115, 1e-9);
  EXPECT_NEAR(s.finger_contacts_W[0].z(), 0.10, 1e-9);  // on the top face
}

TEST(SkillBuilder, ACloseThatHoldsNothingIsATouchAndAFlickerIsRejected) {
  DemoRecording r = testing::grasp_demo();
  std::fill(r.object_held.begin(), r.object_held.end(), char(0));
  EXPECT_EQ(build_skill(r, testing::box_scene(), "D4", testing::small_basis()).shape, SkillShape::kTouch);
  r.object_held[160] = 1;  // held for one sample only: a grasp that never settles
  EXPECT_NE(input_error_message([&] { build_skill(r, testing::box_scene(), "D1", testing::small_basis()); })
                .find("never holds"),
            std::string::npos);
  EXPECT_NE(input_error_message([&] { build_skill(r, SceneObjects{}, "D1", testing::small_basis()); }).find("demo scan"),
            std::string::npos);
}

TEST(SkillFile, RoundTripIsExact) {
  const fs::path d = temp_dir("roundtrip");
  const Skill s = build_skill(testing::grasp_demo(), testing::box_scene(), "D1", testing::small_basis());
  save_skill(s, (d / "d1.json").string());
  EXPECT_TRUE(fs::exists(d / "d1.mesh.obj"));
  EXPECT_TRUE(fs::exists(d / "d1.basis"));
  const Skill r = load_skill((d / "d1.json").string());
  EXPECT_EQ(r.name, s.name);
  EXPECT_EQ(r.shape, s.shape);
  EXPECT_EQ(r.mesh_file, "d1.mesh.obj");
  ASSERT_EQ(r.segments.size(), s.segments.size());
  for (size_t k = 0; k < s.segments.size(); ++k) {
    ASSERT_EQ(r.segments[k].poses.size(), s.segments[k].poses.size());
    EXPECT_EQ(r.segments[k].start_event, s.segments[k].start_event);
    for (size_t i = 0; i < s.segments[k].poses.size(); ++i) {
      EXPECT_EQ(r.segments[k].poses[i].t_s, s.segments[k].poses[i].t_s);
      EXPECT_TRUE(same_pose(r.segments[k].poses[i].X_WG, s.segments[k].poses[i].X_WG, 1e-15));
    }
    EXPECT_EQ(r.segments[k].gripper_width_m, s.segments[k].gripper_width_m);
  }
  ASSERT_EQ(r.functions.size(), s.functions.size());
  for (size_t k = 0; k < s.functions.size(); ++k) {
    EXPECT_EQ(r.functions[k].name, s.functions[k].name);
    EXPECT_EQ(r.functions[k].values, s.functions[k].values);
    EXPECT_EQ(r.functions[k].point_W, s.functions[k].point_W);
  }
  EXPECT_EQ(r.mesh_W.V, s.mesh_W.V);
  EXPECT_EQ(r.mesh_W.F, s.mesh_W.F);
  EXPECT_EQ(r.basis.eigenvectors, s.basis.eigenvectors);
  EXPECT_EQ(r.finger_contacts_W[1], s.finger_contacts_W[1]);
  EXPECT_EQ(r.parameters.lambda_D, s.parameters.lambda_D);
  EXPECT_EQ(r.contact_index, s.contact_index);
  fs::remove_all(d);
}

TEST(SkillFile, DemonstratedContactForcesRoundTripAndAreChecked) {
  const fs::path d = temp_dir("forces");
  Skill s = build_skill(testing::grasp_demo(), testing::box_scene(), "D1", testing::small_basis());
  EXPECT_TRUE(s.segments[0].contact_force_W.empty());  // the recording had none
  SkillSegment& g = s.segments.back();
  for (size_t i = 0; i < g.poses.size(); ++i) g.contact_force_W.push_back(Eigen::Vector3d(0.1 * double(i), -0.25, 3.0 + 1e-3 * double(i)));
  save_skill(s, (d / "f.json").string());
  const Skill r = load_skill((d / "f.json").string());
  EXPECT_TRUE(r.segments[0].contact_force_W.empty());
  EXPECT_EQ(r.segments.back().contact_force_W, g.contact_force_W);
  // One force missing: named.
  nlohmann::json j;
  {
    std::ifstream in(d / "f.json");
    in >> j;
  }
  j["segments"].back()["contact_force_W"].erase(0);
  {
    std::ofstream out(d / "f.json");
    out << j.dump();
  }
  const std::string e = input_error_message([&] { load_skill((d / "f.json").string()); });
  EXPECT_NE(e.find("contact_force_W"), std::string::npos) << e;
  fs::remove_all(d);
}

// Loads the saved skill after `edit` of its JSON; returns the error message.
std::string error_after_edit(const std::function<void(nlohmann::json&)>& edit, const fs::path& d) {
  const Skill s = build_skill(testing::touch_demo(), testing::box_scene(), "D4", testing::small_basis());
  const std::string path = (d / "s.json").string();
  save_skill(s, path);
  nlohmann::json j;
  {
    std::ifstream in(path);
    in >> j;
  }
  edit(j);
  {
    std::ofstream out(path);
    out << j.dump();
  }
  return input_error_message([&] { load_skill(path); });
}

TEST(SkillFile, ValidationErrorsNameTheFileAndTheField) {
  const fs::path d = temp_dir("errors");
  const std::string file = "skill '" + (d / "s.json").string() + "'";
  struct Case {
    std::function<void(nlohmann::json&)> edit;
    std::string expected;
  };
  const std::vector<Case> cases = {
      {[](nlohmann::json& j) { j["bogus"] = 1; }, "field 'bogus'"},
      {[](nlohmann::json& j) { j["contact"]["extra"] = 1; }, "field 'contact.extra'"},
      {[](nlohmann::json& j) { j["version"] = 2; }, "field 'version'"},
      {[](nlohmann::json& j) { j["format"] = "other"; }, "field 'format'"},
      {[](nlohmann::json& j) { j.erase("segments"); }, "field 'segments': is missing"},
      {[](nlohmann::json& j) { j["parameters"]["lambda_D"] = "big"; }, "field 'parameters.lambda_D': must be a number"},
      {[](nlohmann::json& j) { j["parameters"]["delta"] = 2.0; }, "field 'parameters.delta'"},
      {[](nlohmann::json& j) { j["shape"] = "push"; }, "field 'shape'"},
      {[](nlohmann::json& j) { j["segments"][0]["poses"][3][4] = 2.0; }, "field 'segments[0].poses[3]'"},
      {[](nlohmann::json& j) { j["segments"][0]["poses"][3][0] = -1.0; }, "field 'segments[0].poses'"},
      {[](nlohmann::json& j) { j["segments"][0]["poses"][3] = {1, 2}; }, "field 'segments[0].poses[3]': must have 8"},
      {[](nlohmann::json& j) { j["functions"][0]["values"].erase(0); }, "field 'functions[0].values'"},
      {[](nlohmann::json& j) { j["functions"][1]["values"][5] = 1.5; }, "field 'functions[1].values'"},
      {[](nlohmann::json& j) { j["functions"][0]["kind"] = "xif"; }, "field 'functions[0].kind'"},
      {[](nlohmann::json& j) { j["contact"]["index"] = 100000; }, "field 'contact.index'"},
      {[](nlohmann::json& j) { j["mesh_file"] = "missing.obj"; }, "field 'mesh_file'"},
      {[](nlohmann::json& j) { j["basis_file"] = "missing.basis"; }, "field 'basis_file'"},
  };
  for (const Case& c : cases) {
    const std::string msg = error_after_edit(c.edit, d);
    EXPECT_NE(msg.find(file), std::string::npos) << msg;
    EXPECT_NE(msg.find(c.expected), std::string::npos) << "expected '" << c.expected << "' in: " << msg;
  }
  {
    std::ofstream out(d / "bad.json");
    out << "{ not json";
  }
  EXPECT_NE(input_error_message([&] { load_skill((d / "bad.json").string()); }).find("not valid JSON"), std::string::npos);
  EXPECT_NE(input_error_message([&] { load_skill((d / "none.json").string()); }).find("cannot be opened"), std::string::npos);
  fs::remove_all(d);
}

}  // namespace
}  // namespace gift
