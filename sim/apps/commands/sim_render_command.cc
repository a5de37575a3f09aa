// gift sim render SCENE [--camera NAME] --depth OUT.png [--cloud OUT.ply] [--rgb OUT.png]
//                 [--noise on|off] [--seed N] [--width W --height H] [--fovy DEG]
//                 [--keyframe NAME] [--json OUT] [--bench [--repeats N]]
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <fstream>
#include <memory>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "gift/core/error.h"
#include "sim/apps/cli_util.h"
#include "sim/apps/commands/commands.h"
#include "sim/camera/depth_camera.h"
#include "sim/camera/point_cloud.h"
#include "sim/world/mjcf_model.h"

namespace gift_cli {
namespace {

struct SimRenderArgs {
  std::string scene;
  std::string camera = "wrist_camera";
  std::string depth_path, cloud_path, rgb_path, json_path;
  std::string noise = "on";
  std::string keyframe = "home";
  std::uint64_t seed = 1;
  sim::CameraOptions camera_options;
  bool bench = false;
  int repeats = 20;
};

void run_sim_render(const SimRenderArgs& args) {
  if (args.noise != "on" && args.noise != "off") {
    throw gift::InputError("--noise '" + args.noise + "'", "must be on or off");
  }
  if (args.depth_path.empty() && !args.bench) {
    throw gift::InputError("--depth", "is required (unless --bench)", "give --depth OUT.png");
  }
  const sim::ModelPtr model = sim::load_mjcf_file(args.scene);
  const mjModel* m = model.get();
  std::unique_ptr<mjData, void (*)(mjData*)> data(mj_makeData(m), mj_deleteData);
  // The documented home configuration: keyframe `home` of the scene (models/README.md).
  if (!args.keyframe.empty()) {
    const int key = mj_name2id(m, mjOBJ_KEY, args.keyframe.c_str());
    if (key < 0) {
      throw gift::InputError("--keyframe '" + args.keyframe + "'",
                             "is not in scene '" + args.scene + "'",
                             "give --keyframe '' to render the model's qpos0");
    }
    mj_resetDataKeyframe(m, data.get(), key);
  }
  mj_forward(m, data.get());

  sim::DepthNoiseOptions noise;
  noise.enabled = args.noise == "on";
  noise.seed = args.seed;
  sim::DepthCamera camera(model, args.camera, args.camera_options);
  const gift::CameraIntrinsics& K = camera.intrinsics();

  gift::DepthImage depth;
  sim::RgbImage rgb;
  camera.render(*data, &depth, args.rgb_path.empty() ? nullptr : &rgb);
  sim::apply_depth_noise(depth, noise, 0);
  const Eigen::Matrix3Xd points_W = sim::depth_to_points_W(depth);
  if (!args.depth_path.empty()) sim::write_depth_png_mm(args.depth_path, depth);
  if (!args.cloud_path.empty()) sim::write_ply(args.cloud_path, points_W);
  if (!args.rgb_path.empty()) sim::write_rgb_png(args.rgb_path, rgb);

  const Eigen::Isometry3d X_WC = depth.X_WC.isometry();
  const Eigen::Quaterniond q_WC(X_WC.linear());
  const Eigen::Vector3d p_WC = X_WC.translation();
  std::printf("camera %s  %d x %d  fovy %.2f deg  fx %.3f fy %.3f cx %.2f cy %.2f (px)\n",
              args.camera.c_str(), K.width, K.height, camera.fovy_deg(), K.fx, K.fy, K.cx, K.cy);
  std::printf("X_WC (optical frame)  %.6f %.6f %.6f %.6f %.6f %.6f %.6f\n", p_WC.x(), p_WC.y(),
              p_WC.z(), q_WC.w(), q_WC.x(), q_WC.y(), q_WC.z());
  std::printf("valid pixels %ld of %d  noise %s\n", long(points_W.cols()), K.width * K.height,
              args.noise.c_str());
  double render_ms = -1.0, noise_ms = -1.0;
  if (args.bench) {
    render_ms = sim::median_depth_render_ms(camera, *data, args.repeats);
    std::printf("render_depth_ms %.2f  (median of %d depth renders, %d x %d)\n", render_ms,
                args.repeats, K.width, K.height);
    // The noise model's own cost on the exact image (enabled regardless of --noise).
    const gift::DepthImage exact = camera.render_depth(*data);
    sim::DepthNoiseOptions timed = noise;
    timed.enabled = true;
    std::vector<double> ms;
    for (int i = 0; i < args.repeats; ++i) {
      gift::DepthImage copy = exact;
      const auto t0 = std::chrono::steady_clock::now();
      sim::apply_depth_noise(copy, timed, std::uint64_t(i));
      ms.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0)
                       .count());
    }
    std::sort(ms.begin(), ms.end());
    noise_ms = ms[ms.size() / 2];
    std::printf("depth_noise_ms %.2f  (median of %d applications of the noise model)\n", noise_ms,
                args.repeats);
  }
  if (!args.json_path.empty()) {
    nlohmann::json j = {
        {"scene", args.scene},
        {"camera", args.camera},
        {"intrinsics",
         {{"width", K.width}, {"height", K.height}, {"fx", K.fx}, {"fy", K.fy}, {"cx", K.cx},
          {"cy", K.cy}, {"fovy_deg", camera.fovy_deg()}}},
        {"X_WC", {p_WC.x(), p_WC.y(), p_WC.z(), q_WC.w(), q_WC.x(), q_WC.y(), q_WC.z()}},
        {"valid_pixels", points_W.cols()},
        {"noise", noise.enabled},
        {"seed", args.seed}};
    if (args.bench) {
      j["render_depth_ms"] = render_ms;
      j["depth_noise_ms"] = noise_ms;
    }
    std::ofstream out(args.json_path);
    if (!out) throw gift::InputError("--json '" + args.json_path + "'", "cannot be written");
    out << j.dump(2) << '\n';
  }
}

}  // namespace

void add_sim_render_command(CLI::App& sim) {
  auto args = std::make_shared<SimRenderArgs>();
  CLI::App* cmd = sim.add_subcommand(
      "render",
      "Render a scene's depth camera off-screen (headless OSMesa) with the robot at the\n"
      "scene's `home` keyframe: a 16-bit depth PNG in millimetres (0 = invalid) and the\n"
      "world-frame point cloud as PLY (metres).");
  cmd->add_option("scene", args->scene, "MJCF scene file (e.g. scenes/table.xml)")->required();
  cmd->add_option("--camera", args->camera, "MuJoCo camera name")->capture_default_str();
  cmd->add_option("--depth", args->depth_path, "write the depth image here (16-bit PNG, mm)");
  cmd->add_option("--cloud", args->cloud_path, "write the world-frame cloud here (ASCII PLY, m)");
  cmd->add_option("--rgb", args->rgb_path, "also write the colour image here (PNG)");
  cmd->add_option("--noise", args->noise, "sensor noise model on|off")->capture_default_str();
  cmd->add_option("--seed", args->seed, "noise seed")->capture_default_str();
  cmd->add_option("--width", args->camera_options.width, "image width (px)")->capture_default_str();
  cmd->add_option("--height", args->camera_options.height, "image height (px)")
      ->capture_default_str();
  cmd->add_option("--fovy", args->camera_options.fovy_deg,
                  "vertical field of view (deg); 0 = the camera's own")
      ->capture_default_str();
  cmd->add_option("--keyframe", args->keyframe, "keyframe to set before rendering ('' = none)")
      ->capture_default_str();
  cmd->add_option("--json", args->json_path, "also write intrinsics, X_WC, figures as JSON");
  cmd->add_flag("--bench", args->bench, "time depth renders and print render_depth_ms (median)");
  cmd->add_option("--repeats", args->repeats, "renders timed by --bench")->capture_default_str();
  cmd->callback([args] { run_sim_render(*args); });
}

}  // namespace gift_cli
