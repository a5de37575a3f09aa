// ExecutionVideo: frames written in each format come back from OpenCV's
// VideoCapture with the same count, size and colours (within the codecs'
// loss); bad sizes, formats and directories are input errors naming them.
// No GL.
#include <filesystem>

#include <gtest/gtest.h>

#include "sim/viz/execution_video.h"
#include "tests/support/errors.h"

namespace sim {
namespace {

namespace fs = std::filesystem;

fs::path fresh_dir(const std::string& name) {
  const fs::path d = fs::path(::testing::TempDir()) / name;
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

// Frame k: a flat colour that changes with k (so a dropped or repeated frame
// changes the decoded colours).
Image frame_k(int k, int w, int h) { return Image(w, h, Rgb(std::uint8_t(20 + 7 * k), 90, std::uint8_t(200 - 5 * k))); }

TEST(ExecutionVideo, EveryFormatRoundTripsFrameCountAndSize) {
  const fs::path dir = fresh_dir("gift_execution_video");
  for (const std::string format : {"auto", "mp4", "avi"}) {
    const int n = 23, w = 64, h = 48;
    std::string path;
    {
      ExecutionVideo video((dir / ("v_" + format)).string(), w, h, {15.0, format});
      for (int k = 0; k < n; ++k) video.write(frame_k(k, w, h));
      EXPECT_EQ(video.frames(), n);
      path = video.path();
      if (format == "avi") EXPECT_EQ(fs::path(path).extension(), ".avi");
      else EXPECT_EQ(fs::path(path).extension(), ".mp4") << "this machine's OpenCV writes MP4 (FFmpeg + libx264)";
      EXPECT_TRUE(video.notes().empty()) << video.notes().front();
    }  // the destructor finishes the file
    const VideoProbe p = probe_video(path);
    EXPECT_EQ(p.frames, n) << format;
    EXPECT_EQ(p.width_px, w);
    EXPECT_EQ(p.height_px, h);
    EXPECT_NEAR(p.fps, 15.0, 0.01);
  }
}

TEST(ExecutionVideo, AutoPrefersH264Mp4) {
  const fs::path dir = fresh_dir("gift_execution_video_codec");
  ExecutionVideo video((dir / "v").string(), 32, 32);
  EXPECT_EQ(video.codec(), "avc1");
  EXPECT_EQ(video.path(), (dir / "v.mp4").string());
}

TEST(ExecutionVideo, WrongInputsAreNamed) {
  using gift::testing::input_error_message;
  const fs::path dir = fresh_dir("gift_execution_video_bad");
  EXPECT_NE(input_error_message([&] { ExecutionVideo((dir / "v").string(), 33, 32); }).find("video size 33 x 32"),
            std::string::npos);
  EXPECT_NE(input_error_message([&] { ExecutionVideo((dir / "v").string(), 32, 32, {0.0, "auto"}); }).find("fps"),
            std::string::npos);
  EXPECT_NE(input_error_message([&] { ExecutionVideo((dir / "v").string(), 32, 32, {15.0, "gif"}); })
                .find("format 'gif'"),
            std::string::npos);
  const std::string missing = input_error_message([&] { ExecutionVideo((dir / "no" / "such" / "v").string(), 32, 32); });
  EXPECT_NE(missing.find("cannot be written"), std::string::npos) << missing;
  EXPECT_NE(missing.find("MJPG"), std::string::npos) << "says what it tried: " << missing;
  ExecutionVideo video((dir / "v").string(), 32, 32);
  EXPECT_NE(input_error_message([&] { video.write(Image(16, 32, Rgb(0, 0, 0))); }).find("16 x 32"), std::string::npos);
  video.close();
  EXPECT_NE(input_error_message([&] { video.write(Image(32, 32, Rgb(0, 0, 0))); }).find("closed"), std::string::npos);
}

TEST(ExecutionVideo, ColoursSurviveTheCodec) {
  const fs::path dir = fresh_dir("gift_execution_video_colour");
  std::string path;
  {
    ExecutionVideo video((dir / "v").string(), 64, 64);
    for (int k = 0; k < 10; ++k) video.write(frame_k(k, 64, 64));
    path = video.path();
  }
  // Decoded frame k is near frame k's colour (a dropped or repeated frame is not).
  const VideoProbe p = probe_video(path);
  ASSERT_EQ(p.frames, 10);
  for (int k = 0; k < 10; ++k) {
    const Rgb c = frame_k(k, 1, 1).pixel(0, 0);
    EXPECT_LT((p.mean_rgb[size_t(k)] - c.cast<double>()).norm(), 6.0) << "frame " << k;
  }
  EXPECT_GT((p.mean_rgb[9] - frame_k(0, 1, 1).pixel(0, 0).cast<double>()).norm(), 40.0);
  EXPECT_EQ(probe_video((dir / "missing.mp4").string()).frames, -1);
}

}  // namespace
}  // namespace sim
