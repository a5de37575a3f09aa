#include "sim/viz/function_figure.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include "gift/core/error.h"
#include "gift/mesh/colormap.h"

namespace sim {
namespace {

constexpr int kTitleBand = 36, kCaptionBand = 26, kLabelBand = 24, kBarBand = 80;
const cv::Scalar kInk(30, 30, 30);  // BGR

void paste(cv::Mat& canvas, const Image& image, int x0, int y0) {
  for (int y = 0; y < image.height; ++y)
    for (int x = 0; x < image.width; ++x) {
      const Rgb c = image.pixel(x, y);
      canvas.at<cv::Vec3b>(y0 + y, x0 + x) = cv::Vec3b(c[2], c[1], c[0]);
    }
}

// The font scale <= scale at which s fits in max_width pixels.
double fitted_scale(const std::string& s, double scale, int max_width) {
  int baseline = 0;
  const cv::Size size = cv::getTextSize(s, cv::FONT_HERSHEY_SIMPLEX, scale, 1, &baseline);
  return size.width > max_width && size.width > 0 ? scale * double(max_width) / size.width : scale;
}

// Text with its baseline-left at (x, y), shrunk to fit max_width pixels.
void text(cv::Mat& canvas, const std::string& s, int x, int y, double scale, int max_width) {
  scale = fitted_scale(s, scale, max_width);
  cv::putText(canvas, s, cv::Point(x, y), cv::FONT_HERSHEY_SIMPLEX, scale, kInk, 1, cv::LINE_AA);
}

std::string number(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.2g", v);
  return b;
}

}  // namespace

Image function_figure(const std::vector<FigureRow>& rows, const FigureOptions& o) {
  if (rows.empty()) throw gift::InputError("figure", "has no rows", "give at least one row of panels");
  if (!(o.hi > o.lo)) throw gift::InputError("figure value range", "needs lo < hi");
  size_t columns = 0;
  for (size_t r = 0; r < rows.size(); ++r) {
    if (rows[r].panels.empty()) throw gift::InputError("figure row " + std::to_string(r + 1), "has no panels");
    columns = std::max(columns, rows[r].panels.size());
    for (const FigurePanel& p : rows[r].panels) {
      if (!p.mesh) throw gift::InputError("figure panel '" + p.label + "'", "has no mesh");
      if (p.values.size() != p.mesh->num_vertices())
        throw gift::InputError("figure panel '" + p.label + "'",
                               "has " + std::to_string(p.values.size()) + " values for " +
                                   std::to_string(p.mesh->num_vertices()) + " vertices");
    }
  }
  const int pw = o.view.width_px, ph = o.view.height_px;
  const int title = o.title.empty() ? 0 : kTitleBand;
  const int row_h = kCaptionBand + ph + kLabelBand;
  const int width = int(columns) * pw + (o.colour_bar ? kBarBand : 0);
  const int height = title + int(rows.size()) * row_h;
  const Rgb& bg = o.view.background;
  cv::Mat canvas(height, width, CV_8UC3, cv::Scalar(bg[2], bg[1], bg[0]));
  if (title) text(canvas, o.title, 8, 24, 0.6, width - 16);

  gift::ColormapOptions cm;
  cm.lo = o.lo;
  cm.hi = o.hi;
  // One label size for the figure: the largest at which every label fits its panel.
  double label_scale = 0.45;
  for (const FigureRow& row : rows)
    for (const FigurePanel& p : row.panels) label_scale = std::min(label_scale, fitted_scale(p.label, 0.45, pw - 16));
  for (size_t r = 0; r < rows.size(); ++r) {
    const int y0 = title + int(r) * row_h;
    text(canvas, rows[r].caption, 8, y0 + 18, 0.5, int(columns) * pw - 16);
    for (size_t c = 0; c < rows[r].panels.size(); ++c) {
      const FigurePanel& p = rows[r].panels[c];
      const int x0 = int(c) * pw;
      paste(canvas, render_mesh(*p.mesh, gift::colormap(p.values, cm), o.view), x0, y0 + kCaptionBand);
      text(canvas, p.label, x0 + 8, y0 + kCaptionBand + ph + 16, label_scale, pw - 16);
    }
  }

  if (o.colour_bar) {  // a vertical viridis strip over the panel area, with its range
    const int bx = int(columns) * pw + 14, bw = 18;
    const int by0 = title + kCaptionBand + 10, by1 = height - kLabelBand - 10;
    for (int y = by0; y <= by1; ++y) {
      const Rgb c = gift::viridis(double(by1 - y) / std::max(1, by1 - by0));
      cv::line(canvas, cv::Point(bx, y), cv::Point(bx + bw, y), cv::Scalar(c[2], c[1], c[0]));
    }
    cv::rectangle(canvas, cv::Point(bx, by0), cv::Point(bx + bw, by1), kInk);
    text(canvas, number(o.hi), bx + bw + 4, by0 + 8, 0.4, kBarBand - bw - 16);
    text(canvas, number(0.5 * (o.lo + o.hi)), bx + bw + 4, (by0 + by1) / 2 + 4, 0.4, kBarBand - bw - 16);
    text(canvas, number(o.lo), bx + bw + 4, by1, 0.4, kBarBand - bw - 16);
  }

  Image out(width, height, bg);
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x) {
      const cv::Vec3b c = canvas.at<cv::Vec3b>(y, x);
      out.set(x, y, Rgb(c[2], c[1], c[0]));
    }
  return out;
}

}  // namespace sim
