// TrialArtifacts without a simulator: a stand-in world whose robot returns
// synthetic depth images (as a remote backend's would) -> depth PNGs that
// read back in millimetres, false-colour PNGs (black where there is no
// return), the robot's calls and statuses passed through unchanged, a note
// that there is no video; the functions figure from a synthetic skill and
// outcome, and the notes when nothing was selected. No GL, no physics.
#include <cmath>
#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

#include "gift/mesh/colormap.h"
#include "gift/mesh/mesh_generators.h"
#include "gift/pipeline/imitation.h"
#include "gift/pipeline/scene_objects.h"
#include "gift/skill/skill.h"
#include "sim/camera/point_cloud.h"
#include "sim/pipeline/trial_world.h"
#include "sim/scenario/trial_artifacts.h"
#include "tests/support/errors.h"

namespace sim {
namespace {

namespace fs = std::filesystem;
using gift::Status;

// Depth z(u, v) = 0.4 + 0.001 u + 0.002 v m, no return in the left 5 columns.
gift::DepthImage synthetic_depth(int k) {
  gift::DepthImage im;
  im.intrinsics = {40, 30, 50, 50, 19.5, 14.5};
  im.depth_m.resize(40 * 30);
  for (int v = 0; v < 30; ++v)
    for (int u = 0; u < 40; ++u) im.depth_m[size_t(v * 40 + u)] = u < 5 ? 0.0f : float(0.4 + 0.001 * u + 0.002 * v + 0.01 * k);
  im.t_s = k;
  return im;
}

class FakeRobot : public gift::RobotInterface {
 public:
  Status start() override { return Status::Ok(); }
  Status stop() override { return Status::Ok(); }
  int num_joints() const override { return 7; }
  Eigen::VectorXd lower_limits() const override { return Eigen::VectorXd::Constant(7, -1); }
  Eigen::VectorXd upper_limits() const override { return Eigen::VectorXd::Constant(7, 1); }
  Status read_state(gift::RobotState&) override { return Status::Ok(); }
  Status follow_pose_trajectory(const gift::PoseTrajectory&, gift::TrackingReport*) override { return Status::Ok(); }
  Status follow_joint_trajectory(const gift::JointTrajectory&) override { return Status::Ok(); }
  Status wait(double) override { return Status::Ok(); }
  Status move_gripper(double) override { return Status::Error(gift::StatusCode::kTimeout, "blocked"); }
  Status grasp(double) override { return Status::Ok(); }
  Status capture_depth(gift::DepthImage& image) override {
    if (captures == 1) {  // the second capture fails: not recorded
      ++captures;
      return Status::Error(gift::StatusCode::kNotReady, "no frame");
    }
    image = synthetic_depth(captures++);
    return Status::Ok();
  }
  int captures = 0;
};

class FakeWorld : public TrialWorld {
 public:
  gift::RobotInterface& robot() override { return robot_; }
  Status hold_objects(bool on) override { held = on; return Status::Ok(); }
  std::vector<PlacedPose> placed() override { return {}; }
  Verdict verdict() override { return {true, "", nlohmann::json::object()}; }
  double time_s() override { return 3.5; }
  FakeRobot robot_;
  bool held = false;
};

fs::path fresh_dir(const std::string& name) {
  const fs::path d = fs::path(::testing::TempDir()) / name;
  fs::remove_all(d);
  return d;
}

TEST(TrialArtifacts, FolderPerScenarioObjectAndSeed) {
  EXPECT_EQ(trial_artifacts_dir("out", "scenarios/d4_button.yaml", "button_boxes_01", 4),
            (fs::path("out") / "d4_button" / "button_boxes_01_s4").string());
}

TEST(TrialArtifacts, DepthImagesFromTheRobotInterface) {
  const fs::path dir = fresh_dir("gift_trial_artifacts_depth");
  TrialArtifacts art((dir / "t").string());
  FakeWorld inner;
  TrialWorld& world = art.observe(inner, nullptr);
  ASSERT_NE(&world, &inner);
  // Everything passes through, statuses included.
  EXPECT_DOUBLE_EQ(world.time_s(), 3.5);
  EXPECT_TRUE(world.hold_objects(true).ok());
  EXPECT_TRUE(inner.held);
  EXPECT_EQ(world.robot().move_gripper(0.01).code, gift::StatusCode::kTimeout);
  EXPECT_EQ(world.robot().num_joints(), 7);
  gift::DepthImage got;
  for (int k = 0; k < 3; ++k) world.robot().capture_depth(got);
  EXPECT_EQ(inner.robot_.captures, 3);
  EXPECT_FLOAT_EQ(got.depth_m[39], synthetic_depth(2).depth_m[39]);  // the caller gets the image unchanged

  const nlohmann::json j = art.finish();
  ASSERT_EQ(j["depth"].size(), 2u);  // the failed capture is not an image
  EXPECT_EQ(j["depth"][0], "depth_00.png");
  EXPECT_EQ(j["depth"][1], "depth_01.png");
  EXPECT_EQ(j["depth_colour"][1], "depth_01_colour.png");
  EXPECT_TRUE(j["video"].is_null());
  EXPECT_TRUE(j["functions"].is_null());
  ASSERT_FALSE(j["notes"].empty());
  EXPECT_NE(j["notes"][0].get<std::string>().find("no execution video"), std::string::npos);
  EXPECT_GE(j["render_s"].get<double>(), 0.0);

  // 16-bit millimetres: within half a millimetre of the image, 0 where no return.
  int W = 0, H = 0;
  const std::vector<float> z = read_depth_png_m((dir / "t" / "depth_01.png").string(), &W, &H);
  ASSERT_EQ(W, 40);
  ASSERT_EQ(H, 30);
  const gift::DepthImage want = synthetic_depth(2);  // capture 2 is the second image
  for (size_t i = 0; i < z.size(); ++i) EXPECT_NEAR(z[i], want.depth_m[i], 0.0005 + 1e-6) << i;
  // False colour: black where no return, viridis elsewhere (near = yellow, far = purple).
  const Image c = read_png((dir / "t" / "depth_01_colour.png").string());
  ASSERT_EQ(c.width, 40);
  EXPECT_EQ(c.pixel(2, 10), Rgb(0, 0, 0));
  EXPECT_EQ(c.pixel(5, 0), gift::viridis(1.0));    // nearest pixel
  EXPECT_EQ(c.pixel(39, 29), gift::viridis(0.0));  // farthest pixel
}

TEST(TrialArtifacts, FunctionsFigureOfTheSelectedObject) {
  const fs::path dir = fresh_dir("gift_trial_artifacts_functions");
  TrialArtifacts art((dir / "t").string(), ArtifactOptions{{}, {}, 128});
  gift::Skill skill;
  skill.name = "D4";
  skill.demo_object = "demo";
  skill.mesh_W = gift::make_icosphere(2, 0.05);
  const int nv = int(skill.mesh_W.V.rows());
  for (const char* name : {"rif", "eif_table"}) {
    gift::SkillFunction f;
    f.name = name;
    f.values = (skill.mesh_W.V.col(2).array() / 0.1 + 0.5).matrix();  // height on the sphere, 0..1
    skill.functions.push_back(f);
  }
  gift::SceneObjects scan;
  scan.objects.resize(2);
  scan.objects[1].label = "object_1";
  scan.objects[1].mesh_W = gift::make_box(0.1, 0.08, 0.05, 4);
  gift::ImitationOutcome out;
  out.selected = 1;
  for (int i = 0; i < 2; ++i) out.transferred.push_back(Eigen::VectorXd::LinSpaced(scan.objects[1].mesh_W.V.rows(), 0, 1));
  ASSERT_GT(nv, 0);
  art.imitated(skill, scan, out);
  const nlohmann::json j = art.finish();
  ASSERT_EQ(j["functions"], "functions.png") << j.dump();
  const Image fig = read_png((dir / "t" / "functions.png").string());
  EXPECT_GE(fig.width, 2 * 128);   // two panels a row
  EXPECT_GE(fig.height, 2 * 128);  // two rows

  // A figure needs a selected object with its transferred functions; else a note.
  TrialArtifacts none((dir / "u").string());
  out.selected = -1;
  none.imitated(skill, scan, out);
  out.selected = 1;
  out.transferred.pop_back();
  out.failure_stage = "map";
  none.imitated(skill, scan, out);
  const nlohmann::json n = none.finish();
  EXPECT_TRUE(n["functions"].is_null());
  ASSERT_EQ(n["notes"].size(), 2u);
  EXPECT_NE(n["notes"][0].get<std::string>().find("no object was selected"), std::string::npos);
  EXPECT_NE(n["notes"][1].get<std::string>().find("(map)"), std::string::npos);
  EXPECT_FALSE(fs::exists(dir / "u" / "functions.png"));
}

TEST(TrialArtifacts, AFolderThatCannotBeMadeIsAnInputError) {
  const fs::path dir = fresh_dir("gift_trial_artifacts_bad");
  fs::create_directories(dir);
  std::ofstream(dir / "file") << "x";
  const std::string msg = gift::testing::input_error_message([&] { TrialArtifacts((dir / "file" / "t").string()); });
  EXPECT_NE(msg.find("--artifacts directory"), std::string::npos) << msg;
}

}  // namespace
}  // namespace sim
