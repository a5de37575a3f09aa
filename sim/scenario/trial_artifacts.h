// Artifacts of one imitation trial, on request (`gift run --artifacts DIR`,
// `gift imitate --artifacts DIR`; issue 8): in the trial's folder
// DIR/<scenario stem>/<object>_s<seed>/
//   depth_<k>.png         every wrist depth image the scan captured, in capture order
//                         (k = 00, 01, ...; as the pipeline saw it, noise included):
//                         16-bit PNG, millimetres, 0 = no return (sim/camera/point_cloud.h)
//   depth_<k>_colour.png  the same as a false-colour image (viridis, near = yellow, over
//                         the image's valid depth range; no return = black)
//   functions.png         the skill's RIF/EIF: per function a row, the demo mesh with the
//                         demonstrated function and the selected object's mesh with the
//                         transferred one (sim/viz/function_figure.h)
//   execution.mp4         the whole trial (scan and execution) from a fixed scene camera
//                         in the world (SceneCamera, not the wrist camera), one frame per
//                         1/fps s of simulated time, 320 x 240 @ 15 fps by default;
//                         execution.avi (MJPG) when MP4 cannot be written (notes say why)
// The video needs the scene in this process: with a remote backend there is
// none (a note says so); depth images and functions come through the
// robot interface and are written either way.
//
// Watching changes nothing: frames are rendered from the observer hook after
// mj_step1 and read the state only, depth images are copied after the robot
// returned them, so the same seed gives the same verdict with or without
// artifacts (tests/sim/scenario/trial_artifacts_d4_test.cc). The cost is
// render_s(): wall seconds spent rendering, encoding and writing (inside the
// scan and execute stages' wall times; reported as stage_s.artifacts).
// Measured 2026-12-14 (load 5-7 on 2 cores): a D4 camera trial, 25.1 s
// simulated -> 377 frames, render_s 5.3-6.1 s (frames 4.1-4.9, encoding
// 0.8-1.0, 5 depth images 0.2, functions 0.1), 1.9 MB in its folder
// (execution.mp4 155 kB).
#pragma once

#include <memory>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "sim/camera/scene_camera.h"
#include "sim/pipeline/imitation_run.h"
#include "sim/viz/execution_video.h"

namespace gift {
struct DepthImage;
}

namespace sim {

struct ArtifactOptions {
  SceneCameraOptions camera;   // the fixed scene camera, 320 x 240 px
  VideoOptions video;          // 15 fps of simulated time, mp4 else avi
  int figure_panel_px = 320;   // functions.png: one mesh panel's side
};

// DIR/<scenario stem>/<object>_s<seed> ("runs/art/d4_button/button_boxes_01_s4").
std::string trial_artifacts_dir(const std::string& root_dir, const std::string& scenario_path,
                                const std::string& object, unsigned seed);

class TrialArtifacts : public TrialObserver {
 public:
  // Creates trial_dir (and its parents). Throws gift::InputError naming it
  // when it cannot be created, and for bad options.
  TrialArtifacts(std::string trial_dir, const ArtifactOptions& options = {});
  ~TrialArtifacts() override;

  // TrialObserver. Problems (a PNG that cannot be written, no GL) end up in
  // notes, never in the trial's verdict.
  TrialWorld& observe(TrialWorld& world, MujocoTrial* trial) override;
  void imitated(const gift::Skill& skill, const gift::SceneObjects& scan,
                const gift::ImitationOutcome& outcome) override;

  // Closes the video and describes what was written:
  //   {"dir": trial_dir, "depth": ["depth_00.png", ...], "depth_colour": [...],
  //    "functions": "functions.png" | null, "video": "execution.mp4" | null,
  //    "video_codec": "avc1", "video_frames": n, "video_fps": 15, "video_size": [320, 240],
  //    "video_sim_s": [t_first, t_last], "render_s": s,
  //    "render_parts_s": {"frames": s, "encode": s, "depth": s, "functions": s}, "notes": [...]}
  // File names relative to dir. Call once, after the trial.
  nlohmann::json finish();
  double render_s() const { return render_s_; }
  const std::string& dir() const { return dir_; }

  // Internal (the recording robot): one captured depth image.
  void depth_captured(const gift::DepthImage& image);

 private:
  class Robot;
  class World;
  void frame(const mjData* d);

  std::string dir_;
  ArtifactOptions options_;
  std::unique_ptr<Robot> robot_;
  std::unique_ptr<World> world_;
  std::unique_ptr<SceneCamera> camera_;
  std::unique_ptr<ExecutionVideo> video_;
  double next_frame_t_ = 0.0, first_frame_t_ = -1.0, last_frame_t_ = -1.0;
  std::vector<std::string> depth_, depth_colour_, notes_;
  std::string functions_;
  double render_s_ = 0.0;
  // Parts of render_s_: the scene camera, the video encoder, the depth PNGs, functions.png.
  double frames_s_ = 0.0, encode_s_ = 0.0, depth_s_ = 0.0, functions_s_ = 0.0;
};

}  // namespace sim
