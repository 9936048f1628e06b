#include <crowdsight/eval/costmap_preview.hpp>

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <array>

namespace crowdsight::eval {

namespace {

/// Colour (BGR) of each cost byte.
std::array<cv::Vec3b, 256> palette() {
  cv::Mat ramp(1, 256, CV_8UC1);
  for (int i = 0; i < 256; ++i) ramp.at<std::uint8_t>(0, i) = static_cast<std::uint8_t>(255 - i);
  cv::Mat colours;
  cv::applyColorMap(ramp, colours, cv::COLORMAP_INFERNO);
  std::array<cv::Vec3b, 256> p{};
  for (int c = 0; c < 256; ++c) p[static_cast<std::size_t>(c)] = colours.at<cv::Vec3b>(0, c);
  p[predictor::kCostFree] = {255, 255, 255};
  p[predictor::kCostUnknown] = {128, 128, 128};
  return p;
}

}  // namespace

Image costmap_preview(const predictor::Costmap& map, int min_side_px) {
  const int w = std::max(1, map.def.width), h = std::max(1, map.def.height);
  const int scale = std::max(1, (std::max(min_side_px, 1) + std::min(w, h) - 1) / std::min(w, h));
  const auto pal = palette();
  const int legend_h = 36;
  const int width = std::max(w * scale, 320), height = h * scale + legend_h;
  cv::Mat img(height, width, CV_8UC3, cv::Scalar(255, 255, 255));
  for (int r = 0; r < h; ++r)
    for (int c = 0; c < w; ++c) {
      const std::size_t i =
          static_cast<std::size_t>(r) * static_cast<std::size_t>(w) + static_cast<std::size_t>(c);
      const std::uint8_t cost = i < map.cells.size() ? map.cells[i] : predictor::kCostUnknown;
      const int y0 = (h - 1 - r) * scale;  // row 0 is the lowest y: draw it at the bottom
      img(cv::Rect(c * scale, y0, scale, scale)).setTo(pal[cost]);
    }
  // Legend: a ramp over costs 0..254, then an unknown swatch.
  const int y0 = h * scale + 4, bar_h = 12, x0 = 8, bar_w = std::max(64, width - 120);
  for (int x = 0; x < bar_w; ++x) {
    const int cost = x * 254 / std::max(1, bar_w - 1);
    cv::line(img, {x0 + x, y0}, {x0 + x, y0 + bar_h}, pal[static_cast<std::size_t>(cost)]);
  }
  cv::rectangle(img, {x0, y0}, {x0 + bar_w, y0 + bar_h}, cv::Scalar(0, 0, 0));
  const int ux = x0 + bar_w + 12;
  img(cv::Rect(ux, y0, 16, bar_h)).setTo(pal[predictor::kCostUnknown]);
  const auto text = [&](const char* s, int x) {
    cv::putText(img, s, {x, y0 + bar_h + 14}, cv::FONT_HERSHEY_SIMPLEX, 0.4, cv::Scalar(0, 0, 0), 1,
                cv::LINE_AA);
  };
  text("free", x0);
  text("cost", x0 + bar_w / 2 - 12);
  text("lethal", x0 + bar_w - 36);
  text("unknown", ux - 8);
  Image out;
  out.width = width;
  out.height = height;
  out.bgr.assign(img.data, img.data + static_cast<std::size_t>(width) * height * 3);
  return out;
}

void write_costmap_preview(const predictor::Costmap& map, const std::string& png_path, int min_side_px) {
  write_png(png_path, costmap_preview(map, min_side_px));
}

}  // namespace crowdsight::eval
