#include "render_draw.hpp"

#include <algorithm>
#include <array>
#include <cstdio>

namespace crowdsight::eval::draw {

namespace {
constexpr int kAA = cv::LINE_AA;

std::vector<cv::Point> to_fixed(const std::vector<cv::Point2d>& pts) {
  std::vector<cv::Point> out;
  out.reserve(pts.size());
  for (const auto& p : pts) out.push_back(fx(p));
  return out;
}

cv::Rect bounds_of(const std::vector<cv::Point2d>& pts, const cv::Size& size, int pad) {
  double x0 = 1e18, y0 = 1e18, x1 = -1e18, y1 = -1e18;
  for (const auto& p : pts) {
    x0 = std::min(x0, p.x);
    y0 = std::min(y0, p.y);
    x1 = std::max(x1, p.x);
    y1 = std::max(y1, p.y);
  }
  const int ix0 = std::max(0, static_cast<int>(std::floor(x0)) - pad);
  const int iy0 = std::max(0, static_cast<int>(std::floor(y0)) - pad);
  const int ix1 = std::min(size.width, static_cast<int>(std::ceil(x1)) + pad);
  const int iy1 = std::min(size.height, static_cast<int>(std::ceil(y1)) + pad);
  if (ix1 <= ix0 || iy1 <= iy0) return {};
  return {ix0, iy0, ix1 - ix0, iy1 - iy0};
}
}  // namespace

cv::Scalar mix(const cv::Scalar& a, const cv::Scalar& b, double t) {
  t = std::clamp(t, 0.0, 1.0);
  return cv::Scalar(a[0] + (b[0] - a[0]) * t, a[1] + (b[1] - a[1]) * t, a[2] + (b[2] - a[2]) * t);
}

cv::Scalar cost_colour(double t) {
  // ColorBrewer YlOrRd without its palest end, so low costs stay visible on white.
  static const std::array<cv::Scalar, 5> stops = {rgb(254, 204, 92), rgb(253, 141, 60), rgb(240, 59, 32),
                                                  rgb(189, 0, 38), rgb(110, 0, 40)};
  t = std::clamp(t, 0.0, 1.0) * (stops.size() - 1);
  const auto i = std::min<std::size_t>(static_cast<std::size_t>(t), stops.size() - 2);
  const cv::Scalar c = mix(stops[i], stops[i + 1], t - static_cast<double>(i));
  return cv::Scalar(std::round(c[0]), std::round(c[1]), std::round(c[2]));
}

void line(cv::Mat& img, cv::Point2d a, cv::Point2d b, const cv::Scalar& c, int thickness) {
  cv::line(img, fx(a), fx(b), c, thickness, kAA, kShift);
}

void circle(cv::Mat& img, cv::Point2d c, double r, const cv::Scalar& col, int thickness) {
  cv::circle(img, fx(c), static_cast<int>(std::lround(r * kScale)), col, thickness, kAA, kShift);
}

void polyline(cv::Mat& img, const std::vector<cv::Point2d>& pts, bool closed, const cv::Scalar& c,
              int thickness) {
  if (pts.size() < 2) return;
  const std::vector<std::vector<cv::Point>> polys{to_fixed(pts)};
  cv::polylines(img, polys, closed, c, thickness, kAA, kShift);
}

void fill_poly(cv::Mat& img, const std::vector<cv::Point2d>& pts, const cv::Scalar& c) {
  if (pts.size() < 3) return;
  const std::vector<std::vector<cv::Point>> polys{to_fixed(pts)};
  cv::fillPoly(img, polys, c, kAA, kShift);
}

void dashed(cv::Mat& img, const std::vector<cv::Point2d>& pts, bool closed, const cv::Scalar& c,
            int thickness, double dash, double gap) {
  if (pts.size() < 2) return;
  std::vector<cv::Point2d> path = pts;
  if (closed) path.push_back(pts.front());
  const double period = dash + gap;
  double phase = 0.0;  // distance travelled along the path modulo period
  for (std::size_t i = 0; i + 1 < path.size(); ++i) {
    const cv::Point2d a = path[i], b = path[i + 1];
    const double len = std::hypot(b.x - a.x, b.y - a.y);
    if (len <= 1e-9) continue;
    double s = 0.0;
    while (s < len) {
      const double in_period = std::fmod(phase + s, period);
      if (in_period < dash) {
        const double e = std::min(len, s + (dash - in_period));
        line(img, a + (b - a) * (s / len), a + (b - a) * (e / len), c, thickness);
        s = e;
      } else {
        s = std::min(len, s + (period - in_period));
      }
    }
    phase = std::fmod(phase + len, period);
  }
}

void blend_poly(cv::Mat& img, const std::vector<cv::Point2d>& pts, const cv::Scalar& c, double alpha) {
  if (pts.size() < 3) return;
  const cv::Rect r = bounds_of(pts, img.size(), 2);
  if (r.empty()) return;
  cv::Mat roi = img(r);
  cv::Mat layer = roi.clone();
  std::vector<cv::Point2d> local;
  local.reserve(pts.size());
  for (const auto& p : pts) local.emplace_back(p.x - r.x, p.y - r.y);
  fill_poly(layer, local, c);
  cv::addWeighted(layer, alpha, roi, 1.0 - alpha, 0.0, roi);
}

void goal_marker(cv::Mat& img, cv::Point2d c, double r, const cv::Scalar& col) {
  circle(img, c, r, cv::Scalar(255, 255, 255), 6);
  circle(img, c, r, col, 3);
  const double s = 0.6 * r;
  line(img, {c.x - s, c.y - s}, {c.x + s, c.y + s}, col, 3);
  line(img, {c.x - s, c.y + s}, {c.x + s, c.y - s}, col, 3);
}

void hatch_poly(cv::Mat& img, const std::vector<cv::Point2d>& pts, const cv::Scalar& base,
                const cv::Scalar& hatch, double spacing) {
  if (pts.size() < 3) return;
  const cv::Rect r = bounds_of(pts, img.size(), 2);
  if (r.empty()) return;
  std::vector<cv::Point2d> local;
  for (const auto& p : pts) local.emplace_back(p.x - r.x, p.y - r.y);
  cv::Mat layer(r.size(), img.type(), base);
  for (double k = -r.height; k < r.width + r.height; k += spacing)
    line(layer, {k, static_cast<double>(r.height)}, {k + r.height, 0.0}, hatch, 1);
  cv::Mat mask(r.size(), CV_8UC1, cv::Scalar(0));
  fill_poly(mask, local, cv::Scalar(255));
  // The anti-aliased mask edge becomes a soft blend between the layer and the image.
  cv::Mat roi = img(r);
  cv::Mat mf, lf, rf;
  mask.convertTo(mf, CV_32F, 1.0 / 255.0);
  cv::cvtColor(mf, mf, cv::COLOR_GRAY2BGR);
  layer.convertTo(lf, CV_32FC3);
  roi.convertTo(rf, CV_32FC3);
  cv::Mat out = lf.mul(mf) + rf.mul(cv::Scalar(1, 1, 1) - mf);
  out.convertTo(roi, CV_8UC3);
}

std::vector<cv::Point2d> ellipse_points(cv::Point2d c, double a, double b, double angle, int n) {
  std::vector<cv::Point2d> out;
  out.reserve(static_cast<std::size_t>(n));
  const double ca = std::cos(angle), sa = std::sin(angle);
  for (int i = 0; i < n; ++i) {
    const double t = 2.0 * CV_PI * i / n;
    const double x = a * std::cos(t), y = b * std::sin(t);
    out.emplace_back(c.x + ca * x - sa * y, c.y + sa * x + ca * y);
  }
  return out;
}

std::vector<cv::Point2d> circle_points(cv::Point2d c, double r, int n) {
  return ellipse_points(c, r, r, 0.0, n);
}

cv::Size text_size(const std::string& s, double scale, int thickness, bool bold) {
  int base = 0;
  return cv::getTextSize(s, bold ? cv::FONT_HERSHEY_DUPLEX : cv::FONT_HERSHEY_SIMPLEX, scale, thickness,
                         &base);
}

cv::Size text(cv::Mat& img, const std::string& s, cv::Point2d org, double scale, const cv::Scalar& c,
              int thickness, Align align, bool bold) {
  const cv::Size sz = text_size(s, scale, thickness, bold);
  double x = org.x;
  if (align == Align::Center) x -= sz.width / 2.0;
  if (align == Align::Right) x -= sz.width;
  cv::putText(img, s, cv::Point(static_cast<int>(std::lround(x)), static_cast<int>(std::lround(org.y))),
              bold ? cv::FONT_HERSHEY_DUPLEX : cv::FONT_HERSHEY_SIMPLEX, scale, c, thickness, kAA);
  return sz;
}

void text_box(cv::Mat& img, const std::string& s, cv::Point2d org, double scale, const cv::Scalar& c,
              const cv::Scalar& bg, int thickness, int pad, bool bold) {
  const cv::Size sz = text_size(s, scale, thickness, bold);
  const cv::Rect box(static_cast<int>(org.x) - pad, static_cast<int>(org.y) - sz.height - pad,
                     sz.width + 2 * pad, sz.height + 2 * pad + 2);
  cv::rectangle(img, box, bg, cv::FILLED);
  text(img, s, org, scale, c, thickness, Align::Left, bold);
}

void text_vertical(cv::Mat& img, const std::string& s, cv::Point2d centre, double scale, const cv::Scalar& c,
                   int thickness) {
  const cv::Size sz = text_size(s, scale, thickness);
  const int pad = 4;
  cv::Mat tile(sz.height + 2 * pad + 4, sz.width + 2 * pad, img.type());
  // Render on a copy of the background (rotated into place) so anti-aliasing blends with it.
  const cv::Rect dst(static_cast<int>(std::lround(centre.x - tile.rows / 2.0)),
                     static_cast<int>(std::lround(centre.y - tile.cols / 2.0)), tile.rows, tile.cols);
  const cv::Rect clipped = dst & cv::Rect(0, 0, img.cols, img.rows);
  if (clipped != dst) return;
  cv::Mat bg;
  cv::rotate(img(dst), bg, cv::ROTATE_90_CLOCKWISE);
  bg.copyTo(tile);
  text(tile, s, {static_cast<double>(pad), static_cast<double>(pad + sz.height)}, scale, c, thickness);
  cv::Mat rot;
  cv::rotate(tile, rot, cv::ROTATE_90_COUNTERCLOCKWISE);
  rot.copyTo(img(dst));
}

std::string fmt(double v, int decimals) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
  std::string s = buf;
  if (s == "-0" || s.rfind("-0.", 0) == 0) {
    bool zero = true;
    for (char ch : s)
      if (ch >= '1' && ch <= '9') zero = false;
    if (zero) s.erase(0, 1);
  }
  return s;
}

}  // namespace crowdsight::eval::draw
