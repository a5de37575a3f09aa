#include "sim/viz/image.h"

#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>

#include "gift/core/error.h"

namespace sim {

Image::Image(int width_px, int height_px, const Rgb& fill) : width(width_px), height(height_px) {
  if (width_px < 0 || height_px < 0) throw gift::InputError("image size", "must not be negative");
  rgb.resize(size_t(width) * size_t(height) * 3);
  for (size_t i = 0; i < rgb.size(); i += 3) {
    rgb[i] = fill[0];
    rgb[i + 1] = fill[1];
    rgb[i + 2] = fill[2];
  }
}

Rgb Image::pixel(int x, int y) const {
  const size_t i = (size_t(y) * size_t(width) + size_t(x)) * 3;
  return Rgb(rgb[i], rgb[i + 1], rgb[i + 2]);
}

void Image::set(int x, int y, const Rgb& c) {
  const size_t i = (size_t(y) * size_t(width) + size_t(x)) * 3;
  rgb[i] = c[0];
  rgb[i + 1] = c[1];
  rgb[i + 2] = c[2];
}

void write_png(const Image& image, const std::string& path) {
  const std::string input = "image file '" + path + "'";
  if (image.empty()) throw gift::InputError(input, "would be empty (0 pixels)");
  cv::Mat bgr(image.height, image.width, CV_8UC3);
  for (int y = 0; y < image.height; ++y)
    for (int x = 0; x < image.width; ++x) {
      const Rgb c = image.pixel(x, y);
      bgr.at<cv::Vec3b>(y, x) = cv::Vec3b(c[2], c[1], c[0]);
    }
  bool ok = false;
  try {
    ok = cv::imwrite(path, bgr);
  } catch (const cv::Exception&) {
    ok = false;
  }
  if (!ok) throw gift::InputError(input, "cannot be written", "check that its directory exists and is writable");
}

Image read_png(const std::string& path) {
  const cv::Mat bgr = cv::imread(path, cv::IMREAD_COLOR);
  if (bgr.empty()) throw gift::InputError("image file '" + path + "'", "cannot be read as an image");
  Image out(bgr.cols, bgr.rows, Rgb::Zero());
  for (int y = 0; y < bgr.rows; ++y)
    for (int x = 0; x < bgr.cols; ++x) {
      const cv::Vec3b c = bgr.at<cv::Vec3b>(y, x);
      out.set(x, y, Rgb(c[2], c[1], c[0]));
    }
  return out;
}

}  // namespace sim
