#include "plot.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace crowdsight::eval::plot {

namespace {
const cv::Scalar kInk = draw::rgb(30, 33, 38);
const cv::Scalar kMuted = draw::rgb(96, 102, 112);
const cv::Scalar kGrid = draw::rgb(226, 229, 234);
constexpr double kTitle = 1.05, kLabel = 0.72, kTick = 0.6;
}  // namespace

std::vector<double> nice_ticks(double lo, double hi, int n) {
  if (!(hi > lo)) return {lo};
  const double raw = (hi - lo) / std::max(1, n);
  const double p = std::pow(10.0, std::floor(std::log10(raw)));
  double step = p;
  for (double m : {1.0, 2.0, 2.5, 5.0, 10.0})
    if (m * p >= raw) {
      step = m * p;
      break;
    }
  std::vector<double> t;
  // From the last tick at or below lo to the first at or above hi, so the ticks span the data.
  for (double v = std::floor(lo / step + 1e-9) * step;; v += step) {
    t.push_back(std::abs(v) < step * 1e-9 ? 0.0 : v);
    if (v >= hi - step * 1e-9 || t.size() > 1000) break;
  }
  return t;
}

int tick_decimals(double step) {
  int d = 0;
  while (d < 6 && std::abs(step * std::pow(10.0, d) - std::round(step * std::pow(10.0, d))) > 1e-6) ++d;
  return d;
}

Figure::Figure(int width, int height, const std::string& title, const std::string& subtitle)
    : img_(height, width, CV_8UC3, cv::Scalar(255, 255, 255)) {
  draw::text(img_, title, {width / 2.0, 52.0}, kTitle, kInk, 2, draw::Align::Center, true);
  top_ = 72;
  if (!subtitle.empty()) {
    draw::text(img_, subtitle, {width / 2.0, 90.0}, 0.6, kMuted, 1, draw::Align::Center);
    top_ = 104;
  }
}

Axes Figure::axes(cv::Rect outer, double x0, double x1, double y0, double y1) const {
  Axes a;
  const int left = 110, right = 24, top = 44, bottom = 92;
  a.area = cv::Rect(outer.x + left, outer.y + top, outer.width - left - right, outer.height - top - bottom);
  a.x0 = x0;
  a.x1 = x1;
  a.y0 = y0;
  a.y1 = y1;
  return a;
}

void Figure::frame(const Axes& a, const std::string& xlabel, const std::string& ylabel,
                   const std::vector<double>& xticks, const std::vector<double>& yticks,
                   const std::vector<std::string>& xtick_labels, const std::string& panel_title) {
  const int xd = xticks.size() > 1 ? tick_decimals(xticks[1] - xticks[0]) : 1;
  const int yd = yticks.size() > 1 ? tick_decimals(yticks[1] - yticks[0]) : 1;
  const double ylo = std::min(a.y0, a.y1), yhi = std::max(a.y0, a.y1), yeps = 1e-9 * (yhi - ylo);
  for (std::size_t i = 0; i < yticks.size(); ++i) {
    if (yticks[i] < ylo - yeps || yticks[i] > yhi + yeps) continue;  // a nice tick beyond the axis
    const auto p = a.px(a.x0, yticks[i]);
    draw::line(img_, {double(a.area.x), p.y}, {double(a.area.br().x), p.y}, kGrid, 1);
    draw::line(img_, {a.area.x - 8.0, p.y}, {double(a.area.x), p.y}, kInk, 1);
    draw::text(img_, draw::fmt(yticks[i], yd), {a.area.x - 14.0, p.y + 7}, kTick, kInk, 1,
               draw::Align::Right);
  }
  for (std::size_t i = 0; i < xticks.size(); ++i) {
    const auto p = a.px(xticks[i], a.y0);
    if (xtick_labels.empty())
      draw::line(img_, {p.x, double(a.area.y)}, {p.x, double(a.area.br().y)}, kGrid, 1);
    draw::line(img_, {p.x, double(a.area.br().y)}, {p.x, a.area.br().y + 8.0}, kInk, 1);
    const std::string lab = i < xtick_labels.size() ? xtick_labels[i] : draw::fmt(xticks[i], xd);
    draw::text(img_, lab, {p.x, a.area.br().y + 32.0}, kTick, kInk, 1, draw::Align::Center);
  }
  cv::rectangle(img_, a.area, kInk, 1, cv::LINE_AA);
  draw::text(img_, xlabel, {a.area.x + a.area.width / 2.0, a.area.br().y + 72.0}, kLabel, kInk, 1,
             draw::Align::Center);
  draw::text_vertical(img_, ylabel, {a.area.x - 84.0, a.area.y + a.area.height / 2.0}, kLabel, kInk, 1);
  if (!panel_title.empty())
    draw::text(img_, panel_title, {a.area.x + a.area.width / 2.0, a.area.y - 16.0}, 0.78, kInk, 2,
               draw::Align::Center);
}

namespace {
/// The box a legend of `items` takes in the corner (right, top) of `a`.
cv::Rect legend_box(const Axes& a, const std::vector<LegendItem>& items, bool right, bool top) {
  int w = 0;
  for (const auto& it : items) w = std::max(w, draw::text_size(it.label, kTick).width);
  const int row = 32, bw = w + 76, bh = static_cast<int>(items.size()) * row + 18;
  const int x = right ? a.area.br().x - bw - 14 : a.area.x + 14;
  const int y = top ? a.area.y + 14 : a.area.br().y - bh - 14;
  return {x, y, bw, bh};
}
}  // namespace

void Figure::legend_avoiding(const Axes& a, const std::vector<LegendItem>& items,
                             const std::vector<cv::Point2d>& avoid) {
  if (items.empty()) return;
  const std::pair<bool, bool> corners[] = {{true, true}, {false, true}, {true, false}, {false, false}};
  std::size_t best = 0, best_hits = std::numeric_limits<std::size_t>::max();
  for (std::size_t c = 0; c < std::size(corners); ++c) {
    const cv::Rect box = legend_box(a, items, corners[c].first, corners[c].second);
    const cv::Rect grown(box.x - 6, box.y - 6, box.width + 12, box.height + 12);  // a dot's radius
    std::size_t hits = 0;
    for (const auto& p : avoid)
      hits += grown.contains(cv::Point(static_cast<int>(p.x), static_cast<int>(p.y)));
    if (hits < best_hits) best = c, best_hits = hits;
  }
  legend(a, items, corners[best].first, corners[best].second);
}

void Figure::legend(const Axes& a, const std::vector<LegendItem>& items, bool right, bool top) {
  if (items.empty()) return;
  const cv::Rect box = legend_box(a, items, right, top);
  const int row = 32, x = box.x, y = box.y, bw = box.width, bh = box.height;
  cv::rectangle(img_, cv::Rect(x, y, bw, bh), cv::Scalar(255, 255, 255), cv::FILLED);
  cv::rectangle(img_, cv::Rect(x, y, bw, bh), draw::rgb(190, 195, 204), 1);
  for (std::size_t i = 0; i < items.size(); ++i) {
    const double cy = y + 9 + row * (i + 0.5);
    const double cx = x + 30;
    const auto& it = items[i];
    switch (it.marker) {
      case Marker::Dot:
        draw::circle(img_, {cx, cy}, 7, it.colour, -1);
        break;
      case Marker::Box:
        cv::rectangle(img_, cv::Rect(static_cast<int>(cx) - 14, static_cast<int>(cy) - 9, 28, 18), it.colour,
                      cv::FILLED);
        break;
      case Marker::Line:
        draw::line(img_, {cx - 18, cy}, {cx + 18, cy}, it.colour, 3);
        break;
      case Marker::Dashed:
        draw::dashed(img_, {{cx - 20, cy}, {cx + 20, cy}}, false, it.colour, 2, 8, 5);
        break;
    }
    draw::text(img_, it.label, {cx + 30, cy + 7}, kTick, kInk, 1);
  }
}

void scatter(cv::Mat& img, const Axes& a, const std::vector<double>& xs, const std::vector<double>& ys,
             const cv::Scalar& colour, double radius, double alpha) {
  // Coverage accumulates per pixel: k overlapping dots give 1 - (1 - alpha)^k.
  cv::Mat roi = img(a.area);
  cv::Mat cover(roi.size(), CV_32F, cv::Scalar(0));
  cv::Mat one(roi.size(), CV_8U);
  for (std::size_t i = 0; i < xs.size() && i < ys.size(); ++i) {
    const auto p = a.px(xs[i], ys[i]) - cv::Point2d(a.area.x, a.area.y);
    const int r = static_cast<int>(std::ceil(radius)) + 2;
    const cv::Rect box =
        cv::Rect(static_cast<int>(p.x) - r, static_cast<int>(p.y) - r, 2 * r + 1, 2 * r + 1) &
        cv::Rect(0, 0, roi.cols, roi.rows);
    if (box.empty()) continue;
    cv::Mat m = one(box);
    m.setTo(0);
    draw::circle(m, p - cv::Point2d(box.x, box.y), radius, cv::Scalar(255), -1);
    cv::Mat c = cover(box);
    for (int y = 0; y < box.height; ++y) {
      const std::uint8_t* mr = m.ptr<std::uint8_t>(y);
      float* cr = c.ptr<float>(y);
      for (int x = 0; x < box.width; ++x)
        if (mr[x]) cr[x] = static_cast<float>(1.0 - (1.0 - cr[x]) * (1.0 - alpha * mr[x] / 255.0));
    }
  }
  for (int y = 0; y < roi.rows; ++y) {
    const float* cr = cover.ptr<float>(y);
    cv::Vec3b* px = roi.ptr<cv::Vec3b>(y);
    for (int x = 0; x < roi.cols; ++x) {
      if (cr[x] <= 0) continue;
      for (int ch = 0; ch < 3; ++ch)
        px[x][ch] = static_cast<std::uint8_t>(std::lround(px[x][ch] * (1.0 - cr[x]) + colour[ch] * cr[x]));
    }
  }
}

void bar(cv::Mat& img, const Axes& a, double xc, double width, double ybot, double ytop,
         const cv::Scalar& colour, bool outline) {
  const auto p0 = a.px(xc - width / 2, ybot), p1 = a.px(xc + width / 2, ytop);
  const cv::Rect r(cv::Point(static_cast<int>(std::lround(p0.x)), static_cast<int>(std::lround(p1.y))),
                   cv::Point(static_cast<int>(std::lround(p1.x)), static_cast<int>(std::lround(p0.y))));
  if (r.height <= 0 || r.width <= 0) return;
  cv::rectangle(img, r, colour, cv::FILLED);
  if (outline) cv::rectangle(img, r, draw::mix(colour, cv::Scalar(0, 0, 0), 0.35), 1);
}

void hline(cv::Mat& img, const Axes& a, double y, const cv::Scalar& colour, int thickness, bool dashed) {
  const auto p0 = a.px(a.x0, y), p1 = a.px(a.x1, y);
  if (dashed)
    draw::dashed(img, {p0, p1}, false, colour, thickness, 14, 8);
  else
    draw::line(img, p0, p1, colour, thickness);
}

cv::Scalar class_colour(const std::string& cls) {
  if (cls == "agent") return draw::rgb(31, 119, 180);
  if (cls == "obstacle") return draw::rgb(44, 160, 44);
  if (cls == "incorrect") return draw::rgb(214, 39, 40);
  if (cls == "unseen") return draw::rgb(255, 127, 14);
  return draw::rgb(127, 127, 127);
}

std::string class_label(const std::string& cls) {
  if (cls == "agent") return "Agent";
  if (cls == "obstacle") return "Obstacle";
  if (cls == "incorrect") return "Incorrect (> 0.4 m)";
  if (cls == "unseen") return "Unseen (occluded)";
  return cls;
}

}  // namespace crowdsight::eval::plot
