// An 8-bit RGB image as a plain value, and writing it as PNG (OpenCV stays
// inside image.cc).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Core>

namespace sim {

using Rgb = Eigen::Matrix<std::uint8_t, 3, 1>;

struct Image {
  int width = 0, height = 0;
  std::vector<std::uint8_t> rgb;  // height x width x 3, row-major, top row first

  Image() = default;
  Image(int width_px, int height_px, const Rgb& fill);
  bool empty() const { return width == 0 || height == 0; }
  Rgb pixel(int x, int y) const;  // x: column from the left, y: row from the top
  void set(int x, int y, const Rgb& c);
};

// Writes `image` as a PNG file. Throws gift::InputError naming the file when
// it cannot be written (missing or read-only directory, empty image).
void write_png(const Image& image, const std::string& path);

// Reads a PNG written by write_png (tests, checks). Throws gift::InputError
// naming the file when it cannot be read.
Image read_png(const std::string& path);

}  // namespace sim
