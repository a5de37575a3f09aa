#include "sim/scenario/trial_artifacts.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <utility>

#include "gift/core/error.h"
#include "gift/mesh/colormap.h"
#include "gift/pipeline/imitation.h"
#include "gift/pipeline/scene_objects.h"
#include "gift/robot/depth_image.h"
#include "gift/skill/skill.h"
#include "sim/camera/point_cloud.h"
#include "sim/pipeline/trial_world.h"
#include "sim/viz/function_figure.h"

namespace sim {
namespace fs = std::filesystem;
namespace {

double now_s() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

// Adds the wall time of a scope to a counter.
struct Timed {
  explicit Timed(double& total) : total_(total), t0_(now_s()) {}
  ~Timed() { total_ += now_s() - t0_; }
  double& total_;
  double t0_;
};

// False colour of a depth image: viridis over the valid range, near = yellow
// (t = (z_max - z) / (z_max - z_min)), no return (z <= 0) black.
Image depth_false_colour(const gift::DepthImage& image) {
  const int W = image.width(), H = image.height();
  float lo = 0, hi = 0;
  bool any = false;
  for (float z : image.depth_m)
    if (z > 0 && std::isfinite(z)) {
      lo = any ? std::min(lo, z) : z;
      hi = any ? std::max(hi, z) : z;
      any = true;
    }
  Image out(W, H, Rgb(0, 0, 0));
  const double span = std::max(1e-6, double(hi - lo));
  for (int v = 0; v < H; ++v)
    for (int u = 0; u < W; ++u) {
      const float z = image.at(u, v);
      if (z > 0 && std::isfinite(z)) out.set(u, v, gift::viridis((hi - z) / span));
    }
  return out;
}

std::string two_digits(std::size_t k) {
  char buf[16];
  std::snprintf(buf, sizeof buf, "%02zu", k);
  return buf;
}

}  // namespace

// The robot the pipeline talks to: every call forwarded; depth images copied
// to the artifacts after the inner robot returned them.
class TrialArtifacts::Robot : public gift::RobotInterface {
 public:
  Robot(gift::RobotInterface& inner, TrialArtifacts& owner) : inner_(inner), owner_(owner) {}
  gift::Status start() override { return inner_.start(); }
  gift::Status stop() override { return inner_.stop(); }
  int num_joints() const override { return inner_.num_joints(); }
  Eigen::VectorXd lower_limits() const override { return inner_.lower_limits(); }
  Eigen::VectorXd upper_limits() const override { return inner_.upper_limits(); }
  gift::Status read_state(gift::RobotState& state) override { return inner_.read_state(state); }
  gift::Status follow_pose_trajectory(const gift::PoseTrajectory& trajectory,
                                      gift::TrackingReport* report) override {
    return inner_.follow_pose_trajectory(trajectory, report);
  }
  gift::Status follow_pose_trajectory_in_contact(const gift::PoseTrajectory& trajectory,
                                                 const gift::ContactForceSpec& spec, gift::TrackingReport* report,
                                                 gift::ContactForceReport* contact) override {
    return inner_.follow_pose_trajectory_in_contact(trajectory, spec, report, contact);
  }
  gift::Status follow_joint_trajectory(const gift::JointTrajectory& trajectory) override {
    return inner_.follow_joint_trajectory(trajectory);
  }
  gift::Status wait(double duration_s) override { return inner_.wait(duration_s); }
  gift::Status move_gripper(double width_m) override { return inner_.move_gripper(width_m); }
  gift::Status grasp(double force_n) override { return inner_.grasp(force_n); }
  gift::Status capture_depth(gift::DepthImage& image) override {
    gift::Status s = inner_.capture_depth(image);
    if (s.ok()) owner_.depth_captured(image);
    return s;
  }

 private:
  gift::RobotInterface& inner_;
  TrialArtifacts& owner_;
};

// The trial world with the recording robot; the rest forwarded.
class TrialArtifacts::World : public TrialWorld {
 public:
  World(TrialWorld& inner, TrialArtifacts& owner) : inner_(inner), robot_(inner.robot(), owner) {}
  gift::RobotInterface& robot() override { return robot_; }
  gift::Status hold_objects(bool on) override { return inner_.hold_objects(on); }
  std::vector<PlacedPose> placed() override { return inner_.placed(); }
  Verdict verdict() override { return inner_.verdict(); }
  double time_s() override { return inner_.time_s(); }

 private:
  TrialWorld& inner_;
  Robot robot_;
};

std::string trial_artifacts_dir(const std::string& root_dir, const std::string& scenario_path,
                                const std::string& object, unsigned seed) {
  return (fs::path(root_dir) / fs::path(scenario_path).stem() / (object + "_s" + std::to_string(seed))).string();
}

TrialArtifacts::TrialArtifacts(std::string trial_dir, const ArtifactOptions& options)
    : dir_(std::move(trial_dir)), options_(options) {
  if (options.figure_panel_px < 64 || options.figure_panel_px > 2048)
    throw gift::InputError("artifact figure_panel_px", "must be in 64..2048");
  std::error_code ec;
  fs::create_directories(dir_, ec);
  if (ec || !fs::is_directory(dir_))
    throw gift::InputError("--artifacts directory '" + dir_ + "'", "cannot be created: " + ec.message(),
                           "give a writable directory");
}

TrialArtifacts::~TrialArtifacts() = default;

TrialWorld& TrialArtifacts::observe(TrialWorld& world, MujocoTrial* trial) {
  world_ = std::make_unique<World>(world, *this);
  if (!trial) {
    notes_.push_back("no execution video: the scene runs in the robot server's process (remote backend)");
    return *world_;
  }
  try {
    Timed t(render_s_), tf(frames_s_);
    camera_ = std::make_unique<SceneCamera>(trial->scene.model, options_.camera);
    video_ = std::make_unique<ExecutionVideo>((fs::path(dir_) / "execution").string(), options_.camera.width_px,
                                              options_.camera.height_px, options_.video);
    for (const std::string& n : video_->notes()) notes_.push_back(n);
  } catch (const std::exception& e) {
    notes_.push_back(std::string("no execution video: ") + e.what());
    camera_.reset();
    video_.reset();
    return *world_;
  }
  // The judge keeps observing every step (it was the robot's observer); the
  // frames come after it, from the same post-mj_step1 state.
  SkillJudge* judge = trial->judge.get();
  trial->robot->set_observer([this, judge](const mjModel* m, mjData* d) {
    if (judge) judge->observe(m, d);
    frame(d);
  });
  return *world_;
}

void TrialArtifacts::frame(const mjData* d) {
  if (!video_) return;
  if (first_frame_t_ < 0) first_frame_t_ = next_frame_t_ = d->time;
  last_frame_t_ = d->time;
  // Frame k at t_first + k / fps (no drift); 1 us slack for the summed time steps.
  if (d->time < next_frame_t_ - 1e-6) return;
  try {
    Timed t(render_s_);
    Image rgb;
    {
      Timed tf(frames_s_);
      rgb = camera_->render(*d);
    }
    Timed te(encode_s_);
    video_->write(rgb);
    next_frame_t_ = first_frame_t_ + double(video_->frames()) / options_.video.fps;
  } catch (const std::exception& e) {
    notes_.push_back(std::string("execution video stopped at t = ") + std::to_string(d->time) + " s: " + e.what());
    video_.reset();
  }
}

void TrialArtifacts::depth_captured(const gift::DepthImage& image) {
  Timed t(render_s_), td(depth_s_);
  const std::string stem = "depth_" + two_digits(depth_.size());
  try {
    write_depth_png_mm((fs::path(dir_) / (stem + ".png")).string(), image);
    depth_.push_back(stem + ".png");
    write_png(depth_false_colour(image), (fs::path(dir_) / (stem + "_colour.png")).string());
    depth_colour_.push_back(stem + "_colour.png");
  } catch (const std::exception& e) {
    notes_.push_back(std::string("depth image: ") + e.what());
  }
}

void TrialArtifacts::imitated(const gift::Skill& skill, const gift::SceneObjects& scan,
                              const gift::ImitationOutcome& outcome) {
  Timed t(render_s_), tf(functions_s_);
  if (outcome.selected < 0 || size_t(outcome.selected) >= scan.objects.size()) {
    notes_.push_back("no functions.png: no object was selected");
    return;
  }
  if (outcome.transferred.size() != skill.functions.size()) {
    notes_.push_back("no functions.png: the pipeline stopped before transferring the functions (" +
                     outcome.failure_stage + ")");
    return;
  }
  try {
    const gift::SceneObject& obj = scan.objects[size_t(outcome.selected)];
    std::vector<FigureRow> rows;
    for (std::size_t i = 0; i < skill.functions.size(); ++i) {
      const gift::SkillFunction& f = skill.functions[i];
      FigureRow row;
      row.caption = f.name;
      row.panels = {{&skill.mesh_W, f.values, "demo " + skill.demo_object},
                    {&obj.mesh_W, outcome.transferred[i], "transferred to " + obj.label}};
      rows.push_back(std::move(row));
    }
    FigureOptions fo;
    fo.view.width_px = fo.view.height_px = options_.figure_panel_px;
    fo.title = skill.name + ": " + skill.demo_object + " -> " + obj.label + " (selected)";
    write_png(function_figure(rows, fo), (fs::path(dir_) / "functions.png").string());
    functions_ = "functions.png";
  } catch (const std::exception& e) {
    notes_.push_back(std::string("functions.png: ") + e.what());
  }
}

nlohmann::json TrialArtifacts::finish() {
  nlohmann::json j;
  j["dir"] = dir_;
  j["depth"] = depth_;
  j["depth_colour"] = depth_colour_;
  j["functions"] = functions_.empty() ? nlohmann::json(nullptr) : nlohmann::json(functions_);
  if (video_) {
    Timed t(render_s_), te(encode_s_);
    video_->close();
    j["video"] = fs::path(video_->path()).filename().string();
    j["video_codec"] = video_->codec();
    j["video_frames"] = video_->frames();
    j["video_fps"] = options_.video.fps;
    j["video_size"] = {options_.camera.width_px, options_.camera.height_px};
    j["video_sim_s"] = {first_frame_t_, last_frame_t_};
  } else {
    j["video"] = nullptr;
  }
  camera_.reset();
  video_.reset();
  j["render_s"] = render_s_;
  j["render_parts_s"] = {{"frames", frames_s_}, {"encode", encode_s_}, {"depth", depth_s_}, {"functions", functions_s_}};
  j["notes"] = notes_;
  return j;
}

}  // namespace sim
