// Writing a sequence of RGB frames as a video file (OpenCV videoio; OpenCV
// stays inside execution_video.cc): the execution videos of the scenario
// runner's artifacts (sim/scenario/trial_artifacts.h).
//
// Formats, tried in order for "auto" (what Debian 12's OpenCV 4.6 can write
// here, measured 2026-12-14: videoio's FFmpeg backend with libx264; both
// MP4 codecs and MJPG open, write and read back):
//   "mp4"  .mp4, H.264 (fourcc avc1, libx264), then MPEG-4 Part 2 (mp4v)
//   "avi"  .avi, Motion JPEG (MJPG): OpenCV's built-in writer when FFmpeg is missing
// A format that cannot be opened falls back to the next one with a note
// saying why (ExecutionVideo::notes); none: gift::InputError naming the file.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "sim/viz/image.h"

namespace sim {

struct VideoOptions {
  double fps = 15.0;           // frames per second of the file (one frame per 1/fps s of simulated time)
  std::string format = "auto";  // "auto" (mp4, else avi) | "mp4" | "avi"
};

class ExecutionVideo {
 public:
  // path_stem: the file without extension ("DIR/execution"); the extension
  // comes from the format that opened (path()). width x height: every frame's
  // size (even numbers: H.264 needs them). Throws gift::InputError for a bad
  // size, fps or format, or when no format can be opened (directory missing,
  // no codec), listing what was tried.
  ExecutionVideo(const std::string& path_stem, int width_px, int height_px, const VideoOptions& options = {});
  ~ExecutionVideo();
  ExecutionVideo(const ExecutionVideo&) = delete;
  ExecutionVideo& operator=(const ExecutionVideo&) = delete;

  // Appends a frame; throws gift::InputError when its size is not the video's.
  void write(const Image& frame);
  // Finishes the file (also done by the destructor). Further writes throw.
  void close();

  const std::string& path() const { return path_; }    // "DIR/execution.mp4"
  const std::string& codec() const { return codec_; }  // "avc1" | "mp4v" | "MJPG"
  int frames() const { return frames_; }
  // Fallbacks taken ("mp4 (avc1) could not be opened: ...; wrote MJPG .avi").
  const std::vector<std::string>& notes() const { return notes_; }

 private:
  struct Writer;
  std::unique_ptr<Writer> writer_;
  std::string path_, codec_;
  int width_ = 0, height_ = 0, frames_ = 0;
  std::vector<std::string> notes_;
};

// What a video file holds, read back with OpenCV's VideoCapture: frames
// decoded one by one (not the container's claimed count), their size, the
// container's fps, each frame's mean colour. frames = -1 when the file
// cannot be opened.
struct VideoProbe {
  int frames = -1;
  int width_px = 0, height_px = 0;
  double fps = 0.0;
  std::vector<Eigen::Vector3d> mean_rgb;  // per frame, 0..255
};
VideoProbe probe_video(const std::string& path);

}  // namespace sim
