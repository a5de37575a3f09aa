#include "sim/viz/execution_video.h"

#include <cmath>
#include <filesystem>
#include <utility>

#include <opencv2/core.hpp>
#include <opencv2/videoio.hpp>

#include "gift/core/error.h"

namespace sim {

struct ExecutionVideo::Writer {
  cv::VideoWriter video;
  cv::Mat bgr;  // height x width, CV_8UC3 (OpenCV stores blue first)
};

namespace {

struct Candidate {
  const char* format;   // "mp4" | "avi"
  const char* fourcc;
  const char* extension;
  int api;              // OpenCV backend
};

// In the order "auto" tries them (header).
const Candidate kCandidates[] = {
    {"mp4", "avc1", ".mp4", cv::CAP_FFMPEG},
    {"mp4", "mp4v", ".mp4", cv::CAP_FFMPEG},
    {"avi", "MJPG", ".avi", cv::CAP_FFMPEG},
    {"avi", "MJPG", ".avi", cv::CAP_OPENCV_MJPEG},  // OpenCV's own writer: no FFmpeg needed
};

}  // namespace

ExecutionVideo::ExecutionVideo(const std::string& path_stem, int width_px, int height_px,
                               const VideoOptions& options)
    : writer_(std::make_unique<Writer>()), width_(width_px), height_(height_px) {
  if (width_px < 16 || height_px < 16 || width_px % 2 || height_px % 2 || width_px > 4096 || height_px > 4096)
    throw gift::InputError("video size " + std::to_string(width_px) + " x " + std::to_string(height_px),
                           "must be even numbers of pixels in 16..4096", "e.g. 320 x 240");
  if (!(options.fps > 0 && options.fps <= 120))
    throw gift::InputError("video fps", "must be in (0, 120]", "e.g. 15");
  if (options.format != "auto" && options.format != "mp4" && options.format != "avi")
    throw gift::InputError("video format '" + options.format + "'", "must be auto, mp4 or avi");
  std::string tried;
  for (const Candidate& c : kCandidates) {
    if (options.format != "auto" && options.format != c.format) continue;
    const std::string path = path_stem + c.extension;
    bool opened = false;
    try {
      opened = writer_->video.open(path, c.api, cv::VideoWriter::fourcc(c.fourcc[0], c.fourcc[1], c.fourcc[2], c.fourcc[3]),
                                   options.fps, cv::Size(width_px, height_px), true);
    } catch (const cv::Exception& e) {
      tried += std::string(tried.empty() ? "" : "; ") + c.fourcc + " " + c.extension + ": " + e.what();
      continue;
    }
    if (opened) {
      path_ = path;
      codec_ = c.fourcc;
      if (!tried.empty()) notes_.push_back("video: " + tried + "; wrote " + codec_ + " " + c.extension + " instead");
      writer_->bgr.create(height_px, width_px, CV_8UC3);
      return;
    }
    tried += std::string(tried.empty() ? "" : "; ") + c.fourcc + " " + c.extension + " (" +
             (c.api == cv::CAP_FFMPEG ? "FFmpeg" : "OpenCV MJPEG") + ") could not be opened";
  }
  throw gift::InputError("video file '" + path_stem + ".*'", "cannot be written: " + tried,
                         "check that the directory exists and is writable; OpenCV's videoio needs its FFmpeg "
                         "backend for MP4 (Debian: libopencv-videoio406)");
}

ExecutionVideo::~ExecutionVideo() {
  try {
    close();
  } catch (...) {
  }
}

void ExecutionVideo::write(const Image& frame) {
  if (!writer_->video.isOpened()) throw gift::InputError("video '" + path_ + "'", "is closed");
  if (frame.width != width_ || frame.height != height_)
    throw gift::InputError("video frame " + std::to_string(frame.width) + " x " + std::to_string(frame.height),
                           "is not the video's " + std::to_string(width_) + " x " + std::to_string(height_));
  for (int v = 0; v < height_; ++v) {
    const std::uint8_t* src = frame.rgb.data() + size_t(v) * width_ * 3;
    auto* dst = writer_->bgr.ptr<cv::Vec3b>(v);
    for (int u = 0; u < width_; ++u) dst[u] = cv::Vec3b(src[3 * u + 2], src[3 * u + 1], src[3 * u]);
  }
  writer_->video.write(writer_->bgr);
  ++frames_;
}

void ExecutionVideo::close() {
  if (writer_ && writer_->video.isOpened()) writer_->video.release();
}

VideoProbe probe_video(const std::string& path) {
  VideoProbe p;
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) return p;  // (no GStreamer warnings for a missing file)
  cv::VideoCapture in;
  try {
    // FFmpeg reads every format ExecutionVideo writes; any other backend else.
    if (!in.open(path, cv::CAP_FFMPEG) && !in.open(path)) return p;
  } catch (const cv::Exception&) {
    return p;
  }
  p.fps = in.get(cv::CAP_PROP_FPS);
  cv::Mat frame;
  p.frames = 0;
  while (in.read(frame)) {
    if (p.frames == 0) p.width_px = frame.cols, p.height_px = frame.rows;
    const cv::Scalar m = cv::mean(frame);  // B, G, R
    p.mean_rgb.emplace_back(m[2], m[1], m[0]);
    ++p.frames;
  }
  return p;
}

}  // namespace sim
